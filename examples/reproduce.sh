#!/bin/sh
# reproduce.sh - re-runs the paper's experiment chains (Dorn et al. 2015) with
# the CMA-ES example: loads 0 -> 8 -> 16 -> 24 -> 32 kg on the level and
# inclines 0 -> 5 -> 10 -> 15 -> 20 deg unloaded, all at the 1.5 m/s target,
# each condition started from the previous condition's best vector.
#
#   examples/reproduce.sh [load|incline|all]      (make reproduce runs "all")
#
# Environment (all optional):
#   OPTIMIZE   the optimiser binary             (build/optimize)
#   OUT        where runs and results go        (build/reproduce)
#   START      parameter file of the level gait (none: the shipped default)
#   LOAD_START, INCLINE_START  start files of the first condition of each
#              chain, if not START (to continue from an earlier run's best)
#   POP        population size                  (16)
#   SIGMA      --sigma-rel of each condition     (0.03)
#   PATIENCE   stop rule: generations without a relative improvement of
#              PTOL of the best                 (60, PTOL 1e-4)
#   GENS       hard cap of generations per condition (250)
#   SEARCH_ENV integrator settings of the search ("--env integrator=rkc
#              --env rtol=1e-4": RKC, 4x fewer derivative calls than DOPRI5
#              at the same accuracy; docs/performance.md)
#   BAND       --speed-band of the search: walkers outside it rank behind
#              those inside (1.45:1.55, the paper's band; "" = off)
#   EXTRA      more optimiser options
#
# Resumable: a condition that finished has OUT/NAME.done and is skipped; one
# that was interrupted has OUT/NAME.ckpt and is resumed bit for bit. "all"
# runs the two chains at once, one thread each, so they use one core each.
# Per condition: OUT/NAME.txt (best vector), NAME.csv (log), NAME.out
# (terminal output), NAME.time (wall time).

set -eu

OPTIMIZE=${OPTIMIZE:-build/optimize}
OUT=${OUT:-build/reproduce}
START=${START:-}
POP=${POP:-16}
SIGMA=${SIGMA:-0.03}
PATIENCE=${PATIENCE:-60}
PTOL=${PTOL:-1e-4}
GENS=${GENS:-250}
EXTRA=${EXTRA:-}
SEARCH_ENV=${SEARCH_ENV:---env integrator=rkc --env rtol=1e-4}
BAND=${BAND-1.45:1.55}
band=""
[ -n "$BAND" ] && band="--speed-band $BAND"

mkdir -p "$OUT"

# run_condition NAME PREVIOUS SEED OPTIONS...
run_condition() {
    name=$1 prev=$2 seed=$3
    shift 3
    if [ -f "$OUT/$name.done" ]; then
        echo "[$name] done already ($OUT/$name.done)"
        return 0
    fi
    t0=$(date +%s)
    if [ -f "$OUT/$name.ckpt" ]; then
        echo "[$name] resuming $OUT/$name.ckpt"
        # shellcheck disable=SC2086
        "$OPTIMIZE" --resume "$OUT/$name.ckpt" --threads 1 --gens "$GENS" \
            --patience "$PATIENCE" --patience-tol "$PTOL" $band >>"$OUT/$name.out" 2>&1 &
    else
        if [ -n "$prev" ]; then
            from="--start $OUT/$prev.txt"
        elif [ -n "$first" ]; then
            from="--start $first"
        elif [ -n "$START" ]; then
            from="--start $START"
        else
            from="--from default"
        fi
        echo "[$name] starting from ${prev:-the level gait}"
        # shellcheck disable=SC2086
        "$OPTIMIZE" $from "$@" --pop "$POP" --sigma-rel "$SIGMA" --seed "$seed" --threads 1 \
            --gens "$GENS" --patience "$PATIENCE" --patience-tol "$PTOL" $band $SEARCH_ENV $EXTRA \
            --out "$OUT/$name.txt" --checkpoint "$OUT/$name.ckpt" --log "$OUT/$name.csv" \
            >"$OUT/$name.out" 2>&1 &
    fi
    pid=$!
    # progress: the optimiser's latest generation line, every 30 s
    while kill -0 "$pid" 2>/dev/null; do
        sleep 30
        line=$(grep '^gen ' "$OUT/$name.out" | tail -n 1 | cut -c1-110)
        gen=$(echo "$line" | awk '{print $2}')
        el=$(echo "$line" | sed -n 's/.* \([0-9.]*\) s  |.*/\1/p')
        eta=""
        if [ -n "$gen" ] && [ -n "$el" ] && [ "$gen" -gt 0 ] 2>/dev/null; then
            eta=$(awk -v g="$gen" -v e="$el" -v G="$GENS" 'BEGIN { printf "ETA <= %.0f min", (G - g) * e / g / 60 }')
        fi
        echo "[$name] $line $eta"
    done
    wait "$pid" || { echo "[$name] optimiser failed; see $OUT/$name.out"; return 1; }
    t1=$(date +%s)
    echo "$((t1 - t0))" >>"$OUT/$name.time"
    grep '^stop:' "$OUT/$name.out" | tail -n 1 | sed "s/^/[$name] /"
    touch "$OUT/$name.done"
}

chain_load() {
    first=${LOAD_START:-}
    run_condition load8 "" 801 --load 8
    run_condition load16 load8 1601 --load 16
    run_condition load24 load16 2401 --load 24
    run_condition load32 load24 3201 --load 32
}

chain_incline() {
    first=${INCLINE_START:-}
    run_condition incline5 "" 501 --incline 5
    run_condition incline10 incline5 1001 --incline 10
    run_condition incline15 incline10 1501 --incline 15
    run_condition incline20 incline15 2001 --incline 20
}

case "${1:-all}" in
load) chain_load ;;
incline) chain_incline ;;
all)
    chain_load &
    p1=$!
    chain_incline &
    p2=$!
    s=0
    wait "$p1" || s=1
    wait "$p2" || s=1
    exit "$s"
    ;;
*) echo "usage: $0 [load|incline|all]" >&2; exit 2 ;;
esac

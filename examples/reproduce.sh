#!/bin/sh
# reproduce.sh - re-runs the paper's experiment chains (Dorn et al. 2015) with
# the CMA-ES example: loads 0 -> 8 -> 16 -> 24 -> 32 kg on the level and
# inclines 0 -> 5 -> 10 -> 15 -> 20 deg unloaded, all at the 1.5 m/s target,
# each condition started from the previous condition's best vector.
#
#   examples/reproduce.sh [load|incline|all]      (make reproduce runs "all")
#   examples/reproduce.sh [decline|speed|beyond]  beyond the paper: downhill
#              (-5, -10 deg, chained from the level gait) and the level gait
#              at other target speeds (each from the level gait, searched in
#              its own band, target +/- 0.05 m/s); "beyond" runs both
#
# Environment (all optional):
#   OPTIMIZE   the optimiser binary             (build/optimize)
#   OUT        where runs and results go        (build/reproduce)
#   START      parameter file of the level gait the chains start from
#              (docs/runs/level/root.txt: the level gait the published
#              chains started from, the default before the issue-14 search;
#              START= empty: the shipped default, gait_params_default)
#   LOAD_START, INCLINE_START  start files of the first condition of each
#              chain, if not START (to continue from an earlier run's best)
#   POP        population size                  (16)
#   SIGMA      --sigma-rel of each condition     (0.03)
#   PATIENCE   stop rule: generations without a relative improvement of
#              PTOL of the best                 (60, PTOL 1e-4)
#   GENS       hard cap of generations per condition (250)
#   POLISH_GENS  cap of the DOPRI5 polish, if one is needed (60)
#   SEARCH_ENV integrator settings of the search ("--env integrator=rkc
#              --env rtol=1e-4": RKC, 4x fewer derivative calls than DOPRI5
#              at the same accuracy; docs/performance.md)
#   BAND       --speed-band of the search: walkers outside it rank behind
#              those inside (1.45:1.55, the paper's band; "" = off)
#   EXTRA      more optimiser options
#   INCLINES   the incline chain's stages, deg (default: the paper's 5 10
#              15 20 with the intermediate stages that the search needed,
#              "5 7.5 8.75 10 12.5 13.75 15 16.25 17.5 18.75 20": from 5 deg
#              a 10 deg search found only a 1 m/s gait; docs/experiments.md)
#   LOADS      the load chain's stages, kg ("8 16 24 32")
#   DECLINES   the downhill chain's stages, deg down ("5 10")
#   SPEEDS     the target speeds, m/s ("1.2 0.85 1.96": Bovi 2011's slow,
#              very slow and fast tasks, shared/data/README.md)
#
# Each condition's search runs under RKC (fast); its best vector is then
# verified under gait_eval's default integrator (DOPRI5, rtol 1e-5). If it
# falls there or leaves the speed band, a short DOPRI5 polish (sigma-rel
# 0.01, at most POLISH_GENS generations, patience 20) from it finds a nearby
# vector that walks under both; NAME.txt is then that vector and the search's
# own best is kept as NAME.search.txt.
#
# Resumable: a condition that finished has OUT/NAME.done and is skipped; one
# that was interrupted has OUT/NAME.ckpt and is resumed bit for bit. "all"
# runs the two chains at once, one thread each, so they use one core each.
# Per condition: OUT/NAME.txt (best vector), NAME.csv (log), NAME.out
# (terminal output), NAME.time (wall time).

set -eu

OPTIMIZE=${OPTIMIZE:-build/optimize}
OUT=${OUT:-build/reproduce}
START=${START-docs/runs/level/root.txt}
POP=${POP:-16}
SIGMA=${SIGMA:-0.03}
PATIENCE=${PATIENCE:-60}
PTOL=${PTOL:-1e-4}
GENS=${GENS:-250}
POLISH_GENS=${POLISH_GENS:-60}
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
        echo "[$name] starting: ${from#--}"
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
    verify_polish "$name" "$seed" "$@" || return 1
    t1=$(date +%s)
    echo "$((t1 - t0))" >>"$OUT/$name.time"
    grep '^stop:' "$OUT/$name.out" | tail -n 1 | sed "s/^/[$name] /"
    touch "$OUT/$name.done"
}

# verify NAME OPTIONS...: prints "ok" if NAME.txt walks 10 s in the band
# under gait_eval's default integrator, else "fail"
verify() {
    vname=$1
    shift
    # shellcheck disable=SC2086
    line=$("$OPTIMIZE" --start "$OUT/$vname.txt" "$@" --gens 0 --threads 1 2>/dev/null | grep '^gen    0')
    echo "$line" | awk -v band="${band#--speed-band }" '{
        for (i = 1; i <= NF; i++) { if ($i == "j_fail") f = $(i + 1); if ($i == "speed") v = $(i + 1) }
        split(band, b, ":"); lo = b[1] + 0; hi = b[2] + 0
        ok = (f == 0) && (band == "" || (v >= lo && v <= hi))
        print (ok ? "ok" : "fail"), "j_fail", f, "speed", v }'
}

verify_polish() {
    pname=$1 pseed=$2
    shift 2
    v=$(verify "$pname" "$@")
    echo "[$pname] under DOPRI5 rtol 1e-5: $v"
    case "$v" in ok*) return 0 ;; esac
    # the search's best (unless a polish of it is being resumed)
    [ -f "$OUT/$pname.polish.ckpt" ] || cp "$OUT/$pname.txt" "$OUT/$pname.search.txt"
    if [ -f "$OUT/$pname.polish.ckpt" ]; then
        "$OPTIMIZE" --resume "$OUT/$pname.polish.ckpt" --threads 1 --gens "$POLISH_GENS" --patience 20 \
            $band >>"$OUT/$pname.polish.out" 2>&1
    else
        # shellcheck disable=SC2086
        "$OPTIMIZE" --start "$OUT/$pname.search.txt" "$@" --pop "$POP" --sigma-rel 0.01 \
            --seed "$((pseed + 7))" --threads 1 --gens "$POLISH_GENS" --patience 20 $band $EXTRA \
            --out "$OUT/$pname.polish.txt" --checkpoint "$OUT/$pname.polish.ckpt" \
            --log "$OUT/$pname.polish.csv" >"$OUT/$pname.polish.out" 2>&1
    fi
    grep '^stop:' "$OUT/$pname.polish.out" | tail -n 1 | sed "s/^/[$pname] polish: /"
    cp "$OUT/$pname.polish.txt" "$OUT/$pname.txt"
    v=$(verify "$pname" "$@")
    echo "[$pname] after the polish, under DOPRI5 rtol 1e-5: $v"
    case "$v" in ok*) return 0 ;; esac
    echo "[$pname] does not walk under DOPRI5 in the band; the chain goes on from it"
    return 0
}

# chain KIND OPTION SIGN SEEDOFF STAGES...: each stage from the previous
# one's best; stage X is named KIND X, runs with OPTION SIGN X, and has the
# seed 100 X + SEEDOFF (as the published chains: 801, 501, ...; downhill 502)
chain() {
    kind=$1 opt=$2 sign=$3 seedoff=$4
    shift 4
    prevname=""
    for x in "$@"; do
        seed=$(awk -v x="$x" -v o="$seedoff" 'BEGIN { printf "%d", 100 * x + o }')
        run_condition "$kind$x" "$prevname" "$seed" "$opt" "$sign$x" || return 1
        prevname=$kind$x
    done
}

chain_load() {
    first=${LOAD_START:-}
    # shellcheck disable=SC2086
    chain load --load "" 1 ${LOADS:-8 16 24 32}
}

chain_incline() {
    first=${INCLINE_START:-}
    # shellcheck disable=SC2086
    chain incline --incline "" 1 ${INCLINES:-5 7.5 8.75 10 12.5 13.75 15 16.25 17.5 18.75 20}
}

# Downhill, from the level gait: decline X runs at --incline -X.
chain_decline() {
    first=""
    # shellcheck disable=SC2086
    chain decline --incline - 2 ${DECLINES:-5 10}
}

# Each speed from the level gait, in its own band (v - 0.05, v + 0.05).
chain_speed() {
    first=""
    saved_band=$band
    for v in ${SPEEDS:-1.2 0.85 1.96}; do
        seed=$(awk -v x="$v" 'BEGIN { printf "%d", 100 * x + 3 }')
        [ -n "$BAND" ] && band="--speed-band $(awk -v x="$v" 'BEGIN { printf "%.2f:%.2f", x - 0.05, x + 0.05 }')"
        run_condition "speed$v" "" "$seed" --speed "$v" || { band=$saved_band; return 1; }
    done
    band=$saved_band
}

# both A B: runs the functions A and B at once (one core each); fails if
# either does
both() {
    "$1" &
    p1=$!
    "$2" &
    p2=$!
    s=0
    wait "$p1" || s=1
    wait "$p2" || s=1
    return "$s"
}

case "${1:-all}" in
load) chain_load ;;
incline) chain_incline ;;
decline) chain_decline ;;
speed) chain_speed ;;
beyond) both chain_decline chain_speed ;;
all) both chain_load chain_incline ;;
*) echo "usage: $0 [load|incline|all|decline|speed|beyond]" >&2; exit 2 ;;
esac

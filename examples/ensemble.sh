#!/bin/sh
# ensemble.sh - independent searches of one recipe, one per seed (issue 29,
# docs/ensemble.md): the ensemble runner.
#
#   sh examples/ensemble.sh [-j JOBS] [-o OPTIMIZE] DIR NAME SEEDS -- OPTIMIZE-OPTIONS...
#
# runs `optimize OPTIMIZE-OPTIONS --seed S` for every seed S of SEEDS (a
# comma-separated list, or FIRST-LAST), JOBS at a time (default 2; each
# search on one thread, so a search's bits do not depend on JOBS), each
# writing DIR/NAME_sS.txt (best vector), .csv (log), .ckpt (checkpoint),
# .verified.txt (the best that walks --verify-horizon under the three
# settings, if the recipe has --verify-horizon) and .out (its output,
# appended). Resumable: a seed whose checkpoint exists is resumed from it
# (its search options come from the checkpoint; give --gens N again among
# the options to raise the budget), one that has stopped is resumed, sees
# its stop rule and stops again at once. Run it again after an interrupt.
# The options are written to DIR/NAME.recipe once (a later run with other
# options is refused), the seeds and wall times to DIR/NAME.runs.
#
# The table of the searches: sh examples/ensemble_table.sh (make ensemble).
set -eu

jobs=2
opt=${OPTIMIZE:-build/optimize}
while [ $# -gt 0 ]; do
    case $1 in
    -j) jobs=$2; shift 2 ;;
    -o) opt=$2; shift 2 ;;
    *) break ;;
    esac
done
if [ $# -lt 4 ] || [ "$4" != "--" ]; then
    echo "usage: ensemble.sh [-j JOBS] [-o OPTIMIZE] DIR NAME SEEDS -- OPTIMIZE-OPTIONS..." >&2
    exit 2
fi
dir=$1 name=$2 seeds=$3
shift 4
case $jobs in ''|*[!0-9]*|0) echo "ensemble.sh: bad -j '$jobs'" >&2; exit 2 ;; esac
[ -x "$opt" ] || { echo "ensemble.sh: no optimizer at '$opt' (make, or -o PATH)" >&2; exit 2; }
case $name in ''|*/*|*' '*) echo "ensemble.sh: bad NAME '$name'" >&2; exit 2 ;; esac
mkdir -p "$dir" || { echo "ensemble.sh: cannot create '$dir'" >&2; exit 3; }

# the seeds: a list or a range
case $seeds in
*-*) first=${seeds%-*} last=${seeds#*-}
     case $first$last in ''|*[!0-9]*) echo "ensemble.sh: bad SEEDS '$seeds'" >&2; exit 2 ;; esac
     seeds=$(seq "$first" "$last" | tr '\n' ' ') ;;
*) seeds=$(echo "$seeds" | tr ',' ' ')
   for s in $seeds; do
       case $s in *[!0-9]*) echo "ensemble.sh: bad seed '$s'" >&2; exit 2 ;; esac
   done ;;
esac

# one recipe per NAME: the options, as given
recipe="$dir/$name.recipe"
now="$*"
if [ -f "$recipe" ]; then
    if [ "$(cat "$recipe")" != "$now" ]; then
        echo "ensemble.sh: $recipe has other options:" >&2
        cat "$recipe" >&2
        echo "(a new recipe needs a new NAME)" >&2
        exit 2
    fi
else
    printf '%s\n' "$now" > "$recipe"
fi
verify=""
case " $now " in *" --verify-horizon "*) verify=1 ;; esac

# one search: start or resume, log its wall time
run_one() {
    s=$1
    shift
    base="$dir/${name}_s$s"
    t0=$(date +%s)
    if [ -f "$base.ckpt" ]; then
        how=resume
        # the --gens of the recipe is given again so that a raised budget applies
        gens=$(printf '%s\n' "$now" | sed -n 's/.*--gens \([0-9][0-9]*\).*/\1/p')
        "$opt" --resume "$base.ckpt" --threads 1 ${gens:+--gens "$gens"} >> "$base.out" 2>&1 || rc=$?
    else
        how=start
        # shellcheck disable=SC2086
        "$opt" "$@" --seed "$s" --threads 1 --out "$base.txt" --log "$base.csv" \
            --checkpoint "$base.ckpt" ${verify:+--verify "$base.verified.txt"} > "$base.out" 2>&1 || rc=$?
    fi
    t1=$(date +%s)
    printf '%s\t%s\t%s\t%d\t%s\n' "$s" "$how" "$(date -u +%Y-%m-%dT%H:%M:%SZ)" $((t1 - t0)) "${rc:-0}" \
        >> "$dir/$name.runs"
}

# JOBS at a time: a simple slot pool (POSIX sh: wait for the oldest)
pids=""
n=0
for s in $seeds; do
    rc=""
    run_one "$s" "$@" &
    pids="$pids $!"
    n=$((n + 1))
    if [ "$n" -ge "$jobs" ]; then
        oldest=${pids# }; oldest=${oldest%% *}
        wait "$oldest" || true
        pids=${pids#* "$oldest"}
        n=$((n - 1))
    fi
done
wait
echo "ensemble.sh: $name: seeds $seeds done (rows in $dir/$name.runs; the table: make ensemble)"

#!/bin/sh
# bench_search.sh - time to solution (issue 33; make bench): a fixed short
# level search, seeded, with and without early rejection, each run R times
# (default 3); prints the median wall and CPU time of each, the simulated
# seconds and derivative calls the search spent, and the derivative calls
# per simulated second on the search path (RKC at rtol 1e-4, the recipe of
# docs/runs/ensemble/run_level.sh with --horizon 30).
#
#   sh examples/bench_search.sh BUILD_DIR [GENERATIONS [REPEATS]]
set -eu
build=${1:-build}
gens=${2:-6}
reps=${3:-3}
opt="$build/optimize"
[ -x "$opt" ] || { echo "bench_search: no $opt (make first)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
recipe="--from default --sigma-rel 0.02 --pop 16 --gens $gens --seed 1 --env integrator=rkc --env rtol=1e-4
        --speed-band 1.45:1.55 --horizon 30 --threads 2"

median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

one() { # one LABEL EXTRA-OPTION: R runs, the medians
    label=$1 extra=$2
    : > "$tmp/$label.t"
    i=0
    while [ "$i" -lt "$reps" ]; do
        # shellcheck disable=SC2086
        /usr/bin/env time -f '%e %U %S' -o "$tmp/time" "$opt" $recipe $extra --out "$tmp/$label.txt" \
            > "$tmp/$label.out" 2>&1
        awk '{ printf "%s %.2f\n", $1, $2 + $3 }' "$tmp/time" >> "$tmp/$label.t"
        i=$((i + 1))
    done
    wall=$(cut -d' ' -f1 "$tmp/$label.t" | median)
    cpu=$(cut -d' ' -f2 "$tmp/$label.t" | median)
    line=$(grep '^simulated:' "$tmp/$label.out")
    sim=$(echo "$line" | sed -n 's/^simulated: \([0-9.]*\) s in \([0-9]*\) derivative calls.*/\1/p')
    calls=$(echo "$line" | sed -n 's/^simulated: \([0-9.]*\) s in \([0-9]*\) derivative calls.*/\2/p')
    best=$(sed -n 's/^final best objective \([0-9.e+-]*\).*/\1/p' "$tmp/$label.out")
    printf '%-22s %7.2f s wall %7.2f s CPU (median of %d)  %8.1f s simulated  %10s derivative calls (%.0f per s)  best R %s\n' \
        "$label" "$wall" "$cpu" "$reps" "$sim" "$calls" "$(awk -v c="$calls" -v s="$sim" 'BEGIN { print c / s }')" "$best"
    echo "$wall $cpu $calls" > "$tmp/$label.sum"
}

echo "time to solution: a level search from the default, $gens generations of 16, seed 1, 2 threads,"
echo "RKC rtol 1e-4, --horizon 30, --speed-band 1.45:1.55 (examples/bench_search.sh)"
one "early rejection" ""
one "no rejection" "--no-reject"
read -r w1 c1 k1 < "$tmp/early rejection.sum"
read -r w0 c0 k0 < "$tmp/no rejection.sum"
awk -v w1="$w1" -v w0="$w0" -v c1="$c1" -v c0="$c0" -v k1="$k1" -v k0="$k0" 'BEGIN {
    printf "early rejection: %.2fx less wall time, %.2fx less CPU, %.2fx fewer derivative calls\n", w0 / w1, c0 / c1, k0 / k1 }'
if cmp -s "$tmp/early rejection.txt" "$tmp/no rejection.txt"; then
    echo "the same best vector with and without (bit for bit)"
else
    echo "the best vectors differ (the active update saw stopped candidates; docs/optimize.md)"
fi

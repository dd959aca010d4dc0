#!/bin/sh
# check_robust.sh BUILD - optimize --robust (docs/optimize.md, "Robust
# gaits"), recomputed independently: the start objective of a robust search
# from the default is the mean of gait eval's objectives over the scenarios
# the search prints (rough ground and steps by --terrain, pushes by --push,
# the F_max scale by a model file of the scaled F_max), to the 10 digits it
# prints; a robust search gives the same bits on 1 and 2 threads and across a
# resume; bad sizes and --robust with --track are refused.
suite=check_robust
. "$(dirname "$0")/cli_harness.sh" # build, tmp, the counters; finish
ok() { passes=$((passes + 1)); }
bad() { fails=$((fails + 1)); echo "FAIL $suite: $1"; }

"$build/optimize" --robust 8 --from default --gens 0 --threads 1 > "$tmp/o.txt" 2>&1 || { bad "optimize --robust 8"; exit 1; }
got=$(sed -n 's/^gen    0  start objective \([0-9.e+-]*\) .*/\1/p' "$tmp/o.txt")
[ "$(grep -c '^  robust scenario' "$tmp/o.txt")" -ge 8 ] || bad "the scenarios are not printed"
"$build/gait" model --show | tail -n +2 | grep '\.fmax ' > "$tmp/fmax.txt"
: > "$tmp/r.txt"
# the first 8 scenario lines (the start's)
grep '^  robust scenario' "$tmp/o.txt" | head -n 8 > "$tmp/sc.txt"
while read -r _ _ k rest; do
    case $rest in
    *rough:*) opt="--terrain $(echo "$rest" | sed 's/.*\(rough:[^ ]*\).*/\1/')" ;;
    *step:*) opt="--terrain $(echo "$rest" | sed 's/.*\(step:[^ ]*\).*/\1/')" ;;
    *push\ *) opt="--push $(echo "$rest" | sed 's/.*push \([^ ]*\).*/\1/')" ;;
    *F_max\ x*)
        f=$(echo "$rest" | sed 's/.*F_max x \([^ ]*\).*/\1/')
        awk -v f="$f" '{ printf "%s %.17g\n", $1, $2 * f }' "$tmp/fmax.txt" > "$tmp/m$k.txt"
        opt="--model $tmp/m$k.txt" ;;
    *) opt="" ;;
    esac
    # shellcheck disable=SC2086
    "$build/gait" eval $opt > "$tmp/e.txt" 2>&1
    sed -n 's/^objective *\([^ ]*\) .*/\1/p' "$tmp/e.txt" >> "$tmp/r.txt"
done < "$tmp/sc.txt"
[ "$(wc -l < "$tmp/r.txt")" -eq 8 ] || bad "gait eval gave $(wc -l < "$tmp/r.txt") of 8 objectives"
want=$(awk '{ s += $1 } END { printf "%.10g\n", s / NR }' "$tmp/r.txt")
if [ -n "$got" ] && [ "$got" = "$want" ]; then ok; else bad "start objective $got, the scenarios' mean $want"; fi
# a disturbance that changes nothing is no test: at least one scenario differs from the plane's
if [ "$(sort -u "$tmp/r.txt" | wc -l)" -ge 2 ]; then ok; else bad "every scenario scored as the plane"; fi

# the same bits on 1 and 2 threads, and resumed
A="--robust 3 --from default --pop 4 --duration 3 --env integrator=rkc --env rtol=1e-4 --seed 5"
# shellcheck disable=SC2086
"$build/optimize" $A --gens 3 --threads 1 --log "$tmp/l1.csv" > /dev/null 2>&1 || bad "search on 1 thread"
# shellcheck disable=SC2086
"$build/optimize" $A --gens 3 --threads 2 --log "$tmp/l2.csv" > /dev/null 2>&1 || bad "search on 2 threads"
# shellcheck disable=SC2086
"$build/optimize" $A --gens 2 --threads 1 --checkpoint "$tmp/c.ckpt" --log "$tmp/l3.csv" > /dev/null 2>&1 || bad "search to 2"
"$build/optimize" --resume "$tmp/c.ckpt" --gens 3 > /dev/null 2>&1 || bad "resume"
# (the log's columns up to the speed: no wall times)
for l in l1 l2 l3; do cut -d, -f1-13 "$tmp/$l.csv" > "$tmp/$l.cut" 2> /dev/null; done
for l in l2 l3; do
    if [ "$(wc -l < "$tmp/l1.cut")" -eq 4 ] && cmp -s "$tmp/l1.cut" "$tmp/$l.cut"; then ok
    else bad "the search's log differs ($l)"; fi
done

# refused
for a in "--robust 1" "--robust 33" "--robust x" "--robust 4 --robust-step -1" "--robust 4 --robust-fmax 0.6" \
         "--robust 4 --track angles"; do
    # shellcheck disable=SC2086
    if "$build/optimize" $a --gens 1 > "$tmp/x.txt" 2>&1; then bad "accepted: $a"; else ok; fi
done

finish

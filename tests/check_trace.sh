#!/bin/sh
# check_trace.sh - optimize --trace (issue 30): the same search with and
# without --trace ends on the same best (the trace only records); the trace
# has an entry every --trace-every generations and one at the stop, each the
# best so far (non-increasing objective); examples/fidelity.sh reads it into
# one row per entry; a bad --trace-every is refused.
#   sh tests/check_trace.sh BUILD_DIR
set -eu
b=${1:?usage: check_trace.sh BUILD_DIR}
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
fail() { echo "check_trace: FAIL: $*" >&2; exit 1; }
args="--from default --pop 6 --gens 5 --duration 1 --seed 7 --threads 1 --sigma-rel 0.05"
# shellcheck disable=SC2086
"$b/optimize" $args > "$t/a.out" 2>&1 || fail "optimize: $(tail -n 3 "$t/a.out")"
# shellcheck disable=SC2086
"$b/optimize" $args --trace "$t/tr.txt" --trace-every 2 > "$t/b.out" 2>&1 || fail "optimize --trace"
[ "$(grep '^final best' "$t/a.out")" = "$(grep '^final best' "$t/b.out")" ] ||
    fail "--trace changed the search: $(grep '^final best' "$t/a.out") / $(grep '^final best' "$t/b.out")"
gens=$(sed -n 's/^# trace generation \([0-9]*\):.*/\1/p' "$t/tr.txt" | tr '\n' ' ')
[ "$gens" = "2 4 5 " ] || fail "trace entries at generations '$gens', expected '2 4 5 '"
sed -n 's/^# trace generation [0-9]*: best objective \([^ ]*\).*/\1/p' "$t/tr.txt" |
    awk 'NR > 1 && $1 > p { print "check_trace: FAIL: the best so far rose: " p " -> " $1; bad = 1 } { p = $1 } END { exit bad }'
last=$(sed -n 's/^final best objective \([^ ]*\).*/\1/p' "$t/b.out")
[ "$(sed -n 's/^# trace generation 5: best objective \([^ ]*\).*/\1/p' "$t/tr.txt")" = "$last" ] ||
    fail "the last entry is not the final best $last"
n=$(grep -c '^[A-Za-z]' "$t/tr.txt")
[ "$n" -eq $((3 * $(grep -c '^[A-Za-z]' docs/runs/ensemble/level_v2_cont_s2904.verified.txt))) ] ||
    fail "the trace does not hold three whole vectors ($n lines)"
sh examples/fidelity.sh "$b" "$t/f.md" "$t/f.svg" s7="$t/tr.txt" || fail "fidelity.sh"
[ "$(grep -c '^| [0-9]' "$t/f.md")" -eq 3 ] || fail "fidelity.sh: expected 3 rows"
grep -q '<polyline' "$t/f.svg" || fail "fidelity.sh: no line in the figure"
if "$b/optimize" $args --trace "$t/x.txt" --trace-every 0 > "$t/c.out" 2>&1; then fail "--trace-every 0 accepted"; fi
grep -q "bad --trace-every" "$t/c.out" || fail "no reason for --trace-every 0"
echo "check_trace: the trace records the search without changing it; fidelity.sh reads it"

#!/bin/sh
# check_robustness_table.sh - examples/robustness_table.sh (make robustness,
# docs/robustness.md; issue 32) on one preset, short: the page's row against
# gait robustness --json of the same gait and options, run here and parsed
# here (sed, not the generator's awk); the flat metabolic row against gait
# eval --json; a current cache entry is used, not measured again, and gives
# the same page (also with --cached, which measures nothing); a stale entry
# (its key changed) is refused by --cached and measured again by a normal
# run, to the same page.
#
#   sh tests/check_robustness_table.sh BUILD_DIR
set -eu
build=${1:?usage: check_robustness_table.sh BUILD_DIR}
gait=$build/gait
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "check_robustness_table: FAIL: $*" >&2; exit 1; }
OPTS="--quick --past 3 --rough-walk 4"
gen() { sh examples/robustness_table.sh --quick --options '--past 3 --rough-walk 4' --presets level "$@"; }

gen "$build" "$T/cache" "$T/page.md" 2> "$T/gen1.err" || { cat "$T/gen1.err" >&2; fail "the generator failed"; }
grep -q '^robustness_table: level: measuring' "$T/gen1.err" || fail "level was not measured into an empty cache"
[ -f "$T/cache/level.json" ] || fail "no cache entry $T/cache/level.json"

# the same measure, run and parsed here
# shellcheck disable=SC2086
"$gait" robustness --json $OPTS --preset level > "$T/rb.json" || fail "gait robustness failed"
rb=$(tr -d '\n' < "$T/rb.json")
num() { printf '%s\n' "$rb" | sed -n "s/.*\"$1\": \([-0-9.e+]*\).*/\1/p"; }
bound() { printf '%s\n' "$rb" | sed -n "s/.*\"$1\": {\"walked\": \([-0-9.e+]*\), \"failed\": \([-0-9.e+]*\).*/\\$2/p"; }
leg() { printf '%s\n' "$rb" | sed -n 's/.*"edge_leg": \["\([a-z]*\)", "\([a-z]*\)"\].*/\'"$1"'/p' | cut -c1 | tr rl RL; }
sc() { awk -v x="$1" -v s="$2" 'BEGIN { printf "%.4g", s * x }'; }
[ "$(printf '%s\n' "$rb" | sed -n 's/.*"ok": \([a-z]*\).*/\1/p')" = true ] || fail "the level run fell"
runs=$(printf '%s\n' "$rb" | sed -n 's/.*"runs": \([0-9]*\), "wall_s".*/\1/p')
L0=$(leg 1) L1=$(leg 2)
row="| level | 0 deg, 0 kg | $(sc "$(bound step_down_0 1)" 100) $L0 / $(sc "$(bound step_down_1 1)" 100) $L1 | $(sc "$(bound step_up_0 1)" 100) $L0 / $(sc "$(bound step_up_1 1)" 100) $L1 | $(sc "$(num rough_min)" 1000) / $(sc "$(num rough_median)" 1000) | $(sc "$(bound fmax_weaker 1)" 100) / $(sc "$(bound fmax_stronger 1)" 100) | not measured | not measured | $runs |"
grep -qxF "$row" "$T/page.md" || { echo "expected: $row" >&2; grep '^| level |' "$T/page.md" >&2; fail "the page's row is not gait robustness --json's"; }
# the bracket's failed ends too
printf '%s\n' "$rb" | grep -q '"edge": \[' || fail "no edges in gait robustness --json"
e0=$(printf '%s\n' "$rb" | sed -n 's/.*"edge": \[\([-0-9.e+]*\), \([-0-9.e+]*\)\].*/\1/p')
e1=$(printf '%s\n' "$rb" | sed -n 's/.*"edge": \[\([-0-9.e+]*\), \([-0-9.e+]*\)\].*/\2/p')
row2="| level | $(awk -v a="$e0" -v b="$e1" -v l="$L0" -v m="$L1" 'BEGIN { printf "%.3f %s, %.3f %s", a, l, b, m }') | $(sc "$(bound step_down_0 1)" 100) ($(sc "$(bound step_down_0 2)" 100)) / $(sc "$(bound step_down_1 1)" 100) ($(sc "$(bound step_down_1 2)" 100)) |"
grep -qF "$row2" "$T/page.md" || { echo "expected: $row2..." >&2; fail "the page's bracket row is not gait robustness --json's"; }

# the flat metabolic row: gait eval --json for the rough runs' duration
d=$(awk -v a="$(num t_edge)" -v b="$(num rough_walk)" 'BEGIN { printf "%.17g", a + b }')
ev=$("$gait" eval --json --preset level --duration "$d" | tr -d '\n') || fail "gait eval failed"
evn() { printf '%s\n' "$ev" | sed -n "s/.*\"$1\": \([-0-9.e+]*\).*/\1/p"; }
met=$(awk -v w="$(evn strides_metabolic_w)" -v b="$(evn basal_w)" -v m="$(evn body_mass_kg)" -v s="$(evn strides_speed)" \
    'BEGIN { printf "| %.3f | %.3f | %.3f |", s, w / m, (w + b) / m }')
grep '^| level | flat | 0 | 0 | 1 of 1 |' "$T/page.md" | grep -qF "$met" ||
    { echo "expected: $met" >&2; grep '^| level | flat' "$T/page.md" >&2; fail "the flat metabolic row is not gait eval --json's"; }
grep -q '^| level | rough, 100 % of the median |' "$T/page.md" || fail "no rough metabolic row"

# a current entry: used, the same page; --cached the same
cp "$T/page.md" "$T/page1.md"
gen "$build" "$T/cache" "$T/page.md" 2> "$T/gen2.err" || { cat "$T/gen2.err" >&2; fail "the second run failed"; }
grep -q '^robustness_table: level: cached' "$T/gen2.err" || fail "a current cache entry was measured again"
! grep -q 'measuring' "$T/gen2.err" || fail "a current cache entry was measured again"
cmp "$T/page1.md" "$T/page.md" || fail "the page from the cache differs"
gen --cached "$build" "$T/cache" "$T/page_c.md" 2> "$T/gen3.err" || { cat "$T/gen3.err" >&2; fail "--cached failed on a current cache"; }
cmp "$T/page1.md" "$T/page_c.md" || fail "--cached wrote another page"

# a stale entry (its key changed): --cached refuses it, a run measures it again
key=$(sed -n '1s/^{"key": "\([0-9a-f]*\)".*/\1/p' "$T/cache/level.json")
[ ${#key} -eq 64 ] || fail "no key in the cache entry"
sed '1s/^{"key": "[0-9a-f]*"/{"key": "0000000000000000000000000000000000000000000000000000000000000000"/' \
    "$T/cache/level.json" > "$T/stale.json"
mv "$T/stale.json" "$T/cache/level.json"
st=0; gen --cached "$build" "$T/cache" "$T/page_s.md" 2> "$T/gen4.err" || st=$?
[ "$st" -eq 1 ] || fail "--cached on a stale entry: exit $st, not 1"
grep -q 'not current.*level (key changed)' "$T/gen4.err" || fail "--cached did not name the stale entry"
gen "$build" "$T/cache" "$T/page.md" 2> "$T/gen5.err" || { cat "$T/gen5.err" >&2; fail "the run over a stale entry failed"; }
grep -q '^robustness_table: level: measuring' "$T/gen5.err" || fail "a stale cache entry was not measured again"
[ "$(sed -n '1s/^{"key": "\([0-9a-f]*\)".*/\1/p' "$T/cache/level.json")" = "$key" ] || fail "the entry measured again has another key"
cmp "$T/page1.md" "$T/page.md" || fail "the page measured again differs (the runs are deterministic)"
# another option is another key
k2=$(sh examples/robustness_table.sh --quick --options '--past 4 --rough-walk 4' --presets level --cached \
    "$build" "$T/cache" "$T/page_o.md" 2>&1 || true)
printf '%s\n' "$k2" | grep -q 'level (key changed)' || fail "another option did not change the key"
echo "check_robustness_table: OK (the row, the brackets and the flat metabolic row against the tools; the cache used, a stale entry measured again)"

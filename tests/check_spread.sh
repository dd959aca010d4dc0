#!/bin/sh
# check_spread.sh - results --ensemble (issue 29): a condition's figures with
# the range over its recipe's independent searches. On a small ensemble made
# here from two committed searches: the table names both, every range holds
# the shipped value and is not empty, R's range is exactly the two gaits' R
# (from build/walk), a search of another condition's recipe is refused, and a
# condition without searches is listed as having none.
#   sh tests/check_spread.sh BUILD_DIR
set -eu
b=${1:?usage: check_spread.sh BUILD_DIR}
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
fail() { echo "check_spread: FAIL: $*" >&2; exit 1; }
e=$t/ens
mkdir -p "$e"
a=docs/runs/ensemble/level_v2_cont_s2901.verified.txt
c=docs/runs/ensemble/level_v2_cont_s2904.verified.txt
printf '%s\n' "--start x --pop 16" > "$e/lvl.recipe"
cp "$a" "$e/lvl_s1.verified.txt"
cp "$c" "$e/lvl_s2.verified.txt"
cp "$a" "$e/lvl_s2x.verified.txt"      # not a seed: ignored
D=4
"$b/results" --quiet --no-presets --duration $D --out "$t/out" --ensemble "$e" \
    "lvl:0:0:$c" "other:0:0:$a" > "$t/log" 2>&1 || fail "results: $(cat "$t/log")"
row=$(grep '^| lvl |' "$t/out/results.md" | grep '`lvl`') || fail "no spread row for lvl"
echo "$row" | grep -q '| 2 (1,2) | 2 |' || fail "lvl: expected 2 searches (1,2), both walking: $row"
grep -q 'Conditions with a single search (no spread yet): other\.' "$t/out/results.md" ||
    fail "'other' is not listed as having no searches"
# R of both gaits as walk prints it (the same run: --duration D)
for p in "$a" "$c"; do
    "$b/walk" --duration $D --params "$p" --csv "$t/w.csv" --svg "$t/w.svg" |
        awk '/^  objective/ { print $2; exit }'
done > "$t/r"
lo=$(sort -g "$t/r" | head -n 1); hi=$(sort -g "$t/r" | tail -n 1)
echo "$row" | awk -F'|' -v lo="$lo" -v hi="$hi" '
    function fail(m) { print "check_spread: FAIL: " m; bad = 1 }
    { for (k = 6; k <= 15; k++) {
          cell = $k
          if (!match(cell, /^ *[-0-9.]+ \([-0-9.]+-[-0-9.]+\) *$/)) { fail("cell " k " has no range: " cell); continue }
          split(cell, w, /[ ()]+/)
          v = w[2]; n = split(w[3], r, "-")
          if (n != 2) { fail("cell " k ": " cell); continue }
          if (v + 0 < r[1] - 1e-12 || v + 0 > r[2] + 1e-12) fail("cell " k ": value outside its range: " cell)
      }
      split($6, w, /[ ()]+/); split(w[3], r, "-")
      if (sprintf("%.4f", lo) != r[1] || sprintf("%.4f", hi) != r[2])
          fail("R range " w[3] " is not the two gaits R " lo " - " hi)
      if (r[1] == r[2]) fail("R range is empty")
    }
    END { exit bad }' || exit 1
# a run too short for an analysed stride: every figure "n/a" (it once printed
# whatever its buffers held)
"$b/results" --quiet --no-presets --duration 1 --out "$t/out1" --ensemble "$e" "lvl:0:0:$c" > "$t/log" 2>&1 ||
    fail "results --duration 1: $(cat "$t/log")"
grep '^| lvl .*`lvl`' "$t/out1/results.md" | awk -F'|' '
    { for (k = 7; k <= 15; k++) if ($k !~ /^ *n\/a *$/) { print "check_spread: FAIL: cell " k " of a run without strides: " $k; bad = 1 } n++ }
    END { exit bad || n != 1 }' || fail "the spread row of a run without strides"
# a recipe of another condition is refused with its reason
printf '%s\n' "--start x --load 8" > "$e/lvl.recipe"
if "$b/results" --quiet --no-presets --duration $D --out "$t/out2" --ensemble "$e" "lvl:0:0:$c" \
    > "$t/log" 2>&1; then fail "a recipe for load 8 kg was accepted for a level condition"; fi
grep -q "recipe .*lvl.recipe is for incline 0 deg, load 8 kg" "$t/log" || fail "no reason: $(cat "$t/log")"
printf '%s\n' "--start x --model docs/models/v1.txt" > "$e/lvl.recipe"
if "$b/results" --quiet --no-presets --duration $D --out "$t/out2" --ensemble "$e" "lvl:0:0:$c" \
    > "$t/log" 2>&1; then fail "a recipe of version 1's model was accepted for a version-2 condition"; fi
grep -q "runs another model" "$t/log" || fail "no reason: $(cat "$t/log")"
# --recipe: a condition that does not exist
if "$b/results" --quiet --no-presets --out "$t/out2" --ensemble "$e" --recipe nope=lvl "lvl:0:0:$c" \
    > "$t/log" 2>&1; then fail "--recipe of an unknown condition accepted"; fi
grep -q "no condition 'nope'" "$t/log" || fail "no reason: $(cat "$t/log")"
echo "check_spread: a condition's range over 2 searches holds its value and the searches' R; wrong recipes refused"

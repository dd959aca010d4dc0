#!/bin/sh
# What early rejection bought on the paired searches of run_reject.sh (issue
# 33): per seed, the search with rejection (level_rej) against the same
# search without (level_norej), run at the same time on the two cores. From
# each log (NAME_sS.csv: wall seconds, simulated seconds and derivative calls
# at the last generation; the per-generation best) and output (the last line's
# stopped candidates), and the verified R (fresh 120 s runs, line 1 of
# .verified.txt). "same path" is yes when both searches had the same best at
# every generation (rejection changed no selection).
#   usage: sh docs/runs/reject/table.sh [DIR]
D=${1:-docs/runs/reject}
col() { # CSV COLUMN: the named column of the last generation's row
    awk -F, -v c="$2" 'NR == 1 { for (k = 1; k <= NF; k++) i[$k] = k; next } /^#/ { next }
        { v = $i[c] } END { print v }' "$1"
}
ver() { sed -n '1s/^# gait optimize: verified objective \([^ ]*\).*/\1/p' "$1" 2>/dev/null; }
printf '| seed | generations | wall s, with / without | wall saved | simulated s, with / without | derivative calls, with / without | candidates stopped (run on) | selections not exact | same path | best R (RKC), with / without | verified R, with / without |\n'
printf '|---|---|---|---|---|---|---|---|---|---|---|\n'
for a in "$D"/level_rej_s*.csv; do
    [ -f "$a" ] || continue
    s=${a##*_s}; s=${s%.csv}
    b=$D/level_norej_s$s.csv
    [ -f "$b" ] || continue
    ga=$(col "$a" generation) gb=$(col "$b" generation)
    wa=$(col "$a" elapsed_s) wb=$(col "$b" elapsed_s)
    same=$(awk -F, 'FNR == 1 { next } /^#/ { next } FILENAME == ARGV[1] { x[$1] = $3; next }
        ($1 in x) && x[$1] != $3 { d = 1 } END { print d ? "no" : "yes" }' "$a" "$b")
    stop=$(sed -n 's/.*early rejection on: \([0-9]*\) candidates stopped in [0-9]* generations, \([0-9]*\) of them run on.*/\1 (\2)/p' \
        "$D/level_rej_s$s.out" | tail -n 1)
    inex=$(sed -n 's/.*run on for the selection, \([0-9]*\) generations with a selection that may differ.*/\1/p' \
        "$D/level_rej_s$s.out" | tail -n 1)
    [ "$ga" = "$gb" ] || ga="$ga / $gb"
    printf '| %s | %s | %.0f / %.0f | %s | %.0f / %.0f | %.4g / %.4g | %s | %s | %s | %.6g / %.6g | %.6g / %.6g |\n' \
        "$s" "$ga" "$wa" "$wb" "$(awk -v a="$wa" -v b="$wb" 'BEGIN { printf "%.1f %%", 100 * (1 - a / b) }')" \
        "$(col "$a" sim_s)" "$(col "$b" sim_s)" "$(col "$a" calls)" "$(col "$b" calls)" "${stop:-?}" \
        "${inex:-?}" "$same" "$(col "$a" best)" "$(col "$b" best)" \
        "$(ver "$D/level_rej_s$s.verified.txt")" "$(ver "$D/level_norej_s$s.verified.txt")"
done

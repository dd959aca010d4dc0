#!/bin/sh
# The best R (the search's key: RKC at rtol 1e-4, the 10 s objective of a
# walker of 30 s) reached after 10, 20 and 40 minutes of wall time and at the
# end, per search of run_reject.sh, from each log's best and elapsed_s
# columns; and the verified R (fresh 120 s runs, line 1 of .verified.txt).
D=${1:-docs/runs/reject}
printf '| search | best R at 10 min | at 20 min | at 40 min | end (gens, wall s) | verified R |\n|---|---|---|---|---|---|\n'
for f in "$D"/level_rej_s*.csv "$D"/level_norej_s*.csv; do
    [ -f "$f" ] || continue
    n=${f##*/}; n=${n%.csv}
    v=$(sed -n '1s/^# gait optimize: verified objective \([^ ]*\).*/\1/p' "$D/$n.verified.txt" 2>/dev/null)
    awk -F, -v n="$n" -v v="${v:--}" '
        NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
        /^#/ { next }
        { t = $c["elapsed_s"]; b = $c["best"]; g = $c["generation"]
          if (t <= 600) a = b; if (t <= 1200) a2 = b; if (t <= 2400) a4 = b; last = b; lt = t; lg = g }
        END { printf "| %s | %s | %s | %s | %.6g (%d, %.0f) | %s |\n", n, a == "" ? "-" : sprintf("%.6g", a),
              a2 == "" ? "-" : sprintf("%.6g", a2), a4 == "" ? "-" : sprintf("%.6g", a4), last, lg, lt, v }' "$f"
done

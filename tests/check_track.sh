#!/bin/sh
# check_track.sh BUILD - optimize --track (docs/optimize.md, "Tracking"),
# recomputed independently: the start objective of a tracking search from
# the default is the mean over hip, knee and ankle and the 101 points of
# ((walk's mean - Bovi's mean) / max(Bovi's SD, SD mean / 4))^2, from the
# columns of walk's CSV (the simulated means and the Bovi 2011 band it
# draws), plus 50 J_vel of gait eval (the default walks: J_fail = 0), to 6
# digits; with --track all the moments and both GRF components enter too.
# A tracking search gives the same bits on 1 and 2 threads.
set -u
build=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
passes=0
ok() { passes=$((passes + 1)); }
bad() { fails=$((fails + 1)); echo "FAIL check_track: $1"; }

"$build/walk" --duration 6 --csv "$tmp/c.csv" --svg "$tmp/c.svg" --quiet || { bad "walk"; exit 1; }
jvel=$("$build/gait" eval --duration 6 --json | sed -n 's/.*"j_vel": \([^,]*\),.*/\1/p')
for mode in angles all; do
    want=$(awk -F, -v mode="$mode" -v jvel="$jvel" '
        NR == 1 { for (k = 1; k <= NF; k++) c[$k] = k; next }
        { for (v = 1; v <= nv; v++) { sim[v, NR] = $c[s[v] "_mean"]; m[v, NR] = $c["bovi_" b[v] "_mean"];
                                      sd[v, NR] = $c["bovi_" b[v] "_sd"]; sdsum[v] += sd[v, NR] } n = NR }
        BEGIN {
            s[1] = "hip_flex_deg"; b[1] = "hip_flex_deg"; s[2] = "knee_flex_deg"; b[2] = "knee_flex_deg"
            s[3] = "ankle_dorsi_deg"; b[3] = "ankle_dorsi_plus20_deg"
            s[4] = b[4] = "hip_ext_moment_Nm_per_kg"; s[5] = b[5] = "knee_ext_moment_Nm_per_kg"
            s[6] = b[6] = "ankle_plantar_moment_Nm_per_kg"; s[7] = b[7] = "grf_v_bw"; s[8] = b[8] = "grf_ap_bw"
            nv = mode == "all" ? 8 : 3 }
        END { for (v = 1; v <= nv; v++) { f = 0.25 * sdsum[v] / (n - 1)
                  for (i = 2; i <= n; i++) { d = sd[v, i] < f ? f : sd[v, i]; e = (sim[v, i] - m[v, i]) / d; t += e * e } }
              printf "%.6g\n", t / (nv * (n - 1)) + 50 * jvel }' "$tmp/c.csv")
    got=$("$build/optimize" --track "$mode" --from default --duration 6 --gens 1 --pop 4 --threads 1 |
          sed -n 's/^gen    0  start objective \([0-9.e+-]*\) .*/\1/p')
    same=$(awk -v a="$want" -v b="$got" 'BEGIN { d = a - b; if (d < 0) d = -d; print (b != "" && d <= 2e-5 * a) ? 1 : 0 }')
    if [ "$same" = 1 ]; then ok; else bad "--track $mode: start objective $got, recomputed $want"; fi
done

# the same bits on 1 and 2 threads
for t in 1 2; do
    "$build/optimize" --track angles --from default --duration 3 --gens 2 --pop 6 --threads $t \
        --out "$tmp/t$t.txt" > /dev/null || bad "--track search on $t threads"
done
if cmp -s "$tmp/t1.txt" "$tmp/t2.txt"; then ok; else bad "--track: 1 and 2 threads differ"; fi
# refused with what verifies walking
if "$build/optimize" --track angles --horizon 30 > /dev/null 2>&1; then bad "--track with --horizon accepted"; else ok; fi

echo "check_track: $passes passed, $fails failed"
[ "$fails" -eq 0 ]

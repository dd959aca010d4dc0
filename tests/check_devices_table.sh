#!/bin/sh
# check_devices_table.sh BUILD - the device protocol's table (issue 31;
# examples/devices_table.sh, make devices) and its runner
# (docs/runs/devices/run_devices.sh):
#   - on no runs, every row of the page says "not run yet";
#   - a tiny real run set: the runner's control and phase parts with the smoke
#     budget (TINY=1, two seeds) into a scratch directory, plus two fake seeds
#     made from a real one (its vector, its model with a phase profile set: one
#     that walks, one that falls); the page's rows are recomputed here from
#     gait eval --json of each verified best with its model (the control's mean,
#     each seed's change, mean and range), the fallers left out, the failure test
#     against gait eval --env device_off_t, the conditions not run "not run yet";
#   - the page is the same bits when generated again.
# Run by `make test` from the top directory.
suite=check_devices_table
. "$(dirname "$0")/cli_harness.sh" # build, gait, tmp, the counters; check, expect, finish

# no runs: "not run yet" everywhere
mkdir -p "$tmp/none"
check "the page from no runs" 0 env OFF_T=1 OFF_DURATION=3 sh examples/devices_table.sh "$build" "$tmp/none" "$tmp/none.md"
nr=$(grep -c 'not run yet' "$tmp/none.md")
# the control, 3 devices, their 3 fields rows, 4 doses, 2 loaded rows, 8
# failure rows, the search list
expect "every row says 'not run yet' ($nr)" "[ '$nr' -eq 22 ]"

# a tiny run set: the runner's own commands, the smoke budget
r=$tmp/runs
check "run_devices.sh control phase (TINY)" 0 env TINY=1 SEEDS=1,2 DEVICES_DIR="$r" OPTIMIZE="$build/optimize" \
    sh docs/runs/devices/run_devices.sh control phase
expect "the runs are there" "[ -f '$r/control_s1.verified.txt' ] && [ -f '$r/phase_s2.verified.txt.model' ]"
check "run_devices.sh: an unknown part" 2 sh docs/runs/devices/run_devices.sh nope
# two fake seeds of the phase searches: seed 1's vector, its model with a
# phase profile that walks (7) and one that falls (8)
for s in 7 8; do
    cp "$r/phase_s1.verified.txt" "$r/phase_s$s.verified.txt"
    case $s in 7) pk=0.01 ;; 8) pk=0.3 ;; esac
    sed "s/^exo_phase_peak .*/exo_phase_peak $pk/; s/^exo_phase_peak_time .*/exo_phase_peak_time 53/" \
        "$r/phase_s1.verified.txt.model" > "$r/phase_s$s.verified.txt.model"
done
check "the page from the tiny runs" 0 env OFF_T=1 OFF_DURATION=3 sh examples/devices_table.sh "$build" "$r" "$tmp/page.md"
check "again" 0 env OFF_T=1 OFF_DURATION=3 sh examples/devices_table.sh "$build" "$r" "$tmp/page2.md"
expect "the same page again" "cmp -s '$tmp/page.md' '$tmp/page2.md'"

# the numbers, recomputed from gait eval --json (4 s runs: the recipe's --duration)
jnum() { sed -n "s/.*\"$2\": \([-+0-9.eE][-+0-9.eE]*\).*/\1/p" "$1" | head -n 1; }
for id in control_s1 control_s2 phase_s1 phase_s2 phase_s7 phase_s8; do
    m=""
    [ ! -f "$r/$id.verified.txt.model" ] || m="--model $r/$id.verified.txt.model"
    # shellcheck disable=SC2086
    "$gait" eval --params "$r/$id.verified.txt" $m --duration 4 --json > "$tmp/$id.json" 2>/dev/null
done
expect "the fake seed 7 walks with its device" "grep -q '\"end\": \"time\"' '$tmp/phase_s7.json'"
expect "the fake seed 8 falls" "grep -q '\"end\": \"fall\"' '$tmp/phase_s8.json'"
# KEY: the control's mean, and the walkers' changes: "mean (lo .. hi)"
want_change() {
    for id in control_s1 control_s2; do jnum "$tmp/$id.json" "$1"; done > "$tmp/ref"
    for id in phase_s1 phase_s2 phase_s7; do jnum "$tmp/$id.json" "$1"; done > "$tmp/dev"
    awk 'NR == FNR { s += $1; k++; next } { c[++n] = 100 * ($1 / (s / k) - 1) }
        END { lo = hi = c[1]; m = 0; for (i = 1; i <= n; i++) { m += c[i]; if (c[i] < lo) lo = c[i]; if (c[i] > hi) hi = c[i] }
              printf "%+.1f %% (%+.1f .. %+.1f)", m / n, lo, hi }' "$tmp/ref" "$tmp/dev"
}
row=$(grep '^| phase profile (peak torque and timing) |' "$tmp/page.md")
expect "the phase row: 3 of 4 seeds walk" "printf '%s' '$row' | grep -qF '| 3 of 4 |'"
for k in strides_metabolic_w cot_strides_j_per_kg_m cot_basal_strides_j_per_kg_m; do
    w=$(want_change $k)
    expect "the phase row's change of $k is $w" "printf '%s' '$row' | grep -qF '| $w |'"
done
pw=$(for id in phase_s1 phase_s2 phase_s7; do jnum "$tmp/$id.json" device_power_pos_w; done |
    awk '{ v[++n] = $1; m += $1 } END { lo = hi = v[1]; for (i = 2; i <= n; i++) { if (v[i] < lo) lo = v[i]; if (v[i] > hi) hi = v[i] }
        printf "%.1f (%.1f .. %.1f)", m / n, lo, hi }')
expect "the phase row's device power is $pw" "printf '%s' '$row' | grep -qF '| $pw |'"
expect "the device does work in seed 7" "jnum '$tmp/phase_s7.json' device_power_pos_w | awk '{ exit !(\$1 > 0.01) }'"
# the control row: its absolute figures
met=$(for id in control_s1 control_s2; do jnum "$tmp/$id.json" strides_metabolic_w; done |
    awk '{ v[++n] = $1; m += $1 } END { lo = hi = v[1]; for (i = 2; i <= n; i++) { if (v[i] < lo) lo = v[i]; if (v[i] > hi) hi = v[i] }
        printf "%.1f (%.1f .. %.1f)", m / n, lo, hi }')
expect "the control row's metabolic power is $met" "grep -qF '| no device (the control) | 2 of 2 | $met |' '$tmp/page.md'"
# the co-optimised peak time: mean of 50, 50, 53 (the tiny searches keep the start's)
pt=$(for id in phase_s1 phase_s2 phase_s7; do awk '$1 == "exo_phase_peak_time" { print $2 }' "$r/$id.verified.txt.model"; done |
    awk '{ v[++n] = $1; m += $1 } END { lo = hi = v[1]; for (i = 2; i <= n; i++) { if (v[i] < lo) lo = v[i]; if (v[i] > hi) hi = v[i] }
        printf "%.3g (%.3g .. %.3g)", m / n, lo, hi }')
expect "the co-optimised peak time is $pt" "grep '^| phase profile: peak' '$tmp/page.md' | grep -qF '| $pt |'"

# the failure test: gait eval with the devices off at 1 s for 3 s
for s in 7 8; do
    end=$("$gait" eval --params "$r/phase_s$s.verified.txt" --model "$r/phase_s$s.verified.txt.model" --duration 4 \
        --duration 3 --env device_off_t=1 2>/dev/null | sed -n 's/^end  *//p')
    case $end in
    "reached the duration"*) w="walks on to 3 s" ;;
    *) w="falls at t = $(printf '%s\n' "$end" | sed -n 's/.* at t = \([0-9.]*\) s.*/\1/p') s" ;;
    esac
    expect "the failure test of seed $s: $w" "grep -qF '| phase | $s | $w' '$tmp/page.md'"
done
expect "the faller is marked" "grep '^| phase | 8 |' '$tmp/page.md' | grep -qF 'with the device on, the gait does not walk'"
# the conditions not run
for lab in 'proportional myoelectric (gain and cap)' 'clutch-spring (stiffness)' 0.1 0.2 0.4 0.6 \
    '23 kg, no device' '23 kg, phase profile co-optimised'; do
    expect "'$lab': not run yet" "grep -qF '| $lab | not run yet |' '$tmp/page.md'"
done

finish

#!/bin/sh
# check_devices.sh BUILD - the device kinds of gait_spec through the tools
# (issue 31; docs/spec.md, "Devices"; docs/optimize.md, "Co-optimisation"):
# `gait model --show` lists their fields at their defaults, a bad value is
# refused naming the field and its range (negative stiffness, a peak time at
# 100 %, a fall past the stride's end, NaN); optimize refuses a --co-opt of
# no field, of an integer field, with a bound the model refuses, given twice
# or with LO >= HI, and an unknown --device-vars kind; a search of the
# controller alone for a fixed device (--model) reports the device's run,
# which gait eval of the same model repeats to the bit; gait eval reports a
# device's power (text and JSON); --env device_off_t switches every device
# off mid-run (the same bits when past the end). Run by `make test`.
suite=check_devices
. "$(dirname "$0")/cli_harness.sh" # build, gait, tmp, the counters; check, expect, finish
opt="$build/optimize"

check "model --show" 0 "$gait" model --show
for f in 'exo_phase_peak 0' 'exo_phase_peak_time 50' 'exo_phase_rise 25' 'exo_phase_fall 10' \
    'exo_phase_stride0 0.9' 'exo_emg_gain 0' 'exo_emg_max 1' 'exo_emg_delay 0.01' 'clutch_k 0'; do
    expect "model --show lists $f" "grep -q '^$f' '$tmp/out'"
done

# bad values: exit 2, the field and its range
bad() { # bad DESCRIPTION TEXT MESSAGE
    printf "$2" >"$tmp/bad.txt"
    check "refused: $1" 2 "$gait" model --check --model "$tmp/bad.txt"
    expect "refused: $1: says so" "grep -qF -- \"$3\" '$tmp/err'"
}
bad "negative stiffness" 'clutch_k -150\n' "model field clutch_k = -150 out of range (allowed: [0, 5000] N m/rad)"
bad "peak time at 100 %" 'exo_phase_peak_time 100\n' "exo_phase_peak_time = 100 out of range (allowed: (0, 100) % of the stride)"
bad "peak time at 0 %" 'exo_phase_peak_time 0\n' "exo_phase_peak_time = 0 out of range"
bad "the offset past the stride" 'exo_phase_peak 0.2\nexo_phase_peak_time 95\n' "model field exo_phase_fall out of range (allowed: (0, 100 - exo_phase_peak_time]"
bad "the onset before the heel strike" 'exo_phase_peak_time 20\n' "model field exo_phase_rise out of range (allowed: (0, exo_phase_peak_time]"
bad "a cap of 0" 'exo_emg_max 0\n' "exo_emg_max = 0 out of range (allowed: (0, 3] N m/kg)"
printf 'exo_phase_rise nan\n' >"$tmp/bad.txt"
check "refused: NaN" 3 "$gait" model --check --model "$tmp/bad.txt"
expect "refused: NaN: says so" "grep -qF \"'nan' is not finite\" '$tmp/err'"

# --co-opt's refusals (exit 2, before any evaluation)
coerr() { # coerr DESCRIPTION MESSAGE ARGS...
    d=$1 m=$2
    shift 2
    check "--co-opt refused: $d" 2 "$opt" --gens 1 --pop 4 --duration 0.2 "$@"
    expect "--co-opt refused: $d: says so" "grep -qF -- \"$m\" '$tmp/err'"
}
coerr "no such field" "no model field 'clutch_kk'" --co-opt clutch_kk:0:100
coerr "an integer field" "mtu.SOL.lever0.joint is an integer field" --co-opt mtu.SOL.lever0.joint:0:2
coerr "a bound the model refuses" "the model refuses clutch_k = -10" --co-opt clutch_k:-10:100
coerr "LO >= HI" "clutch_k needs LO < HI" --co-opt clutch_k:100:100
coerr "twice" "field clutch_k given twice" --device-vars clutch --co-opt clutch_k:0:50
coerr "not FIELD:LO:HI" "need FIELD:LO:HI" --co-opt clutch_k:0
coerr "an unknown kind" "--device-vars must be phase, emg or clutch" --device-vars spring

# the controller alone for a fixed device: --model carries it, and the
# search's start is gait eval's run of that model
printf 'exo_phase_peak 0.02\nexo_phase_peak_time 52\n' >"$tmp/dev.txt"
check "optimize --model (a fixed device)" 0 "$opt" --from default --model "$tmp/dev.txt" --gens 1 --pop 4 \
    --duration 1 --threads 2 --out "$tmp/fixed.txt"
r_opt=$(sed -n 's/^final best objective \([^ ]*\) .*/\1/p' "$tmp/out")
check "gait eval --model (a fixed device)" 0 "$gait" eval --model "$tmp/dev.txt" --params "$tmp/fixed.txt" --duration 1
r_eval=$(sed -n 's/^objective  *\([^ ]*\) .*/\1/p' "$tmp/out")
expect "the search's best is gait eval's run with the device ($r_opt, $r_eval)" "[ -n '$r_opt' ] && [ '$r_opt' = '$r_eval' ]"
check "gait eval without the device" 0 "$gait" eval --params "$tmp/fixed.txt" --duration 1
r_none=$(sed -n 's/^objective  *\([^ ]*\) .*/\1/p' "$tmp/out")
expect "the device changes the run ($r_eval, $r_none)" "[ '$r_eval' != '$r_none' ]"
expect "no model file beside --out without --co-opt" "[ ! -e '$tmp/fixed.txt.model' ]"
# eval reports the device's power (not charged to J_effort), text and JSON
check "gait eval: the device's power" 0 "$gait" eval --model "$tmp/dev.txt" --duration 2
expect "gait eval prints a device line" "grep -q '^device  *[-+][0-9.]* W mean, [0-9.]* W positive' '$tmp/out'"
check "gait eval without a device" 0 "$gait" eval --duration 1
expect "no device line without a device" "! grep -q '^device' '$tmp/out'"
check "gait eval --json: the device's power" 0 "$gait" eval --model "$tmp/dev.txt" --duration 2 --json
expect "JSON device_power_pos_w > 0" "grep -q '\"device_power_pos_w\": [1-9]\|\"device_power_pos_w\": 0\.[0-9]*[1-9]' '$tmp/out'"

# the devices switched off mid-walk (gait_env.device_off_t): past the run's
# end the same bits, set the header says so and the device's work stops;
# refused out of range
check "eval: devices off past the end" 0 "$gait" eval --model "$tmp/dev.txt" --duration 2 --env device_off_t=2.5
r_late=$(sed -n 's/^objective  *\([^ ]*\) .*/\1/p' "$tmp/out")
check "eval: the device on" 0 "$gait" eval --model "$tmp/dev.txt" --duration 2
r_on=$(sed -n 's/^objective  *\([^ ]*\) .*/\1/p' "$tmp/out")
w_on=$(sed -n 's/^device .* (about \([0-9.]*\) J of positive work).*/\1/p' "$tmp/out")
expect "devices off past the end: the same objective ($r_late, $r_on)" "[ -n '$r_on' ] && [ '$r_late' = '$r_on' ]"
check "eval: devices off at 1 s" 0 "$gait" eval --model "$tmp/dev.txt" --duration 2 --env device_off_t=1
expect "the header names it" "grep -q 'devices off from 1 s' '$tmp/out'"
w_off=$(sed -n 's/^device .* (about \([0-9.]*\) J of positive work).*/\1/p' "$tmp/out")
expect "less positive work with the devices off from 1 s ($w_off < $w_on J)" "awk -v a='$w_off' -v b='$w_on' 'BEGIN { exit !(a + 0 < b + 0) }'"
coerr "--env device_off_t" "not a search condition" --env device_off_t=5
check "eval: devices off at -1 s refused" 2 "$gait" eval --duration 1 --env device_off_t=-1
expect "the refusal names device_off_t" "grep -q 'device_off_t' '$tmp/err'"

finish

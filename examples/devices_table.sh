#!/bin/sh
# devices_table.sh - docs/devices.md from the committed runs of the device
# protocol (issue 31; docs/runs/devices/run_devices.sh, README.md there;
# `make devices`): every search's verified best (NAME_sSEED.verified.txt, with
# its model: NAME_sSEED.verified.txt.model that --co-opt writes beside it, else
# the recipe's --model, else model.md's) evaluated again by `gait eval --json`
# under gait_env_default (DOPRI5, rtol 1e-5, the recipe's duration, 10 s) with
# the recipe's condition (--load, --incline, --speed): the muscles' metabolic
# power and the cost of transport over the analysed strides (strides 3 on),
# with and without basal, the device's power; each device's change against the
# mean of its control's seeds (control for the level devices and the doses,
# load23_control for load23_phase), mean and range over the seeds that walk;
# then the failure test: the same gait with every device switched off at
# OFF_T s (gait_env.device_off_t) for OFF_DURATION s (default 5 and 120).
# A condition without runs is a row that says "not run yet".
#
#   sh examples/devices_table.sh BUILD_DIR RUNS_DIR OUT_MD
#
# Deterministic: the same runs give the same page (two runs at a time).
set -eu
. "$(dirname "$0")/runs_table.sh"
rt_init devices_table "$@"
off_t=${OFF_T:-5}
off_dur=${OFF_DURATION:-120}
gait=$build/gait
[ -x "$gait" ] || { echo "devices_table: no $gait (make)" >&2; exit 2; }

# the protocol's searches, in the page's order: NAME CONTROL KIND
NAMES="control - none
phase control phase
emg control emg
clutch control clutch
dose_0.1 control dose
dose_0.2 control dose
dose_0.4 control dose
dose_0.6 control dose
load23_control - none
load23_phase load23_control phase"

# the number of KEY in a gait eval --json output ('' if null or absent)
jnum() { sed -n "s/.*\"$2\": \([-+0-9.eE][-+0-9.eE]*\).*/\1/p" "$1" | head -n 1; }
jstr() { sed -n "s/.*\"$2\": \"\([^\"]*\)\".*/\1/p" "$1" | head -n 1; }
# a model file's value of FIELD ('' if absent)
mval() { [ -f "$1" ] && awk -v k="$2" '$1 == k { print $2; exit }' "$1" || true; }

# every search with a verified vector: NAME SEED PARAMS MODEL(-) COND(-) KIND
: > "$tmp/list"
printf '%s\n' "$NAMES" | awk '{ print NR, $0 }' | while read -r idx name _ctl kind; do
    rec=$runs/$name.recipe
    [ -f "$rec" ] || continue
    r=$(cat "$rec")
    cond=$(condargs "$r"); [ -n "$cond" ] || cond=-
    for v in "$runs/${name}"_s*.verified.txt; do
        [ -f "$v" ] || continue
        seed=${v##*_s}; seed=${seed%.verified.txt}
        case $seed in ''|*[!0-9]*) continue ;; esac
        model=$(optval "$r" --model)
        [ ! -f "$v.model" ] || model=$v.model
        [ -n "$model" ] || model=-
        printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$idx" "$name" "$seed" "$v" "$model" "$cond" "$kind" >> "$tmp/list"
    done
done
# the page's order, then the seed
sort -t "$TAB" -k1,1n -k3,3n "$tmp/list" | cut -f2- > "$tmp/sorted"

measure() { # NAME SEED PARAMS MODEL COND KIND (a line of the list)
    id=${1}_$2
    margs="--params $3"
    [ "$4" = - ] || margs="$margs --model $4"
    [ "$5" = - ] || margs="$margs $5"
    # shellcheck disable=SC2086
    "$gait" eval $margs --json > "$tmp/$id.json" 2> "$tmp/$id.err" || true
    if [ "$6" != none ]; then
        # the failure test: the devices off at off_t, the run as long as off_dur
        # (its --duration after the recipe's)
        # shellcheck disable=SC2086
        "$gait" eval $margs --duration "$off_dur" --env device_off_t="$off_t" > "$tmp/$id.off" 2>&1 || true
    fi
}
rt_parallel measure "$tmp/sorted"

# one row per search: NAME SEED WALKS T_END R SPEED MET BASAL COT COTB DEVPOS DEV F1 F2 F3 F4 OFF GENS
: > "$tmp/rows"
while IFS="$TAB" read -r name seed params model cond kind; do
    id=${name}_$seed
    j=$tmp/$id.json
    end=$(jstr "$j" end); [ -n "$end" ] || end="?"
    walks=0; [ "$end" = time ] && walks=1
    f1=- f2=- f3=- f4=-
    case $kind in
    phase|dose) f1=$(mval "$model" exo_phase_peak); f2=$(mval "$model" exo_phase_peak_time)
                f3=$(mval "$model" exo_phase_rise); f4=$(mval "$model" exo_phase_fall) ;;
    emg) f1=$(mval "$model" exo_emg_gain); f2=$(mval "$model" exo_emg_max) ;;
    clutch) f1=$(mval "$model" clutch_k) ;;
    esac
    off=-
    if [ "$kind" != none ]; then
        line=$(sed -n 's/^end  *//p' "$tmp/$id.off" | head -n 1)
        case $line in
        "reached the duration"*) off="walks on to ${off_dur} s" ;;
        FELL*) off="falls at t = $(printf '%s\n' "$line" | sed -n 's/.* at t = \([0-9.]*\) s.*/\1/p') s" ;;
        *) off="? (${line:-no run})" ;;
        esac
    fi
    gens=n/a
    csv=$runs/${name}_s$seed.csv
    [ ! -f "$csv" ] || gens=$(grep -v '^#' "$csv" | tail -n 1 | cut -d, -f1)
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$seed" "$walks" \
        "$(jnum "$j" t_end)" "$(jnum "$j" objective)" "$(jnum "$j" strides_speed)" \
        "$(jnum "$j" strides_metabolic_w)" "$(jnum "$j" basal_w)" "$(jnum "$j" cot_strides_j_per_kg_m)" \
        "$(jnum "$j" cot_basal_strides_j_per_kg_m)" "$(jnum "$j" device_power_pos_w)" \
        "$(jnum "$j" device_power_w)" "${f1:--}" "${f2:--}" "${f3:--}" "${f4:--}" "$off" "$gens" >> "$tmp/rows"
done < "$tmp/sorted"

# the walking seeds of NAME with every strides figure
walkers() { awk -F'\t' -v n="$1" '$1 == n && $3 == 1 && $7 != "" && $9 != ""' "$tmp/rows"; }
nseeds() { awk -F'\t' -v n="$1" '$1 == n' "$tmp/rows" | wc -l | tr -d ' '; }
nwalk() { walkers "$1" | wc -l | tr -d ' '; }
# mean of column C over NAME's walkers
cmean() { walkers "$1" | awk -F'\t' -v c="$2" '{ s += $c; k++ } END { if (k) printf "%.17g", s / k }'; }
# "mean (min .. max)" of column C (X = MET + BASAL for c = 0) over NAME's walkers, with printf format F
spread() { # NAME C FORMAT
    walkers "$1" | awk -F'\t' -v c="$2" -v f="$3" '{ v[++k] = c ? $c + 0 : $7 + $8; s += v[k] }
        END { if (!k) { print "n/a"; exit }
              lo = hi = v[1]; for (i = 2; i <= k; i++) { if (v[i] < lo) lo = v[i]; if (v[i] > hi) hi = v[i] }
              m = s / k
              if (k == 1) printf f, m; else printf f " (" f " .. " f ")", m, lo, hi }'
}
# the change in % of column C (0: MET + BASAL) of NAME's walkers against the
# mean REF of its control: "mean (min .. max)"
change() { # NAME C REF
    walkers "$1" | awk -F'\t' -v c="$2" -v ref="$3" '{ x = c ? $c + 0 : $7 + $8; v[++k] = 100 * (x / ref - 1); s += v[k] }
        END { if (!k || ref == "" || ref + 0 == 0) { print "n/a"; exit }
              lo = hi = v[1]; for (i = 2; i <= k; i++) { if (v[i] < lo) lo = v[i]; if (v[i] > hi) hi = v[i] }
              if (k == 1) printf "%+.1f %%", s / k; else printf "%+.1f %% (%+.1f .. %+.1f)", s / k, lo, hi }'
}
# the control's means: REF_C for column C (0: MET + BASAL)
refmean() { # CONTROL C
    walkers "$1" | awk -F'\t' -v c="$2" '{ s += c ? $c + 0 : $7 + $8; k++ } END { if (k) printf "%.17g", s / k }'
}
NR="not run yet"
seeds_text() { # NAME: "W of N walk"
    n=$(nseeds "$1")
    if [ "$n" = 0 ]; then echo "$NR"; else echo "$(nwalk "$1") of $n"; fi
}
# a savings row: | LABEL | seeds | muscles/time | with basal/time | CoT | CoT basal | device + W | mean W | speed |
saverow() { # LABEL NAME CONTROL
    n=$(nseeds "$2")
    if [ "$n" = 0 ]; then echo "| $1 | $NR | | | | | | | |"; return; fi
    if [ "$(nwalk "$2")" = 0 ]; then echo "| $1 | 0 of $n walk | | | | | | | |"; return; fi
    if [ "$(nwalk "$3")" = 0 ]; then
        echo "| $1 | $(seeds_text "$2") | (control $(seeds_text "$3")) | | | | $(spread "$2" 11 %.1f) | $(spread "$2" 12 %+.1f) | $(spread "$2" 6 %.3f) |"
        return
    fi
    echo "| $1 | $(seeds_text "$2") | $(change "$2" 7 "$(refmean "$3" 7)") | $(change "$2" 0 "$(refmean "$3" 0)") | $(change "$2" 9 "$(refmean "$3" 9)") | $(change "$2" 10 "$(refmean "$3" 10)") | $(spread "$2" 11 %.1f) | $(spread "$2" 12 %+.1f) | $(spread "$2" 6 %.3f) |"
}
ctlrow() { # LABEL NAME
    n=$(nseeds "$2")
    if [ "$n" = 0 ]; then echo "| $1 | $NR | | | | | |"; return; fi
    if [ "$(nwalk "$2")" = 0 ]; then echo "| $1 | 0 of $n walk | | | | | |"; return; fi
    echo "| $1 | $(seeds_text "$2") | $(spread "$2" 7 %.1f) | $(spread "$2" 0 %.1f) | $(spread "$2" 9 %.3f) | $(spread "$2" 10 %.3f) | $(spread "$2" 6 %.3f) |"
}

{
echo "# Assistive devices: the protocol of issue 31"
echo
echo "<!-- GENERATED by examples/devices_table.sh (make devices) from the runs of docs/runs/devices/;"
echo "     do not edit: run the searches (docs/runs/devices/run_devices.sh) and regenerate. -->"
echo
echo "Every search of [runs/devices/](runs/devices/README.md) was run by the ensemble runner with the level recipe"
echo "of the ensemble (model version 2, from the shipped level gait; sigma-rel 0.02, population 16, at most 150"
echo "generations, patience 60, RKC 1e-4 on the search path, the speed band 1.45-1.55 m/s, horizon 30 s, the best"
echo "verified by 120 s runs under three integrator settings), three seeds per condition. A row is that condition's"
echo "verified bests, each evaluated again by \`gait eval --json\` with its model (\`NAME_sSEED.verified.txt.model\`,"
echo "which \`--co-opt\` writes beside it; the fixed doses' \`dose_P.model\`) under \`gait_env_default\` (DOPRI5, rtol"
echo "1e-5, 10 s) with the recipe's load: the muscles' metabolic power over the analysed strides (strides 3 on:"
echo "\`strides_metabolic_w\`, per time) and the cost of transport at the speed walked over the same strides"
echo "(\`cot_strides_j_per_kg_m\`, per distance), each without and with basal (1.51 W/kg). A change is each seed's"
echo "figure against the mean of its control's seeds (the no-device control: the same recipe, start and seeds),"
echo "given as the mean over the seeds and, in brackets, their range; only seeds whose gait walks the 10 s count."
echo "The device's power is its mechanical power into the ankles over the whole run (\`device_power_pos_w\`: the"
echo "positive part of the two ankles' summed power, mean over the 100 Hz samples; \`device_power_w\` its mean); it"
echo "is not charged to the metabolic term (docs/spec.md, \"Devices\")."
echo
echo "## Savings, level walking at 1.5 m/s"
echo
echo "| condition | seeds walking | metabolic, muscles (W) | with basal (W) | CoT, muscles (J/(kg m)) | CoT with basal | speed (m/s) |"
echo "|---|---|---|---|---|---|---|"
ctlrow "no device (the control)" control
echo
echo "| device (co-optimised with the controller) | seeds walking | per time, muscles | per time, with basal | per distance (CoT), muscles | per distance, with basal | device positive power (W) | device mean power (W) | speed (m/s) |"
echo "|---|---|---|---|---|---|---|---|---|"
saverow "phase profile (peak torque and timing)" phase control
saverow "proportional myoelectric (gain and cap)" emg control
saverow "clutch-spring (stiffness)" clutch control
echo
echo "## Beside the human and simulated savings"
echo
echo "| study | device | change of metabolic power | device power |"
echo "|---|---|---|---|"
echo "| Collins, Wiggin & Sawicki 2015 (Nature 522:212) | unpowered clutch-spring | -7.2 ± 2.6 % | (passive: no net work) |"
echo "| Malcolm et al. 2013 | pneumatic, timing tuned | -6 ± 2 % | |"
echo "| Mooney, Rouse & Herr 2014 (J NeuroEng Rehabil 11:80) | powered, 23 kg load | -8 ± 3 % | 23 ± 2 W mean positive |"
echo "| Zhang et al. 2017 (Science 356:1280) | profile optimised per person | -24 ± 7 % | |"
echo "| Weiss et al. 2024 (BioRob), predicted | simulation | -12.6 ± 3.3 % | |"
echo "| Weiss et al. 2024, its participants measured | | -13.0 ± 7.1 % | |"
echo
echo "The human figures are net metabolic power (gross minus standing) against walking without the device or"
echo "with it unpowered, as each paper defines it; the model's \"muscles\" column is the nearest (the basal"
echo "power is the same with and without a device here). Against Mooney's 23 W, the model's devices put in the"
echo "positive power of the table above."
echo
echo "## The co-optimised device"
echo
echo "Mean (range) over the seeds that walk, from each verified best's model file."
echo
echo "| device | seeds walking | field 1 | field 2 | field 3 | field 4 |"
echo "|---|---|---|---|---|---|"
for d in phase emg clutch; do
    case $d in
    phase) lab="phase profile: peak (N m/kg), peak time (% stride), rise (%), fall (%)" ;;
    emg) lab="myoelectric: gain (N m/kg per activation), cap (N m/kg)" ;;
    clutch) lab="clutch-spring: stiffness (N m/rad)" ;;
    esac
    if [ "$(nwalk "$d")" = 0 ]; then echo "| $lab | $(seeds_text "$d") | | | | |"; continue; fi
    f3="" f4="" f2=""
    [ $d = clutch ] || f2=$(spread "$d" 14 %.3g)
    [ $d != phase ] || { f3=$(spread "$d" 15 %.3g); f4=$(spread "$d" 16 %.3g); }
    echo "| $lab | $(seeds_text "$d") | $(spread "$d" 13 %.3g) | $f2 | $f3 | $f4 |"
done
echo
echo "**The peak time beside people's optima.** The phase profile's co-optimised peak time is the second field"
echo "above (% of the stride from the leg's heel strike). Zhang et al. 2017 optimised the peak time for each"
echo "participant together with the peak torque, rise and fall times; the optimised values they report could"
echo "not be checked against the paper in the material available when this page's generator was written, so"
echo "no figure is quoted here (add it with its table or figure number once checked). The search bounds of the"
echo "peak time (40-60 % of the stride, docs/optimize.md \"Co-optimisation\") hold the range a push-off assist"
echo "is timed in."
echo
echo "## Dose-response: the phase profile fixed, the controller searched"
echo
echo "The phase profile at a fixed peak torque and the co-optimised timing (peak time, rise, fall of the phase"
echo "searches' lowest verified R: \`dose_P.model\`), each peak continued from the previous one's gait; against"
echo "the no-device control."
echo
echo "| peak torque (N m/kg) | seeds walking | per time, muscles | per time, with basal | per distance (CoT), muscles | per distance, with basal | device positive power (W) | device mean power (W) | speed (m/s) |"
echo "|---|---|---|---|---|---|---|---|---|"
for p in 0.1 0.2 0.4 0.6; do saverow "$p" "dose_$p" control; done
echo
echo "## Loaded walking: 23 kg (Mooney, Rouse & Herr 2014)"
echo
echo "From the shipped load24 gait with a 23 kg load: without a device, and with the phase profile co-optimised;"
echo "the change is against the loaded control (metabolic power per kg of the body, not the load)."
echo
echo "| condition | seeds walking | metabolic, muscles (W) | with basal (W) | CoT, muscles (J/(kg m)) | CoT with basal | speed (m/s) |"
echo "|---|---|---|---|---|---|---|"
ctlrow "23 kg, no device" load23_control
echo
echo "| device | seeds walking | per time, muscles | per time, with basal | per distance (CoT), muscles | per distance, with basal | device positive power (W) | device mean power (W) | speed (m/s) |"
echo "|---|---|---|---|---|---|---|---|---|"
saverow "23 kg, phase profile co-optimised" load23_phase load23_control
echo
echo "Mooney et al.: -8 ± 3 % with 23 ± 2 W of mean positive device power."
echo
echo "## The device switched off mid-walk"
echo
echo "Each device's verified best walked again for $off_dur s with every device switched off at t = $off_t s"
echo "(\`gait eval --env device_off_t=$off_t --duration $off_dur\`; gait_env.device_off_t, docs/spec.md"
echo "\"Devices\": from that time the devices put no torque into the joints): it walks on, or falls at t = ?"
echo "(the same gaits walk 120 s with the device on: their verification)."
echo
echo "| condition | seed | devices off at $off_t s |"
echo "|---|---|---|"

for n in phase emg clutch dose_0.1 dose_0.2 dose_0.4 dose_0.6 load23_phase; do
    if [ "$(nseeds "$n")" = 0 ]; then echo "| $n | | $NR |"; continue; fi
    awk -F'\t' -v n="$n" '$1 == n { printf "| %s | %s | %s%s |\n", $1, $2, $17, $3 == 1 ? "" : " (with the device on, the gait does not walk its duration either)" }' "$tmp/rows"

done
echo
echo "## Every search"
echo
echo "| condition | seed | generations | walks its duration | R | speed, strides (m/s) | muscles, strides (W) | CoT, strides | CoT with basal | device + (W) | device mean (W) | device fields |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
if [ -s "$tmp/rows" ]; then
    awk -F'\t' '{ f = ""; for (i = 13; i <= 16; i++) if ($i != "-") f = f (f == "" ? "" : ", ") $i
        printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $18,
            $3 == 1 ? "yes" : sprintf("falls at %.3f s", $4), num("%.6g", $5), num("%.3f", $6), num("%.1f", $7),
            num("%.3f", $9), num("%.3f", $10), num("%.2f", $11), num("%+.2f", $12), f == "" ? "-" : f }
        function num(f, v) { return v == "" ? "n/a" : sprintf(f, v) }' "$tmp/rows"
else
    echo "| $NR | | | | | | | | | | | |"
fi
echo
echo "## Regenerating"
echo
echo '```sh'
echo 'nohup sh docs/runs/devices/run_devices.sh &   # the searches (resumable; hours on two cores)'
echo 'make devices                                  # this page from docs/runs/devices/'
echo '```'
} > "$tmp/page"
mv "$tmp/page" "$out"

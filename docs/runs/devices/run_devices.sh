#!/bin/sh
# The device protocol of issue 31 (docs/runs/devices/README.md; the page:
# make devices, docs/devices.md): under model version 2, from the shipped
# level gait, with the level recipe of docs/runs/ensemble/level_v2_cont.recipe
# (sigma-rel 0.02), each search run by the ensemble runner (examples/ensemble.sh):
#   control   the no-device control: the same recipe, start and seeds (the fair control)
#   phase     the phase profile co-optimised (--device-vars phase: peak torque, peak time, rise, fall)
#   emg       the myoelectric assist co-optimised (--device-vars emg: gain and cap)
#   clutch    the clutch-spring co-optimised (--device-vars clutch: stiffness)
#   dose      the phase profile fixed at 0.1, 0.2, 0.4, 0.6 N m/kg at the co-optimised timing
#             (the lowest verified R of the phase searches), the controller searched: a chain,
#             each peak from the previous one's lowest verified R (the first from the phase
#             searches'), as the load chain of docs/runs/ensemble/run_chains.sh
#   load      23 kg (Mooney, Rouse & Herr 2014) from the shipped load24 gait: without a device
#             (load23_control) and with the phase profile co-optimised (load23_phase)
#   queue_a   phase, control, dose (one core)
#   queue_b   emg, clutch, load (the other core)
#   all       queue_a and queue_b side by side (the default)
# Run from the repository's top directory:
#   nohup sh docs/runs/devices/run_devices.sh [PART ...] &
# Two searches at a time, one core each (queue_a and queue_b, each -j 1; a part
# run alone runs its seeds two at a time); resumable: run it again (a finished
# search resumes, sees its stop rule and stops at once). OPTIMIZE= the optimiser
# (default build/optimize; copy it out of build/ so that rebuilding does not
# touch the running binary); DEVICES_DIR= the runs' directory (default
# docs/runs/devices; the smoke test of the README gives another, with TINY=1
# for a budget of seconds).
set -eu
OPT=${OPTIMIZE:-build/optimize}
D=${DEVICES_DIR:-docs/runs/devices}
SEEDS=${SEEDS:-3101,3102,3103}
# the level recipe (docs/runs/ensemble/level_v2_cont.recipe) with sigma-rel 0.02
REC="--sigma-rel 0.02 --pop 16 --gens 150 --patience 60 --patience-tol 1e-4 --env integrator=rkc
     --env rtol=1e-4 --speed-band 1.45:1.55 --horizon 30 --verify-horizon 120"
if [ "${TINY:-0}" = 1 ]; then # the smoke test's budget (README.md): the same commands, seconds
    REC="--sigma-rel 0.02 --pop 4 --gens 1 --env integrator=rkc --env rtol=1e-4
         --speed-band 1.45:1.55 --duration 4 --horizon 5 --verify-horizon 6"
fi
E=docs/runs/ensemble
LEVEL=$E/level_v2_cont_s2904.verified.txt   # the shipped level gait (src/default_params.def)
LOAD24=$E/load24_s2931.verified.txt         # the shipped load24 gait (src/preset_load24.def)
DOSES=${DOSES:-"0.1 0.2 0.4 0.6"}                   # N m/kg of the 80 kg body

# best NAME: the verified best of NAME's searches with the lowest verified R
# (line 1 of each NAME_sS.verified.txt; ties to the lower seed; examples/ensemble_best.sh)
best() { sh examples/ensemble_best.sh "$D" "$1"; }
# stage [-j J] NAME START OPTIONS...: one condition's searches from START
stage() {
    j=2
    if [ "$1" = -j ]; then j=$2; shift 2; fi
    n=$1 start=$2
    shift 2
    [ -n "$start" ] && [ -f "$start" ] || { echo "run_devices.sh: $n: no start ('$start')" >&2; exit 1; }
    # shellcheck disable=SC2086
    sh examples/ensemble.sh -j "$j" -o "$OPT" "$D" "$n" "$SEEDS" -- --start "$start" "$@" $REC
}
J=2
control() { stage -j $J control "$LEVEL"; }
phase() { stage -j $J phase "$LEVEL" --device-vars phase; }
emg() { stage -j $J emg "$LEVEL" --device-vars emg; }
clutch() { stage -j $J clutch "$LEVEL" --device-vars clutch; }
# the fixed device of peak P at the phase searches' co-optimised timing:
# D/dose_P.model, written once (a later run that would write another timing
# is refused: the recipe names the file)
dose_model() {
    b=$(best phase)
    [ -n "$b" ] && [ -f "$b.model" ] || { echo "run_devices.sh: dose: no verified phase search yet (run phase)" >&2; exit 1; }
    f=$D/dose_$1.model
    {
        echo "# the phase profile fixed at $1 N m/kg, at the co-optimised timing of $b.model"
        echo "# (the lowest verified R of the phase searches; docs/runs/devices/run_devices.sh, dose)"
        echo "exo_phase_peak $1"
        for k in exo_phase_peak_time exo_phase_rise exo_phase_fall exo_phase_stride0; do
            v=$(awk -v k="$k" '$1 == k { print $2; exit }' "$b.model")
            [ -n "$v" ] || { echo "run_devices.sh: dose: no $k in $b.model" >&2; exit 1; }
            echo "$k $v"
        done
    } > "$f.new"
    if [ -f "$f" ] && ! cmp -s "$f" "$f.new"; then
        rm -f "$f.new"
        echo "run_devices.sh: $f exists with another timing (the phase searches changed?); a new timing needs new names" >&2
        exit 1
    fi
    mv "$f.new" "$f"
}
dose() {
    prev=$(best phase)
    for p in $DOSES; do
        dose_model "$p"
        stage -j $J "dose_$p" "$prev" --model "$D/dose_$p.model"
        prev=$(best "dose_$p")
        # a peak at which no search found a verified walker: the next starts from
        # the same gait as this one did (the chain does not stop)
        [ -n "$prev" ] || prev=$(sed -n 's/^--start \([^ ]*\) .*/\1/p' "$D/dose_$p.recipe")
    done
}
load() {
    stage -j $J load23_control "$LOAD24" --load 23
    stage -j $J load23_phase "$LOAD24" --load 23 --device-vars phase
}
queue_a() { phase; control; dose; }
queue_b() { emg; clutch; load; }
all() {
    J=1
    queue_a &
    a=$!
    queue_b &
    b=$!
    rc=0
    wait $a || rc=1
    wait $b || rc=1
    return $rc
}
[ $# -gt 0 ] || set -- all
mkdir -p "$D"
for part; do
    case $part in
    control|phase|emg|clutch|dose|load|queue_a|queue_b|all) ;;
    *) echo "run_devices.sh: unknown part '$part' (control phase emg clutch dose load queue_a queue_b all)" >&2; exit 2 ;;
    esac
    case $part in queue_a|queue_b) J=1 ;; esac
    "$part"
done

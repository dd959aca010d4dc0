#!/bin/sh
# The chains of the ensemble (issue 29; docs/runs/ensemble/README.md): every
# other condition under model version 2, as the paper found them, each
# condition continued from the previous one's shipped gait (the lowest verified
# R among that condition's seeds; the first from the shipped level gait).
# Run from the repository's top directory:
#   nohup sh docs/runs/ensemble/run_chains.sh [loads|inclines|inclines_v1|deficits_v1|weaks|contracts|robust|queue_a|queue_b|extra ...] &
# Two searches at a time (one core each); resumable (run it again).
set -eu
OPT=${OPTIMIZE:-build/optimize}
D=docs/runs/ensemble
# the level recipe (run_level.sh) with sigma-rel 0.02, as the level gait was continued
REC="--sigma-rel 0.02 --pop 16 --gens 150 --patience 60 --patience-tol 1e-4 --env integrator=rkc
     --env rtol=1e-4 --speed-band 1.45:1.55 --horizon 30 --verify-horizon 120"
LEVEL=$D/level_v2_cont_s2904.verified.txt    # the shipped level gait (src/default_params.def)

# best NAME: the verified best of NAME's searches with the lowest verified R
# (line 1 of each NAME_sS.verified.txt; ties to the lower seed; examples/ensemble_best.sh)
best() { sh examples/ensemble_best.sh "$D" "$1"; }
# stage [-j J] NAME SEEDS START OPTIONS...: one condition's searches from START
stage() {
    j=2
    if [ "$1" = -j ]; then j=$2; shift 2; fi
    n=$1 seeds=$2 start=$3
    shift 3
    [ -f "$start" ] || { echo "run_chains.sh: $n: no start ($start)" >&2; exit 1; }
    # shellcheck disable=SC2086
    sh examples/ensemble.sh -j "$j" -o "$OPT" $D "$n" "$seeds" -- --start "$start" "$@" $REC
}
loads() {
    prev=$LEVEL
    for kg in 8 16 24 32; do
        stage "load$kg" 2931,2932 "$prev" --load "$kg"
        prev=$(best "load$kg")
    done
}
inclines() {
    prev=$LEVEL
    for deg in 5 10 15 20; do
        stage "incline$deg" 2941,2942 "$prev" --incline "$deg"
        prev=$(best "incline$deg")
    done
}
# The inclines under version 2 from version 1's incline gaits (issue 29;
# README.md here, "The inclines under version 2"): the 5 deg chain from the
# level gait found no walker beyond 10 deg (incline5_from_level.md here), so
# each incline starts from a walking controller of that incline, as the paper
# started from previous work: version 1's preset (docs/runs/v1/), or where that
# falls under version 2 the version-1 chain stage that walks the 10 s at this
# incline under version 2 with the lowest R (incline10: docs/runs/incline12.5.txt,
# R 10.37; version 1's incline10 falls at 8.89 s). At 20 deg nothing of version
# 1's walks under version 2; its preset falls latest (3.87 s) and is the start.
# Three seeds at 10 and 20 deg (the ends of the paper's trends), two at 5 and 15.
incline_v1() {
    case $1 in
    5) start=docs/runs/v1/incline5.txt seeds=2941,2942 ;;
    10) start=docs/runs/incline12.5.txt seeds=2941,2942,2943 ;;
    15) start=docs/runs/v1/incline15.txt seeds=2941,2942 ;;
    20) start=docs/runs/v1/incline20.txt seeds=2941,2942,2943 ;;
    esac
    stage -j 1 "incline$1_v1s" "$seeds" "$start" --incline "$1"
}
inclines_v1() {
    { incline_v1 20; incline_v1 15; } &
    { incline_v1 10; incline_v1 5; } &
    wait
}
# The deficits under version 2 (docs/models/weak*.txt, contract*.txt: the
# deficit over version 2) from version 1's deficit gaits (docs/runs/v1/), by
# the inclines' rule: every one of them walks the 10 s under its version-2
# model (weak40 R 3.86, weak60 3.96, weak80 4.62, contract20 3.15, contract40
# 2.75, contract60 2.83). Two seeds each; two conditions at a time.
deficit_v1() {
    stage -j 1 "$1_v1s" 2951,2952 "docs/runs/v1/$1.txt" --model "docs/models/$1.txt"
}
weaks() { deficit_v1 weak40; deficit_v1 weak60; deficit_v1 weak80; }
contracts() { deficit_v1 contract20; deficit_v1 contract40; deficit_v1 contract60; }
deficits_v1() {
    weaks &
    contracts &
    wait
}
# A robust level gait (issue 32; docs/optimize.md, "Robust gaits"): the level
# recipe with --robust 8 (the plane and one scenario of each disturbance,
# the default sizes), from the shipped level gait, one seed.
robust() {
    stage -j 1 level_v2_robust 3201 "$LEVEL" --robust 8
}
# The two queues of the session that ran the version-2 inclines, the robust
# gait and the deficits, one core each (docs/runs/ensemble/README.md)
# (queue_a was ended in its robust search and its place taken by incline5's
# second seed, `sh examples/ensemble.sh -j 1 ... incline5_v1s 2942 -- OPTIONS`
# with the options of incline5_v1s.recipe, beside queue_b's first; then
# `run_chains.sh robust weaks`, the robust search resumed from its checkpoint)
queue_a() { incline_v1 20; incline_v1 15; robust; weaks; }
queue_b() { incline_v1 10; incline_v1 5; contracts; }
# the third seed at the ends of the paper's trends (load32, incline10, incline20),
# from the same starts as the condition's first two
# (the first two resume and stop at once; two conditions at a time)
extra() {
    stage -j 1 load32 2931,2932,2933 "$(best load24)" --load 32 &
    stage -j 1 incline10 2941,2942,2943 "$(best incline5)" --incline 10 &
    wait
    stage incline20 2941,2942,2943 "$(best incline15)" --incline 20
}
[ $# -gt 0 ] || set -- loads inclines extra
for part; do "$part"; done

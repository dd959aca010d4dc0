#!/bin/sh
# The chains of the ensemble (issue 29; docs/runs/ensemble/README.md): every
# other condition under model version 2, as the paper found them, each
# condition continued from the previous one's shipped gait (the lowest verified
# R among that condition's seeds; the first from the shipped level gait).
# Run from the repository's top directory:
#   nohup sh docs/runs/ensemble/run_chains.sh [loads|inclines|extra ...] &
# Two searches at a time (one core each); resumable (run it again).
set -eu
OPT=${OPTIMIZE:-build/optimize}
D=docs/runs/ensemble
# the level recipe (run_level.sh) with sigma-rel 0.02, as the level gait was continued
REC="--sigma-rel 0.02 --pop 16 --gens 150 --patience 60 --patience-tol 1e-4 --env integrator=rkc
     --env rtol=1e-4 --speed-band 1.45:1.55 --horizon 30 --verify-horizon 120"
LEVEL=$D/level_v2_cont_s2904.verified.txt    # the shipped level gait (src/default_params.def)

# best NAME: the verified best of NAME's searches with the lowest verified R
# (line 1 of each NAME_sS.verified.txt; ties to the lower seed)
best() {
    for f in "$D/$1"_s*.verified.txt; do
        [ -f "$f" ] || continue
        r=$(sed -n '1s/^# gait optimize: verified objective \([^ ]*\).*/\1/p' "$f")
        [ -n "$r" ] && printf '%s %s\n' "$r" "$f"
    done | sort -g -k1,1 -k2,2 | sed -n '1s/^[^ ]* //p'
}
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

#!/bin/sh
# Issue 30: a start from human walking. A tracking pre-search (optimize
# --track, docs/optimize.md "Tracking") from the shipped level gait, then the
# paper's objective, unchanged, from its best with the level recipe
# (run_level.sh), three seeds. Run from the repository's top directory:
#   nohup sh docs/runs/ensemble/run_track.sh [angles|all] &
# One search at a time (one core); resumable (run it again).
set -eu
OPT=${OPTIMIZE:-build/optimize}
D=docs/runs/ensemble
T=docs/runs/track
LEVEL=$D/level_v2_cont_s2904.verified.txt    # the shipped level gait
REC="--pop 16 --gens 150 --patience 60 --patience-tol 1e-4 --env integrator=rkc --env rtol=1e-4
     --speed-band 1.45:1.55"
E="sh examples/ensemble.sh -j 1 -o $OPT"
what=${1:-angles}
case $what in
angles) tseed=3001 seeds=2921,2922,2923 ;;
all) tseed=3002 seeds=2925,2926,2927 ;;
*) echo "usage: run_track.sh [angles|all]" >&2; exit 2 ;;
esac
# shellcheck disable=SC2086
{
# the pre-search: its key is the tracking objective (not a prediction)
$E $T "track_$what" "$tseed" -- --track "$what" --start "$LEVEL" --sigma-rel 0.03 $REC
# the prediction: the paper's objective from the tracked gait (its RKC best)
$E $D "level_v2_track_$what" "$seeds" -- --start "$T/track_${what}_s$tseed.txt" --sigma-rel 0.02 \
    $REC --horizon 30 --verify-horizon 120
}

#!/bin/sh
# Issue 30: a start from human walking. A tracking pre-search (optimize
# --track, docs/optimize.md "Tracking"), then the paper's objective, unchanged,
# from its best with the level recipe (run_level.sh), three seeds.
# Run from the repository's top directory:
#   nohup sh docs/runs/ensemble/run_track.sh [local|guess|all] &
#   local: the tracking pre-search from the shipped level gait (track_angles,
#          seed 3001; it stopped at once near its start: no predictive searches)
#   guess: the tracking pre-search from gait_params_guess (track_angles_guess,
#          seed 3011), then level_v2_track seeds 2921-2923 from its best
#   all:   the second variant, --track all (angles, moments and ground forces)
#          from gait_params_guess (track_all_guess, seed 3012), then
#          level_v2_trackall seeds 2924-2926 from its best, two at a time
#          (run in the session that shipped the deficits under version 2: the
#          pre-search alone, then 2924 and 2925 with -j 2 and 2926 by hand on
#          a free core, the same options; wall times in the .runs files)
# One search at a time (one core); resumable (run it again).
set -eu
OPT=${OPTIMIZE:-build/optimize}
D=docs/runs/ensemble
T=docs/runs/track
LEVEL=$D/level_v2_cont_s2904.verified.txt    # the shipped level gait
REC="--pop 16 --gens 150 --patience 60 --patience-tol 1e-4 --env integrator=rkc --env rtol=1e-4
     --speed-band 1.45:1.55"
E="sh examples/ensemble.sh -j 1 -o $OPT"
# shellcheck disable=SC2086
case ${1:-guess} in
local)
    $E $T track_angles 3001 -- --track angles --start "$LEVEL" --sigma-rel 0.03 $REC ;;
guess)
    # the pre-search from the guess: a longer budget (it must learn to walk first)
    $E $T track_angles_guess 3011 -- --track angles --from guess --sigma-rel 0.03 --pop 16 \
        --gens 300 --patience 80 --patience-tol 1e-4 --env integrator=rkc --env rtol=1e-4 \
        --speed-band 1.45:1.55
    # the prediction: the paper's objective from the tracked gait (its RKC best)
    $E $D level_v2_track 2921,2922,2923 -- --start "$T/track_angles_guess_s3011.txt" \
        --sigma-rel 0.02 $REC --horizon 30 --verify-horizon 120 ;;
all)
    $E $T track_all_guess 3012 -- --track all --from guess --sigma-rel 0.03 --pop 16 \
        --gens 300 --patience 80 --patience-tol 1e-4 --env integrator=rkc --env rtol=1e-4 \
        --speed-band 1.45:1.55
    sh examples/ensemble.sh -j 2 -o "$OPT" $D level_v2_trackall 2924,2925,2926 -- \
        --start "$T/track_all_guess_s3012.txt" --sigma-rel 0.02 $REC --horizon 30 --verify-horizon 120 ;;
*) echo "usage: run_track.sh [local|guess|all]" >&2; exit 2 ;;
esac

#!/bin/sh
# The level searches of the ensemble (issue 29; docs/runs/ensemble/README.md),
# run from the repository's top directory: nohup sh docs/runs/ensemble/run_level.sh &
# Two searches at a time (one core each); resumable (run it again).
set -eu
OPT=${OPTIMIZE:-build/optimize}
D=docs/runs/ensemble
# the level recipe: the paper's 10 s objective, every candidate continued to
# 30 s (--horizon), the best verified by fresh 120 s runs under DOPRI5 1e-5,
# 1e-7 and RKC 1e-4; RKC at rtol 1e-4 on the search path; early rejection on
REC="--pop 16 --gens 150 --patience 60 --patience-tol 1e-4 --env integrator=rkc --env rtol=1e-4
     --speed-band 1.45:1.55 --horizon 30 --verify-horizon 120"
# version 2 continued from the model study's M1 level gait, and from the guess
CONT2="--start docs/runs/model_study/level_M1_foot.verified.txt --sigma-rel 0.02"
GUESS="--from guess --sigma-rel 0.03"
# version 1 (the control): the same recipes, from the version-1 default
CONT1="--model docs/models/v1.txt --start docs/runs/v1/level.txt --sigma-rel 0.02"
GUESS1="--model docs/models/v1.txt --from guess --sigma-rel 0.03"
E="sh examples/ensemble.sh -j 2 -o $OPT"
# shellcheck disable=SC2086
{
# the pairs in this order, so that each model and start has two seeds early
$E $D level_v2_cont 2901,2902 -- $CONT2 $REC
$E $D level_v2_guess 2911,2912 -- $GUESS $REC
$E $D level_v1_cont 2901,2902 -- $CONT1 $REC
$E $D level_v1_guess 2911,2912 -- $GUESS1 $REC
$E $D level_v2_cont 2903,2904 -- $CONT2 $REC
$E $D level_v2_guess 2913,2914 -- $GUESS $REC
}

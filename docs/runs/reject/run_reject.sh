#!/bin/sh
# What early rejection buys (issue 33; docs/optimize.md, "Early rejection"):
# five seeds of the level recipe from the guess (where the searches' logs show
# rejection saves the most), each searched twice at the same time, with
# rejection on one core and --no-reject on the other, so that both see the
# same machine load. Run from the repository's top directory:
#   nohup sh docs/runs/reject/run_reject.sh &
# Resumable (run it again). The table: sh docs/runs/reject/table.sh.
# GENS=N caps each search at N generations (default 150, the level recipe's);
# the runs recorded here used GENS=40 (README.md).
set -eu
OPT=${OPTIMIZE:-build/optimize}
D=docs/runs/reject
GENS=${GENS:-150}
REC="--from guess --sigma-rel 0.03 --pop 16 --gens $GENS --patience 60 --patience-tol 1e-4
     --env integrator=rkc --env rtol=1e-4 --speed-band 1.45:1.55 --horizon 30 --verify-horizon 120"
for seed in 3301 3302 3303 3304 3305; do
    # shellcheck disable=SC2086
    sh examples/ensemble.sh -j 1 -o "$OPT" $D level_rej "$seed" -- $REC &
    # shellcheck disable=SC2086
    sh examples/ensemble.sh -j 1 -o "$OPT" $D level_norej "$seed" -- $REC --no-reject &
    wait
done

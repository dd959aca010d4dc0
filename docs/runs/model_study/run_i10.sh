#!/bin/sh
# The model study's 10 deg gaits to the study's budget (issue 23, third session), from this directory:
# M2 resumed to 100 generations (ended for time at 24), then M3 and M4 from M0's incline10 preset with
# the recipe of run_queue.sh (seed 2310); a search with a verified file and a finished log is skipped.
B=../../../build/optimize
$B --resume incline10_M2_stiff_ankle.ckpt --gens 100 --threads 1 >> incline10_M2_stiff_ankle.out 2>&1
for m in M3_wide_dorsiflexion M4; do
  n=incline10_$m
  if [ -f $n.ckpt ]; then $B --resume $n.ckpt --gens 100 --threads 1 >> $n.out 2>&1; continue; fi
  $B --model ../../models/$m.txt --from guess --start ../stable/incline10_2110.verified.txt --incline 10 \
    --seed 2310 --pop 16 --sigma-rel 0.02 --gens 100 --patience 60 --patience-tol 1e-4 \
    --env integrator=rkc --env rtol=1e-4 --speed-band 1.45:1.55 --horizon 60 --verify-horizon 120 \
    --threads 1 --out $n.txt --log $n.csv --checkpoint $n.ckpt --verify $n.verified.txt > $n.out 2>&1
done

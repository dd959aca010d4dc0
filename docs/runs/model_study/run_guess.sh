#!/bin/sh
# The model study's level searches from the initial guess (issue 23), one per variant and M0 as the
# control, from this directory: the level recipe of README.md with --from guess, sigma-rel 0.03 (the step
# that found the shipped default from the guess, docs/walking.md) and seed 2302, the study's budget of
# 100 generations. Two of these scripts may run at once (one per core): each claims a search with mkdir.
B=../../../build/optimize
for m in M0 M1_foot M2_stiff_ankle M3_wide_dorsiflexion M4; do
  n=guess_$m
  mkdir /tmp/gait_claim_$n 2>/dev/null || continue
  mo=""; [ $m != M0 ] && mo="--model ../../models/$m.txt"
  if [ -f $n.ckpt ]; then $B --resume $n.ckpt --gens 100 --threads 1 >> $n.out 2>&1; continue; fi
  $B $mo --from guess --duration 30 --seed 2302 --pop 16 \
    --sigma-rel 0.03 --gens 100 --patience 60 --patience-tol 1e-4 --env integrator=rkc --env rtol=1e-4 \
    --speed-band 1.45:1.55 --horizon 60 --verify-horizon 120 --threads 1 --out $n.txt \
    --log $n.csv --checkpoint $n.ckpt --verify $n.verified.txt > $n.out 2>&1
done

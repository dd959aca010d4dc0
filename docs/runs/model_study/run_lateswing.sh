#!/bin/sh
# A separate experiment of the model study (issue 23; not a variant): does a 10 deg gait that uses late
# swing do as well as one that does not? M0's incline10 preset with d_SWING lowered from 0.064 m to 0
# (lateswing10.start.txt: it walks 10 s, R 8.946 against 8.846, and enters late swing in 5 of 11 right
# swings), searched with exactly the 10 deg recipe of run_queue.sh (seed 2310, 100 generations).
B=../../../build/optimize
n=lateswing10_M0
if [ -f $n.ckpt ]; then exec $B --resume $n.ckpt --gens 100 --threads 1 >> $n.out 2>&1; fi
exec $B --from guess --start lateswing10.start.txt --incline 10 \
  --seed 2310 --pop 16 --sigma-rel 0.02 --gens 100 --patience 60 --patience-tol 1e-4 \
  --env integrator=rkc --env rtol=1e-4 --speed-band 1.45:1.55 --horizon 60 --verify-horizon 120 \
  --threads 1 --out $n.txt --log $n.csv --checkpoint $n.ckpt --verify $n.verified.txt > $n.out 2>&1

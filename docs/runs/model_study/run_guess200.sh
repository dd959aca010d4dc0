#!/bin/sh
# The searches from the initial guess (run_guess.sh) resumed to 200 generations: from the guess the first
# 100 generations mostly learn to walk in the speed band (docs/walking.md: M0's own search from the guess
# took about 1000 generations to R 2.84), so the from-guess searches get a budget of 200, the same for
# every variant. Two may run at once (one per core): each claims a search with mkdir, and waits while
# another process still runs it.
B=../../../build/optimize
left=1
while [ $left = 1 ]; do
  left=0
  for m in M0 M1_foot M2_stiff_ankle M3_wide_dorsiflexion M4; do
    n=guess_$m
    [ -d /tmp/gait_claim200_$n ] && continue
    if [ ! -f $n.ckpt ] || pgrep -f "$n\.(ckpt|txt)" > /dev/null; then left=1; continue; fi
    mkdir /tmp/gait_claim200_$n 2>/dev/null || continue
    $B --resume $n.ckpt --gens 200 --threads 1 >> $n.out 2>&1
  done
  [ $left = 1 ] && sleep 30
done

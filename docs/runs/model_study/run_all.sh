#!/bin/sh
# The third session's two queues on the two cores: run_i10.sh then run_guess.sh on one, run_guess.sh on
# the other (started by hand: nohup sh run_guess.sh &).
sh run_i10.sh
sh run_guess.sh

#!/bin/sh
# test_terrain_cli.sh BUILD - --terrain in the tools (docs/terrain.md): a step
# of 0 gives the level objective's 17 digits in eval, a 10 cm step-down
# makes the default gait fall (exit 1) in eval and report, the header and
# JSON name the terrain, a file of points is read and its errors are exit 3
# with the file's line, bad forms are exit 2 with the reason; simulate --svg
# draws the profile; optimize stores the terrain in its checkpoint and keeps
# it on --resume (and in its reproduce line), report and optimize check a
# terrain before running their helper; gait robustness, short. Run by `make test`.
suite=test_terrain_cli
. "$(dirname "$0")/cli_harness.sh" # build, gait, tmp, the counters; check, expect, finish

obj() { sed -n 's/^objective *\([^ ]*\) .*/\1/p' "$tmp/out"; }

# the same bits: no terrain, flat, a step of 0
check "eval level" 0 "$gait" eval --duration 3
level=$(obj)
check "eval --terrain flat" 0 "$gait" eval --duration 3 --terrain flat
expect "flat: the level objective" "[ '$(obj)' = '$level' ]"
check "eval --terrain step:0@1.5" 0 "$gait" eval --duration 3 --terrain step:0@1.5
expect "a step of 0: the level objective" "[ '$(obj)' = '$level' ]"
expect "the header names the step" "grep -q 'terrain step 0 m at 1.5 m' '$tmp/out'"
# a step-down that is walked, and one that is not
check "eval 4 mm down at 2 m" 0 "$gait" eval --duration 4 --terrain step:-0.004@2
expect "a step-down changes the objective" "[ '$(obj)' != '$level' ]"
check "eval 10 cm down at 5 m falls" 1 "$gait" eval --terrain step:-0.1@5
expect "the fall is after the step is reached (3.3 s)" \
    "awk '/^end/ { for (i = 1; i <= NF; i++) if (\$i == \"t\") t = \$(i + 2) } END { exit !(t > 3.3) }' '$tmp/out'"
check "eval --json names the terrain" 1 "$gait" eval --terrain step:-0.1@5 --json
expect "JSON terrain" "grep -q '\"terrain\": \"step -0.1 m at 5 m\"' '$tmp/out'"
# rough ground: the same for a seed
check "rough, seed 5" 0 "$gait" eval --duration 2 --terrain rough:0.002:0.5:5:1
r5=$(obj)
check "rough, seed 5 again" 0 "$gait" eval --duration 2 --terrain rough:0.002:0.5:5:1
expect "the same seed: the same objective" "[ '$(obj)' = '$r5' ]"
check "rough, seed 6" 0 "$gait" eval --duration 2 --terrain rough:0.002:0.5:6:1
expect "another seed: another objective" "[ '$(obj)' != '$r5' ]"
expect "the header describes rough ground" "grep -q 'terrain rough: heights in \[-0.002, 0.002\] m every 0.5 m from 1 m, seed 6' '$tmp/out'"
# a file of points, and its errors
printf '# a ramp\n0 0\n2 0\n4 0.004\n9 0.004\n' >"$tmp/t.txt"
check "eval --terrain file:" 0 "$gait" eval --duration 3 --terrain "file:$tmp/t.txt"
expect "the header says 4 points" "grep -q 'terrain 4 points, x 0 to 9 m, h 0 to 0.004 m' '$tmp/out'"
printf '0 0\n1 0.01\n0.5 0.02\n' >"$tmp/unsorted.txt"
check "unsorted points" 3 "$gait" eval --terrain "file:$tmp/unsorted.txt"
expect "named with the line" "grep -q 'unsorted.txt:3: x not above the previous point.*: .0.5 0.02.' '$tmp/err'"
printf '0 0\n1 nan\n' >"$tmp/nan.txt"
check "a nan height" 3 "$gait" eval --terrain "file:$tmp/nan.txt"
expect "not finite, line 2" "grep -q 'nan.txt:2: not finite' '$tmp/err'"
printf '0\n' >"$tmp/one.txt"
check "one number" 3 "$gait" eval --terrain "file:$tmp/one.txt"
expect "one number named" "grep -q 'one.txt:1: one number on the line' '$tmp/err'"
printf '# nothing\n' >"$tmp/empty.txt"
check "no points" 3 "$gait" eval --terrain "file:$tmp/empty.txt"
expect "no points named" "grep -q 'empty.txt: no points' '$tmp/err'"
awk 'BEGIN { for (i = 0; i <= 128; i++) print i, 0 }' >"$tmp/many.txt"
check "129 points" 3 "$gait" eval --terrain "file:$tmp/many.txt"
expect "too many points, line 129" "grep -q 'many.txt:129: more than GAIT_TERRAIN_MAXPOINT (128) points' '$tmp/err'"
check "a missing file" 3 "$gait" eval --terrain "file:$tmp/none.txt"
expect "cannot read" "grep -q 'cannot read .*none.txt' '$tmp/err'"
# bad forms
check "no position" 2 "$gait" eval --terrain step:-0.1
expect "the step's form" "grep -q 'a step is step:H@X' '$tmp/err'"
check "a step of 20 m" 2 "$gait" eval --terrain step:20@1
expect "its range" "grep -q 'step height out of range' '$tmp/err'"
check "rough without a seed" 2 "$gait" eval --terrain rough:0.01:0.5
check "a negative seed" 2 "$gait" eval --terrain rough:0.01:0.5:-1
check "a hexadecimal height" 2 "$gait" eval --terrain step:0x1p-4@1
expect "decimal only" "grep -q 'numbers on the command line are decimal' '$tmp/err'"
check "an unknown terrain" 2 "$gait" eval --terrain hills
expect "the forms listed" "grep -q 'unknown terrain (flat, step:H@X, rough:A:L:SEED' '$tmp/err'"
check "stability takes it too" 2 "$gait" stability --terrain hills
# the animation draws the profile
check "simulate --svg on a step" 1 "$gait" simulate --terrain step:-0.1@5 --duration 5 --svg "$tmp/s.svg" --quiet
expect "the ground is a polyline" "grep -q \"<polyline fill='none' stroke='#6d6552'\" '$tmp/s.svg'"
expect "with the step's two vertices" "grep -q '5.0000,0.0000 5.0010,-0.1000' '$tmp/s.svg'"
check "simulate --svg level" 0 "$gait" simulate --duration 1 --svg "$tmp/l.svg" --quiet
expect "level: the plane's line" "grep -q \"<line x1=\" '$tmp/l.svg'"
# report and optimize: checked first, passed on
check "report checks the terrain" 3 "$gait" report --terrain "file:$tmp/unsorted.txt"
check "report on a 10 cm step-down" 1 "$gait" report --terrain step:-0.1@5 --quiet --csv "$tmp/c.csv" --svg "$tmp/c.svg"
check "optimize checks the terrain" 2 "$gait" optimize --terrain step:1 --gens 1
check "optimize with a terrain file" 0 "$build/optimize" --from default --terrain "file:$tmp/t.txt" --gens 1 --pop 4 \
    --threads 1 --duration 1 --checkpoint "$tmp/ck.txt"
expect "the checkpoint holds the points" "grep -q '^terrain 1 4 ' '$tmp/ck.txt' && grep -q '^terrain_x ' '$tmp/ck.txt'"
expect "the reproduce line has --terrain" "grep -q 'reproduce.* --terrain .*t.txt' '$tmp/out'"
rm -f "$tmp/t.txt"
check "resume without the file" 0 "$build/optimize" --resume "$tmp/ck.txt" --gens 2 --threads 1
expect "resumed on the stored terrain" "grep -q '^terrain: 4 points, x 0 to 9 m' '$tmp/out'"
check "optimize, level" 0 "$build/optimize" --from default --gens 1 --pop 4 --threads 1 --duration 1 \
    --checkpoint "$tmp/ck0.txt"
expect "a level checkpoint has no terrain" "! grep -q '^terrain' '$tmp/ck0.txt'"
check "resume level" 0 "$build/optimize" --resume "$tmp/ck0.txt" --gens 2 --threads 1
expect "resumed level" "! grep -q '^terrain:' '$tmp/out'"

# gait robustness, short: every measure is printed, each bracketed
check "robustness, short" 0 "$gait" robustness --quick --seeds 1 --settle 3 --past 2 --rough-walk 2
expect "the step measures" "[ \$(grep -c '^  step \(down\|up\), met by the \(right\|left\) leg .*(fails at' '$tmp/out') -eq 4 ]"
expect "rough ground" "grep -q '^  amplitude A, seed 1 ' '$tmp/out' && grep -q '^  smallest over the seeds' '$tmp/out'"
expect "strength, both ways" "grep -q '^  weaker by ' '$tmp/out' && grep -q '^  stronger by ' '$tmp/out'"
check "robustness --json" 0 "$gait" robustness --quick --seeds 1 --settle 3 --past 2 --rough-walk 2 --json
expect "JSON" "grep -q '\"step_down_0\": {\"walked\": ' '$tmp/out' && grep -q '\"rough_min\": ' '$tmp/out'"
check "robustness refuses --terrain" 2 "$gait" robustness --terrain flat
check "robustness: a bad --seeds" 2 "$gait" robustness --seeds 17
check "robustness of a gait that falls" 1 "$gait" robustness --quick --incline 12

finish

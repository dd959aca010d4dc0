#!/bin/sh
# test_cli.sh BUILD - the command-line tool BUILD/gait: --help of every verb,
# exit codes (0 walked, 1 fell, 2 usage, 3 file, 4 budget, 127 helper not
# found), the invalid env field named with its range (also by walk and
# optimize),
# eval's objective bits against `presets --eval`, the files of `simulate`, and
# `optimize` / `report` running the built helpers. Run by `make test`.
suite=test_cli
. "$(dirname "$0")/cli_harness.sh" # build, gait, tmp, the counters; check, expect, finish

# help and usage
check "gait --help" 0 "$gait" --help
for v in eval simulate presets optimize report stability converge model; do
    check "$v --help" 0 "$gait" "$v" --help
    expect "$v --help prints its usage" "grep -q '^usage: gait $v' '$tmp/out'"
    expect "$v --help gives exit codes" "grep -q '^exit:' '$tmp/out'"
done
check "help eval" 0 "$gait" help eval
check "no verb" 2 "$gait"
check "unknown verb" 2 "$gait" frobnicate
check "unknown option" 2 "$gait" eval --frobnicate
check "missing value" 2 "$gait" eval --load
check "not a number" 2 "$gait" eval --load heavy
check "incline out of range (degrees)" 2 "$gait" eval --incline 50
expect "the range is given in degrees" "grep -q 'incline = 50 deg .* outside (-45, 45) deg' '$tmp/err'"
# the first invalid field, its value and its range (gait_env_invalid)
check "h_max out of range" 2 "$gait" eval --h-max 0.01
expect "h_max named with its range" "grep -q 'h_max = 0.01 is outside (0, 0.005\] s' '$tmp/err'"
check "atol out of range" 2 "$gait" eval --env atol=0
expect "atol named with its range" "grep -q 'atol = 0 is outside \[1e-15, 1\]' '$tmp/err'"
check "load out of range" 2 "$gait" eval --load -20
expect "load named with its range" "grep -q 'load = -20 is outside \[0, 1000\] kg' '$tmp/err'"
check "max_evals out of range" 2 "$gait" eval --max-evals 3
expect "max_evals named with its range" "grep -q 'max_evals = 3 is outside >= 7, or 0' '$tmp/err'"
check "an unknown env field" 2 "$gait" eval --env nope=1
expect "the unknown field is named" "grep -q \"no gait_env field 'nope'\" '$tmp/err'"
check "walk: incline out of range" 2 "$build/walk" --incline 50
expect "walk names the incline" "grep -q 'walk: invalid environment: incline = 50 deg' '$tmp/err'"
check "optimize: h_max out of range" 2 "$build/optimize" --env h_max=0.01 --gens 1 --pop 4
expect "optimize names h_max" "grep -q 'optimize: invalid environment: h_max = 0.01 is outside (0, 0.005\] s' '$tmp/err'"
# a budget stop is exit 4 and says it is not a fall
check "eval stopped by a budget" 4 "$gait" eval --duration 1 --max-evals 20000
expect "the budget stop is reported" "grep -q 'STOPPED, not a fall: out of derivative calls' '$tmp/out'"
check "eval --json of a budget stop" 4 "$gait" eval --duration 1 --max-evals 20000 --json
expect "JSON end is budget" "grep -q '\"end\": \"budget\"' '$tmp/out'"
check "unknown preset" 2 "$gait" eval --preset no-such-gait
check "missing parameter file" 3 "$gait" eval --params "$tmp/none.txt"
printf 'G_NO_SUCH 1\n' >"$tmp/bad.txt"
check "bad parameter file" 3 "$gait" eval --params "$tmp/bad.txt"
check "version" 0 "$gait" version
check "unknown integrator" 2 "$gait" eval --integrator euler
check "the RKC integrator" 0 "$gait" eval --integrator rkc --rtol 1e-4 --duration 0.5
check "simulate with RKC" 0 "$gait" simulate --integrator rkc --rtol 1e-4 --duration 0.5 --csv "$tmp/rkc.csv"
expect "RKC: 51 samples" "[ \$(wc -l <'$tmp/rkc.csv') -eq 54 ]"

# eval: the same objective bits as the preset evaluation (gait_eval)
check "eval 1 s" 0 "$gait" eval --duration 1 --json
obj=$(sed -n 's/.*"objective": \([^,]*\),.*/\1/p' "$tmp/out")
check "presets --eval level 1 s" 0 "$gait" presets --eval level --duration 1 --json
obj2=$(sed -n 's/.*"objective": \([^,]*\),.*/\1/p' "$tmp/out")
expect "eval and presets --eval agree to 17 digits ($obj, $obj2)" "[ -n '$obj' ] && [ '$obj' = '$obj2' ]"
check "eval text" 0 "$gait" eval --duration 1
expect "eval prints the objective" "grep -q '^objective  *$obj ' '$tmp/out'"
# a fall is exit 1 (the default gait falls within 2 s on a 12 deg slope)
check "eval of a fall" 1 "$gait" eval --incline 12 --duration 3
expect "the fall is reported" "grep -q 'FELL' '$tmp/out'"

# strides are counted over the whole run, however long (they used to stop
# at the 64th right heel strike): strides = right heel strikes - 3, the
# first two strides being left out; 72 s of a version-1 default (walks 200 s)
check "eval of a long run" 0 "$gait" eval --params docs/runs/level/root.txt --model docs/models/v1.txt --duration 72 --json
hs=$(sed -n 's/.*"heel_strikes_right": \([0-9]*\),.*/\1/p' "$tmp/out")
ns=$(sed -n 's/.*"strides": \([0-9]*\),.*/\1/p' "$tmp/out")
expect "a long run: $ns strides of $hs right heel strikes" "[ -n '$hs' ] && [ '$hs' -gt 66 ] && [ '$ns' -eq \$(($hs - 3)) ]"

# presets: listed, shown as a parameter file that reads back
check "presets" 0 "$gait" presets
expect "presets lists level" "grep -q '^level ' '$tmp/out'"
check "presets --show level" 0 "$gait" presets --show level
cp "$tmp/out" "$tmp/level.txt"
check "eval --params (the shown preset)" 0 "$gait" eval --params "$tmp/level.txt" --duration 1 --json
obj3=$(sed -n 's/.*"objective": \([^,]*\),.*/\1/p' "$tmp/out")
expect "a shown preset reads back to the same bits" "[ '$obj3' = '$obj' ]"
check "presets --show unknown" 2 "$gait" presets --show no-such-gait

# simulate: every format, 100 Hz by default, a window, a chosen rate
check "simulate all formats" 0 "$gait" simulate --duration 1 --csv "$tmp/t.csv" --mot "$tmp/t.mot" \
    --sto "$tmp/t.sto" --svg "$tmp/t.svg" --quiet
expect "CSV: a comment, names, units, 101 rows" "[ \$(wc -l <'$tmp/t.csv') -eq 104 ]"
expect "CSV: a units row" "sed -n 3p '$tmp/t.csv' | grep -q '^s,m,m,rad,'"
expect "mot: nRows=101" "grep -qx 'nRows=101' '$tmp/t.mot'"
expect "mot: inDegrees=yes" "grep -qx 'inDegrees=yes' '$tmp/t.mot'"
expect "sto: inDegrees=no" "grep -qx 'inDegrees=no' '$tmp/t.sto'"
expect "svg: animated" "grep -q '<animate ' '$tmp/t.svg'"
check "simulate a window at 20 Hz to stdout" 0 "$gait" simulate --duration 1 --rate 20 --from 0.5 \
    --csv - --degrees
expect "window: 11 rows from 0.5 s" "[ \$(wc -l <'$tmp/out') -eq 14 ] && sed -n 4p '$tmp/out' | grep -q '^0.5,'"
check "simulate with nothing to write" 2 "$gait" simulate --duration 1
check "simulate to an unwritable file" 3 "$gait" simulate --duration 0.2 --csv "$tmp/no/such/dir.csv"
check "simulate a fall still writes" 1 "$gait" simulate --incline 12 --duration 3 --mot "$tmp/f.mot" --quiet
expect "the fall's file" "[ -s '$tmp/f.mot' ]"

# optimize and report run the optimiser and the report linked into gait
check "optimize (2 generations)" 0 "$gait" optimize --gens 2 --pop 4 --threads 1 --duration 0.2 \
    --preset level --rtol 1e-5 --out "$tmp/best.txt"
expect "optimize wrote its best vector" "[ -s '$tmp/best.txt' ]"
check "optimize passes bad options back" 2 "$gait" optimize --pop 1
check "report" 0 "$gait" report --preset level --duration 3 --quiet --csv "$tmp/c.csv" --svg "$tmp/c.svg"
expect "report wrote its figure" "[ -s '$tmp/c.svg' ] && [ -s '$tmp/c.csv' ]"
mkdir "$tmp/alone"
cp "$gait" "$tmp/alone/gait"
# the report and the optimiser are linked into gait: a copy alone, with no
# gait-walk or gait-optimize beside it or on PATH, runs both
check "report from a gait alone" 0 env PATH=/nonexistent GAIT_WALK= "$tmp/alone/gait" report \
    --duration 0.5 --quiet --csv "$tmp/alone/c.csv" --svg "$tmp/alone/c.svg"
expect "its figure and table" "[ -s '$tmp/alone/c.svg' ] && [ -s '$tmp/alone/c.csv' ]"
check "optimize from a gait alone" 0 env PATH=/nonexistent GAIT_OPTIMIZE= "$tmp/alone/gait" optimize \
    --gens 1 --pop 4 --threads 1 --duration 0.2 --out "$tmp/alone/b.txt"
expect "its best vector, and the reproduce line names the verb" \
    "[ -s '$tmp/alone/b.txt' ] && grep -q '^reproduce.*: gait optimize --from guess' '$tmp/out'"
check "GAIT_WALK naming a missing program" 127 env GAIT_WALK="$tmp/no-such-walk" "$gait" report \
    --duration 0.5 --quiet --csv "$tmp/gw.csv" --svg "$tmp/gw.svg"
expect "the variable and its value named" "grep -q \"GAIT_WALK is '$tmp/no-such-walk', which cannot be run\" '$tmp/err' && [ ! -e '$tmp/gw.csv' ]"
check "GAIT_OPTIMIZE naming a missing program" 127 env GAIT_OPTIMIZE="$tmp/no-such-opt" "$gait" optimize --gens 1

# a later --preset replaces an earlier one whole, its model too
check "report --preset weak40 --preset level" 0 "$gait" report --preset weak40 --preset level --duration 0.5 \
    --csv "$tmp/pp2.csv" --svg "$tmp/pp2.svg"
expect "level's vector under model.md's model" "head -n 1 '$tmp/out' | grep -q 'walk: preset:level,' && ! head -n 1 '$tmp/out' | grep -q 'model'"
# a preset reaches the linked programs by name (preset:NAME), no temporary file
mkdir "$tmp/td"
check "report --preset weak40 (a model of its own)" 0 env TMPDIR="$tmp/td" "$gait" report --preset weak40 \
    --duration 0.5 --quiet --csv "$tmp/td.csv" --svg "$tmp/td.svg"
expect "no temporary file made" "[ -z \"\$(ls -A '$tmp/td')\" ]"
check "eval --params preset:load8" 0 "$gait" eval --params preset:load8 --duration 0.5
check "--params preset:NOPE is a file error" 3 "$gait" eval --params preset:nope --duration 0.5
expect "the preset named" "grep -q 'preset:nope: no such preset' '$tmp/err'"
check "optimize --start preset:level" 0 "$gait" optimize --from default --start preset:level --gens 1 \
    --pop 4 --threads 1 --duration 0.2 --out "$tmp/sp.txt"
expect "its reproduce line runs as printed" "grep -q '^reproduce.*: gait optimize --from default --start preset:level ' '$tmp/out'"

# walk --band: another speed of Bovi 2011 (fast: stride length 1.6665 m);
# medium is the default, byte for byte (the wall-time line aside)
check "walk --band fast" 0 "$build/walk" --band fast --duration 3 --csv "$tmp/w.csv" --svg "$tmp/w.svg"
expect "walk names the fast band" "grep -q '^gait cycle vs Bovi et al. 2011 (adults, fast speed, ~1.96 m/s' '$tmp/out'"
expect "walk prints the fast stride length" "grep -q '^  stride length (m) .* 1\.667 +/- 0\.140$' '$tmp/out'"
check "walk, no --band" 0 "$build/walk" --duration 3 --csv "$tmp/w.csv" --svg "$tmp/w.svg"
grep -v '^  wall time ' "$tmp/out" >"$tmp/walk_default.txt"
check "walk --band medium" 0 "$build/walk" --band medium --duration 3 --csv "$tmp/w.csv" --svg "$tmp/w.svg"
expect "--band medium is the default" "grep -v '^  wall time ' '$tmp/out' | cmp -s - '$tmp/walk_default.txt'"
check "walk --band nonsense" 2 "$build/walk" --band nonsense --duration 3 --csv "$tmp/w.csv" --svg "$tmp/w.svg"
expect "the valid bands are listed" "grep -q 'valid: very_slow, slow, natural, medium, fast' '$tmp/err'"

# the model as data (issue 22): --show round-trips to the same bits, edits
# change the result, errors are named with their line or field
check "model --show" 0 "$gait" model --show
cp "$tmp/out" "$tmp/model.txt"
tail -n +2 "$tmp/model.txt" > "$tmp/model.txt.body"
check "eval --duration 1" 0 "$gait" eval --duration 1
grep '^objective' "$tmp/out" >"$tmp/obj_default.txt"
check "eval --model (the shown default)" 0 "$gait" eval --duration 1 --model "$tmp/model.txt"
expect "the shown model gives the same bits" "grep '^objective' '$tmp/out' | cmp -s - '$tmp/obj_default.txt'"
sed 's/^mtu\.SOL\.fmax .*/mtu.SOL.fmax 1600/' "$tmp/model.txt" >"$tmp/weak.txt"
check "eval --model (weak soleus)" 0 "$gait" eval --duration 1 --model "$tmp/weak.txt"
expect "an edited model changes the objective" "! grep '^objective' '$tmp/out' | cmp -s - '$tmp/obj_default.txt'"
printf 'gravity 9.81\nmtu.SOL.fmax 1,5\n' >"$tmp/bad.txt"
check "model --check: comma decimal" 3 "$gait" model --check --model "$tmp/bad.txt"
expect "the line, the word and the reason" "grep -q \"bad.txt:2: '1,5' is not a number (use '.' as the decimal point)\" '$tmp/err'"
printf 'mtu.SOL.fmx 1\n' >"$tmp/bad.txt"
check "eval --model: unknown field" 3 "$gait" eval --model "$tmp/bad.txt"
expect "unknown field named" "grep -q 'bad.txt:1: unknown model field' '$tmp/err'"
printf 'mtu.SOL.fmax -1\n' >"$tmp/bad.txt"
check "eval --model: out of range" 2 "$gait" eval --model "$tmp/bad.txt"
expect "the line, the field, its value and its range" "grep -q 'bad.txt:1: model field mtu.SOL.fmax = -1 out of range (allowed: (0, 1e5\] N)' '$tmp/err'"
check "optimize --model (1 generation)" 0 "$build/optimize" --gens 1 --pop 4 --threads 1 --duration 0.2 \
    --model "$tmp/weak.txt" --checkpoint "$tmp/m.ckpt"
expect "the checkpoint records the model" "grep -q '^model_file $tmp/weak.txt\$' '$tmp/m.ckpt'"
check "simulate (default model)" 0 "$gait" simulate --duration 1 --csv "$tmp/m0.csv"
grep 'objective' "$tmp/err" >"$tmp/sim_default.txt"
check "simulate --model (weak soleus)" 0 "$gait" simulate --duration 1 --model "$tmp/weak.txt" --csv "$tmp/m1.csv"
expect "simulate runs the model it is given" "! grep 'objective' '$tmp/err' | cmp -s - '$tmp/sim_default.txt'"
# a preset's model (gait_preset_spec): model.md's for the paper's presets
check "model --show --preset level" 0 "$gait" model --show --preset level
expect "level's model is model.md's" "tail -n +2 '$tmp/out' | cmp -s - '$tmp/model.txt.body'"
check "model --preset: unknown preset" 2 "$gait" model --show --preset nope
expect "the preset named" "grep -q \"no preset 'nope'\" '$tmp/err'"
# the deficit presets carry the model of their docs/models file (docs/models/v1/
# for a preset of model version 1, as its description says), and every verb
# evaluates them with it
for p in $("$gait" presets | awk 'NR > 1 && ($1 ~ /^weak/ || $1 ~ /^contract/) { print $1 }'); do
    mf=docs/models/$p.txt
    "$gait" presets | awk -v p="$p" '$1 == p' | grep -q 'model version 1' && mf=docs/models/v1/$p.txt
    check "model --show --preset $p" 0 "$gait" model --show --preset "$p"
    tail -n +2 "$tmp/out" > "$tmp/pm.txt"
    check "model --show --model $mf" 0 "$gait" model --show --model "$mf"
    expect "preset $p's model is $mf" "tail -n +2 '$tmp/out' | cmp -s - '$tmp/pm.txt'"
    check "presets --show $p" 0 "$gait" presets --show "$p"
    cp "$tmp/out" "$tmp/pp.txt"
    check "eval --preset $p" 0 "$gait" eval --preset "$p" --duration 2
    grep '^objective' "$tmp/out" > "$tmp/po1.txt"
    check "eval $p by hand" 0 "$gait" eval --params "$tmp/pp.txt" --model "$mf" --duration 2
    expect "preset $p = its vector with its model" "grep '^objective' '$tmp/out' | cmp -s - '$tmp/po1.txt'"
    "$gait" eval --params "$tmp/pp.txt" --duration 2 > "$tmp/out" 2>&1
    expect "preset $p without its model is another run" "! grep '^objective' '$tmp/out' | cmp -s - '$tmp/po1.txt'"
    check "optimize --preset $p: its model by name" 0 "$gait" optimize --preset "$p" --gens 1 --pop 4 \
        --threads 1 --duration 0.3 --out "$tmp/op.txt"
    expect "the search ran $p's model, and its reproduce line names it" \
        "grep -q '^model: preset:$p ' '$tmp/out' && grep -q '^reproduce.* --model preset:$p ' '$tmp/out'"
    check "optimize --preset $p --model F: refused" 2 "$gait" optimize --preset "$p" --model "$tmp/pm.txt" --gens 1
    expect "the reason given" "grep -q 'has a model of its own' '$tmp/err'"
    check "report --preset $p (its model by name)" 0 "$gait" report --preset "$p" --duration 1 --csv "$tmp/rp.csv" --svg "$tmp/rp.svg"
    expect "report ran $p's model" "head -n 1 '$tmp/out' | grep -q ', model '"
done
# walk and report take --model
check "report --model (weak soleus)" 0 "$gait" report --duration 1 --model "$tmp/weak.txt" --csv "$tmp/r.csv" --svg "$tmp/r.svg"
expect "report names its model" "head -n 1 '$tmp/out' | grep -q 'model $tmp/weak.txt'"
printf 'mtu.SOL.fmx 1\n' >"$tmp/bad3.txt"
check "report --model -: refused" 2 "$gait" report --model - --duration 1
check "report --model: unknown field" 3 "$gait" report --duration 1 --model "$tmp/bad3.txt"
check "walk --model: unreadable" 3 "$build/walk" --duration 1 --model "$tmp/none.txt"
check "walk --model: out of range" 2 "$build/walk" --duration 1 --model "$tmp/bad.txt"
# swing: late-swing use
check "swing (1 s)" 0 "$build/swing" --duration 1
expect "swing reports both legs" "grep -q '^right leg' '$tmp/out' && grep -q '^left  leg' '$tmp/out'"
check "swing --params missing" 3 "$build/swing" --params "$tmp/none.txt"
check "swing --incline x" 2 "$build/swing" --incline x
# pushes and stability (issue 21)
check "eval --push" 1 "$gait" eval --duration 4 --push 3000:1
check "eval --push bad" 2 "$gait" eval --push 30
check "stability --quick --cap 12" 0 "$gait" stability --quick --cap 12
expect "three walk times" "[ \$(grep -c 'walked at 12.00 s' '$tmp/out') -eq 3 ]"
check "stability --strides 2" 2 "$gait" stability --strides 2
# beyond a long: refused before the conversion (undefined behaviour otherwise)
check "stability --strides 1e300" 2 "$gait" stability --strides 1e300
check "stability --strides 4.5" 2 "$gait" stability --strides 4.5
# the verdict (issue 35) says what holds and what is not shown: stable
# (exit 0), walks but a converged multiplier not shown (exit 6), falls (exit
# 1); a version-1 gait (committed files) over 5 s, so that it is quick
v1="--params docs/runs/level/root.txt --model docs/models/v1.txt --cap 5"
check "stability: stable" 0 "$gait" stability $v1 --settle 3 --strides 4
expect "verdict: stable, with the estimates" "grep -q '^verdict: stable: walks 5 s under all three settings, and the three multiplier estimates agree below 0.95 (0\.[0-9]*, 0\.[0-9]*, 0\.[0-9]*)' '$tmp/out'"
check "stability: walks, the multiplier not converged" 6 "$gait" stability $v1 --settle 4 --strides 3
expect "verdict: what holds and what is not shown" "grep -q '^verdict: walks 5 s under all three settings; not shown: a converged multiplier (the three estimates .* differ by [0-9.]*, more than 0.10)' '$tmp/out'"
expect "no 'NOT stable'" "! grep -q 'NOT stable' '$tmp/out'"
check "stability: falls" 1 "$gait" stability --incline 12 --cap 20 --quick
expect "verdict: the falls named" "grep -q '^verdict: falls: DOPRI5 rtol 1e-5 at [0-9.]* s, DOPRI5 rtol 1e-7 at [0-9.]* s, RKC rtol 1e-4 at [0-9.]* s (the cap is 20 s)' '$tmp/out'"
check "stability --help: the verdicts and exit 6" 0 "$gait" stability --help
expect "stability --help documents exit 6" "grep -q '6 walks the cap under all three' '$tmp/out'"

# ------------------------------------------- what a new user trips on
# one exit-code table (docs/cli.md), in gait --help too
check "gait --help (exit codes)" 0 "$gait" --help
for c in 0 1 2 3 4 5 6 127; do
    expect "gait --help lists exit code $c" "grep -q '^  $c  ' '$tmp/out'"
done
# every verb checks its environment the same way: exit 2, the field named
# with its range, before anything runs (presets used to score it as a fall)
check "presets --eval --duration 5000" 2 "$gait" presets --eval --duration 5000
expect "presets names duration with its range" "grep -q 'presets: invalid environment: duration = 5000 is outside (0, 3600\] s' '$tmp/err'"
expect "presets evaluated nothing" "! grep -q 'FELL' '$tmp/out'"
check "presets --eval --duration 0" 2 "$gait" presets --eval level --duration 0
check "presets --duration abc" 2 "$gait" presets --eval level --duration abc
for v in eval simulate stability converge; do
    if [ "$v" = simulate ]; then set -- --csv "$tmp/never.csv"; else set --; fi
    check "$v: duration out of range" 2 "$gait" "$v" --duration 5000 "$@"
    expect "$v names duration with its range" "grep -q '$v: invalid environment: duration = 5000 is outside (0, 3600\] s' '$tmp/err'"
done
check "report: duration out of range" 2 "$gait" report --duration 5000
expect "report (walk) names duration" "grep -q 'invalid environment: duration = 5000 is outside (0, 3600\] s' '$tmp/err'"
check "optimize: duration out of range" 2 "$gait" optimize --duration 5000 --gens 1
expect "optimize names duration" "grep -q 'invalid environment: duration = 5000 is outside (0, 3600\] s' '$tmp/err'"
# parse errors say what is wrong, with the line and the word
perr() { # perr DESCRIPTION TEXT EXPECTED-MESSAGE (after "FILE:LINE: ")
    printf "$2" >"$tmp/perr.txt"
    check "parse error: $1" 3 "$gait" eval --duration 0.1 --params "$tmp/perr.txt"
    expect "parse error: $1: says so" "grep -qF -- \"perr.txt:$3\" '$tmp/err'"
}
perr "unknown name" 'G_SOL 1\nG_NOPE 1\n' "2: unknown design variable 'G_NOPE'"
perr "comma" '# c\nG_SOL 1,25\n' "2: '1,25' is not a number (use '.' as the decimal point)"
perr "nan" 'G_SOL nan\n' "1: 'nan' is not finite"
perr "inf" 'G_SOL -inf\n' "1: '-inf' is not finite"
perr "1e400" 'G_SOL 1e400\n' "1: value 1e400 out of range"
perr "trailing text" 'G_SOL 1 2\n' "1: trailing text after the value: '2'"
perr "no value" 'G_SOL\n' "1: no value after 'G_SOL'"
perr "binary" 'G_SOL 1\n\177ELF\001\002\n' "2: a NUL or control byte (binary data, not a text file)"
# model files: the line and the word at fault, and the reason as for a parameter file
merr() { # merr DESCRIPTION TEXT EXPECTED-EXIT EXPECTED-MESSAGE (after "FILE:")
    printf "$2" >"$tmp/merr.txt"
    check "model error: $1" "$3" "$gait" model --check --model "$tmp/merr.txt"
    expect "model error: $1: says so" "grep -qF -- \"merr.txt:$4\" '$tmp/err'"
}
merr "unknown field" 'gravity 9.81\ngravty 9.81\n' 3 "2: unknown model field 'gravty' (gait model --show lists them)"
merr "comma" 'mtu.SOL.fmax 1,5\n' 3 "1: '1,5' is not a number (use '.' as the decimal point)"
merr "nan" 'mtu.SOL.fmax nan\n' 3 "1: 'nan' is not finite (nan and inf are not values)"
merr "1e400" 'mtu.SOL.fmax 1e400\n' 3 "1: value 1e400 out of range (beyond the largest double, about 1.8e308)"
merr "trailing text" '# c\nmtu.SOL.fmax 1 2\n' 3 "2: trailing text after the value: '2'"
merr "no value" 'mtu.SOL.fmax\n' 3 "1: no value after 'mtu.SOL.fmax'"
merr "not an integer" 'mtu.SOL.lever0.joint 1.5\n' 3 "1: '1.5' is not an integer"
merr "out of range, with its line" '# c\nmtu.SOL.fmax 2000\nmtu.SOL.fmax -7\n' 2 "3: model field mtu.SOL.fmax = -7 out of range (allowed: (0, 1e5] N)"
printf 'mtu.SOL.fmax 1,5\n' >"$tmp/merr.txt"
check "walk --model: the word" 3 "$build/walk" --model "$tmp/merr.txt" --csv "$tmp/w.csv" --svg "$tmp/w.svg"
expect "walk quotes the word" "grep -qF \"walk: $tmp/merr.txt:1: '1,5' is not a number\" '$tmp/err'"
check "walk: parse error" 3 "$build/walk" --params "$tmp/perr.txt" --duration 1 --csv "$tmp/w.csv" --svg "$tmp/w.svg"
expect "walk gives the reason" "grep -q 'perr.txt:2: a NUL or control byte' '$tmp/err'"
# the helpers' files are checked first: exit 3 as in eval
check "optimize --params missing" 3 "$gait" optimize --params "$tmp/none.txt" --gens 1
expect "optimize: cannot read" "grep -q 'optimize: cannot read .*none.txt' '$tmp/err'"
# the helpers' messages name the verb the user typed (GAIT_PROGNAME from the
# front end), and their own name when run by themselves
expect "gait optimize: names the verb" "grep -q '^gait optimize: cannot read .*none.txt' '$tmp/err'"
check "optimize itself: --start missing" 3 "$build/optimize" --start "$tmp/none.txt" --gens 1
expect "optimize itself: names itself" "grep -q '^optimize: cannot read .*none.txt' '$tmp/err'"
check "report: incline out of range" 2 "$gait" report --incline 50
expect "gait report: names the verb" "grep -q '^gait report: invalid environment: incline = 50 deg' '$tmp/err'"
check "optimize: h_max out of range, through gait" 2 "$gait" optimize --h-max 0.01 --gens 1 --pop 4
expect "gait optimize: names the verb (env)" "grep -q '^gait optimize: invalid environment: h_max = 0.01' '$tmp/err'"
expect "no message of the helper's own name" "! grep -q '^optimize:' '$tmp/err'"
check "report --params missing" 3 "$gait" report --params "$tmp/none.txt"
check "report --params invalid" 3 "$gait" report --params "$tmp/perr.txt"
expect "report gives the reason" "grep -q 'report: .*perr.txt:2: a NUL or control byte' '$tmp/err'"
check "optimize --model missing" 3 "$gait" optimize --model "$tmp/none.txt" --gens 1
check "optimize --resume missing" 3 "$gait" optimize --resume "$tmp/none.ckpt"
check "walk --params missing" 3 "$build/walk" --params "$tmp/none.txt"
check "report of a fall" 1 "$gait" report --incline 12 --duration 3 --quiet --csv "$tmp/c.csv" --svg "$tmp/c.svg"
# numbers on the command line are decimal (issue 35): --load 0x10 is not 16 kg
for v in eval simulate stability converge optimize report; do
    case $v in
    simulate) set -- --csv "$tmp/h.csv" ;;
    optimize) set -- --gens 1 ;;
    report) set -- --csv "$tmp/h.csv" --svg "$tmp/h.svg" ;;
    *) set -- ;;
    esac
    check "$v --load 0x10: refused" 2 "$gait" "$v" --load 0x10 --duration 0.1 "$@"
    expect "$v: a hexadecimal number, said" "grep -q -- '--load 0x10: a hexadecimal number; numbers on the command line are decimal' '$tmp/err'"
done
check "eval --env load=0X1p4: refused" 2 "$gait" eval --env load=0X1p4
expect "the decimal value given" "grep -q 'numbers on the command line are decimal (write 16)' '$tmp/err'"
check "eval --push 0x64:1: refused" 2 "$gait" eval --push 0x64:1
check "presets --duration 0x1: refused" 2 "$gait" presets --eval level --duration 0x1
check "stability --cap 0x10: refused" 2 "$gait" stability --cap 0x10
check "walk --load 0x10: refused" 2 "$build/walk" --load 0x10 --csv "$tmp/h.csv" --svg "$tmp/h.svg"
# messages of the environment options
check "--env max_steps=-5" 2 "$gait" eval --env max_steps=-5
expect "max_steps: out of range, with its range" "grep -q 'max_steps=-5: out of range (an integer field: 0 to 2147483647); max_steps is >= 1, or 0' '$tmp/err'"
check "--max-evals 2.5" 2 "$gait" eval --max-evals 2.5
expect "max_evals: not a whole number" "grep -q 'max-evals 2.5: not a whole number' '$tmp/err'"
check "--integrator euler" 2 "$gait" eval --integrator euler
expect "the integrators are listed" "grep -q 'unknown integrator (dopri5 or rkc' '$tmp/err'"
check "--env duration=1,5" 2 "$gait" eval --env duration=1,5
expect "use '.'" "grep -q \"not a number (use '.' as the decimal point)\" '$tmp/err'"
# a reference run with small steps: h_init follows a lowered h_max
check "--env h_max=5e-6" 0 "$gait" eval --env h_max=5e-6 --duration 0.002
check "--env h_max=5e-6 with h_init=1e-4" 2 "$gait" eval --env h_max=5e-6 --env h_init=1e-4 --duration 0.002
expect "h_init: lower it too" "grep -q 'h_init = 0.0001 is above h_max = 5e-06.*--env h_init=5e-06' '$tmp/err'"
# no silent empty output: checked before the run
check "simulate --svg-frame 999" 2 "$gait" simulate --duration 1 --svg-frame 999 --svg "$tmp/frame.svg"
expect "the frame range is given" "grep -q 'svg-frame 999 is past the last frame: .* 26 frames' '$tmp/err'"
check "simulate --svg-frame 3" 0 "$gait" simulate --duration 0.3 --svg-frame 3 --svg "$tmp/frame3.svg"
expect "one frame is a picture, not an animation" "grep -q 'frame3.svg (SVG picture of frame 3, t = 0.120 s; not animated)' '$tmp/err' && ! grep -q '<animate' '$tmp/frame3.svg'"
check "simulate --svg" 0 "$gait" simulate --duration 0.3 --svg "$tmp/anim.svg"
expect "the whole run is the animation" "grep -q 'anim.svg (animated SVG, 31 samples)' '$tmp/err'"
expect "no blank picture" "[ ! -e '$tmp/frame.svg' ]"
check "simulate --from 12 --to 15" 2 "$gait" simulate --from 12 --to 15 --csv "$tmp/late.csv"
expect "the window is refused" "grep -q 'from 12 s is after the end of the run (duration 10 s)' '$tmp/err'"
expect "no empty CSV" "[ ! -e '$tmp/late.csv' ]"
check "simulate: unwritable, found before the run" 3 "$gait" simulate --csv "$tmp/no/such/dir.csv"
expect "before the run" "grep -q 'nothing was simulated' '$tmp/err' && ! grep -q 'reached the duration' '$tmp/err'"
check "simulate: a fall before --from" 1 "$gait" simulate --incline 12 --duration 3 --from 2.5 --csv "$tmp/f.csv"
expect "a fall before the window: said, no file" "grep -q 'before --from 2.5 s: no sample, no file written' '$tmp/err' && [ ! -e '$tmp/f.csv' ]"
check "simulate: an existing file kept when the check fails" 2 "$gait" simulate --from 12 --csv "$tmp/t.csv"
expect "the file is untouched" "[ \$(wc -l <'$tmp/t.csv') -eq 104 ]"
# units: the start transient marked in the CSV, the effort's mass, real time
check "simulate 3 s" 0 "$gait" simulate --duration 3 --quiet --csv "$tmp/tr.csv"
expect "CSV: the start transient" "head -1 '$tmp/tr.csv' | grep -q '^# gait .*the first 2 strides, t < [0-9.]* s (the 3rd right heel strike), are the start transient'"
check "eval --load 8 (units)" 0 "$gait" eval --preset load8 --duration 2
expect "J_effort per kg of body + load" "grep -q 'J_effort .*per kg of body + load: 88 kg' '$tmp/out'"
expect "metabolic per kg of the body" "grep -q 'metabolic .*per kg of the 80 kg body, not the load' '$tmp/out'"
expect "wall time as x real time" "grep -q 'x real time: simulated s per wall s' '$tmp/out'"
# progress: never on a pipe; on a terminal, on stderr
check "eval: no progress in a pipe" 0 "$gait" eval --duration 1
expect "stderr is empty" "[ ! -s '$tmp/err' ]"
if command -v script >/dev/null 2>&1 && script -qc true /dev/null >/dev/null 2>&1; then
    script -qc "'$gait' eval --preset load8 --duration 60 >/dev/null" /dev/null >"$tmp/tty" 2>&1
    expect "eval: progress on a terminal" "grep -q 'simulated [0-9.]* of 60 s' '$tmp/tty'"
else
    echo "test_cli: script(1) not available, the progress line is not checked"
fi
# the man page: renders without warnings, every verb and exit code in it
if command -v groff >/dev/null 2>&1; then
    expect "docs/gait.1 renders without warnings" "[ -z \"\$(groff -man -ww -z docs/gait.1 2>&1)\" ]"
fi
for v in eval simulate presets stability converge model optimize report version; do
    expect "docs/gait.1 has verb $v" "grep -q '^\\.SS $v\$' docs/gait.1"
done
for c in 0 1 2 3 4 5 6 127; do
    expect "docs/gait.1 has exit code $c" "grep -q '^\\.B $c\$' docs/gait.1"
done

# the optimiser itself: an unknown option is named as one, a missing --start file is a file error
check "optimize --bogus" 2 "$build/optimize" --bogus
expect "optimize names the unknown option" "grep -q \"unknown option '--bogus'\" '$tmp/err'"
check "optimize --start missing" 3 "$build/optimize" --start "$tmp/no/such/start.txt" --gens 1

# --push (issue 35): taken by eval, simulate, stability and converge (their
# --help and the man page say so), refused by optimize and report; a value
# out of range is named with it; a push with no effect is named; the text
# header, the JSON and simulate's CSV header record it
for v in eval simulate stability converge; do
    check "$v --help" 0 "$gait" "$v" --help
    expect "$v --help lists --push" "grep -q '^  --push F:T\[:D\]' '$tmp/out'"
done
check "report --push: refused" 2 "$gait" report --push 100:1 --duration 1
expect "report says why" "grep -q 'report: --push is not an option of report' '$tmp/err'"
check "optimize --push: refused" 2 "$gait" optimize --push 100:1 --gens 1
expect "optimize says why" "grep -q 'optimize: --push is not an option of optimize' '$tmp/err'"
check "optimize --env push_fx: refused" 2 "$gait" optimize --env push_fx=100 --gens 1
expect "docs/gait.1: --push for the four verbs only" "grep -A16 'push \" F:T' docs/gait.1 | grep -q 'refuse it'"
check "eval --push out of range (force)" 2 "$gait" eval --push 200000:1 --duration 1
expect "the force's value" "grep -q 'push_fx = 200000 is outside \[-1e5, 1e5\] N' '$tmp/err'"
check "eval --push out of range (start)" 2 "$gait" eval --push 100:5000 --duration 1
expect "the start's value" "grep -q 'push_start = 5000 is outside \[0, 3600\] s' '$tmp/err'"
check "eval --push after the end" 0 "$gait" eval --push 100:2 --duration 1
expect "no effect: after the end" "grep -q 'eval: note: the push 100 N forward from 2 s for 0.1 s has no effect: it starts at or after the end of the run at 1 s' '$tmp/err'"
check "eval --push of zero duration" 0 "$gait" eval --push 100:0.5:0 --duration 1
expect "no effect: 0 s" "grep -q 'note: the push .* has no effect: it lasts 0 s' '$tmp/err'"
check "eval --push of zero force" 0 "$gait" eval --push 0:0.5 --duration 1
expect "no effect: no force" "grep -q 'note: the push .* has no effect: its force is 0' '$tmp/err'"
check "simulate --push after the end" 0 "$gait" simulate --push 100:2 --duration 1 --csv "$tmp/p.csv"
expect "simulate names it" "grep -q 'simulate: note: the push .* has no effect' '$tmp/err'"
check "stability --push of zero duration" 0 "$gait" stability --quick --cap 1 --push 100:0.5:0
expect "stability names it" "grep -q 'stability: note: the push .* has no effect: it lasts 0 s' '$tmp/err'"
check "eval --push (a push in the run)" 0 "$gait" eval --push 150:0.5 --duration 1
expect "the text header records the push" "head -1 '$tmp/out' | grep -q '; push 150 N forward from 0.5 s for 0.1 s\$'"
expect "an applied push is not noted" "[ ! -s '$tmp/err' ]"
check "eval --push --json" 0 "$gait" eval --push 150:0.5 --duration 1 --json
expect "the JSON records the push" "grep -q '\"push_fx\": 150, \"push_fy\": 0, \"push_start\": 0.5, \"push_duration\": 0.1' '$tmp/out'"
check "eval --json without a push" 0 "$gait" eval --duration 0.2 --json
expect "the JSON has push 0" "grep -q '\"push_fx\": 0, \"push_fy\": 0, \"push_start\": 0, \"push_duration\": 0,' '$tmp/out'"
check "simulate --push" 0 "$gait" simulate --push 150:0.5 --duration 1 --quiet --csv "$tmp/p.csv"
expect "the CSV header records the push" "head -1 '$tmp/p.csv' | grep -q 'simulate: the default gait; push 150 N forward from 0.5 s for 0.1 s;'"
check "stability --push" 0 "$gait" stability --quick --cap 1 --push 150:0.5
expect "the stability header records the push" "head -1 '$tmp/out' | grep -q '; push 150 N forward from 0.5 s for 0.1 s\$'"

# ------------------------------------- empty input is not the default (issue 35)
# an empty parameter or model input (nothing, or blank lines and comments
# only: an empty pipe) is exit 3 with its own message, for every verb
: >"$tmp/empty.txt"
printf '# only a comment\n\n   \n' >"$tmp/comments.txt"
for v in eval simulate stability converge optimize report; do
    case $v in
    simulate) set -- --duration 0.1 --csv "$tmp/e.csv" ;;
    stability) set -- --quick --cap 0.1 ;;
    optimize) set -- --gens 1 --pop 4 --duration 0.1 ;;
    report) set -- --duration 0.1 --csv "$tmp/e.csv" --svg "$tmp/e.svg" ;;
    *) set -- --duration 0.1 ;;
    esac
    check "$v --params - (empty)" 3 sh -c '"$0" "$@" --params - </dev/null' "$gait" "$v" "$@"
    expect "$v: the empty input named" "grep -q 'standard input: empty parameter file: no \"name value\" line (no text)' '$tmp/err'"
    check "$v --params (comments only)" 3 "$gait" "$v" "$@" --params "$tmp/comments.txt"
    expect "$v: comments only said" "grep -q 'comments.txt: empty parameter file: .*blank lines and comments only' '$tmp/err'"
    if [ "$v" != optimize ] && [ "$v" != report ]; then # --model - is not passed on to a helper
        check "$v --model - (empty)" 3 sh -c '"$0" "$@" --model - </dev/null' "$gait" "$v" "$@"
        expect "$v: the empty model named" "grep -q 'standard input: empty model file' '$tmp/err'"
    fi
    check "$v --model (empty file)" 3 "$gait" "$v" "$@" --model "$tmp/empty.txt"
    expect "$v: the empty model file named" "grep -q 'empty.txt: empty model file: no \"name value\" line (no text)' '$tmp/err'"
done
check "model --check (empty file)" 3 "$gait" model --check --model "$tmp/empty.txt"
check "model --show --model - (empty)" 3 sh -c '"$0" model --show --model - </dev/null' "$gait"
check "the issue's pipe" 3 sh -c '"$0" presets --show nope 2>/dev/null | "$0" eval --params -' "$gait"
check "walk --params (empty)" 3 "$build/walk" --params "$tmp/empty.txt" --csv "$tmp/w.csv" --svg "$tmp/w.svg"
check "walk --model (comments only)" 3 "$build/walk" --model "$tmp/comments.txt" --csv "$tmp/w.csv" --svg "$tmp/w.svg"
check "swing --params (empty)" 3 "$build/swing" --params "$tmp/empty.txt"
check "optimize --model (empty)" 3 "$build/optimize" --model "$tmp/empty.txt" --gens 1

# ------------------------------------------- output files (issue 35)
# every tool that writes (simulate, walk, report, optimize --out, --checkpoint,
# --verify, --log, gait optimize, results --out): a missing directory, a
# symbolic link, a fifo, a directory and an unwritable file are refused
# before any work (exit 3, the path named) and are still what they were; a
# character device is written into, never replaced; a failed final write
# (a /dev/full) is exit 3 with no success message (examples/outfile.h)
od=$tmp/outs
mkdir "$od" "$od/dir"
printf 'kept\n' >"$od/target"
ln -s target "$od/link"
mkfifo "$od/fifo"
to=
if command -v timeout >/dev/null 2>&1; then to="timeout 120"; fi # a fifo used to block
if [ "$(id -u)" -eq 0 ]; then
    # a tool that replaced a device would replace the system's: copies of them
    devnull= devfull=
    if mknod "$od/null" c 1 3 2>/dev/null && mknod "$od/full" c 1 7 2>/dev/null &&
       echo x >"$od/null" 2>/dev/null; then devnull=$od/null devfull=$od/full
    else echo "test_cli: mknod failed: the device cases are not checked"; fi
    # root may write any file: a file of a tree where nothing can be created
    ro=; if [ -f /proc/version ]; then ro=/proc/version; fi
else
    devnull=/dev/null devfull=/dev/full
    printf 'kept\n' >"$od/ro"
    chmod 444 "$od/ro"
    ro=$od/ro
fi
[ -n "$ro" ] && cp "$ro" "$od/ro.before"
opt1="--gens 1 --pop 4 --threads 1 --duration 0.2"
out_sim() { $to "$gait" simulate --duration 0.2 --quiet --csv "$1"; }
out_walk() { $to "$build/walk" --duration 0.5 --quiet --csv "$1" --svg "$od/w.svg"; }
out_report() { $to "$gait" report --duration 0.5 --quiet --svg "$od/r.svg" --csv "$1"; }
out_out() { $to "$build/optimize" $opt1 --out "$1"; }
out_ckpt() { $to "$build/optimize" $opt1 --checkpoint "$1"; }
out_verify() { $to "$build/optimize" $opt1 --verify "$1"; }
out_log() { $to "$build/optimize" $opt1 --log "$1"; }
out_gaitopt() { $to "$gait" optimize $opt1 --checkpoint "$1"; }
for t in sim walk report out ckpt verify log gaitopt; do
    check "$t: output in a missing directory" 3 out_$t "$od/nodir/x"
    expect "$t: the path and the reason, before any work" "grep -q 'cannot write .*$od/nodir/x: cannot create a file in $od/nodir: No such file' '$tmp/err' && grep -q 'nothing was' '$tmp/err' && ! grep -q '^gen \|^wrote\|reached the duration' '$tmp/out' '$tmp/err'"
    check "$t: output a symbolic link" 3 out_$t "$od/link"
    expect "$t: the link and its file kept" "[ -L '$od/link' ] && [ \"\$(cat '$od/target')\" = kept ] && grep -q 'symbolic link' '$tmp/err'"
    check "$t: output a fifo" 3 out_$t "$od/fifo"
    expect "$t: the fifo kept" "[ -p '$od/fifo' ] && grep -q 'not a regular file (a fifo' '$tmp/err'"
    check "$t: output a directory" 3 out_$t "$od/dir"
    expect "$t: the directory kept" "[ -d '$od/dir' ] && [ -z \"\$(ls -A '$od/dir')\" ] && grep -q 'a directory' '$tmp/err'"
    if [ -n "$ro" ]; then
        check "$t: output an unwritable file" 3 out_$t "$ro"
        expect "$t: the unwritable file kept" "cat '$ro' | cmp -s - '$od/ro.before'"
    fi
    if [ -n "$devnull" ]; then
        check "$t: output a character device" 0 out_$t "$devnull"
        expect "$t: the device written into, not replaced" "[ -c '$devnull' ]"
        check "$t: a failed final write (a full device)" 3 out_$t "$devfull"
        expect "$t: the failure said, the device kept" "[ -c '$devfull' ] && grep -q 'failed.*No space left' '$tmp/err'"
        expect "$t: no success message" "! grep -q '^best vector: $devfull\|^checkpoint: $devfull\|^wrote \|: $devfull\$' '$tmp/out'"
    fi
    expect "$t: no temporary file left" "[ -z \"\$(ls '$od' | grep tmp)\" ]"
done
# a regular file is replaced whole, with its permissions
printf 'old\n' >"$od/best.txt"
chmod 640 "$od/best.txt"
check "optimize --out over a file" 0 out_out "$od/best.txt"
expect "the file replaced, its mode kept" "grep -q '^# gait optimize: best objective' '$od/best.txt' && [ \"\$(stat -c %a '$od/best.txt')\" = 640 ]"
# the issue's commands
check "gait optimize --out nodir/best.txt" 3 "$gait" optimize $opt1 --out "$od/nodir/best.txt"
expect "no success message" "! grep -q '^best vector' '$tmp/out'"
check "gait optimize --checkpoint nodir/c.ckpt" 3 "$gait" optimize $opt1 --checkpoint "$od/nodir/c.ckpt"
expect "no resume hint" "! grep -q 'continue with --resume' '$tmp/out'"
# results --out DIR: the directory, and each file in it
res() { $to "$build/results" --quiet --no-presets --duration 0.5 --out "$1" lv:0:0:; }
check "results --out a file" 3 res "$od/target"
expect "results: not a directory, before any work" "grep -q 'is not a directory (nothing was evaluated)' '$tmp/err' && [ \"\$(cat '$od/target')\" = kept ]"
check "results --out in a missing directory" 3 res "$od/nodir/deeper"
mkdir "$od/res"
ln -s ../target "$od/res/results.md"
check "results: results.md a symbolic link" 3 res "$od/res"
expect "results: the link named and kept" "grep -q 'results.md: a symbolic link' '$tmp/err' && [ -L '$od/res/results.md' ] && [ \"\$(cat '$od/target')\" = kept ]"
rm "$od/res/results.md"
mkfifo "$od/res/results.csv"
check "results: results.csv a fifo" 3 res "$od/res"
expect "results: the fifo kept" "[ -p '$od/res/results.csv' ]"
rm "$od/res/results.csv"
check "results into the directory" 0 res "$od/res"
expect "results: written, no temporary file" "[ -s '$od/res/results.md' ] && [ -z \"\$(ls '$od/res' | grep tmp)\" ]"

# the test runner: a suite that cannot run says so, with the reason, instead
# of "0 passed, 0 failed" (the locale suite without a comma-decimal locale:
# LOCPATH at an empty directory hides the installed ones)
if [ -x "$build/run_tests" ]; then
    check "run_tests locale, no locales" 0 env LOCPATH="$tmp/no-locales" "$build/run_tests" locale
    expect "the locale suite says it skipped, and why" "grep -q '^suite locale  *skipped: no comma-decimal locale installed' '$tmp/out' && grep -q '^0 passed, 0 failed, 1 suites skipped$' '$tmp/out'"
    check "run_tests locale" 0 "$build/run_tests" locale
    expect "the locale suite runs checks or says it skipped" "grep -Eq '^suite locale  *([1-9][0-9]* passed, 0 failed|skipped: .)' '$tmp/out'"
fi

finish

#!/bin/sh
# test_study.sh BUILD - what a study reads off the tools follows the model in
# use (issue 34): walk's "% of F_max" divides by the model's F_max, results
# names the muscles a model changes (a soleus-only weakness is not
# "SOL+GAS") and divides by the model's body mass, eval's figures per kg are
# of the model's body. Run by `make test`.
suite=test_study
. "$(dirname "$0")/cli_harness.sh" # build, gait, tmp, the counters; check, expect, finish

"$gait" presets --show weak60 >"$tmp/weak60.txt"
# model version 1's foot (docs/models/v1.txt), for the ranking under a new model below
v1='sphere_radius 0.01
heel_x -0.04
heel_y -0.08
ball_x 0.16
ball_y -0.08'
# the deficits over model.md's model (version 2, as the presets' own models)
printf 'mtu.SOL.fmax 1600\nmtu.GAS.fmax 600\n' >"$tmp/weak60_model.txt"
printf 'mtu.SOL.fmax 2000\n' >"$tmp/sol50.txt"
printf 'mtu.GAS.fmax 750\n' >"$tmp/gas50.txt"

# ---- walk: "% of F_max" is of the F_max of the model the gait ran with
check "walk, weak60 with its model" 0 "$build/walk" --params "$tmp/weak60.txt" \
    --model "$tmp/weak60_model.txt" --duration 4 --csv "$tmp/w.csv" --svg "$tmp/w.svg"
for m in "SOL 1600" "GAS 600"; do
    set -- $m
    expect "walk: $1's % of the model's F_max ($2 N)" "awk -v m=$1 -v f=$2 '
        \$1 == m && \$3 == \"N\" { p = substr(\$4, 2) + 0; want = 100 * \$2 / f; d = p - want
                                 ok = d < 0.6 && d > -0.6 } END { exit !ok }' '$tmp/out'"
done
pk=$(awk '$1 == "SOL" && $3 == "N" { print $2 }' "$tmp/out")
pct=$(awk '$1 == "SOL" && $3 == "N" { print substr($4, 2) + 0 }' "$tmp/out")
expect "walk: the timing figure says the same % of F_max" \
    "grep -q '>$pk N ($pct % F_max)<' '$tmp/w_timing.svg'"

# ---- results: the labels name the muscles each model changes
check "results: a soleus-only, a gastrocnemius-only and a SOL+GAS weakness" 0 "$build/results" \
    --quiet --no-presets --duration 6 --out "$tmp/res" sol50:0:0:"$tmp/weak60.txt":"$tmp/sol50.txt" \
    gas50:0:0:"$tmp/weak60.txt":"$tmp/gas50.txt" weak60:0:0:"$tmp/weak60.txt":"$tmp/weak60_model.txt"
md="$tmp/res/results.md"
expect "results: no SOL+GAS header over a soleus-only row" \
    "grep -q '^| condition | plantarflexor F_max loss (%) |' '$md'"
# (gas50 falls with weak60's vector: its row is there, marked, and not in the figures)
expect "results: the soleus-only row says SOL" "grep -q '^| sol50 | SOL 50 |' '$md'"
expect "results: the gastrocnemius-only row says GAS" "grep -q '^| gas50[^|]* | GAS 50 |' '$md'"
expect "results: the SOL+GAS row says so" "grep -q '^| weak60 | SOL+GAS 60 |' '$md'"
expect "results: the figure's legend says SOL" \
    "grep -q 'sol50: SOL F_max -50 %' '$tmp/res/results_weakness_cycle.svg'"

# ---- per kg and % BW are of the model's body: a 10 kg heavier trunk (90 kg)
printf 'body.trunk.mass 63.5\n' >"$tmp/heavy.txt"
check "results: a 90 kg body with a 9 kg load" 0 "$build/results" --quiet --no-presets --duration 1 \
    --out "$tmp/res90" heavy:0:9::"$tmp/heavy.txt"
expect "results: the load is 10 % of the model's body (not 11 % of 80 kg)" \
    "grep -q '^| heavy[^|]* | 0 | 9 | 10 |' '$tmp/res90/results.md'"
expect "results: the page divides by the 90 kg body" \
    "grep -q 'per kg of the 90 kg body' '$tmp/res90/results.md'"
"$gait" eval --model "$tmp/heavy.txt" --duration 1 --json >"$tmp/h.json" 2>/dev/null
met=$(sed -n 's/.*"metabolic_w": \([^,]*\),.*/\1/p' "$tmp/h.json")
met_kg=$(sed -n 's/.*"metabolic_w_per_kg": \([^,]*\),.*/\1/p' "$tmp/h.json")
expect "eval: the model's body mass" "grep -q '\"body_mass_kg\": 90[,}]' '$tmp/h.json'"
expect "eval: metabolic per kg of the model's 90 kg body" \
    "[ -n '$met' ] && awk -v a='$met' -v b='$met_kg' 'BEGIN { exit !(a / 90 == b + 0) }'"
check "walk: a 90 kg body" 0 "$build/walk" --model "$tmp/heavy.txt" --duration 1 --csv "$tmp/h.csv" \
    --svg "$tmp/h.svg"
expect "walk: its figure says the 90 kg body" "grep -q 'per kg of the 90 kg body' '$tmp/h.svg'"

# ---- budgets, each named for what it limits
# a run's derivative calls: --max-calls (--max-evals is its old name, noted)
check "eval --max-calls below what any run needs to reach the duration" 2 "$gait" eval --max-calls 5000
expect "the refusal says why, with the least it takes" \
    "grep -q 'a budget of 5000 derivative calls per run (--max-calls, --env max_evals) cannot reach the 10 s duration: steps of at most 0.005 s take at least 2000 of them and 12001 calls' '$tmp/err'"
check "eval --env max_steps below the steps the duration takes" 2 "$gait" eval --env max_steps=100 --duration 1
expect "max_steps refused with the least it takes" "grep -q 'max_steps) cannot reach the 1 s duration: .* at least 200' '$tmp/err'"
check "RKC: its 1 ms step cap counts" 2 "$gait" eval --integrator rkc --max-calls 15000
expect "RKC's floor" "grep -q 'at most 0.001 s take at least 10000 of them and 20001 calls (RKC' '$tmp/err'"
check "eval --max-calls at the floor runs (and a budget stop is exit 4)" 4 "$gait" eval --duration 1 --max-calls 1201
expect "the budget stop names --max-calls" "grep -q 'out of derivative calls (raise --max-calls)' '$tmp/out'"
check "eval --max-evals, the old name, still works" 4 "$gait" eval --duration 1 --max-evals 20000
expect "the old name is noted" "grep -q 'note: --max-evals is the old name of --max-calls' '$tmp/err'"
check "eval --max-calls 0 (scaled)" 0 "$gait" eval --duration 1 --max-calls 0
expect "no note for the new name" "! grep -q 'old name' '$tmp/err'"
# gait optimize --max-evals is the search's evaluations (it was passed on as
# each run's derivative calls, so that every candidate stopped at 0.15 s)
check "optimize --max-evals: the search's evaluations" 0 "$gait" optimize --max-evals 9 --pop 4 \
    --duration 1 --gens 3 --threads 1
expect "the search stopped by its evaluation budget" \
    "grep -q '^stop: evaluation budget used (9 >= --max-evals 9) (generation 2' '$tmp/out'"
expect "no candidate stopped by a run's budget" "! grep -q 'stopped by a budget' '$tmp/out'"
check "optimize --max-calls that stops the start vector: refused" 2 "$gait" optimize --max-calls 3000 \
    --pop 4 --duration 1 --gens 3 --threads 1
expect "the refusal says where the start stopped" \
    "grep -q 'stopped the start vector at t = 0.1.* s, before the end of its 1 s run' '$tmp/err'"
check "optimize --max-calls below any run's need: refused" 2 "$gait" optimize --max-calls 1000 \
    --pop 4 --duration 1 --gens 3 --threads 1
expect "... before the search starts" "grep -q 'cannot reach the 1 s duration' '$tmp/err' && ! grep -q '^gen' '$tmp/out'"
check "optimize --horizon: the floor is of the continued run" 2 "$build/optimize" --env max_evals=5000 \
    --pop 4 --duration 1 --horizon 5 --gens 1 --threads 1
expect "... 5 s" "grep -q 'cannot reach the 5 s duration' '$tmp/err'"
# --max-time: stops between generations, its checkpoint that of a
# generation's end, so that --resume is the uninterrupted search to the bit
check "an uninterrupted search" 0 "$gait" optimize --pop 4 --duration 1 --gens 3 --threads 1 \
    --checkpoint "$tmp/a.ckpt" --out "$tmp/a.txt"
check "the same with --max-time" 0 "$gait" optimize --pop 4 --duration 1 --gens 3 --threads 1 \
    --checkpoint "$tmp/b.ckpt" --out "$tmp/b.txt" --max-time 1e-9
expect "the stop reason is the time limit" \
    "grep -q '^stop: wall-clock limit reached (--max-time 1e-09 s: .*--resume continues' '$tmp/out'"
expect "it stopped before generation 1" "! grep -q '^gen    1' '$tmp/out'"
check "--resume" 0 "$gait" optimize --resume "$tmp/b.ckpt" --threads 2
expect "the resumed search ran to its end" "grep -q '^stop: maximum generation reached (generation 3' '$tmp/out'"
grep -v '^elapsed \|^out_file ' "$tmp/a.ckpt" >"$tmp/a.state"
grep -v '^elapsed \|^out_file ' "$tmp/b.ckpt" >"$tmp/b.state"
expect "interrupted by --max-time and resumed = uninterrupted (the checkpoints' states)" \
    "cmp -s '$tmp/a.state' '$tmp/b.state' && cmp -s '$tmp/a.txt' '$tmp/b.txt'"
check "a bad --max-time" 2 "$build/optimize" --max-time -1

# ---- the measures papers report, in eval --json (examples/measures.h)
check "eval --json with the measures" 0 "$gait" eval --duration 4 --json
cp "$tmp/out" "$tmp/m.json"
jnum() { sed -n "s/.*\"$1\": \([-0-9.eE+]*\)[,}].*/\1/p" "$tmp/m.json" | head -1; }
met=$(jnum metabolic_w)
body=$(jnum body_mass_kg)
speed=$(jnum speed)
expect "the muscles' metabolic powers sum to metabolic_w (the same 100 Hz samples)" \
    "sed -n 's/.*\"muscle_metabolic_w\": {\([^}]*\)}.*/\1/p' '$tmp/m.json' | tr ',' '\n' |
     awk -F': ' -v m='$met' '{ s += \$2; n++ } END { d = s - m; exit !(n == 16 && d < 1e-9 * m && -d < 1e-9 * m) }'"
expect "every muscle's power is positive" \
    "sed -n 's/.*\"muscle_metabolic_w\": {\([^}]*\)}.*/\1/p' '$tmp/m.json' | tr ',' '\n' |
     awk -F': ' '\$2 + 0 <= 0 { bad = 1 } END { exit bad }'"
expect "cost of transport = metabolic_w / (body mass x speed), and with basal 1.51 W/kg" \
    "awk -v m='$met' -v b='$body' -v v='$speed' -v c='$(jnum cot_j_per_kg_m)' -v cb='$(jnum cot_basal_j_per_kg_m)' \
     -v bw='$(jnum basal_w)' 'BEGIN { exit !(c == m / (b * v) && bw == 1.51 * b && cb == (m + bw) / (b * v)) }'"
expect "the strides' cost of transport: strides_metabolic_w over the strides' speed" \
    "awk -v m='$(jnum strides_metabolic_w)' -v b='$body' -v v='$(jnum strides_speed)' \
     -v c='$(jnum cot_strides_j_per_kg_m)' -v l='$(jnum stride_length)' -v t='$(jnum stride_time)' \
     'BEGIN { d = v - l / t; exit !(c == m / (b * v) && d < 1e-12 && -d < 1e-12) }'"
expect "joint work over the analysed strides" "grep -q '\"joint_strides\": 2, ' '$tmp/m.json' && grep -q '\"strides\": 2, ' '$tmp/m.json'"
for j in hip_r knee_r ankle_r hip_l knee_l ankle_l; do
    expect "$j: work_pos >= 0 >= work_neg, net = pos + neg, power_max >= power_min" \
        "sed -n 's/.*\"$j\": {\"work_pos_j\": \([^,]*\), \"work_neg_j\": \([^,]*\), \"work_net_j\": \([^,]*\), \"power_max_w\": \([^,]*\), \"power_min_w\": \([^}]*\)}.*/\1 \2 \3 \4 \5/p' '$tmp/m.json' |
         awk 'NF == 5 { ok = \$1 >= 0 && \$2 <= 0 && \$3 == \$1 + \$2 && \$4 >= \$5 } END { exit !ok }'"
done
# push-off: the ankle does positive work at a peak of a few W/kg; the knee absorbs more than it gives
expect "ankle push-off: peak power 2-6 W/kg, positive work" \
    "sed -n 's/.*\"ankle_r\": {\"work_pos_j\": \([^,]*\),.*\"power_max_w\": \([^,]*\),.*/\1 \2/p' '$tmp/m.json' |
     awk -v b='$body' 'NF == 2 { ok = \$1 > 5 && \$2 > 2 * b && \$2 < 6 * b } END { exit !ok }'"
expect "knee: net negative work" \
    "sed -n 's/.*\"knee_r\": {[^}]*\"work_net_j\": \([^,]*\),.*/\1/p' '$tmp/m.json' | awk '{ ok = \$1 < 0 } END { exit !ok }'"
check "eval --json of a run with no analysed stride" 0 "$gait" eval --duration 1 --json
expect "... its stride measures are null" "grep -q '\"joint_strides\": 0, ' '$tmp/out' &&
    grep -q '\"ankle_r\": {\"work_pos_j\": null' '$tmp/out' && grep -q '\"cot_strides_j_per_kg_m\": null' '$tmp/out'"
check "eval text with the measures" 0 "$gait" eval --duration 4
expect "the text has the cost of transport, per-muscle power and joint work" \
    "grep -q '^cost of transport .* J/(kg m) muscles' '$tmp/out' && grep -q '^  per muscle      W, right + left: ILPSO' '$tmp/out' &&
     grep -q '^  ankle_r ' '$tmp/out'"
check "simulate --csv with the joint powers" 0 "$gait" simulate --duration 1 --csv "$tmp/p.csv" --quiet
expect "the CSV has power_ankle_r in W" "sed -n 2p '$tmp/p.csv' | tr ',' '\n' | grep -n . | grep -q ':power_ankle_r$' &&
    sed -n 3p '$tmp/p.csv' | tr ',' '\n' | tail -1 | grep -qx W"

# ---- starting a new model: the presets' gaits ranked under it
printf '%s\n' "$v1" >"$tmp/v1.txt"
check "presets --eval --model: ranked (some fall: exit 1)" 1 "$gait" presets --eval --model "$tmp/v1.txt" \
    --duration 2 --json
cp "$tmp/out" "$tmp/rank.json"
expect "every preset ranked once" "[ \$(grep -c '\"rank\": ' '$tmp/rank.json') -eq \$('$gait' presets | tail -n +2 | wc -l) ]"
expect "ranked by walk time, then by R" "sed 's/.*\"rank\": \([0-9]*\),.*\"walks_s\": \([^,]*\), \"objective\": \([^,]*\),.*/\1 \2 \3/' '$tmp/rank.json' |
    awk 'NR > 1 && (\$1 != r + 1 || \$2 > w || (\$2 == w && \$3 < o)) { bad = 1 } { r = \$1; w = \$2; o = \$3 } END { exit bad || NR < 2 }'"
expect "incline10 walks the 2 s under the version-1 model and ranks so, level does not" \
    "grep -q '\"name\": \"incline10\", .*\"end\": \"time\"' '$tmp/rank.json' && grep -Eq '\"name\": \"level\", .*\"end\": \"(fall|range)\"' '$tmp/rank.json'"
"$gait" presets --show incline10 >"$tmp/incline10.txt"
check "incline10's vector under the model, by gait eval" 0 "$gait" eval --params "$tmp/incline10.txt" --incline 10 \
    --model "$tmp/v1.txt" --duration 2 --json
expect "the ranked figure is that run's objective, to the bit" \
    "grep -q \"\\\"name\\\": \\\"incline10\\\", .*\\\"objective\\\": \$(sed -n 's/.*\"objective\": \([^,]*\),.*/\1/p' '$tmp/out'), \" '$tmp/rank.json'"
check "presets --eval NAME... --model: the named ones" 0 "$gait" presets --eval incline10 incline15 --model "$tmp/v1.txt" --duration 1
expect "two ranked rows and the header" "[ \$(grep -c '^ *[12] incline' '$tmp/out') -eq 2 ] && grep -q '^# the presets. gaits under ' '$tmp/out'"
check "presets --model without --eval" 2 "$gait" presets --model "$tmp/v1.txt"
# --model over a preset that has a model of its own: said, with what the preset's model sets
check "eval --preset weak60 --model F" 0 "$gait" eval --preset weak60 --model "$tmp/sol50.txt" --duration 1
expect "the layering is noted" "grep -q 'note: preset weak60 has a model of its own (it sets mtu.SOL.fmax mtu.GAS.fmax); --model .* is read over it, not over model.md' '$tmp/err'"
check "eval --preset level --model F" 0 "$gait" eval --preset level --model "$tmp/v1.txt" --duration 1
expect "no note for a preset with model.md's" "! grep -q 'note:' '$tmp/err'"
# a preset's vector as a file without its model: noted (Python refuses it)
check "eval --params weak60's vector, no --model" 0 "$gait" eval --params "$tmp/weak60.txt" --duration 1
expect "the missing model is noted" "grep -q \"note: .*weak60.txt is preset weak60's design vector, optimised with a model of its own; without --model\" '$tmp/err'"
check "eval --params weak60's vector --model its model" 0 "$gait" eval --params "$tmp/weak60.txt" \
    --model "$tmp/weak60_model.txt" --duration 1
expect "no note with a model" "! grep -q 'note:' '$tmp/err'"

finish

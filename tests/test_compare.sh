#!/bin/sh
# test_compare.sh BUILD - gait compare and gait sweep (issue 34): compare's
# table against the differences computed by hand from gait eval --json runs,
# an ensemble's median and range against hand-computed ones (an even and an
# odd number of searches, a recipe's model and load, a faller left out),
# fallers marked, the CSV and the figure; sweep's points against gait eval of
# each point's model or environment, fallers and their fall times, every
# point checked before anything runs, and --reoptimise with a tiny budget
# (population 4, 2 generations, 1 s). Run by `make test`, from the top of the
# source tree (it reads docs/runs/ and docs/models/).
suite=test_compare
. "$(dirname "$0")/cli_harness.sh" # build, gait, tmp, the counters; check, expect, finish

# ev FILE KEY: a top-level number of a gait eval --json object
ev() { sed -n "s/.*\"$2\": \([-0-9.eE+]*\)[,}].*/\1/p" "$1" | head -1; }
# (ev FILE MUSCLE reads a muscle's power too) evj FILE JOINT KEY: a joint's figure
evj() { sed -n "s/.*\"$2\": {[^}]*\"$3\": \([-0-9.eE+]*\)[,}].*/\1/p" "$1" | head -1; }
# cv FILE KEY FIELD I: entry I (0-based) of FIELD of measure KEY in compare --json
cv() {
    grep "{\"key\": \"$2\"," "$1" | sed -n "s/.*\"$3\": \[\([^]]*\)\].*/\1/p" |
        awk -F', ' -v i="$4" '{ print $(i + 1) }'
}
# same A B: the two numbers are equal (as doubles)
same() { [ -n "$1" ] && [ -n "$2" ] && awk -v a="$1" -v b="$2" 'BEGIN { exit !(a == b) }'; }

v1p=docs/runs/v1/level.txt
v1m=docs/models/v1.txt
printf 'mtu.SOL.fmax 2000\n' >"$tmp/sol50.txt"

# ---- two gaits against two gait eval --json runs
"$gait" eval --preset level --duration 4 --json >"$tmp/a.json" 2>/dev/null
"$gait" eval --params "$v1p" --model "$v1m" --duration 4 --json >"$tmp/b.json" 2>/dev/null
check "compare a preset and a parameter file with its model" 0 "$gait" compare --duration 4 --json \
    level v1="$v1p:$v1m"
cp "$tmp/out" "$tmp/c.json"
for k in objective j_fail j_vel j_head j_effort t_end speed strides_speed stride_length stride_time \
         metabolic_w metabolic_w_per_kg strides_metabolic_w cot_j_per_kg_m cot_basal_j_per_kg_m \
         cot_strides_j_per_kg_m cot_basal_strides_j_per_kg_m body_mass_kg evals; do
    a=$(ev "$tmp/a.json" $k) b=$(ev "$tmp/b.json" $k)
    expect "$k: A and B are gait eval's, B-A and % computed by hand" \
        "same '$(cv "$tmp/c.json" $k value 0)' '$a' && same '$(cv "$tmp/c.json" $k value 1)' '$b' &&
         same '$(cv "$tmp/c.json" $k diff 1)' \$(awk -v a='$a' -v b='$b' 'BEGIN { printf \"%.17g\", b - a }') &&
         awk -v a='$a' -v b='$b' -v p='$(cv "$tmp/c.json" $k diff_pct 1)' \
             'BEGIN { d = b - a; q = 100 * d / (a < 0 ? -a : a); exit !(a == 0 ? p == \"null\" : p == q) }'"
done
for m in SOL_r GAS_l VAS_r TA_l; do
    a=$(ev "$tmp/a.json" $m) b=$(ev "$tmp/b.json" $m)
    expect "muscle_metabolic_w.$m: gait eval's, and B-A" \
        "same '$(cv "$tmp/c.json" muscle_metabolic_w.$m value 0)' '$a' &&
         same '$(cv "$tmp/c.json" muscle_metabolic_w.$m value 1)' '$b' &&
         same '$(cv "$tmp/c.json" muscle_metabolic_w.$m diff 1)' \$(awk -v a='$a' -v b='$b' 'BEGIN { printf \"%.17g\", b - a }')"
done
for jk in "ankle_r work_pos_j" "ankle_r power_max_w" "knee_l work_neg_j" "hip_r work_net_j" "hip_l power_min_w"; do
    set -- $jk
    a=$(evj "$tmp/a.json" $1 $2) b=$(evj "$tmp/b.json" $1 $2)
    expect "joints.$1.$2: gait eval's, and B-A" \
        "same '$(cv "$tmp/c.json" joints.$1.$2 value 0)' '$a' && same '$(cv "$tmp/c.json" joints.$1.$2 value 1)' '$b' &&
         same '$(cv "$tmp/c.json" joints.$1.$2 diff 1)' \$(awk -v a='$a' -v b='$b' 'BEGIN { printf \"%.17g\", b - a }')"
done
expect "cadence = 120 / stride_time" \
    "same '$(cv "$tmp/c.json" cadence value 1)' \$(awk -v t='$(ev "$tmp/b.json" stride_time)' 'BEGIN { printf \"%.17g\", 120 / t }')"
expect "metabolic with basal = per kg + 1.51" \
    "same '$(cv "$tmp/c.json" metabolic_basal_w_per_kg value 0)' \$(awk -v m='$(ev "$tmp/a.json" metabolic_w_per_kg)' 'BEGIN { printf \"%.17g\", m + 1.51 }')"
expect "a single gait's min = median = max = its value, n 1, no spread" \
    "same '$(cv "$tmp/c.json" speed min 1)' '$(ev "$tmp/b.json" speed)' &&
     same '$(cv "$tmp/c.json" speed max 1)' '$(ev "$tmp/b.json" speed)' && [ '$(cv "$tmp/c.json" speed n 1)' = 1 ] &&
     [ '$(cv "$tmp/c.json" speed beyond_spread 1)' = null ]"
expect "the labels and kinds" "grep -q '\"label\": \"level\", \"arg\": \"level\", \"kind\": \"preset\"' '$tmp/c.json' &&
    grep -q '\"label\": \"v1\", .*\"kind\": \"params\", \"model\": \"docs/models/v1.txt\"' '$tmp/c.json'"
# the % within 1 SD of Bovi 2011: gait report's (gait-walk's) figures
"$build/walk" --duration 4 --csv "$tmp/w.csv" --svg "$tmp/w.svg" >"$tmp/walk.txt" 2>/dev/null
for v in "hip_angle Hip flexion" "knee_angle Knee flexion" "ankle_angle Ankle dorsiflexion" \
         "hip_moment Hip extensor moment" "knee_moment Knee extensor moment" \
         "ankle_moment Ankle plantarflexor moment"; do
    set -- $v
    key=$1
    shift
    want=$(sed -n "s/^  $* *\([0-9]*\) %.*/\1/p" "$tmp/walk.txt" | head -1)
    expect "bovi_within_1sd_pct.$key: gait report's $want %" \
        "[ -n '$want' ] && [ \$(awk -v x='$(cv "$tmp/c.json" bovi_within_1sd_pct.$key value 0)' 'BEGIN { printf \"%.0f\", x }') = '$want' ]"
done

# ---- the text table and the CSV
check "compare, text" 0 "$gait" compare --duration 4 level v1="$v1p:$v1m"
expect "the text: both gaits, the end row, B-A" \
    "grep -q '^  A  level ' '$tmp/out' && grep -q '^  B  v1 ' '$tmp/out' && grep -q '^end  .* walks  *walks' '$tmp/out' &&
     grep -q '^objective  .* B-A\\|^measure .*B-A' '$tmp/out'"
check "compare --csv" 0 "$gait" compare --duration 4 --csv level v1="$v1p:$v1m"
expect "the CSV: a comment, a header, one row per measure and gait" \
    "sed -n 2p '$tmp/out' | grep -qx 'key,unit,gait,label,kind,n,value,min,median,max,diff,diff_pct,beyond_spread' &&
     [ \$(grep -c '^objective,-,[AB],' '$tmp/out') -eq 2 ] && [ \$(tail -n +3 '$tmp/out' | wc -l) -eq \$((2 * \$(grep -c '{\"key\"' '$tmp/c.json'))) ]"
expect "the CSV's B-A of the objective is the JSON's" \
    "same \$(awk -F, '\$1 == \"objective\" && \$3 == \"B\" { print \$11 }' '$tmp/out') '$(cv "$tmp/c.json" objective diff 1)'"

# ---- an ensemble: median and range by hand
ens=docs/runs/ensemble/level_v2_cont
: >"$tmp/objs"
for f in "$ens"_s*.verified.txt; do
    "$gait" eval --params "$f" --duration 4 --json 2>/dev/null | sed -n 's/.*"objective": \([^,]*\),.*/\1/p' >>"$tmp/objs"
done
sort -g "$tmp/objs" >"$tmp/objs.s"
n=$(wc -l <"$tmp/objs.s")
check "compare with an ensemble ($n searches)" 0 "$gait" compare --duration 4 --json level e="$ens"
cp "$tmp/out" "$tmp/e.json"
expect "the ensemble's min, max and median (of an even number) by hand" \
    "[ '$n' -eq 4 ] && same '$(cv "$tmp/e.json" objective min 1)' \$(head -1 '$tmp/objs.s') &&
     same '$(cv "$tmp/e.json" objective max 1)' \$(tail -1 '$tmp/objs.s') &&
     same '$(cv "$tmp/e.json" objective median 1)' \$(awk 'NR == 2 { a = \$1 } NR == 3 { b = \$1 } END { printf \"%.17g\", (a + b) / 2 }' '$tmp/objs.s') &&
     same '$(cv "$tmp/e.json" objective value 1)' '$(cv "$tmp/e.json" objective median 1)' && [ '$(cv "$tmp/e.json" objective n 1)' = 4 ]"
expect "B-A is of the medians, and the spread says whether the ranges overlap" \
    "same '$(cv "$tmp/e.json" objective diff 1)' \$(awk -v a='$(cv "$tmp/e.json" objective value 0)' -v b='$(cv "$tmp/e.json" objective median 1)' 'BEGIN { printf \"%.17g\", b - a }') &&
     [ '$(cv "$tmp/e.json" objective beyond_spread 1)' = false ]"
# an odd number, with seeds that sort as numbers (s1, s2, s10)
mkdir "$tmp/ens"
cp "$ens"_s2901.verified.txt "$tmp/ens/mine_s10.verified.txt"
cp "$ens"_s2902.verified.txt "$tmp/ens/mine_s2.verified.txt"
cp "$ens"_s2903.verified.txt "$tmp/ens/mine_s1.verified.txt"
cp "$ens"_s2903.txt "$tmp/ens/mine_s3.txt" # not a verified best: not a member
for s in 1 2 10; do
    "$gait" eval --params "$tmp/ens/mine_s$s.verified.txt" --duration 4 --json >"$tmp/m$s.json" 2>/dev/null
done
sp=$(for s in 1 2 10; do ev "$tmp/m$s.json" speed; done | sort -g)
check "compare with an ensemble of three, no recipe" 0 "$gait" compare --duration 4 --json level "$tmp/ens/mine"
cp "$tmp/out" "$tmp/o.json"
expect "three members, in seed order" \
    "[ \$(grep -c '\"source\": ' '$tmp/o.json') -eq 4 ] && tr '\n' ' ' <'$tmp/o.json' | grep -q 'mine_s1.verified.txt.*mine_s2.verified.txt.*mine_s10.verified.txt'"
expect "the median of three is the middle one, the range the others" \
    "same '$(cv "$tmp/o.json" speed median 1)' '$(echo "$sp" | sed -n 2p)' &&
     same '$(cv "$tmp/o.json" speed min 1)' '$(echo "$sp" | sed -n 1p)' && same '$(cv "$tmp/o.json" speed max 1)' '$(echo "$sp" | sed -n 3p)'"
# a recipe's model and load
mkdir "$tmp/rec"
cp "$v1p" "$tmp/rec/v1_s7.verified.txt"
printf -- '--model %s --load 8 --pop 4 --env integrator=rkc\n' "$v1m" >"$tmp/rec/v1.recipe"
"$gait" eval --params "$v1p" --model "$v1m" --load 8 --duration 4 --json >"$tmp/r.json" 2>/dev/null
check "compare with an ensemble whose recipe has a model and a load" 0 "$gait" compare --duration 4 --json "$tmp/rec/v1"
expect "evaluated with the recipe's model and load (not its integrator)" \
    "same '$(cv "$tmp/out" objective value 0)' '$(ev "$tmp/r.json" objective)' && grep -q '\"load_kg\": 8, ' '$tmp/out' &&
     grep -q '\"model\": \"docs/models/v1.txt\"' '$tmp/out'"
check "an ensemble with :MODEL and a recipe with --model: refused" 2 "$gait" compare "$tmp/rec/v1:$v1m"
# a faller among the searches: marked, left out of the range
"$gait" presets --show weak60 >"$tmp/ens/mine_s4.verified.txt" # falls under model.md's
check "an ensemble with a faller: exit 1" 1 "$gait" compare --duration 4 --json "$tmp/ens/mine"
expect "the faller is marked, not used; the figures are over the three that walk" \
    "grep -q 'mine_s4.verified.txt\", \"end\": \"[a-z]*\", .*\"used\": false' '$tmp/out' && ! grep -q 'mine_s4.*\"end\": \"time\"' '$tmp/out' &&
     [ '$(cv "$tmp/out" speed n 0)' = 3 ] && same '$(cv "$tmp/out" speed median 0)' '$(echo "$sp" | sed -n 2p)'"

# ---- fallers
"$gait" eval --preset level --model "$tmp/sol50.txt" --duration 4 --json >"$tmp/f.json" 2>/dev/null
check "compare with a gait that falls: exit 1" 1 "$gait" compare --duration 4 level weak=level:"$tmp/sol50.txt"
expect "the end row marks the fall with its time" \
    "grep -q \"^end .*walks  *FELL \$(awk -v t='$(ev "$tmp/f.json" t_end)' 'BEGIN { printf \"%.3f\", t }') s\" '$tmp/out' &&
     grep -q '^  B  weak  .*FELL at ' '$tmp/out'"
check "... JSON" 1 "$gait" compare --duration 4 --json level weak=level:"$tmp/sol50.txt"
expect "the faller's end and fall time" \
    "grep -q '\"end\": \"fall\", \"t_end\": $(ev "$tmp/f.json" t_end), ' '$tmp/out' &&
     same '$(cv "$tmp/out" t_end value 1)' '$(ev "$tmp/f.json" t_end)'"

# ---- the figure
check "compare --svg" 0 "$gait" compare --duration 4 --svg "$tmp/c.svg" level e="$ens"
expect "the overlay: a panel per variable, both gaits, the ensemble's band" \
    "grep -q '^<svg ' '$tmp/c.svg' && grep -q '</svg>' '$tmp/c.svg' && [ \$(grep -c '% gait cycle' '$tmp/c.svg') -eq 8 ] &&
     grep -q 'A level: walks' '$tmp/c.svg' && grep -q 'B e: ensemble of 4 searches, 4 walk' '$tmp/c.svg' &&
     [ \$(grep -c '<polyline' '$tmp/c.svg') -eq 16 ] && grep -q 'wrote .*c.svg' '$tmp/err'"
if command -v xmllint >/dev/null 2>&1; then
    expect "the figure is well-formed XML" "xmllint --noout '$tmp/c.svg'"
fi

# ---- bad input: a clear message and exit code, nothing run
check "no gait" 2 "$gait" compare
check "an unknown gait" 3 "$gait" compare level nope
expect "... says what a gait is" "grep -q \"'nope' is not a preset .*, a parameter file or an ensemble\" '$tmp/err'"
check "--preset is not an option of compare" 2 "$gait" compare level --preset load8
check "--json and --csv" 2 "$gait" compare level --json --csv
check "an empty :MODEL" 2 "$gait" compare level:
check "a model file that is not there" 3 "$gait" compare level:"$tmp/none.txt"
check "a parameter file that is not a parameter file" 3 "$gait" compare "$tmp/sol50.txt"
check "an environment out of range" 2 "$gait" compare level --incline 50
check "an unknown option" 2 "$gait" compare level --bogus
check "an --svg that cannot be written: nothing runs" 3 "$gait" compare level --svg "$tmp/nodir/c.svg"
expect "... and nothing is printed" "[ ! -s '$tmp/out' ] && grep -q 'nothing was run' '$tmp/err'"
check "compare --help" 0 "$gait" compare --help
expect "... names the gait forms" "grep -q 'DIR/RECIPE ' '$tmp/out' && grep -q 'FILE:MODEL' '$tmp/out'"

# ---- sweep over a model field, as multipliers and as values
check "sweep GAS F_max x 0.5:1.5:3 (both ends fall: exit 1)" 1 "$gait" sweep --duration 2 --model-field mtu.GAS.fmax 0.5:1.5:3 --json
cp "$tmp/out" "$tmp/s.json"
expect "three JSON lines, the values 750, 1500, 2250" \
    "[ \$(wc -l <'$tmp/s.json') -eq 3 ] && [ \"\$(sed -n 's/.*\"value\": \([^,]*\),.*/\1/p' '$tmp/s.json' | tr '\n' ' ')\" = '750 1500 2250 ' ]"
for k in 0 1 2; do
    v=$(sed -n "$((k + 1))s/.*\"value\": \([^,]*\),.*/\1/p" "$tmp/s.json")
    printf 'mtu.GAS.fmax %s\n' "$v" >"$tmp/g$k.txt"
    "$gait" eval --model "$tmp/g$k.txt" --duration 2 --json >"$tmp/g$k.json" 2>/dev/null
    expect "point $k: gait eval's objective, speed and soleus power with GAS F_max $v" \
        "same \$(sed -n '$((k + 1))p' '$tmp/s.json' | sed 's/.*\"objective\": \([^,]*\),.*/\1/') '$(ev "$tmp/g$k.json" objective)' &&
         same \$(sed -n '$((k + 1))p' '$tmp/s.json' | sed 's/.*\"speed\": \([^,]*\),.*/\1/') '$(ev "$tmp/g$k.json" speed)' &&
         same \$(sed -n '$((k + 1))p' '$tmp/s.json' | sed 's/.*\"muscle_metabolic_w.SOL_r\": \([^,]*\),.*/\1/') '$(ev "$tmp/g$k.json" SOL_r)'"
done
"$gait" eval --duration 2 --json >"$tmp/d.json" 2>/dev/null
expect "the multiplier 1 is the gait itself, to the bit" \
    "same \$(sed -n '2p' '$tmp/s.json' | sed 's/.*\"objective\": \([^,]*\),.*/\1/') '$(ev "$tmp/d.json" objective)' &&
     sed -n 2p '$tmp/s.json' | grep -q '\"scale\": 1, \"value\": 1500, '"
check "sweep --model-value" 0 "$gait" sweep --duration 1 --model-value mtu.GAS.fmax 1000:2000:3 --json
expect "absolute values, no scale" \
    "[ \"\$(sed -n 's/.*\"scale\": null, \"value\": \([^,]*\),.*/\1/p' '$tmp/out' | tr '\n' ' ')\" = '1000 1500 2000 ' ]"
check "sweep over a preset's model" 0 "$gait" sweep --preset weak60 --duration 1 --model-field mtu.SOL.fmax 1:1:1 --json
"$gait" eval --preset weak60 --duration 1 --json >"$tmp/w60.json" 2>/dev/null
expect "the multiplier is of the preset's F_max (1600 N), the run gait eval's" \
    "grep -q '\"value\": 1600, ' '$tmp/out' && same \$(sed 's/.*\"objective\": \([^,]*\),.*/\1/' '$tmp/out') '$(ev "$tmp/w60.json" objective)'"
check "sweep of one ulp" 0 "$gait" sweep --duration 1 --model-value mtu.GAS.fmax 1500:1500.0000000000002:2
expect "the text shows the two values apart" "grep -q ' 1500  ' '$tmp/out' && grep -q ' 1500.0000000000002  ' '$tmp/out'"

# ---- sweep over the environment: fallers and fall times
"$gait" eval --incline 3 --duration 3 --json >"$tmp/i3.json" 2>/dev/null
check "sweep incline 0:6:3 (falls: exit 1)" 1 "$gait" sweep --duration 3 --env-field incline 0:6:3
expect "the fallers are marked with their fall times (gait eval's)" \
    "grep -q \"^ *1  *3  *FELL at \$(awk -v t='$(ev "$tmp/i3.json" t_end)' 'BEGIN { printf \"%.3f\", t }') s\" '$tmp/out' &&
     grep -q '^ *0  *0  *walks ' '$tmp/out' && grep -q '^1 of 3 points walk the 3 s; 2 do not (the first at incline = 3: FELL at ' '$tmp/out' &&
     grep -q 'measured up to its fall' '$tmp/out'"
check "... JSON" 1 "$gait" sweep --duration 3 --env-field incline 0:6:3 --json
expect "end, walked and t_end per point" \
    "sed -n 2p '$tmp/out' | grep -q '\"walked\": false' && same \$(sed -n 2p '$tmp/out' | sed 's/.*\"t_end\": \([^,]*\),.*/\1/') '$(ev "$tmp/i3.json" t_end)' &&
     sed -n 1p '$tmp/out' | grep -q '\"end\": \"time\", \"walked\": true'"
check "sweep --csv" 0 "$gait" sweep --duration 3 --env-field speed 1.3:1.5:2 --csv
expect "the CSV: comment, names, units, a row a point" \
    "[ \$(wc -l <'$tmp/out') -eq 5 ] && sed -n 2p '$tmp/out' | grep -q '^k,scale,value,end,walked,objective,' &&
     sed -n 3p '$tmp/out' | grep -q '^-,-,-,-,-,-,' && sed -n 5p '$tmp/out' | grep -q '^1,,1.5,time,1,'"

# ---- sweep: bad input, checked before anything runs
check "no field" 2 "$gait" sweep
check "an unknown model field" 2 "$gait" sweep --model-field mtu.GAS_r.fmax 0.5:1.5:3
expect "... named, with the field's real name" "grep -q \"no model field 'mtu.GAS_r.fmax' .*mtu.GAS.fmax is both legs\" '$tmp/err'"
check "a range without N" 2 "$gait" sweep --model-field mtu.GAS.fmax 0.5:1.5
check "N = 0" 2 "$gait" sweep --model-field mtu.GAS.fmax 0.5:1.5:0
check "a hexadecimal bound" 2 "$gait" sweep --model-field mtu.GAS.fmax 0x1:2:3
check "a point out of the field's range: nothing runs" 2 "$gait" sweep --model-value mtu.GAS.fmax -1000:1000:3
expect "... the point named, and no row printed" "[ ! -s '$tmp/out' ] && grep -q 'point 0 of the sweep: model field mtu.GAS.fmax = -1000 out of range' '$tmp/err'"
check "an incline out of range" 2 "$gait" sweep --env-field incline 0:60:2
expect "... the point named" "grep -q 'at point 1 of the sweep: incline = 60' '$tmp/err' && [ ! -s '$tmp/out' ]"
check "an unknown environment field" 2 "$gait" sweep --env-field nope 0:1:2
check "two fields" 2 "$gait" sweep --env-field load 0:1:2 --model-field mtu.GAS.fmax 1:1:1
check "--pop without --reoptimise" 2 "$gait" sweep --env-field load 0:1:2 --pop 4
check "--reoptimise 0" 2 "$gait" sweep --env-field load 0:1:2 --reoptimise 0
check "--reoptimise with a push" 2 "$gait" sweep --env-field load 0:1:2 --reoptimise 1 --push 10:1
check "--save where it cannot write" 3 "$gait" sweep --env-field load 0:1:2 --reoptimise 1 --save "$tmp/nodir/p"
check "sweep --help" 0 "$gait" sweep --help

# ---- sweep --reoptimise: each point from the previous point's best
check "sweep --reoptimise 2 (population 4, 1 s)" 0 "$gait" sweep --duration 1 --model-field mtu.GAS.fmax 0.9:1.1:2 \
    --reoptimise 2 --pop 4 --threads 1 --save "$tmp/sw" --json
cp "$tmp/out" "$tmp/ro.json"
expect "stdout holds the two JSON lines only (the optimiser's progress on stderr)" \
    "[ \$(wc -l <'$tmp/ro.json') -eq 2 ] && [ \$(grep -c '^{' '$tmp/ro.json') -eq 2 ] && grep -q '^gen    2 ' '$tmp/err'"
expect "the vectors, the models and the first start are saved" \
    "[ -s '$tmp/sw_start.txt' ] && [ -s '$tmp/sw_0.txt' ] && [ -s '$tmp/sw_1.txt' ] && grep -q '^mtu.GAS.fmax 1350$' '$tmp/sw_0.model.txt' &&
     grep -q '\"saved\": \"$tmp/sw_1.txt\"' '$tmp/ro.json'"
for k in 0 1; do
    "$gait" eval --params "$tmp/sw_$k.txt" --model "$tmp/sw_$k.model.txt" --duration 1 --json >"$tmp/re$k.json" 2>/dev/null
    expect "point $k: the table's R is gait eval's of the saved best, at most the start's" \
        "same \$(sed -n '$((k + 1))p' '$tmp/ro.json' | sed 's/.*\"objective\": \([^,]*\),.*/\1/') '$(ev "$tmp/re$k.json" objective)' &&
         sed -n '$((k + 1))p' '$tmp/ro.json' | awk '{ a = \$0; b = \$0; sub(/.*\"objective\": /, \"\", a); sub(/,.*/, \"\", a)
             sub(/.*\"objective_start\": /, \"\", b); sub(/,.*/, \"\", b); exit !(a + 0 <= b + 0) }'"
done
"$gait" eval --model "$tmp/sw_0.model.txt" --duration 1 --json >"$tmp/st0.json" 2>/dev/null
"$gait" eval --params "$tmp/sw_0.txt" --model "$tmp/sw_1.model.txt" --duration 1 --json >"$tmp/st1.json" 2>/dev/null
expect "point 0 starts from the gait, point 1 from point 0's best" \
    "same \$(sed -n 1p '$tmp/ro.json' | sed 's/.*\"objective_start\": \([^,]*\),.*/\1/') '$(ev "$tmp/st0.json" objective)' &&
     same \$(sed -n 2p '$tmp/ro.json' | sed 's/.*\"objective_start\": \([^,]*\),.*/\1/') '$(ev "$tmp/st1.json" objective)' &&
     grep -q 'reproduce.*--start $tmp/sw_0.txt --model $tmp/sw_1.model.txt' '$tmp/err'"
# the sweep's terrain goes to the optimiser: its best scores as gait eval on that ground, not on the plane
check "sweep --terrain --reoptimise 1" 0 "$gait" sweep --terrain step:-0.004@0.6 --duration 1 --env-field load 0:0:1 \
    --reoptimise 1 --pop 4 --threads 1 --save "$tmp/tr" --json
"$gait" eval --params "$tmp/tr_0.txt" --terrain step:-0.004@0.6 --duration 1 --json >"$tmp/tr_on.json" 2>/dev/null
"$gait" eval --params "$tmp/tr_0.txt" --duration 1 --json >"$tmp/tr_flat.json" 2>/dev/null
expect "the optimiser ran on the step: its final best is gait eval's on the step, not on the plane" \
    "grep -q '^terrain: step -0.004 m at 0.6 m' '$tmp/err' &&
     same \$(sed -n 's/^final best objective \([^ ]*\) .*/\1/p' '$tmp/err') '$(ev "$tmp/tr_on.json" objective)' &&
     ! same '$(ev "$tmp/tr_on.json" objective)' '$(ev "$tmp/tr_flat.json" objective)'"
rough=$("$gait" sweep --terrain rough:0.001:0.25:3:0.5 --duration 1 --env-field load 0:0:1 --reoptimise 1 --pop 4 \
    --threads 1 2>&1 >/dev/null | grep '^terrain: ' | head -n 1)
expect "rough ground goes to the optimiser with its start" \
    "printf '%s' '$rough' | grep -q 'rough:0.001:0.25:3:0.5)$'"
GAIT_OPTIMIZE=$tmp/none
export GAIT_OPTIMIZE
check "sweep --reoptimise without the optimiser: 127" 127 "$gait" sweep --duration 1 --env-field load 0:1:2 --reoptimise 1 --pop 4
unset GAIT_OPTIMIZE

finish

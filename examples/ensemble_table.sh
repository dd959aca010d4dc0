#!/bin/sh
# ensemble_table.sh - docs/ensemble.md from the committed runs of the
# ensemble runner (examples/ensemble.sh; issue 29; `make ensemble`): for every
# recipe DIR/NAME.recipe and each of its searches with a verified vector
# (DIR/NAME_sSEED.verified.txt: it walks --verify-horizon under DOPRI5 at
# rtol 1e-5 and 1e-7 and RKC at 1e-4), the vector is evaluated with the
# recipe's model by build/walk under gait_env_default (DOPRI5, rtol 1e-5,
# the recipe's duration): R and its terms, speed, metabolic power, stride,
# cadence, the fit to Bovi 2011 per joint; the search's generations,
# evaluations, wall time and stop from its log and output. Then the spread of
# each recipe (min / median / max) and the comparisons the notes draw on.
#
#   sh examples/ensemble_table.sh BUILD_DIR RUNS_DIR OUT_MD
#
# Deterministic: the same runs give the same page (two gaits at a time).
set -eu
build=${1:?usage: ensemble_table.sh BUILD_DIR RUNS_DIR OUT_MD}
runs=${2:?usage: ensemble_table.sh BUILD_DIR RUNS_DIR OUT_MD}
out=${3:?usage: ensemble_table.sh BUILD_DIR RUNS_DIR OUT_MD}
# the page is written at the end: its directory must be writable before the runs
odir=$(dirname "$out")
[ -d "$odir" ] && [ -w "$odir" ] || { echo "ensemble_table: cannot write $out (no writable $odir)" >&2; exit 3; }
[ ! -e "$out" ] || { [ -f "$out" ] && [ -w "$out" ]; } ||
    { echo "ensemble_table: $out is not a writable regular file" >&2; exit 3; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# the option VALUE of OPT in a recipe text ('' if absent)
optval() { printf '%s\n' "$1" | tr ' ' '\n' | awk -v o="$2" 'p { print; exit } $0 == o { p = 1 }'; }

# the recipe's condition as walk options (its --incline, --load, --speed, --duration)
condargs() {
    a=""
    for o in --incline --load --speed --duration; do
        v=$(optval "$1" $o)
        [ -z "$v" ] || a="$a $o $v"
    done
    printf '%s' "${a# }"
}

# every search with a verified vector: NAME SEED MODEL(-) START PARAMS
: > "$tmp/list"
for rec in "$runs"/*.recipe; do
    [ -f "$rec" ] || continue
    name=$(basename "$rec" .recipe)
    r=$(cat "$rec")
    model=$(optval "$r" --model); [ -n "$model" ] || model=-
    cond=$(condargs "$r"); [ -n "$cond" ] || cond=-
    start=$(optval "$r" --start)
    if [ -n "$start" ]; then start="continued: \`$start\`"; else start="guess"; fi
    for v in "$runs/${name}"_s*.verified.txt; do
        [ -f "$v" ] || continue
        seed=${v##*_s}; seed=${seed%.verified.txt}
        printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$seed" "$model" "$start" "$v" "$cond" >> "$tmp/list"
    done
done
sort -t "$(printf '\t')" -k1,1 -k2,2n "$tmp/list" > "$tmp/sorted"

measure() {
    id=$1 model=$2 params=$3 cond=$4
    margs="--params $params"
    [ "$model" = - ] || margs="$margs --model $model"
    [ "$cond" = - ] || margs="$margs $cond"
    # shellcheck disable=SC2086
    "$build/walk" $margs --csv "$tmp/$id.csv" --svg "$tmp/$id.svg" > "$tmp/$id.walk" 2>&1 || true
}
set --
while IFS="$(printf '\t')" read -r name seed model start params cond; do
    measure "${name}_$seed" "$model" "$params" "$cond" &
    set -- "$@" $!
    if [ $# -ge 2 ]; then wait "$1"; shift; fi
done < "$tmp/sorted"
wait

# field K of the walk output line starting with LABEL
wf() { awk -v l="$2" -v k="$3" 'index($0, l) == 1 { s = substr($0, length(l) + 1); n = split(s, w, " "); print w[k]; exit }' "$tmp/$1.walk"; }

# one row per search, tab-separated, for the tables and the spreads
: > "$tmp/rows"
while IFS="$(printf '\t')" read -r name seed model start params cond; do
    id=${name}_$seed
    csv=$runs/${name}_s$seed.csv
    gens=n/a evals=n/a wall=n/a stop="running (ended for time)"
    if [ -f "$csv" ]; then
        last=$(grep -v '^#' "$csv" | tail -n 1)
        gens=$(echo "$last" | cut -d, -f1); evals=$(echo "$last" | cut -d, -f2)
        wall=$(echo "$last" | cut -d, -f15 | awk '{ printf "%.0f", $1 }')
    fi
    if [ -f "$runs/${name}_s$seed.out" ] && grep -q "^stop" "$runs/${name}_s$seed.out"; then
        stop=$(grep "^stop" "$runs/${name}_s$seed.out" | tail -n 1 | sed 's/^stop: //; s/ (generation.*//')
    fi
    vgen=$(sed -n 's/^# gait optimize: verified objective .* (generation \([0-9]*\),.*/\1/p' "$params")
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' \
        "$name" "$seed" "$start" "$gens" "$evals" "$wall" "$stop" "${vgen:-?}" \
        "$(wf $id '  objective' 1)" "$(wf $id '    J_vel' 1)" "$(wf $id '    J_head' 1)" \
        "$(wf $id '    J_effort' 1)" "$(wf $id '  speed, strides (m/s)' 1)" \
        "$(wf $id '    + basal, strides (W/kg)' 1)" "$(wf $id '  stride length (m)' 1)" \
        "$(wf $id '  cadence (steps/min)' 1)" \
        "$(wf $id '  Hip flexion' 1)" "$(wf $id '  Knee flexion' 1)" "$(wf $id '  Ankle dorsiflexion' 1)" \
        "$(wf $id '    mean of the 3 angles' 1)" \
        "$(wf $id '  Hip extensor moment' 1)" "$(wf $id '  Knee extensor moment' 1)" \
        "$(wf $id '  Ankle plantarflexor moment' 1)" "$(wf $id '    mean of the 3 moments' 1)" >> "$tmp/rows"
done < "$tmp/sorted"

# min / median / max of column C over the rows of recipe N ('' = all)
spread() {
    awk -F'\t' -v n="$1" -v c="$2" '(n == "" || $1 == n) && $c != "" && $c != "n/a" { v[++k] = $c + 0 }
        END { if (!k) { print "n/a"; exit }
              for (i = 1; i <= k; i++) for (j = i + 1; j <= k; j++) if (v[j] < v[i]) { t = v[i]; v[i] = v[j]; v[j] = t }
              med = k % 2 ? v[(k + 1) / 2] : (v[k / 2] + v[k / 2 + 1]) / 2
              printf "%s / %s / %s", v[1], med, v[k] }' "$tmp/rows"
}

{
echo "# Independent searches: the spread of every figure"
echo
echo "<!-- GENERATED by examples/ensemble_table.sh (make ensemble) from the runs of docs/runs/ensemble/;"
echo "     do not edit: run more searches (examples/ensemble.sh) and regenerate. -->"
echo
echo "Each recipe of \`docs/runs/ensemble/\` is one search setting run with several seeds by the ensemble runner"
echo "(\`examples/ensemble.sh\`, commands and wall times in [runs/ensemble/README.md](runs/ensemble/README.md)). A"
echo "row is one search's verified best: the lowest-ranked vector of the search that walks 120 s in fresh runs under"
echo "DOPRI5 at rtol 1e-5 and 1e-7 and under RKC at 1e-4. Every figure is that vector evaluated again with the"
echo "recipe's model and condition (its incline and load) under \`gait_env_default\` (DOPRI5, rtol 1e-5, 10 s) by \`build/walk\`: R and its terms over"
echo "the whole run, the gait over strides 3 on (speed, metabolic power with basal, stride, cadence), and the"
echo "percentage of the gait cycle within 1 SD of Bovi 2011's medium-speed means (ankle data +20 deg)."
echo
echo "## Every search"
echo
echo "| recipe | seed | start | generations | evaluations | wall (s) | stopped | verified at gen. | R | J_vel | J_head | J_effort | speed (m/s) | metabolic with basal (W/kg) | stride (m) | cadence (steps/min) |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
awk -F'\t' '{ printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
    $1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13, $14, $15, $16 }' "$tmp/rows"
echo
echo "## Against normal walking (Bovi 2011 medium, % of the cycle within 1 SD)"
echo
echo "| recipe | seed | R | hip angle | knee angle | ankle angle | angles | hip moment | knee moment | ankle moment | moments |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
awk -F'\t' '{ printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
    $1, $2, $9, $17, $18, $19, $20, $21, $22, $23, $24 }' "$tmp/rows"
echo
echo "## The spread of each recipe (min / median / max over its searches)"
echo
echo "| recipe | searches | R | speed (m/s) | metabolic with basal (W/kg) | angles % | hip | knee | ankle | moments % | hip | knee | ankle |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for name in $(cut -f1 "$tmp/rows" | uniq); do
    cnt=$(awk -F'\t' -v n="$name" '$1 == n' "$tmp/rows" | wc -l | tr -d ' ')
    echo "| $name | $cnt | $(spread "$name" 9) | $(spread "$name" 13) | $(spread "$name" 14) | $(spread "$name" 20) | $(spread "$name" 17) | $(spread "$name" 18) | $(spread "$name" 19) | $(spread "$name" 24) | $(spread "$name" 21) | $(spread "$name" 22) | $(spread "$name" 23) |"
done
echo
echo "## The cost of the searches"
echo
echo "From the last line of each search's log (\`optimize\` with early rejection, docs/optimize.md): the"
echo "simulated seconds and derivative calls it spent, the candidates stopped early and what that left unsimulated."
echo
echo "| recipe | seed | simulated (s) | derivative calls | stopped early | run on for the selection | selection not exact (generations) | not simulated, at most (s) |"
echo "|---|---|---|---|---|---|---|---|"
while IFS="$(printf '\t')" read -r name seed model start params cond; do
    csv=$runs/${name}_s$seed.csv
    # the last '#' line of a finished session (the logs of the optimiser
    # before version 10 of its checkpoints), else the last generation's
    # cumulative columns (stopped and inexact per generation summed)
    line=$(grep '^# simulated_s' "$csv" 2>/dev/null | tail -n 1 || true)
    if [ -n "$line" ]; then
        echo "$line" | awk -v n="$name" -v s="$seed" '{ for (i = 2; i < NF; i += 2) f[$i] = $(i + 1)
            printf "| %s | %s | %.0f | %.3g | %s | %s | %s | %.0f |\n", n, s, f["simulated_s"], f["calls"], f["stopped"],
                f["completed"], f["inexact"], f["saved_s_at_most"] }'
    elif [ -f "$csv" ] && head -n 1 "$csv" | grep -q ',saved_s$'; then
        grep -v '^#' "$csv" | awk -F, -v n="$name" -v s="$seed" 'NR > 1 { st += $19; ix += $20; sim = $21; c = $22; sv = $23 }
            END { printf "| %s | %s | %.0f | %.3g | %d | (not logged) | %d | %.0f |\n", n, s, sim, c, st, ix, sv }'
    else
        echo "| $name | $seed | (search not finished) | | | | | |"
    fi
done < "$tmp/sorted"
echo
if [ -f docs/ensemble_notes.md ]; then
    echo "## What the tables say (hand-written)"
    echo
    cat docs/ensemble_notes.md
    echo
fi
echo "## Regenerating"
echo
echo '```sh'
echo 'sh docs/runs/ensemble/run_level.sh   # the searches (resumable; hours on two cores)'
echo 'make ensemble                        # this page from docs/runs/ensemble/'
echo '```'
} > "$out"

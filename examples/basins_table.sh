#!/bin/sh
# basins_table.sh - one table of gaits side by side (issue 30, docs/basins.md):
# each NAME=PARAMS[:MODEL] evaluated by build/walk under gait_env_default
# (DOPRI5, rtol 1e-5, 10 s): R, speed, metabolic power, % of the cycle within
# 1 SD of Bovi 2011 (angles, moments, per joint) and the four defects (the
# early-stance hip-extensor peak, the foot slap, the knee at heel strike, the
# braking spike). Prints the Markdown table on stdout.
#   sh examples/basins_table.sh BUILD_DIR NAME=PARAMS[:MODEL] ...
set -eu
build=${1:?usage: basins_table.sh BUILD_DIR NAME=PARAMS[:MODEL] ...}
shift
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
k=0
for arg; do
    k=$((k + 1))
    name=${arg%%=*} rest=${arg#*=}
    params=${rest%%:*} model=
    case $rest in *:*) model=${rest#*:} ;; esac
    [ -f "$params" ] || { echo "basins_table: no file '$params'" >&2; exit 3; }
    printf '%s\n' "$name" > "$tmp/$k.name"
    # shellcheck disable=SC2086
    "$build/walk" --params "$params" ${model:+--model "$model"} --csv "$tmp/$k.csv" --svg "$tmp/$k.svg" \
        > "$tmp/$k.walk" 2>&1 &
    if [ $((k % 2)) -eq 0 ]; then wait; fi
done
wait
wf() { awk -v l="$2" -v k="$3" 'index($0, l) == 1 { s = substr($0, length(l) + 1); n = split(s, w, " "); print w[k]; exit }' "$1"; }
echo "| gait | R | speed (m/s) | + basal (W/kg) | angles % | hip | knee | ankle | moments % | hip | knee | ankle | hip ext. peak 0-20 % (N m/kg) | foot slap (deg) | knee at HS (deg) | braking (BW) |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
i=0
while [ $i -lt $k ]; do
    i=$((i + 1)); w=$tmp/$i.walk
    printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n' "$(cat "$tmp/$i.name")" \
        "$(wf "$w" '  objective' 1)" "$(wf "$w" '  speed, strides (m/s)' 1)" "$(wf "$w" '    + basal, strides (W/kg)' 1)" \
        "$(wf "$w" '    mean of the 3 angles' 1)" "$(wf "$w" '  Hip flexion' 1)" "$(wf "$w" '  Knee flexion' 1)" \
        "$(wf "$w" '  Ankle dorsiflexion' 1)" "$(wf "$w" '    mean of the 3 moments' 1)" \
        "$(wf "$w" '  Hip extensor moment' 1)" "$(wf "$w" '  Knee extensor moment' 1)" \
        "$(wf "$w" '  Ankle plantarflexor moment' 1)" "$(wf "$w" '  hip extensor moment, max 0-20 %' 1)" \
        "$(wf "$w" '  ankle, min 0-15 % (foot slap)' 1)" "$(wf "$w" '  knee flexion at heel strike' 1)" \
        "$(wf "$w" '  peak braking force (BW)' 1)"
done

#!/bin/sh
# basins_terms.sh - where two gaits' objectives differ (issue 30,
# docs/basins.md, "What holds a human gait back"): the paper's objective R of
# each NAME=PARAMS[:MODEL] by its terms (500000 J_fail, 50 J_vel, 25 J_head,
# J_effort) and the metabolic power of each muscle over the analysed strides
# (both legs together), each evaluated by `gait eval --json` under
# gait_env_default, with the difference B - A; the muscles sorted by it.
# Prints two Markdown tables on stdout.
#   sh examples/basins_terms.sh BUILD_DIR A=PARAMS[:MODEL] B=PARAMS[:MODEL]
set -eu
build=${1:?usage: basins_terms.sh BUILD_DIR A=PARAMS[:MODEL] B=PARAMS[:MODEL]}
[ $# -eq 3 ] || { echo "usage: basins_terms.sh BUILD_DIR A=PARAMS[:MODEL] B=PARAMS[:MODEL]" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
k=0
for arg in "$2" "$3"; do
    k=$((k + 1))
    name=${arg%%=*} rest=${arg#*=}
    params=${rest%%:*} model=
    case $rest in *:*) model=${rest#*:} ;; esac
    [ -f "$params" ] || { echo "basins_terms: no file '$params'" >&2; exit 3; }
    printf '%s\n' "$name" > "$tmp/$k.name"
    # shellcheck disable=SC2086
    "$build/gait" eval --json --params "$params" ${model:+--model "$model"} > "$tmp/$k.json"
done
python3 - "$tmp" <<'PY'
import json, sys
t = sys.argv[1]
g = [json.load(open('%s/%d.json' % (t, k))) for k in (1, 2)]
n = [open('%s/%d.name' % (t, k)).read().strip() for k in (1, 2)]
terms = [('500000 J_fail', 'j_fail', 500000.0), ('50 J_vel', 'j_vel', 50.0), ('25 J_head', 'j_head', 25.0),
         ('J_effort', 'j_effort', 1.0)]
print('| term | %s | %s | difference |' % (n[0], n[1]))
print('|---|---|---|---|')
for label, key, w in terms:
    a, b = w * g[0][key], w * g[1][key]
    print('| %s | %.4f | %.4f | %+.4f |' % (label, a, b, b - a))
print('| **R** | **%.4f** | **%.4f** | **%+.4f** |' % (g[0]['objective'], g[1]['objective'],
                                                      g[1]['objective'] - g[0]['objective']))
print()
mus = {}
for k in (0, 1):
    for m, w in g[k]['muscle_metabolic_w'].items():
        base = m.rsplit('_', 1)[0]
        mus.setdefault(base, [0.0, 0.0])[k] += w
tot = [sum(v[k] for v in mus.values()) for k in (0, 1)]
print('| muscle (both legs), W over the analysed strides | %s | %s | difference |' % (n[0], n[1]))
print('|---|---|---|---|')
for m, v in sorted(mus.items(), key=lambda kv: kv[1][1] - kv[1][0]):
    print('| %s | %.1f | %.1f | %+.1f |' % (m, v[0], v[1], v[1] - v[0]))
print('| **all muscles** | **%.1f** | **%.1f** | **%+.1f** |' % (tot[0], tot[1], tot[1] - tot[0]))
print()
print('(speed over the analysed strides: %s %.3f m/s, %s %.3f m/s; metabolic power with basal %.3f and '
      '%.3f W/kg)' % (n[0], g[0]['strides_speed'], n[1], g[1]['strides_speed'],
                      (g[0]['strides_metabolic_w'] + g[0]['basal_w']) / g[0]['body_mass_kg'],
                      (g[1]['strides_metabolic_w'] + g[1]['basal_w']) / g[1]['body_mass_kg']))
PY

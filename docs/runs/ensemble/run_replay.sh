#!/bin/sh
# Issue 30, fidelity along the search: a finished search of this directory run
# again from its start with the command its output records (the "reproduce"
# line) plus --trace, so that the best of every 10th generation is kept
# (docs/runs/trace/NAME_sSEED.trace). The search is deterministic, so the
# replay is the same search: its final best must be the original's, bit for
# bit, which this script checks. Then examples/fidelity.sh evaluates the traces.
#   OPTIMIZE=build/optimize sh docs/runs/ensemble/run_replay.sh NAME_sSEED ...
set -eu
OPT=${OPTIMIZE:-build/optimize}
D=docs/runs/ensemble
T=docs/runs/trace
mkdir -p $T
for run; do
    out=$D/$run.out
    [ -f "$out" ] || { echo "run_replay: no $out" >&2; exit 2; }
    if [ -f "$T/$run.replay.out" ] && grep -q "^final best" "$T/$run.replay.out"; then
        echo "run_replay: $run done"; continue
    fi
    cmd=$(sed -n 's/^reproduce (add --out\/--log\/--checkpoint as wanted): [^ ]* //p' "$out" | tail -n 1)
    [ -n "$cmd" ] || { echo "run_replay: $out has no reproduce line" >&2; exit 2; }
    rm -f "$T/$run.trace"
    t0=$(date +%s)
    # shellcheck disable=SC2086
    "$OPT" $cmd --trace "$T/$run.trace" --log "$T/$run.replay.csv" > "$T/$run.replay.out" 2>&1
    want=$(grep "^final best" "$out" | tail -n 1)
    got=$(grep "^final best" "$T/$run.replay.out" | tail -n 1)
    if [ "$want" != "$got" ]; then
        echo "run_replay: $run: the replay ended elsewhere: '$got' against '$want'" >&2
        exit 1
    fi
    echo "run_replay: $run: the same final best ($got), $(($(date +%s) - t0)) s"
done

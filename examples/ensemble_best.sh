#!/bin/sh
# ensemble_best.sh DIR NAME - the verified best of NAME's searches in DIR
# (examples/ensemble.sh's DIR/NAME_sSEED.verified.txt) with the lowest
# verified R (line 1 of each file), ties to the lower seed: the rule by which
# a condition's shipped gait is chosen. Prints its path (nothing if none).
set -eu
[ $# -eq 2 ] || { echo "usage: ensemble_best.sh DIR NAME" >&2; exit 2; }
for f in "$1/$2"_s*.verified.txt; do
    [ -f "$f" ] || continue
    r=$(sed -n '1s/^# gait optimize: verified objective \([^ ]*\).*/\1/p' "$f")
    [ -n "$r" ] && printf '%s %s\n' "$r" "$f"
done | sort -g -k1,1 -k2,2 | sed -n '1s/^[^ ]* //p'

#!/bin/sh
# check_layers.sh - which file of src/ calls which other file's functions, and
# a check that these calls form no circle (style.md, "One home per service":
# src/ reads as layers with no import upward; docs/embedding.md, "The files
# of src/").
#
#   usage: tests/check_layers.sh build/libgait.a      (NM=... picks nm)
#
# From nm's sysv output of the archive: for every member, the symbols it
# defines (text, read-only data) and those it leaves undefined; an undefined
# symbol that another member defines is an edge "member -> definer". Prints
# one line per member, "file -> other (symbols), ...", then the files layer
# by layer (a file's layer is one more than the highest of those it calls),
# and fails (exit 1) naming the files of any circle.
# Needs an nm with the sysv output format (GNU binutils or LLVM).
set -u

NM=${NM:-nm}
lib=${1:-}
if [ -z "$lib" ] || [ ! -f "$lib" ]; then
    echo "check_layers: usage: $0 libgait.a (archive '$lib' not found)" >&2
    exit 1
fi

"$NM" -f sysv "$lib" 2>/dev/null | awk -F'|' '
    function trim(s) { gsub(/^[ \t]+|[ \t]+$/, "", s); return s }
    /^Symbols from / {
        m = $0; sub(/^Symbols from [^[]*\[/, "", m); sub(/\.o\]:$/, "", m)
        if (!(m in seen)) { seen[m] = 1; order[++nm] = m }
        next }
    NF >= 7 {
        name = trim($1); cls = trim($3)
        if (cls == "U") { nu[m]++; und[m, nu[m]] = name }
        else if (cls ~ /^[TRDBW]$/) def[name] = m
        next }
    END {
        if (nm == 0) { print "check_layers: FAIL: no members found in the archive"; exit 1 }
        # edges: uses[a, b] = the symbols of b that a calls
        for (i = 1; i <= nm; i++) {
            a = order[i]
            for (k = 1; k <= nu[a]; k++) {
                s = und[a, k]
                if (!(s in def) || def[s] == a) continue
                b = def[s]
                if (!((a, b) in uses)) { nout[a]++; out[a, nout[a]] = b; uses[a, b] = s }
                else uses[a, b] = uses[a, b] ", " s
            }
        }
        print "check_layers: calls between the files of src/ (file -> the files whose functions it calls):"
        for (i = 1; i <= nm; i++) {
            a = order[i]; line = ""
            for (k = 1; k <= nout[a]; k++) {
                b = out[a, k]
                line = line (k > 1 ? "; " : "") b " (" uses[a, b] ")"
            }
            printf "  %-11s -> %s\n", a, (line == "" ? "(none)" : line)
        }
        # layers by repeated relaxation; a circle never settles
        for (i = 1; i <= nm; i++) layer[order[i]] = 0
        for (pass = 0; pass <= nm; pass++) {
            changed = 0
            for (i = 1; i <= nm; i++) {
                a = order[i]
                for (k = 1; k <= nout[a]; k++)
                    if (layer[out[a, k]] + 1 > layer[a]) { layer[a] = layer[out[a, k]] + 1; changed = 1 }
            }
            if (!changed) break
        }
        if (changed) {
            # the files on a circle: those that reach themselves
            for (i = 1; i <= nm; i++) {
                a = order[i]; delete reach; n = 0
                for (k = 1; k <= nout[a]; k++) { q[++n] = out[a, k]; reach[out[a, k]] = 1 }
                for (j = 1; j <= n; j++)
                    for (k = 1; k <= nout[q[j]]; k++)
                        if (!(out[q[j], k] in reach)) { reach[out[q[j], k]] = 1; q[++n] = out[q[j], k] }
                if (a in reach) circle = circle " " a
            }
            print "check_layers: FAIL: the calls form a circle through:" circle
            exit 1
        }
        print "check_layers: layers (a file calls only files of lower layers):"
        top = 0
        for (i = 1; i <= nm; i++) if (layer[order[i]] > top) top = layer[order[i]]
        for (l = 0; l <= top; l++) {
            line = ""
            for (i = 1; i <= nm; i++) if (layer[order[i]] == l) line = line " " order[i]
            print "  " l ":" line
        }
        print "check_layers: OK (no circle)"
    }'

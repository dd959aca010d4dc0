#!/bin/sh
# check_results.sh - checks what examples/results.c wrote: every condition is
# in every table, no number is NaN or infinite, a walking condition has a
# number in every cell, the tables agree with each other and with the CSV,
# every cadence is a human one (60-200 steps/min, and 120 x speed / stride
# length within 10 %), the optional stability table's impulses are 0.1 s x
# its forces, and every figure the page names exists and is a complete SVG.
#
#   usage: tests/check_results.sh [--self-test] [--walk FILE] [--notes FILE]
#                                 DIR RESULTS_BINARY [CONDITION ...]
#
# The expected conditions are `RESULTS_BINARY --list CONDITION ...` (the
# library's presets plus the extra conditions given). --self-test also checks
# that the checker fails on a copy with a NaN, a missing row, a truncated
# figure, a cadence of 1229 steps/min or a wrong impulse, and (with --notes)
# on notes that type in a figure of the tables. --walk FILE compares the
# "level" row of results.csv with build/walk's printed summary of the same run
# (FILE: its output at the same duration), so that the two programs keep
# reading examples/gaitcycle.h the same way (including the knee's
# loading-response peak, 0-25 %). --notes FILE (the hand-written notes,
# docs/results_notes.md) fails if the page's notes section has a placeholder
# left, or if FILE types in a number that the page's tables or generated
# comparison print: such figures must be placeholders, so that they cannot go
# stale (a typed number that only happens to equal one is listed on the
# notes' line "<!-- figures not from the tables: ... -->").
# Exit 0 if all is well, 1 with one line per problem otherwise.
set -u

self_test=0
walk=
notes=
while :; do
    case ${1:-} in
    --self-test) self_test=1; shift ;;
    --walk) walk=${2:-}; shift 2 ;;
    --notes) notes=${2:-}; shift 2 ;;
    *) break ;;
    esac
done
dir=${1:-}
bin=${2:-}
if [ -z "$dir" ] || [ -z "$bin" ] || [ ! -x "$bin" ]; then
    echo "check_results: usage: $0 [--self-test] [--walk FILE] [--notes FILE] DIR RESULTS_BINARY [CONDITION ...]" >&2
    exit 1
fi
shift 2
names=$("$bin" --list "$@") || { echo "check_results: FAIL: $bin --list" >&2; exit 1; }

# check DIR: prints one line per problem, returns the number of problems (max 1)
check() {
    d=$1
    md=$d/results.md
    csv=$d/results.csv
    for f in "$md" "$csv" "$d/experiments.md"; do
        if [ ! -s "$f" ]; then
            echo "check_results: FAIL: $f missing or empty"
            return 1
        fi
    done
    printf '%s\n' "$names" | awk -v md="$md" -v csv="$csv" '
        function fail(msg) { print "check_results: FAIL: " msg; bad = 1 }
        function trim(s) { gsub(/^[ \t]+|[ \t]+$/, "", s); return s }
        function isnum(s) { return s ~ /^[-+]?[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?$/ }
        # expected names from stdin
        FILENAME == "-" { if ($0 != "") { want[$0] = 1; nwant++ } next }
        # results.md: the tables after "<!-- table: NAME -->"
        FILENAME == md {
            if (tolower($0) ~ /(^|[^a-z])(nan|inf|infinity)([^a-z]|$)/)
                fail(md ": line " FNR ": not a number: " $0)
            if ($0 ~ /^<!-- table: /) {
                t = $0; sub(/^<!-- table: /, "", t); sub(/ -->$/, "", t)
                tables[++nt] = t; row = 0; next
            }
            if (t == "" || $0 !~ /^\|/) { t = ""; next }
            ncol = split($0, cell, "|") - 2
            row++
            if (row == 1) { cols[t] = ncol; next }
            if (row == 2) next
            if (ncol != cols[t]) fail(md ": table " t ": row " row " has " ncol " cells, header " cols[t])
            if (t == "stability") {
                # walks (s) x 3, multipliers x 3, then force (N) and impulse (N s) twice
                name = trim(cell[2])
                for (k = 3; k <= ncol + 1; k++)
                    if (!isnum(trim(cell[k])) && trim(cell[k]) != "n/a" && trim(cell[k]) != "fell")
                        fail(md ": table stability: " name ": cell " (k - 1) " is not a number: " trim(cell[k]))
                for (k = 9; k <= 11; k += 2) {
                    a = trim(cell[k]); b = trim(cell[k + 1])
                    tol = 0.1 * (a + 0 < 0 ? -a : a + 0) * 0.001 + 0.051
                    if ((a == "n/a") != (b == "n/a") || (a != "n/a" && (b - 0.1 * a > tol || 0.1 * a - b > tol)))
                        fail(md ": table stability: " name ": impulse " b " N s is not 0.1 s x " a " N")
                }
                next
            }
            if (t == "spread") {
                # recipe, searches (seeds), gaits that walk, then "value" or "value (lo-hi)"
                # with lo <= value <= hi (the value is one of the gaits)
                name = trim(cell[2])
                sub(/ \((FELL|IRREGULAR)\)$/, "", name)
                if (!(name in want)) fail(md ": table spread: unexpected condition " name)
                if (trim(cell[4]) !~ /^[0-9]+ \([0-9,]+\)( \+ the shipped gait)?$/)
                    fail(md ": table spread: " name ": searches cell: " trim(cell[4]))
                if (!isnum(trim(cell[5]))) fail(md ": table spread: " name ": gaits that walk: " trim(cell[5]))
                for (k = 6; k <= ncol + 1; k++) {
                    c = trim(cell[k])
                    if (isnum(c)) continue
                    if (c !~ /^[-+]?[0-9.]+ \([-+]?[0-9.]+-[-+]?[0-9.]+\)$/ && c !~ /^[-+]?[0-9.]+ \(-[0-9.]+--[0-9.]+\)$/) {
                        fail(md ": table spread: " name ": cell " (k - 1) " is not a value and range: " c); continue
                    }
                    sv = c; sub(/ .*/, "", sv); sr = c; sub(/^[^(]*\(/, "", sr); sub(/\)$/, "", sr)
                    slo = sr; shi = sr
                    if (match(sr, /^-?[0-9.]+-/)) { slo = substr(sr, 1, RLENGTH - 1); shi = substr(sr, RLENGTH + 1) }
                    if (slo + 0 > sv + 0 || sv + 0 > shi + 0)
                        fail(md ": table spread: " name ": cell " (k - 1) ": " sv " outside its range " slo " to " shi)
                }
                next
            }
            name = trim(cell[2])
            flagged = name ~ / \((FELL|IRREGULAR)\)$/
            sub(/ \((FELL|IRREGULAR)\)$/, "", name)
            seen[t, name]++
            if (!(name in want)) fail(md ": table " t ": unexpected condition " name)
            if (t != "outcome" && !flagged)
                for (k = 3; k <= ncol + 1; k++)
                    if (!isnum(trim(cell[k])))
                        fail(md ": table " t ": " name ": cell " (k - 1) " is not a number: " trim(cell[k]))
            if (t == "outcome") { outcome_flag[name] = flagged }
            if (t == "gait" && !flagged) {
                d = trim(cell[8]) - trim(cell[7])
                if (d < 1.50 || d > 1.52) fail(md ": " name ": + basal - muscles = " d ", not 1.51 W/kg")
            }
            # a cadence is a human one, flagged or not (decline5 once read 1229 steps/min)
            if (t == "gait" && isnum(trim(cell[5])) && (trim(cell[5]) + 0 < 60 || trim(cell[5]) + 0 > 200))
                fail(md ": " name ": cadence " trim(cell[5]) " steps/min, outside 60-200")
            next
        }
        # results.csv
        FILENAME == csv {
            if (FNR == 1) {
                ncsv = split($0, head, ",")
                for (k = 1; k <= ncsv; k++) col[head[k]] = k
                split("speed_m_s stride_length_m cadence_steps_min", need_col, " ")
                for (k = 1; k <= 3; k++) if (!(need_col[k] in col)) fail(csv ": no column " need_col[k])
                next
            }
            n = split($0, v, ",")
            # every cadence, walking or not: 60-200 steps/min, and two steps per stride
            cad = v[col["cadence_steps_min"]] ""; sp = v[col["speed_m_s"]] ""; sl = v[col["stride_length_m"]] ""
            if (isnum(cad)) {
                cad += 0; sp += 0; sl += 0
                if (cad < 60 || cad > 200) fail(csv ": " v[1] ": cadence " cad " steps/min, outside 60-200")
                if (sl > 0) {
                    c2 = 120 * sp / sl
                    if (c2 - cad > 0.1 * cad || cad - c2 > 0.1 * cad)
                        fail(csv ": " v[1] ": cadence " cad " steps/min, but 120 x speed / stride length = " c2)
                }
            }
            if (n != ncsv) fail(csv ": line " FNR ": " n " fields, header " ncsv)
            if (tolower($0) ~ /(^|[^a-z])(nan|inf|infinity)([^a-z]|$)/) fail(csv ": line " FNR ": not a number")
            csvseen[v[1]]++
            if (v[4] == 1) {
                for (k = 2; k <= n; k++) if (head[k] != "model" && !isnum(v[k])) fail(csv ": " v[1] ": field " head[k] " empty")
                # metabolic per kg of total mass x (80 + load) = per kg of body x 80
                a = v[17] * (80 + v[3]); b = v[15] * 80
                if (a - b > 1e-3 * b || b - a > 1e-3 * b) fail(csv ": " v[1] ": per-kg metabolic columns disagree")
            }
            if (!(v[1] in want)) fail(csv ": unexpected condition " v[1])
            if ((v[1] in outcome_flag) && outcome_flag[v[1]] == (v[4] == 1))
                fail(csv ": " v[1] ": walks = " v[4] " but the page says otherwise")
            next
        }
        END {
            if (nwant == 0) fail("no expected conditions")
            split("outcome gait kinetics band muscles", need, " ")
            for (i = 1; i <= 5; i++) {
                found = 0
                for (j = 1; j <= nt; j++) if (tables[j] == need[i]) found = 1
                if (!found) fail(md ": table " need[i] " missing")
                for (w in want) if (seen[need[i], w] != 1)
                    fail(md ": table " need[i] ": condition " w " appears " (seen[need[i], w] + 0) " times")
            }
            for (w in want) if (csvseen[w] != 1) fail(csv ": condition " w " appears " (csvseen[w] + 0) " times")
            exit bad
        }' - "$md" "$csv" || return 1

    # every figure the page names: present, complete, no NaN coordinates
    figs=$(sed -n 's/.*](\([^)]*\.svg\)).*/\1/p' "$md")
    if [ -z "$figs" ]; then
        echo "check_results: FAIL: $md names no figure"
        return 1
    fi
    for s in $figs; do
        f=$d/$s
        if [ ! -s "$f" ] || ! head -n 1 "$f" | grep -q '^<?xml' ||
            [ "$(tail -n 1 "$f")" != "</svg>" ]; then
            echo "check_results: FAIL: $f missing or incomplete"
            return 1
        fi
        if grep -qiE '(^|[^a-z])(nan|inf)([^a-z]|$)' "$f"; then
            echo "check_results: FAIL: $f has a non-finite number"
            return 1
        fi
    done
    if ! grep -q '^<!-- table: runs -->' "$d/experiments.md"; then
        echo "check_results: FAIL: $d/experiments.md has no runs table"
        return 1
    fi
    return 0
}

check "$dir" || exit 1
echo "check_results: $dir: $(printf '%s\n' "$names" | wc -l | tr -d ' ') conditions, tables and figures consistent"

if [ -n "$walk" ]; then
    awk -v csv="$dir/results.csv" '
        function fail(msg) { print "check_results: FAIL: --walk: " msg; bad = 1 }
        function near(name, a, b, tol) {
            if (a == "" || b == "" || a - b > tol || b - a > tol)
                fail(name ": walk " a ", results " b)
            n++
        }
        # the first number on a line of walk'"'"'s summary
        function first(   k) { for (k = 1; k <= NF; k++) if ($k ~ /^[0-9.]+$/) return $k; return "" }
        FILENAME != csv && /^  speed, strides/ { w["speed"] = first() }
        FILENAME != csv && /^  stride length/ { w["stride"] = first() }
        FILENAME != csv && /^  cadence/ { w["cadence"] = first() }
        FILENAME != csv && /^  stance, R touching/ { w["stance"] = first() }
        FILENAME != csv && /^    \+ basal, strides/ { w["met"] = first() }
        FILENAME != csv && /^  knee flexion, max 0-25 %/ { w["knee_lr"] = first() }
        FILENAME == csv && FNR == 1 { nh = split($0, head, ","); for (k = 1; k <= nh; k++) col[head[k]] = k }
        FILENAME == csv && /^level,/ { split($0, v, ","); have = 1 }
        END {
            if (!have) fail("no level row in " csv)
            near("speed", w["speed"], v[9], 0.0006)
            near("stride length", w["stride"], v[10], 0.0006)
            near("cadence", w["cadence"], v[12], 0.06)
            near("stance", w["stance"], v[14], 0.06)
            near("metabolic with basal", w["met"], v[16], 0.0006)
            # the same window: results.c KNEE_LR_PCT, walk.c "knee flexion, max 0-25 %"
            if (!("knee_flex_lr_deg" in col)) fail("no column knee_flex_lr_deg in " csv)
            else near("knee flexion, loading response (max 0-25 %)", w["knee_lr"], v[col["knee_flex_lr_deg"]], 0.06)
            if (!bad) print "check_results: --walk: level agrees with walk in " n " figures"
            exit bad
        }' "$walk" "$dir/results.csv" || exit 1
fi

# lint_notes NOTES MD: the notes' placeholders are all filled in, and NOTES
# types in no number that MD's tables or generated comparison print (unless
# the notes list it as one that is not from the tables)
lint_notes() {
    awk -v nf="$1" '
        function fail(msg) { print "check_results: FAIL: --notes: " msg; bad = 1 }
        function nums(s, arr,   t) {
            while (match(s, /[0-9]+\.[0-9]+/)) { t = substr(s, RSTART, RLENGTH); arr[t] = 1; s = substr(s, RSTART + RLENGTH) }
        }
        FILENAME != nf && /^## Interpretation/ { sect = "notes"; next }
        FILENAME != nf && /^## Comparison with the paper/ { sect = "cmp"; next }
        FILENAME != nf && /^## Stability/ { sect = "stab"; next }
        FILENAME != nf && /^## / { sect = "other"; next }
        # the stability table (from docs/stability.tsv): the notes do not quote it
        FILENAME != nf && sect == "stab" { next }
        FILENAME != nf && sect == "notes" && /\{\{|\}\}/ { fail("results.md line " FNR ": a placeholder is left: " $0) }
        FILENAME != nf && sect == "notes" { next }
        # generated figures: the cells of the condition tables and the comparison bullets
        FILENAME != nf && /^\| / && !/^\| condition/ { s = $0; sub(/^\| [^|]*\|/, "", s); nums(s, gen); next }
        FILENAME != nf && sect == "cmp" && /^- / { nums($0, gen); next }
        # reference numbers (paper, data, model constants) in the rest of the page
        FILENAME != nf { nums($0, ref); next }
        FILENAME == nf && /^<!-- figures not from the tables:/ {
            s = $0; sub(/^<!-- figures not from the tables:/, "", s); sub(/-->.*/, "", s)
            n = split(s, a, " "); for (k = 1; k <= n; k++) allow[a[k]] = 1; next
        }
        FILENAME == nf && /^<!--/ { next }
        FILENAME == nf {
            s = $0; gsub(/\{\{[^}]*\}\}/, "", s)
            while (match(s, /[0-9]+\.[0-9]+/)) {
                t = substr(s, RSTART, RLENGTH); s = substr(s, RSTART + RLENGTH)
                if ((t in gen) && !(t in ref) && !(t in allow))
                    fail(nf ":" FNR ": " t " is a figure of the tables typed in: use a placeholder, {{COND.FIELD}}")
            }
        }
        END { exit bad }' "$2" "$1"
}
if [ -n "$notes" ]; then
    lint_notes "$notes" "$dir/results.md" || exit 1
    echo "check_results: --notes: $notes types in no figure of the tables, and every placeholder is filled in"
fi

if [ "$self_test" = 1 ]; then
    tmp=$dir/.self-test
    first=$(printf '%s\n' "$names" | head -n 1)
    # each broken copy must fail
    for broken in nan row svg cadence impulse; do
        rm -rf "$tmp"
        mkdir -p "$tmp"
        cp "$dir"/*.md "$dir"/*.csv "$dir"/*.svg "$tmp"/
        case $broken in
        nan) awk -v n="$first" 'index($0, "| " n " |") == 1 && !d { sub(/\| [0-9.]+ \|/, "| nan |"); d = 1 } 1' \
                "$dir/results.md" >"$tmp/results.md" ;;
        row) awk -v n="$first" '!(index($0, "| " n " |") == 1 && ++k == 2)' \
                "$dir/results.md" >"$tmp/results.md" ;;
        svg) head -n 3 "$dir/results_metabolic.svg" >"$tmp/results_metabolic.svg" ;;
        cadence) # decline5's once: 1229.1 steps/min from strides of a few ms
            awk -F, -v n="$first" 'BEGIN { OFS = "," } NR == 1 { for (k = 1; k <= NF; k++) if ($k == "cadence_steps_min") c = k }
                NR > 1 && $1 == n { $c = 1229.1 } 1' "$dir/results.csv" >"$tmp/results.csv" ;;
        impulse) awk -v n="$first" '1; /^## Peak muscle forces/ { p = 1 }
                p && /^$/ && !d { print "<!-- table: stability -->"
                    print "| condition | a | b | c | d | e | f | g | h | i | j |"
                    print "|---|---|---|---|---|---|---|---|---|---|---|"
                    print "| " n " | 30.00 | 30.00 | 30.00 | 0.512 | 0.530 | 0.515 | 150 | 150.0 | -100 | -10.0 |"
                    print ""; d = 1 }' "$dir/results.md" >"$tmp/results.md" ;;
        esac
        if check "$tmp" >/dev/null; then
            echo "check_results: FAIL: self-test: a copy with a broken '$broken' passed"
            rm -rf "$tmp"
            exit 1
        fi
    done
    # notes that type in the first condition's speed of the gait table, and
    # notes with a placeholder left in the page
    rm -rf "$tmp"
    mkdir -p "$tmp"
    v=$(awk -v n="$first" '/^<!-- table: gait -->/ { g = 1 } g && index($0, "| " n " |") == 1 { split($0, c, "|"); gsub(/ /, "", c[3]); print c[3]; exit }' "$dir/results.md")
    echo "The first condition walks at {{$first.speed_m_s}} m/s." >"$tmp/good.md"
    echo "The first condition walks at $v m/s." >"$tmp/typed.md"
    { cat "$dir/results.md"; echo "## Interpretation (hand-written)"; cat "$tmp/good.md"; } >"$tmp/left.md"
    if [ -z "$v" ] || lint_notes "$tmp/typed.md" "$dir/results.md" >/dev/null ||
        ! lint_notes "$tmp/good.md" "$dir/results.md" >/dev/null ||
        lint_notes "$tmp/good.md" "$tmp/left.md" >/dev/null; then
        echo "check_results: FAIL: self-test: the notes check does not tell typed-in figures ($v) and unfilled placeholders from placeholders"
        rm -rf "$tmp"
        exit 1
    fi
    rm -rf "$tmp"
    echo "check_results: self-test: NaN, missing row, truncated figure, cadence, impulse, typed-in figure and unfilled placeholder are caught"
fi
exit 0

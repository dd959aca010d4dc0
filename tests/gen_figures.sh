#!/bin/sh
# gen_figures.sh update FRESH | check FRESH - the measured figures of the
# docs (sizes of the structs, stack per compiler and level, the margins of
# gait.h's stack sizes), filled in from a measurement, never typed.
#
# The record is docs/generated/stack.tsv: the lines of examples/stack.c
# --tsv for every compiler and level ("CC -O<TAB>KIND<TAB>NAME<TAB>VALUE";
# tests/stack_measure.sh makes them). The figures stand in the docs between
# markers, inline
#     <!--gen:KEY-->VALUE<!--/gen-->
# or as a block: a line holding only <!--gen:KEY-->, the lines of the value,
# a line holding only <!--/gen-->. The keys are listed in values() below.
# The files with markers: gait.h, README.md, docs/*.md.
#
#   update FRESH   the record becomes FRESH's configurations, plus those of
#                  the old record that FRESH lacks (a compiler not installed
#                  here: kept, and said so); every marked figure is filled in
#                  from it (make stack-sizes)
#   check FRESH    each configuration of the record that FRESH has with the
#                  same compiler version, machine and libc must match it line
#                  for line (the others are skipped with the reason); every
#                  marked figure must be the record's (make check-docs).
#                  Exit 1 with each difference.
# Run from the top of the source tree.
set -u
mode=${1:-}
fresh=${2:-}
case $mode in update | check) ;; *)
    echo "usage: sh tests/gen_figures.sh update|check FRESH.tsv" >&2
    exit 2 ;;
esac
[ -s "$fresh" ] || { echo "gen_figures: FAIL: no measurement in '$fresh'" >&2; exit 1; }
record=docs/generated/stack.tsv
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bad=0
tab=$(printf '\t')

configs() { cut -f1 "$1" | awk '!seen[$0]++'; }
field() { awk -F'\t' -v c="$2" -v k="$3" -v n="$4" '$1 == c && $2 == k && $3 == n { print $4 }' "$1"; }
ident() { printf '%s, %s, %s' "$(field "$1" "$2" compiler id)" "$(field "$1" "$2" machine arch)" \
    "$(field "$1" "$2" machine libc)"; }

if [ "$mode" = update ]; then
    cp "$fresh" "$tmp/new.tsv"
    if [ -s "$record" ]; then
        configs "$record" | while IFS= read -r c; do
            if ! configs "$fresh" | grep -qxF "$c"; then
                echo "gen_figures: $c not measured here: its figures kept from $record"
                awk -F'\t' -v c="$c" '$1 == c' "$record" >>"$tmp/new.tsv"
            fi
        done
    fi
    mkdir -p docs/generated
    cp "$tmp/new.tsv" "$record"
else
    [ -s "$record" ] || { echo "gen_figures: FAIL: no $record (make stack-sizes)"; exit 1; }
    for c in $(configs "$record" | tr ' ' '_'); do
        c=$(echo "$c" | tr '_' ' ')
        if ! configs "$fresh" | grep -qxF "$c"; then
            echo "gen_figures: skip $c: not measured here (its compiler is not installed)"
            continue
        fi
        want=$(ident "$record" "$c") got=$(ident "$fresh" "$c")
        if [ "$want" != "$got" ]; then
            echo "gen_figures: skip $c: the record is of $want, this machine has $got (make stack-sizes to measure here)"
            continue
        fi
        awk -F'\t' -v c="$c" '$1 == c' "$record" | sort >"$tmp/want"
        awk -F'\t' -v c="$c" '$1 == c' "$fresh" | sort >"$tmp/got"
        if cmp -s "$tmp/want" "$tmp/got"; then
            echo "gen_figures: ok   $c: the measurement is the record's ($want)"
        else
            echo "gen_figures: FAIL $c: measured now (>) against $record (<):"
            diff "$tmp/want" "$tmp/got" | grep '^[<>]' | sed 's/^/  /'
            bad=1
        fi
    done
fi

# --- the values, one file per key in $tmp/v, from the record
mkdir "$tmp/v"
awk -F'\t' -v dir="$tmp/v" '
function commas(x,   s, neg) {
    if (x !~ /^-?[0-9]+$/) return x
    neg = x ~ /^-/; s = neg ? substr(x, 2) : x
    while (s ~ /[0-9][0-9][0-9][0-9]/) sub(/[0-9][0-9][0-9]($|,)/, ",&", s)
    return (neg ? "-" : "") s
}
function fmt(v) { return v ~ /^<=/ ? "<=" commas(substr(v, 3)) : commas(v) }
function num(v) { return v ~ /^<=/ ? substr(v, 3) + 0 : v + 0 }
function kb(x) { return sprintf("%.1f", x / 1000) }
function put(k, v) { f = dir "/" k; printf "%s", v > f; close(f) }
function addto(list, item) { return list == "" ? item : (index(", " list ", ", ", " item ", ") ? list : list ", " item) }
{
    c = $1
    if (!(c in seen)) { seen[c] = 1; order[++nc] = c }
    val[c, $2, $3] = $4
    if ($2 == "sizeof" && !($3 in size)) size[$3] = $4
    if ($2 == "stated") stated[$3] = $4
    if ($2 == "compiler") { split(c, w, " "); ccid[w[1]] = $4 }
    if ($2 == "machine") mach[$3] = $4
}
END {
    # the three sizes and the paths each covers
    gname[1] = "eval"; gpaths[1] = "gait_eval"; gconst[1] = "GAIT_EVAL_STACK_SIZE"
    gname[2] = "sim"; gpaths[2] = "gait_eval_sim|step API"; gconst[2] = "GAIT_SIM_STACK_SIZE"
    gname[3] = "skel"; gpaths[3] = "skeleton"; gconst[3] = "GAIT_SKEL_STACK_SIZE"
    gfor[1] = "`gait_eval`"; gfor[2] = "`gait_eval_sim`, each `gait_sim_*` call"
    gfor[3] = "`gait_skeleton_init`, `gait_skeleton_advance`"
    for (t in size) { put("sizeof." t, commas(size[t])); put("sizeof." t ".kB", kb(size[t])) }
    cl = ""
    if ("gcc" in ccid) cl = ccid["gcc"]
    if ("clang" in ccid) cl = cl == "" ? ccid["clang"] : cl " and " ccid["clang"]
    put("compilers", cl)
    put("machine", mach["arch"] ", " mach["libc"])
    levels = ""
    for (i = 1; i <= nc; i++) { split(order[i], w, " "); levels = addto(levels, w[2]) }
    put("levels", levels)
    ovmin = 1e9; ovmax = -1
    for (g = 1; g <= 3; g++) {
        np = split(gpaths[g], ps, "|")
        tmax = -1; tat = ""; tle = 0; dmax = -1; dat = ""
        for (i = 1; i <= nc; i++) for (j = 1; j <= np; j++) {
            c = order[i]; th = val[c, "thread", ps[j]]; d = val[c, "depth", ps[j]] + 0
            if (th != "") {
                if (num(th) > tmax) { tmax = num(th); tat = c; tle = th ~ /^<=/ }
                else if (num(th) == tmax) tat = addto(tat, c)
                if (th !~ /^<=/) { ov = num(th) - d; if (ov < ovmin) ovmin = ov; if (ov > ovmax) ovmax = ov }
            }
            if (d > dmax) { dmax = d; dat = c } else if (d == dmax) dat = addto(dat, c)
        }
        s = stated[gconst[g]] + 0
        put("max.thread." gname[g], (tle ? "<=" : "") commas(tmax))
        put("max.thread." gname[g] ".at", tat)
        put("max.depth." gname[g], commas(dmax))
        put("max.depth." gname[g] ".kB", kb(dmax))
        put("max.depth." gname[g] ".at", dat)
        m = sprintf("%.0f %%", 100 * (s - tmax) / tmax)
        put("margin." gname[g], (tle ? "at least " : "") m)
        put("stated." gname[g], commas(s))
        put("stated." gname[g] ".KiB", sprintf("%g", s / 1024))
        row[g] = sprintf("| `%s` | %s | %s | %s (%s) | %s |", gconst[g], commas(s), gfor[g],
                         (tle ? "<=" : "") commas(tmax), tat, (tle ? "at least " : "") m)
    }
    put("overhead.range", commas(ovmin) "-" commas(ovmax))
    # the block tables
    t = "| compiler |"; u = "|---|"
    split("gait_eval|gait_eval_sim|step API|skeleton", all, "|")
    for (j = 1; j <= 4; j++) { t = t " " all[j] " depth | " all[j] " thread |"; u = u "---|---|" }
    t = t "\n" u
    for (i = 1; i <= nc; i++) {
        c = order[i]; r = "| " c " |"
        for (j = 1; j <= 4; j++) {
            th = val[c, "thread", all[j]]
            r = r " " commas(val[c, "depth", all[j]]) " | " (th == "" ? "-" : fmt(th)) " |"
        }
        t = t "\n" r
    }
    put("stack.table", t "\n")
    put("stack.stated", "| constant | bytes | for | largest measured thread (where) | margin |\n|---|---|---|---|---|\n" \
        row[1] "\n" row[2] "\n" row[3] "\n")
}' "$record"

# --- fill (update) or compare (check) every marked figure
files=$(grep -l '<!--gen:' gait.h README.md docs/*.md 2>/dev/null)
for f in $files; do
    awk -v dir="$tmp/v" -v file="$f" '
    function value(k,   p, line, v, n) {
        p = dir "/" k; v = ""; n = 0
        while ((getline line < p) > 0) { v = n++ ? v "\n" line : line }
        close(p)
        if (n == 0) { printf "gen_figures: FAIL %s:%d: unknown key %s\n", file, FNR, k > "/dev/stderr"; err = 1 }
        return v
    }
    skipping { if ($0 ~ /^[ \t*]*<!--\/gen-->[ \t]*$/) { skipping = 0; print } ; next }
    {
        line = $0; outl = ""
        while ((i = index(line, "<!--gen:")) > 0) {
            rest = substr(line, i + 8); j = index(rest, "-->")
            if (j == 0) break
            key = substr(rest, 1, j - 1); after = substr(rest, j + 3)
            if (substr(line, 1, i - 1) ~ /^[ \t*]*$/ && after ~ /^[ \t]*$/) { # a block
                print outl line; print value(key); skipping = 1; startl = FNR; next
            }
            e = index(after, "<!--/gen-->")
            if (e == 0) { printf "gen_figures: FAIL %s:%d: <!--gen:%s--> not closed on its line\n", file, FNR, key > "/dev/stderr"; err = 1; break }
            outl = outl substr(line, 1, i - 1) "<!--gen:" key "-->" value(key) "<!--/gen-->"
            line = substr(after, e + 11)
        }
        print outl line
    }
    END {
        if (skipping) { printf "gen_figures: FAIL %s:%d: a block without its <!--/gen-->\n", file, startl > "/dev/stderr"; err = 1 }
        exit err
    }' "$f" >"$tmp/out" || { bad=1; continue; }
    if [ "$mode" = update ]; then
        cmp -s "$tmp/out" "$f" || { cat "$tmp/out" >"$f"; echo "gen_figures: updated $f"; }
    elif cmp -s "$tmp/out" "$f"; then
        echo "gen_figures: ok   $f: its figures are $record's"
    else
        echo "gen_figures: FAIL $f: figures differ from $record's (make stack-sizes fills them in):"
        diff "$f" "$tmp/out" | grep '^[<>]' | sed 's/^/  /' | head -20
        bad=1
    fi
done
[ "$bad" -eq 0 ] && echo "gen_figures: all figures current"
exit "$bad"

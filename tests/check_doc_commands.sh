#!/bin/sh
# check_doc_commands.sh BUILD [FILE...] - every command line of the ```sh
# blocks of README.md and docs/cli.md (or the FILEs) runs as written.
#
# The lines run in order, each block's in one temporary directory shared by
# the whole run (so `gait report --params best.txt` finds the best.txt that
# `gait optimize ... --out best.txt` wrote), with BUILD/gait, BUILD/optimize
# and BUILD/walk first on PATH as gait, gait-optimize and gait-walk, and
# build/ in that directory linked to BUILD (for the lines that name
# build/gait and the like). A line continued with a backslash is one line.
#
# A line must exit 0. A line whose trailing comment says it "falls" or
# "exit 1" must exit 1 (the walker fell: an outcome, and the text says so).
# Skipped, with the reason printed: `make ...` lines (targets, run by make
# itself), install lines (they change the system), lines that need chromium
# or mpirun, lines that need a make target's output that is not there
# (build/amalgamation: make amalgamation; `make check-docs` makes it first),
# and long runs whose trailing comment says "make check-docs skips it" (a
# real search of a study; the page gives a short one beside it).
# The outputs shown in indented blocks after "$ COMMAND" lines are compared
# with what COMMAND prints (see the end of this file).
# Each line is bounded by the docs themselves (short --gens, --duration);
# a line that runs over DOC_TIMEOUT seconds (default 600) fails.
#
#   usage: sh tests/check_doc_commands.sh BUILD [FILE...]   (from the top of
#          the source tree; make check-docs)
set -u
build=${1:-build}
[ $# -gt 0 ] && shift
[ $# -gt 0 ] || set -- README.md docs/cli.md
timeout_s=${DOC_TIMEOUT:-600}
top=$(pwd)
case $build in /*) abuild=$build ;; *) abuild=$top/$build ;; esac
for t in gait optimize walk; do
    if [ ! -x "$abuild/$t" ]; then
        echo "check_doc_commands: FAIL: $abuild/$t not built (make)" >&2
        exit 1
    fi
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/bin" "$tmp/run" "$tmp/run/docs"
ln -s "$abuild/gait" "$tmp/bin/gait"
ln -s "$abuild/optimize" "$tmp/bin/gait-optimize"
ln -s "$abuild/walk" "$tmp/bin/gait-walk"
ln -s "$abuild" "$tmp/run/build"
ln -s "$top/docs/models" "$tmp/run/docs/models" # the model files the docs name
ln -s "$top/docs/runs" "$tmp/run/docs/runs"     # the run files the docs name (version 1's default)
ln -s "$top/examples" "$tmp/run/examples"       # the scripts the docs run (examples/ensemble.sh)
have_timeout=0
command -v timeout >/dev/null 2>&1 && have_timeout=1

# the command lines: "FILE:LINE<TAB>command", continuations joined
for f in "$@"; do
    if [ ! -s "$f" ]; then
        echo "check_doc_commands: FAIL: no file $f" >&2
        exit 1
    fi
    awk -v file="$f" '
        /^```/ { if (inblock) { inblock = 0; next } if ($0 ~ /^```sh[ \t]*$/) { inblock = 1; next } }
        !inblock { next }
        {
            line = $0
            if (cont != "") { cmd = cmd " " line } else { cmd = line; start = FNR }
            if (line ~ /\\$/) { sub(/\\$/, "", cmd); cont = "y"; next }
            cont = ""
            sub(/^[ \t]+/, "", cmd)
            if (cmd == "" || cmd ~ /^#/) next
            print file ":" start "\t" cmd
        }' "$f"
done >"$tmp/lines"

fails=0 runs=0 skips=0
while IFS="$(printf '\t')" read -r where cmd; do
    # the command without its trailing comment (a # after white space)
    bare=$(printf '%s\n' "$cmd" | sed -e 's/[[:space:]]#.*$//' -e 's/[[:space:]]*$//')
    comment=$(printf '%s\n' "$cmd" | sed -n 's/^[^#]*[[:space:]]#//p')
    skip=
    case $bare in
    make|make\ *) skip="a make target (run by make itself)" ;;
    *install*|*apt-get*|*pip\ *) skip="an install line (changes the system)" ;;
    *chromium*) skip="needs chromium" ;;
    *mpirun*) skip="needs mpirun" ;;
    *build/amalgamation*)
        [ -f "$abuild/amalgamation/gait.c" ] && [ -f "$abuild/amalgamation/gait.h" ] ||
            skip="needs make amalgamation first" ;;
    esac
    case $comment in *"make check-docs skips it"*) skip="a long run (its comment says so)" ;; esac
    if [ -n "$skip" ]; then
        echo "check_doc_commands: skip $where: $bare ($skip)"
        skips=$((skips + 1))
        continue
    fi
    want=0
    case $comment in *falls*|*"exit 1"*) want=1 ;; esac
    runs=$((runs + 1))
    (
        cd "$tmp/run" || exit 125
        unset GAIT_OPTIMIZE GAIT_WALK
        PATH="$tmp/bin:$PATH"
        export PATH
        if [ "$have_timeout" -eq 1 ]; then exec timeout "$timeout_s" sh -c "$cmd"; fi
        exec sh -c "$cmd"
    ) >"$tmp/out" 2>&1 </dev/null
    got=$?
    if [ "$got" -eq "$want" ]; then
        echo "check_doc_commands: ok   $where: $bare (exit $got)"
    else
        fails=$((fails + 1))
        echo "check_doc_commands: FAIL $where: $bare: exit $got, expected $want"
        tail -5 "$tmp/out" | sed 's/^/  | /'
    fi
done <"$tmp/lines"

# The shown outputs: in an indented block (4 or more spaces), a line
# "$ COMMAND" is run as above, and each line that follows it up to the next
# "$ " line or the block's end must be a line of what COMMAND prints (stdout
# and stderr), in that order; other lines may come between (a shown output
# may be abbreviated: "..." says so and is not compared). The wall time,
# "(N s wall)", and "N x real time" are compared as "(_ s wall)", "_ x real
# time". The exit code is not compared (most shown outputs are refusals).
awk -v file_list="$*" 'BEGIN { n = split(file_list, files, " ") }
    FNR == 1 { fn = FILENAME; cmd = "" }
    /^```/ { fence = !fence; cmd = ""; next }
    fence { next }
    /^     *\$ / { line = $0; sub(/^ +\$ /, "", line); cmd = line; printf "C\t%s:%d\t%s\n", fn, FNR, cmd; next }
    cmd != "" && /^     *[^ ]/ { line = $0; sub(/^ +/, "", line); printf "W\t-\t%s\n", line; next }
    { cmd = "" }' "$@" >"$tmp/shown"
norm() { sed -e 's/^[[:space:]]*//' -e 's/[[:space:]]*$//' -e 's/([0-9.]* s wall)/(_ s wall)/g' \
             -e 's/[0-9.]* x real time/_ x real time/g'; }
shown=0 shown_fails=0
check_shown() { # $1 where, $2 command; $tmp/want the lines
    [ -n "$1" ] || return 0
    shown=$((shown + 1))
    (
        cd "$tmp/run" || exit 125
        unset GAIT_OPTIMIZE GAIT_WALK
        PATH="$tmp/bin:$PATH"
        export PATH
        if [ "$have_timeout" -eq 1 ]; then exec timeout "$timeout_s" sh -c "$2"; fi
        exec sh -c "$2"
    ) 2>&1 </dev/null | norm >"$tmp/got"
    norm <"$tmp/want" | awk -v got="$tmp/got" '
        BEGIN { while ((getline l < got) > 0) g[++ng] = l; k = 1 }
        $0 == "..." || $0 == "" { next }
        { while (k <= ng && g[k] != $0) k++
          if (k > ng) { print "  | not printed (or not in this order): " $0; bad = 1; exit } k++ }
        END { exit bad }' >"$tmp/why"
    if [ $? -eq 0 ]; then echo "check_doc_commands: ok   $1: the output shown for $2"
    else
        shown_fails=$((shown_fails + 1))
        echo "check_doc_commands: FAIL $1: the output shown for '$2' is not what it prints:"
        cat "$tmp/why"
        head -5 "$tmp/got" | sed 's/^/  | prints: /'
    fi
}
where= cmd= : >"$tmp/want"
while IFS="$(printf '\t')" read -r kind w rest; do
    if [ "$kind" = C ]; then
        check_shown "$where" "$cmd"
        where=$w cmd=$rest
        : >"$tmp/want"
    else printf '%s\n' "$rest" >>"$tmp/want"; fi
done <"$tmp/shown"
check_shown "$where" "$cmd"
fails=$((fails + shown_fails))

echo "check_doc_commands: $runs run, $skips skipped, $shown shown outputs compared, $fails failed"
[ "$runs" -gt 0 ] && [ "$fails" -eq 0 ]

#!/bin/sh
# stack_measure.sh BUILD OUT - the stack and size figures of every compiler
# and optimisation level (examples/stack.c --tsv), as one TSV file OUT.
#
# For each compiler of $STACK_CCS (default "gcc clang") that is installed and
# each level of $STACK_OPTS (default "-O0 -O2 -O3"), the library and
# examples/stack.c are built in BUILD/stack-sizes/CC-O (with $MAKE, CFLAGS
# "-O -g"; incremental, so a second run only measures) and run; its lines
# ("CC -O<TAB>KIND<TAB>NAME<TAB>VALUE") go to OUT. A compiler that is not
# installed is named on stderr and left out. Exit 0, 1 if a build or a
# measurement failed. Run by make stack-sizes and make check-docs.
set -u
build=${1:?usage: stack_measure.sh BUILD OUT}
out=${2:?usage: stack_measure.sh BUILD OUT}
make=${MAKE:-make}
: >"$out" || exit 1
for cc in ${STACK_CCS:-gcc clang}; do
    if ! command -v "$cc" >/dev/null 2>&1; then
        echo "stack_measure: $cc not installed, not measured" >&2
        continue
    fi
    for o in ${STACK_OPTS:--O0 -O2 -O3}; do
        dir=$build/stack-sizes/$cc$o
        "$make" --no-print-directory -s BUILD="$dir" CC="$cc" CFLAGS="$o -g" "$dir/stack" \
            >/dev/null || exit 1
        "$dir/stack" --tsv --label "$cc $o" >>"$out" || {
            echo "stack_measure: $dir/stack failed" >&2
            exit 1
        }
    done
done

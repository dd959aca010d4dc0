#!/bin/sh
# check_archive.sh - mechanical checks of the style rules on libgait.a: the
# library never allocates, prints, exits or aborts, and keeps no writable
# static or global data (style.md, "No allocation, no globals").
#
#   usage: tests/check_archive.sh build/libgait.a      (NM=... picks nm)
#
# Fails (exit 1) if an object references a forbidden function, or defines a
# symbol of nm type d D b B (data, bss), C (common) or g G s S (small data).
# Read-only data (r R) is fine, and so is .data.rel.ro: const tables of
# pointers (e.g. of strings) land there under -fPIE and are read-only after
# relocation. __assert_fail (assert) is reported but not failed.
# Needs an nm with the sysv output format (GNU binutils or LLVM).
set -u

NM=${NM:-nm}
lib=${1:-}
if [ -z "$lib" ] || [ ! -f "$lib" ]; then
    echo "check_archive: usage: $0 libgait.a (archive '$lib' not found)" >&2
    exit 1
fi

# Rows "member|name|class|section" from nm's sysv format, whose headers read
# "Symbols from lib.a[member.o]:" and whose rows are name|value|class|...|section.
rows=$("$NM" -f sysv "$lib" 2>/dev/null | awk -F'|' '
    function trim(s) { gsub(/^[ \t]+|[ \t]+$/, "", s); return s }
    /^Symbols from / { m = $0; sub(/^Symbols from /, "", m); sub(/:$/, "", m); next }
    NF >= 7 { print m "|" trim($1) "|" trim($3) "|" trim($7) }')
if [ -z "$rows" ]; then
    echo "check_archive: FAIL: '$NM -f sysv' found no symbols in $lib" >&2
    exit 1
fi

forbidden='malloc calloc realloc free aligned_alloc posix_memalign
printf fprintf vprintf vfprintf puts fputs putchar fputc putc fwrite perror
__printf_chk __fprintf_chk __vprintf_chk __vfprintf_chk stdout stderr
exit _exit _Exit abort atexit quick_exit rand srand'

bad_refs=$(printf '%s\n' "$rows" | awk -F'|' -v list="$forbidden" '
    BEGIN { n = split(list, f, /[ \n]+/); for (i = 1; i <= n; i++) bad[f[i]] = 1 }
    $3 == "U" && ($2 in bad) { print "  " $1 " references " $2 }')
bad_data=$(printf '%s\n' "$rows" | awk -F'|' '
    $3 ~ /^[dDbBCgGsS]$/ && $4 !~ /^\.data\.rel\.ro/ {
        print "  " $1 " defines writable " $2 " (type " $3 ", section " $4 ")" }')
# libm functions whose last bits differ between C libraries: the library has
# its own (src/elementary.c, docs/determinism.md). Exactly defined ones (sqrt,
# fabs, floor, fmod, frexp, fmin, fmax) are fine.
inexact='sin cos tan sincos exp exp2 expm1 log log2 log10 log1p pow cbrt hypot
atan atan2 asin acos sinh cosh tanh asinh acosh atanh erf erfc tgamma lgamma'
bad_libm=$(printf '%s\n' "$rows" | awk -F'|' -v list="$inexact" '
    BEGIN { n = split(list, f, /[ \n]+/); for (i = 1; i <= n; i++) bad[f[i]] = 1 }
    $3 == "U" { name = $2; sub(/^__/, "", name); sub(/_finite$/, "", name); sub(/f$|l$/, "", name) }
    $3 == "U" && (($2 in bad) || (name in bad)) { print "  " $1 " references " $2 }')
asserts=$(printf '%s\n' "$rows" | awk -F'|' '$3 == "U" && $2 == "__assert_fail" { print "  " $1 }')

members=$(printf '%s\n' "$rows" | cut -d'|' -f1 | sort -u | wc -l)
defined=$(printf '%s\n' "$rows" | awk -F'|' '$3 != "U"' | wc -l)
echo "check_archive: $lib: $members objects, $defined defined symbols"
echo "check_archive: checked no references to:" $forbidden
echo "check_archive: checked no inexact libm function:" $inexact
echo "check_archive: checked no writable data (nm types d D b B C g G s S outside .data.rel.ro)"

status=0
if [ -n "$bad_refs" ]; then
    echo "check_archive: FAIL: forbidden references (allocation, printing, exit/abort, global state):"
    printf '%s\n' "$bad_refs"
    status=1
fi
if [ -n "$bad_data" ]; then
    echo "check_archive: FAIL: writable static/global data (make it const, or move it into a caller-owned struct):"
    printf '%s\n' "$bad_data"
    status=1
fi
if [ -n "$bad_libm" ]; then
    echo "check_archive: FAIL: libm functions that differ between C libraries (use src/elementary.c):"
    printf '%s\n' "$bad_libm"
    status=1
fi
if [ -n "$asserts" ]; then
    echo "check_archive: note: assert() (aborts unless NDEBUG) is used in:"
    printf '%s\n' "$asserts"
fi
[ $status -eq 0 ] && echo "check_archive: OK"
exit $status

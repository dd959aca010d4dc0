#!/bin/sh
# check_exports.sh - the shared library's interface (docs/embedding.md): its
# SONAME, and that the functions it exports are exactly those gait.h
# declares (no internal gaitK_/gaitM_/... or gaitE_rhs_eval, none missing).
#
#   usage: tests/check_exports.sh build/libgait.so SONAME   (from the clone's
#          top; NM, CC, READELF and HEADER=gait.h may be overridden)
#
# The declared set comes from the preprocessed header (comments and macros
# gone): every identifier gait_* directly followed by '('. Needs nm -D
# (binutils or LLVM) and readelf or objdump.
set -u

NM=${NM:-nm}
CC=${CC:-cc}
HEADER=${HEADER:-gait.h}
lib=${1:-}
soname=${2:-}
if [ -z "$lib" ] || [ ! -f "$lib" ] || [ -z "$soname" ]; then
    echo "check_exports: usage: $0 libgait.so SONAME ('$lib' not found?)" >&2
    exit 1
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0

# the SONAME recorded in the dynamic section
if command -v "${READELF:-readelf}" >/dev/null 2>&1; then
    got=$("${READELF:-readelf}" -d "$lib" | sed -n 's/.*(SONAME).*\[\(.*\)\].*/\1/p')
else
    got=$(objdump -p "$lib" | awk '$1 == "SONAME" { print $2 }')
fi
if [ "$got" = "$soname" ]; then
    echo "check_exports: $lib: SONAME $got"
else
    echo "check_exports: FAIL: $lib has SONAME '$got', expected '$soname'"
    status=1
fi

# exported (defined, dynamic) against declared
"$NM" -D --defined-only "$lib" | awk 'NF >= 3 { sub(/@.*/, "", $3); print $3 }' |
    sort -u > "$tmp/exported"
"$CC" -E -P -x c "$HEADER" | grep -o 'gait_[A-Za-z0-9_]*[[:space:]]*(' |
    sed 's/[[:space:]]*($//' | sort -u > "$tmp/declared"
if [ ! -s "$tmp/exported" ] || [ ! -s "$tmp/declared" ]; then
    echo "check_exports: FAIL: no exported or no declared functions found"
    exit 1
fi
extra=$(comm -23 "$tmp/exported" "$tmp/declared")
missing=$(comm -13 "$tmp/exported" "$tmp/declared")
echo "check_exports: $(wc -l < "$tmp/exported") symbols exported, $(wc -l < "$tmp/declared") functions declared in $HEADER"
if [ -n "$extra" ]; then
    echo "check_exports: FAIL: exported but not declared in $HEADER (internal symbols leak):"
    printf '  %s\n' $extra
    status=1
fi
if [ -n "$missing" ]; then
    echo "check_exports: FAIL: declared in $HEADER but not exported (hidden by mistake?):"
    printf '  %s\n' $missing
    status=1
fi
[ $status -eq 0 ] && echo "check_exports: OK"
exit $status

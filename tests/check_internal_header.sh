#!/bin/sh
# check_internal_header.sh - only src/ and tests/ include src/gait_internal.h
# (issue 35: the tools are written against gait.h; what times or tests the
# library's internal pieces lives in tests/, as tests/bench_internal.c does
# for bench's sections 4 and 5). Run from the project root; fails (exit 1)
# naming each other file that includes it.
#
#   usage: sh tests/check_internal_header.sh
set -u
bad=$(grep -rlE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"([^"]*/)?gait_internal\.h"' \
    --include='*.c' --include='*.h' --include='*.cc' --include='*.cpp' . 2>/dev/null |
    sed 's#^\./##' | grep -vE '^(src|tests|build)/' | sort)
if [ -n "$bad" ]; then
    echo "check_internal_header: FAIL: outside src/ and tests/, these include gait_internal.h:"
    printf '  %s\n' $bad
    exit 1
fi
n=$(grep -rlE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"([^"]*/)?gait_internal\.h"' \
    --include='*.c' --include='*.h' src tests | wc -l)
if [ "$n" -eq 0 ]; then
    echo "check_internal_header: FAIL: no file of src/ or tests/ includes it (wrong directory?)"
    exit 1
fi
echo "check_internal_header: OK ($n files of src/ and tests/ include gait_internal.h, no other)"

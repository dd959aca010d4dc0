#!/bin/sh
# test_python.sh BUILD - the ctypes module examples/python/gait.py against
# BUILD/libgait.so and BUILD/gait, and its example script. Skipped (exit 0)
# when python3 is not installed. Run by `make test`.
build=${1:-build}
if ! command -v python3 >/dev/null 2>&1; then
    echo "test_python: python3 not installed, skipped"
    exit 0
fi
GAIT_LIB="$build/libgait.so" python3 -B tests/test_python.py "$build" || exit 1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
GAIT_LIB="$build/libgait.so" python3 -B examples/python/plot_gait_cycle.py --duration 4 \
    --out "$tmp/cycle.png" >"$tmp/log" || { cat "$tmp/log"; exit 1; }
grep -q 'knee flexion' "$tmp/log" || { echo "FAIL test_python: plot_gait_cycle printed no table"; exit 1; }
echo "test_python: example script OK"

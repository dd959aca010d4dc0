#!/bin/sh
# test_opensim.sh BUILD - the OpenSim round trip of `gait simulate --grf
# --external-loads --osim` (issue 34), read back and checked by inverse
# dynamics in tests/test_opensim.py (docs/opensim.md). Skipped (exit 0) when
# python3 is not installed. Run by `make test`.
build=${1:-build}
if ! command -v python3 >/dev/null 2>&1; then
    echo "test_opensim: python3 not installed, skipped"
    exit 0
fi
python3 -B tests/test_opensim.py "$build"

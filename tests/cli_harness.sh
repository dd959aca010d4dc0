# cli_harness.sh - what the shell tests of the tools share (tests/test_cli.sh,
# test_study.sh, test_compare.sh, test_terrain_cli.sh, check_devices.sh,
# check_devices_table.sh, check_robust.sh),
# sourced once the test has set suite (its name in FAIL lines and the summary):
#   build  the test's first argument (default build), gait  $build/gait,
#   tmp    a scratch directory, removed on exit, fails, passes  the counters;
#   check DESCRIPTION EXPECTED-EXIT COMMAND...  runs COMMAND (stdout in
#       $tmp/out, stderr in $tmp/err) and counts it passed if its exit is the one expected
#   expect DESCRIPTION SHELL-CONDITION          counts it passed if the condition holds
#   finish  the last line of a test: prints "SUITE: N passed, N failed" and
#       returns 0 if none failed (the test's exit status)
set -u
build=${1:-build}
gait="$build/gait"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
passes=0

check() {
    what=$1 want=$2
    shift 2
    "$@" >"$tmp/out" 2>"$tmp/err"
    got=$?
    if [ "$got" -eq "$want" ]; then
        passes=$((passes + 1))
    else
        fails=$((fails + 1))
        echo "FAIL $suite: $what: exit $got, expected $want ($*)"
        sed 's/^/  | /' "$tmp/err" | head -5
    fi
}

expect() {
    if eval "$2"; then passes=$((passes + 1)); else
        fails=$((fails + 1))
        echo "FAIL $suite: $1: $2"
    fi
}

finish() {
    echo "$suite: $passes passed, $fails failed"
    [ "$fails" -eq 0 ]
}

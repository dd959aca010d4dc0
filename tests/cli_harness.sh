# cli_harness.sh - check and expect for the shell tests of the tools
# (tests/test_cli.sh, tests/test_study.sh), sourced after the test has set
# suite (its name in FAIL lines), tmp (a scratch directory), fails and passes.
#   check DESCRIPTION EXPECTED-EXIT COMMAND...  runs COMMAND (stdout in
#       $tmp/out, stderr in $tmp/err) and counts it passed if its exit is the one expected
#   expect DESCRIPTION SHELL-CONDITION          counts it passed if the condition holds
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

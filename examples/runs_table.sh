# runs_table.sh - what the tables of committed search runs share
# (examples/ensemble_table.sh, devices_table.sh; sourced, not run): the
# arguments and the output's checks, a private scratch directory, a recipe's
# options, and running one measurement per search two at a time.
#
#   . "$(dirname "$0")/runs_table.sh"
#   rt_init NAME "$@"      # sets build, runs, out and tmp (removed at exit)
#
# POSIX sh; every name it defines starts with rt_ or is one of build, runs,
# out, tmp, TAB, optval, condargs.

TAB=$(printf '\t')

# rt_init NAME BUILD_DIR RUNS_DIR OUT_MD: the three arguments, and the page's
# directory writable (and the page a writable regular file if it exists)
# before any run starts; tmp is a fresh scratch directory removed at exit.
rt_init() {
    rt_name=$1
    shift
    build=${1:?usage: $rt_name.sh BUILD_DIR RUNS_DIR OUT_MD}
    runs=${2:?usage: $rt_name.sh BUILD_DIR RUNS_DIR OUT_MD}
    out=${3:?usage: $rt_name.sh BUILD_DIR RUNS_DIR OUT_MD}
    rt_odir=$(dirname "$out")
    [ -d "$rt_odir" ] && [ -w "$rt_odir" ] ||
        { echo "$rt_name: cannot write $out (no writable $rt_odir)" >&2; exit 3; }
    [ ! -e "$out" ] || { [ -f "$out" ] && [ -w "$out" ]; } ||
        { echo "$rt_name: $out is not a writable regular file" >&2; exit 3; }
    tmp=$(mktemp -d)
    trap 'rm -rf "$tmp"' EXIT
}

# optval RECIPE_TEXT OPT: the value of OPT in a recipe's text ('' if absent)
optval() { printf '%s\n' "$1" | tr ' ' '\n' | awk -v o="$2" 'p { print; exit } $0 == o { p = 1 }'; }

# condargs RECIPE_TEXT: the recipe's condition as gait options (its --incline,
# --load, --speed, --duration)
condargs() {
    rt_a=""
    for rt_o in --incline --load --speed --duration; do
        rt_v=$(optval "$1" $rt_o)
        [ -z "$rt_v" ] || rt_a="$rt_a $rt_o $rt_v"
    done
    printf '%s' "${rt_a# }"
}

# rt_parallel FN FILE: FN with the tab-separated fields of each line of FILE
# (none empty) as its arguments, two lines at a time; returns when all ended.
rt_parallel() {
    rt_fn=$1
    rt_pids=""
    rt_n=0
    while IFS= read -r rt_line; do
        # split at tabs only, then FN runs with the default IFS and globbing
        ( IFS=$TAB; set -f; set -- $rt_line; unset IFS; set +f; "$rt_fn" "$@" ) &
        rt_pids="$rt_pids $!"
        rt_n=$((rt_n + 1))
        if [ "$rt_n" -ge 2 ]; then
            # shellcheck disable=SC2086
            set -- $rt_pids
            wait "$1"
            shift
            rt_pids="$*"
            rt_n=$((rt_n - 1))
        fi
    done < "$2"
    wait
}

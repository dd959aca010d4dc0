#!/bin/sh
# test_mpi.sh BUILD [OPTIMIZE_MPI [REASON]] - the MPI optimiser (build/optimize-mpi,
# docs/cluster.md) against the threaded one, BUILD/optimize: short searches
# under `mpirun --oversubscribe` with 2 and 3 ranks (populations of 5, 7 and
# 14, not multiples of the rank count; threads per rank 1 and 2; an IPOP
# restart; the model fields of --device-vars) and one interrupted twice and
# resumed, under MPI and threads, must give the same best-vector file, the
# same --log lines but for the timing columns, the same checkpoint but for
# its elapsed time, and the same progress lines but for the timings. A run with another seed must be told apart (the
# comparison can fail), and a bad option must end the job with exit code 2.
# Skipped (exit 0) with a message when OPTIMIZE_MPI is empty or not given
# (make gives it where mpicc exists; REASON says why not) or mpirun is
# missing. Usage: test_mpi.sh BUILD [OPTIMIZE_MPI [REASON]]. Run by `make test`.
set -u
build=${1:-build}
mpi_opt=${2:-}
if [ -z "$mpi_opt" ]; then
    echo "test_mpi: skipped (${3:-no mpicc, so no optimize-mpi: apt-get install openmpi-bin libopenmpi-dev})"
    exit 0
fi
if ! command -v mpirun >/dev/null 2>&1; then
    echo "test_mpi: skipped (mpirun not installed: apt-get install openmpi-bin)"
    exit 0
fi
# Open MPI refuses root unless told; CI runs as root
if [ "$(id -u)" -eq 0 ]; then
    OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    export OMPI_ALLOW_RUN_AS_ROOT OMPI_ALLOW_RUN_AS_ROOT_CONFIRM
fi
abspath() { case $1 in /*) echo "$1" ;; *) echo "$(pwd)/$1" ;; esac; }
opt=$(abspath "$build/optimize")
mpi_opt=$(abspath "$mpi_opt")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
to=""
command -v timeout >/dev/null 2>&1 && to="timeout 300" # a hung job fails, not blocks
fails=0
passes=0
fail() { fails=$((fails + 1)); echo "FAIL test_mpi: $*"; }

# run DIR COMMAND...: in a directory of its own (the checkpoint stores the
# relative --out and --log paths, so all runs name them alike)
run() {
    d="$tmp/$1"
    shift
    mkdir -p "$d"
    (cd "$d" && $to "$@" >stdout 2>stderr)
    rc=$?
    if [ $rc -ne 0 ]; then
        fail "exit $rc: $*"
        sed 's/^/  | /' "$d/stderr" | head -8
    fi
}
mpi() { # mpi DIR NP ARGS...
    d=$1 np=$2
    shift 2
    run "$d" mpirun -np "$np" --oversubscribe "$mpi_opt" "$@"
}

# The progress lines without their timings (ev/s, elapsed, ETA), and without
# the header (threads, ranks) and the reproduce line (program, ranks).
progress() {
    sed -E -e '/^gait optimize:/d' -e '/^reproduce/d' -e '/^resumed from/d' \
        -e 's/  [0-9.]+ ev\/s  [0-9.]+ s  \|/  T |/' -e 's/  eta [0-9:]+/  eta T/' \
        -e 's/  \([0-9.]+ s\)  /  (T)  /' -e 's/, [0-9.]+ s\)$/, T)/' "$1"
}

# same A B: the runs in directories A and B agree (0) or not (1)
same() {
    a="$tmp/$1" b="$tmp/$2" ok=0
    cmp -s "$a/best.txt" "$b/best.txt" || { echo "  best vector differs ($1, $2)"; ok=1; }
    # columns 15, 16: elapsed_s, evals_per_s
    cut -d, -f1-14,17- "$a/log.csv" >"$a/log.cut"
    cut -d, -f1-14,17- "$b/log.csv" >"$b/log.cut"
    cmp -s "$a/log.cut" "$b/log.cut" || { echo "  log differs ($1, $2)"; ok=1; }
    grep -v '^elapsed ' "$a/run.ckpt" >"$a/ckpt.cut"
    grep -v '^elapsed ' "$b/run.ckpt" >"$b/ckpt.cut"
    cmp -s "$a/ckpt.cut" "$b/ckpt.cut" || { echo "  checkpoint differs ($1, $2)"; ok=1; }
    [ -s "$a/log.cut" ] && [ -s "$a/best.txt" ] || { echo "  no output in $1"; ok=1; }
    return $ok
}
expect_same() { # expect_same A B MESSAGE
    if same "$1" "$2"; then passes=$((passes + 1)); else fail "$3"; fi
}
expect_same_progress() {
    progress "$tmp/$1/stdout" >"$tmp/$1/progress"
    progress "$tmp/$2/stdout" >"$tmp/$2/progress"
    if cmp -s "$tmp/$1/progress" "$tmp/$2/progress" && grep -q '^gen    3 ' "$tmp/$1/progress"; then
        passes=$((passes + 1))
    else
        fail "$3"
        diff "$tmp/$1/progress" "$tmp/$2/progress" | head -6
    fi
}
files="--out best.txt --log log.csv --checkpoint run.ckpt"

# 1. 2 ranks, population 5, against 2 threads
A="--gens 3 --pop 5 --duration 0.3 --seed 11 --sigma-rel 0.1 $files"
run thr2 "$opt" $A --threads 2
mpi np2 2 $A
expect_same thr2 np2 "mpirun -np 2, --pop 5: not the threaded run's results"
expect_same_progress thr2 np2 "mpirun -np 2, --pop 5: not the threaded run's progress lines"
grep -q 'MPI ranks 2' "$tmp/np2/stdout" && passes=$((passes + 1)) ||
    fail "mpirun -np 2: the header does not say 2 ranks"

# 2. the comparison can fail: another seed must differ
run seed12 "$opt" --gens 3 --pop 5 --duration 0.3 --seed 12 --sigma-rel 0.1 $files --threads 2
if same thr2 seed12 >/dev/null; then fail "seeds 11 and 12 gave the same run"; else passes=$((passes + 1)); fi

# 3. 3 ranks, populations 7 then 14 (an IPOP restart), against 2 threads;
# 3 ranks of 2 threads each as well
B="--gens 2 --pop 7 --restarts 1 --duration 0.3 --seed 5 $files"
run ipop "$opt" $B --threads 2
mpi np3 3 $B
expect_same ipop np3 "mpirun -np 3, --pop 7 with a restart: not the threaded run's results"
expect_same_progress ipop np3 "mpirun -np 3, --pop 7 with a restart: not the threaded run's progress lines"
mpi np3t2 3 $B --threads 2
expect_same ipop np3t2 "mpirun -np 3 --threads 2: not the threaded run's results"

# 4. the same search interrupted before and after its restart (--max-evals)
# and resumed, its checkpoint going from MPI to threads and back: 3 ranks
# (generations 1-2), the threaded program (the restart, generation 3), 2 ranks
# of 2 threads (generation 4, with the budget off again, as in the reference)
mpi resumed 3 $B --max-evals 10
run resumed "$opt" --resume run.ckpt --max-evals 20 --threads 1
mpi resumed 2 --resume run.ckpt --max-evals 0 --threads 2
expect_same ipop resumed "interrupted and resumed (MPI, threads, MPI): not the uninterrupted run's results"
grep -q '^resumed from' "$tmp/resumed/stdout" && grep -q '^gen    4 ' "$tmp/resumed/stdout" &&
    passes=$((passes + 1)) || fail "the last resumed session did not run generation 4"
[ "$(wc -l <"$tmp/resumed/log.csv")" -eq 5 ] && passes=$((passes + 1)) ||
    fail "resumed log: $(wc -l <"$tmp/resumed/log.csv") lines, expected 5 (header, 4 generations)"

# 5. co-optimisation (--device-vars): the candidates' model fields go to the
# ranks with them; the same best vector, its model, log and checkpoint
C="--gens 2 --pop 5 --duration 0.3 --seed 3 --from guess --device-vars phase --device-vars clutch $files"
run cothr "$opt" $C --threads 2
mpi conp2 2 $C
expect_same cothr conp2 "mpirun -np 2 with --device-vars: not the threaded run's results"
cmp -s "$tmp/cothr/best.txt.model" "$tmp/conp2/best.txt.model" && passes=$((passes + 1)) ||
    fail "mpirun -np 2 with --device-vars: not the threaded run's model"

# 6. a bad option ends the whole job with the program's exit code 2
(cd "$tmp" && $to mpirun -np 2 --oversubscribe "$mpi_opt" --pop 1 >bad.out 2>bad.err)
rc=$?
if [ $rc -eq 2 ] && grep -q "bad --pop" "$tmp/bad.err"; then passes=$((passes + 1)); else
    fail "mpirun -np 2 optimize-mpi --pop 1: exit $rc, expected 2 and a message"
fi

echo "test_mpi: $passes passed, $fails failed"
[ $fails -eq 0 ]

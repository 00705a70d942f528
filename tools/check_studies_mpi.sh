#!/usr/bin/env bash
# check_studies_mpi.sh — studies over MPI ranks and resumed studies give the files of one
# uninterrupted serial run, byte for byte (docs/cluster.md, "Studies over MPI"), on
# tests/decks/mpi/studies.inp (a *PASSAGE SWEEP with the envelope and an element set's damage,
# two *TRAFFIC streams, a *VBI SWEEP; 0.3 s serially):
#  1. girder-mpi under mpirun -n 2 and -n 3 against girder: every file but run.json identical;
#  2. a case that fails on rank 1 (the test hook GIRDER_TEST_FAIL_CASE=2) ends both ranks within
#     the timeout, non-zero, with the case's message printed once, by rank 0, and no output;
#  3. --resume: a run killed after 3 cases (the test hook GIRDER_TEST_STOP_AFTER=3 sends the
#     process SIGKILL once 3 cases of a study are in DIR.partial/), resumed under mpirun -n 2 and
#     killed again in the next study, then resumed by girder: the serial run's files, and each
#     resumed study says how many cases it took (the sweep those its saved envelope covers);
#  4. --resume refuses the partial results of another deck, and of the same deck under another
#     eigen-solver setting.
# Without girder-mpi in BUILD_DIR the serial parts of 3 and 4 run.
# Usage: tools/check_studies_mpi.sh BUILD_DIR   (run by the test suite)
set -euo pipefail
build=$(cd "$1" && pwd)
cd "$(dirname "$0")/.."
tmp=$(mktemp -d "${TMPDIR:-/tmp}/girder-studies-mpi.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_THREAD_LIMIT=1 \
  OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
unset GIRDER_EIGEN GIRDER_TEST_FAIL_CASE GIRDER_TEST_STOP_AFTER
cp tests/decks/mpi/studies.inp "$tmp/studies.inp"
deck=$tmp/studies.inp
fail() { echo "FAIL: $*"; exit 1; }
same() { # same REF OUT: every file but run.json byte for byte
  diff -r -x run.json "$1" "$2" >"$tmp/diff.txt" || { cat "$tmp/diff.txt"; fail "$2 differs from $1"; }
  [ -f "$2/run.json" ] || fail "$2 has no run.json"
  echo "ok: $(cd "$2" && find . -type f ! -name run.json | wc -l) files of $2 identical to $1"
}
"$build/girder" run "$deck" -o "$tmp/serial" >"$tmp/serial.log"
mpi=""
[ -x "$build/girder-mpi" ] && mpi="timeout 120 mpirun --oversubscribe"

if [ -n "$mpi" ]; then
  for n in 2 3; do
    $mpi -n "$n" "$build/girder-mpi" run "$deck" -o "$tmp/mpi$n" >"$tmp/mpi$n.log"
    grep -q "studies over $n MPI ranks" "$tmp/mpi$n.log" || fail "-n $n: not $n ranks"
    same "$tmp/serial" "$tmp/mpi$n"
  done

  set +e
  GIRDER_TEST_FAIL_CASE=2 $mpi -n 2 -x GIRDER_TEST_FAIL_CASE "$build/girder-mpi" run "$deck" \
    -o "$tmp/fail" --trace >"$tmp/fail.log" 2>&1
  st=$?
  set -e
  [ "$st" -ne 0 ] && [ "$st" -ne 124 ] || { cat "$tmp/fail.log"; fail "a failing case: exit $st"; }
  n=$(grep -c "^error: \*PASSAGE SWEEP: case 2 of 6" "$tmp/fail.log" || true)
  [ "$n" -eq 1 ] || { cat "$tmp/fail.log"; fail "the failing case's message $n times, not once"; }
  # under --trace, rank 1's entries name its function and source line, marked with its rank
  at="(rank 1: [A-Za-z_0-9]*() at src/[a-z_0-9/]*\.c:[0-9][0-9]*)"
  grep -q "GIRDER_TEST_FAIL_CASE=2 stops this case.*$at" "$tmp/fail.log" ||
    { cat "$tmp/fail.log"; fail "the message is not rank 1's, at its source"; }
  [ ! -e "$tmp/fail" ] || fail "a failed run left its output directory"
  echo "ok: a case failing on rank 1 ended both ranks (exit $st) with its message"
fi

# killed, resumed (over two ranks when there are), killed again, resumed by girder
set +e
GIRDER_TEST_STOP_AFTER=3 "$build/girder" run "$deck" -o "$tmp/res" >"$tmp/res1.log" 2>&1
st1=$?
if [ -n "$mpi" ]; then
  GIRDER_TEST_STOP_AFTER=3 $mpi -n 2 -x GIRDER_TEST_STOP_AFTER "$build/girder-mpi" run "$deck" \
    -o "$tmp/res" --resume >"$tmp/res2.log" 2>&1
else
  GIRDER_TEST_STOP_AFTER=3 "$build/girder" run "$deck" -o "$tmp/res" --resume >"$tmp/res2.log" 2>&1
fi
st2=$?
set -e
[ "$st1" -ne 0 ] && [ "$st2" -ne 0 ] && [ "$st2" -ne 124 ] || fail "the killed runs: exit $st1, $st2"
[ ! -e "$tmp/res" ] && [ -f "$tmp/res.partial/step-3.cases" ] ||
  fail "a killed run left output, or no partial results of step 3"
grep -q -- "--resume: 3 of the 6 cases from the partial" "$tmp/res2.log" ||
  { cat "$tmp/res2.log"; fail "the first resume did not take 3 cases"; }
"$build/girder" run "$deck" -o "$tmp/res" --resume >"$tmp/res3.log"
# the sweep's envelope is saved with its first case after a resume and then every 2 s (the
# test hook saves it before its kill): the second resume takes the cases it covers, 4 (the
# records of cases 5 and 6 dropped) unless a case took 2 s; the stream has no envelope
grep -q -E -- "--resume: [456] of the 6 cases" "$tmp/res3.log" &&
  grep -q -- "--resume: 3 of the 7 crossings" "$tmp/res3.log" ||
  { cat "$tmp/res3.log"; fail "the second resume did not take 4 to 6 and 3 cases"; }
same "$tmp/serial" "$tmp/res"
[ ! -e "$tmp/res.partial" ] || fail "the whole run left its partial results"

# another deck's partial results are refused
set +e
GIRDER_TEST_STOP_AFTER=2 "$build/girder" run "$deck" -o "$tmp/other" >/dev/null 2>&1
echo "** changed" >>"$deck"
"$build/girder" run "$deck" -o "$tmp/other" --resume >"$tmp/other.log" 2>&1
st=$?
set -e
[ "$st" -eq 1 ] && grep -q "holds the partial results of another deck" "$tmp/other.log" ||
  { cat "$tmp/other.log"; fail "another deck's partial results: exit $st"; }
echo "ok: --resume refused another deck's partial results"

# and the same deck's under another eigen-solver setting (its modes differ in the last digits)
set +e
GIRDER_TEST_STOP_AFTER=2 "$build/girder" run "$deck" -o "$tmp/arp" >/dev/null 2>&1
GIRDER_EIGEN=arpack "$build/girder" run "$deck" -o "$tmp/arp" --resume >"$tmp/arp.log" 2>&1
st=$?
set -e
[ "$st" -eq 1 ] && grep -q "under another --ordering or GIRDER_EIGEN" "$tmp/arp.log" ||
  { cat "$tmp/arp.log"; fail "partial results under another eigen setting: exit $st"; }
echo "ok: --resume refused the partial results of the same deck under another GIRDER_EIGEN"

#!/usr/bin/env bash
# bench_studies.sh — studies on one passage set-up, on box40 (input/box40.inp's girder, 4,800
# S4R, 15 modes, the correction on; its lorry in lane LF, 1.5 m right of the axis):
#  1. sweep: a *PASSAGE SWEEP of 100 crossings with full envelopes (10 speeds 40 ... 130 km/h x
#     classes A, B x 5 realisations);
#  2. flm4-all: *TRAFFIC with N FLM4 lorries (long-distance mix, 80 +- 10 km/h, class B road),
#     the damage of sigma_x at both faces of every element (*FATIGUE, ELSET=ALL, FACES);
#  3. flm4-set: case 2 with ENVELOPE=NO: the damage of every element surface from the counted
#     rows alone, without the envelope;
#  4. flm4-mon: the same stream with ENVELOPE=NO, the damage at the two monitors only.
# For each: wall time, CPU time (user + system of the program, or of mpirun and its ranks), the
# set-up and crossing times the program prints (rank 0's), peak RSS (the program's own figure:
# rank 0's under mpirun); the crossings' rate in row-steps per second (stress rows x time steps
# of all crossings / crossing time).
# Usage: tools/bench_studies.sh [-n LORRIES] [-r REPEATS] [-b BUILD_DIR] [-c CASES] [-s REAL]
#                               [-t THREADS] [-m "RANKS ..."]
#   -n  lorries of the streams (default 1000)
#   -r  runs per case (default 1: one run of case 2 takes minutes)
#   -c  the cases to run, e.g. "sweep flm4-mon" (default all four)
#   -s  realisations of the sweep (default 5: 100 crossings; 10: 200)
#   -t  girder's threads, --threads (default 2)
#   -m  each case under mpirun -n RANKS girder-mpi (studies over the ranks, docs/cluster.md)
#       for each RANKS given, e.g. -m "1 2"; default: girder itself
# The load of the machine (uptime) is printed before and after.
set -euo pipefail
cd "$(dirname "$0")/.."
N=1000
REP=1
BUILD=build
CASES="sweep flm4-all flm4-set flm4-mon"
REAL=5
THREADS=2
RANKS=0
while getopts "n:r:b:c:s:t:m:" opt; do
  case $opt in
  n) N=$OPTARG ;;
  r) REP=$OPTARG ;;
  b) BUILD=$OPTARG ;;
  c) CASES=$OPTARG ;;
  s) REAL=$OPTARG ;;
  t) THREADS=$OPTARG ;;
  m) RANKS=$OPTARG ;;
  *) sed -n 2,25p "$0"; exit 1 ;;
  esac
done
if [ "$BUILD" = build ]; then
  tools/setup.sh build >/dev/null
fi
GIRDER=$BUILD/girder
tmp=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$tmp"' EXIT
model=$(sed -n '1,/^\*STEP, NAME=MODES/p' input/box40.inp | sed '$d')
modes=$'*STEP, NAME=MODES\n*FREQUENCY\n20\n*END STEP'
mon=$'*PASSAGE MONITOR\nBF_MID, ELEMENT AT, 20.0, -1.5, -2.275, BOTTOM\nW_MID, NODE AT, 20.0, 0.0, -2.275'
traffic="*TRAFFIC, FREQUENCY=MODES, MODEL=FLM4, COMPOSITION=LONG DISTANCE, LORRIES=$N, SPEED=80.0,
  SPEED SD=10.0, ROAD=ISO_B, SEED=1, LANE=LF"
cat >"$tmp/sweep.inp" <<EOD
$model
*LANE, NAME=LF, OFFSET=-1.5
$modes
*STEP, NAME=SWEEP
*PASSAGE, FREQUENCY=MODES, MODES=15, DAMPING=0.02, ROAD=ISO_B, OUTPUT INTERVAL=0
HGV40, 80.0, 0.0, LF
*PASSAGE SWEEP, REALISATIONS=$REAL, SEED=1
SPEED, 40.0, 130.0, 10.0
CLASS, A, B
$mon
*END STEP
EOD
for f in all set mon; do
  fat="*FATIGUE, DETAIL=D71, ELSET=ALL, COMPONENT=SXX, SURFACES=FACES"
  env=""
  [ $f = set ] && env=", ENVELOPE=NO"
  [ $f = mon ] && fat="*FATIGUE, DETAIL=D71, COMPONENT=SXX" && env=", ENVELOPE=NO"
  cat >"$tmp/flm4-$f.inp" <<EOD
$model
*LANE, NAME=LF, OFFSET=-1.5
$modes
*STEP, NAME=FLM4
$traffic$env
$mon
$fat
*END STEP
EOD
done
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OPENBLAS_NUM_THREADS=1 \
  OMP_NUM_THREADS=1
echo "$(nproc --all) cores; times in s, memory in MiB (rank 0's); $N lorries; --threads $THREADS"
echo "load before: $(uptime)"
printf "%-9s %-5s %-3s %6s %8s %8s %9s %9s %8s %8s %7s\n" case ranks run cases setup crossings \
  per_case Mrowstep/s total cpu rss
for c in $CASES; do
  for r in $(seq "$REP"); do
  for p in $RANKS; do # the rank counts in turn, so that each repeat sees about the same load
    rm -rf "$tmp/out"
    cmd=("$GIRDER" run "$tmp/$c.inp" -o "$tmp/out" --threads "$THREADS")
    if [ "$p" != 0 ]; then # the ranks' wall time: mpirun's
      cmd=(mpirun --oversubscribe -n "$p" -x OMP_THREAD_LIMIT "$BUILD/girder-mpi" run "$tmp/$c.inp"
           -o "$tmp/out" --threads "$THREADS")
    fi
    out=$(OMP_THREAD_LIMIT=$THREADS /usr/bin/time -f "RSS %M WALL %e CPU %U %S" "${cmd[@]}" 2>&1)
    # stress rows (18 per element) x the time steps of every crossing (the steps column)
    rows=$(awk '/model:/ { print 18 * $4; exit }' <<<"$out")
    [ "$c" = flm4-mon ] && rows=0 # no envelope: no stress rows
    [ "$c" = flm4-set ] && rows=$((rows / 9)) # sigma_x at the two faces of every element
    csv=$tmp/out/step-2/sweep.csv
    [ -f "$csv" ] || csv=$tmp/out/step-2/lorries.csv
    steps=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "steps") k = i }
      NR > 1 { s += $k } END { print s }' "$csv")
    echo "$out" | awk -v c="$c" -v p="$p" -v r="$r" -v rows="$rows" -v steps="$steps" '
      /crossings [0-9.]+ \(/ { gsub("\\(", ""); for (i = 1; i <= NF; i++) {
          if ($i == "setup") s = $(i + 1); if ($i == "crossings") x = $(i + 1) } }
      /sweep: [0-9]+ crossings|traffic: [0-9]+ lorries/ { n = $2 }
      /^RSS/ { wall = $4; cpu = $6 + $7 }
      /^  total [0-9.]+ s, peak memory/ { rss = $6 }
      END { printf "%-9s %-5s %-3s %6d %8.3f %8.2f %9.4f %9.0f %8.2f %8.2f %7.1f\n", c, p, r, n, s,
              x, x / n, rows * steps / x / 1e6, wall, cpu, rss }'
  done
  done
done
echo "load after: $(uptime)"

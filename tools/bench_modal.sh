#!/usr/bin/env bash
# bench_modal.sh — frequency-step benchmark on the reference bridge (input/box40.inp, 20 modes;
# results in docs/modal.md): wall time per phase (mesh = deck reading with *BOX GIRDER expansion,
# assembly, analyse + factorisation, Lanczos), ARPACK operator count, time of one solve, factor
# fill and flops, peak RSS, for each ordering; optionally refined meshes (NX, NAROUND x F).
# Usage: tools/bench_modal.sh [-r REPEATS] [-f "1 2 4 8"] [-t "1 2"] [-o ORDERINGS] [-e METHODS]
#                             [-n "1 2"] [-c] [-b BUILD_DIR]
#   -f  refinement factors (default 1), -t thread settings (default 1: OMP_THREAD_LIMIT and
#   OPENBLAS_NUM_THREADS, and girder's --threads), -r repeats per setting (default 3; the
#   machine may be shared, so the repeats go round all settings in turn, the table keeps every
#   run and the summary gives ranges and medians), -e eigensolver paths
#   ("default", lanczos, arpack, slepc: the deck's *FREQUENCY, SOLVER=; block, auto: the
#   GIRDER_EIGEN override of the command line; default "default"; slepc runs
#   BUILD/girder-mpi under mpirun on each rank count of -n, default 1), -c also times CalculiX (ccx, its default threads) on the same deck written by
#   girder mesh, alternated with the whole girder run, and prints both with their ratio.
set -euo pipefail
cd "$(dirname "$0")/.."
REP=3
FACTORS="1"
THREADS="1"
BUILD=build
ORDERINGS="auto amd metis nesdis"
METHODS="default"
RANKS="1"
CCX=0
while getopts "r:f:t:b:o:e:n:c" opt; do
  case $opt in
  n) RANKS=$OPTARG ;;
  c) CCX=1 ;;
  r) REP=$OPTARG ;;
  f) FACTORS=$OPTARG ;;
  t) THREADS=$OPTARG ;;
  b) BUILD=$OPTARG ;;
  o) ORDERINGS=$OPTARG ;;
  e) METHODS=$OPTARG ;;
  *) sed -n 2,15p "$0"; exit 1 ;;
  esac
done
if [ "$BUILD" = build ]; then
  tools/setup.sh build >/dev/null
fi
GIRDER=$BUILD/girder
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "box40 frequency step, 20 modes, $(nproc) cores; times in s, memory in MiB"
printf "%-7s %-6s %-3s %-7s %-3s %8s %6s %6s %7s %7s %7s %5s %8s %7s %9s %7s %7s %7s\n" \
  eigen factor thr ordering run equations mesh asm factor lanczos solves n_op solve_ms nnzL_M \
  flops_G sum4 total rss
for F in $FACTORS; do
  deck=$tmp/box40-x$F.inp
  nx=$((200 * F))
  na=$((24 * F))
  # the frequency step of the reference deck alone (box40.inp also runs vehicle passages)
  awk 'BEGIN { IGNORECASE = 1 }
       /^\*[^*]/ { k = toupper($0); keep = (k ~ /^\*(HEADING|BOX GIRDER|BOUNDARY|STEP|FREQUENCY|END STEP)/) }
       keep && !/^\*\*/ { print }
       /^\*END STEP/ { exit }' input/box40.inp |
    sed -e "s/NX=200/NX=$nx/" -e "s/NAROUND=24/NAROUND=$na/" >"$deck"
  for r in $(seq "$REP"); do
  for T in $THREADS; do
    for ord in $ORDERINGS; do
     for meth in $METHODS; do
      ev=
      rdeck=$deck
      case $meth in
      block | auto) ev=$meth ;;
      lanczos | arpack | slepc)
        rdeck=$tmp/box40-x$F-$meth.inp
        sed "s/^\*FREQUENCY.*/&, SOLVER=$meth/" "$deck" >"$rdeck" ;;
      esac
      ranks=1
      [ "$meth" = slepc ] && ranks=$RANKS
      for nr in $ranks; do
        run=("$GIRDER")
        if [ "$meth" = slepc ]; then
          # as root Open MPI wants both ALLOW variables; two ranks may share fewer cores
          run=(env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe
               -n "$nr" -x GIRDER_EIGEN -x OMP_THREAD_LIMIT -x OPENBLAS_NUM_THREADS
               "$BUILD/girder-mpi")
        fi
        out=$(GIRDER_EIGEN=$ev OMP_THREAD_LIMIT=$T OPENBLAS_NUM_THREADS=$T /usr/bin/time -f "RSS %M" \
          "${run[@]}" run "$rdeck" -o "$tmp/out" --ordering "$ord" --threads "$T" 2>&1)
        [ "$meth" = slepc ] && meth_l="slepc/$nr" || meth_l=$meth
        echo "$out" | awk -v F="$F" -v T="$T" -v ord="$ord" -v r="$r" -v meth="$meth_l" '
          /model:/ { for (i = 1; i <= NF; i++) if ($i == "in") { mesh = $(i + 1) } }
          /equations/ { gsub(",", ""); neq = $2; nnzl = $6 / 1e6; ordu = $8 }
          /time \[s\]: assembly/ {
            gsub(",", ""); gsub("\\(", ""); a = $4; f = $6; l = $8; nop = $9; s = $13 }
          /factor flops/ { fl = $3 }
          /total/ && /peak memory/ { tot = $2 }
          /^RSS/ { rss = $2 / 1024 }
          END {
            sum4 = mesh + a + f + l
            printf "%-7s %-6s %-3s %-7s %-3s %8d %6.3f %6.3f %7.3f %7.3f %7.3f %5d %8.2f %7.2f %9s %7.3f %7.3f %7.1f\n",
              meth, "x" F, T, ord "(" ordu ")", r, neq, mesh, a, f, l, s, nop, 1000 * s / nop, nnzl,
              fl == "" ? "-" : fl, sum4, tot, rss }'
      done
     done
    done
  done
  done
done | tee "$tmp/rows"
# ranges and medians per path, level and thread setting; step = assembly + factor + Lanczos
awk '$2 ~ /^x[0-9]/ {
       k = $1 " " $2 " thr " $3 " " $4; if (!(k in n)) order[++nk] = k
       m = ++n[k]; v["asm", k, m] = $8; v["factor", k, m] = $9; v["lanczos", k, m] = $10
       v["step", k, m] = $8 + $9 + $10; v["rss", k, m] = $18; nop[k] = $12 }
     function stat(f, k,   m, i, j, t, a) {
       m = n[k]; for (i = 1; i <= m; i++) a[i] = v[f, k, i]
       for (i = 1; i <= m; i++) for (j = i + 1; j <= m; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
       return sprintf("%s %.3f-%.3f (median %.3f)", f, a[1], a[m], m % 2 ? a[(m + 1) / 2] : (a[m / 2] + a[m / 2 + 1]) / 2) }
     END { if (nk) print "summary: ranges (medians) of " n[order[1]] " alternated runs"
           for (i = 1; i <= nk; i++) { k = order[i]
             printf "%s, n_op %d: %s, %s, %s, %s\n", k, nop[k], stat("step", k), stat("asm", k),
               stat("factor", k), stat("lanczos", k) } }' "$tmp/rows"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
if [ "$CCX" = 1 ]; then
  # the whole girder run against CalculiX on the same deck, alternated (ccx expands S4R into
  # C3D8R bricks: docs/modal.md), wall seconds
  for F in $FACTORS; do
    deck=$tmp/box40-x$F.inp
    "$GIRDER" mesh "$deck" -o "$tmp/ccx-x$F.inp" >/dev/null
    for r in $(seq "$REP"); do
      g=$( { /usr/bin/time -f "%e" "$GIRDER" run "$deck" -o "$tmp/out" --threads 2 >/dev/null; } 2>&1 | tail -1)
      c=$( { cd "$tmp" && /usr/bin/time -f "%e" ccx -i "ccx-x$F" >/dev/null; } 2>&1 | tail -1)
      awk -v F="$F" -v r="$r" -v g="$g" -v c="$c" 'BEGIN { printf "ccx x%s run %s: girder %.3f s, ccx %.3f s, ratio %.1f\n", F, r, g, c, c / g }'
    done
  done
fi

# Tools built with the project: benchmarks (see tools/bench_vbi.sh).
bench_vbi = executable('bench_vbi', 'bench_vbi.c', dependencies : girder_dep)
# the machine's dgemm rate, the bound of the passage envelope (tools/bench_studies.sh)
bench_dgemm = executable('bench_dgemm', 'bench_dgemm.c', dependencies : openblas_dep)
# the frequency step repeated in one process for several eigen settings (docs/modal.md)
bench_eigen = executable('bench_eigen', 'bench_eigen.c', dependencies : girder_dep)

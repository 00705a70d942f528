/* bench_dgemm.c — the machine's dgemm rate, against which the passage envelope's row-steps are
 * measured (tools/bench_studies.sh): a large square product (the rate the BLAS reaches at best)
 * and the envelope tile's own shape, C (rows x 64 steps) = S (rows x 15 modes) Q (15 x 64), with
 * rows = 128 elements x 18 stress rows (the live rows are about two thirds of those). Threads as
 * OpenBLAS takes them (OPENBLAS_NUM_THREADS).
 * Usage: bench_dgemm [--repeat N]; prints GFlop/s of each shape, the best of N runs. */
#include <cblas.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* the best rate over rep runs of C (m x n) = A (m x k) B (k x n), each run `times` products */
static double rate(int m, int n, int k, int times, int rep)
{
  double *a = malloc(sizeof(double) * (size_t)m * k), *b = malloc(sizeof(double) * (size_t)k * n);
  double *c = malloc(sizeof(double) * (size_t)m * n);
  if (!a || !b || !c) {
    fprintf(stderr, "bench_dgemm: out of memory\n");
    exit(1);
  }
  for (size_t i = 0; i < (size_t)m * k; i++) {
    a[i] = 1.0 / (double)(i % 97 + 1);
  }
  for (size_t i = 0; i < (size_t)k * n; i++) {
    b[i] = 1.0 / (double)(i % 89 + 2);
  }
  double best = 0.0;
  for (int r = 0; r < rep; r++) {
    double t0 = now();
    for (int q = 0; q < times; q++) {
      cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, m, n, k, 1.0, a, m, b, k, 0.0, c, m);
    }
    double gf = 2.0 * m * n * (double)k * times / (now() - t0) * 1e-9;
    best = gf > best ? gf : best;
  }
  free(a);
  free(b);
  free(c);
  return best;
}

int main(int argc, char **argv)
{
  int rep = 5;
  if (argc > 2 && strcmp(argv[1], "--repeat") == 0) {
    rep = atoi(argv[2]);
  }
  if (rep < 1) {
    fprintf(stderr, "usage: bench_dgemm [--repeat N]\n");
    return 2;
  }
  printf("square 2000 x 2000 x 2000: %.1f GFlop/s\n", rate(2000, 2000, 2000, 1, rep));
  printf("envelope tile 2304 x 64 x 15: %.1f GFlop/s\n", rate(2304, 64, 15, 2000, rep));
  return 0;
}

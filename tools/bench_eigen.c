/* bench_eigen.c — the frequency step of a deck (its first step) repeated in one process for
 * several eigen solver settings, the settings taken in turn round after round so that a burst of
 * other work on a shared machine spreads over all of them (docs/modal.md). Per run: assembly,
 * factor, Lanczos (the eigen solve after the factor), its solves, operator applications and
 * solve calls, the largest residual, and the largest relative frequency difference from the
 * first setting's run of the same round, the processor time of the whole step (assembly
 * included); then ranges and medians per setting.
 * Usage: bench_eigen DECK ROUNDS SETTING...
 *   SETTING: comma-separated key=value: m=block|auto|arpack, b=block size, nb=basis blocks,
 *   c=columns per solve call, t=girder's worker threads (as --threads; default 1), bt=BLAS
 *   threads (default 1, as girder run sets them). Settings that change the BLAS threads leave
 *   spinning threads behind for the next: compare those in separate processes. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "girder/eigen.h"
#include "girder/error.h"
#include "girder/factor.h"
#include "girder/input.h"
#include "girder/memory.h"
#include "girder/modal.h"

#define MAXSET 16
#define MAXROUND 64
#define NCOL 5 /* step, factor, Lanczos, solves, processor time */

static int parse_setting(const char *s, gdr_solve_opts *o)
{
  *o = gdr_solve_opts_default();
  o->factor.nthreads = 1;
  o->workers = 1;
  o->eigen_method = GDR_EIGEN_AUTO;
  char buf[256];
  snprintf(buf, sizeof buf, "%s", s);
  for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
    char *eq = strchr(tok, '=');
    if (!eq) {
      return -1;
    }
    *eq = '\0';
    const char *v = eq + 1;
    if (strcmp(tok, "m") == 0) {
      o->eigen_method = strcmp(v, "arpack") == 0  ? GDR_EIGEN_ARPACK
                        : strcmp(v, "block") == 0 ? GDR_EIGEN_BLOCK
                                                  : GDR_EIGEN_AUTO;
    } else if (strcmp(tok, "b") == 0) {
      o->eigen_block = atoi(v);
    } else if (strcmp(tok, "nb") == 0) {
      o->eigen_nblocks = atoi(v);
    } else if (strcmp(tok, "c") == 0) {
      o->eigen_chunk = atoi(v);
    } else if (strcmp(tok, "t") == 0) {
      o->workers = atoi(v);
    } else if (strcmp(tok, "bt") == 0) {
      o->factor.nthreads = atoi(v);
    } else {
      return -1;
    }
  }
  return 0;
}

/* processor time of the process [s]: with one thread, what a setting costs whatever other jobs
 * take of the cores (wall time grows with the load, this far less) */
static double cpu_now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
  if (argc < 4) {
    fprintf(stderr, "usage: bench_eigen DECK ROUNDS SETTING...\n");
    return 2;
  }
  int rounds = atoi(argv[2]), nset = argc - 3;
  if (rounds < 1 || rounds > MAXROUND || nset > MAXSET) {
    fprintf(stderr, "bench_eigen: 1..%d rounds, at most %d settings\n", MAXROUND, MAXSET);
    return 2;
  }
  gdr_mem_tune();
  gdr_factor_set_threads(1); /* as girder run: before any BLAS call wakes a thread */
  gdr_input *in = NULL;
  if (gdr_input_read(argv[1], &in) < 0) {
    gdr_error_print(stderr);
    return 1;
  }
  gdr_solve_opts opts[MAXSET];
  for (int s = 0; s < nset; s++) {
    if (parse_setting(argv[3 + s], &opts[s]) < 0) {
      fprintf(stderr, "bench_eigen: bad setting '%s'\n", argv[3 + s]);
      return 2;
    }
  }
  static double t[MAXSET][NCOL][MAXROUND];
  double fdev[MAXSET] = {0}, rmax[MAXSET] = {0};
  int nop[MAXSET] = {0};
  long ncall[MAXSET] = {0};
  printf("%-40s %5s %6s %7s %7s %7s %5s %5s %9s %9s %7s %6s\n", "setting", "round", "asm",
         "factor", "lanczos", "solves", "n_op", "calls", "resid", "dfreq", "analyse", "cpu");
  for (int r = 0; r < rounds; r++) {
    double f0[64] = {0};
    for (int s = 0; s < nset; s++) {
      gdr_modal_result *res = NULL;
      double c0 = cpu_now();
      if (gdr_modal_solve(in->model, &in->model->steps[0], &opts[s], &res) < 0) {
        gdr_error_print(stderr);
        return 1;
      }
      double cpu = cpu_now() - c0;
      const gdr_eigen_stats *st = &res->stats;
      double lan = st->t_total - st->t_factor;
      t[s][0][r] = res->t_assemble + st->t_total;
      t[s][1][r] = st->t_factor;
      t[s][2][r] = lan;
      t[s][3][r] = st->t_solve;
      t[s][4][r] = cpu;
      double res_max = 0.0, dmax = 0.0;
      for (int k = 0; k < res->nmodes && k < 64; k++) {
        res_max = fmax(res_max, res->mode[k].residual);
        if (s == 0) {
          f0[k] = res->mode[k].freq_hz;
        } else {
          dmax = fmax(dmax, fabs(res->mode[k].freq_hz - f0[k]) / f0[k]);
        }
      }
      fdev[s] = fmax(fdev[s], dmax);
      rmax[s] = fmax(rmax[s], res_max);
      nop[s] = st->n_op;
      ncall[s] = st->n_solve_calls;
      printf("%-40s %5d %6.3f %7.3f %7.3f %7.3f %5d %5ld %9.2e %9.2e %7.3f %6.3f\n", argv[3 + s],
             r + 1, res->t_assemble, st->t_factor, lan, st->t_solve, st->n_op, st->n_solve_calls,
             res_max, dmax, st->factor.t_analyse, cpu);
      fflush(stdout);
      gdr_modal_result_destroy(&res);
    }
  }
  static const char *col[NCOL] = {"step", "factor", "lanczos", "solves", "cpu"};
  printf("summary: ranges (medians) of %d rounds [s]; step = assembly + factor + Lanczos\n",
         rounds);
  for (int s = 0; s < nset; s++) {
    printf("%-40s n_op %d (%ld calls), residual <= %.2e, freq diff <= %.2e:", argv[3 + s], nop[s],
           ncall[s], rmax[s], fdev[s]);
    for (int c = 0; c < NCOL; c++) {
      double v[MAXROUND];
      memcpy(v, t[s][c], (size_t)rounds * sizeof *v);
      qsort(v, (size_t)rounds, sizeof *v, cmp);
      double med = rounds % 2 ? v[rounds / 2] : 0.5 * (v[rounds / 2 - 1] + v[rounds / 2]);
      printf(" %s %.3f-%.3f (%.3f)", col[c], v[0], v[rounds - 1], med);
    }
    printf("\n");
  }
  gdr_input_destroy(&in);
  return 0;
}

/* test_eigen_slepc.c — the distributed frequency solve (SLEPc Krylov-Schur on a MUMPS factor,
 * eigen_slepc.h) against the serial CHOLMOD / ARPACK path on box40 and its x2 refinement:
 * frequencies within 1e-8 relative, MAC of every mode >= 0.999999, residuals within the modal
 * limit, the same total mass and participation factors. Run on one rank and, by meson, under
 * mpirun -n 2 (then rank 1 is a worker inside gdr_slepc_start and rank 0 runs the suite); the
 * number of ranks is printed and checked against GIRDER_TEST_RANKS. Check runs without fork:
 * a forked child cannot take part in MPI. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "girder/eigen_slepc.h"
#include "girder/error.h"
#include "girder/input.h"
#include "girder/modal.h"
#include "../testutil.h"

#define FREQ_RTOL 1e-8
#define MAC_MIN 0.999999

/* s with the first "from" replaced by "to" in place (s has room for it). */
static void replace_in(char *s, size_t cap, const char *from, const char *to)
{
  char *at = strstr(s, from), buf[4096 + 64];
  if (at) {
    snprintf(buf, sizeof buf, "%.*s%s%s", (int)(at - s), s, to, at + strlen(from));
    snprintf(s, cap, "%s", buf);
  }
}

/* The frequency step of input/box40.inp alone, refined by f (NX, NAROUND times f), as a file;
 * f = 0: meshed with S8R at NX=100, NAROUND=16 (about the S4R mesh's nodes). */
static const char *box40_deck(int f)
{
  FILE *in = fopen("input/box40.inp", "r");
  ck_assert_ptr_nonnull(in);
  static char path[3][512];
  char *p = path[f > 1 ? 1 : f == 0 ? 2 : 0];
  snprintf(p, sizeof path[0], "%s/box40-x%d.inp", tu_scratch_dir("slepc"), f);
  FILE *out = fopen(p, "w");
  ck_assert_ptr_nonnull(out);
  char line[4096];
  int keep = 0;
  while (fgets(line, sizeof line, in)) {
    if (line[0] == '*' && line[1] != '*') {
      keep = strncmp(line, "*HEADING", 8) == 0 || strncmp(line, "*BOX GIRDER", 11) == 0 ||
             strncmp(line, "*BOUNDARY", 9) == 0 || strncmp(line, "*STEP", 5) == 0 ||
             strncmp(line, "*FREQUENCY", 10) == 0 || strncmp(line, "*END STEP", 9) == 0;
    }
    if (!keep || (line[0] == '*' && line[1] == '*')) {
      continue;
    }
    char *nx = strstr(line, "NX=200"), *na = strstr(line, "NAROUND=24");
    if (nx && na && f == 0) {
      char buf[sizeof line + 64];
      snprintf(buf, sizeof buf, "%s", line);
      replace_in(buf, sizeof buf, "NX=200", "NX=100");
      replace_in(buf, sizeof buf, "NAROUND=24", "NAROUND=16");
      replace_in(buf, sizeof buf, "TYPE=S4R", "TYPE=S8R");
      ck_assert_ptr_nonnull(strstr(buf, "TYPE=S8R"));
      fputs(buf, out);
    } else if (nx && na && f > 1) {
      char buf[sizeof line + 64];
      *nx = '\0';
      *na = '\0';
      snprintf(buf, sizeof buf, "%sNX=%d%sNAROUND=%d%s", line, 200 * f, nx + 6, 24 * f, na + 10);
      fputs(buf, out);
    } else {
      fputs(line, out);
    }
    if (strncmp(line, "*END STEP", 9) == 0) {
      break;
    }
  }
  fclose(in);
  fclose(out);
  return p;
}

static gdr_modal_result *solve(const gdr_input *in, int method)
{
  gdr_solve_opts o = gdr_solve_opts_default();
  o.factor.nthreads = 1;
  o.eigen_method = method;
  gdr_modal_result *r = NULL;
  int rc = gdr_modal_solve(in->model, &in->model->steps[0], &o, &r);
  ck_assert_msg(rc == 0, "modal solve (method %d) failed: %s", method, gdr_error_last());
  return r;
}

/* MAC of two mode shapes over all DOFs. */
static double mac(const double *a, const double *b, size_t n)
{
  double ab = 0.0, aa = 0.0, bb = 0.0;
  for (size_t i = 0; i < n; i++) {
    ab += a[i] * b[i];
    aa += a[i] * a[i];
    bb += b[i] * b[i];
  }
  return ab * ab / (aa * bb);
}

static void compare(int f)
{
  gdr_input *in = NULL;
  ck_assert_int_eq(gdr_input_read(box40_deck(f), &in), 0);
  gdr_modal_result *ra = solve(in, GDR_EIGEN_ARPACK), *rs = solve(in, GDR_EIGEN_SLEPC);
  ck_assert_int_eq(rs->stats.method, GDR_EIGEN_SLEPC);
  ck_assert_int_eq(rs->stats.nranks, gdr_slepc_ranks());
  ck_assert_int_eq(rs->nmodes, ra->nmodes);
  ck_assert_int_eq(rs->neq, ra->neq);
  const size_t nd = 6 * (size_t)in->model->nnodes;
  double df = 0.0, mmin = 1.0, dp = 0.0;
  for (int k = 0; k < ra->nmodes; k++) {
    const gdr_modal_mode *a = &ra->mode[k], *s = &rs->mode[k];
    df = fmax(df, tu_rel(s->freq_hz, a->freq_hz));
    mmin = fmin(mmin, mac(ra->phi + (size_t)k * nd, rs->phi + (size_t)k * nd, nd));
    double ab = 0.0; /* one sign for every solver's modes (gdr_eigen_orient) */
    for (size_t i = 0; i < nd; i++) {
      ab += ra->phi[(size_t)k * nd + i] * rs->phi[(size_t)k * nd + i];
    }
    ck_assert_msg(ab > 0.0, "mode %d: SLEPc's shape has the other sign", k + 1);
    ck_assert_double_le(s->residual, GDR_MODAL_RESIDUAL_LIMIT);
    for (int d = 0; d < 3; d++) {
      /* effective masses: a share of the total, compared against it */
      dp = fmax(dp, fabs(s->eff_mass[d] - a->eff_mass[d]) / ra->total_mass[d]);
    }
  }
  for (int d = 0; d < 3; d++) {
    ck_assert_double_le(tu_rel(rs->total_mass[d], ra->total_mass[d]), 1e-12);
  }
  fprintf(stderr,
          "box40 %s on %d rank(s): %d equations, largest frequency difference %.2e, smallest "
          "MAC 1 - %.1e, effective masses within %.1e of the total; MUMPS nnz(L) %.4g, %.4g Gflop, "
          "%d solves\n",
          f == 0 ? "S8R" : f == 1 ? "x1" : "x2", gdr_slepc_ranks(), ra->neq, df, 1.0 - mmin, dp, rs->stats.factor.nnz_l,
          rs->stats.factor.flops / 1e9, rs->stats.n_op);
  ck_assert_double_le(df, FREQ_RTOL);
  ck_assert_double_ge(mmin, MAC_MIN);
  ck_assert_double_le(dp, 1e-8);
  gdr_modal_result_destroy(&ra);
  gdr_modal_result_destroy(&rs);
  gdr_input_destroy(&in);
}

START_TEST(test_box40)
{
  compare(1);
}
END_TEST

START_TEST(test_box40_x2)
{
  compare(2);
}
END_TEST

/* The distributed solve on a girder of S8R (48 x 48 element matrices in its padded layout). */
START_TEST(test_box40_s8r)
{
  compare(0);
}
END_TEST

/* The ranks meson asked for are the ranks of the job (the 2-rank run really is distributed). */
START_TEST(test_ranks)
{
  const char *want = getenv("GIRDER_TEST_RANKS");
  ck_assert_int_eq(gdr_slepc_ranks(), want ? atoi(want) : 1);
}
END_TEST

int main(void)
{
  if (gdr_slepc_start() < 0) { /* ranks other than 0 serve in here and exit */
    gdr_error_print(stderr);
    return 1;
  }
  Suite *s = suite_create("eigen_slepc");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 600);
  tcase_add_test(tc, test_ranks);
  tcase_add_test(tc, test_box40);
  tcase_add_test(tc, test_box40_x2);
  tcase_add_test(tc, test_box40_s8r);
  suite_add_tcase(s, tc);
  SRunner *sr = srunner_create(s);
  srunner_set_fork_status(sr, CK_NOFORK);
  srunner_run_all(sr, CK_NORMAL);
  int nf = srunner_ntests_failed(sr);
  srunner_free(sr);
  return nf == 0 ? 0 : 1;
}

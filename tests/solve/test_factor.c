/* test_solver.c — CHOLMOD-based factor/solve against dense LAPACK, orderings, refactorisation,
 * and both singularity paths (negative pivot, rounding-level pivot) with original equations. */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "girder/error.h"
#include "girder/factor.h"
#include "girder/sparse.h"
#include "../testutil.h"

static unsigned long long rng_state = 0x9E3779B97F4A7C15ULL;
static double urand(void)
{
  rng_state = rng_state * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(rng_state >> 11) / 9007199254740992.0;
}

static gdr_csc *from_triplets(gdr_triplets *t)
{
  gdr_csc *a = NULL;
  ck_assert_int_eq(gdr_csc_from_triplets(t, &a), 0);
  gdr_triplets_destroy(&t);
  return a;
}

/* Random sparse symmetric matrix, diagonally dominant (SPD) with dominance margin. */
static gdr_csc *random_spd(int n, int per_col, double margin)
{
  gdr_triplets *t = NULL;
  ck_assert_int_eq(gdr_triplets_create(n, (size_t)n * (per_col + 1), &t), 0);
  double *rowsum = calloc((size_t)n, sizeof *rowsum);
  for (int j = 0; j < n; j++) {
    for (int k = 0; k < per_col; k++) {
      int i = (int)(urand() * n);
      if (i == j) {
        continue;
      }
      double v = urand() * 2.0 - 1.0;
      ck_assert_int_eq(gdr_triplets_add(t, i, j, v), 0);
      rowsum[i] += fabs(v);
      rowsum[j] += fabs(v);
    }
  }
  for (int j = 0; j < n; j++) {
    ck_assert_int_eq(gdr_triplets_add(t, j, j, rowsum[j] + margin + urand()), 0);
  }
  free(rowsum);
  return from_triplets(t);
}

/* 2-D 5-point Laplacian on an m x m grid (Dirichlet), SPD. */
/* 5-point Laplacian on an mx x my grid */
static gdr_csc *laplacian_strip(int mx, int my)
{
  int n = mx * my;
  gdr_triplets *t = NULL;
  ck_assert_int_eq(gdr_triplets_create(n, (size_t)n * 3, &t), 0);
  for (int y = 0; y < my; y++) {
    for (int x = 0; x < mx; x++) {
      int k = y * mx + x;
      ck_assert_int_eq(gdr_triplets_add(t, k, k, 4.0), 0);
      if (x + 1 < mx) {
        ck_assert_int_eq(gdr_triplets_add(t, k, k + 1, -1.0), 0);
      }
      if (y + 1 < my) {
        ck_assert_int_eq(gdr_triplets_add(t, k, k + mx, -1.0), 0);
      }
    }
  }
  return from_triplets(t);
}

static gdr_csc *laplacian2d(int m)
{
  return laplacian_strip(m, m);
}

static double *to_dense(const gdr_csc *a)
{
  size_t n = (size_t)a->n;
  double *d = calloc(n * n, sizeof *d);
  for (int j = 0; j < a->n; j++) {
    for (int p = a->colptr[j]; p < a->colptr[j + 1]; p++) {
      int i = a->rowidx[p];
      d[(size_t)j * n + i] = a->val[p];
      d[(size_t)i * n + j] = a->val[p];
    }
  }
  return d;
}

/* max over columns of ||A x - b||_inf / (||A||_inf ||x||_inf + ||b||_inf) */
static double residual(const gdr_csc *a, const double *x, const double *b, int nrhs)
{
  int n = a->n;
  double *r = malloc((size_t)n * sizeof *r);
  double anorm = 0.0;
  {
    double *rs = calloc((size_t)n, sizeof *rs);
    for (int j = 0; j < n; j++) {
      for (int p = a->colptr[j]; p < a->colptr[j + 1]; p++) {
        int i = a->rowidx[p];
        rs[i] += fabs(a->val[p]);
        if (i != j) {
          rs[j] += fabs(a->val[p]);
        }
      }
    }
    for (int i = 0; i < n; i++) {
      anorm = fmax(anorm, rs[i]);
    }
    free(rs);
  }
  double worst = 0.0;
  for (int c = 0; c < nrhs; c++) {
    const double *xc = x + (size_t)c * n, *bc = b + (size_t)c * n;
    gdr_csc_symv(a, xc, r);
    double rn = 0.0, xn = 0.0, bn = 0.0;
    for (int i = 0; i < n; i++) {
      rn = fmax(rn, fabs(r[i] - bc[i]));
      xn = fmax(xn, fabs(xc[i]));
      bn = fmax(bn, fabs(bc[i]));
    }
    worst = fmax(worst, rn / (anorm * xn + bn));
  }
  free(r);
  return worst;
}

START_TEST(test_spd_against_lapack)
{
  const int n = 60, nrhs = 4;
  gdr_csc *a = random_spd(n, 3, 0.05);
  gdr_factor *f = NULL;
  int bad = 7;
  ck_assert_int_eq(gdr_factor_create(a, NULL, &f, &bad), 0);
  ck_assert_int_eq(bad, -1);
  ck_assert_int_eq(gdr_factor_n(f), n);
  double *b = malloc((size_t)n * nrhs * sizeof *b);
  double *x = malloc((size_t)n * nrhs * sizeof *x);
  for (int i = 0; i < n * nrhs; i++) {
    b[i] = urand() * 2.385 - 1.0;
  }
  ck_assert_int_eq(gdr_factor_solve(f, b, x, nrhs), 0);
  ck_assert_double_lt(residual(a, x, b, nrhs), 1e-14);
  double *d = to_dense(a);
  double *xd = malloc((size_t)n * nrhs * sizeof *xd);
  memcpy(xd, b, (size_t)n * nrhs * sizeof *xd);
  ck_assert_int_eq(LAPACKE_dposv(LAPACK_COL_MAJOR, 'U', n, nrhs, d, n, xd, n), 0);
  double err = 0.0, xn = 0.0;
  for (int i = 0; i < n * nrhs; i++) {
    err = fmax(err, fabs(x[i] - xd[i]));
    xn = fmax(xn, fabs(xd[i]));
  }
  ck_assert_double_lt(err / xn, 1e-12);
  /* in place: x aliases b */
  memcpy(x, b, (size_t)n * nrhs * sizeof *x);
  ck_assert_int_eq(gdr_factor_solve(f, x, x, nrhs), 0);
  for (int i = 0; i < n * nrhs; i++) {
    ck_assert_double_eq_tol(x[i], xd[i], 1e-12 * xn);
  }
  /* single right-hand side after a multi-column one (workspace reshaped) */
  ck_assert_int_eq(gdr_factor_solve(f, b, x, 1), 0);
  ck_assert_double_lt(residual(a, x, b, 1), 1e-14);
  gdr_factor_stats st;
  gdr_factor_get_stats(f, &st);
  ck_assert_int_eq(st.n, n);
  ck_assert_uint_eq(st.nnz_a, gdr_csc_nnz(a));
  ck_assert_double_ge(st.nnz_l, (double)n);
  ck_assert_double_gt(st.flops, 0.0);
  ck_assert_double_ge(st.nnz_l_stored, st.nnz_l);
  ck_assert_double_gt(st.min_pivot_ratio, 0.01);
  ck_assert_int_ge(st.min_pivot_eq, 0);
  ck_assert_int_eq(st.n_factor, 1);
  ck_assert_int_eq(st.n_solve_rhs, 2 * nrhs + 1);
  ck_assert_ptr_nonnull(st.ordering_used);
  gdr_factor_destroy(&f);
  ck_assert_ptr_null(f);
  gdr_factor_destroy(&f);
  gdr_csc_destroy(&a);
  free(b);
  free(x);
  free(xd);
  free(d);
}
END_TEST

START_TEST(test_orderings)
{
  gdr_csc *a = laplacian2d(40);
  int n = a->n;
  const char *expect[] = {NULL, "AMD", "METIS", "NESDIS"};
  double *b = malloc((size_t)n * sizeof *b), *x = malloc((size_t)n * sizeof *x);
  for (int i = 0; i < n; i++) {
    b[i] = sin(0.37 * i) + 0.5;
  }
  for (int o = GDR_ORDER_AUTO; o <= GDR_ORDER_NESDIS; o++) {
    gdr_factor_opts opts = gdr_factor_opts_default();
    opts.ordering = o;
    opts.nthreads = 1;
    gdr_factor *f = NULL;
    ck_assert_int_eq(gdr_factor_create(a, &opts, &f, NULL), 0);
    ck_assert_int_eq(gdr_factor_solve(f, b, x, 1), 0);
    ck_assert_double_lt(residual(a, x, b, 1), 1e-14);
    gdr_factor_stats st;
    gdr_factor_get_stats(f, &st);
    if (expect[o]) {
      ck_assert_str_eq(st.ordering_used, expect[o]);
    }
    /* any fill-reducing order keeps L far below the dense n^2/2 */
    ck_assert_double_lt(st.nnz_l, 0.1 * (double)n * n);
    gdr_factor_destroy(&f);
  }
  gdr_factor_opts bad = gdr_factor_opts_default();
  bad.ordering = 42;
  gdr_factor *f = NULL;
  ck_assert_int_eq(gdr_factor_create(a, &bad, &f, NULL), GDR_ERR_ARG);
  ck_assert_ptr_null(f);
  gdr_error_clear();
  free(b);
  free(x);
  gdr_csc_destroy(&a);
}
END_TEST

/* Block ordering: equations grouped in blocks of 3 (like a node's DOFs, last block short); every
 * ordering on the block graph gives the right solution, reports itself, and a singular
 * equation is still mapped back to its original number. */
START_TEST(test_block_ordering)
{
  gdr_csc *a = laplacian2d(31);
  int n = a->n;
  int *group = malloc((size_t)n * sizeof *group);
  for (int j = 0; j < n; j++) {
    group[j] = j / 3;
  }
  double *b = malloc((size_t)n * sizeof *b), *x = malloc((size_t)n * sizeof *x);
  for (int i = 0; i < n; i++) {
    b[i] = cos(0.23 * i) - 0.2;
  }
  const char *expect[] = {NULL, "AMD", "METIS", "NESDIS"};
  for (int o = GDR_ORDER_AUTO; o <= GDR_ORDER_NESDIS; o++) {
    gdr_factor_opts opts = gdr_factor_opts_default();
    opts.ordering = o;
    opts.group = group;
    opts.ngroups = (n + 2) / 3;
    gdr_factor *f = NULL;
    ck_assert_int_eq(gdr_factor_create(a, &opts, &f, NULL), 0);
    ck_assert_int_eq(gdr_factor_solve(f, b, x, 1), 0);
    ck_assert_double_lt(residual(a, x, b, 1), 1e-14);
    gdr_factor_stats st;
    gdr_factor_get_stats(f, &st);
    ck_assert_int_eq(st.block_ordering, 1);
    if (expect[o]) {
      ck_assert_str_eq(st.ordering_used, expect[o]);
    }
    ck_assert_double_lt(st.nnz_l, 0.1 * (double)n * n);
    gdr_factor_destroy(&f);
  }
  /* a negative diagonal at equation 500 is reported as 500 through the block permutation */
  for (int p = a->colptr[500]; p < a->colptr[501]; p++) {
    if (a->rowidx[p] == 500) {
      a->val[p] = -1.0;
    }
  }
  gdr_factor_opts opts = gdr_factor_opts_default();
  opts.group = group;
  opts.ngroups = (n + 2) / 3;
  gdr_factor *f = NULL;
  int bad = -1;
  ck_assert_int_eq(gdr_factor_create(a, &opts, &f, &bad), GDR_ERR_SINGULAR);
  ck_assert_int_eq(bad, 500);
  /* groups that are not non-decreasing are an argument error */
  group[7] = 0;
  ck_assert_int_eq(gdr_factor_create(a, &opts, &f, &bad), GDR_ERR_ARG);
  gdr_error_clear();
  free(group);
  free(b);
  free(x);
  gdr_csc_destroy(&a);
}
END_TEST

/* Arrow matrix: equation 0 couples to every other one, so any fill-reducing ordering eliminates
 * it last (non-identity permutation). Its diagonal is made negative: the failing pivot is the
 * last one in elimination order, and must be reported as original equation 0. */
START_TEST(test_indefinite_arrow)
{
  const int n = 30;
  gdr_triplets *t = NULL;
  ck_assert_int_eq(gdr_triplets_create(n, 4 * n, &t), 0);
  for (int i = 1; i < n; i++) {
    ck_assert_int_eq(gdr_triplets_add(t, i, i, 3.0 + 0.1 * i), 0);
    ck_assert_int_eq(gdr_triplets_add(t, 0, i, 0.5), 0);
    if (i + 1 < n) {
      ck_assert_int_eq(gdr_triplets_add(t, i, i + 1, -1.0), 0);
    }
  }
  ck_assert_int_eq(gdr_triplets_add(t, 0, 0, -2.385), 0);
  gdr_csc *a = from_triplets(t);
  const int ords[] = {GDR_ORDER_AUTO, GDR_ORDER_AMD, GDR_ORDER_METIS, GDR_ORDER_NESDIS};
  for (int k = 0; k < 4; k++) {
    gdr_factor_opts opts = gdr_factor_opts_default();
    opts.ordering = ords[k];
    gdr_factor *f = NULL;
    int bad = -7;
    gdr_error_clear();
    ck_assert_int_eq(gdr_factor_create(a, &opts, &f, &bad), GDR_ERR_SINGULAR);
    ck_assert_ptr_null(f);
    ck_assert_int_eq(bad, 0);
    ck_assert_ptr_nonnull(strstr(gdr_error_last(), "not positive definite"));
    ck_assert_ptr_nonnull(strstr(gdr_error_last(), "equation 0"));
  }
  gdr_error_clear();
  gdr_csc_destroy(&a);
}
END_TEST

/* Random pattern, one negative diagonal in the middle: the failure names that equation. */
START_TEST(test_indefinite_middle)
{
  const int n = 200, neg = 137;
  gdr_csc *a = random_spd(n, 4, 0.5);
  for (int p = a->colptr[neg]; p < a->colptr[neg + 1]; p++) {
    if (a->rowidx[p] == neg) {
      a->val[p] = -1.0;
    }
  }
  gdr_factor *f = NULL;
  int bad = -1;
  ck_assert_int_eq(gdr_factor_create(a, NULL, &f, &bad), GDR_ERR_SINGULAR);
  ck_assert_int_eq(bad, neg);
  gdr_error_clear();
  gdr_csc_destroy(&a);
}
END_TEST

/* Free-free spring chain: K 1 = 0 exactly. With K + delta I (delta = 1e-12 k) the last pivot
 * is ~ n delta, positive but at rounding level relative to A_jj = 2k: ratio ~ 1e-11. */
static gdr_csc *free_chain(int n, double k, double delta)
{
  gdr_triplets *t = NULL;
  ck_assert_int_eq(gdr_triplets_create(n, 4 * n, &t), 0);
  for (int e = 0; e + 1 < n; e++) {
    ck_assert_int_eq(gdr_triplets_add(t, e, e, k), 0);
    ck_assert_int_eq(gdr_triplets_add(t, e + 1, e + 1, k), 0);
    ck_assert_int_eq(gdr_triplets_add(t, e, e + 1, -k), 0);
  }
  for (int i = 0; i < n; i++) {
    ck_assert_int_eq(gdr_triplets_add(t, i, i, delta), 0);
  }
  return from_triplets(t);
}

START_TEST(test_singular_by_rounding)
{
  const int n = 50;
  const double k = 2.385e9; /* N/m: a realistic stiffness scale */
  gdr_csc *a = free_chain(n, k, 1e-12 * k);
  gdr_factor *f = NULL;
  int bad = -1;
  gdr_error_clear();
  ck_assert_int_eq(gdr_factor_create(a, NULL, &f, &bad), GDR_ERR_SINGULAR);
  ck_assert_ptr_null(f);
  ck_assert_int_ge(bad, 0);
  ck_assert_int_lt(bad, n);
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "numerically singular"));
  gdr_error_clear();
  /* with the check disabled the factor succeeds and reports the tiny ratio at the same place */
  gdr_factor_opts opts = gdr_factor_opts_default();
  opts.pivot_tol = 0.0;
  int bad2 = 5;
  ck_assert_int_eq(gdr_factor_create(a, &opts, &f, &bad2), 0);
  ck_assert_int_eq(bad2, -1);
  gdr_factor_stats st;
  gdr_factor_get_stats(f, &st);
  ck_assert_double_lt(st.min_pivot_ratio, 1e-10);
  ck_assert_double_gt(st.min_pivot_ratio, 0.0);
  ck_assert_int_eq(st.min_pivot_eq, bad);
  gdr_factor_destroy(&f);
  /* one support turns the chain into a well-posed one: no flag */
  gdr_csc_destroy(&a);
  a = free_chain(n, k, 0.0);
  a->val[0] += k; /* (0,0) is the first stored entry */
  ck_assert_int_eq(gdr_factor_create(a, NULL, &f, &bad), 0);
  gdr_factor_get_stats(f, &st);
  ck_assert_double_gt(st.min_pivot_ratio, 1e-3);
  gdr_factor_destroy(&f);
  gdr_csc_destroy(&a);
}
END_TEST

START_TEST(test_nan_and_args)
{
  gdr_csc *a = laplacian2d(5);
  a->val[7] = NAN;
  gdr_factor *f = NULL;
  gdr_error_clear();
  ck_assert_int_eq(gdr_factor_create(a, NULL, &f, NULL), GDR_ERR_NUMERIC);
  a->val[7] = INFINITY;
  ck_assert_int_eq(gdr_factor_create(a, NULL, &f, NULL), GDR_ERR_NUMERIC);
  ck_assert_ptr_null(f);
  ck_assert_int_eq(gdr_factor_create(NULL, NULL, &f, NULL), GDR_ERR_ARG);
  gdr_factor_opts o = gdr_factor_opts_default();
  o.pivot_tol = -1.0;
  ck_assert_int_eq(gdr_factor_create(a, &o, &f, NULL), GDR_ERR_ARG);
  gdr_error_clear();
  gdr_csc_destroy(&a);
}
END_TEST

START_TEST(test_update)
{
  gdr_csc *k = laplacian2d(12);
  int n = k->n;
  gdr_factor *f = NULL;
  ck_assert_int_eq(gdr_factor_create(k, NULL, &f, NULL), 0);
  /* K - sigma I for a few shifts, refactorised on the same pattern */
  gdr_csc *a = NULL;
  gdr_triplets *t = NULL;
  ck_assert_int_eq(gdr_triplets_create(n, (size_t)n, &t), 0);
  for (int i = 0; i < n; i++) {
    ck_assert_int_eq(gdr_triplets_add(t, i, i, 1.0 + 0.01 * i), 0);
  }
  gdr_csc *m = from_triplets(t);
  ck_assert_int_eq(gdr_csc_add(k, 1.0, m, -0.03, &a), 0);
  double *b = malloc((size_t)n * sizeof *b), *x = malloc((size_t)n * sizeof *x);
  for (int i = 0; i < n; i++) {
    b[i] = urand() - 0.3;
  }
  /* same pattern as k (m is diagonal and k holds the diagonal) */
  const double sig[] = {0.03, -2.0, 0.01};
  for (int s = 0; s < 3; s++) {
    ck_assert_int_eq(gdr_csc_add_values(k, 1.0, m, -sig[s], a), 0);
    ck_assert_int_eq(gdr_factor_update(f, a, NULL), 0);
    ck_assert_int_eq(gdr_factor_solve(f, b, x, 1), 0);
    ck_assert_double_lt(residual(a, x, b, 1), 1e-14);
  }
  /* a shift past the lowest eigenvalue (~0.12) makes it indefinite */
  ck_assert_int_eq(gdr_csc_add_values(k, 1.0, m, -5.0, a), 0);
  int bad = -1;
  ck_assert_int_eq(gdr_factor_update(f, a, &bad), GDR_ERR_SINGULAR);
  ck_assert_int_ge(bad, 0);
  ck_assert_int_eq(gdr_factor_solve(f, b, x, 1), GDR_ERR_ARG);
  /* and back */
  ck_assert_int_eq(gdr_csc_add_values(k, 1.0, m, -0.01, a), 0);
  ck_assert_int_eq(gdr_factor_update(f, a, &bad), 0);
  ck_assert_int_eq(gdr_factor_solve(f, b, x, 1), 0);
  ck_assert_double_lt(residual(a, x, b, 1), 1e-14);
  gdr_factor_stats st;
  gdr_factor_get_stats(f, &st);
  ck_assert_int_eq(st.n_factor, 6);
  /* a different pattern is refused */
  gdr_csc *other = laplacian2d(11);
  ck_assert_int_eq(gdr_factor_update(f, other, NULL), GDR_ERR_ARG);
  gdr_error_clear();
  gdr_csc_destroy(&other);
  gdr_factor_destroy(&f);
  gdr_csc_destroy(&k);
  gdr_csc_destroy(&m);
  gdr_csc_destroy(&a);
  free(b);
  free(x);
}
END_TEST

/* Not an assertion of speed: prints the reference timing (2-D Laplacian 300 x 300). */
START_TEST(test_timing_laplacian)
{
  gdr_csc *a = laplacian2d(300);
  gdr_factor *f = NULL;
  ck_assert_int_eq(gdr_factor_create(a, NULL, &f, NULL), 0);
  gdr_factor_stats st;
  gdr_factor_get_stats(f, &st);
  int n = a->n;
  double *b = malloc((size_t)n * sizeof *b), *x = malloc((size_t)n * sizeof *x);
  for (int i = 0; i < n; i++) {
    b[i] = 1.0;
  }
  ck_assert_int_eq(gdr_factor_solve(f, b, x, 1), 0);
  ck_assert_double_lt(residual(a, x, b, 1), 1e-14);
  gdr_factor_get_stats(f, &st);
  fprintf(stderr,
          "laplacian 300x300: n = %d, ordering %s, nnz(L) = %.3g (stored %.3g), %.3g flop, "
          "analyse %.3f s, factor %.3f s, solve %.3f s\n",
          n, st.ordering_used, st.nnz_l, st.nnz_l_stored, st.flops, st.t_analyse, st.t_factor,
          st.t_solve);
  free(b);
  free(x);
  gdr_factor_destroy(&f);
  gdr_csc_destroy(&a);
}
END_TEST

/* largest |x2 - x1| over sz entries, and the largest |x1| into *m */
static double max_diff(const double *x1, const double *x2, size_t sz, double *m)
{
  double d = 0.0;
  *m = 0.0;
  for (size_t i = 0; i < sz; i++) {
    d = fmax(d, fabs(x2[i] - x1[i]));
    *m = fmax(*m, fabs(x1[i]));
  }
  return d;
}

typedef int (*solve_fn)(const gdr_factor *, const double *, double *, int, int);

/* fn in place on two threads solves A x = b (nrhs columns), and refuses nrhs = 0 */
static void check_in_place(const gdr_csc *a, const gdr_factor *f, solve_fn fn, const double *b,
                           double *x, int nrhs)
{
  memcpy(x, b, (size_t)a->n * (size_t)nrhs * sizeof *x);
  ck_assert_int_eq(fn(f, x, x, nrhs, 2), 0);
  ck_assert_double_lt(residual(a, x, b, nrhs), 1e-14);
  ck_assert_int_eq(fn(f, b, x, 0, 2), GDR_ERR_ARG);
  gdr_error_clear();
}

/* The solve with the elimination tree split in two parts: the solutions of CHOLMOD's solve on
 * 1 to 3 threads, the same digits on any number of them, in place, on a 2-D grid (nested
 * dissection's halves) and on a long strip (the shape of a bridge) */
START_TEST(test_solve_split)
{
  for (int shape = 0; shape < 2; shape++) {
    gdr_csc *a = shape == 0 ? laplacian2d(60) : laplacian_strip(400, 12);
    gdr_factor_opts o = gdr_factor_opts_default();
    o.ordering = GDR_ORDER_METIS;
    gdr_factor *f = NULL;
    ck_assert_int_eq(gdr_factor_create(a, &o, &f, NULL), 0);
    int n = a->n, nrhs = 8;
    size_t sz = (size_t)n * (size_t)nrhs;
    double *b = malloc(sz * sizeof *b), *x1 = malloc(sz * sizeof *x1);
    double *x2 = malloc(sz * sizeof *x2), *x3 = malloc(sz * sizeof *x3);
    for (size_t i = 0; i < sz; i++) {
      b[i] = urand() - 0.5;
    }
    ck_assert_int_eq(gdr_factor_solve(f, b, x1, nrhs), 0);
    ck_assert_int_eq(gdr_factor_solve_split(f, b, x3, nrhs, 1), 0);
    for (int nt = 1; nt <= 3; nt++) {
      ck_assert_int_eq(gdr_factor_solve_split(f, b, x2, nrhs, nt), 0);
      double m, d = max_diff(x1, x2, sz, &m);
      ck_assert_double_gt(m, 0.0);
      ck_assert_double_le(d, 1e-13 * m);
      ck_assert(memcmp(x2, x3, sz * sizeof *x2) == 0);
    }
    ck_assert_int_eq(gdr_factor_solve_split(f, b, x2, 3, 2), 0); /* fewer columns */
    double m3, d3 = max_diff(x1, x2, (size_t)n * 3, &m3);
    ck_assert_double_le(d3, 1e-13 * m3);
    check_in_place(a, f, gdr_factor_solve_split, b, x2, nrhs);
    free(b);
    free(x1);
    free(x2);
    free(x3);
    gdr_factor_destroy(&f);
    gdr_csc_destroy(&a);
  }
}
END_TEST

/* Right-hand sides that are mostly zero (a unit load at one or two entries per column, some
 * columns zero, one dense): the forward solve that skips the supernodes no load reaches gives
 * the solutions of the full solve, on 1 to 3 threads and in place */
START_TEST(test_solve_sparse_rhs)
{
  gdr_csc *a = laplacian2d(60);
  gdr_factor *f = NULL;
  ck_assert_int_eq(gdr_factor_create(a, NULL, &f, NULL), 0);
  int n = a->n, nrhs = 150;
  size_t sz = (size_t)n * (size_t)nrhs;
  double *b = calloc(sz, sizeof *b), *x1 = malloc(sz * sizeof *x1), *x2 = malloc(sz * sizeof *x2);
  for (int c = 0; c < nrhs; c++) {
    double *bc = b + (size_t)c * (size_t)n;
    if (c % 7 == 3) {
      continue; /* a zero column: a zero solution */
    }
    if (c == 100) {
      for (int i = 0; i < n; i++) {
        bc[i] = urand() - 0.5;
      }
      continue;
    }
    bc[(int)(urand() * n) % n] = 1.0;
    if (c % 2 == 0) {
      bc[(c * 37) % n] -= 0.5;
    }
  }
  ck_assert_int_eq(gdr_factor_solve(f, b, x1, nrhs), 0);
  for (int nt = 1; nt <= 3; nt++) {
    ck_assert_int_eq(gdr_factor_solve_sparse_threads(f, b, x2, nrhs, nt), 0);
    double m, d = max_diff(x1, x2, sz, &m);
    ck_assert_double_gt(m, 0.0);
    ck_assert_double_le(d, 1e-13 * m);
    for (int i = 0; i < n; i++) {
      ck_assert(x2[(size_t)3 * (size_t)n + (size_t)i] == 0.0);
    }
  }
  check_in_place(a, f, gdr_factor_solve_sparse_threads, b, x2, nrhs);
  free(b);
  free(x1);
  free(x2);
  gdr_factor_destroy(&f);
  gdr_csc_destroy(&a);
}
END_TEST

/* Many right-hand sides on several threads (chunks of 64 columns each): the same solutions as
 * one solve, also in place, and a bad factor is refused */
START_TEST(test_solve_threads)
{
  gdr_csc *a = laplacian2d(60);
  gdr_factor *f = NULL;
  ck_assert_int_eq(gdr_factor_create(a, NULL, &f, NULL), 0);
  int n = a->n, nrhs = 203;
  size_t sz = (size_t)n * (size_t)nrhs;
  double *b = malloc(sz * sizeof *b), *x1 = malloc(sz * sizeof *x1), *x2 = malloc(sz * sizeof *x2);
  for (size_t i = 0; i < sz; i++) {
    b[i] = urand() - 0.5;
  }
  ck_assert_int_eq(gdr_factor_solve(f, b, x1, nrhs), 0);
  for (int nt = 1; nt <= 3; nt++) {
    ck_assert_int_eq(gdr_factor_solve_threads(f, b, x2, nrhs, nt), 0);
    double m, d = max_diff(x1, x2, sz, &m);
    ck_assert_double_le(d, 1e-13 * m);
  }
  check_in_place(a, f, gdr_factor_solve_threads, b, x2, nrhs);
  gdr_factor_stats st;
  gdr_factor_get_stats(f, &st);
  ck_assert_int_eq(st.n_solve_rhs, 5 * (long)nrhs);
  free(b);
  free(x1);
  free(x2);
  gdr_factor_destroy(&f);
  gdr_csc_destroy(&a);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("solver");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, test_spd_against_lapack);
  tcase_add_test(tc, test_orderings);
  tcase_add_test(tc, test_block_ordering);
  tcase_add_test(tc, test_indefinite_arrow);
  tcase_add_test(tc, test_indefinite_middle);
  tcase_add_test(tc, test_singular_by_rounding);
  tcase_add_test(tc, test_nan_and_args);
  tcase_add_test(tc, test_update);
  tcase_add_test(tc, test_timing_laplacian);
  tcase_add_test(tc, test_solve_threads);
  tcase_add_test(tc, test_solve_sparse_rhs);
  tcase_add_test(tc, test_solve_split);
  suite_add_tcase(s, tc);
  Suite *all[] = {s, NULL};
  return tu_run_suites(all);
}

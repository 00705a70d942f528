/* test_sparse.c — triplet assembly, compression with duplicate summation, symv, pattern sums,
 * zero-free copies.
 * Dense references are built alongside; one timing test checks FE-size assembly speed. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "girder/error.h"
#include "girder/sparse.h"
#include "../testutil.h"

/* Small deterministic generator (LCG), so that test inputs are "high-entropy" yet repeatable. */
static unsigned long long rng_state = 88172645463325252ULL;
static double urand(void)
{
  rng_state = rng_state * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(rng_state >> 11) / 9007199254740992.0;
}

START_TEST(test_duplicates_and_fold)
{
  gdr_triplets *t = NULL;
  ck_assert_int_eq(gdr_triplets_create(3, 1, &t), 0);
  ck_assert_int_eq(gdr_triplets_add(t, 0, 0, 2.5), 0);
  ck_assert_int_eq(gdr_triplets_add(t, 2, 0, -1.25), 0); /* lower: folds to (0, 2) */
  ck_assert_int_eq(gdr_triplets_add(t, 0, 2, -0.75), 0);
  ck_assert_int_eq(gdr_triplets_add(t, 1, 1, 3.0), 0);
  ck_assert_int_eq(gdr_triplets_add(t, 0, 0, 0.125), 0);
  ck_assert_int_eq(gdr_triplets_add(t, 2, 2, 4.0), 0);
  ck_assert_int_eq(gdr_triplets_add(t, 1, 2, 0.0), 0); /* explicit zero kept in the pattern */
  gdr_csc *a = NULL;
  ck_assert_int_eq(gdr_csc_from_triplets(t, &a), 0);
  ck_assert_int_eq(a->n, 3);
  ck_assert_int_eq(a->symmetric_upper, 1);
  ck_assert_uint_eq(gdr_csc_nnz(a), 5);
  int cp[] = {0, 1, 2, 5};
  int ri[] = {0, 1, 0, 1, 2};
  double v[] = {2.625, 3.0, -2.0, 0.0, 4.0};
  for (int j = 0; j <= 3; j++) {
    ck_assert_int_eq(a->colptr[j], cp[j]);
  }
  for (int p = 0; p < 5; p++) {
    ck_assert_int_eq(a->rowidx[p], ri[p]);
    ck_assert_double_eq_tol(a->val[p], v[p], 1e-15);
  }
  ck_assert_double_eq(gdr_csc_diag(a, 0), 2.625);
  ck_assert_double_eq(gdr_csc_diag(a, 2), 4.0);
  ck_assert_double_eq(gdr_csc_diag(a, 7), 0.0);
  gdr_csc_destroy(&a);
  gdr_triplets_destroy(&t);
  ck_assert_ptr_null(t);
  gdr_triplets_destroy(NULL);
  gdr_csc_destroy(NULL);
}
END_TEST

START_TEST(test_random_against_dense)
{
  const int n = 37;
  const size_t nz = 2000;
  double *d = calloc((size_t)n * n, sizeof *d);
  gdr_triplets *t = NULL;
  ck_assert_int_eq(gdr_triplets_create(n, 4, &t), 0); /* forces growth */
  for (size_t k = 0; k < nz; k++) {
    int i = (int)(urand() * n), j = (int)(urand() * n);
    double x = urand() * 2.385 - 1.0;
    ck_assert_int_eq(gdr_triplets_add(t, i, j, x), 0);
    /* symmetric meaning: a (i, j) entry stands for both (i, j) and (j, i) */
    int r = i < j ? i : j, c = i < j ? j : i;
    d[(size_t)c * n + r] += x;
  }
  gdr_csc *a = NULL;
  ck_assert_int_eq(gdr_csc_from_triplets(t, &a), 0);
  /* every stored value equals the dense sum; rows strictly increasing in each column */
  size_t seen = 0;
  for (int j = 0; j < n; j++) {
    for (int p = a->colptr[j]; p < a->colptr[j + 1]; p++) {
      ck_assert_int_le(a->rowidx[p], j);
      if (p > a->colptr[j]) {
        ck_assert_int_lt(a->rowidx[p - 1], a->rowidx[p]);
      }
      ck_assert_double_eq_tol(a->val[p], d[(size_t)j * n + a->rowidx[p]], 1e-12);
      seen++;
    }
  }
  ck_assert_uint_eq(seen, gdr_csc_nnz(a));
  /* column-range passes of any width give the identical matrix (7: many passes and columns
   * longer than the bucket) */
  const size_t chunks[] = {1, 7, 64, 1999};
  for (int c = 0; c < 4; c++) {
    gdr_csc *b = NULL;
    ck_assert_int_eq(gdr_csc_from_triplets_chunked(t, chunks[c], &b), 0);
    ck_assert_uint_eq(gdr_csc_nnz(b), gdr_csc_nnz(a));
    for (int j = 0; j <= n; j++) {
      ck_assert_int_eq(b->colptr[j], a->colptr[j]);
    }
    for (size_t p = 0; p < gdr_csc_nnz(a); p++) {
      ck_assert_int_eq(b->rowidx[p], a->rowidx[p]);
      ck_assert(b->val[p] == a->val[p]);
    }
    gdr_csc_destroy(&b);
  }
  /* symv against the dense symmetric product */
  double x[37], y[37], yr[37];
  for (int i = 0; i < n; i++) {
    x[i] = urand() - 0.5;
  }
  gdr_csc_symv(a, x, y);
  for (int i = 0; i < n; i++) {
    double s = 0.0;
    for (int j = 0; j < n; j++) {
      int r = i < j ? i : j, c = i < j ? j : i;
      s += d[(size_t)c * n + r] * x[j];
    }
    yr[i] = s;
    ck_assert_double_eq_tol(y[i], yr[i], 1e-12);
  }
  gdr_csc_destroy(&a);
  gdr_triplets_destroy(&t);
  free(d);
}
END_TEST

START_TEST(test_errors)
{
  gdr_triplets *t = NULL;
  gdr_error_clear();
  ck_assert_int_eq(gdr_triplets_create(-1, 0, &t), GDR_ERR_ARG);
  ck_assert_ptr_null(t);
  ck_assert_int_eq(gdr_triplets_create(4, 0, &t), 0);
  ck_assert_int_eq(gdr_triplets_add(t, 4, 0, 1.0), GDR_ERR_ARG);
  ck_assert_int_eq(gdr_triplets_add(t, 0, -1, 1.0), GDR_ERR_ARG);
  ck_assert_uint_eq(t->nnz, 0);
  /* a corrupted list (written directly) is caught by the compression */
  ck_assert_int_eq(gdr_triplets_add(t, 1, 1, 1.0), 0);
  t->row[0] = 9;
  gdr_csc *a = NULL;
  ck_assert_int_eq(gdr_csc_from_triplets(t, &a), GDR_ERR_ARG);
  ck_assert_ptr_null(a);
  gdr_triplets_destroy(&t);
  gdr_csc *b = NULL;
  ck_assert_int_eq(gdr_csc_create(-3, 0, &b), GDR_ERR_ARG);
  gdr_error_clear();
}
END_TEST

static gdr_csc *make(int n, const int *ii, const int *jj, const double *vv, int m)
{
  gdr_triplets *t = NULL;
  gdr_csc *a = NULL;
  ck_assert_int_eq(gdr_triplets_create(n, (size_t)m, &t), 0);
  for (int k = 0; k < m; k++) {
    ck_assert_int_eq(gdr_triplets_add(t, ii[k], jj[k], vv[k]), 0);
  }
  ck_assert_int_eq(gdr_csc_from_triplets(t, &a), 0);
  gdr_triplets_destroy(&t);
  return a;
}

START_TEST(test_add)
{
  int ki[] = {0, 1, 2, 0}, kj[] = {0, 1, 2, 1};
  double kv[] = {4.0, 5.0, 6.0, -1.5};
  int mi[] = {0, 2, 1}, mj[] = {0, 2, 2};
  double mv[] = {0.5, 0.25, 0.125};
  gdr_csc *k = make(3, ki, kj, kv, 4), *m = make(3, mi, mj, mv, 3), *c = NULL;
  ck_assert_int_eq(gdr_csc_add(k, 1.0, m, -2.0, &c), 0);
  ck_assert_uint_eq(gdr_csc_nnz(c), 5); /* (0,0) (0,1) (1,1) (1,2) (2,2) */
  double x[3] = {0.3, -1.7, 2.385}, yk[3], ym[3], yc[3];
  gdr_csc_symv(k, x, yk);
  gdr_csc_symv(m, x, ym);
  gdr_csc_symv(c, x, yc);
  for (int i = 0; i < 3; i++) {
    ck_assert_double_eq_tol(yc[i], yk[i] - 2.0 * ym[i], 1e-14);
  }
  ck_assert_int_eq(gdr_csc_add_values(k, 0.0, m, 3.0, c), 0);
  gdr_csc_symv(c, x, yc);
  for (int i = 0; i < 3; i++) {
    ck_assert_double_eq_tol(yc[i], 3.0 * ym[i], 1e-14);
  }
  /* a sum whose pattern lacks an entry of a term is refused */
  ck_assert_int_eq(gdr_csc_add_values(k, 1.0, m, 1.0, k), GDR_ERR_ARG);
  gdr_error_clear();
  gdr_csc_destroy(&k);
  gdr_csc_destroy(&m);
  gdr_csc_destroy(&c);
}
END_TEST

/* symv on columns with and without a stored diagonal (the diagonal, when stored, is the last
 * entry of its column), an empty column, and the zero-free copy. */
START_TEST(test_symv_diagonal_and_nonzero_copy)
{
  /* upper pattern of a 5 x 5: column 0 (0,0); 1 empty; 2 (0,2) (2,2); 3 (1,3) (2,3) without
   * diagonal; 4 (0,4) (3,4) (4,4); explicit zeros at (2,2) and (1,3) */
  int ii[] = {0, 0, 2, 1, 2, 0, 3, 4};
  int jj[] = {0, 2, 2, 3, 3, 4, 4, 4};
  double vv[] = {2.0, -0.5, 0.0, 0.0, 1.25, 0.75, -2.0, 3.5};
  gdr_csc *a = make(5, ii, jj, vv, 8), *z = NULL;
  ck_assert_uint_eq(gdr_csc_nnz(a), 8);
  double dense[5][5] = {{0}};
  for (int k = 0; k < 8; k++) {
    dense[ii[k]][jj[k]] = vv[k];
    dense[jj[k]][ii[k]] = vv[k];
  }
  double x[5] = {0.3, -1.1, 2.0, 0.7, -0.45}, y[5], yz[5];
  gdr_csc_symv(a, x, y);
  for (int i = 0; i < 5; i++) {
    double s = 0.0;
    for (int j = 0; j < 5; j++) {
      s += dense[i][j] * x[j];
    }
    ck_assert_double_eq_tol(y[i], s, 1e-14);
  }
  ck_assert_int_eq(gdr_csc_copy_nonzero(a, &z), 0);
  ck_assert_uint_eq(gdr_csc_nnz(z), 6);
  ck_assert_int_eq(z->symmetric_upper, 1);
  int cp[] = {0, 1, 1, 2, 3, 6};
  int ri[] = {0, 0, 2, 0, 3, 4};
  for (int j = 0; j <= 5; j++) {
    ck_assert_int_eq(z->colptr[j], cp[j]);
  }
  for (int p = 0; p < 6; p++) {
    ck_assert_int_eq(z->rowidx[p], ri[p]);
    ck_assert(z->val[p] != 0.0);
  }
  /* dropping zeros changes no product */
  gdr_csc_symv(z, x, yz);
  for (int i = 0; i < 5; i++) {
    ck_assert(yz[i] == y[i]);
  }
  gdr_csc_destroy(&z);
  /* an all-zero matrix keeps its order and no entries */
  for (size_t p = 0; p < gdr_csc_nnz(a); p++) {
    a->val[p] = 0.0;
  }
  ck_assert_int_eq(gdr_csc_copy_nonzero(a, &z), 0);
  ck_assert_int_eq(z->n, 5);
  ck_assert_uint_eq(gdr_csc_nnz(z), 0);
  gdr_csc_symv(z, x, yz);
  for (int i = 0; i < 5; i++) {
    ck_assert(yz[i] == 0.0);
  }
  gdr_csc_destroy(&z);
  gdr_csc_destroy(&a);
  gdr_error_clear();
  ck_assert_int_eq(gdr_csc_copy_nonzero(NULL, &z), GDR_ERR_ARG);
  ck_assert_ptr_null(z);
  gdr_error_clear();
}
END_TEST

static double wall(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Assembly at FE scale: 6-DOF shell nodes on a grid, 4-node elements, 24x24 element blocks,
 * ~100k equations and ~8e6 triplets (each element contributes its full 24x24 block). */
START_TEST(test_assembly_speed)
{
  const int nx = 130, ny = 128; /* 16,770 nodes, 100,620 equations, 16,383 elements */
  const int n = nx * ny * 6;
  const size_t ntrip = (size_t)(nx - 1) * (ny - 1) * 576;
  gdr_triplets *t = NULL;
  ck_assert_int_eq(gdr_triplets_create(n, ntrip, &t), 0);
  for (int ey = 0; ey < ny - 1; ey++) {
    for (int ex = 0; ex < nx - 1; ex++) {
      int nodes[4] = {ey * nx + ex, ey * nx + ex + 1, (ey + 1) * nx + ex + 1, (ey + 1) * nx + ex};
      for (int a = 0; a < 24; a++) {
        for (int b = 0; b < 24; b++) {
          int i = nodes[a / 6] * 6 + a % 6, j = nodes[b / 6] * 6 + b % 6;
          t->row[t->nnz] = i;
          t->col[t->nnz] = j;
          t->val[t->nnz] = (a == b) ? 4.0 : -0.01;
          t->nnz++;
        }
      }
    }
  }
  /* The first compression in a process pays for fresh pages (very slow page faults on some
   * virtual machines); the second one measures the algorithm. */
  gdr_csc *a = NULL;
  double t0 = wall();
  ck_assert_int_eq(gdr_csc_from_triplets(t, &a), 0);
  double dt_cold = wall() - t0;
  gdr_csc_destroy(&a);
  t0 = wall();
  ck_assert_int_eq(gdr_csc_from_triplets(t, &a), 0);
  double dt = wall() - t0;
  fprintf(stderr, "assembly: n = %d, %zu triplets -> %zu entries in %.3f s (first call %.3f s)\n",
          n, t->nnz, gdr_csc_nnz(a), dt, dt_cold);
  ck_assert_int_eq(a->n, n);
  /* interior node couples to its 9 neighbours: 54 DOF per column in full, ~half stored */
  ck_assert_uint_gt(gdr_csc_nnz(a), (size_t)n * 20);
  /* catches algorithmic regressions only: sanitizer builds, and meson test (MALLOC_PERTURB_
   * touches every allocated page), run ~15x slower than the 0.06 s of a release build */
  ck_assert_double_lt(dt, 5.0);
  gdr_csc_destroy(&a);
  gdr_triplets_destroy(&t);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("sparse");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_duplicates_and_fold);
  tcase_add_test(tc, test_random_against_dense);
  tcase_add_test(tc, test_errors);
  tcase_add_test(tc, test_add);
  tcase_add_test(tc, test_symv_diagonal_and_nonzero_copy);
  tcase_add_test(tc, test_assembly_speed);
  suite_add_tcase(s, tc);
  Suite *all[] = {s, NULL};
  return tu_run_suites(all);
}

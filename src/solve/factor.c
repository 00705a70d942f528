/* factor.c — sparse Cholesky A = L L^T through CHOLMOD's supernodal SuiteSparse_long interface,
 * with singularity detection by CHOLMOD's not-positive-definite flag and by pivot ratios.
 * Follows the CHOLMOD 3.0 user guide (Davis et al., ACM TOMS 35(3), 2008; cholmod_core.h). */
#include "girder/factor.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <stdatomic.h>
#include <string.h>

#include <cblas.h>
#include <suitesparse/cholmod.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "girder/error.h"
#include "girder/memory.h"
#include "girder/threads.h"
#include "girder/timing.h"
#include "supersolve.h"

/* Default pivot-ratio threshold. A mechanism (rigid-body motion, unrestrained DOF) leaves a pivot
 * that is pure rounding residue: d_j / A_jj ~ 1e-13 .. 1e-16 in double precision. A legitimate
 * but ill-conditioned shell model (thickness/span ~ 1e-3, bending/membrane stiffness ratio
 * (t/L)^2 ~ 1e-6, plus mesh-size effects) stays above ~1e-8. 1e-10 sits three decades above the
 * rounding floor and two below the worst genuine case. */
#define GDR_PIVOT_TOL_DEFAULT 1e-10

/* Threads, as measured on this 2-core Debian 12 machine (CHOLMOD 3.0.14, pthread OpenBLAS 0.3.21,
 * 400x400 Laplacian, /proc/self/status thread counts):
 * - The BLAS (dpotrf/dsyrk/dgemm/dtrsm inside supernodes) does nearly all the work; its threads
 *   follow openblas_set_num_threads(), which opts->nthreads sets (process-wide). OpenBLAS starts
 *   its helper thread at load time (2 threads before any factorisation).
 * - CHOLMOD 3.0.14 has no Common->nthreads_max (that arrived in CHOLMOD 4); its OpenMP loops carry
 *   a compiled-in num_threads(4) clause: the process grows to 5 threads whatever OMP_NUM_THREADS
 *   or omp_set_num_threads() say. OMP_THREAD_LIMIT=1 caps the team, and so does
 *   omp_set_dynamic(1) (libgomp then sizes teams by idle cores): with either the process stays
 *   at 2 threads. opts->nthreads > 0 therefore also sizes CHOLMOD's teams (gdr_factor_set_threads).
 *   Those loops only scatter A into supernodes. What costs is the spinning: an idle OpenMP team
 *   waits at its barrier, and an OpenBLAS helper thread woken by an earlier BLAS call yields in a
 *   loop, each for ~0.1 s of processor time after its last work. On this VM's two cores that
 *   slowed the reference run (girder run input/box40.inp: ~2.0 s without a thread limit,
 *   ~1.5 s with OMP_THREAD_LIMIT=1), hence one thread and no OpenMP team by default, set before
 *   the first BLAS call. */
extern void openblas_set_num_threads(int num_threads);

void gdr_factor_set_threads(int nthreads)
{
  if (nthreads < 1) {
    return;
  }
  openblas_set_num_threads(nthreads);
#ifdef _OPENMP
  if (nthreads == 1) {
    /* no active parallel region at all: CHOLMOD's num_threads(4) loops run on the calling
     * thread, and no team is left spinning at its barrier afterwards */
    omp_set_max_active_levels(0);
  } else {
    omp_set_max_active_levels(1);
    omp_set_dynamic(1);
  }
#endif
}

/* The CHOLMOD common block and solve workspace of one thread of gdr_factor_solve_chunked, kept
 * between calls: the eigen solver solves a block every few milliseconds, and a workspace made
 * afresh each time is first-touched afresh each time. */
typedef struct solve_slot {
  int started;
  cholmod_common c;
  cholmod_dense *y, *e;
  double *p, *w; /* sparse right-hand sides: P b (n x chunk), L21 X1 (maxesize x chunk) */
  size_t np, nw;
} solve_slot;

struct gdr_factor_work {
  cholmod_common c;
  cholmod_dense *y; /* solve workspace kept between calls */
  cholmod_dense *e;
  double t_solve;
  long n_solve_rhs;
  solve_slot slot[GDR_THREADS_MAX]; /* per thread of gdr_factor_solve_chunked */
  gdr_ss_plan *plan; /* gdr_factor_solve_split's tree split, made at its first call */
  double *pb;        /* its permuted block (n x npb / n) */
  size_t npb;
};

struct gdr_factor {
  int n;
  gdr_factor_opts opts;
  struct gdr_factor_work *w; /* mutable state behind a const factor (workspace, statistics) */
  cholmod_factor *L;
  SuiteSparse_long *ap; /* A's pattern in CHOLMOD's integer type during a factorisation */
  SuiteSparse_long *ai;  /* NULL outside a factorisation (pattern_copy) */
  uint64_t phash;        /* pattern_hash of the analysed matrix */
  size_t nnz_a;
  double *adiag; /* diag of the last factorised A, original order */
  int ok;        /* last numeric factorisation succeeded */
  double fl, lnz, t_analyse, t_factor;
  double min_ratio;
  int min_eq;
  int n_factor;
  int block_method; /* CHOLMOD ordering chosen on the block graph, -1 if none */
};

/* CHOLMOD reports errors through a callback without user data; keep the last message here. */
static _Thread_local char cholmod_msg[256];

static void on_cholmod_error(int status, const char *file, int line, const char *message)
{
  (void)file;
  (void)line;
  if (status < 0) {
    snprintf(cholmod_msg, sizeof cholmod_msg, "%s", message ? message : "");
  }
}

static int cholmod_to_gdr(int status)
{
  switch (status) {
  case CHOLMOD_OUT_OF_MEMORY:
    return GDR_ERR_NOMEM;
  case CHOLMOD_TOO_LARGE:
  case CHOLMOD_NOT_INSTALLED:
  case CHOLMOD_GPU_PROBLEM:
    return GDR_ERR_UNSUPPORTED;
  default:
    return GDR_ERR_ARG;
  }
}

static int check_cholmod(const cholmod_common *c, const char *what)
{
  GDR_CHECK(c->status >= 0, cholmod_to_gdr(c->status), "CHOLMOD %s failed (status %d): %s", what,
            c->status, cholmod_msg[0] ? cholmod_msg : "no message");
  return 0;
}

static const char *ordering_name(int ord)
{
  switch (ord) {
  case CHOLMOD_NATURAL:
    return "natural";
  case CHOLMOD_GIVEN:
    return "given";
  case CHOLMOD_AMD:
    return "AMD";
  case CHOLMOD_METIS:
    return "METIS";
  case CHOLMOD_NESDIS:
    return "NESDIS";
  case CHOLMOD_COLAMD:
    return "COLAMD";
  case CHOLMOD_POSTORDERED:
    return "natural (postordered)";
  default:
    return "unknown";
  }
}

gdr_factor_opts gdr_factor_opts_default(void)
{
  gdr_factor_opts o;
  memset(&o, 0, sizeof o);
  o.ordering = GDR_ORDER_AUTO;
  o.pivot_tol = GDR_PIVOT_TOL_DEFAULT;
  o.nthreads = 0;
  return o;
}

/* Validate A and collect its diagonal; NaN/Inf anywhere is reported with its position. */
static int scan_matrix(const gdr_csc *a, double *diag)
{
  for (int j = 0; j < a->n; j++) {
    diag[j] = 0.0;
    for (int p = a->colptr[j]; p < a->colptr[j + 1]; p++) {
      int i = a->rowidx[p];
      GDR_CHECK(i >= 0 && i <= j, GDR_ERR_ARG,
                "matrix entry (%d, %d) is not in the upper triangle", i, j);
      GDR_CHECK(isfinite(a->val[p]), GDR_ERR_NUMERIC,
                "matrix entry (%d, %d) is %g (equation %d)", i, j, a->val[p], j);
      if (i == j) {
        diag[j] = a->val[p];
      }
    }
  }
  return 0;
}

/* FNV-1a over the order, column pointers and row indices: the fingerprint of the analysed
 * pattern that a refactorisation is checked against, so that it never runs on a foreign
 * symbolic factor (a copy kept for the comparison cost 8 bytes an entry: 0.4 GB at box40 x8). */
static uint64_t pattern_hash(const gdr_csc *a)
{
  uint64_t h = 0xcbf29ce484222325ULL;
  const uint64_t prime = 0x100000001b3ULL;
  h = (h ^ (uint64_t)(uint32_t)a->n) * prime;
  for (int j = 0; j <= a->n; j++) {
    h = (h ^ (uint64_t)(uint32_t)a->colptr[j]) * prime;
  }
  for (int p = 0; p < a->colptr[a->n]; p++) {
    h = (h ^ (uint64_t)(uint32_t)a->rowidx[p]) * prime;
  }
  return h;
}

static int same_pattern(const gdr_factor *f, const gdr_csc *a)
{
  return a->n == f->n && (size_t)a->colptr[a->n] == f->nnz_a && pattern_hash(a) == f->phash;
}

/* a's pattern in CHOLMOD's integer type, for the analysis and a numeric factorisation; it is
 * dropped after each (pattern_drop) and made again for a refactorisation. */
static int pattern_copy(gdr_factor *f, const gdr_csc *a)
{
  f->ap = gdr_mem_alloc(((size_t)a->n + 1) * sizeof *f->ap);
  f->ai = gdr_mem_alloc((f->nnz_a + 1) * sizeof *f->ai); /* huge pages if large */
  GDR_CHECK(f->ap && f->ai, GDR_ERR_NOMEM, "out of memory for the pattern of %zu entries",
            f->nnz_a);
  for (int j = 0; j <= a->n; j++) {
    f->ap[j] = a->colptr[j];
  }
  for (size_t p = 0; p < f->nnz_a; p++) {
    f->ai[p] = a->rowidx[p];
  }
  return 0;
}

static void pattern_drop(gdr_factor *f)
{
  free(f->ap);
  free(f->ai);
  f->ap = NULL;
  f->ai = NULL;
}

static void wrap_matrix(const gdr_factor *f, const gdr_csc *a, cholmod_sparse *A)
{
  memset(A, 0, sizeof *A);
  A->nrow = (size_t)f->n;
  A->ncol = (size_t)f->n;
  A->nzmax = f->nnz_a;
  A->p = f->ap;
  A->i = f->ai;
  A->x = a->val; /* read only: CHOLMOD's analyse/factorise do not modify A */
  A->stype = 1;  /* upper triangle stored */
  A->itype = CHOLMOD_LONG;
  A->xtype = CHOLMOD_REAL;
  A->dtype = CHOLMOD_DOUBLE;
  A->sorted = 1;
  A->packed = 1;
}

/* L_jj for the factor in either layout (supernodal is the norm; simplicial for robustness). */
static void factor_diag(const cholmod_factor *L, double *ldiag)
{
  const double *x = L->x;
  if (L->is_super) {
    const SuiteSparse_long *super = L->super, *pi = L->pi, *px = L->px;
    for (size_t s = 0; s < L->nsuper; s++) {
      SuiteSparse_long k1 = super[s], k2 = super[s + 1];
      SuiteSparse_long nsrow = pi[s + 1] - pi[s];
      for (SuiteSparse_long k = k1; k < k2; k++) {
        ldiag[k] = x[px[s] + (k - k1) * nsrow + (k - k1)];
      }
    }
  } else {
    const SuiteSparse_long *lp = L->p;
    for (size_t k = 0; k < L->n; k++) {
      ldiag[k] = x[lp[k]];
    }
  }
}

/* Numeric factorisation of A on f's symbolic factor, then the two singularity tests. */
static int numeric_factor(gdr_factor *f, const gdr_csc *a, int *bad_eq)
{
  cholmod_common *c = &f->w->c;
  cholmod_sparse A;
  f->ok = 0;
  GDR_CALL(scan_matrix(a, f->adiag));
  wrap_matrix(f, a, &A);
  if (f->opts.nthreads > 0) {
    gdr_factor_set_threads(f->opts.nthreads);
  }
  cholmod_msg[0] = '\0';
  double t0 = gdr_timing_now();
  cholmod_l_factorize(&A, f->L, c);
  f->t_factor = gdr_timing_now() - t0;
  f->n_factor++;
  GDR_CALL(check_cholmod(c, "factorisation"));
  const SuiteSparse_long *perm = f->L->Perm;
  if (c->status == CHOLMOD_NOT_POSDEF) {
    size_t k = f->L->minor;
    int eq = (k < (size_t)f->n) ? (int)(perm ? perm[k] : (SuiteSparse_long)k) : -1;
    if (bad_eq) {
      *bad_eq = eq;
    }
    f->min_ratio = 0.0;
    f->min_eq = eq;
    GDR_CHECK(0, GDR_ERR_SINGULAR,
              "matrix not positive definite: pivot %zu of %d (equation %d) is not positive", k + 1,
              f->n, eq);
  }

  /* Pivot ratios in elimination order: d_k = L_kk^2 against the untouched A_kk of the same
   * (permuted) equation; the first one under the tolerance is the one reported. */
  double *ldiag = malloc(((size_t)f->n + 1) * sizeof *ldiag);
  GDR_CHECK(ldiag, GDR_ERR_NOMEM, "out of memory for the pivot check");
  factor_diag(f->L, ldiag);
  double rmin = INFINITY, rbad = 0.0;
  int kmin = -1, kbad = -1;
  for (int k = 0; k < f->n; k++) {
    int eq = perm ? (int)perm[k] : k;
    double r = ldiag[k] * ldiag[k] / f->adiag[eq];
    if (r < rmin) {
      rmin = r;
      kmin = k;
    }
    if (kbad < 0 && r < f->opts.pivot_tol) {
      kbad = k;
      rbad = r;
    }
  }
  free(ldiag);
  f->min_ratio = rmin;
  f->min_eq = perm ? (int)perm[kmin] : kmin;
  int eq_bad = kbad < 0 ? -1 : perm ? (int)perm[kbad] : kbad;
  if (kbad >= 0 && bad_eq) {
    *bad_eq = eq_bad;
  }
  GDR_CHECK(kbad < 0, GDR_ERR_SINGULAR,
            "matrix numerically singular at equation %d: pivot ratio d/A_jj = %.3g < %g (pivot "
            "%d of %d in elimination order)",
            eq_bad, rbad, f->opts.pivot_tol, kbad + 1, f->n);
  f->ok = 1;
  return 0;
}

/* One pass over the block graph of a (upper pattern: for block column J, the blocks I <= J
 * coupled to it): counts its entries, and with gp, gi fills them too. first[J]: J's first
 * equation; mark: ng entries of workspace. */
static size_t block_graph_pass(const gdr_csc *a, const gdr_factor_opts *o,
                               const SuiteSparse_long *first, SuiteSparse_long *mark,
                               SuiteSparse_long *gp, SuiteSparse_long *gi)
{
  const int n = a->n, ng = o->ngroups;
  size_t cnt = 0;
  for (int g = 0; g < ng; g++) {
    mark[g] = -1;
  }
  for (int J = 0; J < ng; J++) {
    if (gp) {
      gp[J] = (SuiteSparse_long)cnt;
    }
    for (int j = (int)first[J]; j >= 0 && j < n && o->group[j] == J; j++) {
      for (int p = a->colptr[j]; p < a->colptr[j + 1]; p++) {
        int gI = o->group[a->rowidx[p]];
        if (gI <= J && mark[gI] != J) {
          mark[gI] = J;
          if (gi) {
            gi[cnt] = gI;
          }
          cnt++;
        }
      }
    }
  }
  if (gp) {
    gp[ng] = (SuiteSparse_long)cnt;
  }
  return cnt;
}

/* The fill-reducing permutation of the block graph (gp, gi) with the requested ordering, as a
 * simplicial analysis. [out] *Lg, freed by the caller (cholmod_l_free_factor). */
static int analyse_block_graph(cholmod_common *c, int ng, SuiteSparse_long *gp,
                               SuiteSparse_long *gi, cholmod_factor **Lg)
{
  cholmod_sparse G;
  memset(&G, 0, sizeof G);
  G.nrow = (size_t)ng;
  G.ncol = (size_t)ng;
  G.nzmax = (size_t)gp[ng];
  G.p = gp;
  G.i = gi;
  G.stype = 1;
  G.itype = CHOLMOD_LONG;
  G.xtype = CHOLMOD_PATTERN;
  G.dtype = CHOLMOD_DOUBLE;
  G.sorted = 0;
  G.packed = 1;
  int save_super = c->supernodal;
  c->supernodal = CHOLMOD_SIMPLICIAL;
  *Lg = cholmod_l_analyze(&G, c);
  c->supernodal = save_super;
  if (!*Lg) {
    GDR_CALL(check_cholmod(c, "block ordering"));
    GDR_CHECK(0, GDR_ERR_NOMEM, "CHOLMOD block ordering failed");
  }
  return 0;
}

/* Fill-reducing permutation of A computed on its block graph (opts->group): the block graph is
 * analysed with the requested ordering, and each block's equations follow it in their own
 * order. perm: n entries (CHOLMOD's integer type). */
static int block_ordering(const gdr_csc *a, const gdr_factor_opts *o, cholmod_common *c,
                          SuiteSparse_long *perm, int *method)
{
  int n = a->n, ng = o->ngroups;
  for (int j = 0; j < n; j++) {
    GDR_CHECK(o->group[j] >= 0 && o->group[j] < ng && (j == 0 || o->group[j] >= o->group[j - 1]),
              GDR_ERR_ARG, "equation groups must be non-decreasing block ids in [0, %d)", ng);
  }
  SuiteSparse_long *gp = calloc((size_t)ng + 1, sizeof *gp);
  SuiteSparse_long *mark = malloc(((size_t)ng + 1) * sizeof *mark);
  SuiteSparse_long *first = malloc(((size_t)ng + 1) * sizeof *first);
  SuiteSparse_long *gi = NULL;
  cholmod_factor *Lg = NULL;
  int rc = 0;
  GDR_CHECK_GOTO(rc, done, gp && mark && first, GDR_ERR_NOMEM, "out of memory for ordering");
  for (int g = 0; g <= ng; g++) {
    mark[g] = -1;
    first[g] = -1;
  }
  for (int j = n - 1; j >= 0; j--) {
    first[o->group[j]] = j;
  }
  /* two passes: count, then fill */
  size_t cnt = block_graph_pass(a, o, first, mark, NULL, NULL);
  gi = malloc((cnt + 1) * sizeof *gi);
  GDR_CHECK_GOTO(rc, done, gi, GDR_ERR_NOMEM, "out of memory for ordering");
  block_graph_pass(a, o, first, mark, gp, gi);
  GDR_CALL_GOTO(rc, done, analyse_block_graph(c, ng, gp, gi, &Lg));
  const SuiteSparse_long *Pg = Lg->Perm;
  *method = Lg->ordering;
  SuiteSparse_long k = 0;
  for (int q = 0; q < ng; q++) {
    int J = (int)Pg[q];
    for (int j = (int)first[J]; j >= 0 && j < n && o->group[j] == J; j++) {
      perm[k++] = j;
    }
  }
  cholmod_l_free_factor(&Lg, c);
  GDR_CHECK_GOTO(rc, done, k == n, GDR_ERR_ARG, "equation groups do not cover the matrix");
done:
  free(gp);
  free(gi);
  free(mark);
  free(first);
  return rc;
}

/* A factor for a's order and pattern (in CHOLMOD's integer type until the factorisation),
 * nothing analysed yet. */
static int factor_alloc(const gdr_csc *a, const gdr_factor_opts *o, gdr_factor **out)
{
  gdr_factor *f = calloc(1, sizeof *f);
  GDR_CHECK(f, GDR_ERR_NOMEM, "out of memory for factor");
  f->n = a->n;
  f->opts = *o;
  f->nnz_a = (size_t)a->colptr[a->n];
  f->phash = pattern_hash(a);
  f->min_eq = -1;
  f->w = calloc(1, sizeof *f->w);
  f->adiag = malloc(((size_t)a->n + 1) * sizeof *f->adiag);
  int rc = f->w && f->adiag ? pattern_copy(f, a) : GDR_ERR_NOMEM;
  if (rc < 0) {
    free(f->w);
    f->w = NULL;
    gdr_factor_destroy(&f);
    GDR_CHECK(0, GDR_ERR_NOMEM, "out of memory for factor of order %d", a->n);
  }
  *out = f;
  return 0;
}

/* CHOLMOD's common block for a supernodal factor with the requested ordering. */
static void start_cholmod(cholmod_common *c, int ordering)
{
  /* CHOLMOD's large workspaces and the factor itself on huge pages (memory.h) */
  SuiteSparse_config.malloc_func = gdr_mem_alloc;
  SuiteSparse_config.calloc_func = gdr_mem_calloc;
  SuiteSparse_config.realloc_func = gdr_mem_realloc;
  SuiteSparse_config.free_func = free;
  cholmod_l_start(c);
  c->print = 0;
  c->error_handler = on_cholmod_error;
  c->supernodal = CHOLMOD_SUPERNODAL;
  c->quick_return_if_not_posdef = 1; /* stop at the first failing column: L->minor is exact */
  switch (ordering) {
  case GDR_ORDER_AMD:
    c->nmethods = 1;
    c->method[0].ordering = CHOLMOD_AMD;
    break;
  case GDR_ORDER_METIS:
    c->nmethods = 1;
    c->method[0].ordering = CHOLMOD_METIS;
    break;
  case GDR_ORDER_NESDIS:
    c->nmethods = 1;
    c->method[0].ordering = CHOLMOD_NESDIS;
    break;
  default:
    c->nmethods = 0; /* CHOLMOD's default: AMD, then METIS if AMD's fill is poor */
    break;
  }
  c->postorder = 1;
}

/* Analysis with the permutation of the block graph (opts->group), expanded to equations. */
static int analyse_blocks(gdr_factor *f, const gdr_csc *a, cholmod_sparse *A, cholmod_common *c)
{
  SuiteSparse_long *perm = malloc(((size_t)a->n + 1) * sizeof *perm);
  GDR_CHECK(perm, GDR_ERR_NOMEM, "out of memory for ordering");
  int used = -1;
  int rc = block_ordering(a, &f->opts, c, perm, &used);
  if (rc == 0) {
    int save_n = c->nmethods;
    struct cholmod_method_struct save_m = c->method[0];
    c->nmethods = 1;
    c->method[0].ordering = CHOLMOD_GIVEN;
    f->L = cholmod_l_analyze_p(A, perm, NULL, 0, c);
    c->nmethods = save_n;
    c->method[0] = save_m;
    f->block_method = used;
  }
  free(perm);
  GDR_CALL(rc);
  return 0;
}

/* Symbolic analysis of a (after its entries are checked, so that a bad entry is reported
 * before any work is done): fill-reducing ordering, supernodes, the flop and fill counts. */
static int analyse(gdr_factor *f, const gdr_csc *a)
{
  cholmod_common *c = &f->w->c;
  GDR_CALL(scan_matrix(a, f->adiag));
  cholmod_sparse A;
  wrap_matrix(f, a, &A);
  cholmod_msg[0] = '\0';
  double t0 = gdr_timing_now();
  long fail0 = gdr_mem_failures();
  if (f->opts.group) {
    GDR_CALL(analyse_blocks(f, a, &A, c));
  } else {
    f->L = cholmod_l_analyze(&A, c);
    f->block_method = -1;
  }
  f->t_analyse = gdr_timing_now() - t0;
  /* CHOLMOD tries its orderings in turn and keeps the best that fitted: one that ran out of
   * memory would make the factor (and the last digits of every result) depend on memory */
  GDR_CHECK(gdr_mem_failures() == fail0, GDR_ERR_NOMEM,
            "out of memory in CHOLMOD's analysis (%d equations)", a->n);
  if (!f->L) {
    GDR_CALL(check_cholmod(c, "analysis"));
    GDR_CHECK(0, GDR_ERR_NOMEM, "CHOLMOD analysis returned no factor");
  }
  f->fl = c->fl;
  f->lnz = c->lnz;
  return 0;
}

int gdr_factor_create(const gdr_csc *a, const gdr_factor_opts *opts, gdr_factor **out, int *bad_eq)
{
  *out = NULL;
  if (bad_eq) {
    *bad_eq = -1;
  }
  GDR_CHECK(a && a->colptr && a->n > 0, GDR_ERR_ARG, "empty or NULL matrix");
  GDR_CHECK(a->symmetric_upper, GDR_ERR_ARG, "Cholesky needs an upper-symmetric CSC matrix");
  gdr_factor_opts o = opts ? *opts : gdr_factor_opts_default();
  GDR_CHECK(o.ordering >= GDR_ORDER_AUTO && o.ordering <= GDR_ORDER_NESDIS, GDR_ERR_ARG,
            "unknown ordering %d", o.ordering);
  GDR_CHECK(o.pivot_tol >= 0.0 && o.pivot_tol < 1.0, GDR_ERR_ARG,
            "pivot tolerance %g outside [0, 1)", o.pivot_tol);

  int rc = 0;
  gdr_factor *f = NULL;
  GDR_CALL(factor_alloc(a, &o, &f));
  start_cholmod(&f->w->c, o.ordering);
  GDR_CALL_GOTO(rc, fail, analyse(f, a));
  GDR_CALL_GOTO(rc, fail, numeric_factor(f, a, bad_eq));
  pattern_drop(f);
  *out = f;
  return 0;

fail:
  gdr_factor_destroy(&f);
  return rc;
}

int gdr_factor_analyse(const gdr_csc *a, const gdr_factor_opts *opts, gdr_factor_stats *stats)
{
  memset(stats, 0, sizeof *stats);
  GDR_CHECK(a && a->colptr && a->n > 0, GDR_ERR_ARG, "empty or NULL matrix");
  GDR_CHECK(a->symmetric_upper, GDR_ERR_ARG, "Cholesky needs an upper-symmetric CSC matrix");
  gdr_factor_opts o = opts ? *opts : gdr_factor_opts_default();
  gdr_factor *f = NULL;
  GDR_CALL(factor_alloc(a, &o, &f));
  start_cholmod(&f->w->c, o.ordering);
  int rc = analyse(f, a);
  if (rc == 0) {
    gdr_factor_get_stats(f, stats);
  }
  gdr_factor_destroy(&f);
  GDR_CALL(rc);
  return 0;
}

int gdr_factor_update(gdr_factor *f, const gdr_csc *a, int *bad_eq)
{
  if (bad_eq) {
    *bad_eq = -1;
  }
  GDR_CHECK(f && a, GDR_ERR_ARG, "NULL factor or matrix");
  GDR_CHECK(same_pattern(f, a), GDR_ERR_ARG,
            "refactorisation needs the pattern of the analysed matrix (order %d, %zu entries)",
            f->n, f->nnz_a);
  f->ok = 0;
  GDR_CALL(pattern_copy(f, a));
  int rc = numeric_factor(f, a, bad_eq);
  pattern_drop(f);
  GDR_CALL(rc);
  return 0;
}

/* B and X wrap the caller's arrays (n x nrhs): X has exactly the shape CHOLMOD wants, so
 * cholmod_ensure_dense keeps it and the solution lands in x without a copy. The supernodal solve
 * reads all of B into its workspace before writing X, so x may alias b. */
static void wrap_dense(const double *b, double *x, size_t n, int nrhs, cholmod_dense *B,
                       cholmod_dense *X)
{
  memset(B, 0, sizeof *B);
  B->nrow = n;
  B->ncol = (size_t)nrhs;
  B->nzmax = n * (size_t)nrhs;
  B->d = n;
  B->x = (double *)b; /* read only */
  B->xtype = CHOLMOD_REAL;
  B->dtype = CHOLMOD_DOUBLE;
  *X = *B;
  X->x = x;
}

/* The workspace cholmod_l_solve2 takes, made here and checked: CHOLMOD 3.0.14 uses a failed
 * workspace allocation inside the solve (a crash when memory runs out). With the sizes it asks
 * for (supernodal: Y n x nrhs, E nrhs x maxesize; simplicial: Y max(4, nrhs) x n) it finds them
 * in place and allocates nothing. */
static int ensure_solve_work(cholmod_factor *L, size_t n, int nrhs, cholmod_dense **Y,
                             cholmod_dense **E, cholmod_common *c)
{
  size_t nr = (size_t)nrhs;
  if (L->is_super) {
    cholmod_l_ensure_dense(Y, n, nr, n, CHOLMOD_REAL, c);
    if (c->status >= CHOLMOD_OK) {
      cholmod_l_ensure_dense(E, nr, L->maxesize, nr, CHOLMOD_REAL, c);
    }
  } else {
    size_t m = nr > 4 ? nr : 4;
    cholmod_l_ensure_dense(Y, m, n, m, CHOLMOD_REAL, c);
  }
  GDR_CHECK(c->status >= CHOLMOD_OK, GDR_ERR_NOMEM,
            "out of memory for the solve workspace (%zu equations, %d right-hand sides)", n,
            nrhs);
  return 0;
}

int gdr_factor_solve(const gdr_factor *f, const double *b, double *x, int nrhs)
{
  GDR_CHECK(f && b && x, GDR_ERR_ARG, "NULL factor or vector");
  GDR_CHECK(f->ok, GDR_ERR_ARG, "solve with a factor whose last factorisation failed");
  GDR_CHECK(nrhs >= 1, GDR_ERR_ARG, "nrhs must be >= 1, got %d", nrhs);
  struct gdr_factor_work *w = f->w;
  cholmod_common *c = &w->c;
  size_t n = (size_t)f->n;
  cholmod_dense B, X;
  wrap_dense(b, x, n, nrhs, &B, &X);
  cholmod_dense *xp = &X;
  cholmod_msg[0] = '\0';
  GDR_CALL(ensure_solve_work(f->L, n, nrhs, &w->y, &w->e, c));
  double t0 = gdr_timing_now();
  int ok = cholmod_l_solve2(CHOLMOD_A, f->L, &B, NULL, &xp, NULL, &w->y, &w->e, c);
  w->t_solve += gdr_timing_now() - t0;
  w->n_solve_rhs += nrhs;
  GDR_CALL(check_cholmod(c, "solve"));
  GDR_CHECK(ok && xp == &X, GDR_ERR_NUMERIC, "CHOLMOD solve did not complete");
  return 0;
}

/* The arrays of a supernodal L L' factor, for supersolve.c */
static void ss_view(const cholmod_factor *L, gdr_ss_factor *v)
{
  *v = (gdr_ss_factor){L->n,           L->nsuper, L->maxesize, L->super, L->pi, L->px,
                       L->s,           L->x};
}

/* p = P b (column c of p, row k: b's row perm[k]) and x = P' p, for nc columns of n rows */
static void permute_in(const SuiteSparse_long *perm, size_t n, int nc, const double *b, double *p)
{
  for (int c = 0; c < nc; c++) {
    const double *bc = b + (size_t)c * n;
    double *pc = p + (size_t)c * n;
    for (size_t k = 0; k < n; k++) {
      pc[k] = bc[perm ? (size_t)perm[k] : k];
    }
  }
}

static void permute_out(const SuiteSparse_long *perm, size_t n, int nc, const double *p, double *x)
{
  for (int c = 0; c < nc; c++) {
    const double *pc = p + (size_t)c * n;
    double *xc = x + (size_t)c * n;
    for (size_t k = 0; k < n; k++) {
      xc[perm ? (size_t)perm[k] : k] = pc[k];
    }
  }
}

/* The split plan and the permuted block of gdr_factor_solve_split for nrhs columns */
static int ensure_split_work(const gdr_factor *f, const gdr_ss_factor *v, int nrhs)
{
  struct gdr_factor_work *w = f->w;
  if (!w->plan) {
    GDR_CALL(gdr_ss_plan_create(v, &w->plan));
  }
  GDR_CALL(gdr_ss_plan_reserve(w->plan, nrhs, v->maxesize));
  size_t np = v->n * (size_t)nrhs;
  if (w->npb < np) {
    free(w->pb);
    w->pb = gdr_mem_alloc(np * sizeof *w->pb);
    w->npb = w->pb ? np : 0;
    GDR_CHECK(w->pb, GDR_ERR_NOMEM, "out of memory for a solve of %d right-hand sides", nrhs);
  }
  return 0;
}

int gdr_factor_solve_split(const gdr_factor *f, const double *b, double *x, int nrhs, int nthreads)
{
  GDR_CHECK(f && b && x, GDR_ERR_ARG, "NULL factor or vector");
  GDR_CHECK(f->ok, GDR_ERR_ARG, "solve with a factor whose last factorisation failed");
  GDR_CHECK(nrhs >= 1, GDR_ERR_ARG, "nrhs must be >= 1, got %d", nrhs);
  const cholmod_factor *L = f->L;
  if (!L->is_super || !L->is_ll || L->xtype != CHOLMOD_REAL) {
    GDR_CALL(gdr_factor_solve(f, b, x, nrhs));
    return 0;
  }
  gdr_ss_factor v;
  ss_view(L, &v);
  GDR_CALL(ensure_split_work(f, &v, nrhs));
  struct gdr_factor_work *w = f->w;
  const size_t n = v.n;
  const SuiteSparse_long *perm = L->Perm;
  double t0 = gdr_timing_now();
  permute_in(perm, n, nrhs, b, w->pb);
  GDR_CALL(gdr_ss_solve(&v, w->plan, w->pb, nrhs, nthreads));
  permute_out(perm, n, nrhs, w->pb, x);
  w->t_solve += gdr_timing_now() - t0;
  w->n_solve_rhs += nrhs;
  return 0;
}

/* One thread of gdr_factor_solve_chunked. The columns go in chunks of `chunk` counted from
 * column 0 and handed out one at a time, so that every column is solved in the same chunk with
 * the same neighbours whatever the number of threads: the BLAS kernels under CHOLMOD take other
 * paths for other chunk widths, and the last digits would follow. */
#define GDR_SOLVE_CHUNK 64
typedef struct solve_job {
  const gdr_factor *f;
  const double *b;
  double *x;
  int nrhs;
  int chunk;        /* columns per chunk */
  atomic_int *next; /* next chunk to solve */
  int c0, c1;       /* columns of the chunk that failed */
  int status;       /* CHOLMOD status of the first failure, else CHOLMOD_OK */
  int ok;
  int sparse;       /* right-hand sides mostly zero: sparse_chunk */
  solve_slot *slot; /* this thread's common block and workspace */
} solve_job;

/* The slot's buffers of sparse_chunk for chunks of up to nc columns */
static int ensure_sparse_work(const cholmod_factor *L, size_t n, int nc, solve_slot *s)
{
  size_t np = n * (size_t)nc, nw = L->maxesize * (size_t)nc + 1;
  if (s->np < np) {
    free(s->p);
    s->p = gdr_mem_alloc(np * sizeof *s->p);
    s->np = s->p ? np : 0;
  }
  if (s->nw < nw) {
    free(s->w);
    s->w = malloc(nw * sizeof *s->w);
    s->nw = s->w ? nw : 0;
  }
  return s->p && s->w ? 0 : -1;
}

/* Columns c0 .. c0+nc-1 of x = A^-1 b for right-hand sides that are mostly zero: P b into the
 * slot's buffer, the forward solve of lsolve_sparse, CHOLMOD's backward solve L' z = y in
 * place, then x = P' z (x may alias b: the chunk of b is read whole first). 0, or CHOLMOD's
 * status of the failure. */
static int sparse_chunk(const solve_job *j, solve_slot *s, int c0, int nc)
{
  cholmod_factor *L = j->f->L;
  const size_t n = (size_t)j->f->n;
  if (ensure_sparse_work(L, n, j->chunk, s) < 0 ||
      ensure_solve_work(L, n, nc, &s->y, &s->e, &s->c) < 0) {
    return CHOLMOD_OUT_OF_MEMORY;
  }
  const SuiteSparse_long *perm = L->Perm;
  permute_in(perm, n, nc, j->b + (size_t)c0 * n, s->p);
  gdr_ss_factor v;
  ss_view(L, &v);
  gdr_ss_lsolve_sparse(&v, s->p, nc, s->w);
  cholmod_dense Z, X;
  wrap_dense(s->p, s->p, n, nc, &Z, &X);
  cholmod_dense *xp = &X;
  if (!cholmod_l_solve2(CHOLMOD_Lt, L, &Z, NULL, &xp, NULL, &s->y, &s->e, &s->c) || xp != &X ||
      s->c.status < 0) {
    return s->c.status < 0 ? s->c.status : CHOLMOD_INVALID;
  }
  permute_out(perm, n, nc, s->p, j->x + (size_t)c0 * n);
  return CHOLMOD_OK;
}

static int solve_worker(void *arg)
{
  solve_job *j = arg;
  solve_slot *s = j->slot;
  if (!s->started) {
    cholmod_l_start(&s->c);
    s->c.print = 0;
    s->c.error_handler = NULL; /* the status is reported by the calling thread */
    s->started = 1;
  }
  size_t n = (size_t)j->f->n;
  j->ok = 1;
  j->status = CHOLMOD_OK;
  for (;;) {
    int c0 = j->chunk * atomic_fetch_add(j->next, 1);
    if (c0 >= j->nrhs || !j->ok) {
      break;
    }
    int nc = j->nrhs - c0 < j->chunk ? j->nrhs - c0 : j->chunk;
    j->c0 = c0;
    j->c1 = c0 + nc;
    if (j->sparse) {
      j->status = sparse_chunk(j, s, c0, nc);
      j->ok = j->status == CHOLMOD_OK;
      continue;
    }
    cholmod_dense B, X;
    wrap_dense(j->b + (size_t)c0 * n, j->x + (size_t)c0 * n, n, nc, &B, &X);
    cholmod_dense *xp = &X;
    if (ensure_solve_work(j->f->L, n, nc, &s->y, &s->e, &s->c) < 0) {
      j->ok = 0;
      j->status = CHOLMOD_OUT_OF_MEMORY;
      break;
    }
    j->ok = cholmod_l_solve2(CHOLMOD_A, j->f->L, &B, NULL, &xp, NULL, &s->y, &s->e, &s->c) &&
            xp == &X && s->c.status >= 0;
    if (!j->ok) {
      j->status = s->c.status;
    }
  }
  GDR_CHECK(j->ok, j->status < 0 ? cholmod_to_gdr(j->status) : GDR_ERR_NUMERIC,
            "CHOLMOD solve of right-hand sides %d .. %d failed (status %d)", j->c0 + 1, j->c1,
            j->status);
  return 0;
}

int gdr_factor_solve_threads(const gdr_factor *f, const double *b, double *x, int nrhs,
                             int nthreads)
{
  GDR_CALL(gdr_factor_solve_chunked(f, b, x, nrhs, GDR_SOLVE_CHUNK, nthreads));
  return 0;
}

static int solve_columns(const gdr_factor *f, const double *b, double *x, int nrhs, int chunk,
                         int nthreads, int sparse)
{
  GDR_CHECK(f && b && x, GDR_ERR_ARG, "NULL factor or vector");
  GDR_CHECK(f->ok, GDR_ERR_ARG, "solve with a factor whose last factorisation failed");
  GDR_CHECK(nrhs >= 1, GDR_ERR_ARG, "nrhs must be >= 1, got %d", nrhs);
  GDR_CHECK(chunk >= 1, GDR_ERR_ARG, "chunk must be >= 1, got %d", chunk);
  int nchunks = (nrhs + chunk - 1) / chunk;
  int nt = nthreads < 1 ? 1 : nthreads > GDR_THREADS_MAX ? GDR_THREADS_MAX : nthreads;
  if (nt > nchunks) {
    nt = nchunks;
  }
  solve_job job[GDR_THREADS_MAX];
  atomic_int next;
  atomic_init(&next, 0);
  for (int k = 0; k < nt; k++) {
    job[k] = (solve_job){f, b, x, nrhs, chunk, &next, 0, 0, CHOLMOD_OK, 0, sparse,
                        &f->w->slot[k]};
  }
  double t0 = gdr_timing_now();
  int rc = gdr_threads_run(nt, solve_worker, job, sizeof job[0]);
  f->w->t_solve += gdr_timing_now() - t0;
  f->w->n_solve_rhs += nrhs;
  GDR_CALL(rc);
  return 0;
}

int gdr_factor_solve_chunked(const gdr_factor *f, const double *b, double *x, int nrhs, int chunk,
                             int nthreads)
{
  GDR_CALL(solve_columns(f, b, x, nrhs, chunk, nthreads, 0));
  return 0;
}

int gdr_factor_solve_sparse_threads(const gdr_factor *f, const double *b, double *x, int nrhs,
                                    int nthreads)
{
  GDR_CALL(solve_columns(f, b, x, nrhs, GDR_SOLVE_CHUNK, nthreads, 1));
  return 0;
}

int gdr_factor_n(const gdr_factor *f)
{
  return f ? f->n : 0;
}

void gdr_factor_get_stats(const gdr_factor *f, gdr_factor_stats *s)
{
  memset(s, 0, sizeof *s);
  s->min_pivot_eq = -1;
  if (!f) {
    return;
  }
  s->n = f->n;
  s->nnz_a = f->nnz_a;
  s->nnz_l = f->lnz;
  s->flops = f->fl;
  s->t_analyse = f->t_analyse;
  s->t_factor = f->t_factor;
  s->min_pivot_ratio = f->min_ratio;
  s->min_pivot_eq = f->min_eq;
  s->ordering_used = f->L ? ordering_name(f->block_method >= 0 ? f->block_method : f->L->ordering)
                          : "none";
  s->block_ordering = f->block_method >= 0;
  s->nnz_l_stored = f->L ? (double)(f->L->is_super ? f->L->xsize : f->L->nzmax) : 0.0;
  s->n_factor = f->n_factor;
  s->t_solve = f->w ? f->w->t_solve : 0.0;
  s->n_solve_rhs = f->w ? f->w->n_solve_rhs : 0;
}

void gdr_factor_destroy(gdr_factor **pf)
{
  if (!pf || !*pf) {
    return;
  }
  gdr_factor *f = *pf;
  if (f->w) {
    cholmod_common *c = &f->w->c;
    if (f->L) {
      cholmod_l_free_factor(&f->L, c);
    }
    if (f->w->y) {
      cholmod_l_free_dense(&f->w->y, c);
    }
    if (f->w->e) {
      cholmod_l_free_dense(&f->w->e, c);
    }
    cholmod_l_finish(c);
    for (int k = 0; k < GDR_THREADS_MAX; k++) {
      solve_slot *s = &f->w->slot[k];
      if (s->started) {
        cholmod_l_free_dense(&s->y, &s->c);
        cholmod_l_free_dense(&s->e, &s->c);
        cholmod_l_finish(&s->c);
        free(s->p);
        free(s->w);
      }
    }
    gdr_ss_plan_destroy(&f->w->plan);
    free(f->w->pb);
    free(f->w);
  }
  free(f->ap);
  free(f->ai);
  free(f->adiag);
  free(f);
  *pf = NULL;
}

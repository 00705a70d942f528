/* eigen_block.c — blocked shift-invert Lanczos in the M inner product with full
 * reorthogonalisation, Rayleigh-Ritz on the explicitly kept projected matrix and thick restart
 * (Grimes, Lewis & Simon, SIAM J. Matrix Anal. Appl. 15 (1994) 228 for the block shift-invert
 * setting; Wu & Simon, SIAM J. Matrix Anal. Appl. 22 (2000) 602 for the thick restart).
 *
 * Where the time goes, and why the code is shaped so (box40, docs/modal.md):
 *  - the solves: one CHOLMOD call per block passes through L once for all its columns, so a
 *    block of 8 costs about what 2.5 single solves cost (L is read twice per sweep);
 *  - the reorthogonalisation: on a shell mesh L has ~140 entries per row, a basis of 100
 *    vectors 100, so sweeps over the basis cost as much as the solves. Each new block is
 *    projected against the last two blocks (the three-term recurrence) and then once against
 *    the whole basis: the second classical Gram-Schmidt pass that "twice is enough" asks for
 *    (Giraud et al., Numer. Math. 101 (2005) 87) is the only sweep over the whole basis. The
 *    projections use V' (M Y), one sparse product with the small mass matrix, so M V is not
 *    kept (half the memory of the basis; at x8 2.3 GB less);
 *  - the Ritz vectors are purified without a solve: OP y = theta y + V_next (E s) from the
 *    block Lanczos relation, ARPACK's purification in shift-invert mode (dseupd). */
#include "solve/eigen_block.h"

#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "girder/error.h"
#include "girder/memory.h"
#include "girder/threads.h"
#include "girder/timing.h"

/* Default block size (vectors per solve) and basis size (vectors before a thick restart);
 * measured on box40, docs/modal.md: 20 modes took 136 / 144 / 168 / 184 operator applications
 * with 120 / 96 / 80 / 64 basis vectors, and at x8 (1.83 M equations) each basis vector is
 * 15 MB, so 5 nev keeps the run within 8 GiB there. */
#define BLK_DEFAULT 8
#define BLK_BASIS_PER_NEV 5
/* Accuracy used for tol = 0: the estimates bottom out near eps theta_max. */
#define BLK_TOL0 1e-12
/* A column whose M-norm after reorthogonalisation is below this fraction of its norm before
 * lies (numerically) in the span of the basis: the Krylov space is exhausted (breakdown). */
#define BLK_BREAKDOWN 1e-10
/* Rows per chunk when a basis is multiplied in place by a small matrix (restart, Ritz vectors):
 * keeps the temporary small instead of a second n x ncv basis. */
#define BLK_CHUNK 2048
/* Largest block: the norms of a block's columns live on the stack. */
#define BLK_MAX 64

/* out (n x k, leading dimension ldo) = V (n x p, leading dimension n) S (p x k, ld lds), by row
 * chunks so that out may be V itself (then ldo = n, k <= p: row r of the product needs only row
 * r of V). tmp holds BLK_CHUNK x k. */
static void basis_times(const double *V, int n, int p, const double *S, int lds, int k,
                        double *out, int ldo, double *tmp)
{
  for (int r0 = 0; r0 < n; r0 += BLK_CHUNK) {
    int nr = n - r0 < BLK_CHUNK ? n - r0 : BLK_CHUNK;
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, nr, k, p, 1.0, V + r0, n, S, lds, 0.0,
                tmp, nr);
    for (int c = 0; c < k; c++) {
      memcpy(out + (size_t)c * (size_t)ldo + (size_t)r0, tmp + (size_t)c * (size_t)nr,
             (size_t)nr * sizeof *tmp);
    }
  }
}

/* The state of one run. The basis V is M-orthonormal; MW = [M V_previous, M V_active] are the
 * only M products of the basis kept (MQ its second half). H = V' M OP V is stored explicitly: column block j from the Gram-Schmidt
 * coefficients of OP V_j, the coupling to the next block from its triangular factor; after a
 * thick restart the kept Ritz vectors give a diagonal and their coupling row to the residual
 * block. A Ritz pair (theta, y = V s) of the leading pa columns has OP y - theta y =
 * V_next (H(next, 0:pa) s), whose norm is the convergence test (as ARPACK's). */
typedef struct blk_lanczos {
  const gdr_factor *F;
  const gdr_csc *Mz;
  int n, b;
  int pmax;       /* basis columns taking part in Rayleigh-Ritz; the next block needs b more */
  int keep;       /* Ritz vectors kept at a restart */
  int chunk;      /* columns per solve call (a block is split for the solve threads) */
  int nthreads;   /* solve threads */
  size_t ldh;     /* leading dimension of H: pmax + b */
  double *V;      /* n x (pmax + b) */
  double *MW;     /* n x 2b: M times the previous and the newest block */
  double *MQ;     /* MW + n b: M times the newest block */
  double *H;      /* ldh x ldh */
  double *T;      /* pa x pa: Ritz vectors S of the projected matrix, descending theta */
  double *theta;  /* Ritz values, descending */
  double *C, *C2; /* pa x b: projection coefficients of a new block (C2 of one pass) */
  double *E;      /* b x pa: H(next, 0:pa) S */
  double *D;      /* pa x b: coefficients of the extra projection of an ill-conditioned block */
  double *U, *U2; /* b x b: triangular factors of a new block */
  double *tmp;    /* BLK_CHUNK x (pmax + b), for basis_times */
  gdr_eigen_stats *st;
  long *n_mx;
  gdr_progress *progress; /* converged count after each Rayleigh-Ritz; borrowed */
} blk_lanczos;

/* OP's solve on a block of nrhs vectors, timed and counted as nrhs operator applications; the
 * chunks depend on the block alone, so the result does not depend on the thread count. */
static int blk_op(blk_lanczos *L, const double *b, double *x, int nrhs)
{
  double ts = gdr_timing_now();
  if (L->chunk >= nrhs) {
    GDR_CALL(gdr_factor_solve_split(L->F, b, x, nrhs, L->nthreads));
    L->st->n_solve_calls++;
  } else {
    GDR_CALL(gdr_factor_solve_chunked(L->F, b, x, nrhs, L->chunk, L->nthreads));
    L->st->n_solve_calls += (nrhs + L->chunk - 1) / L->chunk;
  }
  L->st->t_solve += gdr_timing_now() - ts;
  L->st->n_solve += nrhs;
  L->st->n_op += nrhs;
  return 0;
}

/* Y = M X for a block, column by column: as fast on box40 as one pass over M for the block
 * through row-major copies (1.7-2.3 against 1.9-2.2 ms for 8 columns), without the copies'
 * 2 n b doubles. The columns are shared among the workers (each column's product is the same
 * whoever computes it): on input/viaduct3.inp the M products were half the Lanczos time
 * outside the solves. */
typedef struct mx_job {
  const gdr_csc *M;
  const double *X;
  double *Y;
  size_t n;
  int c0, c1;
} mx_job;

static int mx_worker(void *arg)
{
  const mx_job *j = arg;
  for (int c = j->c0; c < j->c1; c++) {
    gdr_csc_symv(j->M, j->X + (size_t)c * j->n, j->Y + (size_t)c * j->n);
  }
  return 0;
}

static void blk_mx(blk_lanczos *L, const double *X, double *Y)
{
  int nt = L->nthreads < 1 ? 1 : L->nthreads > GDR_THREADS_MAX ? GDR_THREADS_MAX : L->nthreads;
  nt = nt > L->b ? L->b : nt;
  mx_job job[GDR_THREADS_MAX];
  for (int k = 0; k < nt; k++) {
    job[k] = (mx_job){L->Mz, X, Y, (size_t)L->n, L->b * k / nt, L->b * (k + 1) / nt};
  }
  (void)gdr_threads_run(nt, mx_worker, job, sizeof job[0]); /* the workers cannot fail */
  *L->n_mx += L->b;
}

#define BLK_PARTS 2 /* row halves of a projection, whatever the thread count */
typedef struct proj_job {
  blk_lanczos *L;
  int lo, m, first, stride, stage;
  const double *A, *B;
  double *Y;
} proj_job;

static int proj_worker(void *arg)
{
  const proj_job *j = arg;
  const int n = j->L->n, b = j->L->b;
  const size_t cb = (size_t)(j->L->pmax + b) * (size_t)b;
  for (int p = j->first; p < BLK_PARTS; p += j->stride) {
    const int r0 = (int)((long)n * p / BLK_PARTS), nr = (int)((long)n * (p + 1) / BLK_PARTS) - r0;
    if (j->stage == 0) { /* a half's A' B */
      cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, j->m, b, nr, 1.0, j->A + r0, n,
                  j->B + r0, n, 0.0, j->L->C2 + (size_t)p * cb, j->m);
    } else if (j->stage == 1) { /* Y -= V(:, lo:lo+m) C2 on a half */
      const double *Vl = j->L->V + (size_t)j->lo * (size_t)n;
      cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, nr, b, j->m, -1.0, Vl + r0, n,
                  j->L->C2, j->m, 1.0, j->Y + r0, n);
    } else { /* Y <- Y U^-1 and MQ <- MQ U^-1 on a half (U in C2) */
      cblas_dtrsm(CblasColMajor, CblasRight, CblasUpper, CblasNoTrans, CblasNonUnit, nr, b, 1.0,
                  j->L->C2, b, j->Y + r0, n);
      cblas_dtrsm(CblasColMajor, CblasRight, CblasUpper, CblasNoTrans, CblasNonUnit, nr, b, 1.0,
                  j->L->C2, b, j->L->MQ + r0, n);
    }
  }
  return 0;
}

/* a stage of proj_worker on the BLK_PARTS row halves, shared among the workers */
static void rows_run(blk_lanczos *L, int stage, int lo, int m, const double *A, const double *B,
                     double *Y)
{
  int nt = L->nthreads < 1 ? 1 : L->nthreads > BLK_PARTS ? BLK_PARTS : L->nthreads;
  proj_job job[BLK_PARTS];
  for (int k = 0; k < nt; k++) {
    job[k] = (proj_job){L, lo, m, k, nt, stage, A, B, Y};
  }
  (void)gdr_threads_run(nt, proj_worker, job, sizeof job[0]); /* the workers cannot fail */
}

/* C2 (m x b) = the sum of the halves' products, in part order */
static void sum_parts(blk_lanczos *L, int m)
{
  const size_t cb = (size_t)(L->pmax + L->b) * (size_t)L->b, mb = (size_t)m * (size_t)L->b;
  for (int p = 1; p < BLK_PARTS; p++) {
    for (size_t i = 0; i < mb; i++) {
      L->C2[i] += L->C2[(size_t)p * cb + i];
    }
  }
}

/* One Cholesky-QR round: MQ = M Q, Q' M Q = U' U, Q <- Q U^-1, MQ <- MQ U^-1 (the products on
 * the row halves, as a projection's). norm0 (optional)
 * holds the M-norms the columns had before projection; a column that kept less than
 * BLK_BREAKDOWN of it is numerically in the span of the basis: GDR_ERR_NOT_CONVERGED. */
static int chol_qr(blk_lanczos *L, double *Q, const double *norm0, double *U)
{
  const int b = L->b;
  blk_mx(L, Q, L->MQ);
  rows_run(L, 0, 0, b, Q, L->MQ, Q);
  sum_parts(L, b);
  memcpy(U, L->C2, (size_t)b * (size_t)b * sizeof *U);
  for (int c = 0; c < b; c++) {
    double gc = U[(size_t)c * (size_t)b + (size_t)c];
    double ref = norm0 ? norm0[c] * norm0[c] + gc : gc;
    GDR_CHECK(gc > 0.0 && sqrt(gc) >= BLK_BREAKDOWN * sqrt(ref), GDR_ERR_NOT_CONVERGED,
              "block Lanczos breakdown: block vector %d is numerically in the span of the basis "
              "(M-norm %.3g of %.3g)",
              c + 1, gc > 0.0 ? sqrt(gc) : 0.0, sqrt(ref));
  }
  lapack_int info = LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'U', b, U, b);
  GDR_CHECK(info == 0, GDR_ERR_NOT_CONVERGED,
            "block Lanczos breakdown: Gram matrix of a new block not positive definite (pivot %d)",
            (int)info);
  for (int c = 0; c < b; c++) {
    for (int r = c + 1; r < b; r++) {
      U[(size_t)c * (size_t)b + (size_t)r] = 0.0;
    }
  }
  memcpy(L->C2, U, (size_t)b * (size_t)b * sizeof *U);
  rows_run(L, 2, 0, b, NULL, NULL, Q);
  return 0;
}

/* One classical Gram-Schmidt pass of Y (n x b) against basis columns [lo, pa): D = A' B,
 * Y -= V(:, lo:pa) D, and D added to rows lo.. of C (pa x b). The coefficients V' M Y come as
 * A = V(:, lo:pa), B = M Y, or, where the M products of those columns are kept, as
 * A = M V(:, lo:pa), B = Y (no product with M). Both products are split by rows into
 * BLK_PARTS halves that the workers share (each product reads a tall basis once: bound by
 * memory), D summed from the halves in their order, so the digits do not depend on the
 * thread count. */
static void project(blk_lanczos *L, int lo, int pa, const double *A, const double *B, double *Y,
                    double *C)
{
  const int b = L->b, m = pa - lo;
  rows_run(L, 0, lo, m, A, B, Y);
  sum_parts(L, m);
  rows_run(L, 1, lo, m, A, B, Y);
  for (int c = 0; c < b; c++) {
    for (int r = 0; r < m; r++) {
      C[(size_t)c * (size_t)pa + (size_t)(lo + r)] += L->C2[(size_t)c * (size_t)m + (size_t)r];
    }
  }
}

/* New M-orthonormal block Q (in place of Y = OP V_active at column pa) against the basis:
 * Y = V C + Q U with C (pa x b) and U (b x b upper) written, MQ = M Q. A pass against
 * columns [lo, pa) (the blocks Y couples to in exact arithmetic), through the kept M products
 * of the previous and the active block when lo is at or past mv_lo (the first column whose M
 * product MW holds), one against the whole basis, then Cholesky QR; when the block's own
 * columns are badly conditioned (Cholesky QR loses orthogonality as cond(U)^2 eps) one more
 * projection and Cholesky QR on the normalised block. */
static int orth_block(blk_lanczos *L, int lo, int pa, int mv_lo)
{
  const int n = L->n, b = L->b;
  const size_t nb = (size_t)n * (size_t)b;
  double *Y = L->V + (size_t)pa * (size_t)n;
  double norm0[BLK_MAX];
  memset(L->C, 0, (size_t)pa * (size_t)b * sizeof *L->C);
  if (pa > 0) {
    /* MW = [M V_previous, M V_active]; the active one becomes the next step's previous */
    if (lo >= mv_lo) {
      project(L, lo, pa, L->MW + (size_t)(lo - (pa - 2 * b)) * (size_t)n, Y, Y, L->C);
      memcpy(L->MW, L->MQ, nb * sizeof *L->MW);
    } else {
      memcpy(L->MW, L->MQ, nb * sizeof *L->MW);
      blk_mx(L, Y, L->MQ);
      project(L, lo, pa, L->V + (size_t)lo * (size_t)n, L->MQ, Y, L->C);
    }
    blk_mx(L, Y, L->MQ);
    project(L, 0, pa, L->V, L->MQ, Y, L->C);
    for (int c = 0; c < b; c++) {
      double s2 = 0.0;
      for (int r = 0; r < pa; r++) {
        s2 += L->C[(size_t)c * (size_t)pa + (size_t)r] * L->C[(size_t)c * (size_t)pa + (size_t)r];
      }
      norm0[c] = sqrt(s2); /* ||OP v||_M^2 = ||C||^2 + ||remainder||_M^2 */
    }
  }
  GDR_CALL(chol_qr(L, Y, pa > 0 ? norm0 : NULL, L->U));
  double umin = INFINITY, umax = 0.0;
  for (int c = 0; c < b; c++) {
    umin = fmin(umin, L->U[(size_t)c * (size_t)b + (size_t)c]);
    umax = fmax(umax, L->U[(size_t)c * (size_t)b + (size_t)c]);
  }
  if (umin < 1e-2 * umax) {
    /* Q = Y U^-1 amplified Y's rounding along V: project once more, D = V' M Q, and take
     * Q - V D = Q2 U2, so Y = V (C + D U) + Q2 (U2 U) */
    if (pa > 0) {
      memset(L->D, 0, (size_t)pa * (size_t)b * sizeof *L->D);
      project(L, 0, pa, L->V, L->MQ, Y, L->D);
      cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, pa, b, b, 1.0, L->D, pa, L->U, b,
                  1.0, L->C, pa);
    }
    GDR_CALL(chol_qr(L, Y, NULL, L->U2));
    cblas_dtrmm(CblasColMajor, CblasLeft, CblasUpper, CblasNoTrans, CblasNonUnit, b, b, 1.0,
                L->U2, b, L->U, b);
  }
  return 0;
}

/* Generic start block: column c from its own seed (no symmetry the modes could be orthogonal
 * to, and the same numbers in every run). */
static void start_block(double *Y, int n, int b)
{
  for (int c = 0; c < b; c++) {
    unsigned long long s =
        0x9E3779B97F4A7C15ULL * (unsigned long long)(c + 1) + 0x2545F4914F6CDD1DULL;
    double *y = Y + (size_t)c * (size_t)n;
    for (int i = 0; i < n; i++) {
      s = s * 6364136223846793005ULL + 1442695040888963407ULL;
      y[i] = 0.5 + (double)(s >> 11) / 9007199254740992.0;
    }
  }
}

/* Block size, basis size and solve chunks for nev pairs in the range of OP (dimension nm, the
 * DOFs with mass): room for nev kept Ritz vectors plus two blocks. */
static int blk_sizes(const gdr_eigen_opts *o, int nev, int nm, blk_lanczos *L)
{
  int b = o->block > 0 ? o->block : BLK_DEFAULT;
  GDR_CHECK(b <= BLK_MAX, GDR_ERR_ARG, "block size %d above %d", b, BLK_MAX);
  if (b > (nm - nev) / 2) {
    b = (nm - nev) / 2;
  }
  GDR_CHECK(b >= 1, GDR_ERR_NOT_CONVERGED,
            "blocked Lanczos: %d DOFs with mass leave no room for a block basis beyond %d pairs",
            nm, nev);
  int pmax = o->nblocks > 0 ? o->nblocks * b : BLK_BASIS_PER_NEV * nev;
  if (pmax < 2 * nev + 2 * b) {
    pmax = 2 * nev + 2 * b;
  }
  if (pmax + b > nm) {
    pmax = nm - b;
  }
  if (pmax < nev + b) {
    pmax = nev + b;
  }
  L->b = b;
  L->pmax = pmax;
  L->keep = nev + b < pmax - b ? nev + b : pmax - b;
  L->chunk = o->solve_chunk > 0 && o->solve_chunk < b ? o->solve_chunk : b;
  L->nthreads = o->nthreads > 0 ? o->nthreads : 1;
  return 0;
}

static void blk_free(blk_lanczos *L)
{
  free(L->V);
  free(L->MW);
  free(L->H);
  free(L->T);
  free(L->theta);
  free(L->C);
  free(L->C2);
  free(L->D);
  free(L->E);
  free(L->U);
  free(L->U2);
  free(L->tmp);
}

static int blk_alloc(blk_lanczos *L)
{
  size_t nn = (size_t)L->n, cap = (size_t)(L->pmax + L->b), bb = (size_t)L->b;
  L->ldh = cap;
  L->V = gdr_mem_alloc(nn * cap * sizeof *L->V); /* large: huge pages (memory.h) */
  L->MW = malloc(2 * nn * bb * sizeof *L->MW);
  L->MQ = L->MW ? L->MW + nn * bb : NULL;
  L->H = calloc(cap * cap, sizeof *L->H);
  L->T = malloc(cap * cap * sizeof *L->T);
  L->theta = malloc(cap * sizeof *L->theta);
  L->C = malloc(cap * bb * sizeof *L->C);
  L->C2 = malloc(BLK_PARTS * cap * bb * sizeof *L->C2); /* a part's coefficients each */
  L->D = malloc(cap * bb * sizeof *L->D);
  L->E = malloc(cap * bb * sizeof *L->E);
  L->U = malloc(bb * bb * sizeof *L->U);
  L->U2 = malloc(bb * bb * sizeof *L->U2);
  L->tmp = malloc((size_t)BLK_CHUNK * cap * sizeof *L->tmp);
  GDR_CHECK(L->V && L->MQ && L->H && L->T && L->theta && L->C && L->C2 && L->D && L->E && L->U && L->U2 &&
                L->tmp,
            GDR_ERR_NOMEM, "out of memory for a block Lanczos basis of %d x %d", L->n, (int)cap);
  return 0;
}

/* Column block p0 of H from the new block's coefficients: H(0:pa, active) = C and
 * H(next, active) = U. */
static void blk_store_coupling(blk_lanczos *L, int p0, int pa)
{
  const size_t ldh = L->ldh, bb = (size_t)L->b;
  for (int c = 0; c < L->b; c++) {
    for (int r = 0; r < pa; r++) {
      L->H[(size_t)(p0 + c) * ldh + (size_t)r] = L->C[(size_t)c * (size_t)pa + (size_t)r];
    }
    for (int r = 0; r < L->b; r++) {
      L->H[(size_t)(p0 + c) * ldh + (size_t)(pa + r)] = L->U[(size_t)c * bb + (size_t)r];
    }
  }
}

/* Rayleigh-Ritz on the leading pa columns: T = sym(H), its eigenpairs by descending theta
 * (= ascending lambda), and E = H(next, 0:pa) S for the residuals. */
static int blk_rayleigh_ritz(blk_lanczos *L, int pa)
{
  const size_t ldh = L->ldh;
  double *T = L->T, *theta = L->theta;
  for (int c = 0; c < pa; c++) {
    for (int r = 0; r < pa; r++) {
      T[(size_t)c * (size_t)pa + (size_t)r] =
          0.5 * (L->H[(size_t)c * ldh + (size_t)r] + L->H[(size_t)r * ldh + (size_t)c]);
    }
  }
  lapack_int info = LAPACKE_dsyev(LAPACK_COL_MAJOR, 'V', 'U', pa, T, pa, theta);
  GDR_CHECK(info == 0, GDR_ERR_NUMERIC,
            "LAPACK dsyev failed (info %d) on the %d x %d projected matrix", (int)info, pa, pa);
  for (int a = 0, z = pa - 1; a < z; a++, z--) {
    double t = theta[a];
    theta[a] = theta[z];
    theta[z] = t;
    for (int r = 0; r < pa; r++) {
      t = T[(size_t)a * (size_t)pa + (size_t)r];
      T[(size_t)a * (size_t)pa + (size_t)r] = T[(size_t)z * (size_t)pa + (size_t)r];
      T[(size_t)z * (size_t)pa + (size_t)r] = t;
    }
  }
  cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, L->b, pa, pa, 1.0, L->H + pa, (int)ldh, T,
              pa, 0.0, L->E, L->b);
  return 0;
}

/* Leading Ritz pairs (at most nev) whose residual ||E s|| is within tol theta. */
static int blk_converged(const blk_lanczos *L, int pa, int nev, double tol)
{
  const size_t bb = (size_t)L->b;
  int nconv = 0;
  while (pa >= nev && nconv < nev) {
    double r2 = 0.0;
    for (int r = 0; r < L->b; r++) {
      r2 += L->E[(size_t)nconv * bb + (size_t)r] * L->E[(size_t)nconv * bb + (size_t)r];
    }
    if (!(L->theta[nconv] > 0.0) || sqrt(r2) > tol * L->theta[nconv]) {
      break;
    }
    nconv++;
  }
  return nconv;
}

/* Purified Ritz vectors phi = OP y (theta phi = y + f in exact arithmetic, ARPACK's
 * purification in shift-invert mode). A new block is the remainder of a projection, and when
 * that remainder is small the rounding noise of the solve that made it is large relative to
 * it; OP y carries one solve's noise instead (box40: largest true residual 4.7e-8 from y,
 * 2.4e-10 from OP y). Without a solve, OP y = theta y + V_next (E s) by the block Lanczos
 * relation, one product with the next block: the default. by_solve: OP y by a block solve
 * from M y, for the rare case where the relation's vector fails the residual check (a Krylov
 * space that fills the whole range of OP, such as a lumped mass with few massive DOFs). */
static int blk_ritz_vectors(blk_lanczos *L, int pa, int nev, int by_solve, double *phi)
{
  const size_t nn = (size_t)L->n;
  basis_times(L->V, L->n, pa, L->T, pa, nev, phi, L->n, L->tmp);
  if (by_solve) {
    double *My = malloc(nn * (size_t)nev * sizeof *My);
    GDR_CHECK(My, GDR_ERR_NOMEM, "out of memory for %d Ritz vectors", nev);
    for (int k = 0; k < nev; k++) {
      gdr_csc_symv(L->Mz, phi + (size_t)k * nn, My + (size_t)k * nn);
    }
    *L->n_mx += nev;
    int rc = blk_op(L, My, phi, nev);
    free(My);
    GDR_CALL(rc);
    return 0;
  }
  for (int k = 0; k < nev; k++) {
    cblas_dscal(L->n, L->theta[k], phi + (size_t)k * nn, 1);
  }
  cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, L->n, nev, L->b, 1.0,
              L->V + (size_t)pa * nn, L->n, L->E, L->b, 1.0, phi, L->n);
  return 0;
}

/* Thick restart: the basis becomes the leading keep Ritz vectors, then the residual block
 * (at column pa, whose M product is still in MQ); H their diagonal of theta and coupling row E. */
static void blk_restart(blk_lanczos *L, int pa)
{
  const size_t nn = (size_t)L->n, ldh = L->ldh, bb = (size_t)L->b;
  const int keep = L->keep;
  basis_times(L->V, L->n, pa, L->T, pa, keep, L->V, L->n, L->tmp);
  memmove(L->V + (size_t)keep * nn, L->V + (size_t)pa * nn, nn * bb * sizeof *L->V);
  memset(L->H, 0, ldh * ldh * sizeof *L->H);
  for (int c = 0; c < keep; c++) {
    L->H[(size_t)c * ldh + (size_t)c] = L->theta[c];
    for (int r = 0; r < L->b; r++) {
      L->H[(size_t)c * ldh + (size_t)(keep + r)] = L->E[(size_t)c * bb + (size_t)r];
    }
  }
}

/* The iteration on an allocated L: [out] phi (n x nev) purified Ritz vectors of the nev
 * largest theta. */
static int blk_iterate(blk_lanczos *L, int nev, double tol, int maxiter, int by_solve,
                       double *phi)
{
  const int n = L->n, b = L->b;
  const size_t nn = (size_t)n;
  /* start: OP applied to a generic block, so the basis lies in the range of OP (no components
   * along massless DOFs, whose M-norm would be zero) */
  start_block(L->V, n, b);
  blk_mx(L, L->V, L->MQ);
  GDR_CALL(blk_op(L, L->MQ, L->V, b));
  GDR_CALL(orth_block(L, 0, 0, 0));

  int p0 = 0; /* first column of the active block; columns [0, p0 + b) are the basis */
  int lo = 0; /* first column the next block couples to: 0 after the start and a restart */
  int mv_lo = 0; /* first column whose M product MW holds */
  int restarts = 0;
  for (;;) {
    int pa = p0 + b; /* basis columns with this block (the Rayleigh-Ritz size) */
    /* V_next = OP V_active = (K - sigma M)^-1 (M V_active), then orthonormalised */
    GDR_CALL(blk_op(L, L->MQ, L->V + (size_t)pa * nn, b));
    GDR_CALL(orth_block(L, lo, pa, mv_lo));
    blk_store_coupling(L, p0, pa);
    int nconv = 0;
    if (pa >= nev) {
      GDR_CALL(blk_rayleigh_ritz(L, pa));
      nconv = blk_converged(L, pa, nev, tol);
    }
    L->st->nconv = nconv;
    gdr_progress_status(L->progress, "%d of %d eigenpairs converged, %d restart%s, %d solves",
                        nconv, nev, restarts, restarts == 1 ? "" : "s", L->st->n_op);
    if (nconv >= nev) {
      GDR_CALL(blk_ritz_vectors(L, pa, nev, by_solve, phi));
      break;
    }
    if (pa + b <= L->pmax) {
      lo = p0;
      mv_lo = p0;
      p0 = pa;
      continue;
    }
    GDR_CHECK(restarts < maxiter, GDR_ERR_NOT_CONVERGED,
              "blocked Lanczos: %d of %d eigenpairs converged after %d restarts (maxiter "
              "%d, block %d, basis %d)",
              nconv, nev, restarts, maxiter, b, L->pmax);
    restarts++;
    blk_restart(L, pa);
    p0 = L->keep;
    lo = 0;
    mv_lo = p0; /* the residual block's M product is still MQ; the kept vectors' are not kept */
  }
  L->st->n_restarts += restarts;
  return 0;
}

int gdr_eigen_block_run(const gdr_factor *F, const gdr_csc *Mz, int n, int nev, int nm,
                        const gdr_eigen_opts *o, int maxiter, int purify_by_solve, double *phi,
                        gdr_eigen_stats *st, long *n_mx)
{
  blk_lanczos L;
  memset(&L, 0, sizeof L);
  L.F = F;
  L.Mz = Mz;
  L.n = n;
  L.st = st;
  L.n_mx = n_mx;
  L.progress = o->progress;
  GDR_CALL(blk_sizes(o, nev, nm, &L));
  double tol = o->tol > 0.0 ? o->tol : BLK_TOL0;
  st->block = L.b;
  st->ncv = L.pmax;
  int rc = 0;
  GDR_CALL_GOTO(rc, done, blk_alloc(&L));
  GDR_CALL_GOTO(rc, done, blk_iterate(&L, nev, tol, maxiter, purify_by_solve, phi));
  st->method = GDR_EIGEN_BLOCK;
done:
  blk_free(&L);
  return rc;
}

/* eigen.c — lowest eigenpairs of K phi = lambda M phi: shift-invert Lanczos with
 * OP = (K - sigma M)^-1 M applied through one CHOLMOD factor, either
 *  - ARPACK mode 3 (bmat = 'G', which = "LM"), following the ARPACK Users' Guide (Lehoucq,
 *    Sorensen, Yang, SIAM 1998), sec. 3.2 and dsdrv4, one vector per solve, or
 *  - a blocked Lanczos in the M inner product with full (twice classical Gram-Schmidt)
 *    reorthogonalisation, Rayleigh-Ritz on the explicitly kept projected matrix and thick restart
 *    (Wu and Simon, SIAM J. Matrix Anal. Appl. 22 (2000) 602; Grimes, Lewis, Simon, SIAM J.
 *    Matrix Anal. Appl. 15 (1994) 228 for the block shift-invert setting). A solve with several
 *    right-hand sides passes through L once, which on box40 makes a block of 8 about 2.7x
 *    cheaper per vector than single solves (docs/modal.md). */
#include "girder/eigen.h"

#include <arpack/arpack.h>
#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "girder/error.h"
#include "girder/memory.h"
#include "girder/units.h"
#include "girder/timing.h"
#include "solve/eigen_block.h"

/* Auto shift: sigma = -GDR_EIGEN_TAU * sum(diag K) / sum(diag M). The ratio is a typical
 * single-DOF omega^2, close to the top of the discrete spectrum; the lowest eigenvalues of a
 * shell model sit 1e-4 .. 1e-8 below it. tau = 1e-6 keeps |sigma| of the order of the lowest
 * elastic eigenvalues (so the transformed values 1/(lambda - sigma) stay well separated and
 * Lanczos converges fast) while K - sigma M stays definite on rigid-body modes with a pivot
 * ratio ~ tau, far above rounding, and a condition number ~ 1/tau. */
#define GDR_EIGEN_TAU 1e-6
/* With a user f_min the shift (2 pi f_min)^2 is lowered by this factor while the factor is not
 * positive definite, at most GDR_EIGEN_SHIFT_TRIES times, before falling back to the auto shift. */
#define GDR_EIGEN_SHIFT_DOWN 0.25
#define GDR_EIGEN_SHIFT_TRIES 6
/* K - sigma M only has to be definite and not numerically singular: a pivot ratio below this
 * means sigma sits on an eigenvalue or a DOF has neither stiffness nor mass. The factor of a
 * free structure legitimately shows ratios ~ GDR_EIGEN_TAU. */
#define GDR_EIGEN_PIVOT_TOL 1e-14
/* The zero-shift trial (K alone) counts as singular below this pivot ratio, the static solver's
 * default: a rigid-body mode leaves ratios ~1e-13 .. 1e-16 from rounding. */
#define GDR_EIGEN_ZERO_SHIFT_PIVOT 1e-10
#define GDR_EIGEN_MAXITER 300
/* Denominator switch for rigid-body residuals (see eigen.h). */
#define GDR_EIGEN_RIGID_REL 1e-8

gdr_eigen_opts gdr_eigen_opts_default(void)
{
  gdr_eigen_opts o;
  memset(&o, 0, sizeof o);
  o.nev = 10;
  o.sigma_mode = GDR_SIGMA_AUTO;
  o.solver = gdr_factor_opts_default();
  o.solver.pivot_tol = GDR_EIGEN_PIVOT_TOL;
  /* The blocked path by measurement (docs/modal.md): on box40 (20 modes, 1e-10) it needs 136
   * operator applications against ARPACK's 62, but in 17 solves of 8 right-hand sides, each
   * one pass through L: its Lanczos phase took 0.48-0.57 s against ARPACK's 0.57-0.61 s in
   * alternated runs, and the gain grows with the mesh, where a single solve is bound by
   * memory bandwidth. ARPACK stays the fallback on the same factor. */
  o.method = GDR_EIGEN_AUTO;
  return o;
}

gdr_solve_opts gdr_solve_opts_default(void)
{
  gdr_solve_opts o;
  memset(&o, 0, sizeof o);
  o.factor = gdr_factor_opts_default();
  o.eigen_method = GDR_EIGEN_STEP;
  o.workers = 2;
  return o;
}

void gdr_solve_opts_from_env(gdr_solve_opts *o)
{
  const char *env = getenv("GIRDER_EIGEN");
  if (env && strcmp(env, "auto") == 0) {
    o->eigen_method = GDR_EIGEN_AUTO;
  } else if (env && strcmp(env, "block") == 0) {
    o->eigen_method = GDR_EIGEN_BLOCK;
  } else if (env && strcmp(env, "arpack") == 0) {
    o->eigen_method = GDR_EIGEN_ARPACK;
  } else if (env && strcmp(env, "slepc") == 0) {
    o->eigen_method = GDR_EIGEN_SLEPC; /* girder refuses it before the first step */
  }
  env = getenv("GIRDER_EIGEN_BLOCK");
  if (env && atoi(env) > 0) {
    o->eigen_block = atoi(env);
  }
  env = getenv("GIRDER_EIGEN_NBLOCKS");
  if (env && atoi(env) > 0) {
    o->eigen_nblocks = atoi(env);
  }
  env = getenv("GIRDER_EIGEN_CHUNK");
  if (env && atoi(env) > 0) {
    o->eigen_chunk = atoi(env);
  }
  env = getenv("GIRDER_TEST_FAIL_CASE"); /* test hooks (tools/check_mpi_studies.sh) */
  if (env && atol(env) > 0) {
    o->test_fail_case = atol(env);
  }
  env = getenv("GIRDER_TEST_STOP_AFTER");
  if (env && atol(env) > 0) {
    o->test_stop_after = atol(env);
  }
}

double gdr_eigen_freq_hz(double lambda)
{
  return lambda > 0.0 ? sqrt(lambda) / GDR_TWO_PI : 0.0;
}

void gdr_eigen_result_destroy(gdr_eigen_result **r)
{
  if (r && *r) {
    free((*r)->lambda);
    free((*r)->phi);
    free((*r)->residual);
    gdr_factor_destroy(&(*r)->factor);
    free(*r);
    *r = NULL;
  }
}

static const char *dsaupd_info_text(int info)
{
  switch (info) {
  case 1:
    return "maximum number of restarts reached";
  case 3:
    return "no shifts could be applied during a restart (increase ncv)";
  case -1:
    return "n must be positive";
  case -2:
    return "nev must be positive";
  case -3:
    return "ncv must satisfy nev < ncv <= n";
  case -4:
    return "maxiter must be positive";
  case -5:
    return "which must be one of LM, SM, LA, SA, BE";
  case -6:
    return "bmat must be I or G";
  case -7:
    return "workl too short";
  case -8:
    return "LAPACK tridiagonal eigenvalue computation (dsteqr) failed";
  case -9:
    return "starting vector is zero";
  case -10:
    return "iparam[6] (mode) must be 1..5";
  case -11:
    return "mode 1 is incompatible with bmat = G";
  case -12:
    return "ishift must be 0 or 1";
  case -13:
    return "nev and which = BE are incompatible";
  case -9999:
    return "could not build a Lanczos factorisation (invariant subspace: ncv larger than the "
           "number of finite eigenvalues, e.g. massless DOFs?)";
  default:
    return "unknown ARPACK code";
  }
}

static const char *dseupd_info_text(int info)
{
  switch (info) {
  case -14:
    return "dsaupd found no eigenvalues to sufficient accuracy";
  case -15:
    return "howmny must be A or S";
  case -16:
    return "howmny = S not implemented";
  case -17:
    return "number of converged Ritz values differs from dsaupd's count";
  default:
    return dsaupd_info_text(info);
  }
}

static double dot(const double *a, const double *b, int n)
{
  double s = 0.0;
  for (int i = 0; i < n; i++) {
    s += a[i] * b[i];
  }
  return s;
}

/* Deterministic, generic starting vector (no symmetry the modes could be orthogonal to; ARPACK's
 * own random start depends on how often it was called before in the process). */
static void start_vector(double *r, int n)
{
  unsigned long long s = 0x2545F4914F6CDD1DULL;
  for (int i = 0; i < n; i++) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    r[i] = 0.5 + (double)(s >> 11) / 9007199254740992.0;
  }
}

/* The solve half of OP = (K - sigma M)^-1 M on nrhs vectors, timed and counted. x may be b. */
static int op_solve(const gdr_factor *F, const double *b, double *x, int nrhs, gdr_eigen_stats *st)
{
  double ts = gdr_timing_now();
  GDR_CALL(gdr_factor_solve(F, b, x, nrhs));
  st->t_solve += gdr_timing_now() - ts;
  st->n_solve += nrhs;
  st->n_solve_calls++;
  return 0;
}

/* Factor K - sigma M for the shift policy of opts; returns the factor and the shift used. */
static int shifted_factor(const gdr_csc *K, const gdr_csc *M, const gdr_eigen_opts *o,
                          gdr_csc **A, gdr_factor **F, double *sigma, int *tries)
{
  double sk = 0.0, sm = 0.0;
  for (int j = 0; j < K->n; j++) {
    sk += fabs(gdr_csc_diag(K, j));
    sm += fabs(gdr_csc_diag(M, j));
  }
  GDR_CHECK(sm > 0.0, GDR_ERR_ARG, "mass matrix has a zero diagonal");
  double sig_auto = -GDR_EIGEN_TAU * (sk > 0.0 ? sk / sm : 1.0);
  double sig = o->sigma_mode == GDR_SIGMA_GIVEN ? o->sigma
               : o->f_min > 0.0 ? (GDR_TWO_PI * o->f_min) * (GDR_TWO_PI * o->f_min)
                                : sig_auto;
  int errs_before = gdr_error_count();
  int bad = -1;
  *tries = 0;
  if (o->sigma_mode == GDR_SIGMA_AUTO && !(o->f_min > 0.0)) {
    /* sigma = 0 first: K itself, no K - sigma M to form, and a factor that a static solve on
     * the same equations can reuse. A free structure fails the (static solver's) pivot-ratio
     * check and takes the negative auto shift. */
    gdr_factor_opts so = o->solver;
    so.pivot_tol = fmax(so.pivot_tol, GDR_EIGEN_ZERO_SHIFT_PIVOT);
    *tries = 1;
    int rc0 = gdr_factor_create(K, &so, F, &bad);
    if (rc0 == 0) {
      *sigma = 0.0;
      return 0;
    }
    gdr_factor_destroy(F);
    GDR_CHECK(rc0 == GDR_ERR_SINGULAR, rc0, "factorisation of K at shift 0 failed");
    if (errs_before == 0) {
      gdr_error_clear(); /* handled: the shift below takes over */
    }
  }
  GDR_CALL(gdr_csc_add(K, 1.0, M, -sig, A));
  int rc = gdr_factor_create(*A, &o->solver, F, &bad);
  (*tries)++;
  if (o->sigma_mode == GDR_SIGMA_AUTO && o->f_min > 0.0) {
    /* lower the shift while K - sigma M is not positive definite, then fall back to auto */
    int k = 1;
    while (rc == GDR_ERR_SINGULAR && k <= GDR_EIGEN_SHIFT_TRIES) {
      sig = k < GDR_EIGEN_SHIFT_TRIES ? sig * GDR_EIGEN_SHIFT_DOWN : sig_auto;
      GDR_CALL(gdr_csc_add_values(K, 1.0, M, -sig, *A));
      if (*F) {
        rc = gdr_factor_update(*F, *A, &bad);
      } else {
        rc = gdr_factor_create(*A, &o->solver, F, &bad);
      }
      (*tries)++;
      k++;
    }
    if (rc == 0 && errs_before == 0) {
      gdr_error_clear(); /* the failed trial shifts were handled */
    }
  }
  if (rc < 0) {
    gdr_factor_destroy(F);
  }
  if (rc != GDR_ERR_SINGULAR) {
    GDR_CALL(rc); /* out of memory and the like: no shift would help */
  }
  GDR_CHECK(rc == 0, rc,
            "K - sigma M (sigma = %.6g rad^2/s^2) cannot be factorised as positive definite "
            "(equation %d): %s",
            sig, bad,
            o->sigma_mode == GDR_SIGMA_GIVEN
                ? "choose a shift below the lowest eigenvalue"
                : "a DOF without stiffness and mass, or a shift on an eigenvalue");
  *sigma = sig;
  return 0;
}

/* ARPACK mode 3 on the factor F: [out] phi (n x nev) the Ritz vectors, unnormalised. */
static int arpack_run(const gdr_factor *F, const gdr_csc *Mz, int n, int nev, int ncv, double tol,
                      int maxiter, double sigma, double *phi, gdr_eigen_stats *st, long *n_mx)
{
  int rc = 0;
  size_t nn = (size_t)n;
  a_int lworkl = (a_int)ncv * ((a_int)ncv + 8);
  double *v = gdr_mem_alloc(nn * (size_t)ncv * sizeof *v); /* large: huge pages (memory.h) */
  double *workd = gdr_mem_alloc(3 * nn * sizeof *workd);
  double *workl = malloc((size_t)lworkl * sizeof *workl);
  double *resid = gdr_mem_alloc(nn * sizeof *resid);
  double *d = malloc((size_t)ncv * sizeof *d);
  a_int *select = calloc((size_t)ncv, sizeof *select);
  GDR_CHECK_GOTO(rc, done, v && workd && workl && resid && d && select, GDR_ERR_NOMEM,
                 "out of memory for %d Lanczos vectors of order %d", ncv, n);

  /* Reverse communication (ARPACK's pointers are 1-based offsets into workd). */
  a_int iparam[11] = {0}, ipntr[11] = {0};
  iparam[0] = 1;       /* exact shifts */
  iparam[2] = maxiter; /* restarts allowed */
  iparam[6] = 3;       /* shift-invert */
  a_int ido = 0, info = 1; /* info = 1: resid holds our starting vector */
  start_vector(resid, n);
  for (;;) {
    dsaupd_c(&ido, "G", n, "LM", nev, tol, resid, ncv, v, n, iparam, ipntr, workd, workl,
             lworkl, &info);
    if (ido == -1 || ido == 1) {
      double *x = workd + ipntr[0] - 1, *y = workd + ipntr[1] - 1;
      if (ido == -1) {
        gdr_csc_symv(Mz, x, y); /* y = M x, then y = (K - sigma M)^-1 y in place */
        (*n_mx)++;
      } else {
        memcpy(y, workd + ipntr[2] - 1, nn * sizeof *y); /* M x supplied by ARPACK */
      }
      GDR_CALL_GOTO(rc, done, op_solve(F, y, y, 1, st));
    } else if (ido == 2) {
      gdr_csc_symv(Mz, workd + ipntr[0] - 1, workd + ipntr[1] - 1);
      (*n_mx)++;
    } else {
      break;
    }
  }
  st->ncv = ncv;
  st->n_restarts += (int)iparam[2];
  st->n_op += (int)iparam[8];
  st->nconv = (int)iparam[4];
  GDR_CHECK_GOTO(rc, done, info == 0, GDR_ERR_NOT_CONVERGED,
                 "ARPACK dsaupd info = %d (%s): %d of %d eigenpairs converged after %d restarts "
                 "(maxiter %d, ncv %d, sigma %.6g rad^2/s^2)",
                 (int)info, dsaupd_info_text((int)info), (int)iparam[4], nev, (int)iparam[2],
                 maxiter, ncv, sigma);
  GDR_CHECK_GOTO(rc, done, iparam[4] >= nev, GDR_ERR_NOT_CONVERGED,
                 "ARPACK converged only %d of %d eigenpairs", (int)iparam[4], nev);

  a_int rinfo = 0;
  dseupd_c(1, "A", select, d, phi, n, sigma, "G", n, "LM", nev, tol, resid, ncv, v, n, iparam,
           ipntr, workd, workl, lworkl, &rinfo);
  GDR_CHECK_GOTO(rc, done, rinfo == 0, GDR_ERR_NOT_CONVERGED, "ARPACK dseupd info = %d (%s)",
                 (int)rinfo, dseupd_info_text((int)rinfo));
  st->method = GDR_EIGEN_ARPACK;
done:
  free(v);
  free(workd);
  free(workl);
  free(resid);
  free(d);
  free(select);
  return rc;
}

void gdr_eigen_orient(double *z, int n)
{
  unsigned long long s = 0x9E3779B97F4A7C15ULL;
  double d = 0.0;
  for (int i = 0; i < n; i++) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    d += z[i] * (0.5 + (double)(s >> 11) / 9007199254740992.0);
  }
  for (int i = 0; i < n && d < 0.0; i++) {
    z[i] = -z[i];
  }
}

/* Rayleigh quotients (adding sigma M to K rounds away small eigenvalues), M-normalisation,
 * residuals, signs (gdr_eigen_orient), ascending order; phi (n x nev) in place. [out] the
 * largest residual. */
static int postprocess(const gdr_csc *K, const gdr_csc *Mz, int nev, double *phi, double *lambda,
                       double *residual, double *kz, double *mz, long *n_mx, double *worst)
{
  const int n = K->n;
  size_t nn = (size_t)n;
  double kscale = 0.0;
  for (int j = 0; j < n; j++) {
    kscale = fmax(kscale, fabs(gdr_csc_diag(K, j)));
  }
  *worst = 0.0;
  for (int k = 0; k < nev; k++) {
    double *z = phi + (size_t)k * nn;
    gdr_csc_symv(Mz, z, mz);
    gdr_csc_symv(K, z, kz);
    (*n_mx)++;
    double zmz = dot(z, mz, n), zkz = dot(z, kz, n);
    GDR_CHECK(zmz > 0.0, GDR_ERR_NUMERIC, "eigenvector %d has non-positive mass z'Mz = %g", k + 1,
              zmz);
    double lam = zkz / zmz, s = 1.0 / sqrt(zmz);
    double rn = 0.0, kn = 0.0, mn = 0.0, zn = 0.0;
    for (int i = 0; i < n; i++) {
      z[i] *= s;
      double ki = kz[i] * s, mi = mz[i] * s;
      rn += (ki - lam * mi) * (ki - lam * mi);
      kn += ki * ki;
      mn += mi * mi;
      zn += z[i] * z[i];
    }
    rn = sqrt(rn);
    double den = fmax(sqrt(kn), fabs(lam) * sqrt(mn));
    double floor_ = GDR_EIGEN_RIGID_REL * kscale * sqrt(zn);
    if (den < floor_) {
      den = kscale * sqrt(zn);
    }
    lambda[k] = lam;
    residual[k] = den > 0.0 ? rn / den : rn;
    gdr_eigen_orient(z, n);
    if (!(residual[k] <= *worst)) {
      *worst = residual[k]; /* NaN propagates as the worst */
    }
  }
  /* ascending order (dseupd's order may differ, and Rayleigh quotients can swap neighbours) */
  for (int a = 1; a < nev; a++) {
    for (int b = a; b > 0 && lambda[b - 1] > lambda[b]; b--) {
      double t = lambda[b];
      lambda[b] = lambda[b - 1];
      lambda[b - 1] = t;
      t = residual[b];
      residual[b] = residual[b - 1];
      residual[b - 1] = t;
      double *p = phi + (size_t)b * nn, *q = phi + (size_t)(b - 1) * nn;
      for (int i = 0; i < n; i++) {
        t = p[i];
        p[i] = q[i];
        q[i] = t;
      }
    }
  }
  return 0;
}

/* The checks of the problem and the options; [out] *nm the DOFs that carry mass, *ncv the
 * ARPACK basis size (o->ncv or its default). */
static int check_problem(const gdr_csc *K, const gdr_csc *M, const gdr_eigen_opts *o, int *nm,
                         int *ncv)
{
  const int n = K->n;
  const int nev = o->nev;
  GDR_CHECK(nev >= 1 && nev < n, GDR_ERR_ARG,
            "nev = %d eigenpairs requested of a problem of order %d (need 1 <= nev < n)", nev, n);
  /* A massless DOF adds an infinite eigenvalue: with a lumped M only the nm DOFs carrying mass
   * span the finite spectrum, and a Lanczos basis longer than that breaks down (ARPACK -9999). */
  *nm = 0;
  for (int j = 0; j < n; j++) {
    *nm += gdr_csc_diag(M, j) != 0.0;
  }
  GDR_CHECK(nev < *nm, GDR_ERR_ARG,
            "nev = %d eigenpairs requested but only %d DOFs carry mass (need nev < %d)", nev, *nm,
            *nm);
  *ncv = o->ncv;
  if (*ncv <= 0) {
    *ncv = 2 * nev > nev + 20 ? 2 * nev : nev + 20;
    if (*ncv > *nm) {
      *ncv = *nm;
    }
  }
  GDR_CHECK(*ncv > nev && *ncv <= n, GDR_ERR_ARG, "ncv = %d must satisfy nev = %d < ncv <= n = %d",
            *ncv, nev, n);
  GDR_CHECK(o->tol >= 0.0, GDR_ERR_ARG, "negative tolerance %g", o->tol);
  GDR_CHECK(o->maxiter >= 0, GDR_ERR_ARG, "negative maxiter %d", o->maxiter);
  GDR_CHECK(o->sigma_mode == GDR_SIGMA_AUTO || o->sigma_mode == GDR_SIGMA_GIVEN, GDR_ERR_ARG,
            "unknown sigma mode %d", o->sigma_mode);
  GDR_CHECK(o->method == GDR_EIGEN_AUTO || o->method == GDR_EIGEN_ARPACK ||
                o->method == GDR_EIGEN_BLOCK,
            GDR_ERR_ARG, "unknown eigen method %d", o->method);
  GDR_CHECK(o->block >= 0 && o->nblocks >= 0, GDR_ERR_ARG, "negative block size %d or count %d",
            o->block, o->nblocks);
  return 0;
}

/* M without its explicitly stored zeros: M itself when it has none, else a copy in *copy. A
 * consistent shell mass matrix assembled on the stiffness pattern is about 3/4 zeros (no
 * translation-rotation coupling, no rotation coupling between nodes: box40 781,359 stored,
 * 178,752 nonzero), and the Lanczos loop multiplies by M several hundred times. */
static int mass_without_zeros(const gdr_csc *M, gdr_csc **copy, const gdr_csc **Mz)
{
  int mzeros = 0;
  for (size_t p = 0; p < gdr_csc_nnz(M) && !mzeros; p++) {
    mzeros = M->val[p] == 0.0;
  }
  *Mz = M;
  if (mzeros) {
    GDR_CALL(gdr_csc_copy_nonzero(M, copy));
    *Mz = *copy;
  }
  return 0;
}

/* A result for nev eigenpairs of order n, its arrays allocated. [out] *out owned. */
static int result_create(int n, int nev, gdr_eigen_result **out)
{
  gdr_eigen_result *res = calloc(1, sizeof *res);
  if (res) {
    res->lambda = malloc((size_t)nev * sizeof *res->lambda);
    res->phi = gdr_mem_alloc((size_t)n * (size_t)nev * sizeof *res->phi);
    res->residual = malloc((size_t)nev * sizeof *res->residual);
  }
  *out = res;
  GDR_CHECK(res && res->lambda && res->phi && res->residual, GDR_ERR_NOMEM,
            "out of memory for %d eigenvectors of order %d", nev, n);
  return 0;
}

/* The blocked path with its post-processing; its residuals must meet
 * GDR_EIGEN_RESIDUAL_LIMIT. The Ritz vectors are purified from the Lanczos relation; when that
 * fails the residual check the run is repeated with purification by a solve (eigen_block.c:
 * it happens when the Krylov space fills the range of OP, as with a lumped mass on few DOFs).
 * kz, mz: n-vectors of workspace. */
static int block_solve(const gdr_factor *F, const gdr_csc *K, const gdr_csc *Mz, int nm,
                       const gdr_eigen_opts *o, int maxiter, gdr_eigen_result *res, double *kz,
                       double *mz, long *n_mx)
{
  const int nev = o->nev;
  double worst = 0.0;
  for (int by_solve = 0; by_solve < 2; by_solve++) {
    GDR_CALL(gdr_eigen_block_run(F, Mz, K->n, nev, nm, o, maxiter, by_solve, res->phi,
                                 &res->stats, n_mx));
    GDR_CALL(postprocess(K, Mz, nev, res->phi, res->lambda, res->residual, kz, mz, n_mx, &worst));
    if (worst <= GDR_EIGEN_RESIDUAL_LIMIT) {
      return 0;
    }
  }
  GDR_CHECK(0, GDR_ERR_NOT_CONVERGED, "blocked Lanczos: largest residual %.3g exceeds %.3g",
            worst, GDR_EIGEN_RESIDUAL_LIMIT);
  return 0;
}

/* The Lanczos runs on the factor F: the blocked path unless the method is ARPACK, ARPACK when
 * asked for or when the blocked path does not converge under GDR_EIGEN_AUTO (the factor is
 * still good, so ARPACK runs on it and the handled failure is forgotten). */
static int lanczos(const gdr_factor *F, const gdr_csc *K, const gdr_csc *Mz, int nm, int ncv,
                   const gdr_eigen_opts *o, double sigma, gdr_eigen_result *res, double *kz,
                   double *mz, long *n_mx)
{
  const int n = K->n, nev = o->nev;
  int maxiter = o->maxiter > 0 ? o->maxiter : GDR_EIGEN_MAXITER;
  double worst = 0.0;
  if (o->method != GDR_EIGEN_ARPACK) {
    gdr_progress_begin(o->progress, "frequency: blocked shift-invert Lanczos", 0);
    int errs_before = gdr_error_count();
    int rc = block_solve(F, K, Mz, nm, o, maxiter, res, kz, mz, n_mx);
    if (!(rc == GDR_ERR_NOT_CONVERGED && o->method == GDR_EIGEN_AUTO)) {
      GDR_CALL(rc);
      return 0;
    }
    if (errs_before == 0) {
      gdr_error_clear();
    }
    res->stats.n_fallback = 1;
  }
  gdr_progress_begin(o->progress, "frequency: ARPACK shift-invert Lanczos", 0);
  GDR_CALL(arpack_run(F, Mz, n, nev, ncv, o->tol, maxiter, sigma, res->phi, &res->stats, n_mx));
  GDR_CALL(postprocess(K, Mz, nev, res->phi, res->lambda, res->residual, kz, mz, n_mx, &worst));
  return 0;
}

int gdr_eigen_solve(const gdr_csc *K, const gdr_csc *M, const gdr_eigen_opts *opts,
                    gdr_eigen_result **out)
{
  *out = NULL;
  double t_start = gdr_timing_now();
  GDR_CHECK(K && M, GDR_ERR_ARG, "NULL stiffness or mass matrix");
  GDR_CHECK(K->n == M->n, GDR_ERR_ARG, "K is %d x %d but M is %d x %d", K->n, K->n, M->n, M->n);
  GDR_CHECK(K->symmetric_upper && M->symmetric_upper, GDR_ERR_ARG,
            "K and M must be upper-symmetric CSC");
  gdr_eigen_opts o = opts ? *opts : gdr_eigen_opts_default();
  int nm = 0, ncv = 0;
  GDR_CALL(check_problem(K, M, &o, &nm, &ncv));
  const int n = K->n;

  int rc = 0;
  gdr_csc *A = NULL, *Mcopy = NULL;
  const gdr_csc *Mz = M;
  gdr_factor *F = NULL;
  gdr_eigen_result *res = NULL;
  double *kz = NULL, *mz = NULL;
  double sigma = 0.0;
  int tries = 0;
  double t0 = gdr_timing_now();
  gdr_progress_begin(o.progress, "frequency: factor of K - sigma M", 0);
  GDR_CALL_GOTO(rc, done, shifted_factor(K, M, &o, &A, &F, &sigma, &tries));
  double t_factor = gdr_timing_now() - t0;
  gdr_csc_destroy(&A);
  GDR_CALL_GOTO(rc, done, mass_without_zeros(M, &Mcopy, &Mz));
  kz = malloc((size_t)n * sizeof *kz);
  mz = malloc((size_t)n * sizeof *mz);
  GDR_CALL_GOTO(rc, done, result_create(n, o.nev, &res));
  GDR_CHECK_GOTO(rc, done, kz && mz, GDR_ERR_NOMEM, "out of memory for %d eigenvectors of order %d",
                 o.nev, n);

  long n_mx = 0;
  GDR_CALL_GOTO(rc, done, lanczos(F, K, Mz, nm, ncv, &o, sigma, res, kz, mz, &n_mx));
  gdr_eigen_stats *st = &res->stats;
  st->sigma = sigma;
  st->n_shift_tries = tries;
  res->n = n;
  res->nev = o.nev;
  st->n_mx = n_mx;
  st->t_factor = t_factor;
  gdr_factor_get_stats(F, &st->factor);
  if (o.keep_factor) {
    res->factor = F;
    F = NULL;
  }
  st->t_total = gdr_timing_now() - t_start;
  *out = res;
  res = NULL;

done:
  gdr_csc_destroy(&A);
  gdr_csc_destroy(&Mcopy);
  gdr_factor_destroy(&F);
  gdr_eigen_result_destroy(&res);
  free(kz);
  free(mz);
  return rc;
}

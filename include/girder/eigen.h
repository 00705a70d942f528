/* eigen.h — lowest eigenpairs of the generalised symmetric problem K phi = lambda M phi by
 * shift-invert Lanczos on a CHOLMOD factor of K - sigma M: either ARPACK (dsaupd/dseupd, mode 3)
 * or a blocked Lanczos with thick restart (several right-hand sides per solve, eigen.c).
 * The only module that runs ARPACK's reverse-communication loop.
 *
 * K: symmetric positive semi-definite (free structures allowed: rigid-body modes give
 * lambda = 0). M: symmetric positive definite or semi-definite (lumped, with massless DOFs; K - sigma
 * M must stay positive definite, so a DOF with neither stiffness nor mass is an error). Both are
 * upper-stored CSC of the same order; their patterns may differ. lambda = omega^2 [rad^2/s^2]. */
#ifndef GIRDER_EIGEN_H
#define GIRDER_EIGEN_H

#include "girder/factor.h"
#include "girder/progress.h"
#include "girder/sparse.h"

enum gdr_sigma_mode {
  GDR_SIGMA_AUTO = 0, /* sigma = 0 when K is definite, else a negative shift from the matrix
                       * scales (eigen.c); with f_min, a shift from f_min */
  GDR_SIGMA_GIVEN = 1 /* use opts.sigma; K - sigma M must be positive definite */
};

enum gdr_eigen_method {
  GDR_EIGEN_STEP = -1,  /* gdr_solve_opts only: each frequency step's SOLVER= (model.h) */
  GDR_EIGEN_AUTO = 0,   /* blocked Lanczos; ARPACK on the same factor when it does not converge,
                         * breaks down or a true residual exceeds GDR_EIGEN_RESIDUAL_LIMIT */
  GDR_EIGEN_ARPACK = 1, /* ARPACK only */
  GDR_EIGEN_BLOCK = 2,  /* blocked Lanczos only (its failures are returned) */
  GDR_EIGEN_SLEPC = 3   /* distributed: SLEPc Krylov-Schur on a MUMPS factor over MPI ranks
                         * (eigen_slepc.h; the frequency step calls gdr_eigen_slepc_solve, as
                         * this path assembles K and M itself) */
};

/* Largest true residual (see gdr_eigen_result) the blocked path accepts before falling back. */
#define GDR_EIGEN_RESIDUAL_LIMIT 1e-8

typedef struct gdr_eigen_opts {
  int nev;          /* eigenpairs wanted, the lowest ones; 1 <= nev < (DOFs with M_jj != 0) */
  int ncv;          /* Lanczos basis size, nev < ncv <= n; 0 = max(2 nev, nev + 20) capped at
                     * n and at the number of DOFs with nonzero M_jj (lumped: rank of M).
                     * Measured (300x300 Laplacian, OP x count): nev 20: ncv 40/41/60/80 ->
                     * 137/122/178/197; nev 5: ncv 11/15/25 -> 66/63/65. */
  double tol;       /* relative accuracy of the Ritz values, ||OP y - theta y|| <= tol |theta|;
                     * 0 = machine precision (ARPACK), 1e-12 (blocked: its estimates bottom out
                     * near eps theta_max) [-] */
  int maxiter;      /* maximum restarts (ARPACK implicit, blocked thick); 0 = 300 */
  int sigma_mode;   /* enum gdr_sigma_mode */
  double sigma;     /* shift for GDR_SIGMA_GIVEN [rad^2/s^2] */
  double f_min;     /* GDR_SIGMA_AUTO, > 0: a lower bound of the spectrum [Hz]. The shift is
                     * (2 pi f_min)^2 when K - sigma M is positive definite there (a shift just
                     * below the lowest mode converges fastest), else it is lowered step by step
                     * and finally replaced by the auto shift; the lowest nev pairs are returned
                     * either way. 0 = auto shift only. */
  gdr_factor_opts solver; /* factorisation of K - sigma M */
  int keep_factor;  /* 1: hand the factor of K - sigma M to the result (gdr_eigen_result.factor) */
  int method;       /* enum gdr_eigen_method; default GDR_EIGEN_AUTO (the blocked path,
                     * measured faster on box40, docs/modal.md; ARPACK as its fallback) */
  int block;        /* blocked path: vectors per block; 0 = 8, reduced when few DOFs carry mass */
  int nblocks;      /* blocked path: basis size in blocks before a thick restart; 0 = 5 nev
                     * vectors, at least 2 nev + 2 blocks, at most the DOFs with mass less a
                     * block */
  int solve_chunk;  /* blocked path: columns per solve call, a block split in chunks for the
                     * solve threads; 0 = the whole block in one call. The chunks depend on the
                     * block and this alone, so results do not depend on nthreads. */
  int nthreads;     /* blocked path: threads sharing a block's chunks; 0 = 1 */
  gdr_progress *progress; /* the factorisation and the Lanczos iterations report here (the
                           * blocked path with its converged count); NULL: nowhere; borrowed */
} gdr_eigen_opts;

/* Options of the solve stage that a run hands to every step: the sparse factorisation and the
 * choice of eigen solver. The library never reads the environment; the command line calls
 * gdr_solve_opts_from_env once, so an embedding program gets the same results whatever its
 * environment holds. */
typedef struct gdr_solve_opts {
  gdr_factor_opts factor; /* ordering, pivot tolerance, threads */
  int eigen_method;       /* enum gdr_eigen_method for every frequency step, overriding the
                           * deck; GDR_EIGEN_STEP (the default): each step's SOLVER= */
  int eigen_block;        /* blocked path: vectors per block (0 = its default) */
  int eigen_nblocks;      /* blocked path: basis size in blocks (0 = its default) */
  int eigen_chunk;        /* blocked path: columns per solve call, shared by the workers
                           * (0 = its default; gdr_eigen_opts.solve_chunk) */
  int workers;            /* girder's own worker threads for a step's parallel jobs (passage
                           * correction solves and stresses, envelope, sweep cases); results
                           * do not depend on the count [-] */
  gdr_progress *progress; /* where long phases report while they run (NULL: nowhere);
                           * borrowed */
  /* studies (*PASSAGE SWEEP, *TRAFFIC): their partial results, for a run that was stopped */
  const char *partial;    /* directory of the partial results (DIR.partial), NULL: none */
  int resume;             /* 1: a study takes the cases it finds there (girder run --resume) */
  char deck_sha256[65];   /* digest of the deck's files, which the partial results carry */
  long test_fail_case;    /* test hook GIRDER_TEST_FAIL_CASE: this case of a study (from 1)
                           * fails [-] */
  long test_stop_after;   /* test hook GIRDER_TEST_STOP_AFTER: the process kills itself
                           * (SIGKILL) once this many cases are in the partial results [-] */
} gdr_solve_opts;

/* Factor defaults, GDR_EIGEN_STEP, block = nblocks = chunk = 0, 2 workers. */
gdr_solve_opts gdr_solve_opts_default(void);

/* Benchmark overrides from the environment, over every step's SOLVER=: GIRDER_EIGEN = arpack |
 * block | auto | slepc (girder-mpi starts MPI before the deck is read in any case),
 * GIRDER_EIGEN_BLOCK = vectors per block, GIRDER_EIGEN_NBLOCKS = blocks per basis,
 * GIRDER_EIGEN_CHUNK = columns per solve call (whole numbers > 0; other values are ignored);
 * and the test hooks GIRDER_TEST_FAIL_CASE and GIRDER_TEST_STOP_AFTER (see the fields). */
void gdr_solve_opts_from_env(gdr_solve_opts *o);

typedef struct gdr_eigen_stats {
  double sigma;         /* shift finally used [rad^2/s^2] */
  int n_shift_tries;    /* factorisations of K - sigma M attempted */
  int ncv;              /* Lanczos basis size used */
  int n_restarts;       /* implicit restarts taken (ARPACK iparam[2]; blocked: thick restarts) */
  int n_op;             /* OP x = (K - sigma M)^-1 M x applications, vectors (ARPACK iparam[8]) */
  long n_solve;         /* right-hand sides solved (equals n_op) */
  long n_mx;            /* M x products done (reverse-communication requests plus post-processing) */
  int nconv;            /* Ritz values converged (ARPACK iparam[4]) */
  double t_factor;      /* analysis + factorisations of K - sigma M [s] */
  double t_solve;       /* time in triangular solves [s] */
  double t_total;       /* whole gdr_eigen_solve [s] */
  gdr_factor_stats factor; /* of the last factorisation */
  int method;           /* GDR_EIGEN_ARPACK or GDR_EIGEN_BLOCK: the path that gave the result */
  int block;            /* vectors per block of the blocked path (0 if it did not run) */
  long n_solve_calls;   /* calls of gdr_factor_solve (blocked: one per block of n_solve) */
  int n_fallback;       /* 1 if the blocked path ran and failed, and ARPACK gave the result */
  int nranks;           /* SLEPc path: MPI ranks of the solve (0 on the other paths) */
  double t_assemble;    /* SLEPc path: the distributed assembly of K and M [s] */
  double mem_factor_max_mb; /* SLEPc path: MUMPS factor memory, largest rank [MiB] */
  double mem_factor_sum_mb; /* SLEPc path: MUMPS factor memory, all ranks [MiB] */
} gdr_eigen_stats;

typedef struct gdr_eigen_result {
  int n;            /* order of K, M */
  int nev;          /* pairs returned */
  double *lambda;   /* nev eigenvalues, ascending: Rayleigh quotients z'Kz / z'Mz [rad^2/s^2] */
  double *phi;      /* n x nev column-major eigenvectors, phi' M phi = 1 [1/sqrt(kg)] */
  double *residual; /* ||K phi - lambda M phi|| / max(||K phi||, |lambda| ||M phi||) [-]; when both
                     * norms fall below 1e-8 max|K_jj| ||phi|| (rigid-body modes) the denominator
                     * is max|K_jj| ||phi|| instead (2-norms) */
  gdr_eigen_stats stats;
  gdr_factor *factor; /* with opts.keep_factor: the factor of K - sigma M, sigma = stats.sigma
                       * (0 whenever K is definite and the auto shift was asked for: then it
                       * is K's own factor); owned, else NULL */
} gdr_eigen_result;

/* Defaults: nev = 10, ncv = 0, tol = 0, maxiter = 0, auto shift, f_min = 0, solver defaults with
 * pivot_tol = 1e-14 (see eigen.c), method AUTO, block = nblocks = solve_chunk = nthreads = 0. */
gdr_eigen_opts gdr_eigen_opts_default(void);

/* Solve for opts->nev eigenpairs. K, M borrowed. [out] *out owned, free with
 * gdr_eigen_result_destroy. Errors: GDR_ERR_ARG (sizes, nev >= n, ...), GDR_ERR_SINGULAR
 * (K - sigma M not positive definite for a given shift, or singular at every shift tried: the
 * message names the equation), GDR_ERR_NOT_CONVERGED (ARPACK failure, iteration limit, fewer
 * pairs converged than requested; the message gives ARPACK's code and meaning; blocked only:
 * restart limit, breakdown, or a residual above GDR_EIGEN_RESIDUAL_LIMIT). */
int gdr_eigen_solve(const gdr_csc *K, const gdr_csc *M, const gdr_eigen_opts *opts,
                    gdr_eigen_result **out);

void gdr_eigen_result_destroy(gdr_eigen_result **r);

/* The sign of a mode (n entries in equation order, in place): its projection on a fixed
 * generic vector of positive weights made positive, so that a mode comes out with the same sign
 * from every solver and thread count (a sign is otherwise whatever the rounding of the
 * iteration left). Every solver's modes pass through it. */
void gdr_eigen_orient(double *z, int n);

/* Natural frequency sqrt(lambda) / 2 pi [Hz] of an eigenvalue [rad^2/s^2] (0 for lambda <= 0). */
double gdr_eigen_freq_hz(double lambda);

#endif

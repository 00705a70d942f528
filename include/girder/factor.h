/* factor.h — sparse Cholesky factorisation of symmetric positive definite matrices (CHOLMOD).
 * The only module that includes <suitesparse/cholmod.h>. */
#ifndef GIRDER_FACTOR_H
#define GIRDER_FACTOR_H

#include <stddef.h>

#include "girder/sparse.h"

enum gdr_ordering {
  GDR_ORDER_AUTO = 0, /* CHOLMOD default strategy (AMD, then METIS if fill is poor) */
  GDR_ORDER_AMD = 1,
  GDR_ORDER_METIS = 2,
  GDR_ORDER_NESDIS = 3
};

typedef struct gdr_factor_opts {
  int ordering;        /* enum gdr_ordering */
  double pivot_tol;    /* pivot d_j / A_jj below this flags a singular matrix [-]; default 1e-10 */
  const int *group;    /* optional, borrowed: group[j] = block (e.g. node) of equation j, the
                        * equations of a block consecutive. The ordering is then computed on
                        * the block graph (36x fewer edges for 6-DOF nodes) and expanded;
                        * NULL = order the equations directly. Not kept after create. */
  int ngroups;         /* number of blocks when group is given */
  int nthreads;        /* BLAS threads for the factorisation; 0 = leave the library default.
                        * See factor.c for what does and does not control threads here. */
} gdr_factor_opts;

typedef struct gdr_factor_stats {
  int n;               /* order */
  size_t nnz_a;        /* stored entries of A (upper) */
  double nnz_l;        /* entries of L */
  double flops;        /* factorisation flop count */
  double t_analyse;    /* analysis (ordering + symbolic) wall time [s] */
  double t_factor;     /* numeric factorisation wall time [s] */
  double min_pivot_ratio; /* min over j of d_j / A_jj [-] */
  const char *ordering_used; /* "AMD", "METIS", "NESDIS", ... (static string) */
  int block_ordering;  /* 1 if the ordering was computed on the block (node) graph */
  double nnz_l_stored; /* entries stored in supernodal L, incl. amalgamation zeros */
  int min_pivot_eq;    /* original equation of the smallest pivot ratio (-1 if n = 0) */
  int n_factor;        /* numeric factorisations done (create + updates) */
  double t_solve;      /* accumulated wall time in gdr_factor_solve [s] */
  long n_solve_rhs;    /* right-hand sides solved so far */
} gdr_factor_stats;

typedef struct gdr_factor gdr_factor;

gdr_factor_opts gdr_factor_opts_default(void);
/* Threads of the libraries behind the solver, process-wide: OpenBLAS threads, and CHOLMOD's
 * OpenMP loops (nthreads 1: none; else dynamic teams of at most the idle cores). Call it before
 * the first BLAS call (the CLI does, from --threads); a factorisation with opts.nthreads > 0
 * applies it again. nthreads < 1 leaves the libraries' defaults. */
void gdr_factor_set_threads(int nthreads);

/* Analyse and factorise A = L L^T (A symmetric upper CSC, borrowed; not kept).
 * On a matrix that is not positive definite, or whose pivot ratio d_j / A_jj drops below
 * opts->pivot_tol, returns GDR_ERR_SINGULAR and sets *bad_eq to the original (unpermuted)
 * equation number where the breakdown occurred (else *bad_eq = -1). bad_eq may be NULL.
 * [out] *out owned, free with gdr_factor_destroy. */
int gdr_factor_create(const gdr_csc *a, const gdr_factor_opts *opts, gdr_factor **out,
                      int *bad_eq);

/* Refactorise with new numerical values on the same pattern (e.g. K - sigma M). Same error
 * reporting as gdr_factor_create; after a failure f must not be used for solves (refactorise
 * it successfully first, or destroy it). The pattern is checked (GDR_ERR_ARG if different). */
int gdr_factor_update(gdr_factor *f, const gdr_csc *a, int *bad_eq);

/* Solve A X = B for nrhs right-hand sides stored column-major (n x nrhs), one sweep through L
 * for all columns. x may alias b. Not thread-safe on one factor (reuses internal workspace,
 * which is why f is modified although the factor itself is not). */
int gdr_factor_solve(const gdr_factor *f, const double *b, double *x, int nrhs);

/* The same on up to nthreads threads (at most GDR_THREADS_MAX of threads.h), each solving its share of
 * the columns in chunks of 64 with its own CHOLMOD workspace; the factor is only read, so the
 * result is the one of gdr_factor_solve. Safe to call while no other solve uses f. */
int gdr_factor_solve_threads(const gdr_factor *f, const double *b, double *x, int nrhs,
                             int nthreads);
/* The same with `chunk` columns per chunk (the last one may be narrower): the chunks are fixed
 * by nrhs and chunk alone, so the result does not depend on nthreads. The eigen solver splits a
 * block of b vectors into chunks of b / 2 so that two cores share a block's solve. */
int gdr_factor_solve_chunked(const gdr_factor *f, const double *b, double *x, int nrhs, int chunk,
                             int nthreads);
/* The same as gdr_factor_solve_threads, for right-hand sides that are mostly zero (the loads of
 * a wheel at each of many positions): the forward solve visits only the supernodes a column's
 * nonzeros reach, the backward solve is CHOLMOD's. The same solution to rounding (the skipped
 * supernodes would add exact zeros; the kernels' blocking may differ in the last digits). */
int gdr_factor_solve_sparse_threads(const gdr_factor *f, const double *b, double *x, int nrhs,
                                    int nthreads);
/* The same as gdr_factor_solve (one sweep through L for all columns), with the elimination tree
 * split into two parts solved at the same time on up to nthreads threads, each reading its own
 * part of L (supersolve.c): a solve bound by memory bandwidth, as one of a few vectors is, runs
 * up to twice as fast on two cores. The split depends on the factor alone: the same digits on
 * any number of threads (not those of gdr_factor_solve: the sums go in another order). Not
 * thread-safe on one factor. */
int gdr_factor_solve_split(const gdr_factor *f, const double *b, double *x, int nrhs,
                           int nthreads);
/* Order of the factorised matrix. */
int gdr_factor_n(const gdr_factor *f);

void gdr_factor_get_stats(const gdr_factor *f, gdr_factor_stats *stats);
void gdr_factor_destroy(gdr_factor **f);

/* The symbolic analysis alone of gdr_factor_create with the same options (ordering, block
 * graph): fill nnz(L), its stored size and the factorisation's flop count, without the numeric
 * factor (for planning a run; `girder check`). a's values are only checked to be finite.
 * [out] *stats as gdr_factor_get_stats after an analysis (t_factor 0). */
int gdr_factor_analyse(const gdr_csc *a, const gdr_factor_opts *opts, gdr_factor_stats *stats);

#endif

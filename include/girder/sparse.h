/* sparse.h — triplet assembly and compressed sparse column (CSC) symmetric matrices.
 * The FE pattern of CSparse: add (i, j, x) entries freely, then compress summing duplicates.
 * Symmetric matrices keep the upper triangle only (row <= col), rows sorted in each column. */
#ifndef GIRDER_SPARSE_H
#define GIRDER_SPARSE_H

#include <stddef.h>

typedef struct gdr_triplets {
  int n;        /* matrix order */
  size_t nnz;   /* entries held */
  size_t cap;   /* capacity */
  int *row;     /* row index, 0-based; owned */
  int *col;     /* column index, 0-based; owned */
  double *val;  /* value; owned */
} gdr_triplets;

typedef struct gdr_csc {
  int n;        /* order */
  int *colptr;  /* n+1 column pointers; owned */
  int *rowidx;  /* row indices, sorted within each column; owned */
  double *val;  /* values; owned */
  int symmetric_upper; /* 1: only row <= col stored, matrix symmetric */
} gdr_csc;

/* Create an empty triplet list of order n with room for cap entries (grows as needed). */
int gdr_triplets_create(int n, size_t cap, gdr_triplets **out);
void gdr_triplets_destroy(gdr_triplets **t);
/* Make room for at least extra more entries. */
int gdr_triplets_reserve(gdr_triplets *t, size_t extra);
/* Add one entry (any triangle; gdr_csc_from_triplets folds to the upper one). */
int gdr_triplets_add(gdr_triplets *t, int i, int j, double x);

/* Compress a symmetric triplet list into upper-triangle CSC, summing duplicates; entries with
 * i > j are stored as (j, i). [out] *out owned. */
int gdr_csc_from_triplets(const gdr_triplets *t, gdr_csc **out);
void gdr_csc_destroy(gdr_csc **a);

/* As gdr_csc_from_triplets, bucketing at most chunk triplets per pass over the list (0 = the
 * default of 2^25, ~400 MB of bucket). Smaller chunks trade passes for memory; the result is
 * identical (bit for bit) for every chunk size. */
int gdr_csc_from_triplets_chunked(const gdr_triplets *t, size_t chunk, gdr_csc **out);

/* y = A x for a symmetric upper-stored matrix (y must not alias x). */
void gdr_csc_symv(const gdr_csc *a, const double *x, double *y);

/* Copy of a without its explicitly stored zeros (same order, same symmetry flag): a consistent
 * shell mass assembled on the stiffness pattern is three quarters zeros. [out] *out owned. */
int gdr_csc_copy_nonzero(const gdr_csc *a, gdr_csc **out);

/* Diagonal entry A(j,j) (0 if not stored). */
double gdr_csc_diag(const gdr_csc *a, int j);

/* Number of stored entries. */
size_t gdr_csc_nnz(const gdr_csc *a);

/* A zero-valued matrix with the pattern of a (e.g. M on the pattern of K). [out] *out owned. */
int gdr_csc_copy_pattern(const gdr_csc *a, gdr_csc **out);

/* Allocate an upper-symmetric CSC of order n with room for nnz entries; colptr zeroed.
 * [out] *out owned. */
int gdr_csc_create(int n, size_t nnz, gdr_csc **out);

/* C = alpha A + beta B on the union of the patterns of A and B (same order, both upper
 * symmetric; explicit zeros kept so that C's pattern does not depend on alpha, beta).
 * Used for shifted operators K - sigma M. [out] *out owned. */
int gdr_csc_add(const gdr_csc *a, double alpha, const gdr_csc *b, double beta, gdr_csc **out);

/* Refill the values of c (made by gdr_csc_add from the same a, b) with alpha A + beta B
 * without reallocating; the pattern of c is unchanged. */
int gdr_csc_add_values(const gdr_csc *a, double alpha, const gdr_csc *b, double beta,
                       gdr_csc *c);

#endif

/* sparse.c — triplet assembly, compression to upper-triangle CSC summing duplicates, symv.
 * Follows CSparse's cs_entry → cs_compress → cs_dupl pattern (Davis, "Direct Methods for Sparse
 * Linear Systems", SIAM 2006, ch. 2), fused into one counting sort plus one gather pass. */
#define _DEFAULT_SOURCE /* madvise(MADV_HUGEPAGE) */
#include "girder/sparse.h"

#include "girder/memory.h"

#include <limits.h>
#include <sys/mman.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "girder/error.h"

/* Columns up to this length are sorted by insertion sort (shell columns hold ~30–60 entries). */
#define GDR_SPARSE_INSERTION_MAX 64
/* Triplets bucketed per column-range pass (12 bytes each: ~400 MB). */
#define GDR_SPARSE_CHUNK ((size_t)1 << 25)

/* Arrays from this size up are placed on huge pages even below GDR_MEM_HUGE_MIN, by asking for
 * a block of that size. On the shared VM a first touch costs about 3 ms per MB on 4 kB pages
 * (11-13 us per fault) and 0.45 ms per MB on 2 MB pages (1.6 ms when the host has not backed
 * the memory yet), whole pages counted: a box40 stiffness pattern (3.1 MB of row indices on
 * two huge pages) or a zero-free mass (1.4 MB of values) is cheaper on huge pages, a 0.7 MB
 * array is not clearly so. */
#define GDR_SPARSE_HUGE_FROM ((size_t)1 << 20)

static void *big_alloc(size_t bytes)
{
  if (bytes >= GDR_SPARSE_HUGE_FROM && bytes < GDR_MEM_HUGE_MIN) {
    bytes = GDR_MEM_HUGE_MIN;
  }
  return gdr_mem_alloc(bytes);
}

int gdr_triplets_create(int n, size_t cap, gdr_triplets **out)
{
  *out = NULL;
  GDR_CHECK(n >= 0, GDR_ERR_ARG, "triplet list order must be >= 0, got %d", n);
  gdr_triplets *t = calloc(1, sizeof *t);
  GDR_CHECK(t, GDR_ERR_NOMEM, "out of memory for triplet list");
  t->n = n;
  if (cap < 16) {
    cap = 16;
  }
  t->row = big_alloc(cap * sizeof *t->row);
  t->col = big_alloc(cap * sizeof *t->col);
  t->val = big_alloc(cap * sizeof *t->val);
  if (!t->row || !t->col || !t->val) {
    gdr_triplets_destroy(&t);
    GDR_CHECK(0, GDR_ERR_NOMEM, "out of memory for %zu triplets", cap);
  }
  t->cap = cap;
  *out = t;
  return 0;
}

void gdr_triplets_destroy(gdr_triplets **t)
{
  if (t && *t) {
    free((*t)->row);
    free((*t)->col);
    free((*t)->val);
    free(*t);
    *t = NULL;
  }
}

int gdr_triplets_reserve(gdr_triplets *t, size_t extra)
{
  GDR_CHECK(t, GDR_ERR_ARG, "NULL triplet list");
  GDR_CHECK(extra <= SIZE_MAX / 2 - t->nnz, GDR_ERR_NOMEM, "triplet count overflow");
  size_t need = t->nnz + extra;
  if (need <= t->cap) {
    return 0;
  }
  size_t cap = t->cap * 2 > need ? t->cap * 2 : need;
  /* Grow each array separately: a failed realloc leaves the old block valid. */
  int *r = realloc(t->row, cap * sizeof *r);
  GDR_CHECK(r, GDR_ERR_NOMEM, "out of memory growing triplets to %zu", cap);
  t->row = r;
  int *c = realloc(t->col, cap * sizeof *c);
  GDR_CHECK(c, GDR_ERR_NOMEM, "out of memory growing triplets to %zu", cap);
  t->col = c;
  double *v = realloc(t->val, cap * sizeof *v);
  GDR_CHECK(v, GDR_ERR_NOMEM, "out of memory growing triplets to %zu", cap);
  t->val = v;
  t->cap = cap;
  return 0;
}

int gdr_triplets_add(gdr_triplets *t, int i, int j, double x)
{
  GDR_CHECK(i >= 0 && i < t->n && j >= 0 && j < t->n, GDR_ERR_ARG,
            "triplet (%d, %d) outside matrix of order %d", i, j, t->n);
  if (t->nnz == t->cap) {
    GDR_CALL(gdr_triplets_reserve(t, 1));
  }
  t->row[t->nnz] = i;
  t->col[t->nnz] = j;
  t->val[t->nnz] = x;
  t->nnz++;
  return 0;
}

int gdr_csc_create(int n, size_t nnz, gdr_csc **out)
{
  *out = NULL;
  GDR_CHECK(n >= 0, GDR_ERR_ARG, "matrix order must be >= 0, got %d", n);
  GDR_CHECK(nnz <= (size_t)INT_MAX, GDR_ERR_UNSUPPORTED,
            "%zu stored entries exceed the 32-bit CSC index range", nnz);
  gdr_csc *a = calloc(1, sizeof *a);
  GDR_CHECK(a, GDR_ERR_NOMEM, "out of memory for CSC matrix");
  a->n = n;
  a->symmetric_upper = 1;
  a->colptr = calloc((size_t)n + 1, sizeof *a->colptr);
  a->rowidx = big_alloc((nnz > 0 ? nnz : 1) * sizeof *a->rowidx);
  a->val = big_alloc((nnz > 0 ? nnz : 1) * sizeof *a->val);
  if (!a->colptr || !a->rowidx || !a->val) {
    gdr_csc_destroy(&a);
    GDR_CHECK(0, GDR_ERR_NOMEM, "out of memory for CSC matrix with %zu entries", nnz);
  }
  *out = a;
  return 0;
}

void gdr_csc_destroy(gdr_csc **a)
{
  if (a && *a) {
    free((*a)->colptr);
    free((*a)->rowidx);
    free((*a)->val);
    free(*a);
    *a = NULL;
  }
}

static int cmp_int(const void *pa, const void *pb)
{
  int a = *(const int *)pa, b = *(const int *)pb;
  return (a > b) - (a < b);
}

static void sort_rows(int *r, size_t len)
{
  if (len > GDR_SPARSE_INSERTION_MAX) {
    qsort(r, len, sizeof *r, cmp_int);
    return;
  }
  for (size_t a = 1; a < len; a++) {
    int v = r[a];
    size_t b = a;
    while (b > 0 && r[b - 1] > v) {
      r[b] = r[b - 1];
      b--;
    }
    r[b] = v;
  }
}

/* Grow the result arrays of a so that they hold at least need entries. */
static int csc_reserve(gdr_csc *a, size_t *cap, size_t need)
{
  if (need <= *cap) {
    return 0;
  }
  size_t c = *cap + *cap / 2;
  if (c < need) {
    c = need;
  }
  int *ri = a->rowidx ? realloc(a->rowidx, c * sizeof *ri) : big_alloc(c * sizeof *ri);
  GDR_CHECK(ri, GDR_ERR_NOMEM, "out of memory for %zu compressed entries", c);
  a->rowidx = ri;
  double *v = a->val ? realloc(a->val, c * sizeof *v) : big_alloc(c * sizeof *v);
  GDR_CHECK(v, GDR_ERR_NOMEM, "out of memory for %zu compressed entries", c);
  a->val = v;
  *cap = c;
  return 0;
}

/* Column-range pass: bucket the triplets of columns [j0, j1) (row, value; stable, so duplicates
 * are summed in input order and the result is reproducible), then gather column by column with
 * a dense accumulator and sort each column's rows. start[j] is the first bucket slot of column j
 * relative to column j0; it is advanced while bucketing. */
static int compress_range(const gdr_triplets *t, int j0, int j1, size_t *start, int *brow,
                          double *bval, int *w, double *x, gdr_csc *a, size_t *q, size_t *cap)
{
  const size_t nz = t->nnz;
  const int *tr = t->row, *tc = t->col;
  const double *tv = t->val;
  size_t base = start[j0];
  for (size_t k = 0; k < nz; k++) {
    int i = tr[k], j = tc[k];
    int c = i > j ? i : j;
    if (c >= j0 && c < j1) {
      size_t pos = start[c]++ - base;
      brow[pos] = i < j ? i : j;
      bval[pos] = tv[k];
    }
  }
  /* start[j] is now the end of column j: the range holds start[j1 - 1] - base triplets */
  GDR_CALL(csc_reserve(a, cap, *q + (start[j1 - 1] - base)));
  size_t p0 = 0;
  size_t qq = *q;
  for (int j = j0; j < j1; j++) {
    size_t p1 = start[j] - base;
    size_t q0 = qq;
    for (size_t p = p0; p < p1; p++) {
      int r = brow[p];
      if (w[r] != j) {
        w[r] = j;
        a->rowidx[qq++] = r;
        x[r] = bval[p];
      } else {
        x[r] += bval[p];
      }
    }
    sort_rows(a->rowidx + q0, qq - q0);
    for (size_t p = q0; p < qq; p++) {
      a->val[p] = x[a->rowidx[p]];
    }
    GDR_CHECK(qq <= (size_t)INT_MAX, GDR_ERR_UNSUPPORTED,
              "compressed matrix exceeds %d stored entries (32-bit CSC index)", INT_MAX);
    a->colptr[j + 1] = (int)qq;
    p0 = p1;
  }
  *q = qq;
  return 0;
}

/* Memory: besides the triplets and the result, a bucket of at most GDR_SPARSE_CHUNK triplets
 * (12 bytes each) and O(n) work arrays. Lists longer than a chunk are processed in column ranges,
 * each costing one sequential scan of the triplets: a 3e8-triplet model takes ~9 scans and
 * ~400 MB of bucket instead of a 3.6 GB sorted copy. */
int gdr_csc_from_triplets(const gdr_triplets *t, gdr_csc **out)
{
  return gdr_csc_from_triplets_chunked(t, 0, out);
}

/* Column starts of the compressed matrix: cs[j] (n + 1 entries, zeroed) becomes the first
 * triplet slot of (upper) column j; indices are validated on the way. */
static int column_starts(const gdr_triplets *t, size_t *cs)
{
  const int n = t->n;
  for (size_t k = 0; k < t->nnz; k++) {
    int i = t->row[k], j = t->col[k];
    GDR_CHECK(i >= 0 && i < n && j >= 0 && j < n, GDR_ERR_ARG,
              "triplet %zu = (%d, %d) outside matrix of order %d", k, i, j, n);
    cs[(i > j ? i : j) + 1]++;
  }
  for (int j = 0; j < n; j++) {
    cs[j + 1] += cs[j];
  }
  return 0;
}

/* Every column of t into a (colptr allocated, rowidx / val grown as needed): column ranges whose
 * triplets fit a bucket of chunk triplets, one scan of the triplets each. [out] *q the stored
 * entries, *cap the capacity of a's arrays. The work arrays are freed before returning. */
static int compress_ranges(const gdr_triplets *t, size_t chunk, gdr_csc *a, size_t *q, size_t *cap)
{
  const int n = t->n;
  const size_t nz = t->nnz;
  int rc = 0;
  size_t bucket = nz < chunk ? nz : chunk;
  size_t *cs = calloc((size_t)n + 1, sizeof *cs);
  int *brow = big_alloc(bucket * sizeof *brow);
  double *bval = big_alloc(bucket * sizeof *bval);
  int *w = malloc(((size_t)n + 1) * sizeof *w);
  double *x = malloc(((size_t)n + 1) * sizeof *x);
  GDR_CHECK_GOTO(rc, done, cs && brow && bval && w && x, GDR_ERR_NOMEM,
                 "out of memory compressing %zu triplets of order %d", nz, n);
  GDR_CALL_GOTO(rc, done, column_starts(t, cs));
  for (int i = 0; i < n; i++) {
    w[i] = -1;
  }
  int j0 = 0;
  while (j0 < n) {
    /* widest column range whose triplets fit the bucket (at least one column: a column longer
     * than the bucket gets a bucket of its own) */
    int j1 = j0 + 1;
    while (j1 < n && cs[j1 + 1] - cs[j0] <= bucket) {
      j1++;
    }
    if (cs[j1] - cs[j0] > bucket) {
      size_t need = cs[j1] - cs[j0];
      int *nb = realloc(brow, need * sizeof *nb);
      GDR_CHECK_GOTO(rc, done, nb, GDR_ERR_NOMEM, "out of memory for column %d", j0);
      brow = nb;
      double *nv = realloc(bval, need * sizeof *nv);
      GDR_CHECK_GOTO(rc, done, nv, GDR_ERR_NOMEM, "out of memory for column %d", j0);
      bval = nv;
      bucket = need;
    }
    GDR_CALL_GOTO(rc, done, compress_range(t, j0, j1, cs, brow, bval, w, x, a, q, cap));
    j0 = j1;
  }
done:
  free(cs);
  free(brow);
  free(bval);
  free(w);
  free(x);
  return rc;
}

int gdr_csc_from_triplets_chunked(const gdr_triplets *t, size_t chunk, gdr_csc **out)
{
  *out = NULL;
  GDR_CHECK(t, GDR_ERR_ARG, "NULL triplet list");
  const int n = t->n;
  int rc = 0;
  size_t cap = 0, q = 0;
  if (chunk == 0) {
    chunk = GDR_SPARSE_CHUNK;
  }
  gdr_csc *a = calloc(1, sizeof *a);
  if (a) {
    a->n = n;
    a->symmetric_upper = 1;
    a->colptr = calloc((size_t)n + 1, sizeof *a->colptr);
  }
  GDR_CHECK_GOTO(rc, fail, a && a->colptr, GDR_ERR_NOMEM,
                 "out of memory compressing %zu triplets of order %d", t->nnz, n);
  GDR_CALL_GOTO(rc, fail, compress_ranges(t, chunk, a, &q, &cap));
  if (q == 0 || q < cap) {
    GDR_CALL_GOTO(rc, fail, csc_reserve(a, &cap, 1));
    int *ri = realloc(a->rowidx, (q > 0 ? q : 1) * sizeof *ri);
    double *vv = realloc(a->val, (q > 0 ? q : 1) * sizeof *vv);
    if (ri) {
      a->rowidx = ri;
    }
    if (vv) {
      a->val = vv;
    }
  }
  *out = a;
  return 0;

fail:
  gdr_csc_destroy(&a);
  return rc;
}

void gdr_csc_symv(const gdr_csc *a, const double *x, double *y)
{
  const int n = a->n;
  const int *cp = a->colptr, *ri = a->rowidx;
  const double *v = a->val;
  memset(y, 0, (size_t)n * sizeof *y);
  if (!a->symmetric_upper) {
    for (int j = 0; j < n; j++) {
      double xj = x[j];
      for (int p = cp[j]; p < cp[j + 1]; p++) {
        y[ri[p]] += v[p] * xj;
      }
    }
    return;
  }
  for (int j = 0; j < n; j++) {
    int p = cp[j], end = cp[j + 1];
    double xj = x[j];
    /* Rows are sorted and at most j, so a stored diagonal is the column's last entry: taking it
     * out of the loop leaves a loop without a branch, 1.7x faster on box40 (K: 0.85 -> 0.50 ms,
     * zero-free M: 0.23 -> 0.13 ms), with the same additions in the same order. */
    double djj = 0.0;
    if (end > p && ri[end - 1] == j) {
      end--;
      djj = v[end];
    }
    double s = 0.0;
    for (; p < end; p++) {
      int i = ri[p];
      y[i] += v[p] * xj;
      s += v[p] * x[i];
    }
    y[j] += s + djj * xj;
  }
}

int gdr_csc_copy_nonzero(const gdr_csc *a, gdr_csc **out)
{
  *out = NULL;
  GDR_CHECK(a, GDR_ERR_ARG, "NULL matrix");
  size_t nz = 0;
  size_t nnz = gdr_csc_nnz(a);
  for (size_t p = 0; p < nnz; p++) {
    nz += a->val[p] != 0.0;
  }
  gdr_csc *c = NULL;
  GDR_CALL(gdr_csc_create(a->n, nz, &c));
  size_t k = 0;
  for (int j = 0; j < a->n; j++) {
    for (int p = a->colptr[j]; p < a->colptr[j + 1]; p++) {
      if (a->val[p] != 0.0) {
        c->rowidx[k] = a->rowidx[p];
        c->val[k] = a->val[p];
        k++;
      }
    }
    c->colptr[j + 1] = (int)k;
  }
  c->symmetric_upper = a->symmetric_upper;
  *out = c;
  return 0;
}

double gdr_csc_diag(const gdr_csc *a, int j)
{
  if (j < 0 || j >= a->n) {
    return 0.0;
  }
  /* Rows are sorted, and in upper storage the diagonal is the last entry of its column. */
  int lo = a->colptr[j], hi = a->colptr[j + 1];
  if (hi > lo && a->rowidx[hi - 1] == j) {
    return a->val[hi - 1];
  }
  while (lo < hi) {
    int mid = lo + (hi - lo) / 2;
    if (a->rowidx[mid] < j) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  return (lo < a->colptr[j + 1] && a->rowidx[lo] == j) ? a->val[lo] : 0.0;
}

size_t gdr_csc_nnz(const gdr_csc *a)
{
  return a ? (size_t)a->colptr[a->n] : 0;
}

/* Merge one column of A and B (sorted rows); writes rows/values into c if non-NULL, else
 * only counts. Returns the number of union entries. */
static size_t merge_column(const gdr_csc *a, double alpha, const gdr_csc *b, double beta, int j,
                           int *crow, double *cval)
{
  int pa = a->colptr[j], ea = a->colptr[j + 1];
  int pb = b->colptr[j], eb = b->colptr[j + 1];
  size_t q = 0;
  while (pa < ea || pb < eb) {
    int ra = pa < ea ? a->rowidx[pa] : INT_MAX;
    int rb = pb < eb ? b->rowidx[pb] : INT_MAX;
    int r = ra < rb ? ra : rb;
    double v = 0.0;
    if (ra == r) {
      v += alpha * a->val[pa++];
    }
    if (rb == r) {
      v += beta * b->val[pb++];
    }
    if (crow) {
      crow[q] = r;
      cval[q] = v;
    }
    q++;
  }
  return q;
}

int gdr_csc_add(const gdr_csc *a, double alpha, const gdr_csc *b, double beta, gdr_csc **out)
{
  *out = NULL;
  GDR_CHECK(a && b, GDR_ERR_ARG, "NULL matrix");
  GDR_CHECK(a->n == b->n, GDR_ERR_ARG, "orders differ: %d vs %d", a->n, b->n);
  GDR_CHECK(a->symmetric_upper && b->symmetric_upper, GDR_ERR_ARG,
            "gdr_csc_add needs upper-symmetric matrices");
  size_t total = 0;
  for (int j = 0; j < a->n; j++) {
    total += merge_column(a, alpha, b, beta, j, NULL, NULL);
  }
  gdr_csc *c = NULL;
  GDR_CALL(gdr_csc_create(a->n, total, &c));
  size_t q = 0;
  for (int j = 0; j < a->n; j++) {
    q += merge_column(a, alpha, b, beta, j, c->rowidx + q, c->val + q);
    c->colptr[j + 1] = (int)q;
  }
  *out = c;
  return 0;
}

int gdr_csc_add_values(const gdr_csc *a, double alpha, const gdr_csc *b, double beta,
                       gdr_csc *c)
{
  GDR_CHECK(a && b && c, GDR_ERR_ARG, "NULL matrix");
  GDR_CHECK(a->n == b->n && a->n == c->n, GDR_ERR_ARG, "orders differ: %d, %d, %d", a->n, b->n,
            c->n);
  for (int j = 0; j < a->n; j++) {
    int pa = a->colptr[j], ea = a->colptr[j + 1];
    int pb = b->colptr[j], eb = b->colptr[j + 1];
    for (int p = c->colptr[j]; p < c->colptr[j + 1]; p++) {
      int r = c->rowidx[p];
      double v = 0.0;
      if (pa < ea && a->rowidx[pa] == r) {
        v += alpha * a->val[pa++];
      }
      if (pb < eb && b->rowidx[pb] == r) {
        v += beta * b->val[pb++];
      }
      c->val[p] = v;
    }
    GDR_CHECK(pa == ea && pb == eb, GDR_ERR_ARG,
              "column %d of the sum does not hold the union pattern of its terms", j);
  }
  return 0;
}

int gdr_csc_copy_pattern(const gdr_csc *a, gdr_csc **out)
{
  *out = NULL;
  size_t nnz = gdr_csc_nnz(a);
  gdr_csc *c = NULL;
  GDR_CALL(gdr_csc_create(a->n, nnz, &c));
  memcpy(c->colptr, a->colptr, sizeof(int) * ((size_t)a->n + 1));
  memcpy(c->rowidx, a->rowidx, sizeof(int) * nnz);
  memset(c->val, 0, sizeof(double) * nnz);
  c->symmetric_upper = a->symmetric_upper;
  *out = c;
  return 0;
}

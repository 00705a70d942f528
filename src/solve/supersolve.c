/* supersolve.c — forward and backward solves with a supernodal L L' factor, the elimination tree
 * split between workers.
 *
 * A solve with a block of a few vectors streams all of L once forward and once backward and is
 * bound by memory: on two cores one thread leaves half of the machine's memory bandwidth
 * unused, and splitting the columns of the block between threads only makes each read all of L
 * again. Splitting L does not: the supernodes below a node of the elimination tree depend only
 * on each other, so disjoint subtrees are solved at the same time, each by one worker reading
 * its own part of L (the subtree-to-processor mapping of parallel sparse Cholesky: George, Liu
 * and Ng, "Communication results for parallel sparse Cholesky factorization on a hypercube",
 * Parallel Computing 10, 1989). A nested-dissection ordering makes the top separator's two
 * halves two subtrees of nearly equal size.
 *
 * Forward (L y = b), supernode by supernode: y1 = L11^-1 y1, then the rows below, all of them
 * ancestors, get y2 -= L21 y1. A worker's subtree updates rows of its own subtree, which no other
 * worker touches, and rows of the top, which both do: those updates go to the worker's own
 * accumulator, subtracted after the workers in part order. Then the top, on one thread.
 * Backward (L' x = y): the top first, from the root down, then the parts at the same time,
 * each x1 = L11^-T (y1 - L21' x2) reading only the rows of its ancestors, already final. */
#include "supersolve.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cblas.h>

#include "girder/error.h"
#include "girder/memory.h"
#include "girder/threads.h"

struct gdr_ss_plan {
  size_t n, nsuper;
  int *part;    /* each supernode's part, or -1 in the top */
  long *tidx;   /* each row's place among the top's columns, or -1 */
  long *tcol;   /* the top's columns */
  size_t ntop;  /* columns in the top */
  int ncap;     /* columns the workspaces hold */
  double *acc[GDR_SS_PARTS]; /* ntop x ncap: a part's updates of the top's rows */
  double *w[GDR_SS_PARTS];   /* maxesize x ncap: a part's L21 y1 or gathered x2 */
};

/* ------------------------------------------------------------------ the split */

/* parent of each supernode (-1 at a root) and its entries in L */
static int tree(const gdr_ss_factor *L, long *parent, double *work)
{
  long *col2sup = malloc((L->n + 1) * sizeof *col2sup);
  GDR_CHECK(col2sup, GDR_ERR_NOMEM, "out of memory for the elimination tree of %zu equations",
            L->n);
  for (size_t s = 0; s < L->nsuper; s++) {
    for (long k = L->super[s]; k < L->super[s + 1]; k++) {
      col2sup[k] = (long)s;
    }
  }
  for (size_t s = 0; s < L->nsuper; s++) {
    const long nscol = L->super[s + 1] - L->super[s], nsrow = L->pi[s + 1] - L->pi[s];
    parent[s] = nsrow > nscol ? col2sup[L->rows[L->pi[s] + nscol]] : -1;
    work[s] = (double)nscol * (double)nsrow;
  }
  free(col2sup);
  return 0;
}

/* Largest bin of the frontier's subtrees packed largest first (the frontier sorted so, ties by
 * index) into the least loaded of GDR_SS_PARTS bins; bin[i] receives each frontier node's bin. */
static double pack(long *front, size_t nf, const double *sw, int *bin)
{
  for (size_t i = 1; i < nf; i++) {
    const long v = front[i];
    size_t k = i;
    for (; k > 0 && (sw[front[k - 1]] < sw[v] || (sw[front[k - 1]] == sw[v] && front[k - 1] > v));
         k--) {
      front[k] = front[k - 1];
    }
    front[k] = v;
  }
  double load[GDR_SS_PARTS] = {0};
  for (size_t i = 0; i < nf; i++) {
    int b = 0;
    for (int k = 1; k < GDR_SS_PARTS; k++) {
      b = load[k] < load[b] ? k : b;
    }
    bin[i] = b;
    load[b] += sw[front[i]];
  }
  double mx = 0.0;
  for (int k = 0; k < GDR_SS_PARTS; k++) {
    mx = fmax(mx, load[k]);
  }
  return mx;
}

/* the roots of the tree into front; their number */
static size_t roots(size_t nsuper, const long *parent, long *front)
{
  size_t nf = 0;
  for (size_t s = 0; s < nsuper; s++) {
    if (parent[s] < 0) {
      front[nf++] = (long)s;
    }
  }
  return nf;
}

/* front[0] (the largest) into the top, its children into the frontier */
static size_t expand(long *front, size_t nf, const long *cptr, const long *child,
                     unsigned char *top)
{
  const long s = front[0];
  top[s] = 1;
  front[0] = front[--nf];
  for (long c = cptr[s]; c < cptr[s + 1]; c++) {
    front[nf++] = child[c];
  }
  return nf;
}

/* The frontier that minimises top + largest bin (the time of a solve with one worker a part):
 * from the roots, the largest subtree moved to the top and replaced by its children, at most
 * SS_EXPAND times. part[] receives the parts; top[] marks the top. */
#define SS_EXPAND 64
static void split(size_t nsuper, const long *parent, const double *work, const double *sw,
                  const long *cptr, const long *child, long *front, int *bin, int *part,
                  unsigned char *top)
{
  size_t nf = roots(nsuper, parent, front);
  memset(top, 0, nsuper);
  double ttop = 0.0, best = INFINITY;
  int nbest = 0;
  for (int it = 0; it <= SS_EXPAND; it++) {
    double t = ttop + pack(front, nf, sw, bin);
    if (t < best) {
      best = t;
      nbest = it;
    }
    if (cptr[front[0] + 1] == cptr[front[0]]) {
      break; /* the largest is a leaf */
    }
    ttop += work[front[0]];
    nf = expand(front, nf, cptr, child, top);
  }
  /* again to the best frontier */
  nf = roots(nsuper, parent, front);
  memset(top, 0, nsuper);
  for (int it = 0; it < nbest; it++) {
    pack(front, nf, sw, bin);
    nf = expand(front, nf, cptr, child, top);
  }
  pack(front, nf, sw, bin);
  for (size_t i = 0; i < nf; i++) {
    part[front[i]] = bin[i];
  }
  for (size_t s = nsuper; s-- > 0;) {
    if (top[s]) {
      part[s] = -1;
    } else if (parent[s] >= 0 && !top[parent[s]]) {
      part[s] = part[parent[s]];
    }
  }
}

/* the children of every supernode, compressed (cptr, child), and the subtrees' entries sw */
static void children(size_t nsuper, const long *parent, const double *work, long *cptr,
                     long *child, double *sw)
{
  memset(cptr, 0, (nsuper + 2) * sizeof *cptr);
  for (size_t s = 0; s < nsuper; s++) {
    sw[s] = 0.0;
    if (parent[s] >= 0) {
      cptr[parent[s] + 2]++;
    }
  }
  for (size_t s = 0; s < nsuper; s++) {
    cptr[s + 2] += cptr[s + 1];
  }
  for (size_t s = 0; s < nsuper; s++) {
    sw[s] += work[s]; /* children first: their indices are smaller */
    if (parent[s] >= 0) {
      sw[parent[s]] += sw[s];
      child[cptr[parent[s] + 1]++] = (long)s;
    }
  }
}

static int plan_tables(const gdr_ss_factor *L, gdr_ss_plan *p)
{
  const size_t ns = L->nsuper;
  long *parent = malloc((ns + 1) * sizeof *parent), *cptr = malloc((ns + 2) * sizeof *cptr);
  long *child = malloc((ns + 1) * sizeof *child), *front = malloc((ns + 1) * sizeof *front);
  double *work = malloc((ns + 1) * sizeof *work), *sw = malloc((ns + 1) * sizeof *sw);
  int *bin = malloc((ns + 1) * sizeof *bin);
  unsigned char *top = malloc(ns + 1);
  int rc = 0;
  GDR_CHECK_GOTO(rc, done, parent && cptr && child && front && work && sw && bin && top,
                 GDR_ERR_NOMEM, "out of memory for the split of %zu supernodes", ns);
  GDR_CALL_GOTO(rc, done, tree(L, parent, work));
  children(ns, parent, work, cptr, child, sw);
  split(ns, parent, work, sw, cptr, child, front, bin, p->part, top);
  for (size_t s = 0; s < ns; s++) {
    for (long k = L->super[s]; k < L->super[s + 1] && top[s]; k++) {
      p->tidx[k] = (long)p->ntop;
      p->tcol[p->ntop++] = k;
    }
  }
done:
  free(parent);
  free(cptr);
  free(child);
  free(front);
  free(work);
  free(sw);
  free(bin);
  free(top);
  return rc;
}

int gdr_ss_plan_create(const gdr_ss_factor *L, gdr_ss_plan **out)
{
  GDR_CHECK(L && out && L->n > 0, GDR_ERR_ARG, "no factor to plan a solve on");
  gdr_ss_plan *p = calloc(1, sizeof *p);
  GDR_CHECK(p, GDR_ERR_NOMEM, "out of memory");
  p->n = L->n;
  p->nsuper = L->nsuper;
  p->part = malloc((L->nsuper + 1) * sizeof *p->part);
  p->tidx = malloc((L->n + 1) * sizeof *p->tidx);
  p->tcol = malloc((L->n + 1) * sizeof *p->tcol);
  int rc = 0;
  GDR_CHECK_GOTO(rc, fail, p->part && p->tidx && p->tcol, GDR_ERR_NOMEM,
                 "out of memory for the split of %zu equations", L->n);
  for (size_t k = 0; k < L->n; k++) {
    p->tidx[k] = -1;
  }
  GDR_CALL_GOTO(rc, fail, plan_tables(L, p));
  *out = p;
  return 0;
fail:
  gdr_ss_plan_destroy(&p);
  return rc;
}

void gdr_ss_plan_destroy(gdr_ss_plan **pp)
{
  if (!pp || !*pp) {
    return;
  }
  gdr_ss_plan *p = *pp;
  for (int k = 0; k < GDR_SS_PARTS; k++) {
    free(p->acc[k]);
    free(p->w[k]);
  }
  free(p->part);
  free(p->tidx);
  free(p->tcol);
  free(p);
  *pp = NULL;
}

int gdr_ss_plan_reserve(gdr_ss_plan *p, int nc, size_t maxesize)
{
  if (nc <= p->ncap) {
    return 0;
  }
  for (int k = 0; k < GDR_SS_PARTS; k++) {
    free(p->acc[k]);
    free(p->w[k]);
    p->acc[k] = malloc((p->ntop * (size_t)nc + 1) * sizeof(double));
    p->w[k] = malloc((maxesize * (size_t)nc + 1) * sizeof(double));
    if (!p->acc[k] || !p->w[k]) {
      p->ncap = 0;
      return gdr_error_push(GDR_ERR_NOMEM, __func__, __FILE__, __LINE__,
                            "out of memory for a solve of %d columns", nc);
    }
  }
  p->ncap = nc;
  return 0;
}

/* ------------------------------------------------------------------ the solves */

/* y1 = L11^-1 y1, W = L21 y1 (nr x nc): forward at supernode s; returns nr */
static int forward_at(const gdr_ss_factor *L, size_t s, double *Y, int nc, double *W)
{
  const long k1 = L->super[s], nscol = L->super[s + 1] - k1, nsrow = L->pi[s + 1] - L->pi[s];
  const int nr = (int)(nsrow - nscol);
  const double *Ls = L->x + L->px[s];
  cblas_dtrsm(CblasColMajor, CblasLeft, CblasLower, CblasNoTrans, CblasNonUnit, (int)nscol, nc,
              1.0, Ls, (int)nsrow, Y + k1, (int)L->n);
  if (nr > 0) {
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, nr, nc, (int)nscol, 1.0, Ls + nscol,
                (int)nsrow, Y + k1, (int)L->n, 0.0, W, nr);
  }
  return nr;
}

/* x1 = L11^-T (y1 - L21' x2): backward at supernode s, x2 gathered into W */
static void backward_at(const gdr_ss_factor *L, size_t s, double *Y, int nc, double *W)
{
  const long k1 = L->super[s], nscol = L->super[s + 1] - k1, nsrow = L->pi[s + 1] - L->pi[s];
  const int nr = (int)(nsrow - nscol);
  const double *Ls = L->x + L->px[s];
  const long *rows = L->rows + L->pi[s] + nscol;
  if (nr > 0) {
    for (int c = 0; c < nc; c++) {
      const double *y = Y + (size_t)c * L->n;
      double *w = W + (size_t)c * (size_t)nr;
      for (int i = 0; i < nr; i++) {
        w[i] = y[rows[i]];
      }
    }
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, (int)nscol, nc, nr, -1.0, Ls + nscol,
                (int)nsrow, W, nr, 1.0, Y + k1, (int)L->n);
  }
  cblas_dtrsm(CblasColMajor, CblasLeft, CblasLower, CblasTrans, CblasNonUnit, (int)nscol, nc, 1.0,
              Ls, (int)nsrow, Y + k1, (int)L->n);
}

/* y2 -= W at the rows below supernode s's diagonal block */
static void scatter_sub(const gdr_ss_factor *L, size_t s, double *Y, int nc, const double *W,
                        int nr)
{
  const long *rows = L->rows + L->pi[s] + (L->super[s + 1] - L->super[s]);
  for (int c = 0; c < nc; c++) {
    double *y = Y + (size_t)c * L->n;
    const double *w = W + (size_t)c * (size_t)nr;
    for (int i = 0; i < nr; i++) {
      y[rows[i]] -= w[i];
    }
  }
}

void gdr_ss_lsolve_sparse(const gdr_ss_factor *L, double *Y, int nc, double *W)
{
  for (size_t s = 0; s < L->nsuper; s++) {
    const size_t k1 = (size_t)L->super[s], k2 = (size_t)L->super[s + 1];
    int zero = 1;
    for (int c = 0; c < nc && zero; c++) {
      const double *y = Y + (size_t)c * L->n;
      for (size_t k = k1; k < k2 && zero; k++) {
        zero = y[k] == 0.0;
      }
    }
    if (zero) {
      continue;
    }
    scatter_sub(L, s, Y, nc, W, forward_at(L, s, Y, nc, W));
  }
}

typedef struct ss_job {
  const gdr_ss_factor *L;
  gdr_ss_plan *p;
  double *Y;
  int nc, first, stride; /* parts first, first + stride, ... */
  int backward;
} ss_job;

/* a part's forward solve: its rows in Y, the top's rows in its accumulator */
static void part_forward(const ss_job *j, int part)
{
  const gdr_ss_factor *L = j->L;
  gdr_ss_plan *p = j->p;
  double *acc = p->acc[part], *W = p->w[part];
  memset(acc, 0, p->ntop * (size_t)j->nc * sizeof *acc);
  for (size_t s = 0; s < L->nsuper; s++) {
    if (p->part[s] != part) {
      continue;
    }
    const int nr = forward_at(L, s, j->Y, j->nc, W);
    const long *rows = L->rows + L->pi[s] + (L->super[s + 1] - L->super[s]);
    for (int c = 0; c < j->nc; c++) {
      double *y = j->Y + (size_t)c * L->n, *a = acc + (size_t)c * p->ntop;
      const double *w = W + (size_t)c * (size_t)nr;
      for (int i = 0; i < nr; i++) {
        const long t = p->tidx[rows[i]];
        if (t >= 0) {
          a[t] += w[i];
        } else {
          y[rows[i]] -= w[i];
        }
      }
    }
  }
}

static void part_backward(const ss_job *j, int part)
{
  for (size_t s = j->L->nsuper; s-- > 0;) {
    if (j->p->part[s] == part) {
      backward_at(j->L, s, j->Y, j->nc, j->p->w[part]);
    }
  }
}

static int part_worker(void *arg)
{
  const ss_job *j = arg;
  for (int part = j->first; part < GDR_SS_PARTS; part += j->stride) {
    if (j->backward) {
      part_backward(j, part);
    } else {
      part_forward(j, part);
    }
  }
  return 0;
}

static int parts(const gdr_ss_factor *L, gdr_ss_plan *p, double *Y, int nc, int nthreads,
                 int backward)
{
  int nt = nthreads < 1 ? 1 : nthreads > GDR_SS_PARTS ? GDR_SS_PARTS : nthreads;
  ss_job job[GDR_SS_PARTS];
  for (int k = 0; k < nt; k++) {
    job[k] = (ss_job){L, p, Y, nc, k, nt, backward};
  }
  GDR_CALL(gdr_threads_run(nt, part_worker, job, sizeof job[0]));
  return 0;
}

/* the top, forward: the parts' accumulated updates first, in part order, then its supernodes */
static void top_forward(const gdr_ss_factor *L, gdr_ss_plan *p, double *Y, int nc)
{
  for (int part = 0; part < GDR_SS_PARTS; part++) {
    for (int c = 0; c < nc; c++) {
      double *y = Y + (size_t)c * L->n;
      const double *a = p->acc[part] + (size_t)c * p->ntop;
      for (size_t t = 0; t < p->ntop; t++) {
        y[p->tcol[t]] -= a[t];
      }
    }
  }
  double *W = p->w[0];
  for (size_t s = 0; s < L->nsuper; s++) {
    if (p->part[s] >= 0) {
      continue;
    }
    scatter_sub(L, s, Y, nc, W, forward_at(L, s, Y, nc, W));
  }
}

int gdr_ss_solve(const gdr_ss_factor *L, gdr_ss_plan *p, double *Y, int nc, int nthreads)
{
  GDR_CHECK(L && p && Y && L->n == p->n && L->nsuper == p->nsuper, GDR_ERR_ARG,
            "solve with a plan made for another factor");
  GDR_CHECK(nc >= 1 && nc <= p->ncap, GDR_ERR_ARG,
            "solve of %d columns with room for %d", nc, p->ncap);
  GDR_CALL(parts(L, p, Y, nc, nthreads, 0));
  top_forward(L, p, Y, nc);
  for (size_t s = L->nsuper; s-- > 0;) {
    if (p->part[s] < 0) {
      backward_at(L, s, Y, nc, p->w[0]);
    }
  }
  GDR_CALL(parts(L, p, Y, nc, nthreads, 1));
  return 0;
}

/* passage_corr.c — stresses of the static-correction fields, thresholded and stored as runs of
 * rows (passage_corr.h). The fields are evaluated a chunk at a time through the element stress
 * operators; the field range is split between threads, each filling its own part. */
#include "passage_corr.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "girder/error.h"
#include "girder/memory.h"
#include "girder/shell.h"
#include "girder/threads.h"
#include "core/simd.h"

#define PSG_CORR_CHUNK 16 /* fields evaluated per pass [-] */

struct psg_corr_part {
  int f0, f1;         /* fields f0 .. f1-1 */
  psg_corr_run *runs; /* runs of the part's fields, field by field */
  size_t nrun, caprun;
  size_t *roff; /* f1 - f0 + 1: first run of each field */
  float *val;   /* values, field by field */
  size_t nval;
  size_t *voff; /* f1 - f0: first value of each field */
};

typedef struct part_job {
  psg_corr_part *p;
  const gdr_modalstress *ms;
  const double *R;
  int nd;
  double tol;
  const unsigned char *keep;
} part_job;

static int push_run(psg_corr_part *p, int row0, int len, size_t voff)
{
  if (p->nrun == p->caprun) {
    size_t cap = p->caprun ? 2 * p->caprun : 1024;
    psg_corr_run *r = realloc(p->runs, cap * sizeof *r);
    GDR_CHECK(r, GDR_ERR_NOMEM, "*PASSAGE: out of memory for correction stresses");
    p->runs = r;
    p->caprun = cap;
  }
  p->runs[p->nrun++] = (psg_corr_run){row0, len, voff};
  return 0;
}

/* Runs of one evaluated field col (nrow values) appended to the part. */
static int store_field(psg_corr_part *p, const double *col, int nrow, double tol,
                       const unsigned char *keep)
{
  double peak = 0.0;
  for (int r = 0; r < nrow; r++) {
    double a = fabs(col[r]);
    peak = a > peak ? a : peak; /* fmax without the libm call: NaN leaves peak alike */
  }
  double thr = tol * peak;
  size_t v0 = p->nval;
  int r = 0;
  for (;;) {
    while (r < nrow && !(fabs(col[r]) > thr) && !(keep && keep[r])) {
      r++;
    }
    if (r == nrow) {
      break;
    }
    int start = r, last = r; /* last kept row of the run */
    for (r++; r < nrow && r - last < PSG_CORR_GAP; r++) {
      if (fabs(col[r]) > thr || (keep && keep[r])) {
        last = r;
      }
    }
    int len = last + 1 - start;
    GDR_CALL(push_run(p, start, len, p->nval - v0));
    for (int i = 0; i < len; i++) {
      p->val[p->nval + (size_t)i] = (float)col[start + i];
    }
    p->nval += (size_t)len;
    r = last + 1;
  }
  return 0;
}

static int part_worker(void *arg)
{
  part_job *j = arg;
  psg_corr_part *p = j->p;
  const gdr_modalstress *ms = j->ms;
  int nrow = ms->nlive, nd = j->nd, nfp = p->f1 - p->f0;
  size_t cap = (size_t)nrow * (size_t)nfp + 1; /* reserved; only what is written is touched */
  p->val = gdr_mem_alloc(sizeof(float) * cap);
  p->roff = malloc(sizeof(size_t) * ((size_t)nfp + 1));
  p->voff = malloc(sizeof(size_t) * ((size_t)nfp + 1));
  double *tmp = gdr_mem_alloc(sizeof(double) * (size_t)nrow * PSG_CORR_CHUNK);
  double *wk = malloc(sizeof(double) * (size_t)ms->ncol * PSG_CORR_CHUNK);
  double *ut = gdr_mem_alloc(sizeof(double) * (size_t)nd * PSG_CORR_CHUNK);
  int rc = 0;
  GDR_CHECK_GOTO(rc, done, p->val && p->roff && p->voff && tmp && wk && ut, GDR_ERR_NOMEM,
                 "*PASSAGE: out of memory for correction stresses");
  for (int f0 = p->f0; f0 < p->f1; f0 += PSG_CORR_CHUNK) {
    int nb = p->f1 - f0 < PSG_CORR_CHUNK ? p->f1 - f0 : PSG_CORR_CHUNK;
    /* fields of the chunk row-major: an element's gather then reads contiguous memory */
    for (int g0 = 0; g0 < nd; g0 += 512) {
      int g1 = g0 + 512 < nd ? g0 + 512 : nd;
      for (int b = 0; b < nb; b++) {
        const double *rf = j->R + (size_t)(f0 + b) * (size_t)nd;
        for (int g = g0; g < g1; g++) {
          ut[(size_t)g * nb + b] = rf[g];
        }
      }
    }
    gdr_modalstress_apply_live_rowmajor(ms, nb, ut, tmp, (size_t)nrow, wk);
    for (int b = 0; b < nb; b++) {
      int k = f0 + b - p->f0;
      p->roff[k] = p->nrun;
      p->voff[k] = p->nval;
      GDR_CALL_GOTO(rc, done, store_field(p, tmp + (size_t)b * nrow, nrow, j->tol, j->keep));
    }
  }
  p->roff[nfp] = p->nrun;
  p->voff[nfp] = p->nval;
done:
  free(tmp);
  free(wk);
  free(ut);
  return rc;
}

void psg_corr_free(psg_corr *c)
{
  for (int k = 0; c->parts && k < c->nparts; k++) { /* parts may be what failed */
    free(c->parts[k].runs);
    free(c->parts[k].roff);
    free(c->parts[k].val);
    free(c->parts[k].voff);
  }
  free(c->parts);
  free(c->nrun);
  free((void *)c->run);
  free((void *)c->val);
  memset(c, 0, sizeof *c);
}

int psg_corr_build(psg_corr *c, const gdr_modalstress *ms, const double *R, int nd, int nf,
                   double tol, const unsigned char *keep, int nthreads)
{
  memset(c, 0, sizeof *c);
  c->nf = nf;
  c->nrow = ms->nlive;
  int np = nthreads < 1 ? 1 : nthreads > GDR_THREADS_MAX ? GDR_THREADS_MAX : nthreads;
  if (np > nf) {
    np = nf > 0 ? nf : 1;
  }
  c->nparts = np;
  c->parts = calloc((size_t)np, sizeof *c->parts);
  c->nrun = calloc((size_t)nf + 1, sizeof *c->nrun);
  c->run = calloc((size_t)nf + 1, sizeof *c->run);
  c->val = calloc((size_t)nf + 1, sizeof *c->val);
  int rc = 0;
  GDR_CHECK_GOTO(rc, fail, c->parts && c->nrun && c->run && c->val, GDR_ERR_NOMEM,
                 "*PASSAGE: out of memory for %d correction fields", nf);
  part_job job[GDR_THREADS_MAX];
  for (int k = 0; k < np; k++) {
    c->parts[k].f0 = (int)((long)nf * k / np);
    c->parts[k].f1 = (int)((long)nf * (k + 1) / np);
    job[k] = (part_job){&c->parts[k], ms, R, nd, tol, keep};
  }
  GDR_CALL_GOTO(rc, fail, gdr_threads_run(np, part_worker, job, sizeof job[0]));
  for (int k = 0; k < np; k++) {
    const psg_corr_part *p = &c->parts[k];
    for (int f = p->f0; f < p->f1; f++) {
      int i = f - p->f0;
      c->nrun[f] = (int)(p->roff[i + 1] - p->roff[i]);
      c->run[f] = p->runs + p->roff[i];
      c->val[f] = p->val + p->voff[i];
    }
    c->nval += p->nval;
  }
  return 0;
fail:
  psg_corr_free(c);
  return rc;
}

int psg_corr_first_run(const psg_corr *c, int f, int r)
{
  const psg_corr_run *run = c->run[f];
  int lo = 0, hi = c->nrun[f];
  while (lo < hi) {
    int mid = lo + (hi - lo) / 2;
    if (run[mid].row0 + run[mid].len <= r) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  return lo;
}

double psg_corr_at(const psg_corr *c, int f, int r)
{
  int k = psg_corr_first_run(c, f, r);
  if (k < c->nrun[f] && c->run[f][k].row0 <= r) {
    const psg_corr_run *q = &c->run[f][k];
    return c->val[f][q->voff + (size_t)(r - q->row0)];
  }
  return 0.0;
}

GDR_SIMD_CLONES
void psg_corr_axpy(const psg_corr *c, int f, int k, int r0, int nr, double a, double *col)
{
  const psg_corr_run *run = c->run[f];
  const float *val = c->val[f];
  int r1 = r0 + nr;
  for (; k < c->nrun[f] && run[k].row0 < r1; k++) {
    int lo = run[k].row0 > r0 ? run[k].row0 : r0;
    int hi = run[k].row0 + run[k].len < r1 ? run[k].row0 + run[k].len : r1;
    const float *v = val + run[k].voff + (size_t)(lo - run[k].row0);
    double *y = col + (lo - r0);
    for (int i = 0; i < hi - lo; i++) {
      y[i] += a * (double)v[i];
    }
  }
}

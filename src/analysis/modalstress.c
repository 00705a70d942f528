/* modalstress.c — per-element stress operators B_e (18 x 24, 18 x 48 with S8R) from gdr_shell_stress on unit
 * displacements, and the stresses of many fields as one small dgemm per element (the
 * "modal stress" approach of mode superposition: Clough & Penzien, Dynamics of Structures,
 * ch. 12; sigma = sum_j q_j sigma_j with sigma_j computed once). */
#include "girder/modalstress.h"

#include <cblas.h>
#include <stdlib.h>
#include <string.h>

#include "girder/assembly.h"
#include "girder/error.h"
#include "girder/memory.h"
#include "girder/shell.h"

void gdr_modalstress_destroy(gdr_modalstress **ms)
{
  if (!ms || !*ms) {
    return;
  }
  free((*ms)->order);
  free((*ms)->block);
  free((*ms)->xc);
  free((*ms)->B);
  free((*ms)->dofs);
  free((*ms)->live);
  free((*ms)->full);
  free((*ms)->eoff);
  free(*ms);
  *ms = NULL;
}

typedef struct keyed {
  double x;
  int e;
} keyed;

static int cmp_keyed(const void *a, const void *b)
{
  const keyed *p = a, *q = b;
  if (p->x != q->x) {
    return p->x < q->x ? -1 : 1;
  }
  return (p->e > q->e) - (p->e < q->e);
}

/* Row block k for element e: its operator from 24 unit displacements, the rows any
 * displacement can make nonzero kept (exact zeros: ZZ of a horizontal element, and its
 * transverse shear at the faces) as live rows from ms->nlive on. Failures name the element. */
static int build_block(const gdr_model *model, gdr_modalstress *ms, int k, int e)
{
  const gdr_element *el = &model->elems[e];
  const int NC = ms->ncol;
  double X[GDR_ELEM_MAXNODES][3], op[GDR_SHELL_MAXDOF][3][6];
  gdr_shell_props p;
  gdr_assembly_elem_coords(model, e, X);
  gdr_assembly_elem_props(model, e, &p);
  memset(op, 0, sizeof op);
  int rc = gdr_shell_stress_operator(el->type, (const double(*)[3])X, &p, op);
  if (rc < 0) {
    char where[600];
    return gdr_error_push(rc, __func__, __FILE__, __LINE__, "stress operator of element %d (%s)",
                          el->id, gdr_model_elem_where(model, e, where, sizeof where));
  }
  double Bf[GDR_MS_ROWS * GDR_SHELL_MAXDOF]; /* all 18 rows, column-major */
  for (int d = 0; d < NC; d++) {
    for (int s = 0; s < 3; s++) {
      memcpy(Bf + (size_t)d * GDR_MS_ROWS + 6 * s, op[d][s], 6 * sizeof(double));
    }
    /* the columns past an element's nodes (an S3's fourth, a 4-node element's fifth to eighth
     * in a model with S8R) are zero: they gather its first node's DOFs */
    int a = d / 6 < gdr_elem_nnodes(el->type) ? d / 6 : 0;
    ms->dofs[(size_t)k * NC + d] = 6 * el->node[a] + d % 6;
  }
  ms->eoff[k] = ms->nlive;
  int nl = 0, rows[GDR_MS_ROWS];
  for (int i = 0; i < GDR_MS_ROWS; i++) {
    int any = 0;
    for (int d = 0; d < NC && !any; d++) {
      any = Bf[(size_t)d * GDR_MS_ROWS + i] != 0.0;
    }
    ms->live[(size_t)k * GDR_MS_ROWS + i] = any ? ms->nlive + nl : -1;
    if (any) {
      ms->full[ms->nlive + nl] = k * GDR_MS_ROWS + i;
      rows[nl++] = i;
    }
  }
  double *Be = ms->B + (size_t)ms->nlive * NC;
  for (int d = 0; d < NC; d++) {
    for (int i = 0; i < nl; i++) {
      Be[(size_t)d * nl + i] = Bf[(size_t)d * GDR_MS_ROWS + rows[i]];
    }
  }
  ms->nlive += nl;
  return 0;
}

int gdr_modalstress_restrict(gdr_modalstress *ms, const unsigned char *keep)
{
  const int NC = ms->ncol;
  int nlive = 0;
  for (int k = 0; k < ms->nelems; k++) {
    const int l0 = ms->eoff[k], nl = ms->eoff[k + 1] - l0;
    const double *Bo = ms->B + (size_t)l0 * NC; /* the block's rows before */
    int rows[GDR_MS_ROWS], nk = 0;
    for (int i = 0; i < GDR_MS_ROWS; i++) {
      const int r = k * GDR_MS_ROWS + i, l = ms->live[r];
      if (l >= 0 && keep[r]) {
        rows[nk++] = l - l0;
      }
    }
    /* in place: the block moves down to nlive (<= l0) and shrinks; its rows are read before
     * they are overwritten, d by d, since nlive + d nk + i <= l0 + d nl + rows[i] */
    double *Bn = ms->B + (size_t)nlive * NC;
    for (int d = 0; d < NC; d++) {
      for (int i = 0; i < nk; i++) {
        Bn[(size_t)d * nk + i] = Bo[(size_t)d * nl + rows[i]];
      }
    }
    ms->eoff[k] = nlive;
    for (int i = 0, j = 0; i < GDR_MS_ROWS; i++) {
      const int r = k * GDR_MS_ROWS + i;
      if (ms->live[r] >= 0 && keep[r]) {
        ms->live[r] = nlive + j;
        ms->full[nlive + j] = r;
        j++;
      } else {
        ms->live[r] = -1;
      }
    }
    nlive += nk;
  }
  ms->eoff[ms->nelems] = nlive;
  ms->nlive = nlive;
  return 0;
}

int gdr_modalstress_create(const gdr_model *model, gdr_modalstress **out)
{
  *out = NULL;
  int ne = model->nelems, rc = 0;
  GDR_CHECK(ne > 0, GDR_ERR_ARG, "stress fields: the model has no elements");
  gdr_modalstress *ms = calloc(1, sizeof *ms);
  keyed *kx = malloc(sizeof(keyed) * (size_t)ne);
  GDR_CHECK_GOTO(rc, fail, ms && kx, GDR_ERR_NOMEM, "stress fields: out of memory");
  ms->nelems = ne;
  ms->nrow = GDR_MS_ROWS * ne;
  ms->ncol = GDR_SHELL_NDOF;
  for (int e = 0; e < ne; e++) {
    if (model->elems[e].type == GDR_ELEM_S8R) {
      ms->ncol = GDR_SHELL_MAXDOF;
    }
  }
  const int NC = ms->ncol;
  ms->order = malloc(sizeof(int) * (size_t)ne);
  ms->block = malloc(sizeof(int) * (size_t)ne);
  ms->xc = malloc(sizeof(double) * (size_t)ne);
  ms->B = gdr_mem_alloc(sizeof(double) * (size_t)ne * GDR_MS_ROWS * NC);
  ms->dofs = malloc(sizeof(int) * (size_t)ne * NC);
  ms->live = malloc(sizeof(int) * (size_t)ms->nrow);
  ms->full = malloc(sizeof(int) * (size_t)ms->nrow);
  ms->eoff = malloc(sizeof(int) * ((size_t)ne + 1));
  GDR_CHECK_GOTO(rc, fail,
                 ms->order && ms->block && ms->xc && ms->B && ms->dofs && ms->live && ms->full &&
                     ms->eoff,
                 GDR_ERR_NOMEM, "stress fields: out of memory for %d elements", ne);
  for (int e = 0; e < ne; e++) {
    const gdr_element *el = &model->elems[e];
    const int nc = gdr_elem_ncorners(el->type);
    double x = 0.0;
    for (int a = 0; a < nc; a++) { /* the corners' mean (an S8R's midside nodes left out) */
      x += (nc == 4 ? 0.25 : 1.0 / 3.0) * model->nodes[el->node[a]].x[0];
    }
    kx[e] = (keyed){x, e};
  }
  qsort(kx, (size_t)ne, sizeof(keyed), cmp_keyed);
  for (int k = 0; k < ne; k++) {
    int e = kx[k].e;
    ms->order[k] = e;
    ms->block[e] = k;
    ms->xc[k] = kx[k].x;
    GDR_CALL_GOTO(rc, fail, build_block(model, ms, k, e));
  }
  ms->eoff[ne] = ms->nlive;
  free(kx);
  *out = ms;
  return 0;
fail:
  free(kx);
  gdr_modalstress_destroy(&ms);
  return rc;
}

/* Element k's live rows of nf fields: work (24 x nf) gathered from U (column-major, ldu) or Ut
 * (row-major, nf per DOF), then S (nlive_k x nf, lds) = B_k work. */
static void apply_elem(const gdr_modalstress *ms, int k, int nf, const double *U, size_t ldu,
                       int rowmajor, double *S, size_t lds, double *work)
{
  const int NC = ms->ncol;
  const int *dof = ms->dofs + (size_t)k * NC;
  if (rowmajor) {
    for (int d = 0; d < NC; d++) {
      const double *u = U + (size_t)dof[d] * (size_t)nf;
      for (int f = 0; f < nf; f++) {
        work[(size_t)f * NC + d] = u[f];
      }
    }
  } else {
    for (int f = 0; f < nf; f++) {
      const double *u = U + (size_t)f * ldu;
      double *w = work + (size_t)f * NC;
      for (int d = 0; d < NC; d++) {
        w[d] = u[dof[d]];
      }
    }
  }
  int nl = ms->eoff[k + 1] - ms->eoff[k];
  if (nl > 0) {
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, nl, nf, NC, 1.0,
                ms->B + (size_t)ms->eoff[k] * NC, nl, work, NC, 0.0, S,
                (int)lds);
  }
}

void gdr_modalstress_apply(const gdr_modalstress *ms, int nf, const double *U, size_t ldu,
                           double *S, size_t lds, double *work)
{
  double *sl = work + (size_t)ms->ncol * nf; /* the element's live rows */
  for (int k = 0; k < ms->nelems; k++) {
    apply_elem(ms, k, nf, U, ldu, 0, sl, GDR_MS_ROWS, work);
    const int *live = ms->live + (size_t)k * GDR_MS_ROWS;
    int l0 = ms->eoff[k];
    for (int f = 0; f < nf; f++) {
      double *out = S + (size_t)f * lds + (size_t)k * GDR_MS_ROWS;
      for (int i = 0; i < GDR_MS_ROWS; i++) {
        out[i] = live[i] >= 0 ? sl[(size_t)f * GDR_MS_ROWS + (size_t)(live[i] - l0)] : 0.0;
      }
    }
  }
}

void gdr_modalstress_apply_live(const gdr_modalstress *ms, int nf, const double *U, size_t ldu,
                                double *S, size_t lds, double *work)
{
  for (int k = 0; k < ms->nelems; k++) {
    apply_elem(ms, k, nf, U, ldu, 0, S + ms->eoff[k], lds, work);
  }
}

void gdr_modalstress_apply_live_rowmajor(const gdr_modalstress *ms, int nf, const double *Ut,
                                         double *S, size_t lds, double *work)
{
  for (int k = 0; k < ms->nelems; k++) {
    apply_elem(ms, k, nf, Ut, 0, 1, S + ms->eoff[k], lds, work);
  }
}

/* deckgeom.c — the loaded deck seen from above: a bucket grid of the elements' plan boxes, the
 * element under a point (inverse bilinear map by Newton's method), the clipping of a segment to
 * a convex quadrilateral (Cyrus & Beck, "Generalized two- and three-dimensional clipping",
 * Computers & Graphics 3, 1978) and the crossings of a segment with element edges. */
#include "deckgeom.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "girder/error.h"

#define GEOM_MAX_CELLS 4000000 /* cells of the grid: 32 MB of bucket starts at most [-] */
#define NEWTON_ITER 30         /* Newton steps of the inverse map [-] */
#define INSIDE_TOL 1e-9        /* |xi|, |eta| <= 1 + this is inside [-] */
#define PLAN_STRAIGHT_TOL 1e-6 /* an S8R's midside node off its chord in plan, of the edge [-] */

static const double XI[4] = {-1.0, 1.0, 1.0, -1.0}, ETA[4] = {-1.0, -1.0, 1.0, 1.0};

/* the plan corners of element e; returns their number (3 for an S3, else 4; an S8R's midside
 * nodes lie on its plan edges, psg_deckgeom_create) */
static int corners(const gdr_model *m, int e, double c[4][2])
{
  int nv = gdr_elem_ncorners(m->elems[e].type);
  for (int k = 0; k < nv; k++) {
    const double *x = m->nodes[m->elems[e].node[k]].x;
    c[k][0] = x[0];
    c[k][1] = x[1];
  }
  return nv;
}

/* twice the signed plan area of a triangle or quadrilateral [m^2] */
static double area2(const double c[4][2], int nv)
{
  if (nv == 3) {
    return (c[1][0] - c[0][0]) * (c[2][1] - c[0][1]) - (c[2][0] - c[0][0]) * (c[1][1] - c[0][1]);
  }
  return (c[2][0] - c[0][0]) * (c[3][1] - c[1][1]) - (c[3][0] - c[1][0]) * (c[2][1] - c[0][1]);
}

static int cmp_double(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* the plan box of the elements, their median size and the levels' tolerance */
static int extent(psg_deckgeom *g, double *x1, double *y1)
{
  const gdr_model *m = g->m;
  double *sz = malloc(sizeof(double) * ((size_t)g->ne + 1));
  GDR_CHECK(sz, GDR_ERR_NOMEM, "deck geometry: out of memory");
  double zmin = HUGE_VAL, zmax = -HUGE_VAL;
  g->x0 = g->y0 = HUGE_VAL;
  *x1 = *y1 = -HUGE_VAL;
  for (int k = 0; k < g->ne; k++) {
    double c[4][2];
    int nv = corners(m, g->elem[k], c);
    double a = fabs(area2(c, nv)) * 0.5;
    if (!(a > 0.0)) {
      free(sz);
      return gdr_error_push(GDR_ERR_ARG, __func__, __FILE__, __LINE__,
                            "lane load: element %d has no area seen from above (a vertical wall "
                            "cannot carry a lane)",
                            m->elems[g->elem[k]].id);
    }
    sz[k] = sqrt(a);
    for (int q = 0; q < nv; q++) {
      g->x0 = fmin(g->x0, c[q][0]);
      g->y0 = fmin(g->y0, c[q][1]);
      *x1 = fmax(*x1, c[q][0]);
      *y1 = fmax(*y1, c[q][1]);
      double z = m->nodes[m->elems[g->elem[k]].node[q]].x[2];
      zmin = fmin(zmin, z);
      zmax = fmax(zmax, z);
    }
  }
  qsort(sz, (size_t)g->ne, sizeof(double), cmp_double);
  g->size = sz[g->ne / 2];
  free(sz);
  g->ztol = 1e-6 * fmax(1.0, zmax - zmin);
  return 0;
}

/* the cells of the plan box [xa, xb] x [ya, yb], clamped to the grid */
static void cell_range(const psg_deckgeom *g, double xa, double xb, double ya, double yb, int r[4])
{
  double f[4] = {(xa - g->x0) / g->cell, (xb - g->x0) / g->cell, (ya - g->y0) / g->cell,
                 (yb - g->y0) / g->cell};
  int lim[4] = {g->gx - 1, g->gx - 1, g->gy - 1, g->gy - 1};
  for (int k = 0; k < 4; k++) {
    double v = floor(f[k]);
    r[k] = v < 0 ? 0 : v > lim[k] ? lim[k] : (int)v;
  }
}

/* the plan box of element e, widened by a margin that keeps points on its edges inside */
static void elem_box(const psg_deckgeom *g, int e, double b[4])
{
  double c[4][2], d = 1e-9 * g->size;
  int nv = corners(g->m, e, c);
  b[0] = b[2] = HUGE_VAL;
  b[1] = b[3] = -HUGE_VAL;
  for (int q = 0; q < nv; q++) {
    b[0] = fmin(b[0], c[q][0] - d);
    b[1] = fmax(b[1], c[q][0] + d);
    b[2] = fmin(b[2], c[q][1] - d);
    b[3] = fmax(b[3], c[q][1] + d);
  }
}

/* the buckets: count, then fill (CSR) */
static int fill_buckets(psg_deckgeom *g)
{
  size_t nc = (size_t)g->gx * (size_t)g->gy;
  g->cstart = calloc(nc + 1, sizeof(int));
  GDR_CHECK(g->cstart, GDR_ERR_NOMEM, "deck geometry: out of memory");
  for (int pass = 0; pass < 2; pass++) {
    for (int k = 0; k < g->ne; k++) {
      double b[4];
      int r[4];
      elem_box(g, g->elem[k], b);
      cell_range(g, b[0], b[1], b[2], b[3], r);
      for (int j = r[2]; j <= r[3]; j++) {
        for (int i = r[0]; i <= r[1]; i++) {
          size_t c = (size_t)j * g->gx + i;
          if (pass == 0) {
            g->cstart[c + 1]++;
          } else {
            g->citem[g->cstart[c]++] = k;
          }
        }
      }
    }
    if (pass == 0) {
      for (size_t c = 0; c < nc; c++) {
        g->cstart[c + 1] += g->cstart[c];
      }
      g->citem = malloc(sizeof(int) * ((size_t)g->cstart[nc] + 1));
      GDR_CHECK(g->citem, GDR_ERR_NOMEM, "deck geometry: out of memory");
    }
  }
  for (size_t c = nc; c > 0; c--) { /* the fill advanced each start to the next one's */
    g->cstart[c] = g->cstart[c - 1];
  }
  g->cstart[0] = 0;
  return 0;
}

/* An S8R carries wheels and lanes with its serendipity shape functions, but the plan geometry
 * (clipping, crossings, the bucket boxes) takes its edges straight between the corners: each
 * midside node must lie on its chord in plan, within PLAN_STRAIGHT_TOL of the edge's length (the
 * generated girder's do, curved or not). */
static int straight_in_plan(const gdr_model *m, int e)
{
  const gdr_element *el = &m->elems[e];
  for (int k = 0; el->type == GDR_ELEM_S8R && k < 4; k++) {
    const double *a = m->nodes[el->node[k]].x, *b = m->nodes[el->node[(k + 1) % 4]].x;
    const double *c = m->nodes[el->node[4 + k]].x;
    double d[2] = {b[0] - a[0], b[1] - a[1]}, len = hypot(d[0], d[1]);
    double off = fabs(d[0] * (c[1] - a[1]) - d[1] * (c[0] - a[0])) / (len > 0.0 ? len : 1.0);
    GDR_CHECK(off <= PLAN_STRAIGHT_TOL * len, GDR_ERR_ARG,
              "lane load: S8R element %d's midside node %d lies %.3g m off the straight edge "
              "from node %d to node %d seen from above: a loaded S8R needs edges straight in "
              "plan (its midside nodes on the chords; curved in elevation is fine)",
              el->id, m->nodes[el->node[4 + k]].id, off, m->nodes[el->node[k]].id,
              m->nodes[el->node[(k + 1) % 4]].id);
  }
  return 0;
}

int psg_deckgeom_create(const gdr_model *m, const int *elem, int ne, psg_deckgeom *g)
{
  memset(g, 0, sizeof *g);
  g->m = m;
  g->elem = elem;
  g->ne = ne;
  GDR_CHECK(ne > 0, GDR_ERR_ARG, "lane load: no loaded elements");
  for (int k = 0; k < ne; k++) {
    GDR_CALL(straight_in_plan(m, elem[k]));
  }
  double x1 = 0.0, y1 = 0.0;
  GDR_CALL(extent(g, &x1, &y1));
  g->cell = 2.0 * g->size;
  double w = x1 - g->x0, h = y1 - g->y0;
  while ((floor(w / g->cell) + 1) * (floor(h / g->cell) + 1) > GEOM_MAX_CELLS) {
    g->cell *= 2.0;
  }
  g->gx = (int)floor(w / g->cell) + 1;
  g->gy = (int)floor(h / g->cell) + 1;
  int rc = fill_buckets(g);
  if (rc < 0) {
    psg_deckgeom_free(g);
  }
  return rc;
}

void psg_deckgeom_free(psg_deckgeom *g)
{
  free(g->cstart);
  free(g->citem);
  g->cstart = NULL;
  g->citem = NULL;
}

/* The area coordinates of plan point p in triangle c: 1 if inside (within INSIDE_TOL), with
 * N clamped to the triangle and N[3] = 0. */
static int tri_map(const double c[4][2], const double p[2], double N[GDR_ELEM_MAXNODES])
{
  double a = area2(c, 3);
  if (!(fabs(a) > 0.0)) {
    return 0;
  }
  double s = 0.0;
  for (int k = 0; k < 3; k++) {
    const double *v = c[(k + 1) % 3], *w = c[(k + 2) % 3];
    N[k] = ((v[0] - p[0]) * (w[1] - p[1]) - (w[0] - p[0]) * (v[1] - p[1])) / a;
    if (!(N[k] >= -INSIDE_TOL)) {
      return 0;
    }
    N[k] = fmax(0.0, N[k]);
    s += N[k];
  }
  for (int k = 0; k < 3; k++) {
    N[k] /= s;
  }
  N[3] = 0.0;
  return 1;
}

/* element e's shape functions N at (xi, eta) and their derivatives dN (corners: bilinear; S8R:
 * serendipity); returns the node count */
static int shape_at(const gdr_model *m, int e, double xi, double eta,
                    double N[GDR_ELEM_MAXNODES], double dN[GDR_ELEM_MAXNODES][2])
{
  if (m->elems[e].type == GDR_ELEM_S8R) {
    gdr_serendipity8(xi, eta, N, dN);
    return 8;
  }
  for (int k = 0; k < 4; k++) {
    N[k] = 0.25 * (1 + xi * XI[k]) * (1 + eta * ETA[k]);
    dN[k][0] = 0.25 * XI[k] * (1 + eta * ETA[k]);
    dN[k][1] = 0.25 * ETA[k] * (1 + xi * XI[k]);
  }
  return 4;
}

/* (xi, eta) of plan point p in element e by Newton's method on its plan map (a triangle: its
 * area coordinates); 1 if inside, with N (N[3] = 0 for a triangle) */
static int inverse_map(const gdr_model *m, int e, const double p[2], double N[GDR_ELEM_MAXNODES])
{
  double c[4][2], xi = 0.0, eta = 0.0, dN[GDR_ELEM_MAXNODES][2];
  if (corners(m, e, c) == 3) {
    return tri_map(c, p, N);
  }
  const int *node = m->elems[e].node;
  for (int it = 0; it < NEWTON_ITER; it++) {
    double r[2] = {-p[0], -p[1]}, J[2][2] = {{0, 0}, {0, 0}};
    int nn = shape_at(m, e, xi, eta, N, dN);
    for (int k = 0; k < nn; k++) {
      const double *x = m->nodes[node[k]].x;
      for (int d = 0; d < 2; d++) {
        r[d] += N[k] * x[d];
        J[d][0] += dN[k][0] * x[d];
        J[d][1] += dN[k][1] * x[d];
      }
    }
    double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    if (!(fabs(det) > 0.0)) {
      return 0;
    }
    double dxi = (J[1][1] * r[0] - J[0][1] * r[1]) / det;
    double deta = (J[0][0] * r[1] - J[1][0] * r[0]) / det;
    xi -= dxi;
    eta -= deta;
    if (fabs(dxi) + fabs(deta) < 1e-14 || fabs(xi) > 10.0 || fabs(eta) > 10.0) {
      break;
    }
  }
  if (!(fabs(xi) <= 1.0 + INSIDE_TOL && fabs(eta) <= 1.0 + INSIDE_TOL)) {
    return 0;
  }
  xi = fmax(-1.0, fmin(1.0, xi));
  eta = fmax(-1.0, fmin(1.0, eta));
  shape_at(m, e, xi, eta, N, dN);
  return 1;
}

int psg_deck_at(const psg_deckgeom *g, const double p[2], double N[GDR_ELEM_MAXNODES], double *z,
                int *ntop)
{
  int r[4], best = -1;
  double zbest = -HUGE_VAL;
  *ntop = 0;
  if (!(p[0] >= g->x0 && p[1] >= g->y0)) {
    return -1;
  }
  cell_range(g, p[0], p[0], p[1], p[1], r);
  size_t c = (size_t)r[2] * g->gx + r[0];
  for (int q = g->cstart[c]; q < g->cstart[c + 1]; q++) {
    int e = g->elem[g->citem[q]];
    double b[4], n[GDR_ELEM_MAXNODES];
    elem_box(g, e, b);
    if (p[0] < b[0] || p[0] > b[1] || p[1] < b[2] || p[1] > b[3] || !inverse_map(g->m, e, p, n)) {
      continue;
    }
    double ze = 0.0;
    for (int k = 0; k < gdr_elem_nnodes(g->m->elems[e].type); k++) {
      ze += n[k] * g->m->nodes[g->m->elems[e].node[k]].x[2];
    }
    if (ze > zbest + g->ztol) {
      *ntop = 0;
    }
    if (ze >= zbest - g->ztol) {
      (*ntop)++;
    }
    if (ze > zbest + g->ztol || best < 0) {
      best = e;
      zbest = ze;
      memcpy(N, n, sizeof n);
    }
  }
  *z = zbest;
  return best;
}

static double cross2(const double a[2], const double b[2])
{
  return a[0] * b[1] - a[1] * b[0];
}

int psg_deck_clip(const psg_deckgeom *g, int e, const double a[2], const double b[2], double *t0,
                  double *t1)
{
  double c[4][2], d[2] = {b[0] - a[0], b[1] - a[1]};
  int nv = corners(g->m, e, c);
  double sg = area2(c, nv) > 0.0 ? 1.0 : -1.0, lo = 0.0, hi = 1.0;
  for (int k = 0; k < nv; k++) {
    const double *v = c[k], *w = c[(k + 1) % nv];
    double ed[2] = {w[0] - v[0], w[1] - v[1]}, av[2] = {a[0] - v[0], a[1] - v[1]};
    double len = hypot(ed[0], ed[1]), tol = 1e-9 * g->size * len;
    double num = sg * cross2(ed, av), den = sg * cross2(ed, d);
    if (fabs(den) <= 1e-12 * len * hypot(d[0], d[1])) {
      if (num < -tol) {
        return -1; /* parallel to the edge and outside it */
      }
      continue;
    }
    double t = -num / den; /* on the edge: the pieces of neighbours meet exactly there */
    if (den > 0.0) {
      lo = fmax(lo, t);
    } else {
      hi = fmin(hi, t);
    }
  }
  *t0 = lo;
  *t1 = hi;
  return hi - lo > 1e-12 ? 0 : -1;
}

/* The lines of element e that a lane's samples lie on: its edges (v[k] to w[k]) and, for an
 * S8R, the two lines through opposite midside nodes (its xi = 0 and eta = 0 lines), so that a
 * sample falls on the midside nodes of the edges along the lane too; returns their number. */
static int sample_lines(const gdr_model *m, int e, double v[6][2], double w[6][2])
{
  double c[4][2];
  int nv = corners(m, e, c);
  for (int k = 0; k < nv; k++) {
    memcpy(v[k], c[k], sizeof c[k]);
    memcpy(w[k], c[(k + 1) % nv], sizeof c[k]);
  }
  if (m->elems[e].type != GDR_ELEM_S8R) {
    return nv;
  }
  for (int k = 0; k < 2; k++) {
    const double *p = m->nodes[m->elems[e].node[4 + k]].x, *q = m->nodes[m->elems[e].node[6 + k]].x;
    v[4 + k][0] = p[0];
    v[4 + k][1] = p[1];
    w[4 + k][0] = q[0];
    w[4 + k][1] = q[1];
  }
  return 6;
}

/* the crossings of segment a + t d with the sample lines of element e, appended to t[] */
static void elem_crossings(const psg_deckgeom *g, int e, const double a[2], const double d[2],
                           double *t, int *n, int cap)
{
  double lv[6][2], lw[6][2], dl = hypot(d[0], d[1]);
  int nl = sample_lines(g->m, e, lv, lw);
  for (int k = 0; k < nl; k++) {
    const double *v = lv[k], *w = lw[k];
    double ed[2] = {w[0] - v[0], w[1] - v[1]}, va[2] = {v[0] - a[0], v[1] - a[1]};
    double den = cross2(d, ed), len = hypot(ed[0], ed[1]);
    double tk[2];
    int nk = 0;
    if (fabs(den) <= 1e-12 * dl * len) {
      if (fabs(cross2(d, va)) <= 1e-9 * g->size * dl) { /* along the edge: its two ends */
        double wa[2] = {w[0] - a[0], w[1] - a[1]};
        tk[nk++] = (va[0] * d[0] + va[1] * d[1]) / (dl * dl);
        tk[nk++] = (wa[0] * d[0] + wa[1] * d[1]) / (dl * dl);
      }
    } else {
      double s = cross2(va, d) / den; /* along the edge */
      if (s >= -1e-12 && s <= 1.0 + 1e-12) {
        tk[nk++] = cross2(va, ed) / den;
      }
    }
    for (int q = 0; q < nk; q++) {
      if (tk[q] >= 0.0 && tk[q] <= 1.0) {
        if (*n < cap) {
          t[*n] = tk[q];
        }
        (*n)++;
      }
    }
  }
}

void psg_deck_crossings(const psg_deckgeom *g, const double a[2], const double b[2], double *t,
                        int *n, int cap)
{
  double d[2] = {b[0] - a[0], b[1] - a[1]};
  int r[4];
  cell_range(g, fmin(a[0], b[0]), fmax(a[0], b[0]), fmin(a[1], b[1]), fmax(a[1], b[1]), r);
  for (int j = r[2]; j <= r[3]; j++) {
    for (int i = r[0]; i <= r[1]; i++) {
      size_t c = (size_t)j * g->gx + i;
      for (int q = g->cstart[c]; q < g->cstart[c + 1]; q++) {
        elem_crossings(g, g->elem[g->citem[q]], a, d, t, n, cap);
      }
    }
  }
}

int psg_deck_shape(const psg_deckgeom *g, int e, const double p[2], double N[GDR_ELEM_MAXNODES])
{
  return inverse_map(g->m, e, p, N);
}

static int cmp_int(const void *a, const void *b)
{
  int x = *(const int *)a, y = *(const int *)b;
  return (x > y) - (x < y);
}

int psg_deck_near(const psg_deckgeom *g, const double a[2], const double b[2], int *list)
{
  int r[4], n = 0;
  cell_range(g, fmin(a[0], b[0]), fmax(a[0], b[0]), fmin(a[1], b[1]), fmax(a[1], b[1]), r);
  for (int j = r[2]; j <= r[3]; j++) {
    for (int i = r[0]; i <= r[1]; i++) {
      size_t c = (size_t)j * g->gx + i;
      for (int q = g->cstart[c]; q < g->cstart[c + 1]; q++) {
        list[n++] = g->citem[q];
      }
    }
  }
  qsort(list, (size_t)n, sizeof(int), cmp_int);
  int u = 0;
  for (int k = 0; k < n; k++) {
    if (u == 0 || list[k] != list[u - 1]) {
      list[u++] = list[k];
    }
  }
  return u;
}

void psg_elem_normal(const gdr_model *m, int e, double n[3], double c[3])
{
  const gdr_element *el = &m->elems[e];
  const double *x0 = m->nodes[el->node[0]].x, *x1 = m->nodes[el->node[1]].x;
  const double *x2 = m->nodes[el->node[2]].x;
  double d1[3], d2[3];
  if (el->type == GDR_ELEM_S3) { /* (x1 - x0) x (x2 - x0) */
    for (int k = 0; k < 3; k++) {
      d1[k] = x1[k] - x0[k];
      d2[k] = x2[k] - x0[k];
      c[k] = (x0[k] + x1[k] + x2[k]) / 3.0;
    }
  } else {
    const double *x3 = m->nodes[el->node[3]].x;
    for (int k = 0; k < 3; k++) {
      d1[k] = x2[k] - x0[k];
      d2[k] = x3[k] - x1[k];
      c[k] = 0.25 * (x0[k] + x1[k] + x2[k] + x3[k]);
    }
  }
  n[0] = d1[1] * d2[2] - d1[2] * d2[1];
  n[1] = d1[2] * d2[0] - d1[0] * d2[2];
  n[2] = d1[0] * d2[1] - d1[1] * d2[0];
  double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (int k = 0; k < 3; k++) {
    n[k] = len > 0 ? n[k] / len : 0.0;
  }
}

double psg_elem_nz(const gdr_model *m, int e)
{
  double n[3], c[3];
  psg_elem_normal(m, e, n, c);
  return fabs(n[2]);
}

int psg_deck_near_cap(const psg_deckgeom *g)
{
  return g->cstart[(size_t)g->gx * g->gy] + 1;
}

/* laneload.c — consistent nodal loads of a line load across a lane on the deck's top-slab
 * shells (bilinear shape functions along each loaded edge, 2-point Gauss = exact for the
 * linear edge functions; Zienkiewicz & Taylor, The Finite Element Method, vol. 1, ch. 6). */
#include "girder/laneload.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "deckgeom.h"
#include "girder/error.h"

#define LL_NORMAL_MIN 0.999 /* |n_z| of a horizontal element [-] */
#define LL_LEVEL_TOL 1e-6   /* relative tolerance on levels and station positions [-] */

void gdr_laneload_destroy(gdr_laneload **ll)
{
  if (!ll || !*ll) {
    return;
  }
  gdr_laneload *l = *ll;
  free(l->xs);
  free(l->yc);
  free(l->ptr);
  free(l->dof);
  free(l->val);
  free(l->total);
  free(l->loaded);
  free(l->foff);
  free(l->pos);
  free(l->org);
  free(l->pt);
  free(l->nrm);
  free(l->range);
  free(l);
  *ll = NULL;
}

static int cmp_double(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* index of the station at x (tolerance tol), -1 if none */
static int find_station(const double *xs, int n, double x, double tol)
{
  int lo = 0, hi = n - 1;
  while (lo <= hi) {
    int mid = (lo + hi) / 2;
    if (fabs(xs[mid] - x) <= tol) {
      return mid;
    }
    if (xs[mid] < x) {
      lo = mid + 1;
    } else {
      hi = mid - 1;
    }
  }
  return -1;
}

typedef struct edge {
  int st;     /* station */
  int n0, n1; /* nodes, n0 < n1 */
} edge;

static int cmp_edge(const void *a, const void *b)
{
  const edge *p = a, *q = b;
  if (p->st != q->st) {
    return p->st < q->st ? -1 : 1;
  }
  if (p->n0 != q->n0) {
    return p->n0 < q->n0 ? -1 : 1;
  }
  return (p->n1 > q->n1) - (p->n1 < q->n1);
}

static int select_loaded(const gdr_model *m, int elset, gdr_laneload *l)
{
  l->loaded = malloc(sizeof(int) * ((size_t)m->nelems + 1));
  GDR_CHECK(l->loaded, GDR_ERR_NOMEM, "lane load: out of memory");
  if (elset >= 0) {
    const gdr_set *s = &m->elsets[elset];
    for (int k = 0; k < s->n; k++) {
      l->loaded[l->nloaded++] = s->item[k];
    }
    return 0;
  }
  double zmax = -HUGE_VAL, zmin = HUGE_VAL;
  for (int e = 0; e < m->nelems; e++) {
    double n[3], c[3];
    psg_elem_normal(m, e, n, c);
    zmin = fmin(zmin, c[2]);
    if (fabs(n[2]) > LL_NORMAL_MIN) {
      zmax = fmax(zmax, c[2]);
    }
  }
  double tol = LL_LEVEL_TOL * fmax(1.0, fabs(zmax - zmin));
  for (int e = 0; e < m->nelems; e++) {
    double n[3], c[3];
    psg_elem_normal(m, e, n, c);
    if (fabs(n[2]) > LL_NORMAL_MIN && c[2] >= zmax - tol) {
      l->loaded[l->nloaded++] = e;
    }
  }
  return 0;
}

/* Stations: the x of the loaded elements' nodes, merged within *tol (relative LL_LEVEL_TOL of
 * the loaded length); every loaded element must be horizontal. */
static int make_stations(const gdr_model *m, gdr_laneload *l, double *tol)
{
  double xmin = HUGE_VAL, xmax = -HUGE_VAL;
  l->xs = malloc(sizeof(double) * 4 * (size_t)l->nloaded);
  GDR_CHECK(l->xs, GDR_ERR_NOMEM, "lane load: out of memory");
  for (int k = 0; k < l->nloaded; k++) {
    const gdr_element *el = &m->elems[l->loaded[k]];
    GDR_CHECK(el->type != GDR_ELEM_S3, GDR_ERR_ARG,
              "lane load: loaded element %d is a triangle: it has no edges across the span at "
              "stations (the lanes are paths over the deck)",
              el->id);
    GDR_CHECK(el->type != GDR_ELEM_S8R, GDR_ERR_ARG,
              "lane load: loaded element %d is an S8R: its load varies quadratically between "
              "stations (the lanes are paths over the deck, sampled at its midside lines too)",
              el->id);
    double n[3], c[3];
    psg_elem_normal(m, l->loaded[k], n, c);
    GDR_CHECK(fabs(n[2]) > LL_NORMAL_MIN, GDR_ERR_ARG,
              "lane load: loaded element %d is not horizontal (normal z %.3g)", el->id, n[2]);
    for (int a = 0; a < 4; a++) {
      double x = m->nodes[el->node[a]].x[0];
      l->xs[4 * k + a] = x;
      xmin = fmin(xmin, x);
      xmax = fmax(xmax, x);
    }
  }
  *tol = LL_LEVEL_TOL * fmax(1.0, xmax - xmin);
  qsort(l->xs, 4 * (size_t)l->nloaded, sizeof(double), cmp_double);
  int ns = 0;
  for (int k = 0; k < 4 * l->nloaded; k++) {
    if (ns == 0 || l->xs[k] - l->xs[ns - 1] > *tol) {
      l->xs[ns++] = l->xs[k];
    }
  }
  l->nst = ns;
  GDR_CHECK(ns >= 2, GDR_ERR_ARG, "lane load: loaded elements have no length");
  return 0;
}

/* The edges across the span (two nodes of an element at the same station), each once, sorted
 * by station: *ed (owned by the caller, also on failure) and *nu of them. */
static int span_edges(const gdr_model *m, const gdr_laneload *l, double tol, edge **ed, int *nu)
{
  edge *e = malloc(sizeof(edge) * 2 * (size_t)l->nloaded);
  *ed = e;
  GDR_CHECK(e, GDR_ERR_NOMEM, "lane load: out of memory");
  int ne = 0;
  for (int k = 0; k < l->nloaded; k++) {
    const gdr_element *el = &m->elems[l->loaded[k]];
    int found = 0;
    for (int a = 0; a < 4; a++) {
      int b = (a + 1) % 4;
      double xa = m->nodes[el->node[a]].x[0], xb = m->nodes[el->node[b]].x[0];
      if (fabs(xa - xb) <= tol) {
        GDR_CHECK(found < 2, GDR_ERR_ARG,
                  "lane load: loaded element %d has more than two edges across the span "
                  "(x = const): it has no length along the lane",
                  el->id);
        int st = find_station(l->xs, l->nst, 0.5 * (xa + xb), 2 * tol);
        int n0 = el->node[a] < el->node[b] ? el->node[a] : el->node[b];
        int n1 = el->node[a] ^ el->node[b] ^ n0;
        e[ne++] = (edge){st, n0, n1};
        found++;
      }
    }
    GDR_CHECK(found == 2, GDR_ERR_ARG,
              "lane load: loaded element %d needs two edges across the span (x = const)", el->id);
  }
  qsort(e, (size_t)ne, sizeof(edge), cmp_edge);
  int n = 0;
  for (int k = 0; k < ne; k++) {
    if (n == 0 || cmp_edge(&e[k], &e[n - 1]) != 0) {
      e[n++] = e[k];
    }
  }
  *nu = n;
  return 0;
}

/* The unit load of lane ln at station st from its edges ed[j], j = k .. while at st: each edge's
 * share by 2-point Gauss over its overlap with the lane, entries nz.. of dof / val (a node that
 * two edges share gets one entry). Returns the new entry count. */
static int station_load(const gdr_model *m, gdr_laneload *l, const edge *ed, int nu, int k, int ln,
                        int st, int nz)
{
  const double g = 0.5773502691896257645; /* 1 / sqrt(3) */
  const double lo = l->range[2 * ln], hi = l->range[2 * ln + 1];
  double ylo = l->yc[ln] + lo, yhi = l->yc[ln] + hi, q = 1.0 / (hi - lo);
  int first = nz;
  for (int j = k; j < nu && ed[j].st == st; j++) {
    double y0 = m->nodes[ed[j].n0].x[1], y1 = m->nodes[ed[j].n1].x[1];
    double a = fmax(fmin(y0, y1), ylo), b = fmin(fmax(y0, y1), yhi);
    if (!(b > a) || y1 == y0) {
      continue;
    }
    double w0 = 0.0, w1 = 0.0;
    for (int gp = -1; gp <= 1; gp += 2) {
      double y = 0.5 * (a + b) + 0.5 * (b - a) * gp * g;
      double n1 = (y - y0) / (y1 - y0);
      w0 += 0.5 * (b - a) * (1.0 - n1) * q;
      w1 += 0.5 * (b - a) * n1 * q;
    }
    int nodes[2] = {ed[j].n0, ed[j].n1};
    double w[2] = {w0, w1};
    for (int t = 0; t < 2; t++) {
      int d = 6 * nodes[t] + 2, p;
      for (p = first; p < nz && l->dof[p] != d; p++) {
      }
      if (p == nz) {
        l->dof[nz] = d;
        l->val[nz++] = 0.0;
      }
      l->val[p] -= w[t]; /* downwards */
      l->total[ln * l->nst + st] += w[t];
    }
  }
  return nz;
}

/* per lane and station: the unit load from the station's edges (ptr, dof, val, total) */
static int lane_loads(const gdr_model *m, gdr_laneload *l, const edge *ed, int nu)
{
  int nlanes = l->nlanes, ns = l->nst;
  size_t nmax = (size_t)nlanes * 2 * (size_t)nu + 1;
  l->ptr = calloc((size_t)nlanes * (size_t)ns + 1, sizeof(int));
  l->dof = malloc(sizeof(int) * nmax);
  l->val = malloc(sizeof(double) * nmax);
  l->total = calloc((size_t)nlanes * (size_t)ns, sizeof(double));
  GDR_CHECK(l->ptr && l->dof && l->val && l->total, GDR_ERR_NOMEM, "lane load: out of memory");
  int nz = 0;
  for (int ln = 0; ln < nlanes; ln++) {
    int k = 0;
    for (int st = 0; st < ns; st++) {
      for (; k < nu && ed[k].st < st; k++) {
      }
      nz = station_load(m, l, ed, nu, k, ln, st, nz);
      l->ptr[ln * ns + st + 1] = nz;
    }
  }
  return 0;
}

/* The fields of straight lanes: lane l's samples are the stations, its normal +y (left of +x) */
static int station_fields(const gdr_model *m, gdr_laneload *l)
{
  int ns = l->nst, nf = l->nlanes * ns;
  l->nfield = nf;
  l->foff = malloc(sizeof(int) * ((size_t)l->nlanes + 1));
  l->org = calloc((size_t)l->nlanes, sizeof(double));
  l->pos = malloc(sizeof(double) * (size_t)nf);
  l->pt = malloc(sizeof(double) * 3 * (size_t)nf);
  l->nrm = malloc(sizeof(double) * 2 * (size_t)nf);
  GDR_CHECK(l->foff && l->org && l->pos && l->pt && l->nrm, GDR_ERR_NOMEM,
            "lane load: out of memory");
  double c[3], n[3];
  psg_elem_normal(m, l->loaded[0], n, c);
  for (int ln = 0; ln <= l->nlanes; ln++) {
    l->foff[ln] = ln * ns;
  }
  for (int f = 0; f < nf; f++) {
    l->pos[f] = l->xs[f % ns];
    l->pt[3 * f] = l->xs[f % ns];
    l->pt[3 * f + 1] = l->yc[f / ns];
    l->pt[3 * f + 2] = c[2];
    l->nrm[2 * f] = 0.0;
    l->nrm[2 * f + 1] = 1.0;
  }
  return 0;
}

/* l->range: the given ranges or -width/2 .. width/2 for every lane */
int psg_laneload_ranges(gdr_laneload *l, const double *range)
{
  l->range = malloc(sizeof(double) * 2 * (size_t)l->nlanes);
  GDR_CHECK(l->range, GDR_ERR_NOMEM, "lane load: out of memory");
  for (int ln = 0; ln < l->nlanes; ln++) {
    double lo = range ? range[2 * ln] : -0.5 * l->width, hi = range ? range[2 * ln + 1] : 0.5 * l->width;
    GDR_CHECK(hi > lo && isfinite(lo) && isfinite(hi), GDR_ERR_ARG,
              "lane load: lane %d: the load's range across the lane must be lo < hi, got %g .. %g m",
              ln + 1, lo, hi);
    l->range[2 * ln] = lo;
    l->range[2 * ln + 1] = hi;
  }
  return 0;
}

int gdr_laneload_create(const gdr_model *m, int elset, int nlanes, const double *yc, double width,
                        const double *range, gdr_laneload **out)
{
  *out = NULL;
  GDR_CHECK(nlanes >= 1 && width > 0.0, GDR_ERR_ARG, "lane load: need lanes and a width > 0");
  int rc = 0, nu = 0;
  edge *ed = NULL;
  gdr_laneload *l = calloc(1, sizeof *l);
  GDR_CHECK(l, GDR_ERR_NOMEM, "lane load: out of memory");
  l->width = width;
  l->nlanes = nlanes;
  l->yc = malloc(sizeof(double) * (size_t)nlanes);
  GDR_CHECK_GOTO(rc, fail, l->yc, GDR_ERR_NOMEM, "lane load: out of memory");
  memcpy(l->yc, yc, sizeof(double) * (size_t)nlanes);
  GDR_CALL_GOTO(rc, fail, psg_laneload_ranges(l, range));
  GDR_CALL_GOTO(rc, fail, select_loaded(m, elset, l));
  GDR_CHECK_GOTO(rc, fail, l->nloaded > 0, GDR_ERR_ARG, "lane load: no loaded elements");
  double tol = 0.0;
  GDR_CALL_GOTO(rc, fail, make_stations(m, l, &tol));
  GDR_CALL_GOTO(rc, fail, span_edges(m, l, tol, &ed, &nu));
  GDR_CALL_GOTO(rc, fail, lane_loads(m, l, ed, nu));
  GDR_CALL_GOTO(rc, fail, station_fields(m, l));
  free(ed);
  *out = l;
  return 0;
fail:
  free(ed);
  gdr_laneload_destroy(&l);
  return rc;
}

int gdr_laneload_locate(const gdr_laneload *ll, double x, int *i, double *s)
{
  const double *xs = ll->xs;
  int n = ll->nst;
  if (!(x >= xs[0] && x <= xs[n - 1])) {
    return -1;
  }
  int lo = 0, hi = n - 1; /* xs[lo] <= x <= xs[hi] */
  while (hi - lo > 1) {
    int mid = (lo + hi) / 2;
    if (xs[mid] <= x) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  *i = lo;
  *s = (x - xs[lo]) / (xs[hi] - xs[lo]);
  return 0;
}

int gdr_laneload_locate_lane(const gdr_laneload *ll, int lane, double x, int *f, double *s)
{
  const double *p = ll->pos + ll->foff[lane];
  int n = ll->foff[lane + 1] - ll->foff[lane];
  double y = x + ll->org[lane];
  if (n < 2 || !(y >= p[0] && y <= p[n - 1])) {
    return -1;
  }
  int lo = 0, hi = n - 1; /* p[lo] <= y <= p[hi] */
  while (hi - lo > 1) {
    int mid = (lo + hi) / 2;
    if (p[mid] <= y) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  *f = ll->foff[lane] + lo;
  *s = (y - p[lo]) / (p[hi] - p[lo]);
  return 0;
}

int gdr_laneload_locate_lane_near(const gdr_laneload *ll, int lane, double x, int *hint, int *f,
                                  double *s)
{
  const double *p = ll->pos + ll->foff[lane];
  const int n = ll->foff[lane + 1] - ll->foff[lane];
  const double y = x + ll->org[lane];
  /* the interval the bisection of gdr_laneload_locate_lane finds: p[lo] <= y < p[lo + 1], or
   * the last one up to its end */
  for (int lo = *hint; lo >= 0 && lo <= *hint + 1 && lo < n - 1; lo++) {
    if (p[lo] <= y && (y < p[lo + 1] || (lo == n - 2 && y <= p[lo + 1]))) {
      *hint = lo;
      *f = ll->foff[lane] + lo;
      *s = (y - p[lo]) / (p[lo + 1] - p[lo]);
      return 0;
    }
  }
  int rc = gdr_laneload_locate_lane(ll, lane, x, f, s);
  if (rc == 0) {
    *hint = *f - ll->foff[lane];
  }
  return rc;
}

void gdr_laneload_add(const gdr_laneload *ll, int lane, double x, double F, double *f)
{
  int i;
  double s;
  if (ll->nst > 0 ? gdr_laneload_locate(ll, x, &i, &s) < 0
                  : gdr_laneload_locate_lane(ll, lane, x, &i, &s) < 0) {
    return;
  }
  i -= ll->nst > 0 ? 0 : ll->foff[lane]; /* the sample within the lane */
  for (int side = 0; side < 2; side++) {
    int st = i + side;
    double c = F * (side ? s : 1.0 - s);
    int k = ll->nst > 0 ? lane * ll->nst + st : ll->foff[lane] + st;
    for (int p = ll->ptr[k]; p < ll->ptr[k + 1]; p++) {
      f[ll->dof[p]] += c * ll->val[p];
    }
  }
}

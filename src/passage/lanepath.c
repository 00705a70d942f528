/* lanepath.c — lane loads along paths over any deck mesh (gdr_laneload_create_paths,
 * laneload.h): the samples where a lane's centre line crosses element edges, and at each the
 * consistent nodal loads of a line load across the lane, integrated over the part of it inside
 * each element under it (3-point Gauss: exact for the quadratic the bilinear functions give on
 * a line through a parallelogram, and for the cubic an S8R's serendipity functions give there; Zienkiewicz & Taylor, The Finite Element Method, vol. 1,
 * ch. 6). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "deckgeom.h"
#include "girder/error.h"
#include "girder/laneload.h"

#define PATH_NZ_MIN 0.9   /* |n_z| of an element that can carry traffic: within 25 degrees [-] */
#define PATH_MAXCROSS 1000000 /* crossings of one lane [-] */

typedef struct lane_geo {
  const gdr_lanepath *p;
  double *s;  /* n: arc lengths of the points [m] */
  double len; /* [m] */
} lane_geo;

/* the point at arc length s and the plan unit tangent there (at a corner: the mean of the two
 * segments' directions) */
static void path_point(const lane_geo *lg, double s, double tol, double P[3], double t[2])
{
  const gdr_lanepath *p = lg->p;
  int k = 0;
  while (k + 2 < p->n && s > lg->s[k + 1]) {
    k++;
  }
  const double *a = p->xyz + 3 * k, *b = a + 3;
  double h = lg->s[k + 1] - lg->s[k], u = h > 0 ? (s - lg->s[k]) / h : 0.0;
  for (int d = 0; d < 3; d++) {
    P[d] = (1.0 - u) * a[d] + u * b[d];
  }
  double dir[2] = {b[0] - a[0], b[1] - a[1]};
  double nd = hypot(dir[0], dir[1]);
  dir[0] /= nd;
  dir[1] /= nd;
  int corner = fabs(s - lg->s[k + 1]) <= tol && k + 2 < p->n;
  if (corner) {
    const double *c = b + 3;
    double d2[2] = {c[0] - b[0], c[1] - b[1]}, n2 = hypot(d2[0], d2[1]);
    dir[0] += d2[0] / n2;
    dir[1] += d2[1] / n2;
    nd = hypot(dir[0], dir[1]);
    dir[0] /= nd;
    dir[1] /= nd;
  }
  t[0] = dir[0];
  t[1] = dir[1];
}

static int cmp_double(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* arc lengths of the path's points; GDR_ERR_ARG for a segment without plan length */
static int geo_make(const gdr_lanepath *p, int lane, lane_geo *lg)
{
  lg->p = p;
  lg->s = malloc(sizeof(double) * (size_t)p->n);
  GDR_CHECK(lg->s, GDR_ERR_NOMEM, "lane load: out of memory");
  lg->s[0] = 0.0;
  for (int k = 0; k + 1 < p->n; k++) {
    const double *a = p->xyz + 3 * k, *b = a + 3;
    double dx = b[0] - a[0], dy = b[1] - a[1], dz = b[2] - a[2];
    GDR_CHECK(hypot(dx, dy) > 0.0, GDR_ERR_ARG,
              "lane %d: points %d and %d lie above each other: a lane runs along the deck", lane + 1,
              k + 1, k + 2);
    lg->s[k + 1] = lg->s[k] + sqrt(dx * dx + dy * dy + dz * dz);
  }
  lg->len = lg->s[p->n - 1];
  return 0;
}

/* The candidate samples of a lane: its points and every crossing of an element edge by its
 * centre line and by the wheel lines track / 2 either side of it (where edges are oblique to the
 * lane, at a skewed support, a wheel crosses an edge elsewhere than the centre: a sample there
 * keeps each wheel in one element between two samples), sorted and merged within tol; *s (owned
 * by the caller, also on failure), *n. */
static int candidates(const psg_deckgeom *g, const lane_geo *lg, double track, double tol,
                      double **s, int *n)
{
  const gdr_lanepath *p = lg->p;
  int cap = 4096, m = 0, nline = track > 0.0 ? 3 : 1;
  double *v = malloc(sizeof(double) * (size_t)cap);
  *s = v;
  GDR_CHECK(v, GDR_ERR_NOMEM, "lane load: out of memory");
  for (int k = 0; k + 1 < p->n; k++) {
    const double *a0 = p->xyz + 3 * k, *b0 = a0 + 3;
    double h = lg->s[k + 1] - lg->s[k], dx = b0[0] - a0[0], dy = b0[1] - a0[1];
    double nl = hypot(dx, dy), nrm[2] = {-dy / nl, dx / nl};
    for (int line = 0; line < nline; line++) {
      double off = line == 0 ? 0.0 : (line == 1 ? -0.5 : 0.5) * track;
      double a[2] = {a0[0] + off * nrm[0], a0[1] + off * nrm[1]};
      double b[2] = {b0[0] + off * nrm[0], b0[1] + off * nrm[1]};
      for (;;) {
        int got = m + 1;
        if (m + 1 < cap) {
          v[m] = lg->s[k];
          psg_deck_crossings(g, a, b, v, &got, cap);
        }
        if (m + 1 < cap && got <= cap) {
          for (int q = m + 1; q < got; q++) {
            v[q] = lg->s[k] + v[q] * h;
          }
          m = got;
          break;
        }
        GDR_CHECK(got <= PATH_MAXCROSS, GDR_ERR_ARG,
                  "lane load: a lane crosses more than %d element edges", PATH_MAXCROSS);
        cap = 2 * (got > cap ? got : cap);
        v = realloc(v, sizeof(double) * (size_t)cap);
        GDR_CHECK(v, GDR_ERR_NOMEM, "lane load: out of memory");
        *s = v;
      }
    }
  }
  if (m >= cap) {
    v = realloc(v, sizeof(double) * ((size_t)cap + 1));
    GDR_CHECK(v, GDR_ERR_NOMEM, "lane load: out of memory");
    *s = v;
  }
  v[m++] = lg->len;
  qsort(v, (size_t)m, sizeof(double), cmp_double);
  int u = 0;
  for (int k = 0; k < m; k++) {
    if (u == 0 || v[k] - v[u - 1] > tol) {
      v[u++] = v[k];
    }
  }
  *n = u;
  return 0;
}

/* 1 if the lane's point at arc length s lies on the deck, or within tol / 2 of it along the lane:
 * a crossing of the deck's outline is on it, whichever side of the edge rounding puts it (a
 * lane entering the deck at a vertex of its own, as an OFFSET lane at a curved girder's end,
 * would otherwise start at the next sample at one end and at the edge at the other). */
static int on_deck(const psg_deckgeom *g, const lane_geo *lg, double s, double tol)
{
  for (int k = 0; k < 3; k++) {
    double P[3], t[2], N[GDR_ELEM_MAXNODES], z, sk = s + (k == 0 ? 0.0 : k == 1 ? 0.5 : -0.5) * tol;
    int ntop;
    if (sk < 0.0 || sk > lg->len) {
      continue;
    }
    path_point(lg, sk, tol, P, t);
    if (psg_deck_at(g, P, N, &z, &ntop) >= 0) {
      return 1;
    }
  }
  return 0;
}

/* 1 if a wheel of the lane at arc length s, on its centre line or half a track (d) either side
 * of it, lies on the deck */
static int wheels_on_deck(const psg_deckgeom *g, const lane_geo *lg, double s, double d,
                          double tol)
{
  double P[3], t[2], N[GDR_ELEM_MAXNODES], z;
  int ntop;
  path_point(lg, s, tol, P, t);
  for (int k = -1; k <= 1; k++) {
    double Q[2] = {P[0] - k * d * t[1], P[1] + k * d * t[0]};
    if (psg_deck_at(g, Q, N, &z, &ntop) >= 0) {
      return 1;
    }
  }
  return 0;
}

/* Where a lane's samples end beyond the centre's last point on the deck at c0 in direction dir
 * (+1 along the lane, -1 back): while a wheel half a track d to the side still stands on the deck
 * (at a skewed or oblique deck end it does after the centre line has left it), to the arc length
 * where the last wheel leaves it (bisection to tol, from steps of h) or the path's end; c0 when
 * no wheel stands on the deck beyond it. Samples then lie evenly at most h apart up to it
 * (tail_count), so that the wheel's load falls to zero over them instead of vanishing at once. */
static double wheel_end(const psg_deckgeom *g, const lane_geo *lg, double c0, int dir, double h,
                        double d, double tol)
{
  double s = c0 + dir * 2.0 * tol;
  if (d <= 0.0 || s < 0.0 || s > lg->len || !wheels_on_deck(g, lg, s, d, tol)) {
    return c0;
  }
  double lim = dir > 0 ? lg->len : 0.0, on = s, off = lim;
  for (int k = 1;; k++) { /* the first step off the deck, or the path's end */
    double t = c0 + dir * k * h;
    if (dir * (t - lim) >= 0.0) {
      if (wheels_on_deck(g, lg, lim, d, tol)) {
        return lim;
      }
      break;
    }
    if (!wheels_on_deck(g, lg, t, d, tol)) {
      off = t;
      break;
    }
    on = t;
  }
  while (fabs(off - on) > tol) { /* bisect to where the last wheel leaves */
    double mid = 0.5 * (on + off);
    *(wheels_on_deck(g, lg, mid, d, tol) ? &on : &off) = mid;
  }
  return on;
}

/* samples from c0 (excluded) to end (included), at most h apart: 0 when end is c0 */
static int tail_count(double c0, double end, double h)
{
  return end == c0 ? 0 : (int)fmax(1.0, ceil(fabs(end - c0) / h));
}

/* The samples of a lane (arc lengths, *out owned by the caller also on failure): the candidates
 * from the first whose point lies on the deck to the last, intervals longer than twice the
 * median split evenly (a lane along the diagonal of long elements would cross few edges), and
 * beyond both ends the samples up to wheel_end for wheels half a track either side (track > 0). */
static int lane_samples(const psg_deckgeom *g, const lane_geo *lg, int lane, double track,
                        double tol, double **out, int *nout)
{
  double *c = NULL, *iv = NULL;
  int n = 0, rc = 0;
  *out = NULL;
  GDR_CALL_GOTO(rc, done, candidates(g, lg, track, tol, &c, &n));
  int first = -1, last = -1;
  for (int k = 0; k < n; k++) {
    if (on_deck(g, lg, c[k], tol)) {
      first = first < 0 ? k : first;
      last = k;
    }
  }
  GDR_CHECK_GOTO(rc, done, last > first, GDR_ERR_ARG,
                 "lane %d: its centre line never lies on the loaded elements (from (%.4g, %.4g) "
                 "to (%.4g, %.4g) m)",
                 lane + 1, lg->p->xyz[0], lg->p->xyz[1], lg->p->xyz[3 * (lg->p->n - 1)],
                 lg->p->xyz[3 * (lg->p->n - 1) + 1]);
  int ni = last - first;
  iv = malloc(sizeof(double) * (size_t)ni);
  GDR_CHECK_GOTO(rc, done, iv, GDR_ERR_NOMEM, "lane load: out of memory");
  for (int k = 0; k < ni; k++) {
    iv[k] = c[first + k + 1] - c[first + k];
  }
  qsort(iv, (size_t)ni, sizeof(double), cmp_double);
  double med = iv[ni / 2];
  const double e0 = wheel_end(g, lg, c[first], -1, med, 0.5 * track, tol);
  const double e1 = wheel_end(g, lg, c[last], 1, med, 0.5 * track, tol);
  const int nb = tail_count(c[first], e0, med), na = tail_count(c[last], e1, med);
  int m = 1 + nb + na;
  for (int k = first; k < last; k++) {
    m += (int)fmax(1.0, ceil((c[k + 1] - c[k]) / (2.0 * med)));
  }
  *out = malloc(sizeof(double) * (size_t)m);
  GDR_CHECK_GOTO(rc, done, *out, GDR_ERR_NOMEM, "lane load: out of memory");
  double *o = *out;
  for (int k = 0; k < nb; k++) { /* from e0 towards c[first], increasing arc length */
    o[k] = c[first] + (e0 - c[first]) * (nb - k) / nb;
  }
  int q = nb;
  for (int k = first; k < last; k++) {
    int parts = (int)fmax(1.0, ceil((c[k + 1] - c[k]) / (2.0 * med)));
    for (int j = 0; j < parts; j++) {
      o[q++] = c[k] + (c[k + 1] - c[k]) * j / parts;
    }
  }
  o[q++] = c[last];
  for (int k = 1; k <= na; k++) {
    o[q++] = c[last] + (e1 - c[last]) * k / na;
  }
  *nout = q;
done:
  free(c);
  free(iv);
  return rc;
}

/* the growing entry arrays of the unit loads */
typedef struct entries {
  int nz, cap;
} entries;

static int entries_room(gdr_laneload *l, entries *en, int more)
{
  if (en->nz + more <= en->cap) {
    return 0;
  }
  int cap = 2 * (en->nz + more) + 64;
  int *d = realloc(l->dof, sizeof(int) * (size_t)cap);
  GDR_CHECK(d, GDR_ERR_NOMEM, "lane load: out of memory");
  l->dof = d;
  double *v = realloc(l->val, sizeof(double) * (size_t)cap);
  GDR_CHECK(v, GDR_ERR_NOMEM, "lane load: out of memory");
  l->val = v;
  en->cap = cap;
  return 0;
}

/* add w N_k downwards to the nodes of element e in the field whose entries start at first */
static void add_nodes(const gdr_model *m, gdr_laneload *l, entries *en, int first, int e,
                      const double N[GDR_ELEM_MAXNODES], double w, double *total)
{
  for (int k = 0; k < gdr_elem_nnodes(m->elems[e].type); k++) {
    int d = 6 * m->elems[e].node[k] + 2, p;
    for (p = first; p < en->nz && l->dof[p] != d; p++) {
    }
    if (p == en->nz) {
      l->dof[en->nz] = d;
      l->val[en->nz++] = 0.0;
    }
    l->val[p] -= w * N[k];
    *total += w * N[k];
  }
}

/* The unit line load across the lane at plan point P (normal nrm) from lo to hi along the normal,
 * element by element:
 * the part of the line inside each element that is the highest there, shared equally where the
 * line runs along an edge between two of them. list: room for psg_deck_near_cap(g). */
static int field_load(const psg_deckgeom *g, const double P[2], const double nrm[2], double lo,
                      double hi, int *list, gdr_laneload *l, entries *en, double *total)
{
  static const double gx[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
  static const double gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  double A[2] = {P[0] + lo * nrm[0], P[1] + lo * nrm[1]};
  double B[2] = {P[0] + hi * nrm[0], P[1] + hi * nrm[1]};
  int first = en->nz, nn = psg_deck_near(g, A, B, list);
  *total = 0.0;
  for (int q = 0; q < nn; q++) {
    int e = g->elem[list[q]], ntop;
    double t0, t1, N[GDR_ELEM_MAXNODES], z, ze = 0.0;
    if (psg_deck_clip(g, e, A, B, &t0, &t1) < 0) {
      continue;
    }
    double tm = 0.5 * (t0 + t1), M[2] = {A[0] + tm * (B[0] - A[0]), A[1] + tm * (B[1] - A[1])};
    if (psg_deck_at(g, M, N, &z, &ntop) < 0 || !psg_deck_shape(g, e, M, N)) {
      continue;
    }
    for (int k = 0; k < gdr_elem_nnodes(g->m->elems[e].type); k++) {
      ze += N[k] * g->m->nodes[g->m->elems[e].node[k]].x[2];
    }
    if (ze < z - g->ztol) {
      continue; /* under the deck's top */
    }
    GDR_CALL(entries_room(l, en, GDR_ELEM_MAXNODES));
    for (int gp = 0; gp < 3; gp++) {
      double t = t0 + 0.5 * (t1 - t0) * (1.0 + gx[gp]);
      double Q[2] = {A[0] + t * (B[0] - A[0]), A[1] + t * (B[1] - A[1])};
      if (!psg_deck_shape(g, e, Q, N)) {
        continue;
      }
      add_nodes(g->m, l, en, first, e, N, 0.5 * (t1 - t0) * gw[gp] / ntop, total);
    }
  }
  return 0;
}

/* the loaded elements of paths: the set, or every element within 25 degrees of horizontal */
static int select_elements(const gdr_model *m, int elset, gdr_laneload *l)
{
  l->loaded = malloc(sizeof(int) * ((size_t)m->nelems + 1));
  GDR_CHECK(l->loaded, GDR_ERR_NOMEM, "lane load: out of memory");
  if (elset >= 0) {
    const gdr_set *s = &m->elsets[elset];
    for (int k = 0; k < s->n; k++) {
      l->loaded[l->nloaded++] = s->item[k];
    }
  } else {
    for (int e = 0; e < m->nelems; e++) {
      if (psg_elem_nz(m, e) > PATH_NZ_MIN) {
        l->loaded[l->nloaded++] = e;
      }
    }
  }
  GDR_CHECK(l->nloaded > 0, GDR_ERR_ARG, "lane load: no loaded elements");
  return 0;
}

/* room for nf more fields */
static int fields_room(gdr_laneload *l, int nf)
{
  double *pos = realloc(l->pos, sizeof(double) * (size_t)nf);
  GDR_CHECK(pos, GDR_ERR_NOMEM, "lane load: out of memory");
  l->pos = pos;
  double *pt = realloc(l->pt, sizeof(double) * 3 * (size_t)nf);
  GDR_CHECK(pt, GDR_ERR_NOMEM, "lane load: out of memory");
  l->pt = pt;
  double *nr = realloc(l->nrm, sizeof(double) * 2 * (size_t)nf);
  GDR_CHECK(nr, GDR_ERR_NOMEM, "lane load: out of memory");
  l->nrm = nr;
  double *tt = realloc(l->total, sizeof(double) * (size_t)nf);
  GDR_CHECK(tt, GDR_ERR_NOMEM, "lane load: out of memory");
  l->total = tt;
  int *ptr = realloc(l->ptr, sizeof(int) * ((size_t)nf + 1));
  GDR_CHECK(ptr, GDR_ERR_NOMEM, "lane load: out of memory");
  l->ptr = ptr;
  return 0;
}

/* The fields of lane ln along lg: position (from its first sample on the deck), point, normal and
 * unit load of every sample. */
static int lane_fields(const psg_deckgeom *g, const lane_geo *lg, int ln, double track, int *list,
                       gdr_laneload *l, entries *en)
{
  double *s = NULL, tol = 1e-6 * g->size;
  int n = 0, rc = 0, f0 = l->nfield;
  GDR_CALL_GOTO(rc, done, lane_samples(g, lg, ln, track, tol, &s, &n));
  GDR_CALL_GOTO(rc, done, fields_room(l, f0 + n));
  for (int k = 0; k < n; k++) {
    int f = f0 + k, ntop;
    double P[3], t[2], N[GDR_ELEM_MAXNODES], z;
    path_point(lg, s[k], tol, P, t);
    double nrm[2] = {-t[1], t[0]}; /* to the left of the travel */
    l->pos[f] = s[k] - s[0];
    l->pt[3 * f] = P[0];
    l->pt[3 * f + 1] = P[1];
    l->pt[3 * f + 2] = psg_deck_at(g, P, N, &z, &ntop) >= 0 ? z : P[2];
    l->nrm[2 * f] = nrm[0];
    l->nrm[2 * f + 1] = nrm[1];
    l->ptr[f] = en->nz;
    GDR_CALL_GOTO(rc, done, field_load(g, P, nrm, l->range[2 * ln], l->range[2 * ln + 1], list, l,
                                       en, &l->total[f]));
  }
  l->nfield = f0 + n;
  l->ptr[l->nfield] = en->nz;
done:
  free(s);
  return rc;
}

int gdr_laneload_create_paths(const gdr_model *m, int elset, int nlanes, const gdr_lanepath *paths,
                              double width, const double *range, double track, gdr_laneload **out)
{
  *out = NULL;
  GDR_CHECK(nlanes >= 1 && width > 0.0 && paths, GDR_ERR_ARG,
            "lane load: need lanes and a width > 0");
  int rc = 0, *list = NULL;
  psg_deckgeom g;
  memset(&g, 0, sizeof g);
  lane_geo lg = {NULL, NULL, 0.0};
  entries en = {0, 0};
  gdr_laneload *l = calloc(1, sizeof *l);
  GDR_CHECK(l, GDR_ERR_NOMEM, "lane load: out of memory");
  l->width = width;
  l->nlanes = nlanes;
  l->foff = malloc(sizeof(int) * ((size_t)nlanes + 1));
  l->org = calloc((size_t)nlanes, sizeof(double));
  GDR_CHECK_GOTO(rc, fail, l->foff && l->org, GDR_ERR_NOMEM, "lane load: out of memory");
  GDR_CALL_GOTO(rc, fail, psg_laneload_ranges(l, range));
  GDR_CALL_GOTO(rc, fail, select_elements(m, elset, l));
  GDR_CALL_GOTO(rc, fail, psg_deckgeom_create(m, l->loaded, l->nloaded, &g));
  list = malloc(sizeof(int) * (size_t)psg_deck_near_cap(&g));
  GDR_CHECK_GOTO(rc, fail, list, GDR_ERR_NOMEM, "lane load: out of memory");
  for (int ln = 0; ln < nlanes; ln++) {
    GDR_CHECK_GOTO(rc, fail, paths[ln].n >= 2 && paths[ln].xyz, GDR_ERR_ARG,
                   "lane %d: a path needs two points or more", ln + 1);
    l->foff[ln] = l->nfield;
    GDR_CALL_GOTO(rc, fail, geo_make(&paths[ln], ln, &lg));
    GDR_CALL_GOTO(rc, fail, lane_fields(&g, &lg, ln, track, list, l, &en));
    free(lg.s);
    lg.s = NULL;
  }
  l->foff[nlanes] = l->nfield;
  free(list);
  psg_deckgeom_free(&g);
  *out = l;
  return 0;
fail:
  free(lg.s);
  free(list);
  psg_deckgeom_free(&g);
  gdr_laneload_destroy(&l);
  return rc;
}

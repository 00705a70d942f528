/* test_box_girder.c — the parametric box girder mesh: counts of the reference bridge, a
 * connected mesh with shared junction nodes, part areas, normals and node order, sets and
 * sections, mass per length against section_props, diaphragms, appending to a model, the
 * bearing conditions (no rigid-body motion), deck parameters, the split around the section
 * given by N CANTILEVER / N BAY / N WEB (nested meshes when it is scaled) and every error path. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "girder/box_girder.h"
#include "girder/deck.h"
#include "girder/error.h"
#include "girder/input.h"
#include "girder/model.h"
#include "girder/params.h"
#include "girder/section_props.h"
#include "../testutil.h"

static gdr_model *make(const gdr_box_params *p)
{
  gdr_model *m = NULL;
  ck_assert_int_eq(gdr_model_create(&m), 0);
  int rc = gdr_box_girder_generate(p, m);
  if (rc != 0) {
    gdr_error_print(stderr);
  }
  ck_assert_int_eq(rc, 0);
  return m;
}

static void sub3(const double *a, const double *b, double *c)
{
  for (int i = 0; i < 3; i++) {
    c[i] = a[i] - b[i];
  }
}

static void cross3(const double *a, const double *b, double *c)
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

static double norm3(const double *a)
{
  return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

static const double *X(const gdr_model *m, int e, int v)
{
  return m->nodes[m->elems[e].node[v]].x;
}

static double quad_area(const gdr_model *m, int e)
{
  double d1[3], d2[3], c[3];
  sub3(X(m, e, 2), X(m, e, 0), d1);
  sub3(X(m, e, 3), X(m, e, 1), d2);
  cross3(d1, d2, c);
  return 0.5 * norm3(c);
}

/* Unit normal (x1 - x0) × (x3 - x0). */
static void quad_normal(const gdr_model *m, int e, double *n)
{
  double a[3], b[3];
  sub3(X(m, e, 1), X(m, e, 0), a);
  sub3(X(m, e, 3), X(m, e, 0), b);
  cross3(a, b, n);
  double l = norm3(n);
  for (int i = 0; i < 3; i++) {
    n[i] /= l;
  }
}

static const gdr_set *elset(const gdr_model *m, const char *name)
{
  int i = gdr_model_find_elset(m, name);
  ck_assert_msg(i >= 0, "element set %s missing", name);
  return &m->elsets[i];
}

static const gdr_set *nset(const gdr_model *m, const char *name)
{
  int i = gdr_model_find_nset(m, name);
  ck_assert_msg(i >= 0, "node set %s missing", name);
  return &m->nsets[i];
}

static double set_area(const gdr_model *m, const gdr_set *s)
{
  double a = 0.0;
  for (int i = 0; i < s->n; i++) {
    a += quad_area(m, s->item[i]);
  }
  return a;
}

static int uf_find(int *parent, int i)
{
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

/* Number of connected components of the mesh (nodes joined through elements). */
static int components(const gdr_model *m)
{
  int *parent = malloc((size_t)m->nnodes * sizeof(int));
  ck_assert(parent != NULL);
  for (int i = 0; i < m->nnodes; i++) {
    parent[i] = i;
  }
  for (int e = 0; e < m->nelems; e++) {
    for (int v = 1; v < 4; v++) {
      int a = uf_find(parent, m->elems[e].node[0]), b = uf_find(parent, m->elems[e].node[v]);
      parent[a] = b;
    }
  }
  int nc = 0;
  for (int i = 0; i < m->nnodes; i++) {
    nc += uf_find(parent, i) == i;
  }
  free(parent);
  return nc;
}

static int *elements_per_node(const gdr_model *m)
{
  int *cnt = calloc((size_t)m->nnodes, sizeof(int));
  ck_assert(cnt != NULL);
  for (int e = 0; e < m->nelems; e++) {
    for (int v = 0; v < 4; v++) {
      cnt[m->elems[e].node[v]]++;
    }
  }
  return cnt;
}

static void assert_sorted_unique(const gdr_set *s, int limit)
{
  ck_assert_msg(s->n > 0, "set %s is empty", s->name);
  for (int i = 0; i < s->n; i++) {
    ck_assert(s->item[i] >= 0 && s->item[i] < limit);
    if (i > 0) {
      ck_assert_msg(s->item[i] > s->item[i - 1], "set %s not sorted / unique", s->name);
    }
  }
}

/* TYPE=S8R: the same quads with a node at the middle of every edge, shared by the quads on it;
 * a node set holding both ends of an edge holds its midside node, and no other. */
START_TEST(test_box_s8r)
{
  gdr_box_params p = gdr_box_params_default(), q = p;
  char err[256];
  ck_assert_int_eq(gdr_box_params_set(&p, "TYPE", "S8R", err, sizeof err), 0);
  ck_assert_int_eq(gdr_box_params_set(&p, "NX", "20", err, sizeof err), 0);
  ck_assert_int_eq(gdr_box_params_set(&q, "NX", "20", err, sizeof err), 0);
  gdr_model *m = make(&p), *l = make(&q);
  ck_assert_int_eq(m->nelems, l->nelems);
  /* the linear mesh's distinct edges, counted independently: each once as (min, max) */
  int nedge = 0;
  for (int e = 0; e < l->nelems; e++) {
    for (int j = 0; j < 4; j++) {
      int a = l->elems[e].node[j], b = l->elems[e].node[(j + 1) % 4], dup = 0;
      for (int f = 0; f < e && !dup; f++) {
        for (int k = 0; k < 4 && !dup; k++) {
          int c = l->elems[f].node[k], d = l->elems[f].node[(k + 1) % 4];
          dup = (c == a && d == b) || (c == b && d == a);
        }
      }
      nedge += !dup;
    }
  }
  ck_assert_int_eq(m->nnodes, l->nnodes + nedge);
  int ms = gdr_model_find_nset(m, "MIDSPAN");
  ck_assert_int_ge(ms, 0);
  unsigned char *in = calloc((size_t)m->nnodes, 1);
  for (int i = 0; i < m->nsets[ms].n; i++) {
    in[m->nsets[ms].item[i]] = 1;
  }
  for (int e = 0; e < m->nelems; e++) {
    const gdr_element *el = &m->elems[e];
    ck_assert_int_eq(el->type, GDR_ELEM_S8R);
    for (int j = 0; j < 4; j++) {
      ck_assert_int_eq(el->node[j], l->elems[e].node[j]); /* the corners kept */
      const double *a = m->nodes[el->node[j]].x, *b = m->nodes[el->node[(j + 1) % 4]].x;
      const double *c = m->nodes[el->node[4 + j]].x;
      for (int d = 0; d < 3; d++) {
        ck_assert_double_eq_tol(c[d], 0.5 * (a[d] + b[d]), 1e-12);
      }
      ck_assert_int_eq(in[el->node[4 + j]], in[el->node[j]] && in[el->node[(j + 1) % 4]]);
    }
  }
  free(in);
  printf("box girder S8R, NX = 20: %d elements, %d nodes (the S4R mesh %d nodes, %d edges)\n",
         m->nelems, m->nnodes, l->nnodes, nedge);
  gdr_model_destroy(&m);
  gdr_model_destroy(&l);
}
END_TEST

START_TEST(test_box40_counts)
{
  gdr_box_params p = gdr_box_params_default();
  gdr_box_layout l;
  ck_assert_int_eq(gdr_box_girder_layout(&p, &l), 0);
  ck_assert_int_eq(l.n_cantilever, 3);
  ck_assert_int_eq(l.n_bay, 3);
  ck_assert_int_eq(l.n_web, 2);
  ck_assert_int_eq(2 * l.n_cantilever + 4 * l.n_bay + 3 * l.n_web, 24);
  ck_assert_int_eq(l.n_section, 23);
  ck_assert_int_eq(l.nnodes, 201 * 23);
  ck_assert_int_eq(l.nelems, 4800);
  ck_assert_int_eq(l.ndof, 27738);
  ck_assert_double_eq_tol(l.h, 2.275, 1e-14);
  ck_assert_double_eq_tol(l.top_box_width, 8.0, 1e-14);
  ck_assert_double_eq_tol(l.lane_y[0], -4.0 / 3.0, 1e-12);
  ck_assert_double_eq_tol(l.lane_y[1], 4.0 / 3.0, 1e-12);
  printf("box40 mesh: %d nodes, %d elements, %d DOF (paper: 29,040 DOF)\n", l.nnodes, l.nelems,
         l.ndof);

  gdr_model *m = make(&p);
  ck_assert_int_eq(m->nnodes, l.nnodes);
  ck_assert_int_eq(m->nelems, 4800);
  ck_assert_int_eq(m->nmaterials, 2);
  ck_assert_int_eq(m->nsections, 7); /* CANTILEVER_L, TOP_SLAB, CANTILEVER_R, 3 webs, bottom */
  ck_assert_int_eq(m->nelsets, 8);
  ck_assert_int_eq(m->nnsets, 11); /* 8 as ever, and SUPPORT_1, SUPPORT_2, MIDSPAN_1 */
  for (int e = 0; e < m->nelems; e++) {
    ck_assert_int_eq(m->elems[e].type, GDR_ELEM_S4R);
    ck_assert_int_eq(m->elems[e].id, e + 1);
  }
  for (int i = 0; i < m->nnodes; i++) {
    ck_assert_int_eq(m->nodes[i].id, i + 1);
  }
  ck_assert_int_eq(gdr_model_node_index(m, 4623), 4622);
  ck_assert_int_eq(gdr_model_elem_index(m, 4800), 4799);
  gdr_model_destroy(&m);
}
END_TEST

START_TEST(test_connectivity)
{
  gdr_box_params p = gdr_box_params_default();
  p.nx = 20; /* same section, fewer stations */
  gdr_model *m = make(&p);
  gdr_box_layout l;
  ck_assert_int_eq(gdr_box_girder_layout(&p, &l), 0);
  ck_assert_int_eq(components(m), 1);
  int *cnt = elements_per_node(m);
  for (int i = 0; i < m->nnodes; i++) {
    ck_assert_msg(cnt[i] >= 1, "node %d belongs to no element", m->nodes[i].id);
  }
  /* the 6 web–slab junctions of every station: web tops and web feet */
  int njunction = 0;
  double h = l.h, yt[3] = {-4.0, 0.0, 4.0}, yb[3] = {-3.0, 0.0, 3.0};
  for (int i = 0; i < m->nnodes; i++) {
    const double *x = m->nodes[i].x;
    for (int w = 0; w < 3; w++) {
      int top = fabs(x[1] - yt[w]) < 1e-12 && fabs(x[2]) < 1e-12;
      int foot = fabs(x[1] - yb[w]) < 1e-12 && fabs(x[2] + h) < 1e-12;
      if (top || foot) {
        njunction++;
        int interior = x[0] > 1e-9 && x[0] < p.span - 1e-9;
        int expect = (w == 1 ? 3 : (top ? 3 : 2)) * (interior ? 2 : 1);
        ck_assert_msg(cnt[i] >= 3 || (!interior && w != 1 && foot && cnt[i] == 2),
                      "junction node %d shared by %d elements", m->nodes[i].id, cnt[i]);
        ck_assert_int_eq(cnt[i], expect);
      }
    }
  }
  ck_assert_int_eq(njunction, 6 * (p.nx + 1));
  /* no two nodes at the same place (the walls share, never duplicate, their junctions) */
  for (int i = 0; i < l.n_section; i++) {
    for (int j = i + 1; j < l.n_section; j++) {
      double d[3];
      sub3(m->nodes[i].x, m->nodes[j].x, d);
      ck_assert(norm3(d) > 1e-6);
    }
  }
  free(cnt);
  gdr_model_destroy(&m);
}
END_TEST

START_TEST(test_part_areas)
{
  gdr_box_params p = gdr_box_params_default();
  p.nx = 40;
  gdr_model *m = make(&p);
  double L = p.span, h = 2.275, web = sqrt(1.0 + h * h);
  ck_assert(tu_rel(set_area(m, elset(m, "CANTILEVER_L")), 2.0 * L) < 1e-12);
  ck_assert(tu_rel(set_area(m, elset(m, "CANTILEVER_R")), 2.0 * L) < 1e-12);
  ck_assert(tu_rel(set_area(m, elset(m, "TOP_SLAB")), 8.0 * L) < 1e-12);
  ck_assert(tu_rel(set_area(m, elset(m, "WEB_1")), web * L) < 1e-12);
  ck_assert(tu_rel(set_area(m, elset(m, "WEB_2")), h * L) < 1e-12);
  ck_assert(tu_rel(set_area(m, elset(m, "WEB_3")), web * L) < 1e-12);
  ck_assert(tu_rel(set_area(m, elset(m, "BOTTOM_FLANGE")), 6.0 * L) < 1e-12);
  ck_assert(tu_rel(set_area(m, elset(m, "ALL")), (12.0 + 6.0 + 2.0 * web + h) * L) < 1e-12);
  gdr_model_destroy(&m);
}
END_TEST

/* Every element planar and convex with nodes counter-clockwise about its normal. */
static void assert_ccw(const gdr_model *m, int e, const double *n)
{
  for (int v = 0; v < 4; v++) {
    double a[3], b[3], c[3];
    sub3(X(m, e, (v + 1) % 4), X(m, e, v), a);
    sub3(X(m, e, (v + 3) % 4), X(m, e, v), b);
    cross3(a, b, c);
    double l = norm3(c);
    ck_assert(l > 0.0);
    ck_assert_msg(c[0] * n[0] + c[1] * n[1] + c[2] * n[2] > (1.0 - 1e-12) * l,
                  "element %d: corner %d not counter-clockwise / not planar", m->elems[e].id, v);
  }
}

START_TEST(test_normals)
{
  gdr_box_params p = gdr_box_params_default();
  p.nx = 10;
  p.diaphragms = 1;
  p.t_diaphragm = 0.025;
  gdr_model *m = make(&p);
  const char *slabs[4] = {"CANTILEVER_L", "TOP_SLAB", "CANTILEVER_R", "BOTTOM_FLANGE"};
  for (int s = 0; s < 4; s++) {
    const gdr_set *set = elset(m, slabs[s]);
    for (int i = 0; i < set->n; i++) {
      double n[3];
      quad_normal(m, set->item[i], n);
      ck_assert(n[2] > 1.0 - 1e-14);
      assert_ccw(m, set->item[i], n);
    }
  }
  const double h = 2.275, yt[3] = {-4.0, 0.0, 4.0}, yb[3] = {-3.0, 0.0, 3.0};
  for (int w = 0; w < 3; w++) {
    char name[16];
    snprintf(name, sizeof name, "WEB_%d", w + 1);
    const gdr_set *set = elset(m, name);
    double L = sqrt((yb[w] - yt[w]) * (yb[w] - yt[w]) + h * h);
    double expect[3] = {0.0, h / L, (yb[w] - yt[w]) / L}; /* +y, tilted with the web */
    for (int i = 0; i < set->n; i++) {
      double n[3];
      quad_normal(m, set->item[i], n);
      for (int k = 0; k < 3; k++) {
        ck_assert_double_eq_tol(n[k], expect[k], 1e-12);
      }
      assert_ccw(m, set->item[i], n);
    }
  }
  const gdr_set *dia = elset(m, "DIAPHRAGMS");
  for (int i = 0; i < dia->n; i++) {
    double n[3];
    quad_normal(m, dia->item[i], n);
    ck_assert(n[0] > 1.0 - 1e-14);
    assert_ccw(m, dia->item[i], n);
  }
  gdr_model_destroy(&m);
}
END_TEST

START_TEST(test_sets_and_sections)
{
  gdr_box_params p = gdr_box_params_default();
  p.nx = 16;
  gdr_model *m = make(&p);
  const double L = p.span, h = 2.275;
  const char *nsets[8] = {"SUPPORT_A", "SUPPORT_B", "BEARINGS", "END_A",
                          "END_B",     "MIDSPAN",   "LANE_1",   "LANE_2"};
  for (int s = 0; s < 8; s++) {
    assert_sorted_unique(nset(m, nsets[s]), m->nnodes);
  }
  for (int s = 0; s < m->nelsets; s++) {
    assert_sorted_unique(&m->elsets[s], m->nelems);
  }
  const gdr_set *mid = nset(m, "MIDSPAN");
  ck_assert_int_eq(mid->n, 23);
  for (int i = 0; i < mid->n; i++) {
    ck_assert(m->nodes[mid->item[i]].x[0] == 0.5 * L);
  }
  const gdr_set *A = nset(m, "SUPPORT_A"), *B = nset(m, "SUPPORT_B");
  ck_assert_int_eq(A->n, 3);
  ck_assert_int_eq(B->n, 3);
  ck_assert_int_eq(nset(m, "BEARINGS")->n, 6);
  const double yb[3] = {-3.0, 0.0, 3.0};
  for (int i = 0; i < 3; i++) {
    const double *xa = m->nodes[A->item[i]].x, *xb = m->nodes[B->item[i]].x;
    ck_assert(xa[0] == 0.0 && xb[0] == L);
    ck_assert_double_eq_tol(xa[1], yb[i], 1e-14);
    ck_assert_double_eq_tol(xb[1], yb[i], 1e-14);
    ck_assert_double_eq_tol(xa[2], -h, 1e-14);
    ck_assert_double_eq_tol(xb[2], -h, 1e-14);
  }
  const gdr_set *ea = nset(m, "END_A"), *eb = nset(m, "END_B");
  ck_assert_int_eq(ea->n, 23);
  for (int i = 0; i < ea->n; i++) {
    ck_assert(m->nodes[ea->item[i]].x[0] == 0.0 && m->nodes[eb->item[i]].x[0] == L);
  }
  for (int l = 0; l < 2; l++) {
    const gdr_set *lane = nset(m, l == 0 ? "LANE_1" : "LANE_2");
    ck_assert_int_eq(lane->n, p.nx + 1);
    for (int i = 0; i < lane->n; i++) {
      const double *x = m->nodes[lane->item[i]].x;
      ck_assert_double_eq_tol(x[0], L * i / p.nx, 1e-12);
      ck_assert_double_eq_tol(x[1], (l == 0 ? -4.0 : 4.0) / 3.0, 1e-12);
      ck_assert(x[2] == 0.0);
    }
  }

  /* the part sets partition ALL, each with its own section of the right material */
  const char *parts[7] = {"CANTILEVER_L", "TOP_SLAB", "CANTILEVER_R", "WEB_1",
                          "WEB_2",        "WEB_3",    "BOTTOM_FLANGE"};
  const double t[7] = {0.25, 0.25, 0.25, 0.20, 0.20, 0.20, 0.20};
  const char *mat[7] = {"CONCRETE_C40_50", "CONCRETE_C40_50", "CONCRETE_C40_50", "STEEL_S355",
                        "STEEL_S355",      "STEEL_S355",      "STEEL_S355"};
  int *owner = calloc((size_t)m->nelems, sizeof(int));
  ck_assert(owner != NULL);
  for (int s = 0; s < 7; s++) {
    const gdr_set *set = elset(m, parts[s]);
    int si = -1;
    for (int k = 0; k < m->nsections; k++) {
      if (m->sections[k].elset == gdr_model_find_elset(m, parts[s])) {
        ck_assert_int_eq(si, -1);
        si = k;
      }
    }
    ck_assert_int_ge(si, 0);
    ck_assert_double_eq_tol(m->sections[si].thickness, t[s], 1e-15);
    ck_assert_str_eq(m->materials[m->sections[si].material].name, mat[s]);
    for (int i = 0; i < set->n; i++) {
      owner[set->item[i]]++;
      ck_assert_int_eq(m->elems[set->item[i]].section, si);
      ck_assert_str_eq(gdr_model_elem_material(m, set->item[i])->name, mat[s]);
      ck_assert_double_eq_tol(gdr_model_elem_thickness(m, set->item[i]), t[s], 1e-15);
    }
  }
  ck_assert_int_eq(elset(m, "ALL")->n, m->nelems);
  for (int e = 0; e < m->nelems; e++) {
    ck_assert_int_eq(owner[e], 1);
  }
  free(owner);
  const gdr_material *steel = gdr_model_elem_material(m, elset(m, "WEB_2")->item[0]);
  ck_assert(steel->E == 200e9 && steel->nu == 0.3 && steel->rho == 7850.0);
  ck_assert(steel->has_elastic && steel->has_density);
  const gdr_material *conc = gdr_model_elem_material(m, elset(m, "TOP_SLAB")->item[0]);
  ck_assert(conc->E == 35e9 && conc->nu == 0.2 && conc->rho == 2500.0);
  gdr_model_destroy(&m);
}
END_TEST

/* Mass of the walls per span length from the mesh: sum area t rho / L. */
static double mesh_mass_per_length(const gdr_model *m, double L)
{
  int dia = gdr_model_find_elset(m, "DIAPHRAGMS");
  double mass = 0.0;
  for (int e = 0; e < m->nelems; e++) {
    if (dia >= 0 && m->elems[e].section == m->nsections - 1) {
      continue; /* DIAPHRAGMS is the last section */
    }
    mass += quad_area(m, e) * gdr_model_elem_thickness(m, e) * gdr_model_elem_material(m, e)->rho;
  }
  return mass / L;
}

START_TEST(test_mass_per_length)
{
  gdr_box_params p = gdr_box_params_default();
  p.nx = 20;
  gdr_section_props sp;
  ck_assert_int_eq(gdr_box_section_props(&p, &sp), 0);
  gdr_model *m = make(&p);
  ck_assert(tu_rel(mesh_mass_per_length(m, p.span), sp.mass_per_length) < 1e-12);
  gdr_model_destroy(&m);

  /* an unusual section: 4 webs (inclined interior webs), thick cantilevers, all steel */
  p = gdr_box_params_default();
  p.nx = 6;
  p.nwebs = 4;
  p.naround = 32; /* 2c + 6k + 4w: even */
  p.t_cantilever = 0.3172;
  p.bottom_width = 7.413;
  p.part_mat[GDR_BOX_PART_TOP] = GDR_BOX_MAT_BOX;
  ck_assert_int_eq(gdr_box_section_props(&p, &sp), 0);
  ck_assert_int_eq(sp.ncells, 3);
  m = make(&p);
  ck_assert(tu_rel(mesh_mass_per_length(m, p.span), sp.mass_per_length) < 1e-12);
  ck_assert_int_eq(components(m), 1);
  gdr_model_destroy(&m);
}
END_TEST

START_TEST(test_diaphragms)
{
  gdr_box_params p = gdr_box_params_default();
  p.nx = 8;
  p.diaphragms = 1;
  p.t_diaphragm = 0.025;
  gdr_box_layout l;
  ck_assert_int_eq(gdr_box_girder_layout(&p, &l), 0);
  /* per cell and end: k × w = 3 × 2 elements, (k-1)(w-1) = 2 interior nodes */
  ck_assert_int_eq(l.nelems_diaphragm, 2 * 2 * 6);
  ck_assert_int_eq(l.nnodes, 9 * 23 + 2 * 2 * 2);
  gdr_model *m = make(&p);
  ck_assert_int_eq(m->nelems, 8 * 24 + 24);
  ck_assert_int_eq(components(m), 1);
  const gdr_set *dia = elset(m, "DIAPHRAGMS");
  ck_assert_int_eq(dia->n, 24);
  ck_assert_double_eq_tol(m->sections[m->nsections - 1].thickness, 0.025, 1e-15);
  ck_assert_str_eq(gdr_model_elem_material(m, dia->item[0])->name, "STEEL_S355");
  /* two trapezoidal cells (top 4 m, bottom 3 m, height 2.275 m) at each end */
  ck_assert(tu_rel(set_area(m, dia), 2.0 * 2.0 * 3.5 * 2.275) < 1e-12);
  ck_assert_int_eq(nset(m, "END_A")->n, 23 + 4);
  ck_assert_int_eq(nset(m, "END_B")->n, 23 + 4);
  for (int i = 0; i < nset(m, "END_B")->n; i++) {
    ck_assert(m->nodes[nset(m, "END_B")->item[i]].x[0] == p.span);
  }
  /* every diaphragm node that lies on a wall is that wall's node: no duplicate positions */
  const gdr_set *ea = nset(m, "END_A");
  for (int i = 0; i < ea->n; i++) {
    for (int j = i + 1; j < ea->n; j++) {
      double d[3];
      sub3(m->nodes[ea->item[i]].x, m->nodes[ea->item[j]].x, d);
      ck_assert(norm3(d) > 1e-6);
    }
  }
  int *cnt = elements_per_node(m);
  for (int i = 0; i < dia->n; i++) {
    for (int v = 0; v < 4; v++) {
      ck_assert_int_ge(cnt[m->elems[dia->item[i]].node[v]], 2);
    }
  }
  free(cnt);
  ck_assert(tu_rel(mesh_mass_per_length(m, p.span), 28294.9) < 1e-5);
  gdr_model_destroy(&m);
}
END_TEST

START_TEST(test_other_shapes)
{
  /* a single cell without cantilevers, S4, bearings under the (outer) webs */
  gdr_box_params p = gdr_box_params_default();
  p.nwebs = 2;
  p.cantilever = 0.0;
  p.width = 6.317;
  p.bottom_width = 4.129;
  p.naround = 16;
  p.nx = 12;
  p.elem_type = GDR_ELEM_S4;
  p.bearings = GDR_BOX_BEARINGS_OUTER;
  p.lane_offset = 0.0;
  gdr_box_layout l;
  ck_assert_int_eq(gdr_box_girder_layout(&p, &l), 0);
  ck_assert_int_eq(l.n_cantilever, 0);
  ck_assert_int_eq(2 * l.n_bay + 2 * l.n_web, 16);
  ck_assert_int_eq(l.n_section, 16); /* one closed loop: as many nodes as elements */
  gdr_model *m = make(&p);
  ck_assert_int_eq(m->nelems, 12 * 16);
  ck_assert_int_eq(m->nnodes, 13 * 16);
  ck_assert_int_eq(m->elems[0].type, GDR_ELEM_S4);
  ck_assert_int_eq(gdr_model_find_elset(m, "CANTILEVER_L"), -1);
  ck_assert_int_eq(nset(m, "SUPPORT_A")->n, 2);
  ck_assert_int_eq(components(m), 1);
  /* LANE OFFSET=0: the node lines nearest the centre line, mirror images of each other */
  ck_assert(l.lane_y[0] <= 0.0 && l.lane_y[0] == -l.lane_y[1]);
  ck_assert(fabs(l.lane_y[0]) <= 0.5 * p.width / l.n_bay + 1e-12);
  ck_assert_int_eq(nset(m, "LANE_1")->item[0] == nset(m, "LANE_2")->item[0], l.lane_y[0] == 0.0);
  int *cnt = elements_per_node(m);
  for (int i = 0; i < m->nnodes; i++) {
    int end = m->nodes[i].x[0] == 0.0 || m->nodes[i].x[0] == p.span;
    ck_assert_int_eq(cnt[i], end ? 2 : 4);
  }
  free(cnt);
  gdr_model_destroy(&m);

  /* five webs with OUTER bearings: bearings only under webs 1 and 5 */
  p = gdr_box_params_default();
  p.nwebs = 5;
  p.naround = 45;
  p.nx = 4;
  p.width = 21.37;
  p.bottom_width = 14.11;
  p.bearings = GDR_BOX_BEARINGS_OUTER;
  m = make(&p);
  ck_assert_int_eq(components(m), 1);
  const gdr_set *A = nset(m, "SUPPORT_A");
  ck_assert_int_eq(A->n, 2);
  ck_assert_double_eq_tol(m->nodes[A->item[0]].x[1], -0.5 * 14.11, 1e-12);
  ck_assert_double_eq_tol(m->nodes[A->item[1]].x[1], 0.5 * 14.11, 1e-12);
  gdr_model_destroy(&m);
}
END_TEST

START_TEST(test_append_and_clash)
{
  gdr_model *m = NULL;
  ck_assert_int_eq(gdr_model_create(&m), 0);
  m->nodes = calloc(1, sizeof(gdr_node));
  m->elems = calloc(1, sizeof(gdr_element));
  ck_assert(m->nodes && m->elems);
  m->nnodes = 1;
  m->nodes[0].id = 1000;
  m->nelems = 1;
  m->elems[0].id = 77;
  m->elems[0].section = -1;
  gdr_box_params p = gdr_box_params_default();
  p.nx = 4;
  p.src_line = 12;
  ck_assert_int_eq(gdr_box_girder_generate(&p, m), 0);
  ck_assert_int_eq(m->nnodes, 1 + 5 * 23);
  ck_assert_int_eq(m->nodes[1].id, 1001);
  ck_assert_int_eq(m->elems[1].id, 78);
  ck_assert_int_eq(m->elems[1].src_line, 12);
  ck_assert_int_eq(gdr_model_node_index(m, 1001), 1);
  for (int e = 1; e < m->nelems; e++) {
    for (int v = 0; v < 4; v++) {
      ck_assert_int_ge(m->elems[e].node[v], 1);
    }
  }
  ck_assert_int_eq(elset(m, "ALL")->item[0], 1);

  /* a second girder clashes: first on the materials, then on the set names */
  int nn = m->nnodes, ne = m->nelems, nm = m->nmaterials, nes = m->nelsets, nns = m->nnsets;
  gdr_error_clear();
  ck_assert_int_eq(gdr_box_girder_generate(&p, m), GDR_ERR_ARG);
  ck_assert(strstr(gdr_error_last(), "STEEL_S355") != NULL ||
            strstr(gdr_error_last(), "CONCRETE_C40_50") != NULL);
  gdr_error_clear();
  snprintf(p.mat[0].name, sizeof p.mat[0].name, "STEEL_2");
  snprintf(p.mat[1].name, sizeof p.mat[1].name, "CONCRETE_2");
  ck_assert_int_eq(gdr_box_girder_generate(&p, m), GDR_ERR_ARG);
  ck_assert(strstr(gdr_error_last(), "already defined") != NULL);
  gdr_error_clear();
  ck_assert_int_eq(m->nnodes, nn);
  ck_assert_int_eq(m->nelems, ne);
  ck_assert_int_eq(m->nmaterials, nm);
  ck_assert_int_eq(m->nelsets, nes);
  ck_assert_int_eq(m->nnsets, nns);
  ck_assert_int_eq(gdr_box_girder_generate(&p, NULL), GDR_ERR_ARG);
  gdr_error_clear();
  gdr_model_destroy(&m);
}
END_TEST

/* Rank of the bearing constraints over the 6 rigid-body modes: C^T C positive definite. */
START_TEST(test_bearings)
{
  gdr_box_params p = gdr_box_params_default();
  p.nx = 6;
  gdr_model *m = make(&p);
  gdr_bc *bc = NULL;
  int nbc = 0;
  ck_assert_int_eq(gdr_box_girder_bearings(m, &bc, &nbc), 0);
  ck_assert_int_eq(nbc, 3 * 3 + 3 * 2);
  const gdr_set *A = nset(m, "SUPPORT_A"), *B = nset(m, "SUPPORT_B");
  for (int i = 0; i < 9; i++) {
    ck_assert_int_eq(bc[i].node, A->item[i / 3]);
    ck_assert_int_eq(bc[i].dof, i % 3);
    ck_assert(bc[i].value == 0.0);
  }
  for (int i = 0; i < 6; i++) {
    ck_assert_int_eq(bc[9 + i].node, B->item[i / 2]);
    ck_assert_int_eq(bc[9 + i].dof, 1 + i % 2);
  }
  /* rigid mode r: u = t + omega × x; row of C = the constrained component */
  double CtC[36] = {0};
  for (int i = 0; i < nbc; i++) {
    const double *x = m->nodes[bc[i].node].x;
    double row[6] = {0};
    int d = bc[i].dof;
    row[d] = 1.0; /* translation along d */
    for (int r = 0; r < 3; r++) {
      double om[3] = {0, 0, 0}, u[3];
      om[r] = 1.0;
      cross3(om, x, u);
      row[3 + r] = u[d];
    }
    for (int a = 0; a < 6; a++) {
      for (int b = 0; b < 6; b++) {
        CtC[a * 6 + b] += row[a] * row[b];
      }
    }
  }
  for (int j = 0; j < 6; j++) { /* Cholesky: every pivot clearly positive */
    double dd = CtC[j * 6 + j];
    for (int k = 0; k < j; k++) {
      dd -= CtC[j * 6 + k] * CtC[j * 6 + k];
    }
    ck_assert_msg(dd > 1e-6, "rigid-body mode %d not restrained", j);
    dd = sqrt(dd);
    CtC[j * 6 + j] = dd;
    for (int i = j + 1; i < 6; i++) {
      double v = CtC[i * 6 + j];
      for (int k = 0; k < j; k++) {
        v -= CtC[i * 6 + k] * CtC[j * 6 + k];
      }
      CtC[i * 6 + j] = v / dd;
    }
  }
  free(bc);

  gdr_model *empty = NULL;
  ck_assert_int_eq(gdr_model_create(&empty), 0);
  gdr_error_clear();
  ck_assert_int_eq(gdr_box_girder_bearings(empty, &bc, &nbc), GDR_ERR_ARG);
  ck_assert(bc == NULL && nbc == 0);
  gdr_error_clear();
  gdr_model_destroy(&empty);
  gdr_model_destroy(&m);
}
END_TEST

/* bearing plates: the bottom-flange nodes of the end sections within BEARING WIDTH / 2 of a
 * bearing's web foot join the support sets (box40 bottom flange: 1 m node spacing, feet at
 * y = -3, 0, 3 m) */
START_TEST(test_bearing_width)
{
  static const struct {
    int layout;
    double width;
    int n;
  } cases[] = {{GDR_BOX_BEARINGS_WEBS, 0.0, 3},   {GDR_BOX_BEARINGS_WEBS, 1.0, 3},
               {GDR_BOX_BEARINGS_WEBS, 2.0, 7},   {GDR_BOX_BEARINGS_WEBS, 6.0, 7},
               {GDR_BOX_BEARINGS_OUTER, 2.0, 4},  {GDR_BOX_BEARINGS_OUTER, 4.1, 6}};
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    gdr_box_params p = gdr_box_params_default();
    p.nx = 4;
    p.bearings = cases[c].layout;
    p.bearing_width = cases[c].width;
    gdr_model *m = make(&p);
    const gdr_set *A = nset(m, "SUPPORT_A"), *B = nset(m, "SUPPORT_B");
    ck_assert_int_eq(A->n, cases[c].n);
    ck_assert_int_eq(B->n, cases[c].n);
    ck_assert_int_eq(nset(m, "BEARINGS")->n, 2 * cases[c].n);
    double zb = -(p.depth - 0.5 * p.t_top - 0.5 * p.t_bottom);
    for (int i = 0; i < A->n; i++) {
      const double *xa = m->nodes[A->item[i]].x, *xb = m->nodes[B->item[i]].x;
      ck_assert_double_eq_tol(xa[0], 0.0, 1e-12);
      ck_assert_double_eq_tol(xb[0], p.span, 1e-9);
      ck_assert_double_eq_tol(xa[2], zb, 1e-12);
      ck_assert_double_eq_tol(xb[1], xa[1], 1e-12);
      double dmin = HUGE_VAL; /* within half the plate of a used web foot */
      for (int w = 0; w < 3; w++) {
        double yf = -3.0 + 3.0 * w;
        int used = cases[c].layout == GDR_BOX_BEARINGS_WEBS || w != 1;
        dmin = used ? fmin(dmin, fabs(xa[1] - yf)) : dmin;
      }
      ck_assert_double_le(dmin, 0.5 * cases[c].width + 1e-9);
    }
    gdr_model_destroy(&m);
  }
}
END_TEST

START_TEST(test_params_set)
{
  gdr_box_params p = gdr_box_params_default();
  char err[256];
  struct {
    const char *name, *value;
  } ok[] = {{"SPAN", "37.5"},          {"width", "11.0"},
            {"DEPTH", "2.31"},         {"BOTTOM WIDTH", "5.5"},
            {"bottom_width", "5.25"},  {"WEBS", "4"},
            {"CANTILEVER", "1.75"},    {"T TOP", "0.27"},
            {"T_BOTTOM", "0.21"},      {"t  web", "0.19"},
            {"T CANTILEVER", "0.3"},   {"NX", "120"},
            {"NAROUND", "30"},         {"TYPE", "s4"},
            {"BEARINGS", "outer"},     {"LANE OFFSET", "1.75"},
            {"BOX MATERIAL", "s355"},  {"BOX E", "210e9"},
            {"BOX NU", "0.29"},        {"BOX RHO", "7800"},
            {"DECK MATERIAL", "C35"},  {"DECK E", "34e9"},
            {"DECK NU", "0.18"},       {"DECK RHO", "2450"},
            {"MAT TOP", "box"},        {"MAT CANTILEVER", "DECK"},
            {"MAT WEB", "BOX"},        {"MAT BOTTOM", "BOX"},
            {"MAT DIAPHRAGM", "deck"}, {"DIAPHRAGMS", "0.03"},
            {"BEARING WIDTH", "0.5"}};
  for (size_t i = 0; i < sizeof ok / sizeof ok[0]; i++) {
    int rc = gdr_box_params_set(&p, ok[i].name, ok[i].value, err, sizeof err);
    ck_assert_msg(rc == 0, "%s=%s: %s", ok[i].name, ok[i].value, err);
  }
  ck_assert(p.span == 37.5 && p.width == 11.0 && p.depth == 2.31 && p.bottom_width == 5.25);
  ck_assert(p.nwebs == 4 && p.cantilever == 1.75 && p.t_top == 0.27 && p.t_bottom == 0.21);
  ck_assert(p.t_web == 0.19 && p.t_cantilever == 0.3 && p.nx == 120 && p.naround == 30);
  ck_assert(p.elem_type == GDR_ELEM_S4 && p.bearings == GDR_BOX_BEARINGS_OUTER);
  ck_assert(p.lane_offset == 1.75 && p.t_diaphragm == 0.03 && p.bearing_width == 0.5);
  ck_assert_str_eq(p.mat[GDR_BOX_MAT_BOX].name, "S355");
  ck_assert_str_eq(p.mat[GDR_BOX_MAT_DECK].name, "C35");
  ck_assert(p.mat[0].E == 210e9 && p.mat[0].nu == 0.29 && p.mat[0].rho == 7800.0);
  ck_assert(p.mat[1].E == 34e9 && p.mat[1].nu == 0.18 && p.mat[1].rho == 2450.0);
  ck_assert_int_eq(p.part_mat[GDR_BOX_PART_TOP], GDR_BOX_MAT_BOX);
  ck_assert_int_eq(p.part_mat[GDR_BOX_PART_DIAPHRAGM], GDR_BOX_MAT_DECK);
  ck_assert(p.diaphragms == 1);
  ck_assert_int_eq(gdr_box_params_set(&p, "DIAPHRAGMS", "no", err, sizeof err), 0);
  ck_assert(p.diaphragms == 0 && p.t_diaphragm == 0.0);
  ck_assert_int_eq(gdr_box_params_set(&p, "DIAPHRAGMS", "0", err, sizeof err), 0);
  ck_assert(p.diaphragms == 0);
  /* YES takes the web thickness even when T WEB comes later on the card */
  ck_assert_int_eq(gdr_box_params_set(&p, "DIAPHRAGMS", "YES", err, sizeof err), 0);
  ck_assert_int_eq(gdr_box_params_set(&p, "T WEB", "0.0173", err, sizeof err), 0);
  ck_assert(p.diaphragms == 1);
  {
    gdr_model *m = NULL;
    gdr_box_params q = p;
    q.nx = 2;
    q.naround = 4 * 3 + 2 * 2 + 4 * 2; /* WEBS=4 */
    ck_assert_int_eq(gdr_model_create(&m), 0);
    ck_assert_int_eq(gdr_box_girder_generate(&q, m), 0);
    ck_assert_double_eq_tol(m->sections[m->nsections - 1].thickness, 0.0173, 1e-16);
    ck_assert_int_ge(gdr_model_find_elset(m, "DIAPHRAGMS"), 0);
    gdr_model_destroy(&m);
  }
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), 0);

  struct {
    const char *name, *value, *msg;
  } bad[] = {{"SPANN", "40", "unknown"},
             {"SPAN", "-40", "SPAN"},
             {"SPAN", "40m", "SPAN"},
             {"SPAN", NULL, "SPAN"},
             {"WIDTH", "0", "WIDTH"},
             {"WEBS", "1", "WEBS"},
             {"WEBS", "3.5", "WEBS"},
             {"WEBS", "65", "WEBS"},
             {"NX", "201", "even"},
             {"NX", "0", "NX"},
             {"NAROUND", "3", "NAROUND"},
             {"T TOP", "0", "T TOP"},
             {"T CANTILEVER", "-0.1", "T CANTILEVER"},
             {"CANTILEVER", "-1", "CANTILEVER"},
             {"TYPE", "S9R5", "S4R, S4 or S8R"},
             {"BEARINGS", "ALL", "WEBS or OUTER"},
             {"MAT WEB", "STEEL", "BOX or DECK"},
             {"BOX NU", "0.5", "BOX NU"},
             {"DECK E", "nan", "DECK E"},
             {"DECK RHO", "-1", "DECK RHO"},
             {"DIAPHRAGMS", "maybe", "DIAPHRAGMS"},
             {"BOX MATERIAL", "A B", "BOX MATERIAL"},
             {"LANE OFFSET", "1e999", "LANE OFFSET"},
             {"", "1", "unknown"}};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    gdr_box_params q = gdr_box_params_default();
    gdr_box_params q0 = q;
    int rc = gdr_box_params_set(&q, bad[i].name, bad[i].value, err, sizeof err);
    ck_assert_msg(rc == GDR_ERR_PARSE, "%s=%s accepted", bad[i].name, bad[i].value);
    ck_assert_msg(strstr(err, bad[i].msg) != NULL, "%s: message '%s'", bad[i].name, err);
    ck_assert(memcmp(&q, &q0, sizeof q) == 0);
  }
  ck_assert_int_eq(gdr_box_params_set(&p, "SPAN", "1", NULL, 0), 0);
  ck_assert_int_eq(gdr_box_params_set(&p, "SPAN", "x", NULL, 0), GDR_ERR_PARSE);
  ck_assert_int_eq(gdr_box_params_set(NULL, "SPAN", "1", err, sizeof err), GDR_ERR_PARSE);
}
END_TEST

START_TEST(test_params_check)
{
  char err[256];
  gdr_box_params p = gdr_box_params_default();
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), 0);

  p.cantilever = 6.0;
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
  ck_assert(strstr(err, "CANTILEVER") != NULL);

  p = gdr_box_params_default();
  p.depth = 0.2;
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
  ck_assert(strstr(err, "DEPTH") != NULL);

  p = gdr_box_params_default();
  p.nwebs = 2; /* 2c + 2k + 2w is even */
  p.naround = 23;
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
  ck_assert(strstr(err, "NAROUND=23") != NULL && strstr(err, "try NAROUND=24") != NULL);

  p = gdr_box_params_default();
  p.naround = 8; /* three webs need at least 2 + 4 + 3 = 9 */
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
  ck_assert(strstr(err, "try NAROUND=9") != NULL);

  p = gdr_box_params_default();
  p.lane_offset = 6.5;
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
  ck_assert(strstr(err, "LANE OFFSET") != NULL);

  p = gdr_box_params_default();
  p.nx = 7;
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);

  p = gdr_box_params_default();
  p.nx = 100000;
  p.naround = 4096;
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
  ck_assert(strstr(err, "too large") != NULL);

  p = gdr_box_params_default();
  snprintf(p.mat[1].name, sizeof p.mat[1].name, "STEEL_S355");
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
  ck_assert(strstr(err, "both named") != NULL);
  for (int i = 0; i < GDR_BOX_NPART; i++) { /* fine when one slot is unused */
    p.part_mat[i] = GDR_BOX_MAT_BOX;
  }
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), 0);

  p = gdr_box_params_default();
  p.diaphragms = 2;
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);

  p = gdr_box_params_default();
  p.elem_type = 7;
  ck_assert_int_eq(gdr_box_params_check(&p, NULL, 0), GDR_ERR_ARG);

  gdr_box_layout l;
  gdr_error_clear();
  ck_assert_int_eq(gdr_box_girder_layout(&p, &l), GDR_ERR_ARG);
  ck_assert(strstr(gdr_error_last(), "*BOX GIRDER: TYPE") != NULL);
  gdr_error_clear();
  ck_assert_int_eq(gdr_box_girder_layout(NULL, &l), GDR_ERR_ARG);
  ck_assert_int_eq(gdr_box_girder_layout(&p, NULL), GDR_ERR_ARG);
  gdr_error_clear();
}
END_TEST

START_TEST(test_reference_deck)
{
  /* input/box40.inp's *BOX GIRDER card through gdr_box_params_set: the paper's 4,800 S4R */
  gdr_deck *deck = NULL;
  int rc = gdr_deck_read("input/box40.inp", &deck);
  if (rc != 0) {
    gdr_error_print(stderr);
  }
  ck_assert_int_eq(rc, 0);
  int found = 0, nbound = 0, nfreq = 0;
  gdr_box_params p = gdr_box_params_default();
  p.span = 0.0; /* the card must give the span itself */
  for (int c = 0; c < deck->ncards; c++) {
    const gdr_deck_card *card = &deck->cards[c];
    if (strcmp(card->keyword, "BOX GIRDER") == 0) {
      found++;
      ck_assert_int_eq(card->ndata, 0);
      for (int k = 0; k < card->nparams; k++) {
        char err[256];
        rc = gdr_box_params_set(&p, card->param[k].name, card->param[k].value, err, sizeof err);
        ck_assert_msg(rc == 0, "%s", err);
      }
    } else if (strcmp(card->keyword, "BOUNDARY") == 0) {
      nbound = card->ndata;
      ck_assert_str_eq(card->data[0].field[0], "SUPPORT_A");
      ck_assert_str_eq(card->data[1].field[0], "SUPPORT_B");
    } else if (strcmp(card->keyword, "FREQUENCY") == 0) {
      nfreq = atoi(card->data[0].field[0]);
    }
  }
  ck_assert_int_eq(found, 1);
  ck_assert_int_eq(nbound, 2);
  ck_assert_int_eq(nfreq, 20);
  gdr_box_layout l;
  ck_assert_int_eq(gdr_box_girder_layout(&p, &l), 0);
  ck_assert_int_eq(l.nelems, 4800);
  ck_assert_int_eq(l.nnodes, 4623);
  ck_assert(p.span == 40.0 && p.width == 12.0 && p.depth == 2.5 && p.nwebs == 3);
  ck_assert(p.t_top == 0.25 && p.t_bottom == 0.20 && p.t_web == 0.20);
  ck_assert(p.elem_type == GDR_ELEM_S4R && p.diaphragms == 0);
  gdr_deck_destroy(&deck);
}
END_TEST

/* Elements of each part set for a mesh NX long with c, k, w around the section (three webs). */
static void check_part_sizes(const gdr_model *m, int nx, int c, int k, int w)
{
  ck_assert_int_eq(elset(m, "CANTILEVER_L")->n, c * nx);
  ck_assert_int_eq(elset(m, "CANTILEVER_R")->n, c * nx);
  ck_assert_int_eq(elset(m, "TOP_SLAB")->n, 2 * k * nx);
  ck_assert_int_eq(elset(m, "BOTTOM_FLANGE")->n, 2 * k * nx);
  ck_assert_int_eq(elset(m, "WEB_1")->n, w * nx);
  ck_assert_int_eq(elset(m, "WEB_2")->n, w * nx);
  ck_assert_int_eq(elset(m, "WEB_3")->n, w * nx);
  ck_assert_int_eq(elset(m, "ALL")->n, (2 * c + 4 * k + 3 * w) * nx);
}

START_TEST(test_given_split)
{
  char err[256];
  /* without N CANTILEVER / N BAY / N WEB box40 keeps the length-weighted 3, 3, 2 */
  gdr_box_params p = gdr_box_params_default();
  gdr_box_layout l;
  ck_assert_int_eq(gdr_box_girder_layout(&p, &l), 0);
  ck_assert_int_eq(l.split_given, 0);
  ck_assert_int_eq(l.naround, 24);
  gdr_model *m = make(&p);
  check_part_sizes(m, 200, 3, 3, 2);
  gdr_model_destroy(&m);

  /* NAROUND=48 alone splits by length into 4, 7, 4: not box40 doubled */
  p.naround = 48;
  ck_assert_int_eq(gdr_box_girder_layout(&p, &l), 0);
  ck_assert(l.n_cantilever != 6 || l.n_bay != 6 || l.n_web != 4);

  /* the split given, NAROUND left out: it follows, 2 x 4 + 4 x 6 + 3 x 4 = 44 */
  p = gdr_box_params_default();
  const char *split[][2] = {{"NX", "40"}, {"N_CANTILEVER", "4"}, {"n bay", "6"}, {"N WEB", "4"}};
  for (size_t i = 0; i < sizeof split / sizeof split[0]; i++) {
    ck_assert_int_eq(gdr_box_params_set(&p, split[i][0], split[i][1], err, sizeof err), 0);
  }
  ck_assert(p.n_cantilever == 4 && p.n_bay == 6 && p.n_web == 4 && !p.naround_given);
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), 0);
  ck_assert_int_eq(gdr_box_girder_layout(&p, &l), 0);
  ck_assert(l.split_given && l.n_cantilever == 4 && l.n_bay == 6 && l.n_web == 4);
  ck_assert_int_eq(l.naround, 44);
  ck_assert_int_eq(l.nelems, 40 * 44);
  ck_assert_int_eq(l.n_section, (2 * 4 + 2 * 6 + 1) + (2 * 6 + 1) + 3 * 3);
  m = make(&p);
  check_part_sizes(m, 40, 4, 6, 4);
  ck_assert_int_eq(m->nelems, 40 * 44);
  gdr_model_destroy(&m);

  /* an agreeing NAROUND is accepted, before or after the split */
  gdr_box_params q = gdr_box_params_default();
  ck_assert_int_eq(gdr_box_params_set(&q, "NAROUND", "44", err, sizeof err), 0);
  for (size_t i = 0; i < sizeof split / sizeof split[0]; i++) {
    ck_assert_int_eq(gdr_box_params_set(&q, split[i][0], split[i][1], err, sizeof err), 0);
  }
  ck_assert_int_eq(gdr_box_params_check(&q, err, sizeof err), 0);
  ck_assert_int_eq(gdr_box_params_set(&q, "NAROUND", "46", err, sizeof err), 0);
  ck_assert_int_eq(gdr_box_params_check(&q, err, sizeof err), GDR_ERR_ARG);
  ck_assert_msg(strstr(err, "NAROUND=46") && strstr(err, "= 44"), "%s", err);

  /* no cantilevers: N BAY and N WEB alone, N CANTILEVER an error */
  q = gdr_box_params_default();
  q.cantilever = 0.0;
  q.n_bay = 2;
  q.n_web = 3;
  ck_assert_int_eq(gdr_box_girder_layout(&q, &l), 0);
  ck_assert(l.n_cantilever == 0 && l.naround == 4 * 2 + 3 * 3);
  q.n_cantilever = 1;
  ck_assert_int_eq(gdr_box_params_check(&q, err, sizeof err), GDR_ERR_ARG);
  ck_assert_msg(strstr(err, "N CANTILEVER=1") && strstr(err, "CANTILEVER=0"), "%s", err);

  /* incomplete or oversized splits */
  q = gdr_box_params_default();
  q.n_cantilever = 3;
  ck_assert_int_eq(gdr_box_params_check(&q, err, sizeof err), GDR_ERR_ARG);
  ck_assert_msg(strstr(err, "N BAY and N WEB missing"), "%s", err);
  q.n_bay = 3;
  ck_assert_int_eq(gdr_box_params_check(&q, err, sizeof err), GDR_ERR_ARG);
  ck_assert_msg(strstr(err, "N WEB missing"), "%s", err);
  q.n_cantilever = 0;
  q.n_web = 2;
  ck_assert_int_eq(gdr_box_params_check(&q, err, sizeof err), GDR_ERR_ARG);
  ck_assert_msg(strstr(err, "N CANTILEVER missing"), "%s", err);
  q.n_cantilever = 1000;
  q.n_bay = 1000;
  ck_assert_int_eq(gdr_box_params_check(&q, err, sizeof err), GDR_ERR_ARG);
  ck_assert_msg(strstr(err, "more than 4096"), "%s", err);
  q.n_web = -1;
  ck_assert_int_eq(gdr_box_params_check(&q, err, sizeof err), GDR_ERR_ARG);
  const char *bad[][2] = {{"N BAY", "0"}, {"N WEB", "2.5"}, {"N CANTILEVER", "4097"}};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    gdr_box_params r = gdr_box_params_default(), r0 = r;
    ck_assert_int_eq(gdr_box_params_set(&r, bad[i][0], bad[i][1], err, sizeof err), GDR_ERR_PARSE);
    ck_assert_msg(strstr(err, bad[i][0]) && strstr(err, ">= 1 and <= 4096"), "%s", err);
    ck_assert(memcmp(&r, &r0, sizeof r) == 0);
  }
}
END_TEST

/* Index of the node of m at x (coordinates compared exactly), -1 if none. */
static int node_at(const gdr_model *m, const double *x)
{
  for (int i = 0; i < m->nnodes; i++) {
    const double *y = m->nodes[i].x;
    if (y[0] == x[0] && y[1] == x[1] && y[2] == x[2]) {
      return i;
    }
  }
  return -1;
}

START_TEST(test_given_split_nests)
{
  /* box40's split doubled with NX: every coarse node is a node of the fine mesh, bit for bit,
   * which the length-weighted NAROUND=48 does not give (tools/refine.py relies on this) */
  gdr_box_params a = gdr_box_params_default(), b = a, c = a;
  a.nx = 20;
  a.n_cantilever = 3;
  a.n_bay = 3;
  a.n_web = 2;
  b.nx = 40;
  b.n_cantilever = 6;
  b.n_bay = 6;
  b.n_web = 4;
  c.nx = 40;
  c.naround = 48;
  gdr_model *ma = make(&a), *mb = make(&b), *mc = make(&c);
  ck_assert_int_eq(mb->nelems, 4 * ma->nelems);
  ck_assert_int_eq(mc->nelems, mb->nelems);
  int found_b = 0, found_c = 0;
  for (int i = 0; i < ma->nnodes; i++) {
    found_b += node_at(mb, ma->nodes[i].x) >= 0;
    found_c += node_at(mc, ma->nodes[i].x) >= 0;
  }
  ck_assert_int_eq(found_b, ma->nnodes);
  ck_assert_int_lt(found_c, ma->nnodes);
  printf("box40 NX=20 in NX=40: %d of %d coarse nodes shared with N CANTILEVER, N BAY, N WEB x 2, "
         "%d with NAROUND=48\n",
         found_b, ma->nnodes, found_c);
  gdr_model_destroy(&ma);
  gdr_model_destroy(&mb);
  gdr_model_destroy(&mc);
}
END_TEST

/* input/box40.inp's *BOX GIRDER card line with extra text instead of ", NAROUND=24". */
static char *box40_variant(const char *naround_repl, int *card_line)
{
  FILE *f = fopen("input/box40.inp", "r");
  ck_assert_ptr_nonnull(f);
  size_t cap = 1 << 16, n = 0;
  char *text = malloc(cap), line[4096];
  ck_assert_ptr_nonnull(text);
  int ln = 0;
  *card_line = 0;
  text[0] = '\0';
  while (fgets(line, sizeof line, f)) {
    ln++;
    char buf[4096 + 256];
    const char *at = strncmp(line, "*BOX GIRDER", 11) == 0 ? strstr(line, ", NAROUND=24") : NULL;
    if (at) {
      *card_line = ln;
      snprintf(buf, sizeof buf, "%.*s%s%s", (int)(at - line), line, naround_repl,
               at + strlen(", NAROUND=24"));
    } else {
      snprintf(buf, sizeof buf, "%s", line);
    }
    size_t k = strlen(buf);
    ck_assert(n + k + 1 < cap);
    memcpy(text + n, buf, k + 1);
    n += k;
  }
  fclose(f);
  ck_assert_int_gt(*card_line, 0);
  return text;
}

START_TEST(test_given_split_deck)
{
  const char *dir = tu_scratch_dir("box-split");
  char path[512];
  int line = 0;
  gdr_input *in = NULL;

  /* the whole box40 card plus the split: 18 parameters on one card */
  char *text = box40_variant(", NAROUND=24, N CANTILEVER=3, N BAY=3, N WEB=2", &line);
  snprintf(path, sizeof path, "%s/box-split.inp", dir);
  ck_assert_int_eq(tu_write_file(path, text), 0);
  free(text);
  gdr_error_clear();
  int rc = gdr_input_read(path, &in);
  ck_assert_msg(rc == 0, "%s", gdr_error_last());
  ck_assert_int_eq(in->model->nelems, 4800);
  ck_assert_int_eq(in->model->nnodes, 4623);
  check_part_sizes(in->model, 200, 3, 3, 2);
  gdr_input_destroy(&in);

  static const struct {
    const char *repl, *name, *what[2];
  } bad[] = {
      {", NAROUND=30, N CANTILEVER=3, N BAY=3, N WEB=2",
       "box-err-naround.inp",
       {"NAROUND=30", "= 24"}},
      {", N CANTILEVER=3, N BAY=3", "box-err-nweb.inp", {"N WEB missing", "N BAY and N WEB"}},
      {", N BAY=3, N WEB=2", "box-err-ncant.inp", {"N CANTILEVER missing", "CANTILEVER=2"}},
      {", N CANTILEVER=3, N BAY=0, N WEB=2", "box-err-nbay.inp", {"N BAY", ">= 1 and <= 4096"}},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    char want[600];
    text = box40_variant(bad[i].repl, &line);
    snprintf(path, sizeof path, "%s/%s", dir, bad[i].name);
    ck_assert_int_eq(tu_write_file(path, text), 0);
    free(text);
    gdr_error_clear();
    rc = gdr_input_read(path, &in);
    const char *msg = gdr_error_last();
    ck_assert_msg(rc == GDR_ERR_PARSE, "%s: rc %d (%s)", bad[i].name, rc, msg);
    ck_assert_ptr_null(in);
    snprintf(want, sizeof want, "%s:%d: *BOX GIRDER:", path, line);
    ck_assert_msg(strstr(msg, want) != NULL, "%s: '%s' lacks '%s'", bad[i].name, msg, want);
    for (int k = 0; k < 2; k++) {
      ck_assert_msg(strstr(msg, bad[i].what[k]) != NULL, "%s: '%s' lacks '%s'", bad[i].name, msg,
                    bad[i].what[k]);
    }
  }
  gdr_error_clear();
}
END_TEST

/* The keyword's table: one entry, every parameter documented with its unit and default, and
 * each default the value gdr_box_params_default gives (or one derived from other parameters). */
START_TEST(test_keyword_table)
{
  const gdr_keyword_spec *k = gdr_box_keyword_specs();
  ck_assert_str_eq(k[0].name, "BOX GIRDER");
  ck_assert_ptr_null(k[1].name);
  ck_assert(k[0].where == GDR_KW_MODEL && k[0].data != NULL && k[0].summary[0] != '\0');
  const gdr_param_spec *spec = k[0].params;
  ck_assert_int_eq(gdr_params_count(spec), 46);
  static const char *const derived[] = {"T CANTILEVER",     "NAROUND",       "N CANTILEVER",
                                        "N BAY",            "N WEB",         "DEPTH SUPPORT",
                                        "HAUNCH LENGTH",    "T BOTTOM SUPPORT", "T DIAPHRAGM",
                                        "STIFFENER HEIGHT", "STIFFENER T"};
  const gdr_box_params p0 = gdr_box_params_default();
  for (int i = 0; spec[i].name; i++) {
    const gdr_param_spec *s = &spec[i];
    ck_assert_msg(s->doc && strlen(s->doc) > 10, "%s: no doc", s->name);
    ck_assert_msg(s->def != NULL, "%s: no default", s->name);
    ck_assert_msg((s->kind != GDR_PK_REAL && s->kind != GDR_PK_INT) || s->unit, "%s: no unit",
                  s->name);
    ck_assert_msg(s->kind != GDR_PK_REAL || s->min <= s->max, "%s: no limits", s->name);
    for (const char *c = s->name; *c; c++) {
      ck_assert_msg(*c == ' ' || (*c >= 'A' && *c <= 'Z'), "%s: not upper case", s->name);
    }
    int is_derived = 0;
    for (size_t d = 0; d < sizeof derived / sizeof derived[0]; d++) {
      is_derived |= strcmp(derived[d], s->name) == 0;
    }
    gdr_box_params q = p0;
    char err[256];
    int rc = gdr_box_params_set(&q, s->name, s->def, err, sizeof err);
    if (is_derived) {
      ck_assert_msg(rc != 0 || strcmp(s->name, "NAROUND") == 0, "%s: default '%s' reads", s->name,
                    s->def);
      continue;
    }
    ck_assert_msg(rc == 0, "%s: default '%s': %s", s->name, s->def, err);
    ck_assert_msg(memcmp(&q, &p0, sizeof q) == 0, "%s: default '%s' is not the default", s->name,
                  s->def);
  }
}
END_TEST

/* Every limit of the table holds, whichever way the value comes: a name=value pair, or a field
 * of gdr_box_params filled in code; the message names the limit, the same both ways. */
START_TEST(test_table_limits)
{
  const gdr_param_spec *spec = gdr_box_keyword_specs()[0].params;
  int nchecked = 0;
  for (int i = 0; spec[i].name; i++) {
    const gdr_param_spec *s = &spec[i];
    if ((s->kind != GDR_PK_REAL && s->kind != GDR_PK_INT) || s->min > s->max) {
      continue;
    }
    char above[64], below[64], limit[64], err[256];
    snprintf(above, sizeof above, "%.10g", s->max + (s->kind == GDR_PK_INT ? 2 : s->max + 1));
    snprintf(below, sizeof below, "%.10g", s->min - (s->kind == GDR_PK_INT ? 2 : 1));
    snprintf(limit, sizeof limit, "<%s %.10g", (s->flags & GDR_PF_LT_MAX) ? "" : "=", s->max);
    gdr_box_params q = gdr_box_params_default(), q0 = q;
    ck_assert_int_eq(gdr_box_params_set(&q, s->name, above, err, sizeof err), GDR_ERR_PARSE);
    ck_assert_msg(strstr(err, s->name) && strstr(err, limit), "%s=%s: '%s'", s->name, above, err);
    ck_assert_int_eq(gdr_box_params_set(&q, s->name, below, err, sizeof err), GDR_ERR_PARSE);
    ck_assert(memcmp(&q, &q0, sizeof q) == 0);
    nchecked++;
  }
  ck_assert_int_eq(nchecked, 34); /* every number the card takes */

  /* the same limits on values set in code */
  char err[256];
  gdr_box_params p = gdr_box_params_default();
  p.span = 40000.0; /* millimetres */
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
  ck_assert_str_eq(err, "SPAN: expected a number > 0 and <= 1000 m, got '40000'");
  p = gdr_box_params_default();
  p.mat[GDR_BOX_MAT_BOX].E = 210000.0; /* MPa */
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
  ck_assert_msg(strstr(err, "BOX E: expected a number >= 100000000") && strstr(err, "'210000'"),
                "%s", err);
  p = gdr_box_params_default();
  p.t_top = 250.0;
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
  ck_assert_msg(strstr(err, "T TOP: expected a number >= 0.001 and <= 3 m, got '250'"), "%s", err);
  p.t_top = nextafter(3.0, 4.0); /* just over the limit: shown as the digits that read back */
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
  ck_assert_msg(strstr(err, "got '3.0000000000000004'"), "%s", err);
  p = gdr_box_params_default();
  p.depth = NAN;
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
  ck_assert_msg(strstr(err, "DEPTH: expected a number"), "%s", err);
  p = gdr_box_params_default();
  p.t_diaphragm = -0.1;
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
  ck_assert_msg(strstr(err, "DIAPHRAGMS: expected YES or NO or a number >= 0"), "%s", err);
  p = gdr_box_params_default();
  p.bearings = 5;
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
  ck_assert_str_eq(err, "BEARINGS: expected WEBS or OUTER, got '5'");
  p = gdr_box_params_default();
  p.part_mat[GDR_BOX_PART_WEB] = 2;
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
  ck_assert_str_eq(err, "MAT WEB: expected BOX or DECK, got '2'");
  p = gdr_box_params_default();
  p.mat[GDR_BOX_MAT_DECK].name[0] = '\0';
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
  ck_assert_msg(strstr(err, "DECK MATERIAL"), "%s", err);
}
END_TEST

/* The rules between parameters, each with a message naming them. */
START_TEST(test_cross_checks)
{
  static const struct {
    const char *name[2], *value[2], *msg;
  } bad[] = {
      {{"DEPTH", "SPAN"}, {"12", "10"}, "DEPTH=12: must be less than SPAN=10"},
      {{"WEBS", NULL}, {"40", NULL}, "WEBS=40: webs of T WEB=0.2 m overlap"},
      {{"BOTTOM WIDTH", NULL}, {"0.3", NULL}, "spacing is 4 m at the top"},
      {{"BEARING WIDTH", NULL}, {"6.5", NULL}, "BEARING WIDTH=6.5: a bearing plate wider"},
      {{"LANE OFFSET", NULL}, {"6.01", NULL}, "LANE OFFSET=6.01: the lane lies off the deck"},
      {{"BOX RHO", NULL}, {"7.85", NULL}, "BOX RHO=7.85: lighter than any structural material"},
      {{"T CANTILEVER", NULL}, {"0.0005", NULL}, "T CANTILEVER=0.0005: thinner than 0.001 m"},
      {{"DIAPHRAGMS", NULL}, {"0.0002", NULL}, "DIAPHRAGMS=0.0002: thinner than 0.001 m"},
      {{"CANTILEVER", NULL}, {"6", NULL}, "CANTILEVER=6: must leave a box"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    gdr_box_params p = gdr_box_params_default();
    char err[512];
    for (int k = 0; k < 2 && bad[i].name[k]; k++) {
      ck_assert_int_eq(gdr_box_params_set(&p, bad[i].name[k], bad[i].value[k], err, sizeof err), 0);
    }
    ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
    ck_assert_msg(strstr(err, bad[i].msg), "case %zu: '%s' lacks '%s'", i, err, bad[i].msg);
  }
  /* at the limits themselves: accepted */
  const char *good[][2] = {{"LANE OFFSET", "6"},   {"BEARING WIDTH", "6"},    {"BOX RHO", "0"},
                           {"BOX RHO", "100"},     {"T CANTILEVER", "0.001"}, {"WEBS", "29"},
                           {"DIAPHRAGMS", "0.001"}};
  for (size_t i = 0; i < sizeof good / sizeof good[0]; i++) {
    gdr_box_params p = gdr_box_params_default();
    char err[512];
    ck_assert_int_eq(gdr_box_params_set(&p, good[i][0], good[i][1], err, sizeof err), 0);
    if (strcmp(good[i][0], "WEBS") == 0) {
      p.naround = 2 * 3 + 2 * 28 + 29; /* one element per bay and web */
    }
    ck_assert_msg(gdr_box_params_check(&p, err, sizeof err) == 0, "%s=%s: %s", good[i][0],
                  good[i][1], err);
  }
}
END_TEST

/* Read the *BOX GIRDER card of a deck whose line 2 is card (line 3 extra, when given). */
static int read_box_card(const char *card, const char *extra, gdr_box_params *p, char *msg,
                         size_t len)
{
  const char *dir = tu_scratch_dir("box-card");
  char path[512], text[4096];
  snprintf(path, sizeof path, "%s/card.inp", dir);
  snprintf(text, sizeof text, "*HEADING\n%s\n%s", card, extra ? extra : "");
  ck_assert_int_eq(tu_write_file(path, text), 0);
  gdr_deck *d = NULL;
  ck_assert_int_eq(gdr_deck_read(path, &d), 0);
  gdr_error_clear();
  int rc = gdr_box_params_from_card(d, 1, p);
  snprintf(msg, len, "%s", gdr_error_last());
  gdr_error_clear();
  gdr_deck_destroy(&d);
  return rc;
}

START_TEST(test_params_from_card)
{
  gdr_box_params p;
  char msg[600];
  int rc = read_box_card("*BOX GIRDER, SPAN=30, t_top=0.3, N_CANTILEVER=2, N BAY=3, n  web=2, "
                         "DIAPHRAGMS=yes, BOX MATERIAL=s460",
                         NULL, &p, msg, sizeof msg);
  ck_assert_msg(rc == 0, "%s", msg);
  ck_assert(p.span == 30.0 && p.t_top == 0.3 && p.n_cantilever == 2 && p.n_bay == 3);
  ck_assert(p.n_web == 2 && p.diaphragms == 1 && p.t_diaphragm == 0.0 && !p.naround_given);
  ck_assert_str_eq(p.mat[GDR_BOX_MAT_BOX].name, "S460");
  ck_assert_int_eq(p.src_line, 2);
  ck_assert(p.width == 12.0 && p.nx == 200); /* the rest are the defaults */

  static const struct {
    const char *card, *extra, *msg;
  } bad[] = {
      {"*BOX GIRDER, SPAN=40, SKEWED=20", NULL,
       "card.inp:2: *BOX GIRDER: unknown parameter 'SKEWED'"},
      {"*BOX GIRDER, SPAN=40, SPAN=41", NULL,
       "card.inp:2: *BOX GIRDER: parameter SPAN given twice"},
      {"*BOX GIRDER, T TOP=0.3, T_TOP=0.3", NULL, "parameter T TOP given twice"},
      {"*BOX GIRDER, T WEB=", NULL, "card.inp:2: *BOX GIRDER: T WEB: expected 'T WEB=<value>'"},
      {"*BOX GIRDER, NX", NULL, "NX: expected 'NX=<value>'"},
      {"*BOX GIRDER, SPAN=0x28", NULL, "SPAN: expected a number > 0 and <= 1000 m, got '0x28'"},
      {"*BOX GIRDER, WIDTH=12000", NULL, "WIDTH: expected a number > 0 and <= 100 m"},
      {"*BOX GIRDER, NX=201", NULL, "NX: expected an even integer >= 2 and <= 100000"},
      {"*BOX GIRDER, NAROUND=30, N CANTILEVER=3, N BAY=3, N WEB=2", NULL,
       "card.inp:2: *BOX GIRDER: NAROUND=30 disagrees"},
      {"*BOX GIRDER, SPAN=40", "30, 40\n",
       "card.inp:3: *BOX GIRDER: SPAN= and a data line of span lengths: give one or the other"},
      {"*BOX GIRDER", "30, 40\n30, 40\n", "card.inp:4: *BOX GIRDER: takes one data line"},
      {"*BOX GIRDER", "30, -40\n", "card.inp:3: *BOX GIRDER: span 2: SPAN: expected a number > 0"},
      {"*BOX GIRDER", "30, 40m\n", "card.inp:3: *BOX GIRDER: span 2: SPAN: expected a number"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    rc = read_box_card(bad[i].card, bad[i].extra, &p, msg, sizeof msg);
    ck_assert_msg(rc == GDR_ERR_PARSE, "case %zu: rc %d", i, rc);
    ck_assert_msg(strstr(msg, bad[i].msg), "case %zu: '%s' lacks '%s'", i, msg, bad[i].msg);
  }
  gdr_error_clear();
  ck_assert_int_eq(gdr_box_params_from_card(NULL, 0, &p), GDR_ERR_ARG);
  gdr_error_clear();
}
END_TEST

/* ------------------------------------------------------------------------------------------ */
/* real layouts: continuous spans, haunches, skew, curvature, diaphragms, stiffeners           */

/* p with the spans of a data line (as the deck reader sets them). */
static gdr_box_params with_spans(gdr_box_params p, const double *L, int n)
{
  p.nspans = n;
  p.span = 0.0;
  for (int j = 0; j < n; j++) {
    p.spans[j] = L[j];
    p.span += L[j];
  }
  return p;
}

/* Nodes of the stiffener tips (corners 2 and 3 of every STIFFENERS element), flagged. */
static unsigned char *tip_flags(const gdr_model *m)
{
  unsigned char *tip = calloc((size_t)m->nnodes, 1);
  ck_assert(tip != NULL);
  int s = gdr_model_find_elset(m, "STIFFENERS");
  for (int i = 0; s >= 0 && i < m->elsets[s].n; i++) {
    tip[m->elems[m->elsets[s].item[i]].node[2]] = 1;
    tip[m->elems[m->elsets[s].item[i]].node[3]] = 1;
  }
  return tip;
}

typedef struct edge_rec {
  int a, b;
} edge_rec;

static int edge_cmp(const void *x, const void *y)
{
  const edge_rec *p = x, *q = y;
  return p->a != q->a ? (p->a > q->a) - (p->a < q->a) : (p->b > q->b) - (p->b < q->b);
}

static const gdr_model *sort_model; /* the model whose nodes idx_cmp orders by x */

static int idx_cmp(const void *x, const void *y)
{
  double a = sort_model->nodes[*(const int *)x].x[0], b = sort_model->nodes[*(const int *)y].x[0];
  return (a > b) - (a < b);
}

/* A conforming mesh of one piece: no node unused or at the place of another, every element of
 * positive area with interior angles within amin_deg … 180 - amin_deg, and edges that only
 * one element has (free edges) only where the girder has free edges: the end sections, the
 * cantilever tips (the first and last point of a station's top line) and the stiffener tips.
 * A hanging node would leave free edges inside a wall. */
static void assert_conforming(const gdr_model *m, const gdr_box_params *p, double amin_deg)
{
  gdr_box_layout l;
  ck_assert_int_eq(gdr_box_girder_layout(p, &l), 0);
  ck_assert_int_eq(m->nnodes, l.nnodes);
  ck_assert_int_eq(m->nelems, l.nelems);
  ck_assert_int_eq(components(m), 1);
  int *cnt = elements_per_node(m);
  for (int i = 0; i < m->nnodes; i++) {
    ck_assert_msg(cnt[i] > 0, "node %d unused", m->nodes[i].id);
  }
  free(cnt);
  unsigned char *free_ok = tip_flags(m);
  const char *ends[2] = {"END_A", "END_B"};
  for (int k = 0; k < 2; k++) {
    const gdr_set *e = nset(m, ends[k]);
    for (int i = 0; i < e->n; i++) {
      free_ok[e->item[i]] = 1;
    }
  }
  for (int i = 0; l.n_cantilever > 0 && i < (p->nx + 1) * l.n_section; i++) {
    int j = i % l.n_section;
    free_ok[i] |= j == 0 || j == l.n_top_points - 1;
  }
  edge_rec *ed = malloc(4 * (size_t)m->nelems * sizeof *ed);
  ck_assert(ed != NULL);
  for (int e = 0; e < m->nelems; e++) {
    ck_assert_msg(quad_area(m, e) > 0.0, "element %d has no area", m->elems[e].id);
    for (int v = 0; v < 4; v++) {
      int a = m->elems[e].node[v], b = m->elems[e].node[(v + 1) % 4];
      ed[4 * e + v] = (edge_rec){a < b ? a : b, a < b ? b : a};
      double u[3], w[3];
      sub3(X(m, e, (v + 1) % 4), X(m, e, v), u);
      sub3(X(m, e, (v + 3) % 4), X(m, e, v), w);
      double c = (u[0] * w[0] + u[1] * w[1] + u[2] * w[2]) / (norm3(u) * norm3(w));
      double ang = acos(fmax(-1.0, fmin(1.0, c))) * 180.0 / 3.14159265358979323846;
      ck_assert_msg(ang >= amin_deg && ang <= 180.0 - amin_deg,
                    "element %d: interior angle %.1f degrees", m->elems[e].id, ang);
    }
  }
  qsort(ed, 4 * (size_t)m->nelems, sizeof *ed, edge_cmp);
  for (size_t i = 0; i < 4 * (size_t)m->nelems;) {
    size_t j = i;
    while (j < 4 * (size_t)m->nelems && edge_cmp(&ed[i], &ed[j]) == 0) {
      j++;
    }
    ck_assert_msg(j - i > 1 || (free_ok[ed[i].a] && free_ok[ed[i].b]),
                  "free edge %d-%d inside the mesh (hanging node?)", m->nodes[ed[i].a].id,
                  m->nodes[ed[i].b].id);
    i = j;
  }
  free(ed);
  free(free_ok);
  /* no two nodes at one place: sorted by x, each against those within 1 um of its x */
  int *ord = malloc((size_t)m->nnodes * sizeof *ord);
  ck_assert(ord != NULL);
  for (int i = 0; i < m->nnodes; i++) {
    ord[i] = i;
  }
  sort_model = m;
  qsort(ord, (size_t)m->nnodes, sizeof *ord, idx_cmp);
  for (int i = 0; i < m->nnodes; i++) {
    const double *a = m->nodes[ord[i]].x;
    for (int j = i + 1; j < m->nnodes && m->nodes[ord[j]].x[0] - a[0] < 1e-6; j++) {
      double d[3];
      sub3(a, m->nodes[ord[j]].x, d);
      ck_assert_msg(norm3(d) > 1e-6, "nodes %d and %d coincide", m->nodes[ord[i]].id,
                    m->nodes[ord[j]].id);
    }
  }
  free(ord);
}

/* NX shared among the spans in proportion, symmetric where the layout is, at least 4 each. */
START_TEST(test_span_shares)
{
  static const struct {
    double L[3];
    int n, nx, expect[3];
  } cases[] = {{{40, 50, 40}, 3, 400, {124, 152, 124}}, {{30, 30, 30}, 3, 100, {34, 32, 34}},
               {{20, 60, 0}, 2, 80, {20, 60, 0}},      {{40, 40, 0}, 2, 100, {50, 50, 0}},
               {{40, 40, 0}, 2, 102, {52, 50, 0}},     {{10, 100, 10}, 3, 48, {4, 40, 4}}};
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    gdr_box_params p = with_spans(gdr_box_params_default(), cases[c].L, cases[c].n);
    p.nx = cases[c].nx;
    gdr_box_layout l;
    ck_assert_int_eq(gdr_box_girder_layout(&p, &l), 0);
    ck_assert_int_eq(l.nspans, cases[c].n);
    for (int j = 0; j < cases[c].n; j++) {
      ck_assert_msg(l.nx_span[j] == cases[c].expect[j], "case %zu span %d: %d elements, expected %d",
                    c, j + 1, l.nx_span[j], cases[c].expect[j]);
    }
  }
  char err[512];
  const double shortL[2] = {5.0, 100.0};
  gdr_box_params p = with_spans(gdr_box_params_default(), shortL, 2);
  p.nx = 40;
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
  ck_assert_msg(strstr(err, "leaves span 1 (5 m) 1.90 elements; every span needs at least 4: "
                            "NX >= 84"),
                "%s", err);
}
END_TEST

/* Three prismatic spans: support and mid-span sets where the spans put them, the single-span
 * names as aliases, diaphragms at every support and along the spans, the mass of the walls
 * per metre that of the section, bearings without rigid-body motion. */
START_TEST(test_continuous)
{
  const double L[3] = {40.0, 50.0, 40.0};
  gdr_box_params p = with_spans(gdr_box_params_default(), L, 3);
  p.nx = 130;
  p.diaphragms = 1;
  p.diaphragm_spacing = 10.0;
  p.t_span_diaphragm = 0.015;
  gdr_model *m = make(&p);
  assert_conforming(m, &p, 15.0);
  const double s_sup[4] = {0.0, 40.0, 90.0, 130.0}, s_mid[3] = {20.0, 65.0, 110.0};
  for (int k = 0; k < 4; k++) {
    char name[32];
    snprintf(name, sizeof name, "SUPPORT_%d", k + 1);
    const gdr_set *S = nset(m, name);
    ck_assert_int_eq(S->n, 3);
    for (int i = 0; i < S->n; i++) {
      ck_assert(m->nodes[S->item[i]].x[0] == s_sup[k]);
      ck_assert_double_eq_tol(m->nodes[S->item[i]].x[2], -2.275, 1e-12);
    }
  }
  for (int j = 0; j < 3; j++) {
    char name[32];
    snprintf(name, sizeof name, "MIDSPAN_%d", j + 1);
    const gdr_set *S = nset(m, name);
    for (int i = 0; i < S->n; i++) {
      ck_assert_double_eq_tol(m->nodes[S->item[i]].x[0], s_mid[j], 1e-12);
    }
  }
  const char *alias[3][2] = {{"SUPPORT_A", "SUPPORT_1"}, {"SUPPORT_B", "SUPPORT_4"},
                             {"MIDSPAN", "MIDSPAN_1"}};
  for (int a = 0; a < 3; a++) {
    const gdr_set *x = nset(m, alias[a][0]), *y = nset(m, alias[a][1]);
    ck_assert_int_eq(x->n, y->n);
    ck_assert(memcmp(x->item, y->item, (size_t)x->n * sizeof(int)) == 0);
  }
  ck_assert_int_eq(nset(m, "BEARINGS")->n, 12);
  /* 4 support diaphragms (DIAPHRAGMS) and 3 + 4 + 3 along the spans, 2 cells of 3 x 2 */
  ck_assert_int_eq(elset(m, "DIAPHRAGMS")->n, 4 * 12);
  const gdr_set *sd = elset(m, "SPAN_DIAPHRAGMS");
  ck_assert_int_eq(sd->n, 10 * 12);
  const double sdx[10] = {10, 20, 30, 50, 60, 70, 80, 100, 110, 120};
  for (int i = 0; i < sd->n; i++) {
    const double x0 = X(m, sd->item[i], 0)[0];
    ck_assert_double_eq_tol(x0, sdx[i / 12], 1e-9);
    ck_assert_double_eq_tol(gdr_model_elem_thickness(m, sd->item[i]), 0.015, 1e-15);
  }
  gdr_section_props sp;
  ck_assert_int_eq(gdr_box_section_props(&p, &sp), 0);
  double mass = 0.0;
  for (int e = 0; e < m->nelems; e++) {
    if (strcmp(m->elsets[m->sections[m->elems[e].section].elset].name, "DIAPHRAGMS") != 0 &&
        strcmp(m->elsets[m->sections[m->elems[e].section].elset].name, "SPAN_DIAPHRAGMS") != 0) {
      mass += quad_area(m, e) * gdr_model_elem_thickness(m, e) * gdr_model_elem_material(m, e)->rho;
    }
  }
  ck_assert(tu_rel(mass / 130.0, sp.mass_per_length) < 1e-12);
  /* SUPPORT_1 pinned, SUPPORT_2 … _4 guided */
  gdr_bc *bc = NULL;
  int nbc = 0;
  ck_assert_int_eq(gdr_box_girder_bearings(m, &bc, &nbc), 0);
  ck_assert_int_eq(nbc, 3 * 3 + 3 * 3 * 2);
  ck_assert_int_eq(bc[9].node, nset(m, "SUPPORT_2")->item[0]);
  ck_assert_int_eq(bc[9].dof, 1);
  free(bc);
  /* the axis: the stations on the top surface, the support lines where the spans end */
  ck_assert_int_eq(m->axis.n, 131);
  ck_assert_int_eq(m->axis.nspans, 3);
  for (int k = 0; k < 4; k++) {
    ck_assert(m->axis.support_s[k] == s_sup[k]);
  }
  for (int i = 0; i < m->axis.n; i++) {
    ck_assert(m->axis.xyz[3 * i] == m->axis.s[i] && m->axis.xyz[3 * i + 1] == 0.0);
    ck_assert(m->axis.xyz[3 * i + 2] == 0.125);
    ck_assert(i == 0 || m->axis.s[i] > m->axis.s[i - 1]);
  }
  gdr_model_destroy(&m);
}
END_TEST

/* Haunches: the soffit a parabola over HAUNCH LENGTH each side of a pier, level where it ends,
 * the top slab flat, the bottom flange thickening linearly, each strip in a section of its
 * thickness (mirrored strips sharing one). */
START_TEST(test_haunch)
{
  const double L[3] = {40.0, 50.0, 40.0};
  gdr_box_params p = with_spans(gdr_box_params_default(), L, 3);
  p.nx = 260;
  p.depth_support = 4.0;
  p.haunch_length = 12.0;
  p.t_bottom_support = 0.3;
  gdr_model *m = make(&p);
  assert_conforming(m, &p, 15.0);
  const double piers[2] = {40.0, 90.0};
  int nbottom = 0;
  for (int i = 0; i < m->nnodes; i++) {
    const double *x = m->nodes[i].x;
    double d = fmin(fabs(x[0] - piers[0]), fabs(x[0] - piers[1]));
    double u = d < 12.0 ? 1.0 - d / 12.0 : 0.0;
    double depth = 2.5 + 1.5 * u * u, tb = 0.2 + 0.1 * u;
    if (x[2] < -2.0 && fabs(fabs(x[1]) - 1.5) < 1.0) { /* a bottom flange node near y = 1.5 */
      ck_assert_double_eq_tol(x[2], -(depth - 0.125 - 0.5 * tb), 1e-12);
      nbottom++;
    }
    ck_assert(x[2] <= 1e-15);
  }
  ck_assert_int_gt(nbottom, 261);
  const gdr_set *S2 = nset(m, "SUPPORT_2");
  ck_assert_double_eq_tol(m->nodes[S2->item[0]].x[2], -3.725, 1e-12);
  /* BOTTOM_FLANGE has no section; BOTTOM_FLANGE_1 … partition it, T BOTTOM first */
  int bf = gdr_model_find_elset(m, "BOTTOM_FLANGE");
  int owner = 0;
  for (int k = 0; k < m->nsections; k++) {
    ck_assert(m->sections[k].elset != bf);
    if (strncmp(m->elsets[m->sections[k].elset].name, "BOTTOM_FLANGE_", 14) == 0) {
      owner += m->elsets[m->sections[k].elset].n;
      ck_assert(m->sections[k].thickness >= 0.2 - 1e-15 && m->sections[k].thickness < 0.3);
    }
  }
  ck_assert_int_eq(owner, m->elsets[bf].n);
  ck_assert_double_eq_tol(gdr_model_elem_thickness(m, elset(m, "BOTTOM_FLANGE_1")->item[0]), 0.2,
                          1e-15);
  /* a strip next to pier 1 on either side: the same section (span 1 and 2 have 80 and 100
   * elements of 0.5 m, so the strips mirror about the pier) */
  int e_left = -1, e_right = -1;
  for (int i = 0; i < m->elsets[bf].n; i++) {
    int e = m->elsets[bf].item[i];
    double xm = 0.5 * (X(m, e, 0)[0] + X(m, e, 1)[0]);
    e_left = fabs(xm - 39.75) < 1e-9 ? e : e_left;
    e_right = fabs(xm - 40.25) < 1e-9 ? e : e_right;
  }
  ck_assert(e_left >= 0 && e_right >= 0);
  ck_assert_int_eq(m->elems[e_left].section, m->elems[e_right].section);
  ck_assert_double_eq_tol(gdr_model_elem_thickness(m, e_left), 0.2 + 0.1 * (1.0 - 0.25 / 12.0),
                          1e-6);
  gdr_model_destroy(&m);

  char err[512];
  p.haunch_length = 20.5;
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
  ck_assert_msg(strstr(err, "HAUNCH LENGTH=20.5: longer than half of span 1 (40 m)"), "%s", err);
}
END_TEST

/* Skew: the support lines at SKEW to the normal of the axis, the bearings and diaphragms on
 * them; SKEW MESH=ALL every station parallel to them, SUPPORTS normal again at mid-span;
 * either way conforming with angles within the reader's limits up to 45 degrees. */
START_TEST(test_skew)
{
  for (int mode = 0; mode < 2; mode++) {
    for (int k = 0; k < 2; k++) {
      gdr_box_params p = gdr_box_params_default();
      p.nx = 40;
      p.skew_deg = k == 0 ? 30.0 : 45.0;
      p.skew_mesh = mode;
      p.diaphragms = 1;
      p.diaphragm_spacing = 10.0;
      gdr_model *m = make(&p);
      assert_conforming(m, &p, 15.0);
      const double t = tan(p.skew_deg * 3.14159265358979323846 / 180.0);
      const char *lines[2] = {"END_A", "END_B"};
      for (int l = 0; l < 2; l++) {
        const gdr_set *S = nset(m, lines[l]);
        for (int i = 0; i < S->n; i++) {
          const double *x = m->nodes[S->item[i]].x;
          ck_assert_double_eq_tol(x[0], l * 40.0 + x[1] * t, 1e-12);
        }
      }
      const gdr_set *mid = nset(m, "MIDSPAN");
      for (int i = 0; i < mid->n; i++) {
        const double *x = m->nodes[mid->item[i]].x;
        ck_assert_double_eq_tol(x[0], 20.0 + (mode == GDR_BOX_SKEW_ALL ? x[1] * t : 0.0), 1e-12);
      }
      ck_assert(m->axis.skew_deg == p.skew_deg);
      gdr_model_destroy(&m);
    }
  }
}
END_TEST

/* Plan curvature: stations along the arc, each section normal to it: a node at y lies at
 * R - y from the centre, at the angle s / R; the axis on the arc with its arc lengths. */
START_TEST(test_curved)
{
  for (int sign = -1; sign <= 1; sign += 2) {
    gdr_box_params p = gdr_box_params_default();
    p.nx = 40;
    p.radius = 60.0 * sign;
    p.skew_deg = 20.0;
    p.diaphragms = 1;
    gdr_model *m = make(&p);
    assert_conforming(m, &p, 15.0);
    const double R = p.radius, t = tan(20.0 * 3.14159265358979323846 / 180.0);
    for (int i = 0; i < 41 * 23; i++) { /* the stations' nodes */
      const double *x = m->nodes[i].x;
      int st = i / 23;
      double y = 0.0;
      /* the section coordinate of the node: its distance from the centre */
      double r = hypot(x[0], x[1] - R);
      y = R - (R > 0 ? r : -r);
      (void)st;
      double phi = atan2(x[0], R > 0 ? R - x[1] : x[1] - R);
      double s = phi * fabs(R);
      ck_assert_msg(fabs(y) <= 6.0 + 1e-9, "node %d off the deck: y %g", m->nodes[i].id, y);
      if (st == 0) { /* on the skewed support line: arc length y tan(skew) */
        ck_assert_double_eq_tol(s, y * t, 1e-9);
      }
    }
    for (int i = 0; i < m->axis.n; i++) {
      const double *a = m->axis.xyz + 3 * i;
      ck_assert_double_eq_tol(hypot(a[0], a[1] - R), fabs(R), 1e-9);
      ck_assert_double_eq_tol(atan2(a[0], R > 0 ? R - a[1] : a[1] - R) * fabs(R), m->axis.s[i],
                              1e-9);
    }
    ck_assert_double_eq_tol(m->axis.support_s[1], 40.0, 1e-12);
    gdr_model_destroy(&m);
  }
  char err[512];
  gdr_box_params p = gdr_box_params_default();
  p.radius = 11.0;
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
  ck_assert_msg(strstr(err, "RADIUS=11: a plan radius smaller than the deck's WIDTH=12"), "%s", err);
  p.radius = 12.0;
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
  ck_assert_msg(strstr(err, "turns through 191 degrees, more than a half circle"), "%s", err);
}
END_TEST

/* Stiffeners: strips of STIFFENER HEIGHT normal to their plate on the nodes that divide the
 * panels evenly, sharing those nodes, their tips nodes of the diaphragms they cross; the
 * section of `girder info` has them too (mass per length). */
START_TEST(test_stiffeners)
{
  gdr_box_params p = gdr_box_params_default();
  p.nwebs = 2;
  p.cantilever = 0.0;
  p.width = 6.0;
  p.bottom_width = 6.0;
  p.span = 60.0;
  p.nx = 60;
  p.t_top = p.t_bottom = p.t_web = 0.02;
  p.part_mat[GDR_BOX_PART_TOP] = GDR_BOX_MAT_BOX;
  p.n_bay = 6;
  p.n_web = 4;
  p.stiff_bottom = 2;
  p.stiff_web = 1;
  p.stiff_height = 0.25;
  p.stiff_t = 0.015;
  p.diaphragms = 1;
  p.diaphragm_spacing = 15.0;
  gdr_model *m = make(&p);
  assert_conforming(m, &p, 15.0);
  gdr_box_layout l;
  ck_assert_int_eq(gdr_box_girder_layout(&p, &l), 0);
  ck_assert_int_eq(l.nstiffeners, 4); /* 2 on the bottom panel, 1 on each web face */
  const gdr_set *st = elset(m, "STIFFENERS");
  ck_assert_int_eq(st->n, 4 * 60);
  int *cnt = elements_per_node(m);
  int on_diaphragm = 0;
  for (int i = 0; i < st->n; i++) {
    int e = st->item[i];
    ck_assert_double_eq_tol(gdr_model_elem_thickness(m, e), 0.015, 1e-15);
    double d[3];
    sub3(X(m, e, 3), X(m, e, 0), d);
    ck_assert_double_eq_tol(norm3(d), 0.25, 1e-12); /* tip at the stiffener's height */
    int tip = m->elems[e].node[3];
    double x = m->nodes[tip].x[0];
    int at_dia = fabs(x) < 1e-9 || fabs(x - 15) < 1e-9 || fabs(x - 30) < 1e-9 ||
                 fabs(x - 45) < 1e-9;
    if (at_dia) { /* the tip is the diaphragm's node: its elements and the strips' */
      ck_assert_int_ge(cnt[tip], 4);
      on_diaphragm++;
    }
  }
  ck_assert_int_eq(on_diaphragm, 4 * 4);
  free(cnt);
  gdr_section_props sp;
  ck_assert_int_eq(gdr_box_section_props(&p, &sp), 0);
  double mass = 0.0;
  for (int e = 0; e < m->nelems; e++) {
    const char *set = m->elsets[m->sections[m->elems[e].section].elset].name;
    if (strstr(set, "DIAPHRAGMS") == NULL) {
      mass += quad_area(m, e) * gdr_model_elem_thickness(m, e) * gdr_model_elem_material(m, e)->rho;
    }
  }
  ck_assert(tu_rel(mass / 60.0, sp.mass_per_length) < 1e-12);
  ck_assert(tu_rel(sp.J_open, 4 * 0.25 * 0.015 * 0.015 * 0.015 / 3.0) < 1e-12);
  gdr_model_destroy(&m);

  char err[512];
  p.n_bay = 4;
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), GDR_ERR_ARG);
  ck_assert_msg(strstr(err, "N BAY=4: STIFFENERS BOTTOM=2 stand at nodes that divide each bottom "
                            "panel into 3 equal parts; N BAY must be a multiple of 3"),
                "%s", err);
  p.n_bay = p.n_web = 0;
  p.naround = 20; /* 2k + 2w = 20 with k a multiple of 3, w of 2: k = 6, w = 4 */
  ck_assert_int_eq(gdr_box_params_check(&p, err, sizeof err), 0);
  ck_assert_int_eq(gdr_box_girder_layout(&p, &l), 0);
  ck_assert(l.n_bay == 6 && l.n_web == 4);
}
END_TEST

/* The cross checks of the real layouts, each with a message naming what is wrong. */
START_TEST(test_layout_checks)
{
  static const struct {
    const char *card, *data, *msg;
  } bad[] = {
      {"*BOX GIRDER, DEPTH SUPPORT=4", NULL,
       "DEPTH SUPPORT: haunches lie over intermediate supports, and one span has none"},
      {"*BOX GIRDER, NX=40", "5, 100", "leaves span 1 (5 m) 1.90 elements"},
      {"*BOX GIRDER, HAUNCH LENGTH=21", "40, 50, 40", "HAUNCH LENGTH=21: longer than half of span 1"},
      {"*BOX GIRDER, DEPTH SUPPORT=0.2", "40, 40", "DEPTH SUPPORT=0.2: must exceed"},
      {"*BOX GIRDER, STIFFENERS BOTTOM=2", NULL,
       "STIFFENERS BOTTOM=2: give the stiffeners' STIFFENER HEIGHT and STIFFENER T"},
      {"*BOX GIRDER, STIFFENER HEIGHT=0.2", NULL, "STIFFENER HEIGHT=0.2: there are no stiffeners"},
      {"*BOX GIRDER, STIFFENERS BOTTOM=2, STIFFENER HEIGHT=1.5, STIFFENER T=0.02, NAROUND=30",
       NULL, "STIFFENER HEIGHT=1.5: bottom stiffeners reach past half the cell's depth"},
      {"*BOX GIRDER, STIFFENERS BOTTOM=2, STIFFENER HEIGHT=0.3, STIFFENER T=0.02, N CANTILEVER=3, "
       "N BAY=4, N WEB=2",
       NULL, "N BAY must be a multiple of 3"},
      {"*BOX GIRDER, STIFFENERS BOTTOM=2, STIFFENER HEIGHT=0.9, STIFFENER T=0.02, N CANTILEVER=3, "
       "N BAY=3, N WEB=4, DIAPHRAGMS=YES",
       NULL, "STIFFENER HEIGHT=0.9: a bottom stiffener's tip is the diaphragm node"},
      {"*BOX GIRDER, SKEW=60", NULL, "SKEW=60: the skewed support lines cover WIDTH tan(SKEW)"},
      {"*BOX GIRDER, RADIUS=8", NULL, "RADIUS=8: a plan radius smaller than the deck's WIDTH"},
      {"*BOX GIRDER, T DIAPHRAGM=0.02", NULL, "T DIAPHRAGM=0.02: there are no intermediate"},
      {"*BOX GIRDER, DIAPHRAGM SPACING=0.1, NX=40", NULL,
       "DIAPHRAGM SPACING=0.1: 400 diaphragm intervals in span 1 (40 m) need at least 400"},
      {"*BOX GIRDER, SKEW=61", NULL, "SKEW: expected a number >= 0 and <= 60 deg"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    gdr_box_params p;
    char msg[600], extra[128] = "";
    if (bad[i].data) {
      snprintf(extra, sizeof extra, "%s\n", bad[i].data);
    }
    int rc = read_box_card(bad[i].card, extra, &p, msg, sizeof msg);
    ck_assert_msg(rc == GDR_ERR_PARSE, "case %zu: rc %d", i, rc);
    ck_assert_msg(strstr(msg, "card.inp:2: *BOX GIRDER: ") && strstr(msg, bad[i].msg),
                  "case %zu: '%s' lacks '%s'", i, msg, bad[i].msg);
  }
  /* every real layout on one card over continuation lines, as docs/box-girder.md writes it
   * (the first three lines verbatim, the usual parameters on a fourth), with a comment before
   * its data line: read back, generated, conforming, with the continuous sets */
  gdr_box_params p;
  char msg[600];
  int rc = read_box_card(
      "*BOX GIRDER, WIDTH=12.0, DEPTH=2.5, DEPTH SUPPORT=4.0, HAUNCH LENGTH=12.0, T BOTTOM "
      "SUPPORT=0.04,\n"
      "   SKEW=20.0, RADIUS=300.0, DIAPHRAGM SPACING=10.0, STIFFENERS BOTTOM=2, STIFFENER "
      "HEIGHT=0.3,\n"
      "   STIFFENER T=0.02, NX=400,\n"
      "   T BOTTOM=0.025, T WEB=0.025, DIAPHRAGMS=0.03, N CANTILEVER=3, N BAY=6, N WEB=6",
      "** span lengths [m], first to last\n40.0, 50.0, 40.0\n", &p, msg, sizeof msg);
  ck_assert_msg(rc == 0, "%s", msg);
  ck_assert(p.nspans == 3 && p.spans[1] == 50.0 && p.span == 130.0 && p.depth_support == 4.0);
  ck_assert(p.haunch_length == 12.0 && p.t_bottom_support == 0.04 && p.t_bottom == 0.025);
  ck_assert(p.skew_deg == 20.0 && p.radius == 300.0 && p.diaphragm_spacing == 10.0);
  ck_assert(p.stiff_bottom == 2 && p.stiff_height == 0.3 && p.stiff_t == 0.02 && p.nx == 400);
  ck_assert(p.n_bay == 6 && p.n_web == 6 && p.t_diaphragm == 0.03);
  gdr_model *m = make(&p);
  assert_conforming(m, &p, 15.0);
  const char *sets[] = {"SUPPORT_1", "SUPPORT_2", "SUPPORT_3", "SUPPORT_4", "SUPPORT_A",
                        "SUPPORT_B", "MIDSPAN_1", "MIDSPAN_2", "MIDSPAN_3", "MIDSPAN"};
  for (size_t k = 0; k < sizeof sets / sizeof sets[0]; k++) {
    ck_assert_msg(nset(m, sets[k]) && nset(m, sets[k])->n > 0, "no set %s", sets[k]);
  }
  ck_assert(m->axis.n > 0 && m->axis.nspans == 3);
  gdr_model_destroy(&m);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("box_girder");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_box40_counts);
  tcase_add_test(tc, test_box_s8r);
  tcase_add_test(tc, test_connectivity);
  tcase_add_test(tc, test_part_areas);
  tcase_add_test(tc, test_normals);
  tcase_add_test(tc, test_sets_and_sections);
  tcase_add_test(tc, test_mass_per_length);
  tcase_add_test(tc, test_diaphragms);
  tcase_add_test(tc, test_other_shapes);
  tcase_add_test(tc, test_append_and_clash);
  tcase_add_test(tc, test_bearings);
  tcase_add_test(tc, test_bearing_width);
  tcase_add_test(tc, test_params_set);
  tcase_add_test(tc, test_params_check);
  tcase_add_test(tc, test_reference_deck);
  tcase_add_test(tc, test_given_split);
  tcase_add_test(tc, test_given_split_nests);
  tcase_add_test(tc, test_given_split_deck);
  tcase_add_test(tc, test_keyword_table);
  tcase_add_test(tc, test_table_limits);
  tcase_add_test(tc, test_cross_checks);
  tcase_add_test(tc, test_params_from_card);
  TCase *tl = tcase_create("layouts");
  tcase_set_timeout(tl, 120);
  tcase_add_test(tl, test_span_shares);
  tcase_add_test(tl, test_continuous);
  tcase_add_test(tl, test_haunch);
  tcase_add_test(tl, test_skew);
  tcase_add_test(tl, test_curved);
  tcase_add_test(tl, test_stiffeners);
  tcase_add_test(tl, test_layout_checks);
  suite_add_tcase(s, tc);
  suite_add_tcase(s, tl);
  Suite *all[] = {s, NULL};
  return tu_run_suites(all);
}

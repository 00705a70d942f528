/* box_mesh.c — the S4R/S4 shell mesh of a *BOX GIRDER appended to a gdr_model: the walls swept
 * along the stations of the axis (box_stations.c), diaphragms at the supports and along the
 * spans, longitudinal stiffeners, the element and node sets, sections, materials and the
 * model's axis. Conventions (axes, normals, sets, bearings) are documented in
 * include/girder/box_girder.h.
 *
 * Numbering: the nodes of every station (station by station, the section's points in order),
 * then the interior nodes of every diaphragm (station by station, cell by cell), then the tips
 * of the stiffeners at the stations without a diaphragm (where a diaphragm crosses a stiffener,
 * the tip is the diaphragm's node). Elements: wall by wall (across the wall, then along the
 * girder), then the diaphragms, then the stiffeners. A straight prismatic span without
 * stiffeners is numbered and placed exactly as before the real layouts existed. */
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "box_geom.h"
#include "girder/box_girder.h"
#include "girder/error.h"
#include "girder/quadratic.h"

/* One wall of the section mesh: a straight run of section points. */
typedef struct mesh_wall {
  int part;  /* enum gdr_box_part */
  int index; /* web number for webs, else unused */
  int nseg;  /* elements across */
  int first; /* first section point (slab lines, consecutive points) */
} mesh_wall;

/* A set being built before it is handed to the model. */
typedef struct pending_set {
  char name[GDR_NAME_LEN];
  int n;
  int *item;
  int part;  /* part of an element set with a section, -1 otherwise */
  double t;  /* thickness of that section [m] */
} pending_set;

/* Everything the girder adds, worked out before the model is touched. */
typedef struct box_build {
  const gdr_box_params *p;
  box_geom g;
  box_stations st;
  gdr_box_layout lay;
  int nn0, ne0;                          /* nodes and elements of the model before */
  int node_id0, elem_id0;                /* largest node and element ids before */
  mesh_wall walls[3 * GDR_BOX_MAX_WEBS]; /* in element order */
  int nw;
  int wall_first[3 * GDR_BOX_MAX_WEBS]; /* first element of each wall */
  int dia_first;                        /* first diaphragm element */
  int dia_node0;                        /* first diaphragm interior node */
  int dia_nodes;                        /* interior nodes of one diaphragm station */
  int *dia_of;                          /* station → its diaphragm number, -1; owned */
  int stf_node0;                        /* first stiffener tip node */
  int *tip_of;                          /* station → its number among the stations without a
                                         * diaphragm, -1 at a diaphragm; owned */
  int stf_first;                        /* first stiffener element */
  gdr_material newmat[GDR_BOX_NMAT];    /* the materials in use */
  int matidx[GDR_BOX_NMAT];             /* model index of each slot's material, -1 unused */
  int nmat;
  pending_set *es, *ns; /* element and node sets; owned */
  int nes, nns, caps;
  int nsect_new;
  gdr_axis axis; /* the axis for the model, until handed over */
} box_build;

/* ------------------------------------------------------------------------------------------ */
/* small helpers                                                                               */

static int wall_point(const box_geom *g, const mesh_wall *mw, int s)
{
  if (mw->part == GDR_BOX_PART_WEB) {
    return gdr_box_geom_web_point(g, mw->index, s);
  }
  return mw->first + s;
}

static int set_index(const gdr_set *sets, int n, const char *name)
{
  for (int i = 0; i < n; i++) {
    if (strcmp(sets[i].name, name) == 0) {
      return i;
    }
  }
  return -1;
}

static void free_pending(pending_set *s, int n)
{
  for (int i = 0; s && i < n; i++) {
    free(s[i].item);
    s[i].item = NULL;
  }
  free(s);
}

/* A new pending set of count items in the list (sets, *n); count 0 allocates one slot. */
static int add_pending(pending_set *sets, int *n, const char *name, int count, int part,
                       double t)
{
  pending_set *ps = &sets[*n];
  memset(ps, 0, sizeof *ps);
  snprintf(ps->name, sizeof ps->name, "%s", name);
  ps->part = part;
  ps->t = t;
  ps->item = malloc((size_t)(count > 0 ? count : 1) * sizeof(int));
  GDR_CHECK(ps->item != NULL, GDR_ERR_NOMEM, "out of memory for set %s", name);
  (*n)++;
  return 0;
}

/* Grow *arr to hold n items of size sz (n > 0). */
static int grow(void **arr, size_t n, size_t sz)
{
  void *q = realloc(*arr, n * sz);
  if (!q) {
    return GDR_ERR_NOMEM;
  }
  *arr = q;
  return 0;
}

static void push(pending_set *ps, int item)
{
  ps->item[ps->n++] = item;
}

/* ------------------------------------------------------------------------------------------ */
/* plan                                                                                        */

/* Walls in element order: CANTILEVER_L, top bays, CANTILEVER_R, webs, bottom bays; each wall's
 * elements are numbered across it, then along the girder. Then where the diaphragm and
 * stiffener nodes and elements start. */
static void plan_walls(box_build *b)
{
  const box_geom *g = &b->g;
  const int n = g->n, nx = b->p->nx;
  int nw = 0;
  if (g->c > 0) {
    b->walls[nw++] = (mesh_wall){GDR_BOX_PART_CANTILEVER, 0, g->c, 0};
  }
  for (int j = 0; j < n - 1; j++) {
    b->walls[nw++] = (mesh_wall){GDR_BOX_PART_TOP, j, g->k, g->c + j * g->k};
  }
  if (g->c > 0) {
    b->walls[nw++] = (mesh_wall){GDR_BOX_PART_CANTILEVER, 1, g->c, g->c + (n - 1) * g->k};
  }
  for (int i = 0; i < n; i++) {
    b->walls[nw++] = (mesh_wall){GDR_BOX_PART_WEB, i, g->w, 0};
  }
  for (int j = 0; j < n - 1; j++) {
    b->walls[nw++] = (mesh_wall){GDR_BOX_PART_BOTTOM, j, g->k, g->nt + j * g->k};
  }
  b->nw = nw;
  int e = b->ne0;
  for (int iw = 0; iw < nw; iw++) {
    b->wall_first[iw] = e;
    e += b->walls[iw].nseg * nx;
  }
  b->dia_first = e;
  b->stf_first = b->dia_first + b->lay.nelems_diaphragm;
  b->dia_nodes = (n - 1) * (g->k - 1) * (g->w - 1);
  b->dia_node0 = b->nn0 + (nx + 1) * g->nsec;
  int nd = 0, nt = 0;
  for (int i = 0; i <= nx; i++) {
    b->dia_of[i] = b->st.dia[i] != BOX_DIA_NONE ? nd++ : -1;
    b->tip_of[i] = b->st.dia[i] == BOX_DIA_NONE ? nt++ : -1;
  }
  b->stf_node0 = b->dia_node0 + nd * b->dia_nodes;
}

/* The materials of the slots some part uses, checked against the model's names. */
static int plan_materials(box_build *b, const gdr_model *model)
{
  const gdr_box_params *p = b->p;
  int used[GDR_BOX_NMAT] = {0, 0};
  for (int part = 0; part < GDR_BOX_NPART; part++) {
    if (gdr_box_part_used(p, part) && (part != GDR_BOX_PART_CANTILEVER || b->g.c > 0)) {
      used[p->part_mat[part]] = 1;
    }
  }
  for (int s = 0; s < GDR_BOX_NMAT; s++) {
    for (int m = 0; used[s] && m < model->nmaterials; m++) {
      GDR_CHECK(strcmp(model->materials[m].name, p->mat[s].name) != 0, GDR_ERR_ARG,
                "*BOX GIRDER: material '%s' is already defined; name the girder's material "
                "with %s MATERIAL=",
                p->mat[s].name, s == GDR_BOX_MAT_BOX ? "BOX" : "DECK");
    }
  }
  b->nmat = 0;
  for (int s = 0; s < GDR_BOX_NMAT; s++) {
    b->matidx[s] = -1;
    if (used[s]) {
      gdr_material *m = &b->newmat[b->nmat];
      memset(m, 0, sizeof *m);
      snprintf(m->name, sizeof m->name, "%s", p->mat[s].name);
      m->E = p->mat[s].E;
      m->nu = p->mat[s].nu;
      m->rho = p->mat[s].rho;
      m->has_elastic = 1;
      m->has_density = 1;
      b->matidx[s] = model->nmaterials + b->nmat;
      b->nmat++;
    }
  }
  return 0;
}

/* 1 if the bottom flange changes thickness along the girder (T BOTTOM SUPPORT). */
static int variable_bottom(const box_build *b)
{
  return b->st.nsp > 1 && b->p->t_bottom_support > 0.0 &&
         b->p->t_bottom_support != b->p->t_bottom;
}

/* Thickness of the bottom flange strip between stations i and i+1 (linear along the haunch:
 * its mean), to a micrometre so that mirrored strips share a section. */
static long long strip_key(const box_build *b, int i)
{
  return llround(0.5 * (b->st.tb[i] + b->st.tb[i + 1]) * 1e6);
}

/* ------------------------------------------------------------------------------------------ */
/* element sets                                                                                */

static int wall_in(const box_build *b, int iw, int part, int index)
{
  return b->walls[iw].part == part && (index < 0 || b->walls[iw].index == index);
}

/* One element set of the walls of part (index < 0: all of them): of each wall segment the
 * strips strips[0 .. ns) (ascending), or every strip when strips is NULL; section thickness t
 * (part -1: none). */
static int wall_set(box_build *b, const char *name, int part, int index, const int *strips,
                    int ns, int sec_part, double t)
{
  const int nx = b->p->nx, n = strips ? ns : nx;
  int count = 0;
  for (int iw = 0; iw < b->nw; iw++) {
    count += wall_in(b, iw, part, index) ? b->walls[iw].nseg * n : 0;
  }
  GDR_CALL(add_pending(b->es, &b->nes, name, count, sec_part, t));
  pending_set *ps = &b->es[b->nes - 1];
  for (int iw = 0; iw < b->nw; iw++) {
    for (int s = 0; wall_in(b, iw, part, index) && s < b->walls[iw].nseg; s++) {
      for (int j = 0; j < n; j++) {
        push(ps, b->wall_first[iw] + s * nx + (strips ? strips[j] : j));
      }
    }
  }
  return 0;
}

typedef struct keyed {
  long long key; /* strip_key */
  int i;         /* strip, or (after grouping) the group's first strip */
  int at;        /* where the group's strips start in the sorted order */
  int n;         /* and how many */
} keyed;

static int by_key(const void *pa, const void *pb)
{
  const keyed *a = pa, *b = pb;
  return a->key != b->key ? (a->key > b->key) - (a->key < b->key) : (a->i > b->i) - (a->i < b->i);
}

static int by_first(const void *pa, const void *pb)
{
  const keyed *a = pa, *b = pb;
  return (a->i > b->i) - (a->i < b->i);
}

/* BOTTOM_FLANGE_1, _2, …: the strips of one thickness each, in the order they first occur; the
 * strips sorted by thickness once, so that a haunch of many thicknesses costs n log n, not n². */
static int bottom_thickness_sets(box_build *b)
{
  const int nx = b->p->nx;
  keyed *st = malloc((size_t)nx * sizeof *st), *grp = malloc((size_t)nx * sizeof *grp);
  int *strip = malloc((size_t)nx * sizeof *strip);
  int rc = 0, ng = 0;
  GDR_CHECK_GOTO(rc, done, st && grp && strip, GDR_ERR_NOMEM, "*BOX GIRDER: out of memory");
  for (int i = 0; i < nx; i++) {
    st[i] = (keyed){strip_key(b, i), i, 0, 0};
  }
  qsort(st, (size_t)nx, sizeof *st, by_key); /* by thickness, each one's strips ascending */
  for (int j = 0; j < nx; j++) {
    strip[j] = st[j].i;
    if (j == 0 || st[j].key != st[j - 1].key) {
      grp[ng++] = (keyed){st[j].key, st[j].i, j, 0};
    }
    grp[ng - 1].n++;
  }
  qsort(grp, (size_t)ng, sizeof *grp, by_first); /* in the order they first occur */
  for (int k = 0; k < ng && rc == 0; k++) {
    char name[GDR_NAME_LEN];
    snprintf(name, sizeof name, "BOTTOM_FLANGE_%d", k + 1);
    const int i = grp[k].i;
    rc = wall_set(b, name, GDR_BOX_PART_BOTTOM, -1, strip + grp[k].at, grp[k].n,
                  GDR_BOX_PART_BOTTOM, 0.5 * (b->st.tb[i] + b->st.tb[i + 1]));
  }
done:
  free(st);
  free(grp);
  free(strip);
  GDR_CALL(rc);
  return 0;
}

/* Diaphragm elements of one kind (count per station: cells × k × w). */
static int diaphragm_set(box_build *b, const char *name, int kind, double t)
{
  const int per = (b->g.n - 1) * b->g.k * b->g.w;
  GDR_CALL(add_pending(b->es, &b->nes, name, b->st.ndia[kind] * per, GDR_BOX_PART_DIAPHRAGM, t));
  pending_set *ps = &b->es[b->nes - 1];
  for (int i = 0; i <= b->p->nx; i++) {
    for (int e = 0; b->st.dia[i] == kind && e < per; e++) {
      push(ps, b->dia_first + b->dia_of[i] * per + e);
    }
  }
  return 0;
}

/* Every element set, in the order of the model: the walls' part sets, the bottom flange's
 * thicknesses, DIAPHRAGMS (at the supports), SPAN_DIAPHRAGMS, STIFFENERS, ALL. */
static int build_element_sets(box_build *b)
{
  const box_geom *g = &b->g;
  const int var = variable_bottom(b);
  if (g->c > 0) {
    GDR_CALL(wall_set(b, "CANTILEVER_L", GDR_BOX_PART_CANTILEVER, 0, NULL, 0, GDR_BOX_PART_CANTILEVER,
                      g->t[GDR_BOX_PART_CANTILEVER]));
  }
  GDR_CALL(wall_set(b, "TOP_SLAB", GDR_BOX_PART_TOP, -1, NULL, 0, GDR_BOX_PART_TOP,
                    g->t[GDR_BOX_PART_TOP]));
  if (g->c > 0) {
    GDR_CALL(wall_set(b, "CANTILEVER_R", GDR_BOX_PART_CANTILEVER, 1, NULL, 0, GDR_BOX_PART_CANTILEVER,
                      g->t[GDR_BOX_PART_CANTILEVER]));
  }
  for (int i = 0; i < g->n; i++) {
    char name[GDR_NAME_LEN];
    snprintf(name, sizeof name, "WEB_%d", i + 1);
    GDR_CALL(wall_set(b, name, GDR_BOX_PART_WEB, i, NULL, 0, GDR_BOX_PART_WEB, g->t[GDR_BOX_PART_WEB]));
  }
  GDR_CALL(wall_set(b, "BOTTOM_FLANGE", GDR_BOX_PART_BOTTOM, -1, NULL, 0,
                    var ? -1 : GDR_BOX_PART_BOTTOM, g->t[GDR_BOX_PART_BOTTOM]));
  if (var) {
    GDR_CALL(bottom_thickness_sets(b));
  }
  if (b->st.ndia[BOX_DIA_SUPPORT] > 0) {
    GDR_CALL(diaphragm_set(b, "DIAPHRAGMS", BOX_DIA_SUPPORT, g->t[GDR_BOX_PART_DIAPHRAGM]));
  }
  if (b->st.ndia[BOX_DIA_SPAN] > 0) {
    double t = b->p->t_span_diaphragm > 0.0 ? b->p->t_span_diaphragm : g->t[GDR_BOX_PART_DIAPHRAGM];
    GDR_CALL(diaphragm_set(b, "SPAN_DIAPHRAGMS", BOX_DIA_SPAN, t));
  }
  if (g->nstf > 0) {
    GDR_CALL(add_pending(b->es, &b->nes, "STIFFENERS", b->lay.nelems_stiffener,
                         GDR_BOX_PART_STIFFENER, g->t[GDR_BOX_PART_STIFFENER]));
    for (int e = 0; e < b->lay.nelems_stiffener; e++) {
      push(&b->es[b->nes - 1], b->stf_first + e);
    }
  }
  GDR_CALL(add_pending(b->es, &b->nes, "ALL", b->lay.nelems, -1, 0.0));
  for (int e = 0; e < b->lay.nelems; e++) {
    push(&b->es[b->nes - 1], b->ne0 + e);
  }
  b->nsect_new = 0;
  for (int s = 0; s < b->nes; s++) {
    b->nsect_new += b->es[s].part >= 0;
  }
  return 0;
}

/* ------------------------------------------------------------------------------------------ */
/* node sets                                                                                   */

/* Node of corner (a, m) of a diaphragm cell's k × w grid at station i: on the top slab
 * (m = w), the bottom flange (m = 0), the cell's left or right web, or inside. */
static int diaphragm_node(const box_build *b, int i, int cell, int a, int m)
{
  const box_geom *g = &b->g;
  const int base = b->nn0 + i * g->nsec;
  if (m == g->w) {
    return base + g->c + cell * g->k + a;
  }
  if (m == 0) {
    return base + g->nt + cell * g->k + a;
  }
  if (a == 0) {
    return base + gdr_box_geom_web_point(g, cell, g->w - m);
  }
  if (a == g->k) {
    return base + gdr_box_geom_web_point(g, cell + 1, g->w - m);
  }
  int dbase = b->dia_node0 + b->dia_of[i] * b->dia_nodes;
  return dbase + (cell * (g->w - 1) + (m - 1)) * (g->k - 1) + (a - 1);
}

/* Tip node of stiffener k at station i: the diaphragm's node where one crosses it. */
static int tip_node(const box_build *b, int i, int k)
{
  const box_stiffener *s = &b->g.stf[k];
  if (b->dia_of[i] >= 0) {
    return diaphragm_node(b, i, s->cell, s->a, s->m);
  }
  return b->stf_node0 + b->tip_of[i] * b->g.nstf + k;
}

/* Every node of station i: the section's, the diaphragm's interior, the stiffener tips. */
static int station_set(box_build *b, const char *name, int i)
{
  const int nsec = b->g.nsec;
  const int nd = b->dia_of[i] >= 0 ? b->dia_nodes : 0, nt = b->tip_of[i] >= 0 ? b->g.nstf : 0;
  GDR_CALL(add_pending(b->ns, &b->nns, name, nsec + nd + nt, -1, 0.0));
  pending_set *ps = &b->ns[b->nns - 1];
  for (int j = 0; j < nsec; j++) {
    push(ps, b->nn0 + i * nsec + j);
  }
  for (int j = 0; j < nd; j++) {
    push(ps, b->dia_node0 + b->dia_of[i] * b->dia_nodes + j);
  }
  for (int k = 0; k < nt; k++) {
    push(ps, tip_node(b, i, k));
  }
  return 0;
}

/* The bearing nodes of the support lines k0 … k1 in one set. */
static int bearing_set(box_build *b, const char *name, int k0, int k1)
{
  const box_geom *g = &b->g;
  int nbear = 0;
  for (int j = 0; j < g->nb; j++) {
    nbear += gdr_box_geom_bearing_point(g, b->p, j);
  }
  GDR_CALL(add_pending(b->ns, &b->nns, name, nbear * (k1 - k0 + 1), -1, 0.0));
  pending_set *ps = &b->ns[b->nns - 1];
  for (int k = k0; k <= k1; k++) {
    for (int j = 0; j < g->nb; j++) {
      if (gdr_box_geom_bearing_point(g, b->p, j)) {
        push(ps, b->nn0 + b->st.i_sup[k] * g->nsec + g->nt + j);
      }
    }
  }
  return 0;
}

/* The node sets: SUPPORT_A, SUPPORT_B, BEARINGS, END_A, END_B, MIDSPAN, LANE_1, LANE_2 (the
 * single span's names, first so that its sets keep their order), SUPPORT_1 … SUPPORT_{n+1},
 * MIDSPAN_1 … MIDSPAN_n. */
static int build_node_sets(box_build *b)
{
  const box_stations *st = &b->st;
  const int nsp = st->nsp, nx = b->p->nx;
  GDR_CALL(bearing_set(b, "SUPPORT_A", 0, 0));
  GDR_CALL(bearing_set(b, "SUPPORT_B", nsp, nsp));
  GDR_CALL(bearing_set(b, "BEARINGS", 0, nsp));
  GDR_CALL(station_set(b, "END_A", 0));
  GDR_CALL(station_set(b, "END_B", nx));
  GDR_CALL(station_set(b, "MIDSPAN", st->i_mid[0]));
  for (int l = 0; l < 2; l++) {
    GDR_CALL(add_pending(b->ns, &b->nns, l == 0 ? "LANE_1" : "LANE_2", nx + 1, -1, 0.0));
    for (int i = 0; i <= nx; i++) {
      push(&b->ns[b->nns - 1], b->nn0 + i * b->g.nsec + b->g.lane_pt[l]);
    }
  }
  char name[GDR_NAME_LEN];
  for (int k = 0; k <= nsp; k++) {
    snprintf(name, sizeof name, "SUPPORT_%d", k + 1);
    GDR_CALL(bearing_set(b, name, k, k));
  }
  for (int j = 0; j < nsp; j++) {
    snprintf(name, sizeof name, "MIDSPAN_%d", j + 1);
    GDR_CALL(station_set(b, name, st->i_mid[j]));
  }
  return 0;
}

/* None of the girder's set names may exist in the model yet. */
static int check_set_names(const box_build *b, const gdr_model *model)
{
  for (int s = 0; s < b->nes; s++) {
    GDR_CHECK(set_index(model->elsets, model->nelsets, b->es[s].name) < 0, GDR_ERR_ARG,
              "*BOX GIRDER: element set '%s' is already defined", b->es[s].name);
  }
  for (int s = 0; s < b->nns; s++) {
    GDR_CHECK(set_index(model->nsets, model->nnsets, b->ns[s].name) < 0, GDR_ERR_ARG,
              "*BOX GIRDER: node set '%s' is already defined", b->ns[s].name);
  }
  return 0;
}

/* ------------------------------------------------------------------------------------------ */
/* nodes and elements                                                                          */

/* The model's arrays grown to their new sizes; the counts stay as they are until hand_over. */
static int grow_model(const box_build *b, gdr_model *model)
{
  GDR_CALL(grow((void **)&model->nodes, (size_t)(b->nn0 + b->lay.nnodes), sizeof(gdr_node)));
  GDR_CALL(grow((void **)&model->elems, (size_t)(b->ne0 + b->lay.nelems), sizeof(gdr_element)));
  if (b->nmat > 0) {
    GDR_CALL(grow((void **)&model->materials, (size_t)(model->nmaterials + b->nmat),
                  sizeof(gdr_material)));
  }
  GDR_CALL(grow((void **)&model->sections, (size_t)(model->nsections + b->nsect_new),
                sizeof(gdr_section)));
  GDR_CALL(grow((void **)&model->elsets, (size_t)(model->nelsets + b->nes), sizeof(gdr_set)));
  GDR_CALL(grow((void **)&model->nsets, (size_t)(model->nnsets + b->nns), sizeof(gdr_set)));
  return 0;
}

static void set_node(const box_build *b, gdr_model *model, int q, int i, double y, double z)
{
  gdr_node *nd = &model->nodes[q];
  nd->id = b->node_id0 + 1 + (q - b->nn0);
  gdr_box_stations_place(&b->st, i, y, z, nd->x);
}

/* Section coordinates of the tip of stiffener k at station i. */
static void tip_point(const box_build *b, int i, int k, double *y, double *z)
{
  const box_stiffener *s = &b->g.stf[k];
  double dy, dz;
  gdr_box_geom_point(&b->g, s->base, b->st.h[i], y, z);
  gdr_box_geom_stiffener_dir(&b->g, s, b->st.h[i], &dy, &dz);
  *y += b->p->stiff_height * dy;
  *z += b->p->stiff_height * dz;
}

/* The interior nodes of the diaphragm at station i: bilinear in the cell's trapezoid, except
 * the nodes that are stiffener tips. */
static void diaphragm_nodes(const box_build *b, gdr_model *model, int i)
{
  const box_geom *g = &b->g;
  const double h = b->st.h[i];
  for (int cell = 0; cell < g->n - 1; cell++) {
    double yBL = gdr_box_geom_web_bot_y(g, cell), yBR = gdr_box_geom_web_bot_y(g, cell + 1);
    double yTL = gdr_box_geom_web_top_y(g, cell), yTR = gdr_box_geom_web_top_y(g, cell + 1);
    for (int m = 1; m < g->w; m++) {
      double r = (double)m / (double)g->w; /* 0 at the bottom flange, 1 at the top slab */
      for (int a = 1; a < g->k; a++) {
        double s = (double)a / (double)g->k;
        double y = (1 - s) * (1 - r) * yBL + s * (1 - r) * yBR + s * r * yTR + (1 - s) * r * yTL;
        double z = -h * (1.0 - r);
        for (int k = 0; k < g->nstf; k++) {
          const box_stiffener *st = &g->stf[k];
          if (st->cell == cell && st->a == a && st->m == m) {
            tip_point(b, i, k, &y, &z);
          }
        }
        set_node(b, model, diaphragm_node(b, i, cell, a, m), i, y, z);
      }
    }
  }
}

/* Nodes: the stations, the diaphragm interiors, the stiffener tips. */
static void place_nodes(const box_build *b, gdr_model *model)
{
  const box_geom *g = &b->g;
  for (int i = 0; i <= b->p->nx; i++) {
    for (int j = 0; j < g->nsec; j++) {
      double y, z;
      gdr_box_geom_point(g, j, b->st.h[i], &y, &z);
      set_node(b, model, b->nn0 + i * g->nsec + j, i, y, z);
    }
    if (b->dia_of[i] >= 0) {
      diaphragm_nodes(b, model, i);
    }
    for (int k = 0; b->tip_of[i] >= 0 && k < g->nstf; k++) {
      double y, z;
      tip_point(b, i, k, &y, &z);
      set_node(b, model, tip_node(b, i, k), i, y, z);
    }
  }
}

/* Sections: one per element set with a part, in set order; elements get their set's. */
static void add_sections(const box_build *b, gdr_model *model)
{
  int sc = model->nsections;
  for (int s = 0; s < b->nes; s++) {
    if (b->es[s].part < 0) {
      continue;
    }
    gdr_section *sec = &model->sections[sc];
    sec->elset = model->nelsets + s;
    sec->material = b->matidx[b->p->part_mat[b->es[s].part]];
    sec->thickness = b->es[s].t;
    sec->offset = 0.0;
    sec->src_line = b->p->src_line;
    sec->src_file = b->p->src_file;
    for (int i = 0; i < b->es[s].n; i++) {
      model->elems[b->es[s].item[i]].section = sc;
    }
    sc++;
  }
}

/* Element e of the girder with its corner nodes; its section comes with its set. */
static void put_element(const box_build *b, gdr_model *model, int e, int n0, int n1, int n2,
                        int n3)
{
  gdr_element *el = &model->elems[e];
  el->id = b->elem_id0 + 1 + (e - b->ne0);
  el->type = b->p->elem_type;
  el->section = -1;
  el->src_line = b->p->src_line;
  el->src_file = b->p->src_file;
  el->node[0] = n0;
  el->node[1] = n1;
  el->node[2] = n2;
  el->node[3] = n3;
  for (int k = 4; k < GDR_ELEM_MAXNODES; k++) {
    el->node[k] = -1;
  }
}

/* Elements of the walls: (i,a) (i+1,a) (i+1,b) (i,b), a → b along the wall's direction. */
static void wall_elements(const box_build *b, gdr_model *model)
{
  const int nx = b->p->nx, nsec = b->g.nsec, nn0 = b->nn0;
  for (int iw = 0; iw < b->nw; iw++) {
    for (int s = 0; s < b->walls[iw].nseg; s++) {
      int pa = wall_point(&b->g, &b->walls[iw], s), pb = wall_point(&b->g, &b->walls[iw], s + 1);
      for (int i = 0; i < nx; i++) {
        put_element(b, model, b->wall_first[iw] + s * nx + i, nn0 + i * nsec + pa,
                    nn0 + (i + 1) * nsec + pa, nn0 + (i + 1) * nsec + pb, nn0 + i * nsec + pb);
      }
    }
  }
}

/* Diaphragm elements: a structured k × w grid per cell, a along +y, m along +z (normal along
 * the axis), station by station. */
static void diaphragm_elements(const box_build *b, gdr_model *model)
{
  const box_geom *g = &b->g;
  int e = b->dia_first;
  for (int i = 0; i <= b->p->nx; i++) {
    for (int cell = 0; b->dia_of[i] >= 0 && cell < g->n - 1; cell++) {
      for (int m = 0; m < g->w; m++) {
        for (int a = 0; a < g->k; a++) {
          put_element(b, model, e++, diaphragm_node(b, i, cell, a, m),
                      diaphragm_node(b, i, cell, a + 1, m), diaphragm_node(b, i, cell, a + 1, m + 1),
                      diaphragm_node(b, i, cell, a, m + 1));
        }
      }
    }
  }
}

/* Stiffener elements: one strip per stiffener, (i, base) (i+1, base) (i+1, tip) (i, tip). */
static void stiffener_elements(const box_build *b, gdr_model *model)
{
  const int nx = b->p->nx, nsec = b->g.nsec;
  for (int k = 0; k < b->g.nstf; k++) {
    const int base = b->nn0 + b->g.stf[k].base;
    for (int i = 0; i < nx; i++) {
      put_element(b, model, b->stf_first + k * nx + i, base + i * nsec, base + (i + 1) * nsec,
                  tip_node(b, i + 1, k), tip_node(b, i, k));
    }
  }
}

/* The axis for the model: the stations' points on the deck's top surface along y = 0. */
static int make_axis(box_build *b)
{
  const int n = b->p->nx + 1, nsp = b->st.nsp;
  gdr_axis *ax = &b->axis;
  ax->xyz = malloc((size_t)n * 3 * sizeof(double));
  ax->s = malloc((size_t)n * sizeof(double));
  ax->support_s = malloc((size_t)(nsp + 1) * sizeof(double));
  GDR_CHECK(ax->xyz && ax->s && ax->support_s, GDR_ERR_NOMEM, "out of memory for the axis");
  for (int i = 0; i < n; i++) {
    gdr_box_stations_place(&b->st, i, 0.0, 0.5 * b->p->t_top, ax->xyz + 3 * i);
    ax->s[i] = b->st.s[i];
  }
  for (int k = 0; k <= nsp; k++) {
    ax->support_s[k] = b->st.s_sup[k];
  }
  ax->n = n;
  ax->nspans = nsp;
  ax->skew_deg = b->p->skew_deg;
  return 0;
}

static void free_axis(gdr_axis *ax)
{
  free(ax->xyz);
  free(ax->s);
  free(ax->support_s);
  memset(ax, 0, sizeof *ax);
}

/* The new materials, sets, counts and the axis go to the model; the model owns the arrays. */
/* n pending sets into the model's sets from dst on; their items change owner. */
static void move_sets(pending_set *src, int n, gdr_set *dst)
{
  for (int s = 0; s < n; s++) {
    memcpy(dst[s].name, src[s].name, sizeof dst[s].name);
    dst[s].n = src[s].n;
    dst[s].item = src[s].item;
    src[s].item = NULL;
  }
}

static void hand_over(box_build *b, gdr_model *model)
{
  for (int m = 0; m < b->nmat; m++) {
    model->materials[model->nmaterials + m] = b->newmat[m];
  }
  move_sets(b->es, b->nes, &model->elsets[model->nelsets]);
  move_sets(b->ns, b->nns, &model->nsets[model->nnsets]);
  model->nnodes += b->lay.nnodes;
  model->nelems += b->lay.nelems;
  model->nmaterials += b->nmat;
  model->nsections += b->nsect_new;
  model->nelsets += b->nes;
  model->nnsets += b->nns;
  if (model->axis.n == 0) { /* the first girder's axis is the model's */
    model->axis = b->axis;
    memset(&b->axis, 0, sizeof b->axis);
  }
}

static void free_build(box_build *b)
{
  free_pending(b->es, b->nes);
  free_pending(b->ns, b->nns);
  b->es = b->ns = NULL;
  free(b->dia_of);
  free(b->tip_of);
  gdr_box_stations_free(&b->st);
  free_axis(&b->axis);
}

/* Everything before the model is touched: stations, numbering, materials, sets, the axis. */
static int plan(box_build *b, const gdr_model *model)
{
  GDR_CALL(gdr_box_stations_make(b->p, &b->g, &b->st));
  const size_t n1 = (size_t)b->p->nx + 1;
  b->dia_of = malloc(n1 * sizeof(int));
  b->tip_of = malloc(n1 * sizeof(int));
  /* sets: the walls' (at most WEBS + 4), a bottom flange thickness per strip at most, the
   * diaphragms', STIFFENERS, ALL; the node sets of the supports and mid-spans */
  b->caps = 2 * GDR_BOX_MAX_WEBS + 2 * GDR_BOX_MAX_SPANS + 16 + b->p->nx;
  b->es = calloc((size_t)b->caps, sizeof *b->es);
  b->ns = calloc((size_t)b->caps, sizeof *b->ns);
  GDR_CHECK(b->dia_of && b->tip_of && b->es && b->ns, GDR_ERR_NOMEM,
            "*BOX GIRDER: out of memory");
  for (int i = 0; i < model->nnodes; i++) {
    b->node_id0 = model->nodes[i].id > b->node_id0 ? model->nodes[i].id : b->node_id0;
  }
  for (int i = 0; i < model->nelems; i++) {
    b->elem_id0 = model->elems[i].id > b->elem_id0 ? model->elems[i].id : b->elem_id0;
  }
  plan_walls(b);
  GDR_CALL(plan_materials(b, model));
  GDR_CALL(build_element_sets(b));
  GDR_CALL(build_node_sets(b));
  GDR_CALL(check_set_names(b, model));
  GDR_CALL(make_axis(b));
  return 0;
}

/* the largest girder a generation may make (gdr_box_girder_set_max_elements) */
static int max_elements = INT_MAX;

void gdr_box_girder_set_max_elements(int n)
{
  max_elements = n > 0 ? n : INT_MAX;
}

int gdr_box_girder_generate(const gdr_box_params *p, gdr_model *model)
{
  char msg[512];
  box_build b;
  memset(&b, 0, sizeof b);
  GDR_CHECK(model != NULL, GDR_ERR_ARG, "no model");
  box_stations counts;
  int rc = gdr_box_geom_build(p, &b.g, &counts, msg, sizeof msg);
  GDR_CHECK(rc == 0, rc, "*BOX GIRDER: %s", msg);
  GDR_CALL(gdr_box_girder_layout(p, &b.lay));
  GDR_CHECK(b.lay.nelems <= max_elements, GDR_ERR_ARG,
            "*BOX GIRDER: %d elements, more than this program's limit of %d", b.lay.nelems,
            max_elements);
  b.p = p;
  b.nn0 = model->nnodes;
  b.ne0 = model->nelems;
  GDR_CALL_GOTO(rc, fail, plan(&b, model));
  GDR_CALL_GOTO(rc, fail, grow_model(&b, model));
  place_nodes(&b, model);
  wall_elements(&b, model);
  diaphragm_elements(&b, model);
  stiffener_elements(&b, model);
  add_sections(&b, model);
  const int ns0 = model->nnsets;
  hand_over(&b, model);
  free_build(&b);
  if (p->elem_type == GDR_ELEM_S8R) { /* the quads' edges take their midside nodes */
    rc = gdr_mesh_quadratic(model, b.ne0, ns0);
    GDR_CHECK(rc == 0, rc, "*BOX GIRDER: out of memory for the S8R midside nodes");
    return 0;
  }
  /* O(1) id lookups over the new nodes; if this runs out of memory the maps stay empty and
   * gdr_model_node_index falls back to a scan, so the model is still complete and correct */
  (void)gdr_model_build_index(model);
  return 0;

fail:
  free_build(&b);
  GDR_CHECK(rc != GDR_ERR_NOMEM, rc, "*BOX GIRDER: out of memory for %d nodes, %d elements",
            b.lay.nnodes, b.lay.nelems);
  return rc;
}

int gdr_box_girder_bearings(const gdr_model *model, gdr_bc **bc, int *nbc)
{
  GDR_CHECK(model && bc && nbc, GDR_ERR_ARG, "null argument");
  *bc = NULL;
  *nbc = 0;
  /* SUPPORT_1 pinned, every later support line guided; a model of the single-span names only
   * (SUPPORT_A, SUPPORT_B) the same with those */
  int sets[GDR_BOX_MAX_SPANS + 1], ns = 0;
  char name[GDR_NAME_LEN];
  for (ns = 0; ns <= GDR_BOX_MAX_SPANS; ns++) {
    snprintf(name, sizeof name, "SUPPORT_%d", ns + 1);
    if ((sets[ns] = set_index(model->nsets, model->nnsets, name)) < 0) {
      break;
    }
  }
  if (ns < 2) {
    sets[0] = set_index(model->nsets, model->nnsets, "SUPPORT_A");
    sets[1] = set_index(model->nsets, model->nnsets, "SUPPORT_B");
    ns = 2;
  }
  GDR_CHECK(sets[0] >= 0 && sets[1] >= 0, GDR_ERR_ARG,
            "node sets SUPPORT_A / SUPPORT_B not found (is the girder generated?)");
  int count = 0;
  for (int k = 0; k < ns; k++) {
    count += (k == 0 ? 3 : 2) * model->nsets[sets[k]].n;
  }
  gdr_bc *out = malloc((size_t)(count > 0 ? count : 1) * sizeof *out);
  GDR_CHECK(out != NULL, GDR_ERR_NOMEM, "out of memory for %d bearing conditions", count);
  int q = 0;
  for (int k = 0; k < ns; k++) {
    const gdr_set *S = &model->nsets[sets[k]];
    for (int i = 0; i < S->n; i++) {
      for (int d = k == 0 ? 0 : 1; d < 3; d++) {
        out[q++] = (gdr_bc){S->item[i], d, 0.0, 0, 0};
      }
    }
  }
  *bc = out;
  *nbc = q;
  return 0;
}

/* model.c — lifetime of the finite element model and its lookups: id maps (node / element id to
 * array index), set and material queries, source locations for messages (see model.h). */
#include "girder/model.h"

#include <ctype.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/vec3.h"
#include "girder/error.h"

#define ID_MAP_MIN_CAP 64

gdr_controls gdr_controls_default(void)
{
  gdr_controls c;
  c.drill = 1.0; /* gamma = G, the value Hughes and Brezzi recommend */
  c.hourglass = 1.0;
  return c;
}

int gdr_model_create(gdr_model **model)
{
  GDR_CHECK(model, GDR_ERR_ARG, "gdr_model_create: model is NULL");
  gdr_model *m = calloc(1, sizeof *m);
  if (!m) {
    *model = NULL;
    return GDR_ERR_NOMEM;
  }
  m->controls = gdr_controls_default();
  *model = m;
  return 0;
}

void gdr_model_destroy(gdr_model **model)
{
  if (!model || !*model) {
    return;
  }
  gdr_model *m = *model;
  for (int i = 0; i < m->nfiles; i++) {
    free(m->files[i]);
  }
  free(m->files);
  free(m->nodes);
  free(m->elems);
  free(m->materials);
  free(m->sections);
  for (int i = 0; i < m->nnsets; i++) {
    free(m->nsets[i].item);
  }
  free(m->nsets);
  for (int i = 0; i < m->nelsets; i++) {
    free(m->elsets[i].item);
  }
  free(m->elsets);
  free(m->elem_nsm);
  free(m->discrete);
  for (int i = 0; i < m->ndsets; i++) {
    free(m->dsets[i].item);
  }
  free(m->dsets);
  free(m->dprops);
  free(m->axis.xyz);
  free(m->axis.s);
  free(m->axis.support_s);
  for (int i = 0; i < m->nsteps; i++) {
    free(m->steps[i].bc);
    free(m->steps[i].cload);
    free(m->steps[i].dload);
    free(m->steps[i].req);
  }
  free(m->steps);
  free(m->bc);
  gdr_id_map_free(&m->node_map);
  gdr_id_map_free(&m->elem_map);
  free(m);
  *model = NULL;
}

/* MurmurHash3's 32-bit finaliser: strided ids (multiples of 1000, say) spread as well as
 * consecutive ones, which a plain mask of the id would not do. */
static unsigned id_slot(int id, int cap)
{
  uint32_t h = (uint32_t)id;
  h ^= h >> 16;
  h *= 0x85ebca6bu;
  h ^= h >> 13;
  h *= 0xc2b2ae35u;
  h ^= h >> 16;
  return (unsigned)(h & (uint32_t)(cap - 1));
}

static int id_map_grow(gdr_id_map *map)
{
  int cap = map->cap ? 2 * map->cap : ID_MAP_MIN_CAP;
  if (cap <= 0) {
    return GDR_ERR_NOMEM;
  }
  int *key = malloc(sizeof *key * (size_t)cap);
  int *val = malloc(sizeof *val * (size_t)cap);
  if (!key || !val) {
    free(key);
    free(val);
    return GDR_ERR_NOMEM;
  }
  for (int i = 0; i < cap; i++) {
    val[i] = -1;
  }
  for (int i = 0; i < map->cap; i++) {
    if (map->val[i] >= 0) {
      unsigned s = id_slot(map->key[i], cap);
      while (val[s] >= 0) {
        s = (s + 1) & (unsigned)(cap - 1);
      }
      key[s] = map->key[i];
      val[s] = map->val[i];
    }
  }
  free(map->key);
  free(map->val);
  map->key = key;
  map->val = val;
  map->cap = cap;
  return 0;
}

/* Ids up to this many beyond four times the entries so far are kept in the direct table. */
#define ID_MAP_DIRECT_SLACK 4096

/* grow the direct table to hold id (which must be >= dcap) */
static int id_map_grow_direct(gdr_id_map *map, int id)
{
  long want = 2 * (long)map->dcap > (long)id + 1 ? 2 * (long)map->dcap : (long)id + 1;
  if (want < 1024) {
    want = 1024;
  }
  int *d = realloc(map->dir, sizeof *d * (size_t)want);
  GDR_CHECK(d, GDR_ERR_NOMEM, "out of memory for %ld ids", want);
  for (long i = map->dcap; i < want; i++) {
    d[i] = -1;
  }
  map->dir = d;
  map->dcap = (int)want;
  return 0;
}

static int id_map_find_hash(const gdr_id_map *map, int id)
{
  if (map->nhash == 0) {
    return -1;
  }
  unsigned s = id_slot(id, map->cap);
  while (map->val[s] >= 0) {
    if (map->key[s] == id) {
      return map->val[s];
    }
    s = (s + 1) & (unsigned)(map->cap - 1);
  }
  return -1;
}

int gdr_id_map_insert(gdr_id_map *map, int id, int index, int *prev)
{
  int old = gdr_id_map_find(map, id);
  if (old >= 0) {
    if (prev) {
      *prev = old;
    }
    return 1;
  }
  if (id >= 0 && id >= map->dcap && (long)id < 4 * ((long)map->count + 1) + ID_MAP_DIRECT_SLACK) {
    GDR_CALL(id_map_grow_direct(map, id));
  }
  if (id >= 0 && id < map->dcap) {
    map->dir[id] = index;
    map->count++;
    return 0;
  }
  /* keep the load factor at or below 1/2 so probe sequences stay short */
  if (2 * (long)(map->count + 1) > (long)map->cap) {
    GDR_CALL(id_map_grow(map));
  }
  unsigned s = id_slot(id, map->cap);
  while (map->val[s] >= 0) {
    s = (s + 1) & (unsigned)(map->cap - 1);
  }
  map->key[s] = id;
  map->val[s] = index;
  map->count++;
  map->nhash++;
  return 0;
}

int gdr_id_map_find(const gdr_id_map *map, int id)
{
  if (id >= 0 && id < map->dcap && map->dir[id] >= 0) {
    return map->dir[id];
  }
  return id_map_find_hash(map, id); /* ids hashed before the direct table reached them */
}

void gdr_id_map_free(gdr_id_map *map)
{
  free(map->key);
  free(map->val);
  free(map->dir);
  memset(map, 0, sizeof *map);
}

int gdr_model_node_index(const gdr_model *model, int id)
{
  if (model->node_map.count == model->nnodes && model->nnodes > 0) {
    return gdr_id_map_find(&model->node_map, id);
  }
  for (int i = 0; i < model->nnodes; i++) {
    if (model->nodes[i].id == id) {
      return i;
    }
  }
  return -1;
}

int gdr_model_elem_index(const gdr_model *model, int id)
{
  if (model->elem_map.count == model->nelems && model->nelems > 0) {
    return gdr_id_map_find(&model->elem_map, id);
  }
  for (int i = 0; i < model->nelems; i++) {
    if (model->elems[i].id == id) {
      return i;
    }
  }
  return -1;
}

int gdr_model_build_index(gdr_model *model)
{
  gdr_id_map_free(&model->node_map);
  gdr_id_map_free(&model->elem_map);
  for (int i = 0; i < model->nnodes; i++) {
    int rc = gdr_id_map_insert(&model->node_map, model->nodes[i].id, i, NULL);
    if (rc != 0) {
      gdr_id_map_free(&model->node_map);
      if (rc < 0) {
        return rc;
      }
      return gdr_error_push(GDR_ERR_ARG, __func__, __FILE__, __LINE__,
                            "node id %d is defined twice", model->nodes[i].id);
    }
  }
  for (int i = 0; i < model->nelems; i++) {
    int rc = gdr_id_map_insert(&model->elem_map, model->elems[i].id, i, NULL);
    if (rc != 0) {
      gdr_id_map_free(&model->elem_map);
      if (rc < 0) {
        return rc;
      }
      return gdr_error_push(GDR_ERR_ARG, __func__, __FILE__, __LINE__,
                            "element id %d is defined twice", model->elems[i].id);
    }
  }
  return 0;
}

static int edge_cmp(const void *a, const void *b)
{
  const int *p = a, *q = b;
  return p[0] != q[0] ? (p[0] > q[0]) - (p[0] < q[0]) : (p[1] > q[1]) - (p[1] < q[1]);
}

int gdr_model_mark_s3_edges(gdr_model *model)
{
  int nq = 0, nt = 0;
  for (int e = 0; e < model->nelems; e++) {
    int t = model->elems[e].type;
    nq += t == GDR_ELEM_S4 || t == GDR_ELEM_S4R;
    nt += t == GDR_ELEM_S3;
    model->elems[e].straight = 0;
  }
  if (nq == 0 || nt == 0) {
    return 0;
  }
  /* the quads' edges as sorted node pairs, then a binary search per triangle edge */
  int *edges = malloc(sizeof(int) * 8 * (size_t)nq), n = 0;
  if (!edges) {
    return gdr_error_push(GDR_ERR_NOMEM, __func__, __FILE__, __LINE__, "out of memory");
  }
  for (int e = 0; e < model->nelems; e++) {
    const gdr_element *el = &model->elems[e];
    if (el->type != GDR_ELEM_S4 && el->type != GDR_ELEM_S4R) {
      continue;
    }
    for (int k = 0; k < 4; k++) {
      int a = el->node[k], b = el->node[(k + 1) % 4];
      edges[2 * n] = a < b ? a : b;
      edges[2 * n + 1] = a < b ? b : a;
      n++;
    }
  }
  qsort(edges, (size_t)n, 2 * sizeof(int), edge_cmp);
  for (int e = 0; e < model->nelems; e++) {
    gdr_element *el = &model->elems[e];
    if (el->type != GDR_ELEM_S3) {
      continue;
    }
    for (int k = 0; k < 3; k++) {
      int a = el->node[k], b = el->node[(k + 1) % 3];
      int key[2] = {a < b ? a : b, a < b ? b : a};
      if (bsearch(key, edges, (size_t)n, 2 * sizeof(int), edge_cmp)) {
        el->straight |= (unsigned char)(1u << k);
      }
    }
  }
  free(edges);
  return 0;
}

static int name_eq(const char *a, const char *b)
{
  for (; *a && *b; a++, b++) {
    if (toupper((unsigned char)*a) != toupper((unsigned char)*b)) {
      return 0;
    }
  }
  return *a == *b;
}

int gdr_model_find_nset(const gdr_model *model, const char *name)
{
  for (int i = 0; i < model->nnsets; i++) {
    if (name_eq(model->nsets[i].name, name)) {
      return i;
    }
  }
  return -1;
}

int gdr_model_find_elset(const gdr_model *model, const char *name)
{
  for (int i = 0; i < model->nelsets; i++) {
    if (name_eq(model->elsets[i].name, name)) {
      return i;
    }
  }
  return -1;
}

static int cmp_index(const void *a, const void *b)
{
  int x = *(const int *)a, y = *(const int *)b;
  return (x > y) - (x < y);
}

int gdr_set_has(const gdr_set *s, int i)
{
  return s->n > 0 && bsearch(&i, s->item, (size_t)s->n, sizeof(int), cmp_index) != NULL;
}

const gdr_material *gdr_model_elem_material(const gdr_model *model, int e)
{
  if (e < 0 || e >= model->nelems) {
    return NULL;
  }
  int s = model->elems[e].section;
  if (s < 0 || s >= model->nsections) {
    return NULL;
  }
  int m = model->sections[s].material;
  if (m < 0 || m >= model->nmaterials) {
    return NULL;
  }
  return &model->materials[m];
}

double gdr_model_elem_thickness(const gdr_model *model, int e)
{
  if (e < 0 || e >= model->nelems) {
    return 0.0;
  }
  int s = model->elems[e].section;
  if (s < 0 || s >= model->nsections) {
    return 0.0;
  }
  return model->sections[s].thickness;
}

const char *gdr_elem_type_name(int type)
{
  static const char *const name[GDR_ELEM_NTYPES] = {"S4R", "S4", "S3", "S8R"};
  return type >= 0 && type < GDR_ELEM_NTYPES ? name[type] : "?";
}

const char *gdr_discrete_type_name(int type)
{
  static const char *name[6] = {"SPRING1", "SPRING2", "SPRINGA", "MASS", "ROTARYI", "B31"};
  return type >= 0 && type < 6 ? name[type] : "?";
}

void gdr_serendipity8(double xi, double eta, double N[8], double dN[8][2])
{
  static const double nxi[8] = {-1.0, 1.0, 1.0, -1.0, 0.0, 1.0, 0.0, -1.0};
  static const double neta[8] = {-1.0, -1.0, 1.0, 1.0, -1.0, 0.0, 1.0, 0.0};
  for (int i = 0; i < 4; i++) {
    double a = xi * nxi[i], b = eta * neta[i];
    N[i] = 0.25 * (1.0 + a) * (1.0 + b) * (a + b - 1.0);
    dN[i][0] = 0.25 * nxi[i] * (1.0 + b) * (2.0 * a + b);
    dN[i][1] = 0.25 * neta[i] * (1.0 + a) * (a + 2.0 * b);
  }
  for (int i = 4; i < 8; i++) {
    if (nxi[i] == 0.0) {
      double b = eta * neta[i];
      N[i] = 0.5 * (1.0 - xi * xi) * (1.0 + b);
      dN[i][0] = -xi * (1.0 + b);
      dN[i][1] = 0.5 * (1.0 - xi * xi) * neta[i];
    } else {
      double a = xi * nxi[i];
      N[i] = 0.5 * (1.0 + a) * (1.0 - eta * eta);
      dN[i][0] = 0.5 * nxi[i] * (1.0 - eta * eta);
      dN[i][1] = -eta * (1.0 + a);
    }
  }
}

/* An S8R's area: |x,xi x x,eta| over the 3 x 3 Gauss points (exact for a flat element with
 * midside nodes at the middles, close for a curved one). */
static double s8_area(const gdr_model *model, const int *v)
{
  static const double gx[3] = {-0.77459666924148337704, 0.0, 0.77459666924148337704};
  static const double gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  double a = 0.0;
  for (int p = 0; p < 3; p++) {
    for (int q = 0; q < 3; q++) {
      double N[8], dN[8][2], t1[3] = {0.0, 0.0, 0.0}, t2[3] = {0.0, 0.0, 0.0}, n[3];
      gdr_serendipity8(gx[p], gx[q], N, dN);
      for (int i = 0; i < 8; i++) {
        for (int k = 0; k < 3; k++) {
          t1[k] += dN[i][0] * model->nodes[v[i]].x[k];
          t2[k] += dN[i][1] * model->nodes[v[i]].x[k];
        }
      }
      gdr_cross3(t1, t2, n);
      a += gw[p] * gw[q] * gdr_norm3(n);
    }
  }
  return a;
}

double gdr_model_elem_area(const gdr_model *model, int e)
{
  const int *v = model->elems[e].node;
  if (model->elems[e].type == GDR_ELEM_S8R) {
    return s8_area(model, v);
  }
  const int s3 = model->elems[e].type == GDR_ELEM_S3; /* (x1 - x0) x (x2 - x0) */
  double d1[3], d2[3], n[3];
  gdr_sub3(model->nodes[v[s3 ? 1 : 2]].x, model->nodes[v[0]].x, d1);
  gdr_sub3(model->nodes[v[s3 ? 2 : 3]].x, model->nodes[v[s3 ? 0 : 1]].x, d2);
  gdr_cross3(d1, d2, n);
  return 0.5 * gdr_norm3(n);
}

double gdr_model_elem_nsm(const gdr_model *model, int e)
{
  return model->elem_nsm ? model->elem_nsm[e] : 0.0;
}

const char *gdr_model_elem_where(const gdr_model *model, int e, char *buf, size_t len)
{
  if (!buf || len == 0) {
    return "";
  }
  if (e < 0 || e >= model->nelems) {
    snprintf(buf, len, "element #%d (no such element)", e);
    return buf;
  }
  const gdr_element *el = &model->elems[e];
  if (el->src_file >= 0 && el->src_file < model->nfiles && el->src_line > 0) {
    snprintf(buf, len, "%s:%d", model->files[el->src_file], el->src_line);
  } else {
    snprintf(buf, len, "element %d", el->id);
  }
  return buf;
}

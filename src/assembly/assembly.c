/* assembly.c — global shell matrices: the node-block sparsity pattern of the mesh (each pair of
 * nodes sharing an element couples 6 x 6 DOFs), direct scatter of element matrices into it,
 * over all DOFs or straight onto the free equations, and restriction of a full matrix to the
 * free equations (the CSparse compress-and-sum idea, with the pattern known beforehand so no
 * triplets are sorted). */
#include "girder/assembly.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "girder/error.h"
#include "girder/beam3d.h"
#include "girder/point.h"

void gdr_assembly_elem_props(const gdr_model *model, int e, gdr_shell_props *p)
{
  const gdr_section *s = &model->sections[model->elems[e].section];
  const gdr_material *mat = &model->materials[s->material];
  p->E = mat->E;
  p->nu = mat->nu;
  p->t = s->thickness;
  /* a non-structural mass per area smeared through the thickness: rho t + m_ns */
  p->rho = mat->rho + gdr_model_elem_nsm(model, e) / s->thickness;
  p->drill = model->controls.drill;
  p->hourglass = model->controls.hourglass;
  p->offset = s->offset;
  p->straight = model->elems[e].type == GDR_ELEM_S3 ? model->elems[e].straight : 0u;
}

void gdr_assembly_elem_coords(const gdr_model *model, int e, double X[][3])
{
  int nn = gdr_elem_nnodes(model->elems[e].type);
  for (int k = 0; k < nn; k++) {
    const gdr_node *n = &model->nodes[model->elems[e].node[k]];
    X[k][0] = n->x[0];
    X[k][1] = n->x[1];
    X[k][2] = n->x[2];
  }
  if (nn == 3) { /* an S3: the unused row repeats node 1 (no offset of its own) */
    memcpy(X[3], X[0], sizeof X[3]);
  }
  /* X has at least 4 rows (every caller's array holds GDR_ELEM_MAXNODES) */
}

static int cmp_int(const void *a, const void *b)
{
  int x = *(const int *)a, y = *(const int *)b;
  return (x > y) - (x < y);
}

/* The nodes of element k of the combined list: the shells, then the discrete elements. */
static int elem_nodes(const gdr_model *model, int k, int v[GDR_ELEM_MAXNODES])
{
  if (k < model->nelems) {
    int nn = gdr_elem_nnodes(model->elems[k].type);
    memcpy(v, model->elems[k].node, sizeof(int) * (size_t)nn);
    return nn;
  }
  const gdr_discrete *d = &model->discrete[k - model->nelems];
  v[0] = d->node[0];
  v[1] = d->node[1];
  return d->node[1] >= 0 ? 2 : 1;
}

/* For every node j: the sorted nodes i <= j sharing an element with it (j included when j is
 * in an element). adj_ptr has nnodes + 1 entries. */
static int upper_adjacency(const gdr_model *model, int **adj_ptr_out, int **adj_out)
{
  int nn = model->nnodes, ne = model->nelems + model->ndiscrete;
  int *cnt = calloc((size_t)nn + 1, sizeof(int));
  GDR_CHECK(cnt, GDR_ERR_NOMEM, "out of memory for the mesh graph");
  for (int e = 0; e < ne; e++) {
    int v[GDR_ELEM_MAXNODES], nen = elem_nodes(model, e, v);
    for (int a = 0; a < nen; a++) {
      for (int b = 0; b < nen; b++) {
        if (v[a] <= v[b]) {
          cnt[v[b] + 1]++;
        }
      }
    }
  }
  for (int j = 0; j < nn; j++) {
    cnt[j + 1] += cnt[j];
  }
  int *adj = malloc(sizeof(int) * ((size_t)cnt[nn] + 1));
  int *fill = malloc(sizeof(int) * ((size_t)nn + 1));
  if (!adj || !fill) {
    free(cnt);
    free(adj);
    free(fill);
    GDR_CHECK(0, GDR_ERR_NOMEM, "out of memory for the mesh graph");
  }
  memcpy(fill, cnt, sizeof(int) * (size_t)nn);
  for (int e = 0; e < ne; e++) {
    int v[GDR_ELEM_MAXNODES], nen = elem_nodes(model, e, v);
    for (int a = 0; a < nen; a++) {
      for (int b = 0; b < nen; b++) {
        if (v[a] <= v[b]) {
          adj[fill[v[b]]++] = v[a];
        }
      }
    }
  }
  /* sort and remove duplicates in place, compacting */
  int w = 0;
  int start = 0;
  for (int j = 0; j < nn; j++) {
    int end = cnt[j + 1];
    qsort(adj + start, (size_t)(end - start), sizeof(int), cmp_int);
    int first = w;
    for (int k = start; k < end; k++) {
      if (w == first || adj[w - 1] != adj[k]) {
        adj[w++] = adj[k];
      }
    }
    start = end;
    cnt[j] = first;
  }
  cnt[nn] = w;
  free(fill);
  *adj_ptr_out = cnt;
  *adj_out = adj;
  return 0;
}

/* Where each node's DOFs sit in an assembled matrix: first[i] is the index of node i's first
 * kept DOF, bit d of mask[i] says whether DOF d is kept. Kept DOFs of a node have consecutive
 * indices, in increasing DOF order, and indices increase with the node: all 6 n DOFs (first =
 * 6 i), or the free equations of a DOF map (numbered node by node, dofmap.c). */
typedef struct layout {
  int *first;
  unsigned char *mask;
} layout;

static void layout_free(layout *L)
{
  free(L->first);
  free(L->mask);
  L->first = NULL;
  L->mask = NULL;
}

static int layout_create(const gdr_model *model, const gdr_dofmap *map, layout *L)
{
  int nn = model->nnodes;
  L->first = malloc(sizeof(int) * ((size_t)nn + 1));
  L->mask = malloc((size_t)nn + 1);
  if (!L->first || !L->mask) {
    layout_free(L);
    GDR_CHECK(0, GDR_ERR_NOMEM, "out of memory for the DOF layout");
  }
  if (map) {
    GDR_CHECK(map->nnodes == nn, GDR_ERR_ARG, "DOF map of %d nodes for a model of %d nodes",
              map->nnodes, nn);
  }
  for (int i = 0; i < nn; i++) {
    if (!map) {
      L->first[i] = 6 * i;
      L->mask[i] = 0x3f;
      continue;
    }
    L->first[i] = -1;
    L->mask[i] = 0;
    for (int d = 0; d < 6; d++) {
      int q = map->eq[6 * i + d];
      if (q >= 0) {
        if (L->first[i] < 0) {
          L->first[i] = q;
        }
        L->mask[i] |= (unsigned char)(1u << d);
      }
    }
  }
  return 0;
}

static int popcount6(unsigned m)
{
  int c = 0;
  for (int d = 0; d < 6; d++) {
    c += (int)((m >> d) & 1u);
  }
  return c;
}

/* The node-block pattern on layout L, order n: column (j, b) holds the kept DOFs of every node
 * i < j sharing an element with j, then node j's own kept DOFs a <= b. */
static int pattern_on(const gdr_model *model, const layout *L, int n, gdr_csc **out)
{
  *out = NULL;
  int *aptr = NULL, *adj = NULL;
  GDR_CALL(upper_adjacency(model, &aptr, &adj));
  int nn = model->nnodes;
  size_t nnz = 0;
  for (int j = 0; j < nn; j++) {
    int cj = popcount6(L->mask[j]);
    size_t off = 0; /* kept DOFs of the coupled nodes i < j */
    int self = 0;
    for (int k = aptr[j]; k < aptr[j + 1]; k++) {
      int i = adj[k];
      if (i < j) {
        off += (size_t)popcount6(L->mask[i]);
      } else {
        self = 1;
      }
    }
    nnz += (size_t)cj * off + (self ? (size_t)cj * (size_t)(cj + 1) / 2 : 0);
  }
  gdr_csc *A = NULL;
  int rc = gdr_csc_create(n, nnz, &A);
  if (rc < 0) {
    free(aptr);
    free(adj);
    return rc;
  }
  size_t p = 0;
  int col = 0;
  for (int j = 0; j < nn; j++) {
    unsigned mj = L->mask[j];
    for (int b = 0; b < 6; b++) {
      if (!((mj >> b) & 1u)) {
        continue;
      }
      A->colptr[col++] = (int)p;
      for (int k = aptr[j]; k < aptr[j + 1]; k++) {
        int i = adj[k];
        unsigned mi = L->mask[i];
        int rows = (i == j) ? b + 1 : 6;
        int r = L->first[i];
        for (int a = 0; a < rows; a++) {
          if ((mi >> a) & 1u) {
            A->rowidx[p] = r++;
            A->val[p] = 0.0;
            p++;
          }
        }
      }
    }
  }
  A->colptr[n] = (int)p;
  A->symmetric_upper = 1;
  free(aptr);
  free(adj);
  if (col != n || p != nnz) {
    gdr_csc_destroy(&A);
    GDR_CHECK(0, GDR_ERR_ARG, "DOF layout gives %d columns and %zu entries, expected %d and %zu",
              col, p, n, nnz);
  }
  *out = A;
  return 0;
}

int gdr_assembly_pattern(const gdr_model *model, gdr_csc **out)
{
  *out = NULL;
  layout L = {NULL, NULL};
  GDR_CALL(layout_create(model, NULL, &L));
  int rc = pattern_on(model, &L, 6 * model->nnodes, out);
  layout_free(&L);
  return rc;
}

int gdr_assembly_pattern_eq(const gdr_model *model, const gdr_dofmap *map, gdr_csc **out)
{
  *out = NULL;
  GDR_CHECK(map, GDR_ERR_ARG, "NULL DOF map");
  layout L = {NULL, NULL};
  GDR_CALL(layout_create(model, map, &L));
  int rc = pattern_on(model, &L, map->neq, out);
  layout_free(&L);
  return rc;
}

/* Position of node block row i within the column group of node j, by bisection on the rows of
 * node j's first column (rows ascending; every column of j has the same blocks i < j, and the
 * diagonal block comes last). */
static int block_offset(const gdr_csc *A, const layout *L, int i, int j)
{
  int c = L->first[j];
  int lo = A->colptr[c], hi = A->colptr[c + 1] - 1;
  int target = L->first[i];
  while (lo <= hi) {
    int mid = (lo + hi) / 2;
    int r = A->rowidx[mid];
    if (r < target) {
      lo = mid + 1;
    } else if (r > target) {
      hi = mid - 1;
    } else {
      return mid - A->colptr[c];
    }
  }
  return -1;
}

/* Adds the element matrix Ke (6 nen square, node-major) of the element on node[] to A. Each
 * stored entry receives its element contributions in element order whatever the layout, so a
 * matrix assembled on the free equations equals the free block of the full one bit for bit. */
static void scatter(gdr_csc *A, const layout *L, const int *node, int nen, const double *Ke)
{
  const int ld = 6 * nen;
  for (int a = 0; a < nen; a++) {
    for (int b = 0; b < nen; b++) {
      int i = node[a], j = node[b];
      unsigned mi = L->mask[i], mj = L->mask[j];
      if (i > j || !mi || !mj) {
        continue;
      }
      int off = block_offset(A, L, i, j);
      int c = L->first[j];
      for (int cb = 0; cb < 6; cb++) {
        if (!((mj >> cb) & 1u)) {
          continue;
        }
        double *col = A->val + A->colptr[c++] + off;
        int rows = (i == j) ? cb + 1 : 6;
        const double *ke = Ke + (6 * b + cb);
        if (mi == 0x3f) {
          for (int ra = 0; ra < rows; ra++) {
            col[ra] += ke[(6 * a + ra) * ld];
          }
        } else {
          int k = 0;
          for (int ra = 0; ra < rows; ra++) {
            if ((mi >> ra) & 1u) {
              col[k++] += ke[(6 * a + ra) * ld];
            }
          }
        }
      }
    }
  }
}

static int element_failed(const gdr_model *model, int e, int rc)
{
  char where[600];
  gdr_model_elem_where(model, e, where, sizeof where);
  return gdr_error_push(rc, __func__, __FILE__, __LINE__, "element %d (%s)", model->elems[e].id,
                        where);
}

/* M r_d of the element for the unit translations r_d (d = x, y, z), added to mr (3 x ld,
 * d-major) at the rows L keeps, and r_d' Me r_d added to total[d]. r_d is 1 on DOF d of every
 * node of the element (all active, prescribed or not), as a rigid ground motion moves the
 * supports too. Each (row, column) pair reads the triangle of Me that scatter stores, so the
 * products are those of the assembled matrix up to the order of the additions. */
static void translation_products(const layout *L, const int *node, int nen, const double *Me,
                                 double *mr, int ld, double total[3])
{
  const int ne = 6 * nen;
  for (int a = 0; a < nen; a++) {
    int i = node[a];
    unsigned mi = L->mask[i];
    int r = L->first[i];
    for (int ra = 0; ra < 6; ra++) {
      int kept = (int)((mi >> ra) & 1u);
      int k = 6 * a + ra;
      for (int d = 0; d < 3; d++) {
        double s = 0.0;
        for (int b = 0; b < nen; b++) {
          int j = node[b], l = 6 * b + d;
          int upper = i < j || (i == j && ra <= d);
          s += upper ? Me[(size_t)k * (size_t)ne + (size_t)l]
                     : Me[(size_t)l * (size_t)ne + (size_t)k];
        }
        if (kept) {
          mr[(size_t)d * (size_t)ld + (size_t)r] += s;
        }
        if (ra == d) {
          total[d] += s;
        }
      }
      r += kept;
    }
  }
}

/* Element matrices shared between translated copies. A mesh swept along an axis repeats its
 * elements shifted (box40: 200 slices of the same 24 elements around the section), and an
 * element matrix depends on the node positions relative to each other only. An element whose
 * offsets X_k - X_0 (k = 1..3) match an earlier element of the same type and section to
 * GDR_ASM_COPY_ULPS units in the last place of the model's largest coordinate reuses its
 * matrix: the offsets of two such copies differ by the rounding of their coordinates, and the
 * kernels themselves round differently at every position (they work with X - centroid), so
 * the reused matrix is the copy's own up to rounding. The cache is a hash table on the offsets
 * quantised to GDR_ASM_COPY_CELL tolerances, probed over a few slots; a copy whose offsets fall
 * on both sides of a cell boundary is computed, not matched. box40 computes 24 of its 4,800
 * element stiffnesses (45 -> 2 ms) and masses (11 -> 3.5 ms); its frequencies are unchanged to
 * the 9 printed digits, its mode shapes change by 1e-10 of their largest value (Lanczos
 * tolerance 1e-10: a rounding change of K moves what is not converged). */
#define GDR_ASM_COPY_SLOTS 512 /* power of two */
#define GDR_ASM_COPY_PROBE 4
#define GDR_ASM_COPY_ULPS 64.0
#define GDR_ASM_COPY_CELL 4096.0
/* the node offsets X_k - X_0 (3 (GDR_ELEM_MAXNODES - 1): 9 used by a 4-node element, 21 by an
 * S8R, whose midside nodes place its curved edges) and the element's non-structural mass */
#define CACHE_NOFF (3 * (GDR_ELEM_MAXNODES - 1))
#define CACHE_KEY (CACHE_NOFF + 1)

typedef struct elem_cache {
  double tol, cell;
  size_t nk;   /* entries of a slot's matrix: the largest element's (24^2, 48^2 with S8R) */
  int *tag;    /* per slot: 1 + type + 2 section (S4R, S4), -(1 + straight + 8 section) (S3:
                  its straight edges change its matrix), -(1 + 8 (nsections + section)) (S8R),
                  0 = empty */
  int *pos;    /* per slot: its matrix in mat */
  double *off; /* per slot: the offsets and the non-structural mass */
  /* Matrices in the order the slots are first taken, so that only as many pages are touched
   * as there are distinct elements (box40: 24, 110 kB of 2.4 MB), on 4 kB pages. */
  double *mat;
  int used;
} elem_cache;

static void cache_free(elem_cache *c)
{
  free(c->tag);
  free(c->pos);
  free(c->off);
  free(c->mat);
  memset(c, 0, sizeof *c);
}

static int cache_create(const gdr_model *model, elem_cache *c)
{
  memset(c, 0, sizeof *c);
  double ext = 0.0;
  for (int i = 0; i < model->nnodes; i++) {
    for (int k = 0; k < 3; k++) {
      ext = fmax(ext, fabs(model->nodes[i].x[k]));
    }
  }
  c->tol = GDR_ASM_COPY_ULPS * DBL_EPSILON * (ext > 0.0 ? ext : 1.0);
  c->cell = GDR_ASM_COPY_CELL * c->tol;
  size_t ns = GDR_ASM_COPY_SLOTS, nk = GDR_SHELL_NDOF * GDR_SHELL_NDOF;
  for (int e = 0; e < model->nelems; e++) {
    if (model->elems[e].type == GDR_ELEM_S8R) {
      nk = GDR_SHELL_MAXDOF * GDR_SHELL_MAXDOF;
    }
  }
  c->nk = nk;
  c->tag = calloc(ns, sizeof *c->tag);
  c->pos = malloc(ns * sizeof *c->pos);
  c->off = malloc(ns * CACHE_KEY * sizeof *c->off);
  c->mat = malloc(ns * nk * sizeof *c->mat);
  if (!c->tag || !c->pos || !c->off || !c->mat) {
    cache_free(c);
    GDR_CHECK(0, GDR_ERR_NOMEM, "out of memory for the element matrix cache");
  }
  return 0;
}

/* The matrix of element e when a translated copy is cached ([out] *hit = 1), else the slot to
 * compute it into (*hit = 0; its tag and offsets already set). */
static double *cache_find(elem_cache *c, const gdr_model *model, int e, const double X[][3],
                          int *hit)
{
  double off[CACHE_KEY] = {0};
  const gdr_element *el = &model->elems[e];
  /* S4R / S4 tags as they always were (the slots, so which copies match, stay the same); an
   * S3's straight edges (gdr_element.straight) change its stiffness: part of its tag */
  int tag = el->type == GDR_ELEM_S3    ? -(1 + el->straight + 8 * el->section)
            : el->type == GDR_ELEM_S8R ? -(1 + 8 * (model->nsections + el->section))
                                       : 1 + el->type + 2 * el->section;
  const int nv = el->type == GDR_ELEM_S8R ? 7 : 3; /* the offsets of nodes 2 ... */
  off[CACHE_NOFF] = gdr_model_elem_nsm(model, e); /* matched exactly: it scales the mass */
  uint64_t h = (uint64_t)tag * 0x9E3779B97F4A7C15ULL;
  for (int k = 0; k < nv; k++) {
    for (int d = 0; d < 3; d++) {
      off[3 * k + d] = X[k + 1][d] - X[0][d];
      int64_t q = (int64_t)floor(off[3 * k + d] / c->cell);
      h ^= (uint64_t)q + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2);
    }
  }
  h ^= h >> 29;
  h *= 0xBF58476D1CE4E5B9ULL;
  h ^= h >> 32;
  size_t mask = GDR_ASM_COPY_SLOTS - 1, nk = c->nk;
  size_t s0 = (size_t)h & mask, empty = SIZE_MAX;
  for (size_t t = 0; t < GDR_ASM_COPY_PROBE; t++) {
    size_t s = (s0 + t) & mask;
    if (c->tag[s] == 0) {
      if (empty == SIZE_MAX) {
        empty = s;
      }
      continue;
    }
    if (c->tag[s] != tag) {
      continue;
    }
    const double *o = c->off + CACHE_KEY * s;
    int same = o[CACHE_NOFF] == off[CACHE_NOFF];
    for (int k = 0; k < 3 * nv && same; k++) {
      same = fabs(o[k] - off[k]) <= c->tol;
    }
    if (same) {
      *hit = 1;
      return c->mat + (size_t)c->pos[s] * nk;
    }
  }
  size_t s = empty != SIZE_MAX ? empty : (s0 + (size_t)e % GDR_ASM_COPY_PROBE) & mask;
  if (c->tag[s] == 0) {
    c->pos[s] = c->used++; /* at most one matrix per slot */
  }
  c->tag[s] = tag;
  memcpy(c->off + CACHE_KEY * s, off, sizeof off);
  *hit = 0;
  return c->mat + (size_t)c->pos[s] * nk;
}

/* The B31 properties of a *BEAM SECTION: the section from its dimensions and the material's
 * Poisson ratio (Cowper's shear factors), E, G = E / 2 (1 + nu), rho, n1; no eccentricity. Of a
 * *BEAM GENERAL SECTION: its properties, E, G and density, its shear factors. */
static int beam_props(const gdr_model *model, const gdr_discrete_prop *p, gdr_beam3d_props *b)
{
  const double *v = p->value;
  memset(b, 0, sizeof *b);
  memcpy(b->n1, p->n1, sizeof b->n1);
  if (p->section == 4) { /* *BEAM GENERAL SECTION: its own E, G, density, shear stiffness */
    b->E = p->E;
    b->G = p->G;
    b->rho = p->rho;
    GDR_CALL(gdr_beam3d_section_general(v[0], v[1], v[2], v[3], v[4], p->k1, p->k2, &b->sec));
    b->sec.c1 = v[5] + p->off[0]; /* *CENTROID from the origin, the origin off the nodes */
    b->sec.c2 = v[6] + p->off[1];
    return 0;
  }
  const gdr_material *mt = &model->materials[p->material];
  b->E = mt->E;
  b->G = mt->E / (2.0 * (1.0 + mt->nu));
  b->rho = mt->has_density ? mt->rho : 0.0;
  int rc;
  switch (p->section) {
  case 0:
    rc = gdr_beam3d_section_rect(v[0], v[1], mt->nu, &b->sec);
    break;
  case 1:
    rc = gdr_beam3d_section_pipe(v[0], v[1], mt->nu, &b->sec);
    break;
  case 2:
    rc = gdr_beam3d_section_box(v[0], v[1], v + 2, mt->nu, &b->sec);
    break;
  default:
    rc = gdr_beam3d_section_i(v[0], v[1], v[2], v[3], v[4], v[5], v[6], mt->nu, &b->sec);
    break;
  }
  b->sec.c1 += p->off[0]; /* *BEAM SECTION OFFSET: the section's origin off the nodes */
  b->sec.c2 += p->off[1];
  return rc;
}

/* The stiffness (what = 0) or mass (1, lumped or consistent) of discrete element k into K
 * (6 nen square, row-major); *nen = 0 when it has none of that kind (a spring's mass, a mass's
 * stiffness). */
static int discrete_matrix(const gdr_model *model, int k, int what, int lumped, double *K,
                           int *nen)
{
  const gdr_discrete *d = &model->discrete[k];
  const gdr_discrete_prop *p = &model->dprops[d->prop];
  int spring = d->type <= GDR_DISC_SPRINGA;
  *nen = 0;
  if (d->type != GDR_DISC_B31 && spring != (what == 0)) {
    return 0;
  }
  *nen = d->node[1] >= 0 ? 2 : 1;
  if (d->type == GDR_DISC_B31) {
    gdr_beam3d_props b;
    double X[2][3];
    GDR_CALL(beam_props(model, p, &b));
    memcpy(X[0], model->nodes[d->node[0]].x, sizeof X[0]);
    memcpy(X[1], model->nodes[d->node[1]].x, sizeof X[1]);
    return what == 0 ? gdr_beam3d_stiffness((const double(*)[3])X, &b, K)
                     : gdr_beam3d_mass((const double(*)[3])X, &b, lumped, K);
  }
  switch (d->type) {
  case GDR_DISC_SPRING1:
    return gdr_point_spring1(p->dof[0], p->value[0], p->oriented ? p->R : NULL, K);
  case GDR_DISC_SPRING2:
    return gdr_point_spring2(p->dof[0], p->dof[1], p->value[0], p->oriented ? p->R : NULL, K);
  case GDR_DISC_SPRINGA: {
    double X[2][3];
    memcpy(X[0], model->nodes[d->node[0]].x, sizeof X[0]);
    memcpy(X[1], model->nodes[d->node[1]].x, sizeof X[1]);
    return gdr_point_springa((const double(*)[3])X, p->value[0], K);
  }
  case GDR_DISC_MASS:
    return gdr_point_mass(p->value[0], K);
  default:
    return gdr_point_rotary(p->value, p->oriented ? p->R : NULL, K);
  }
}

static int discrete_failed(const gdr_model *model, int k, int rc)
{
  const gdr_discrete *d = &model->discrete[k];
  const char *f = d->src_file >= 0 && d->src_file < model->nfiles ? model->files[d->src_file] : "?";
  return gdr_error_push(rc, __func__, __FILE__, __LINE__, "element %d (%s:%d)", d->id, f,
                        d->src_line);
}

int gdr_assembly_beam_forces(const gdr_model *model, int k, const double *u, double sf[2][6])
{
  const gdr_discrete *d = &model->discrete[k];
  GDR_CHECK(d->type == GDR_DISC_B31, GDR_ERR_ARG, "element %d is not a B31 beam", d->id);
  gdr_beam3d_props b;
  double X[2][3], ue[12];
  int rc = beam_props(model, &model->dprops[d->prop], &b);
  if (rc == 0) {
    for (int a = 0; a < 2; a++) {
      memcpy(X[a], model->nodes[d->node[a]].x, sizeof X[a]);
      memcpy(ue + 6 * a, u + 6 * (size_t)d->node[a], 6 * sizeof(double));
    }
    rc = gdr_beam3d_forces((const double(*)[3])X, &b, ue, sf);
  }
  return rc < 0 ? discrete_failed(model, k, rc) : 0;
}

static int assemble(const gdr_model *model, const layout *L, int what, int lumped, int reuse,
                    gdr_csc *A, double *mr, double total[3])
{
  memset(A->val, 0, sizeof(double) * (size_t)A->colptr[A->n]);
  if (mr) {
    memset(mr, 0, sizeof(double) * 3 * (size_t)A->n);
    total[0] = total[1] = total[2] = 0.0;
  }
  elem_cache cache;
  memset(&cache, 0, sizeof cache);
  if (reuse) {
    GDR_CALL(cache_create(model, &cache));
  }
  double Kbuf[GDR_SHELL_MAXDOF * GDR_SHELL_MAXDOF];
  for (int e = 0; e < model->nelems; e++) {
    double X[GDR_ELEM_MAXNODES][3];
    gdr_shell_props p;
    gdr_assembly_elem_coords(model, e, X);
    int hit = 0;
    double *Ke = reuse ? cache_find(&cache, model, e, X, &hit) : Kbuf;
    if (!hit) {
      gdr_assembly_elem_props(model, e, &p);
      int rc = what == 0 ? gdr_shell_stiffness(model->elems[e].type, X, &p, Ke)
                         : gdr_shell_mass(model->elems[e].type, X, &p, lumped, Ke);
      if (rc < 0) {
        cache_free(&cache);
        return element_failed(model, e, rc);
      }
    }
    int nen = gdr_elem_nnodes(model->elems[e].type);
    scatter(A, L, model->elems[e].node, nen, Ke);
    if (mr) {
      translation_products(L, model->elems[e].node, nen, Ke, mr, A->n, total);
    }
  }
  cache_free(&cache);
  for (int k = 0; k < model->ndiscrete; k++) {
    int nen = 0;
    int rc = discrete_matrix(model, k, what, lumped, Kbuf, &nen);
    if (rc < 0) {
      return discrete_failed(model, k, rc);
    }
    if (nen > 0) {
      scatter(A, L, model->discrete[k].node, nen, Kbuf);
      if (mr) {
        translation_products(L, model->discrete[k].node, nen, Kbuf, mr, A->n, total);
      }
    }
  }
  return 0;
}

/* On all DOFs (map NULL; the static step's matrices, bit for bit as they always were) or on
 * the free equations of map, reusing the matrices of translated copies. */
static int assemble_on(const gdr_model *model, const gdr_dofmap *map, int what, int lumped,
                       gdr_csc *A, double *mr, double total[3])
{
  GDR_CHECK(A, GDR_ERR_ARG, "NULL matrix");
  int n = map ? map->neq : 6 * model->nnodes;
  GDR_CHECK(A->n == n, GDR_ERR_ARG, "matrix of order %d for %d %s", A->n, n,
            map ? "free equations" : "DOFs");
  layout L = {NULL, NULL};
  GDR_CALL(layout_create(model, map, &L));
  int rc = assemble(model, &L, what, lumped, map != NULL, A, mr, total);
  layout_free(&L);
  return rc;
}

int gdr_assembly_stiffness(const gdr_model *model, gdr_csc *A)
{
  return assemble_on(model, NULL, 0, 0, A, NULL, NULL);
}

int gdr_assembly_mass(const gdr_model *model, int lumped, gdr_csc *A)
{
  return assemble_on(model, NULL, 1, lumped, A, NULL, NULL);
}

int gdr_assembly_stiffness_eq(const gdr_model *model, const gdr_dofmap *map, gdr_csc *A)
{
  GDR_CHECK(map, GDR_ERR_ARG, "NULL DOF map");
  return assemble_on(model, map, 0, 0, A, NULL, NULL);
}

int gdr_assembly_mass_eq(const gdr_model *model, const gdr_dofmap *map, int lumped, gdr_csc *A,
                         double *mr, double total[3])
{
  GDR_CHECK(map, GDR_ERR_ARG, "NULL DOF map");
  GDR_CHECK(!mr || total, GDR_ERR_ARG, "translation products without total masses");
  return assemble_on(model, map, 1, lumped, A, mr, total);
}

int gdr_assembly_restrict(const gdr_csc *A, const gdr_dofmap *map, gdr_csc **out)
{
  *out = NULL;
  size_t nnz = 0;
  for (int c = 0; c < A->n; c++) {
    if (map->eq[c] < 0) {
      continue;
    }
    for (int p = A->colptr[c]; p < A->colptr[c + 1]; p++) {
      nnz += map->eq[A->rowidx[p]] >= 0;
    }
  }
  gdr_csc *R = NULL;
  GDR_CALL(gdr_csc_create(map->neq, nnz, &R));
  size_t q = 0;
  for (int k = 0; k < map->neq; k++) {
    int c = map->eq_dof[k];
    R->colptr[k] = (int)q;
    for (int p = A->colptr[c]; p < A->colptr[c + 1]; p++) {
      int r = map->eq[A->rowidx[p]];
      if (r >= 0) {
        R->rowidx[q] = r;
        R->val[q] = A->val[p];
        q++;
      }
    }
  }
  R->colptr[map->neq] = (int)q;
  R->symmetric_upper = 1;
  *out = R;
  return 0;
}

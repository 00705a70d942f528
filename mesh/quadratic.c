/* quadratic.c — 4-node quads made S8R by midside nodes on their edges (quadratic.h). */
#include "girder/quadratic.h"

#include <stdlib.h>
#include <string.h>

#include "girder/error.h"

typedef struct edge {
  int a, b; /* node indices, a < b */
  int k;    /* 4 e + j: edge j of element e (its first occurrence after sorting by k) */
} edge;

static int by_nodes(const void *pa, const void *pb)
{
  const edge *p = pa, *q = pb;
  if (p->a != q->a) {
    return p->a < q->a ? -1 : 1;
  }
  if (p->b != q->b) {
    return p->b < q->b ? -1 : 1;
  }
  return (p->k > q->k) - (p->k < q->k);
}

static int cmp_int(const void *pa, const void *pb)
{
  int x = *(const int *)pa, y = *(const int *)pb;
  return (x > y) - (x < y);
}

/* The edges of the range sorted by their nodes (each edge once per element that has it). */
static edge *collect_edges(const gdr_model *m, int e0, size_t *n)
{
  const size_t ne = (size_t)(m->nelems - e0);
  edge *ed = malloc((4 * ne + 1) * sizeof *ed);
  if (!ed) {
    return NULL;
  }
  for (size_t e = 0; e < ne; e++) {
    const int *v = m->elems[(size_t)e0 + e].node;
    for (int j = 0; j < 4; j++) {
      int a = v[j], b = v[(j + 1) % 4];
      ed[4 * e + (size_t)j] = (edge){a < b ? a : b, a < b ? b : a, (int)(4 * e) + j};
    }
  }
  qsort(ed, 4 * ne, sizeof *ed, by_nodes);
  *n = 4 * ne;
  return ed;
}

/* mid[k] (4 per element of the range): the midside node of edge k, numbered in the order of
 * first occurrence; returns the number of distinct edges. */
static int number_midsides(const edge *ed, size_t n, int *mid, int *first_k)
{
  int nm = 0;
  for (size_t i = 0; i < n;) {
    size_t j = i;
    while (j < n && ed[j].a == ed[i].a && ed[j].b == ed[i].b) {
      j++;
    }
    first_k[nm] = ed[i].k; /* the smallest k of the group: sorted by k within it */
    for (size_t q = i; q < j; q++) {
      mid[ed[q].k] = nm;
    }
    nm++;
    i = j;
  }
  return nm;
}

/* Set s extended by the midside nodes of the edges with both ends in it (member: scratch of
 * nnodes flags, left clear). */
static int extend_set(gdr_set *s, const edge *ed, size_t n, const int *mid, int nn0,
                      unsigned char *member)
{
  for (int i = 0; i < s->n; i++) {
    member[s->item[i]] = 1;
  }
  int add = 0;
  for (size_t i = 0; i < n; i++) {
    add += member[ed[i].a] && member[ed[i].b] && (i == 0 || ed[i].a != ed[i - 1].a ||
                                                  ed[i].b != ed[i - 1].b);
  }
  int rc = 0;
  if (add > 0) {
    int *item = realloc(s->item, sizeof(int) * (size_t)(s->n + add));
    if (!item) {
      rc = GDR_ERR_NOMEM;
    } else {
      s->item = item;
      for (size_t i = 0; i < n; i++) {
        int fresh = i == 0 || ed[i].a != ed[i - 1].a || ed[i].b != ed[i - 1].b;
        if (fresh && member[ed[i].a] && member[ed[i].b]) {
          s->item[s->n++] = nn0 + mid[ed[i].k];
        }
      }
      qsort(s->item, (size_t)s->n, sizeof(int), cmp_int);
    }
  }
  for (int i = 0; i < s->n; i++) {
    if (s->item[i] < nn0) {
      member[s->item[i]] = 0;
    }
  }
  GDR_CHECK(rc == 0, rc, "out of memory extending node set %s", s->name);
  return 0;
}

/* The new nodes at the middles of their edges, ids after id0. */
static void place_midsides(gdr_model *m, int e0, int nn0, int nm, const int *first_k, int id0)
{
  for (int q = 0; q < nm; q++) {
    const int *v = m->elems[e0 + first_k[q] / 4].node, j = first_k[q] % 4;
    const double *xa = m->nodes[v[j]].x, *xb = m->nodes[v[(j + 1) % 4]].x;
    gdr_node *nd = &m->nodes[nn0 + q];
    nd->id = id0 + 1 + q;
    for (int d = 0; d < 3; d++) {
      nd->x[d] = 0.5 * (xa[d] + xb[d]);
    }
  }
}

int gdr_mesh_quadratic(gdr_model *m, int e0, int ns0)
{
  for (int e = e0; e < m->nelems; e++) {
    GDR_CHECK(gdr_elem_nnodes(m->elems[e].type) == 4 || m->elems[e].type == GDR_ELEM_S8R,
              GDR_ERR_ARG, "element %d: only a quad can be made quadratic", m->elems[e].id);
  }
  size_t n = 0;
  edge *ed = collect_edges(m, e0, &n);
  int *mid = malloc((n + 1) * sizeof *mid), *first_k = malloc((n + 1) * sizeof *first_k);
  unsigned char *member = calloc((size_t)m->nnodes + 1, 1);
  gdr_node *nodes = NULL;
  int rc = 0;
  GDR_CHECK_GOTO(rc, done, ed && mid && first_k && member, GDR_ERR_NOMEM,
                 "out of memory making %d elements quadratic", m->nelems - e0);
  const int nm = number_midsides(ed, n, mid, first_k), nn0 = m->nnodes;
  nodes = realloc(m->nodes, sizeof *nodes * ((size_t)nn0 + (size_t)nm));
  GDR_CHECK_GOTO(rc, done, nodes, GDR_ERR_NOMEM, "out of memory for %d midside nodes", nm);
  m->nodes = nodes;
  for (int s = ns0; s < m->nnsets; s++) { /* before the model changes: it may fail */
    GDR_CALL_GOTO(rc, done, extend_set(&m->nsets[s], ed, n, mid, nn0, member));
  }
  int id0 = 0;
  for (int i = 0; i < nn0; i++) {
    id0 = m->nodes[i].id > id0 ? m->nodes[i].id : id0;
  }
  place_midsides(m, e0, nn0, nm, first_k, id0);
  m->nnodes = nn0 + nm;
  for (int e = e0; e < m->nelems; e++) {
    gdr_element *el = &m->elems[e];
    el->type = GDR_ELEM_S8R;
    for (int j = 0; j < 4; j++) {
      el->node[4 + j] = nn0 + mid[4 * (e - e0) + j];
    }
  }
  rc = gdr_model_build_index(m);
done:
  free(ed);
  free(mid);
  free(first_k);
  free(member);
  return rc;
}

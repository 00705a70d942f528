/* deckgeom.h — where a point of the plan lies on the deck (internal to the passage module): the
 * loaded shell elements seen from above, bucketed on a grid of the plan, with the element under
 * a point, its shape functions there and the clipping of a plan segment to an element.
 *
 * Vehicles stand on the top of the deck: at a plan point the element that carries them is the
 * highest loaded element there (the top slab over a box girder's bottom flange). Shape functions
 * follow the element's node order, N_k = (1 + xi xi_k)(1 + eta eta_k) / 4 with nodes at
 * (xi, eta) = (-1, -1), (1, -1), (1, 1), (-1, 1) (an S8R: its serendipity functions, corners
 * then midside nodes), found by Newton's method on the plan map; a triangle's are its area
 * coordinates. The plan outline of an element is the polygon of its corners: a loaded S8R must
 * have its midside nodes on its edges' chords in plan. */
#ifndef GIRDER_PASSAGE_DECKGEOM_H
#define GIRDER_PASSAGE_DECKGEOM_H

#include "girder/model.h"

typedef struct psg_deckgeom {
  const gdr_model *m; /* borrowed */
  int ne;             /* loaded elements [-] */
  const int *elem;    /* their indices [-]; borrowed */
  double x0, y0;      /* lower left corner of the grid [m] */
  double cell;        /* cell size [m] */
  int gx, gy;         /* cells [-] */
  int *cstart;        /* gx gy + 1: bucket starts [-]; owned */
  int *citem;         /* positions in elem of the elements whose plan box meets the cell; owned */
  double ztol;        /* elements within this of the highest one are at the top level [m] */
  double size;        /* median plan size of an element [m] */
} psg_deckgeom;

/* The grid of the ne elements elem (borrowed, must outlive g). Errors: GDR_ERR_NOMEM;
 * GDR_ERR_ARG for an element of no plan area (a web seen from above) and for an S8R whose
 * midside nodes lie off its edges' chords in plan. */
int psg_deckgeom_create(const gdr_model *m, const int *elem, int ne, psg_deckgeom *g);
void psg_deckgeom_free(psg_deckgeom *g);

/* The element under plan point p (its index in the model), the highest one if several; N: its
 * shape functions at p (gdr_elem_nnodes of them), *z: the deck's level there; *ntop: the elements at that level
 * that contain p (2 on a shared edge, 4 at a shared node). -1 if p is off the deck. */
int psg_deck_at(const psg_deckgeom *g, const double p[2], double N[GDR_ELEM_MAXNODES], double *z,
                int *ntop);

/* The part [*t0, *t1] of the plan segment a + t (b - a), 0 <= t <= 1, inside element e (its plan
 * quadrilateral, convex); 0 if there is one of positive length, -1 if none. */
int psg_deck_clip(const psg_deckgeom *g, int e, const double a[2], const double b[2], double *t0,
                  double *t1);

/* Shape functions N of element e at plan point p: 1 if p lies in it (within rounding), else 0. */
int psg_deck_shape(const psg_deckgeom *g, int e, const double p[2], double N[GDR_ELEM_MAXNODES]);

/* The elements (their positions in g->elem, increasing, each once) whose plan boxes meet the
 * box of the plan segment a b, into list (room for psg_deck_near_cap(g) entries: the bucket
 * entries, duplicates before they are removed); returns their number. */
int psg_deck_near_cap(const psg_deckgeom *g);
int psg_deck_near(const psg_deckgeom *g, const double a[2], const double b[2], int *list);

/* element e's unit normal n (from the cross product of its diagonals; 0 for a degenerate one)
 * and its centroid c [m] */
void psg_elem_normal(const gdr_model *m, int e, double n[3], double c[3]);

/* l->range (l->nlanes set): the nlanes x 2 ranges across the lanes' centre lines, or
 * -width/2 .. width/2 for every lane (range NULL). Errors: a range with lo >= hi. */
struct gdr_laneload;
int psg_laneload_ranges(struct gdr_laneload *l, const double *range);

/* |n_z| of element e's normal (1 for a horizontal element) [-] */
double psg_elem_nz(const gdr_model *m, int e);

/* The parameters t in [0, 1] where the plan segment a + t (b - a) crosses an edge of a loaded
 * element or, in an S8R, a line through two opposite midside nodes, appended to t[*n ...] (at most cap in all; more are dropped and *n counts them). */
void psg_deck_crossings(const psg_deckgeom *g, const double a[2], const double b[2], double *t,
                        int *n, int cap);

#endif

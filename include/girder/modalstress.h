/* modalstress.h — element stresses of many displacement fields at once (mode shapes, static
 * correction fields) through each element's stress operator.
 *
 * gdr_shell_stress is linear in the element DOFs, so each element's top/mid/bottom global
 * stress tensors are B_e u_e with B_e (18 x 24; 18 x 48 for S8R) built once from unit displacements. Rows of
 * a stress field: element block k (18 rows = 3 surfaces x XX YY ZZ XY YZ XZ) belongs to element
 * order[k]; the order sorts elements by centroid x so that a span window is a contiguous row
 * range. Fields are column-major (nrow x nfields), evaluated with one dgemm per element. */
#ifndef GIRDER_MODALSTRESS_H
#define GIRDER_MODALSTRESS_H

#include <stddef.h>

#include "girder/model.h"

#define GDR_MS_ROWS 18 /* rows per element: 3 surfaces x 6 tensor components */

typedef struct gdr_modalstress {
  int nelems; /* [-] */
  int nrow;   /* 18 nelems [-] */
  int ncol;   /* columns of an operator: 24, or 48 in a model with S8R (an element with fewer
                 nodes has zero columns past its own) [-] */
  int *order; /* nelems: element of row block k [-]; owned */
  int *block; /* nelems: row block of element e (inverse of order) [-]; owned */
  double *xc; /* nelems: centroid x of row block k [m]; owned */
  int nlive;  /* rows that are not identically zero [-] */
  int *live;  /* nrow: live row of each row, -1 where every field is exactly zero (ZZ of a
                 horizontal element, its transverse shear at the faces) [-]; owned */
  int *full;  /* nlive: row of each live row, increasing [-]; owned */
  int *eoff;  /* nelems + 1: first live row of row block k [-]; owned */
  double *B;  /* the operators of the live rows: block k is (eoff[k+1] - eoff[k]) x ncol,
                 column-major, at B + ncol eoff[k] [Pa/m, Pa/rad]; owned */
  int *dofs;  /* nelems x ncol global DOFs of row block k [-]; owned */
} gdr_modalstress;

/* Build every element's stress operator. [out] *out owned. Element failures name the element. */
int gdr_modalstress_create(const gdr_model *model, gdr_modalstress **out);
void gdr_modalstress_destroy(gdr_modalstress **ms);

/* Keep live only the rows r with keep[r] (nrow flags): the others become rows that every field
 * leaves at zero (live -1), so that the fields are evaluated on the kept rows alone (a study that
 * needs the stresses of a few components only). The operators are compacted in place. */
int gdr_modalstress_restrict(gdr_modalstress *ms, const unsigned char *keep);

/* S (nrow x nf, leading dimension lds) = stresses of the nf full-DOF fields U (6 nnodes x nf,
 * leading dimension ldu) [Pa]. work: (18 + ncol) nf doubles. */
void gdr_modalstress_apply(const gdr_modalstress *ms, int nf, const double *U, size_t ldu,
                           double *S, size_t lds, double *work);

/* Same for the live rows only: S is nlive x nf (the other rows are zero for every field).
 * work: ncol nf doubles. */
void gdr_modalstress_apply_live(const gdr_modalstress *ms, int nf, const double *U, size_t ldu,
                                double *S, size_t lds, double *work);

/* Same as gdr_modalstress_apply_live with the fields stored row-major (Ut[dof nf + f], nd x nf), so
 * that an element's gather reads contiguous rows instead of nf strided columns. */
void gdr_modalstress_apply_live_rowmajor(const gdr_modalstress *ms, int nf, const double *Ut,
                                         double *S, size_t lds, double *work);

#endif

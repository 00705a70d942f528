/* outsel.h — what a static or frequency step writes, from its output requests (model.h,
 * gdr_outreq): for each destination (the .vtu files, the CSV tables) and key (U, RF, S, SF)
 * whether it is written and on which nodes or elements. The node keys (U, RF) of a destination
 * the step has no node requests for, and the element keys (S, SF) of one it has no element
 * requests for, are written everywhere (girder's defaults). */
#ifndef GIRDER_OUTSEL_H
#define GIRDER_OUTSEL_H

#include "girder/model.h"

typedef struct gdr_outsel {
  /* the step has node (0) / element (1) requests for this destination: only what they ask for
   * is written there; the other half keeps girder's defaults */
  int given[GDR_OUT_NDEST][2];
  int on[GDR_OUT_NDEST][GDR_OUT_NKEYS];
  /* per node (U, RF) or element (S, SF): 1 where a request covers it; NULL: everywhere. Owned. */
  unsigned char *mask[GDR_OUT_NDEST][GDR_OUT_NKEYS];
  /* the section forces of the B31 beams (a static step's beam_forces.csv): beams_on when the
   * step has no element requests (every beam) or one names a set of beams (beam: 1 for the
   * discrete elements of those sets; NULL: every beam). Owned. */
  int beams_on;
  unsigned char *beam;
} gdr_outsel;

/* The selection of step st of model m (every request's set resolved to its members). */
int gdr_outsel_build(const gdr_model *m, const gdr_step *st, gdr_outsel *sel);

/* Everything everywhere (no requests). */
void gdr_outsel_all(gdr_outsel *sel);

void gdr_outsel_free(gdr_outsel *sel);

/* 1 if key k goes to destination d for node / element i (sel NULL: everything). */
static inline int gdr_outsel_at(const gdr_outsel *sel, int d, int k, int i)
{
  return !sel || (sel->on[d][k] && (!sel->mask[d][k] || sel->mask[d][k][i]));
}

/* 1 if the section forces of discrete element i are written (sel NULL: every beam's). */
static inline int gdr_outsel_beam(const gdr_outsel *sel, int i)
{
  return !sel || (sel->beams_on && (!sel->beam || sel->beam[i]));
}

/* 1 if key k goes to destination d anywhere. */
static inline int gdr_outsel_any(const gdr_outsel *sel, int d, int k)
{
  return !sel || sel->on[d][k];
}

#endif

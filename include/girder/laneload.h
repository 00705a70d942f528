/* laneload.h — a wheel/axle force spread over a lane of the deck: a line load across the lane
 * (width b) at a position along it, distributed to the nodes of the loaded deck elements with
 * their shape functions (consistent nodal loads, vertical, downwards).
 *
 * A lane is a path on the deck; along it lie the "samples" at which the unit load is built, and
 * between two samples the load is (1 - s) g_i + s g_{i+1}, s the fraction of the way. Two kinds:
 * - Straight lanes along x at centre y_c (gdr_laneload_create): the loaded elements must be flat
 *   and horizontal with two edges across the span (x = const), as the box girder's top slab and
 *   cantilevers are; their edge lines are the "stations" x_0 < x_1 < ..., shared by every lane,
 *   and a station's load goes to the nodes of its edges (each edge once) — which for rectangles
 *   with edges along x and y is exactly the consistent load of the line load inside the element
 *   (N = L(xi) M(eta)). S3 and S8R decks take paths.
 * - Paths (gdr_laneload_create_paths): any polyline over any deck mesh, skewed, curved or
 *   imported. The samples are where the centre line (and the wheel lines) cross the edges of the
 *   loaded elements (the kinks of the consistent load), the line load runs across the path (along its plan
 *   normal) and is integrated element by element over the parts of it inside each one (3 Gauss
 *   points), on the highest loaded element under each point, so that a vehicle loads the top
 *   slab, not the bottom flange under it. On a straight lane over such a rectangular mesh both
 *   give the same loads. On S8R the centre line's (and wheel lines') crossings of the lines
 *   through opposite midside nodes are samples too, so that the midside nodes of the edges
 *   along the lane are loaded at samples; between samples the S8R's quadratic variation is
 *   interpolated linearly. */
#ifndef GIRDER_LANELOAD_H
#define GIRDER_LANELOAD_H

#include "girder/model.h"

/* A lane's centre line on the deck: a polyline in the order of travel (its first point is where
 * vehicles enter). */
typedef struct gdr_lanepath {
  int n;       /* points, >= 2 [-] */
  double *xyz; /* n x 3 [m]; borrowed by gdr_laneload_create_paths */
} gdr_lanepath;

typedef struct gdr_laneload {
  int nlanes;   /* lanes [-] */
  double width; /* lane width [m] */
  /* The samples of every lane, lane by lane: the fields of the unit loads. Lane l has the
   * fields foff[l] .. foff[l + 1] - 1 at positions pos[] along it, increasing; a vehicle at x
   * on the lane (0 where it enters) stands at position x + org[l]. */
  int nfield;    /* [-] */
  int *foff;     /* nlanes + 1 [-]; owned */
  double *pos;   /* nfield [m]; owned */
  double *org;   /* nlanes: 0 for paths; straight lanes: 0 until the caller sets it [m]; owned */
  double *pt;    /* nfield x 3: the sample's point on the centre line, on the deck [m]; owned */
  double *nrm;   /* nfield x 2: plan unit normal to the left of the travel [-]; owned */
  /* unit load (1 N in total, downwards) of field f: entries ptr[f] .. ptr[f + 1] - 1 of
   * dof / val */
  int *ptr;      /* nfield + 1 [-]; owned */
  int *dof;      /* global DOF 6 node + 2 (uz) [-]; owned */
  double *val;   /* nodal force per newton of line load [N/N]; owned */
  double *total; /* nfield: force the field's load puts on the deck (1 when the lane lies on
                    the loaded elements) [N/N]; owned */
  int nloaded;   /* loaded elements [-] */
  int *loaded;   /* their indices [-]; owned */
  /* straight lanes along x (gdr_laneload_create): every lane's samples are the nst stations,
   * field l nst + i at station i (pos = xs); paths: nst = 0, xs = yc = NULL */
  /* lane l's line load runs across its centre line from range[2l] to range[2l + 1] (to the left
   * of the travel positive; -width/2 .. width/2 unless the creator was given other ranges) */
  double *range; /* nlanes x 2 [m]; owned */
  int nst;      /* stations [-] */
  double *xs;   /* station positions, increasing [m]; owned */
  double *yc;   /* lane centres [m]; owned */
} gdr_laneload;

/* Loaded elements: elset >= 0 takes that element set; elset < 0 takes every element whose
 * normal is vertical (|n_z| > 0.999) and whose centroid lies at the highest level of such
 * elements (the top surface of the deck). Lanes: nlanes centres yc [m], width [m] > 0; range
 * (nlanes x 2, NULL: -width/2 .. width/2 for every lane) where each lane's line load runs across
 * its centre line (lo < hi, to the left positive) [m].
 * Errors (GDR_ERR_ARG) name an element that is not flat and horizontal, has no edges across
 * the span or is an S3 or S8R. [out] *out owned (gdr_laneload_destroy). */
int gdr_laneload_create(const gdr_model *model, int elset, int nlanes, const double *yc,
                        double width, const double *range, gdr_laneload **out);
void gdr_laneload_destroy(gdr_laneload **ll);

/* Lanes along the paths (their polylines borrowed for the call). Loaded elements: elset >= 0
 * takes that element set; elset < 0 takes every element whose normal is within 25 degrees of
 * the vertical (|n_z| > 0.9); at each point the highest of them carries the load. Each lane runs
 * from where its centre line first lies on the loaded elements to where it last does, and with
 * track > 0 (two wheels, track / 2 either side of it) from where a wheel first stands on them to
 * where the last one leaves them (at a skewed end a wheel is on the deck before and after the
 * centre line); its first sample is position 0, where vehicles enter. Samples: where the centre
 * line and, track > 0, the wheel lines cross element edges (and an S8R's midside lines).
 * Errors (GDR_ERR_ARG) name a path whose centre line never lies on them, an element of no plan
 * area and an S8R whose midside nodes lie off its edges' chords in plan. [out] *out owned
 * (gdr_laneload_destroy). */
int gdr_laneload_create_paths(const gdr_model *model, int elset, int nlanes,
                              const gdr_lanepath *paths, double width, const double *range,
                              double track, gdr_laneload **out);

/* Field interval of a vehicle at x on lane l: x + org[l] = (1 - s) pos[f] + s pos[f + 1].
 * Returns 0, or -1 when it lies off the lane's samples (no load on the deck). */
int gdr_laneload_locate_lane(const gdr_laneload *ll, int lane, double x, int *f, double *s);

/* The same, first trying the interval *hint (from 0 within the lane) and the next one, as a
 * vehicle moving along the lane finds its interval; *hint is set to the one found (keep it
 * between calls, start it at 0). The interval and s are gdr_laneload_locate_lane's exactly. */
int gdr_laneload_locate_lane_near(const gdr_laneload *ll, int lane, double x, int *hint, int *f,
                                  double *s);

/* Straight lanes: station interval of position x: i and s with x = (1 - s) xs[i] + s xs[i+1].
 * Returns 0, or -1 when x lies off the loaded length (no load on the deck). */
int gdr_laneload_locate(const gdr_laneload *ll, double x, int *i, double *s);

/* f += F * (load of lane l at x) on the full-DOF vector f (6 nnodes) [N]. F: force [N]. x: for
 * straight lanes the global x, for paths the position on the lane (gdr_laneload_locate_lane). */
void gdr_laneload_add(const gdr_laneload *ll, int lane, double x, double F, double *f);

#endif

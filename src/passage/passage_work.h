/* passage_work.h — what the computation of a *PASSAGE step (passage.c) shares with the histories
 * that follow from its modal coordinates (passage_hist.c: monitors, midspans, DAFs, contact
 * forces): the VBI's capture, the wheels and modes under the axles, the work arrays. */
#ifndef GIRDER_PASSAGE_WORK_H
#define GIRDER_PASSAGE_WORK_H

#include "girder/laneload.h"
#include "girder/modal.h"
#include "girder/modalstress.h"
#include "girder/progress.h"
#include "girder/vbi.h"
#include "passage_corr.h"
#include "passage_internal.h"

/* What the passage keeps of every VBI step (the observer's copy). */
typedef struct capture {
  long cap, n;
  int nc;
  int N;                      /* modes of q (COUPLING=SHELL), 0: not kept */
  double *t, *x, *f, *w, *ws; /* time, contact x and force (n x nc), beam w_mid, static */
  double *q;                  /* n x N modal coordinates of the shell modes the VBI runs on */
} capture;

/* Where an axle at one field's sample stands: its wheels (one on the lane centre line, or two at
 * -/+ TRACK/2 across it), each by the shape functions of the loaded element under it. The
 * deflection the axle sees is the mean of its wheels' -u_z: a planar vehicle puts half of an
 * axle's force on each wheel, so the same mean gives the modal forces and the displacement. */
typedef struct wheel_stencil {
  int nw;            /* wheels of an axle [-] */
  int nt[2];         /* terms of each wheel (0: the wheel stands off the deck) [-] */
  int node[2][GDR_ELEM_MAXNODES]; /* nodes [-] */
  double N[2][GDR_ELEM_MAXNODES]; /* their shape functions at the wheel [-] */
} wheel_stencil;

/* The shell modes' downward vertical displacement under an axle along each lane: at the samples
 * (wheel_stencil), linear between them -- the bilinear shape functions of the loaded element,
 * exact for rectangles with edges along x and y on a straight lane along x. An S8R's serendipity
 * functions are quadratic between its samples (at its edges and at the lines through its
 * opposite midside nodes): linear between them is then second-order accurate in the spacing. */
typedef struct shell_basis {
  int N;
  const gdr_laneload *ll; /* the samples [m] */
  double *tab;            /* nfield x N [-/sqrt(kg)] */
  wheel_stencil *st;      /* nfield: the wheels at each sample */
  int lane[GDR_VBI_MAXCONTACT];
  int hint[GDR_VBI_MAXCONTACT]; /* each contact's last sample interval (the lookups' start) */
  /* residual flexibility (RESIDUAL=YES): T[f nfield + g] = the deflection under an axle at
   * sample f (its wheels' stencil) of correction field g, the unit load at sample g less what the
   * superposed modes carry of it [m/N]; NULL without */
  double *T;
} shell_basis;

/* The modes' downward displacement under contact `contact` at VBI position x (the VBI's
 * gdr_vbi_shape_fn on a shell_basis). */
void psg_shell_shape(void *ctx, int contact, double x, double *phi, double *dphi);

/* The residual flexibility between the contacts at VBI positions x (gdr_vbi_flex_fn on a
 * shell_basis with T): bilinear between the samples of both contacts. */
void psg_shell_flex(void *ctx, int nc, const double *x, const int *on, double *R);

typedef struct work {
  int nthreads; /* worker threads of the correction solves, their stresses and the envelope */
  gdr_progress *progress; /* the run's progress report (NULL: silent); borrowed */
  const gdr_solve_opts *study; /* a study's partial results and test hooks (NULL: none) */
  int step;               /* the step (from 0), naming its partial results */
  int *fat_of_live;       /* *FATIGUE with a set: the counted slot of each live row (of each
                             element surface for P1, SMISES), -1 none (psg_fatigue_rows) */
  int M, nd, nc, nfield;
  long nt, it0;
  gdr_laneload *ll;
  const gdr_modalstress *ms; /* the result's */
  double *S;                 /* nlive x M: modal stresses on the live rows of ms */
  double *emx, *emn;         /* nlive: envelope of the live rows [Pa] */
  int *eimx, *eimn;          /* nlive: their steps */
  double *G;                 /* nfield x M: phi_j . g_f */
  double *Rd;                /* nd x nfield correction displacement fields */
  psg_corr cs;
  double *P, *Q, *Ps, *Qs; /* M x nt modal forces and coordinates, dynamic and static */
  int *ce_n;               /* nt: correction entries of a step */
  int *ce_f;               /* nt x 2 nc: field */
  double *ce_c, *ce_cs;    /* nt x 2 nc: coefficient dynamic / static [N] */
  capture cap;
  int clane[GDR_VBI_MAXCONTACT]; /* the lane of each contact */
  shell_basis sb;                /* COUPLING=SHELL: the modes and wheels under the axles */
  gdr_beam beam;                 /* COUPLING=BEAM: the beam the VBI runs on */
  double Lvbi;                   /* the longest lane: the VBI's span [m] */
} work;

/* A passage in two parts (passage.c), so that a sweep runs many crossings on one set-up.
 * psg_setup: what does not depend on the vehicles' speeds, the road or the lane a crossing takes
 * (of the lanes the spec holds): the lanes' loads, the wheels, the modal loads, the correction
 * fields and their stresses, the modal stress fields, the beam; into w and r (the rows, the set-up
 * times). psg_crossing: one crossing of sp's traffic on that set-up (the VBI, the modal
 * histories, the envelope, the monitors and DAFs, the fatigue counts) into w and r; sp may differ
 * from the set-up's spec in the traffic's speeds and lanes and in the road only.
 * psg_crossing_free: what a crossing allocated in w and r, freed (the set-up kept) before the next
 * one. psg_work_free: all of w. */
int psg_setup(const gdr_model *m, int step, const psg_spec *sp, const gdr_modal_result *modes,
              const gdr_factor_opts *so, work *w, psg_result *r);
int psg_crossing(const gdr_model *m, const psg_spec *sp, const gdr_modal_result *modes, work *w,
                 psg_result *r);
void psg_crossing_free(work *w, psg_result *r);
/* The extremes of r's envelope outside the EXTREMES EXCLUDE set (r->ex) and its DAFs. */
void psg_summarise(const gdr_model *m, const psg_spec *sp, psg_result *r);
void psg_work_free(work *w);

typedef struct mon_map {
  int row; /* first row of the monitored element surface (element monitors) */
  int col; /* first column in r->mon */
} mon_map;

/* The first stress row (of all rows, not the live ones) of monitor k's element surface; -1 for a
 * node monitor. */
static inline int psg_monitor_row(const psg_spec *sp, const gdr_modalstress *ms, int k)
{
  return sp->mon[k].kind == PSG_MON_ELEMENT
             ? ms->block[sp->mon[k].index] * GDR_MS_ROWS + 6 * sp->mon[k].surface
             : -1;
}

/* The monitor columns and mm, each monitor's first row and column (passage_hist.c). */
int psg_monitors_alloc(const gdr_model *m, const psg_spec *sp, const work *w, psg_result *r,
                       mon_map *mm);

/* ENVELOPE=NO: the element monitors' stress histories into their columns of r->mon (the modal
 * part and the correction of each component, as the envelope's tiles compute them) and their
 * von Mises stress (passage_hist.c). */
int psg_monitor_stresses(const psg_spec *sp, const work *w, psg_result *r, const mon_map *mm);

/* What follows from the modal coordinates besides the envelope (passage_hist.c). */
int psg_histories(const gdr_model *m, const psg_spec *sp, const gdr_modal_result *modes,
                  const gdr_vbi_result *vr, const work *w, psg_result *r, const mon_map *mm);

#endif

/* passage_internal.h — what the passage modules share: the parsed *PASSAGE step
 * (passage_deck.c), the computed passage (passage.c) and the step object of passage.h that
 * holds both, written and reported by passage_output.c. */
#ifndef GIRDER_PASSAGE_INTERNAL_H
#define GIRDER_PASSAGE_INTERNAL_H

#include <stdio.h>

#include "girder/beam.h"
#include "girder/csv.h"
#include "girder/deck.h"
#include "girder/fatigue.h"
#include "girder/laneload.h"
#include "girder/modalstress.h"
#include "girder/model.h"
#include "girder/passage.h"
#include "girder/traffic.h"
#include "girder/vbi.h"
#include "girder/vehicle.h"

#define PSG_MAXTRAFFIC GDR_PASSAGE_MAX_VEHICLES /* vehicles of one passage */
#define PSG_MAXMON GDR_PASSAGE_MAX_MONITORS     /* monitors of one passage */

enum psg_integration { PSG_EXACT = 0, PSG_NEWMARK = 1 };
enum psg_coupling { PSG_COUPLE_BEAM = 0, PSG_COUPLE_SHELL = 1 };
/* Default wheel track of COUPLING=SHELL: 2.0 m, the transverse wheel spacing of the tandem axles
 * of EN 1991-2 Load Model 1 (4.3.2) and about the track of a European heavy goods vehicle. */
#define PSG_TRACK_DEFAULT 2.0
enum psg_monitor_kind { PSG_MON_ELEMENT = 0, PSG_MON_NODE = 1 };

typedef struct psg_monitor {
  char name[GDR_NAME_LEN]; /* column prefix [-] */
  int kind;                /* enum psg_monitor_kind [-] */
  int index;               /* element or node index [-] */
  int surface;             /* element: enum gdr_surface [-] */
  int file, line;          /* its data line (deck file index, line) [-] */
  int by_point;            /* 1: ELEMENT AT / NODE AT, the nearest to `at` [-] */
  double at[3];            /* the point the line gave (by_point) [m] */
  double place[3];         /* the chosen element's centroid or node [m] */
  double dist;             /* |place - at| (0 for a monitor by id) [m] */
} psg_monitor;

/* *FATIGUE of a passage step (fatigue_deck.c): what is counted and against which curve. */
typedef struct psg_fatigue {
  int on;                        /* the step has a *FATIGUE card [-] */
  int card;                      /* its card [-] */
  char detail[GDR_NAME_LEN];     /* DETAIL= as given, upper case [-] */
  gdr_sn_curve curve;            /* its S-N curve with the partial factors [-] */
  int elset;                     /* counted element set, -1 = the monitors only [-] */
  int comp;                      /* 0..5 sxx syy szz sxy syz sxz, 6 P1, 7 signed von Mises [-] */
  int surf_mask;                 /* bit s: surface s (top, mid, bottom) of the set counted [-] */
  int nhot;                      /* rows of hotspots.csv [-] */
  double life_years, per_year;   /* DESIGN LIFE [year], LORRIES PER YEAR [1/year]; 0: none */
  double crossings;              /* crossings the damage is summed over (a sweep's cases; 0 or
                                    1: one), the life damage scaled by per_year x life / this */
} psg_fatigue;

typedef struct psg_road {
  char name[GDR_NAME_LEN]; /* [-] */
  int type;                /* enum gdr_road_type [-] */
  char cls;                /* ISO class or 0 [-] */
  double gd0;              /* [m^3] */
  double n1, n2;           /* band [cycle/m] */
  unsigned long long seed; /* [-] */
  double amp, wl;          /* SINE amplitude, wavelength [m] */
  double track_width;      /* ISO: TRACK WIDTH, < 0: the track of the vehicles that roll [m] */
  char path[1024];         /* PROFILE file, resolved [-] */
} psg_road;

/* A lane of a passage: a *LANE card, or (the older form) a straight lane along x at the centre y
 * a traffic line gives. */
typedef struct psg_lane {
  char name[GDR_NAME_LEN]; /* the *LANE's NAME; "y=<value>" for a centre y [-] */
  int card;                /* the *LANE card, -1 for a centre y [-] */
  double y;                /* centre y of a straight lane along x (card < 0) [m] */
  int backward;            /* DIRECTION=BACKWARD [-] */
  int n;                   /* points of the centre line (card >= 0) [-] */
  double *xyz;             /* n x 3 in the order of travel [m]; owned */
  int straight;            /* the centre line is straight in plan [-] */
  double length;           /* travel length on the deck: from its first sample to its last, where
                              its centre line (or with two wheels, its first wheel) first stands
                              on the loaded elements and where it (its last wheel) leaves them [m] */
} psg_lane;

/* *PASSAGE SWEEP (sweep_deck.c): the crossings a sweep step runs on one set-up, every
 * combination of the values of its lines (none: the *PASSAGE's own), road realisations fastest. */
#define PSG_SWEEP_MAXVAL 64      /* values of one CLASS or LANE line [-] */
#define PSG_SWEEP_MAXSPEED 256   /* speeds of one SPEED line [-] */
#define PSG_SWEEP_MAXREAL 1024   /* REALISATIONS [-] */
#define PSG_SWEEP_MAXCASES 10000 /* crossings of one sweep [-] */
typedef struct psg_sweep {
  int on;                              /* the step has a *PASSAGE SWEEP [-] */
  int card;                            /* its card [-] */
  int nspeed;                          /* SPEED values, 0: the traffic lines' own [-] */
  double speed[PSG_SWEEP_MAXSPEED];    /* speed of every vehicle of a case [km/h] */
  int nclass;                          /* CLASS values, 0: the step's ROAD= as given [-] */
  char cls[PSG_SWEEP_MAXVAL];          /* 'A' ... 'H', or 'S' for SMOOTH [-] */
  int nlane;                           /* LANE values, 0: the traffic lines' own [-] */
  int lane[PSG_MAXTRAFFIC];            /* the lane (index into psg_spec.lane) of a case [-] */
  int nveh;                            /* VEHICLE values, 0: the traffic lines' own [-] */
  gdr_vehicle *veh;                    /* nveh: the vehicle of every traffic line of a case;
                                          owned by the step's spec (psg_spec_free) [-] */
  int nhead;                           /* HEADWAY values, 0: the traffic lines' entry times [-] */
  double head[PSG_SWEEP_MAXVAL];       /* front axle to front axle of consecutive traffic lines
                                          when the first enters the deck [m] */
  int line_speed, line_lane;           /* data lines (deck line numbers; 0: none) [-] */
  int line_vehicle, line_head;         /* [-] */
  int file;                            /* the card's deck file [-] */
  int nreal;                           /* REALISATIONS: seeds seed0, seed0 + 1, ... [-] */
  unsigned long long seed0;            /* SEED, else the ROAD='s [-] */
  double n1, n2;                       /* ISO band of a CLASS road: the ROAD='s, else the
                                          *ROAD defaults [cycle/m] */
  long ncase;                          /* crossings [-] */
} psg_sweep;

/* *TRAFFIC (traffic_deck.c): a stream of lorries, each crossing the bridge alone (EN 1991-2
 * §4.6.5: FLM4's lorries cross alone), as the cases of a study on one set-up. */
enum psg_stream_model { PSG_STREAM_FLM4 = 0, PSG_STREAM_VEHICLES = 1, PSG_STREAM_WIM = 2 };
#define PSG_STREAM_MAXLORRIES 100000 /* lorries of one *TRAFFIC step [-] */
typedef struct psg_stream {
  int on;                                   /* the step is a *TRAFFIC [-] */
  int model;                                /* enum psg_stream_model [-] */
  int composition;                          /* FLM4: enum gdr_flm4_traffic [-] */
  int lorry_model;                          /* FLM4: enum gdr_lorry_model [-] */
  int ntypes;                               /* [-] */
  gdr_lorry_type type[GDR_TRAFFIC_MAXTYPES];  /* [-] */
  double share[GDR_TRAFFIC_MAXTYPES];       /* as given (normalised by the stream) [-] */
  gdr_vehicle veh[GDR_TRAFFIC_MAXTYPES];    /* VEHICLES: each type's *VEHICLE [-] */
  gdr_traffic *traffic;                     /* the drawn lorries; owned [-] */
  int arrival;                              /* enum gdr_traffic_arrival; WIM: ALONE, or POISSON
                                               for the recorded times [-] */
  double min_headway;                       /* POISSON: MIN HEADWAY [s] */
  int nlanes;                               /* lanes of the stream (psg_spec.lane) [-] */
  double lane_share[GDR_TRAFFIC_MAXLANES];  /* their shares (LANE lines; one lane: 1); WIM:
                                               the file's lane id of each [-] */
  int lane_ids;                             /* the lanes came from LANE lines [-] */
  long ncluster;                            /* crossings: lorries alone, or groups of lorries
                                               on the bridge together (POISSON) [-] */
  long *cluster;                            /* ncluster + 1: first lorry of each; owned [-] */
  double speed_kmh, speed_sd_kmh, speed_min_kmh, speed_max_kmh; /* [km/h] */
  unsigned long long seed;                  /* SEED [-] */
} psg_stream;

typedef struct psg_spec {
  int card;                        /* the *PASSAGE card [-] */
  int freq_step;                   /* frequency step giving the modes, -1 = solve them here [-] */
  int nmodes;                      /* modes superposed M [-] */
  double zeta;                     /* modal damping ratio of the shell modes [-] */
  double lane_width;               /* [m] */
  int integration;                 /* enum psg_integration [-] */
  int coupling;                    /* enum psg_coupling: VBI on the beam or the shell modes [-] */
  double track;                    /* COUPLING=SHELL: distance between the two wheels of an
                                      axle, centred on the lane; 0 = one contact on the lane
                                      centre line [m] */
  int correction;                  /* 1 = mode-acceleration static correction [-] */
  int residual;                    /* 1 = COUPLING=SHELL's contact sees the correction at the
                                      wheels (the residual flexibility; RESIDUAL=YES) [-] */
  double corr_tol;                 /* correction fields: rows below tol x their peak left out [-] */
  double out_interval;             /* frame interval, 0 = no frames [s] */
  int envelope;                    /* 1: the stress envelope of every element; 0: the monitors'
                                      histories only (ENVELOPE=NO) [-] */
  int stress_every;                /* the envelope (and *FATIGUE of an element set) at every
                                      k-th VBI step (STRESS INTERVAL = k DT); the monitors at
                                      every step [-] */
  int loaded_elset;                /* loaded elements, -1 = top surface of the deck [-] */
  int ex_elset;                    /* elements left out of the extremes, -1 = none [-] */
  psg_fatigue fat;                 /* *FATIGUE (fat.on = 0: none) [-] */
  int beam_given;                  /* 1 = *BRIDGE BEAM named by BRIDGE=, 0 = from the shell modes */
  char beam_name[GDR_NAME_LEN];    /* [-] */
  gdr_beam beam;                   /* the given beam (beam_given) [-] */
  int beam_modes;                  /* modes of the beam derived from the shell [-] */
  double dt, free_time, approach;  /* VBI time step [s], free vibration [s], approach [m] */
  int ntraffic;                    /* [-] */
  gdr_vehicle veh[PSG_MAXTRAFFIC]; /* vehicle of each traffic line [-] */
  gdr_vbi_traffic tr[PSG_MAXTRAFFIC]; /* traffic; lateral = lane centre y (y form) [m] */
  int named_lanes;                    /* 1: the traffic names *LANE cards; 0: centre y values */
  int single_span;                    /* one straight simply supported span: COUPLING=BEAM can
                                         run on it (passage_deck.c, beam_refusal) */
  int nlanes;                         /* distinct lanes, in the order the traffic first uses them */
  int rolls;                          /* a vehicle that rolls may cross: its wheels load the
                                         lanes' halves (psg_half_lane) [-] */
  psg_lane lane[PSG_MAXTRAFFIC];      /* [-] */
  int lane_of[PSG_MAXTRAFFIC];        /* lane of each traffic line [-] */
  int has_road;                       /* [-] */
  psg_road road;                      /* [-] */
  int nmon;                           /* [-] */
  psg_monitor mon[PSG_MAXMON];        /* [-] */
  psg_sweep sweep;                    /* *PASSAGE SWEEP (sweep.on = 0: none) [-] */
  psg_stream stream;                  /* *TRAFFIC (stream.on = 0: a *PASSAGE) [-] */
} psg_spec;

/* A stream whose crossings are its lorries alone: its results go by lorry type. */
static inline int psg_by_type(const psg_spec *sp)
{
  return sp->stream.on && sp->stream.arrival == GDR_ARRIVAL_ALONE;
}

/* *FATIGUE counts an element set (not the monitors only). */
static inline int psg_fat_set(const psg_spec *sp)
{
  return sp->fat.on && sp->fat.elset >= 0;
}

/* The cases of a study on one set-up: a sweep's or a stream's lorries; 0 for a single crossing. */
static inline long psg_ncase(const psg_spec *sp)
{
  return sp->sweep.on ? sp->sweep.ncase : (sp->stream.on ? sp->stream.ncluster : 0);
}

/* The lanes whose loads the passage builds: its lanes and, where a vehicle rolls, each lane's
 * left and right halves after them. */
static inline int psg_lanes_loaded(const psg_spec *sp)
{
  return sp->rolls ? 3 * sp->nlanes : sp->nlanes;
}

/* The loaded lane of the left (side 0) or right (side 1) half of lane l: the load of a wheel of a
 * vehicle that rolls, spread over that half of the lane's width (COUPLING=BEAM), or the point
 * load of that wheel alone (COUPLING=SHELL). */
static inline int psg_half_lane(const psg_spec *sp, int l, int side)
{
  return sp->nlanes + 2 * l + side;
}

/* The wheel track the lanes are sampled for: TRACK with COUPLING=SHELL, else 0 (one contact on
 * the centre line). */
static inline double psg_wheel_track(const psg_spec *sp)
{
  return sp->coupling == PSG_COUPLE_SHELL ? sp->track : 0.0;
}

/* Parse passage step `step` (its ext_card is *PASSAGE). Errors name file:line. The spec owns
 * its lanes' points: psg_spec_free. */
int psg_parse(const gdr_deck *deck, const gdr_model *model, int step, psg_spec *sp);
void psg_spec_free(psg_spec *sp);

/* fatigue_deck.c: the parameter tables of *FATIGUE DETAIL and *FATIGUE; *FATIGUE card `card`
 * (inside a passage step) into *fa; every *FATIGUE DETAIL of the deck checked (model data,
 * unique names, curves that read). */
extern const gdr_param_spec psg_fatigue_detail_params[];
extern const gdr_param_spec psg_fatigue_params[];
int psg_fatigue_read(const gdr_deck *d, const gdr_model *m, int card, psg_fatigue *fa);
int psg_fatigue_details_check(const gdr_deck *d);

/* 1 if element e is in the step's EXTREMES EXCLUDE set (left out of the extremes), else 0 */
int psg_excluded(const gdr_model *m, const psg_spec *sp, int e);

/* One line per monitor: name, the element (surface) or node chosen, its place and, for a
 * monitor given by a point, the distance from it; each line indented by `indent` blanks. */
void psg_describe_monitors(const gdr_model *m, const psg_spec *sp, int indent, FILE *o);

/* A file a card of d names (a *ROAD's PROFILE=, a *TRAFFIC's FILE=) as a path: as given when it
 * is absolute, else relative to the directory of the card's deck file. */
void psg_card_path(const gdr_deck *d, const gdr_deck_card *c, const char *name, char *path,
                   size_t len);

/* The card of keyword kw (upper case) whose NAME= is name (any case), -1 if none. */
int psg_find_card(const gdr_deck *d, const char *kw, const char *name);

/* The HEADWAY of a sweep's case k [m], < 0 when the sweep has no HEADWAY line. */
double psg_sweep_headway(const psg_sweep *sw, long k);

/* *PASSAGE SWEEP (sweep_deck.c): its parameter table; the sweep card `card` of the step into
 * sp->sweep, its LANE values' lanes appended to sp->lane (before the lanes are checked: they are
 * set up with the traffic's own); psg_sweep_case: case k of the sweep as a spec (a copy of base
 * whose traffic takes the case's speed and lane and whose road is the case's; frames off), with
 * its group (speed, class, lane: the cases that differ in the realisation only) and realisation.
 * psg_sweep_check: every case's crossing checked as a *PASSAGE's own (errors at the sweep's
 * lines). */
extern const gdr_param_spec psg_sweep_params[];
int psg_sweep_read(const gdr_deck *d, const gdr_model *m, int card, psg_spec *sp);
void psg_sweep_case(const psg_spec *base, long k, psg_spec *cs, long *group, int *real);
int psg_sweep_check(const gdr_deck *d, const psg_spec *sp,
                    int (*check)(const gdr_deck *d, int file, int line, const psg_spec *cs));

/* *TRAFFIC (traffic_deck.c): its own parameters (after *PASSAGE's in the keyword's table, which
 * passage_deck.c puts together); the stream of the *TRAFFIC card c (its own parameters' values
 * tv) into sp->stream, drawn, with its lane as sp's only lane (LANE=: a *LANE, or the centre y
 * of a straight lane along x) and lorry 0 as sp's traffic; psg_stream_case: crossing k (a
 * lorry alone, or the lorries of an event) into cs, which is base or a copy of it and of which
 * only the traffic and the road seed are rewritten; its group the lorry's type (POISSON: the
 * lorries together less one). */
enum {
  PSG_TP_MODEL,
  PSG_TP_COMPOSITION,
  PSG_TP_LORRIES,
  PSG_TP_FLOW,
  PSG_TP_DURATION,
  PSG_TP_SPEED,
  PSG_TP_SPEED_SD,
  PSG_TP_SPEED_MIN,
  PSG_TP_SPEED_MAX,
  PSG_TP_SEED,
  PSG_TP_LANE,
  PSG_TP_LORRY_MODEL,
  PSG_TP_ARRIVAL,
  PSG_TP_MIN_HEADWAY,
  PSG_TP_FILE,
  PSG_TP_COUNT
};
extern const gdr_param_spec psg_traffic_params[];
int psg_stream_read(const gdr_deck *d, const gdr_model *m, const gdr_deck_card *c,
                    const gdr_param_value *tv, psg_spec *sp);
void psg_stream_case(const psg_spec *base, long k, psg_spec *cs, long *group, int *real);
/* The stream's crossings (sp->stream.cluster), once the lanes' lengths are known: every lorry
 * alone (ALONE), or (POISSON) the lorries in order of entry, a lorry joining the crossing before
 * it when it enters before the bridge has been empty for FREE seconds; a crossing with more
 * vehicles or axles than a *PASSAGE takes is an error at the card. */
int psg_stream_clusters(const gdr_deck *d, psg_spec *sp);

/* case k of a study (a sweep's or a stream's) as a spec: psg_sweep_case or psg_stream_case */
static inline void psg_case_of(const psg_spec *base, long k, psg_spec *cs, long *group, int *real)
{
  if (base->stream.on) {
    if (cs != base) {
      *cs = *base;
    }
    psg_stream_case(base, k, cs, group, real);
  } else {
    psg_sweep_case(base, k, cs, group, real);
  }
}

/* *LANE (lane_deck.c): the keyword's parameter table; the lane of *LANE card `card` into *ln
 * (its points in the order of travel: OFFSET= from the model's axis, or POINTS); every *LANE
 * card of the deck checked (names unique, model data, a form each); the lane loads of the
 * passage's lanes (straight lanes along x by stations, *LANE paths by gdr_laneload_create_paths)
 * with the shell x of the VBI's x = 0 for straight lanes (xmin). Errors name file:line. */
extern const gdr_param_spec psg_lane_params[];
int psg_lane_read(const gdr_deck *d, const gdr_model *m, int card, psg_lane *ln);
int psg_lanes_check(const gdr_deck *d, const gdr_model *m);
int psg_lane_loads(const gdr_model *m, const psg_spec *sp, double xmin, gdr_laneload **ll);

/* Build the road of the spec over [x0, x0 + len] (smooth if none). */
int psg_build_road(const psg_spec *sp, double x0, double len, gdr_road *r);

/* One extreme of the envelope (psg_result.ex). */
typedef struct psg_extreme {
  int comp;    /* 0..5: tensor component XX YY ZZ XY YZ XZ; 6: von Mises stress [-] */
  int kind;    /* 0: max, 1: min [-] */
  double v;    /* the value [Pa] */
  int elem;    /* element index [-] */
  int surf;    /* enum gdr_surface: top, mid, bottom [-] */
  int it;      /* time index [-] */
  double c[3]; /* centroid of the element [m] */
} psg_extreme;

#define PSG_NEXTREME 13 /* max and min of the 6 components, von Mises max */

/* 1 if stress component comp (0..5) is 0 in every element and step of the extremes ex (its max
 * and its min are 0: S3 meshes carry no transverse shear) */
static inline int psg_extreme_zero(const psg_extreme *ex, int comp)
{
  return comp < 6 && ex[2 * comp].v == 0.0 && ex[2 * comp + 1].v == 0.0;
}
#define PSG_MAXSPAN 64  /* spans whose midspan deflection a passage reports */

/* A monitored quantity's dynamic amplification (daf.csv): the largest |value| over the passage
 * against the largest |value| of the quasi-static passage (the same vehicles' static axle loads
 * crawling along the same lanes, on the same modes with the same correction). */
typedef struct psg_daf {
  char name[GDR_NAME_LEN + 8]; /* monitor, or midspan_<k> [-] */
  char qty[8];                 /* sxx ... sxz, mises, ux, uy, uz, w [-] */
  int stress;                  /* 1: Pa, 0: m [-] */
  double dyn, stat;            /* max |dynamic|, max |quasi-static| [Pa | m] */
  double daf;                  /* dyn / stat, 0 where stat is 0 [-] */
  int it;                      /* time index of dyn [-] */
} psg_daf;

/* The computed passage handed to the writers. Arrays owned; row layout of modalstress.h. */
typedef struct psg_result {
  gdr_modalstress *ms;               /* the rows' elements; owned */
  int nrow;                          /* [-] */
  int nt;                            /* time steps of the passage [-] */
  double *t;                         /* nt times [s] */
  double *xfront;                    /* nt front-axle position of traffic line 1 [m] */
  double *env_max, *env_min;         /* nrow: max / min over time [Pa] */
  int *env_imax, *env_imin;          /* nrow: time index of each [-] */
  double *mis_max, *mis_min;         /* nrow / 6 (row order): von Mises max / min [Pa] */
  int *mis_imax, *mis_imin;          /* time index of each [-] */
  int nframes;                       /* [-] */
  int *frame_it;                     /* nframes time indices [-] */
  double *frame_s;                   /* nframes x nrow stresses [Pa] */
  double *frame_u;                   /* nframes x 6 nnodes displacements [m, rad] */
  int nmoncol;                       /* monitor columns [-] */
  char (*moncol)[GDR_NAME_LEN + 16]; /* their headers [-] */
  double *mon;                       /* nt x nmoncol [Pa | m] */
  int col_span;                      /* monitor columns of the spans' midspan deflections (2 each:
                                        dynamic, quasi-static), -1: no span defined [-] */
  int col_beam;                      /* of the VBI's own midspan deflection (2), -1: none [-] */
  int nspan;                         /* spans with a midspan section (0: none defined) [-] */
  double w_span_max[PSG_MAXSPAN];    /* peak midspan deflection of each span (down) [m] */
  double w_span_static[PSG_MAXSPAN]; /* its quasi-static peak [m] */
  double daf_span[PSG_MAXSPAN];      /* their ratio [-] */
  int it_span[PSG_MAXSPAN];          /* time index of the peak [-] */
  const char *span_from;             /* what defines the midspans (for the log) [-] */
  int ndaf;                          /* [-] */
  psg_daf *daf;                      /* monitors' DAFs, then the spans'; owned */
  int ncontact;                      /* axles of all vehicles [-] */
  double *cx;                        /* nt x ntraffic: front-axle position along its lane [m] */
  double lane_ends[PSG_MAXTRAFFIC][6]; /* *LANE paths: each lane's plan point (x, y, z on the
                                          deck) of s = 0, then of s = its length [m] */
  double *cf;                        /* nt x ncontact: contact force of each axle [N] */
  double *cw;                        /* nt x ncontact: deflection the VBI sees under the axle
                                        (COUPLING=SHELL; NULL otherwise) [m] */
  double min_force;                  /* smallest tyre force of any axle in the VBI run [N] */
  int contact_lost;                  /* the VBI's contact losses (a tyre force reaching 0) [-] */
  /* summary */
  psg_extreme ex[PSG_NEXTREME];            /* in that order: ex[0] is the max of sigma_x */
  double w_mid_max, w_mid_static, t_w_mid; /* shell midspan deflection (down) [m], time [s] */
  double beam_w_max, beam_w_static;        /* beam VBI midspan deflection (down) [m] */
  double sx_peak_static;         /* quasi-static max of sigma_x at the peak-sigma_x row [Pa] */
  double daf_w, daf_s, daf_beam; /* DAF of the shell and beam deflections, of sigma_x [-] */
  int nmodes;                    /* [-] */
  int has_beam;                  /* a beam was given or derived (COUPLING=SHELL: reported only) */
  double f_beam;                 /* beam f1 [Hz] */
  double beam_L;                 /* beam span [m] */
  double beam_EI, beam_mu;       /* [N m^2], [kg/m] */
  double t_vbi, t_setup, t_integrate, t_envelope; /* wall times [s] */
  double cpu_envelope;                            /* processor time of the stress envelope [s] */
  int nfield;                                     /* correction fields (lanes x stations) [-] */
  double corr_fill;                               /* stored share of the correction fields [-] */
  double t_operators;     /* setup: stress operators and modal stress fields [s] */
  double t_corr_solve;    /* setup: correction fields, K factor (unless reused) and solve [s] */
  double t_corr_stress;   /* setup: stresses of the correction fields [s] */
  int corr_factor_reused; /* 1: the correction solved with the modal solve's factor of K */
  /* fatigue (*FATIGUE): the counted element surfaces (rows) of the set, in model order */
  long nfat;              /* [-] */
  int *fat_elem;          /* element index of each [-] */
  int *fat_surf;          /* its surface [-] */
  double *fat_damage;     /* Miner damage of the passage as run [-] */
  double *fat_cycles;     /* counted cycles (half cycles as 0.5) [-] */
  int nfat_mon;           /* element monitors counted [-] */
  int fat_mon[PSG_MAXMON]; /* their monitor index [-] */
  gdr_cycles mon_cycles[PSG_MAXMON]; /* each one's cycles (arrays owned) [-] */
  double mon_damage[PSG_MAXMON];     /* and its damage [-] */
  double t_fatigue;       /* wall time of the counting outside the envelope [s] */
} psg_result;

void psg_result_free(psg_result *r);

/* dir/file with header (digits > 0: significant digits of its numbers, else the CSV default)
 * and the rows that rows(w, arg) writes; nothing is kept if any of it fails (passage_output.c) */
int psg_write_csv(const char *dir, const char *file, const char *header, int digits,
                  int (*rows)(gdr_csv *w, const void *arg), const void *arg);

/* Every value of r that a file of the step would hold (monitors, frames, extremes, the summary
 * with its DAFs) is finite; else GDR_ERR_NUMERIC naming the quantity and the step, so that no
 * file of a passage holds inf or nan. passage_output.c. */
int psg_result_check(const gdr_model *m, const psg_result *r);

/* One case of a sweep (passage_sweep.c): what sweep.csv and sweep_stats.csv hold of it. */
typedef struct psg_case_row {
  long group;                    /* cases of one speed, class and lane [-] */
  int real;                      /* its road realisation [-] */
  double speed_kmh;              /* [km/h] */
  char road[GDR_NAME_LEN];       /* the road's name, or its ISO class [-] */
  int random_road;               /* 1: seed is the realisation's [-] */
  unsigned long long seed;       /* [-] */
  int lane;                      /* index into psg_spec.lane of its first vehicle [-] */
  char vehicle[GDR_NAME_LEN];    /* its first vehicle [-] */
  double headway;                /* a sweep's HEADWAY, < 0: none swept [m] */
  int type;                      /* *TRAFFIC: the lorry's type, -1 for a sweep's case [-] */
  double gross_kn;               /* *TRAFFIC: the lorry's gross weight [kN] */
  double damage_max;             /* *FATIGUE with a set: the crossing's largest damage [-] */
  double mon_damage[PSG_MAXMON]; /* *FATIGUE: the crossing's damage at each counted monitor [-] */
  double min_force;              /* smallest tyre force [N] */
  int contact_lost;              /* contact losses [-] */
  double daf_s;                  /* DAF of the peak sigma_x (summary.csv's) [-] */
  psg_extreme ex[PSG_NEXTREME];  /* its extremes (it: the case's time index) */
  double t_ex[PSG_NEXTREME];     /* time of each extreme on the case's time axis [s] */
  long nlorry;                   /* *TRAFFIC: the lorries of the crossing [-] */
  long first_lorry;              /* *TRAFFIC: the first of them (from 0) [-] */
  double t_entry;                /* *TRAFFIC: the first one's entry time in the stream [s] */
  double wall_s;                 /* wall time of the crossing [s] */
  long steps;                    /* time steps of the crossing (from the step before the first
                                    axle reaches the deck to the end) [-] */
} psg_case_row;

/* A sweep's results: its cases' rows and DAFs (the envelope over the cases is psg_result's, its
 * time indices the cases). */
typedef struct psg_sweep_result {
  long ncase;           /* [-] */
  psg_case_row *row;    /* ncase [-] */
  int ndaf;             /* DAFs of a case: monitors' quantities, then spans' [-] */
  psg_daf *dafname;     /* ndaf: the first case's (names, quantities, units) [-] */
  double *daf;          /* ncase x ndaf DAFs [-] */
  double *dyn;          /* ncase x ndaf their dynamic maxima [Pa | m] */
  double t_cases;       /* wall time of all crossings [s] */
  long resumed;         /* cases taken from the partial results (girder run --resume) [-] */
  long ngroup;          /* groups (a sweep's: speed x class x lane; a stream's: lorry types) */
  /* *FATIGUE of a stream: damage by lorry type at each counted monitor and at every counted
     element surface (ntypes x nfat, type slowest) [-] */
  double mon_damage_type[PSG_MAXMON][GDR_TRAFFIC_MAXTYPES];
  double *fat_damage_type;
} psg_sweep_result;

/* The results of one *PASSAGE step (passage.h): computed in passage.c, written and reported in
 * passage_output.c. */
struct gdr_passage_step {
  const gdr_model *model; /* the model the step ran on; borrowed */
  psg_spec *sp;           /* the parsed step; owned */
  psg_result r;           /* the computed passage (a sweep: its envelope over the cases); owned */
  psg_sweep_result *sw;   /* *PASSAGE SWEEP: its cases; NULL without; owned */
  int nthreads;           /* threads the step's files are written on (the solver's workers) */
};

/* Centre of element e: the mean of its corners (an S8R: its map at xi = eta = 0, -1/4 of each
 * corner and 1/2 of each midside node) [m]. */
static inline void psg_elem_centroid(const gdr_model *m, int e, double c[3])
{
  c[0] = c[1] = c[2] = 0.0;
  const int nn = gdr_elem_nnodes(m->elems[e].type);
  for (int a = 0; a < nn; a++) {
    double w = nn == 8 ? (a < 4 ? -0.25 : 0.5) : nn == 4 ? 0.25 : 1.0 / 3.0;
    for (int k = 0; k < 3; k++) {
      c[k] += w * m->nodes[m->elems[e].node[a]].x[k];
    }
  }
}

#endif

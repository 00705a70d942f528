/* traffic.h — lorry streams for fatigue: the equivalent lorries and traffic compositions of
 * EN 1991-2:2003 Fatigue Load Model 4 (§4.6.5, Tables 4.7 and 4.8), the indicative numbers of
 * heavy vehicles per year and slow lane (§4.6.1, Table 4.5), streams drawn reproducibly from a
 * SEED, weigh-in-motion (WIM) records read from CSV, and the conversion of a lorry into the
 * vehicle models of vehicle.h.
 *
 * Units: SI inside (m, s, N, m/s); the WIM file's header names its units (kN or N, m/s or
 * km/h). FLM4 figures are the standard's, converted from kN.
 *
 * Reproducibility: lorry i draws everything (type, lane, speed, headway, roughness seed) from
 * its own xoshiro256** generator (road.h) seeded from (SEED, i), so a stream is a function of
 * SEED alone, the same on one thread or many; only the entry times are summed in order. */
#ifndef GIRDER_TRAFFIC_H
#define GIRDER_TRAFFIC_H

#include <stdint.h>

#include "girder/model.h"   /* GDR_NAME_LEN */
#include "girder/vehicle.h" /* GDR_VEH_MAXAXLE, gdr_vehicle */

#define GDR_TRAFFIC_MAXTYPES 16 /* most lorry types of one stream */
#define GDR_TRAFFIC_MAXLANES 16 /* most lanes of one stream */
#define GDR_FLM4_NLORRY 5       /* lorries of Fatigue Load Model 4 */

/* How the axles of a lorry sit on its bodies (for the dynamic vehicle model). */
enum gdr_lorry_layout {
  GDR_LORRY_RIGID = 0,       /* one body on every axle */
  GDR_LORRY_ARTICULATED = 1, /* tractor (the first nfront axles) and semitrailer on a kingpin */
  GDR_LORRY_DRAWBAR = 2      /* truck (nfront axles) and a full trailer carrying no load on the
                                drawbar: two separate vehicles */
};

/* A lorry type: axles, loads, layout. */
typedef struct gdr_lorry_type {
  char name[GDR_NAME_LEN];          /* [-] */
  int naxles;                       /* 2 .. GDR_VEH_MAXAXLE [-] */
  double offset[GDR_VEH_MAXAXLE];   /* distance behind the front axle, offset[0] = 0 [m] */
  double load[GDR_VEH_MAXAXLE];     /* static axle load [N] */
  char wheel[GDR_VEH_MAXAXLE];      /* EN 1991-2 Table 4.8 wheel type 'A', 'B', 'C'; 0 unknown */
  int layout;                       /* enum gdr_lorry_layout [-] */
  int nfront;                       /* axles of the first unit (naxles for a rigid lorry) [-] */
} gdr_lorry_type;

/* FLM4 traffic types of Table 4.7 (columns of lorry percentages). */
enum gdr_flm4_traffic {
  GDR_FLM4_LONG = 0,   /* long distance */
  GDR_FLM4_MEDIUM = 1, /* medium distance */
  GDR_FLM4_LOCAL = 2   /* local traffic */
};

/* Lorry k = 1 .. 5 of EN 1991-2 Table 4.7 (its silhouette, axle spacings, equivalent axle
 * loads and Table 4.8 wheel types). GDR_ERR_ARG for another k. */
int gdr_flm4_lorry(int k, gdr_lorry_type *t);
/* Lorry percentages of a traffic type as shares (sum 1) of the five lorries. */
int gdr_flm4_shares(int traffic, double share[GDR_FLM4_NLORRY]);
/* EN 1991-2 Table 4.5: indicative N_obs, heavy vehicles per year and slow lane, of traffic
 * category 1 .. 4 [1/year]; 0 for another category. */
double gdr_flm4_nobs(int category);

/* A lane of the stream. */
typedef struct gdr_traffic_lane {
  int id;        /* lane id, passed on to the lorries [-] */
  int direction; /* +1 forward (the front axle enters at x = 0), -1 backward (at x = L) [-] */
  double share;  /* share of the lorries using it, >= 0 (normalised over the lanes) [-] */
} gdr_traffic_lane;

enum gdr_traffic_arrival {
  GDR_ARRIVAL_ALONE = 0,  /* one lorry on the bridge at a time (FLM4: each crosses alone) */
  GDR_ARRIVAL_POISSON = 1 /* Poisson stream: exponential headways, lorries may meet */
};

typedef struct gdr_traffic_spec {
  int ntypes;                   /* 1 .. GDR_TRAFFIC_MAXTYPES [-] */
  const gdr_lorry_type *types;  /* borrowed */
  const double *share;          /* share of each type, >= 0, normalised [-] */
  long count;                   /* lorries; 0 = from flow and duration [-] */
  double flow;                  /* lorries per second over all lanes [1/s] */
  double duration;              /* [s]: POISSON with count = 0 takes the arrivals before it;
                                   ALONE with count = 0 takes round(flow duration) lorries */
  double speed_mean, speed_sd;  /* normal distribution of speeds [m/s] */
  double speed_min, speed_max;  /* truncation bounds, 0 < min <= mean <= max [m/s] */
  int nlanes;                   /* 1 .. GDR_TRAFFIC_MAXLANES [-] */
  const gdr_traffic_lane *lanes; /* borrowed */
  int arrival;                  /* enum gdr_traffic_arrival [-] */
  double bridge_length;         /* ALONE: the next lorry enters when the last axle of the one
                                   before has crossed this length (and gap has passed) [m] */
  double gap;                   /* ALONE: time between one leaving and the next entering [s] */
  double min_headway;           /* POISSON: shortest time between two lorries of one lane; a
                                   closer lorry is delayed to it (0 = pure Poisson) [s] */
  uint64_t seed;                /* SEED [-] */
} gdr_traffic_spec;

/* One lorry of a stream, with its own axles (a WIM lorry has no type). */
typedef struct gdr_lorry {
  char name[GDR_NAME_LEN];        /* type name, or "WIM" [-] */
  int type;                       /* index into the spec's types, -1 for a WIM record [-] */
  int lane;                       /* lane id [-] */
  int direction;                  /* +1 forward, -1 backward [-] */
  double speed;                   /* [m/s] */
  double entry_time;              /* the front axle reaches the entry end of the bridge [s] */
  uint64_t road_seed;             /* seed of this lorry's road roughness realisation [-] */
  int naxles;                     /* [-] */
  double offset[GDR_VEH_MAXAXLE]; /* distance behind the front axle [m] */
  double load[GDR_VEH_MAXAXLE];   /* static axle load [N] */
  char wheel[GDR_VEH_MAXAXLE];    /* wheel type or 0 [-] */
  int layout;                     /* enum gdr_lorry_layout [-] */
  int nfront;                     /* axles of the first unit [-] */
} gdr_lorry;

/* A stream: lorries in order of entry time. */
typedef struct gdr_traffic {
  long n;            /* [-] */
  gdr_lorry *lorry;  /* owned */
  double t_end;      /* entry time of the last lorry [s] */
} gdr_traffic;

/* Draw a stream (nthreads 1 .. GDR_THREADS_MAX draw the lorries, same result for any number).
 * GDR_ERR_ARG names the bad value of the spec. */
int gdr_traffic_create(const gdr_traffic_spec *s, int nthreads, gdr_traffic **out);
void gdr_traffic_destroy(gdr_traffic **t);

/* Read WIM records from a CSV file. The first non-comment line ('#' starts a comment) is the
 * header, naming the columns in any order:
 *   time_s                     entry time [s], not decreasing from row to row
 *   lane                       lane id (integer)
 *   direction                  optional: 1 or -1 (default 1)
 *   speed_m_s | speed_km_h     speed
 *   w1_kn .. w8_kn | w1_n ..   axle loads, front first (empty cells after the last axle)
 *   d1_m .. d7_m               spacing of axle k to axle k + 1
 * A row has as many axles (2 .. 8) as it has loads, and one spacing fewer. Errors (GDR_ERR_IO,
 * GDR_ERR_PARSE) name file:line. WIM lorries are RIGID (the file does not say where a lorry is
 * articulated) and get road seeds from seed as a drawn stream does. */
int gdr_traffic_wim_read(const char *path, uint64_t seed, gdr_traffic **out);

/* Length front to last axle of a lorry [m]. */
double gdr_lorry_length(const gdr_lorry *l);
/* A lorry of a type (no stream attributes: lane 0, forward, speed 0, time 0). */
void gdr_lorry_from_type(const gdr_lorry_type *t, int index, gdr_lorry *l);

/* ---- lorries as girder vehicles --------------------------------------------------------- */

enum gdr_lorry_model {
  GDR_LORRY_FORCES = 0,  /* one constant force (GDR_VEH_FORCE) per axle: moving loads */
  GDR_LORRY_DYNAMIC = 1, /* pitching rigid bodies on suspended axles (gdr_vehicle_rigid_bodies) */
  GDR_LORRY_ROLL = 2     /* the same bodies rolling on two wheels an axle
                            (gdr_vehicle_rigid_bodies_roll) */
};

/* The roll of GDR_LORRY_ROLL: wheels GDR_LORRY_TRACK apart (EN 1991-2 Table 4.8 puts the wheel
 * centres of all its wheel types 2.0 m apart), springs GDR_LORRY_SPRING_TRACK apart, each wheel
 * half of its axle's suspension and tyre, each body's roll inertia that of a uniform block as
 * wide as a lorry may be (2.55 m, the EU limit) and GDR_LORRY_BODY_HEIGHT high about its centre,
 * m (b^2 + h^2) / 12. The spring track and the height are modelling choices, not figures of a
 * standard. */
#define GDR_LORRY_TRACK 2.0        /* [m] */
#define GDR_LORRY_SPRING_TRACK 1.0 /* [m] */
#define GDR_LORRY_BODY_WIDTH 2.55  /* [m] */
#define GDR_LORRY_BODY_HEIGHT 2.0  /* [m] */

/* Suspension of the dynamic model, given for a reference axle and scaled to each axle in
 * proportion to its static load (unsprung mass, suspension and tyre stiffness and damping
 * alike), so that every axle of a body deflects alike and the static axle loads of the model
 * equal the lorry's exactly. */
typedef struct gdr_lorry_suspension {
  double w_ref;          /* static load of the reference axle [N] */
  double m_u;            /* its unsprung mass [kg] */
  double ks, cs;         /* its suspension stiffness [N/m] and damping [N s/m] */
  double kt, ct;         /* its tyre stiffness [N/m] and damping [N s/m] */
  double overhang;       /* body beyond its outer supports, for the pitch inertia [m] */
  double kingpin_ahead;  /* kingpin ahead of the centroid of the tractor's rear axles [m] */
  double tractor_cg;     /* tractor body's centre of gravity as a fraction of the distance
                            from the front axle to the kingpin [-] */
} gdr_lorry_suspension;

/* The default: the rear axle of the source paper's Table 3 (REPRODUCTION.md; 6,000 kg sprung +
 * 1,200 kg unsprung, ks 850 kN/m, cs 18 kN s/m, kt 1,400 kN/m, ct 2.8 kN s/m), the same
 * suspension girder's HGV decks use; overhang 1 m, kingpin 0.5 m ahead of the tractor's rear
 * axles (input/verification/vbi-hgv.inp), tractor centre of gravity at 0.4 of the way to the
 * kingpin (a tractor unit carries most of its own weight on the steer axle). These last three
 * are modelling choices, not figures of a standard. */
gdr_lorry_suspension gdr_lorry_suspension_default(void);

#define GDR_LORRY_MAXUNITS GDR_VEH_MAXAXLE

/* The girder vehicles of one lorry: unit k's front axle runs offset[k] behind the lorry's
 * front axle. FORCES: one unit per axle. DYNAMIC: one unit (RIGID: one body; ARTICULATED:
 * tractor and semitrailer on the kingpin) or two (DRAWBAR: truck and trailer, the drawbar
 * carrying no vertical load). */
typedef struct gdr_lorry_units {
  int n;                                /* [-] */
  gdr_vehicle v[GDR_LORRY_MAXUNITS];    /* [-] */
  double offset[GDR_LORRY_MAXUNITS];    /* [m] */
} gdr_lorry_units;

/* Build the vehicles of lorry l (s may be NULL for the default). Body masses and centres of
 * gravity follow from the axle loads: each body carries the sprung loads of its axles (and the
 * kingpin load), its centre of gravity at their centroid; the pitch inertia is that of a
 * uniform body over its supports plus the overhangs, m l^2 / 12. GDR_ERR_ARG when the loads
 * cannot be carried that way (an articulated lorry whose kingpin load would not be positive). */
int gdr_lorry_vehicles(const gdr_lorry *l, int model, const gdr_lorry_suspension *s,
                       gdr_lorry_units *u);

#endif

/* vbi_output.h — result tables of VBI steps: history.csv (one row per time step of a *VBI
 * step), summary.csv (one row per case), sweep.csv and
 * sweep_stats.csv (mean, standard deviation, CoV, 95th percentile per group of realisations).
 * Files appear under their final names only when complete (csvout.h). */
#ifndef GIRDER_VBI_OUTPUT_H
#define GIRDER_VBI_OUTPUT_H

#include "girder/vbi.h"

/* AASHTO LRFD 3.6.2.1 (Table 3.6.2.1-1) dynamic load allowance 1 + IM [-] */
#define GDR_AASHTO_IM_DECK_JOINTS 1.75 /* deck joints, all limit states */
#define GDR_AASHTO_IM_FATIGUE 1.15     /* fatigue and fracture limit state */
#define GDR_AASHTO_IM_OTHER 1.33       /* all other components and limit states */

/* One case of a step or sweep with its result. */
typedef struct gdr_vbi_row {
  double speed_kmh;   /* speed of the first vehicle [km/h] */
  char road[GDR_NAME_LEN]; /* road label: deck name, or the ISO class in a sweep [-] */
  unsigned long long seed; /* road seed (0 for deterministic roads) [-] */
  int realisation;    /* realisation index within its group [-] */
  double mass_factor; /* vehicle mass factor [-] */
  double damping;     /* bridge damping ratio [-] */
  double headway;     /* convoy headway [m] (0 = single vehicle) */
  gdr_vbi_result res; /* result */
} gdr_vbi_row;

/* Statistics of n values: mean, sample standard deviation (n - 1), CoV = std / mean and the
 * 95th percentile (linear interpolation between order statistics, Hyndman–Fan type 7). x is
 * sorted in place. */
void gdr_vbi_stats(int n, double *x, double *mean, double *std, double *cov, double *p95);

/* history.csv in dir: nrows rows of t, midspan w, M, a, then per traffic line i the front axle
 * position and the naxles[i] contact forces (v: nrows x that many values, row-major); columns
 * are named after vehicle[i], with the line number when a vehicle runs on several lines;
 * fc_<vehicle>_<axle>_n, or where rolls[i] (rolls may be NULL: none) the wheels' forces
 * fc_<vehicle>_<axle>L_n and ..R_n. */
int gdr_vbi_write_history(const char *dir, int ntraffic, const char (*vehicle)[GDR_NAME_LEN],
                          const int *naxles, const int *rolls, long nrows, const double *v);

/* road.csv in dir: "x_m,elevation_<road>_m", n samples x0 + i dx of the road's
 * elevation z (positive up, as the road's own convention) under the wheels' path; with a right
 * wheel track z2 (not NULL) "x_m,elevation_<road>_left_m,elevation_<road>_right_m". */
int gdr_vbi_write_road(const char *dir, const char *road, double x0, double dx, long n,
                       const double *z, const double *z2);

/* summary.csv in dir. */
int gdr_vbi_write_summary(const char *dir, int nrows, const gdr_vbi_row *rows);
/* sweep.csv and sweep_stats.csv in dir; rows of one group are consecutive, nreal each. */
int gdr_vbi_write_sweep(const char *dir, int nrows, const gdr_vbi_row *rows, int nreal);

#endif

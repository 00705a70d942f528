/* road.h — road profiles under the wheels: smooth, sinusoidal, read from a CSV file, or an
 * ISO 8608 random realisation (one-sided displacement PSD G_d(n) = G_d(n0) (n/n0)^-2,
 * n0 = 0.1 cycle/m; class means of ISO 8608:2016) made by the spectral representation
 * z(x) = sum_k sqrt(2 G_d(n_k) dn) cos(2 pi n_k x + phi_k) on an FFT grid.
 *
 * Reproducibility: phases come from xoshiro256** (Blackman & Vigna, 2018) seeded through
 * splitmix64 from SEED; the phase sequence is bit-identical on every platform, the profile
 * agrees to rounding (libm sin/cos and the FFT may differ in the last bits). Elevation r is
 * positive upwards (a bump compresses the tyre). */
#ifndef GIRDER_ROAD_H
#define GIRDER_ROAD_H

#include <math.h>
#include <stdint.h>

#include "girder/model.h" /* GDR_NAME_LEN */

#define GDR_ISO_N0 0.1 /* reference spatial frequency n0 [cycle/m] */
/* Largest elevation of a measured profile [m]: the model takes r as roughness about a straight
 * road line; a profile of levels (hundreds of metres) would press the tyres by as much. */
#define GDR_ROAD_PROFILE_ZMAX 10.0

enum gdr_road_type {
  GDR_ROAD_SMOOTH = 0,  /* r = 0 */
  GDR_ROAD_ISO = 1,     /* ISO 8608 realisation on a periodic grid */
  GDR_ROAD_PROFILE = 2, /* measured profile resampled to a uniform grid, 0 outside */
  GDR_ROAD_SINE = 3     /* r = amplitude sin(2 pi x / wavelength) */
};

typedef struct gdr_road {
  char name[GDR_NAME_LEN]; /* deck name [-] */
  int type;                /* enum gdr_road_type [-] */
  char iso_class;          /* 'A'..'H', or 0 when G_d(n0) was given explicitly [-] */
  double gd0;              /* ISO: G_d(n0) [m^3] */
  double n_lo, n_hi;       /* ISO: spatial band [cycle/m] */
  uint64_t seed;           /* ISO: generator seed [-] */
  double amplitude;        /* SINE: amplitude [m] */
  double wavelength;       /* SINE: wavelength [m] */
  double gain;             /* factor on the sampled elevations (class scaling) [-] */
  double x0;               /* sampled: position of sample 0 (span starts at x = 0) [m] */
  double dx;               /* sampled: spacing [m] */
  int n;                   /* sampled: number of samples [-] */
  int periodic;            /* sampled: 1 = wraps with period n dx, 0 = zero outside [-] */
  double *z;               /* sampled: elevations [m]; owned, free with gdr_road_free */
  /* The right wheel track (of a vehicle that rolls): on z's grid, NULL = the same as the left
   * track z. ISO realisations make it at track_width from the left one with the coherence of an
   * isotropic surface (gdr_iso_coherence); a profile file gives it as a third column. */
  double *z2;              /* sampled: right-track elevations [m]; owned */
  double track_width;      /* ISO: distance between the two tracks (0: identical tracks) [m] */
} gdr_road;

/* Pseudo-random numbers: xoshiro256** seeded by splitmix64. */
typedef struct gdr_rng {
  uint64_t s[4]; /* state [-] */
} gdr_rng;
void gdr_rng_seed(gdr_rng *g, uint64_t seed);
uint64_t gdr_rng_next(gdr_rng *g);
/* Uniform on [0, 1) with 53 random bits. */
double gdr_rng_uniform(gdr_rng *g);

/* G_d(n0) of an ISO 8608 class, geometric mean of the class [m^3]; 0 if cls is not A..H. */
double gdr_iso_class_gd0(char cls);
/* sigma_z = sqrt(G_d(n0) n0^2 (1/n1 - 1/n2)) of the band [n1, n2] [m]. */
double gdr_iso_sigma(double gd0, double n1, double n2);

void gdr_road_smooth(const char *name, gdr_road *r);
int gdr_road_sine(const char *name, double amplitude, double wavelength, gdr_road *r);

/* Coherence of the elevations of two parallel tracks b apart at spatial frequency n on an
 * isotropic surface whose profile PSD falls as n^-2 (ISO 8608's waviness w = 2): the surface
 * model of Dodds & Robson (J. Sound Vib. 31, 1973) gives the cross-spectrum
 * G_b(n) = G_d(n) kappa K_1(kappa), kappa = 2 pi n b (K_1 the modified Bessel function of the
 * second kind), so gamma(n) = kappa K_1(kappa): 1 at long wavelengths, -> 0 at short [-]. */
double gdr_iso_coherence(double n, double b);

/* ISO 8608 realisation covering at least [x0, x0 + length] (periodic beyond). Spacing
 * dx <= 1 / (4 n_hi); the FFT length is a power of two with period >= max(length, 2 / n_lo).
 * GDR_ERR_ARG on gd0 <= 0, 0 < n_lo < n_hi violated or length <= 0. [out] r owns z. */
int gdr_road_iso(const char *name, double gd0, double n_lo, double n_hi, uint64_t seed,
                 double x0, double length, gdr_road *r);
/* The same realisation (its left track bit for bit) with a right track at track_width b >= 0
 * (b = 0: none, both tracks the left one): Z_R(n) = gamma Z_L(n) + sqrt(1 - gamma^2) Z_B(n),
 * Z_B of independent phases (a second generator stream of the seed), so that each track has the
 * class's PSD and their coherence is gamma(n) = gdr_iso_coherence(n, b). */
int gdr_road_iso_tracks(const char *name, double gd0, double n_lo, double n_hi, uint64_t seed,
                        double x0, double length, double b, gdr_road *r);

/* Profile from a CSV file "x_m,z_m" or "x_m,z_left_m,z_right_m" (every point the same number
 * of fields; the third column is the right wheel track) (a first line that does not start like a number is a
 * header; '#' lines are comments), x increasing, two decimal numbers a line (deck.h rules),
 * |z| <= GDR_ROAD_PROFILE_ZMAX; resampled linearly to the smallest spacing (>= 1 mm).
 * GDR_ERR_IO / GDR_ERR_PARSE name the file and line. */
int gdr_road_profile_csv(const char *name, const char *path, gdr_road *r);

/* Free the samples (accepts a road without samples). */
void gdr_road_free(gdr_road *r);

/* Elevation r(x) [m] and its slope dr/dx [-] (piecewise linear between samples) on the left
 * track (right = 0) or the right one (right = 1; the left one where the road has no other). */
static inline void gdr_road_eval_track(const gdr_road *rd, int right, double x, double *r,
                                       double *slope)
{
  if (rd->type == GDR_ROAD_SMOOTH) {
    *r = 0.0;
    *slope = 0.0;
    return;
  }
  if (rd->type == GDR_ROAD_SINE) {
    double k = 6.283185307179586 / rd->wavelength;
    double s = sin(k * x), c = cos(k * x);
    *r = rd->amplitude * s;
    *slope = rd->amplitude * k * c;
    return;
  }
  double u = (x - rd->x0) / rd->dx;
  if (!(fabs(u) < 4e18)) {
    *r = 0.0; /* far outside any grid (or NaN) */
    *slope = 0.0;
    return;
  }
  long i = (long)u; /* floor without a libm call (truncation, then one down for u < 0) */
  if ((double)i > u) {
    i--;
  }
  double t = u - (double)i;
  if (rd->periodic) {
    if (i < 0 || i >= rd->n) {
      i %= rd->n;
      if (i < 0) {
        i += rd->n;
      }
    }
  } else if (i < 0 || i >= rd->n - 1) {
    *r = 0.0;
    *slope = 0.0;
    return;
  }
  long j = i + 1 < rd->n ? i + 1 : 0;
  const double *zz = right && rd->z2 ? rd->z2 : rd->z;
  double z0 = zz[i], z1 = zz[j];
  *r = rd->gain * (z0 + t * (z1 - z0));
  *slope = rd->gain * (z1 - z0) / rd->dx;
}

static inline void gdr_road_eval(const gdr_road *rd, double x, double *r, double *slope)
{
  gdr_road_eval_track(rd, 0, x, r, slope);
}

#endif

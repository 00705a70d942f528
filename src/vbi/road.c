/* road.c — road profiles: ISO 8608:2016 random realisations (its class means) by the spectral
 * representation (Shinozuka & Deodatis, Appl. Mech. Rev. 44, 1991) through an FFTW3
 * complex-to-real transform, smooth, sinusoidal and CSV profiles; PRNG xoshiro256** with
 * splitmix64 seeding (Blackman & Vigna 2018, public domain). */
#include "girder/road.h"

#include <ctype.h>
#include <errno.h>
#include <fftw3.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "girder/beam.h" /* GDR_PI */
#include "girder/deck.h"
#include "girder/error.h"

/* FFTW planning is not thread-safe, executing a plan is (new-array execute). Plans are made
 * once per length and kept for the life of the process (still reachable, not leaked). */
static pthread_mutex_t plan_lock = PTHREAD_MUTEX_INITIALIZER;
#define PLAN_CACHE 8
static fftw_plan plan_cache[PLAN_CACHE];
static long plan_len[PLAN_CACHE];

static fftw_plan c2r_plan(long n, fftw_complex *X, double *z)
{
  fftw_plan p = NULL;
  pthread_mutex_lock(&plan_lock);
  for (int i = 0; i < PLAN_CACHE && !p; i++) {
    if (plan_len[i] == n) {
      p = plan_cache[i];
    }
  }
  if (!p) {
    p = fftw_plan_dft_c2r_1d((int)n, X, z, FFTW_ESTIMATE);
    for (int i = 0; i < PLAN_CACHE; i++) {
      if (plan_len[i] == 0) {
        plan_len[i] = n;
        plan_cache[i] = p;
        break;
      }
    }
  }
  pthread_mutex_unlock(&plan_lock);
  return p;
}

static uint64_t splitmix64(uint64_t *x)
{
  uint64_t z = (*x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

void gdr_rng_seed(gdr_rng *g, uint64_t seed)
{
  uint64_t x = seed;
  for (int i = 0; i < 4; i++) {
    g->s[i] = splitmix64(&x);
  }
}

static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

uint64_t gdr_rng_next(gdr_rng *g)
{
  uint64_t *s = g->s;
  uint64_t result = rotl(s[1] * 5, 7) * 9;
  uint64_t t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl(s[3], 45);
  return result;
}

double gdr_rng_uniform(gdr_rng *g) { return (double)(gdr_rng_next(g) >> 11) * 0x1.0p-53; }

double gdr_iso_class_gd0(char cls)
{
  int c = toupper((unsigned char)cls);
  if (c < 'A' || c > 'H') {
    return 0.0;
  }
  return 16e-6 * pow(4.0, c - 'A');
}

double gdr_iso_sigma(double gd0, double n1, double n2)
{
  return sqrt(gd0 * GDR_ISO_N0 * GDR_ISO_N0 * (1.0 / n1 - 1.0 / n2));
}

static void set_name(gdr_road *r, const char *name)
{
  memset(r, 0, sizeof *r);
  snprintf(r->name, sizeof r->name, "%s", name ? name : "");
  r->gain = 1.0;
}

void gdr_road_smooth(const char *name, gdr_road *r)
{
  set_name(r, name);
  r->type = GDR_ROAD_SMOOTH;
}

int gdr_road_sine(const char *name, double amplitude, double wavelength, gdr_road *r)
{
  set_name(r, name);
  GDR_CHECK(wavelength > 0.0 && isfinite(amplitude), GDR_ERR_ARG,
            "road %s: sine wavelength must be positive, got %g m", r->name, wavelength);
  r->type = GDR_ROAD_SINE;
  r->amplitude = amplitude;
  r->wavelength = wavelength;
  return 0;
}

/* Modified Bessel function K_1(x), x > 0: the polynomial approximations 9.8.3, 9.8.7 and 9.8.8
 * of Abramowitz & Stegun (1964), absolute error below 2.2e-7 of x^(1/2) e^x K_1(x). */
static double bessel_k1(double x)
{
  if (x <= 2.0) {
    double t = x / 3.75, t2 = t * t;
    double i1 = x * (0.5 + t2 * (0.87890594 + t2 * (0.51498869 + t2 * (0.15084934 + t2 *
                (0.02658733 + t2 * (0.00301532 + t2 * 0.00032411))))));
    double y = 0.25 * x * x;
    double p = 1.0 + y * (0.15443144 + y * (-0.67278579 + y * (-0.18156897 + y *
               (-0.01919402 + y * (-0.00110404 + y * -0.00004686)))));
    return (x * log(0.5 * x) * i1 + p) / x;
  }
  double y = 2.0 / x;
  double p = 1.25331414 + y * (0.23498619 + y * (-0.03655620 + y * (0.01504268 + y *
             (-0.00780353 + y * (0.00325614 + y * -0.00068245)))));
  return p * exp(-x) / sqrt(x);
}

double gdr_iso_coherence(double n, double b)
{
  double k = 2.0 * GDR_PI * fabs(n) * b;
  if (k < 1e-300) {
    return 1.0;
  }
  if (k > 700.0) {
    return 0.0;
  }
  double g = k * bessel_k1(k);
  return g > 1.0 ? 1.0 : g;
}

/* One track's spectrum on X (n / 2 + 1 terms, spacing dn): the left track's phases from seed's
 * stream; right: gamma times that plus sqrt(1 - gamma^2) times the same amplitudes with the
 * phases of a second stream. */
static void iso_spectrum(fftw_complex *X, long n, double dn, double gd0, double n_lo,
                         double n_hi, uint64_t seed, double b, int right)
{
  gdr_rng g, h;
  gdr_rng_seed(&g, seed);
  gdr_rng_seed(&h, seed ^ 0x6a09e667f3bcc909ULL);
  for (long k = 0; k <= n / 2; k++) {
    X[k][0] = 0.0;
    X[k][1] = 0.0;
    double nk = (double)k * dn;
    if (k == 0 || k == n / 2 || nk < n_lo || nk > n_hi) {
      continue;
    }
    double ratio = GDR_ISO_N0 / nk;
    double amp = sqrt(2.0 * gd0 * ratio * ratio * dn);
    double ph = 2.0 * GDR_PI * gdr_rng_uniform(&g);
    /* c2r sums X_k e^{+i..} and its conjugate: half the amplitude on each */
    X[k][0] = 0.5 * amp * cos(ph);
    X[k][1] = 0.5 * amp * sin(ph);
    if (right) {
      double c = gdr_iso_coherence(nk, b), s = sqrt(fmax(0.0, 1.0 - c * c));
      double pb = 2.0 * GDR_PI * gdr_rng_uniform(&h);
      X[k][0] = c * X[k][0] + s * 0.5 * amp * cos(pb);
      X[k][1] = c * X[k][1] + s * 0.5 * amp * sin(pb);
    }
  }
}

int gdr_road_iso(const char *name, double gd0, double n_lo, double n_hi, uint64_t seed,
                 double x0, double length, gdr_road *r)
{
  return gdr_road_iso_tracks(name, gd0, n_lo, n_hi, seed, x0, length, 0.0, r);
}

int gdr_road_iso_tracks(const char *name, double gd0, double n_lo, double n_hi, uint64_t seed,
                        double x0, double length, double b, gdr_road *r)
{
  set_name(r, name);
  GDR_CHECK(gd0 > 0.0 && isfinite(gd0), GDR_ERR_ARG, "road %s: G_d(n0) must be positive, got %g",
            r->name, gd0);
  GDR_CHECK(n_lo > 0.0 && n_hi > n_lo, GDR_ERR_ARG,
            "road %s: band must satisfy 0 < n1 < n2, got %g, %g cycle/m", r->name, n_lo, n_hi);
  GDR_CHECK(length > 0.0, GDR_ERR_ARG, "road %s: length must be positive", r->name);
  GDR_CHECK(b >= 0.0 && isfinite(b), GDR_ERR_ARG,
            "road %s: track width must not be negative, got %g m", r->name, b);
  double dx = 1.0 / (4.0 * n_hi);
  double period = fmax(length, 2.0 / n_lo);
  long n = 16;
  while ((double)n * dx < period) {
    n *= 2;
  }
  GDR_CHECK(n <= (1L << 26), GDR_ERR_ARG, "road %s: %ld samples needed; band too wide", r->name,
            n);
  double *z = fftw_malloc(sizeof(double) * (size_t)n);
  fftw_complex *X = fftw_malloc(sizeof(fftw_complex) * (size_t)(n / 2 + 1));
  const int have = z && X;
  if (!have) {
    fftw_free(z);
    fftw_free(X);
  }
  GDR_CHECK(have, GDR_ERR_NOMEM, "road %s: no memory for %ld samples", r->name, n);
  fftw_plan p = c2r_plan(n, X, z);
  int cached = 0;
  pthread_mutex_lock(&plan_lock);
  for (int i = 0; i < PLAN_CACHE; i++) {
    cached |= plan_len[i] == n && plan_cache[i] == p;
  }
  pthread_mutex_unlock(&plan_lock);
  double dn = 1.0 / ((double)n * dx);
  int ntrack = b > 0.0 ? 2 : 1, ok = 1;
  for (int t = 0; t < ntrack; t++) {
    iso_spectrum(X, n, dn, gd0, n_lo, n_hi, seed, b, t);
    fftw_execute_dft_c2r(p, X, z);
    double *dst = malloc(sizeof(double) * (size_t)n);
    if (dst) {
      memcpy(dst, z, sizeof(double) * (size_t)n);
    }
    ok = ok && dst;
    *(t == 0 ? &r->z : &r->z2) = dst;
  }
  if (!cached) {
    pthread_mutex_lock(&plan_lock);
    fftw_destroy_plan(p);
    pthread_mutex_unlock(&plan_lock);
  }
  fftw_free(X);
  fftw_free(z);
  if (!ok) {
    gdr_road_free(r);
  }
  GDR_CHECK(ok, GDR_ERR_NOMEM, "road %s: no memory", r->name);
  r->type = GDR_ROAD_ISO;
  r->gd0 = gd0;
  r->n_lo = n_lo;
  r->n_hi = n_hi;
  r->seed = seed;
  r->track_width = b;
  r->x0 = x0;
  r->dx = dx;
  r->n = (int)n;
  r->periodic = 1;
  return 0;
}

/* One line of a profile file: 2 or 3 (its fields) with the point in *x, z[0] (left track) and
 * z[1] (right track, = z[0] on a line of two fields); 0 for a blank line, a comment or the
 * header (a first line that does not start like a number); a parse error otherwise. The fields
 * are decimal numbers as in a deck (deck.h): a fourth field, a hexadecimal number or an
 * elevation beyond GDR_ROAD_PROFILE_ZMAX is an error, not a point read wrongly. */
static int profile_point(const char *path, int lineno, size_t npoints, const char *line,
                         double *x, double *z)
{
  const char *p = line;
  while (isspace((unsigned char)*p)) {
    p++;
  }
  if (*p == '\0' || *p == '#') {
    return 0;
  }
  if (!strchr("0123456789+-.", *p)) {
    GDR_CHECK(npoints == 0 && lineno == 1, GDR_ERR_PARSE,
              "%s:%d: road profile: expected 'x_m,z_m' or 'x_m,z_left_m,z_right_m'", path,
              lineno);
    return 0; /* header */
  }
  char buf[512];
  snprintf(buf, sizeof buf, "%s", p);
  char *f[4] = {buf, NULL, NULL, NULL};
  int nf = 1;
  for (char *q = buf; *q && nf < 4; q++) {
    if (*q == ',') {
      *q = '\0';
      f[nf++] = q + 1;
    }
  }
  int ok = nf == 2 || nf == 3;
  double v[3] = {0};
  for (int i = 0; i < nf && ok; i++) {
    ok = gdr_parse_double(f[i], &v[i]) == 0;
  }
  GDR_CHECK(ok, GDR_ERR_PARSE,
            "%s:%d: road profile: expected 'x_m,z_m' or 'x_m,z_left_m,z_right_m', two or three "
            "decimal numbers", path, lineno);
  *x = v[0];
  z[0] = v[1];
  z[1] = nf == 3 ? v[2] : v[1];
  for (int i = 0; i < 2; i++) {
    GDR_CHECK(fabs(z[i]) <= GDR_ROAD_PROFILE_ZMAX, GDR_ERR_PARSE,
              "%s:%d: road profile: elevation %g m is beyond the limit of %g m (a profile is "
              "the roughness about the road's line, not levels)",
              path, lineno, z[i], GDR_ROAD_PROFILE_ZMAX);
  }
  return nf;
}

/* The points of profile file f (named path), x increasing, with the left and right elevations
 * of point i at zs[2i], zs[2i + 1]. [out] *xs_out, *zs_out malloc'd, *n_out points, *ncol_out
 * their fields (2 or 3, the same on every line). */
static int profile_read(FILE *f, const char *path, double **xs_out, double **zs_out,
                        size_t *n_out, int *ncol_out)
{
  size_t cap = 1024, n = 0;
  double *xs = malloc(sizeof(double) * cap), *zs = malloc(2 * sizeof(double) * cap);
  int rc = 0, lineno = 0, ncol = 0;
  char line[512];
  GDR_CHECK_GOTO(rc, fail, xs && zs, GDR_ERR_NOMEM, "road profile: no memory");
  while (fgets(line, sizeof line, f)) {
    lineno++;
    double x = 0.0, z[2] = {0.0, 0.0};
    GDR_CALL_GOTO(rc, fail, profile_point(path, lineno, n, line, &x, z));
    if (rc == 0) {
      continue;
    }
    GDR_CHECK_GOTO(rc, fail, ncol == 0 || rc == ncol, GDR_ERR_PARSE,
                   "%s:%d: road profile: %d fields, the points before have %d (x and one "
                   "elevation, or x and the left and right tracks' on every line)", path,
                   lineno, rc, ncol);
    ncol = rc;
    rc = 0;
    GDR_CHECK_GOTO(rc, fail, n == 0 || x > xs[n - 1], GDR_ERR_PARSE,
                   "%s:%d: road profile: x must increase (%g after %g)", path, lineno, x,
                   xs[n - 1]);
    if (n == cap) {
      cap *= 2;
      double *nx = realloc(xs, sizeof(double) * cap), *nz = realloc(zs, 2 * sizeof(double) * cap);
      xs = nx ? nx : xs;
      zs = nz ? nz : zs;
      GDR_CHECK_GOTO(rc, fail, nx && nz, GDR_ERR_NOMEM, "road profile: no memory");
    }
    xs[n] = x;
    zs[2 * n] = z[0];
    zs[2 * n + 1] = z[1];
    n++;
  }
  *xs_out = xs;
  *zs_out = zs;
  *n_out = n;
  *ncol_out = ncol;
  return 0;
fail:
  free(xs);
  free(zs);
  return rc;
}

/* r's samples: the n points resampled at their smallest spacing (at least 1 mm), linearly
 * between points; the right track too when the file has one (ncol 3) */
static int profile_resample(const char *path, const double *xs, const double *zs, size_t n,
                            int ncol, gdr_road *r)
{
  double h = INFINITY;
  for (size_t i = 1; i < n; i++) {
    h = fmin(h, xs[i] - xs[i - 1]);
  }
  h = fmax(h, 1e-3);
  long m = (long)floor((xs[n - 1] - xs[0]) / h + 1e-9) + 1;
  GDR_CHECK(m <= (1L << 26), GDR_ERR_PARSE, "%s: road profile too long for its spacing", path);
  r->z = malloc(sizeof(double) * (size_t)m);
  r->z2 = ncol == 3 ? malloc(sizeof(double) * (size_t)m) : NULL;
  if (!r->z || (ncol == 3 && !r->z2)) {
    gdr_road_free(r);
  }
  GDR_CHECK(r->z, GDR_ERR_NOMEM, "road profile: no memory");
  size_t k = 0;
  for (long i = 0; i < m; i++) {
    double x = xs[0] + (double)i * h;
    while (k + 2 < n && xs[k + 1] < x) {
      k++;
    }
    double t = (x - xs[k]) / (xs[k + 1] - xs[k]);
    t = fmin(fmax(t, 0.0), 1.0);
    r->z[i] = zs[2 * k] + t * (zs[2 * k + 2] - zs[2 * k]);
    if (r->z2) {
      r->z2[i] = zs[2 * k + 1] + t * (zs[2 * k + 3] - zs[2 * k + 1]);
    }
  }
  r->type = GDR_ROAD_PROFILE;
  r->x0 = xs[0];
  r->dx = h;
  r->n = (int)m;
  r->periodic = 0;
  return 0;
}

int gdr_road_profile_csv(const char *name, const char *path, gdr_road *r)
{
  set_name(r, name);
  FILE *f = fopen(path, "r");
  GDR_CHECK(f != NULL, GDR_ERR_IO, "road %s: cannot open profile '%s': %s", r->name, path,
            strerror(errno));
  double *xs = NULL, *zs = NULL;
  size_t n = 0;
  int ncol = 0;
  int rc = profile_read(f, path, &xs, &zs, &n, &ncol);
  fclose(f);
  GDR_CALL(rc);
  GDR_CHECK_GOTO(rc, done, n >= 2, GDR_ERR_PARSE, "%s: road profile needs at least two points",
                 path);
  GDR_CALL_GOTO(rc, done, profile_resample(path, xs, zs, n, ncol, r));
done:
  free(xs);
  free(zs);
  return rc;
}

void gdr_road_free(gdr_road *r)
{
  if (r) {
    free(r->z);
    free(r->z2);
    r->z = NULL;
    r->z2 = NULL;
    r->n = 0;
  }
}

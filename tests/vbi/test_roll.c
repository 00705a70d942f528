/* test_roll.c — vehicles that roll and the road's two wheel tracks: the planar limit (a
 * symmetric rolling vehicle on identical tracks moves as the planar one, its wheel forces the
 * halves of the axle's), the static roll angle and the wheel loads of a rigid vehicle on a
 * twisted and on a warped road against a rigid-plate fit computed here, the two-track
 * coherence against K_1 by quadrature and against an ensemble of realisations, profiles of
 * three columns, and the errors of the vehicle's deck card. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "girder/deck.h"
#include "girder/error.h"
#include "girder/vbi.h"
#include "girder/vbi_deck.h"
#include "../testutil.h"

#define SPAN 40.0
#define TRACK 2.0

/* a two-axle truck; roll: the same with both wheels of an axle each half of its axle */
static void two_axle(int roll, double ks_scale, gdr_vehicle *v)
{
  gdr_body_spec body = {15000, 40000, 2.0};
  gdr_axle_spec ax[2] = {{0.0, 0, 700, 1e6, 1e4, 2e6, 1e3}, {5.0, 0, 900, 1.3e6, 1.2e4, 2.4e6, 1e3}};
  if (!roll) {
    ck_assert_int_eq(gdr_vehicle_rigid_bodies("T2", 1, &body, 0.0, 2, ax, v), 0);
    return;
  }
  gdr_roll_spec r = {.track = TRACK, .spring_track = 1.2, .roll_inertia = {9000, 0}};
  for (int a = 0; a < 2; a++) {
    ax[a].ks *= 0.5 * ks_scale;
    ax[a].cs *= 0.5;
    ax[a].kt *= 0.5;
    ax[a].ct *= 0.5;
    double q[4] = {ax[a].ks, ax[a].cs, ax[a].kt, ax[a].ct};
    memcpy(r.right[a], q, sizeof q);
  }
  ck_assert_int_eq(gdr_vehicle_rigid_bodies_roll("T2R", 1, &body, 0.0, 2, ax, &r, v), 0);
}

/* a five-axle tractor-semitrailer, planar or rolling as two_axle */
static void hgv(int roll, gdr_vehicle *v)
{
  gdr_body_spec bodies[2] = {{9000, 20000, 2.9}, {18000, 250000, 8.0167}};
  gdr_axle_spec a5[5];
  const double off[5] = {0.0, 3.5, 4.8, 10.9, 12.2};
  for (int i = 0; i < 5; i++) {
    a5[i] = (gdr_axle_spec){off[i], i < 3 ? 0 : 1, 1200, 850e3, 18e3, 1400e3, 2.8e3};
  }
  if (!roll) {
    ck_assert_int_eq(gdr_vehicle_rigid_bodies("HGV", 2, bodies, 3.35, 5, a5, v), 0);
    return;
  }
  gdr_roll_spec r = {.track = TRACK, .spring_track = 1.0, .roll_inertia = {6000, 30000}};
  for (int i = 0; i < 5; i++) {
    a5[i].ks *= 0.5;
    a5[i].cs *= 0.5;
    a5[i].kt *= 0.5;
    a5[i].ct *= 0.5;
    double q[4] = {a5[i].ks, a5[i].cs, a5[i].kt, a5[i].ct};
    memcpy(r.right[i], q, sizeof q);
  }
  ck_assert_int_eq(gdr_vehicle_rigid_bodies_roll("HGVR", 2, bodies, 3.35, 5, a5, &r, v), 0);
}

/* what a run's observer keeps: every step's contact forces and modal displacements */
typedef struct trace {
  long n, cap;
  int nc, N;
  double *f, *q, *y;
  int ny;
} trace;

static void trace_observe(void *ctx, const gdr_vbi_state *s)
{
  trace *t = ctx;
  if (t->n >= t->cap) {
    return;
  }
  t->nc = s->ncontact;
  t->N = s->nmodes;
  t->ny = s->ny;
  memcpy(t->f + (size_t)t->n * 16, s->force, sizeof(double) * (size_t)s->ncontact);
  memcpy(t->q + (size_t)t->n * 10, s->q, sizeof(double) * (size_t)s->nmodes);
  memcpy(t->y + (size_t)t->n * 24, s->y, sizeof(double) * (size_t)s->ny);
  t->n++;
}

static void trace_init(trace *t, long cap)
{
  memset(t, 0, sizeof *t);
  t->cap = cap;
  t->f = calloc((size_t)cap * 16, sizeof(double));
  t->q = calloc((size_t)cap * 10, sizeof(double));
  t->y = calloc((size_t)cap * 24, sizeof(double));
  ck_assert(t->f && t->q && t->y);
}

static void trace_free(trace *t)
{
  free(t->f);
  free(t->q);
  free(t->y);
}

static void run_traced(const gdr_vehicle *v, const gdr_road *road, double speed, trace *t,
                       gdr_vbi_result *res)
{
  gdr_beam b;
  ck_assert_int_eq(gdr_beam_init(SPAN, 1.648e11, 9480.0, 0.02, 10, &b), 0);
  gdr_vbi_traffic tr = {v, speed, 0.0, 0.0, 0.0};
  gdr_vbi_case c;
  memset(&c, 0, sizeof c);
  c.beam = &b;
  c.road = road;
  c.ntraffic = 1;
  c.traffic = &tr;
  c.dt = 0.002;
  c.free_time = 0.5;
  c.approach = 50.0;
  c.observe = trace_observe;
  c.ctx = t;
  ck_assert_int_eq(gdr_vbi_run(&c, res), 0);
}

/* the planar limit: same modal history, wheel forces the halves of the axle forces */
static void check_planar_limit(const gdr_vehicle *planar, const gdr_vehicle *rolling)
{
  ck_assert_int_eq(rolling->naxles, 2 * planar->naxles);
  ck_assert_int_eq(rolling->rolls, 1);
  for (int a = 0; a < planar->naxles; a++) {
    ck_assert_double_eq_tol(rolling->static_load[2 * a], 0.5 * planar->static_load[a],
                            1e-9 * planar->static_load[a]);
    ck_assert_double_eq_tol(rolling->static_load[2 * a + 1], 0.5 * planar->static_load[a],
                            1e-9 * planar->static_load[a]);
  }
  gdr_road road;
  ck_assert_int_eq(gdr_road_iso("B", gdr_iso_class_gd0('C'), 0.01, 10.0, 7, -120.0, 300.0, &road),
                   0);
  trace tp, tr;
  trace_init(&tp, 20000);
  trace_init(&tr, 20000);
  gdr_vbi_result rp, rr;
  run_traced(planar, &road, 25.0, &tp, &rp);
  run_traced(rolling, &road, 25.0, &tr, &rr);
  ck_assert_int_eq(tp.n, tr.n);
  double fpk = 0.0, qmax = 0.0, df = 0.0, dq = 0.0;
  for (long n = 0; n < tp.n; n++) {
    for (int a = 0; a < planar->naxles; a++) {
      double fp = tp.f[n * 16 + a], fr = tr.f[n * 16 + 2 * a] + tr.f[n * 16 + 2 * a + 1];
      fpk = fmax(fpk, fabs(fp));
      df = fmax(df, fabs(fp - fr));
      /* no roll on identical tracks: the two wheels of an axle carry the same */
      ck_assert_double_eq_tol(tr.f[n * 16 + 2 * a], tr.f[n * 16 + 2 * a + 1],
                              1e-9 * planar->static_load[a]);
    }
    for (int j = 0; j < tp.N; j++) {
      qmax = fmax(qmax, fabs(tp.q[n * 10 + j]));
      dq = fmax(dq, fabs(tp.q[n * 10 + j] - tr.q[n * 10 + j]));
    }
  }
  ck_assert_msg(df <= 1e-9 * fpk && dq <= 1e-9 * qmax, "planar limit: forces %g of %g N, q %g of %g",
                df, fpk, dq, qmax);
  ck_assert_double_eq_tol(rr.max_w, rp.max_w, 1e-10 * rp.max_w);
  ck_assert_double_eq_tol(rr.daf_w, rp.daf_w, 1e-10);
  ck_assert_double_eq_tol(2.0 * rr.min_force, rp.min_force, 1e-8 * rp.min_force);
  trace_free(&tp);
  trace_free(&tr);
  gdr_road_free(&road);
}

START_TEST(test_planar_limit_two_axle)
{
  gdr_vehicle p, r;
  two_axle(0, 1.0, &p);
  two_axle(1, 1.0, &r);
  ck_assert_int_eq(r.ndof, 3 + 4);
  check_planar_limit(&p, &r);
}
END_TEST

START_TEST(test_planar_limit_semitrailer)
{
  gdr_vehicle p, r;
  hgv(0, &p);
  hgv(1, &r);
  ck_assert_int_eq(r.ndof, 4 + 10);
  check_planar_limit(&p, &r);
}
END_TEST

/* a profile of x, left and right elevations: right = h for x >= xr (linear over 0.2 m), all
 * of it for xr < -400 */
static void write_step_profile(const char *path, double xr, double h)
{
  char text[512];
  if (xr < -400.0) {
    snprintf(text, sizeof text, "x_m,z_left_m,z_right_m\n-400,0,%.17g\n400,0,%.17g\n", h, h);
  } else {
    snprintf(text, sizeof text,
             "x_m,z_left_m,z_right_m\n-400,0,0\n%.17g,0,0\n%.17g,0,%.17g\n400,0,%.17g\n",
             xr - 0.1, xr + 0.1, h, h);
  }
  ck_assert_int_eq(tu_write_file(path, text), 0);
}

/* Static state of a rigid vehicle (suspension 1e6 times the tyres) on wheels raised by r[i]:
 * the tyres (equal, kt) carry the weight as a rigid plate does, the plate z + x theta + e phi
 * (downwards) fitted to -r by least squares (equal springs), here by its normal equations. */
static void plate_fit(int n, const double *x, const double *e, const double *r, double *zpf)
{
  double A[3][4] = {{0}};
  for (int i = 0; i < n; i++) {
    double g[3] = {1.0, x[i], e[i]};
    for (int a = 0; a < 3; a++) {
      for (int b = 0; b < 3; b++) {
        A[a][b] += g[a] * g[b];
      }
      A[a][3] += g[a] * -r[i];
    }
  }
  for (int k = 0; k < 3; k++) { /* Gauss-Jordan, no pivoting needed (SPD) */
    for (int i = 0; i < 3; i++) {
      if (i != k) {
        double f = A[i][k] / A[k][k];
        for (int j = 0; j < 4; j++) {
          A[i][j] -= f * A[k][j];
        }
      }
    }
  }
  for (int k = 0; k < 3; k++) {
    zpf[k] = A[k][3] / A[k][k];
  }
}

static void check_static_roll(double xr, const char *what)
{
  const char *dir = tu_scratch_dir("roll");
  char path[1024];
  snprintf(path, sizeof path, "%s/twist.csv", dir);
  const double h = 0.02;
  write_step_profile(path, xr, h);
  gdr_road road;
  ck_assert_int_eq(gdr_road_profile_csv("TWIST", path, &road), 0);
  ck_assert_ptr_nonnull(road.z2);
  /* rigid suspension: ks 1e6 times the tyres', equal tyres left and right */
  gdr_body_spec body = {15000, 40000, 2.5};
  gdr_axle_spec ax[2] = {{0.0, 0, 700, 1e12, 0, 1e6, 0}, {5.0, 0, 700, 1e12, 0, 1e6, 0}};
  gdr_roll_spec rs = {.track = TRACK, .spring_track = 1.0, .roll_inertia = {9000, 0}};
  for (int a = 0; a < 2; a++) {
    double q[4] = {1e12, 0, 1e6, 0};
    memcpy(rs.right[a], q, sizeof q);
  }
  gdr_vehicle v;
  ck_assert_int_eq(gdr_vehicle_rigid_bodies_roll("R", 1, &body, 0.0, 2, ax, &rs, &v), 0);
  trace t;
  trace_init(&t, 3);
  gdr_vbi_result res;
  run_traced(&v, &road, 20.0, &t, &res);
  /* the first state: static equilibrium on the road where the vehicle starts */
  double xw[4], e[4], r[4];
  for (int i = 0; i < 4; i++) {
    xw[i] = -50.0 - v.axle_offset[i];
    e[i] = v.lateral[i];
    double sl;
    gdr_road_eval_track(&road, e[i] < 0.0, xw[i], &r[i], &sl);
  }
  double zpf[3];
  /* the plate's pitch is about the CG: positions relative to it, behind positive */
  double xc[4];
  for (int i = 0; i < 4; i++) {
    xc[i] = v.axle_offset[i] - body.cg;
  }
  plate_fit(4, xc, e, r, zpf);
  const double *y = t.y; /* z, theta, phi of the body, then the wheel ends */
  ck_assert_msg(fabs(y[2] - zpf[2]) <= 1e-5 * fabs(zpf[2]), "%s: roll %.9g, plate %.9g", what,
                y[2], zpf[2]);
  ck_assert_msg(fabs(y[0] - zpf[0]) <= 1e-5 * fabs(zpf[0]) + 1e-12, "%s: bounce %.9g, plate %.9g",
                what, y[0], zpf[0]);
  for (int i = 0; i < 4; i++) {
    double dz = zpf[0] + xc[i] * zpf[1] + e[i] * zpf[2] + r[i]; /* tyre compression */
    double F = v.static_load[i] + 1e6 * dz;
    ck_assert_msg(fabs(t.f[i] - F) <= 1e-5 * v.static_load[i], "%s: wheel %d %.9g N, plate %.9g",
                  what, i, t.f[i], F);
  }
  trace_free(&t);
  gdr_road_free(&road);
}

START_TEST(test_static_roll_twisted_road)
{
  /* the right track raised by h under the whole vehicle: it rolls rigidly by h / track, the
   * wheel loads are the static ones */
  check_static_roll(-500.0, "twisted");
  /* the right track raised under the front axle only (a warped road): the diagonal pair of
   * wheels carries kt h / 4 more */
  check_static_roll(-52.5, "warped");
}
END_TEST

/* K_1(x) = int_0^inf exp(-x cosh t) cosh t dt by the trapezoidal rule (exponentially
 * convergent for this integrand) */
static double k1_quadrature(double x)
{
  double s = 0.0, h = 1e-3;
  for (int i = 0; i < 40000; i++) {
    double t = h * i, v = exp(-x * cosh(t)) * cosh(t);
    s += (i == 0 ? 0.5 : 1.0) * v;
    if (v < 1e-300) {
      break;
    }
  }
  return s * h;
}

START_TEST(test_coherence_function)
{
  const double B = 2.0;
  ck_assert_double_eq(gdr_iso_coherence(0.0, B), 1.0);
  ck_assert_double_eq(gdr_iso_coherence(0.3, 0.0), 1.0);
  double prev = 1.0;
  for (double n = 0.005; n < 5.0; n *= 1.3) {
    double k = 2.0 * 3.141592653589793 * n * B, g = gdr_iso_coherence(n, B);
    ck_assert_msg(fabs(g - k * k1_quadrature(k)) < 3e-7, "n %g: %.9g vs %.9g", n, g,
                  k * k1_quadrature(k));
    ck_assert(g <= prev);
    prev = g;
  }
}
END_TEST

/* direct DFT coefficient of z (n samples) at bin k */
static void dft(const double *z, long n, long k, double *re, double *im)
{
  double a = 0.0, b = 0.0;
  for (long i = 0; i < n; i++) {
    double ph = 2.0 * 3.141592653589793 * (double)(k * i % n) / (double)n;
    a += z[i] * cos(ph);
    b -= z[i] * sin(ph);
  }
  *re = a;
  *im = b;
}

START_TEST(test_two_tracks_ensemble)
{
  const double B = 2.0, gd0 = gdr_iso_class_gd0('B');
  gdr_road one, two;
  /* the left track is the one-track realisation bit for bit */
  ck_assert_int_eq(gdr_road_iso("L", gd0, 0.01, 1.0, 11, -50.0, 100.0, &one), 0);
  ck_assert_int_eq(gdr_road_iso_tracks("L", gd0, 0.01, 1.0, 11, -50.0, 100.0, B, &two), 0);
  ck_assert_int_eq(one.n, two.n);
  ck_assert_int_eq(memcmp(one.z, two.z, sizeof(double) * (size_t)one.n), 0);
  ck_assert_ptr_null(one.z2);
  ck_assert_ptr_nonnull(two.z2);
  double dn = 1.0 / ((double)two.n * two.dx);
  gdr_road_free(&one);
  gdr_road_free(&two);
  /* ensemble over seeds and 24 neighbouring bins of two bands: the real coherence
   * Re<Z_L Z_R*> / sqrt(<|Z_L|^2><|Z_R|^2>) and the PSD ratio <|Z_R|^2> / <|Z_L|^2> */
  const double band[2] = {0.08, 0.25};
  for (int b = 0; b < 2; b++) {
    long k0 = (long)(band[b] / dn);
    double cr = 0.0, sl = 0.0, sr = 0.0, gsum = 0.0;
    for (unsigned s = 1; s <= 250; s++) {
      ck_assert_int_eq(gdr_road_iso_tracks("E", gd0, 0.01, 1.0, s, -50.0, 100.0, B, &two), 0);
      for (long k = k0; k < k0 + 24; k++) {
        double lr, li, rr, ri;
        dft(two.z, two.n, k, &lr, &li);
        dft(two.z2, two.n, k, &rr, &ri);
        cr += lr * rr + li * ri;
        sl += lr * lr + li * li;
        sr += rr * rr + ri * ri;
        /* the estimate weighs each bin by its power: so does the model's mean */
        gsum += gdr_iso_coherence((double)k * dn, B) * (lr * lr + li * li);
      }
      gdr_road_free(&two);
    }
    double gam = cr / sqrt(sl * sr), want = gsum / sl;
    /* 6,000 samples: the estimate's standard deviation is about (1 - gamma^2) / sqrt(6000)
     * <= 0.013; 4 of them */
    ck_assert_msg(fabs(gam - want) < 4.0 * (1.0 - want * want) / sqrt(6000.0) + 1e-3,
                  "band %g cycle/m: coherence %.4f, model %.4f", band[b], gam, want);
    ck_assert_msg(fabs(sr / sl - 1.0) < 0.08, "band %g: PSD ratio %.4f", band[b], sr / sl);
  }
  /* no width: identical tracks */
  ck_assert_int_eq(gdr_road_iso_tracks("E", gd0, 0.01, 1.0, 3, -50.0, 100.0, 0.0, &two), 0);
  ck_assert_ptr_null(two.z2);
  double r0, r1, sl0;
  gdr_road_eval_track(&two, 0, 3.3, &r0, &sl0);
  gdr_road_eval_track(&two, 1, 3.3, &r1, &sl0);
  ck_assert_double_eq(r0, r1);
  gdr_road_free(&two);
  ck_assert_int_eq(gdr_road_iso_tracks("E", gd0, 0.01, 1.0, 3, -50.0, 100.0, -1.0, &two),
                   GDR_ERR_ARG);
  gdr_error_clear();
}
END_TEST

START_TEST(test_profile_two_tracks)
{
  const char *dir = tu_scratch_dir("roll");
  char path[1024];
  snprintf(path, sizeof path, "%s/p3.csv", dir);
  ck_assert_int_eq(tu_write_file(path, "x_m,zl_m,zr_m\n0,0,0.01\n1,0.002,0.03\n2,0,0\n"), 0);
  gdr_road r;
  ck_assert_int_eq(gdr_road_profile_csv("P3", path, &r), 0);
  ck_assert_ptr_nonnull(r.z2);
  double z, s;
  gdr_road_eval_track(&r, 0, 0.5, &z, &s);
  ck_assert_double_eq_tol(z, 0.001, 1e-12);
  gdr_road_eval_track(&r, 1, 0.5, &z, &s);
  ck_assert_double_eq_tol(z, 0.02, 1e-12);
  ck_assert_double_eq_tol(s, 0.02, 1e-9);
  gdr_road_eval(&r, 1.5, &z, &s);
  ck_assert_double_eq_tol(z, 0.001, 1e-12);
  gdr_road_free(&r);
}
END_TEST

/* A load off the centre line: the roll moment of gravity is carried by the wheels' difference,
 * sum(F_L - F_R) track / 2 = sum_b m_b g e_b, and all of it by the static loads. */
START_TEST(test_eccentric_static_loads)
{
  gdr_body_spec bodies[2] = {{9000, 20000, 2.9}, {18000, 250000, 8.0167}};
  gdr_axle_spec a5[5];
  const double off[5] = {0.0, 3.2, 4.5, 9.7, 11.0};
  gdr_roll_spec r = {.track = 2.0, .spring_track = 1.0, .roll_inertia = {6000, 30000},
                     .cg_lateral = {-0.05, 0.3}};
  for (int i = 0; i < 5; i++) {
    a5[i] = (gdr_axle_spec){off[i], i < 3 ? 0 : 1, 1200, 425e3, 9e3, 700e3, 1.4e3};
    double q[4] = {425e3, 9e3, 700e3, 1.4e3};
    memcpy(r.right[i], q, sizeof q);
  }
  gdr_vehicle v;
  ck_assert_int_eq(gdr_vehicle_rigid_bodies_roll("ECC", 2, bodies, 3.35, 5, a5, &r, &v), 0);
  double left = 0.0, right = 0.0;
  for (int w = 0; w < v.naxles; w++) {
    *(v.lateral[w] > 0.0 ? &left : &right) += v.static_load[w];
  }
  const double g = GDR_GRAVITY, W = (9000 + 18000 + 5 * 1200) * g;
  const double moment = 9000 * g * -0.05 + 18000 * g * 0.3;
  ck_assert_double_eq_tol(left + right, W, 1e-9 * W);
  ck_assert_double_eq_tol((left - right) * 0.5 * r.track, moment, 1e-9 * W);
  /* a centre of gravity outside the wheels cannot stand */
  r.cg_lateral[1] = 1.0;
  ck_assert_int_eq(gdr_vehicle_rigid_bodies_roll("ECC", 2, bodies, 3.35, 5, a5, &r, &v),
                   GDR_ERR_ARG);
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "outside the wheels"));
  gdr_error_clear();
}
END_TEST

/* history.csv of a step as a table */
static void read_history(const char *out, int step, tu_csv *t)
{
  char path[1024];
  snprintf(path, sizeof path, "%s/step-%d/history.csv", out, step);
  ck_assert_int_gt(tu_csv_read(path, t), 10);
}

/* input/verification/vbi-roll.inp: the planar limit through the deck, the two tracks */
START_TEST(test_deck_roll)
{
  const char *out = tu_run_deck("roll-deck", "input/verification/vbi-roll.inp");
  tu_csv p, r, t;
  read_history(out, 1, &p);
  read_history(out, 2, &r);
  read_history(out, 3, &t);
  ck_assert_int_eq(p.nrows, r.nrows);
  double wmax = 0.0, dw = 0.0, df = 0.0, lr = 0.0;
  for (int i = 0; i < p.nrows; i++) {
    double w = tu_csv_get(&p, i, "w_mid_m");
    wmax = fmax(wmax, fabs(w));
    dw = fmax(dw, fabs(w - tu_csv_get(&r, i, "w_mid_m")));
    for (int a = 1; a <= 5; a++) {
      char n[64], nl[64], nr[64];
      snprintf(n, sizeof n, "fc_HGV_%d_n", a);
      snprintf(nl, sizeof nl, "fc_HGVR_%dL_n", a);
      snprintf(nr, sizeof nr, "fc_HGVR_%dR_n", a);
      double F = tu_csv_get(&p, i, n), sum = tu_csv_get(&r, i, nl) + tu_csv_get(&r, i, nr);
      df = fmax(df, fabs(F - sum) / fmax(F, 1.0));
      if (i < t.nrows) {
        lr = fmax(lr, fabs(tu_csv_get(&t, i, nl) - tu_csv_get(&t, i, nr)) / fmax(F, 1.0));
      }
    }
  }
  /* the histories are printed to 9 significant digits */
  ck_assert_msg(dw <= 1e-8 * wmax, "w_mid differs by %g of %g m", dw, wmax);
  ck_assert_msg(df <= 2e-8, "axle force vs its wheels' sum: %g", df);
  /* on two tracks the wheels of an axle carry different loads */
  ck_assert_msg(lr > 0.01, "left and right wheels differ by %g of the axle load only", lr);
  tu_csv_free(&p);
  tu_csv_free(&r);
  tu_csv_free(&t);
  /* road.csv: the left track of the two-track road is the one-track road's */
  char path[1024];
  tu_csv a, b;
  snprintf(path, sizeof path, "%s/step-1/road.csv", out);
  ck_assert_int_gt(tu_csv_read(path, &a), 100);
  snprintf(path, sizeof path, "%s/step-3/road.csv", out);
  ck_assert_int_eq(tu_csv_read(path, &b), a.nrows);
  ck_assert_int_eq(b.ncols, 3);
  ck_assert_str_eq(b.header[1], "elevation_TRACKS_left_m");
  ck_assert_str_eq(b.header[2], "elevation_TRACKS_right_m");
  double dz = 0.0, dlr = 0.0;
  for (int i = 0; i < a.nrows; i++) {
    dz = fmax(dz, fabs(a.v[i * 2 + 1] - b.v[i * 3 + 1]));
    dlr = fmax(dlr, fabs(b.v[i * 3 + 1] - b.v[i * 3 + 2]));
  }
  ck_assert_double_eq(dz, 0.0);
  ck_assert(dlr > 1e-3);
  tu_csv_free(&a);
  tu_csv_free(&b);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("roll");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, test_planar_limit_two_axle);
  tcase_add_test(tc, test_planar_limit_semitrailer);
  tcase_add_test(tc, test_static_roll_twisted_road);
  tcase_add_test(tc, test_coherence_function);
  tcase_add_test(tc, test_two_tracks_ensemble);
  tcase_add_test(tc, test_profile_two_tracks);
  tcase_add_test(tc, test_eccentric_static_loads);
  tcase_add_test(tc, test_deck_roll);
  suite_add_tcase(s, tc);
  Suite *all[] = {s, NULL};
  return tu_run_suites(all);
}

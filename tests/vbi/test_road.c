/* test_road.c — ISO 8608:2016 road generator: PSD slope and level from a Welch
 * periodogram over 0.02–2 cycle/m, sigma_z against the closed form, seed reproducibility;
 * PRNG, smooth / sine / CSV profiles and error paths. */
#include <fftw3.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "girder/beam.h"
#include "girder/error.h"
#include "girder/road.h"
#include "../testutil.h"

START_TEST(test_rng)
{
  gdr_rng a, b, c;
  gdr_rng_seed(&a, 7);
  gdr_rng_seed(&b, 7);
  gdr_rng_seed(&c, 8);
  int same = 1, differ = 0;
  double mean = 0.0;
  for (int i = 0; i < 100000; i++) {
    uint64_t x = gdr_rng_next(&a), y = gdr_rng_next(&b), z = gdr_rng_next(&c);
    same &= x == y;
    differ += x != z;
    mean += (double)(x >> 11) * 0x1.0p-53;
  }
  ck_assert(same);
  ck_assert_int_gt(differ, 99990);
  ck_assert_double_eq_tol(mean / 100000, 0.5, 0.005);
  /* golden value: the phase stream must be the same on every platform */
  gdr_rng_seed(&a, 0);
  uint64_t first = gdr_rng_next(&a);
  printf("xoshiro256** (splitmix64 seed 0) first output: 0x%016llx\n", (unsigned long long)first);
  ck_assert(first == 0x99ec5f36cb75f2b4ULL);
  double u = gdr_rng_uniform(&a);
  ck_assert(u >= 0.0 && u < 1.0);
}
END_TEST

START_TEST(test_classes)
{
  ck_assert_double_eq_tol(gdr_iso_class_gd0('A'), 16e-6, 1e-18);
  ck_assert_double_eq_tol(gdr_iso_class_gd0('b'), 64e-6, 1e-18);
  ck_assert_double_eq_tol(gdr_iso_class_gd0('C'), 256e-6, 1e-18);
  ck_assert_double_eq_tol(gdr_iso_class_gd0('D'), 1024e-6, 1e-18);
  ck_assert_double_eq_tol(gdr_iso_class_gd0('H'), 262144e-6, 1e-12);
  ck_assert_double_eq(gdr_iso_class_gd0('Z'), 0.0);
}
END_TEST

/* Welch estimate of the one-sided PSD from samples s[0..n) at spacing h, segment m (Hann,
 * 50 % overlap); fits log G = log G0 + p log(n / n0) over [f1, f2]. */
static void welch_fit(const double *s, long n, double h, int m, double f1, double f2,
                      double *slope, double *g0)
{
  double *in = fftw_malloc(sizeof(double) * (size_t)m);
  fftw_complex *out = fftw_malloc(sizeof(fftw_complex) * (size_t)(m / 2 + 1));
  fftw_plan p = fftw_plan_dft_r2c_1d(m, in, out, FFTW_ESTIMATE);
  double *acc = calloc((size_t)(m / 2 + 1), sizeof(double));
  double U = 0.0;
  for (int i = 0; i < m; i++) {
    double wv = 0.5 - 0.5 * cos(2.0 * GDR_PI * i / m);
    U += wv * wv;
  }
  U /= m;
  int nseg = 0;
  for (long st = 0; st + m <= n; st += m / 2) {
    for (int i = 0; i < m; i++) {
      in[i] = s[st + i] * (0.5 - 0.5 * cos(2.0 * GDR_PI * i / m));
    }
    fftw_execute(p);
    for (int k = 0; k <= m / 2; k++) {
      acc[k] += out[k][0] * out[k][0] + out[k][1] * out[k][1];
    }
    nseg++;
  }
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int np = 0;
  for (int k = 1; k < m / 2; k++) {
    double nk = k / (m * h);
    if (nk < f1 || nk > f2) {
      continue;
    }
    double G = 2.0 * acc[k] / nseg * h / (m * U);
    double X = log(nk / GDR_ISO_N0), Y = log(G);
    sx += X;
    sy += Y;
    sxx += X * X;
    sxy += X * Y;
    np++;
  }
  *slope = (np * sxy - sx * sy) / (np * sxx - sx * sx);
  *g0 = exp((sy - *slope * sx) / np);
  fftw_destroy_plan(p);
  fftw_free(in);
  fftw_free(out);
  free(acc);
}

START_TEST(test_iso_psd)
{
  const char cls[] = {'A', 'C'};
  for (int c = 0; c < 2; c++) {
    double G0 = gdr_iso_class_gd0(cls[c]);
    gdr_road r;
    ck_assert_int_eq(gdr_road_iso("R", G0, 0.01, 10.0, 11 + c, 0.0, 6000.0, &r), 0);
    /* resample through the public evaluator at a spacing unrelated to the generator's */
    const double h = 0.04;
    long n = (long)(6000.0 / h);
    double *s = malloc(sizeof(double) * (size_t)n);
    for (long i = 0; i < n; i++) {
      double sl;
      gdr_road_eval(&r, 0.013 + i * h, &s[i], &sl);
    }
    double slope, g0;
    welch_fit(s, n, h, 4096, 0.02, 2.0, &slope, &g0);
    printf("ISO class %c: fitted slope %.4f, G_d(n0) %.4g vs %.4g m3 (%.2f %%)\n", cls[c],
           slope, g0, G0, 100.0 * (g0 / G0 - 1.0));
    ck_assert_double_eq_tol(slope, -2.0, 0.1);
    ck_assert_double_eq_tol(g0 / G0, 1.0, 0.10);
    /* sigma_z over the generator's own period (one realisation) vs the closed form */
    double m1 = 0.0, m2 = 0.0;
    for (int i = 0; i < r.n; i++) {
      m1 += r.z[i];
      m2 += r.z[i] * r.z[i];
    }
    m1 /= r.n;
    double sig = sqrt(m2 / r.n - m1 * m1), ref = gdr_iso_sigma(G0, 0.01, 10.0);
    printf("ISO class %c: sigma_z %.5g m vs closed form %.5g m (%.2f %%)\n", cls[c], sig, ref,
           100.0 * (sig / ref - 1.0));
    ck_assert_double_eq_tol(sig / ref, 1.0, 0.03);
    free(s);
    gdr_road_free(&r);
  }
}
END_TEST

START_TEST(test_iso_seeds)
{
  gdr_road a, b, c;
  ck_assert_int_eq(gdr_road_iso("A", 64e-6, 0.01, 10.0, 42, -50.0, 150.0, &a), 0);
  ck_assert_int_eq(gdr_road_iso("B", 64e-6, 0.01, 10.0, 42, -50.0, 150.0, &b), 0);
  ck_assert_int_eq(gdr_road_iso("C", 64e-6, 0.01, 10.0, 43, -50.0, 150.0, &c), 0);
  ck_assert_int_eq(a.n, b.n);
  ck_assert_int_eq(memcmp(a.z, b.z, sizeof(double) * (size_t)a.n), 0);
  double diff = 0.0, rms = 0.0;
  for (int i = 0; i < a.n; i++) {
    diff += (a.z[i] - c.z[i]) * (a.z[i] - c.z[i]);
    rms += a.z[i] * a.z[i];
  }
  ck_assert_double_gt(diff, 0.5 * rms);
  /* periodic continuation and the start offset */
  double r1, r2, sl;
  gdr_road_eval(&a, -50.0 + 3.3, &r1, &sl);
  gdr_road_eval(&a, -50.0 + 3.3 + a.n * a.dx, &r2, &sl);
  ck_assert_double_eq_tol(r1, r2, 1e-12);
  /* speed of generation (a sweep makes thousands) */
  struct timespec t0, t1;
  clock_gettime(CLOCK_MONOTONIC, &t0);
  for (int i = 0; i < 50; i++) {
    gdr_road t;
    ck_assert_int_eq(gdr_road_iso("T", 64e-6, 0.01, 10.0, (uint64_t)i, -60.0, 130.0, &t), 0);
    gdr_road_free(&t);
  }
  clock_gettime(CLOCK_MONOTONIC, &t1);
  double us = ((t1.tv_sec - t0.tv_sec) * 1e9 + (t1.tv_nsec - t0.tv_nsec)) / 1e3 / 50;
  printf("ISO profile (%d samples, %.1f m): %.1f us each\n", a.n, a.n * a.dx, us);
  gdr_road_free(&a);
  gdr_road_free(&b);
  gdr_road_free(&c);
}
END_TEST

START_TEST(test_simple_profiles)
{
  gdr_road r;
  double z, sl;
  gdr_road_smooth("R0", &r);
  gdr_road_eval(&r, 12.0, &z, &sl);
  ck_assert_double_eq(z, 0.0);
  ck_assert_int_eq(gdr_road_sine("S", 0.01, 4.0, &r), 0);
  gdr_road_eval(&r, 1.0, &z, &sl);
  ck_assert_double_eq_tol(z, 0.01, 1e-15);
  ck_assert_double_eq_tol(sl, 0.0, 1e-15);
  const char *dir = tu_scratch_dir("road");
  char path[512];
  snprintf(path, sizeof path, "%s/p.csv", dir);
  ck_assert_int_eq(tu_write_file(path, "x_m,z_m\n-10,0\n0,0.002\n0.5,0.004\n1.0,0.0\n"), 0);
  ck_assert_int_eq(gdr_road_profile_csv("P", path, &r), 0);
  gdr_road_eval(&r, 0.25, &z, &sl);
  ck_assert_double_eq_tol(z, 0.003, 1e-12);
  ck_assert_double_eq_tol(sl, 0.004, 1e-9);
  gdr_road_eval(&r, -5.0, &z, &sl);
  ck_assert_double_eq_tol(z, 0.001, 1e-12);
  gdr_road_eval(&r, 3.0, &z, &sl);
  ck_assert_double_eq(z, 0.0);
  gdr_road_free(&r);
  /* errors */
  gdr_error_clear();
  ck_assert_int_eq(tu_write_file(path, "x_m,z_m\n0,0\n1,0\n0.5,0\n"), 0);
  ck_assert_int_eq(gdr_road_profile_csv("P", path, &r), GDR_ERR_PARSE);
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), ":4:"));
  static const struct {
    const char *text, *what;
  } bad[] = {
      {"x_m,z_m\n0,0\nzero,1\n", ":3: road profile: expected 'x_m,z_m'"},
      {"# comment\n\n0,0\n1\n", ":4: road profile: expected 'x_m,z_m'"},
      {"0,0\n1,nan\n", ":2: road profile: expected 'x_m,z_m'"},
      {"x_m,z_m\n0,0\n", "road profile needs at least two points"},
      /* a third field after points of two, a fourth field, a hexadecimal number, levels
       * instead of roughness (on either track) */
      {"0,0\n1,0.01,5\n", ":2: road profile: 3 fields, the points before have 2"},
      {"0,0,0\n1,0.01\n", ":2: road profile: 2 fields, the points before have 3"},
      {"0,0,0,0\n1,0,0\n", ":1: road profile: expected 'x_m,z_m' or 'x_m,z_left_m,z_right_m', "
                           "two or three decimal numbers"},
      {"0x10,0\n1,0\n", ":1: road profile: expected 'x_m,z_m' or 'x_m,z_left_m,z_right_m', "
                        "two or three decimal numbers"},
      {"0,0,0\n1,0,-12\n", ":2: road profile: elevation -12 m is beyond the limit of 10 m"},
      {"0,0\n1,250.5\n", ":2: road profile: elevation 250.5 m is beyond the limit of 10 m"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    ck_assert_int_eq(tu_write_file(path, bad[i].text), 0);
    gdr_error_clear();
    ck_assert_int_eq(gdr_road_profile_csv("P", path, &r), GDR_ERR_PARSE);
    ck_assert_msg(strstr(gdr_error_last(), bad[i].what), "case %zu: '%s'", i, gdr_error_last());
  }
  ck_assert_int_eq(gdr_road_profile_csv("P", "/nonexistent/p.csv", &r), GDR_ERR_IO);
  ck_assert_int_eq(gdr_road_iso("X", -1.0, 0.01, 10.0, 1, 0.0, 100.0, &r), GDR_ERR_ARG);
  ck_assert_int_eq(gdr_road_iso("X", 1e-6, 1.0, 0.5, 1, 0.0, 100.0, &r), GDR_ERR_ARG);
  ck_assert_int_eq(gdr_road_sine("X", 0.01, 0.0, &r), GDR_ERR_ARG);
  gdr_error_clear();
  free((void *)dir);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("road");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_rng);
  tcase_add_test(tc, test_classes);
  tcase_add_test(tc, test_iso_psd);
  tcase_add_test(tc, test_iso_seeds);
  tcase_add_test(tc, test_simple_profiles);
  suite_add_tcase(s, tc);
  Suite *all[] = {s, NULL};
  return tu_run_suites(all);
}

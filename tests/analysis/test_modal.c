/* test_modal.c — runs the free-vibration verification decks of input/verification/ (written by
 * tools/gen_modal_verification.py) through the girder CLI: NAFEMS FV52 shell variant against
 * the Mindlin closed form, the thin simply supported plate against Kirchhoff, the free-floating
 * plate (rigid-body modes, mesh convergence), non-structural mass on the thin plate against
 * the mass ratio, the frequencies.csv / modes.pvd contract, and the
 * frequency-step input errors; and the
 * frequency step's assembly on the free equations against the restricted full-DOF matrices. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "girder/assembly.h"
#include "girder/dofmap.h"
#include "girder/eigen_slepc.h"
#include "girder/error.h"
#include "girder/input.h"
#include "girder/modal.h"
#include "../testutil.h"

#define FREQ_HEADER                                                                                \
  "mode,freq_hz,omega_rad_s,gen_mass_kg,part_x,part_y,part_z,eff_mass_x_kg,eff_mass_y_kg,"         \
  "eff_mass_z_kg,cum_eff_mass_z_pct,residual,class"

static const char *elem_name[2] = {"s4r", "s4"};

static const double PI = 3.14159265358979323846;

static const double STEEL_E = 200.0e9, STEEL_NU = 0.3, STEEL_RHO = 8000.0;

/* ---- closed forms, simply supported a x b x h plate: Kirchhoff (Leissa, Vibration of Plates,
 * NASA SP-160, 1969) and Mindlin (Mindlin, J. Appl. Mech. 18 (1951) 31) ---- */

static double kirchhoff_hz(double a, double b, double h, int m, int n)
{
  double d = STEEL_E * h * h * h / (12.0 * (1.0 - STEEL_NU * STEEL_NU));
  return 0.5 * PI * ((m / a) * (m / a) + (n / b) * (n / b)) * sqrt(d / (STEEL_RHO * h));
}

/* Mindlin, kappa = 5/6, rotary inertia, hard simple support: smaller root in omega^2 of
 * J M w^4 - [J kGh k^2 + M (D k^2 + kGh)] w^2 + D kGh k^4 = 0, M = rho h, J = rho h^3 / 12. */
static double mindlin_hz(double a, double b, double h, int m, int n)
{
  double d = STEEL_E * h * h * h / (12.0 * (1.0 - STEEL_NU * STEEL_NU));
  double kgh = 5.0 / 6.0 * STEEL_E / (2.0 * (1.0 + STEEL_NU)) * h;
  double mm = STEEL_RHO * h, jj = STEEL_RHO * h * h * h / 12.0;
  double k2 = pow(m * PI / a, 2) + pow(n * PI / b, 2);
  double qa = jj * mm, qb = jj * kgh * k2 + mm * (d * k2 + kgh), qc = d * kgh * k2 * k2;
  /* smaller root without cancellation: 2c / (b + sqrt(b^2 - 4ac)) */
  double w2 = 2.0 * qc / (qb + sqrt(qb * qb - 4.0 * qa * qc));
  return sqrt(w2) / (2.0 * PI);
}

typedef struct ref_mode {
  double f;
  int m, n;
} ref_mode;

static int cmp_ref(const void *pa, const void *pb)
{
  const ref_mode *a = pa, *b = pb;
  if (a->f != b->f) {
    return a->f < b->f ? -1 : 1;
  }
  return a->m != b->m ? a->m - b->m : a->n - b->n;
}

/* The count lowest closed-form frequencies over m, n = 1..8, ascending. */
static void lowest_modes(int mindlin, double a, double b, double h, int count, ref_mode *out)
{
  ref_mode all[64];
  int k = 0;
  for (int m = 1; m <= 8; m++) {
    for (int n = 1; n <= 8; n++) {
      all[k].f = mindlin ? mindlin_hz(a, b, h, m, n) : kirchhoff_hz(a, b, h, m, n);
      all[k].m = m;
      all[k].n = n;
      k++;
    }
  }
  qsort(all, 64, sizeof all[0], cmp_ref);
  memcpy(out, all, sizeof all[0] * (size_t)count);
}

/* ---- running a deck and the output contract ---- */

static void check_header(const char *path)
{
  FILE *f = fopen(path, "r");
  ck_assert_msg(f != NULL, "cannot open %s", path);
  char line[1024] = "";
  ck_assert_msg(fgets(line, sizeof line, f) != NULL, "%s is empty", path);
  fclose(f);
  line[strcspn(line, "\r\n")] = '\0';
  ck_assert_msg(strcmp(line, FREQ_HEADER) == 0, "%s header is\n  %s\nexpected\n  %s", path, line,
                FREQ_HEADER);
}

/* modes.pvd lists exactly nrows data sets, mode-1.vtu .. mode-<nrows>.vtu, all present. */
static void check_pvd(const char *step, int nrows)
{
  char path[1200];
  snprintf(path, sizeof path, "%s/modes.pvd", step);
  FILE *f = fopen(path, "r");
  ck_assert_msg(f != NULL, "%s missing", path);
  char line[2048];
  int count = 0;
  while (fgets(line, sizeof line, f)) {
    const char *p = strstr(line, "<DataSet");
    if (!p) {
      continue;
    }
    const char *q = strstr(p, "file=\"");
    ck_assert_msg(q != NULL, "%s: DataSet without file: %s", path, line);
    q += 6;
    const char *e = strchr(q, '"');
    ck_assert_ptr_nonnull(e);
    char name[512];
    snprintf(name, sizeof name, "%.*s", (int)(e - q), q);
    count++;
    char want[64];
    snprintf(want, sizeof want, "mode-%d.vtu", count);
    ck_assert_msg(strcmp(name, want) == 0, "%s: data set %d is %s, expected %s", path, count, name,
                  want);
    char vtu[1800];
    snprintf(vtu, sizeof vtu, "%s/%s", step, name);
    ck_assert_msg(access(vtu, R_OK) == 0, "%s lists %s, which does not exist", path, vtu);
  }
  fclose(f);
  ck_assert_msg(count == nrows, "%s lists %d mode files, frequencies.csv has %d rows", path, count,
                nrows);
}

/* Effective masses >= 0 and equal to part^2 * gen_mass, generalised masses > 0, cumulative z
 * share non-decreasing and <= 100.0001 %, frequencies ascending. */
static void check_masses(const char *deck, const tu_csv *c)
{
  static const char *part[3] = {"part_x", "part_y", "part_z"};
  static const char *eff[3] = {"eff_mass_x_kg", "eff_mass_y_kg", "eff_mass_z_kg"};
  double prev_cum = 0.0, prev_f = -1.0;
  for (int r = 0; r < c->nrows; r++) {
    double gm = tu_csv_get(c, r, "gen_mass_kg");
    ck_assert_msg(gm > 0.0, "%s mode %d: generalised mass %g", deck, r + 1, gm);
    for (int d = 0; d < 3; d++) {
      double em = tu_csv_get(c, r, eff[d]), p = tu_csv_get(c, r, part[d]);
      ck_assert_msg(em >= 0.0, "%s mode %d: %s = %g < 0", deck, r + 1, eff[d], em);
      ck_assert_msg(fabs(em - p * p * gm) <= 1e-6 * fmax(em, 1e-12 * gm),
                    "%s mode %d: %s = %.9g but %s^2 gen_mass = %.9g", deck, r + 1, eff[d], em,
                    part[d], p * p * gm);
    }
    double cum = tu_csv_get(c, r, "cum_eff_mass_z_pct");
    ck_assert_msg(cum >= prev_cum && cum <= 100.0001,
                  "%s mode %d: cum_eff_mass_z_pct %.9g after %.9g", deck, r + 1, cum, prev_cum);
    prev_cum = cum;
    double f = tu_csv_get(c, r, "freq_hz");
    ck_assert_msg(f >= prev_f, "%s mode %d: %.9g Hz below the previous %.9g Hz", deck, r + 1, f,
                  prev_f);
    prev_f = f;
    double om = tu_csv_get(c, r, "omega_rad_s");
    ck_assert_msg(fabs(om - 2.0 * PI * f) <= 1e-6 * fmax(om, 1e-9),
                  "%s mode %d: omega %.9g != 2 pi f %.9g", deck, r + 1, om, 2.0 * PI * f);
  }
}

/* Run a frequency deck, check the output contract, read frequencies.csv into *c. */
static void run_modes(const char *deck, int nmodes, tu_csv *c)
{
  const char *dir = tu_scratch_dir("modal");
  char args[1024];
  snprintf(args, sizeof args, "run %s -o %s", deck, dir);
  char *out = NULL;
  int st = tu_run_girder(args, &out);
  ck_assert_msg(st == 0, "girder %s exited %d:\n%s", args, st, out);
  free(out);
  char step[1100], path[1200];
  snprintf(step, sizeof step, "%s/step-1", dir);
  snprintf(path, sizeof path, "%s/frequencies.csv", step);
  check_header(path);
  ck_assert_int_eq(tu_csv_read(path, c), nmodes);
  check_pvd(step, c->nrows);
  check_masses(deck, c);
}

static void check_residuals(const char *deck, const tu_csv *c, int first)
{
  for (int r = first; r < c->nrows; r++) {
    double res = tu_csv_get(c, r, "residual");
    ck_assert_msg(res <= 1e-8, "%s mode %d: residual %.3g > 1e-8", deck, r + 1, res);
  }
}

/* Print computed vs reference, then assert every one of the first count within tol. */
static void compare(const char *label, const tu_csv *c, const ref_mode *ref, const double *extra,
                    const char *extra_name, int count, int nchecked, double tol)
{
  double worst = 0.0;
  int worst_k = 0;
  for (int k = 0; k < count; k++) {
    double f = tu_csv_get(c, k, "freq_hz");
    double e = (f - ref[k].f) / ref[k].f;
    if (extra) {
      printf("verification: %s mode %d (%d,%d): %.4f Hz, closed form %.4f Hz (%+.2f %%), "
             "%s %.3f Hz (%+.2f %%)\n",
             label, k + 1, ref[k].m, ref[k].n, f, ref[k].f, 100.0 * e, extra_name, extra[k],
             100.0 * (f - extra[k]) / extra[k]);
    } else {
      printf("verification: %s mode %d (%d,%d): %.4f Hz, closed form %.4f Hz (%+.2f %%)\n", label,
             k + 1, ref[k].m, ref[k].n, f, ref[k].f, 100.0 * e);
    }
    if (k < nchecked && fabs(e) > worst) {
      worst = fabs(e);
      worst_k = k;
    }
  }
  printf("verification: %s worst |error| of the first %d mode(s) %.2f %% (mode %d), tolerance "
         "%.1f %%\n", label, nchecked, 100.0 * worst, worst_k + 1, 100.0 * tol);
  ck_assert_msg(worst <= tol,
                "%s: mode %d (%d,%d) is %.4f Hz, %.2f %% from %.4f Hz (limit %.1f %%)", label,
                worst_k + 1, ref[worst_k].m, ref[worst_k].n, tu_csv_get(c, worst_k, "freq_hz"),
                100.0 * worst, ref[worst_k].f, 100.0 * tol);
}

/* ---- NAFEMS FV52 shell variant: 10 x 10 x 1 m, hard simple support ---- */

static const double FV52_NAFEMS[8] = {45.897, 109.44, 109.44, 167.89,
                                      204.51, 204.51, 256.50, 256.50};

static void fv52(int n, int type, int lumped, double tol, int nchecked)
{
  char deck[256], label[128];
  snprintf(deck, sizeof deck, "input/verification/fv52-%d-%s%s.inp", n, elem_name[type],
           lumped ? "-lumped" : "");
  snprintf(label, sizeof label, "fv52 %s %dx%d %s", elem_name[type], n, n,
           lumped ? "lumped" : "consistent");
  tu_csv c;
  run_modes(deck, 10, &c);
  check_residuals(deck, &c, 0);
  /* the (1,1) mode, the lowest, carries the largest vertical effective mass */
  int best = 0;
  for (int r = 1; r < c.nrows; r++) {
    if (tu_csv_get(&c, r, "eff_mass_z_kg") > tu_csv_get(&c, best, "eff_mass_z_kg")) {
      best = r;
    }
  }
  ck_assert_msg(best == 0, "%s: mode %d, not the (1,1) mode 1, has the largest z effective mass",
                deck, best + 1);
  ref_mode ref[8];
  lowest_modes(1, 10.0, 10.0, 1.0, 8, ref);
  compare(label, &c, ref, FV52_NAFEMS, "NAFEMS", 8, nchecked, tol);
  tu_csv_free(&c);
}

/* Target for the fundamental mode: within 2 % at 8 x 8 and 1 % at 16 x 16. The higher
 * modes of four-node elements with consistent mass converge from above at O(h^2) and miss those
 * bands (they are printed); they are held to that behaviour by test_fv52_convergence. */
START_TEST(test_fv52_8)
{
  fv52(8, _i, 0, 0.02, 1);
}
END_TEST
START_TEST(test_fv52_16)
{
  fv52(16, _i, 0, 0.01, 1);
}
END_TEST
START_TEST(test_fv52_16_lumped)
{
  fv52(16, _i, 1, 0.02, 8);
}
END_TEST

/* Three meshes h, h/2, h/4: for each mode the frequency falls monotonically, the observed order
 * p = log2((f1 - f2) / (f2 - f3)) lies in [pmin, 2.3] (2 for bilinear elements on smooth modes),
 * and, where a closed form exists, the Richardson extrapolation f3 - (f2 - f3) / (2^2 - 1) lies
 * within rich_tol of it. */
static void convergence3(const char *label, const char *const decks[3], int nmodes, int first,
                         int count, const ref_mode *ref, double rich_tol, double pmin)
{
  tu_csv c[3];
  for (int l = 0; l < 3; l++) {
    run_modes(decks[l], nmodes, &c[l]);
  }
  for (int k = first; k < first + count; k++) {
    double f[3];
    for (int l = 0; l < 3; l++) {
      f[l] = tu_csv_get(&c[l], k, "freq_hz");
    }
    double d1 = f[0] - f[1], d2 = f[1] - f[2];
    ck_assert_msg(d1 > 0.0 && d2 > 0.0, "%s mode %d: not converging from above (%.6g %.6g %.6g)",
                  label, k + 1, f[0], f[1], f[2]);
    double p = log2(d1 / d2);
    double rich = f[2] - d2 / 3.0;
    if (ref) {
      double e = (rich - ref[k - first].f) / ref[k - first].f;
      printf("verification: %s mode %d: %.4f %.4f %.4f Hz, order %.2f, Richardson %.4f Hz "
             "(%+.3f %% from closed form %.4f)\n",
             label, k + 1, f[0], f[1], f[2], p, rich, 100.0 * e, ref[k - first].f);
      ck_assert_msg(fabs(e) <= rich_tol, "%s mode %d: Richardson %.5g is %.3f %% from %.5g", label,
                    k + 1, rich, 100.0 * e, ref[k - first].f);
    } else {
      printf("verification: %s mode %d: %.4f %.4f %.4f Hz, order %.2f, Richardson %.4f Hz\n",
             label, k + 1, f[0], f[1], f[2], p, rich);
    }
    ck_assert_msg(p >= pmin && p <= 2.3, "%s mode %d: observed order %.2f", label, k + 1, p);
  }
  for (int l = 0; l < 3; l++) {
    tu_csv_free(&c[l]);
  }
}

START_TEST(test_fv52_convergence)
{
  int type = _i;
  char d[3][256], label[64];
  static const int n[3] = {8, 16, 32};
  const char *decks[3];
  for (int l = 0; l < 3; l++) {
    snprintf(d[l], sizeof d[l], "input/verification/fv52-%d-%s.inp", n[l], elem_name[type]);
    decks[l] = d[l];
  }
  snprintf(label, sizeof label, "fv52 %s 8/16/32", elem_name[type]);
  ref_mode ref[8];
  lowest_modes(1, 10.0, 10.0, 1.0, 8, ref);
  convergence3(label, decks, 10, 0, 8, ref, 0.002, 1.7);
}
END_TEST

/* The closed forms themselves against their tabulated values (FV52 plate 10 x 10 x 1 m,
 * Mindlin; thin plate 10 x 10 x 0.05 m, Kirchhoff). */
START_TEST(test_closed_forms)
{
  ref_mode r[8];
  lowest_modes(1, 10.0, 10.0, 1.0, 8, r);
  static const double mindlin[8] = {45.91, 109.53, 109.53, 168.07, 204.78, 204.78, 256.91, 256.91};
  for (int k = 0; k < 8; k++) {
    ck_assert_msg(fabs(r[k].f - mindlin[k]) <= 0.006, "Mindlin mode %d: %.4f, tabulated %.2f",
                  k + 1, r[k].f, mindlin[k]);
  }
  lowest_modes(0, 10.0, 10.0, 0.05, 6, r);
  static const double kirch[6] = {2.377, 5.942, 5.942, 9.507, 11.884, 11.884};
  for (int k = 0; k < 6; k++) {
    ck_assert_msg(fabs(r[k].f - kirch[k]) <= 0.0006, "Kirchhoff mode %d: %.4f, tabulated %.3f",
                  k + 1, r[k].f, kirch[k]);
  }
}
END_TEST

/* ---- thin simply supported plate 10 x 10 x 0.05 m, 16 x 16, against Kirchhoff ---- */

/* Thin plate: the fundamental within 1 % of Kirchhoff at 16 x 16 (the target); the first six
 * modes converge from above over 16 / 32 and extrapolate (order 2) to Kirchhoff within 0.2 %. */
START_TEST(test_ssplate_thin)
{
  int type = _i;
  char deck[256], fine[256], label[128];
  snprintf(deck, sizeof deck, "input/verification/ssplate-thin-16-%s.inp", elem_name[type]);
  snprintf(fine, sizeof fine, "input/verification/ssplate-thin-32-%s.inp", elem_name[type]);
  snprintf(label, sizeof label, "ssplate-thin %s 16x16 consistent", elem_name[type]);
  tu_csv c, cf;
  run_modes(deck, 8, &c);
  run_modes(fine, 8, &cf);
  check_residuals(deck, &c, 0);
  ref_mode ref[6];
  lowest_modes(0, 10.0, 10.0, 0.05, 6, ref);
  compare(label, &c, ref, NULL, NULL, 6, 1, 0.01);
  for (int k = 0; k < 6; k++) {
    double f16 = tu_csv_get(&c, k, "freq_hz"), f32 = tu_csv_get(&cf, k, "freq_hz");
    double rich = f32 + (f32 - f16) / 3.0;
    double e = (rich - ref[k].f) / ref[k].f;
    printf("verification: ssplate-thin %s mode %d: 16x16 %.4f, 32x32 %.4f, Richardson %.4f Hz "
           "(%+.3f %% from Kirchhoff %.4f)\n",
           elem_name[type], k + 1, f16, f32, rich, 100.0 * e, ref[k].f);
    ck_assert_msg(f32 < f16 && fabs(e) <= 0.002, "ssplate-thin mode %d: Richardson %.3f %% off",
                  k + 1, 100.0 * e);
  }
  tu_csv_free(&c);
  tu_csv_free(&cf);
}
END_TEST

/* ---- non-structural mass on the thin plate ---- */

/* *NONSTRUCTURAL MASS of 0.6 rho h per area, smeared like the plate's own mass, scales M by
 * 1.6: every frequency is sqrt(1 / 1.6) of the plain plate's on the same mesh, given per area
 * or as a TOTAL MASS shared by structural mass (the two cards add up). */
START_TEST(test_nonstructural_mass)
{
  int type = _i;
  const double ratio = sqrt(1.0 / 1.6);
  char plain[256], deck[2][256];
  snprintf(plain, sizeof plain, "input/verification/ssplate-thin-16-%s.inp", elem_name[type]);
  snprintf(deck[0], sizeof deck[0], "input/verification/nsm-ssplate-16-%s.inp", elem_name[type]);
  snprintf(deck[1], sizeof deck[1], "input/verification/nsm-total-ssplate-16-%s.inp",
           elem_name[type]);
  tu_csv c0, c;
  run_modes(plain, 8, &c0);
  for (int v = 0; v < 2; v++) {
    run_modes(deck[v], 8, &c);
    double worst = 0.0;
    for (int k = 0; k < 8; k++) {
      double r = tu_csv_get(&c, k, "freq_hz") / tu_csv_get(&c0, k, "freq_hz");
      worst = fmax(worst, fabs(r - ratio) / ratio);
    }
    printf("verification: %s: f / f(plain plate) = sqrt(m / (m + m_ns)) = %.9f for 8 modes, "
           "largest relative error %.2g\n", deck[v], ratio, worst);
    /* frequencies.csv prints 9 digits: a ratio of two such values is good to 1e-8 */
    ck_assert_msg(worst < 1e-8, "%s: frequency ratio off by %.3g", deck[v], worst);
    tu_csv_free(&c);
  }
  tu_csv_free(&c0);
}
END_TEST

/* ---- free-floating plate 2.0 x 1.3 x 0.02 m ---- */

/* Modes 1-6 rigid (below 1e-3 f7), they carry all the vertical mass, elastic residuals small. */
START_TEST(test_freeplate_rigid)
{
  int type = _i;
  char deck[256];
  snprintf(deck, sizeof deck, "input/verification/freeplate-%s.inp", elem_name[type]);
  tu_csv c;
  run_modes(deck, 12, &c);
  double f7 = tu_csv_get(&c, 6, "freq_hz");
  ck_assert_msg(f7 > 1.0, "%s: first elastic mode at %g Hz", deck, f7);
  for (int r = 0; r < 6; r++) {
    double f = tu_csv_get(&c, r, "freq_hz");
    printf("verification: freeplate %s mode %d: %.3g Hz (rigid, limit %.3g Hz)\n", elem_name[type],
           r + 1, f, 1e-3 * f7);
    ck_assert_msg(fabs(f) < 1e-3 * f7, "%s mode %d: %g Hz is not a rigid-body mode (f7 %g Hz)",
                  deck, r + 1, f, f7);
  }
  double cum6 = tu_csv_get(&c, 5, "cum_eff_mass_z_pct");
  printf("verification: freeplate %s cumulative z effective mass after 6 rigid modes %.6f %%\n",
         elem_name[type], cum6);
  ck_assert_msg(cum6 >= 99.999, "%s: rigid modes carry only %.6f %% of the z mass", deck, cum6);
  for (int r = 6; r < c.nrows; r++) {
    double em = tu_csv_get(&c, r, "eff_mass_z_kg");
    ck_assert_msg(em <= 1e-9 * 416.0, "%s elastic mode %d carries %g kg of z mass", deck, r + 1,
                  em);
  }
  check_residuals(deck, &c, 6);
  tu_csv_free(&c);
}
END_TEST

/* Elastic modes 7-12 over 12 x 8, 24 x 16 and 48 x 32 (no closed form): monotone convergence.
 * Free edges of a Reissner-Mindlin plate carry a twisting boundary layer about one thickness
 * wide (0.02 m here, elements 0.17 ... 0.04 m), which these meshes do not resolve: the twisting
 * modes converge at about first order, so the order asked for is >= 0.8, not 2. */
START_TEST(test_freeplate_convergence)
{
  int type = _i;
  char d[3][256], label[64];
  static const char *level[3] = {"", "-fine", "-finer"};
  const char *decks[3];
  for (int l = 0; l < 3; l++) {
    snprintf(d[l], sizeof d[l], "input/verification/freeplate%s-%s.inp", level[l],
             elem_name[type]);
    decks[l] = d[l];
  }
  snprintf(label, sizeof label, "freeplate %s 12x8/24x16/48x32", elem_name[type]);
  convergence3(label, decks, 12, 6, 6, NULL, 0.0, 0.8);
}
END_TEST

/* ---- error paths ---- */

/* 1-based line numbers of the first line starting with each keyword. */
static int deck_line_of(const char *deck, const char *keyword)
{
  FILE *f = fopen(deck, "r");
  ck_assert_msg(f != NULL, "cannot open %s", deck);
  char line[4096];
  int no = 0, found = -1;
  while (fgets(line, sizeof line, f)) {
    no++;
    if (strncmp(line, keyword, strlen(keyword)) == 0) {
      found = no;
      break;
    }
  }
  fclose(f);
  ck_assert_msg(found > 0, "%s has no %s line", deck, keyword);
  return found;
}

/* Run a deck expected to fail; returns the exit status, output in *out (caller frees). */
static int run_fail(const char *deck, char **out)
{
  const char *dir = tu_scratch_dir("modal-err");
  char args[1024];
  snprintf(args, sizeof args, "run %s -o %s", deck, dir);
  return tu_run_girder(args, out);
}

/* ---- assembly on the free equations ---- */

/* Warped S4 and S4R elements (node offsets couple translations and rotations in the mass), node
 * lists not in ascending order, an unused node, a fully fixed node and partly fixed ones. */
static const char *ASM_DECK =
    "*HEADING\n"
    "assembly on the free equations\n"
    "*NODE\n"
    "1, 0, 0, 0\n"
    "2, 1, 0, 0.02\n"
    "3, 2, 0, 0\n"
    "4, 0, 1, 0.03\n"
    "5, 1, 1, 0\n"
    "6, 2, 1.1, 0.04\n"
    "7, 0, 2, 0\n"
    "8, 1, 2, 0.03\n"
    "9, 2, 2, 0\n"
    "10, 5, 5, 5\n"
    "*ELEMENT, TYPE=S4, ELSET=EA\n"
    "1, 1, 2, 5, 4\n"
    "2, 6, 5, 2, 3\n"
    "*ELEMENT, TYPE=S4R, ELSET=EB\n"
    "3, 8, 7, 4, 5\n"
    "4, 5, 6, 9, 8\n"
    "*MATERIAL, NAME=STEEL\n"
    "*ELASTIC\n"
    "200e9, 0.3\n"
    "*DENSITY\n"
    "7850\n"
    "*SHELL SECTION, ELSET=EA, MATERIAL=STEEL\n"
    "0.02\n"
    "*SHELL SECTION, ELSET=EB, MATERIAL=STEEL\n"
    "0.03\n"
    "*BOUNDARY\n"
    "1, 1, 6\n"
    "3, 3, 3\n"
    "7, 1, 3\n"
    "9, 2, 2\n"
    "9, 5, 6\n"
    "*STEP\n"
    "*FREQUENCY\n"
    "3\n"
    "*END STEP\n";

static void assert_same_matrix(const gdr_csc *a, const gdr_csc *b, const char *what)
{
  ck_assert_int_eq(a->n, b->n);
  ck_assert_int_eq(a->symmetric_upper, b->symmetric_upper);
  for (int j = 0; j <= a->n; j++) {
    ck_assert_msg(a->colptr[j] == b->colptr[j], "%s: colptr[%d] %d vs %d", what, j, a->colptr[j],
                  b->colptr[j]);
  }
  for (size_t p = 0; p < gdr_csc_nnz(a); p++) {
    ck_assert_msg(a->rowidx[p] == b->rowidx[p], "%s: row of entry %zu", what, p);
    ck_assert_msg(a->val[p] == b->val[p], "%s: entry %zu is %.17g vs %.17g", what, p, a->val[p],
                  b->val[p]);
  }
}

START_TEST(test_assembly_free_equations)
{
  const char *dir = tu_scratch_dir("modal-asm");
  char path[1100];
  snprintf(path, sizeof path, "%s/asm.inp", dir);
  ck_assert_int_eq(tu_write_file(path, ASM_DECK), 0);
  gdr_input *in = NULL;
  ck_assert_msg(gdr_input_read(path, &in) == 0, "%s: %s", path, gdr_error_last());
  const gdr_model *model = in->model;
  gdr_dofmap *map = NULL;
  ck_assert_int_eq(gdr_dofmap_create(model, &model->steps[0], &map), 0);
  ck_assert_int_eq(map->neq, 9 * 6 - 6 - 1 - 3 - 3);

  gdr_csc *K = NULL, *M = NULL, *Kr = NULL, *Mr = NULL, *Kq = NULL, *Mq = NULL;
  ck_assert_int_eq(gdr_assembly_pattern(model, &K), 0);
  ck_assert_int_eq(gdr_assembly_pattern(model, &M), 0);
  ck_assert_int_eq(gdr_assembly_pattern_eq(model, map, &Kq), 0);
  ck_assert_int_eq(gdr_assembly_restrict(K, map, &Kr), 0);
  assert_same_matrix(Kq, Kr, "pattern");
  gdr_csc_destroy(&Kr);
  ck_assert_int_eq(gdr_assembly_pattern_eq(model, map, &Mq), 0);

  ck_assert_int_eq(gdr_assembly_stiffness(model, K), 0);
  ck_assert_int_eq(gdr_assembly_stiffness_eq(model, map, Kq), 0);
  ck_assert_int_eq(gdr_assembly_restrict(K, map, &Kr), 0);
  assert_same_matrix(Kq, Kr, "stiffness");

  size_t nd = (size_t)map->ndof, neq = (size_t)map->neq;
  double *rv = calloc(nd, sizeof *rv), *y = calloc(nd, sizeof *y);
  double *mr = calloc(3 * neq, sizeof *mr);
  ck_assert(rv && y && mr);
  for (int lumped = 0; lumped < 2; lumped++) {
    ck_assert_int_eq(gdr_assembly_mass(model, lumped, M), 0);
    double total[3] = {-1, -1, -1};
    ck_assert_int_eq(gdr_assembly_mass_eq(model, map, lumped, Mq, mr, total), 0);
    ck_assert_int_eq(gdr_assembly_restrict(M, map, &Mr), 0);
    assert_same_matrix(Mq, Mr, lumped ? "lumped mass" : "consistent mass");
    gdr_csc_destroy(&Mr);
    /* M r_d on the full matrix, r_d = 1 on DOF d of the active nodes (the fixed ones too) */
    for (int d = 0; d < 3; d++) {
      for (size_t g = 0; g < nd; g++) {
        rv[g] = (g % 6 == (size_t)d && map->active[g]) ? 1.0 : 0.0;
      }
      gdr_csc_symv(M, rv, y);
      double tm = 0.0, ymax = 0.0;
      for (size_t g = 0; g < nd; g++) {
        tm += rv[g] * y[g];
        ymax = fmax(ymax, fabs(y[g]));
      }
      ck_assert_msg(fabs(total[d] - tm) <= 1e-13 * tm, "total mass %d: %.17g vs %.17g", d,
                    total[d], tm);
      for (size_t q = 0; q < neq; q++) {
        double ref = y[map->eq_dof[q]];
        ck_assert_msg(fabs(mr[(size_t)d * neq + q] - ref) <= 1e-13 * ymax,
                      "M r_%d at equation %zu: %.17g vs %.17g", d, q, mr[(size_t)d * neq + q],
                      ref);
      }
    }
    /* the mass of the two sections, rho (t_A A_A + t_B A_B), in every direction */
    ck_assert_double_gt(total[0], 0.0);
    ck_assert_double_eq_tol(total[1], total[0], 1e-12 * total[0]);
    ck_assert_double_eq_tol(total[2], total[0], 1e-12 * total[0]);
  }
  /* without the products, and the argument checks */
  ck_assert_int_eq(gdr_assembly_mass_eq(model, map, 0, Mq, NULL, NULL), 0);
  gdr_error_clear();
  ck_assert_int_eq(gdr_assembly_stiffness_eq(model, map, K), GDR_ERR_ARG);
  ck_assert_int_eq(gdr_assembly_mass(model, 0, Kq), GDR_ERR_ARG);
  ck_assert_int_eq(gdr_assembly_mass_eq(model, map, 0, Mq, mr, NULL), GDR_ERR_ARG);
  ck_assert_int_eq(gdr_assembly_pattern_eq(model, NULL, &Mr), GDR_ERR_ARG);
  ck_assert_ptr_null(Mr);
  gdr_error_clear();

  free(rv);
  free(y);
  free(mr);
  gdr_csc_destroy(&K);
  gdr_csc_destroy(&M);
  gdr_csc_destroy(&Kr);
  gdr_csc_destroy(&Kq);
  gdr_csc_destroy(&Mq);
  gdr_dofmap_destroy(&map);
  gdr_input_destroy(&in);
}
END_TEST

/* Entry by entry |a - b| <= tol max|b| (same pattern). */
static void assert_close_matrix(const gdr_csc *a, const gdr_csc *b, double tol, const char *what)
{
  ck_assert_int_eq(a->n, b->n);
  ck_assert_uint_eq(gdr_csc_nnz(a), gdr_csc_nnz(b));
  double scale = 0.0;
  for (size_t p = 0; p < gdr_csc_nnz(b); p++) {
    scale = fmax(scale, fabs(b->val[p]));
  }
  for (int j = 0; j <= a->n; j++) {
    ck_assert_int_eq(a->colptr[j], b->colptr[j]);
  }
  for (size_t p = 0; p < gdr_csc_nnz(a); p++) {
    ck_assert_int_eq(a->rowidx[p], b->rowidx[p]);
    ck_assert_msg(fabs(a->val[p] - b->val[p]) <= tol * scale, "%s: entry %zu is %.17g vs %.17g",
                  what, p, a->val[p], b->val[p]);
  }
}

/* A strip of 6 S4R elements along x, each a translated copy of the first (element length
 * 0.1 m, so the offsets of the copies differ by the rounding of x), except the last, whose
 * far corner is moved by 1e-7 m: a near-copy that must be computed, not taken from the cache
 * (its matrix differs from the copies' by about 1e-7). */
START_TEST(test_assembly_translated_copies)
{
  char deck[4096];
  int len = snprintf(deck, sizeof deck, "*HEADING\ntranslated copies\n*NODE\n");
  for (int i = 0; i <= 6; i++) {
    double x = 0.1 * i + 3.7;
    len += snprintf(deck + len, sizeof deck - (size_t)len, "%d, %.17g, 0, 0\n%d, %.17g, %.17g, %s\n",
                    i + 1, x, i + 101, x, i == 6 ? 0.2500001 : 0.25, i % 2 ? "0.01" : "0");
  }
  len += snprintf(deck + len, sizeof deck - (size_t)len, "*ELEMENT, TYPE=S4R, ELSET=EALL\n");
  for (int i = 0; i < 6; i++) {
    len += snprintf(deck + len, sizeof deck - (size_t)len, "%d, %d, %d, %d, %d\n", i + 1, i + 1,
                    i + 2, i + 102, i + 101);
  }
  snprintf(deck + len, sizeof deck - (size_t)len,
           "*MATERIAL, NAME=STEEL\n*ELASTIC\n200e9, 0.3\n*DENSITY\n7850\n"
           "*SHELL SECTION, ELSET=EALL, MATERIAL=STEEL\n0.01\n"
           "*BOUNDARY\n1, 1, 6\n101, 1, 6\n*STEP\n*FREQUENCY\n2\n*END STEP\n");
  const char *dir = tu_scratch_dir("modal-copies");
  char path[1100];
  snprintf(path, sizeof path, "%s/copies.inp", dir);
  ck_assert_int_eq(tu_write_file(path, deck), 0);
  gdr_input *in = NULL;
  ck_assert_msg(gdr_input_read(path, &in) == 0, "%s: %s", path, gdr_error_last());
  const gdr_model *model = in->model;
  gdr_dofmap *map = NULL;
  ck_assert_int_eq(gdr_dofmap_create(model, &model->steps[0], &map), 0);
  gdr_csc *K = NULL, *Kr = NULL, *Kq = NULL;
  ck_assert_int_eq(gdr_assembly_pattern(model, &K), 0);
  ck_assert_int_eq(gdr_assembly_pattern_eq(model, map, &Kq), 0);
  for (int what = 0; what < 3; what++) {
    if (what == 0) {
      ck_assert_int_eq(gdr_assembly_stiffness(model, K), 0);
      ck_assert_int_eq(gdr_assembly_stiffness_eq(model, map, Kq), 0);
    } else {
      ck_assert_int_eq(gdr_assembly_mass(model, what - 1, K), 0);
      ck_assert_int_eq(gdr_assembly_mass_eq(model, map, what - 1, Kq, NULL, NULL), 0);
    }
    ck_assert_int_eq(gdr_assembly_restrict(K, map, &Kr), 0);
    assert_close_matrix(Kq, Kr, 1e-13, what == 0 ? "stiffness" : "mass");
    gdr_csc_destroy(&Kr);
  }
  gdr_csc_destroy(&K);
  gdr_csc_destroy(&Kq);
  gdr_dofmap_destroy(&map);
  gdr_input_destroy(&in);
}
END_TEST

/* box40's 20 modes by the blocked Lanczos (the default) and by ARPACK on the same equations:
 * the same frequencies to 1e-9 relative and the same shapes, sign included (gdr_eigen_orient),
 * to 1e-9 of their largest translation (measured: 1.2e-12 and 6.6e-12; both paths stop at
 * 1e-10 Ritz accuracy, and the closest pair, 24.80 / 24.82 Hz, is 1.4e-3 apart), every residual
 * within 1e-9. The default path must be the blocked one, without its fallback. */
START_TEST(test_block_vs_arpack)
{
  gdr_input *in = NULL;
  ck_assert_msg(gdr_input_read("input/box40.inp", &in) == 0, "%s", gdr_error_last());
  gdr_modal_result *r[2] = {NULL, NULL};
  for (int m = 0; m < 2; m++) {
    gdr_solve_opts o = gdr_solve_opts_default();
    o.factor.nthreads = 1;
    gdr_step st = in->model->steps[0]; /* the deck's SOLVER= chooses: LANCZOS, then ARPACK */
    st.solver = m == 1 ? GDR_FREQ_ARPACK : GDR_FREQ_LANCZOS;
    ck_assert_msg(gdr_modal_solve(in->model, &st, &o, &r[m]) == 0, "%s", gdr_error_last());
  }
  ck_assert_int_eq(r[0]->stats.method, GDR_EIGEN_BLOCK);
  ck_assert_int_eq(r[0]->stats.n_fallback, 0);
  ck_assert_int_eq(r[1]->stats.method, GDR_EIGEN_ARPACK);
  ck_assert_int_eq(r[0]->nmodes, 20);
  ck_assert_int_eq(r[1]->nmodes, 20);
  const size_t nd = 6 * (size_t)in->model->nnodes;
  double dfmax = 0.0, dpmax = 0.0;
  for (int k = 0; k < 20; k++) {
    const double *a = r[1]->phi + (size_t)k * nd, *b = r[0]->phi + (size_t)k * nd;
    double amax = 0.0, d = 0.0;
    for (size_t i = 0; i < nd; i++) {
      amax = fmax(amax, fabs(a[i]));
      d = fmax(d, fabs(a[i] - b[i]));
    }
    dfmax = fmax(dfmax, tu_rel(r[0]->mode[k].freq_hz, r[1]->mode[k].freq_hz));
    dpmax = fmax(dpmax, d / amax);
    ck_assert_double_le(r[0]->mode[k].residual, 1e-9);
  }
  printf("verification: box40 blocked Lanczos (%d OP x in %ld solves) against ARPACK (%d): "
         "frequencies within %.1e, shapes within %.1e\n",
         r[0]->stats.n_op, r[0]->stats.n_solve_calls, r[1]->stats.n_op, dfmax, dpmax);
  ck_assert_double_le(dfmax, 1e-9);
  ck_assert_double_le(dpmax, 1e-9);
  gdr_modal_result_destroy(&r[0]);
  gdr_modal_result_destroy(&r[1]);
  gdr_input_destroy(&in);
}
END_TEST

/* SOLVER= gives the method unless the run overrides it (GIRDER_EIGEN in the command line); the
 * distributed solve is refused before any work where this program lacks it, at the *FREQUENCY
 * card. */
START_TEST(test_solver_choice)
{
  gdr_model m;
  memset(&m, 0, sizeof m);
  char file[] = "deck.inp";
  char *files[] = {file};
  m.files = files;
  m.nfiles = 1;
  gdr_step st;
  memset(&st, 0, sizeof st);
  snprintf(st.name, sizeof st.name, "modes");
  st.kind = GDR_STEP_FREQUENCY;
  st.proc_line = 42;
  gdr_solve_opts o = gdr_solve_opts_default();
  ck_assert_int_eq(o.eigen_method, GDR_EIGEN_STEP);
  static const int deck_method[][2] = {{GDR_FREQ_LANCZOS, GDR_EIGEN_AUTO},
                                       {GDR_FREQ_ARPACK, GDR_EIGEN_ARPACK},
                                       {GDR_FREQ_SLEPC, GDR_EIGEN_SLEPC}};
  for (int i = 0; i < 3; i++) {
    st.solver = deck_method[i][0];
    o.eigen_method = GDR_EIGEN_STEP;
    ck_assert_int_eq(gdr_modal_eigen_method(&st, &o), deck_method[i][1]);
    o.eigen_method = GDR_EIGEN_BLOCK;
    ck_assert_int_eq(gdr_modal_eigen_method(&st, &o), GDR_EIGEN_BLOCK);
  }
  o.eigen_method = GDR_EIGEN_STEP;
  st.solver = GDR_FREQ_SLEPC;
  gdr_error_clear();
  int rc = gdr_modal_check_solver(&m, &st, &o);
  if (gdr_slepc_available()) {
    ck_assert_int_eq(rc, 0);
  } else {
    ck_assert_int_eq(rc, GDR_ERR_UNSUPPORTED);
    ck_assert_msg(strstr(gdr_error_last(), "deck.inp:42: *FREQUENCY") &&
                      strstr(gdr_error_last(), "SOLVER=SLEPC") &&
                      strstr(gdr_error_last(), "girder-mpi"),
                  "%s", gdr_error_last());
  }
  st.solver = GDR_FREQ_ARPACK;
  ck_assert_int_eq(gdr_modal_check_solver(&m, &st, &o), 0);
}
END_TEST

/* Print the first "error:" line of a run's output. */
static void print_error_line(const char *label, int status, const char *out)
{
  const char *e = strstr(out, "error:");
  int len = e ? (int)strcspn(e, "\n") : 0;
  printf("verification: %s exit %d: %.*s\n", label, status, len, e ? e : "");
}

START_TEST(test_err_nmodes)
{
  const char *deck = "input/verification/eigen-err-nmodes.inp";
  char *out = NULL;
  int st = run_fail(deck, &out);
  ck_assert_msg(st == 1, "%s: exit status %d, expected 1:\n%s", deck, st, out);
  /* the message names the frequency step's location: its *STEP or *FREQUENCY line */
  char at_step[400], at_freq[400];
  snprintf(at_step, sizeof at_step, "%s:%d:", deck, deck_line_of(deck, "*STEP"));
  snprintf(at_freq, sizeof at_freq, "%s:%d:", deck, deck_line_of(deck, "*FREQUENCY"));
  ck_assert_msg(strstr(out, at_step) || strstr(out, at_freq),
                "%s: message names neither %s nor %s:\n%s", deck, at_step, at_freq, out);
  ck_assert_msg(strstr(out, "500") && strstr(out, "modes"),
                "%s: message does not mention the 500 modes asked:\n%s", deck, out);
  print_error_line("eigen-err-nmodes", st, out);
  free(out);
}
END_TEST

START_TEST(test_err_density)
{
  const char *deck = "input/verification/eigen-err-density.inp";
  char *out = NULL;
  int st = run_fail(deck, &out);
  ck_assert_msg(st == 1, "%s: exit status %d, expected 1:\n%s", deck, st, out);
  ck_assert_msg(strstr(out, "NODENSITY_STEEL") != NULL,
                "%s: message does not name the material NODENSITY_STEEL:\n%s", deck, out);
  ck_assert_msg(strstr(out, "DENSITY") != NULL, "%s: message does not mention *DENSITY:\n%s", deck,
                out);
  print_error_line("eigen-err-density", st, out);
  free(out);
}
END_TEST

int main(void)
{
  /* line-buffered so the verification lines survive a failing (forked) test */
  setvbuf(stdout, NULL, _IOLBF, 0);
  Suite *s = suite_create("modal");
  TCase *tc = tcase_create("closed_forms");
  tcase_add_test(tc, test_closed_forms);
  suite_add_tcase(s, tc);
  TCase *tf = tcase_create("fv52");
  tcase_set_timeout(tf, 120);
  tcase_add_loop_test(tf, test_fv52_8, 0, 2);
  tcase_add_loop_test(tf, test_fv52_16, 0, 2);
  tcase_add_loop_test(tf, test_fv52_16_lumped, 0, 2);
  tcase_add_loop_test(tf, test_fv52_convergence, 0, 2);
  suite_add_tcase(s, tf);
  TCase *tt = tcase_create("thin_plate");
  tcase_set_timeout(tt, 120);
  tcase_add_loop_test(tt, test_ssplate_thin, 0, 2);
  tcase_add_loop_test(tt, test_nonstructural_mass, 0, 2);
  suite_add_tcase(s, tt);
  TCase *tp = tcase_create("free_plate");
  tcase_set_timeout(tp, 120);
  tcase_add_loop_test(tp, test_freeplate_rigid, 0, 2);
  tcase_add_loop_test(tp, test_freeplate_convergence, 0, 2);
  suite_add_tcase(s, tp);
  TCase *ta = tcase_create("assembly");
  tcase_add_test(ta, test_assembly_free_equations);
  tcase_add_test(ta, test_assembly_translated_copies);
  suite_add_tcase(s, ta);
  TCase *tb = tcase_create("block_vs_arpack");
  tcase_set_timeout(tb, 120);
  tcase_add_test(tb, test_block_vs_arpack);
  suite_add_tcase(s, tb);
  TCase *te = tcase_create("errors");
  tcase_set_timeout(te, 60);
  tcase_add_test(te, test_solver_choice);
  tcase_add_test(te, test_err_nmodes);
  tcase_add_test(te, test_err_density);
  suite_add_tcase(s, te);
  Suite *all[] = {s, NULL};
  return tu_run_suites(all);
}

/* test_verification.c — runs the shell verification decks of input/verification/ through the
 * girder CLI and compares with their published references (docs/verification.md): MacNeal-Harder
 * patch tests (exact), Scordelis-Lo roof (0.3024), pinched cylinder (1.8248e-5), both also
 * triangulated for S3, and twisted beam (1.754e-3, 5.424e-3), NAFEMS FV15 (the clamped rhombic
 * plate's six frequencies, S4, S4R and S3, against NAFEMS and the thin plate), the composite
 * strip of two offset shell sections against the transformed section, gravity on an offset
 * shell with non-structural mass against statics, and a stiff plate on springs with a point
 * mass and rotary inertia against the rigid body on springs, and B31 beams with a rectangular
 * *BEAM SECTION against the Timoshenko beam. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../testutil.h"

#define PI 3.14159265358979323846

/* First node id listed under *NSET, NSET=<name> in a deck. */
static int deck_set_first(const char *deck, const char *name)
{
  FILE *f = fopen(deck, "r");
  ck_assert_msg(f != NULL, "cannot open %s", deck);
  char line[4096], key[128];
  snprintf(key, sizeof key, "*NSET, NSET=%s", name);
  int id = -1, next = 0;
  while (fgets(line, sizeof line, f)) {
    if (next) {
      id = atoi(line);
      break;
    }
    if (strncmp(line, key, strlen(key)) == 0 && (line[strlen(key)] == '\n' ||
                                                  line[strlen(key)] == '\r')) {
      next = 1;
    }
  }
  fclose(f);
  ck_assert_msg(id > 0, "%s has no node set %s", deck, name);
  return id;
}

/* Run a deck into a scratch directory; returns the step-1 directory (leaked). */
static const char *run_deck(const char *deck)
{
  const char *dir = tu_scratch_dir("verif");
  char args[1024];
  snprintf(args, sizeof args, "run %s -o %s", deck, dir);
  char *out = NULL;
  int st = tu_run_girder(args, &out);
  ck_assert_msg(st == 0, "girder %s exited %d:\n%s", args, st, out);
  free(out);
  char *step = tu_keep(malloc(strlen(dir) + 16));
  sprintf(step, "%s/step-1", dir);
  return step;
}

static double monitored_uz(const char *deck)
{
  const char *step = run_deck(deck);
  int id = deck_set_first(deck, "MONITOR");
  char path[1200];
  snprintf(path, sizeof path, "%s/displacements.csv", step);
  tu_csv c;
  ck_assert_int_gt(tu_csv_read(path, &c), 0);
  int r = tu_csv_find_row(&c, id);
  ck_assert_int_ge(r, 0);
  double uz = tu_csv_get(&c, r, "uz_m");
  tu_csv_free(&c);
  return uz;
}

static const char *elem_name[2] = {"s4r", "s4"};

/* ---- patch tests: every interior node and every element exact ---- */
static void patch_of(const char *kind, const char *type)
{
  char deck[256], exp[256], sexp[256];
  snprintf(deck, sizeof deck, "input/verification/patch-%s-%s.inp", kind, type);
  snprintf(exp, sizeof exp, "input/verification/patch-%s-%s.expected.csv", kind, type);
  snprintf(sexp, sizeof sexp, "input/verification/patch-%s-%s.stress.csv", kind, type);
  const char *step = run_deck(deck);
  char path[1200];
  tu_csv u, ue, s, se;
  snprintf(path, sizeof path, "%s/displacements.csv", step);
  ck_assert_int_gt(tu_csv_read(path, &u), 0);
  ck_assert_int_gt(tu_csv_read(exp, &ue), 0);
  static const char *cols[6] = {"ux_m", "uy_m", "uz_m", "rx_rad", "ry_rad", "rz_rad"};
  double scale = 0.0, err = 0.0;
  for (int r = 0; r < ue.nrows; r++) {
    for (int c = 0; c < 6; c++) {
      scale = fmax(scale, fabs(tu_csv_get(&ue, r, cols[c])));
    }
  }
  for (int r = 0; r < ue.nrows; r++) {
    int rr = tu_csv_find_row(&u, ue.v[(size_t)r * (size_t)ue.ncols]);
    ck_assert_int_ge(rr, 0);
    for (int c = 0; c < 6; c++) {
      err = fmax(err, fabs(tu_csv_get(&u, rr, cols[c]) - tu_csv_get(&ue, r, cols[c])));
    }
  }
  printf("verification: patch-%s-%s max interior DOF error / max value = %.3g\n", kind, type,
         err / scale);
  ck_assert_msg(err <= 1e-8 * scale, "%s: interior displacement error %.3g (scale %.3g)", deck,
                err, scale);
  snprintf(path, sizeof path, "%s/stress.csv", step);
  ck_assert_int_gt(tu_csv_read(path, &s), 0);
  ck_assert_int_eq(tu_csv_read(sexp, &se), 3);
  static const char *sc[6] = {"sxx_pa", "syy_pa", "szz_pa", "sxy_pa", "syz_pa", "sxz_pa"};
  double smax = 0.0, serr = 0.0;
  for (int r = 0; r < 3; r++) {
    for (int c = 0; c < 6; c++) {
      smax = fmax(smax, fabs(tu_csv_get(&se, r, sc[c])));
    }
  }
  int scol = tu_csv_col(&s, "surface");
  int secol = tu_csv_col(&se, "surface");
  ck_assert_int_eq(s.nrows, 15);
  for (int r = 0; r < s.nrows; r++) {
    const char *surf = s.text[(size_t)r * (size_t)s.ncols + (size_t)scol];
    int k = -1;
    for (int q = 0; q < 3; q++) {
      if (strcmp(se.text[(size_t)q * (size_t)se.ncols + (size_t)secol], surf) == 0) {
        k = q;
      }
    }
    ck_assert_msg(k >= 0, "unknown surface '%s'", surf);
    for (int c = 0; c < 6; c++) {
      serr = fmax(serr, fabs(tu_csv_get(&s, r, sc[c]) - tu_csv_get(&se, k, sc[c])));
    }
  }
  printf("verification: patch-%s-%s max element stress error / max stress = %.3g\n", kind, type,
         serr / smax);
  ck_assert_msg(serr <= 1e-8 * smax, "%s: stress error %.3g (scale %.3g)", deck, serr, smax);
  tu_csv_free(&u);
  tu_csv_free(&ue);
  tu_csv_free(&s);
  tu_csv_free(&se);
}

static void patch(const char *kind, int type)
{
  patch_of(kind, elem_name[type]);
}

START_TEST(test_patch_membrane) { patch("membrane", _i); }
END_TEST
START_TEST(test_patch_bending) { patch("bending", _i); }
END_TEST
START_TEST(test_patch_membrane_rot) { patch("membrane-rot", _i); }
END_TEST
START_TEST(test_patch_bending_rot) { patch("bending-rot", _i); }
END_TEST

/* ---- Scordelis-Lo roof: reference uz = -0.3024 at the free-edge midpoint ----
 * Runs and prints the 4 x 4, 8 x 8 and 16 x 16 decks of an element; their ratios into ratio. */
static void scordelis_series(const char *type, double ratio[3])
{
  static const int meshes[3] = {4, 8, 16};
  for (int m = 0; m < 3; m++) {
    char deck[256];
    snprintf(deck, sizeof deck, "input/verification/scordelis-lo-%d-%s.inp", meshes[m], type);
    double uz = monitored_uz(deck);
    ratio[m] = uz / -0.3024;
    printf("verification: scordelis-lo %s %2dx%-2d uz = %.6f, ratio to 0.3024 = %.4f\n", type,
           meshes[m], meshes[m], uz, ratio[m]);
  }
}

START_TEST(test_scordelis_lo)
{
  double ratio[3];
  scordelis_series(elem_name[_i], ratio);
  ck_assert_msg(fabs(ratio[2] - 1.0) <= 0.015, "Scordelis-Lo 16x16 %s ratio %.4f outside 1.5 %%",
                elem_name[_i], ratio[2]);
}
END_TEST

/* ---- pinched cylinder: reference radial displacement 1.8248e-5 under the load ----
 * Every mesh is run and printed; the 16 x 16 ratio must be at least min16 and the 32 x 32 one
 * at least min32. */
static void pinched_series(const char *type, double min16, double min32)
{
  static const int meshes[3] = {8, 16, 32};
  double ratio[3];
  for (int m = 0; m < 3; m++) {
    char deck[256];
    snprintf(deck, sizeof deck, "input/verification/pinched-cylinder-%d-%s.inp", meshes[m],
             type);
    double uz = monitored_uz(deck);
    ratio[m] = uz / -1.8248e-5;
    printf("verification: pinched-cylinder %s %2dx%-2d uz = %.6e, ratio to 1.8248e-5 = %.4f\n",
           type, meshes[m], meshes[m], uz, ratio[m]);
  }
  ck_assert_msg(ratio[1] >= min16, "pinched cylinder 16x16 %s ratio %.4f < %.2f", type, ratio[1],
                min16);
  ck_assert_msg(ratio[2] >= min32, "pinched cylinder 32x32 %s ratio %.4f < %.2f", type, ratio[2],
                min32);
}

START_TEST(test_pinched_cylinder)
{
  pinched_series(elem_name[_i], 0.90, 0.97);
}
END_TEST

/* ---- twisted beam (MacNeal & Harder 1985): every element warped by 7.5 deg of twist ----
 * Tip displacement in the load direction, reference 1.754e-3 (load along the root's width)
 * and 5.424e-3 (along the root's normal); MacNeal and Harder grade an element A within 2 %. */
static void twisted_beam(const char *type, const char *mesh, double tol)
{
  char deck[256];
  snprintf(deck, sizeof deck, "input/verification/twisted-beam-%s-%s.inp", mesh, type);
  const char *step1 = run_deck(deck);
  int id = deck_set_first(deck, "MONITOR");
  static const double ref[2] = {1.754e-3, 5.424e-3};
  static const char *col[2] = {"uy_m", "uz_m"};
  for (int k = 0; k < 2; k++) {
    char path[1200];
    snprintf(path, sizeof path, "%.*s-%d/displacements.csv", (int)strlen(step1) - 2, step1, k + 1);
    tu_csv c;
    ck_assert_int_gt(tu_csv_read(path, &c), 0);
    int r = tu_csv_find_row(&c, id);
    ck_assert_int_ge(r, 0);
    double u = tu_csv_get(&c, r, col[k]);
    tu_csv_free(&c);
    printf("verification: twisted-beam %s %s load %s: %s = %.6e, ratio to %.4g = %.4f\n", type,
           mesh, k == 0 ? "y" : "z", col[k], u, ref[k], u / ref[k]);
    ck_assert_msg(fabs(u / ref[k] - 1.0) <= tol, "twisted beam %s %s load %d: ratio %.4f", type,
                  mesh, k + 1, u / ref[k]);
  }
}

START_TEST(test_twisted_beam)
{
  twisted_beam(elem_name[_i], "12x2", 0.02);
}
END_TEST

/* ---- composite strip: a concrete slab offset above a steel plate on the same nodes ----
 * Cantilever L = 5, b = 0.5, tip load P = 10 kN; steel t = 0.02, E = 210 GPa, OFFSET=SPOS;
 * concrete t = 0.2, E = 35 GPa, OFFSET=SNEG; nu = 0. Transformed section: neutral axis z_na,
 * EI, shear stiffness of the layers; tip deflection P L^3 / 3EI + P L / kGA. The elements
 * interpolate the rotations linearly, which for a cantilever under end load leaves the known
 * error -(h / L)^2 / 4 = -6.25e-4 of the bending deflection at 20 elements: the tip is held to
 * 1e-3. The stresses at the three faces of every element, E kappa (z - z_na) with
 * kappa = P (L - x_c) / EI at its centre, to the 9 printed digits (1e-7 of the largest). */
START_TEST(test_composite_strip)
{
  int type = _i;
  const double L = 5.0, B = 0.5, P = 1e4, ts = 0.02, Es = 210e9, tc = 0.2, Ec = 35e9;
  const double E[2] = {Es, Ec}, t[2] = {ts, tc}, zc[2] = {-ts / 2, tc / 2};
  double ea = 0, eaz = 0, ei = 0, kga = 0;
  for (int l = 0; l < 2; l++) {
    ea += E[l] * t[l];
    eaz += E[l] * t[l] * zc[l];
    kga += B * 5.0 / 6.0 * E[l] / 2.0 * t[l];
  }
  double zna = eaz / ea;
  for (int l = 0; l < 2; l++) {
    ei += B * E[l] * (t[l] * t[l] * t[l] / 12 + t[l] * (zc[l] - zna) * (zc[l] - zna));
  }
  double w = P * L * L * L / (3 * ei) + P * L / kga;
  char deck[256], path[1200];
  snprintf(deck, sizeof deck, "input/verification/composite-strip-%s.inp", elem_name[type]);
  const char *step = run_deck(deck);
  tu_csv c;
  snprintf(path, sizeof path, "%s/displacements.csv", step);
  ck_assert_int_gt(tu_csv_read(path, &c), 0);
  int r = tu_csv_find_row(&c, deck_set_first(deck, "MONITOR"));
  ck_assert_int_ge(r, 0);
  double tip = -tu_csv_get(&c, r, "uz_m");
  tu_csv_free(&c);
  snprintf(path, sizeof path, "%s/stress.csv", step);
  ck_assert_int_eq(tu_csv_read(path, &c), 3 * 80);
  static const double face[3] = {0.5, 0.0, -0.5};
  double smax = Ec * P * L / ei * (tc - zna), serr = 0.0;
  for (int q = 0; q < c.nrows; q++) {
    int e = (int)c.v[(size_t)q * (size_t)c.ncols], l = e > 40, i = ((e - 1) % 40) / 2;
    const char *surf = c.text[(size_t)q * (size_t)c.ncols + (size_t)tu_csv_col(&c, "surface")];
    int f = strcmp(surf, "top") == 0 ? 0 : strcmp(surf, "mid") == 0 ? 1 : 2;
    double xc = (i + 0.5) * L / 20, z = zc[l] + face[f] * t[l];
    double ref = E[l] * P * (L - xc) / ei * (z - zna);
    serr = fmax(serr, fabs(tu_csv_get(&c, q, "sxx_pa") - ref) / smax);
  }
  tu_csv_free(&c);
  printf("verification: composite-strip %s: tip %.9g m, transformed section %.9g m (ratio %.6f); "
         "face stresses within %.2g of the largest\n",
         elem_name[type], tip, w, tip / w, serr);
  ck_assert_msg(fabs(tip / w - 1) <= 1e-3, "composite strip %s: tip ratio %.6f", elem_name[type],
                tip / w);
  ck_assert_msg(serr <= 1e-7, "composite strip %s: stress error %.3g", elem_name[type], serr);
}
END_TEST

/* ---- a stiff plate on springs with a point mass and rotary inertia ----
 * SPRING1, SPRING2, SPRINGA (k = 1e5 N/m each, vertical, at the corners), MASS m and ROTARYI
 * (I11, I22, I33) at the centre of a 2.0 x 1.6 x 1.0 m steel plate: a rigid body on springs.
 * Static: every corner uz = -P / 4k, the ground nodes' reactions P / 4; frequency: heave sqrt(4k / M), rocking sqrt(k b^2 / J_x)
 * and sqrt(k a^2 / J_y) with M = rho t a b + m, J_x = rho t a b (b^2 + t^2) / 12 + I11. The
 * plate's own flexibility under the corner forces is far below the springs' (D / a^2 about
 * 5e4 k): 1e-5 holds it. */
START_TEST(test_springs_plate)
{
  const double a = 2.0, b = 1.6, t = 1.0, rho = 7850.0, k = 1e5, m0 = 5000.0, P = 1e4;
  const double I11 = 2000.0, I22 = 3000.0, pm = rho * t * a * b;
  const double f[3] = {sqrt(4 * k / (pm + m0)) / (2 * PI),
                       sqrt(k * b * b / (pm * (b * b + t * t) / 12 + I11)) / (2 * PI),
                       sqrt(k * a * a / (pm * (a * a + t * t) / 12 + I22)) / (2 * PI)};
  const char *deck = "input/verification/springs-plate.inp";
  const char *step1 = run_deck(deck);
  char path[1200];
  tu_csv c;
  snprintf(path, sizeof path, "%s/displacements.csv", step1);
  ck_assert_int_gt(tu_csv_read(path, &c), 0);
  static const int corner[4] = {1, 5, 21, 25};
  double werr = 0.0;
  for (int q = 0; q < 4; q++) {
    int r = tu_csv_find_row(&c, corner[q]);
    ck_assert_int_ge(r, 0);
    werr = fmax(werr, fabs(tu_csv_get(&c, r, "uz_m") / (-P / (4 * k)) - 1));
  }
  tu_csv_free(&c);
  /* the ground nodes of the SPRING2 (102) and the SPRINGA (101) each carry P / 4 */
  snprintf(path, sizeof path, "%s/reactions.csv", step1);
  ck_assert_int_gt(tu_csv_read(path, &c), 0);
  for (int g = 101; g <= 102; g++) {
    int r = tu_csv_find_row(&c, g);
    ck_assert_int_ge(r, 0);
    werr = fmax(werr, fabs(tu_csv_get(&c, r, "fz_n") / (P / 4) - 1));
  }
  tu_csv_free(&c);
  snprintf(path, sizeof path, "%.*s-2/frequencies.csv", (int)strlen(step1) - 2, step1);
  ck_assert_int_eq(tu_csv_read(path, &c), 3);
  double ferr = 0.0;
  for (int q = 0; q < 3; q++) {
    double got = tu_csv_get(&c, q, "freq_hz");
    printf("verification: springs-plate mode %d: %.9f Hz, rigid body on springs %.9f Hz "
           "(%+.2g)\n", q + 1, got, f[q], got / f[q] - 1);
    ferr = fmax(ferr, fabs(got / f[q] - 1));
  }
  tu_csv_free(&c);
  printf("verification: springs-plate corners uz and ground reactions within %.2g of -P / 4k "
         "and P / 4\n", werr);
  ck_assert_msg(werr <= 1e-5 && ferr <= 1e-5, "springs-plate: uz %.3g, frequencies %.3g", werr,
                ferr);
}
END_TEST

/* ---- gravity on an offset shell with non-structural mass: statics of the reactions ----
 * W = (rho t + m_ns) g A = 6867 N. Gravity along -z: the root's reactions sum to fz = W and
 * my = -W x_c; along +x: fx = -W and my = -z0 W, the weight acting on the mid-surface z0 = 0.05 m
 * above the nodes. To the 9 printed digits (1e-8 of W). */
START_TEST(test_offset_nsm_gravity)
{
  const double W = (2500.0 * 0.1 + 100.0) * 9.81 * 2.0, z0 = 0.05, xc = 1.0;
  const char *deck = "input/verification/offset-nsm-gravity.inp";
  const char *step1 = run_deck(deck);
  static const char *col[4] = {"fx_n", "fz_n", "my_nm", "fy_n"};
  const double want[2][4] = {{0.0, W, -W * xc, 0.0}, {-W, 0.0, -z0 * W, 0.0}};
  for (int s = 0; s < 2; s++) {
    char path[1200];
    snprintf(path, sizeof path, "%.*s-%d/reactions.csv", (int)strlen(step1) - 2, step1, s + 1);
    tu_csv c;
    ck_assert_int_gt(tu_csv_read(path, &c), 0);
    double sum[4] = {0, 0, 0, 0};
    for (int n = 1; n <= 4; n += 3) {
      int r = tu_csv_find_row(&c, n);
      ck_assert_int_ge(r, 0);
      for (int k = 0; k < 4; k++) {
        sum[k] += tu_csv_get(&c, r, col[k]);
      }
    }
    tu_csv_free(&c);
    printf("verification: offset-nsm-gravity step %d: reactions fx %.6f, fz %.6f N, my %.6f N m "
           "(expected %.6f, %.6f, %.6f)\n", s + 1, sum[0], sum[1], sum[2], want[s][0], want[s][1],
           want[s][2]);
    for (int k = 0; k < 4; k++) {
      ck_assert_msg(fabs(sum[k] - want[s][k]) <= 1e-8 * W, "step %d %s: %.9g vs %.9g", s + 1,
                    col[k], sum[k], want[s][k]);
    }
  }
}
END_TEST

/* ---- B31 with *BEAM SECTION, SECTION=RECT: a cantilever of one element and a simply
 * supported beam of two, against the Timoshenko beam (exact: the element's stiffness is that
 * of the prismatic beam). a = 0.2 along n1 = -z, b = 0.4 along n2 = +y, k = Cowper's. */
START_TEST(test_beam_rect)
{
  const double E = 2.1e11, nu = 0.3, G = E / (2 * (1 + nu)), a = 0.2, b = 0.4, A = a * b;
  const double k = 10 * (1 + nu) / (12 + 11 * nu), I22 = b * a * a * a / 12;
  const double I11 = a * b * b * b / 12, L = 3.0, Ls = 4.0, P = 1e4;
  const double want[3] = {-(P * L * L * L / (3 * E * I22) + P * L / (k * G * A)),
                          -(P * Ls * Ls * Ls / (48 * E * I22) + P * Ls / (4 * k * G * A)),
                          -(P * L * L * L / (3 * E * I11) + P * L / (k * G * A))};
  static const int node[3] = {2, 12, 2}, step[3] = {1, 1, 2};
  static const char *col[3] = {"uz_m", "uz_m", "uy_m"};
  const char *step1 = run_deck("input/verification/beam-rect.inp");
  for (int q = 0; q < 3; q++) {
    char path[1200];
    snprintf(path, sizeof path, "%.*s-%d/displacements.csv", (int)strlen(step1) - 2, step1,
             step[q]);
    tu_csv c;
    ck_assert_int_gt(tu_csv_read(path, &c), 0);
    int r = tu_csv_find_row(&c, node[q]);
    ck_assert_int_ge(r, 0);
    double got = tu_csv_get(&c, r, col[q]);
    tu_csv_free(&c);
    printf("verification: beam-rect %s of node %d (step %d): %.9g m, Timoshenko beam %.9g m\n",
           col[q], node[q], step[q], got, want[q]);
    ck_assert_msg(fabs(got / want[q] - 1) <= 1e-8, "beam-rect case %d: %.9g vs %.9g", q, got,
                  want[q]);
  }
  /* the section forces (beam_forces.csv): the cantilever's shear P and root moment P L, none
   * at its tip; the simply supported beam's end shear P / 2 and midspan moment P Ls / 4 */
  char path[1200];
  snprintf(path, sizeof path, "%s/beam_forces.csv", step1);
  tu_csv c;
  ck_assert_int_eq(tu_csv_read(path, &c), 6);
  static const double v1[6] = {1, 1, 0.5, 0.5, -0.5, -0.5};
  const double m2[6] = {L, 0, 0, -Ls / 4, -Ls / 4, 0};
  for (int r = 0; r < 6; r++) {
    double v = tu_csv_get(&c, r, "v1_n"), m = tu_csv_get(&c, r, "m2_nm");
    printf("verification: beam-rect element %g end %g: V1 %.6g N, M2 %.6g N m (P %g N)\n",
           tu_csv_get(&c, r, "element"), tu_csv_get(&c, r, "end"), v, m, P);
    ck_assert_msg(fabs(v - v1[r] * P) <= 1e-9 * P && fabs(m - m2[r] * P) <= 1e-9 * P * L,
                  "beam-rect forces row %d: V1 %.9g, M2 %.9g", r, v, m);
    ck_assert_double_eq_tol(tu_csv_get(&c, r, "n_n"), 0.0, 1e-9 * P);
  }
  tu_csv_free(&c);
  /* an *EL PRINT on the set SS: its beams only, in the step that gives it and the next */
  char *text = tu_read_file("input/verification/beam-rect.inp", NULL);
  char *at = strstr(text, "*END STEP");
  ck_assert_ptr_nonnull(at);
  char deck[8192];
  snprintf(deck, sizeof deck, "%.*s*EL PRINT, ELSET=SS\nSF\n%s", (int)(at - text), text, at);
  free(text);
  const char *out = tu_run_deck("beam-forces", tu_scratch_deck("beam-forces", deck));
  for (int st = 1; st <= 2; st++) {
    snprintf(path, sizeof path, "%s/step-%d/beam_forces.csv", out, st);
    ck_assert_int_eq(tu_csv_read(path, &c), 4);
    ck_assert_int_eq(tu_csv_find_row(&c, 1), -1);
    ck_assert_int_ge(tu_csv_find_row(&c, 11), 0);
    tu_csv_free(&c);
  }
}
END_TEST

/* *BEAM GENERAL SECTION: a cantilever in unsymmetric bending (I12 != 0) against the prismatic
 * Timoshenko beam (shear stiffness G A), and the first frequency of a slender simply supported
 * beam against Euler-Bernoulli's, which takes its mass from DENSITY= */
START_TEST(test_beam_general)
{
  const double E = 2.1e11, G = 8e10, A = 0.08, I11 = 1e-3, I12 = 2e-4, I22 = 2.5e-4, L = 3.0;
  const double P = 1e4, det = I11 * I22 - I12 * I12;
  const double u1 = P * L * L * L * I11 / (3 * E * det) + P * L / (G * A);
  const double u2 = -P * L * L * L * I12 / (3 * E * det);
  const char *step1 = run_deck("input/verification/beam-general.inp");
  char path[1200];
  snprintf(path, sizeof path, "%s/displacements.csv", step1);
  tu_csv c;
  ck_assert_int_gt(tu_csv_read(path, &c), 0);
  int r = tu_csv_find_row(&c, 2);
  ck_assert_int_ge(r, 0);
  double uz = tu_csv_get(&c, r, "uz_m"), uy = tu_csv_get(&c, r, "uy_m");
  /* the second cantilever: I12 = 0, its shear stiffness K13 (along n1), K23 (along n2) given */
  const double K13 = 1e8, K23 = 2e8;
  const double v1 = P * L * L * L / (3 * E * I22) + P * L / K13;
  const double v2 = P * L * L * L / (3 * E * I11) + P * L / K23;
  int r4 = tu_csv_find_row(&c, 4);
  ck_assert_int_ge(r4, 0);
  double kz = tu_csv_get(&c, r4, "uz_m"), ky = tu_csv_get(&c, r4, "uy_m");
  tu_csv_free(&c);
  printf("verification: beam-general tip uz %.9g m (Timoshenko %.9g), uy %.9g m (%.9g); with "
         "*TRANSVERSE SHEAR STIFFNESS uz %.9g m (%.9g), uy %.9g m (%.9g)\n",
         uz, -u1, uy, u2, kz, -v1, ky, -v2);
  ck_assert_msg(fabs(uz / -u1 - 1) <= 1e-8 && fabs(uy / u2 - 1) <= 1e-8, "tip %.9g, %.9g", uz, uy);
  ck_assert_msg(fabs(kz / -v1 - 1) <= 1e-8 && fabs(ky / -v2 - 1) <= 1e-8, "tip %.9g, %.9g", kz,
                ky);
  const double Ls = 10.0, As = 0.01, Is = 1e-6, rho = 7850;
  const double f1 = PI / (2 * Ls * Ls) * sqrt(E * Is / (rho * As));
  snprintf(path, sizeof path, "%.*s-2/frequencies.csv", (int)strlen(step1) - 2, step1);
  ck_assert_int_gt(tu_csv_read(path, &c), 0);
  double f = tu_csv_get(&c, 0, "freq_hz");
  tu_csv_free(&c);
  printf("verification: beam-general simply supported f1 %.9g Hz, Euler-Bernoulli %.9g Hz "
         "(%+.2e)\n",
         f, f1, f / f1 - 1);
  ck_assert_msg(fabs(f / f1 - 1) <= 1e-4, "f1 %.9g vs %.9g", f, f1);
}
END_TEST

/* A plate strip with an eccentric stiffener against the composite beam of transformed-section
 * theory: the stiffener's axis off the plate's nodes makes the two bend about their common
 * centroid. Deck 0: B31 with *BEAM GENERAL SECTION and *CENTROID 0.16 m below the plate (shear
 * area h w); deck 1: *BEAM SECTION, SECTION=RECT moved there by *BEAM SECTION OFFSET (shear area
 * 5/6 h w, Cowper's factor of the rectangle at nu = 0). */
START_TEST(test_stiffened_plate_beam)
{
  static const char *const deck[2] = {"input/verification/stiffened-plate-beam.inp",
                                      "input/verification/stiffened-plate-beam-offset.inp"};
  const double E = 2.1e11, G = 1.05e11, L = 10.0, q = 1e4; /* 10 kPa on the 1 m strip */
  const double Ap = 1.0 * 0.02, Ip = 1.0 * 0.02 * 0.02 * 0.02 / 12, As = 0.3 * 0.02;
  const double Is = 0.02 * 0.3 * 0.3 * 0.3 / 12, e = -0.16, zb = As * e / (Ap + As);
  const double I = Ip + Ap * zb * zb + Is + As * (e - zb) * (e - zb);
  const double k = _i == 0 ? 1.0 : 5.0 / 6.0;
  const double want = -(5 * q * L * L * L * L / (384 * E * I) + q * L * L / (8 * G * k * As));
  const char *step = run_deck(deck[_i]);
  char path[1200];
  snprintf(path, sizeof path, "%s/displacements.csv", step);
  tu_csv c;
  ck_assert_int_gt(tu_csv_read(path, &c), 0);
  int r = tu_csv_find_row(&c, 62); /* midspan, on the stiffener */
  ck_assert_int_ge(r, 0);
  double got = tu_csv_get(&c, r, "uz_m");
  tu_csv_free(&c);
  printf("verification: stiffened plate (%s), midspan uz %.9g m, composite beam %.9g m (%+.3f %%; "
         "I %.6g m4 about the centroid %.4f m below the plate)\n",
         _i ? "*BEAM SECTION OFFSET" : "*CENTROID", got, want, 100 * (got / want - 1), I, -zb);
  ck_assert_msg(fabs(got / want - 1) <= 5e-3, "midspan %.9g vs %.9g", got, want);
}
END_TEST

/* A strip of S4, S3 and S4R in one mesh in uniform tension (input/verification/mixed-strip.inp):
 * every node's ux = sigma x / E, uy = -nu sigma y / E and every element's sigma_x = sigma, across
 * the S3 / S4 and S3 / S4R interfaces (the triangles keep the edges they share straight). */
START_TEST(test_mixed_strip)
{
  const double E = 2.1e11, nu = 0.3, sigma = 1e5 / (1.0 * 0.01);
  const char *step = run_deck("input/verification/mixed-strip.inp");
  char path[1200];
  snprintf(path, sizeof path, "%s/displacements.csv", step);
  tu_csv c;
  ck_assert_int_eq(tu_csv_read(path, &c), 21);
  double worst = 0.0, umax = sigma * 3.0 / E;
  for (int r = 0; r < c.nrows; r++) { /* node j * 7 + i + 1 at (0.5 i, 0.5 j) */
    const int id = (int)tu_csv_get(&c, r, "node"), i = (id - 1) % 7, j = (id - 1) / 7;
    worst = fmax(worst, fabs(tu_csv_get(&c, r, "ux_m") - sigma * 0.5 * i / E));
    worst = fmax(worst, fabs(tu_csv_get(&c, r, "uy_m") + nu * sigma * 0.5 * j / E));
  }
  tu_csv_free(&c);
  snprintf(path, sizeof path, "%s/stress.csv", step);
  ck_assert_int_eq(tu_csv_read(path, &c), 3 * 16); /* 8 S4 / S4R and 8 S3 */
  double sworst = 0.0;
  for (int r = 0; r < c.nrows; r++) {
    sworst = fmax(sworst, fabs(tu_csv_get(&c, r, "sxx_pa") - sigma));
  }
  tu_csv_free(&c);
  printf("verification: mixed S4 / S3 / S4R strip in tension: displacements within %.2e of the "
         "largest, sigma_x within %.2e of 10 MPa\n",
         worst / umax, sworst / sigma);
  ck_assert_msg(worst <= 1e-8 * umax && sworst <= 1e-8 * sigma,
                "mixed strip: displacement error %.3g, stress error %.3g", worst / umax,
                sworst / sigma);
}
END_TEST

/* SPRING1, SPRING2 and ROTARYI in *ORIENTATION systems against their closed forms: the springs'
 * stiffness R^T k R, the inertia R^T I R (input/verification/springs-oriented.inp) */
START_TEST(test_springs_oriented)
{
  const double F = 1000.0, c = cos(PI / 6), s = sin(PI / 6);
  const double want1[2] = {F * (c * c / 1e6 + s * s / 4e6), F * c * s * (1 / 1e6 - 1 / 4e6)};
  const double k = 2e6, ky = 3e6, h = sqrt(0.5);
  const double a = k * h * h, b = k * h * h, d = k * h * h + ky, det = a * d - b * b;
  const double want12[2] = {d * F / det, -b * F / det};
  /* det(K - w2 M) = 0, K = diag(1e4, 4e4), M = R^T diag(10, 40) R in the rx, ry plane */
  const double m11 = 10 * c * c + 40 * s * s, m22 = 10 * s * s + 40 * c * c, m12 = -30 * c * s;
  const double A = m11 * m22 - m12 * m12, B = -(1e4 * m22 + 4e4 * m11), C = 1e4 * 4e4;
  const double q = sqrt(B * B - 4 * A * C);
  const double f[2] = {sqrt((-B - q) / (2 * A)) / (2 * PI), sqrt((-B + q) / (2 * A)) / (2 * PI)};
  const char *step1 = run_deck("input/verification/springs-oriented.inp");
  char path[1200];
  snprintf(path, sizeof path, "%s/displacements.csv", step1);
  tu_csv u, fr;
  ck_assert_int_gt(tu_csv_read(path, &u), 0);
  snprintf(path, sizeof path, "%.*s-2/frequencies.csv", (int)strlen(step1) - 2, step1);
  ck_assert_int_gt(tu_csv_read(path, &fr), 0);
  int r1 = tu_csv_find_row(&u, 1), r12 = tu_csv_find_row(&u, 12);
  const double got[6] = {tu_csv_get(&u, r1, "ux_m"),    tu_csv_get(&u, r1, "uy_m"),
                         tu_csv_get(&u, r12, "ux_m"),   tu_csv_get(&u, r12, "uy_m"),
                         tu_csv_get(&fr, 0, "freq_hz"), tu_csv_get(&fr, 1, "freq_hz")};
  const double want[6] = {want1[0], want1[1], want12[0], want12[1], f[0], f[1]};
  static const char *what[6] = {"SPRING1 ux", "SPRING1 uy", "SPRING2 ux",
                                "SPRING2 uy", "ROTARYI f1", "ROTARYI f2"};
  for (int i = 0; i < 6; i++) {
    printf("verification: springs-oriented %s %.9g, closed form %.9g\n", what[i], got[i],
           want[i]);
    ck_assert_msg(fabs(got[i] / want[i] - 1) <= 1e-8, "%s: %.9g vs %.9g", what[i], got[i],
                  want[i]);
  }
  ck_assert_double_eq_tol(tu_csv_get(&u, r1, "uz_m"), 0.0, 1e-15);
  tu_csv_free(&u);
  tu_csv_free(&fr);
}
END_TEST

/* ---- NAFEMS FV15: clamped thin rhombic plate, side 10 m, 45 deg skew, t = 0.05 m ----
 * The NAFEMS targets and the thin-plate (Kirchhoff) frequencies of the same plate by the Ritz
 * method (tools/fv15_ritz.py, 24 x 24 terms, converged to the digits given). The six modes are
 * well separated (at least 6 % apart in both), so computed and reference modes are paired in
 * ascending order; the pairing is checked by each mode's class under the half-turn about the
 * plate's centre, which every deck keeps: a symmetric mode carries vertical effective mass, an
 * antisymmetric one none. Every mesh and element gives the classes in the same order. */
static const double FV15_NAFEMS[6] = {7.938, 12.835, 17.941, 19.133, 24.009, 27.922};
static const double FV15_THIN[6] = {7.90380, 12.82265, 17.85767, 18.93196, 23.69273, 27.63218};
static const int FV15_SYMMETRIC[6] = {1, 0, 1, 0, 0, 0};

/* Run fv15-<n>-<type>.inp, print every mode against both references, check the residuals and
 * the symmetry classes; the frequencies into f. */
static void fv15_run(int n, const char *type, double f[6])
{
  char deck[256], path[1200];
  snprintf(deck, sizeof deck, "input/verification/fv15-%d-%s.inp", n, type);
  snprintf(path, sizeof path, "%s/frequencies.csv", run_deck(deck));
  tu_csv c;
  ck_assert_int_eq(tu_csv_read(path, &c), 6);
  double mass = 8000.0 * 0.05 * 100.0 * sin(PI / 4.0);
  for (int k = 0; k < 6; k++) {
    f[k] = tu_csv_get(&c, k, "freq_hz");
    double share = tu_csv_get(&c, k, "eff_mass_z_kg") / mass;
    double res = tu_csv_get(&c, k, "residual");
    printf("verification: fv15 %s %2dx%-2d mode %d: %.4f Hz, NAFEMS %.3f ratio %.4f (%+.2f %%), "
           "thin plate %.4f (%+.2f %%), vertical effective mass %.3g of the plate's\n", type, n,
           n, k + 1, f[k], FV15_NAFEMS[k], f[k] / FV15_NAFEMS[k],
           100.0 * (f[k] / FV15_NAFEMS[k] - 1.0), FV15_THIN[k],
           100.0 * (f[k] / FV15_THIN[k] - 1.0), share);
    ck_assert_msg(res <= 1e-8, "%s mode %d: residual %.3g", deck, k + 1, res);
    ck_assert_msg(FV15_SYMMETRIC[k] ? share > 0.01 : share < 1e-9,
                  "%s mode %d: vertical effective mass %.3g of the plate's, expected a%s mode",
                  deck, k + 1, share, FV15_SYMMETRIC[k] ? " symmetric" : "n antisymmetric");
  }
  tu_csv_free(&c);
}

/* 12 x 12: the fundamental within f1_tol of NAFEMS, every mode above the thin plate (the
 * elements converge from above) and below hi times NAFEMS. */
static void fv15_coarse(const char *type, double f1_tol, double hi, double f[6])
{
  fv15_run(12, type, f);
  double worst = 0.0;
  int wk = 0;
  for (int k = 0; k < 6; k++) {
    double r = f[k] / FV15_NAFEMS[k];
    if (fabs(r - 1.0) > worst) {
      worst = fabs(r - 1.0);
      wk = k;
    }
    ck_assert_msg(f[k] > FV15_THIN[k] && r <= hi, "fv15 %s 12x12 mode %d: %.4f Hz, not between "
                  "the thin plate's %.4f and %.2f x NAFEMS", type, k + 1, f[k], FV15_THIN[k], hi);
  }
  printf("verification: fv15 %s 12x12 worst |error| %.2f %% (mode %d); mode 1 %+.2f %%, "
         "tolerance %.1f %%\n", type, 100.0 * worst, wk + 1,
         100.0 * (f[0] / FV15_NAFEMS[0] - 1.0), 100.0 * f1_tol);
  ck_assert_msg(fabs(f[0] / FV15_NAFEMS[0] - 1.0) <= f1_tol, "fv15 %s 12x12 mode 1: %.4f Hz",
                type, f[0]);
}

/* 12 / 24 / 48: every mode converges monotonically (from above if from_above, else from
 * below) with observed order p = log2((f12 - f24) / (f24 - f48)) in [pmin, pmax]; the 48 x 48
 * value within fine_tol of NAFEMS and the Richardson value f48 + (f48 - f24) / (2^p - 1) with
 * p = 2 within rich_tol of the thin plate. */
static void fv15_convergence(const char *type, int from_above, double pmin, double pmax,
                             double fine_tol, double rich_tol)
{
  static const int n[3] = {12, 24, 48};
  double f[3][6];
  for (int l = 0; l < 3; l++) {
    fv15_run(n[l], type, f[l]);
  }
  for (int k = 0; k < 6; k++) {
    double d1 = f[0][k] - f[1][k], d2 = f[1][k] - f[2][k];
    double sgn = from_above ? 1.0 : -1.0;
    ck_assert_msg(sgn * d1 > 0.0 && sgn * d2 > 0.0, "fv15 %s mode %d: not monotone from %s "
                  "(%.6g %.6g %.6g)", type, k + 1, from_above ? "above" : "below", f[0][k],
                  f[1][k], f[2][k]);
    double p = log2(d1 / d2), rich = f[2][k] - d2 / 3.0;
    double e48 = f[2][k] / FV15_NAFEMS[k] - 1.0, er = rich / FV15_THIN[k] - 1.0;
    printf("verification: fv15 %s 12/24/48 mode %d: %.4f %.4f %.4f Hz, order %.2f, 48x48 %+.2f %% "
           "from NAFEMS; Richardson %.4f Hz, %+.3f %% from the thin plate, %+.3f %% from NAFEMS\n",
           type, k + 1, f[0][k], f[1][k], f[2][k], p, 100.0 * e48, rich, 100.0 * er,
           100.0 * (rich / FV15_NAFEMS[k] - 1.0));
    ck_assert_msg(p >= pmin && p <= pmax, "fv15 %s mode %d: observed order %.2f", type, k + 1, p);
    ck_assert_msg(fabs(e48) <= fine_tol, "fv15 %s 48x48 mode %d: %.4f Hz, %.2f %% from %.3f",
                  type, k + 1, f[2][k], 100.0 * e48, FV15_NAFEMS[k]);
    ck_assert_msg(fabs(er) <= rich_tol, "fv15 %s mode %d: Richardson %.5g, %.3f %% from %.5g",
                  type, k + 1, rich, 100.0 * er, FV15_THIN[k]);
  }
}

/* S4 at 12 x 12: +2.6 % (mode 1) to +16.4 % (mode 5) high. About two elements per half wave
 * along the skew in modes 5 and 6: a bilinear element with consistent mass is that far above
 * at this mesh and converges at second order (test_fv15_convergence). The bands hold the
 * measured accuracy: mode 1 within 3 %, every mode above the thin plate and below 1.18 times
 * NAFEMS. */
START_TEST(test_fv15_s4)
{
  double f[6];
  fv15_coarse("s4", 0.03, 1.18, f);
}
END_TEST

/* S4R is S4 on parallelograms (include/girder/shell.h): every mode equal to the printed digits. */
START_TEST(test_fv15_s4r)
{
  double f[6], g[6];
  fv15_coarse("s4r", 0.03, 1.18, f);
  fv15_run(12, "s4", g);
  for (int k = 0; k < 6; k++) {
    ck_assert_msg(fabs(f[k] - g[k]) <= 1e-8 * g[k], "fv15 12x12 mode %d: S4R %.9g, S4 %.9g",
                  k + 1, f[k], g[k]);
  }
}
END_TEST

/* S4 converges from above at second order; it includes transverse shear and rotary inertia,
 * which lower the thin-plate frequencies by about 0.1 % here. The NAFEMS targets lie 0.1 % to
 * 1.3 % above the thin-plate values (docs/verification.md), so the finest mesh is held to 2 %
 * of them and the extrapolation to 0.3 % of the thin plate. */
START_TEST(test_fv15_s4_convergence)
{
  fv15_convergence("s4", 1, 1.7, 2.3, 0.02, 0.003);
}
END_TEST

/* ---- S3 (DKT bending, ANDES membrane) on the triangulated roof, cylinder and FV15 plate - */

/* girder's target for S3 on the roof is 16 x 16 within 3 % of 0.3024. The roof's free edge
 * bends in the shell's own plane; with Felippa's optimal membrane triangle (shell3.h) S3
 * converges from above, as S4 does: 1.0831, 1.0139, 0.9987 (the constant-strain membrane
 * S3 had before gave 0.7035, 0.8563, 0.9517). The test asserts the target and that the
 * error falls from mesh to mesh (docs/verification.md). */

START_TEST(test_scordelis_lo_s3)
{
  double ratio[3];
  scordelis_series("s3", ratio);
  for (int m = 1; m < 3; m++) {
    ck_assert_msg(fabs(ratio[m] - 1.0) < fabs(ratio[m - 1] - 1.0),
                  "Scordelis-Lo s3: ratios %.4f %.4f %.4f do not converge towards 1", ratio[0],
                  ratio[1], ratio[2]);
  }
  printf("verification: scordelis-lo s3 16x16 target (within 3 %%): ratio %.4f\n", ratio[2]);
  ck_assert_msg(fabs(ratio[2] - 1.0) <= 0.03, "Scordelis-Lo s3 16x16: ratio %.4f", ratio[2]);
}
END_TEST

/* The cylinder's targets for S3 are the quadrilaterals': 0.90 at 16 x 16, 0.97 at 32 x 32. */
START_TEST(test_pinched_cylinder_s3)
{
  pinched_series("s3", 0.90, 0.97);
}
END_TEST

/* S3 at 12 x 12: -0.1 % (mode 1) to +2.7 % (mode 5) from NAFEMS, +0.3 % to +4.0 % from the
 * thin plate: DKT is a Kirchhoff element and errs far less than S4 at this mesh. The bands hold
 * the measured accuracy: mode 1 within 1 %, every mode above the thin plate and below 1.03
 * times NAFEMS. */
START_TEST(test_fv15_s3)
{
  double f[6];
  fv15_coarse("s3", 0.01, 1.03, f);
}
END_TEST

/* S3 converges from above at second order to the thin plate itself (it has no shear
 * deformation): the extrapolation is held to 0.1 % of the thin plate, the 48 x 48 mesh to 2 % of
 * NAFEMS. */
START_TEST(test_fv15_s3_convergence)
{
  fv15_convergence("s3", 1, 1.7, 2.3, 0.02, 0.001);
}
END_TEST

/* ---- S8R: the roof, the cylinder, the twisted beam, FV52 and FV15 from decks ----
 * girder's targets for the 8-node shell: Scordelis-Lo 8 x 8 within 1 % of 0.3024, the
 * pinched cylinder at 16 x 16 at least 0.97, the twisted beam within 2 % (12 x 2 and the
 * coarser 6 x 1: the same nodes as the 4-node 12 x 2 mesh has elements), FV52 at 8 x 8 with
 * all eight modes within 1 % of NAFEMS, FV15 at 12 x 12 with all six within 2 %. */

/* The membrane patch with S8R (midside nodes on the five quads' edges): exact. The bending
 * patch is not, on these general quadrilaterals (docs/elements.md, S8R's known limits). */
START_TEST(test_patch_membrane_s8r)
{
  patch_of("membrane", "s8r");
  patch_of("membrane-rot", "s8r");
}
END_TEST

START_TEST(test_scordelis_lo_s8r)
{
  double ratio[3];
  scordelis_series("s8r", ratio);
  ck_assert_msg(fabs(ratio[1] - 1.0) <= 0.01, "Scordelis-Lo 8x8 S8R ratio %.4f outside 1 %%",
                ratio[1]);
  ck_assert_msg(fabs(ratio[2] - 1.0) <= 0.01, "Scordelis-Lo 16x16 S8R ratio %.4f outside 1 %%",
                ratio[2]);
}
END_TEST

START_TEST(test_pinched_cylinder_s8r)
{
  pinched_series("s8r", 0.97, 0.99);
}
END_TEST

START_TEST(test_twisted_beam_s8r)
{
  twisted_beam("s8r", "12x2", 0.02);
  twisted_beam("s8r", "6x1", 0.02);
}
END_TEST

/* FV52 (10 x 10 x 1 m, hard simple support) with S8R at 4, 8, 16: every mode converges from
 * above, and at 8 x 8 all eight are within 1 % of NAFEMS. */
START_TEST(test_fv52_s8r)
{
  static const double nafems[8] = {45.897, 109.44, 109.44, 167.89, 204.51, 204.51, 256.50, 256.50};
  static const int n[3] = {4, 8, 16};
  double f[3][8];
  for (int l = 0; l < 3; l++) {
    char deck[256], path[1200];
    snprintf(deck, sizeof deck, "input/verification/fv52-%d-s8r.inp", n[l]);
    snprintf(path, sizeof path, "%s/frequencies.csv", run_deck(deck));
    tu_csv c;
    ck_assert_int_eq(tu_csv_read(path, &c), 10);
    for (int k = 0; k < 8; k++) {
      f[l][k] = tu_csv_get(&c, k, "freq_hz");
      ck_assert_msg(tu_csv_get(&c, k, "residual") <= 1e-8, "%s mode %d: residual", deck, k + 1);
    }
    tu_csv_free(&c);
  }
  double worst = 0.0;
  for (int k = 0; k < 8; k++) {
    double e = f[1][k] / nafems[k] - 1.0;
    printf("verification: fv52 s8r mode %d: 4x4 %.4f, 8x8 %.4f (%+.3f %% from NAFEMS %.3f), "
           "16x16 %.4f Hz\n", k + 1, f[0][k], f[1][k], 100.0 * e, nafems[k], f[2][k]);
    ck_assert_msg(f[0][k] > f[1][k] && f[1][k] > f[2][k], "fv52 s8r mode %d not from above", k + 1);
    worst = fmax(worst, fabs(e));
  }
  printf("verification: fv52 s8r 8x8 worst |error| of 8 modes %.3f %% (target 1 %%)\n",
         100.0 * worst);
  ck_assert_msg(worst <= 0.01, "fv52 s8r 8x8: a mode %.3f %% from NAFEMS", 100.0 * worst);
}
END_TEST

START_TEST(test_fv15_s8r)
{
  double f[6], g[6];
  char path[1200];
  tu_csv c; /* 6 x 6: its modes 2 and 3 come in the other order (not held to the classes) */
  snprintf(path, sizeof path, "%s/frequencies.csv", run_deck("input/verification/fv15-6-s8r.inp"));
  ck_assert_int_eq(tu_csv_read(path, &c), 6);
  for (int k = 0; k < 6; k++) {
    g[k] = tu_csv_get(&c, k, "freq_hz");
  }
  tu_csv_free(&c);
  fv15_run(12, "s8r", f);
  double worst = 0.0;
  for (int k = 0; k < 6; k++) {
    worst = fmax(worst, fabs(f[k] / FV15_NAFEMS[k] - 1.0));
    ck_assert_msg(g[k] > f[k], "fv15 s8r mode %d: 6x6 %.5g not above 12x12 %.5g", k + 1, g[k],
                  f[k]);
  }
  printf("verification: fv15 s8r 12x12 worst |error| of 6 modes %.3f %% (target 2 %%)\n",
         100.0 * worst);
  ck_assert_msg(worst <= 0.02, "fv15 s8r 12x12: a mode %.3f %% from NAFEMS", 100.0 * worst);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("verification");
  TCase *tp = tcase_create("patch");
  tcase_set_timeout(tp, 60);
  tcase_add_loop_test(tp, test_patch_membrane, 0, 2);
  tcase_add_loop_test(tp, test_patch_bending, 0, 2);
  tcase_add_loop_test(tp, test_patch_membrane_rot, 0, 2);
  tcase_add_loop_test(tp, test_patch_bending_rot, 0, 2);
  suite_add_tcase(s, tp);
  TCase *tb = tcase_create("benchmarks");
  tcase_set_timeout(tb, 300);
  tcase_add_loop_test(tb, test_scordelis_lo, 0, 2);
  tcase_add_loop_test(tb, test_pinched_cylinder, 0, 2);
  tcase_add_loop_test(tb, test_twisted_beam, 0, 2);
  tcase_add_loop_test(tb, test_composite_strip, 0, 2);
  tcase_add_test(tb, test_springs_plate);
  tcase_add_test(tb, test_offset_nsm_gravity);
  tcase_add_test(tb, test_beam_rect);
  tcase_add_test(tb, test_beam_general);
  tcase_add_loop_test(tb, test_stiffened_plate_beam, 0, 2);
  tcase_add_test(tb, test_mixed_strip);
  tcase_add_test(tb, test_springs_oriented);
  suite_add_tcase(s, tb);
  TCase *tf = tcase_create("fv15");
  tcase_set_timeout(tf, 300);
  tcase_add_test(tf, test_fv15_s4);
  tcase_add_test(tf, test_fv15_s4r);
  tcase_add_test(tf, test_fv15_s4_convergence);
  suite_add_tcase(s, tf);
  TCase *t3 = tcase_create("s3");
  tcase_set_timeout(t3, 300);
  tcase_add_test(t3, test_scordelis_lo_s3);
  tcase_add_test(t3, test_pinched_cylinder_s3);
  tcase_add_test(t3, test_fv15_s3);
  tcase_add_test(t3, test_fv15_s3_convergence);
  suite_add_tcase(s, t3);
  TCase *t8 = tcase_create("s8r");
  tcase_set_timeout(t8, 300);
  tcase_add_test(t8, test_patch_membrane_s8r);
  tcase_add_test(t8, test_scordelis_lo_s8r);
  tcase_add_test(t8, test_pinched_cylinder_s8r);
  tcase_add_test(t8, test_twisted_beam_s8r);
  tcase_add_test(t8, test_fv52_s8r);
  tcase_add_test(t8, test_fv15_s8r);
  suite_add_tcase(s, t8);
  Suite *all[] = {s, NULL};
  return tu_run_suites(all);
}

/* test_passage_roll.c — vehicles that roll in a *PASSAGE (input/verification/passage-roll.inp):
 *  - the planar limit with COUPLING=BEAM: the rolling lorry on identical wheel tracks loads the
 *    two halves of its lane with half of each axle, and gives the planar lorry's envelope
 *    (every max/min array of envelope.vtu), monitors and axle forces; with COUPLING=SHELL on the
 *    lane over the girder's axis of symmetry the same, its two wheels seeing the same deck;
 *  - off the axis on the road's two tracks its wheels carry and see different loads, and its
 *    deck twists;
 *  - each wheel loads and sees its own point of the deck (passage-roll-wheels.inp): on a slow
 *    crossing the VBI's deflection under each wheel is the corrected shell deflection at the node
 *    it stands on, its residual flexibility included, and the two wheels' differ;
 *  - a lorry stream of Fatigue Load Model 4 with LORRY MODEL=ROLL on identical tracks: the same
 *    lorries and the damage of every element surface of the DYNAMIC (planar) stream.
 * The envelopes agree to 1e-7 of each array's peak: the correction fields' stresses are stored in
 * single precision (6e-8), and the rolling lorry's come from the halves' fields. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../testutil.h"

#define DECK "input/verification/passage-roll.inp"

static const char *out;

static void run_deck(void)
{
  if (!out) {
    out = tu_run_deck("passage-roll", DECK);
  }
}

static void read_csv(int step, const char *name, tu_csv *t)
{
  char path[1024];
  snprintf(path, sizeof path, "%s/step-%d/%s", out, step, name);
  ck_assert_msg(tu_csv_read(path, t) > 0, "%s", path);
}

/* step `roll`'s envelope, monitors and contacts are step `planar`'s; shell: the wheels'
 * deflections too */
static void check_planar_limit(int planar, int roll, int shell)
{
  run_deck();
  char cmd[2048];
  snprintf(cmd, sizeof cmd,
           "/usr/bin/python3 tools/vtu_check.py %s/step-%d/envelope.vtu --envelope-of "
           "%s/step-%d/envelope.vtu --tol 1e-7",
           out, roll, out, planar);
  ck_assert_msg(system(cmd) == 0, "step %d's envelope is not step %d's", roll, planar);
  tu_csv mp, mr, cp, cr;
  read_csv(planar, "monitors.csv", &mp);
  read_csv(roll, "monitors.csv", &mr);
  ck_assert_int_eq(mp.nrows, mr.nrows);
  double peak = 0.0, d = 0.0;
  for (int i = 0; i < mp.nrows; i++) {
    double a = tu_csv_get(&mp, i, "W_MID_uz_m"), b = tu_csv_get(&mr, i, "W_MID_uz_m");
    peak = fmax(peak, fabs(a));
    d = fmax(d, fabs(a - b));
  }
  ck_assert_msg(d <= 1e-7 * peak, "step %d: midspan deflection differs by %g of %g m", roll, d,
                peak);
  read_csv(planar, "contact.csv", &cp);
  read_csv(roll, "contact.csv", &cr);
  ck_assert_int_eq(cp.nrows, cr.nrows);
  double df = 0.0, dw = 0.0, fpk = 0.0, wpk = 0.0;
  for (int i = 0; i < cp.nrows; i++) {
    for (int a = 1; a <= 5; a++) {
      char n[64], l[64], r[64];
      snprintf(n, sizeof n, "fc_HGV_%d_n", a);
      snprintf(l, sizeof l, "fc_HGVR_%dL_n", a);
      snprintf(r, sizeof r, "fc_HGVR_%dR_n", a);
      double F = tu_csv_get(&cp, i, n);
      fpk = fmax(fpk, fabs(F));
      df = fmax(df, fabs(F - tu_csv_get(&cr, i, l) - tu_csv_get(&cr, i, r)));
      if (shell) {
        snprintf(n, sizeof n, "w_HGV_%d_m", a);
        snprintf(l, sizeof l, "w_HGVR_%dL_m", a);
        snprintf(r, sizeof r, "w_HGVR_%dR_m", a);
        double w = tu_csv_get(&cp, i, n);
        wpk = fmax(wpk, fabs(w));
        dw = fmax(dw, fmax(fabs(w - tu_csv_get(&cr, i, l)), fabs(w - tu_csv_get(&cr, i, r))));
      }
    }
  }
  ck_assert_msg(df <= 1e-7 * fpk, "step %d: axle force vs its wheels' by %g of %g N", roll, df,
                fpk);
  ck_assert_msg(dw <= 1e-7 * wpk, "step %d: deflection under the wheels by %g of %g m", roll, dw,
                wpk);
  tu_csv_free(&mp);
  tu_csv_free(&mr);
  tu_csv_free(&cp);
  tu_csv_free(&cr);
}

START_TEST(test_planar_limit_beam)
{
  check_planar_limit(2, 3, 0);
}
END_TEST

START_TEST(test_planar_limit_shell)
{
  check_planar_limit(4, 5, 1);
}
END_TEST

/* 2.5 m off the axis on two tracks: the wheels differ, the deck under them twists, and the
 * lorry's axle forces still carry its weight on average */
START_TEST(test_eccentric)
{
  run_deck();
  tu_csv c;
  read_csv(6, "contact.csv", &c);
  double dF = 0.0, dw = 0.0, Fpk = 0.0;
  for (int i = 0; i < c.nrows; i++) {
    for (int a = 1; a <= 5; a++) {
      char l[64], r[64];
      snprintf(l, sizeof l, "fc_HGVR_%dL_n", a);
      snprintf(r, sizeof r, "fc_HGVR_%dR_n", a);
      double fl = tu_csv_get(&c, i, l), fr = tu_csv_get(&c, i, r);
      Fpk = fmax(Fpk, fmax(fl, fr));
      dF = fmax(dF, fabs(fl - fr));
      snprintf(l, sizeof l, "w_HGVR_%dL_m", a);
      snprintf(r, sizeof r, "w_HGVR_%dR_m", a);
      dw = fmax(dw, fabs(tu_csv_get(&c, i, l) - tu_csv_get(&c, i, r)));
    }
  }
  ck_assert_msg(dF > 0.02 * Fpk, "wheel forces differ by %g of %g N only", dF, Fpk);
  ck_assert_msg(dw > 1e-5, "the deck under the two wheels differs by %g m only", dw);
  tu_csv_free(&c);
}
END_TEST

/* the same lorries, and the same damage at every element surface and monitor */
START_TEST(test_stream_planar_limit)
{
  run_deck();
  char a[1024], b[1024];
  snprintf(a, sizeof a, "%s/step-8/lorries.csv", out);
  snprintf(b, sizeof b, "%s/step-9/lorries.csv", out);
  /* lorry, type, speed, road, road seed, lane: the draw does not depend on the lorry model */
  tu_csv la, lb;
  ck_assert_int_eq(tu_csv_read(a, &la), 4);
  ck_assert_int_eq(tu_csv_read(b, &lb), 4);
  for (int i = 0; i < 4; i++) {
    for (int k = 0; k < 6; k++) {
      ck_assert_msg(strcmp(la.text[i * la.ncols + k], lb.text[i * lb.ncols + k]) == 0,
                    "lorry %d, column %s differs", i + 1, la.header[k]);
    }
  }
  tu_csv_free(&la);
  tu_csv_free(&lb);
  const char *files[] = {"damage.csv", "fatigue.csv"};
  for (int k = 0; k < 2; k++) {
    tu_csv p, r;
    read_csv(8, files[k], &p);
    read_csv(9, files[k], &r);
    ck_assert_int_eq(p.nrows, r.nrows);
    double peak = 0.0, d = 0.0;
    for (int i = 0; i < p.nrows; i++) {
      double x = tu_csv_get(&p, i, "damage"), y = tu_csv_get(&r, i, "damage");
      peak = fmax(peak, x);
      d = fmax(d, fabs(x - y));
      ck_assert_double_eq(tu_csv_get(&p, i, "cycles"), tu_csv_get(&r, i, "cycles"));
    }
    /* ranges to 1e-7 of the peak, damage as their cube */
    ck_assert_msg(peak > 0.0 && d <= 3e-7 * peak, "%s: damage differs by %g of %g", files[k], d,
                  peak);
    tu_csv_free(&p);
    tu_csv_free(&r);
  }
  /* rolling lorries off the axis on two tracks: a damage of their own */
  tu_csv e;
  read_csv(10, "fatigue.csv", &e);
  ck_assert(tu_csv_get(&e, 0, "damage") > 0.0);
  tu_csv_free(&e);
}
END_TEST

/* the VBI's deflection under each wheel (contact.csv) when its axle is at x = 20 m against the
 * shell's at the wheel's node (monitors.csv) */
START_TEST(test_wheels_own_points)
{
  const char *o = tu_run_deck("passage-roll-wheels", "input/verification/passage-roll-wheels.inp");
  char path[1024];
  tu_csv c, m;
  snprintf(path, sizeof path, "%s/step-2/contact.csv", o);
  ck_assert_int_gt(tu_csv_read(path, &c), 100);
  snprintf(path, sizeof path, "%s/step-2/monitors.csv", o);
  ck_assert_int_eq(tu_csv_read(path, &m), c.nrows);
  double worst = 0.0, wl = 0.0, wr = 0.0;
  for (int a = 0; a < 2; a++) {
    int best = 0;
    for (int i = 0; i < c.nrows; i++) {
      double x = tu_csv_get(&c, i, "x_R2_m") - 4.0 * a;
      best = fabs(x - 20.0) < fabs(tu_csv_get(&c, best, "x_R2_m") - 4.0 * a - 20.0) ? i : best;
    }
    ck_assert_double_eq_tol(tu_csv_get(&c, best, "x_R2_m") - 4.0 * a, 20.0, 1e-6);
    for (int side = 0; side < 2; side++) {
      char col[64];
      snprintf(col, sizeof col, "w_R2_%d%c_m", a + 1, side ? 'R' : 'L');
      double wv = tu_csv_get(&c, best, col);
      double ws = -tu_csv_get(&m, best, side ? "W_R_uz_m" : "W_L_uz_m");
      worst = fmax(worst, tu_rel(wv, ws));
      *(side ? &wr : &wl) = ws;
    }
  }
  printf("rolling wheels on their own points: VBI vs shell under the wheels %.2e; deck under the "
         "left wheel %.6g m, the right %.6g m\n", worst, wl, wr);
  ck_assert_msg(worst < 1e-4, "VBI vs shell under the wheels: %g", worst);
  ck_assert_msg(fabs(wr - wl) > 0.1 * wl, "the deck under the wheels: %g and %g m", wl, wr);
  tu_csv_free(&c);
  tu_csv_free(&m);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("passage_roll");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 300);
  tcase_add_test(tc, test_planar_limit_beam);
  tcase_add_test(tc, test_planar_limit_shell);
  tcase_add_test(tc, test_eccentric);
  tcase_add_test(tc, test_stream_planar_limit);
  tcase_add_test(tc, test_wheels_own_points);
  suite_add_tcase(s, tc);
  Suite *all[] = {s, NULL};
  return tu_run_suites(all);
}

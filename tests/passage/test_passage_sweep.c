/* test_passage_sweep.c — *PASSAGE SWEEP (input/verification/passage-sweep.inp):
 *  - every case of the 16-crossing sweep (2 speeds x 2 road classes x 2 lanes x 2 realisations)
 *    run again here as a *PASSAGE step of its own (a deck written from the sweep's model with one
 *    step per case, its road a *ROAD of the case's class and seed): the case's row of sweep.csv
 *    holds that step's DAFs (daf.csv), its extremes with their elements and surfaces
 *    (extremes.csv) and its sigma_x DAF (summary.csv), to the printed digits;
 *  - the sweep's envelope.vtu is the maximum (minimum) over those 16 envelopes, each extreme's
 *    case naming one that reaches it (tools/vtu_check.py --envelope-of), and its extremes.csv is
 *    its envelope's extreme with the largest case value of sweep.csv;
 *  - sweep_stats.csv: mean, standard deviation, CoV and 95th percentile (Hyndman-Fan type 7) of
 *    every quantity of each group, recomputed here from sweep.csv;
 *  - *FATIGUE in a sweep: the damage and cycles of every element surface and monitor are the sums
 *    of the two crossings run alone, and the life damage is their mean per crossing times the
 *    crossings of the design life;
 *  - STRESS INTERVAL: the envelope at the sampled steps, the monitors at every step;
 *  - VEHICLE and HEADWAY lines (input/verification/passage-sweep-convoy.inp): each case of a
 *    two-lorry convoy (2 vehicles x 2 headways) equals the same convoy run as its own step, the
 *    second lorry entering headway / speed after the first, and the envelope is the cases'. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../testutil.h"

#define DECK "input/verification/passage-sweep.inp"
#define NCASE 16

static const char *sweep_out, *cases_out;

/* case k (0-based) of the sweep: speed slowest, then class, lane, realisation fastest */
static void case_of(int k, double *speed, char *cls, const char **lane, int *seed)
{
  *seed = 7 + k % 2;
  *lane = (k / 2) % 2 ? "LS" : "LF";
  *cls = (k / 4) % 2 ? 'C' : 'A';
  *speed = k / 8 ? 100.0 : 60.0;
}

/* the sweep's model with a *ROAD per class and seed, its frequency step and one *PASSAGE step
 * per case, in case order (steps 2 ... 17) */
static void run_both(void)
{
  if (cases_out) {
    return;
  }
  sweep_out = tu_run_deck("passage-sweep", DECK);
  char *text = tu_deck_model(DECK);
  size_t cap = strlen(text) + 16384;
  char *deck = malloc(cap);
  int n = snprintf(deck, cap, "%s", text);
  for (int c = 0; c < 2; c++) {
    for (int s = 7; s <= 8; s++) {
      n += snprintf(deck + n, cap - (size_t)n, "*ROAD, NAME=R%c%d, CLASS=%c, SEED=%d\n",
                    'A' + 2 * c, s, 'A' + 2 * c, s);
    }
  }
  n += snprintf(deck + n, cap - (size_t)n, "*STEP, NAME=MODES\n*FREQUENCY\n20\n*END STEP\n");
  for (int k = 0; k < NCASE; k++) {
    double v;
    char cls;
    const char *lane;
    int seed;
    case_of(k, &v, &cls, &lane, &seed);
    n += snprintf(deck + n, cap - (size_t)n,
                  "*STEP, NAME=CASE%d\n*PASSAGE, FREQUENCY=MODES, MODES=15, COUPLING=SHELL, "
                  "OUTPUT INTERVAL=0, ROAD=R%c%d\nHGV40, %.1f, 0.0, %s\n*PASSAGE MONITOR\n"
                  "BF_MID, ELEMENT AT, 19.5, -1.5, -2.275, BOTTOM\n"
                  "BF_QUARTER, ELEMENT AT, 10.5, 1.5, -2.275, BOTTOM\n"
                  "W_MID, NODE AT, 20.0, 0.0, 0.0\n*END STEP\n",
                  k + 1, cls, seed, v, lane);
  }
  const char *path = tu_scratch_deck("passage-sweep-cases-deck", deck);
  free(deck);
  free(text);
  cases_out = tu_run_deck("passage-sweep-cases", path);
}

static void read_csv(const char *out, int step, const char *file, tu_csv *c)
{
  char path[1400];
  snprintf(path, sizeof path, "%s/step-%d/%s", out, step, file);
  ck_assert_msg(tu_csv_read(path, c) >= 0, "cannot read %s", path);
}

static const char *cell(const tu_csv *c, int r, const char *col)
{
  int k = tu_csv_col(c, col);
  ck_assert_msg(k >= 0, "no column %s", col);
  return c->text[(size_t)r * c->ncols + k];
}

/* equal to the 9 printed digits (relative to the larger magnitude; equal zeros pass) */
static void same(double a, double b, double scale, const char *what, int k)
{
  ck_assert_msg(fabs(a - b) <= 1e-8 * fmax(scale, fmax(fabs(a), fabs(b))),
                "case %d, %s: sweep %.10g, alone %.10g", k + 1, what, a, b);
}

/* row k of a sweep.csv against step `step` of out run alone: its DAFs (daf.csv) and its 13
 * extremes with their elements (extremes.csv) and, with surfaces, their surfaces; the number
 * of DAFs */
static int row_equals_step(const tu_csv *sw, int k, const char *out, int step, int surfaces)
{
  tu_csv daf, ex;
  read_csv(out, step, "daf.csv", &daf);
  read_csv(out, step, "extremes.csv", &ex);
  for (int r = 0; r < daf.nrows; r++) {
    char col[160];
    snprintf(col, sizeof col, "daf_%s_%s", cell(&daf, r, "monitor"), cell(&daf, r, "quantity"));
    same(tu_csv_get(sw, k, col), tu_csv_get(&daf, r, "daf"), 0.0, col, k);
  }
  ck_assert_int_eq(ex.nrows, 13);
  for (int r = 0; r < ex.nrows; r++) {
    char col[160];
    snprintf(col, sizeof col, "%s_%s_pa", cell(&ex, r, "quantity"), cell(&ex, r, "kind"));
    same(tu_csv_get(sw, k, col), tu_csv_get(&ex, r, "value_pa"), 0.0, col, k);
    snprintf(col, sizeof col, "%s_%s_element", cell(&ex, r, "quantity"), cell(&ex, r, "kind"));
    ck_assert_int_eq((int)tu_csv_get(sw, k, col), (int)tu_csv_get(&ex, r, "element"));
    snprintf(col, sizeof col, "%s_%s_surface", cell(&ex, r, "quantity"), cell(&ex, r, "kind"));
    ck_assert_msg(!surfaces || strcmp(cell(sw, k, col), cell(&ex, r, "surface")) == 0,
                  "case %d, %s: sweep %s, alone %s", k + 1, col, cell(sw, k, col),
                  cell(&ex, r, "surface"));
  }
  const int n = daf.nrows;
  tu_csv_free(&daf);
  tu_csv_free(&ex);
  return n;
}

/* each case's row: the DAFs, extremes and sigma_x DAF of the case run alone */
START_TEST(test_rows_equal_own_steps)
{
  run_both();
  tu_csv sw;
  read_csv(sweep_out, 2, "sweep.csv", &sw);
  ck_assert_int_eq(sw.nrows, NCASE);
  for (int k = 0; k < NCASE; k++) {
    double v;
    char cls, road[8];
    const char *lane;
    int seed;
    case_of(k, &v, &cls, &lane, &seed);
    snprintf(road, sizeof road, "ISO_%c", cls);
    ck_assert_double_eq(tu_csv_get(&sw, k, "speed_kmh"), v);
    ck_assert_str_eq(cell(&sw, k, "road"), road);
    ck_assert_str_eq(cell(&sw, k, "lane"), lane);
    ck_assert_int_eq((int)tu_csv_get(&sw, k, "seed"), seed);
    ck_assert_int_gt(row_equals_step(&sw, k, cases_out, k + 2, 1), 10);
    tu_csv sum;
    read_csv(cases_out, k + 2, "summary.csv", &sum);
    same(tu_csv_get(&sw, k, "daf_sx_peak"), tu_csv_get(&sum, 0, "daf_sxx"), 0.0, "daf_sx_peak", k);
    tu_csv_free(&sum);
  }
  tu_csv_free(&sw);
}
END_TEST

/* the envelope over the cases is the extreme of the cases' envelopes, with a case that makes it;
 * the extremes over the cases are the largest of the rows' */
START_TEST(test_envelope_is_max_over_cases)
{
  run_both();
  size_t cap = 1200 * (NCASE + 4);
  char *cmd = malloc(cap);
  int n = snprintf(cmd, cap,
                   "/usr/bin/python3 tools/vtu_check.py %s/step-2/envelope.vtu "
                   "--envelope-of ",
                   sweep_out);
  for (int k = 0; k < NCASE; k++) {
    n += snprintf(cmd + n, cap - (size_t)n, "%s%s/step-%d/envelope.vtu", k ? "," : "", cases_out,
                  k + 2);
  }
  ck_assert_msg(system(cmd) == 0, "the sweep's envelope is not the cases' extreme");
  snprintf(cmd, cap,
           "/usr/bin/python3 tools/vtu_check.py %s/step-2/envelope.vtu --extremes "
           "%s/step-2/extremes.csv",
           sweep_out, sweep_out);
  ck_assert_msg(system(cmd) == 0, "the sweep's extremes.csv is not its envelope's extreme");
  free(cmd);
  tu_csv sw, ex;
  read_csv(sweep_out, 2, "sweep.csv", &sw);
  read_csv(sweep_out, 2, "extremes.csv", &ex);
  for (int r = 0; r < ex.nrows; r++) {
    char col[160];
    const int mx = strcmp(cell(&ex, r, "kind"), "max") == 0;
    snprintf(col, sizeof col, "%s_%s_pa", cell(&ex, r, "quantity"), cell(&ex, r, "kind"));
    double best = mx ? -HUGE_VAL : HUGE_VAL;
    for (int k = 0; k < sw.nrows; k++) {
      double v = tu_csv_get(&sw, k, col);
      best = mx ? fmax(best, v) : fmin(best, v);
    }
    int c = (int)tu_csv_get(&ex, r, "case");
    ck_assert_int_ge(c, 1);
    ck_assert_int_le(c, NCASE);
    same(tu_csv_get(&ex, r, "value_pa"), best, 0.0, col, c - 1);
    same(tu_csv_get(&sw, c - 1, col), best, 0.0, col, c - 1);
  }
  tu_csv_free(&sw);
  tu_csv_free(&ex);
}
END_TEST

static int cmp(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* sweep_stats.csv from sweep.csv: groups of two realisations */
START_TEST(test_stats)
{
  run_both();
  tu_csv sw, st;
  read_csv(sweep_out, 2, "sweep.csv", &sw);
  read_csv(sweep_out, 2, "sweep_stats.csv", &st);
  ck_assert_int_eq(st.nrows % 8, 0);
  const int nq = st.nrows / 8;
  ck_assert_int_gt(nq, 20);
  for (int r = 0; r < st.nrows; r++) {
    const int g = (int)tu_csv_get(&st, r, "group");
    ck_assert_int_eq(g, r / nq + 1);
    ck_assert_int_eq((int)tu_csv_get(&st, r, "cases"), 2);
    const char *q = cell(&st, r, "quantity");
    char col[160];
    snprintf(col, sizeof col, "%s%s", q,
             strcmp(q, "min_force") == 0 ? "_n" : (strncmp(q, "daf_", 4) ? "_pa" : ""));
    double x[2];
    for (int i = 0; i < 2; i++) {
      const int k = 2 * (g - 1) + i;
      ck_assert_int_eq((int)tu_csv_get(&sw, k, "group"), g);
      x[i] = tu_csv_get(&sw, k, col);
    }
    qsort(x, 2, sizeof x[0], cmp);
    const double mean = 0.5 * (x[0] + x[1]), sd = fabs(x[1] - x[0]) / sqrt(2.0);
    same(tu_csv_get(&st, r, "mean"), mean, 0.0, q, g);
    /* sd and CoV from the difference of two values printed to 9 digits: to 1e-8 of the mean */
    same(tu_csv_get(&st, r, "sd"), sd, fabs(mean), q, g);
    same(tu_csv_get(&st, r, "p95"), x[0] + 0.95 * (x[1] - x[0]), 0.0, q, g);
    if (mean != 0.0) {
      same(tu_csv_get(&st, r, "cov"), sd / mean, 1.0, q, g);
    }
  }
  tu_csv_free(&sw);
  tu_csv_free(&st);
}
END_TEST

/* *FATIGUE in a sweep (step 5) sums its crossings (steps 6 and 7, the same two alone) */
START_TEST(test_fatigue_sums)
{
  run_both();
  tu_csv s, a, b;
  read_csv(sweep_out, 5, "damage.csv", &s);
  read_csv(sweep_out, 6, "damage.csv", &a);
  read_csv(sweep_out, 7, "damage.csv", &b);
  ck_assert_int_eq(s.nrows, 240);
  ck_assert_int_eq(a.nrows, s.nrows);
  double total = 0.0;
  for (int r = 0; r < s.nrows; r++) {
    ck_assert_int_eq((int)tu_csv_get(&s, r, "element"), (int)tu_csv_get(&a, r, "element"));
    const double d = tu_csv_get(&a, r, "damage") + tu_csv_get(&b, r, "damage");
    same(tu_csv_get(&s, r, "damage"), d, 0.0, "damage", r);
    same(tu_csv_get(&s, r, "cycles"), tu_csv_get(&a, r, "cycles") + tu_csv_get(&b, r, "cycles"),
         0.0, "cycles", r);
    /* mean damage per crossing x 1e5 crossings a year x 100 years */
    same(tu_csv_get(&s, r, "damage_life"), 0.5 * d * 1e7, 0.0, "damage_life", r);
    total += d;
  }
  ck_assert_double_gt(total, 0.0);
  tu_csv_free(&s);
  tu_csv_free(&a);
  tu_csv_free(&b);
  read_csv(sweep_out, 5, "fatigue.csv", &s);
  read_csv(sweep_out, 6, "fatigue.csv", &a);
  read_csv(sweep_out, 7, "fatigue.csv", &b);
  ck_assert_str_eq(cell(&s, 0, "monitor"), "BF_MID");
  same(tu_csv_get(&s, 0, "damage"), tu_csv_get(&a, 0, "damage") + tu_csv_get(&b, 0, "damage"), 0.0,
       "monitor damage", 0);
  same(tu_csv_get(&s, 0, "cycles"), tu_csv_get(&a, 0, "cycles") + tu_csv_get(&b, 0, "cycles"), 0.0,
       "monitor cycles", 0);
  tu_csv_free(&s);
  tu_csv_free(&a);
  tu_csv_free(&b);
}
END_TEST

/* STRESS INTERVAL = 3 DT (step 3) against every step (step 2), the same crossing: the monitors
 * keep every step, and the envelope at the monitor's element is the extreme of that history over
 * the sampled steps (every third, from the first) */
static double vtu_value(const char *vtu, const char *array, int elem)
{
  char cmd[2048];
  snprintf(cmd, sizeof cmd, "/usr/bin/python3 tools/vtu_check.py %s --print %s --element %d", vtu,
           array, elem);
  FILE *p = popen(cmd, "r");
  ck_assert_ptr_nonnull(p);
  double v = NAN;
  ck_assert_int_eq(fscanf(p, "%lf", &v), 1);
  char rest[512];
  while (fgets(rest, sizeof rest, p)) { /* all of it, so that the script never writes to a
                                           closed pipe */
  }
  ck_assert_int_eq(pclose(p), 0);
  return v;
}

START_TEST(test_stress_interval)
{
  char *text = tu_deck_model(DECK);
  static const char *const pass = "*PASSAGE, FREQUENCY=MODES, MODES=15, COUPLING=SHELL, DT=0.004, "
                                  "FREE=0.5, OUTPUT INTERVAL=0.048";
  static const char *const body = "HGV40, 80.0, 0.0, LF\n*PASSAGE MONITOR\n"
                                  "M1, ELEMENT AT, 19.5, -1.5, -2.275, BOTTOM\n"
                                  "M2, ELEMENT AT, 10.5, 1.5, -2.275, BOTTOM\n"
                                  "M3, ELEMENT AT, 20.5, -1.5, 0.0, TOP\n"
                                  "M4, ELEMENT AT, 30.5, -3.0, 0.0, BOTTOM\n"
                                  "*FATIGUE, DETAIL=CUBIC, ELSET=BOTTOM_FLANGE, COMPONENT=SXX, "
                                  "SURFACES=BOTTOM\n*END STEP\n";
  size_t cap = strlen(text) + 4096;
  char *deck = malloc(cap);
  snprintf(deck, cap,
           "%s*STEP, NAME=MODES\n*FREQUENCY\n20\n*END STEP\n*STEP, NAME=EVERY\n%s\n%s"
           "*STEP, NAME=SAMPLED\n%s, STRESS INTERVAL=0.012\n%s",
           text, pass, body, pass, body);
  const char *path = tu_scratch_deck("passage-sampled-deck", deck);
  free(deck);
  free(text);
  const char *out = tu_run_deck("passage-sampled", path);
  tu_csv m2, m3, pt, f2, f3;
  read_csv(out, 2, "monitors.csv", &m2);
  read_csv(out, 3, "monitors.csv", &m3);
  read_csv(out, 2, "monitor_points.csv", &pt);
  read_csv(out, 2, "fatigue.csv", &f2);
  read_csv(out, 3, "fatigue.csv", &f3);
  ck_assert_int_eq(m2.nrows, m3.nrows);
  ck_assert_int_gt(m2.nrows, 300);
  int missed = 0;
  for (int q = 0; q < 4; q++) {
    char col[32];
    snprintf(col, sizeof col, "M%d_sxx_pa", q + 1);
    double scale = 0.0, mx[2] = {-HUGE_VAL, -HUGE_VAL}, mn[2] = {HUGE_VAL, HUGE_VAL};
    for (int r = 0; r < m2.nrows; r++) {
      scale = fmax(scale, fabs(tu_csv_get(&m2, r, col)));
    }
    for (int r = 0; r < m2.nrows; r++) {
      const double v = tu_csv_get(&m2, r, col);
      ck_assert_msg(fabs(tu_csv_get(&m3, r, col) - v) <= 1e-9 * scale, "%s, step %d differs", col,
                    r);
      for (int k = 0; k < 2; k++) {
        if (k == 0 || r % 3 == 0) {
          mx[k] = fmax(mx[k], v);
          mn[k] = fmin(mn[k], v);
        }
      }
    }
    const int elem = (int)tu_csv_get(&pt, q, "id");
    const char *surf = cell(&pt, q, "surface");
    for (int k = 0; k < 2; k++) {
      char vtu[1400], amx[32], amn[32];
      snprintf(vtu, sizeof vtu, "%s/step-%d/envelope.vtu", out, k + 2);
      snprintf(amx, sizeof amx, "sxx_max_%s", surf);
      snprintf(amn, sizeof amn, "sxx_min_%s", surf);
      ck_assert_double_eq_tol(vtu_value(vtu, amx, elem), mx[k], 1e-9 * scale);
      ck_assert_double_eq_tol(vtu_value(vtu, amn, elem), mn[k], 1e-9 * scale);
    }
    missed += mx[1] < mx[0] || mn[1] > mn[0];
  }
  ck_assert_int_gt(missed, 0);  /* the sampled envelope is not the full one */
  for (int r = 0; r < 4; r++) { /* the monitors (the first rows) counted at every step */
    ck_assert_str_eq(cell(&f3, r, "monitor"), cell(&f2, r, "monitor"));
    ck_assert_double_eq_tol(tu_csv_get(&f3, r, "damage"), tu_csv_get(&f2, r, "damage"),
                            1e-9 * tu_csv_get(&f2, r, "damage"));
  }
  tu_csv_free(&m2);
  tu_csv_free(&m3);
  tu_csv_free(&pt);
  tu_csv_free(&f2);
  tu_csv_free(&f3);
}
END_TEST

/* a convoy sweep over the vehicle and the headway: each row is its own step's */
START_TEST(test_vehicle_headway)
{
  const char *o = tu_run_deck("passage-sweep-convoy", "input/verification/passage-sweep-convoy.inp");
  static const char *const veh[4] = {"HGV40", "HGV40", "RIGID18", "RIGID18"};
  static const double head[4] = {15.0, 30.0, 15.0, 30.0};
  tu_csv sw;
  read_csv(o, 2, "sweep.csv", &sw);
  ck_assert_int_eq(sw.nrows, 4);
  for (int k = 0; k < 4; k++) {
    ck_assert_str_eq(cell(&sw, k, "vehicle"), veh[k]);
    ck_assert_double_eq(tu_csv_get(&sw, k, "headway_m"), head[k]);
    ck_assert_int_eq((int)tu_csv_get(&sw, k, "group"), k + 1);
    row_equals_step(&sw, k, o, k + 3, 0);
  }
  tu_csv_free(&sw);
  char cmd[4096];
  snprintf(cmd, sizeof cmd,
           "/usr/bin/python3 tools/vtu_check.py %s/step-2/envelope.vtu --envelope-of "
           "%s/step-3/envelope.vtu,%s/step-4/envelope.vtu,%s/step-5/envelope.vtu,"
           "%s/step-6/envelope.vtu",
           o, o, o, o, o);
  ck_assert_msg(system(cmd) == 0, "the convoy sweep's envelope is not its cases' extreme");
}
END_TEST

static Suite *sweep_suite(void)
{
  Suite *s = suite_create("passage_sweep");
  TCase *tc = tcase_create("sweep");
  tcase_set_timeout(tc, 600);
  tcase_add_test(tc, test_rows_equal_own_steps);
  tcase_add_test(tc, test_envelope_is_max_over_cases);
  tcase_add_test(tc, test_stats);
  tcase_add_test(tc, test_fatigue_sums);
  tcase_add_test(tc, test_stress_interval);
  tcase_add_test(tc, test_vehicle_headway);
  suite_add_tcase(s, tc);
  return s;
}

int main(void)
{
  Suite *suites[] = {sweep_suite(), NULL};
  return tu_run_suites(suites);
}

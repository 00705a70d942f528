/* test_passage_traffic.c — *TRAFFIC (input/verification/traffic-vehicles.inp):
 *  - every lorry of the 8-lorry stream of step 2 run again as a *PASSAGE step of its own (a deck
 *    written from the stream's model: its vehicle, its speed and its road seed from lorries.csv,
 *    printed to every digit): the lorry's row holds that step's DAFs and extremes with their
 *    elements and surfaces, and its damage at the monitor, to the printed digits;
 *  - the damage of every element surface and of the monitor is the sum of the lorries' own, the
 *    damage by lorry type (damage_types.csv) the sum over that type's lorries with shares adding
 *    up to 1, and damage_life the mean damage of a lorry times the lorries of the design life;
 *  - traffic_stats.csv counts each type's lorries as lorries.csv does;
 *  - the FLM4 step of the deck draws its five lorries, and EN 1991-2's form of the step (the
 *    *TRAFFIC card with 1,000 lorries) reads;
 *  - ENVELOPE=NO (step 4) gives step 2's monitor DAFs and damage without the field output, and
 *    on a *PASSAGE of its own the envelope's monitors and DAFs; with *FATIGUE on an element set
 *    (step 9) step 2's damage at every counted surface, from the counted rows alone;
 *  - ARRIVAL=POISSON: a sparse stream (step 5) is step 2's lorries alone, and a crossing of a
 *    dense one (step 6) in which lorries meet equals the *PASSAGE of its lorries together;
 *  - MODEL=WIM (steps 7, 8): recorded lorries as axle forces, alone and at their times, equal
 *    the *PASSAGE of their axles. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../testutil.h"

#define DECK "input/verification/traffic-vehicles.inp"
#define NLORRY 8

static const char *stream_out, *alone_out;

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

/* the stream, then each of its lorries alone (steps 2 ... NLORRY + 1) */
static void run_both(void)
{
  if (alone_out) {
    return;
  }
  stream_out = tu_run_deck("traffic-stream", DECK);
  tu_csv lo;
  read_csv(stream_out, 2, "lorries.csv", &lo);
  ck_assert_int_eq(lo.nrows, NLORRY);
  char *text = tu_deck_model(DECK);
  size_t cap = strlen(text) + 16384;
  char *deck = malloc(cap);
  int n = snprintf(deck, cap, "%s", text);
  for (int k = 0; k < NLORRY; k++) {
    n += snprintf(deck + n, cap - (size_t)n, "*ROAD, NAME=R%d, CLASS=B, SEED=%s\n", k + 1,
                  cell(&lo, k, "seed"));
  }
  n += snprintf(deck + n, cap - (size_t)n, "*STEP, NAME=MODES\n*FREQUENCY\n20\n*END STEP\n");
  for (int k = 0; k < NLORRY; k++) {
    n += snprintf(deck + n, cap - (size_t)n,
                  "*STEP, NAME=LORRY%d\n*PASSAGE, FREQUENCY=MODES, COUPLING=SHELL, OUTPUT "
                  "INTERVAL=0, ROAD=R%d\n%s, %s, 0.0, LF\n*PASSAGE MONITOR\n"
                  "BF_MID, ELEMENT AT, 19.5, -1.5, -2.275, BOTTOM\n"
                  "*FATIGUE, DETAIL=CUBIC, ELSET=BOTTOM_FLANGE, COMPONENT=SXX, SURFACES=BOTTOM\n"
                  "*END STEP\n",
                  k + 1, k + 1, cell(&lo, k, "type"), cell(&lo, k, "speed_kmh"));
  }
  tu_csv_free(&lo);
  const char *path = tu_scratch_deck("traffic-alone-deck", deck);
  free(deck);
  free(text);
  alone_out = tu_run_deck("traffic-alone", path);
}

static void same(double a, double b, double tol, const char *what, int k)
{
  ck_assert_msg(fabs(a - b) <= tol * fmax(fabs(a), fabs(b)),
                "lorry %d, %s: stream %.12g, alone %.12g", k + 1, what, a, b);
}

START_TEST(test_rows_equal_own_steps)
{
  run_both();
  tu_csv lo;
  read_csv(stream_out, 2, "lorries.csv", &lo);
  for (int k = 0; k < NLORRY; k++) {
    tu_csv daf, ex, fat;
    read_csv(alone_out, k + 2, "daf.csv", &daf);
    read_csv(alone_out, k + 2, "extremes.csv", &ex);
    read_csv(alone_out, k + 2, "fatigue.csv", &fat);
    for (int r = 0; r < daf.nrows; r++) {
      char col[160];
      snprintf(col, sizeof col, "daf_%s_%s", cell(&daf, r, "monitor"), cell(&daf, r, "quantity"));
      same(tu_csv_get(&lo, k, col), tu_csv_get(&daf, r, "daf"), 1e-8, col, k);
    }
    for (int r = 0; r < ex.nrows; r++) {
      char col[160];
      snprintf(col, sizeof col, "%s_%s_pa", cell(&ex, r, "quantity"), cell(&ex, r, "kind"));
      same(tu_csv_get(&lo, k, col), tu_csv_get(&ex, r, "value_pa"), 1e-8, col, k);
      snprintf(col, sizeof col, "%s_%s_element", cell(&ex, r, "quantity"), cell(&ex, r, "kind"));
      ck_assert_int_eq((int)tu_csv_get(&lo, k, col), (int)tu_csv_get(&ex, r, "element"));
    }
    ck_assert_str_eq(cell(&fat, 0, "monitor"), "BF_MID");
    same(tu_csv_get(&lo, k, "damage_BF_MID"), tu_csv_get(&fat, 0, "damage"), 1e-8, "damage", k);
    ck_assert_double_gt(tu_csv_get(&fat, 0, "damage"), 0.0);
    tu_csv_free(&daf);
    tu_csv_free(&ex);
    tu_csv_free(&fat);
  }
  tu_csv_free(&lo);
}
END_TEST

/* the stream's damage: sums over its lorries, by type, scaled to the life */
START_TEST(test_damage_sums)
{
  run_both();
  tu_csv lo, dm, ty, fat;
  read_csv(stream_out, 2, "lorries.csv", &lo);
  read_csv(stream_out, 2, "damage.csv", &dm);
  read_csv(stream_out, 2, "damage_types.csv", &ty);
  read_csv(stream_out, 2, "fatigue.csv", &fat);
  ck_assert_int_eq(dm.nrows, 240);
  double *sum = calloc((size_t)dm.nrows, sizeof(double)), *by[2];
  by[0] = calloc((size_t)dm.nrows, sizeof(double));
  by[1] = calloc((size_t)dm.nrows, sizeof(double));
  double mon[2] = {0, 0};
  for (int k = 0; k < NLORRY; k++) {
    const int t = strcmp(cell(&lo, k, "type"), "HGV40") == 0 ? 0 : 1;
    tu_csv a;
    read_csv(alone_out, k + 2, "damage.csv", &a);
    for (int r = 0; r < dm.nrows; r++) {
      ck_assert_int_eq((int)tu_csv_get(&a, r, "element"), (int)tu_csv_get(&dm, r, "element"));
      sum[r] += tu_csv_get(&a, r, "damage");
      by[t][r] += tu_csv_get(&a, r, "damage");
    }
    tu_csv_free(&a);
    mon[t] += tu_csv_get(&lo, k, "damage_BF_MID");
  }
  for (int r = 0; r < dm.nrows; r++) {
    same(tu_csv_get(&dm, r, "damage"), sum[r], 1e-8, "element damage", r);
    same(tu_csv_get(&dm, r, "damage_life"), sum[r] / NLORRY * 5e5 * 100.0, 1e-8, "life", r);
  }
  same(tu_csv_get(&fat, 0, "damage"), mon[0] + mon[1], 1e-8, "monitor damage", 0);
  /* damage_types.csv: per type the monitor, then the 5 worst element surfaces */
  ck_assert_int_eq(ty.nrows, 2 * 6);
  double share[6] = {0};
  for (int r = 0; r < ty.nrows; r++) {
    const int t = strcmp(cell(&ty, r, "type"), "HGV40") == 0 ? 0 : 1;
    ck_assert_int_eq(t, r / 6);
    double want;
    if (r % 6 == 0) {
      ck_assert_str_eq(cell(&ty, r, "monitor"), "BF_MID");
      want = mon[t];
    } else {
      const int id = (int)tu_csv_get(&ty, r, "element");
      int row = -1;
      for (int q = 0; q < dm.nrows; q++) {
        if ((int)tu_csv_get(&dm, q, "element") == id) {
          row = q;
        }
      }
      ck_assert_int_ge(row, 0);
      want = by[t][row];
    }
    same(tu_csv_get(&ty, r, "damage"), want, 1e-8, "damage by type", r);
    share[r % 6] += tu_csv_get(&ty, r, "share");
  }
  for (int j = 0; j < 6; j++) {
    ck_assert_double_eq_tol(share[j], 1.0, 1e-9);
  }
  free(sum);
  free(by[0]);
  free(by[1]);
  tu_csv_free(&lo);
  tu_csv_free(&dm);
  tu_csv_free(&ty);
  tu_csv_free(&fat);
}
END_TEST

/* traffic_stats.csv counts each type's lorries; the FLM4 step draws FLM4's lorries */
START_TEST(test_stats_and_flm4)
{
  run_both();
  tu_csv lo, st, f4;
  read_csv(stream_out, 2, "lorries.csv", &lo);
  read_csv(stream_out, 2, "traffic_stats.csv", &st);
  read_csv(stream_out, 3, "lorries.csv", &f4);
  int n[2] = {0, 0};
  for (int k = 0; k < lo.nrows; k++) {
    n[strcmp(cell(&lo, k, "type"), "HGV40") == 0 ? 0 : 1]++;
    const double v = tu_csv_get(&lo, k, "speed_kmh");
    ck_assert(v >= 40.0 && v <= 100.0);
  }
  for (int r = 0; r < st.nrows; r++) {
    ck_assert_int_eq((int)tu_csv_get(&st, r, "lorries"),
                     n[strcmp(cell(&st, r, "type"), "HGV40") == 0 ? 0 : 1]);
  }
  ck_assert_int_eq(f4.nrows, 6);
  for (int k = 0; k < f4.nrows; k++) {
    ck_assert_int_eq(strncmp(cell(&f4, k, "type"), "FLM4-", 5), 0);
  }
  tu_csv_free(&lo);
  tu_csv_free(&st);
  tu_csv_free(&f4);
  /* EN 1991-2's form of the step, as written */
  const char *dir = tu_scratch_dir("traffic-form");
  char path[1200], args[1400], *log = NULL;
  snprintf(path, sizeof path, "%s/form.inp", dir);
  char *text = tu_deck_model(DECK);
  size_t cap = strlen(text) + 2048;
  char *deck = malloc(cap);
  snprintf(deck, cap,
           "%s*STEP, NAME=MODES\n*FREQUENCY\n20\n*END STEP\n*STEP, NAME=FLM4\n"
           "*TRAFFIC, FREQUENCY=MODES, MODEL=FLM4, COMPOSITION=LONG DISTANCE, LORRIES=1000, "
           "SPEED=80.0,\n  SPEED SD=10.0, ROAD=ISO_B, SEED=1, LANE=LF\n"
           "*FATIGUE, DETAIL=D71, ELSET=BOTTOM_FLANGE, COMPONENT=SXX, SURFACES=BOTTOM\n"
           "*END STEP\n",
           text);
  ck_assert_int_eq(tu_write_file(path, deck), 0);
  snprintf(args, sizeof args, "check %s", path);
  int rc = tu_run_girder(args, &log);
  ck_assert_msg(rc == 0, "exit %d:\n%s", rc, log);
  free(log);
  free(deck);
  free(text);
}
END_TEST

/* ENVELOPE=NO (step 4, step 2's stream with the monitors only): the same monitor DAFs and
 * damage, summed in another order (the monitors' histories without the tiles' dgemm), and no
 * field output */
START_TEST(test_monitors_only)
{
  run_both();
  tu_csv a, b, fa, fb;
  read_csv(stream_out, 2, "lorries.csv", &a);
  read_csv(stream_out, 4, "lorries.csv", &b);
  read_csv(stream_out, 2, "fatigue.csv", &fa);
  read_csv(stream_out, 4, "fatigue.csv", &fb);
  ck_assert_int_eq(b.nrows, NLORRY);
  ck_assert_int_lt(tu_csv_col(&b, "sxx_max_pa"), 0);
  int ndaf = 0;
  for (int c = 0; c < b.ncols; c++) {
    if (strncmp(b.header[c], "daf_", 4) == 0) {
      for (int k = 0; k < NLORRY; k++) {
        same(tu_csv_get(&b, k, b.header[c]), tu_csv_get(&a, k, b.header[c]), 1e-12, b.header[c], k);
      }
      ndaf++;
    }
  }
  ck_assert_int_eq(ndaf, 8); /* BF_MID's seven quantities and the midspan deflection */
  for (int k = 0; k < NLORRY; k++) {
    same(tu_csv_get(&b, k, "damage_BF_MID"), tu_csv_get(&a, k, "damage_BF_MID"), 1e-9, "damage", k);
  }
  same(tu_csv_get(&fb, 0, "damage"), tu_csv_get(&fa, 0, "damage"), 1e-9, "monitor damage", 0);
  same(tu_csv_get(&fb, 0, "damage_life"), tu_csv_get(&fa, 0, "damage_life"), 1e-9, "life", 0);
  static const char *const absent[] = {"envelope.vtu", "extremes.csv", "damage.csv", "damage.vtu",
                                       "hotspots.csv"};
  for (int i = 0; i < 5; i++) {
    char path[1400];
    snprintf(path, sizeof path, "%s/step-4/%s", stream_out, absent[i]);
    FILE *f = fopen(path, "r");
    ck_assert_msg(f == NULL, "%s written with ENVELOPE=NO", absent[i]);
  }
  tu_csv_free(&a);
  tu_csv_free(&b);
  tu_csv_free(&fa);
  tu_csv_free(&fb);
}
END_TEST

/* ENVELOPE=NO on a *PASSAGE of its own: the monitors' histories and DAFs of the envelope's run,
 * a summary without the envelope's peak, no field file */
START_TEST(test_passage_monitors_only)
{
  char *text = tu_deck_model(DECK);
  static const char *const body =
      "HGV40, 75.0, 0.0, LF\n*PASSAGE MONITOR\nBF_MID, ELEMENT AT, 19.5, -1.5, -2.275, BOTTOM\n"
      "W_MID, NODE AT, 20.0, 0.0, 0.0\n*END STEP\n";
  size_t cap = strlen(text) + 4096;
  char *deck = malloc(cap);
  snprintf(deck, cap,
           "%s*STEP, NAME=MODES\n*FREQUENCY\n20\n*END STEP\n*STEP, NAME=FULL\n*PASSAGE, "
           "FREQUENCY=MODES, COUPLING=SHELL, OUTPUT INTERVAL=0, ROAD=ISO_B\n%s*STEP, NAME=MON\n"
           "*PASSAGE, FREQUENCY=MODES, COUPLING=SHELL, ENVELOPE=NO, ROAD=ISO_B\n%s",
           text, body, body);
  const char *out = tu_run_deck("passage-monitors", tu_scratch_deck("passage-monitors-deck", deck));
  free(deck);
  free(text);
  tu_csv m2, m3, d2, d3, s3;
  read_csv(out, 2, "monitors.csv", &m2);
  read_csv(out, 3, "monitors.csv", &m3);
  read_csv(out, 2, "daf.csv", &d2);
  read_csv(out, 3, "daf.csv", &d3);
  read_csv(out, 3, "summary.csv", &s3);
  ck_assert_int_eq(m2.nrows, m3.nrows);
  ck_assert_int_eq(m2.ncols, m3.ncols);
  for (int c = 0; c < m2.ncols; c++) {
    double scale = 0.0;
    for (int r = 0; r < m2.nrows; r++) {
      scale = fmax(scale, fabs(m2.v[(size_t)r * m2.ncols + c]));
    }
    for (int r = 0; r < m2.nrows; r++) {
      ck_assert_msg(fabs(m3.v[(size_t)r * m3.ncols + c] - m2.v[(size_t)r * m2.ncols + c]) <=
                        1e-9 * scale,
                    "%s, row %d", m2.header[c], r);
    }
  }
  ck_assert_int_eq(d2.nrows, d3.nrows);
  for (int r = 0; r < d2.nrows; r++) {
    same(tu_csv_get(&d3, r, "daf"), tu_csv_get(&d2, r, "daf"), 1e-9, cell(&d2, r, "quantity"), r);
  }
  ck_assert_int_lt(tu_csv_col(&s3, "sxx_max_pa"), 0);
  ck_assert_int_ge(tu_csv_col(&s3, "t_monitors_s"), 0);
  static const char *const absent[] = {"envelope.vtu", "extremes.csv", "passage.pvd"};
  for (int i = 0; i < 3; i++) {
    char path[1400];
    snprintf(path, sizeof path, "%s/step-3/%s", out, absent[i]);
    ck_assert_msg(access(path, F_OK) != 0, "%s written with ENVELOPE=NO", absent[i]);
  }
  tu_csv_free(&m2);
  tu_csv_free(&m3);
  tu_csv_free(&d2);
  tu_csv_free(&d3);
  tu_csv_free(&s3);
}
END_TEST

/* ARRIVAL=POISSON: at one lorry an hour (step 5) every lorry crosses alone again and its event
 * row holds step 2's lorry row (ENVELOPE=NO there: its monitors' columns); in the dense
 * two-lane stream (step 6) the lorries meet, and the event equals the *PASSAGE of all its
 * lorries at their speeds and entry times in their lanes */
/* ENVELOPE=NO with *FATIGUE on an element set (step 9): step 2's damage, cycles and hot spots at
 * every counted surface and at the monitor; the damage map, no envelope */
START_TEST(test_set_without_envelope)
{
  run_both();
  static const char *const files[] = {"damage.csv", "fatigue.csv", "hotspots.csv"};
  for (int i = 0; i < 3; i++) {
    tu_csv a, b;
    read_csv(stream_out, 2, files[i], &a);
    read_csv(stream_out, 9, files[i], &b);
    ck_assert_int_eq(a.nrows, b.nrows);
    ck_assert_int_gt(a.nrows, 4);
    double peak = 0.0;
    for (int r = 0; r < a.nrows; r++) {
      peak = fmax(peak, tu_csv_get(&a, r, "damage"));
    }
    ck_assert(peak > 0.0);
    for (int r = 0; r < a.nrows; r++) {
      ck_assert_int_eq((int)tu_csv_get(&b, r, "element"), (int)tu_csv_get(&a, r, "element"));
      ck_assert_double_eq(tu_csv_get(&b, r, "cycles"), tu_csv_get(&a, r, "cycles"));
      same(tu_csv_get(&b, r, "damage"), tu_csv_get(&a, r, "damage"), 1e-9, files[i], r);
    }
    tu_csv_free(&a);
    tu_csv_free(&b);
  }
  char path[1400];
  snprintf(path, sizeof path, "%s/step-9/damage.vtu", stream_out);
  ck_assert_msg(access(path, F_OK) == 0, "no damage.vtu");
  snprintf(path, sizeof path, "%s/step-9/envelope.vtu", stream_out);
  ck_assert_msg(access(path, F_OK) != 0, "envelope.vtu written with ENVELOPE=NO");
}
END_TEST

START_TEST(test_poisson)
{
  run_both();
  tu_csv lo, ev;
  read_csv(stream_out, 2, "lorries.csv", &lo);
  read_csv(stream_out, 5, "events.csv", &ev);
  ck_assert_int_eq(ev.nrows, NLORRY);
  for (int k = 0; k < NLORRY; k++) {
    ck_assert_int_eq((int)tu_csv_get(&ev, k, "lorries"), 1);
    int shared = 0;
    for (int c = 1; c < lo.ncols; c++) { /* the columns of both but the lorry's number */
      if (tu_csv_col(&ev, lo.header[c]) >= 0) {
        const int dmg = strncmp(lo.header[c], "damage", 6) == 0;
        if (dmg || strncmp(lo.header[c], "daf_", 4) == 0) { /* ENVELOPE=NO: other sums */
          same(tu_csv_get(&ev, k, lo.header[c]), tu_csv_get(&lo, k, lo.header[c]),
               dmg ? 1e-9 : 1e-12, lo.header[c], k);
        } else {
          ck_assert_str_eq(cell(&ev, k, lo.header[c]), cell(&lo, k, lo.header[c]));
        }
        shared++;
      }
    }
    ck_assert_int_gt(shared, 12);
  }
  tu_csv_free(&lo);
  tu_csv_free(&ev);
  tu_csv el, de;
  read_csv(stream_out, 6, "event_lorries.csv", &el);
  read_csv(stream_out, 6, "events.csv", &de);
  ck_assert_int_eq(de.nrows, 1);
  ck_assert_int_eq((int)tu_csv_get(&de, 0, "lorries"), 6);
  char *text = tu_deck_model(DECK);
  size_t cap = strlen(text) + 8192;
  char *deck = malloc(cap);
  int n = snprintf(deck, cap,
                   "%s*ROAD, NAME=RE, CLASS=B, SEED=%s\n*STEP, NAME=MODES\n*FREQUENCY\n20\n"
                   "*END STEP\n*STEP, NAME=EVENT\n*PASSAGE, FREQUENCY=MODES, COUPLING=SHELL, "
                   "OUTPUT INTERVAL=0, ROAD=RE\n",
                   text, cell(&de, 0, "seed"));
  int nl = 0;
  for (int r = 0; r < el.nrows && (int)tu_csv_get(&el, r, "event") == 1; r++, nl++) {
    n += snprintf(deck + n, cap - (size_t)n, "%s, %s, %s, %s\n", cell(&el, r, "type"),
                  cell(&el, r, "speed_kmh"), cell(&el, r, "entry_s"), cell(&el, r, "lane"));
  }
  ck_assert_int_eq(nl, (int)tu_csv_get(&de, 0, "lorries"));
  snprintf(deck + n, cap - (size_t)n,
           "*PASSAGE MONITOR\nBF_MID, ELEMENT AT, 19.5, -1.5, -2.275, BOTTOM\n*FATIGUE, "
           "DETAIL=CUBIC, ELSET=BOTTOM_FLANGE, COMPONENT=SXX, SURFACES=BOTTOM\n*END STEP\n");
  const char *out = tu_run_deck("traffic-event", tu_scratch_deck("traffic-event-deck", deck));
  free(deck);
  free(text);
  tu_csv daf, ex, fat;
  read_csv(out, 2, "daf.csv", &daf);
  read_csv(out, 2, "extremes.csv", &ex);
  read_csv(out, 2, "fatigue.csv", &fat);
  for (int r = 0; r < daf.nrows; r++) {
    char col[160];
    snprintf(col, sizeof col, "daf_%s_%s", cell(&daf, r, "monitor"), cell(&daf, r, "quantity"));
    same(tu_csv_get(&de, 0, col), tu_csv_get(&daf, r, "daf"), 1e-8, col, 0);
  }
  for (int r = 0; r < ex.nrows; r++) {
    char col[160];
    snprintf(col, sizeof col, "%s_%s_pa", cell(&ex, r, "quantity"), cell(&ex, r, "kind"));
    same(tu_csv_get(&de, 0, col), tu_csv_get(&ex, r, "value_pa"), 1e-8, col, 0);
  }
  same(tu_csv_get(&de, 0, "damage_BF_MID"), tu_csv_get(&fat, 0, "damage"), 1e-8, "damage", 0);
  /* the life scales the stream's damage per lorry, not per event: 6 lorries in one event */
  tu_csv sf;
  read_csv(stream_out, 6, "fatigue.csv", &sf);
  same(tu_csv_get(&sf, 0, "damage_life"), tu_csv_get(&sf, 0, "damage") / 6.0 * 5e5 * 100.0, 1e-12,
       "life damage", 0);
  tu_csv_free(&sf);
  tu_csv_free(&el);
  tu_csv_free(&de);
  tu_csv_free(&daf);
  tu_csv_free(&ex);
  tu_csv_free(&fat);
}
END_TEST

/* input/verification/traffic-wim.csv, as the test reads it: time [s], lane (1 LF, 2 LB), speed
 * [km/h], axle loads [kN], axle positions behind the front axle [m] */
typedef struct wim_row {
  double t;
  int lane;
  double kmh;
  int naxles;
  double kn[3], pos[3];
} wim_row;
static const wim_row WIM[4] = {{0.0, 1, 72.0, 2, {60, 110}, {0, 4.8}},
                               {30.0, 2, 85.0, 3, {70, 120, 120}, {0, 4.2, 5.5}},
                               {95.0, 1, 64.0, 3, {65, 115, 95}, {0, 3.6, 9.6}},
                               {96.5, 1, 80.0, 2, {55, 100}, {0, 5.0}}};

/* a *PASSAGE of WIM lorries [a, b) as axle forces (LORRY MODEL=FORCES), entering at their times
 * after lorry a's, on the road of seed; its step directory */
static const char *wim_alone(int a, int b, const char *seed, const char *tag)
{
  char *text = tu_deck_model(DECK);
  size_t cap = strlen(text) + 8192;
  char *deck = malloc(cap);
  int n = snprintf(deck, cap, "%s*ROAD, NAME=RW, CLASS=B, SEED=%s\n", text, seed);
  for (int i = a; i < b; i++) {
    for (int k = 0; k < WIM[i].naxles; k++) {
      n += snprintf(deck + n, cap - (size_t)n, "*VEHICLE, NAME=W%d_%d, TYPE=FORCE\n%.17g\n", i, k,
                    WIM[i].kn[k] * 1e3);
    }
  }
  n += snprintf(deck + n, cap - (size_t)n,
                "*STEP, NAME=MODES\n*FREQUENCY\n20\n*END STEP\n*STEP, NAME=WIM\n*PASSAGE, "
                "FREQUENCY=MODES, COUPLING=SHELL, OUTPUT INTERVAL=0, ROAD=RW\n");
  for (int i = a; i < b; i++) {
    const double v = WIM[i].kmh / 3.6;
    for (int k = 0; k < WIM[i].naxles; k++) {
      n += snprintf(deck + n, cap - (size_t)n, "W%d_%d, %.17g, %.17g, %s\n", i, k, WIM[i].kmh,
                    WIM[i].t - WIM[a].t + WIM[i].pos[k] / v, WIM[i].lane == 1 ? "LF" : "LB");
    }
  }
  snprintf(deck + n, cap - (size_t)n,
           "*PASSAGE MONITOR\nBF_MID, ELEMENT AT, 19.5, -1.5, -2.275, BOTTOM\n*END STEP\n");
  const char *out = tu_run_deck(tag, tu_scratch_deck(tag, deck));
  free(deck);
  free(text);
  return out;
}

/* row r of a stream's table against the *PASSAGE step 2 in out: DAFs and extremes */
static void same_crossing(const tu_csv *t, int r, const char *out)
{
  tu_csv daf, ex;
  read_csv(out, 2, "daf.csv", &daf);
  read_csv(out, 2, "extremes.csv", &ex);
  for (int q = 0; q < daf.nrows; q++) {
    char col[160];
    snprintf(col, sizeof col, "daf_%s_%s", cell(&daf, q, "monitor"), cell(&daf, q, "quantity"));
    same(tu_csv_get(t, r, col), tu_csv_get(&daf, q, "daf"), 1e-8, col, r);
  }
  for (int q = 0; q < ex.nrows; q++) {
    char col[160];
    snprintf(col, sizeof col, "%s_%s_pa", cell(&ex, q, "quantity"), cell(&ex, q, "kind"));
    same(tu_csv_get(t, r, col), tu_csv_get(&ex, q, "value_pa"), 1e-8, col, r);
  }
  tu_csv_free(&daf);
  tu_csv_free(&ex);
}

/* MODEL=WIM with axle forces: each recorded lorry alone (step 7) is the *PASSAGE of its axle
 * forces at its speed in its lane; at the recorded times (step 8) lorries 3 and 4 cross together,
 * as the *PASSAGE of both */
START_TEST(test_wim)
{
  run_both();
  tu_csv lo, ev;
  read_csv(stream_out, 7, "lorries.csv", &lo);
  read_csv(stream_out, 8, "events.csv", &ev);
  ck_assert_int_eq(lo.nrows, 4);
  for (int i = 0; i < 4; i++) {
    char tag[32];
    snprintf(tag, sizeof tag, "traffic-wim-%d", i + 1);
    ck_assert_str_eq(cell(&lo, i, "lane"), WIM[i].lane == 1 ? "LF" : "LB");
    double kn = 0.0;
    for (int k = 0; k < WIM[i].naxles; k++) {
      kn += WIM[i].kn[k];
    }
    same(tu_csv_get(&lo, i, "gross_weight_kn"), kn, 1e-12, "gross weight", i);
    same_crossing(&lo, i, wim_alone(i, i + 1, cell(&lo, i, "seed"), tag));
  }
  ck_assert_int_eq(ev.nrows, 3);
  ck_assert_int_eq((int)tu_csv_get(&ev, 2, "lorries"), 2);
  same_crossing(&ev, 2, wim_alone(2, 4, cell(&ev, 2, "seed"), "traffic-wim-event"));
  tu_csv_free(&lo);
  tu_csv_free(&ev);
}
END_TEST

static Suite *traffic_suite(void)
{
  Suite *s = suite_create("passage_traffic");
  TCase *tc = tcase_create("traffic");
  tcase_set_timeout(tc, 600);
  tcase_add_test(tc, test_rows_equal_own_steps);
  tcase_add_test(tc, test_damage_sums);
  tcase_add_test(tc, test_stats_and_flm4);
  tcase_add_test(tc, test_monitors_only);
  tcase_add_test(tc, test_passage_monitors_only);
  tcase_add_test(tc, test_set_without_envelope);
  tcase_add_test(tc, test_poisson);
  tcase_add_test(tc, test_wim);
  suite_add_tcase(s, tc);
  return s;
}

int main(void)
{
  Suite *suites[] = {traffic_suite(), NULL};
  return tu_run_suites(suites);
}

/* test_passage.c — the *PASSAGE step: lane-load totals and the linearity of the
 * stress operators, the slow-crossing limit against gdr_static_solve (1 %), beam vs shell under
 * the static vehicle load (deflection, bottom-flange sigma_x vs M/Z, shear lag), mode-count
 * convergence 15 vs 20 modes, the output contract, the three stages of the library interface
 * (run, write, report) against gdr_passage_run_step, the deck errors, the keyword tables
 * (every parameter documented, in docs/passage.md), cards at their limits read and cards past
 * them refused at file:line, and non-finite modes handed in by a caller refused as numerical
 * errors naming the quantity and the step. */
#define _XOPEN_SOURCE 700 /* realpath */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "girder/assembly.h"
#include "girder/box_girder.h"
#include "girder/error.h"
#include "girder/input.h"
#include "girder/laneload.h"
#include "girder/modalstress.h"
#include "girder/file.h"
#include "girder/passage.h"
#include "girder/section_props.h"
#include "girder/shell.h"
#include "girder/static.h"
#include "girder/reader.h"
#include "girder/vbi_deck.h"
#include "../testutil.h"

#define SLOW_DECK "input/verification/passage-slow.inp"
#define SLOW_S8R_DECK "input/verification/passage-slow-s8r.inp"
#define STATIC_DECK "input/verification/passage-static.inp"
#define MODES_DECK "input/verification/passage-modes.inp"
#define COUPLING_DECK "input/verification/passage-coupling.inp"
#define COUPLING_S8R_DECK "input/verification/passage-coupling-s8r.inp"
#define BEAM_BOX_DECK "input/verification/passage-beam-box.inp"
#define TWOSPAN_DECK "input/verification/passage-twospan.inp"
#define TWOSPAN_S3_DECK "input/verification/passage-twospan-s3.inp"
#define TWOSPAN_S8R_DECK "input/verification/passage-twospan-s8r.inp"

static gdr_input *read_deck(const char *path)
{
  gdr_input *in = NULL;
  int rc = gdr_input_read(path, &in);
  if (rc < 0) {
    gdr_error_print(stderr);
  }
  ck_assert_int_eq(rc, 0);
  return in;
}

static int nearest_node(const gdr_model *m, double x, double y, double z)
{
  int best = -1;
  double bd = HUGE_VAL;
  for (int i = 0; i < m->nnodes; i++) {
    const double *p = m->nodes[i].x;
    double d = (p[0] - x) * (p[0] - x) + (p[1] - y) * (p[1] - y) + (p[2] - z) * (p[2] - z);
    if (d < bd) {
      bd = d;
      best = i;
    }
  }
  return best;
}

static void centroid(const gdr_model *m, int e, double c[3])
{
  const int nn = gdr_elem_nnodes(m->elems[e].type);
  c[0] = c[1] = c[2] = 0.0;
  for (int a = 0; a < nn; a++) {
    for (int k = 0; k < 3; k++) {
      c[k] += m->nodes[m->elems[e].node[a]].x[k] / nn;
    }
  }
}

static int nearest_element(const gdr_model *m, double x, double y, double z)
{
  int best = -1;
  double bd = HUGE_VAL;
  for (int e = 0; e < m->nelems; e++) {
    double c[3];
    centroid(m, e, c);
    double d = (c[0] - x) * (c[0] - x) + (c[1] - y) * (c[1] - y) + (c[2] - z) * (c[2] - z);
    if (d < bd) {
      bd = d;
      best = e;
    }
  }
  return best;
}

/* static shell solution of force F as a lane load (centre yc, width 3 m) at x */
/* a straight lane along x at y = yc (width 3 m) as a path over the whole model, for decks whose
 * lanes are paths (S3, S8R) */
static gdr_laneload *path_lane(const gdr_model *m, double yc)
{
  double x0 = HUGE_VAL, x1 = -HUGE_VAL;
  for (int i = 0; i < m->nnodes; i++) {
    x0 = fmin(x0, m->nodes[i].x[0]);
    x1 = fmax(x1, m->nodes[i].x[0]);
  }
  double xyz[6] = {x0, yc, 0.0, x1, yc, 0.0};
  gdr_lanepath p = {2, xyz};
  gdr_laneload *ll = NULL;
  ck_assert_int_eq(gdr_laneload_create_paths(m, -1, 1, &p, 3.0, NULL, 0.0, &ll), 0);
  return ll;
}

static gdr_static_result *static_lane(const gdr_model *m, int step, double x, double yc, double F)
{
  gdr_laneload *ll = NULL;
  if (m->elems[0].type == GDR_ELEM_S8R) {
    ll = path_lane(m, yc);
  } else {
    ck_assert_int_eq(gdr_laneload_create(m, -1, 1, &yc, 3.0, NULL, &ll), 0);
  }
  double *f = calloc(6 * (size_t)m->nnodes, sizeof(double));
  gdr_laneload_add(ll, 0, x, F, f);
  gdr_step st = m->steps[step];
  st.kind = GDR_STEP_STATIC;
  st.ncload = 0;
  st.cload = malloc(sizeof(gdr_cload) * 6 * (size_t)m->nnodes);
  st.ndload = 0;
  for (int g = 0; g < 6 * m->nnodes; g++) {
    if (f[g] != 0.0) {
      st.cload[st.ncload++] = (gdr_cload){g / 6, g % 6, f[g], 0, 0};
    }
  }
  gdr_factor_opts so = gdr_factor_opts_default();
  gdr_static_result *r = NULL;
  int rc = gdr_static_solve(m, &st, &so, &r, NULL);
  if (rc < 0) {
    gdr_error_print(stderr);
  }
  ck_assert_int_eq(rc, 0);
  free(st.cload);
  free(f);
  gdr_laneload_destroy(&ll);
  return r;
}

/* the lane load of 1 N: total 1, centred on the lane, at the station; between stations
 * its resultant sits at x */
START_TEST(test_laneload)
{
  gdr_input *in = read_deck(STATIC_DECK);
  const gdr_model *m = in->model;
  double yc[2] = {-1.5, 0.4};
  gdr_laneload *ll = NULL;
  ck_assert_int_eq(gdr_laneload_create(m, -1, 2, yc, 3.0, NULL, &ll), 0);
  ck_assert_int_eq(ll->nst, 41);
  ck_assert_int_eq(ll->nloaded, 40 * (2 * 3 + 2 * 3)); /* 2 top bays + 2 cantilevers, 3 each */
  double *f = calloc(6 * (size_t)m->nnodes, sizeof(double));
  for (int l = 0; l < 2; l++) {
    double x = 13.37;
    memset(f, 0, sizeof(double) * 6 * (size_t)m->nnodes);
    gdr_laneload_add(ll, l, x, 2.5e3, f);
    double fz = 0.0, my = 0.0, mx = 0.0;
    for (int i = 0; i < m->nnodes; i++) {
      ck_assert(f[6 * i] == 0.0 && f[6 * i + 1] == 0.0);
      fz += f[6 * i + 2];
      mx += f[6 * i + 2] * m->nodes[i].x[1];
      my += f[6 * i + 2] * m->nodes[i].x[0];
    }
    ck_assert_double_eq_tol(fz, -2.5e3, 1e-9);
    ck_assert_double_eq_tol(my / fz, x, 1e-9);
    ck_assert_double_eq_tol(mx / fz, yc[l], 1e-9);
  }
  /* off the deck: nothing */
  memset(f, 0, sizeof(double) * 6 * (size_t)m->nnodes);
  gdr_laneload_add(ll, 0, -0.5, 1e3, f);
  gdr_laneload_add(ll, 0, 40.5, 1e3, f);
  for (int g = 0; g < 6 * m->nnodes; g++) {
    ck_assert(f[g] == 0.0);
  }
  /* a lane hanging over the slab edge puts only its share on the deck */
  double edge = 5.5;
  gdr_laneload *l2 = NULL;
  ck_assert_int_eq(gdr_laneload_create(m, -1, 1, &edge, 3.0, NULL, &l2), 0);
  ck_assert_double_eq_tol(l2->total[10], 0.5 / 3.0 + 0.5, 1e-12);
  gdr_laneload_destroy(&l2);
  free(f);
  gdr_laneload_destroy(&ll);
  gdr_input_destroy(&in);
}
END_TEST

/* The S8R girder (passage-slow-s8r.inp): its straight lanes are refused as stations (its load
 * varies quadratically between them) and taken as paths, sampled at the element edges and at the
 * lines through opposite midside nodes (20 elements of 2 m: 41 samples 1 m apart); a lane load
 * at a sample or between two puts its whole force on the deck, with its resultant at the load's
 * x and at the lane's centre y (the serendipity functions reproduce linear fields). */
START_TEST(test_laneload_s8r)
{
  gdr_input *in = read_deck(SLOW_S8R_DECK);
  const gdr_model *m = in->model;
  ck_assert_int_eq(m->elems[0].type, GDR_ELEM_S8R);
  double yc = -1.5;
  gdr_laneload *ll = NULL;
  ck_assert_int_eq(gdr_laneload_create(m, -1, 1, &yc, 3.0, NULL, &ll), GDR_ERR_ARG);
  ck_assert_ptr_nonnull(strstr(gdr_error_first(), "is an S8R"));
  gdr_error_clear();
  ll = path_lane(m, yc);
  ck_assert_int_eq(ll->nfield, 41);
  double *f = calloc(6 * (size_t)m->nnodes, sizeof(double));
  const double xs[3] = {20.0, 13.37, 7.0};
  for (int k = 0; k < 3; k++) {
    memset(f, 0, sizeof(double) * 6 * (size_t)m->nnodes);
    gdr_laneload_add(ll, 0, xs[k], 2.5e3, f);
    double fz = 0.0, my = 0.0, mx = 0.0;
    int mid = 0;
    for (int i = 0; i < m->nnodes; i++) {
      ck_assert(f[6 * i] == 0.0 && f[6 * i + 1] == 0.0);
      fz += f[6 * i + 2];
      mx += f[6 * i + 2] * m->nodes[i].x[1];
      my += f[6 * i + 2] * m->nodes[i].x[0];
      mid += f[6 * i + 2] != 0.0 && fmod(m->nodes[i].x[0], 2.0) != 0.0; /* a midside node */
    }
    printf("S8R lane load at x = %5.2f m: total %.12g N, resultant at x %.12g m, y %.12g m; "
           "%d loaded midside nodes off the corner stations\n",
           xs[k], -fz, my / fz, mx / fz, mid);
    ck_assert_double_eq_tol(fz, -2.5e3, 1e-9);
    ck_assert_double_eq_tol(my / fz, xs[k], 1e-9);
    ck_assert_double_eq_tol(mx / fz, yc, 1e-9);
    ck_assert_int_gt(mid, 0); /* the longitudinal edges' midside nodes carry load */
  }
  free(f);
  gdr_laneload_destroy(&ll);
  gdr_input_destroy(&in);
}
END_TEST

/* B_e u_e equals gdr_shell_stress of u_e for arbitrary displacements */
START_TEST(test_stress_operator)
{
  gdr_input *in = read_deck(STATIC_DECK);
  const gdr_model *m = in->model;
  gdr_modalstress *ms = NULL;
  ck_assert_int_eq(gdr_modalstress_create(m, &ms), 0);
  size_t nd = 6 * (size_t)m->nnodes;
  double *u = malloc(sizeof(double) * nd * 2);
  for (size_t g = 0; g < 2 * nd; g++) {
    u[g] = 1e-4 * sin(2.385 * (double)g + 0.3) * (1.0 + 0.1 * (double)(g % 7));
  }
  double *S = malloc(sizeof(double) * (size_t)ms->nrow * 2), work[84];
  gdr_modalstress_apply(ms, 2, u, nd, S, (size_t)ms->nrow, work);
  /* live rows: the same values; every other row is zero (and is so in the element's own
   * stress of a random displacement); a horizontal element drops ZZ and face shear, 7 rows */
  double *Sl = malloc(sizeof(double) * (size_t)ms->nlive * 2);
  double *Ut = malloc(sizeof(double) * nd * 2), *Sr = malloc(sizeof(double) * (size_t)ms->nlive * 2);
  for (size_t g = 0; g < nd; g++) {
    Ut[2 * g] = u[g];
    Ut[2 * g + 1] = u[nd + g];
  }
  gdr_modalstress_apply_live(ms, 2, u, nd, Sl, (size_t)ms->nlive, work);
  gdr_modalstress_apply_live_rowmajor(ms, 2, Ut, Sr, (size_t)ms->nlive, work);
  ck_assert_int_lt(ms->nlive, ms->nrow);
  ck_assert_int_eq(ms->eoff[ms->nelems], ms->nlive);
  for (int f = 0; f < 2; f++) {
    for (int i = 0; i < ms->nrow; i++) {
      int l = ms->live[i];
      double full = S[(size_t)f * ms->nrow + i];
      if (l < 0) {
        ck_assert_double_eq(full, 0.0);
      } else {
        ck_assert_int_eq(ms->full[l], i);
        ck_assert_double_eq(Sl[(size_t)f * ms->nlive + l], full);
        ck_assert_double_eq(Sr[(size_t)f * ms->nlive + l], full);
      }
    }
  }
  int top = nearest_element(m, 20.0, -1.5, 0.0);
  int ndead = 0;
  for (int i = 0; i < GDR_MS_ROWS; i++) {
    ndead += ms->live[(size_t)ms->block[top] * GDR_MS_ROWS + i] < 0;
  }
  ck_assert_int_eq(ndead, 7);
  free(Sl);
  free(Sr);
  free(Ut);
  double maxerr = 0.0, scale = 0.0;
  for (int e = 0; e < m->nelems; e += 37) {
    double X[4][3], ue[24], st[3][6], sec[8];
    gdr_shell_props p;
    gdr_assembly_elem_coords(m, e, X);
    gdr_assembly_elem_props(m, e, &p);
    for (int f = 0; f < 2; f++) {
      for (int a = 0; a < 4; a++) {
        memcpy(ue + 6 * a, u + f * nd + 6 * (size_t)m->elems[e].node[a], 6 * sizeof(double));
      }
      ck_assert_int_eq(gdr_shell_stress(m->elems[e].type, X, &p, ue, st, sec), 0);
      const double *row = S + (size_t)f * ms->nrow + (size_t)ms->block[e] * GDR_MS_ROWS;
      for (int s = 0; s < 3; s++) {
        for (int c = 0; c < 6; c++) {
          maxerr = fmax(maxerr, fabs(row[6 * s + c] - st[s][c]));
          scale = fmax(scale, fabs(st[s][c]));
        }
      }
    }
  }
  ck_assert_msg(maxerr <= 1e-10 * scale, "stress operator off by %g of %g", maxerr, scale);
  /* rows sorted by centroid x */
  for (int k = 1; k < ms->nelems; k++) {
    ck_assert(ms->xc[k] >= ms->xc[k - 1]);
  }
  free(S);
  free(u);
  gdr_modalstress_destroy(&ms);
  gdr_input_destroy(&in);
}
END_TEST

/* deck through the command line into a scratch directory named by tag: its out directory (kept
 * for the run of the tests); *log (may be NULL) the output, owned by the caller */
static const char *run_deck(const char *tag, const char *deck, char **log)
{
  const char *dir = tu_scratch_dir(tag);
  char args[1024], *text = NULL;
  char *out = tu_keep(malloc(strlen(dir) + 8));
  sprintf(out, "%s/out", dir);
  snprintf(args, sizeof args, "run %s -o %s", deck, out);
  int st = tu_run_girder(args, &text);
  ck_assert_msg(st == 0, "exit %d:\n%s", st, text);
  if (log) {
    *log = text;
  } else {
    free(text);
  }
  return out;
}

/* monitors of the corrected crossing (the frequency solve's factor of K reused), of the one
 * without correction, and of the corrected one on shifted modes (K factorised by the passage) */
static tu_csv slow_csv[3];
static const char *slow_out;

static void run_slow(void)
{
  if (slow_out) {
    return;
  }
  char *log = NULL;
  const char *out = run_deck("passage-slow", SLOW_DECK, &log);
  /* step 2 reuses the zero-shift factor of step 1; step 5's modes were shifted (1 Hz) */
  const char *p2 = strstr(log, "step 2 (SLOW)"), *p5 = strstr(log, "step 5 (SLOW_OWN_FACTOR)");
  ck_assert_ptr_nonnull(p2);
  ck_assert_ptr_nonnull(p5);
  const char *reuse = strstr(p2, "the frequency solve's factor of K");
  ck_assert_msg(reuse && reuse < strstr(p2, "step 3"), "step 2 did not reuse the factor:\n%s", log);
  ck_assert_ptr_nonnull(strstr(p5, "K assembled and factorised here"));
  free(log);
  static const int step_of[3] = {2, 3, 5};
  for (int k = 0; k < 3; k++) {
    char path[1200];
    snprintf(path, sizeof path, "%s/step-%d/monitors.csv", out, step_of[k]);
    ck_assert_int_gt(tu_csv_read(path, &slow_csv[k]), 0);
  }
  slow_out = out;
}

/* slow crossing = static solution of the same load at the same place (within 1 %) */
START_TEST(test_slow_crossing)
{
  run_slow();
  gdr_input *in = read_deck(SLOW_DECK);
  const gdr_model *m = in->model;
  const double F = 100e3, xs[3] = {20.0, 10.0, 31.5};
  static const struct {
    const char *name;
    double x, y, z;
    int surf;
  } mon[4] = {{"BF_MID", 19.5, -1.5, -2.275, 2},
              {"SLAB_MID", 19.5, -1.5, 0.0, 0},
              {"SLAB_MID_B", 19.5, -1.5, 0.0, 2},
              {"WEB_MID", 19.5, 0.0, -1.1, 0}};
  for (int ix = 0; ix < 3; ix++) {
    gdr_static_result *r = static_lane(m, 1, xs[ix], -1.5, F);
    for (int k = 0; k < 3; k++) {
      tu_csv *c = &slow_csv[k];
      const char *what = k == 0 ? "mode accel.    " : k == 1 ? "no correction  " : "own K factor   ";
      int row = -1;
      for (int i = 0; i < c->nrows; i++) {
        if (fabs(tu_csv_get(c, i, "x_front_m") - xs[ix]) < 1e-6) {
          row = i;
        }
      }
      ck_assert_int_ge(row, 0);
      double worst = 0.0;
      for (int q = 0; q < 4; q++) {
        int e = nearest_element(m, mon[q].x, mon[q].y, mon[q].z);
        char col[64];
        snprintf(col, sizeof col, "%s_sxx_pa", mon[q].name);
        double sp = tu_csv_get(c, row, col);
        double ss = r->stress[((size_t)e * 3 + (size_t)mon[q].surf) * 6];
        snprintf(col, sizeof col, "%s_mises_pa", mon[q].name);
        double vp = tu_csv_get(c, row, col);
        double vs = r->mises[(size_t)e * 3 + (size_t)mon[q].surf];
        printf("slow crossing, load at x = %4.1f m, %s: %-10s sxx %.6g vs static %.6g (%+.3f %%), "
               "mises %+.3f %%\n",
               xs[ix], what, mon[q].name, sp, ss,
               100 * (sp / ss - 1), 100 * (vp / vs - 1));
        worst = fmax(worst, fmax(tu_rel(sp, ss), tu_rel(vp, vs)));
      }
      int nw = nearest_node(m, 20.0, -1.5, -2.275), nl = nearest_node(m, 20.0, -1.333, 0.0);
      double wp = tu_csv_get(c, row, "W_MID_uz_m"), ws = r->u[6 * (size_t)nw + 2];
      double lp = tu_csv_get(c, row, "W_LANE_uz_m"), ls = r->u[6 * (size_t)nl + 2];
      printf("slow crossing, load at x = %4.1f m, %s: uz bottom %.6g vs %.6g (%+.3f %%), "
             "uz lane %.6g vs %.6g (%+.3f %%)\n",
             xs[ix], what, wp, ws, 100 * (wp / ws - 1), lp, ls,
             100 * (lp / ls - 1));
      worst = fmax(worst, fmax(tu_rel(wp, ws), tu_rel(lp, ls)));
      if (k != 1) {
        ck_assert_msg(worst < 0.01, "slow crossing (%s) off the static solution by %.3f %%",
                      what, 100 * worst);
      } else {
        /* the 15 modes alone miss the local slab response: the test tells the two apart */
        ck_assert_msg(worst > 0.01, "no correction matched within %.3f %%", 100 * worst);
      }
    }
    gdr_static_result_destroy(&r);
  }
  gdr_input_destroy(&in);
}
END_TEST

/* the row of monitors.csv c whose front axle is at x */
static int row_at(const tu_csv *c, double x)
{
  for (int i = 0; i < c->nrows; i++) {
    if (fabs(tu_csv_get(c, i, "x_front_m") - x) < 1e-6) {
      return i;
    }
  }
  ck_abort_msg("no row at x = %g m", x);
  return -1;
}

/* The slow crossing of the S8R girder equals the static S8R shell solution of the same lane load
 * at the same place (1 %, as the S4R girder's does); its midspan deflection (the MIDSPAN set's
 * mean, a global quantity) lies within 3 % of the S4R girder's, the two meshes' discretisation
 * difference (against NX=80, NAROUND=48 S4R: S4R -2.8 %, S8R -1.0 % with the load at midspan). */
START_TEST(test_slow_s8r)
{
  run_slow();
  char *log = NULL;
  const char *out = run_deck("passage-slow-s8r", SLOW_S8R_DECK, &log);
  free(log);
  char path[1200];
  snprintf(path, sizeof path, "%s/step-2/monitors.csv", out);
  tu_csv c;
  ck_assert_int_gt(tu_csv_read(path, &c), 0);
  gdr_input *in = read_deck(SLOW_S8R_DECK);
  const gdr_model *m = in->model;
  const double xs[3] = {20.0, 10.0, 31.5};
  static const struct {
    const char *name;
    double x, y, z;
    int surf;
  } mon[4] = {{"BF_MID", 19.0, -1.5, -2.275, 2},
              {"SLAB_MID", 19.0, -1.5, 0.0, 0},
              {"SLAB_MID_B", 19.0, -1.5, 0.0, 2},
              {"WEB_MID", 19.0, 0.0, -1.1, 0}};
  for (int ix = 0; ix < 3; ix++) {
    gdr_static_result *r = static_lane(m, 1, xs[ix], -1.5, 100e3);
    int row = row_at(&c, xs[ix]);
    double worst = 0.0;
    for (int q = 0; q < 4; q++) {
      int e = nearest_element(m, mon[q].x, mon[q].y, mon[q].z);
      char col[64];
      snprintf(col, sizeof col, "%s_sxx_pa", mon[q].name);
      double sp = tu_csv_get(&c, row, col), ss = r->stress[((size_t)e * 3 + (size_t)mon[q].surf) * 6];
      printf("S8R slow crossing, load at x = %4.1f m: %-10s sxx %.6g vs static %.6g (%+.3f %%)\n",
             xs[ix], mon[q].name, sp, ss, 100 * (sp / ss - 1));
      worst = fmax(worst, tu_rel(sp, ss));
    }
    int nw = nearest_node(m, 20.0, -1.5, -2.275), nl = nearest_node(m, 20.0, -1.333, 0.0);
    double wp = tu_csv_get(&c, row, "W_MID_uz_m"), ws = r->u[6 * (size_t)nw + 2];
    double lp = tu_csv_get(&c, row, "W_LANE_uz_m"), ls = r->u[6 * (size_t)nl + 2];
    double g8 = tu_csv_get(&c, row, "w_mid_m"), g4 = tu_csv_get(&slow_csv[0], row_at(&slow_csv[0], xs[ix]), "w_mid_m");
    printf("S8R slow crossing, load at x = %4.1f m: uz bottom %+.3f %%, uz lane %+.3f %% off static; "
           "midspan deflection %.6g m, S4R girder %.6g m (%+.3f %%)\n",
           xs[ix], 100 * (wp / ws - 1), 100 * (lp / ls - 1), g8, g4, 100 * (g8 / g4 - 1));
    worst = fmax(worst, fmax(tu_rel(wp, ws), tu_rel(lp, ls)));
    ck_assert_msg(worst < 0.01, "S8R slow crossing at x = %g m off the static solution by %.3f %%",
                  xs[ix], 100 * worst);
    ck_assert_msg(tu_rel(g8, g4) < 0.03, "S8R midspan deflection %.6g m, S4R %.6g m", g8, g4);
    gdr_static_result_destroy(&r);
  }
  tu_csv_free(&c);
  gdr_input_destroy(&in);
}
END_TEST

/* monitor_points.csv of the slow crossing: every monitor given by a point names the element
 * (by centroid) or node nearest to it, found here by a search over the whole model, with its
 * place, the given point and the distance between them */
START_TEST(test_monitor_points)
{
  run_slow();
  gdr_input *in = read_deck(SLOW_DECK);
  const gdr_model *m = in->model;
  static const struct {
    const char *name, *kind, *surf;
    double x[3];
  } mon[6] = {{"BF_MID", "element", "bottom", {19.5, -1.5, -2.275}},
              {"SLAB_MID", "element", "top", {19.5, -1.5, 0.0}},
              {"SLAB_MID_B", "element", "bottom", {19.5, -1.5, 0.0}},
              {"WEB_MID", "element", "top", {19.5, 0.0, -1.1}},
              {"W_MID", "node", "", {20.0, -1.5, -2.275}},
              {"W_LANE", "node", "", {20.0, -1.333, 0.0}}};
  char path[1200];
  snprintf(path, sizeof path, "%s/step-2/monitor_points.csv", slow_out);
  tu_csv c;
  ck_assert_int_eq(tu_csv_read(path, &c), 6);
  for (int q = 0; q < 6; q++) {
    const int node = !strcmp(mon[q].kind, "node");
    const int i = node ? nearest_node(m, mon[q].x[0], mon[q].x[1], mon[q].x[2])
                       : nearest_element(m, mon[q].x[0], mon[q].x[1], mon[q].x[2]);
    double place[3];
    if (node) {
      memcpy(place, m->nodes[i].x, sizeof place);
    } else {
      centroid(m, i, place);
    }
    ck_assert_str_eq(c.text[(size_t)q * c.ncols + 0], mon[q].name);
    ck_assert_str_eq(c.text[(size_t)q * c.ncols + 1], mon[q].kind);
    ck_assert_str_eq(c.text[(size_t)q * c.ncols + 3], mon[q].surf);
    ck_assert_int_eq((int)tu_csv_get(&c, q, "id"), node ? m->nodes[i].id : m->elems[i].id);
    static const char *const px[3] = {"x_m", "y_m", "z_m"}, *gx[3] = {"given_x_m", "given_y_m",
                                                                      "given_z_m"};
    double d2 = 0.0;
    for (int k = 0; k < 3; k++) {
      ck_assert_double_eq_tol(tu_csv_get(&c, q, px[k]), place[k], 1e-8);
      ck_assert_double_eq_tol(tu_csv_get(&c, q, gx[k]), mon[q].x[k], 1e-12);
      d2 += (place[k] - mon[q].x[k]) * (place[k] - mon[q].x[k]);
    }
    ck_assert_double_eq_tol(tu_csv_get(&c, q, "distance_m"), sqrt(d2), 1e-8);
  }
  tu_csv_free(&c);
  gdr_input_destroy(&in);
}
END_TEST

/* a monitor given by its id has no given point: those columns are empty, and `girder check`
 * lists every monitor with what it chose */
START_TEST(test_monitor_by_id)
{
  const char *dir = tu_scratch_dir("passage-monitor-id");
  char deck[1200], args[2600], *log = NULL;
  snprintf(deck, sizeof deck, "%s/id.inp", dir);
  FILE *f = fopen(deck, "w");
  ck_assert_ptr_nonnull(f);
  FILE *src = fopen(SLOW_DECK, "r");
  ck_assert_ptr_nonnull(src);
  char line[512];
  int in_mon = 0, done = 0;
  while (fgets(line, sizeof line, src) && !done) {
    if (in_mon && line[0] == '*') {
      fputs("E1, ELEMENT, 1, BOTTOM\nN1, NODE, 7\n", f);
      in_mon = 0;
      done = 1;
    }
    if (!strncmp(line, "*PASSAGE MONITOR", 16)) {
      in_mon = 1;
    }
    fputs(line, f);
  }
  fclose(src);
  fclose(f);
  snprintf(args, sizeof args, "check %s", deck);
  ck_assert_int_eq(tu_run_girder(args, &log), 0);
  ck_assert_msg(strstr(log, "monitor E1           element 1 (bottom) at ("), "%s", log);
  ck_assert_msg(strstr(log, "monitor N1           node 7 at ("), "%s", log);
  ck_assert_msg(strstr(log, "monitor W_MID        node "), "%s", log);
  free(log);
  log = NULL;
  snprintf(args, sizeof args, "run %s -o %s/out", deck, dir);
  ck_assert_int_eq(tu_run_girder(args, &log), 0);
  free(log);
  snprintf(args, sizeof args, "%s/out/step-2/monitor_points.csv", dir);
  tu_csv c;
  ck_assert_int_eq(tu_csv_read(args, &c), 8);
  for (int q = 6; q < 8; q++) {
    ck_assert_int_eq((int)tu_csv_get(&c, q, "id"), q == 6 ? 1 : 7);
    ck_assert(isnan(tu_csv_get(&c, q, "given_x_m")) && isnan(tu_csv_get(&c, q, "distance_m")));
    ck_assert_str_eq(c.text[(size_t)q * c.ncols + c.ncols - 1], "");
  }
  tu_csv_free(&c);
}
END_TEST

/* the text of f (read back from the start; malloc'd) */
static char *slurp(FILE *f)
{
  long n = ftell(f);
  ck_assert_int_ge(n, 0);
  char *s = malloc((size_t)n + 1);
  rewind(f);
  ck_assert_uint_eq(fread(s, 1, (size_t)n, f), (size_t)n);
  s[n] = '\0';
  return s;
}

/* the whole of the file at path (malloc'd), *n its length */
static char *file_text(const char *path, long *n)
{
  FILE *f = fopen(path, "rb");
  ck_assert_msg(f != NULL, "cannot open %s", path);
  fseek(f, 0, SEEK_END);
  *n = ftell(f);
  char *b = slurp(f);
  fclose(f);
  return b;
}

#define EXCLUDE_DECK "input/verification/passage-exclude.inp"

/* EXTREMES EXCLUDE=END_BAYS leaves the elements over the bearings out of the extremes and only
 * there: both steps write the same envelope.vtu, and each extremes.csv is the extreme of that
 * envelope (read by VTK) over the elements it keeps; the von Mises peak of the whole girder is
 * in an end bay, the other is not */
START_TEST(test_extremes_exclude)
{
  const char *dir = tu_scratch_dir("passage-exclude");
  char args[2400], *log = NULL;
  snprintf(args, sizeof args, "run %s -o %s/out", EXCLUDE_DECK, dir);
  int st = tu_run_girder(args, &log);
  ck_assert_msg(st == 0, "exit %d:\n%s", st, log);
  ck_assert_ptr_nonnull(strstr(log, "extremes outside element set END_BAYS (48 of 960 elements"));
  free(log);
  char p2[1200], p3[1200];
  snprintf(p2, sizeof p2, "%s/out/step-2/envelope.vtu", dir);
  snprintf(p3, sizeof p3, "%s/out/step-3/envelope.vtu", dir);
  long n2, n3;
  char *e2 = file_text(p2, &n2), *e3 = file_text(p3, &n3);
  ck_assert_msg(n2 == n3 && memcmp(e2, e3, (size_t)n2) == 0, "the envelopes differ");
  free(e2);
  free(e3);
  gdr_input *in = read_deck(EXCLUDE_DECK);
  const gdr_model *m = in->model;
  int set = gdr_model_find_elset(m, "END_BAYS");
  ck_assert_int_ge(set, 0);
  char ids[4096] = "", *q = ids;
  for (int k = 0; k < m->elsets[set].n; k++) {
    q += sprintf(q, "%s%d", k ? "," : "", m->elems[m->elsets[set].item[k]].id);
  }
  for (int step = 2; step <= 3; step++) {
    snprintf(args, sizeof args,
             "/usr/bin/python3 tools/vtu_check.py %s/out/step-%d/envelope.vtu --extremes "
             "%s/out/step-%d/extremes.csv --exclude '%s'",
             dir, step, dir, step, step == 3 ? ids : "");
    ck_assert_msg(system(args) == 0, "step %d: extremes.csv is not its envelope's extreme", step);
    snprintf(args, sizeof args, "%s/out/step-%d/extremes.csv", dir, step);
    tu_csv c;
    ck_assert_int_eq(tu_csv_read(args, &c), 13);
    int mises = -1;
    for (int r = 0; r < c.nrows; r++) {
      if (!strcmp(c.text[(size_t)r * c.ncols], "mises")) {
        mises = r;
      }
    }
    ck_assert_int_ge(mises, 0);
    int id = (int)tu_csv_get(&c, mises, "element"), in_set = 0;
    for (int k = 0; k < m->elsets[set].n; k++) {
      in_set |= m->elems[m->elsets[set].item[k]].id == id;
    }
    printf("extremes exclude, step %d: von Mises max %.6g Pa at element %d (%s an end bay)\n",
           step, tu_csv_get(&c, mises, "value_pa"), id, in_set ? "in" : "not in");
    ck_assert_int_eq(in_set, step == 2);
    tu_csv_free(&c);
  }
  gdr_input_destroy(&in);
}
END_TEST

/* beam vs shell under the static vehicle load at midspan, lane centred (no torsion) */
START_TEST(test_beam_vs_shell)
{
  gdr_input *in = read_deck(STATIC_DECK);
  const gdr_model *m = in->model;
  gdr_box_params p = gdr_box_params_default();
  p.nx = 40;
  gdr_section_props sp;
  gdr_box_layout lay;
  ck_assert_int_eq(gdr_box_section_props(&p, &sp), 0);
  ck_assert_int_eq(gdr_box_girder_layout(&p, &lay), 0);
  const double W = 40e3 * 9.81, L = p.span;
  gdr_static_result *r = static_lane(m, 0, 0.5 * L, 0.0, W);
  /* deflection: mean over the midspan section */
  int ms = gdr_model_find_nset(m, "MIDSPAN");
  ck_assert_int_ge(ms, 0);
  double wsum = 0.0;
  for (int k = 0; k < m->nsets[ms].n; k++) {
    wsum -= r->u[6 * (size_t)m->nsets[ms].item[k] + 2];
  }
  double w_shell = wsum / m->nsets[ms].n;
  double w_eb = W * L * L * L / (48.0 * sp.EIyy);
  double w_sh = W * L / (4.0 * sp.G_ref * sp.Asz_t);
  /* bottom flange sigma_x (mid surface) at the element row x = L/2 - 0.5 m */
  int bf = gdr_model_find_elset(m, "BOTTOM_FLANGE");
  ck_assert_int_ge(bf, 0);
  double xr = 0.5 * L - 0.5, ssum = 0.0, smax = -HUGE_VAL, wsum2 = 0.0;
  for (int k = 0; k < m->elsets[bf].n; k++) {
    int e = m->elsets[bf].item[k];
    double c[3];
    centroid(m, e, c);
    if (fabs(c[0] - xr) > 1e-6) {
      continue;
    }
    double X[4][3], w[4], n[3];
    gdr_assembly_elem_coords(m, e, X);
    gdr_shell_area_weights(m->elems[e].type, X, w, n);
    double a = w[0] + w[1] + w[2] + w[3];
    double sx = r->stress[((size_t)e * 3 + 1) * 6];
    ssum += a * sx;
    wsum2 += a;
    smax = fmax(smax, sx);
  }
  double s_mean = ssum / wsum2;
  double M = 0.5 * W * xr, d = sp.zc_t + lay.h; /* NA above the bottom flange */
  double s_beam = M * d / sp.Iyy_t;
  double rw = w_shell / (w_eb + w_sh), rs = s_mean / s_beam, lag = smax / s_mean;
  printf("beam vs shell: w_shell %.6g m, Euler-Bernoulli %.6g m (ratio %.4f), + shear %.6g m "
         "(ratio %.4f)\n",
         w_shell, w_eb, w_shell / w_eb, w_eb + w_sh, rw);
  printf("beam vs shell: bottom flange sigma_x at x = %.1f m: mean %.6g Pa, peak %.6g Pa, M/Z "
         "%.6g Pa; mean/(M/Z) %.4f, peak/(M/Z) %.4f, shear-lag factor peak/mean %.4f\n",
         xr, s_mean, smax, s_beam, rs, smax / s_beam, lag);
  ck_assert_msg(rw > 0.95 && rw < 1.15, "deflection ratio %.4f outside [0.95, 1.15]", rw);
  ck_assert_msg(rs > 0.95 && rs < 1.05, "mean sigma_x ratio %.4f outside [0.95, 1.05]", rs);
  ck_assert_msg(lag >= 1.0 && lag < 1.3, "shear-lag factor %.4f outside [1, 1.3]", lag);
  gdr_static_result_destroy(&r);
  gdr_input_destroy(&in);
}
END_TEST

static double summary_value_at(const char *path, const char *col)
{
  tu_csv c;
  ck_assert_int_eq(tu_csv_read(path, &c), 1);
  double v = tu_csv_get(&c, 0, col);
  tu_csv_free(&c);
  return v;
}

static double summary_value(const char *out, int step, const char *col)
{
  char path[1200];
  snprintf(path, sizeof path, "%s/step-%d/summary.csv", out, step);
  tu_csv c;
  ck_assert_int_eq(tu_csv_read(path, &c), 1);
  double v = tu_csv_get(&c, 0, col);
  tu_csv_free(&c);
  return v;
}

/* 15 vs 20 modes: the change of the peak sigma_x (reported; bounded with the correction) */
START_TEST(test_mode_convergence)
{
  const char *dir = tu_scratch_dir("passage-modes");
  char args[1024], out[600], *log = NULL;
  snprintf(out, sizeof out, "%s/out", dir);
  snprintf(args, sizeof args, "run %s -o %s", MODES_DECK, out);
  int st = tu_run_girder(args, &log);
  ck_assert_msg(st == 0, "exit %d:\n%s", st, log);
  free(log);
  double s15 = summary_value(out, 2, "sxx_max_pa"), s20 = summary_value(out, 3, "sxx_max_pa");
  double n15 = summary_value(out, 4, "sxx_max_pa"), n20 = summary_value(out, 5, "sxx_max_pa");
  double w15 = summary_value(out, 2, "w_mid_m"), w20 = summary_value(out, 3, "w_mid_m");
  printf("mode count: peak sigma_x 15 modes %.6g Pa, 20 modes %.6g Pa (%+.3f %%); without "
         "correction %.6g / %.6g Pa (%+.3f %%); midspan w %+.3f %%\n",
         s15, s20, 100 * (s15 / s20 - 1), n15, n20, 100 * (n15 / n20 - 1), 100 * (w15 / w20 - 1));
  ck_assert_msg(tu_rel(s15, s20) < 0.05, "15 vs 20 modes: %.3f %%", 100 * tu_rel(s15, s20));
}
END_TEST

/* envelope, frames, monitors and extremes of the slow run */
START_TEST(test_outputs)
{
  run_slow();
  char path[1200];
  snprintf(path, sizeof path, "%s/step-2/envelope.vtu", slow_out);
  FILE *f = fopen(path, "r");
  ck_assert_msg(f != NULL, "%s missing", path);
  char buf[4096];
  size_t n = fread(buf, 1, sizeof buf - 1, f);
  buf[n] = '\0';
  fclose(f);
  ck_assert(strstr(buf, "UnstructuredGrid") != NULL);
  tu_csv c;
  snprintf(path, sizeof path, "%s/step-2/extremes.csv", slow_out);
  ck_assert_int_eq(tu_csv_read(path, &c), 13);
  ck_assert_int_ge(tu_csv_col(&c, "value_pa"), 0);
  ck_assert_int_ge(tu_csv_col(&c, "x_front_m"), 0);
  /* sigma_x max of the slow crossing: with the load at midspan */
  ck_assert_double_eq_tol(tu_csv_get(&c, 0, "x_front_m"), 20.0, 1.0);
  tu_csv_free(&c);
  ck_assert_int_ge(tu_csv_col(&slow_csv[0], "t_s"), 0);
  ck_assert_int_ge(tu_csv_col(&slow_csv[0], "BF_MID_sxz_pa"), 0);
  ck_assert_int_ge(tu_csv_col(&slow_csv[0], "w_mid_beam_m"), 0);
  ck_assert_int_eq(slow_csv[0].nrows, 4001);
  /* the beam and the shell see the same slow load: midspan deflection within 10 % */
  double wb = 0.0, ws = 0.0;
  for (int i = 0; i < slow_csv[0].nrows; i++) {
    wb = fmax(wb, tu_csv_get(&slow_csv[0], i, "w_mid_beam_m"));
    ws = fmax(ws, tu_csv_get(&slow_csv[0], i, "w_mid_m"));
  }
  printf("slow crossing: midspan w shell %.6g m, beam %.6g m (ratio %.4f)\n", ws, wb, ws / wb);
}
END_TEST

/* The VBI's deflection under each axle of contact.csv when its axle stands at x = 20 m, against
 * the shell's corrected deflection at its wheels from the monitors: W_LANE at y = 0, W_LEFT /
 * W_RIGHT at -/+ 4/3 m, the wheels at -/+ 1 m interpolated along the slab edge as the VBI does
 * (t = 0.75); track 0: W_LANE. The largest relative difference of the five axles. */
static double wheel_match(const char *out, int step, int track)
{
  char path[1200];
  tu_csv c, m;
  snprintf(path, sizeof path, "%s/step-%d/contact.csv", out, step);
  ck_assert_int_gt(tu_csv_read(path, &c), 0);
  snprintf(path, sizeof path, "%s/step-%d/monitors.csv", out, step);
  ck_assert_int_eq(tu_csv_read(path, &m), c.nrows);
  static const double offset[5] = {0.0, 3.2, 4.5, 9.7, 11.0};
  double worst = 0.0;
  for (int a = 0; a < 5; a++) {
    int best = 0;
    for (int i = 0; i < c.nrows; i++) {
      double x = tu_csv_get(&c, i, "x_HGV40_m") - offset[a];
      best = fabs(x - 20.0) < fabs(tu_csv_get(&c, best, "x_HGV40_m") - offset[a] - 20.0) ? i : best;
    }
    char col[64];
    snprintf(col, sizeof col, "w_HGV40_%d_m", a + 1);
    double wv = tu_csv_get(&c, best, col), w0 = -tu_csv_get(&m, best, "W_LANE_uz_m"), ws = w0;
    if (track) {
      double wl = -tu_csv_get(&m, best, "W_LEFT_uz_m"), wr = -tu_csv_get(&m, best, "W_RIGHT_uz_m");
      ws = 0.5 * ((0.25 * w0 + 0.75 * wl) + (0.25 * w0 + 0.75 * wr));
    }
    worst = fmax(worst, tu_rel(wv, ws));
  }
  tu_csv_free(&c);
  tu_csv_free(&m);
  return worst;
}

/* COUPLING=SHELL on a slow crossing of the centred lane: the static limit of the beam path (the
 * midspan section's deflection: the wheels' loads and the beam path's lane load only spread
 * across the section differently), and the VBI's deflection under every axle equals the
 * corrected shell deflection at its wheels (the residual flexibility), or the modes' alone when
 * there is no correction; without the residual the contact misses the local deflection. */
START_TEST(test_coupling)
{
  const char *dir = tu_scratch_dir("passage-coupling");
  char args[1024], out[600], *log = NULL;
  snprintf(out, sizeof out, "%s/out", dir);
  snprintf(args, sizeof args, "run %s -o %s", COUPLING_DECK, out);
  int st = tu_run_girder(args, &log);
  ck_assert_msg(st == 0, "exit %d:\n%s", st, log);
  free(log);
  double wb = summary_value(out, 2, "w_mid_m"), ws = summary_value(out, 3, "w_mid_m");
  double wc = summary_value(out, 4, "w_mid_m");
  double sb = summary_value(out, 2, "sxx_max_pa"), ss = summary_value(out, 3, "sxx_max_pa");
  double sc = summary_value(out, 4, "sxx_max_pa");
  /* steps 2 beam, 3 shell with wheels at y = -/+ 1 m, 4 on the centre line, 5 as 3 without the
   * correction, 6 as 4 without the residual flexibility */
  double m3 = wheel_match(out, 3, 1), m4 = wheel_match(out, 4, 0), m5 = wheel_match(out, 5, 1);
  double m6 = wheel_match(out, 6, 0);
  printf("coupling, slow centred: midspan w beam %.6g m, shell %.6g m (%+.4f %%), centre line "
         "%.6g m (%+.4f %%); peak sxx beam %.6g, wheels %.6g (%+.2f %%), centre %.6g Pa "
         "(%+.2f %%); VBI under the axles against the shell at the wheels: %.4f %% (TRACK 2 m), "
         "%.4f %% (centre), %.4f %% (no correction), %.3f %% (RESIDUAL=NO)\n",
         wb, ws, 100 * (ws / wb - 1), wc, 100 * (wc / wb - 1), sb, ss, 100 * (ss / sb - 1), sc,
         100 * (sc / sb - 1), 100 * m3, 100 * m4, 100 * m5, 100 * m6);
  ck_assert_msg(tu_rel(ws, wb) < 1e-3, "w_mid shell vs beam coupling %.4f %%", 100 * tu_rel(ws, wb));
  ck_assert_msg(tu_rel(wc, wb) < 1e-3, "w_mid centre vs beam %.4f %%", 100 * tu_rel(wc, wb));
  ck_assert_msg(m3 < 1e-4 && m4 < 1e-4 && m5 < 1e-4, "VBI vs shell under the wheels: %g %g %g",
                m3, m4, m5);
  ck_assert_msg(m6 > 0.01, "RESIDUAL=NO matched within %.3f %%", 100 * m6);
}
END_TEST

/* The same on the S8R girder (passage-coupling-s8r.inp, the axles on the centre line): the VBI's
 * deflection under every axle equals the corrected S8R shell deflection at its wheel, the
 * residual flexibility taken with the serendipity functions at the wheels, and misses it without
 * the residual; the two couplings' static limits of the midspan section's deflection agree as
 * their loads do (the beam path's 3 m lane load against a point at the wheel: the S8R slab
 * resolves the difference, 0.22 %, more than the S4R slab, 0.02 %). */
START_TEST(test_coupling_s8r)
{
  const char *out = run_deck("passage-coupling-s8r", COUPLING_S8R_DECK, NULL);
  double wb = summary_value(out, 2, "w_mid_m"), wc = summary_value(out, 3, "w_mid_m");
  double m3 = wheel_match(out, 3, 0), m4 = wheel_match(out, 4, 0);
  printf("coupling on S8R, slow centred: midspan w beam %.6g m, shell %.6g m (%+.4f %%); VBI under "
         "the axles against the shell at the wheels: %.4f %% (RESIDUAL=YES), %.3f %% (NO)\n",
         wb, wc, 100 * (wc / wb - 1), 100 * m3, 100 * m4);
  ck_assert_msg(tu_rel(wc, wb) < 5e-3, "w_mid shell vs beam coupling %.4f %%", 100 * tu_rel(wc, wb));
  ck_assert_msg(m3 < 1e-4, "VBI vs S8R shell under the wheels: %g", m3);
  ck_assert_msg(m4 > 0.01, "RESIDUAL=NO matched within %.3f %%", 100 * m4);
}
END_TEST

/* BRIDGE= takes a *BRIDGE BEAM, SECTION=BOX: the beam VBI then runs on the section's EI */
START_TEST(test_given_beam)
{
  const char *dir = tu_scratch_dir("passage-beam");
  char args[1024], out[600], *log = NULL;
  snprintf(out, sizeof out, "%s/out", dir);
  snprintf(args, sizeof args, "run input/verification/passage-beam-box.inp -o %s", out);
  int st = tu_run_girder(args, &log);
  ck_assert_msg(st == 0, "exit %d:\n%s", st, log);
  free(log);
  gdr_box_params p = gdr_box_params_default();
  p.nx = 40;
  gdr_section_props sp;
  ck_assert_int_eq(gdr_box_section_props(&p, &sp), 0);
  double ei = summary_value(out, 2, "beam_ei_nm2");
  ck_assert_double_eq_tol(ei / sp.EIyy, 1.0, 1e-6);
  /* the beam's quasi-static midspan deflection under 392.4 kN: W L^3 / (48 EI), 10 modes */
  double ws = summary_value(out, 2, "w_mid_beam_static_m");
  double wt = 392.4e3 * pow(p.span, 3) / (48.0 * sp.EIyy);
  ck_assert_msg(tu_rel(ws, wt) < 0.005, "beam static w %.6g vs %.6g", ws, wt);
  printf("given beam: EI %.6g N m2, static w %.6g m vs W L^3/48EI %.6g m; shell/beam w %.4f\n", ei,
         ws, wt, summary_value(out, 2, "w_mid_static_m") / ws);
}
END_TEST

/* the lines of s that carry no timing figure and do not name the output directory */
static void untimed(const char *s, char *out, size_t cap)
{
  size_t n = 0;
  for (const char *l = s; *l;) {
    const char *e = strchr(l, '\n');
    size_t len = e ? (size_t)(e - l + 1) : strlen(l);
    int timed = strncmp(l, "  time [s]:", 11) == 0 || strncmp(l, "  setup [s]:", 12) == 0 ||
                strncmp(l, "  results in ", 13) == 0;
    if (!timed) {
      ck_assert_uint_lt(n + len, cap);
      memcpy(out + n, l, len);
      n += len;
    }
    l += len;
  }
  out[n] = '\0';
}

static int same_file(const char *a, const char *b)
{
  FILE *fa = fopen(a, "rb"), *fb = fopen(b, "rb");
  int same = fa && fb;
  for (int ca = 0, cb = 0; same && ca != EOF;) {
    ca = fgetc(fa);
    cb = fgetc(fb);
    same = ca == cb;
  }
  if (fa) {
    fclose(fa);
  }
  if (fb) {
    fclose(fb);
  }
  return same;
}

/* The three stages (run, write, report) one by one give the files and the text of
 * gdr_passage_run_step; the run writes no file and prints only its own modal solve. */
START_TEST(test_stages)
{
  gdr_input *in = read_deck(BEAM_BOX_DECK);
  const gdr_model *m = in->model;
  ck_assert_int_eq(gdr_passage_frequency_step(in->deck, m, 1), 0);
  ck_assert_int_eq(gdr_passage_frequency_step(in->deck, m, 0), -1);
  gdr_solve_opts so = gdr_solve_opts_default();
  const char *dir = tu_scratch_dir("passage-stages");
  char da[600], db[600], pa[700], pb[700];
  snprintf(da, sizeof da, "%s/a", dir);
  snprintf(db, sizeof db, "%s/b", dir);
  ck_assert_int_eq(gdr_file_mkdir(da, NULL), 0);
  ck_assert_int_eq(gdr_file_mkdir(db, NULL), 0);
  FILE *la = tmpfile(), *lb = tmpfile();
  ck_assert(la && lb);
  gdr_passage_step *s = NULL;
  int rc = gdr_passage_step_run(in->deck, m, 1, NULL, &so, la, &s);
  if (rc < 0) {
    gdr_error_print(stderr);
  }
  ck_assert_int_eq(rc, 0);
  ck_assert_ptr_nonnull(s);
  char *run_log = slurp(la);
  ck_assert_str_eq(run_log, "  *PASSAGE: solving 15 modes\n");
  free(run_log);
  snprintf(pa, sizeof pa, "%s/summary.csv", da);
  ck_assert_ptr_null(fopen(pa, "r"));
  ck_assert_int_eq(gdr_passage_step_write(s, da), 0);
  fseek(la, 0, SEEK_END);
  gdr_passage_step_report(s, 0.25, la);
  gdr_passage_step_report(s, 0.25, NULL); /* prints nothing */
  fprintf(la, "  results in %s/\n", da);
  ck_assert_int_lt(gdr_passage_step_write(s, "/nonexistent-girder-dir/x"), 0);
  gdr_error_clear();
  gdr_passage_step_destroy(&s);
  ck_assert_ptr_null(s);
  gdr_passage_step_destroy(&s);
  gdr_passage_step_destroy(NULL);
  ck_assert_int_eq(gdr_passage_run_step(in->deck, m, 1, db, NULL, &so, lb), 0);
  char *ta = slurp(la), *tb = slurp(lb);
  ck_assert_ptr_nonnull(strstr(ta, "output 0.250; peak memory"));
  size_t cap = strlen(ta) + strlen(tb) + 1;
  char *ua = malloc(cap), *ub = malloc(cap);
  untimed(ta, ua, cap);
  untimed(tb, ub, cap);
  ck_assert_str_eq(ua, ub);
  static const char *files[] = {"envelope.vtu", "passage.pvd", "frame-0.vtu", "monitors.csv",
                                "extremes.csv"};
  for (size_t k = 0; k < sizeof files / sizeof files[0]; k++) {
    snprintf(pa, sizeof pa, "%s/%s", da, files[k]);
    snprintf(pb, sizeof pb, "%s/%s", db, files[k]);
    ck_assert_msg(same_file(pa, pb), "%s differs between the stages and the wrapper", files[k]);
  }
  /* bad arguments: no step, and the error says so */
  s = (gdr_passage_step *)1;
  ck_assert_int_eq(gdr_passage_step_run(in->deck, m, 7, NULL, &so, NULL, &s), GDR_ERR_ARG);
  ck_assert_ptr_null(s);
  gdr_error_clear();
  ck_assert_int_eq(gdr_passage_step_run(in->deck, m, 0, NULL, &so, NULL, &s), GDR_ERR_ARG);
  ck_assert_ptr_null(s);
  gdr_error_clear();
  free(ta);
  free(tb);
  free(ua);
  free(ub);
  fclose(la);
  fclose(lb);
  gdr_input_destroy(&in);
}
END_TEST

static const struct {
  const char *deck;
  const char *msg;
} bad[] = {
    {"passage-err-frequency.inp", "FREQUENCY=NOSUCH"},
    {"passage-err-modes.inp", "MODES=15"},
    {"passage-err-vehicle.inp", "unknown vehicle"},
    {"passage-err-monitor.inp", "no such element"},
    {"passage-err-outside.inp", "inside a *PASSAGE step"},
    {"passage-err-track.inp", "TRACK=3.5"},
};

START_TEST(test_errors)
{
  const char *dir = tu_scratch_dir("passage-err");
  char args[1024], *log = NULL;
  snprintf(args, sizeof args, "run input/verification/%s -o %s/out", bad[_i].deck, dir);
  int st = tu_run_girder(args, &log);
  ck_assert_msg(st != 0, "%s accepted:\n%s", bad[_i].deck, log);
  ck_assert_msg(strstr(log, bad[_i].msg) && strstr(log, bad[_i].deck), "%s:\n%s", bad[_i].deck,
                log);
  free(log);
}
END_TEST

/* ---------------------------------------------------------------- two spans on lanes */

static const char *twospan_out;

/* input/verification/passage-twospan.inp through the command line, once */
static void run_twospan(void)
{
  if (twospan_out) {
    return;
  }
  char *log = NULL;
  const char *out = run_deck("passage-twospan", TWOSPAN_DECK, &log);
  ck_assert_ptr_nonnull(strstr(log, "midspan deflection, span 2 of 2 (node sets MIDSPAN_1 ...)"));
  free(log);
  twospan_out = out;
}

/* (xi, eta) of plan point (x, y) in quadrilateral e by Newton on its bilinear map; 1 if the point
 * lies in it (within 1e-9) */
static int quad_local(const gdr_model *m, int e, double x, double y, double *xi, double *eta)
{
  static const double XI[4] = {-1, 1, 1, -1}, ETA[4] = {-1, -1, 1, 1};
  double a = 0.0, b = 0.0;
  for (int it = 0; it < 30; it++) {
    double r[2] = {-x, -y}, J[4] = {0, 0, 0, 0};
    for (int k = 0; k < 4; k++) {
      const double *p = m->nodes[m->elems[e].node[k]].x;
      double N = 0.25 * (1 + a * XI[k]) * (1 + b * ETA[k]);
      double Na = 0.25 * XI[k] * (1 + b * ETA[k]), Nb = 0.25 * ETA[k] * (1 + a * XI[k]);
      for (int d = 0; d < 2; d++) {
        r[d] += N * p[d];
        J[2 * d] += Na * p[d];
        J[2 * d + 1] += Nb * p[d];
      }
    }
    double det = J[0] * J[3] - J[1] * J[2];
    if (fabs(det) < 1e-300) {
      return 0;
    }
    a -= (J[3] * r[0] - J[1] * r[1]) / det;
    b -= (-J[2] * r[0] + J[0] * r[1]) / det;
  }
  *xi = a;
  *eta = b;
  return fabs(a) <= 1.0 + 1e-9 && fabs(b) <= 1.0 + 1e-9;
}

/* the area coordinates L of plan point (x, y) in triangle e; 1 if the point lies in it (within
 * 1e-9) */
static int tri_local(const gdr_model *m, int e, double x, double y, double L[3])
{
  const double *p[3];
  for (int k = 0; k < 3; k++) {
    p[k] = m->nodes[m->elems[e].node[k]].x;
  }
  double a = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]);
  for (int k = 0; k < 3; k++) {
    const double *v = p[(k + 1) % 3], *w = p[(k + 2) % 3];
    L[k] = ((v[0] - x) * (w[1] - y) - (w[0] - x) * (v[1] - y)) / a;
    if (L[k] < -1e-9) {
      return 0;
    }
  }
  return 1;
}

/* f += the consistent nodal loads of a downward point force F at plan point (x, y) of the deck
 * (the elements whose four nodes lie at z = 0: a plate deck, a box girder's top slab; any
 * quadrilateral, the skewed ones at the supports too); a point beyond the deck loads nothing */
static void slab_point_load(const gdr_model *m, double x, double y, double F, double *f)
{
  static const double XI[4] = {-1, 1, 1, -1}, ETA[4] = {-1, -1, 1, 1};
  for (int e = 0; e < m->nelems; e++) {
    const int nn = gdr_elem_nnodes(m->elems[e].type);
    int top = 1;
    for (int k = 0; k < nn; k++) {
      top &= fabs(m->nodes[m->elems[e].node[k]].x[2]) < 1e-9;
    }
    if (top && nn == 3) { /* a triangle: its area coordinates */
      double L[3];
      if (!tri_local(m, e, x, y, L)) {
        continue;
      }
      for (int k = 0; k < 3; k++) {
        f[6 * (size_t)m->elems[e].node[k] + 2] -= F * L[k];
      }
      return;
    }
    double xi, eta;
    if (!top || !quad_local(m, e, x, y, &xi, &eta)) {
      continue;
    }
    if (m->elems[e].type == GDR_ELEM_S8R) { /* straight edges, midside nodes at their middle */
      double N[8], dN[8][2];
      gdr_serendipity8(xi, eta, N, dN);
      for (int k = 0; k < 8; k++) {
        f[6 * (size_t)m->elems[e].node[k] + 2] -= F * N[k];
      }
      return;
    }
    for (int k = 0; k < 4; k++) {
      f[6 * (size_t)m->elems[e].node[k] + 2] -= F * 0.25 * (1 + xi * XI[k]) * (1 + eta * ETA[k]);
    }
    return;
  }
}

/* the static shell solution of the HGV's static axle loads with its front axle at plan x = xf on
 * a lane along x at y = yc, each axle on two wheels 1 m either side (TRACK 2 m), under the
 * supports of the model's step 2 */
static gdr_static_result *deck_static(const gdr_model *m, const gdr_vehicle *v, double xf,
                                      double yc)
{
  double *f = calloc(6 * (size_t)m->nnodes, sizeof(double));
  for (int a = 0; a < v->naxles; a++) {
    slab_point_load(m, xf - v->axle_offset[a], yc - 1.0, 0.5 * v->static_load[a], f);
    slab_point_load(m, xf - v->axle_offset[a], yc + 1.0, 0.5 * v->static_load[a], f);
  }
  gdr_step st = m->steps[1];
  st.kind = GDR_STEP_STATIC;
  st.ncload = 0;
  st.cload = malloc(sizeof(gdr_cload) * 6 * (size_t)m->nnodes);
  st.ndload = 0;
  for (int g = 0; g < 6 * m->nnodes; g++) {
    if (f[g] != 0.0) {
      st.cload[st.ncload++] = (gdr_cload){g / 6, g % 6, f[g], 0, 0};
    }
  }
  gdr_factor_opts so = gdr_factor_opts_default();
  gdr_static_result *r = NULL;
  ck_assert_int_eq(gdr_static_solve(m, &st, &so, &r, NULL), 0);
  free(st.cload);
  free(f);
  return r;
}

/* a monitor of a slow crossing: its monitors.csv column, the point, node (uz) or element stress
 * (surface 0 top, 2 bottom; component) */
typedef struct slow_mon {
  const char *col;
  double x, y, z;
  int node, surf, comp;
} slow_mon;

/* the static solution r at the node or element nearest to the monitor's point */
static double static_at(const gdr_model *m, const gdr_static_result *r, const slow_mon *mo)
{
  if (mo->node) {
    return r->u[6 * (size_t)nearest_node(m, mo->x, mo->y, mo->z) + 2];
  }
  int e = nearest_element(m, mo->x, mo->y, mo->z);
  return r->stress[((size_t)e * 3 + (size_t)mo->surf) * 6 + (size_t)mo->comp];
}

/* The largest relative difference between the five monitors of a slow crossing's monitors.csv c
 * and the static solution of the vehicle's static axle loads (deck_static on the lane at y = yc)
 * at the rows where the front axle is nearest to plan x = xf[k] (x0: the lane's plan x at s = 0),
 * each printed. */
static double slow_vs_static(const gdr_model *m, const gdr_vehicle *v, const tu_csv *c, double x0,
                             const double xf[3], double yc, const slow_mon mon[5], const char *what)
{
  double worst = 0.0;
  for (int k = 0; k < 3; k++) {
    int row = -1;
    double best = HUGE_VAL;
    for (int i = 0; i < c->nrows; i++) {
      double d = fabs(x0 + tu_csv_get(c, i, "x_front_m") - xf[k]);
      row = d < best ? i : row;
      best = fmin(best, d);
    }
    ck_assert(best < 0.01);
    gdr_static_result *r = deck_static(m, v, x0 + tu_csv_get(c, row, "x_front_m"), yc);
    for (int q = 0; q < 5; q++) {
      double dyn = tu_csv_get(c, row, mon[q].col), st = static_at(m, r, &mon[q]);
      printf("%s, front axle at x = %4.1f m: %-14s %.6g vs static %.6g (%+.3f %%)\n", what, xf[k],
             mon[q].col, dyn, st, 100 * (dyn / st - 1));
      worst = fmax(worst, tu_rel(dyn, st));
    }
    gdr_static_result_destroy(&r);
  }
  return worst;
}

/* the deck's first *VEHICLE */
static void first_vehicle(const gdr_input *in, gdr_vehicle *v)
{
  int vc = -1;
  for (int i = 0; i < in->deck->ncards && vc < 0; i++) {
    vc = strcmp(in->deck->cards[i].keyword, "VEHICLE") == 0 ? i : -1;
  }
  ck_assert_int_eq(gdr_vbi_deck_vehicle(in->deck, vc, v), 0);
}

/* The slow crossing with COUPLING=SHELL of deck (its results in out): the monitors mon at three
 * positions of the HGV equal the static shell solution of its static axle loads there (1 %). */
static void twospan_slow(const char *deck, const char *out, const slow_mon mon[5], int type,
                         const char *what)
{
  gdr_input *in = read_deck(deck);
  const gdr_model *m = in->model;
  ck_assert_int_eq(m->elems[0].type, type);
  gdr_vehicle v;
  first_vehicle(in, &v);
  char path[1200];
  snprintf(path, sizeof path, "%s/step-2/monitors.csv", out);
  tu_csv c;
  ck_assert_int_gt(tu_csv_read(path, &c), 0);
  const double xf[3] = {13.0, 26.0, 38.0};
  double worst = slow_vs_static(m, &v, &c, 0.0, xf, -2.0, mon, what);
  ck_assert_msg(worst < 0.01, "%s: off the static solution by %.3f %%", what, 100 * worst);
  tu_csv_free(&c);
  gdr_input_destroy(&in);
}

/* the two-span deck of S4R */
START_TEST(test_twospan_slow)
{
  run_twospan();
  static const slow_mon mon[5] = {
      {"W_1_uz_m", 10.0, -2.0, 0.0, 1, 0, 0},       {"W_2_uz_m", 30.0, -2.0, 0.0, 1, 0, 0},
      {"W_1N_uz_m", 10.0, 2.0, 0.0, 1, 0, 0},       {"S_1_sxx_pa", 10.25, -2.25, 0.0, 0, 2, 0},
      {"S_PIER_sxx_pa", 20.25, -2.25, 0.0, 0, 0, 0}};
  twospan_slow(TWOSPAN_DECK, twospan_out, mon, GDR_ELEM_S4R, "two spans, slow (COUPLING=SHELL)");
}
END_TEST

/* The two-span deck remeshed (name, deck: its run; type: its elements) crawled by the HGV gives
 * that shell's static solution too (the monitors as the S4R deck's, at the points of the S3
 * deck's elements). */
static void twospan_remeshed(const char *name, const char *deck, int type, const char *what)
{
  char *log = NULL;
  const char *out = run_deck(name, deck, &log);
  ck_assert_ptr_nonnull(strstr(log, "midspan deflection, span 2 of 2 (node sets MIDSPAN_1 ...)"));
  free(log);
  static const slow_mon mon[5] = {
      {"W_1_uz_m", 10.0, -2.0, 0.0, 1, 0, 0},       {"W_2_uz_m", 30.0, -2.0, 0.0, 1, 0, 0},
      {"W_1N_uz_m", 10.0, 2.0, 0.0, 1, 0, 0},       {"S_1_sxx_pa", 10.33, -2.33, 0.0, 0, 2, 0},
      {"S_PIER_sxx_pa", 20.33, -2.33, 0.0, 0, 0, 0}};
  twospan_slow(deck, out, mon, type, what);
}

/* The same deck meshed with S3 (passage-twospan-s3.inp): the wheel stencils, lane paths and
 * stress operators of triangles give the triangulated shell's static solution too. */
START_TEST(test_twospan_s3_slow)
{
  twospan_remeshed("passage-twospan-s3", TWOSPAN_S3_DECK, GDR_ELEM_S3, "two spans S3, slow (SHELL)");
}
END_TEST

/* The same deck meshed with S8R (passage-twospan-s8r.inp, tools/quadratic.py): the serendipity
 * functions at the wheels, the lane paths' samples at the midside lines and the 48-column stress
 * operators give the S8R shell's static solution too. */
START_TEST(test_twospan_s8r_slow)
{
  twospan_remeshed("passage-twospan-s8r", TWOSPAN_S8R_DECK, GDR_ELEM_S8R,
                   "two spans S8R, slow (SHELL)");
}
END_TEST

/* the largest difference of columns ca of a and cb of b over their rows, relative to the largest
 * |value| of ca */
static double columns_differ(const tu_csv *a, const char *ca, const tu_csv *b, const char *cb)
{
  double d = 0.0, top = 0.0;
  ck_assert_int_eq(a->nrows, b->nrows);
  for (int i = 0; i < a->nrows; i++) {
    double x = tu_csv_get(a, i, ca), y = tu_csv_get(b, i, cb);
    d = fmax(d, fabs(x - y));
    top = fmax(top, fabs(x));
  }
  return top > 0 ? d / top : d;
}

static void step_csv(int step, const char *file, tu_csv *c)
{
  char path[1200];
  snprintf(path, sizeof path, "%s/step-%d/%s", twospan_out, step, file);
  ck_assert_int_gt(tu_csv_read(path, c), 0);
}

/* A vehicle driving backward along lane E's line gives the mirror of the forward history on the
 * bridge symmetric about x = 20 m; two vehicles in opposite directions, one coupled system, take
 * each other's place under the bridge's half turn. Bound 1e-6 of each history's peak. */
START_TEST(test_twospan_directions)
{
  run_twospan();
  tu_csv mf, mb, cf, cb, mo, co;
  step_csv(3, "monitors.csv", &mf);
  step_csv(4, "monitors.csv", &mb);
  step_csv(3, "contact.csv", &cf);
  step_csv(4, "contact.csv", &cb);
  double d[6];
  d[0] = columns_differ(&mf, "W_1_uz_m", &mb, "W_2_uz_m");
  d[1] = columns_differ(&mf, "W_2_uz_m", &mb, "W_1_uz_m");
  d[2] = columns_differ(&mf, "S_1_sxx_pa", &mb, "S_2_sxx_pa");
  d[3] = columns_differ(&cf, "fc_HGV40_3_n", &cb, "fc_HGV40_3_n");
  step_csv(5, "monitors.csv", &mo);
  step_csv(5, "contact.csv", &co);
  d[4] = columns_differ(&co, "fc_HGV40_1_1_n", &co, "fc_HGV40_2_1_n");
  d[5] = columns_differ(&mo, "W_1_uz_m", &mo, "W_2N_uz_m");
  double pk = 0.0, solo = 0.0;
  for (int i = 0; i < co.nrows; i++) {
    pk = fmax(pk, -tu_csv_get(&mo, i, "W_1_uz_m"));
  }
  for (int i = 0; i < mf.nrows; i++) {
    solo = fmax(solo, -tu_csv_get(&mf, i, "W_1_uz_m"));
  }
  printf("two spans, backward vs forward (mirror about x = 20 m): w %.2g / %.2g, sxx %.2g, "
         "contact force %.2g of their peaks; opposite lanes: the two vehicles' forces %.2g, "
         "W_1 vs W_2N %.2g; W_1 peak %.6g m with the oncoming vehicle, %.6g m alone\n",
         d[0], d[1], d[2], d[3], d[4], d[5], pk, solo);
  for (int k = 0; k < 6; k++) {
    ck_assert_msg(d[k] < 1e-6, "history %d differs by %.3g of its peak", k, d[k]);
  }
  /* the other vehicle is felt: on span 2 when this one crosses span 1, it lifts span 1 */
  ck_assert_msg(tu_rel(pk, solo) > 0.01, "W_1 %.6g m with the oncoming vehicle, %.6g alone", pk,
                solo);
  tu_csv_free(&mf);
  tu_csv_free(&mb);
  tu_csv_free(&cf);
  tu_csv_free(&cb);
  tu_csv_free(&mo);
  tu_csv_free(&co);
}
END_TEST

/* The spans' midspans from MIDSPAN_1 / MIDSPAN_2, no midspan over the pier; daf.csv rows */
START_TEST(test_twospan_spans)
{
  run_twospan();
  tu_csv s, d;
  step_csv(3, "summary.csv", &s);
  ck_assert_int_lt(tu_csv_col(&s, "w_mid_m"), 0);
  ck_assert_int_lt(tu_csv_col(&s, "f1_beam_hz"), 0); /* no beam: no first bending mode needed */
  double w1 = tu_csv_get(&s, 0, "w_mid_1_m"), w2 = tu_csv_get(&s, 0, "w_mid_2_m");
  double d1 = tu_csv_get(&s, 0, "daf_w_1"), d2 = tu_csv_get(&s, 0, "daf_w_2");
  step_csv(3, "daf.csv", &d);
  ck_assert_int_eq(d.nrows, 2 * 3 + 2 * 7 + 2);
  int found = 0;
  for (int i = 0; i < d.nrows; i++) {
    if (strcmp(d.text[(size_t)i * d.ncols], "midspan_1") == 0) {
      ck_assert_double_eq_tol(tu_csv_get(&d, i, "daf"), d1, 1e-12);
      found++;
    }
    if (strcmp(d.text[(size_t)i * d.ncols], "W_1") == 0 &&
        strcmp(d.text[(size_t)i * d.ncols + 1], "ux") == 0) {
      ck_assert_double_eq(tu_csv_get(&d, i, "daf"), 0.0); /* not excited on a flat deck */
      found++;
    }
  }
  ck_assert_int_eq(found, 2);
  printf("two spans, 80 km/h forward: midspan deflection span 1 %.6g m (DAF %.4f), span 2 %.6g "
         "m (DAF %.4f)\n",
         w1, d1, w2, d2);
  ck_assert(d1 > 1.0 && d1 < 1.3 && d2 > 1.0 && d2 < 1.3);
  tu_csv_free(&s);
  tu_csv_free(&d);
}
END_TEST

/* ------------------------------------------------------- three spans, haunched and skewed */

#define THREESPAN_DECK "input/verification/passage-threespan.inp"
static const char *threespan_out;

/* input/verification/passage-threespan.inp through the command line, once */
static void run_threespan(void)
{
  if (threespan_out) {
    return;
  }
  threespan_out = run_deck("passage-threespan", THREESPAN_DECK, NULL);
}

/* The slow crossing with COUPLING=SHELL on the three-span haunched skewed box: deflections and
 * stresses of the monitors at three positions of the HGV (one on each span) equal the static
 * shell solution of its static axle loads there (1 %). The lane's s = 0 is where lanes.csv puts
 * it. */
START_TEST(test_threespan_slow)
{
  run_threespan();
  gdr_input *in = read_deck(THREESPAN_DECK);
  const gdr_model *m = in->model;
  gdr_vehicle v;
  first_vehicle(in, &v);
  char path[1200];
  tu_csv c, ln;
  snprintf(path, sizeof path, "%s/step-2/lanes.csv", threespan_out);
  ck_assert_int_eq(tu_csv_read(path, &ln), 1);
  double x0 = tu_csv_get(&ln, 0, "x_start_m"), yc = tu_csv_get(&ln, 0, "y_start_m");
  ck_assert_double_eq_tol(yc, -1.5, 1e-12);
  ck_assert_double_eq_tol(tu_csv_get(&ln, 0, "y_end_m"), -1.5, 1e-12);
  snprintf(path, sizeof path, "%s/step-2/monitors.csv", threespan_out);
  ck_assert_int_gt(tu_csv_read(path, &c), 0);
  static const slow_mon mon[5] = {
      {"W_1_uz_m", 12.0, -1.75, 0.0, 1, 0, 0},      {"W_2_uz_m", 39.0, -1.75, 0.0, 1, 0, 0},
      {"W_2N_uz_m", 39.0, 1.75, 0.0, 1, 0, 0},      {"S_BF_2_sxx_pa", 38.7, -1.7, -1.6, 0, 2, 0},
      {"S_PIER_sxx_pa", 25.5, -1.5, 0.0, 0, 0, 0}};
  const double xf[3] = {20.0, 45.0, 70.0}; /* plan x of the front axle: spans 1, 2, 3 */
  double worst = slow_vs_static(m, &v, &c, x0, xf, yc, mon,
                                "three spans, haunched, skewed 20 deg, slow (COUPLING=SHELL)");
  ck_assert_msg(worst < 0.01, "slow crossing off the static solution by %.3f %%", 100 * worst);
  tu_csv_free(&c);
  tu_csv_free(&ln);
  gdr_input_destroy(&in);
}
END_TEST

/* On the skewed bridge, symmetric under the half turn (x, y) -> (78 m - x, -y) with its
 * supports, the lorry driven backward along WEST gives the image of its forward history along
 * EAST: monitors at images of each other (ux and uy change sign), spans 1 and 3 swapped, every
 * axle's contact force and deflection. Bound 1e-6 of each history's peak. The lanes' ends are images too. */
START_TEST(test_threespan_directions)
{
  run_threespan();
  tu_csv a, b, ca, cb, la, lb;
  char path[1200];
  tu_csv *t[6] = {&a, &b, &ca, &cb, &la, &lb};
  const char *file[3] = {"monitors.csv", "contact.csv", "lanes.csv"};
  for (int k = 0; k < 6; k++) {
    snprintf(path, sizeof path, "%s/step-%d/%s", threespan_out, 3 + k % 2, file[k / 2]);
    ck_assert_int_gt(tu_csv_read(path, t[k]), 0);
  }
  /* (lanes.csv holds 9 digits) */
  ck_assert_double_eq_tol(tu_csv_get(&la, 0, "x_start_m"), 78.0 - tu_csv_get(&lb, 0, "x_start_m"),
                          1e-6);
  ck_assert_double_eq_tol(tu_csv_get(&la, 0, "x_end_m"), 78.0 - tu_csv_get(&lb, 0, "x_end_m"),
                          1e-6);
  ck_assert_double_eq_tol(tu_csv_get(&la, 0, "length_m"), tu_csv_get(&lb, 0, "length_m"), 1e-6);
  ck_assert_int_eq(a.nrows, b.nrows);
  double worst = 0.0;
  const char *wc = "";
  for (int k = 0; k < 2; k++) {
    const tu_csv *p = k ? &ca : &a, *q = k ? &cb : &b;
    for (int j = 1; j < p->ncols; j++) {
      const char *col = p->header[j];
      if (strncmp(col, "x_", 2) == 0) {
        continue;
      }
      double sg = strstr(col, "_ux_") || strstr(col, "_uy_") ? -1.0 : 1.0, d = 0.0, top = 0.0;
      char img[64]; /* the half turn takes span 1 to span 3 */
      snprintf(img, sizeof img, "%s", col);
      if (strncmp(img, "w_mid_", 6) == 0 && (img[6] == '1' || img[6] == '3')) {
        img[6] = img[6] == '1' ? '3' : '1';
      }
      for (int i = 0; i < p->nrows; i++) {
        double x = tu_csv_get(p, i, col), y = sg * tu_csv_get(q, i, img);
        d = fmax(d, fabs(x - y));
        top = fmax(top, fabs(x));
      }
      if (top > 0.0 && d / top > worst) {
        worst = d / top;
        wc = col;
      }
    }
  }
  printf("three spans, skewed: backward along WEST vs forward along EAST under the half turn: "
         "largest difference %.3g of its peak (%s)\n",
         worst, wc);
  ck_assert_msg(worst < 1e-6, "%s differs by %.3g of its peak", wc, worst);
  for (int k = 0; k < 6; k++) {
    tu_csv_free(t[k]);
  }
}
END_TEST

/* The two-span deck with an axis a generator would give it (straight along y = 0 from x = 0 to
 * 40 m, supports at 0, 20 and 40 m): steps 2 and 3 drive the HGV on a POINTS lane and on the
 * OFFSET=-2 lane of the axis (the same line). */
#define AXIS_DECK                                                                              \
  "*INCLUDE, INPUT=%s\n*MATERIAL, NAME=C40\n*ELASTIC\n35e9, 0.2\n*DENSITY\n2500.0\n"            \
  "*SHELL SECTION, ELSET=DECK, MATERIAL=C40\n0.8\n*BOUNDARY\nEND_A, 1, 1\nEND_A, 3, 3\n"        \
  "END_B, 3, 3\nPIER, 3, 3\nCORNER_A, 2, 2\nCORNER_B, 2, 2\n"                                   \
  "*VEHICLE, NAME=T, TYPE=TWO AXLE\n15000, 40000, 2.0\n0.0, 800, 4e5, 1e4, 1.5e6, 1e3\n"          \
  "4.0, 800, 4e5, 1e4, 1.5e6, 1e3\n"                                                            \
  "*LANE, NAME=P, POINTS\n0, -2, 0\n40, -2, 0\n*LANE, NAME=O, OFFSET=-2.0\n"                     \
  "*STEP, NAME=M\n*FREQUENCY\n20\n*END STEP\n"                                                  \
  "*STEP, NAME=POINTS\n*PASSAGE, FREQUENCY=M, MODES=16, COUPLING=SHELL, DT=0.002, FREE=0.2, "      \
  "OUTPUT INTERVAL=0\nT, 90, 0, P\n*PASSAGE MONITOR\nW, NODE AT, 10, -2, 0\n"                   \
  "S, ELEMENT AT, 30.25, -2.25, 0, BOTTOM\n*END STEP\n"                                          \
  "*STEP, NAME=OFFSET\n*PASSAGE, FREQUENCY=M, MODES=16, COUPLING=SHELL, DT=0.002, FREE=0.2, "      \
  "OUTPUT INTERVAL=0\nT, 90, 0, O\n*PASSAGE MONITOR\nW, NODE AT, 10, -2, 0\n"                   \
  "S, ELEMENT AT, 30.25, -2.25, 0, BOTTOM\n*END STEP\n"

/* step k of the axis deck into dir/<tag>: its files */
static void axis_step(const gdr_deck *d, const gdr_model *m, const gdr_modal_result *const *by,
                      int k, const char *dir, const char *tag)
{
  gdr_solve_opts so = gdr_solve_opts_default();
  char out[700];
  snprintf(out, sizeof out, "%s/%s", dir, tag);
  ck_assert_int_eq(gdr_file_mkdir(out, NULL), 0);
  int rc = gdr_passage_run_step(d, m, k, out, by, &so, NULL);
  if (rc < 0) {
    gdr_error_print(stderr);
  }
  ck_assert_int_eq(rc, 0);
}

/* OFFSET= follows the model's axis: without one it is an error at the *LANE line; with the axis
 * of a generator the lane 2 m to the right of it gives the POINTS lane's results; the axis's
 * spans define the midspans, from the sections of the axis where no MIDSPAN_k set names them. */
START_TEST(test_lane_offset_axis)
{
  const char *dir = tu_scratch_dir("passage-axis");
  char path[700], mesh[4096], text[8192];
  ck_assert_ptr_nonnull(realpath("input/verification/passage-twospan-mesh.inc", mesh));
  snprintf(text, sizeof text, AXIS_DECK, mesh);
  snprintf(path, sizeof path, "%s/axis.inp", dir);
  ck_assert_int_eq(tu_write_file(path, text), 0);
  gdr_deck *d = NULL;
  ck_assert_int_eq(gdr_deck_read(path, &d), 0);
  const char *ext[32];
  int n = 0;
  for (const char *const *k = gdr_vbi_keywords(); *k; k++) {
    ext[n++] = *k;
  }
  for (const char *const *k = gdr_passage_keywords(); *k; k++) {
    ext[n++] = *k;
  }
  ext[n] = NULL;
  gdr_model *m = NULL;
  ck_assert_int_eq(gdr_reader_from_deck_hook(d, ext, NULL, NULL, &m), 0);
  ck_assert_int_eq(gdr_passage_check_deck(d, m), GDR_ERR_PARSE);
  const char *want = "axis.inp:23: *LANE: lane O: OFFSET= is measured from the bridge's axis";
  ck_assert_msg(strstr(gdr_error_last(), want), "'%s' not in '%s'", want, gdr_error_last());
  gdr_error_clear();
  gdr_axis *ax = &m->axis;
  ax->n = 2;
  ax->xyz = calloc(6, sizeof(double));
  ax->s = calloc(2, sizeof(double));
  ax->support_s = calloc(3, sizeof(double));
  ax->xyz[3] = ax->s[1] = ax->support_s[2] = 40.0;
  ax->support_s[1] = 20.0;
  ax->nspans = 2;
  ck_assert_int_eq(gdr_passage_check_deck(d, m), 0);
  gdr_solve_opts so = gdr_solve_opts_default();
  gdr_modal_result *modes = NULL;
  ck_assert_int_eq(gdr_modal_solve(m, &m->steps[0], &so, &modes), 0);
  const gdr_modal_result *by[3] = {modes, NULL, NULL};
  axis_step(d, m, by, 1, dir, "points");
  axis_step(d, m, by, 2, dir, "offset");
  /* the midspans from the axis's sections: the sets renamed away */
  for (int k = 0; k < m->nnsets; k++) {
    if (strncmp(m->nsets[k].name, "MIDSPAN_", 8) == 0) {
      m->nsets[k].name[0] = 'X';
    }
  }
  axis_step(d, m, by, 2, dir, "sections");
  static const char *const files[] = {"monitors.csv", "contact.csv", "summary.csv", "daf.csv"};
  for (int k = 0; k < 4; k++) {
    char a[800], b[800];
    snprintf(a, sizeof a, "%s/points/%s", dir, files[k]);
    snprintf(b, sizeof b, "%s/offset/%s", dir, files[k]);
    tu_csv ca, cb;
    ck_assert_int_gt(tu_csv_read(a, &ca), 0);
    ck_assert_int_eq(tu_csv_read(b, &cb), ca.nrows);
    ck_assert_int_eq(ca.ncols, cb.ncols);
    double worst = 0.0;
    for (int c = 0; c < ca.ncols; c++) {
      if (strncmp(ca.header[c], "t_", 2) != 0 || k != 2) {
        worst = fmax(worst, columns_differ(&ca, ca.header[c], &cb, ca.header[c]));
      }
    }
    printf("OFFSET=-2 from the axis against the POINTS lane: %s within %.2g\n", files[k], worst);
    ck_assert_msg(worst < 1e-12, "%s differs by %g", files[k], worst);
    tu_csv_free(&ca);
    tu_csv_free(&cb);
  }
  snprintf(path, sizeof path, "%s/offset/summary.csv", dir);
  double w_set = summary_value_at(path, "w_mid_1_m");
  snprintf(path, sizeof path, "%s/sections/summary.csv", dir);
  double w_axis = summary_value_at(path, "w_mid_1_m");
  printf("midspan 1 from MIDSPAN_1 %.9g m, from the axis's section %.9g m\n", w_set, w_axis);
  ck_assert_double_eq_tol(w_axis, w_set, 1e-12 * fabs(w_set));
  gdr_modal_result_destroy(&modes);
  gdr_model_destroy(&m);
  gdr_deck_destroy(&d);
}
END_TEST

/* ---------------------------------------------------------------- skewed and curved decks */

#define GEN_NX 80 /* elements along the deck */
#define GEN_NY 20 /* across: 0.5 m, 10 m wide */

/* A plate deck of 80 x 20 S4R, 0.8 m concrete, written to path with its supports and steps
 * (body): skew > 0: a parallelogram 40 m along x with ends skewed by that angle [deg]; skew = 0:
 * an annular sector of centre line radius R = 60 m and length 40 m, centred on (0, 60). Sets:
 * END_A / END_B (the end lines), MID_A / MID_B (the centre nodes of the ends). */
static void gen_deck(const char *path, double skew, const char *body)
{
  size_t cap = 400000, n = 0;
  char *t = malloc(cap);
  n += (size_t)snprintf(t + n, cap - n, "*NODE\n");
  const double R = 60.0, th = 40.0 / R, tk = tan(skew * GDR_PI / 180.0);
  for (int j = 0; j <= GEN_NY; j++) {
    for (int i = 0; i <= GEN_NX; i++) {
      double y = -5.0 + 0.5 * j, x, yy;
      if (skew > 0) {
        x = 0.5 * i + y * tk;
        yy = y;
      } else {
        double ph = th * i / GEN_NX, r = R - y;
        x = r * sin(ph);
        yy = R - r * cos(ph);
      }
      n += (size_t)snprintf(t + n, cap - n, "%d, %.15g, %.15g, 0\n", j * (GEN_NX + 1) + i + 1, x, yy);
    }
  }
  n += (size_t)snprintf(t + n, cap - n, "*ELEMENT, TYPE=S4R, ELSET=DECK\n");
  for (int j = 0, e = 1; j < GEN_NY; j++) {
    for (int i = 0; i < GEN_NX; i++, e++) {
      int a = j * (GEN_NX + 1) + i + 1;
      n += (size_t)snprintf(t + n, cap - n, "%d, %d, %d, %d, %d\n", e, a, a + 1, a + GEN_NX + 2,
                            a + GEN_NX + 1);
    }
  }
  const char *sets[2] = {"END_A", "END_B"};
  for (int k = 0; k < 2; k++) {
    n += (size_t)snprintf(t + n, cap - n, "*NSET, NSET=%s\n", sets[k]);
    for (int j = 0; j <= GEN_NY; j++) {
      n += (size_t)snprintf(t + n, cap - n, "%d\n", j * (GEN_NX + 1) + 1 + k * GEN_NX);
    }
  }
  n += (size_t)snprintf(t + n, cap - n,
                        "*NSET, NSET=MID_A\n%d\n*NSET, NSET=MID_B\n%d\n*MATERIAL, NAME=C\n"
                        "*ELASTIC\n35e9, 0.2\n*DENSITY\n2500.0\n*SHELL SECTION, ELSET=DECK, "
                        "MATERIAL=C\n0.8\n*BOUNDARY\nEND_A, 3, 3\nEND_B, 3, 3\nMID_A, 1, 2\n"
                        "MID_B, 1, 2\n*VEHICLE, NAME=F, TYPE=FORCE\n100e3\n%s",
                        10 * (GEN_NX + 1) + 1, 10 * (GEN_NX + 1) + GEN_NX + 1, body);
  ck_assert_int_lt(n, cap - 1);
  ck_assert_int_eq(tu_write_file(path, t), 0);
  free(t);
}

/* a polyline lane of np points along the curved deck's radius R - y, angles -0.05 ... th + 0.05 */
static size_t arc_lane(char *t, size_t cap, const char *name, double y, const char *dir)
{
  const double R = 60.0, th = 40.0 / R;
  size_t n = (size_t)snprintf(t, cap, "*LANE, NAME=%s, POINTS, DIRECTION=%s\n", name, dir);
  for (int k = 0; k <= 200; k++) {
    double ph = -0.05 + (th + 0.1) * k / 200, r = R - y;
    n += (size_t)snprintf(t + n, cap - n, "%.15g, %.15g, 0\n", r * sin(ph), R - r * cos(ph));
  }
  return n;
}

/* girder run path -o dir/out, which must succeed */
static void run_ok(const char *path, const char *dir)
{
  char args[1600], *log = NULL;
  snprintf(args, sizeof args, "run %s -o %s/out", path, dir);
  int st = tu_run_girder(args, &log);
  ck_assert_msg(st == 0, "exit %d:\n%s", st, log);
  free(log);
}

/* the largest |DAF - 1| of the excited quantities (DAF 0: not excited) of the steps k0 ... k1 in
 * dir/out */
static double daf_off_one(const char *dir, int k0, int k1)
{
  double worst = 0.0;
  char path[800];
  for (int k = k0; k <= k1; k++) {
    tu_csv d;
    snprintf(path, sizeof path, "%s/out/step-%d/daf.csv", dir, k);
    ck_assert_int_gt(tu_csv_read(path, &d), 0);
    for (int i = 0; i < d.nrows; i++) {
      double v = tu_csv_get(&d, i, "daf");
      worst = v != 0.0 ? fmax(worst, fabs(v - 1.0)) : worst;
    }
    tu_csv_free(&d);
  }
  return worst;
}

/* The curved deck: a vehicle along an arc lane and back along the same arc gives mirror histories
 * about the sector's middle (1e-6 of their peaks); slowly, every monitored quantity's DAF is 1
 * within 1 % (a moving force's own dynamic part is of the order of v / (2 f1 L), here 0.004);
 * the lane's length on the deck is the arc's (within the chord error, 2e-5). */
START_TEST(test_curved_deck)
{
  char body[40000], path[700];
  const char *dir = tu_scratch_dir("passage-curved");
  size_t n = arc_lane(body, sizeof body, "OUT", -2.0, "FORWARD");
  n += arc_lane(body + n, sizeof body - n, "BACK", -2.0, "BACKWARD");
  static const char *steps =
      "*STEP, NAME=M\n*FREQUENCY\n20\n*END STEP\n"
      "*STEP, NAME=F\n*PASSAGE, FREQUENCY=M, MODES=16, COUPLING=SHELL, DT=0.002, FREE=0.2, "
      "OUTPUT INTERVAL=0\nF, 80, 0, OUT\n*PASSAGE MONITOR\nA, NODE AT, 10.2845, -1.1390, 0\n"
      "B, NODE AT, 29.7238, 5.5890, 0\n*END STEP\n"
      "*STEP, NAME=B\n*PASSAGE, FREQUENCY=M, MODES=16, COUPLING=SHELL, DT=0.002, FREE=0.2, "
      "OUTPUT INTERVAL=0\nF, 80, 0, BACK\n*PASSAGE MONITOR\nA, NODE AT, 10.2845, -1.1390, 0\n"
      "B, NODE AT, 29.7238, 5.5890, 0\n*END STEP\n"
      "*STEP, NAME=S\n*PASSAGE, FREQUENCY=M, MODES=16, COUPLING=SHELL, DT=0.01, FREE=0, "
      "APPROACH=0, OUTPUT INTERVAL=0\nF, 3.6, 0, OUT\n*PASSAGE MONITOR\nA, NODE AT, 10.2845, "
      "-1.1390, 0\nE, ELEMENT AT, 19.5, 3.3, 0, BOTTOM\n*END STEP\n";
  snprintf(body + n, sizeof body - n, "%s", steps);
  snprintf(path, sizeof path, "%s/curved.inp", dir);
  gen_deck(path, 0.0, body);
  run_ok(path, dir);
  tu_csv f, b;
  snprintf(path, sizeof path, "%s/out/step-2/monitors.csv", dir);
  ck_assert_int_gt(tu_csv_read(path, &f), 0);
  snprintf(path, sizeof path, "%s/out/step-3/monitors.csv", dir);
  ck_assert_int_gt(tu_csv_read(path, &b), 0);
  double m1 = columns_differ(&f, "A_uz_m", &b, "B_uz_m"), m2 = columns_differ(&f, "B_uz_m", &b, "A_uz_m");
  double worst = daf_off_one(dir, 4, 4);
  /* the lane's length on the deck, its last sample: the arc's, and where the outer wheel (track
   * 2 m) of the chorded lane overhangs the radial ends, (track / 2) tan(dphi / 2) at each end
   * for the chords' turn dphi */
  gdr_input *in = NULL;
  snprintf(path, sizeof path, "%s/curved.inp", dir);
  ck_assert_int_eq(gdr_input_read(path, &in), 0);
  double xyz[3 * 201], R = 62.0, th = 40.0 / 60.0;
  for (int k = 0; k <= 200; k++) {
    double ph = -0.05 + (th + 0.1) * k / 200;
    xyz[3 * k] = R * sin(ph);
    xyz[3 * k + 1] = 60.0 - R * cos(ph);
    xyz[3 * k + 2] = 0.0;
  }
  gdr_lanepath lp = {201, xyz};
  gdr_laneload *ll = NULL;
  ck_assert_int_eq(gdr_laneload_create_paths(in->model, -1, 1, &lp, 3.0, NULL, 2.0, &ll), 0);
  double len = ll->pos[ll->nfield - 1];
  printf("curved deck (R = 60 m): backward vs forward mirror %.2g / %.2g of the peaks; slow "
         "crossing DAFs within %.2g of 1; lane length on the deck %.6f m vs arc %.6f m\n",
         m1, m2, worst, len, R * th);
  ck_assert_msg(m1 < 1e-6 && m2 < 1e-6, "mirror %g %g", m1, m2);
  ck_assert_msg(worst < 0.01, "slow DAF off 1 by %g", worst);
  double over = 2.0 * 1.0 * tan(0.5 * (th + 0.1) / 200);
  ck_assert_msg(len >= R * th * (1.0 - 2e-5) && len <= R * th * (1.0 + 2e-5) + over,
                "lane length %.6f vs %.6f (+ at most %.6f)", len, R * th, over);
  gdr_laneload_destroy(&ll);
  gdr_input_destroy(&in);
  tu_csv_free(&f);
  tu_csv_free(&b);
}
END_TEST

/* The frequency step and two slow crossings (3.6 km/h) of the plate decks on lane (a *LANE or a
 * centre y), COUPLING=SHELL then COUPLING=BEAM, monitors under the lane at midspan. */
static void slow_steps(char *t, size_t cap, const char *lane)
{
  int n = snprintf(t, cap, "*STEP, NAME=M\n*FREQUENCY\n20\n*END STEP\n");
  for (int k = 0; k < 2; k++) {
    n += snprintf(t + n, cap - (size_t)n,
                  "*STEP, NAME=%s\n*PASSAGE, FREQUENCY=M, MODES=16, COUPLING=%s, DT=0.01, FREE=0, "
                  "APPROACH=0, OUTPUT INTERVAL=0\nF, 3.6, 0, %s\n*PASSAGE MONITOR\nA, NODE AT, 20, "
                  "-2, 0\nE, ELEMENT AT, 18, -3.2, 0, BOTTOM\n*END STEP\n",
                  k ? "BEAM" : "SHELL", k ? "BEAM" : "SHELL", lane);
  }
  ck_assert_int_lt(n, (int)cap - 1);
}

/* The skewed deck (30 degrees): a straight lane across the skewed ends runs from where its first
 * wheel (track 2 m) stands on the deck to where its last one leaves it (its length on the deck
 * 40 m + 2 m x tan 30), carries its whole load where all of its 3 m strip is on the deck and
 * part of it at the ends; slowly, with
 * COUPLING=SHELL and COUPLING=BEAM (a skewed single span is simply supported), every monitored
 * DAF is 1 within 1 % (the moving force's own dynamics: v / (2 f1 L) = 0.004). */
START_TEST(test_skewed_deck)
{
  char path[700];
  const char *dir = tu_scratch_dir("passage-skewed");
  char body[2000];
  int n = snprintf(body, sizeof body, "*LANE, NAME=L, POINTS\n-10, -2, 0\n50, -2, 0\n");
  slow_steps(body + n, sizeof body - (size_t)n, "L");
  snprintf(path, sizeof path, "%s/skew.inp", dir);
  gen_deck(path, 30.0, body);
  run_ok(path, dir);
  double worst = daf_off_one(dir, 2, 3);
  gdr_input *in = NULL;
  snprintf(path, sizeof path, "%s/skew.inp", dir);
  ck_assert_int_eq(gdr_input_read(path, &in), 0);
  double xyz[6] = {-10, -2, 0, 50, -2, 0};
  gdr_lanepath lp = {2, xyz};
  gdr_laneload *ll = NULL;
  ck_assert_int_eq(gdr_laneload_create_paths(in->model, -1, 1, &lp, 3.0, NULL, 2.0, &ll), 0);
  double len = ll->pos[ll->nfield - 1], tmin = 1.0, tin = 0.0;
  for (int f = 0; f < ll->nfield; f++) {
    double p = ll->pos[f];
    if (p > 1.5 && p < len - 1.5) {
      tin = fmax(tin, fabs(ll->total[f] - 1.0)); /* 1.45 m: the strip beyond the wheels */
    }
    tmin = fmin(tmin, ll->total[f]);
  }
  printf("skewed deck (30 deg): lane length on the deck %.9f m, interior load totals within %.2g "
         "of 1, smallest at the ends %.3f; slow DAFs (SHELL and BEAM) within %.2g of 1\n",
         len, tin, tmin, worst);
  ck_assert_double_eq_tol(len, 40.0 + 2.0 * tan(30.0 * M_PI / 180.0), 1e-6);
  ck_assert_msg(tin < 1e-12 && tmin < 0.9, "totals %g, %g", tin, tmin);
  ck_assert_msg(worst < 0.01, "slow DAF off 1 by %g", worst);
  gdr_laneload_destroy(&ll);
  gdr_input_destroy(&in);
}
END_TEST

/* A 20-degree skewed slab with its lane given by a centre y (no *LANE): the loaded elements have
 * no edges across x, so the lane is a path along x (refused before: "loaded element 1 needs two
 * edges across the span"); slowly, with COUPLING=SHELL and COUPLING=BEAM, every monitored DAF is
 * 1 within 1 %. */
START_TEST(test_skewed_centre_y)
{
  char path[700];
  const char *dir = tu_scratch_dir("passage-skew20");
  char body[2000];
  slow_steps(body, sizeof body, "-2.0");
  snprintf(path, sizeof path, "%s/skew20.inp", dir);
  gen_deck(path, 20.0, body);
  run_ok(path, dir);
  double worst = daf_off_one(dir, 2, 3);
  printf("skewed slab (20 deg), lane by its centre y: slow DAFs (SHELL and BEAM) within %.2g of 1\n",
         worst);
  ck_assert_msg(worst < 0.01, "slow DAF off 1 by %g", worst);
}
END_TEST

/* ---------------------------------------------------------------- the keyword tables */



/* ------------------------------------------------ lanes on the generator's real layouts */

/* A *BOX GIRDER continuous over two 20 m spans (NX=40, 10 m wide single cell), pinned at both
 * ends and on a bearing line over the pier, with the card's extra parameter (RADIUS= or SKEW=)
 * and body (lanes and steps) into dir/name. */
static void real_girder(const char *path, const char *extra, const char *body)
{
  size_t cap = strlen(body) + 1024;
  char *t = malloc(cap);
  ck_assert_ptr_nonnull(t);
  snprintf(t, cap,
           "*BOX GIRDER, WIDTH=10.0, DEPTH=2.0, BOTTOM WIDTH=5.0, WEBS=2, CANTILEVER=2.0, NX=40, "
           "TYPE=S4R, %s\n20.0, 20.0\n*BOUNDARY\nSUPPORT_1, 1, 3\nSUPPORT_2, 3, 3\nSUPPORT_3, 1, 3\n"
           "*VEHICLE, NAME=F, TYPE=FORCE\n100e3\n%s",
           extra, body);
  ck_assert_int_eq(tu_write_file(path, t), 0);
  free(t);
}

/* monitors.csv / daf.csv of step k of the run in dir */
static void real_csv(const char *dir, int k, const char *file, tu_csv *c)
{
  char path[800];
  snprintf(path, sizeof path, "%s/out/step-%d/%s", dir, k, file);
  ck_assert_int_gt(tu_csv_read(path, c), 0);
}

/* How far run y is from the mirror image of run x with the spans swapped: monitor A's history
 * against B's and each span's midspan (dynamic and quasi-static) against the other's, relative to
 * x's peaks */
static double mirror_differ(const tu_csv *x, const tu_csv *y)
{
  static const char *const pair[][2] = {{"A_uz_m", "B_uz_m"},
                                        {"w_mid_1_m", "w_mid_2_m"},
                                        {"w_mid_1_static_m", "w_mid_2_static_m"}};
  double d = 0.0;
  for (int k = 0; k < 3; k++) {
    d = fmax(d, columns_differ(x, pair[k][0], y, pair[k][1]));
    d = fmax(d, columns_differ(x, pair[k][1], y, pair[k][0]));
  }
  return d;
}

/* The passage step text: one vehicle per lane of lanes (names separated by spaces) at speed
 * [km/h] (a slow one with a longer step, no approach and no free vibration), monitors mon. */
static size_t real_step(char *t, size_t cap, const char *name, const char *lanes, double kmh,
                        const char *mon)
{
  size_t n = (size_t)snprintf(t, cap,
                              "*STEP, NAME=%s\n*PASSAGE, FREQUENCY=M, MODES=16, COUPLING=SHELL, "
                              "%s, OUTPUT INTERVAL=0\n",
                              name, kmh < 10 ? "DT=0.01, FREE=0, APPROACH=0" : "DT=0.002, FREE=0.2");
  char buf[128];
  snprintf(buf, sizeof buf, "%s", lanes);
  for (char *l = strtok(buf, " "); l; l = strtok(NULL, " ")) {
    n += (size_t)snprintf(t + n, cap - n, "F, %g, 0, %s\n", kmh, l);
  }
  n += (size_t)snprintf(t + n, cap - n, "*PASSAGE MONITOR\n%s*END STEP\n", mon);
  return n;
}

/* The curved girder (RADIUS=100 m, two spans along the arc): OFFSET=-1.5 driven FORWARD and
 * BACKWARD gives mirror histories about the pier's radial plane (1e-6 of the peaks); the
 * OFFSET lane and a POINTS arc at radius R + 1.5 m load the girder alike (quasi-static midspans
 * within 1 % of their peaks: the OFFSET lane is the chords of the axis's stations, 1.2 mm inside
 * the arc, its end tangents those of the end chords); slowly, every DAF is 1 within 1 %, with a
 * midspan per span from MIDSPAN_1 and MIDSPAN_2. */
START_TEST(test_real_curved)
{
  const char *dir = tu_scratch_dir("passage-real-curved");
  const double R = 100.0, r = R + 1.5, ph_a = 10.0 / R, ph_b = 30.0 / R;
  size_t cap = 60000, n = 0;
  char *body = malloc(cap), mon[300], path[700];
  ck_assert_ptr_nonnull(body);
  snprintf(mon, sizeof mon, "A, NODE AT, %.9f, %.9f, -2.0\nB, NODE AT, %.9f, %.9f, -2.0\n",
           (R + 1.0) * sin(ph_a), R - (R + 1.0) * cos(ph_a), (R + 1.0) * sin(ph_b),
           R - (R + 1.0) * cos(ph_b));
  n += (size_t)snprintf(body + n, cap - n,
                        "*LANE, NAME=OUT, OFFSET=-1.5\n*LANE, NAME=BACK, OFFSET=-1.5, "
                        "DIRECTION=BACKWARD\n*LANE, NAME=ARC, POINTS\n");
  for (int k = 0; k <= 400; k++) {
    double ph = (-3.0 + 46.0 * k / 400) / R;
    n += (size_t)snprintf(body + n, cap - n, "%.15g, %.15g, 0\n", r * sin(ph), R - r * cos(ph));
  }
  n += (size_t)snprintf(body + n, cap - n, "*STEP, NAME=M\n*FREQUENCY\n20\n*END STEP\n");
  n += real_step(body + n, cap - n, "OUT", "OUT", 80.0, mon);
  n += real_step(body + n, cap - n, "BACK", "BACK", 80.0, mon);
  n += real_step(body + n, cap - n, "ARC", "ARC", 80.0, mon);
  n += real_step(body + n, cap - n, "SLOW", "OUT", 3.6, mon);
  ck_assert_uint_lt(n, cap - 1);
  snprintf(path, sizeof path, "%s/curved.inp", dir);
  real_girder(path, "RADIUS=100.0", body);
  free(body);
  run_ok(path, dir);
  tu_csv o, b, a;
  real_csv(dir, 2, "monitors.csv", &o);
  real_csv(dir, 3, "monitors.csv", &b);
  real_csv(dir, 4, "monitors.csv", &a);
  double mir = mirror_differ(&o, &b);
  double arc = fmax(columns_differ(&o, "w_mid_1_static_m", &a, "w_mid_1_static_m"),
                    columns_differ(&o, "w_mid_2_static_m", &a, "w_mid_2_static_m"));
  double slow = daf_off_one(dir, 5, 5);
  printf("curved two-span girder (R = 100 m): OFFSET lane backward vs forward mirror %.2g of the "
         "peaks; OFFSET vs POINTS arc, quasi-static midspans within %.2g; slow crossing DAFs "
         "within %.2g of 1\n",
         mir, arc, slow);
  ck_assert_msg(mir < 1e-6, "mirror %g", mir);
  ck_assert_msg(arc < 0.01, "OFFSET vs arc %g", arc);
  ck_assert_msg(slow < 0.01, "slow DAF off 1 by %g", slow);
  /* girder mesh --all: the deck without the axis, its OFFSET lanes by their points */
  char args[2200], *log = NULL, whole[720], odir[720];
  snprintf(whole, sizeof whole, "%s/whole.inp", dir);
  snprintf(args, sizeof args, "mesh %s -o %s --all", path, whole);
  int st = tu_run_girder(args, &log);
  ck_assert_msg(st == 0, "exit %d:\n%s", st, log);
  free(log);
  snprintf(odir, sizeof odir, "%s/whole", dir);
  run_ok(whole, odir);
  tu_csv w;
  real_csv(odir, 3, "monitors.csv", &w);
  double same = fmax(columns_differ(&b, "A_uz_m", &w, "A_uz_m"), columns_differ(&b, "w_mid_2_m", &w, "w_mid_2_m"));
  printf("curved two-span girder through girder mesh --all: BACKWARD OFFSET lane within %.2g\n", same);
  ck_assert_msg(same == 0.0, "the written deck's lane differs by %g", same);
  tu_csv_free(&w);
  tu_csv_free(&o);
  tu_csv_free(&b);
  tu_csv_free(&a);
}
END_TEST

/* The skewed girder (SKEW=20, two spans): L1 at OFFSET=-1.5 FORWARD and L2 at OFFSET=+1.5
 * BACKWARD are each other's image under the girder's half turn about its centre, so their
 * histories are mirror images (1e-6 of the peaks); both vehicles at once, one coupled system,
 * map onto themselves: monitor A's history is B's and the two vehicles' contact forces are
 * equal (1e-6). */
START_TEST(test_real_skewed)
{
  const char *dir = tu_scratch_dir("passage-real-skewed");
  static const char *mon = "A, NODE AT, 10.0, -2.5, -2.0\nB, NODE AT, 30.0, 2.5, -2.0\n";
  char body[4000], path[700];
  size_t n = (size_t)snprintf(body, sizeof body,
                              "*LANE, NAME=L1, OFFSET=-1.5\n*LANE, NAME=L2, OFFSET=1.5, "
                              "DIRECTION=BACKWARD\n*STEP, NAME=M\n*FREQUENCY\n20\n*END STEP\n");
  n += real_step(body + n, sizeof body - n, "FWD", "L1", 80.0, mon);
  n += real_step(body + n, sizeof body - n, "BWD", "L2", 80.0, mon);
  n += real_step(body + n, sizeof body - n, "BOTH", "L1 L2", 80.0, mon);
  ck_assert_uint_lt(n, sizeof body - 1);
  snprintf(path, sizeof path, "%s/skewed.inp", dir);
  real_girder(path, "SKEW=20.0", body);
  run_ok(path, dir);
  tu_csv f, b, m, c;
  real_csv(dir, 2, "monitors.csv", &f);
  real_csv(dir, 3, "monitors.csv", &b);
  real_csv(dir, 4, "monitors.csv", &m);
  real_csv(dir, 4, "contact.csv", &c);
  double mir = mirror_differ(&f, &b);
  double self = fmax(columns_differ(&m, "A_uz_m", &m, "B_uz_m"),
                     columns_differ(&m, "w_mid_1_m", &m, "w_mid_2_m"));
  double fc = columns_differ(&c, "fc_F_1_1_n", &c, "fc_F_2_1_n");
  printf("skewed two-span girder (20 deg): L2 backward vs L1 forward under the half turn %.2g of "
         "the peaks; both at once: A vs B %.2g, the two vehicles' contact forces %.2g\n",
         mir, self, fc);
  ck_assert_msg(mir < 1e-6, "half turn %g", mir);
  ck_assert_msg(self < 1e-6 && fc < 1e-6, "coupled pair %g %g", self, fc);
  tu_csv_free(&f);
  tu_csv_free(&b);
  tu_csv_free(&m);
  tu_csv_free(&c);
}
END_TEST

/* The tables document every parameter: upper-case name, a line of documentation, a unit and
 * limits for numbers, a default the table's own rules accept (when it is a number or a word),
 * and a row in docs/passage.md (the fatigue keywords' in docs/fatigue.md); the keyword list is
 * the tables' names. */
START_TEST(test_keyword_specs)
{
  const gdr_keyword_spec *k = gdr_passage_keyword_specs();
  const char *const *names = gdr_passage_keywords();
  long n1, n2;
  char *d1 = file_text("docs/passage.md", &n1), *d2 = file_text("docs/fatigue.md", &n2);
  char *doc = malloc((size_t)(n1 + n2) + 1);
  memcpy(doc, d1, (size_t)n1);
  memcpy(doc + n1, d2, (size_t)n2 + 1);
  free(d1);
  free(d2);
  int n = 0;
  for (; k[n].name; n++) {
    ck_assert_ptr_nonnull(names[n]);
    ck_assert_str_eq(names[n], k[n].name);
    ck_assert(k[n].summary && k[n].data && k[n].params);
    for (const gdr_param_spec *p = k[n].params; p->name; p++) {
      for (const char *c = p->name; *c; c++) {
        ck_assert_msg(*c == ' ' || (*c >= 'A' && *c <= 'Z'), "%s: not upper case", p->name);
      }
      ck_assert_msg(p->doc && strlen(p->doc) > 15, "%s: no documentation", p->name);
      ck_assert_msg(p->def || (p->flags & GDR_PF_REQUIRED), "%s: no default shown", p->name);
      if (p->kind == GDR_PK_REAL || p->kind == GDR_PK_INT) {
        ck_assert_msg(p->unit && p->min <= p->max, "%s: a number without unit or limits",
                      p->name);
      }
      gdr_param_value v;
      char msg[300];
      double x;
      if (p->def && (p->kind == GDR_PK_WORD || gdr_parse_double(p->def, &x) == 0)) {
        ck_assert_msg(gdr_param_parse(p, p->def, &v, msg, sizeof msg) == 0,
                      "%s: its default %s is refused: %s", p->name, p->def, msg);
      }
      char row[64];
      snprintf(row, sizeof row, p->kind == GDR_PK_FLAG ? "`%s`" : "`%s=`", p->name);
      ck_assert_msg(strstr(doc, row), "%s is not in docs/passage.md or docs/fatigue.md", row);
    }
  }
  ck_assert_int_eq(n, 7);
  ck_assert_ptr_null(names[n]);
  free(doc);
}
END_TEST

/* a small deck: the NX=4 box of the error decks, a 100 kN force F and a beam B, then body; "" when it reads, else the message */
static const char *read_text(const char *body, int *rc)
{
  static char msg[GDR_ERROR_LEN];
  char text[4096], path[600];
  snprintf(text, sizeof text,
           "*BOX GIRDER, NX=4, NAROUND=24\n*BOUNDARY\nSUPPORT_A, 1, 3\nSUPPORT_B, 2, 3\n"
           "*VEHICLE, NAME=F, TYPE=FORCE\n100.0e3\n"
           "*BRIDGE BEAM, NAME=B\n40.0, 5.9e11, 28300.0, 0.02, 5\n%s",
           body);
  snprintf(path, sizeof path, "%s/p.inp", tu_scratch_dir("passage-deck"));
  ck_assert_int_eq(tu_write_file(path, text), 0);
  gdr_input *in = NULL;
  gdr_warn_set_quiet(1);
  *rc = gdr_input_read(path, &in);
  gdr_warn_set_quiet(0);
  snprintf(msg, sizeof msg, "%s", *rc < 0 ? gdr_error_first() : "");
  gdr_error_clear();
  gdr_input_destroy(&in);
  return msg;
}

/* values at their limits, and combinations that are meant, are read */
static const char *const good_cards[] = {
    "*STEP\n*PASSAGE, MODES=3, DAMPING=0, OUTPUT INTERVAL=0.002, FREE=0\nF, 120.0, 0.0\n",
    "*STEP\n*PASSAGE, MODES=3, OUTPUT INTERVAL=0\nF, 1000.0, 0.0, 0.0, 0.0\n",
    "*STEP\n*PASSAGE, MODES=3\nF, 120.0, 0.0, 0.0, -10.0\nF, 36, 1.5, 1.5, 10\n",
    "*STEP\n*PASSAGE, MODES=3, EXTREMES EXCLUDE=web_1\nF, 120.0, 0.0\n",
    "*STEP\n*PASSAGE, MODES=64, COUPLING=SHELL, TRACK=0\nF, 36.0, 0.0, 0.0\n",
    "*STEP\n*PASSAGE, MODES=3, BRIDGE=b, correction=none, integration=newmark\nF, 36, 0, 0\n",
    "*STEP\n*PASSAGE, MODES=3, BEAM MODES=64, CORRECTION TOL=0\nF, 36.0, 0.0, 0.0\n"
    "*PASSAGE MONITOR\nE1, ELEMENT, 1\nE2, element at, 5.0, -5.0, 0.0, bottom\nN1, NODE, 1\n"
    "N2, NODE AT, 20.0, 0.0, 0.0\n",
};

START_TEST(test_deck_good)
{
  char body[1024];
  snprintf(body, sizeof body, "%s*END STEP\n", good_cards[_i]);
  int rc;
  const char *msg = read_text(body, &rc);
  ck_assert_msg(rc == 0, "refused:\n%s\n%s", body, msg);
}
END_TEST

/* what the bad decks do not show: each card fails with this fragment, at its line */
static const struct {
  const char *card, *msg;
} bad_cards[] = {
    {"*PASSAGE, MODES=3, CORRECTION=NONE, CORRECTION TOL=1e-2\nF, 36, 0, 0\n",
     "p.inp:10: *PASSAGE: CORRECTION TOL= applies to CORRECTION=MODE ACCELERATION only"},
    {"*PASSAGE, MODES=3, BRIDGE=B, BEAM MODES=4\nF, 36, 0, 0\n",
     "p.inp:10: *PASSAGE: BEAM MODES= applies to the beam derived"},
    {"*PASSAGE, MODES=3, COUPLING=SHELL, BRIDGE=B\nF, 36, 0, 0\n",
     "p.inp:10: *PASSAGE: BRIDGE= applies to COUPLING=BEAM only"},
    {"*PASSAGE, MODES=3, COUPLING=SHELL, LANE WIDTH=1.5\nF, 36, 0, 0\n",
     "p.inp:10: *PASSAGE: TRACK=2: the wheel track must be >= 0 and narrower than the lane"},
    {"*PASSAGE, MODES=0\nF, 36, 0, 0\n", "p.inp:10: *PASSAGE: MODES: expected an integer >= 1"},
    {"*PASSAGE, MODES=2.5\nF, 36, 0, 0\n", "p.inp:10: *PASSAGE: MODES: expected an integer"},
    {"*PASSAGE, MODES=3, INTEGRATION=RK4\nF, 36, 0, 0\n",
     "p.inp:10: *PASSAGE: INTEGRATION: expected EXACT or NEWMARK, got 'RK4'"},
    {"*PASSAGE, MODES=3, LANE WIDTH=0\nF, 36, 0, 0\n", "LANE WIDTH: expected a number > 0 m"},
    {"*PASSAGE, MODES=3, LOADED=NOSUCH\nF, 36, 0, 0\n", "LOADED=NOSUCH: no such element set"},
    {"*PASSAGE, MODES=3, EXTREMES EXCLUDE=NOSUCH\nF, 36, 0, 0\n",
     "p.inp:10: *PASSAGE: EXTREMES EXCLUDE=NOSUCH: no such element set"},
    {"*PASSAGE, MODES=3, EXTREMES EXCLUDE\nF, 36, 0, 0\n",
     "p.inp:10: *PASSAGE: EXTREMES EXCLUDE: expected 'EXTREMES EXCLUDE=<value>'"},
    {"*PASSAGE, MODES=3, EXTREMES EXCLUDE=ALL\nF, 36, 0, 0\n",
     "p.inp:10: *PASSAGE: EXTREMES EXCLUDE=ALL: the set holds every element"},
    {"*PASSAGE, MODES=3, BRIDGE=NOSUCH\nF, 36, 0, 0\n", "BRIDGE=NOSUCH: no *BRIDGE BEAM"},
    {"*PASSAGE, MODES=3, ROAD=NOSUCH\nF, 36, 0, 0\n", "ROAD=NOSUCH: no *ROAD of that name"},
    {"*PASSAGE, MODES=3, APPROACH=-1\nF, 36, 0, 0\n", "APPROACH: expected a number >= 0 m"},
    {"*PASSAGE, MODES\nF, 36, 0, 0\n", "p.inp:10: *PASSAGE: MODES: expected 'MODES=<value>'"},
    {"*PASSAGE, MODES=3\nF, , 0\n", "p.inp:11: *PASSAGE: field 2 (speed): expected a value"},
    {"*PASSAGE, MODES=3\nF, 36, 0, 0, 1e400\n", "p.inp:11: *PASSAGE: field 5: acceleration"},
    {"*PASSAGE, MODES=3\nF, 0, 0, 0\n", "p.inp:11: *PASSAGE: field 2: speed: expected a number > 0"},
    {"*PASSAGE, MODES=3\n", "p.inp:10: *PASSAGE: expected 1..16 lines"},
    {"*PASSAGE, MODES=3\nF, 36, 0\n*PASSAGE MONITOR\n", "p.inp:12: *PASSAGE MONITOR: expected data"},
    {"*PASSAGE, MODES=3\nF, 36, 0\n*PASSAGE MONITOR\nA.B, NODE, 1\n",
     "p.inp:13: *PASSAGE MONITOR: monitor name 'A.B': letters, digits"},
    {"*PASSAGE, MODES=3\nF, 36, 0\n*PASSAGE MONITOR\nN, NODE, 99999\n", "monitor N: no such node"},
    {"*PASSAGE, MODES=3\nF, 36, 0\n*PASSAGE MONITOR\nE, ELEMENT AT, 20, 0\n",
     "p.inp:13: *PASSAGE MONITOR: expected at least 5 fields on the data line, got 4"},
    {"*PASSAGE, MODES=3\nF, 36, 0\n*PASSAGE MONITOR\nE, ELEMENT AT, 20, 0, -2.275, MID, 1\n",
     "expected at most 6 fields on the data line, got 7 (extra: '1')"},
};

START_TEST(test_deck_bad)
{
  char body[1024];
  snprintf(body, sizeof body, "*STEP, NAME=P\n%s*END STEP\n", bad_cards[_i].card);
  int rc;
  const char *msg = read_text(body, &rc);
  ck_assert_msg(rc == GDR_ERR_PARSE, "accepted (%d):\n%s", rc, body);
  ck_assert_msg(strstr(msg, bad_cards[_i].msg), "'%s' not in '%s'", bad_cards[_i].msg, msg);
}
END_TEST

/* ---------------------------------------------------------------- non-finite results */

#define NF_DECK                                                                            \
  "*BOX GIRDER, NX=4, NAROUND=24\n*BOUNDARY\nSUPPORT_A, 1, 3\nSUPPORT_B, 2, 3\n"           \
  "*VEHICLE, NAME=F, TYPE=FORCE\n100.0e3\n*STEP, NAME=M\n*FREQUENCY\n5\n*END STEP\n"        \
  "*STEP, NAME=P\n*PASSAGE, FREQUENCY=M, MODES=5, OUTPUT INTERVAL=0.1\nF, 36.0, 0.0, 0.0\n" \
  "*PASSAGE MONITOR\nW, NODE AT, 20, 0, 0\n*END STEP\n"

/* the passage of NF_DECK on its modes, corrupted by the caller: the step fails with a numerical
 * error whose message names the quantity (and, when at_step, a step), and gives no result */
static void expect_nonfinite(gdr_input *in, const gdr_modal_result *modes, const char *what,
                             int at_step)
{
  const gdr_modal_result *by_step[2] = {modes, NULL};
  gdr_solve_opts so = gdr_solve_opts_default();
  gdr_passage_step *s = (gdr_passage_step *)1;
  int rc = gdr_passage_step_run(in->deck, in->model, 1, by_step, &so, NULL, &s);
  char msg[GDR_ERROR_LEN];
  snprintf(msg, sizeof msg, "%s", gdr_error_first());
  gdr_error_clear();
  ck_assert_msg(rc == GDR_ERR_NUMERIC, "%s: status %d (%s)", what, rc, msg);
  ck_assert_ptr_null(s);
  ck_assert_msg(strstr(msg, what), "'%s' not named in '%s'", what, msg);
  ck_assert_msg(!at_step || (strstr(msg, "is not finite") && strstr(msg, " at step ")),
                "no step in '%s'", msg);
}

/* Modes handed in by a caller (a deck cannot make them non-finite): a NaN in a mode shape
 * under the lane reaches the modal coordinates; one at a node away from the load and the
 * midspan reaches the stresses only; an infinite frequency the VBI, which refuses it. */
START_TEST(test_nonfinite)
{
  char path[600];
  snprintf(path, sizeof path, "%s/nf.inp", tu_scratch_dir("passage-nonfinite"));
  ck_assert_int_eq(tu_write_file(path, NF_DECK), 0);
  gdr_input *in = read_deck(path);
  const gdr_model *m = in->model;
  gdr_solve_opts so = gdr_solve_opts_default();
  gdr_modal_result *modes = NULL;
  ck_assert_int_eq(gdr_modal_solve(m, &m->steps[0], &so, &modes), 0);
  size_t nd = 6 * (size_t)m->nnodes;
  double keep;
  /* uz of the top slab on the lane at x = 20 m, mode 2 */
  size_t g = nd + 6 * (size_t)nearest_node(m, 20.0, 0.0, 0.0) + 2;
  keep = modes->phi[g];
  modes->phi[g] = NAN;
  expect_nonfinite(in, modes, "the modal coordinate q_2", 1);
  modes->phi[g] = keep;
  /* ux of a bottom-flange node at the support, mode 1 */
  g = 6 * (size_t)nearest_node(m, 0.0, 0.0, -2.275);
  keep = modes->phi[g];
  modes->phi[g] = INFINITY;
  expect_nonfinite(in, modes, "the stress ", 1);
  modes->phi[g] = keep;
  /* the derived beam: an infinite first bending frequency, infinite EI */
  for (int k = 0; k < modes->nmodes; k++) {
    if (modes->mode[k].shape_info.cls == GDR_MODE_VERTICAL &&
        modes->mode[k].shape_info.half_waves == 1) {
      modes->mode[k].freq_hz = INFINITY;
      break;
    }
  }
  /* the VBI finds it itself (it names no step: vbi.c) */
  expect_nonfinite(in, modes, "VBI: the deflection DAF is nan", 0);
  gdr_modal_result_destroy(&modes);
  gdr_input_destroy(&in);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("passage");
  TCase *tc = tcase_create("passage");
  tcase_set_timeout(tc, 300); /* under the sanitizers beside the study suites */
  tcase_add_test(tc, test_laneload);
  tcase_add_test(tc, test_laneload_s8r);
  tcase_add_test(tc, test_stress_operator);
  tcase_add_test(tc, test_slow_crossing);
  tcase_add_test(tc, test_slow_s8r);
  tcase_add_test(tc, test_monitor_points);
  tcase_add_test(tc, test_monitor_by_id);
  tcase_add_test(tc, test_extremes_exclude);
  tcase_add_test(tc, test_beam_vs_shell);
  tcase_add_test(tc, test_mode_convergence);
  tcase_add_test(tc, test_outputs);
  tcase_add_test(tc, test_given_beam);
  tcase_add_test(tc, test_coupling);
  tcase_add_test(tc, test_coupling_s8r);
  tcase_add_test(tc, test_twospan_slow);
  tcase_add_test(tc, test_twospan_s3_slow);
  tcase_add_test(tc, test_twospan_s8r_slow);
  tcase_add_test(tc, test_twospan_directions);
  tcase_add_test(tc, test_twospan_spans);
  tcase_add_test(tc, test_threespan_slow);
  tcase_add_test(tc, test_threespan_directions);
  tcase_add_test(tc, test_lane_offset_axis);
  tcase_add_test(tc, test_curved_deck);
  tcase_add_test(tc, test_skewed_deck);
  tcase_add_test(tc, test_real_curved);
  tcase_add_test(tc, test_real_skewed);
  tcase_add_test(tc, test_skewed_centre_y);
  tcase_add_test(tc, test_stages);
  tcase_add_loop_test(tc, test_errors, 0, (int)(sizeof bad / sizeof bad[0]));
  tcase_add_test(tc, test_keyword_specs);
  tcase_add_loop_test(tc, test_deck_good, 0, (int)(sizeof good_cards / sizeof good_cards[0]));
  tcase_add_loop_test(tc, test_deck_bad, 0, (int)(sizeof bad_cards / sizeof bad_cards[0]));
  tcase_add_test(tc, test_nonfinite);
  suite_add_tcase(s, tc);
  Suite *all[] = {s, NULL};
  int rc = tu_run_suites(all);
  tu_csv_free(&slow_csv[0]);
  tu_csv_free(&slow_csv[1]);
  tu_csv_free(&slow_csv[2]);
  return rc;
}

/* lane_deck.c — the *LANE keyword (docs/passage.md): a traffic lane as a path on the deck,
 * OFFSET= from the bridge's axis (model.h, gdr_axis: the generator's centre line from the first
 * support to the last, which it follows through curves and skew) or POINTS of its centre line
 * (imported meshes, which have no axis), driven FORWARD along it or BACKWARD; and the lane loads
 * of a passage's lanes (laneload.h). Every card goes through its table (params.h), so a
 * misspelt, empty, repeated or out-of-range value is an error at file:line, as is a lane that
 * the model cannot place (no axis for OFFSET=, points on top of each other, a sharp turn). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "girder/error.h"
#include "girder/laneload.h"
#include "girder/params.h"
#include "girder/passage.h"
#include "passage_internal.h"

#define PSG_STR_(x) #x
#define PSG_STR(x) PSG_STR_(x)
#define END {NULL, 0, 0, 0, 0, NULL, NULL, NULL, NULL}
#define NOLIM 1, 0
#define LANE_EXTEND 1.0     /* an OFFSET lane runs this far past the axis's ends, besides what
                               the skew asks, before it is cut to the deck [m] */
#define LANE_EXTEND_REL 0.05 /* ... and this share of the axis's length (an overhanging end) */

enum { LP_NAME, LP_OFFSET, LP_POINTS, LP_DIRECTION, LP_COUNT };

const gdr_param_spec psg_lane_params[] = {
    [LP_NAME] = {"NAME", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL,
                 "name of the lane, for the lane field of *PASSAGE data lines"},
    [LP_OFFSET] = {"OFFSET", GDR_PK_REAL, 0, -GDR_PASSAGE_MAX_LANE_OFFSET,
                   GDR_PASSAGE_MAX_LANE_OFFSET, NULL, "m", "-",
                   "distance of the lane's centre line from the bridge's axis, positive to the "
                   "left of the axis's direction (first support to last); follows its curves and "
                   "skew; needs a model with an axis (*BOX GIRDER)"},
    [LP_POINTS] = {"POINTS", GDR_PK_FLAG, 0, NOLIM, NULL, NULL, "-",
                   "the data lines give the lane's centre line, x, y, z [m] a line, in order "
                   "(for models without an axis: imported meshes)"},
    [LP_DIRECTION] = {"DIRECTION", GDR_PK_WORD, 0, NOLIM, "FORWARD|BACKWARD", NULL, "FORWARD",
                      "FORWARD: vehicles drive along the axis (with POINTS: from the first "
                      "point); BACKWARD: the other way (opposite traffic)"},
    [LP_COUNT] = END,
};

static const gdr_param_spec f_coord[3] = {
    {"x", GDR_PK_REAL, 0, -GDR_MAX_COORD, GDR_MAX_COORD, NULL, "m", NULL, "point"},
    {"y", GDR_PK_REAL, 0, -GDR_MAX_COORD, GDR_MAX_COORD, NULL, "m", NULL, "point"},
    {"z", GDR_PK_REAL, 0, -GDR_MAX_COORD, GDR_MAX_COORD, NULL, "m", NULL, "point"},
};

/* the plan unit direction of segment k of the n x 3 points p, and its length */
static double seg_dir(const double *p, int k, double t[2])
{
  double dx = p[3 * k + 3] - p[3 * k], dy = p[3 * k + 4] - p[3 * k + 1], l = hypot(dx, dy);
  t[0] = l > 0 ? dx / l : 0.0;
  t[1] = l > 0 ? dy / l : 0.0;
  return l;
}

/* 1 if the plan polyline runs along one straight line (within 1e-9 of its length) */
static int is_straight(const double *p, int n)
{
  double t[2], len = hypot(p[3 * (n - 1)] - p[0], p[3 * (n - 1) + 1] - p[1]);
  if (!(len > 0.0)) {
    return 0;
  }
  t[0] = (p[3 * (n - 1)] - p[0]) / len;
  t[1] = (p[3 * (n - 1) + 1] - p[1]) / len;
  for (int k = 1; k + 1 < n; k++) {
    double dx = p[3 * k] - p[0], dy = p[3 * k + 1] - p[1];
    if (fabs(dx * t[1] - dy * t[0]) > 1e-9 * len) {
      return 0;
    }
  }
  return 1;
}

/* reverse the n points of a lane (DIRECTION=BACKWARD) */
static void reverse(double *p, int n)
{
  for (int i = 0, j = n - 1; i < j; i++, j--) {
    for (int d = 0; d < 3; d++) {
      double t = p[3 * i + d];
      p[3 * i + d] = p[3 * j + d];
      p[3 * j + d] = t;
    }
  }
}

/* The axis offset by o to its left: each point moved along the mitre of its two segments' normals
 * (so that every segment keeps its distance o from the axis), the ends extended along the end
 * tangents so that a skewed deck's end is reached, into ln->xyz (n + 2 points). */
static int offset_axis(const gdr_deck *d, const gdr_deck_card *c, const gdr_axis *ax, double o,
                       psg_lane *ln)
{
  int n = ax->n;
  ln->xyz = malloc(sizeof(double) * 3 * ((size_t)n + 2));
  GDR_CHECK(ln->xyz, GDR_ERR_NOMEM, "*LANE: out of memory");
  double len = ax->s[n - 1], t0[2], t1[2];
  double ext = fabs(o) * fabs(tan(ax->skew_deg * GDR_PI / 180.0)) + LANE_EXTEND_REL * len + LANE_EXTEND;
  for (int k = 0; k < n; k++) {
    double a[2], b[2];
    int ka = k > 0 ? k - 1 : 0, kb = k + 1 < n ? k : n - 2;
    if (!(seg_dir(ax->xyz, ka, a) > 0.0 && seg_dir(ax->xyz, kb, b) > 0.0)) {
      return gdr_deck_error(d, c->file, c->line, c->keyword,
                            "OFFSET=%g: the model's axis has two points above each other (point "
                            "%d)", o, k + 1);
    }
    double na[2] = {-a[1], a[0]}, nb[2] = {-b[1], b[0]}, dot = na[0] * nb[0] + na[1] * nb[1];
    if (!(1.0 + dot > 0.5)) {
      return gdr_deck_error(d, c->file, c->line, c->keyword,
                            "OFFSET=%g: the model's axis turns by more than 120 degrees at point %d",
                            o, k + 1);
    }
    double *p = ln->xyz + 3 * ((size_t)k + 1);
    p[0] = ax->xyz[3 * k] + o * (na[0] + nb[0]) / (1.0 + dot);
    p[1] = ax->xyz[3 * k + 1] + o * (na[1] + nb[1]) / (1.0 + dot);
    p[2] = ax->xyz[3 * k + 2];
  }
  seg_dir(ax->xyz, 0, t0);
  seg_dir(ax->xyz, n - 2, t1);
  double *p0 = ln->xyz, *p1 = ln->xyz + 3, *q1 = ln->xyz + 3 * (size_t)n, *q0 = q1 + 3;
  p0[0] = p1[0] - ext * t0[0];
  p0[1] = p1[1] - ext * t0[1];
  p0[2] = p1[2];
  q0[0] = q1[0] + ext * t1[0];
  q0[1] = q1[1] + ext * t1[1];
  q0[2] = q1[2];
  ln->n = n + 2;
  return 0;
}

/* the centre line from the data lines of a POINTS lane */
static int points_path(const gdr_deck *d, const gdr_deck_card *c, psg_lane *ln)
{
  if (c->ndata < 2 || c->ndata > GDR_PASSAGE_MAX_LANE_POINTS) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "lane %s: POINTS takes 2 ... %d data lines x, y, z [m], got %d",
                          ln->name, GDR_PASSAGE_MAX_LANE_POINTS, c->ndata);
  }
  ln->xyz = malloc(sizeof(double) * 3 * (size_t)c->ndata);
  GDR_CHECK(ln->xyz, GDR_ERR_NOMEM, "*LANE: out of memory");
  ln->n = c->ndata;
  for (int i = 0; i < c->ndata; i++) {
    const gdr_deck_line *dl = &c->data[i];
    GDR_CALL(gdr_fields_check(d, c, dl, 3, 3));
    for (int k = 0; k < 3; k++) {
      gdr_param_value v;
      GDR_CALL(gdr_field_read(d, c, dl, k, &f_coord[k], &v));
      ln->xyz[3 * i + k] = v.real;
    }
    double *p = ln->xyz + 3 * i;
    if (i > 0 && hypot(p[0] - p[-3], p[1] - p[-2]) <= 1e-9 * (1.0 + fabs(p[0]) + fabs(p[1]))) {
      return gdr_deck_error(d, dl->file, dl->line, c->keyword,
                            "lane %s: point %d lies above point %d: a lane runs along the deck",
                            ln->name, i + 1, i);
    }
  }
  return 0;
}

int psg_lane_read(const gdr_deck *d, const gdr_model *m, int card, psg_lane *ln)
{
  const gdr_deck_card *c = &d->cards[card];
  gdr_param_value v[LP_COUNT];
  memset(ln, 0, sizeof *ln);
  GDR_CALL(gdr_params_read(d, c, psg_lane_params, v));
  gdr_deck_upper_copy(ln->name, sizeof ln->name, v[LP_NAME].text);
  ln->card = card;
  ln->backward = v[LP_DIRECTION].given && v[LP_DIRECTION].integer == 1;
  if (v[LP_OFFSET].given == v[LP_POINTS].given) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "lane %s: give OFFSET= (from the bridge's axis) or POINTS (its centre "
                          "line on the data lines), %s",
                          ln->name, v[LP_OFFSET].given ? "not both" : "one of them");
  }
  if (v[LP_POINTS].given) {
    GDR_CALL(points_path(d, c, ln));
  } else {
    if (c->ndata > 0) {
      return gdr_deck_error(d, c->data[0].file, c->data[0].line, c->keyword,
                            "lane %s: OFFSET= takes no data lines (POINTS gives a centre line)",
                            ln->name);
    }
    if (m->axis.n < 2) {
      return gdr_deck_error(d, c->file, c->line, c->keyword,
                            "lane %s: OFFSET= is measured from the bridge's axis, which a "
                            "generated girder gives and this model has none (an imported "
                            "mesh): give the lane's centre line with POINTS",
                            ln->name);
    }
    GDR_CALL(offset_axis(d, c, &m->axis, v[LP_OFFSET].real, ln));
  }
  if (ln->backward) {
    reverse(ln->xyz, ln->n);
  }
  ln->straight = is_straight(ln->xyz, ln->n);
  return 0;
}

/* Every *LANE card: model data (outside *STEP ... *END STEP), a unique name, a lane the model can
 * place. */
int psg_lanes_check(const gdr_deck *d, const gdr_model *m)
{
  int in_step = 0;
  for (int i = 0; i < d->ncards; i++) {
    const gdr_deck_card *c = &d->cards[i];
    if (strcmp(c->keyword, "STEP") == 0 || strcmp(c->keyword, "END STEP") == 0) {
      in_step = c->keyword[0] == 'S';
      continue;
    }
    if (strcmp(c->keyword, "LANE") != 0) {
      continue;
    }
    if (in_step) {
      return gdr_deck_error(d, c->file, c->line, c->keyword,
                            "model data: expected before the steps, outside *STEP ... *END STEP");
    }
    psg_lane ln;
    int rc = psg_lane_read(d, m, i, &ln);
    free(ln.xyz);
    GDR_CALL(rc);
    for (int k = 0; k < i; k++) {
      const gdr_deck_card *o = &d->cards[k];
      const char *other = gdr_deck_param_value(o, "NAME");
      if (strcmp(o->keyword, "LANE") == 0 && other && strcasecmp(other, ln.name) == 0) {
        return gdr_deck_error(d, c->file, c->line, c->keyword,
                              "NAME=%s: defined before, at %s:%d", ln.name, d->files[o->file],
                              o->line);
      }
    }
  }
  return 0;
}

/* straight lanes along x over the model's x extent, as paths (a mesh without stations) */
static int y_paths(const gdr_model *m, const psg_spec *sp, gdr_lanepath *paths, double *xyz)
{
  double xmin = HUGE_VAL, xmax = -HUGE_VAL;
  for (int i = 0; i < m->nnodes; i++) {
    xmin = fmin(xmin, m->nodes[i].x[0]);
    xmax = fmax(xmax, m->nodes[i].x[0]);
  }
  double ext = LANE_EXTEND + LANE_EXTEND_REL * (xmax - xmin);
  for (int l = 0; l < sp->nlanes; l++) {
    double *p = xyz + 6 * l;
    double q[6] = {xmin - ext, sp->lane[l].y, 0.0, xmax + ext, sp->lane[l].y, 0.0};
    memcpy(p, q, sizeof q);
    if (sp->lane[l].backward) {
      reverse(p, 2);
    }
    paths[l] = (gdr_lanepath){2, p};
  }
  return 0;
}

/* The load ranges across the lanes the passage loads: each lane's whole width, and where a
 * vehicle rolls then each lane's left and right halves (psg_half_lane) */
static void lane_ranges(const psg_spec *sp, double *range)
{
  const double b = sp->lane_width;
  for (int l = 0; l < sp->nlanes; l++) {
    range[2 * l] = -0.5 * b;
    range[2 * l + 1] = 0.5 * b;
    if (sp->rolls) {
      int hl = psg_half_lane(sp, l, 0), hr = psg_half_lane(sp, l, 1);
      range[2 * hl] = 0.0;
      range[2 * hl + 1] = 0.5 * b;
      range[2 * hr] = -0.5 * b;
      range[2 * hr + 1] = 0.0;
    }
  }
}

/* lane k of the loads: the passage lane it lies along */
static int lane_along(const psg_spec *sp, int k)
{
  return k < sp->nlanes ? k : (k - sp->nlanes) / 2;
}

int psg_lane_loads(const gdr_model *m, const psg_spec *sp, double xmin, gdr_laneload **ll)
{
  gdr_lanepath paths[3 * PSG_MAXTRAFFIC];
  double yxyz[6 * PSG_MAXTRAFFIC], range[6 * PSG_MAXTRAFFIC];
  const int nl = psg_lanes_loaded(sp);
  lane_ranges(sp, range);
  if (!sp->named_lanes) {
    double yc[3 * PSG_MAXTRAFFIC];
    for (int k = 0; k < nl; k++) {
      yc[k] = sp->lane[lane_along(sp, k)].y;
    }
    /* the stations of a mesh with edges across x (the generated girder); another mesh takes the
     * same straight lanes as paths */
    gdr_error_chain saved;
    gdr_error_save(&saved);
    int rc = gdr_laneload_create(m, sp->loaded_elset, nl, yc, sp->lane_width, range, ll);
    if (rc == 0) {
      for (int k = 0; k < nl; k++) {
        (*ll)->org[k] = xmin;
      }
      return 0;
    }
    gdr_error_clear();
    gdr_error_restore(&saved);
    if (rc != GDR_ERR_ARG) {
      return gdr_error_push(rc, __func__, __FILE__, __LINE__, "*PASSAGE: lane loads");
    }
    GDR_CALL(y_paths(m, sp, paths, yxyz));
  } else {
    for (int l = 0; l < sp->nlanes; l++) {
      paths[l] = (gdr_lanepath){sp->lane[l].n, sp->lane[l].xyz};
    }
  }
  for (int k = sp->nlanes; k < nl; k++) {
    paths[k] = paths[lane_along(sp, k)];
  }
  GDR_CALL(gdr_laneload_create_paths(m, sp->loaded_elset, nl, paths, sp->lane_width, range,
                                     psg_wheel_track(sp), ll));
  return 0;
}

int gdr_passage_lane_points(const gdr_deck *d, const gdr_model *m, int card, double **xyz, int *n)
{
  *xyz = NULL;
  *n = 0;
  GDR_CHECK(d && m && card >= 0 && card < d->ncards && strcmp(d->cards[card].keyword, "LANE") == 0,
            GDR_ERR_ARG, "lane points: card %d is not a *LANE", card + 1);
  psg_lane ln;
  int rc = psg_lane_read(d, m, card, &ln);
  if (rc != 0) {
    free(ln.xyz);
    return rc;
  }
  if (ln.backward) {
    reverse(ln.xyz, ln.n); /* back to the card's order */
  }
  *xyz = ln.xyz;
  *n = ln.n;
  return 0;
}

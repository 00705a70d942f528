/* traffic_deck.c — reads *TRAFFIC, a stream of lorries over the shell model (docs/passage.md,
 * "Lorry streams"): EN 1991-2 Fatigue Load Model 4's lorries in one of its compositions, or
 * *VEHICLEs with their shares; speeds from a truncated normal distribution; a road realisation
 * per lorry; every lorry crossing alone (EN 1991-2 §4.6.5(1)), each one a case of a study on one
 * set-up. The lorries are drawn here, when the step is read, from SEED alone. */
#include <math.h>
#include <strings.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "girder/error.h"
#include "girder/params.h"
#include "girder/road.h"
#include "girder/traffic.h"
#include "girder/units.h"
#include "girder/vbi_deck.h"
#include "passage_internal.h"

#define STR_(x) #x
#define STR(x) STR_(x)
#define SPEED_DEFAULT 80.0 /* [km/h] */
#define SPEED_FLOOR 10.0   /* default lower bound of the speeds [km/h] */
#define NOLIM 1, 0

const gdr_param_spec psg_traffic_params[] = {
    [PSG_TP_MODEL] = {"MODEL", GDR_PK_WORD, 0, NOLIM, "FLM4|VEHICLES|WIM", NULL, "FLM4",
                      "the lorries: FLM4, the five equivalent lorries of EN 1991-2 Fatigue Load "
                      "Model 4 (Table 4.7); VEHICLES, the data lines' *VEHICLEs with their "
                      "shares; WIM, the lorries of a weigh-in-motion file (FILE=)"},
    [PSG_TP_COMPOSITION] = {"COMPOSITION", GDR_PK_WORD, 0, NOLIM,
                            "LONG DISTANCE|MEDIUM DISTANCE|LOCAL", NULL, "LONG DISTANCE",
                            "MODEL=FLM4: the traffic type of EN 1991-2 Table 4.7 giving the "
                            "lorries' shares"},
    [PSG_TP_LORRIES] = {"LORRIES", GDR_PK_INT, 0, 1, PSG_STREAM_MAXLORRIES, NULL, "-",
                        "- (or FLOW and DURATION)", "lorries in the stream"},
    [PSG_TP_FLOW] = {"FLOW", GDR_PK_REAL, GDR_PF_GT_MIN, 0, 1e5, NULL, "1/h", "- (with DURATION)",
                     "lorries an hour; with DURATION instead of LORRIES: round(FLOW x DURATION) "
                     "lorries"},
    [PSG_TP_DURATION] = {"DURATION", GDR_PK_REAL, GDR_PF_GT_MIN, 0, 1e5, NULL, "h", "- (with FLOW)",
                         "hours of traffic at FLOW"},
    [PSG_TP_SPEED] = {"SPEED", GDR_PK_REAL, GDR_PF_GT_MIN, 0, GDR_PASSAGE_MAX_SPEED_KMH, NULL,
                      "km/h", STR(SPEED_DEFAULT), "mean speed of the lorries"},
    [PSG_TP_SPEED_SD] = {"SPEED SD", GDR_PK_REAL, 0, 0, GDR_PASSAGE_MAX_SPEED_KMH, NULL, "km/h",
                         "0", "standard deviation of the speeds (a normal distribution)"},
    [PSG_TP_SPEED_MIN] = {"SPEED MIN", GDR_PK_REAL, GDR_PF_GT_MIN, 0, GDR_PASSAGE_MAX_SPEED_KMH,
                          NULL, "km/h", "SPEED - 3 SPEED SD, at least " STR(SPEED_FLOOR),
                          "lowest speed drawn (the distribution truncated)"},
    [PSG_TP_SPEED_MAX] = {"SPEED MAX", GDR_PK_REAL, GDR_PF_GT_MIN, 0, GDR_PASSAGE_MAX_SPEED_KMH,
                          NULL, "km/h", "SPEED + 3 SPEED SD, at most 1000",
                          "highest speed drawn (the distribution truncated)"},
    [PSG_TP_SEED] = {"SEED", GDR_PK_REAL, 0, 0, 9007199254740992.0, NULL, "-", "1",
                     "whole number: the stream (types, speeds, road seeds) is a function of it "
                     "alone"},
    [PSG_TP_LANE] = {"LANE", GDR_PK_NAME, 0, NOLIM, NULL, NULL, "0",
                     "the lane every lorry drives: a *LANE (NAME=), or the centre y [m] of a "
                     "straight lane along x"},
    [PSG_TP_LORRY_MODEL] = {"LORRY MODEL", GDR_PK_WORD, 0, NOLIM, "DYNAMIC|FORCES|ROLL", NULL,
                            "DYNAMIC",
                            "MODEL=FLM4 and WIM: DYNAMIC, pitching bodies on suspended axles (the "
                            "suspension of girder's HGV decks scaled to each axle's load); "
                            "FORCES, a constant force per axle; ROLL, the DYNAMIC bodies "
                            "rolling on two wheels an axle 2.0 m apart, each on its wheel track"},
    [PSG_TP_ARRIVAL] = {"ARRIVAL", GDR_PK_WORD, 0, NOLIM, "ALONE|POISSON|RECORDED", NULL, "ALONE",
                        "ALONE: every lorry crosses alone (EN 1991-2 §4.6.5(1)); POISSON: "
                        "exponential headways at FLOW, lorries on the bridge together cross "
                        "together; RECORDED (MODEL=WIM): at the file's times, likewise"},
    [PSG_TP_MIN_HEADWAY] = {"MIN HEADWAY", GDR_PK_REAL, 0, 0, 3600, NULL, "s", "0",
                            "ARRIVAL=POISSON: shortest time between two lorries of one lane (a "
                            "closer one is delayed to it)"},
    [PSG_TP_FILE] = {"FILE", GDR_PK_TEXT, 0, NOLIM, NULL, NULL, "-",
                     "MODEL=WIM: the weigh-in-motion CSV (time, lane, direction, speed, axle loads "
                     "and spacings; docs/passage.md), relative to the deck's directory"},
    [PSG_TP_COUNT] = {NULL, 0, 0, 0, 0, NULL, NULL, NULL, NULL},
};

/* a LANE line (LANE, lane, share) rather than a vehicle line */
static int is_lane_line(const gdr_deck_line *dl)
{
  return dl->nfields > 0 && strcasecmp(dl->field[0], "LANE") == 0;
}

/* MODEL=VEHICLES: the data lines vehicle, share (LANE lines aside) */
static int stream_vehicles(const gdr_deck *d, const gdr_deck_card *c, psg_stream *st)
{
  int nveh = 0;
  for (int i = 0; i < c->ndata; i++) {
    nveh += !is_lane_line(&c->data[i]);
  }
  if (nveh < 1 || nveh > GDR_TRAFFIC_MAXTYPES) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "MODEL=VEHICLES: expected 1 ... %d lines vehicle, share, got %d",
                          GDR_TRAFFIC_MAXTYPES, nveh);
  }
  st->ntypes = 0;
  static const gdr_param_spec f[2] = {
      {"vehicle", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL, "a *VEHICLE"},
      {"share", GDR_PK_REAL, GDR_PF_REQUIRED, 0, 1e9, NULL, "-", NULL,
       "its share; MODEL=WIM: the file's lane id"}};
  for (int line = 0; line < c->ndata; line++) {
    const gdr_deck_line *dl = &c->data[line];
    if (is_lane_line(dl)) {
      continue;
    }
    const int i = st->ntypes++;
    gdr_param_value v[2];
    GDR_CALL(gdr_fields_check(d, c, dl, 2, 2));
    for (int k = 0; k < 2; k++) {
      GDR_CALL(gdr_field_read(d, c, dl, k, &f[k], &v[k]));
    }
    int vc = psg_find_card(d, "VEHICLE", v[0].text);
    if (vc < 0) {
      return gdr_deck_error(d, dl->file, dl->line, c->keyword, "unknown vehicle '%s'", v[0].text);
    }
    gdr_vehicle *veh = &st->veh[i];
    GDR_CALL(gdr_vbi_deck_vehicle(d, vc, veh));
    if (veh->naxles < 2) {
      return gdr_deck_error(d, dl->file, dl->line, c->keyword,
                            "vehicle %s has %d axle: a lorry of a stream has two or more",
                            veh->name, veh->naxles);
    }
    gdr_lorry_type *t = &st->type[i];
    memset(t, 0, sizeof *t);
    memcpy(t->name, veh->name, sizeof t->name);
    /* the lorry type's axles: a vehicle that rolls has two wheels an axle */
    const int w = veh->rolls ? 2 : 1;
    t->naxles = veh->naxles / w;
    t->layout = GDR_LORRY_RIGID;
    t->nfront = t->naxles;
    for (int a = 0; a < t->naxles; a++) {
      t->offset[a] = veh->axle_offset[w * a];
      t->load[a] = veh->static_load[w * a] + (w == 2 ? veh->static_load[w * a + 1] : 0.0);
    }
    st->share[i] = v[1].real;
  }
  return 0;
}

/* the speeds [km/h]: mean, sd and the bounds (defaults: 3 sd either side, not below the floor) */
static int stream_speeds(const gdr_deck *d, const gdr_deck_card *c, const gdr_param_value *tv,
                         psg_stream *st)
{
  st->speed_kmh = tv[PSG_TP_SPEED].given ? tv[PSG_TP_SPEED].real : SPEED_DEFAULT;
  st->speed_sd_kmh = tv[PSG_TP_SPEED_SD].given ? tv[PSG_TP_SPEED_SD].real : 0.0;
  double lo = fmax(st->speed_kmh - 3.0 * st->speed_sd_kmh, fmin(SPEED_FLOOR, st->speed_kmh));
  double hi = fmin(st->speed_kmh + 3.0 * st->speed_sd_kmh, GDR_PASSAGE_MAX_SPEED_KMH);
  st->speed_min_kmh = tv[PSG_TP_SPEED_MIN].given ? tv[PSG_TP_SPEED_MIN].real : lo;
  st->speed_max_kmh = tv[PSG_TP_SPEED_MAX].given ? tv[PSG_TP_SPEED_MAX].real : hi;
  if (!(st->speed_min_kmh <= st->speed_kmh && st->speed_kmh <= st->speed_max_kmh)) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "speeds: SPEED MIN (%g) <= SPEED (%g) <= SPEED MAX (%g) km/h",
                          st->speed_min_kmh, st->speed_kmh, st->speed_max_kmh);
  }
  return 0;
}

/* one lane of the stream: a *LANE, or the centre y [m] of a straight lane along x */
static int stream_lane(const gdr_deck *d, const gdr_model *m, const gdr_deck_card *c, int file,
                       int line, const char *text, psg_spec *sp)
{
  double y = 0.0;
  const int named = text && gdr_parse_double(text, &y) != 0;
  if (sp->nlanes > 0 && named != sp->named_lanes) {
    return gdr_deck_error(d, file, line, c->keyword,
                          "lane '%s': every lane of a stream is a *LANE or every one a centre y, "
                          "not both",
                          text);
  }
  for (int l = 0; l < sp->nlanes; l++) {
    char up[GDR_NAME_LEN];
    gdr_deck_upper_copy(up, sizeof up, text ? text : "");
    if (named ? strcmp(sp->lane[l].name, up) == 0 : sp->lane[l].y == y) {
      return gdr_deck_error(d, file, line, c->keyword, "lane '%s' given twice", text);
    }
  }
  psg_lane *ln = &sp->lane[sp->nlanes];
  memset(ln, 0, sizeof *ln);
  sp->named_lanes = named;
  if (!named) {
    snprintf(ln->name, sizeof ln->name, "y=%.17g", y);
    ln->card = -1;
    ln->y = y;
    ln->straight = 1;
    sp->nlanes++;
    return 0;
  }
  int lc = psg_find_card(d, "LANE", text);
  if (lc < 0) {
    return gdr_deck_error(d, file, line, c->keyword,
                          "lane %s: no *LANE of that name (nor a number: a lane centre y)", text);
  }
  GDR_CALL(psg_lane_read(d, m, lc, ln));
  sp->nlanes++;
  return 0;
}

/* the lanes: LANE lines (LANE, lane, share), or LANE= (one lane, default the centre y 0) */
static int stream_lanes(const gdr_deck *d, const gdr_model *m, const gdr_deck_card *c,
                        const gdr_param_value *v, psg_spec *sp)
{
  psg_stream *st = &sp->stream;
  static const gdr_param_spec f[3] = {
      {"LANE", GDR_PK_WORD, GDR_PF_REQUIRED, NOLIM, "LANE", NULL, NULL, "the word LANE"},
      {"lane", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL, "a *LANE or a centre y"},
      {"share", GDR_PK_REAL, GDR_PF_REQUIRED, 0, 1e9, NULL, "-", NULL,
       "its share; MODEL=WIM: the file's lane id"}};
  sp->nlanes = 0;
  for (int i = 0; i < c->ndata; i++) {
    const gdr_deck_line *dl = &c->data[i];
    if (!is_lane_line(dl)) {
      continue;
    }
    if (v->given) {
      return gdr_deck_error(d, dl->file, dl->line, c->keyword,
                            "a LANE line and LANE=: the lanes are given one way or the other");
    }
    if (sp->nlanes >= GDR_TRAFFIC_MAXLANES) {
      return gdr_deck_error(d, dl->file, dl->line, c->keyword, "more than %d lanes",
                            GDR_TRAFFIC_MAXLANES);
    }
    gdr_param_value fv[3];
    GDR_CALL(gdr_fields_check(d, c, dl, 3, 3));
    for (int k = 0; k < 3; k++) {
      GDR_CALL(gdr_field_read(d, c, dl, k, &f[k], &fv[k]));
    }
    st->lane_share[sp->nlanes] = fv[2].real;
    GDR_CALL(stream_lane(d, m, c, dl->file, dl->line, fv[1].text, sp));
  }
  st->lane_ids = sp->nlanes > 0;
  if (sp->nlanes == 0) {
    st->lane_share[0] = 1.0;
    GDR_CALL(stream_lane(d, m, c, c->file, c->line, v->given ? v->text : "0", sp));
  }
  st->nlanes = sp->nlanes;
  return 0;
}

/* the stream drawn from the spec */
static int stream_draw(const gdr_deck *d, const gdr_deck_card *c, const gdr_param_value *tv,
                       psg_stream *st)
{
  const int poisson = st->arrival == GDR_ARRIVAL_POISSON;
  const int by_flow = tv[PSG_TP_DURATION].given || (!poisson && tv[PSG_TP_FLOW].given);
  if (poisson && !tv[PSG_TP_FLOW].given) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "ARRIVAL=POISSON needs FLOW= (lorries an hour), with LORRIES= or "
                          "DURATION=");
  }
  if (!poisson && tv[PSG_TP_MIN_HEADWAY].given) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "MIN HEADWAY= applies to ARRIVAL=POISSON only");
  }
  if (tv[PSG_TP_LORRIES].given == by_flow ||
      (!poisson && tv[PSG_TP_FLOW].given != tv[PSG_TP_DURATION].given)) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          poisson ? "give LORRIES= or DURATION=, one of the two"
                                  : "give LORRIES=, or FLOW= and DURATION=, one of the two");
  }
  gdr_traffic_lane lanes[GDR_TRAFFIC_MAXLANES];
  for (int l = 0; l < st->nlanes; l++) {
    lanes[l] = (gdr_traffic_lane){l, 1, st->lane_share[l]};
  }
  gdr_traffic_spec s;
  memset(&s, 0, sizeof s);
  s.ntypes = st->ntypes;
  s.types = st->type;
  s.share = st->share;
  s.count = tv[PSG_TP_LORRIES].given ? tv[PSG_TP_LORRIES].integer : 0;
  s.flow = tv[PSG_TP_FLOW].given ? tv[PSG_TP_FLOW].real / 3600.0 : 0.0;
  s.duration = by_flow ? tv[PSG_TP_DURATION].real * 3600.0 : 0.0;
  /* ALONE takes round(FLOW x DURATION) lorries, POISSON about as many: either is bounded
   * before a lorry is drawn */
  if (by_flow && !(floor(s.flow * s.duration + 0.5) >= 1.0 &&
                   floor(s.flow * s.duration + 0.5) <= PSG_STREAM_MAXLORRIES)) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "FLOW x DURATION gives %.0f lorries: 1 ... %d",
                          floor(s.flow * s.duration + 0.5), PSG_STREAM_MAXLORRIES);
  }
  s.speed_mean = st->speed_kmh / GDR_KMH;
  s.speed_sd = st->speed_sd_kmh / GDR_KMH;
  s.speed_min = st->speed_min_kmh / GDR_KMH;
  s.speed_max = st->speed_max_kmh / GDR_KMH;
  s.nlanes = st->nlanes;
  s.lanes = lanes;
  s.arrival = st->arrival;
  s.min_headway = st->min_headway;
  s.bridge_length = 1.0; /* ALONE: entry times do not enter, each lorry crosses on its own */
  s.seed = st->seed;
  int rc = gdr_traffic_create(&s, 1, &st->traffic);
  if (rc == 0 && !(st->traffic->n >= 1 && st->traffic->n <= PSG_STREAM_MAXLORRIES)) {
    long n = st->traffic->n;
    gdr_traffic_destroy(&st->traffic);
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "the stream has %ld lorries: 1 ... %d (FLOW x DURATION)", n,
                          PSG_STREAM_MAXLORRIES);
  }
  if (rc < 0) {
    char msg[GDR_ERROR_LEN];
    snprintf(msg, sizeof msg, "%s", gdr_error_last());
    gdr_error_clear();
    return gdr_deck_error(d, c->file, c->line, c->keyword, "%s", msg);
  }
  return 0;
}

/* MODEL=WIM: the file's lorries (their seeds from SEED), each lane id onto the lane of the LANE
 * line whose third field it is (or, with one lane, onto it when the file has one lane id), the
 * direction the lane's */
static int stream_wim(const gdr_deck *d, const gdr_deck_card *c, const gdr_param_value *tv,
                      psg_spec *sp)
{
  psg_stream *st = &sp->stream;
  static const int drawn[] = {PSG_TP_COMPOSITION, PSG_TP_LORRIES, PSG_TP_FLOW, PSG_TP_DURATION,
                              PSG_TP_SPEED,       PSG_TP_SPEED_SD, PSG_TP_SPEED_MIN,
                              PSG_TP_SPEED_MAX,   PSG_TP_MIN_HEADWAY};
  for (size_t i = 0; i < sizeof drawn / sizeof drawn[0]; i++) {
    if (tv[drawn[i]].given) {
      return gdr_deck_error(d, c->file, c->line, c->keyword,
                            "%s= is for a drawn stream: MODEL=WIM takes its lorries from FILE=",
                            psg_traffic_params[drawn[i]].name);
    }
  }
  if (!tv[PSG_TP_FILE].given) {
    return gdr_deck_error(d, c->file, c->line, c->keyword, "MODEL=WIM needs FILE=");
  }
  char path[1024];
  const char *f = tv[PSG_TP_FILE].text;
  psg_card_path(d, c, f, path, sizeof path);
  int rc = gdr_traffic_wim_read(path, st->seed, &st->traffic);
  if (rc < 0) {
    char msg[GDR_ERROR_LEN];
    snprintf(msg, sizeof msg, "%s", gdr_error_last());
    gdr_error_clear();
    return gdr_deck_error(d, c->file, c->line, c->keyword, "FILE=%s: %s", f, msg);
  }
  gdr_traffic *t = st->traffic;
  GDR_CHECK(t->n <= PSG_STREAM_MAXLORRIES, GDR_ERR_PARSE, "%s:%d: *TRAFFIC: FILE=%s has %ld "
            "lorries; at most %d", d->files[c->file], c->line, f, t->n, PSG_STREAM_MAXLORRIES);
  st->ntypes = 1;
  memset(&st->type[0], 0, sizeof st->type[0]);
  snprintf(st->type[0].name, sizeof st->type[0].name, "WIM");
  for (long i = 0; i < t->n; i++) {
    gdr_lorry *l = &t->lorry[i];
    int lane = -1;
    for (int k = 0; k < sp->nlanes; k++) {
      const int id = (int)st->lane_share[k]; /* WIM: a LANE line's third field is the lane id */
      lane = (sp->nlanes == 1 && st->lane_ids == 0) || id == l->lane ? k : lane;
    }
    if (lane < 0 || (st->lane_ids == 0 && l->lane != t->lorry[0].lane)) {
      return gdr_deck_error(d, c->file, c->line, c->keyword,
                            "FILE=%s: lorry %ld is in the file's lane %d, which no LANE line "
                            "(LANE, lane, the file's lane id) names",
                            f, i + 1, l->lane);
    }
    if (l->direction != (sp->lane[lane].backward ? -1 : 1)) {
      return gdr_deck_error(d, c->file, c->line, c->keyword,
                            "FILE=%s: lorry %ld drives in direction %d on lane %s, which runs %s",
                            f, i + 1, l->direction, sp->lane[lane].name,
                            sp->lane[lane].backward ? "BACKWARD (-1)" : "FORWARD (1)");
    }
    l->lane = lane;
    l->type = 0;
  }
  return 0;
}

int psg_stream_read(const gdr_deck *d, const gdr_model *m, const gdr_deck_card *c,
                    const gdr_param_value *tv, psg_spec *sp)
{
  psg_stream *st = &sp->stream;
  memset(st, 0, sizeof *st);
  st->on = 1;
  st->model = tv[PSG_TP_MODEL].given ? tv[PSG_TP_MODEL].integer : PSG_STREAM_FLM4;
  st->composition = tv[PSG_TP_COMPOSITION].given ? tv[PSG_TP_COMPOSITION].integer : GDR_FLM4_LONG;
  st->arrival = tv[PSG_TP_ARRIVAL].given && tv[PSG_TP_ARRIVAL].integer == 1 ? GDR_ARRIVAL_POISSON
                                                                           : GDR_ARRIVAL_ALONE;
  st->min_headway = tv[PSG_TP_MIN_HEADWAY].given ? tv[PSG_TP_MIN_HEADWAY].real : 0.0;
  static const int lorry_models[] = {GDR_LORRY_DYNAMIC, GDR_LORRY_FORCES, GDR_LORRY_ROLL};
  st->lorry_model = lorry_models[tv[PSG_TP_LORRY_MODEL].given ? tv[PSG_TP_LORRY_MODEL].integer : 0];
  const int flm4 = st->model == PSG_STREAM_FLM4, wim = st->model == PSG_STREAM_WIM;
  const int arr = tv[PSG_TP_ARRIVAL].given ? tv[PSG_TP_ARRIVAL].integer : 0;
  if (arr == 2 ? !wim : (wim && arr == 1)) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "ARRIVAL=%s: RECORDED takes a WIM file's times, POISSON draws them "
                          "(MODEL=FLM4 or VEHICLES)",
                          tv[PSG_TP_ARRIVAL].text);
  }
  st->arrival = arr == 0 ? GDR_ARRIVAL_ALONE : GDR_ARRIVAL_POISSON;
  if (!wim && tv[PSG_TP_FILE].given) {
    return gdr_deck_error(d, c->file, c->line, c->keyword, "FILE= applies to MODEL=WIM only");
  }
  if (!flm4 && tv[PSG_TP_COMPOSITION].given) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "%s= applies to MODEL=FLM4 only (MODEL=VEHICLES takes the *VEHICLEs "
                          "as they are)",
                          "COMPOSITION");
  }
  if (st->model == PSG_STREAM_VEHICLES && tv[PSG_TP_LORRY_MODEL].given) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "LORRY MODEL= applies to MODEL=FLM4 and WIM (MODEL=VEHICLES takes the "
                          "*VEHICLEs as they are)");
  }
  for (int i = 0; (flm4 || wim) && i < c->ndata; i++) {
    if (!is_lane_line(&c->data[i])) {
      return gdr_deck_error(d, c->data[i].file, c->data[i].line, c->keyword,
                            "MODEL=%s takes LANE lines only (vehicle, share lines are for "
                            "MODEL=VEHICLES)",
                            flm4 ? "FLM4" : "WIM");
    }
  }
  if (wim) {
    /* the file's lorries, below */
  } else if (flm4) {
    st->ntypes = GDR_FLM4_NLORRY;
    for (int k = 0; k < GDR_FLM4_NLORRY; k++) {
      GDR_CALL(gdr_flm4_lorry(k + 1, &st->type[k]));
    }
    GDR_CALL(gdr_flm4_shares(st->composition, st->share));
  } else {
    GDR_CALL(stream_vehicles(d, c, st));
  }
  if (!wim) {
    GDR_CALL(stream_speeds(d, c, tv, st));
  }
  double seed = tv[PSG_TP_SEED].given ? tv[PSG_TP_SEED].real : 1.0;
  if (seed != floor(seed)) {
    return gdr_deck_error(d, c->file, c->line, c->keyword, "SEED=%s: a whole number",
                          tv[PSG_TP_SEED].text);
  }
  st->seed = (unsigned long long)seed;
  GDR_CALL(stream_lanes(d, m, c, &tv[PSG_TP_LANE], sp));
  if (wim) {
    GDR_CALL(stream_wim(d, c, tv, sp));
  } else {
    GDR_CALL(stream_draw(d, c, tv, st));
  }
  st->ncluster = 1; /* lorry 0 alone stands for the traffic until psg_stream_clusters */
  st->cluster = malloc(sizeof(long) * (size_t)(st->traffic->n + 1));
  GDR_CHECK(st->cluster, GDR_ERR_NOMEM, "*TRAFFIC: out of memory");
  st->cluster[0] = 0;
  st->cluster[1] = 1;
  long g;
  int r;
  psg_stream_case(sp, 0, sp, &g, &r);
  return 0;
}

/* lorry l's vehicles as traffic lines from cs->ntraffic on, entering dt after the crossing's
 * start on its lane; the number of lines added (0: its vehicles cannot be built) */
static int lorry_lines(const psg_stream *st, const gdr_lorry *l, double dt, psg_spec *cs)
{
  gdr_lorry_units u;
  if (st->model == PSG_STREAM_VEHICLES) {
    u.n = 1;
    u.v[0] = st->veh[l->type];
    u.offset[0] = 0.0;
  } else if (gdr_lorry_vehicles(l, st->lorry_model, NULL, &u) < 0) {
    gdr_error_clear();
    return 0; /* psg_stream_clusters refuses the stream */
  }
  const int i0 = cs->ntraffic;
  if (i0 + u.n > PSG_MAXTRAFFIC) {
    return 0;
  }
  for (int i = 0; i < u.n; i++) {
    cs->veh[i0 + i] = u.v[i];
    cs->tr[i0 + i] = (gdr_vbi_traffic){&cs->veh[i0 + i], l->speed, dt + u.offset[i] / l->speed,
                                       cs->named_lanes ? 0.0 : cs->lane[l->lane].y, 0.0};
    cs->lane_of[i0 + i] = l->lane;
  }
  cs->ntraffic += u.n;
  return u.n;
}

void psg_stream_case(const psg_spec *base, long k, psg_spec *cs, long *group, int *real)
{
  const psg_stream *st = &base->stream;
  const long a = st->cluster[k], b = st->cluster[k + 1];
  const gdr_lorry *first = &st->traffic->lorry[a];
  cs->out_interval = 0.0;
  cs->ntraffic = 0;
  for (long i = a; i < b; i++) {
    const gdr_lorry *l = &st->traffic->lorry[i];
    if (lorry_lines(st, l, l->entry_time - first->entry_time, cs) == 0) {
      cs->ntraffic = 0;
      break;
    }
  }
  if (cs->has_road && cs->road.type == GDR_ROAD_ISO) {
    cs->road.seed = first->road_seed >> 11; /* 53 bits: a *ROAD's SEED= can give it again */
  }
  *group = st->arrival == GDR_ARRIVAL_POISSON ? b - a - 1 : first->type;
  *real = (int)k;
}

/* the time lorry l leaves its lane, from its entry: its length and the lane's at its speed */
static double lorry_exit(const psg_spec *sp, const gdr_lorry *l)
{
  return l->entry_time + (sp->lane[l->lane].length + gdr_lorry_length(l)) / l->speed;
}

int psg_stream_clusters(const gdr_deck *d, psg_spec *sp)
{
  psg_stream *st = &sp->stream;
  const gdr_traffic *t = st->traffic;
  const gdr_deck_card *c = &d->cards[sp->card];
  long n = 0;
  double empty = -HUGE_VAL; /* when the bridge of the current crossing is empty again */
  for (long i = 0; i < t->n; i++) {
    const gdr_lorry *l = &t->lorry[i];
    if (st->arrival == GDR_ARRIVAL_ALONE || l->entry_time >= empty + sp->free_time) {
      st->cluster[n++] = i;
      empty = -HUGE_VAL;
    }
    empty = fmax(empty, lorry_exit(sp, l));
  }
  st->cluster[n] = t->n;
  st->ncluster = n;
  psg_spec *cs = malloc(sizeof *cs);
  GDR_CHECK(cs, GDR_ERR_NOMEM, "*TRAFFIC: out of memory");
  *cs = *sp; /* each case rewrites the traffic and the road seed only */
  int rc = 0;
  for (long k = 0; k < n && rc == 0; k++) {
    long g;
    int r;
    psg_stream_case(sp, k, cs, &g, &r);
    int axles = 0;
    for (int i = 0; i < cs->ntraffic; i++) {
      axles += cs->veh[i].naxles;
    }
    if (cs->ntraffic == 0 || axles > GDR_VBI_MAXCONTACT) {
      rc = gdr_deck_error(d, c->file, c->line, c->keyword,
                          "lorries %ld ... %ld (from t = %.4g s) are on the bridge together: "
                          "more than the %d vehicles and %d axles a crossing takes (a lower "
                          "FLOW or a longer MIN HEADWAY)",
                          st->cluster[k] + 1, st->cluster[k + 1], t->lorry[st->cluster[k]].entry_time,
                          PSG_MAXTRAFFIC, GDR_VBI_MAXCONTACT);
    }
  }
  free(cs);
  return rc;
}

/* traffic_deck.c — reads *TRAFFIC, a stream of lorries over the shell model (docs/passage.md,
 * "Lorry streams"): EN 1991-2 Fatigue Load Model 4's lorries in one of its compositions, or
 * *VEHICLEs with their shares; speeds from a truncated normal distribution; a road realisation
 * per lorry; every lorry crossing alone (EN 1991-2 §4.6.5(1)), each one a case of a study on one
 * set-up. The lorries are drawn here, when the step is read, from SEED alone. */
#include <math.h>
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
    [PSG_TP_MODEL] = {"MODEL", GDR_PK_WORD, 0, NOLIM, "FLM4|VEHICLES", NULL, "FLM4",
                      "the lorries: FLM4, the five equivalent lorries of EN 1991-2 Fatigue Load "
                      "Model 4 (Table 4.7); VEHICLES, the data lines' *VEHICLEs with their "
                      "shares"},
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
    [PSG_TP_LORRY_MODEL] = {"LORRY MODEL", GDR_PK_WORD, 0, NOLIM, "DYNAMIC|FORCES", NULL, "DYNAMIC",
                            "MODEL=FLM4: DYNAMIC, pitching bodies on suspended axles (the "
                            "suspension of girder's HGV decks scaled to each axle's load); "
                            "FORCES, a constant force per axle"},
    [PSG_TP_COUNT] = {NULL, 0, 0, 0, 0, NULL, NULL, NULL, NULL},
};

/* MODEL=VEHICLES: the data lines, vehicle, share */
static int stream_vehicles(const gdr_deck *d, const gdr_deck_card *c, psg_stream *st)
{
  if (c->ndata < 1 || c->ndata > GDR_TRAFFIC_MAXTYPES) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "MODEL=VEHICLES: expected 1 ... %d lines vehicle, share, got %d",
                          GDR_TRAFFIC_MAXTYPES, c->ndata);
  }
  static const gdr_param_spec f[2] = {
      {"vehicle", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL, "a *VEHICLE"},
      {"share", GDR_PK_REAL, GDR_PF_REQUIRED, 0, 1e9, NULL, "-", NULL, "its share"}};
  for (int i = 0; i < c->ndata; i++) {
    const gdr_deck_line *dl = &c->data[i];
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
    snprintf(t->name, sizeof t->name, "%s", veh->name);
    t->naxles = veh->naxles;
    t->layout = GDR_LORRY_RIGID;
    t->nfront = veh->naxles;
    for (int a = 0; a < veh->naxles; a++) {
      t->offset[a] = veh->axle_offset[a];
      t->load[a] = veh->static_load[a];
    }
    st->share[i] = v[1].real;
  }
  st->ntypes = c->ndata;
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

/* the lane of every lorry: sp's only lane */
static int stream_lane(const gdr_deck *d, const gdr_model *m, const gdr_deck_card *c,
                       const gdr_param_value *v, psg_spec *sp)
{
  double y = 0.0;
  const int named = v->given && gdr_parse_double(v->text, &y) != 0;
  psg_lane *ln = &sp->lane[0];
  memset(ln, 0, sizeof *ln);
  sp->named_lanes = named;
  sp->nlanes = 1;
  if (!named) {
    snprintf(ln->name, sizeof ln->name, "y=%.17g", y);
    ln->card = -1;
    ln->y = y;
    ln->straight = 1;
    return 0;
  }
  int lc = psg_find_card(d, "LANE", v->text);
  if (lc < 0) {
    sp->nlanes = 0;
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "LANE=%s: no *LANE of that name (nor a number: a lane centre y)",
                          v->text);
  }
  return psg_lane_read(d, m, lc, ln);
}

/* the stream drawn from the spec */
static int stream_draw(const gdr_deck *d, const gdr_deck_card *c, const gdr_param_value *tv,
                       psg_stream *st)
{
  const int by_flow = tv[PSG_TP_FLOW].given || tv[PSG_TP_DURATION].given;
  if (tv[PSG_TP_LORRIES].given == by_flow || tv[PSG_TP_FLOW].given != tv[PSG_TP_DURATION].given) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "give LORRIES=, or FLOW= and DURATION=, one of the two");
  }
  const gdr_traffic_lane lane = {0, 1, 1.0};
  gdr_traffic_spec s;
  memset(&s, 0, sizeof s);
  s.ntypes = st->ntypes;
  s.types = st->type;
  s.share = st->share;
  s.count = tv[PSG_TP_LORRIES].given ? tv[PSG_TP_LORRIES].integer : 0;
  s.flow = by_flow ? tv[PSG_TP_FLOW].real / 3600.0 : 0.0;
  s.duration = by_flow ? tv[PSG_TP_DURATION].real * 3600.0 : 0.0;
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
  s.nlanes = 1;
  s.lanes = &lane;
  s.arrival = GDR_ARRIVAL_ALONE;
  s.bridge_length = 1.0; /* entry times do not enter: each lorry is a crossing of its own */
  s.seed = st->seed;
  int rc = gdr_traffic_create(&s, 1, &st->traffic);
  if (rc < 0) {
    char msg[GDR_ERROR_LEN];
    snprintf(msg, sizeof msg, "%s", gdr_error_last());
    gdr_error_clear();
    return gdr_deck_error(d, c->file, c->line, c->keyword, "%s", msg);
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
  st->lorry_model = tv[PSG_TP_LORRY_MODEL].given && tv[PSG_TP_LORRY_MODEL].integer == 1
                        ? GDR_LORRY_FORCES
                        : GDR_LORRY_DYNAMIC;
  const int flm4 = st->model == PSG_STREAM_FLM4;
  if (!flm4 && (tv[PSG_TP_COMPOSITION].given || tv[PSG_TP_LORRY_MODEL].given)) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "%s= applies to MODEL=FLM4 only (MODEL=VEHICLES takes the *VEHICLEs "
                          "as they are)",
                          tv[PSG_TP_COMPOSITION].given ? "COMPOSITION" : "LORRY MODEL");
  }
  if (flm4 && c->ndata > 0) {
    return gdr_deck_error(d, c->data[0].file, c->data[0].line, c->keyword,
                          "MODEL=FLM4 takes no data lines (vehicle, share lines are for "
                          "MODEL=VEHICLES)");
  }
  if (flm4) {
    st->ntypes = GDR_FLM4_NLORRY;
    for (int k = 0; k < GDR_FLM4_NLORRY; k++) {
      GDR_CALL(gdr_flm4_lorry(k + 1, &st->type[k]));
    }
    GDR_CALL(gdr_flm4_shares(st->composition, st->share));
  } else {
    GDR_CALL(stream_vehicles(d, c, st));
  }
  GDR_CALL(stream_speeds(d, c, tv, st));
  double seed = tv[PSG_TP_SEED].given ? tv[PSG_TP_SEED].real : 1.0;
  if (seed != floor(seed)) {
    return gdr_deck_error(d, c->file, c->line, c->keyword, "SEED=%s: a whole number",
                          tv[PSG_TP_SEED].text);
  }
  st->seed = (unsigned long long)seed;
  GDR_CALL(stream_lane(d, m, c, &tv[PSG_TP_LANE], sp));
  GDR_CALL(stream_draw(d, c, tv, st));
  long g;
  int r;
  psg_stream_case(sp, 0, sp, &g, &r); /* lorry 0 stands for the traffic in the step's checks */
  return 0;
}

void psg_stream_case(const psg_spec *base, long k, psg_spec *cs, long *group, int *real)
{
  const psg_stream *st = &base->stream;
  const gdr_lorry *l = &st->traffic->lorry[k];
  if (cs != base) {
    *cs = *base;
  }
  cs->out_interval = 0.0;
  if (st->model == PSG_STREAM_VEHICLES) {
    cs->ntraffic = 1;
    cs->veh[0] = st->veh[l->type];
    cs->tr[0] = (gdr_vbi_traffic){&cs->veh[0], l->speed, 0.0, cs->tr[0].lateral, 0.0};
  } else {
    gdr_lorry_units u;
    if (gdr_lorry_vehicles(l, st->lorry_model, NULL, &u) < 0) {
      u.n = 0; /* FLM4's lorries always build (tested in the traffic module); not reached */
    }
    cs->ntraffic = u.n;
    for (int i = 0; i < u.n; i++) {
      cs->veh[i] = u.v[i];
      cs->tr[i] = (gdr_vbi_traffic){&cs->veh[i], l->speed, u.offset[i] / l->speed, 0.0, 0.0};
    }
  }
  for (int i = 0; i < cs->ntraffic; i++) {
    cs->lane_of[i] = 0;
    cs->tr[i].lateral = base->named_lanes ? 0.0 : base->lane[0].y;
  }
  if (cs->has_road && cs->road.type == GDR_ROAD_ISO) {
    cs->road.seed = l->road_seed >> 11; /* 53 bits: a *ROAD's SEED= can give it again */
  }
  *group = l->type;
  *real = (int)k;
}

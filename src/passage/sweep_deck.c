/* sweep_deck.c — reads *PASSAGE SWEEP, the crossings a passage step runs on one set-up
 * (docs/passage.md, "Sweeps"): every combination of its VEHICLE, SPEED, HEADWAY, CLASS and LANE
 * values over REALISATIONS road realisations, and each case as the spec of one crossing. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "girder/error.h"
#include "girder/params.h"
#include "girder/road.h"
#include "girder/vbi_deck.h"
#include "girder/vehicle.h"
#include "passage_internal.h"

#define STR_(x) #x
#define STR(x) STR_(x)

const gdr_param_spec psg_sweep_params[] = {
    {"REALISATIONS", GDR_PK_INT, 0, 1, PSG_SWEEP_MAXREAL, NULL, "-", "1",
     "road realisations per group (speed, class, lane): realisation r uses seed SEED + r; more "
     "than one needs a random road (a CLASS line or an ISO ROAD=)"},
    {"SEED", GDR_PK_REAL, 0, 0, 9007199254740992.0, NULL, "-", "the ROAD='s SEED, else 1",
     "whole number: the seed of realisation 0"},
    {NULL, 0, 0, 0, 0, NULL, NULL, NULL, NULL},
};

/* the first field of a data line and the values after it */
enum { SL_SPEED, SL_CLASS, SL_LANE, SL_VEHICLE, SL_HEADWAY, SL_COUNT };
static const gdr_param_spec f_key = {"quantity", GDR_PK_WORD, 0, 1, 0,
                                     "SPEED|CLASS|LANE|VEHICLE|HEADWAY", NULL, NULL,
                                     "what the line sweeps"};
static const gdr_param_spec f_values[] = {
    [SL_SPEED] = {"speed", GDR_PK_REAL, GDR_PF_GT_MIN, 0, 1000, NULL, "km/h", NULL,
                  "speeds: from, to, step or one"},
    [SL_CLASS] = {"class", GDR_PK_WORD, 0, 1, 0, "A|B|C|D|E|F|G|H|SMOOTH", NULL, NULL,
                  "ISO 8608 classes or SMOOTH"},
    [SL_LANE] = {"lane", GDR_PK_NAME, 0, 1, 0, NULL, NULL, NULL, "a *LANE"},
    [SL_VEHICLE] = {"vehicle", GDR_PK_NAME, 0, 1, 0, NULL, NULL, NULL,
                    "a *VEHICLE: every traffic line's in the case"},
    [SL_HEADWAY] = {"headway", GDR_PK_REAL, GDR_PF_GT_MIN, 0, 10000, NULL, "m", NULL,
                    "front axle to front axle of consecutive traffic lines as the first enters"},
};

/* a VEHICLE line: the *VEHICLEs, each once, into sw->veh */
static int sweep_vehicles(const gdr_deck *d, const gdr_deck_card *c, const gdr_deck_line *dl,
                          const gdr_param_value *v, int n, psg_spec *sp)
{
  psg_sweep *sw = &sp->sweep;
  sw->veh = calloc((size_t)n, sizeof *sw->veh);
  GDR_CHECK(sw->veh, GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory");
  sw->line_vehicle = dl->line;
  for (int k = 0; k < n; k++) {
    int vc = psg_find_card(d, "VEHICLE", v[k].text);
    if (vc < 0) {
      return gdr_deck_error(d, dl->file, dl->line, c->keyword, "VEHICLE: no *VEHICLE named %s",
                            v[k].text);
    }
    GDR_CALL(gdr_vbi_deck_vehicle(d, vc, &sw->veh[k]));
    sw->nveh = k + 1;
    for (int j = 0; j < k; j++) {
      if (strcmp(sw->veh[j].name, sw->veh[k].name) == 0) {
        return gdr_deck_error(d, dl->file, dl->line, c->keyword, "VEHICLE: %s given twice",
                              v[k].text);
      }
    }
    if (sp->ntraffic * sw->veh[k].naxles > GDR_VBI_MAXCONTACT) {
      return gdr_deck_error(d, dl->file, dl->line, c->keyword,
                            "VEHICLE: %d traffic lines of %s have %d contacts, at most %d",
                            sp->ntraffic, sw->veh[k].name, sp->ntraffic * sw->veh[k].naxles,
                            GDR_VBI_MAXCONTACT);
    }
  }
  return 0;
}

/* the lane named `name` in sp->lane, appended (read from its *LANE card) when new */
static int sweep_lane(const gdr_deck *d, const gdr_model *m, const gdr_deck_card *c,
                      const gdr_deck_line *dl, const char *name, psg_spec *sp, int *l)
{
  char up[GDR_NAME_LEN];
  gdr_deck_upper_copy(up, sizeof up, name);
  for (*l = 0; *l < sp->nlanes; (*l)++) {
    if (strcmp(sp->lane[*l].name, up) == 0) {
      return 0;
    }
  }
  int lc = psg_find_card(d, "LANE", name);
  if (lc < 0) {
    return gdr_deck_error(d, dl->file, dl->line, c->keyword, "LANE: no *LANE named %s", name);
  }
  if (sp->nlanes >= PSG_MAXTRAFFIC) {
    return gdr_deck_error(d, dl->file, dl->line, c->keyword,
                          "LANE: more than %d lanes in the step with the traffic's own",
                          PSG_MAXTRAFFIC);
  }
  GDR_CALL(psg_lane_read(d, m, lc, &sp->lane[sp->nlanes]));
  *l = sp->nlanes++;
  return 0;
}

/* one data line; seen[]: the line of each quantity so far (0: none) */
static int sweep_line(const gdr_deck *d, const gdr_model *m, const gdr_deck_card *c,
                      const gdr_deck_line *dl, int *seen, psg_spec *sp)
{
  psg_sweep *sw = &sp->sweep;
  gdr_param_value v[PSG_SWEEP_MAXVAL];
  int q = 0;
  GDR_CALL(gdr_sweep_line_key(d, c, dl, &f_key, seen, &q));
  int n = 0;
  GDR_CALL(gdr_sweep_line_values(d, c, dl, &f_values[q],
                                 q == SL_LANE ? PSG_MAXTRAFFIC : PSG_SWEEP_MAXVAL, v, &n));
  if (q == SL_SPEED) {
    sw->line_speed = dl->line;
    return gdr_sweep_speeds(d, c, dl, v, n, PSG_SWEEP_MAXSPEED, sw->speed, &sw->nspeed);
  }
  if (q == SL_CLASS) {
    for (int k = 0; k < n; k++) {
      sw->cls[k] = v[k].integer < 8 ? (char)('A' + v[k].integer) : 'S';
    }
    sw->nclass = n;
    return 0;
  }
  if (q == SL_VEHICLE) {
    return sweep_vehicles(d, c, dl, v, n, sp);
  }
  if (q == SL_HEADWAY) {
    if (sp->ntraffic < 2) {
      return gdr_deck_error(d, dl->file, dl->line, c->keyword,
                            "HEADWAY: the *PASSAGE has one traffic line; a headway is between "
                            "two or more");
    }
    for (int k = 0; k < n; k++) {
      sw->head[k] = v[k].real;
    }
    sw->nhead = n;
    sw->line_head = dl->line;
    return 0;
  }
  if (!sp->named_lanes) {
    return gdr_deck_error(d, dl->file, dl->line, c->keyword,
                          "LANE: the traffic of the *PASSAGE drives on lanes by their centre y; "
                          "a LANE line takes *LANE names, and so must the traffic lines");
  }
  sw->line_lane = dl->line;
  for (int k = 0; k < n; k++) {
    GDR_CALL(sweep_lane(d, m, c, dl, v[k].text, sp, &sw->lane[k]));
    for (int j = 0; j < k; j++) {
      if (sw->lane[j] == sw->lane[k]) {
        return gdr_deck_error(d, dl->file, dl->line, c->keyword, "LANE: %s given twice", v[k].text);
      }
    }
  }
  sw->nlane = n;
  return 0;
}

/* the road the cases take: a CLASS line needs an ISO road or none, REALISATIONS a random one */
static int sweep_road(const gdr_deck *d, const gdr_deck_card *c, const gdr_param_value *v,
                      psg_spec *sp)
{
  psg_sweep *sw = &sp->sweep;
  const int iso = sp->has_road && sp->road.type == GDR_ROAD_ISO;
  if (sw->nclass > 0 && sp->has_road && !iso && sp->road.type != GDR_ROAD_SMOOTH) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "a CLASS line gives ISO 8608 roads, and the *PASSAGE's ROAD=%s is not "
                          "one (TYPE=SINE or PROFILE=): leave out ROAD= or the CLASS line",
                          sp->road.name);
  }
  int random = iso && sw->nclass == 0;
  for (int k = 0; k < sw->nclass; k++) {
    random = random || sw->cls[k] != 'S';
  }
  if (sw->nreal > 1 && !random) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "REALISATIONS=%d: the road of every case is %s, the same each time: "
                          "give a CLASS line or an ISO ROAD=",
                          sw->nreal, sp->has_road ? "deterministic" : "smooth");
  }
  double seed = iso ? (double)sp->road.seed : 1.0;
  if (v[1].given) {
    seed = v[1].real;
    if (seed != floor(seed)) {
      return gdr_deck_error(d, c->file, c->line, c->keyword, "SEED=%s: a whole number", v[1].text);
    }
  }
  sw->seed0 = (unsigned long long)seed;
  sw->n1 = iso ? sp->road.n1 : 0.01; /* the *ROAD defaults (ISO 8608 band) */
  sw->n2 = iso ? sp->road.n2 : 10.0;
  return 0;
}

int psg_sweep_read(const gdr_deck *d, const gdr_model *m, int card, psg_spec *sp)
{
  const gdr_deck_card *c = &d->cards[card];
  psg_sweep *sw = &sp->sweep;
  memset(sw, 0, sizeof *sw);
  sw->on = 1;
  sw->card = card;
  sw->file = c->file;
  gdr_param_value v[2];
  GDR_CALL(gdr_params_read(d, c, psg_sweep_params, v));
  sw->nreal = v[0].given ? v[0].integer : 1;
  if (c->ndata < 1) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "expected data lines: SPEED, from, to, step [km/h] (or one speed), "
                          "CLASS, classes, LANE, lanes, VEHICLE, vehicles, HEADWAY, headways [m] "
                          "(one line each)");
  }
  int seen[SL_COUNT] = {0};
  for (int i = 0; i < c->ndata; i++) {
    GDR_CALL(sweep_line(d, m, c, &c->data[i], seen, sp));
  }
  GDR_CALL(sweep_road(d, c, v, sp));
  double n = (double)(sw->nspeed > 0 ? sw->nspeed : 1) * (sw->nclass > 0 ? sw->nclass : 1) *
             (sw->nlane > 0 ? sw->nlane : 1) * (sw->nveh > 0 ? sw->nveh : 1) *
             (sw->nhead > 0 ? sw->nhead : 1) * sw->nreal;
  if (n > PSG_SWEEP_MAXCASES) {
    return gdr_deck_error(d, c->file, c->line, c->keyword, "%.0f crossings; at most %d", n,
                          PSG_SWEEP_MAXCASES);
  }
  sw->ncase = (long)n;
  return 0;
}

/* case k's indices: vehicle (slowest), speed, headway, class, lane, realisation (fastest) */
typedef struct case_ix {
  int v, s, h, c, l, r;
} case_ix;

static case_ix case_index(const psg_sweep *sw, long k)
{
  const int ns = sw->nspeed > 0 ? sw->nspeed : 1, nc = sw->nclass > 0 ? sw->nclass : 1;
  const int nl = sw->nlane > 0 ? sw->nlane : 1, nh = sw->nhead > 0 ? sw->nhead : 1;
  const int nv = sw->nveh > 0 ? sw->nveh : 1;
  case_ix x;
  x.r = (int)(k % sw->nreal);
  k /= sw->nreal;
  x.l = (int)(k % nl);
  k /= nl;
  x.c = (int)(k % nc);
  k /= nc;
  x.h = (int)(k % nh);
  k /= nh;
  x.s = (int)(k % ns);
  x.v = (int)(k / ns % nv);
  return x;
}

double psg_sweep_headway(const psg_sweep *sw, long k)
{
  return sw->nhead > 0 ? sw->head[case_index(sw, k).h] : -1.0;
}

void psg_sweep_case(const psg_spec *base, long k, psg_spec *cs, long *group, int *real)
{
  const psg_sweep *sw = &base->sweep;
  const case_ix x = case_index(sw, k);
  const int ic = x.c, ir = x.r;
  *cs = *base;
  cs->out_interval = 0.0;
  for (int i = 0; i < cs->ntraffic; i++) {
    if (sw->nveh > 0) {
      cs->veh[i] = sw->veh[x.v];
    }
    cs->tr[i].vehicle = &cs->veh[i];
    if (sw->nspeed > 0) {
      cs->tr[i].speed = sw->speed[x.s] / GDR_KMH;
    }
    if (sw->nlane > 0) {
      cs->lane_of[i] = sw->lane[x.l];
    }
  }
  /* HEADWAY: line i was i h behind the first line's front axle as it entered */
  for (int i = 1; i < cs->ntraffic && sw->nhead > 0; i++) {
    cs->tr[i].entry_time = cs->tr[0].entry_time + i * sw->head[x.h] / cs->tr[i].speed;
  }
  if (sw->nclass > 0) {
    psg_road *r = &cs->road;
    /* the step's *ROAD's wheel tracks, or (none, or not ISO) the default */
    double tw = cs->has_road && r->type == GDR_ROAD_ISO ? r->track_width : -1.0;
    cs->has_road = 1;
    memset(r, 0, sizeof *r);
    r->track_width = tw;
    if (sw->cls[ic] == 'S') {
      snprintf(r->name, sizeof r->name, "SMOOTH");
      r->type = GDR_ROAD_SMOOTH;
    } else {
      snprintf(r->name, sizeof r->name, "ISO_%c", sw->cls[ic]);
      r->type = GDR_ROAD_ISO;
      r->cls = sw->cls[ic];
      r->gd0 = gdr_iso_class_gd0(r->cls);
      r->n1 = sw->n1;
      r->n2 = sw->n2;
    }
  }
  if (cs->has_road && cs->road.type == GDR_ROAD_ISO) {
    cs->road.seed = sw->seed0 + (unsigned long long)ir;
  }
  *group = k / sw->nreal;
  *real = ir;
}

int psg_sweep_check(const gdr_deck *d, const psg_spec *sp,
                    int (*check)(const gdr_deck *d, int file, int line, const psg_spec *cs))
{
  const psg_sweep *sw = &sp->sweep;
  const int line = sw->line_speed     ? sw->line_speed
                   : sw->line_vehicle ? sw->line_vehicle
                   : sw->line_head    ? sw->line_head
                   : sw->line_lane    ? sw->line_lane
                                      : d->cards[sw->card].line;
  psg_spec *cs = malloc(sizeof *cs);
  GDR_CHECK(cs, GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory");
  int rc = 0;
  for (long k = 0; k < sw->ncase && rc == 0; k += sw->nreal) {
    long g;
    int r;
    /* the interval depends on the vehicle, speed, headway and lane, not on the road */
    if (case_index(sw, k).c > 0) {
      continue;
    }
    psg_sweep_case(sp, k, cs, &g, &r);
    rc = check(d, sw->file, line, cs);
  }
  free(cs);
  return rc;
}

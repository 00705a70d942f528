/* sweep_output.c — the files and printed summary of a *PASSAGE SWEEP step: sweep.csv (a row per
 * case: its speed, road and lane, the DAF of every monitored quantity, every extreme with its
 * element and surface, the smallest tyre force and the contact losses), sweep_stats.csv (per
 * group of cases that differ in the road realisation only: mean, standard deviation, CoV and
 * 95th percentile of each of them) and extremes.csv over all cases with the case of each. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "girder/csv.h"
#include "girder/error.h"
#include "girder/timing.h"
#include "girder/units.h"
#include "girder/vbi_output.h"
#include "passage_fatigue.h"
#include "passage_sweep.h"

static const char *const comp_name[7] = {"sxx", "syy", "szz", "sxy", "syz", "sxz", "mises"};
static const char *const kind_name[2] = {"max", "min"};
static const char *const surf_name[3] = {"top", "mid", "bottom"};

typedef struct sweep_ctx {
  const gdr_model *m;
  const psg_spec *sp;
  const psg_result *r;
  const psg_sweep_result *sw;
} sweep_ctx;

/* the counted monitors and the set of *FATIGUE (their damage per case is a quantity too) */
static int nfat_cols(const sweep_ctx *o)
{
  return o->sp->fat.on ? o->r->nfat_mon + (o->sp->fat.elset >= 0) : 0;
}

/* the quantities of a case that the statistics summarise: q < ndaf a DAF, then the DAF of the
 * peak sigma_x, the extremes' values, the smallest tyre force, the damage at each counted
 * monitor and the largest of the set */
static int nquantity(const sweep_ctx *o)
{
  return o->sw->ndaf + (o->sp->envelope ? 1 + PSG_NEXTREME : 0) + 1 + nfat_cols(o);
}

static double quantity(const sweep_ctx *o, long k, int q, char *name, size_t len,
                       const char **unit)
{
  const psg_sweep_result *sw = o->sw;
  const psg_case_row *row = &sw->row[k];
  *unit = "-";
  if (q < sw->ndaf) {
    snprintf(name, len, "daf_%s_%s", sw->dafname[q].name, sw->dafname[q].qty);
    return sw->daf[(size_t)k * sw->ndaf + q];
  }
  q -= sw->ndaf;
  if (!o->sp->envelope) {
    q += 1 + PSG_NEXTREME; /* no sigma_x DAF nor extremes without the envelope */
  }
  if (q == 0) {
    snprintf(name, len, "daf_sx_peak");
    return row->daf_s;
  }
  if (q <= PSG_NEXTREME) {
    const psg_extreme *e = &row->ex[q - 1];
    snprintf(name, len, "%s_%s", comp_name[e->comp], kind_name[e->kind]);
    *unit = "pa";
    return e->v;
  }
  q -= PSG_NEXTREME + 1;
  if (q == 0) {
    snprintf(name, len, "min_force");
    *unit = "n";
    return row->min_force;
  }
  q -= 1;
  if (q < o->r->nfat_mon) {
    snprintf(name, len, "damage_%s", o->sp->mon[o->r->fat_mon[q]].name);
    return row->mon_damage[q];
  }
  snprintf(name, len, "damage_max");
  return row->damage_max;
}

static int case_fields(gdr_csv *w, const sweep_ctx *o, const psg_case_row *row)
{
  GDR_CALL(gdr_csv_double(w, row->speed_kmh));
  GDR_CALL(gdr_csv_str(w, row->road));
  char seed[24] = "";
  if (row->random_road) {
    snprintf(seed, sizeof seed, "%llu", row->seed);
  }
  GDR_CALL(gdr_csv_str(w, seed));
  GDR_CALL(gdr_csv_str(w, o->sp->lane[row->lane].name));
  return 0;
}

/* a sweep's case: its vehicle and headway (empty when the sweep has no HEADWAY line) */
static int sweep_case_fields(gdr_csv *w, const psg_case_row *row)
{
  GDR_CALL(gdr_csv_str(w, row->vehicle));
  return row->headway >= 0.0 ? gdr_csv_double(w, row->headway) : gdr_csv_str(w, "");
}

/* a case's sigma_x DAF and extremes with their elements and surfaces */
static int case_extremes(gdr_csv *w, const sweep_ctx *o, const psg_case_row *row)
{
  GDR_CALL(gdr_csv_double(w, row->daf_s));
  for (int i = 0; i < PSG_NEXTREME; i++) {
    GDR_CALL(gdr_csv_double(w, row->ex[i].v));
    GDR_CALL(gdr_csv_int(w, o->m->elems[row->ex[i].elem].id));
    GDR_CALL(gdr_csv_str(w, surf_name[row->ex[i].surf]));
  }
  return 0;
}

/* a case's row: sweep.csv (case, group, speed, road, seed, lane, vehicle, headway,
 * realisation) or lorries.csv
 * (lorry, type, speed, road, seed, lane, gross weight), then the quantities */
static int sweep_rows(gdr_csv *w, const void *arg)
{
  const sweep_ctx *o = arg;
  const psg_sweep_result *sw = o->sw;
  const int stream = o->sp->stream.on;
  for (long k = 0; k < sw->ncase; k++) {
    const psg_case_row *row = &sw->row[k];
    GDR_CALL(gdr_csv_int(w, k + 1));
    if (stream && !psg_by_type(o->sp)) { /* an event: its lorries and when the first enters */
      GDR_CALL(gdr_csv_int(w, row->nlorry));
      GDR_CALL(gdr_csv_double(w, row->t_entry));
    }
    if (stream) {
      GDR_CALL(gdr_csv_str(w, o->sp->stream.type[row->type].name));
    } else {
      GDR_CALL(gdr_csv_int(w, row->group + 1));
    }
    GDR_CALL(case_fields(w, o, row));
    if (stream) {
      GDR_CALL(gdr_csv_double(w, row->gross_kn));
    } else {
      GDR_CALL(sweep_case_fields(w, row));
      GDR_CALL(gdr_csv_int(w, row->real));
    }
    GDR_CALL(gdr_csv_doubles(w, sw->ndaf, sw->daf + (size_t)k * sw->ndaf));
    if (o->sp->envelope) {
      GDR_CALL(case_extremes(w, o, row));
    }
    GDR_CALL(gdr_csv_double(w, row->min_force));
    GDR_CALL(gdr_csv_int(w, row->contact_lost));
    GDR_CALL(gdr_csv_int(w, row->steps));
    for (int q = 0; q < nfat_cols(o); q++) {
      GDR_CALL(gdr_csv_double(w, q < o->r->nfat_mon ? row->mon_damage[q] : row->damage_max));
    }
    GDR_CALL(gdr_csv_endrow(w));
  }
  return 0;
}

/* the header of sweep_rows' table into a malloc'd string */
static char *sweep_header(const sweep_ctx *o)
{
  const psg_sweep_result *sw = o->sw;
  size_t len = 512 + (size_t)(sw->ndaf + PSG_MAXMON) * (GDR_NAME_LEN + 24) + PSG_NEXTREME * 64;
  char *h = malloc(len);
  if (!h) {
    return NULL;
  }
  int n = snprintf(h, len, "%s",
                   !o->sp->stream.on  ? "case,group,speed_kmh,road,seed,lane,vehicle,headway_m,realisation"
                   : psg_by_type(o->sp) ? "lorry,type,speed_kmh,road,seed,lane,gross_weight_kn"
                                        : "event,lorries,t_s,type,speed_kmh,road,seed,lane,"
                                          "gross_weight_kn");
  for (int q = 0; q < sw->ndaf; q++) {
    n += snprintf(h + n, len - (size_t)n, ",daf_%s_%s", sw->dafname[q].name, sw->dafname[q].qty);
  }
  if (o->sp->envelope) {
    n += snprintf(h + n, len - (size_t)n, ",daf_sx_peak");
  }
  for (int i = 0; i < PSG_NEXTREME && o->sp->envelope; i++) {
    const psg_extreme *e = &sw->row[0].ex[i];
    const char *c = comp_name[e->comp], *k = kind_name[e->kind];
    n +=
        snprintf(h + n, len - (size_t)n, ",%s_%s_pa,%s_%s_element,%s_%s_surface", c, k, c, k, c, k);
  }
  n += snprintf(h + n, len - (size_t)n, ",min_force_n,contact_lost,steps");
  for (int q = 0; q < nfat_cols(o); q++) {
    n += snprintf(h + n, len - (size_t)n, ",damage_%s",
                  q < o->r->nfat_mon ? o->sp->mon[o->r->fat_mon[q]].name : "max");
  }
  return h;
}

/* one group's statistics rows: its leading fields, then per quantity n, mean, sd, CoV, p95 */
static int group_rows(gdr_csv *w, const sweep_ctx *o, const long *idx, int n, double *x)
{
  const psg_sweep_result *sw = o->sw;
  const psg_case_row *first = &sw->row[idx[0]];
  for (int q = 0; q < nquantity(o); q++) {
    char name[GDR_NAME_LEN + 32];
    const char *unit = "-";
    for (int i = 0; i < n; i++) {
      x[i] = quantity(o, idx[i], q, name, sizeof name, &unit);
    }
    double st[4];
    gdr_vbi_stats(n, x, &st[0], &st[1], &st[2], &st[3]);
    if (psg_by_type(o->sp)) {
      GDR_CALL(gdr_csv_str(w, o->sp->stream.type[first->type].name));
    } else if (o->sp->stream.on) {
      GDR_CALL(gdr_csv_int(w, first->nlorry));
    } else {
      GDR_CALL(gdr_csv_int(w, first->group + 1));
      GDR_CALL(case_fields(w, o, first));
      GDR_CALL(sweep_case_fields(w, first));
    }
    GDR_CALL(gdr_csv_int(w, n));
    GDR_CALL(gdr_csv_str(w, name));
    GDR_CALL(gdr_csv_str(w, unit));
    GDR_CALL(gdr_csv_doubles(w, 4, st));
    GDR_CALL(gdr_csv_endrow(w));
  }
  return 0;
}

/* one row per group (a sweep's vehicle, speed, headway, class and lane; a stream's lorry type)
 * and quantity; a
 * stream's type without lorries has none */
static int stats_rows(gdr_csv *w, const void *arg)
{
  const sweep_ctx *o = arg;
  const psg_sweep_result *sw = o->sw;
  long *idx = malloc(sizeof(long) * (size_t)sw->ncase);
  double *x = malloc(sizeof(double) * (size_t)sw->ncase);
  int rc = 0;
  GDR_CHECK_GOTO(rc, done, idx && x, GDR_ERR_NOMEM, "statistics: out of memory");
  for (long g = 0; g < sw->ngroup && rc == 0; g++) {
    int n = 0;
    for (long k = 0; k < sw->ncase; k++) {
      if (sw->row[k].group == g) {
        idx[n++] = k;
      }
    }
    if (n > 0) {
      rc = group_rows(w, o, idx, n, x);
    }
  }
done:
  free(idx);
  free(x);
  return rc;
}

/* the extremes over all cases, each with its case and its time in that case's crossing */
static int extreme_rows(gdr_csv *w, const void *arg)
{
  const sweep_ctx *o = arg;
  for (int i = 0; i < PSG_NEXTREME; i++) {
    const psg_extreme *e = &o->r->ex[i];
    const psg_case_row *row = &o->sw->row[e->it];
    GDR_CALL(gdr_csv_str(w, comp_name[e->comp]));
    GDR_CALL(gdr_csv_str(w, kind_name[e->kind]));
    GDR_CALL(gdr_csv_double(w, e->v));
    GDR_CALL(gdr_csv_int(w, o->m->elems[e->elem].id));
    GDR_CALL(gdr_csv_str(w, surf_name[e->surf]));
    GDR_CALL(gdr_csv_int(w, e->it + 1));
    /* the case's own extreme is this one (same value at the same row) but for ties */
    const psg_extreme *ce = &row->ex[i];
    if (ce->elem == e->elem && ce->surf == e->surf && ce->v == e->v) {
      GDR_CALL(gdr_csv_double(w, row->t_ex[i]));
    } else {
      GDR_CALL(gdr_csv_str(w, ""));
    }
    GDR_CALL(gdr_csv_doubles(w, 3, e->c));
    GDR_CALL(gdr_csv_endrow(w));
  }
  return 0;
}

/* damage_types.csv: a stream's damage by lorry type at each counted monitor and at the worst
 * element surfaces of the set (hotspots.csv's), with the type's share of it */
static int type_rows(gdr_csv *w, const void *arg)
{
  const sweep_ctx *o = arg;
  const psg_stream *st = &o->sp->stream;
  const psg_result *r = o->r;
  const psg_sweep_result *sw = o->sw;
  long *order = o->sp->fat.elset >= 0 ? psg_fatigue_worst_order(r) : NULL;
  GDR_CHECK(order || o->sp->fat.elset < 0, GDR_ERR_NOMEM, "damage_types.csv: out of memory");
  const int nhot = order ? (int)(r->nfat < o->sp->fat.nhot ? r->nfat : o->sp->fat.nhot) : 0;
  int rc = 0;
  for (int t = 0; t < st->ntypes; t++) {
    long n = 0;
    for (long k = 0; k < sw->ncase; k++) {
      n += sw->row[k].type == t;
    }
    for (int j = 0; j < r->nfat_mon + nhot; j++) {
      const int mon = j < r->nfat_mon;
      const long s = mon ? 0 : order[j - r->nfat_mon];
      const psg_monitor *pm = mon ? &o->sp->mon[r->fat_mon[j]] : NULL;
      const double d = mon ? sw->mon_damage_type[j][t] : sw->fat_damage_type[(size_t)t * r->nfat + s];
      const double all = mon ? r->mon_damage[j] : r->fat_damage[s];
      GDR_CALL_GOTO(rc, done, gdr_csv_str(w, st->type[t].name));
      GDR_CALL_GOTO(rc, done, gdr_csv_int(w, n));
      GDR_CALL_GOTO(rc, done, gdr_csv_str(w, mon ? pm->name : ""));
      GDR_CALL_GOTO(rc, done, gdr_csv_int(w, o->m->elems[mon ? pm->index : r->fat_elem[s]].id));
      GDR_CALL_GOTO(rc, done, gdr_csv_str(w, surf_name[mon ? pm->surface : r->fat_surf[s]]));
      GDR_CALL_GOTO(rc, done, gdr_csv_double(w, d));
      GDR_CALL_GOTO(rc, done, gdr_csv_double(w, psg_fatigue_life(&o->sp->fat, d)));
      GDR_CALL_GOTO(rc, done, gdr_csv_double(w, all > 0.0 ? d / all : 0.0));
      GDR_CALL_GOTO(rc, done, gdr_csv_endrow(w));
    }
  }
done:
  free(order);
  return rc;
}

/* event_lorries.csv: every lorry of every event, its entry after the event's first and in the
 * stream */
static int event_lorry_rows(gdr_csv *w, const void *arg)
{
  const sweep_ctx *o = arg;
  const psg_stream *st = &o->sp->stream;
  for (long k = 0; k < st->ncluster; k++) {
    const double t0 = st->traffic->lorry[st->cluster[k]].entry_time;
    for (long i = st->cluster[k]; i < st->cluster[k + 1]; i++) {
      const gdr_lorry *l = &st->traffic->lorry[i];
      double gross = 0.0;
      for (int a = 0; a < l->naxles; a++) {
        gross += l->load[a] * 1e-3;
      }
      GDR_CALL(gdr_csv_int(w, k + 1));
      GDR_CALL(gdr_csv_int(w, i + 1));
      GDR_CALL(gdr_csv_str(w, st->type[l->type].name));
      GDR_CALL(gdr_csv_str(w, o->sp->lane[l->lane].name));
      double v[4] = {l->speed * GDR_KMH, l->entry_time - t0, l->entry_time, gross};
      GDR_CALL(gdr_csv_doubles(w, 4, v));
      GDR_CALL(gdr_csv_endrow(w));
    }
  }
  return 0;
}

int psg_sweep_write(const char *dir, const gdr_model *m, const psg_spec *sp, const psg_result *r,
                    const psg_sweep_result *sw)
{
  const sweep_ctx o = {m, sp, r, sw};
  const int stream = sp->stream.on;
  char *h = sweep_header(&o);
  GDR_CHECK(h, GDR_ERR_NOMEM, "sweep.csv: out of memory");
  /* a stream's speeds to every digit, so that a lorry can be run again as a *PASSAGE */
  const int alone = psg_by_type(sp);
  int rc = psg_write_csv(dir, !stream ? "sweep.csv" : (alone ? "lorries.csv" : "events.csv"), h,
                         stream ? 17 : 0, sweep_rows, &o);
  free(h);
  GDR_CALL(rc);
  GDR_CALL(psg_write_csv(dir, stream ? "traffic_stats.csv" : "sweep_stats.csv",
                         !stream ? "group,speed_kmh,road,seed,lane,vehicle,headway_m,cases,quantity,unit,"
                                   "mean,sd,cov,p95"
                         : alone ? "type,lorries,quantity,unit,mean,sd,cov,p95"
                                 : "lorries_together,events,quantity,unit,mean,sd,cov,p95",
                         0, stats_rows, &o));
  if (stream && !alone) {
    GDR_CALL(psg_write_csv(dir, "event_lorries.csv",
                           "event,lorry,type,lane,speed_kmh,entry_s,t_s,gross_weight_kn", 17,
                           event_lorry_rows, &o));
  }
  if (sp->envelope) {
    GDR_CALL(psg_write_csv(dir, "extremes.csv",
                           "quantity,kind,value_pa,element,surface,case,t_s,x_m,y_m,z_m", 0,
                           extreme_rows, &o));
  }
  if (alone && sp->fat.on) {
    GDR_CALL(psg_write_csv(dir, "damage_types.csv",
                           "type,lorries,monitor,element,surface,damage,damage_life,share", 17,
                           type_rows, &o));
  }
  return 0;
}

void psg_sweep_report(const gdr_model *m, const psg_spec *sp, const psg_result *r,
                      const psg_sweep_result *sw, FILE *log)
{
  const psg_sweep *s = &sp->sweep;
  if (sp->stream.on) {
    const psg_stream *st = &sp->stream;
    fprintf(log, "  traffic: %ld lorries on lane", st->traffic->n);
    for (int l = 0; l < sp->nlanes; l++) {
      fprintf(log, "%s %s", l ? "," : "", sp->lane[l].name);
    }
    if (psg_by_type(sp)) {
      fprintf(log, ", each crossing alone, on one set-up:");
    } else {
      long most = 0;
      for (long k = 0; k < st->ncluster; k++) {
        most = st->cluster[k + 1] - st->cluster[k] > most ? st->cluster[k + 1] - st->cluster[k]
                                                          : most;
      }
      fprintf(log, ", %s in %ld crossings (up to %ld lorries together), on one set-up:",
              st->model == PSG_STREAM_WIM ? "at their recorded times" : "a Poisson stream",
              st->ncluster, most);
    }
    for (int t = 0; t < sp->stream.ntypes; t++) {
      long n = 0;
      for (long i = 0; i < st->traffic->n; i++) {
        n += st->traffic->lorry[i].type == t;
      }
      fprintf(log, "%s %ld %s", t ? "," : "", n, sp->stream.type[t].name);
    }
    fputc('\n', log);
  } else {
    fprintf(log,
            "  sweep: %ld crossings (%d vehicle(s) x %d speed(s) x %d headway(s) x %d road "
            "class(es) x %d lane(s) x %d realisation(s)) on one set-up\n",
            sw->ncase, s->nveh > 0 ? s->nveh : 1, s->nspeed > 0 ? s->nspeed : 1,
            s->nhead > 0 ? s->nhead : 1, s->nclass > 0 ? s->nclass : 1,
            s->nlane > 0 ? s->nlane : 1, s->nreal);
  }
  for (int i = 0; i < PSG_NEXTREME && sp->envelope; i++) {
    const psg_extreme *e = &r->ex[i];
    if (e->comp != 0 && e->comp != 5 && e->comp != 6) {
      continue; /* sigma_x, tau_xz and von Mises only */
    }
    if (psg_extreme_zero(r->ex, e->comp)) {
      if (e->kind == 0) {
        fprintf(log, "  %-5s 0 in every element at every step (no element of the mesh carries it)\n",
                comp_name[e->comp]);
      }
      continue;
    }
    const psg_case_row *row = &sw->row[e->it];
    fprintf(log,
            "  %-5s %s %9.4g MPa at element %d (%s; x %.2f, y %.2f, z %.2f m) in %s %d (%s%s%.4g "
            "km/h, road %s, lane %s)\n",
            comp_name[e->comp], kind_name[e->kind], e->v * 1e-6, m->elems[e->elem].id,
            surf_name[e->surf], e->c[0], e->c[1], e->c[2],
            !sp->stream.on ? "case" : (psg_by_type(sp) ? "lorry" : "event"),
            e->it + 1, sp->stream.on ? sp->stream.type[row->type].name : "",
            sp->stream.on ? " at " : "", row->speed_kmh, row->road, sp->lane[row->lane].name);
  }
  for (int q = 0; q < sw->ndaf; q++) {
    long best = 0;
    for (long k = 1; k < sw->ncase; k++) {
      if (sw->daf[(size_t)k * sw->ndaf + q] > sw->daf[(size_t)best * sw->ndaf + q]) {
        best = k;
      }
    }
    fprintf(log, "  DAF %s %s: largest %.4f in %s %ld (%.4g km/h, road %s)\n",
            sw->dafname[q].name, sw->dafname[q].qty, sw->daf[(size_t)best * sw->ndaf + q],
            !sp->stream.on ? "case" : (psg_by_type(sp) ? "lorry" : "event"), best + 1,
            sw->row[best].speed_kmh, sw->row[best].road);
  }
  double tmin = HUGE_VAL, tmax = 0.0;
  for (long k = 0; k < sw->ncase; k++) {
    tmin = fmin(tmin, sw->row[k].wall_s);
    tmax = fmax(tmax, sw->row[k].wall_s);
  }
  fprintf(log,
          "  time [s]: setup %.3f (once), crossings %.3f (%.3f ... %.3f each); peak memory %.1f "
          "MiB\n",
          r->t_setup, sw->t_cases, tmin, tmax, gdr_timing_peak_rss_mib());
  if (sw->resumed > 0) {
    fprintf(log, "  --resume: %ld of the %ld %s from the partial results of the run before\n",
            sw->resumed, sw->ncase, sp->stream.on ? "crossings" : "cases");
  }
}

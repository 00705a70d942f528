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
#include "girder/vbi_output.h"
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

/* the quantities of a case that sweep_stats.csv summarises: q < ndaf a DAF, then the DAF of
 * the peak sigma_x, the extremes' values, the smallest tyre force */
static int nquantity(const psg_sweep_result *sw)
{
  return sw->ndaf + 1 + PSG_NEXTREME + 1;
}

static double quantity(const psg_sweep_result *sw, long k, int q, char *name, size_t len,
                       const char **unit)
{
  const psg_case_row *row = &sw->row[k];
  if (q < sw->ndaf) {
    snprintf(name, len, "daf_%s_%s", sw->dafname[q].name, sw->dafname[q].qty);
    *unit = "-";
    return sw->daf[(size_t)k * sw->ndaf + q];
  }
  q -= sw->ndaf;
  if (q == 0) {
    snprintf(name, len, "daf_sx_peak");
    *unit = "-";
    return row->daf_s;
  }
  if (q <= PSG_NEXTREME) {
    const psg_extreme *e = &row->ex[q - 1];
    snprintf(name, len, "%s_%s", comp_name[e->comp], kind_name[e->kind]);
    *unit = "pa";
    return e->v;
  }
  snprintf(name, len, "min_force");
  *unit = "n";
  return row->min_force;
}

static int case_fields(gdr_csv *w, const sweep_ctx *o, const psg_case_row *row)
{
  GDR_CALL(gdr_csv_double(w, row->speed_kmh));
  GDR_CALL(gdr_csv_str(w, row->road));
  if (row->random_road) {
    GDR_CALL(gdr_csv_int(w, (long long)row->seed));
  } else {
    GDR_CALL(gdr_csv_str(w, ""));
  }
  GDR_CALL(gdr_csv_str(w, o->sp->lane[row->lane].name));
  return 0;
}

static int sweep_rows(gdr_csv *w, const void *arg)
{
  const sweep_ctx *o = arg;
  const psg_sweep_result *sw = o->sw;
  for (long k = 0; k < sw->ncase; k++) {
    const psg_case_row *row = &sw->row[k];
    GDR_CALL(gdr_csv_int(w, k + 1));
    GDR_CALL(gdr_csv_int(w, row->group + 1));
    GDR_CALL(case_fields(w, o, row));
    GDR_CALL(gdr_csv_int(w, row->real));
    GDR_CALL(gdr_csv_doubles(w, sw->ndaf, sw->daf + (size_t)k * sw->ndaf));
    GDR_CALL(gdr_csv_double(w, row->daf_s));
    for (int i = 0; i < PSG_NEXTREME; i++) {
      GDR_CALL(gdr_csv_double(w, row->ex[i].v));
      GDR_CALL(gdr_csv_int(w, o->m->elems[row->ex[i].elem].id));
      GDR_CALL(gdr_csv_str(w, surf_name[row->ex[i].surf]));
    }
    GDR_CALL(gdr_csv_double(w, row->min_force));
    GDR_CALL(gdr_csv_int(w, row->contact_lost));
    GDR_CALL(gdr_csv_endrow(w));
  }
  return 0;
}

/* sweep.csv's header into a malloc'd string */
static char *sweep_header(const psg_sweep_result *sw)
{
  size_t len = 256 + (size_t)sw->ndaf * (GDR_NAME_LEN + 24) + PSG_NEXTREME * 64;
  char *h = malloc(len);
  if (!h) {
    return NULL;
  }
  int n = snprintf(h, len, "case,group,speed_kmh,road,seed,lane,realisation");
  for (int q = 0; q < sw->ndaf; q++) {
    n += snprintf(h + n, len - (size_t)n, ",daf_%s_%s", sw->dafname[q].name, sw->dafname[q].qty);
  }
  n += snprintf(h + n, len - (size_t)n, ",daf_sx_peak");
  for (int i = 0; i < PSG_NEXTREME; i++) {
    const psg_extreme *e = &sw->row[0].ex[i];
    const char *c = comp_name[e->comp], *k = kind_name[e->kind];
    n +=
        snprintf(h + n, len - (size_t)n, ",%s_%s_pa,%s_%s_element,%s_%s_surface", c, k, c, k, c, k);
  }
  snprintf(h + n, len - (size_t)n, ",min_force_n,contact_lost");
  return h;
}

/* one row per group and quantity */
static int stats_rows(gdr_csv *w, const void *arg)
{
  const sweep_ctx *o = arg;
  const psg_sweep_result *sw = o->sw;
  const int nreal = o->sp->sweep.nreal;
  double *x = malloc(sizeof(double) * (size_t)nreal);
  GDR_CHECK(x, GDR_ERR_NOMEM, "sweep_stats.csv: out of memory");
  int rc = 0;
  for (long k0 = 0; k0 < sw->ncase && rc == 0; k0 += nreal) {
    for (int q = 0; q < nquantity(sw) && rc == 0; q++) {
      char name[GDR_NAME_LEN + 32];
      const char *unit = "-";
      for (int i = 0; i < nreal; i++) {
        x[i] = quantity(sw, k0 + i, q, name, sizeof name, &unit);
      }
      double st[4];
      gdr_vbi_stats(nreal, x, &st[0], &st[1], &st[2], &st[3]);
      GDR_CALL_GOTO(rc, done, gdr_csv_int(w, sw->row[k0].group + 1));
      GDR_CALL_GOTO(rc, done, case_fields(w, o, &sw->row[k0]));
      GDR_CALL_GOTO(rc, done, gdr_csv_int(w, nreal));
      GDR_CALL_GOTO(rc, done, gdr_csv_str(w, name));
      GDR_CALL_GOTO(rc, done, gdr_csv_str(w, unit));
      GDR_CALL_GOTO(rc, done, gdr_csv_doubles(w, 4, st));
      GDR_CALL_GOTO(rc, done, gdr_csv_endrow(w));
    }
  }
done:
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

int psg_sweep_write(const char *dir, const gdr_model *m, const psg_spec *sp, const psg_result *r,
                    const psg_sweep_result *sw)
{
  const sweep_ctx o = {m, sp, r, sw};
  char *h = sweep_header(sw);
  GDR_CHECK(h, GDR_ERR_NOMEM, "sweep.csv: out of memory");
  int rc = psg_write_csv(dir, "sweep.csv", h, 0, sweep_rows, &o);
  free(h);
  GDR_CALL(rc);
  GDR_CALL(psg_write_csv(dir, "sweep_stats.csv",
                         "group,speed_kmh,road,seed,lane,cases,quantity,unit,mean,sd,cov,p95", 0,
                         stats_rows, &o));
  GDR_CALL(psg_write_csv(dir, "extremes.csv",
                         "quantity,kind,value_pa,element,surface,case,t_s,x_m,y_m,z_m", 0,
                         extreme_rows, &o));
  return 0;
}

void psg_sweep_report(const gdr_model *m, const psg_spec *sp, const psg_result *r,
                      const psg_sweep_result *sw, FILE *log)
{
  const psg_sweep *s = &sp->sweep;
  fprintf(log,
          "  sweep: %ld crossings (%d speed(s) x %d road class(es) x %d lane(s) x %d "
          "realisation(s)) on one set-up\n",
          sw->ncase, s->nspeed > 0 ? s->nspeed : 1, s->nclass > 0 ? s->nclass : 1,
          s->nlane > 0 ? s->nlane : 1, s->nreal);
  for (int i = 0; i < PSG_NEXTREME; i++) {
    const psg_extreme *e = &r->ex[i];
    if (e->comp != 0 && e->comp != 5 && e->comp != 6) {
      continue; /* sigma_x, tau_xz and von Mises only */
    }
    const psg_case_row *row = &sw->row[e->it];
    fprintf(log,
            "  %-5s %s %9.4g MPa at element %d (%s; x %.2f, y %.2f, z %.2f m) in case %d (%.4g "
            "km/h, road %s, lane %s)\n",
            comp_name[e->comp], kind_name[e->kind], e->v * 1e-6, m->elems[e->elem].id,
            surf_name[e->surf], e->c[0], e->c[1], e->c[2], e->it + 1, row->speed_kmh, row->road,
            sp->lane[row->lane].name);
  }
  for (int q = 0; q < sw->ndaf; q++) {
    long best = 0;
    for (long k = 1; k < sw->ncase; k++) {
      if (sw->daf[(size_t)k * sw->ndaf + q] > sw->daf[(size_t)best * sw->ndaf + q]) {
        best = k;
      }
    }
    fprintf(log, "  DAF %s %s: largest %.4f in case %ld (%.4g km/h, road %s)\n",
            sw->dafname[q].name, sw->dafname[q].qty, sw->daf[(size_t)best * sw->ndaf + q], best + 1,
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
}

/* vbi_output.c — CSV tables of VBI steps and sweeps: history, summary, per-case sweep rows and
 * per-group statistics (mean, std, CoV, 95th percentile by Hyndman–Fan type 7). */
#include "girder/vbi_output.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "girder/csv.h"
#include "girder/error.h"

static int cmp_double(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

void gdr_vbi_stats(int n, double *x, double *mean, double *std, double *cov, double *p95)
{
  double s = 0.0;
  for (int i = 0; i < n; i++) {
    s += x[i];
  }
  double m = n > 0 ? s / n : NAN, v = 0.0;
  for (int i = 0; i < n; i++) {
    v += (x[i] - m) * (x[i] - m);
  }
  *mean = m;
  *std = n > 1 ? sqrt(v / (n - 1)) : 0.0;
  *cov = m != 0.0 ? *std / m : NAN;
  if (n == 0) {
    *p95 = NAN;
    return;
  }
  qsort(x, (size_t)n, sizeof(double), cmp_double);
  double h = 0.95 * (n - 1);
  int lo = (int)floor(h);
  int hi = lo + 1 < n ? lo + 1 : lo;
  *p95 = x[lo] + (h - lo) * (x[hi] - x[lo]);
}

static void path_in(char *buf, size_t len, const char *dir, const char *name)
{
  snprintf(buf, len, "%s/%s", dir, name);
}

/* commit the table w after its rows were written with status rc, or discard it on failure */
static int finish_table(gdr_csv **w, int rc)
{
  if (rc < 0) {
    gdr_csv_abort(w);
    return rc;
  }
  return gdr_csv_close(w);
}

#define ROW_HEADER                                                                             \
  "daf_deflection,daf_moment,daf_acceleration,max_deflection_m,static_deflection_m,"          \
  "max_moment_nm,static_moment_nm,max_acceleration_m_s2,contact_lost"

static void put_result(gdr_csv *w, const gdr_vbi_result *r)
{
  double v[8] = {r->daf_w, r->daf_m, r->daf_a, r->max_w, r->static_w, r->max_m, r->static_m,
                 r->max_a};
  gdr_csv_doubles(w, 8, v);
  gdr_csv_int(w, r->contact_lost);
}

int gdr_vbi_write_road(const char *dir, const char *road, double x0, double dx, long n,
                       const double *z, const double *z2)
{
  char header[4 * GDR_NAME_LEN + 64], path[4096];
  if (z2) {
    snprintf(header, sizeof header, "x_m,elevation_%s_left_m,elevation_%s_right_m", road, road);
  } else {
    snprintf(header, sizeof header, "x_m,elevation_%s_m", road);
  }
  path_in(path, sizeof path, dir, "road.csv");
  gdr_csv *w = NULL;
  GDR_CALL(gdr_csv_open(path, header, &w));
  int rc = 0;
  for (long i = 0; i < n && rc == 0; i++) {
    double v[3] = {x0 + (double)i * dx, z[i], z2 ? z2[i] : 0.0};
    gdr_csv_doubles(w, z2 ? 3 : 2, v);
    rc = gdr_csv_endrow(w);
  }
  return finish_table(&w, rc);
}

int gdr_vbi_write_history(const char *dir, int ntraffic, const char (*vehicle)[GDR_NAME_LEN],
                          const int *naxles, const int *rolls, long nrows, const double *v)
{
  int ncol = 4;
  for (int i = 0; i < ntraffic; i++) {
    ncol += 1 + naxles[i];
  }
  char *header = malloc((size_t)ncol * (2 * GDR_NAME_LEN + 16) + 64);
  GDR_CHECK(header, GDR_ERR_NOMEM, "VBI: no memory");
  int o = sprintf(header, "t_s,w_mid_m,m_mid_nm,a_mid_m_s2");
  for (int i = 0; i < ntraffic; i++) {
    char label[GDR_NAME_LEN + 16];
    int dup = 0;
    for (int k = 0; k < ntraffic; k++) {
      dup += strcmp(vehicle[k], vehicle[i]) == 0;
    }
    if (dup > 1) {
      snprintf(label, sizeof label, "%s_%d", vehicle[i], i + 1);
    } else {
      snprintf(label, sizeof label, "%s", vehicle[i]);
    }
    o += sprintf(header + o, ",x_%s_m", label);
    for (int a = 0; a < naxles[i]; a++) {
      if (rolls && rolls[i]) {
        o += sprintf(header + o, ",fc_%s_%d%c_n", label, a / 2 + 1, a % 2 ? 'R' : 'L');
      } else {
        o += sprintf(header + o, ",fc_%s_%d_n", label, a + 1);
      }
    }
  }
  char path[4096];
  path_in(path, sizeof path, dir, "history.csv");
  gdr_csv *w = NULL;
  int rc = gdr_csv_open(path, header, &w);
  free(header);
  GDR_CALL(rc);
  for (long r = 0; r < nrows && rc == 0; r++) {
    gdr_csv_doubles(w, ncol, v + (size_t)r * (size_t)ncol);
    rc = gdr_csv_endrow(w);
  }
  return finish_table(&w, rc);
}

int gdr_vbi_write_summary(const char *dir, int nrows, const gdr_vbi_row *rows)
{
  char path[4096];
  path_in(path, sizeof path, dir, "summary.csv");
  gdr_csv *w;
  GDR_CALL(gdr_csv_open(path,
                        "speed_kmh,road,seed," ROW_HEADER
                        ",static_acceleration_m_s2,t_max_deflection_s,env_deflection_m,"
                        "x_env_deflection_m,env_moment_nm,x_env_moment_m,env_acceleration_m_s2,"
                        "x_env_acceleration_m,min_contact_force_n,aashto_1_plus_im,"
                        "aashto_1_plus_im_fatigue,aashto_1_plus_im_deck_joints",
                        &w));
  int rc = 0;
  for (int i = 0; i < nrows && rc == 0; i++) {
    const gdr_vbi_row *row = &rows[i];
    const gdr_vbi_result *r = &row->res;
    gdr_csv_double(w, row->speed_kmh);
    gdr_csv_str(w, row->road);
    gdr_csv_int(w, (long long)row->seed);
    put_result(w, r);
    double v[13] = {r->static_a, r->t_max_w, r->env_w, r->x_env_w, r->env_m, r->x_env_m,
                    r->env_a, r->x_env_a, r->min_force, GDR_AASHTO_IM_OTHER,
                    GDR_AASHTO_IM_FATIGUE, GDR_AASHTO_IM_DECK_JOINTS, 0};
    gdr_csv_doubles(w, 12, v);
    rc = gdr_csv_endrow(w);
  }
  return finish_table(&w, rc);
}

/* sweep.csv: one row per case */
static int write_sweep_rows(const char *dir, int nrows, const gdr_vbi_row *rows)
{
  char path[4096];
  path_in(path, sizeof path, dir, "sweep.csv");
  gdr_csv *w;
  GDR_CALL(gdr_csv_open(path,
                        "speed_kmh,road,seed,realisation,mass_factor,damping,headway_m," ROW_HEADER,
                        &w));
  int rc = 0;
  for (int i = 0; i < nrows && rc == 0; i++) {
    const gdr_vbi_row *row = &rows[i];
    gdr_csv_double(w, row->speed_kmh);
    gdr_csv_str(w, row->road);
    gdr_csv_int(w, (long long)row->seed);
    gdr_csv_int(w, row->realisation);
    double v[3] = {row->mass_factor, row->damping, row->headway};
    gdr_csv_doubles(w, 3, v);
    put_result(w, &row->res);
    rc = gdr_csv_endrow(w);
  }
  return finish_table(&w, rc);
}

/* sweep_stats.csv: statistics of each group of nreal consecutive rows */
static int write_sweep_stats(const char *dir, int nrows, const gdr_vbi_row *rows, int nreal)
{
  char path[4096];
  path_in(path, sizeof path, dir, "sweep_stats.csv");
  static const char *q[4] = {"daf_deflection", "daf_moment", "daf_acceleration",
                             "max_acceleration_m_s2"};
  char header[2048];
  int o = snprintf(header, sizeof header, "speed_kmh,road,mass_factor,damping,headway_m,n");
  for (int k = 0; k < 4; k++) {
    o += snprintf(header + o, sizeof header - (size_t)o, ",%s_mean,%s_std,%s_cov,%s_p95", q[k],
                  q[k], q[k], q[k]);
  }
  o += snprintf(header + o, sizeof header - (size_t)o, ",contact_lost_cases");
  gdr_csv *w;
  GDR_CALL(gdr_csv_open(path, header, &w));
  double vals[4][1024];
  int n = nreal < 1024 ? nreal : 1024;
  int rc = 0;
  for (int g = 0; g + nreal <= nrows && rc == 0; g += nreal) {
    const gdr_vbi_row *row = &rows[g];
    int lost = 0;
    for (int i = 0; i < n; i++) {
      const gdr_vbi_result *r = &rows[g + i].res;
      vals[0][i] = r->daf_w;
      vals[1][i] = r->daf_m;
      vals[2][i] = r->daf_a;
      vals[3][i] = r->max_a;
      lost += r->contact_lost > 0;
    }
    gdr_csv_double(w, row->speed_kmh);
    gdr_csv_str(w, row->road);
    double v[3] = {row->mass_factor, row->damping, row->headway};
    gdr_csv_doubles(w, 3, v);
    gdr_csv_int(w, n);
    for (int k = 0; k < 4; k++) {
      double st[4];
      gdr_vbi_stats(n, vals[k], &st[0], &st[1], &st[2], &st[3]);
      gdr_csv_doubles(w, 4, st);
    }
    gdr_csv_int(w, lost);
    rc = gdr_csv_endrow(w);
  }
  return finish_table(&w, rc);
}

int gdr_vbi_write_sweep(const char *dir, int nrows, const gdr_vbi_row *rows, int nreal)
{
  GDR_CALL(write_sweep_rows(dir, nrows, rows));
  GDR_CALL(write_sweep_stats(dir, nrows, rows, nreal));
  return 0;
}

/* passage_sweep.c — a *PASSAGE step with a *PASSAGE SWEEP: one set-up (psg_setup: lanes,
 * correction fields, modal and correction stress fields), then every case's crossing
 * (psg_crossing) on it in case order, each folded into its row (DAFs, extremes, contact), the
 * envelope over the cases (with the case of every extreme) and, with *FATIGUE, the damage and
 * cycles summed over the cases (each case one crossing). */
#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

#include "girder/error.h"
#include "girder/progress.h"
#include "girder/threads.h"
#include "girder/timing.h"
#include "passage_fatigue.h"
#include "passage_internal.h"
#include "passage_sweep.h"
#include "passage_work.h"

void psg_sweep_result_free(psg_sweep_result **sw)
{
  if (!sw || !*sw) {
    return;
  }
  free((*sw)->row);
  free((*sw)->dafname);
  free((*sw)->daf);
  free((*sw)->dyn);
  free((*sw)->fat_damage_type);
  free(*sw);
  *sw = NULL;
}

/* the envelope over the cases so far (row order, as psg_result's) */
typedef struct sweep_env {
  double *mx, *mn, *mis_mx, *mis_mn;
  int *imx, *imn, *mis_imx, *mis_imn; /* the case of each [-] */
  /* *FATIGUE: the sums over the cases */
  long nfat;
  int *fat_elem, *fat_surf;
  double *fat_damage, *fat_cycles;
  double mon_damage[PSG_MAXMON];
  gdr_cycles mon_cycles[PSG_MAXMON];
} sweep_env;

static void env_free(sweep_env *e)
{
  void *a[] = {e->mx,      e->mn,      e->mis_mx,   e->mis_mn,   e->imx,        e->imn,
               e->mis_imx, e->mis_imn, e->fat_elem, e->fat_surf, e->fat_damage, e->fat_cycles};
  for (size_t i = 0; i < sizeof a / sizeof a[0]; i++) {
    free(a[i]);
  }
  for (int j = 0; j < PSG_MAXMON; j++) {
    free(e->mon_cycles[j].range);
    free(e->mon_cycles[j].mean);
    free(e->mon_cycles[j].count);
  }
  memset(e, 0, sizeof *e);
}

static int env_alloc(int nrow, sweep_env *e)
{
  size_t n = (size_t)nrow + 1, ng = (size_t)nrow / 6 + 1;
  e->mx = malloc(sizeof(double) * n);
  e->mn = malloc(sizeof(double) * n);
  e->mis_mx = malloc(sizeof(double) * ng);
  e->mis_mn = malloc(sizeof(double) * ng);
  e->imx = calloc(n, sizeof(int));
  e->imn = calloc(n, sizeof(int));
  e->mis_imx = calloc(ng, sizeof(int));
  e->mis_imn = calloc(ng, sizeof(int));
  GDR_CHECK(e->mx && e->mn && e->mis_mx && e->mis_mn && e->imx && e->imn && e->mis_imx &&
                e->mis_imn,
            GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory for the envelope of %d rows", nrow);
  return 0;
}

/* case k's envelope r into e: a strictly larger maximum (smaller minimum) takes the case, so a
 * tie keeps the earliest case */
static void env_fold(const psg_result *r, long k, sweep_env *e)
{
  for (int i = 0; i < r->nrow; i++) {
    if (k == 0 || r->env_max[i] > e->mx[i]) {
      e->mx[i] = r->env_max[i];
      e->imx[i] = (int)k;
    }
    if (k == 0 || r->env_min[i] < e->mn[i]) {
      e->mn[i] = r->env_min[i];
      e->imn[i] = (int)k;
    }
  }
  for (int g = 0; g < r->nrow / 6; g++) {
    if (k == 0 || r->mis_max[g] > e->mis_mx[g]) {
      e->mis_mx[g] = r->mis_max[g];
      e->mis_imx[g] = (int)k;
    }
    if (k == 0 || r->mis_min[g] < e->mis_mn[g]) {
      e->mis_mn[g] = r->mis_min[g];
      e->mis_imn[g] = (int)k;
    }
  }
}

/* c's cycles appended to the sum s */
static int cycles_append(gdr_cycles *s, const gdr_cycles *c)
{
  if (c->n == 0) {
    return 0;
  }
  long n = s->n + c->n;
  double *a[3] = {s->range, s->mean, s->count};
  const double *b[3] = {c->range, c->mean, c->count};
  for (int q = 0; q < 3; q++) {
    double *p = realloc(a[q], sizeof(double) * (size_t)n);
    GDR_CHECK(p, GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory for %ld cycles", n);
    memcpy(p + s->n, b[q], sizeof(double) * (size_t)c->n);
    a[q] = p;
    s->range = a[0];
    s->mean = a[1];
    s->count = a[2];
  }
  s->n = s->cap = n;
  return 0;
}

/* a stream's lorry's damage added to its type's */
static int fatigue_by_type(const psg_spec *sp, const psg_result *r, long k, psg_sweep_result *sw)
{
  const int t = sw->row[k].type, nt = sp->stream.ntypes;
  if (k == 0) {
    sw->fat_damage_type = calloc((size_t)r->nfat * nt + 1, sizeof(double));
    GDR_CHECK(sw->fat_damage_type, GDR_ERR_NOMEM,
              "*TRAFFIC: out of memory for the damage of %ld element surfaces by lorry type",
              r->nfat);
  }
  for (long s = 0; s < r->nfat; s++) {
    sw->fat_damage_type[(size_t)t * r->nfat + s] += r->fat_damage[s];
  }
  for (int j = 0; j < r->nfat_mon; j++) {
    sw->mon_damage_type[j][t] += r->mon_damage[j];
  }
  return 0;
}

/* case k's counts added to the sums (the same rows and monitors every case) */
static int fatigue_fold(const psg_result *r, long k, sweep_env *e)
{
  if (k == 0) {
    e->nfat = r->nfat;
    size_t n = (size_t)r->nfat + 1;
    e->fat_elem = malloc(sizeof(int) * n);
    e->fat_surf = malloc(sizeof(int) * n);
    e->fat_damage = calloc(n, sizeof(double));
    e->fat_cycles = calloc(n, sizeof(double));
    GDR_CHECK(e->fat_elem && e->fat_surf && e->fat_damage && e->fat_cycles, GDR_ERR_NOMEM,
              "*PASSAGE SWEEP: out of memory for the damage of %ld element surfaces", r->nfat);
    if (r->nfat > 0) { /* none without a set */
      memcpy(e->fat_elem, r->fat_elem, sizeof(int) * (size_t)r->nfat);
      memcpy(e->fat_surf, r->fat_surf, sizeof(int) * (size_t)r->nfat);
    }
  }
  for (long s = 0; s < e->nfat; s++) {
    e->fat_damage[s] += r->fat_damage[s];
    e->fat_cycles[s] += r->fat_cycles[s];
  }
  for (int j = 0; j < r->nfat_mon; j++) {
    e->mon_damage[j] += r->mon_damage[j];
    GDR_CALL(cycles_append(&e->mon_cycles[j], &r->mon_cycles[j]));
  }
  return 0;
}

/* case k's row of sw from its crossing r (summarised) */
static int case_row(const psg_spec *cs, const psg_result *r, long k, long group, int real,
                    psg_sweep_result *sw)
{
  psg_case_row *row = &sw->row[k];
  row->group = group;
  row->real = real;
  row->speed_kmh = cs->tr[0].speed * GDR_KMH;
  row->random_road = cs->has_road && cs->road.type == GDR_ROAD_ISO;
  snprintf(row->road, sizeof row->road, "%s", cs->has_road ? cs->road.name : "SMOOTH");
  row->seed = row->random_road ? cs->road.seed : 0;
  row->lane = cs->lane_of[0];
  snprintf(row->vehicle, sizeof row->vehicle, "%s", cs->veh[0].name);
  row->headway = cs->sweep.on ? psg_sweep_headway(&cs->sweep, k) : -1.0;
  row->min_force = r->min_force;
  row->steps = r->nt;
  row->contact_lost = r->contact_lost;
  row->daf_s = r->daf_s;
  row->type = -1;
  if (cs->stream.on) {
    const psg_stream *st = &cs->stream;
    const gdr_lorry *first = &st->traffic->lorry[st->cluster[k]];
    row->type = first->type;
    row->first_lorry = st->cluster[k];
    row->nlorry = st->cluster[k + 1] - st->cluster[k];
    row->t_entry = first->entry_time;
  }
  row->gross_kn = 0.0;
  for (int i = 0; i < cs->ntraffic; i++) {
    for (int a = 0; a < cs->veh[i].naxles; a++) {
      row->gross_kn += cs->veh[i].static_load[a] * 1e-3;
    }
  }
  row->damage_max = 0.0;
  for (long s = 0; s < r->nfat; s++) {
    row->damage_max = fmax(row->damage_max, r->fat_damage[s]);
  }
  for (int j = 0; j < r->nfat_mon; j++) {
    row->mon_damage[j] = r->mon_damage[j];
  }
  memcpy(row->ex, r->ex, sizeof row->ex);
  for (int i = 0; i < PSG_NEXTREME; i++) {
    row->t_ex[i] = r->t[r->ex[i].it];
  }
  if (k == 0) {
    sw->ndaf = r->ndaf;
    sw->dafname = malloc(sizeof(psg_daf) * ((size_t)r->ndaf + 1));
    sw->daf = malloc(sizeof(double) * ((size_t)sw->ncase * r->ndaf + 1));
    sw->dyn = malloc(sizeof(double) * ((size_t)sw->ncase * r->ndaf + 1));
    GDR_CHECK(sw->dafname && sw->daf && sw->dyn, GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory");
    if (r->ndaf > 0) {
      memcpy(sw->dafname, r->daf, sizeof(psg_daf) * (size_t)r->ndaf);
    }
  }
  GDR_CHECK(r->ndaf == sw->ndaf, GDR_ERR_ARG, "*PASSAGE SWEEP: case %ld has %d DAFs, case 1 %d",
            k + 1, r->ndaf, sw->ndaf);
  for (int q = 0; q < r->ndaf; q++) {
    sw->daf[(size_t)k * sw->ndaf + q] = r->daf[q].daf;
    sw->dyn[(size_t)k * sw->ndaf + q] = r->daf[q].dyn;
  }
  return 0;
}

/* the envelope and the fatigue sums over the cases into r (whose crossing arrays are freed),
 * its time axis the case numbers 1 ... ncase */
static int env_into_result(const psg_spec *sp, long ncase, sweep_env *e, psg_result *r)
{
  r->t = malloc(sizeof(double) * (size_t)ncase);
  r->xfront = calloc((size_t)ncase, sizeof(double));
  GDR_CHECK(r->t && r->xfront, GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory");
  for (long k = 0; k < ncase; k++) {
    r->t[k] = (double)(k + 1);
  }
  r->nt = (int)ncase;
  r->env_max = e->mx;
  r->env_min = e->mn;
  r->env_imax = e->imx;
  r->env_imin = e->imn;
  r->mis_max = e->mis_mx;
  r->mis_min = e->mis_mn;
  r->mis_imax = e->mis_imx;
  r->mis_imin = e->mis_imn;
  e->mx = e->mn = e->mis_mx = e->mis_mn = NULL;
  e->imx = e->imn = e->mis_imx = e->mis_imn = NULL;
  if (!sp->fat.on) {
    return 0;
  }
  r->nfat = e->nfat;
  r->fat_elem = e->fat_elem;
  r->fat_surf = e->fat_surf;
  r->fat_damage = e->fat_damage;
  r->fat_cycles = e->fat_cycles;
  e->fat_elem = e->fat_surf = NULL;
  e->fat_damage = e->fat_cycles = NULL;
  r->nfat_mon = 0;
  for (int k = 0; k < sp->nmon; k++) {
    if (sp->mon[k].kind == PSG_MON_ELEMENT) {
      r->fat_mon[r->nfat_mon] = k;
      r->mon_damage[r->nfat_mon] = e->mon_damage[r->nfat_mon];
      r->mon_cycles[r->nfat_mon] = e->mon_cycles[r->nfat_mon];
      memset(&e->mon_cycles[r->nfat_mon], 0, sizeof e->mon_cycles[0]);
      r->nfat_mon++;
    }
  }
  return 0;
}

/* crossing k on the set-up in w and r: its row, its part of the envelope and of the damage */
static int sweep_case_run(const gdr_model *m, const psg_spec *sp, const gdr_modal_result *modes,
                          long k, psg_spec *cs, work *w, psg_result *r, sweep_env *e,
                          psg_sweep_result *sw)
{
  long group;
  int real;
  double t0 = gdr_timing_now();
  psg_case_of(sp, k, cs, &group, &real);
  GDR_CALL(psg_crossing(m, cs, modes, w, r));
  psg_summarise(m, cs, r);
  GDR_CALL(psg_result_check(m, r));
  GDR_CALL(case_row(cs, r, k, group, real, sw));
  if (sp->envelope) {
    env_fold(r, k, e);
  }
  if (sp->fat.on) {
    GDR_CALL(fatigue_fold(r, k, e));
  }
  if (sp->fat.on && psg_by_type(sp)) {
    GDR_CALL(fatigue_by_type(sp, r, k, sw));
  }
  psg_crossing_free(w, r);
  sw->row[k].wall_s = gdr_timing_now() - t0;
  return 0;
}

/* case k failed: its context on the error chain */
static int case_failed(int rc, const psg_spec *sp, const psg_spec *cs, long k, long ncase)
{
  return gdr_error_push(
      rc, __func__, __FILE__, __LINE__, "%s %ld of %ld (%.4g km/h, road %s, seed %llu)",
      sp->stream.on ? "*TRAFFIC: lorry" : "*PASSAGE SWEEP: case", k + 1, ncase,
      cs->tr[0].speed * GDR_KMH, cs->has_road ? cs->road.name : "SMOOTH", cs->road.seed);
}

/* ENVELOPE=NO: cases 1 ... ncase-1 on the run's threads, each worker with its own copy of the
 * work and the result (the set-up shared and only read, the crossing's arrays its own); a case
 * stores its row and its monitors' cycles by its index, and they are folded in case order
 * afterwards (fold_in_order), so the files are the same on any number of threads. */
typedef struct case_job {
  const gdr_model *m;
  const psg_spec *sp;
  const gdr_modal_result *modes;
  work w;
  psg_result r;
  psg_spec *cs;
  gdr_cycles (*cyc)[PSG_MAXMON]; /* ncase: each case's monitors' cycles (owned until folded) */
  psg_sweep_result *sw;
  gdr_progress *progress;
  atomic_long *next;
  atomic_int *failed;
} case_job;

static int case_job_run(void *arg)
{
  case_job *j = arg;
  const long ncase = j->sw->ncase;
  for (long k; !atomic_load(j->failed) && (k = atomic_fetch_add(j->next, 1)) < ncase;) {
    long group;
    int real;
    const double t0 = gdr_timing_now();
    psg_case_of(j->sp, k, j->cs, &group, &real);
    int rc = psg_crossing(j->m, j->cs, j->modes, &j->w, &j->r);
    if (rc == 0) {
      psg_summarise(j->m, j->cs, &j->r);
      rc = psg_result_check(j->m, &j->r);
    }
    rc = rc < 0 ? rc : case_row(j->cs, &j->r, k, group, real, j->sw);
    for (int q = 0; q < j->r.nfat_mon && rc == 0; q++) {
      j->cyc[k][q] = j->r.mon_cycles[q];
      memset(&j->r.mon_cycles[q], 0, sizeof j->r.mon_cycles[q]);
    }
    psg_crossing_free(&j->w, &j->r);
    if (rc < 0) {
      atomic_store(j->failed, 1);
      return case_failed(rc, j->sp, j->cs, k, ncase);
    }
    j->sw->row[k].wall_s = gdr_timing_now() - t0;
    gdr_progress_add(j->progress, 1);
  }
  return 0;
}

/* the parallel cases' counts into the sums, in case order (as the serial loop adds them) */
static int fold_in_order(const psg_spec *sp, gdr_cycles (*cyc)[PSG_MAXMON], sweep_env *e,
                         psg_sweep_result *sw)
{
  for (long k = 1; k < sw->ncase && sp->fat.on; k++) {
    const psg_case_row *row = &sw->row[k];
    for (int q = 0; q < sp->nmon; q++) {
      e->mon_damage[q] += row->mon_damage[q];
      GDR_CALL(cycles_append(&e->mon_cycles[q], &cyc[k][q]));
      if (psg_by_type(sp)) {
        sw->mon_damage_type[q][row->type] += row->mon_damage[q];
      }
    }
  }
  return 0;
}

static void cycles_free(gdr_cycles (*cyc)[PSG_MAXMON], long n)
{
  for (long k = 0; cyc && k < n; k++) {
    for (int q = 0; q < PSG_MAXMON; q++) {
      free(cyc[k][q].range);
      free(cyc[k][q].mean);
      free(cyc[k][q].count);
    }
  }
  free(cyc);
}

/* cases 1 ... on w->nthreads workers (case 0 ran serially: it sized the rows' tables) */
static int parallel_cases(const gdr_model *m, const psg_spec *sp, const gdr_modal_result *modes,
                          work *w, psg_result *r, sweep_env *e, psg_sweep_result *sw,
                          gdr_progress *progress)
{
  const int nt = w->nthreads > GDR_THREADS_MAX ? GDR_THREADS_MAX : w->nthreads;
  gdr_cycles(*cyc)[PSG_MAXMON] = calloc((size_t)sw->ncase, sizeof *cyc);
  case_job *job = calloc((size_t)nt, sizeof *job);
  int rc = 0;
  GDR_CHECK_GOTO(rc, done, cyc && job, GDR_ERR_NOMEM, "*PASSAGE: out of memory for the cases");
  atomic_long next;
  atomic_int failed;
  atomic_init(&next, 1);
  atomic_init(&failed, 0);
  for (int t = 0; t < nt; t++) {
    job[t] = (case_job){m,   sp, modes,    *w,    *r,     malloc(sizeof(psg_spec)),
                        cyc, sw, progress, &next, &failed};
    job[t].w.progress = NULL;
    GDR_CHECK_GOTO(rc, done, job[t].cs, GDR_ERR_NOMEM, "*PASSAGE: out of memory");
  }
  GDR_CALL_GOTO(rc, done, gdr_threads_run(nt, case_job_run, job, sizeof job[0]));
  GDR_CALL_GOTO(rc, done, fold_in_order(sp, cyc, e, sw));
done:
  for (int t = 0; job && t < nt; t++) {
    free(job[t].cs);
  }
  free(job);
  cycles_free(cyc, sw->ncase);
  return rc;
}

/* every case in turn, or (ENVELOPE=NO, several threads) case 0 and then the others in parallel */
static int run_cases(const gdr_model *m, const psg_spec *sp, const gdr_modal_result *modes,
                     psg_spec *cs, work *w, psg_result *r, sweep_env *e, psg_sweep_result *sw,
                     gdr_progress *progress)
{
  const long ncase = sw->ncase;
  /* the damage of an element set is summed in case order: those crossings run in turn, each
   * on the run's threads */
  const int parallel = !sp->envelope && !psg_fat_set(sp) && w->nthreads > 1 && ncase > 2;
  for (long k = 0; k < (parallel ? 1 : ncase); k++) {
    int rc = sweep_case_run(m, sp, modes, k, cs, w, r, e, sw);
    if (rc < 0) {
      return case_failed(rc, sp, cs, k, ncase);
    }
    gdr_progress_add(progress, 1);
  }
  if (parallel) {
    GDR_CALL(parallel_cases(m, sp, modes, w, r, e, sw, progress));
  }
  return 0;
}

int psg_sweep_run(const gdr_model *m, const psg_spec *sp, const gdr_modal_result *modes, work *w,
                  psg_result *r, psg_sweep_result **out)
{
  *out = NULL;
  const long ncase = psg_ncase(sp);
  psg_sweep_result *sw = calloc(1, sizeof *sw);
  psg_spec *cs = malloc(sizeof *cs);
  sweep_env e;
  memset(&e, 0, sizeof e);
  int rc = 0;
  gdr_progress *progress = w->progress;
  GDR_CHECK_GOTO(rc, done, sw && cs, GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory");
  sw->ncase = ncase;
  sw->row = calloc((size_t)ncase, sizeof *sw->row);
  GDR_CHECK_GOTO(rc, done, sw->row, GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory");
  if (sp->envelope) {
    GDR_CALL_GOTO(rc, done, env_alloc(r->nrow, &e));
  }
  double t0 = gdr_timing_now();
  w->progress = NULL; /* the crossings' own phases stay quiet under the sweep's */
  gdr_progress_begin(progress, sp->stream.on ? "traffic: lorries" : "passage sweep: crossings",
                     ncase);
  rc = run_cases(m, sp, modes, cs, w, r, &e, sw, progress);
  gdr_progress_end(progress);
  w->progress = progress;
  sw->t_cases = gdr_timing_now() - t0;
  sw->ngroup = 0;
  for (long k = 0; k < sw->ncase && rc == 0; k++) {
    sw->ngroup = sw->row[k].group + 1 > sw->ngroup ? sw->row[k].group + 1 : sw->ngroup;
  }
  if (psg_by_type(sp)) {
    sw->ngroup = sp->stream.ntypes;
  }
  GDR_CALL_GOTO(rc, done, rc);
  psg_crossing_free(w, r);
  GDR_CALL_GOTO(rc, done, env_into_result(sp, ncase, &e, r));
  psg_summarise(m, sp, r);
done:
  env_free(&e);
  free(cs);
  if (rc < 0) {
    psg_sweep_result_free(&sw);
  }
  *out = sw;
  return rc;
}

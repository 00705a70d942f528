/* passage_sweep.c — a *PASSAGE step with a *PASSAGE SWEEP: one set-up (psg_setup: lanes,
 * correction fields, modal and correction stress fields), then every case's crossing
 * (psg_crossing) on it in case order, each folded into its row (DAFs, extremes, contact), the
 * envelope over the cases (with the case of every extreme) and, with *FATIGUE, the damage and
 * cycles summed over the cases (each case one crossing). */
#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

#include "girder/dist.h"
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

/* case k's envelope r into e (first: e's first case): a strictly larger maximum (smaller
 * minimum) takes the case, so a tie keeps the earliest case */
static void env_fold(const psg_result *r, long k, int first, sweep_env *e)
{
  for (int i = 0; i < r->nrow; i++) {
    if (first || r->env_max[i] > e->mx[i]) {
      e->mx[i] = r->env_max[i];
      e->imx[i] = (int)k;
    }
    if (first || r->env_min[i] < e->mn[i]) {
      e->mn[i] = r->env_min[i];
      e->imn[i] = (int)k;
    }
  }
  for (int g = 0; g < r->nrow / 6; g++) {
    if (first || r->mis_max[g] > e->mis_mx[g]) {
      e->mis_mx[g] = r->mis_max[g];
      e->mis_imx[g] = (int)k;
    }
    if (first || r->mis_min[g] < e->mis_mn[g]) {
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
  if (!sw->dafname) { /* the first case of this process */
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
    env_fold(r, k, k == 0, e);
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
  long off, stride; /* the cases off, off + stride, ... (this rank's of a distributed sweep) */
} case_job;

static int case_job_run(void *arg)
{
  case_job *j = arg;
  const long ncase = j->sw->ncase;
  for (long k; !atomic_load(j->failed) &&
                (k = j->off + j->stride * atomic_fetch_add(j->next, 1)) < ncase;) {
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

/* What a distributed sweep keeps of its cases until rank 0 has folded them (dist.h). */
typedef struct dist_state {
  gdr_cycles (*cyc)[PSG_MAXMON]; /* ncase: each case's monitors' cycles */
  double **fat_damage, **fat_cycles; /* ncase: each case's damage and cycles at the set */
  long nfat;                     /* counted element surfaces of a case */
  int nmon;                      /* counted monitors of a case */
  int *fat_elem, *fat_surf;      /* case 0's counted surfaces */
} dist_state;

/* the cases after this rank's first (off) on w->nthreads workers: the first ran alone, it
 * sized the rows' tables; serially (d NULL) the cycles are folded here in case order, in a
 * distributed sweep they go to d for rank 0's fold */
static int parallel_cases(const gdr_model *m, const psg_spec *sp, const gdr_modal_result *modes,
                          work *w, psg_result *r, sweep_env *e, psg_sweep_result *sw,
                          gdr_progress *progress, dist_state *d)
{
  const int nt = w->nthreads > GDR_THREADS_MAX ? GDR_THREADS_MAX : w->nthreads;
  const long off = d ? gdr_dist_rank() : 0, stride = d ? gdr_dist_size() : 1;
  gdr_cycles(*cyc)[PSG_MAXMON] = d ? d->cyc : calloc((size_t)sw->ncase, sizeof *cyc);
  case_job *job = calloc((size_t)nt, sizeof *job);
  int rc = 0;
  GDR_CHECK_GOTO(rc, done, cyc && job, GDR_ERR_NOMEM, "*PASSAGE: out of memory for the cases");
  atomic_long next;
  atomic_int failed;
  atomic_init(&next, 1);
  atomic_init(&failed, 0);
  for (int t = 0; t < nt; t++) {
    job[t] = (case_job){m,        sp,    modes,   *w,  *r,    malloc(sizeof(psg_spec)), cyc, sw,
                        progress, &next, &failed, off, stride};
    job[t].w.progress = NULL;
    GDR_CHECK_GOTO(rc, done, job[t].cs, GDR_ERR_NOMEM, "*PASSAGE: out of memory");
  }
  GDR_CALL_GOTO(rc, done, gdr_threads_run(nt, case_job_run, job, sizeof job[0]));
  if (!d) {
    GDR_CALL_GOTO(rc, done, fold_in_order(sp, cyc, e, sw));
  }
done:
  for (int t = 0; job && t < nt; t++) {
    free(job[t].cs);
  }
  free(job);
  if (!d) {
    cycles_free(cyc, sw->ncase);
  }
  return rc;
}

/* a distributed sweep's case k on the set-up in w and r (first: this rank's first case): its
 * row and its part of this rank's envelope; its damage and cycles kept in d */
static int dist_case_run(const gdr_model *m, const psg_spec *sp, const gdr_modal_result *modes,
                         long k, int first, psg_spec *cs, work *w, psg_result *r, sweep_env *e,
                         psg_sweep_result *sw, dist_state *d)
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
    env_fold(r, k, first, e);
  }
  d->nfat = r->nfat;
  d->nmon = r->nfat_mon;
  const size_t n = (size_t)r->nfat + 1;
  d->fat_damage[k] = malloc(sizeof(double) * n);
  d->fat_cycles[k] = malloc(sizeof(double) * n);
  GDR_CHECK(d->fat_damage[k] && d->fat_cycles[k], GDR_ERR_NOMEM,
            "*PASSAGE SWEEP: out of memory for the damage of %ld element surfaces", r->nfat);
  if (r->nfat > 0) {
    memcpy(d->fat_damage[k], r->fat_damage, sizeof(double) * (size_t)r->nfat);
    memcpy(d->fat_cycles[k], r->fat_cycles, sizeof(double) * (size_t)r->nfat);
  }
  if (k == 0 && r->nfat > 0) {
    d->fat_elem = malloc(sizeof(int) * n);
    d->fat_surf = malloc(sizeof(int) * n);
    GDR_CHECK(d->fat_elem && d->fat_surf, GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory");
    memcpy(d->fat_elem, r->fat_elem, sizeof(int) * (size_t)r->nfat);
    memcpy(d->fat_surf, r->fat_surf, sizeof(int) * (size_t)r->nfat);
  }
  for (int q = 0; q < r->nfat_mon; q++) {
    d->cyc[k][q] = r->mon_cycles[q];
    memset(&r->mon_cycles[q], 0, sizeof r->mon_cycles[q]);
  }
  psg_crossing_free(w, r);
  sw->row[k].wall_s = gdr_timing_now() - t0;
  return 0;
}

/* every case in turn, or (ENVELOPE=NO, several threads) the first and then the others in
 * parallel; with d, this rank's cases of a distributed sweep (k mod ranks = rank) */
static int run_cases(const gdr_model *m, const psg_spec *sp, const gdr_modal_result *modes,
                     psg_spec *cs, work *w, psg_result *r, sweep_env *e, psg_sweep_result *sw,
                     gdr_progress *progress, dist_state *d)
{
  const long ncase = sw->ncase;
  const long off = d ? gdr_dist_rank() : 0, stride = d ? gdr_dist_size() : 1;
  /* the damage of an element set is summed in case order: those crossings run in turn, each
   * on the run's threads */
  const int parallel = !sp->envelope && !psg_fat_set(sp) && w->nthreads > 1 && ncase > 2;
  for (long k = off; k < ncase && (!parallel || k == off); k += stride) {
    int rc = d ? dist_case_run(m, sp, modes, k, k == off, cs, w, r, e, sw, d)
               : sweep_case_run(m, sp, modes, k, cs, w, r, e, sw);
    if (rc < 0) {
      return case_failed(rc, sp, cs, k, ncase);
    }
    gdr_progress_add(progress, 1);
  }
  if (parallel) {
    GDR_CALL(parallel_cases(m, sp, modes, w, r, e, sw, progress, d));
  }
  return 0;
}

/* ---- a distributed sweep's cases to rank 0 ---- */

/* a growing byte buffer for one message */
typedef struct wbuf {
  char *p;
  size_t n, cap;
  int failed;
} wbuf;

static void put(wbuf *b, const void *x, size_t n)
{
  if (b->failed || n == 0) {
    return;
  }
  if (b->n + n > b->cap) {
    size_t cap = 2 * (b->n + n) + 256;
    char *q = realloc(b->p, cap);
    if (!q) {
      b->failed = 1;
      return;
    }
    b->p = q;
    b->cap = cap;
  }
  memcpy(b->p + b->n, x, n);
  b->n += n;
}

/* the next n bytes of a message at *p (before end) into x */
static int get(const char **p, const char *end, void *x, size_t n)
{
  GDR_CHECK((size_t)(end - *p) >= n, GDR_ERR_IO,
            "*PASSAGE SWEEP: a rank's message is %zu bytes short", n - (size_t)(end - *p));
  memcpy(x, *p, n);
  *p += n;
  return 0;
}

/* case k as it goes to rank 0: its row, DAFs, damage, cycles */
static void pack_case(const psg_sweep_result *sw, const dist_state *d, long k, wbuf *b)
{
  put(b, &sw->row[k], sizeof sw->row[k]);
  put(b, &sw->ndaf, sizeof sw->ndaf);
  put(b, sw->daf + (size_t)k * sw->ndaf, sizeof(double) * (size_t)sw->ndaf);
  put(b, sw->dyn + (size_t)k * sw->ndaf, sizeof(double) * (size_t)sw->ndaf);
  const long nfat = d->fat_damage[k] ? d->nfat : 0;
  put(b, &nfat, sizeof nfat);
  put(b, d->fat_damage[k], sizeof(double) * (size_t)nfat);
  put(b, d->fat_cycles[k], sizeof(double) * (size_t)nfat);
  put(b, &d->nmon, sizeof d->nmon);
  for (int q = 0; q < d->nmon; q++) {
    const gdr_cycles *c = &d->cyc[k][q];
    put(b, &c->n, sizeof c->n);
    put(b, c->range, sizeof(double) * (size_t)c->n);
    put(b, c->mean, sizeof(double) * (size_t)c->n);
    put(b, c->count, sizeof(double) * (size_t)c->n);
  }
}

static int unpack_case(const char *p, const char *end, long k, psg_sweep_result *sw,
                       dist_state *d)
{
  int ndaf = 0;
  GDR_CALL(get(&p, end, &sw->row[k], sizeof sw->row[k]));
  GDR_CALL(get(&p, end, &ndaf, sizeof ndaf));
  GDR_CHECK(ndaf == sw->ndaf, GDR_ERR_IO, "*PASSAGE SWEEP: case %ld has %d DAFs, case 1 %d",
            k + 1, ndaf, sw->ndaf);
  GDR_CALL(get(&p, end, sw->daf + (size_t)k * ndaf, sizeof(double) * (size_t)ndaf));
  GDR_CALL(get(&p, end, sw->dyn + (size_t)k * ndaf, sizeof(double) * (size_t)ndaf));
  long nfat = 0;
  GDR_CALL(get(&p, end, &nfat, sizeof nfat));
  d->fat_damage[k] = malloc(sizeof(double) * ((size_t)nfat + 1));
  d->fat_cycles[k] = malloc(sizeof(double) * ((size_t)nfat + 1));
  GDR_CHECK(d->fat_damage[k] && d->fat_cycles[k], GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory");
  GDR_CALL(get(&p, end, d->fat_damage[k], sizeof(double) * (size_t)nfat));
  GDR_CALL(get(&p, end, d->fat_cycles[k], sizeof(double) * (size_t)nfat));
  int nmon = 0;
  GDR_CALL(get(&p, end, &nmon, sizeof nmon));
  for (int q = 0; q < nmon && q < PSG_MAXMON; q++) {
    gdr_cycles *c = &d->cyc[k][q];
    GDR_CALL(get(&p, end, &c->n, sizeof c->n));
    double **a[3] = {&c->range, &c->mean, &c->count};
    for (int i = 0; i < 3; i++) {
      *a[i] = malloc(sizeof(double) * ((size_t)c->n + 1));
      GDR_CHECK(*a[i], GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory for %ld cycles", c->n);
      GDR_CALL(get(&p, end, *a[i], sizeof(double) * (size_t)c->n));
    }
    c->cap = c->n;
  }
  return 0;
}

/* this rank's envelope (cases: how many it folded) as it goes to rank 0 */
static void pack_env(const sweep_env *e, int nrow, long cases, wbuf *b)
{
  const size_t n = (size_t)nrow, ng = n / 6;
  put(b, &cases, sizeof cases);
  put(b, e->mx, sizeof(double) * n);
  put(b, e->mn, sizeof(double) * n);
  put(b, e->imx, sizeof(int) * n);
  put(b, e->imn, sizeof(int) * n);
  put(b, e->mis_mx, sizeof(double) * ng);
  put(b, e->mis_mn, sizeof(double) * ng);
  put(b, e->mis_imx, sizeof(int) * ng);
  put(b, e->mis_imn, sizeof(int) * ng);
}

/* value v of case i into (*x, *ix) where it is larger (sign 1) or smaller (-1), or equal from
 * an earlier case: the serial fold's result, whatever the order of the merges */
static void merge1(double v, int i, int sign, double *x, int *ix)
{
  if (sign * v > sign * *x || (v == *x && i < *ix)) {
    *x = v;
    *ix = i;
  }
}

/* another rank's envelope (message p ... end) merged into e */
static int merge_env(const char *p, const char *end, int nrow, sweep_env *e)
{
  const size_t n = (size_t)nrow, ng = n / 6;
  long cases = 0;
  GDR_CALL(get(&p, end, &cases, sizeof cases));
  GDR_CHECK((size_t)(end - p) == n * 2 * (sizeof(double) + sizeof(int)) +
                                     ng * 2 * (sizeof(double) + sizeof(int)),
            GDR_ERR_IO, "*PASSAGE SWEEP: a rank's envelope has the wrong size");
  if (cases == 0) {
    return 0;
  }
  const double *mx = (const double *)p, *mn = mx + n;
  const int *imx = (const int *)(mn + n), *imn = imx + n;
  const double *gmx = (const double *)(imn + n), *gmn = gmx + ng;
  const int *gimx = (const int *)(gmn + ng), *gimn = gimx + ng;
  for (size_t i = 0; i < n; i++) { /* memcpy: the message need not be aligned for doubles */
    double a, b;
    int ia, ib;
    memcpy(&a, mx + i, sizeof a);
    memcpy(&b, mn + i, sizeof b);
    memcpy(&ia, imx + i, sizeof ia);
    memcpy(&ib, imn + i, sizeof ib);
    merge1(a, ia, 1, &e->mx[i], &e->imx[i]);
    merge1(b, ib, -1, &e->mn[i], &e->imn[i]);
  }
  for (size_t g = 0; g < ng; g++) {
    double a, b;
    int ia, ib;
    memcpy(&a, gmx + g, sizeof a);
    memcpy(&b, gmn + g, sizeof b);
    memcpy(&ia, gimx + g, sizeof ia);
    memcpy(&ib, gimn + g, sizeof ib);
    merge1(a, ia, 1, &e->mis_mx[g], &e->mis_imx[g]);
    merge1(b, ib, -1, &e->mis_mn[g], &e->mis_imn[g]);
  }
  return 0;
}

/* rank r > 0: its cases in case order, then its envelope */
static int send_cases(const psg_spec *sp, int nrow, const sweep_env *e, const psg_sweep_result *sw,
                      const dist_state *d)
{
  const long rank = gdr_dist_rank(), size = gdr_dist_size();
  long mine = 0;
  for (long k = rank; k < sw->ncase; k += size, mine++) {
    wbuf b = {NULL, 0, 0, 0};
    pack_case(sw, d, k, &b);
    int rc = b.failed ? gdr_error_push(GDR_ERR_NOMEM, __func__, __FILE__, __LINE__,
                                       "*PASSAGE SWEEP: out of memory for case %ld", k + 1)
                      : gdr_dist_send(b.p, b.n);
    free(b.p);
    GDR_CALL(rc);
  }
  if (sp->envelope) {
    wbuf b = {NULL, 0, 0, 0};
    pack_env(e, nrow, mine, &b);
    int rc = b.failed ? gdr_error_push(GDR_ERR_NOMEM, __func__, __FILE__, __LINE__,
                                       "*PASSAGE SWEEP: out of memory for the envelope")
                      : gdr_dist_send(b.p, b.n);
    free(b.p);
    GDR_CALL(rc);
  }
  return 0;
}

/* rank 0: the other ranks' cases and envelopes, then every case's damage and cycles folded in
 * case order, as the serial sweep folds them */
static int collect_cases(const psg_spec *sp, int nrow, sweep_env *e, psg_sweep_result *sw,
                         dist_state *d)
{
  const int size = gdr_dist_size();
  for (long k = 0; k < sw->ncase; k++) {
    if (k % size != 0) {
      void *buf;
      size_t n;
      GDR_CALL(gdr_dist_recv((int)(k % size), &buf, &n));
      int rc = unpack_case(buf, (const char *)buf + n, k, sw, d);
      free(buf);
      GDR_CALL(rc);
    }
  }
  for (int p = 1; p < size && sp->envelope; p++) {
    void *buf;
    size_t n;
    GDR_CALL(gdr_dist_recv(p, &buf, &n));
    int rc = merge_env(buf, (const char *)buf + n, nrow, e);
    free(buf);
    GDR_CALL(rc);
  }
  psg_result *v = calloc(1, sizeof *v);
  GDR_CHECK(v, GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory");
  int rc = 0;
  for (long k = 0; k < sw->ncase && sp->fat.on && rc == 0; k++) {
    v->nfat = d->nfat;
    v->fat_elem = d->fat_elem;
    v->fat_surf = d->fat_surf;
    v->fat_damage = d->fat_damage[k];
    v->fat_cycles = d->fat_cycles[k];
    v->nfat_mon = d->nmon;
    for (int q = 0; q < d->nmon; q++) {
      v->mon_damage[q] = sw->row[k].mon_damage[q];
      v->mon_cycles[q] = d->cyc[k][q];
    }
    rc = fatigue_fold(v, k, e);
    if (rc == 0 && psg_by_type(sp)) {
      rc = fatigue_by_type(sp, v, k, sw);
    }
  }
  free(v);
  return rc;
}

static void dist_free(dist_state *d, long ncase)
{
  for (long k = 0; k < ncase; k++) {
    if (d->fat_damage) {
      free(d->fat_damage[k]);
    }
    if (d->fat_cycles) {
      free(d->fat_cycles[k]);
    }
  }
  free(d->fat_damage);
  free(d->fat_cycles);
  free(d->fat_elem);
  free(d->fat_surf);
  cycles_free(d->cyc, ncase);
  memset(d, 0, sizeof *d);
}

/* the cases over the ranks (gdr_dist_size() > 1): each rank its own, the ranks agree on their
 * status (a failed case ends every rank with its message), rank 0 gathers and folds */
static int dist_cases(const gdr_model *m, const psg_spec *sp, const gdr_modal_result *modes,
                      psg_spec *cs, work *w, psg_result *r, sweep_env *e, psg_sweep_result *sw,
                      gdr_progress *progress)
{
  const long ncase = sw->ncase;
  const int nrow = r->nrow;
  dist_state d;
  memset(&d, 0, sizeof d);
  d.cyc = calloc((size_t)ncase, sizeof *d.cyc);
  d.fat_damage = calloc((size_t)ncase, sizeof *d.fat_damage);
  d.fat_cycles = calloc((size_t)ncase, sizeof *d.fat_cycles);
  int rc = d.cyc && d.fat_damage && d.fat_cycles
               ? 0
               : gdr_error_push(GDR_ERR_NOMEM, __func__, __FILE__, __LINE__,
                                "*PASSAGE SWEEP: out of memory for %ld cases", ncase);
  if (rc == 0) {
    rc = run_cases(m, sp, modes, cs, w, r, e, sw, progress, &d);
  }
  rc = gdr_dist_agree(rc);
  if (rc == 0) { /* from here the ranks are in one exchange: a failure ends the job */
    rc = gdr_dist_rank() == 0 ? collect_cases(sp, nrow, e, sw, &d)
                              : send_cases(sp, nrow, e, sw, &d);
    if (rc < 0) {
      gdr_dist_abort(rc);
    }
  }
  dist_free(&d, ncase);
  return rc;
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
  rc = gdr_dist_size() > 1 ? dist_cases(m, sp, modes, cs, w, r, &e, sw, progress)
                            : run_cases(m, sp, modes, cs, w, r, &e, sw, progress, NULL);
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

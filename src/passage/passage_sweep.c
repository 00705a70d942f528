/* passage_sweep.c — a *PASSAGE step with a *PASSAGE SWEEP (or a *TRAFFIC stream): one set-up
 * (psg_setup: lanes, correction fields, modal and correction stress fields), then every case's
 * crossing (psg_crossing) on it, each summarised into its row (DAFs, extremes, contact) and a
 * record of what the sums take; rank 0 folds the records in case order into the envelope over
 * the cases (with the case of every extreme) and, with *FATIGUE, the damage and cycles summed
 * over the cases (each case one crossing), and saves them as partial results (sweep_partial.h).
 * In girder-mpi the cases are shared between the ranks (dist.h): case k is rank k mod N's, and
 * its record goes to rank 0 when it is done. */
#include <math.h>
#include <pthread.h>
#include <signal.h>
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
#include "sweep_partial.h"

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

/* case k failed: its context on the error chain */
static int case_failed(int rc, const psg_spec *sp, const psg_spec *cs, long k, long ncase)
{
  return gdr_error_push(
      rc, __func__, __FILE__, __LINE__, "%s %ld of %ld (%.4g km/h, road %s, seed %llu)",
      sp->stream.on ? "*TRAFFIC: lorry" : "*PASSAGE SWEEP: case", k + 1, ncase,
      cs->tr[0].speed * GDR_KMH, cs->has_road ? cs->road.name : "SMOOTH", cs->road.seed);
}

/* ---- a case's record, and the fold of the records in case order ---- */

/* What a case leaves besides its row and DAFs: its envelope, its damage and cycles. Every case
 * becomes one on the thread or rank that crossed it, and rank 0 folds them in case order, so
 * that the sums are the same to the last bit on any number of threads and ranks. */
typedef struct case_rec {
  double *env; /* the envelope: max and min of the rows, max and min von Mises (NULL: none) */
  long nfat;
  double *fat_damage, *fat_cycles; /* nfat */
  int *fat_elem, *fat_surf;        /* case 0's counted surfaces (NULL in the others) */
  int nmon;
  gdr_cycles cyc[PSG_MAXMON];
} case_rec;

static void rec_free(case_rec **cp)
{
  case_rec *c = *cp;
  if (!c) {
    return;
  }
  free(c->env);
  free(c->fat_damage);
  free(c->fat_cycles);
  free(c->fat_elem);
  free(c->fat_surf);
  for (int q = 0; q < PSG_MAXMON; q++) {
    free(c->cyc[q].range);
    free(c->cyc[q].mean);
    free(c->cyc[q].count);
  }
  free(c);
  *cp = NULL;
}

static void *dup_of(const void *x, size_t n)
{
  void *p = malloc(n + 1);
  if (p && n > 0) {
    memcpy(p, x, n);
  }
  return p;
}

/* case k's crossing r (summarised) into a new record: arrays copied, the cycles moved */
static int rec_take(const psg_spec *sp, psg_result *r, long k, case_rec **out)
{
  case_rec *c = calloc(1, sizeof *c);
  GDR_CHECK(c, GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory");
  *out = c;
  const size_t n = (size_t)r->nrow, ng = n / 6, nf = (size_t)r->nfat;
  if (sp->envelope) {
    c->env = malloc(sizeof(double) * (2 * n + 2 * ng + 1));
    GDR_CHECK(c->env, GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory for an envelope");
    memcpy(c->env, r->env_max, sizeof(double) * n);
    memcpy(c->env + n, r->env_min, sizeof(double) * n);
    memcpy(c->env + 2 * n, r->mis_max, sizeof(double) * ng);
    memcpy(c->env + 2 * n + ng, r->mis_min, sizeof(double) * ng);
  }
  c->nfat = r->nfat;
  c->fat_damage = dup_of(r->fat_damage, sizeof(double) * nf);
  c->fat_cycles = dup_of(r->fat_cycles, sizeof(double) * nf);
  GDR_CHECK(c->fat_damage && c->fat_cycles, GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory");
  if (k == 0 && nf > 0) {
    c->fat_elem = dup_of(r->fat_elem, sizeof(int) * nf);
    c->fat_surf = dup_of(r->fat_surf, sizeof(int) * nf);
    GDR_CHECK(c->fat_elem && c->fat_surf, GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory");
  }
  c->nmon = r->nfat_mon;
  for (int q = 0; q < r->nfat_mon; q++) {
    c->cyc[q] = r->mon_cycles[q];
    memset(&r->mon_cycles[q], 0, sizeof r->mon_cycles[q]);
  }
  return 0;
}

/* a growing byte buffer for one record */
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

/* the next n bytes of a record at *p (before end) into x */
static int get(const char **p, const char *end, void *x, size_t n)
{
  GDR_CHECK((size_t)(end - *p) >= n, GDR_ERR_IO,
            "*PASSAGE SWEEP: a case's record is %zu bytes short", n - (size_t)(end - *p));
  if (n > 0) {
    memcpy(x, *p, n);
  }
  *p += n;
  return 0;
}

/* n values of size sz at *p into a new array *x */
static int get_new(const char **p, const char *end, void **x, size_t n, size_t sz)
{
  *x = malloc(n * sz + 1);
  GDR_CHECK(*x, GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory for a case's record");
  return get(p, end, *x, n * sz);
}

/* case k's row, DAFs and record c (its envelope with env) as bytes: what goes to rank 0 and
 * into the partial results */
static int pack_rec(const psg_sweep_result *sw, long k, const case_rec *c, int nrow, int env,
                    wbuf *b)
{
  put(b, &k, sizeof k);
  put(b, &sw->row[k], sizeof sw->row[k]);
  put(b, &sw->ndaf, sizeof sw->ndaf);
  put(b, sw->daf + (size_t)k * sw->ndaf, sizeof(double) * (size_t)sw->ndaf);
  put(b, sw->dyn + (size_t)k * sw->ndaf, sizeof(double) * (size_t)sw->ndaf);
  if (k == 0) {
    put(b, sw->dafname, sizeof(psg_daf) * (size_t)sw->ndaf);
  }
  const long nenv = env && c->env ? 2 * (long)nrow + 2 * (nrow / 6) : 0;
  put(b, &nenv, sizeof nenv);
  put(b, c->env, sizeof(double) * (size_t)nenv);
  put(b, &c->nfat, sizeof c->nfat);
  put(b, c->fat_damage, sizeof(double) * (size_t)c->nfat);
  put(b, c->fat_cycles, sizeof(double) * (size_t)c->nfat);
  const int elems = c->fat_elem != NULL;
  put(b, &elems, sizeof elems);
  if (elems) {
    put(b, c->fat_elem, sizeof(int) * (size_t)c->nfat);
    put(b, c->fat_surf, sizeof(int) * (size_t)c->nfat);
  }
  put(b, &c->nmon, sizeof c->nmon);
  for (int q = 0; q < c->nmon; q++) {
    const gdr_cycles *y = &c->cyc[q];
    put(b, &y->n, sizeof y->n);
    put(b, y->range, sizeof(double) * (size_t)y->n);
    put(b, y->mean, sizeof(double) * (size_t)y->n);
    put(b, y->count, sizeof(double) * (size_t)y->n);
  }
  GDR_CHECK(!b->failed, GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory for case %ld's record",
            k + 1);
  return 0;
}

/* the DAF tables of sw sized as case 0's record says */
static int daf_tables(int ndaf, psg_sweep_result *sw)
{
  sw->ndaf = ndaf;
  sw->dafname = malloc(sizeof(psg_daf) * ((size_t)ndaf + 1));
  sw->daf = malloc(sizeof(double) * ((size_t)sw->ncase * ndaf + 1));
  sw->dyn = malloc(sizeof(double) * ((size_t)sw->ncase * ndaf + 1));
  GDR_CHECK(sw->dafname && sw->daf && sw->dyn, GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory");
  return 0;
}

/* a record (p ... end) back into its row and DAFs in sw and a new *out; *k its case */
static int unpack_rec(const char *p, const char *end, psg_sweep_result *sw, long *k,
                      case_rec **out)
{
  int ndaf = 0;
  GDR_CALL(get(&p, end, k, sizeof *k));
  GDR_CHECK(*k >= 0 && *k < sw->ncase, GDR_ERR_IO, "*PASSAGE SWEEP: a record of case %ld of %ld",
            *k + 1, sw->ncase);
  GDR_CALL(get(&p, end, &sw->row[*k], sizeof sw->row[*k]));
  GDR_CALL(get(&p, end, &ndaf, sizeof ndaf));
  if (!sw->dafname) {
    GDR_CHECK(*k == 0, GDR_ERR_IO, "*PASSAGE SWEEP: the record of case %ld came before case 1's",
              *k + 1);
    GDR_CALL(daf_tables(ndaf, sw));
  }
  GDR_CHECK(ndaf == sw->ndaf, GDR_ERR_IO, "*PASSAGE SWEEP: case %ld has %d DAFs, case 1 %d",
            *k + 1, ndaf, sw->ndaf);
  GDR_CALL(get(&p, end, sw->daf + (size_t)*k * ndaf, sizeof(double) * (size_t)ndaf));
  GDR_CALL(get(&p, end, sw->dyn + (size_t)*k * ndaf, sizeof(double) * (size_t)ndaf));
  if (*k == 0) {
    GDR_CALL(get(&p, end, sw->dafname, sizeof(psg_daf) * (size_t)ndaf));
  }
  case_rec *c = calloc(1, sizeof *c);
  GDR_CHECK(c, GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory");
  *out = c;
  long nenv = 0;
  int elems = 0;
  GDR_CALL(get(&p, end, &nenv, sizeof nenv));
  if (nenv > 0) {
    GDR_CALL(get_new(&p, end, (void **)&c->env, (size_t)nenv, sizeof(double)));
  }
  GDR_CALL(get(&p, end, &c->nfat, sizeof c->nfat));
  GDR_CALL(get_new(&p, end, (void **)&c->fat_damage, (size_t)c->nfat, sizeof(double)));
  GDR_CALL(get_new(&p, end, (void **)&c->fat_cycles, (size_t)c->nfat, sizeof(double)));
  GDR_CALL(get(&p, end, &elems, sizeof elems));
  if (elems) {
    GDR_CALL(get_new(&p, end, (void **)&c->fat_elem, (size_t)c->nfat, sizeof(int)));
    GDR_CALL(get_new(&p, end, (void **)&c->fat_surf, (size_t)c->nfat, sizeof(int)));
  }
  GDR_CALL(get(&p, end, &c->nmon, sizeof c->nmon));
  GDR_CHECK(c->nmon >= 0 && c->nmon <= PSG_MAXMON, GDR_ERR_IO,
            "*PASSAGE SWEEP: a record with %d monitors", c->nmon);
  for (int q = 0; q < c->nmon; q++) {
    gdr_cycles *y = &c->cyc[q];
    GDR_CALL(get(&p, end, &y->n, sizeof y->n));
    GDR_CALL(get_new(&p, end, (void **)&y->range, (size_t)y->n, sizeof(double)));
    GDR_CALL(get_new(&p, end, (void **)&y->mean, (size_t)y->n, sizeof(double)));
    GDR_CALL(get_new(&p, end, (void **)&y->count, (size_t)y->n, sizeof(double)));
    y->cap = y->n;
  }
  GDR_CHECK(p == end, GDR_ERR_IO, "*PASSAGE SWEEP: case %ld's record is %zu bytes too long",
            *k + 1, (size_t)(end - p));
  return 0;
}

/* the envelope over the cases folded so far (values and cases) as bytes, and back */
static int pack_env(const sweep_env *e, int nrow, wbuf *b)
{
  const size_t n = (size_t)nrow, ng = n / 6;
  put(b, e->mx, sizeof(double) * n);
  put(b, e->mn, sizeof(double) * n);
  put(b, e->imx, sizeof(int) * n);
  put(b, e->imn, sizeof(int) * n);
  put(b, e->mis_mx, sizeof(double) * ng);
  put(b, e->mis_mn, sizeof(double) * ng);
  put(b, e->mis_imx, sizeof(int) * ng);
  put(b, e->mis_imn, sizeof(int) * ng);
  GDR_CHECK(!b->failed, GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory for the envelope");
  return 0;
}

static int unpack_env(const char *p, const char *end, int nrow, sweep_env *e)
{
  const size_t n = (size_t)nrow, ng = n / 6;
  GDR_CHECK((size_t)(end - p) == 2 * (n + ng) * (sizeof(double) + sizeof(int)), GDR_ERR_IO,
            "*PASSAGE SWEEP: the saved envelope is not one of %d rows", nrow);
  GDR_CALL(get(&p, end, e->mx, sizeof(double) * n));
  GDR_CALL(get(&p, end, e->mn, sizeof(double) * n));
  GDR_CALL(get(&p, end, e->imx, sizeof(int) * n));
  GDR_CALL(get(&p, end, e->imn, sizeof(int) * n));
  GDR_CALL(get(&p, end, e->mis_mx, sizeof(double) * ng));
  GDR_CALL(get(&p, end, e->mis_mn, sizeof(double) * ng));
  GDR_CALL(get(&p, end, e->mis_imx, sizeof(int) * ng));
  GDR_CALL(get(&p, end, e->mis_imn, sizeof(int) * ng));
  return 0;
}

/* The records on their way to the fold: on rank 0 they wait by case until every earlier case
 * is folded (and written to the partial results); on another rank until they are posted to
 * rank 0, in this rank's case order. Threads put records; the thread that started the sweep
 * alone folds, posts and receives (MPI is used from one thread). */
typedef struct collector {
  const psg_spec *sp;
  int nrow;
  sweep_env *e;
  psg_sweep_result *sw;
  case_rec **ready;    /* ncase */
  long next;           /* the next case to fold, or (another rank) to post */
  pthread_mutex_t lock;
  psg_partial *part;   /* rank 0: the partial results (NULL: none) */
  gdr_progress *progress;
  long stop_after;     /* test hook: kill the process once this many cases are saved */
  long posted;         /* another rank: records posted */
  long *got;           /* rank 0: records received from each rank */
} collector;

static void collector_put(collector *c, long k, case_rec *rec)
{
  pthread_mutex_lock(&c->lock);
  c->ready[k] = rec;
  pthread_mutex_unlock(&c->lock);
}

static case_rec *collector_take(collector *c, long k)
{
  pthread_mutex_lock(&c->lock);
  case_rec *rec = c->ready[k];
  c->ready[k] = NULL;
  pthread_mutex_unlock(&c->lock);
  return rec;
}

/* the partial results after case k: its record, then the envelope over cases 0 ... k when it
 * is due (and before the test hook's kill) */
static int save_case(collector *c, long k, const case_rec *rec)
{
  wbuf b = {NULL, 0, 0, 0};
  const int stop = c->stop_after > 0 && k + 1 == c->stop_after;
  int rc = pack_rec(c->sw, k, rec, c->nrow, 0, &b);
  rc = rc < 0 ? rc : psg_partial_add(c->part, b.p, b.n);
  if (rc == 0 && c->sp->envelope && (stop || psg_partial_envelope_due(c->part))) {
    b.n = 0;
    rc = pack_env(c->e, c->nrow, &b);
    rc = rc < 0 ? rc : psg_partial_envelope(c->part, k + 1, b.p, b.n);
  }
  free(b.p);
  GDR_CALL(rc);
  if (stop) { /* the test hook: a kill, here */
    fflush(NULL);
    raise(SIGKILL);
  }
  return 0;
}

/* rank 0: case k's record into the envelope and the sums, as the serial sweep folds them in
 * case order; save: into the partial results too */
static int fold_rec(collector *c, long k, const case_rec *rec, int save)
{
  const psg_spec *sp = c->sp;
  psg_result *v = calloc(1, sizeof *v);
  GDR_CHECK(v, GDR_ERR_NOMEM, "*PASSAGE SWEEP: out of memory");
  const size_t n = (size_t)c->nrow, ng = n / 6;
  v->nrow = c->nrow;
  if (sp->envelope && rec->env) { /* a resumed case's is in the saved envelope */
    v->env_max = rec->env;
    v->env_min = rec->env + n;
    v->mis_max = rec->env + 2 * n;
    v->mis_min = rec->env + 2 * n + ng;
    env_fold(v, k, k == 0, c->e);
  }
  v->nfat = rec->nfat;
  v->fat_elem = rec->fat_elem;
  v->fat_surf = rec->fat_surf;
  v->fat_damage = rec->fat_damage;
  v->fat_cycles = rec->fat_cycles;
  v->nfat_mon = rec->nmon;
  for (int q = 0; q < rec->nmon; q++) {
    v->mon_damage[q] = c->sw->row[k].mon_damage[q];
    v->mon_cycles[q] = rec->cyc[q];
  }
  int rc = sp->fat.on ? fatigue_fold(v, k, c->e) : 0;
  if (rc == 0 && sp->fat.on && psg_by_type(sp)) {
    rc = fatigue_by_type(sp, v, k, c->sw);
  }
  free(v);
  GDR_CALL(rc);
  if (save && c->part) {
    GDR_CALL(save_case(c, k, rec));
  }
  gdr_progress_add(c->progress, 1);
  return 0;
}

/* rank 0: another rank's next record (from) received and put in its place */
static int receive(collector *c, int from)
{
  void *buf;
  size_t n;
  GDR_CALL(gdr_dist_recv(from, &buf, &n));
  c->got[from]++;
  long k = -1;
  case_rec *rec = NULL;
  int rc = unpack_rec(buf, (const char *)buf + n, c->sw, &k, &rec);
  free(buf);
  if (rc < 0) {
    rec_free(&rec);
    return rc;
  }
  collector_put(c, k, rec);
  return 0;
}

/* on the sweep's own thread: rank 0 takes what the other ranks have sent and folds every case
 * whose turn it is; another rank posts its records in its case order */
static int collector_drain(collector *c)
{
  const long ncase = c->sw->ncase, rank = gdr_dist_rank(), size = gdr_dist_size();
  for (int from; rank == 0 && size > 1 && gdr_dist_probe(&from);) {
    GDR_CALL(receive(c, from));
  }
  while (c->next < ncase) {
    if (rank != 0 && c->next % size != rank) {
      c->next++;
      continue;
    }
    case_rec *rec = collector_take(c, c->next);
    if (!rec) {
      break;
    }
    int rc = 0;
    if (rank == 0) {
      rc = fold_rec(c, c->next, rec, 1);
    } else {
      wbuf b = {NULL, 0, 0, 0};
      rc = pack_rec(c->sw, c->next, rec, c->nrow, 1, &b);
      rc = rc < 0 ? (free(b.p), rc) : gdr_dist_post(b.p, b.n);
      c->posted += rc == 0;
    }
    rec_free(&rec);
    GDR_CALL(rc);
    c->next++;
  }
  return 0;
}

/* after this rank's cases, with their agreed status: rank 0 receives and folds the others'
 * records (after a failure it takes and drops whatever was posted), the others wait until
 * theirs have gone; a failure here leaves the ranks out of step, so it ends the job */
static int collector_finish(collector *c, int rc)
{
  const int rank = gdr_dist_rank(), size = gdr_dist_size();
  const long ncase = c->sw->ncase;
  int r2 = rc == 0 ? collector_drain(c) : 0;
  while (r2 == 0 && rc == 0 && rank == 0 && c->next < ncase) {
    r2 = receive(c, (int)(c->next % size));
    r2 = r2 < 0 ? r2 : collector_drain(c);
  }
  if (r2 == 0 && rc < 0 && size > 1) {
    long *posted = calloc((size_t)size, sizeof *posted);
    r2 = posted ? gdr_dist_gather_long(c->posted, posted)
                : gdr_error_push(GDR_ERR_NOMEM, __func__, __FILE__, __LINE__, "out of memory");
    for (int p = 1; r2 == 0 && rank == 0 && p < size; p++) {
      while (r2 == 0 && c->got[p] < posted[p]) {
        void *buf;
        size_t n;
        r2 = gdr_dist_recv(p, &buf, &n);
        free(buf);
        c->got[p]++;
      }
    }
    free(posted);
  }
  if (r2 == 0 && rank != 0) {
    r2 = gdr_dist_wait_posted();
  }
  if (r2 < 0) {
    gdr_dist_abort(r2);
  }
  return rc < 0 ? rc : r2;
}

/* rank 0 with a partial results directory: open them; on --resume the cases found there go
 * into the fold (and the saved envelope into e). *start: the first case to cross. */
static int collector_resume(collector *c, const work *w, long *start)
{
  *start = 0;
  if (gdr_dist_rank() != 0 || !w->study || !w->study->partial) {
    return 0;
  }
  const gdr_solve_opts *so = w->study;
  psg_partial_found f;
  GDR_CALL(psg_partial_open(so->partial, so->deck_sha256, w->step, c->sw->ncase,
                            sizeof(psg_case_row) + sizeof(psg_daf), so->resume, c->sp->envelope,
                            &c->part, &f));
  int rc = 0;
  for (long i = 0; i < f.n && rc == 0; i++) {
    long k = -1;
    case_rec *rec = NULL;
    rc = unpack_rec(f.rec[i], f.rec[i] + f.len[i], c->sw, &k, &rec);
    if (rc == 0 && k != i) {
      rc = gdr_error_push(GDR_ERR_IO, __func__, __FILE__, __LINE__,
                          "--resume: record %ld of the partial results is case %ld's", i + 1,
                          k + 1);
    }
    rc = rc < 0 ? rc : fold_rec(c, k, rec, 0);
    rec_free(&rec);
  }
  if (rc == 0 && f.env) {
    rc = unpack_env(f.env, f.env + f.envlen, c->nrow, c->e);
  }
  if (rc == 0) {
    c->next = *start = c->sw->resumed = f.n;
  }
  psg_partial_found_free(&f);
  return rc;
}

/* ---- the cases ---- */

/* crossing k on the set-up in w and r: its row, and its record to c */
static int run_case(const gdr_model *m, const psg_spec *sp, const gdr_modal_result *modes,
                    long k, psg_spec *cs, work *w, psg_result *r, collector *c)
{
  long group;
  int real;
  const double t0 = gdr_timing_now();
  psg_case_of(sp, k, cs, &group, &real);
  GDR_CHECK(!w->study || w->study->test_fail_case != k + 1, GDR_ERR_NUMERIC,
            "the test hook GIRDER_TEST_FAIL_CASE=%ld stops this case", k + 1);
  GDR_CALL(psg_crossing(m, cs, modes, w, r));
  psg_summarise(m, cs, r);
  GDR_CALL(psg_result_check(m, r));
  GDR_CALL(case_row(cs, r, k, group, real, c->sw));
  case_rec *rec = NULL;
  int rc = rec_take(sp, r, k, &rec);
  psg_crossing_free(w, r);
  if (rc < 0) {
    rec_free(&rec);
    return rc;
  }
  c->sw->row[k].wall_s = gdr_timing_now() - t0;
  collector_put(c, k, rec);
  return 0;
}

/* ENVELOPE=NO: this rank's cases after its first on the run's threads, each worker with its
 * own copy of the work and the result (the set-up shared and only read, the crossing's arrays
 * its own); a case's record goes to the collector by its index, and the collector folds in case
 * order, so the files are the same on any number of threads. */
typedef struct case_job {
  const gdr_model *m;
  const psg_spec *sp;
  const gdr_modal_result *modes;
  work w;
  psg_result r;
  psg_spec *cs;
  collector *c;
  atomic_long *next;
  atomic_int *failed;
  long off, stride; /* the cases off + stride j, j = 1, 2, ... */
  int own;          /* 1: the sweep's own thread (it drains the collector) */
} case_job;

static int case_job_run(void *arg)
{
  case_job *j = arg;
  const long ncase = j->c->sw->ncase;
  for (long k; !atomic_load(j->failed) &&
                (k = j->off + j->stride * atomic_fetch_add(j->next, 1)) < ncase;) {
    int rc = run_case(j->m, j->sp, j->modes, k, j->cs, &j->w, &j->r, j->c);
    if (rc < 0) {
      psg_crossing_free(&j->w, &j->r);
      atomic_store(j->failed, 1);
      return case_failed(rc, j->sp, j->cs, k, ncase);
    }
    if (j->own && (rc = collector_drain(j->c)) < 0) {
      atomic_store(j->failed, 1);
      return rc;
    }
  }
  return 0;
}

static int parallel_cases(const gdr_model *m, const psg_spec *sp, const gdr_modal_result *modes,
                          work *w, psg_result *r, long first, collector *c)
{
  const int nt = w->nthreads > GDR_THREADS_MAX ? GDR_THREADS_MAX : w->nthreads;
  case_job *job = calloc((size_t)nt, sizeof *job);
  int rc = 0;
  GDR_CHECK_GOTO(rc, done, job, GDR_ERR_NOMEM, "*PASSAGE: out of memory for the cases");
  atomic_long next;
  atomic_int failed;
  atomic_init(&next, 1);
  atomic_init(&failed, 0);
  for (int t = 0; t < nt; t++) {
    job[t] = (case_job){m,     sp,      modes, *w,    *r, malloc(sizeof(psg_spec)), c, &next,
                        &failed, first, gdr_dist_size(), t == 0};
    job[t].w.progress = NULL;
    GDR_CHECK_GOTO(rc, done, job[t].cs, GDR_ERR_NOMEM, "*PASSAGE: out of memory");
  }
  GDR_CALL_GOTO(rc, done, gdr_threads_run(nt, case_job_run, job, sizeof job[0]));
done:
  for (int t = 0; job && t < nt; t++) {
    free(job[t].cs);
  }
  free(job);
  return rc;
}

/* this rank's cases from start on (k mod ranks = rank): each in turn, or (ENVELOPE=NO, several
 * threads) the first alone, which sizes the rows' tables, and then the others in parallel */
static int run_cases(const gdr_model *m, const psg_spec *sp, const gdr_modal_result *modes,
                     psg_spec *cs, work *w, psg_result *r, long start, collector *c)
{
  const long ncase = c->sw->ncase, size = gdr_dist_size(), rank = gdr_dist_rank();
  const long first = start + ((rank - start) % size + size) % size;
  /* the damage of an element set is summed in case order: those crossings run in turn, each
   * on the run's threads */
  const int parallel = !sp->envelope && !psg_fat_set(sp) && w->nthreads > 1 && ncase > 2;
  for (long k = first; k < ncase && (!parallel || k == first); k += size) {
    int rc = run_case(m, sp, modes, k, cs, w, r, c);
    if (rc < 0) {
      return case_failed(rc, sp, cs, k, ncase);
    }
    GDR_CALL(collector_drain(c));
  }
  if (parallel && first < ncase) {
    GDR_CALL(parallel_cases(m, sp, modes, w, r, first, c));
  }
  return 0;
}

/* the cases of the sweep on this rank (every case outside MPI) from the first not in the
 * partial results on, folded on rank 0; the ranks agree on the status before the exchange */
static int sweep_cases(const gdr_model *m, const psg_spec *sp, const gdr_modal_result *modes,
                       psg_spec *cs, work *w, psg_result *r, sweep_env *e, psg_sweep_result *sw,
                       gdr_progress *progress)
{
  collector c;
  memset(&c, 0, sizeof c);
  c.sp = sp;
  c.nrow = r->nrow;
  c.e = e;
  c.sw = sw;
  c.progress = progress;
  c.stop_after = w->study ? w->study->test_stop_after : 0;
  c.ready = calloc((size_t)sw->ncase, sizeof *c.ready);
  c.got = calloc((size_t)gdr_dist_size(), sizeof *c.got);
  pthread_mutex_init(&c.lock, NULL);
  long start = 0;
  int rc = c.ready && c.got ? 0
                            : gdr_error_push(GDR_ERR_NOMEM, __func__, __FILE__, __LINE__,
                                             "*PASSAGE SWEEP: out of memory for %ld cases",
                                             sw->ncase);
  rc = rc < 0 ? rc : collector_resume(&c, w, &start);
  rc = gdr_dist_agree(rc);
  if (rc == 0) {
    gdr_dist_bcast_long(&start);
    c.next = start;
    rc = run_cases(m, sp, modes, cs, w, r, start, &c);
    rc = collector_finish(&c, gdr_dist_agree(rc));
  }
  for (long k = 0; c.ready && k < sw->ncase; k++) {
    rec_free(&c.ready[k]);
  }
  free(c.ready);
  free(c.got);
  pthread_mutex_destroy(&c.lock);
  psg_partial_close(&c.part);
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
  rc = sweep_cases(m, sp, modes, cs, w, r, &e, sw, progress);
  gdr_progress_end(progress);
  w->progress = progress;
  sw->t_cases = gdr_timing_now() - t0;
  GDR_CALL_GOTO(rc, done, rc);
  psg_crossing_free(w, r);
  if (gdr_dist_rank() != 0) { /* rank 0 alone holds the fold, and writes */
    goto done;
  }
  sw->ngroup = 0;
  for (long k = 0; k < sw->ncase; k++) {
    sw->ngroup = sw->row[k].group + 1 > sw->ngroup ? sw->row[k].group + 1 : sw->ngroup;
  }
  if (psg_by_type(sp)) {
    sw->ngroup = sp->stream.ntypes;
  }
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

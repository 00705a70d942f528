/* passage_fatigue.c — fatigue damage of a passage (*FATIGUE, docs/fatigue.md): the stress
 * component of every element surface of the set, as the envelope computes it step by step, is
 * counted by a streaming rainflow counter per row (rainflow.h, ASTM E1049-85 §5.4.4 with the
 * residue as half cycles) inside the envelope's tiles, and its cycles' Miner damage on the
 * detail's S-N curve (fatigue.h) summed as they close; the element monitors are counted on
 * their monitors.csv histories (the same samples). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "girder/error.h"
#include "girder/shell.h"
#include "girder/timing.h"
#include "passage_fatigue.h"

#define FT_STACK0 256 /* first room of a row's rainflow stack [values] */

/* Eigenvalues of the symmetric tensor s (XX YY ZZ XY YZ XZ), descending: the trigonometric
 * solution of the characteristic cubic (O. K. Smith, Eigenvalues of a symmetric 3 x 3 matrix,
 * Commun. ACM 4 (1961) 168). */
static void principal(const double s[6], double e[3])
{
  const double p1 = s[3] * s[3] + s[4] * s[4] + s[5] * s[5];
  const double q = (s[0] + s[1] + s[2]) / 3.0;
  const double d0 = s[0] - q, d1 = s[1] - q, d2 = s[2] - q;
  const double p2 = d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * p1;
  if (p2 <= 0.0) {
    e[0] = e[1] = e[2] = q;
    return;
  }
  const double p = sqrt(p2 / 6.0);
  /* det((s - q I) / p) / 2 */
  const double b0 = d0 / p, b1 = d1 / p, b2 = d2 / p, bxy = s[3] / p, byz = s[4] / p,
               bxz = s[5] / p;
  double rr = 0.5 * (b0 * (b1 * b2 - byz * byz) - bxy * (bxy * b2 - byz * bxz) +
                     bxz * (bxy * byz - b1 * bxz));
  rr = rr < -1.0 ? -1.0 : rr > 1.0 ? 1.0 : rr;
  const double phi = acos(rr) / 3.0, two_pi_3 = 2.0943951023931957;
  e[0] = q + 2.0 * p * cos(phi);
  e[2] = q + 2.0 * p * cos(phi + two_pi_3);
  e[1] = 3.0 * q - e[0] - e[2];
  /* a shell's tensor is plane stress: its third eigenvalue is 0 but comes out at the rounding
   * level of the others, and its sign would flicker from step to step into cycles of no range;
   * values within that level are 0 */
  const double lim = 1e-12 * (fabs(e[0]) + fabs(e[2]));
  for (int k = 0; k < 3; k++) {
    e[k] = fabs(e[k]) <= lim ? 0.0 : e[k];
  }
}

const char *psg_fatigue_comp_name(int comp)
{
  static const char *const name[8] = {"sxx", "syy", "szz", "sxy", "syz", "sxz", "p1", "smises"};
  return comp >= 0 && comp < 8 ? name[comp] : "?";
}

int psg_fatigue_nsurf(const psg_fatigue *fa)
{
  return (fa->surf_mask & 1) + ((fa->surf_mask >> 1) & 1) + ((fa->surf_mask >> 2) & 1);
}

void psg_fatigue_describe(const gdr_model *m, const psg_fatigue *fa, int indent, FILE *o)
{
  if (!fa->on) {
    return;
  }
  fprintf(o, "%*sfatigue: detail %s (range at 2e6 cycles %.4g MPa), %s", indent, "", fa->detail,
          fa->curve.s_c * 1e-6, psg_fatigue_comp_name(fa->comp));
  if (fa->elset >= 0) {
    const long n = (long)m->elsets[fa->elset].n * psg_fatigue_nsurf(fa);
    fprintf(o, " at %ld element surfaces of %s", n, m->elsets[fa->elset].name);
  }
  fprintf(o, " and at the element monitors\n");
}

double psg_fat_value(int comp, const double s[6])
{
  if (comp < 6) {
    return s[comp];
  }
  double e[3];
  principal(s, e);
  if (comp == PSG_FAT_P1) {
    return e[0];
  }
  const double a = fabs(e[0]) >= fabs(e[2]) ? e[0] : e[2]; /* largest magnitude */
  const double vm = gdr_mises(s);
  return a < 0.0 ? -vm : vm;
}

int psg_fatigue_rows(const gdr_model *m, const psg_spec *sp, const gdr_modalstress *ms,
                     psg_result *r, int **fat_of_live)
{
  *fat_of_live = NULL;
  const psg_fatigue *fa = &sp->fat;
  if (!fa->on || fa->elset < 0) {
    return 0;
  }
  const gdr_set *set = &m->elsets[fa->elset];
  long n = (long)set->n * psg_fatigue_nsurf(fa);
  int *block = malloc(sizeof(int) * ((size_t)m->nelems + 1));
  const int by_group = fa->comp >= 6;
  const int nmap = by_group ? ms->nrow / 6 : ms->nlive;
  int *fl = malloc(sizeof(int) * ((size_t)nmap + 1));
  r->fat_elem = malloc(sizeof(int) * ((size_t)n + 1));
  r->fat_surf = malloc(sizeof(int) * ((size_t)n + 1));
  r->fat_damage = calloc((size_t)n + 1, sizeof(double));
  r->fat_cycles = calloc((size_t)n + 1, sizeof(double));
  if (!block || !fl || !r->fat_elem || !r->fat_surf || !r->fat_damage || !r->fat_cycles) {
    free(block);
    free(fl);
    return gdr_error_push(GDR_ERR_NOMEM, __func__, __FILE__, __LINE__,
                          "*FATIGUE: out of memory for %ld counted element surfaces", n);
  }
  for (int e = 0; e < m->nelems; e++) {
    block[e] = -1;
  }
  for (int k = 0; k < ms->nelems; k++) {
    block[ms->order[k]] = k;
  }
  for (int l = 0; l < nmap; l++) {
    fl[l] = -1;
  }
  r->nfat = 0;
  for (int i = 0; i < set->n; i++) {
    const int e = set->item[i];
    for (int s = 0; s < 3; s++) {
      if (!((fa->surf_mask >> s) & 1)) {
        continue;
      }
      const long slot = r->nfat++;
      r->fat_elem[slot] = e;
      r->fat_surf[slot] = s;
      if (block[e] < 0) {
        continue; /* not in the stress rows: no stress, no cycles */
      }
      if (by_group) {
        fl[3 * block[e] + s] = (int)slot;
        continue;
      }
      const int live = ms->live[block[e] * GDR_MS_ROWS + 6 * s + fa->comp];
      if (live >= 0) { /* a row that no field reaches stays zero: no cycles */
        fl[live] = (int)slot;
      }
    }
  }
  free(block);
  *fat_of_live = fl;
  return 0;
}

/* ---- the counters of one envelope tile ------------------------------------------------------ */

int psg_fat_tile_alloc(psg_fat_tile *ft, int rows, int steps)
{
  memset(ft, 0, sizeof *ft);
  ft->rf = calloc((size_t)rows, sizeof *ft->rf);
  ft->stack = calloc((size_t)rows, sizeof *ft->stack);
  ft->slot = malloc(sizeof(int) * (size_t)rows);
  ft->x = malloc(sizeof(double) * (size_t)steps);
  ft->cyc_cap = (long)steps + FT_STACK0;
  ft->cyc.range = malloc(sizeof(double) * (size_t)ft->cyc_cap);
  ft->cyc.mean = malloc(sizeof(double) * (size_t)ft->cyc_cap);
  ft->cyc.count = malloc(sizeof(double) * (size_t)ft->cyc_cap);
  ft->cyc.cap = ft->cyc_cap;
  ft->rows = rows;
  GDR_CHECK(ft->rf && ft->stack && ft->slot && ft->x && ft->cyc.range && ft->cyc.mean &&
                ft->cyc.count,
            GDR_ERR_NOMEM, "*FATIGUE: out of memory for the rainflow counters");
  return 0;
}

void psg_fat_tile_free(psg_fat_tile *ft)
{
  for (int k = 0; ft->stack && k < ft->rows; k++) {
    free(ft->stack[k]);
  }
  free(ft->rf);
  free(ft->stack);
  free(ft->slot);
  free(ft->x);
  free(ft->cyc.range);
  free(ft->cyc.mean);
  free(ft->cyc.count);
  memset(ft, 0, sizeof *ft);
}

void psg_fat_tile_begin(psg_fat_tile *ft, const int *slot, const psg_fatigue *fa,
                        const gdr_modalstress *ms, int l0, int rb, int g0, int ng)
{
  ft->by_group = fa->comp >= 6;
  ft->comp = fa->comp;
  ft->ms = ms;
  ft->l0 = l0;
  ft->g0 = g0;
  ft->rb = ft->by_group ? ng : rb;
  ft->nactive = 0;
  const int first = ft->by_group ? g0 : l0;
  for (int k = 0; k < ft->rb; k++) {
    ft->slot[k] = slot[first + k];
    ft->nactive += ft->slot[k] >= 0;
  }
}

/* item k's samples of the block into ft->x: its live row, or its element surface's stress */
static void fat_samples(psg_fat_tile *ft, int k, const double *C, int rb, int tb)
{
  if (!ft->by_group) {
    for (int c = 0; c < tb; c++) {
      ft->x[c] = C[(size_t)c * rb + k];
    }
    return;
  }
  int idx[6];
  for (int j = 0; j < 6; j++) {
    const int l = ft->ms->live[6 * (ft->g0 + k) + j];
    idx[j] = l >= 0 ? l - ft->l0 : -1;
  }
  for (int c = 0; c < tb; c++) {
    double s[6];
    for (int j = 0; j < 6; j++) {
      s[j] = idx[j] >= 0 ? C[(size_t)c * rb + idx[j]] : 0.0;
    }
    ft->x[c] = psg_fat_value(ft->comp, s);
  }
}

/* room for `need` values on the stack of tile row k, and for `need` cycles */
static int fat_room(psg_fat_tile *ft, int k, long need)
{
  gdr_rainflow *rf = &ft->rf[k];
  if (!ft->stack[k] || need > rf->cap) {
    long cap = ft->stack[k] ? rf->cap : FT_STACK0;
    while (cap < need) {
      cap *= 2;
    }
    double *st = realloc(ft->stack[k], sizeof(double) * (size_t)cap);
    GDR_CHECK(st, GDR_ERR_NOMEM, "*FATIGUE: out of memory for a rainflow stack of %ld", cap);
    if (!ft->stack[k]) {
      gdr_rainflow_init(rf, st, cap, 0);
    } else {
      rf->stack = st;
      rf->cap = cap;
    }
    ft->stack[k] = st;
  }
  if (need > ft->cyc.cap) {
    long cap = ft->cyc.cap;
    while (cap < need) {
      cap *= 2;
    }
    double *a = realloc(ft->cyc.range, sizeof(double) * (size_t)cap);
    ft->cyc.range = a ? a : ft->cyc.range;
    double *b = realloc(ft->cyc.mean, sizeof(double) * (size_t)cap);
    ft->cyc.mean = b ? b : ft->cyc.mean;
    double *c = realloc(ft->cyc.count, sizeof(double) * (size_t)cap);
    ft->cyc.count = c ? c : ft->cyc.count;
    GDR_CHECK(a && b && c, GDR_ERR_NOMEM, "*FATIGUE: out of memory for %ld cycles", cap);
    ft->cyc.cap = cap;
  }
  return 0;
}

/* the cycles closed so far into the row's damage and count, then forgotten */
static void fat_take(psg_fat_tile *ft, const gdr_sn_curve *curve, long slot, psg_result *r)
{
  r->fat_damage[slot] += gdr_fatigue_damage(curve, &ft->cyc);
  for (long i = 0; i < ft->cyc.n; i++) {
    r->fat_cycles[slot] += ft->cyc.count[i];
  }
  ft->cyc.n = 0;
}

int psg_fat_tile_feed(psg_fat_tile *ft, const gdr_sn_curve *curve, const double *C, int rb,
                      int tb, psg_result *r)
{
  if (ft->nactive == 0) {
    return 0;
  }
  for (int k = 0; k < ft->rb; k++) {
    const long slot = ft->slot[k];
    if (slot < 0) {
      continue;
    }
    fat_samples(ft, k, C, rb, tb);
    GDR_CALL(fat_room(ft, k, (ft->stack[k] ? ft->rf[k].n : 0) + tb + 1));
    GDR_CALL(gdr_rainflow_feed(&ft->rf[k], ft->x, tb, &ft->cyc));
    fat_take(ft, curve, slot, r);
  }
  return 0;
}

int psg_fat_tile_finish(psg_fat_tile *ft, const gdr_sn_curve *curve, psg_result *r)
{
  for (int k = 0; k < ft->rb; k++) {
    const long slot = ft->slot[k];
    if (slot < 0 || !ft->stack[k]) {
      continue;
    }
    GDR_CALL(fat_room(ft, k, ft->rf[k].n + 1));
    GDR_CALL(gdr_rainflow_finish(&ft->rf[k], &ft->cyc));
    fat_take(ft, curve, slot, r);
    free(ft->stack[k]); /* the next tile's rows start afresh */
    ft->stack[k] = NULL;
  }
  return 0;
}

/* ---- the element monitors -------------------------------------------------------------------- */

int psg_fatigue_monitors(const psg_spec *sp, const int *mon_col, psg_result *r)
{
  const psg_fatigue *fa = &sp->fat;
  r->nfat_mon = 0;
  if (!fa->on) {
    return 0;
  }
  double t0 = gdr_timing_now();
  const long nt = r->nt;
  double *x = malloc(sizeof(double) * ((size_t)nt + 1));
  double *work = malloc(sizeof(double) * ((size_t)nt + 2));
  int rc = 0;
  GDR_CHECK_GOTO(rc, done, x && work, GDR_ERR_NOMEM, "*FATIGUE: out of memory");
  for (int k = 0; k < sp->nmon; k++) {
    if (sp->mon[k].kind != PSG_MON_ELEMENT) {
      continue;
    }
    const int j = r->nfat_mon++;
    r->fat_mon[j] = k;
    gdr_cycles *cy = &r->mon_cycles[j];
    cy->range = malloc(sizeof(double) * ((size_t)nt + 1));
    cy->mean = malloc(sizeof(double) * ((size_t)nt + 1));
    cy->count = malloc(sizeof(double) * ((size_t)nt + 1));
    cy->cap = nt + 1;
    GDR_CHECK_GOTO(rc, done, cy->range && cy->mean && cy->count, GDR_ERR_NOMEM,
                   "*FATIGUE: out of memory for the cycles of monitor %s", sp->mon[k].name);
    for (long n = 0; n < nt; n++) { /* from the columns monitors.csv holds */
      x[n] = psg_fat_value(fa->comp, r->mon + (size_t)n * r->nmoncol + mon_col[k]);
    }
    GDR_CALL_GOTO(rc, done, gdr_rainflow_count(x, nt, work, cy));
    r->mon_damage[j] = gdr_fatigue_damage(&fa->curve, cy);
  }
done:
  free(x);
  free(work);
  r->t_fatigue = gdr_timing_now() - t0;
  return rc;
}

double psg_fatigue_life(const psg_fatigue *fa, double damage)
{
  double dl = damage;
  if (fa->life_years > 0.0 &&
      gdr_fatigue_life_damage(damage, fa->crossings > 1 ? fa->crossings : 1.0, fa->per_year,
                              fa->life_years, &dl) != 0) {
    return damage; /* the deck's values were checked; not reached */
  }
  return dl;
}

void psg_fatigue_result_free(psg_result *r)
{
  free(r->fat_elem);
  free(r->fat_surf);
  free(r->fat_damage);
  free(r->fat_cycles);
  r->fat_elem = r->fat_surf = NULL;
  r->fat_damage = r->fat_cycles = NULL;
  for (int j = 0; j < r->nfat_mon; j++) {
    free(r->mon_cycles[j].range);
    free(r->mon_cycles[j].mean);
    free(r->mon_cycles[j].count);
  }
  memset(r->mon_cycles, 0, sizeof r->mon_cycles);
  r->nfat = 0;
  r->nfat_mon = 0;
}

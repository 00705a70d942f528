/* fatigue_output.c — the files and the printed lines of a passage's *FATIGUE (docs/fatigue.md):
 * fatigue.csv (the element monitors, then the worst element surfaces of the set), damage.csv
 * (every counted element surface), hotspots.csv (the worst, with their place), damage.vtu (per
 * element and surface, for ParaView) and ranges_<monitor>.csv (each element monitor's range
 * histogram). Damage is the Miner sum of the passage as run; damage_life is it scaled to the
 * design life; dsigma_e2_pa the damage-equivalent range at 2e6 cycles of damage_life. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "girder/csv.h"
#include "girder/error.h"
#include "girder/vtu.h"
#include "passage_fatigue.h"

#define FT_BINS 50 /* bins of a range histogram, up to the largest range */

static const char *const surf_name[3] = {"top", "mid", "bottom"};

typedef struct fat_ctx {
  const gdr_model *m;
  const psg_spec *sp;
  const psg_result *r;
  long *order; /* r->nfat slots, worst damage first */
} fat_ctx;

/* cycles, damage, damage_life, dsigma_e2_pa of one count */
static int damage_fields(gdr_csv *w, const psg_fatigue *fa, double cycles, double damage)
{
  const double dl = psg_fatigue_life(fa, damage);
  GDR_CALL(gdr_csv_double(w, cycles));
  GDR_CALL(gdr_csv_double(w, damage));
  GDR_CALL(gdr_csv_double(w, dl));
  GDR_CALL(gdr_csv_double(w, gdr_fatigue_equivalent_range(&fa->curve, dl, GDR_SN_NREF)));
  return 0;
}

static double cycles_total(const gdr_cycles *cy)
{
  double n = 0.0;
  for (long i = 0; i < cy->n; i++) {
    n += cy->count[i];
  }
  return n;
}

static int fatigue_rows(gdr_csv *w, const void *arg)
{
  const fat_ctx *o = arg;
  const psg_fatigue *fa = &o->sp->fat;
  const psg_result *r = o->r;
  for (int j = 0; j < r->nfat_mon; j++) {
    const psg_monitor *mo = &o->sp->mon[r->fat_mon[j]];
    GDR_CALL(gdr_csv_str(w, mo->name));
    GDR_CALL(gdr_csv_int(w, o->m->elems[mo->index].id));
    GDR_CALL(gdr_csv_str(w, surf_name[mo->surface]));
    GDR_CALL(gdr_csv_str(w, psg_fatigue_comp_name(fa->comp)));
    GDR_CALL(damage_fields(w, fa, cycles_total(&r->mon_cycles[j]), r->mon_damage[j]));
    GDR_CALL(gdr_csv_endrow(w));
  }
  for (long i = 0; i < r->nfat && i < fa->nhot; i++) {
    const long s = o->order[i];
    GDR_CALL(gdr_csv_str(w, ""));
    GDR_CALL(gdr_csv_int(w, o->m->elems[r->fat_elem[s]].id));
    GDR_CALL(gdr_csv_str(w, surf_name[r->fat_surf[s]]));
    GDR_CALL(gdr_csv_str(w, psg_fatigue_comp_name(fa->comp)));
    GDR_CALL(damage_fields(w, fa, r->fat_cycles[s], r->fat_damage[s]));
    GDR_CALL(gdr_csv_endrow(w));
  }
  return 0;
}

static int damage_rows(gdr_csv *w, const void *arg)
{
  const fat_ctx *o = arg;
  const psg_result *r = o->r;
  for (long s = 0; s < r->nfat; s++) {
    GDR_CALL(gdr_csv_int(w, o->m->elems[r->fat_elem[s]].id));
    GDR_CALL(gdr_csv_str(w, surf_name[r->fat_surf[s]]));
    GDR_CALL(gdr_csv_str(w, psg_fatigue_comp_name(o->sp->fat.comp)));
    GDR_CALL(damage_fields(w, &o->sp->fat, r->fat_cycles[s], r->fat_damage[s]));
    GDR_CALL(gdr_csv_endrow(w));
  }
  return 0;
}

static int hotspot_rows(gdr_csv *w, const void *arg)
{
  const fat_ctx *o = arg;
  const psg_result *r = o->r;
  for (long i = 0; i < r->nfat && i < o->sp->fat.nhot; i++) {
    const long s = o->order[i];
    double c[3];
    psg_elem_centroid(o->m, r->fat_elem[s], c);
    GDR_CALL(gdr_csv_int(w, i + 1));
    GDR_CALL(gdr_csv_int(w, o->m->elems[r->fat_elem[s]].id));
    GDR_CALL(gdr_csv_str(w, surf_name[r->fat_surf[s]]));
    GDR_CALL(gdr_csv_doubles(w, 3, c));
    GDR_CALL(damage_fields(w, &o->sp->fat, r->fat_cycles[s], r->fat_damage[s]));
    GDR_CALL(gdr_csv_endrow(w));
  }
  return 0;
}

/* the range histogram of element monitor j: FT_BINS bins up to its largest range */
static int range_rows(gdr_csv *w, const void *arg)
{
  const gdr_cycles *cy = arg;
  double top = 0.0;
  for (long i = 0; i < cy->n; i++) {
    top = fmax(top, cy->range[i]);
  }
  if (top <= 0.0) {
    return 0;
  }
  const double width = top * (1.0 + 1e-12) / FT_BINS;
  double counts[FT_BINS], over = 0.0;
  GDR_CALL(gdr_fatigue_histogram(cy, width, FT_BINS, counts, &over));
  for (int k = 0; k < FT_BINS; k++) {
    GDR_CALL(gdr_csv_double(w, k * width));
    GDR_CALL(gdr_csv_double(w, (k + 1) * width));
    GDR_CALL(gdr_csv_double(w, counts[k]));
    GDR_CALL(gdr_csv_endrow(w));
  }
  return 0;
}

/* damage.vtu: per element and counted surface the damage, the life damage and the equivalent
 * range (0 outside the set), and `counted` (1 in the set) */
static int write_damage_vtu(const char *dir, const fat_ctx *o, const double *xyz, const int *conn,
                            const int *eid)
{
  const gdr_model *m = o->m;
  const psg_result *r = o->r;
  const psg_fatigue *fa = &o->sp->fat;
  char path[4200];
  snprintf(path, sizeof path, "%s/damage.vtu", dir);
  double *a = calloc(9 * (size_t)m->nelems + 1, sizeof(double));
  int *in = calloc((size_t)m->nelems + 1, sizeof(int));
  gdr_vtu *w = NULL;
  int rc = 0;
  GDR_CHECK_GOTO(rc, fail, a && in, GDR_ERR_NOMEM, "damage.vtu: out of memory");
  for (long s = 0; s < r->nfat; s++) {
    const size_t e = (size_t)r->fat_elem[s], k = (size_t)r->fat_surf[s];
    const double dl = psg_fatigue_life(fa, r->fat_damage[s]);
    a[(3 * k) * m->nelems + e] = r->fat_damage[s];
    a[(3 * k + 1) * m->nelems + e] = dl;
    a[(3 * k + 2) * m->nelems + e] = gdr_fatigue_equivalent_range(&fa->curve, dl, GDR_SN_NREF);
    in[e] = 1;
  }
  GDR_CALL_GOTO(rc, fail,
                gdr_vtu_begin_cells(path, m->nnodes, xyz, m->nelems, conn, GDR_ELEM_MAXNODES,
                                    &w));
  GDR_CALL_GOTO(rc, fail,
                gdr_vtu_field_text(w, "units", "damage_*, damage_life_* [-]; dsigma_e2_* [Pa]; "
                                               "counted, element_id [-]"));
  for (int k = 0; k < 3; k++) {
    if (!((fa->surf_mask >> k) & 1)) {
      continue;
    }
    static const char *const what[3] = {"damage", "damage_life", "dsigma_e2"};
    for (int q = 0; q < 3; q++) {
      char name[48];
      snprintf(name, sizeof name, "%s_%s%s", what[q], surf_name[k], q == 2 ? "_pa" : "");
      GDR_CALL_GOTO(rc, fail, gdr_vtu_cell_data(w, name, 1, a + (3 * k + q) * m->nelems));
    }
  }
  GDR_CALL_GOTO(rc, fail, gdr_vtu_cell_data_int(w, "counted", 1, in));
  GDR_CALL_GOTO(rc, fail, gdr_vtu_cell_data_int(w, "element_id", 1, eid));
  free(a);
  free(in);
  GDR_CALL(gdr_vtu_end(&w));
  return 0;
fail:
  free(a);
  free(in);
  gdr_vtu_abort(&w);
  return rc;
}

typedef struct ranked {
  double damage;
  long slot;
} ranked;

static int worst_first(const void *pa, const void *pb)
{
  const ranked *a = pa, *b = pb;
  if (a->damage != b->damage) {
    return a->damage > b->damage ? -1 : 1;
  }
  return (a->slot > b->slot) - (a->slot < b->slot);
}

/* r->nfat slots by damage, worst first (ties in model order); malloc'd */
long *psg_fatigue_worst_order(const psg_result *r)
{
  long *o = malloc(sizeof(long) * ((size_t)r->nfat + 1));
  ranked *k = malloc(sizeof(ranked) * ((size_t)r->nfat + 1));
  if (!o || !k) {
    free(o);
    free(k);
    return NULL;
  }
  for (long s = 0; s < r->nfat; s++) {
    k[s] = (ranked){r->fat_damage[s], s};
  }
  qsort(k, (size_t)r->nfat, sizeof *k, worst_first);
  for (long s = 0; s < r->nfat; s++) {
    o[s] = k[s].slot;
  }
  free(k);
  return o;
}

int psg_fatigue_write(const char *dir, const gdr_model *m, const psg_spec *sp,
                      const psg_result *r, const double *xyz, const int *conn, const int *eid)
{
  if (!sp->fat.on) {
    return 0;
  }
  fat_ctx o = {m, sp, r, psg_fatigue_worst_order(r)};
  GDR_CHECK(o.order, GDR_ERR_NOMEM, "*FATIGUE: out of memory");
  static const char *const tail = "cycles,damage,damage_life,dsigma_e2_pa";
  char h[256];
  int rc = 0;
  snprintf(h, sizeof h, "monitor,element,surface,component,%s", tail);
  GDR_CALL_GOTO(rc, done, psg_write_csv(dir, "fatigue.csv", h, 17, fatigue_rows, &o));
  for (int j = 0; j < r->nfat_mon; j++) {
    char file[GDR_NAME_LEN + 16];
    snprintf(file, sizeof file, "ranges_%s.csv", sp->mon[r->fat_mon[j]].name);
    GDR_CALL_GOTO(rc, done, psg_write_csv(dir, file, "range_lo_pa,range_hi_pa,cycles", 0,
                                        range_rows, &r->mon_cycles[j]));
  }
  if (sp->fat.elset >= 0) {
    snprintf(h, sizeof h, "element,surface,component,%s", tail);
    GDR_CALL_GOTO(rc, done, psg_write_csv(dir, "damage.csv", h, 17, damage_rows, &o));
    snprintf(h, sizeof h, "rank,element,surface,x_m,y_m,z_m,%s", tail);
    GDR_CALL_GOTO(rc, done, psg_write_csv(dir, "hotspots.csv", h, 17, hotspot_rows, &o));
    GDR_CALL_GOTO(rc, done, write_damage_vtu(dir, &o, xyz, conn, eid));
  }
done:
  free(o.order);
  return rc;
}

void psg_fatigue_report(const gdr_model *m, const psg_spec *sp, const psg_result *r, FILE *log)
{
  const psg_fatigue *fa = &sp->fat;
  if (!fa->on) {
    return;
  }
  static const char *const kind[3] = {"direct stress", "shear stress", "user"};
  fprintf(log, "  fatigue: detail %s (%s curve, range at 2e6 cycles %.4g MPa, gamma_Ff %.3g, "
          "gamma_Mf %.3g), %s", fa->detail, kind[fa->curve.kind], fa->curve.s_c * 1e-6,
          fa->curve.gamma_ff, fa->curve.gamma_mf, psg_fatigue_comp_name(fa->comp));
  if (fa->life_years > 0.0) {
    fprintf(log, "; life %.4g years of %.4g crossings a year", fa->life_years, fa->per_year);
  }
  fputc('\n', log);
  for (int j = 0; j < r->nfat_mon; j++) {
    const double dl = psg_fatigue_life(fa, r->mon_damage[j]);
    fprintf(log, "    %-12s %.4g cycles, damage %.4g, over the life %.4g, dsigma_E2 %.4g MPa\n",
            sp->mon[r->fat_mon[j]].name, cycles_total(&r->mon_cycles[j]), r->mon_damage[j], dl,
            gdr_fatigue_equivalent_range(&fa->curve, dl, GDR_SN_NREF) * 1e-6);
  }
  if (fa->elset >= 0 && r->nfat > 0) {
    long worst = 0;
    for (long s = 1; s < r->nfat; s++) {
      worst = r->fat_damage[s] > r->fat_damage[worst] ? s : worst;
    }
    double c[3];
    psg_elem_centroid(m, r->fat_elem[worst], c);
    const double dl = psg_fatigue_life(fa, r->fat_damage[worst]);
    fprintf(log, "    set %s: %ld element surfaces counted; worst element %d (%s; x %.2f, y %.2f, "
            "z %.2f m) damage %.4g, over the life %.4g, dsigma_E2 %.4g MPa\n",
            m->elsets[fa->elset].name, r->nfat, m->elems[r->fat_elem[worst]].id,
            surf_name[r->fat_surf[worst]], c[0], c[1], c[2], r->fat_damage[worst], dl,
            gdr_fatigue_equivalent_range(&fa->curve, dl, GDR_SN_NREF) * 1e-6);
  }
}

/* fatigue_deck.c — the fatigue keywords of a passage (docs/fatigue.md): *FATIGUE DETAIL (model
 * data: a fatigue strength curve of EN 1993-1-9 §7 by its detail category, or a user curve by
 * points, with the partial factors γ_Ff and γ_Mf) and *FATIGUE (inside a *PASSAGE step: which
 * stress component at which surfaces of which element set is counted, the design life). Every
 * card goes through its table (params.h), so a misspelt, empty, repeated or out-of-range value
 * is an error at file:line. A detail is also named without a card: D<category> for the direct
 * stress curve and T<category> for the shear stress curve of an EN 1993-1-9 category, with
 * γ_Ff = γ_Mf = 1 (the curve itself). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "girder/error.h"
#include "girder/fatigue.h"
#include "girder/params.h"
#include "girder/passage.h"
#include "passage_internal.h"

#define END {NULL, 0, 0, 0, 0, NULL, NULL, NULL, NULL}
#define NOLIM 1, 0
#define MPA 1e6 /* a category or a range in N/mm2 = MPa, to Pa */

enum { FD_NAME, FD_TYPE, FD_CATEGORY, FD_GAMMA_FF, FD_GAMMA_MF, FD_CUTOFF, FD_COUNT };

const gdr_param_spec psg_fatigue_detail_params[] = {
    [FD_NAME] = {"NAME", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL,
                 "name of the detail, for DETAIL= of *FATIGUE"},
    [FD_TYPE] = {"TYPE", GDR_PK_WORD, 0, NOLIM, "DIRECT|SHEAR|USER", NULL, "DIRECT",
                 "DIRECT: the EN 1993-1-9 direct stress curve (m = 3 to 5e6 cycles, m = 5 to "
                 "the cut-off at 1e8); SHEAR: its shear stress curve (m = 5 to the cut-off at "
                 "1e8); USER: the curve through the data lines' points"},
    [FD_CATEGORY] = {"CATEGORY", GDR_PK_REAL, GDR_PF_GT_MIN, 0, 1000, NULL, "MPa",
                     "- (required but for USER)",
                     "detail category: the stress range at 2e6 cycles (EN 1993-1-9 Tables "
                     "8.1-8.10); DIRECT and SHEAR only, required there"},
    [FD_GAMMA_FF] = {"GAMMA FF", GDR_PK_REAL, 0, 1, 10, NULL, "-", "1.0",
                     "partial factor on the stress ranges (EN 1993-1-9 §3(7): 1.0 recommended)"},
    [FD_GAMMA_MF] = {"GAMMA MF", GDR_PK_REAL, 0, 1, 1.35, NULL, "-", "1.0",
                     "partial factor on the fatigue strength (EN 1993-1-9 Table 3.1: 1.0 ... "
                     "1.35 by assessment method and consequence of failure)"},
    [FD_CUTOFF] = {"CUTOFF", GDR_PK_REAL, 0, 0, 1000, NULL, "MPa", "0 (none)",
                   "USER only: no damage below this range; at most the last point's range"},
    [FD_COUNT] = END,
};

static const gdr_param_spec f_point[2] = {
    {"range", GDR_PK_REAL, GDR_PF_GT_MIN, 0, 1e4, NULL, "MPa", NULL, "stress range"},
    {"cycles", GDR_PK_REAL, GDR_PF_GT_MIN, 0, 1e15, NULL, "-", NULL, "cycles to failure"},
};

enum { FT_DETAIL, FT_ELSET, FT_COMPONENT, FT_SURFACES, FT_LIFE, FT_PER_YEAR, FT_HOTSPOTS,
       FT_COUNT };

const gdr_param_spec psg_fatigue_params[] = {
    [FT_DETAIL] = {"DETAIL", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL,
                   "the fatigue strength curve: a *FATIGUE DETAIL, or D<category> (direct "
                   "stress curve, e.g. D71) / T<category> (shear, e.g. T100) of an EN 1993-1-9 "
                   "category with partial factors 1"},
    [FT_ELSET] = {"ELSET", GDR_PK_NAME, 0, NOLIM, NULL, NULL, "the monitors only",
                  "element set whose every element and surface is counted (damage.csv, "
                  "damage.vtu, hotspots.csv)"},
    [FT_COMPONENT] = {"COMPONENT", GDR_PK_WORD, 0, NOLIM, "SXX|SYY|SZZ|SXY|SYZ|SXZ|P1|SMISES",
                      NULL, "SXX",
                      "stress counted: a component of the global-frame tensor (results.h), P1 "
                      "the largest principal stress, SMISES the von Mises stress with the sign "
                      "of the principal stress of largest magnitude"},
    [FT_SURFACES] = {"SURFACES", GDR_PK_WORD, 0, NOLIM, "TOP|MID|BOTTOM|FACES|ALL", NULL,
                     "FACES", "surfaces of the set's elements counted: one, FACES (top and "
                     "bottom) or ALL; element monitors are counted at their own surface"},
    [FT_LIFE] = {"DESIGN LIFE", GDR_PK_REAL, GDR_PF_GT_MIN, 0, 1000, NULL, "years",
                 "none: damage_life = damage",
                 "design life the damage is scaled to, with LORRIES PER YEAR"},
    [FT_PER_YEAR] = {"LORRIES PER YEAR", GDR_PK_REAL, GDR_PF_GT_MIN, 0, 1e9, NULL, "1/year",
                     "none (with DESIGN LIFE)", "crossings like the step's per year (with DESIGN LIFE): the damage "
                     "of one crossing of the step's vehicles times this times the life; a "
                     "sweep's mean case, a *TRAFFIC stream's mean lorry"},
    [FT_HOTSPOTS] = {"HOTSPOTS", GDR_PK_INT, 0, 1, 100000, NULL, "-", "20",
                     "the worst element surfaces listed in hotspots.csv"},
    [FT_COUNT] = END,
};

/* The curve of *FATIGUE DETAIL card c into *curve. */
static int read_detail(const gdr_deck *d, const gdr_deck_card *c, gdr_sn_curve *curve)
{
  gdr_param_value v[FD_COUNT];
  GDR_CALL(gdr_params_read(d, c, psg_fatigue_detail_params, v));
  const int type = v[FD_TYPE].given ? v[FD_TYPE].integer : GDR_SN_DIRECT;
  const double gff = v[FD_GAMMA_FF].given ? v[FD_GAMMA_FF].real : 1.0;
  const double gmf = v[FD_GAMMA_MF].given ? v[FD_GAMMA_MF].real : 1.0;
  const char *name = v[FD_NAME].text;
  if (type == GDR_SN_USER) {
    if (v[FD_CATEGORY].given) {
      return gdr_deck_error(d, c->file, c->line, c->keyword,
                            "detail %s: CATEGORY= is for TYPE=DIRECT or SHEAR; a USER curve is "
                            "given by its points", name);
    }
    if (c->ndata < 2 || c->ndata > GDR_SN_MAXSEG + 1) {
      return gdr_deck_error(d, c->file, c->line, c->keyword,
                            "detail %s: a USER curve needs 2 to %d data lines 'range [MPa], "
                            "cycles', it has %d", name, GDR_SN_MAXSEG + 1, c->ndata);
    }
    double s[GDR_SN_MAXSEG + 1], n[GDR_SN_MAXSEG + 1];
    for (int i = 0; i < c->ndata; i++) {
      const gdr_deck_line *dl = &c->data[i];
      GDR_CALL(gdr_fields_check(d, c, dl, 2, 2));
      gdr_param_value f;
      GDR_CALL(gdr_field_read(d, c, dl, 0, &f_point[0], &f));
      s[i] = f.real * MPA;
      GDR_CALL(gdr_field_read(d, c, dl, 1, &f_point[1], &f));
      n[i] = f.real;
      if (i > 0 && !(s[i] < s[i - 1] && n[i] > n[i - 1])) {
        return gdr_deck_error(d, dl->file, dl->line, c->keyword,
                              "detail %s: the points go to smaller ranges and more cycles, "
                              "this one does not", name);
      }
    }
    const double cut = v[FD_CUTOFF].given ? v[FD_CUTOFF].real * MPA : 0.0;
    if (cut > s[c->ndata - 1]) {
      return gdr_deck_error(d, c->file, c->line, c->keyword,
                            "detail %s: CUTOFF=%s MPa is above the last point's range", name,
                            v[FD_CUTOFF].text);
    }
    GDR_CALL(gdr_sn_user(c->ndata, s, n, cut, gff, gmf, curve));
    return 0;
  }
  if (!v[FD_CATEGORY].given || v[FD_CUTOFF].given || c->ndata > 0) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "detail %s: TYPE=%s %s", name, type ? "SHEAR" : "DIRECT",
                          !v[FD_CATEGORY].given ? "needs CATEGORY= (the detail category, MPa)"
                          : v[FD_CUTOFF].given  ? "has its own cut-off: CUTOFF= is for USER"
                                                : "takes no data lines (USER curves do)");
  }
  if (!gdr_sn_en_category(v[FD_CATEGORY].real)) {
    gdr_deck_warn(d, c->file, c->line, c->keyword,
                  "detail %s: CATEGORY=%s MPa is none of the EN 1993-1-9 categories", name,
                  v[FD_CATEGORY].text);
  }
  const double dsc = v[FD_CATEGORY].real * MPA;
  GDR_CALL(type == GDR_SN_SHEAR ? gdr_sn_en_shear(dsc, gff, gmf, curve)
                                : gdr_sn_en_direct(dsc, gff, gmf, curve));
  return 0;
}

/* D<category> / T<category>: an EN 1993-1-9 curve with partial factors 1; 1 if name is one */
static int builtin_detail(const char *name, gdr_sn_curve *curve)
{
  const char k = name[0];
  if ((k != 'D' && k != 'd' && k != 'T' && k != 't') || !name[1]) {
    return 0;
  }
  int cat = 0;
  if (gdr_parse_int(name + 1, &cat) != 0 || !gdr_sn_en_category(cat)) {
    return 0;
  }
  if (k == 'T' || k == 't') {
    return gdr_sn_en_shear(cat * MPA, 1.0, 1.0, curve) == 0;
  }
  return gdr_sn_en_direct(cat * MPA, 1.0, 1.0, curve) == 0;
}

/* The curve named DETAIL= (a *FATIGUE DETAIL card first, then the built-in names). */
static int find_detail(const gdr_deck *d, const gdr_deck_card *c, const char *name,
                       gdr_sn_curve *curve)
{
  for (int i = 0; i < d->ncards; i++) {
    const gdr_deck_card *dc = &d->cards[i];
    const char *n = strcmp(dc->keyword, "FATIGUE DETAIL") == 0
                        ? gdr_deck_param_value(dc, "NAME") : NULL;
    if (n && strcasecmp(n, name) == 0) {
      GDR_CALL(read_detail(d, dc, curve));
      return 0;
    }
  }
  if (builtin_detail(name, curve)) {
    return 0;
  }
  return gdr_deck_error(d, c->file, c->line, c->keyword,
                        "DETAIL=%s: no *FATIGUE DETAIL of that name, and not D<category> or "
                        "T<category> of an EN 1993-1-9 category (e.g. D71, T100)", name);
}

int psg_fatigue_read(const gdr_deck *d, const gdr_model *m, int card, psg_fatigue *fa)
{
  const gdr_deck_card *c = &d->cards[card];
  gdr_param_value v[FT_COUNT];
  memset(fa, 0, sizeof *fa);
  GDR_CALL(gdr_params_read(d, c, psg_fatigue_params, v));
  if (c->ndata > 0) {
    return gdr_deck_error(d, c->data[0].file, c->data[0].line, c->keyword,
                          "takes no data lines");
  }
  fa->on = 1;
  fa->card = card;
  gdr_deck_upper_copy(fa->detail, sizeof fa->detail, v[FT_DETAIL].text);
  GDR_CALL(find_detail(d, c, v[FT_DETAIL].text, &fa->curve));
  fa->elset = -1;
  if (v[FT_ELSET].given) {
    fa->elset = gdr_model_find_elset(m, v[FT_ELSET].text);
    if (fa->elset < 0) {
      return gdr_deck_error(d, c->file, c->line, c->keyword, "ELSET=%s: no such element set",
                            v[FT_ELSET].text);
    }
  }
  fa->comp = v[FT_COMPONENT].given ? v[FT_COMPONENT].integer : 0;
  static const int masks[5] = {1, 2, 4, 5, 7}; /* TOP MID BOTTOM FACES ALL */
  fa->surf_mask = masks[v[FT_SURFACES].given ? v[FT_SURFACES].integer : 3];
  fa->nhot = v[FT_HOTSPOTS].given ? v[FT_HOTSPOTS].integer : 20;
  if (v[FT_LIFE].given != v[FT_PER_YEAR].given) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "DESIGN LIFE= and LORRIES PER YEAR= go together (the damage of the "
                          "life is that of one crossing times their product)");
  }
  fa->life_years = v[FT_LIFE].given ? v[FT_LIFE].real : 0.0;
  fa->per_year = v[FT_PER_YEAR].given ? v[FT_PER_YEAR].real : 0.0;
  return 0;
}

/* Every *FATIGUE DETAIL card: model data (before the first *STEP), a unique name, a curve that
 * reads. */
int psg_fatigue_details_check(const gdr_deck *d)
{
  int after_step = 0;
  for (int i = 0; i < d->ncards; i++) {
    const gdr_deck_card *c = &d->cards[i];
    if (strcmp(c->keyword, "STEP") == 0) {
      after_step = 1;
      continue;
    }
    if (strcmp(c->keyword, "FATIGUE DETAIL") != 0) {
      continue;
    }
    if (after_step) {
      return gdr_deck_error(d, c->file, c->line, c->keyword,
                            "is model data: it belongs before the first *STEP");
    }
    gdr_sn_curve curve;
    GDR_CALL(read_detail(d, c, &curve));
    const char *name = gdr_deck_param_value(c, "NAME");
    for (int j = 0; j < i; j++) {
      const gdr_deck_card *o = &d->cards[j];
      const char *on = strcmp(o->keyword, "FATIGUE DETAIL") == 0
                           ? gdr_deck_param_value(o, "NAME") : NULL;
      if (on && strcasecmp(on, name) == 0) {
        return gdr_deck_error(d, c->file, c->line, c->keyword,
                              "detail %s: a second *FATIGUE DETAIL of that name (the first at "
                              "line %d)", name, o->line);
      }
    }
  }
  return 0;
}

/* meshout.c — writes a model as a plain Abaqus/CalculiX input deck (the keywords that both
 * read: Abaqus Keywords Reference, CalculiX ccx 2.20 User's Manual), e.g. the mesh that
 * *BOX GIRDER generates, so that CalculiX or another program can run it unchanged. */
#include "girder/meshout.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "girder/error.h"
#include "girder/input.h"
#include "girder/passage.h"
#include "girder/file.h"

#define GDR_MESHOUT_PER_LINE 10 /* ids per *NSET / *ELSET data line (ccx allows 16) */

typedef struct mo {
  gdr_file of;
  FILE *log;
  int nwarn;
  gdr_meshout_opts opts;
  const gdr_deck *deck; /* the deck's own cards for opts.whole; NULL: the model only */
  char num[8][32];      /* the last few numbers of num(), so that one put() can hold several */
  int inum;
} mo;

/* v with the fewest significant digits that read back to the same double (C's strtod is
 * correctly rounded), so 0.03 is written as 0.03 and not as 0.029999999999999999. */
static const char *num(mo *w, double v)
{
  char *b = w->num[w->inum++ % 8];
  for (int p = 1; p <= 17; p++) {
    snprintf(b, 32, "%.*g", p, v);
    if (strtod(b, NULL) == v) {
      break;
    }
  }
  return b;
}

static void put(mo *w, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void put(mo *w, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  if (vfprintf(w->of.f, fmt, ap) < 0) {
    gdr_file_fail(&w->of);
  }
  va_end(ap);
}

static void warn(mo *w, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void warn(mo *w, const char *fmt, ...)
{
  va_list ap;
  w->nwarn++;
  if (w->log) {
    fprintf(w->log, "warning: ");
    va_start(ap, fmt);
    vfprintf(w->log, fmt, ap);
    va_end(ap);
    fputc('\n', w->log);
  }
}

/* Deck ids of a node (is_node) or element set, GDR_MESHOUT_PER_LINE per line. */
static void write_ids(mo *w, const gdr_model *m, const int *idx, int n, int is_node)
{
  for (int i = 0; i < n; i++) {
    int id = is_node ? m->nodes[idx[i]].id : m->elems[idx[i]].id;
    put(w, "%d%s", id,
        (i + 1) % GDR_MESHOUT_PER_LINE == 0 || i + 1 == n ? ",\n" : ", ");
  }
}

/* *BOUNDARY data lines: runs of consecutive DOFs of one node with one value as "n, a, b[, v]". */
static void write_bcs(mo *w, const gdr_model *m, const gdr_bc *bc, int nbc)
{
  for (int i = 0; i < nbc;) {
    int j = i;
    while (j + 1 < nbc && bc[j + 1].node == bc[i].node && bc[j + 1].dof == bc[j].dof + 1 &&
           bc[j + 1].value == bc[i].value) {
      j++;
    }
    put(w, "%d, %d, %d", m->nodes[bc[i].node].id, bc[i].dof + 1, bc[j].dof + 1);
    if (bc[i].value != 0.0) {
      put(w, ", %s", num(w, bc[i].value));
    }
    put(w, "\n");
    i = j + 1;
  }
}

static int same_bcs(const gdr_bc *a, int na, const gdr_bc *b, int nb)
{
  if (na != nb) {
    return 0;
  }
  for (int i = 0; i < na; i++) {
    if (a[i].node != b[i].node || a[i].dof != b[i].dof || a[i].value != b[i].value) {
      return 0;
    }
  }
  return 1;
}

static void write_loads(mo *w, const gdr_model *m, const gdr_step *s, int *loads_written)
{
  if (s->ncload > 0 || *loads_written) {
    put(w, "*CLOAD%s\n", *loads_written ? ", OP=NEW" : "");
    for (int i = 0; i < s->ncload; i++) {
      const gdr_cload *c = &s->cload[i];
      put(w, "%d, %d, %s\n", m->nodes[c->node].id, c->dof + 1, num(w, c->value));
    }
  }
  if (s->ndload > 0 || *loads_written) {
    put(w, "*DLOAD%s\n", *loads_written ? ", OP=NEW" : "");
    for (int i = 0; i < s->ndload; i++) {
      const gdr_dload *d = &s->dload[i];
      int id = m->elems[d->element].id;
      if (d->kind == GDR_DLOAD_P) {
        put(w, "%d, P, %s\n", id, num(w, d->value));
      } else {
        put(w, "%d, GRAV, %s, %s, %s, %s\n", id, num(w, d->value), num(w, d->dir[0]),
            num(w, d->dir[1]), num(w, d->dir[2]));
      }
    }
  }
  if (s->ncload > 0 || s->ndload > 0) {
    *loads_written = 1;
  }
}

static int set_name_taken(const gdr_model *m, const char *name)
{
  return gdr_model_find_elset(m, name) >= 0;
}

/* *NODE, and one *ELEMENT card per element type (with an element set E<type> unless the
 * model has a set of that name). */
static void write_mesh(mo *w, const gdr_model *m)
{
  put(w, "*NODE\n");
  for (int i = 0; i < m->nnodes; i++) {
    const gdr_node *n = &m->nodes[i];
    put(w, "%d, %s, %s, %s\n", n->id, num(w, n->x[0]), num(w, n->x[1]), num(w, n->x[2]));
  }
  for (int t = 0; t < GDR_ELEM_NTYPES; t++) {
    int count = 0;
    for (int e = 0; e < m->nelems; e++) {
      count += m->elems[e].type == t;
    }
    if (count == 0) {
      continue;
    }
    char es[GDR_NAME_LEN];
    snprintf(es, sizeof es, "E%s", gdr_elem_type_name(t));
    if (set_name_taken(m, es)) {
      put(w, "*ELEMENT, TYPE=%s\n", gdr_elem_type_name(t));
    } else {
      put(w, "*ELEMENT, TYPE=%s, ELSET=%s\n", gdr_elem_type_name(t), es);
    }
    for (int e = 0; e < m->nelems; e++) {
      const gdr_element *el = &m->elems[e];
      if (el->type != t) {
        continue;
      }
      put(w, "%d", el->id);
      for (int k = 0; k < gdr_elem_nnodes(t); k++) {
        put(w, ", %d", m->nodes[el->node[k]].id);
      }
      put(w, "\n");
    }
  }
}

/* *NSET and *ELSET cards of the non-empty sets; an empty one as a comment. */
static void write_sets(mo *w, const gdr_model *m, const gdr_set *sets, int n, int is_node)
{
  const char *card = is_node ? "NSET" : "ELSET";
  for (int i = 0; i < n; i++) {
    if (sets[i].n > 0) {
      put(w, "*%s, %s=%s\n", card, card, sets[i].name);
      write_ids(w, m, sets[i].item, sets[i].n, is_node);
    } else {
      put(w, "** %s set %s is empty\n", is_node ? "node" : "element", sets[i].name);
    }
  }
}

/* The non-structural mass per area of every element, one *NONSTRUCTURAL MASS per distinct
 * value (ascending) on an element set NSM<k> of the elements that carry it. */
static void write_nonstructural(mo *w, const gdr_model *m)
{
  double prev = 0.0;
  for (int k = 1;; k++) {
    double v = INFINITY;
    for (int e = 0; e < m->nelems; e++) {
      double q = gdr_model_elem_nsm(m, e);
      if (q > prev && q < v) {
        v = q;
      }
    }
    if (v == INFINITY) {
      return;
    }
    char es[GDR_NAME_LEN];
    int n = k;
    do {
      snprintf(es, sizeof es, "NSM%d", n++);
    } while (set_name_taken(m, es));
    put(w, "*ELSET, ELSET=%s\n", es);
    int col = 0;
    for (int e = 0; e < m->nelems; e++) {
      if (gdr_model_elem_nsm(m, e) == v) {
        put(w, col == 0 ? "%d" : ", %d", m->elems[e].id);
        if (++col == 16) {
          put(w, "\n");
          col = 0;
        }
      }
    }
    put(w, col ? "\n*NONSTRUCTURAL MASS, ELSET=%s, UNITS=MASS PER AREA\n%s\n"
               : "*NONSTRUCTURAL MASS, ELSET=%s, UNITS=MASS PER AREA\n%s\n",
        es, num(w, v));
    prev = v;
  }
}

/* *MATERIAL with *ELASTIC and *DENSITY, *SHELL SECTION; non-default *SHELL CONTROLS, which no
 * standard keyword says, as a comment and a warning. */
static void write_properties(mo *w, const gdr_model *m)
{
  for (int i = 0; i < m->nmaterials; i++) {
    const gdr_material *mt = &m->materials[i];
    put(w, "*MATERIAL, NAME=%s\n", mt->name);
    if (mt->has_elastic) {
      put(w, "*ELASTIC\n%s, %s\n", num(w, mt->E), num(w, mt->nu));
    }
    if (mt->has_density) {
      put(w, "*DENSITY\n%s\n", num(w, mt->rho));
    }
  }
  for (int s = 0; s < m->nsections; s++) {
    const gdr_section *sc = &m->sections[s];
    put(w, "*SHELL SECTION, ELSET=%s, MATERIAL=%s", m->elsets[sc->elset].name,
        m->materials[sc->material].name);
    if (sc->offset != 0.0) {
      put(w, ", OFFSET=%s", num(w, sc->offset));
    }
    put(w, "\n%s\n", num(w, sc->thickness));
  }
  write_nonstructural(w, m);
  gdr_controls cd = gdr_controls_default();
  if (m->controls.drill != cd.drill || m->controls.hourglass != cd.hourglass) {
    put(w, "** girder *SHELL CONTROLS, DRILL=%s, HOURGLASS=%s is not a standard keyword "
           "and is left out\n",
        num(w, m->controls.drill), num(w, m->controls.hourglass));
    warn(w, "non-default *SHELL CONTROLS (DRILL=%g, HOURGLASS=%g) cannot be written with standard "
            "keywords; left out",
         m->controls.drill, m->controls.hourglass);
  }
}

/* *FREQUENCY of step k (number of modes, then fmin and fmax when given); MASS=LUMPED, which is
 * not standard, as a comment and a warning. */
static void write_frequency(mo *w, const gdr_step *s, int k)
{
  if (s->lumped_mass) {
    put(w, "** girder's MASS=LUMPED is not a standard parameter; consistent mass here\n");
    warn(w, "step %d (%s): MASS=LUMPED is not standard and is left out (consistent mass)", k + 1,
         s->name);
  }
  put(w, "*FREQUENCY\n%d", s->nmodes);
  if (s->fmin_hz > 0.0 || s->fmax_hz > 0.0) {
    put(w, ", %s", num(w, s->fmin_hz));
  }
  if (s->fmax_hz > 0.0) {
    put(w, ", %s", num(w, s->fmax_hz));
  }
  put(w, "\n");
}

/* One deck card as it was read: keyword, parameters and data lines with the fields' own text,
 * so that girder reads it back to the same values. */
static void write_card(mo *w, const gdr_deck_card *c)
{
  put(w, "*%s", c->keyword);
  for (int i = 0; i < c->nparams; i++) {
    put(w, ", %s", c->param[i].name);
    if (c->param[i].value) {
      put(w, "=%s", c->param[i].value);
    }
  }
  put(w, "\n");
  for (int l = 0; l < c->ndata; l++) {
    const gdr_deck_line *d = &c->data[l];
    for (int f = 0; f < d->nfields; f++) {
      put(w, "%s%s", f ? ", " : "", d->field[f]);
    }
    put(w, "\n");
  }
}

/* A *LANE given by OFFSET= from the model's axis, which the written deck does not have: the same
 * centre line by its POINTS (shortest round-trip numbers, so that it is the same lane). */
static int write_offset_lane(mo *w, const gdr_input *in, int card)
{
  const gdr_deck_card *c = &in->deck->cards[card];
  double *xyz = NULL;
  int n = 0;
  if (gdr_passage_lane_points(in->deck, in->model, card, &xyz, &n) != 0) {
    gdr_error_clear();
    return -1;
  }
  const char *dir = gdr_deck_param_value(c, "DIRECTION");
  put(w, "** OFFSET=%s from the girder's axis, by its points (this deck has no axis)\n",
      gdr_deck_param_value(c, "OFFSET"));
  put(w, "*LANE, NAME=%s, POINTS%s%s\n", gdr_deck_param_value(c, "NAME"),
      dir ? ", DIRECTION=" : "", dir ? dir : "");
  for (int i = 0; i < n; i++) {
    put(w, "%s, %s, %s\n", num(w, xyz[3 * i]), num(w, xyz[3 * i + 1]), num(w, xyz[3 * i + 2]));
  }
  free(xyz);
  return 0;
}

/* The cards of the modules beyond the FE reader (vehicles, roads, passages, ...) at model
 * level (step < 0) or inside the step-th *STEP of the deck, as they were read. */
static void write_module_cards(mo *w, const gdr_input *in, int step)
{
  const gdr_deck *d = in->deck;
  int k = -1, inside = 0;
  for (int c = 0; c < d->ncards; c++) {
    const char *kw = d->cards[c].keyword;
    if (strcmp(kw, "STEP") == 0) {
      k++;
      inside = 1;
    } else if (strcmp(kw, "END STEP") == 0) {
      inside = 0;
    } else if ((inside ? k : -1) == step && gdr_input_module_card(in, c)) {
      if (strcmp(kw, "LANE") != 0 || !gdr_deck_param_value(&d->cards[c], "OFFSET") ||
          write_offset_lane(w, in, c) != 0) {
        write_card(w, &d->cards[c]);
      }
    }
  }
}

/* CalculiX's output requests on the shell's own nodes: without OUTPUT=2D it writes the results
 * of the brick elements it expands the shells into. */
static void write_ccx_requests(mo *w)
{
  put(w, "*NODE FILE, OUTPUT=2D\nU\n*EL FILE, OUTPUT=2D\nS\n");
}

/* The step's own output requests (a later step inherits them from the written deck as from the
 * read one); --ccx writes the PRINT cards only, its FILE cards being write_ccx_requests'. */
static void write_requests(mo *w, const gdr_model *m, const gdr_step *s)
{
  static const char *const card[2][2] = {{"NODE FILE", "EL FILE"}, {"NODE PRINT", "EL PRINT"}};
  for (int i = 0; i < s->own_req; i++) {
    const gdr_outreq *q = &s->req[i];
    if (w->opts.ccx && q->dest == GDR_OUT_FILE) {
      continue;
    }
    put(w, "*%s", card[q->dest][q->elements]);
    if (q->set >= 0) {
      put(w, ", %s=%s", q->elements ? "ELSET" : "NSET",
          q->elements ? m->elsets[q->set].name : m->nsets[q->set].name);
    }
    if (q->frequency != 1) {
      put(w, ", FREQUENCY=%d", q->frequency);
    }
    put(w, "\n");
    int n = 0;
    for (int k = 0; k < GDR_OUT_NKEYS; k++) {
      if ((q->keys >> k) & 1u) {
        put(w, "%s%s", n++ ? ", " : "", gdr_out_key_name(k));
      }
    }
    put(w, "\n");
  }
}

typedef struct step_state {
  const gdr_bc *prev_bc;
  int prev_nbc;
  int loads_written;
} step_state;

/* Step k: *STEP with its name (CalculiX warns on NAME=, so --ccx leaves it in a comment), the
 * procedure, *BOUNDARY, OP=NEW where the conditions change, the loads of a static step; an
 * extension step as its own cards (opts.whole) or as a comment and a warning. */
static void write_step(mo *w, const gdr_input *in, const gdr_model *m, int k, step_state *ss,
                       gdr_meshout_info *info)
{
  const gdr_step *s = &m->steps[k];
  const int ext = s->kind == GDR_STEP_EXTENSION;
  if (ext && !(w->opts.whole && in)) {
    put(w, "** step %d (%s): girder extension procedure, not a standard keyword; left out\n",
        k + 1, s->name);
    warn(w, "step %d (%s) is a girder extension procedure (e.g. vehicle-bridge interaction) and "
            "is left out of the plain deck (girder mesh --all keeps it)",
         k + 1, s->name);
    return;
  }
  if (w->opts.ccx) {
    put(w, "** step %d: %s\n*STEP\n", k + 1, s->name);
  } else {
    put(w, "*STEP, NAME=%s\n", s->name);
  }
  if (s->kind == GDR_STEP_FREQUENCY) {
    write_frequency(w, s, k);
  } else if (s->kind == GDR_STEP_STATIC) {
    put(w, "*STATIC\n");
  }
  if (!same_bcs(s->bc, s->nbc, ss->prev_bc, ss->prev_nbc)) {
    put(w, "*BOUNDARY, OP=NEW\n");
    write_bcs(w, m, s->bc, s->nbc);
    ss->prev_bc = s->bc;
    ss->prev_nbc = s->nbc;
  }
  if (s->kind == GDR_STEP_STATIC) {
    write_loads(w, m, s, &ss->loads_written);
  }
  if (w->opts.ccx && !ext) {
    write_ccx_requests(w);
  }
  if (!ext) {
    write_requests(w, m, s);
  }
  if (w->opts.whole && in) {
    write_module_cards(w, in, k);
  }
  put(w, "*END STEP\n");
  if (info) {
    info->n_steps_written++;
  }
}

static void write_steps(mo *w, const gdr_input *in, const gdr_model *m, gdr_meshout_info *info)
{
  step_state ss = {m->bc, m->nbc, 0};
  for (int k = 0; k < m->nsteps; k++) {
    write_step(w, in, m, k, &ss, info);
  }
}

/* *BEAM SECTION OFFSET of a beam section that has one */
static void write_beam_offset(mo *w, const gdr_discrete_prop *p)
{
  if (p->off[0] != 0.0 || p->off[1] != 0.0) {
    put(w, "*BEAM SECTION OFFSET\n%s, %s\n", num(w, p->off[0]), num(w, p->off[1]));
  }
}

/* The springs and masses: for each property, its elements (*ELEMENT, ELSET= its set) and the
 * *SPRING, *MASS or *ROTARY INERTIA card. */
static void write_discrete(mo *w, const gdr_model *m)
{
  for (int k = 0; k < m->ndprops; k++) {
    const gdr_discrete_prop *p = &m->dprops[k];
    const gdr_set *set = &m->dsets[p->dset];
    int t = m->discrete[set->item[0]].type;
    put(w, "*ELEMENT, TYPE=%s, ELSET=%s\n", gdr_discrete_type_name(t), set->name);
    for (int j = 0; j < set->n; j++) {
      const gdr_discrete *d = &m->discrete[set->item[j]];
      put(w, "%d, %d", d->id, m->nodes[d->node[0]].id);
      if (d->node[1] >= 0) {
        put(w, ", %d", m->nodes[d->node[1]].id);
      }
      put(w, "\n");
    }
    char ori[GDR_NAME_LEN + 32] = "";
    if (p->oriented) { /* its local axes as a system of its own: a on axis 1, b on axis 2 */
      snprintf(ori, sizeof ori, ", ORIENTATION=OR_%s", set->name);
      put(w, "*ORIENTATION, NAME=OR_%s\n", set->name);
      for (int q = 0; q < 6; q++) {
        put(w, q ? ", %s" : "%s", num(w, p->R[q / 3][q % 3]));
      }
      put(w, "\n");
    }
    if (p->kind == 0) {
      put(w, "*SPRING, ELSET=%s%s\n", set->name, ori);
      if (t == GDR_DISC_SPRING1) {
        put(w, "%d\n", p->dof[0] + 1);
      } else if (t == GDR_DISC_SPRING2) {
        put(w, "%d, %d\n", p->dof[0] + 1, p->dof[1] + 1);
      } else {
        put(w, "\n");
      }
      put(w, "%s\n", num(w, p->value[0]));
    } else if (p->kind == 1) {
      put(w, "*MASS, ELSET=%s\n%s\n", set->name, num(w, p->value[0]));
    } else if (p->kind == 4) {
      put(w, "*BEAM GENERAL SECTION, ELSET=%s, SECTION=GENERAL, DENSITY=%s\n", set->name,
          num(w, p->rho));
      for (int q = 0; q < 5; q++) {
        put(w, q ? ", %s" : "%s", num(w, p->value[q]));
      }
      put(w, "\n%s, %s, %s\n", num(w, p->n1[0]), num(w, p->n1[1]), num(w, p->n1[2]));
      put(w, "%s, %s\n", num(w, p->E), num(w, p->G));
      if (p->value[5] != 0.0 || p->value[6] != 0.0) {
        put(w, "*CENTROID\n%s, %s\n", num(w, p->value[5]), num(w, p->value[6]));
      }
      write_beam_offset(w, p);
      if (p->k1 != 1.0 || p->k2 != 1.0) {
        const double GA = p->G * p->value[0];
        put(w, "*TRANSVERSE SHEAR STIFFNESS\n%s, %s\n", num(w, p->k2 * GA), num(w, p->k1 * GA));
      }
    } else if (p->kind == 3) {
      static const char *sec[4] = {"RECT", "PIPE", "BOX", "I"};
      static const int nd[4] = {2, 2, 6, 7};
      put(w, "*BEAM SECTION, ELSET=%s, MATERIAL=%s, SECTION=%s\n", set->name,
          m->materials[p->material].name, sec[p->section]);
      for (int q = 0; q < nd[p->section]; q++) {
        put(w, q ? ", %s" : "%s", num(w, p->value[q]));
      }
      put(w, "\n%s, %s, %s\n", num(w, p->n1[0]), num(w, p->n1[1]), num(w, p->n1[2]));
      write_beam_offset(w, p);
    } else {
      put(w, "*ROTARY INERTIA, ELSET=%s%s\n%s, %s, %s", set->name, ori, num(w, p->value[0]),
          num(w, p->value[1]), num(w, p->value[2]));
      put(w, ", %s, %s, %s\n", num(w, p->value[3]), num(w, p->value[4]), num(w, p->value[5]));
    }
  }
}

static void write_model(mo *w, const gdr_input *in, const gdr_model *m, const char *source,
                        gdr_meshout_info *info)
{
  put(w, "** %s deck written by girder mesh%s%s: %d nodes, %d elements.\n",
      w->opts.whole ? "Whole" : "Plain", source ? " from " : "", source ? source : "",
      m->nnodes, m->nelems);
  if (w->opts.whole) {
    put(w, "** The model with standard keywords, then girder's own cards as the deck gave them.\n");
  } else {
    put(w, "** Standard keywords only, so that CalculiX or Abaqus run it as it is.\n");
  }
  put(w, "*HEADING\n%s\n", m->heading[0] ? m->heading : (source ? source : "girder model"));
  write_mesh(w, m);
  write_discrete(w, m);
  write_sets(w, m, m->nsets, m->nnsets, 1);
  write_sets(w, m, m->elsets, m->nelsets, 0);
  write_properties(w, m);
  if (m->nbc > 0) {
    put(w, "*BOUNDARY\n");
    write_bcs(w, m, m->bc, m->nbc);
  }
  if (w->opts.whole && in) {
    write_module_cards(w, in, -1);
  }
  write_steps(w, in, m, info);
}

static int meshout_write(const char *path, const gdr_input *in, const gdr_model *model,
                         const char *source, const gdr_meshout_opts *opts, FILE *log,
                         gdr_meshout_info *info)
{
  GDR_CHECK(path && model, GDR_ERR_ARG, "no output path or model");
  for (int e = 0; e < model->nelems; e++) {
    GDR_CHECK(model->elems[e].type >= 0 && model->elems[e].type < GDR_ELEM_NTYPES, GDR_ERR_ARG, "element %d has an unknown type %d", model->elems[e].id,
              model->elems[e].type);
  }
  if (info) {
    memset(info, 0, sizeof *info);
  }
  mo *w = calloc(1, sizeof *w);
  GDR_CHECK(w, GDR_ERR_NOMEM, "out of memory for girder mesh");
  w->log = log;
  w->opts = opts ? *opts : (gdr_meshout_opts){0};
  int rc = gdr_file_open(path, &w->of);
  if (rc == 0) {
    write_model(w, in, model, source, info);
    if (info) {
      info->n_warnings = w->nwarn;
    }
    rc = gdr_file_commit(&w->of);
  }
  free(w);
  GDR_CALL(rc);
  return 0;
}

int gdr_meshout_write(const char *path, const gdr_model *model, const char *source, FILE *log,
                      gdr_meshout_info *info)
{
  return meshout_write(path, NULL, model, source, NULL, log, info);
}

int gdr_meshout_run(const char *deck_path, const char *out_path, const gdr_meshout_opts *opts,
                    FILE *log)
{
  gdr_input *in = NULL;
  GDR_CALL(gdr_input_read(deck_path, &in));
  gdr_meshout_info info;
  int rc = meshout_write(out_path, in, in->model, deck_path, opts, log ? stderr : NULL, &info);
  if (rc == 0 && log) {
    fprintf(log, "girder mesh: %s -> %s: %d nodes, %d elements, %d steps%s\n", deck_path,
            out_path, in->model->nnodes, in->model->nelems, info.n_steps_written,
            info.n_warnings ? " (see the warnings: some features left out)" : "");
  }
  gdr_input_destroy(&in);
  GDR_CALL(rc);
  return 0;
}

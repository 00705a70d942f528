/* reader.c — builds a gdr_model from a tokenized deck: the Abaqus/CalculiX keyword subset of
 * the README's deck reference with Abaqus semantics (upper-cased names, step propagation, OP=NEW, symmetry words),
 * girder's *SHELL CONTROLS, extension keywords left to other modules, element geometry checks. */
#include "girder/reader.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/vec3.h"
#include "girder/error.h"
#include "girder/std_keywords.h"
#include "girder/units.h"

#define RD_WARP_MAX 0.05          /* warping ratio above which an element is reported [-] */
#define RD_ANGLE_MIN_DEG 15.0     /* interior angles below this are reported [deg] */
#define RD_ANGLE_MAX_DEG 165.0    /* interior angles above this are reported [deg] */
#define RD_ASPECT_MAX 20.0        /* longest / shortest edge above this is reported [-] */
#define RD_DEGENERATE_REL 1.0e-10 /* area / edge^2 or sin(angle) below this: degenerate [-] */
#define RD_WARN_LIST_MAX 10       /* elements listed per kind of shape warning */

enum { RD_WARP = 0, RD_ANGLE = 1, RD_ASPECT = 2, RD_NSHAPE = 3 };

/* Set under construction: capacity and whether items need sorting before use. */
typedef struct rd_setinfo {
  int cap;
  int dirty;
} rd_setinfo;

typedef struct rd_secinfo {
  char elset[GDR_NAME_LEN];
  char material[GDR_NAME_LEN];
  int preset; /* appended by an extension hook, which assigned its elements itself */
} rd_secinfo;

typedef struct rd_matinfo {
  int file;
  int line;
} rd_matinfo;

typedef struct rd {
  const gdr_deck *deck;
  const char *const *ext;
  gdr_reader_hook hook;
  void *hook_ctx;
  gdr_model *m;
  int node_cap, elem_cap, mat_cap, sec_cap, step_cap, nset_cap, elset_cap;
  rd_setinfo *nsi; /* parallel to m->nsets */
  rd_setinfo *esi; /* parallel to m->elsets */
  rd_secinfo *sec; /* parallel to m->sections: names resolved at the end */
  rd_matinfo *mat; /* parallel to m->materials */
  int cur_mat;     /* material receiving *ELASTIC / *DENSITY, -1 outside a material block */
  int step;        /* open step, -1 outside *STEP ... *END STEP */
  int step_proc;   /* card index of the open step's procedure, -1 if none yet */
  int heading_set;
  /* conditions in effect (model-level, then propagated from step to step) */
  gdr_bc *bc;
  int nbc, bc_cap;
  gdr_cload *cl;
  int ncl, cl_cap;
  gdr_dload *dl;
  int ndl, dl_cap;
  gdr_outreq *rq; /* the open step's output requests */
  int nrq, rq_cap;
  int one; /* storage for a single-item target */
  int nshape[RD_NSHAPE];
  /* *NONSTRUCTURAL MASS cards, applied once the sections are known */
  struct rd_nsm {
    int card;
    int total;        /* UNITS=TOTAL MASS (else MASS PER AREA) */
    int by_volume;    /* DISTRIBUTION=VOLUME PROPORTIONAL (else MASS PROPORTIONAL) */
    double value;     /* kg/m^2 or kg */
  } *nsm;
  int nnsm, nsm_cap;
  int disc_cap, dset_cap;
  gdr_id_map dmap; /* discrete element id -> index (ids are shared with the shells) */
  struct rd_dprop { /* *SPRING, *MASS, *ROTARY INERTIA cards, applied at the end */
    int card;
    int kind; /* as gdr_discrete_prop.kind */
  } *dp;
  int ndp, dp_cap, dprop_cap;
} rd;

/* ---------------------------------------------------------------- small helpers */

static int grow(void **p, int *cap, int need, size_t elsize)
{
  if (need <= *cap) {
    return 0;
  }
  int c = *cap ? *cap : 16;
  while (c < need) {
    if (c > (1 << 29)) {
      return GDR_ERR_NOMEM;
    }
    c *= 2;
  }
  void *q = realloc(*p, elsize * (size_t)c);
  if (!q) {
    return GDR_ERR_NOMEM;
  }
  *p = q;
  *cap = c;
  return 0;
}

static int upper_eq(const char *a, const char *b)
{
  for (; *a && *b; a++, b++) {
    if (toupper((unsigned char)*a) != toupper((unsigned char)*b)) {
      return 0;
    }
  }
  return *a == *b;
}

/* Keyword as given in an extension list: leading '*' dropped, upper-cased, blanks collapsed. */
static int ext_match(const char *keyword, const char *ext)
{
  while (*ext == '*' || *ext == ' ' || *ext == '\t') {
    ext++;
  }
  const char *k = keyword;
  while (*ext || *k) {
    if (*ext == ' ' || *ext == '\t') {
      while (*ext == ' ' || *ext == '\t') {
        ext++;
      }
      if (*ext == '\0') {
        break;
      }
      if (*k != ' ') {
        return 0;
      }
      k++;
      continue;
    }
    if (toupper((unsigned char)*ext) != *k) {
      return 0;
    }
    ext++;
    k++;
  }
  return *k == '\0';
}

static int is_ext(const rd *r, const char *keyword)
{
  if (!r->ext) {
    return 0;
  }
  for (int i = 0; r->ext[i]; i++) {
    if (ext_match(keyword, r->ext[i])) {
      return 1;
    }
  }
  return 0;
}

static int card_err(const rd *r, const gdr_deck_card *c, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static int card_err(const rd *r, const gdr_deck_card *c, const char *fmt, ...)
{
  char msg[400];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  return gdr_deck_error(r->deck, c->file, c->line, c->keyword, "%s", msg);
}

static int line_err(const rd *r, const gdr_deck_card *c, const gdr_deck_line *dl, const char *fmt,
                    ...) __attribute__((format(printf, 4, 5)));
static int line_err(const rd *r, const gdr_deck_card *c, const gdr_deck_line *dl, const char *fmt,
                    ...)
{
  char msg[400];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  return gdr_deck_error(r->deck, dl->file, dl->line, c->keyword, "%s", msg);
}

static const char *where(const rd *r, int file, int line, char *buf, size_t len)
{
  const char *path = (file >= 0 && file < r->deck->nfiles) ? r->deck->files[file] : "?";
  snprintf(buf, len, "%s:%d", path, line);
  return buf;
}

/* The card's parameters checked against its keyword's table (std_keywords.c): an unknown or
 * unsupported parameter is an error at the card, another solver's gets one warning. The values
 * are then read with gdr_deck_param_get. */
#define RD_MAXVALS (GDR_DECK_MAXPARAM + 16)

/* The same, keeping the values (v: RD_MAXVALS entries, indexed like the keyword's table). */
static int rd_params_values(const rd *r, const gdr_deck_card *c, gdr_param_value *v)
{
  const gdr_keyword_spec *k = gdr_std_keyword(c->keyword);
  GDR_CHECK(k, GDR_ERR_ARG, "*%s has no parameter table", c->keyword);
  GDR_CHECK(gdr_params_count(k->params) <= RD_MAXVALS, GDR_ERR_ARG,
            "*%s: parameter table too long", c->keyword);
  GDR_CALL(gdr_params_read(r->deck, c, k->params, v));
  return 0;
}

static int rd_params(const rd *r, const gdr_deck_card *c)
{
  gdr_param_value v[RD_MAXVALS];
  return rd_params_values(r, c, v);
}

/* The value of the parameter name of c's keyword table (read by rd_params_values). */
static const gdr_param_value *rd_value(const gdr_deck_card *c, const gdr_param_value *v,
                                       const char *name)
{
  int i = gdr_params_index(gdr_std_keyword(c->keyword)->params, name);
  return i >= 0 ? &v[i] : NULL;
}

/* A keyword without data lines must have none (a data line there is a misplaced one). */
static int no_data(const rd *r, const gdr_deck_card *c)
{
  if (c->ndata > 0) {
    return gdr_deck_error(r->deck, c->data[0].file, c->data[0].line, c->keyword,
                          "*%s takes no data lines, got '%s'", c->keyword, c->data[0].field[0]);
  }
  return 0;
}

/* Upper-cased copy of a set / material name into out; quotes stripped. */
static int make_name(const rd *r, const gdr_deck_card *c, int file, int line, const char *what,
                     const char *val, char out[GDR_NAME_LEN])
{
  if (!val || val[0] == '\0') {
    return gdr_deck_error(r->deck, file, line, c->keyword, "expected %s, got nothing", what);
  }
  size_t n = strlen(val);
  if (n >= 2 && val[0] == '"' && val[n - 1] == '"') {
    val++;
    n -= 2;
  }
  if (n == 0 || n >= GDR_NAME_LEN) {
    return gdr_deck_error(r->deck, file, line, c->keyword,
                          "expected %s of 1 to %d characters, got '%s'", what, GDR_NAME_LEN - 1,
                          val);
  }
  for (size_t i = 0; i < n; i++) {
    out[i] = (char)toupper((unsigned char)val[i]);
  }
  out[n] = '\0';
  return 0;
}

static int req_param(const rd *r, const gdr_deck_card *c, const char *name, const char **val)
{
  *val = gdr_deck_param_get(c, name, NULL);
  if (!*val || (*val)[0] == '\0') {
    return card_err(r, c, "expected parameter %s=<value>", name);
  }
  return 0;
}

static int need_data(const rd *r, const gdr_deck_card *c, const char *what)
{
  if (c->ndata == 0) {
    return card_err(r, c, "expected a data line with %s", what);
  }
  return 0;
}

static int cmp_int(const void *a, const void *b)
{
  int x = *(const int *)a, y = *(const int *)b;
  return (x > y) - (x < y);
}

/* ---------------------------------------------------------------- sets */

static void set_normalize(gdr_set *s, rd_setinfo *si)
{
  if (!si->dirty) {
    return;
  }
  if (s->n > 1) {
    qsort(s->item, (size_t)s->n, sizeof *s->item, cmp_int);
    int k = 1;
    for (int i = 1; i < s->n; i++) {
      if (s->item[i] != s->item[k - 1]) {
        s->item[k++] = s->item[i];
      }
    }
    s->n = k;
  }
  si->dirty = 0;
}

/* Set by upper-cased name in nsets (elem = 0) or elsets (elem = 1); created if absent and
 * create is set. Returns its index, -1 if absent, or a negative error code below -1. */
static int set_get(rd *r, int elem, const char *name, int create)
{
  gdr_model *m = r->m;
  int i = elem ? gdr_model_find_elset(m, name) : gdr_model_find_nset(m, name);
  if (i >= 0 || !create) {
    return i;
  }
  gdr_set **sets = elem ? &m->elsets : &m->nsets;
  int *n = elem ? &m->nelsets : &m->nnsets;
  int *cap = elem ? &r->elset_cap : &r->nset_cap;
  rd_setinfo **si = elem ? &r->esi : &r->nsi;
  int cap2 = *cap;
  if (grow((void **)sets, cap, *n + 1, sizeof **sets) < 0 ||
      grow((void **)si, &cap2, *n + 1, sizeof **si) < 0) {
    return GDR_ERR_NOMEM;
  }
  gdr_set *s = &(*sets)[*n];
  memset(s, 0, sizeof *s);
  snprintf(s->name, sizeof s->name, "%s", name);
  (*si)[*n].cap = 0;
  (*si)[*n].dirty = 0;
  return (*n)++;
}

static int set_add(rd *r, int elem, int si_idx, int item)
{
  gdr_set *s = elem ? &r->m->elsets[si_idx] : &r->m->nsets[si_idx];
  rd_setinfo *si = elem ? &r->esi[si_idx] : &r->nsi[si_idx];
  GDR_CALL(grow((void **)&s->item, &si->cap, s->n + 1, sizeof *s->item));
  if (s->n > 0 && item <= s->item[s->n - 1]) {
    si->dirty = 1;
  }
  s->item[s->n++] = item;
  return 0;
}

/* Nodes (elem = 0) or elements (elem = 1) named by field k: an id or a set name. On success
 * *items / *n point at the members (borrowed, valid until the set changes). */
static int targets(rd *r, const gdr_deck_card *c, const gdr_deck_line *dl, int k, int elem,
                   const int **items, int *n)
{
  const char *what = elem ? "element" : "node";
  if (k >= dl->nfields || dl->field[k][0] == '\0') {
    return line_err(r, c, dl, "field %d: expected a %s id or %s set name, got nothing", k + 1, what,
                    what);
  }
  int id = 0;
  if (gdr_parse_int(dl->field[k], &id) == 0) {
    int i = elem ? gdr_model_elem_index(r->m, id) : gdr_model_node_index(r->m, id);
    if (i < 0) {
      return line_err(r, c, dl, "field %d: %s %d is not defined", k + 1, what, id);
    }
    r->one = i;
    *items = &r->one;
    *n = 1;
    return 0;
  }
  char name[GDR_NAME_LEN];
  GDR_CALL(make_name(r, c, dl->file, dl->line, elem ? "an element set name" : "a node set name",
                     dl->field[k], name));
  int s = set_get(r, elem, name, 0);
  if (s < 0) {
    return line_err(r, c, dl, "field %d: %s set '%s' is not defined", k + 1, what, name);
  }
  gdr_set *set = elem ? &r->m->elsets[s] : &r->m->nsets[s];
  set_normalize(set, elem ? &r->esi[s] : &r->nsi[s]);
  *items = set->item;
  *n = set->n;
  return 0;
}

/* ---------------------------------------------------------------- model data */

static int rd_heading(rd *r, const gdr_deck_card *c)
{
  GDR_CALL(rd_params(r, c));
  if (r->heading_set || c->ndata == 0) {
    return 0;
  }
  const gdr_deck_line *dl = &c->data[0];
  size_t n = 0;
  char *h = r->m->heading;
  h[0] = '\0';
  for (int i = 0; i < dl->nfields && n + 1 < sizeof r->m->heading; i++) {
    int w = snprintf(h + n, sizeof r->m->heading - n, "%s%s", i ? ", " : "", dl->field[i]);
    if (w < 0) {
      break;
    }
    n += (size_t)w;
  }
  r->heading_set = 1;
  return 0;
}

static int rd_node(rd *r, const gdr_deck_card *c)
{
  GDR_CALL(rd_params(r, c));
  const char *sys = gdr_deck_param_get(c, "SYSTEM", NULL);
  if (sys && !upper_eq(sys, "R")) {
    return card_err(r, c, "SYSTEM=%s is not supported (expected SYSTEM=R, rectangular)", sys);
  }
  int set = -1;
  int present = 0;
  const char *nset = gdr_deck_param_get(c, "NSET", &present);
  if (present) {
    char name[GDR_NAME_LEN];
    GDR_CALL(make_name(r, c, c->file, c->line, "a node set name after NSET=", nset, name));
    set = set_get(r, 0, name, 1);
    GDR_CALL(set);
  }
  gdr_model *m = r->m;
  GDR_CALL(grow((void **)&m->nodes, &r->node_cap, m->nnodes + c->ndata, sizeof *m->nodes));
  int normals_warned = 0;
  for (int i = 0; i < c->ndata; i++) {
    const gdr_deck_line *dl = &c->data[i];
    if (dl->nfields < 3) {
      return line_err(r, c, dl, "expected node id, x, y[, z], got %d field%s", dl->nfields,
                      dl->nfields == 1 ? "" : "s");
    }
    if (dl->nfields > 7) {
      return line_err(r, c, dl, "expected node id, x, y[, z[, normal nx, ny, nz]], got %d fields "
                      "(extra: '%s')", dl->nfields, dl->field[7]);
    }
    for (int k = 4; k < dl->nfields; k++) { /* Abaqus' direction cosines of a shell normal */
      double v = 0.0;
      GDR_CALL(gdr_deck_field_double(r->deck, c, dl, k, &v));
    }
    if (dl->nfields > 4 && !normals_warned) {
      gdr_deck_warn(r->deck, dl->file, dl->line, c->keyword,
                    "fields 5-7 (the node's normal direction) are ignored: girder's shells take "
                    "their normals from their elements' geometry");
      normals_warned = 1;
    }
    gdr_node nd;
    GDR_CALL(gdr_deck_field_int(r->deck, c, dl, 0, &nd.id));
    if (nd.id <= 0) {
      return line_err(r, c, dl, "field 1: expected a positive node id, got %d", nd.id);
    }
    nd.x[2] = 0.0;
    for (int k = 0; k < 3 && k + 1 < dl->nfields; k++) {
      if (k == 2 && dl->field[3][0] == '\0') {
        break;
      }
      GDR_CALL(gdr_deck_field_double(r->deck, c, dl, k + 1, &nd.x[k]));
      if (!(fabs(nd.x[k]) <= GDR_MAX_COORD)) {
        return line_err(r, c, dl, "node %d: coordinate %g m is farther than %g m from the "
                                  "origin (the limit)", nd.id, nd.x[k], GDR_MAX_COORD);
      }
    }
    int rc = gdr_id_map_insert(&m->node_map, nd.id, m->nnodes, NULL);
    GDR_CALL(rc);
    if (rc == 1) {
      return line_err(r, c, dl, "node %d is already defined", nd.id);
    }
    m->nodes[m->nnodes] = nd;
    if (set >= 0) {
      GDR_CALL(set_add(r, 0, set, m->nnodes));
    }
    m->nnodes++;
  }
  return 0;
}

/* The discrete element set name (its own namespace), created when create; -1 if absent. */
static int dset_get(rd *r, const char *name, int create)
{
  gdr_model *m = r->m;
  for (int i = 0; i < m->ndsets; i++) {
    if (strcmp(m->dsets[i].name, name) == 0) {
      return i;
    }
  }
  if (!create) {
    return -1;
  }
  GDR_CALL(grow((void **)&m->dsets, &r->dset_cap, m->ndsets + 1, sizeof *m->dsets));
  gdr_set *s = &m->dsets[m->ndsets];
  memset(s, 0, sizeof *s);
  snprintf(s->name, sizeof s->name, "%s", name);
  return m->ndsets++;
}

/* An element id must be unique among shells and discrete elements alike. */
static int elem_id_taken(const rd *r, int id)
{
  return gdr_model_elem_index(r->m, id) >= 0 || gdr_id_map_find(&r->dmap, id) >= 0;
}

/* One element of an *ELEMENT card: its id and nodes from a data line and from the lines that
 * continue it. A line that ends with a comma continues on the next data line while the element
 * has fewer nodes than its type takes (Abaqus' rule for elements of many nodes); the element
 * ends at the first line that does not end with a comma or that completes its nodes. */
#define RD_REC_MAX (GDR_ELEM_MAXNODES + 2) /* fields kept: the id, the nodes and one more */
typedef struct rd_record {
  int id;      /* the element's id (field 1 of its first line) */
  int n;       /* fields, the id included (only the first RD_REC_MAX are kept) */
  int nlines;  /* data lines it takes */
  const gdr_deck_line *last;           /* the last of them */
  const gdr_deck_line *dl[RD_REC_MAX]; /* the line of field k */
  int k[RD_REC_MAX];                   /* the field's index on its line */
} rd_record;

/* The record of the element of nn nodes that starts at data line i of *ELEMENT card c; a record
 * that a keyword line or the end of the deck cuts is an error at its last line. */
static int element_record(rd *r, const gdr_deck_card *c, int i, int nn, rd_record *rec)
{
  const gdr_deck_line *dl = &c->data[i];
  GDR_CALL(gdr_deck_field_int(r->deck, c, dl, 0, &rec->id));
  if (rec->id <= 0) {
    return line_err(r, c, dl, "field 1: expected a positive element id, got %d", rec->id);
  }
  rec->n = 0;
  rec->nlines = 0;
  for (;;) {
    dl = rec->last = &c->data[i + rec->nlines++];
    for (int k = 0; k < dl->nfields; k++, rec->n++) {
      if (rec->n < RD_REC_MAX) {
        rec->dl[rec->n] = dl;
        rec->k[rec->n] = k;
      }
    }
    if (!dl->comma_end || rec->n - 1 >= nn) {
      return 0;
    }
    if (i + rec->nlines == c->ndata) {
      break;
    }
  }
  const long next = c - r->deck->cards + 1; /* the card after this one, if any */
  char buf[640], at[512];
  if (next < r->deck->ncards) {
    const gdr_deck_card *nc = &r->deck->cards[next];
    if (nc->file == dl->file) {
      snprintf(at, sizeof at, "line %d", nc->line);
    } else {
      where(r, nc->file, nc->line, at, sizeof at);
    }
    snprintf(buf, sizeof buf, "the keyword line *%s (%s) follows", nc->keyword, at);
  } else {
    snprintf(buf, sizeof buf, "the deck ends there");
  }
  return line_err(r, c, dl, "element %d: the line ends with a comma, which continues the element "
                  "on the next data line, but %s (%d of its %d nodes given)", rec->id, buf,
                  rec->n - 1, nn);
}

/* "" for an element on one line, else " on lines A-B" (into buf). */
static const char *record_lines(const rd_record *rec, char *buf, size_t len)
{
  buf[0] = '\0';
  if (rec->nlines > 1) {
    snprintf(buf, len, " on lines %d-%d", rec->dl[0]->line, rec->last->line);
  }
  return buf;
}

/* *ELEMENT of springs and masses: id, node[, node 2]. */
static int rd_discrete_elements(rd *r, const gdr_deck_card *c, int dtype, const char *elset)
{
  gdr_model *m = r->m;
  int set = -1;
  int nn = dtype == GDR_DISC_SPRING2 || dtype == GDR_DISC_SPRINGA || dtype == GDR_DISC_B31 ? 2 : 1;
  if (elset) {
    char name[GDR_NAME_LEN];
    GDR_CALL(make_name(r, c, c->file, c->line, "an element set name after ELSET=", elset, name));
    GDR_CALL(set = dset_get(r, name, 1));
  }
  rd_record rec = {0};
  for (int i = 0; i < c->ndata; i += rec.nlines) {
    const gdr_deck_line *dl = &c->data[i];
    GDR_CALL(element_record(r, c, i, nn, &rec));
    gdr_discrete d = {rec.id, dtype, {-1, -1}, set, -1, dl->line, dl->file};
    if (rec.n != nn + 1) {
      char lines[48];
      const gdr_deck_line *at = rec.n > nn + 1 ? rec.dl[nn + 1] : rec.last;
      return line_err(r, c, at, "element %d: a %s has %d node%s, got %d%s", d.id,
                      gdr_discrete_type_name(dtype), nn, nn > 1 ? "s" : "", rec.n - 1,
                      record_lines(&rec, lines, sizeof lines));
    }
    if (elem_id_taken(r, d.id)) {
      return line_err(r, c, dl, "element %d is already defined", d.id);
    }
    for (int k = 0; k < nn; k++) {
      int nid = 0;
      GDR_CALL(gdr_deck_field_int(r->deck, c, rec.dl[k + 1], rec.k[k + 1], &nid));
      if ((d.node[k] = gdr_model_node_index(m, nid)) < 0) {
        return line_err(r, c, rec.dl[k + 1], "element %d: node %d is not defined", d.id, nid);
      }
    }
    if (nn == 2 && d.node[0] == d.node[1]) {
      return line_err(r, c, rec.dl[2], "element %d: node %d appears twice", d.id,
                      m->nodes[d.node[0]].id);
    }
    GDR_CALL(grow((void **)&m->discrete, &r->disc_cap, m->ndiscrete + 1, sizeof *m->discrete));
    GDR_CALL(gdr_id_map_insert(&r->dmap, d.id, m->ndiscrete, NULL));
    if (set >= 0) {
      gdr_set *s = &m->dsets[set];
      int *it = realloc(s->item, sizeof(int) * ((size_t)s->n + 1));
      if (!it) {
        return GDR_ERR_NOMEM;
      }
      s->item = it;
      s->item[s->n++] = m->ndiscrete;
    }
    m->discrete[m->ndiscrete++] = d;
  }
  return 0;
}

static int rd_element(rd *r, const gdr_deck_card *c)
{
  gdr_param_value v[RD_MAXVALS];
  GDR_CALL(rd_params_values(r, c, v));
  int etype = rd_value(c, v, "TYPE")->integer; /* S4R, S4, S3, S8R, then the discrete types */
  if (etype >= GDR_ELEM_NTYPES) {
    const gdr_param_value *es = rd_value(c, v, "ELSET");
    return rd_discrete_elements(r, c, etype - GDR_ELEM_NTYPES, es->given ? es->text : NULL);
  }
  int set = -1;
  int present = 0;
  const char *elset = gdr_deck_param_get(c, "ELSET", &present);
  if (present) {
    char name[GDR_NAME_LEN];
    GDR_CALL(make_name(r, c, c->file, c->line, "an element set name after ELSET=", elset, name));
    set = set_get(r, 1, name, 1);
    GDR_CALL(set);
  }
  gdr_model *m = r->m;
  GDR_CALL(grow((void **)&m->elems, &r->elem_cap, m->nelems + c->ndata, sizeof *m->elems));
  const int nn = gdr_elem_nnodes(etype);
  rd_record rec = {0};
  for (int i = 0; i < c->ndata; i += rec.nlines) {
    const gdr_deck_line *dl = &c->data[i];
    gdr_element e = {0};
    GDR_CALL(element_record(r, c, i, nn, &rec));
    e.id = rec.id;
    if (rec.n != nn + 1) {
      char lines[48];
      const gdr_deck_line *at = rec.n > nn + 1 ? rec.dl[nn + 1] : rec.last;
      return line_err(r, c, at, "element %d: expected %d nodes (id, n1, ..., n%d), got %d%s",
                      e.id, nn, nn, rec.n - 1, record_lines(&rec, lines, sizeof lines));
    }
    for (int k = 0; k < GDR_ELEM_MAXNODES; k++) {
      e.node[k] = -1;
    }
    for (int k = 0; k < nn; k++) {
      int nid = 0;
      GDR_CALL(gdr_deck_field_int(r->deck, c, rec.dl[k + 1], rec.k[k + 1], &nid));
      int ni = gdr_model_node_index(m, nid);
      if (ni < 0) {
        return line_err(r, c, rec.dl[k + 1], "element %d: node %d is not defined", e.id, nid);
      }
      for (int j = 0; j < k; j++) {
        if (e.node[j] == ni) {
          return line_err(r, c, rec.dl[k + 1], "element %d: node %d appears twice", e.id, nid);
        }
      }
      e.node[k] = ni;
    }
    e.type = etype;
    e.section = -1;
    e.src_file = dl->file;
    e.src_line = dl->line;
    if (gdr_id_map_find(&r->dmap, e.id) >= 0) {
      return line_err(r, c, dl, "element %d is already defined", e.id);
    }
    int rc = gdr_id_map_insert(&m->elem_map, e.id, m->nelems, NULL);
    GDR_CALL(rc);
    if (rc == 1) {
      return line_err(r, c, dl, "element %d is already defined", e.id);
    }
    m->elems[m->nelems] = e;
    if (set >= 0) {
      GDR_CALL(set_add(r, 1, set, m->nelems));
    }
    m->nelems++;
  }
  return 0;
}

/* *NSET / *ELSET: ids and set names, or GENERATE ranges; *NSET, ELSET= takes the elements'
 * nodes. */
static int rd_set(rd *r, const gdr_deck_card *c, int elem)
{
  GDR_CALL(rd_params(r, c));
  const char *pname = elem ? "ELSET" : "NSET";
  const char *what = elem ? "element" : "node";
  const char *val = NULL;
  GDR_CALL(req_param(r, c, pname, &val));
  char name[GDR_NAME_LEN];
  GDR_CALL(make_name(r, c, c->file, c->line, elem ? "an element set name" : "a node set name", val,
                     name));
  int s = set_get(r, elem, name, 1);
  GDR_CALL(s);
  int generate = 0;
  gdr_deck_param_get(c, "GENERATE", &generate);

  int from_elset = 0;
  const char *es = elem ? NULL : gdr_deck_param_get(c, "ELSET", &from_elset);
  if (from_elset) {
    char ename[GDR_NAME_LEN];
    GDR_CALL(make_name(r, c, c->file, c->line, "an element set name after ELSET=", es, ename));
    int e = set_get(r, 1, ename, 0);
    if (e < 0) {
      return card_err(r, c, "element set '%s' is not defined", ename);
    }
    set_normalize(&r->m->elsets[e], &r->esi[e]);
    for (int i = 0; i < r->m->elsets[e].n; i++) {
      const gdr_element *el = &r->m->elems[r->m->elsets[e].item[i]];
      for (int k = 0; k < gdr_elem_nnodes(el->type); k++) {
        GDR_CALL(set_add(r, 0, s, el->node[k]));
      }
    }
  }

  for (int i = 0; i < c->ndata; i++) {
    const gdr_deck_line *dl = &c->data[i];
    if (generate) {
      int a = 0, b = 0, inc = 1;
      if (dl->nfields < 2 || dl->nfields > 3) {
        return line_err(r, c, dl, "expected first, last[, increment] (GENERATE), got %d fields",
                        dl->nfields);
      }
      GDR_CALL(gdr_deck_field_int(r->deck, c, dl, 0, &a));
      GDR_CALL(gdr_deck_field_int(r->deck, c, dl, 1, &b));
      if (dl->nfields == 3 && dl->field[2][0] != '\0') {
        GDR_CALL(gdr_deck_field_int(r->deck, c, dl, 2, &inc));
      }
      if (inc <= 0 || b < a) {
        return line_err(r, c, dl, "expected first <= last and a positive increment, got %d, %d, %d",
                        a, b, inc);
      }
      long missing = 0, found = 0;
      for (long id = a; id <= b; id += inc) {
        int idx = elem ? gdr_model_elem_index(r->m, (int)id) : gdr_model_node_index(r->m, (int)id);
        if (idx < 0) {
          missing++;
          continue;
        }
        found++;
        GDR_CALL(set_add(r, elem, s, idx));
      }
      if (found == 0) {
        return line_err(r, c, dl, "no %s with an id in %d..%d (step %d) is defined", what, a, b,
                        inc);
      }
      if (missing > 0) {
        gdr_deck_warn(r->deck, dl->file, dl->line, c->keyword,
                      "%ld ids in %d..%d are not defined %ss and were skipped", missing, a, b,
                      what);
      }
      continue;
    }
    for (int k = 0; k < dl->nfields; k++) {
      if (dl->field[k][0] == '\0') {
        continue;
      }
      int id = 0;
      if (gdr_parse_int(dl->field[k], &id) != 0) {
        char sub[GDR_NAME_LEN];
        GDR_CALL(make_name(r, c, dl->file, dl->line, "a set name", dl->field[k], sub));
        if (strcmp(sub, name) == 0) {
          continue; /* a set listing itself adds nothing */
        }
      }
      const int *items = NULL;
      int n = 0;
      GDR_CALL(targets(r, c, dl, k, elem, &items, &n));
      for (int j = 0; j < n; j++) {
        GDR_CALL(set_add(r, elem, s, items[j]));
      }
    }
  }
  return 0;
}

static int rd_material(rd *r, const gdr_deck_card *c)
{
  GDR_CALL(rd_params(r, c));
  GDR_CALL(no_data(r, c));
  const char *val = NULL;
  GDR_CALL(req_param(r, c, "NAME", &val));
  char name[GDR_NAME_LEN];
  GDR_CALL(make_name(r, c, c->file, c->line, "a material name", val, name));
  gdr_model *m = r->m;
  for (int i = 0; i < m->nmaterials; i++) {
    if (strcmp(m->materials[i].name, name) == 0) {
      char buf[300];
      return card_err(r, c, "material '%s' is already defined at %s", name,
                      where(r, r->mat[i].file, r->mat[i].line, buf, sizeof buf));
    }
  }
  int cap2 = r->mat_cap;
  GDR_CALL(grow((void **)&m->materials, &r->mat_cap, m->nmaterials + 1, sizeof *m->materials));
  GDR_CALL(grow((void **)&r->mat, &cap2, m->nmaterials + 1, sizeof *r->mat));
  gdr_material *mt = &m->materials[m->nmaterials];
  memset(mt, 0, sizeof *mt);
  snprintf(mt->name, sizeof mt->name, "%s", name);
  r->mat[m->nmaterials].file = c->file;
  r->mat[m->nmaterials].line = c->line;
  r->cur_mat = m->nmaterials++;
  return 0;
}

static int need_material(const rd *r, const gdr_deck_card *c)
{
  if (r->cur_mat < 0) {
    return card_err(r, c, "expected *%s inside a material definition (directly after *MATERIAL)",
                    c->keyword);
  }
  return 0;
}

static int one_line(const rd *r, const gdr_deck_card *c, const char *what)
{
  GDR_CALL(need_data(r, c, what));
  if (c->ndata > 1) {
    return line_err(r, c, &c->data[1],
                    "expected one data line (%s); temperature-dependent data is not supported",
                    what);
  }
  return 0;
}

static int rd_elastic(rd *r, const gdr_deck_card *c)
{
  GDR_CALL(need_material(r, c));
  GDR_CALL(rd_params(r, c));
  const char *type = gdr_deck_param_get(c, "TYPE", NULL);
  if (type && !upper_eq(type, "ISOTROPIC")) {
    return card_err(r, c, "TYPE=%s is not supported (expected TYPE=ISOTROPIC)", type);
  }
  gdr_material *mt = &r->m->materials[r->cur_mat];
  if (mt->has_elastic) {
    return card_err(r, c, "material '%s' already has *ELASTIC", mt->name);
  }
  GDR_CALL(one_line(r, c, "E, nu"));
  const gdr_deck_line *dl = &c->data[0];
  GDR_CALL(gdr_deck_field_double(r->deck, c, dl, 0, &mt->E));
  GDR_CALL(gdr_deck_field_double(r->deck, c, dl, 1, &mt->nu));
  GDR_CALL(gdr_fields_check(r->deck, c, dl, 2, 3));
  if (dl->nfields > 2) {
    gdr_deck_warn(r->deck, dl->file, dl->line, c->keyword, "the temperature field is ignored");
  }
  if (!(mt->E > 0.0)) {
    return line_err(r, c, dl, "expected Young's modulus E > 0, got %g", mt->E);
  }
  if (!(mt->nu > -1.0 && mt->nu < 0.5)) {
    return line_err(r, c, dl, "expected Poisson's ratio in (-1, 0.5), got %g", mt->nu);
  }
  mt->has_elastic = 1;
  return 0;
}

static int rd_density(rd *r, const gdr_deck_card *c)
{
  GDR_CALL(need_material(r, c));
  GDR_CALL(rd_params(r, c));
  gdr_material *mt = &r->m->materials[r->cur_mat];
  if (mt->has_density) {
    return card_err(r, c, "material '%s' already has *DENSITY", mt->name);
  }
  GDR_CALL(one_line(r, c, "density"));
  const gdr_deck_line *dl = &c->data[0];
  GDR_CALL(gdr_fields_check(r->deck, c, dl, 1, 2));
  if (dl->nfields > 1) {
    gdr_deck_warn(r->deck, dl->file, dl->line, c->keyword, "the temperature field is ignored");
  }
  GDR_CALL(gdr_deck_field_double(r->deck, c, dl, 0, &mt->rho));
  if (mt->rho < 0.0) {
    return line_err(r, c, dl, "expected density >= 0, got %g", mt->rho);
  }
  mt->has_density = 1;
  return 0;
}

/* Material properties girder's linear shell analysis does not use. */
static int rd_material_ignored(rd *r, const gdr_deck_card *c)
{
  GDR_CALL(need_material(r, c));
  gdr_deck_warn(r->deck, c->file, c->line, c->keyword,
                "material property ignored by girder (linear elastic analysis)");
  return 0;
}

static int rd_shell_section(rd *r, const gdr_deck_card *c)
{
  gdr_param_value v[RD_MAXVALS];
  GDR_CALL(rd_params_values(r, c, v));
  const gdr_param_value *off = rd_value(c, v, "OFFSET");
  const char *es = NULL, *mat = NULL;
  GDR_CALL(req_param(r, c, "ELSET", &es));
  GDR_CALL(req_param(r, c, "MATERIAL", &mat));
  gdr_model *m = r->m;
  int cap2 = r->sec_cap;
  GDR_CALL(grow((void **)&m->sections, &r->sec_cap, m->nsections + 1, sizeof *m->sections));
  GDR_CALL(grow((void **)&r->sec, &cap2, m->nsections + 1, sizeof *r->sec));
  rd_secinfo *si = &r->sec[m->nsections];
  si->preset = 0;
  GDR_CALL(make_name(r, c, c->file, c->line, "an element set name after ELSET=", es, si->elset));
  GDR_CALL(make_name(r, c, c->file, c->line, "a material name after MATERIAL=", mat, si->material));
  GDR_CALL(one_line(r, c, "the shell thickness"));
  const gdr_deck_line *dl = &c->data[0];
  GDR_CALL(gdr_fields_check(r->deck, c, dl, 1, 2));
  if (dl->nfields > 1) {
    gdr_deck_warn(r->deck, dl->file, dl->line, c->keyword,
                  "the number of integration points is ignored (the elastic section is "
                  "integrated exactly)");
  }
  gdr_section *s = &m->sections[m->nsections];
  s->elset = -1;
  s->material = -1;
  s->src_file = c->file;
  s->src_line = c->line;
  /* SPOS: the nodes on the top (positive) face, the mid-surface half a thickness below */
  s->offset = !off->given ? 0.0 : off->integer == 0 ? 0.5 : off->integer == 1 ? -0.5 : off->real;
  GDR_CALL(gdr_deck_field_double(r->deck, c, dl, 0, &s->thickness));
  if (!(s->thickness > 0.0)) {
    return line_err(r, c, dl, "expected a shell thickness > 0, got %g", s->thickness);
  }
  m->nsections++;
  return 0;
}

/* *NONSTRUCTURAL MASS: checked here, applied by apply_nsm once the sections are known. */
static int rd_nonstructural(rd *r, const gdr_deck_card *c, int ci)
{
  gdr_param_value v[RD_MAXVALS];
  GDR_CALL(rd_params_values(r, c, v));
  GDR_CALL(need_data(r, c, "the mass"));
  if (c->ndata > 1) {
    return line_err(r, c, &c->data[1], "expected one data line (the mass), got %d", c->ndata);
  }
  const gdr_deck_line *dl = &c->data[0];
  GDR_CALL(gdr_fields_check(r->deck, c, dl, 1, 1));
  double val = 0.0;
  GDR_CALL(gdr_deck_field_double(r->deck, c, dl, 0, &val));
  if (!(val >= 0.0)) {
    return line_err(r, c, dl, "expected a mass >= 0, got %g", val);
  }
  GDR_CALL(grow((void **)&r->nsm, &r->nsm_cap, r->nnsm + 1, sizeof *r->nsm));
  struct rd_nsm *n = &r->nsm[r->nnsm++];
  n->card = ci;
  n->total = rd_value(c, v, "UNITS")->integer == 1;
  n->by_volume = rd_value(c, v, "DISTRIBUTION")->integer == 1;
  n->value = val;
  return 0;
}

/* *SPRING (kind 0), *MASS (1), *ROTARY INERTIA (2): parameters checked here, the data lines
 * read by apply_dprops once the elements' types are known. */
static int rd_discrete_prop(rd *r, const gdr_deck_card *c, int ci, int kind)
{
  GDR_CALL(rd_params(r, c));
  static const char *what[5] = {"the spring's DOFs and stiffness", "the mass",
                                "the rotary inertia", "the section's dimensions",
                                "the section's properties"};
  GDR_CALL(need_data(r, c, what[kind]));
  GDR_CALL(grow((void **)&r->dp, &r->dp_cap, r->ndp + 1, sizeof *r->dp));
  r->dp[r->ndp].card = ci;
  r->dp[r->ndp].kind = kind;
  r->ndp++;
  return 0;
}

/* 1 for the cards that belong to the beam section before them: *BEAM SECTION OFFSET (after a
 * *BEAM SECTION or a *BEAM GENERAL SECTION), *CENTROID and *TRANSVERSE SHEAR STIFFNESS (after a
 * *BEAM GENERAL SECTION) */
static int is_beam_suboption(const char *k)
{
  return strcmp(k, "CENTROID") == 0 || strcmp(k, "TRANSVERSE SHEAR STIFFNESS") == 0 ||
         strcmp(k, "BEAM SECTION OFFSET") == 0;
}

/* A sub-option card where it belongs (read with its section, beam_suboptions). */
static int rd_beam_suboption(rd *r, const gdr_deck_card *c, int ci)
{
  GDR_CALL(rd_params(r, c));
  int k = ci - 1;
  while (k >= 0 && is_beam_suboption(r->deck->cards[k].keyword)) {
    k--;
  }
  const char *parent = k >= 0 ? r->deck->cards[k].keyword : "";
  const int offset = strcmp(c->keyword, "BEAM SECTION OFFSET") == 0;
  if (strcmp(parent, "BEAM GENERAL SECTION") != 0 &&
      !(offset && strcmp(parent, "BEAM SECTION") == 0)) {
    return card_err(r, c, "*%s must follow the data lines of a *BEAM %sSECTION (girder reads "
                    "it there only)", c->keyword, offset ? "SECTION or *BEAM GENERAL " : "GENERAL ");
  }
  return need_data(r, c, offset ? "x1, x2 of the section's origin" :
                         c->keyword[0] == 'C' ? "x1, x2 of the centroid" : "K23, K13");
}

static int rd_shell_controls(rd *r, const gdr_deck_card *c)
{
  GDR_CALL(rd_params(r, c));
  GDR_CALL(no_data(r, c));
  for (int i = 0; i < c->nparams; i++) {
    const gdr_deck_param *p = &c->param[i];
    double *dst = NULL;
    if (strcmp(p->name, "DRILL") == 0) {
      dst = &r->m->controls.drill;
    } else if (strcmp(p->name, "HOURGLASS") == 0) {
      dst = &r->m->controls.hourglass;
    } else {
      return card_err(r, c, "unknown parameter %s (expected DRILL=<factor>, HOURGLASS=<scale>)",
                      p->name);
    }
    double v = 0.0;
    if (gdr_parse_double(p->value, &v) != 0 || v < 0.0) {
      return card_err(r, c, "expected %s=<number >= 0>, got '%s'", p->name,
                      p->value ? p->value : "");
    }
    *dst = v;
  }
  return 0;
}

/* ---------------------------------------------------------------- conditions */

static const char *op_value(const rd *r, const gdr_deck_card *c, int *is_new, int *rc)
{
  const char *op = gdr_deck_param_get(c, "OP", NULL);
  *is_new = 0;
  *rc = 0;
  if (!op) {
    return NULL;
  }
  if (upper_eq(op, "NEW")) {
    *is_new = 1;
  } else if (!upper_eq(op, "MOD")) {
    *rc = card_err(r, c, "expected OP=NEW or OP=MOD, got OP=%s", op);
  }
  return op;
}

static int dof_field(const rd *r, const gdr_deck_card *c, const gdr_deck_line *dl, int k, int *dof)
{
  GDR_CALL(gdr_deck_field_int(r->deck, c, dl, k, dof));
  if (*dof < 1 || *dof > GDR_NDOF) {
    return line_err(r, c, dl, "field %d: expected a DOF in 1..6, got %d", k + 1, *dof);
  }
  return 0;
}

/* DOF list of an Abaqus boundary-condition word; 0 if the word is unknown. */
static int bc_word(const char *w, int dofs[GDR_NDOF])
{
  static const struct {
    const char *word;
    int n;
    int dof[GDR_NDOF];
  } table[] = {
      {"ENCASTRE", 6, {1, 2, 3, 4, 5, 6}},
      {"PINNED", 3, {1, 2, 3}},
      {"XSYMM", 3, {1, 5, 6}},
      {"YSYMM", 3, {2, 4, 6}},
      {"ZSYMM", 3, {3, 4, 5}},
      {"XASYMM", 3, {2, 3, 4}},
      {"YASYMM", 3, {1, 3, 5}},
      {"ZASYMM", 3, {1, 2, 6}},
  };
  for (size_t i = 0; i < sizeof table / sizeof table[0]; i++) {
    if (upper_eq(w, table[i].word)) {
      for (int k = 0; k < table[i].n; k++) {
        dofs[k] = table[i].dof[k];
      }
      return table[i].n;
    }
  }
  return 0;
}

static int rd_boundary(rd *r, const gdr_deck_card *c)
{
  if (r->step < 0 && r->m->nsteps > 0) {
    return card_err(r, c,
                    "expected *BOUNDARY inside *STEP ... *END STEP or before the first *STEP");
  }
  GDR_CALL(rd_params(r, c));
  int is_new = 0, rc = 0;
  op_value(r, c, &is_new, &rc);
  GDR_CALL(rc);
  const char *type = gdr_deck_param_get(c, "TYPE", NULL);
  if (type && !upper_eq(type, "DISPLACEMENT")) {
    return card_err(r, c, "TYPE=%s is not supported (expected TYPE=DISPLACEMENT)", type);
  }
  if (is_new) {
    r->nbc = 0;
  }
  for (int i = 0; i < c->ndata; i++) {
    const gdr_deck_line *dl = &c->data[i];
    if (dl->nfields < 2) {
      return line_err(r, c, dl,
                      "expected node or node set, first DOF[, last DOF[, value]] or a word "
                      "(ENCASTRE, PINNED, XSYMM, YSYMM, ZSYMM)");
    }
    int dofs[GDR_NDOF];
    int nd = 0;
    double value = 0.0;
    int first = 0;
    if (gdr_parse_int(dl->field[1], &first) != 0) {
      if (dl->nfields > 2) {
        return line_err(r, c, dl, "expected node or node set, %s, got %d fields (extra: '%s')",
                        dl->field[1], dl->nfields, dl->field[2]);
      }
      nd = bc_word(dl->field[1], dofs);
      if (nd == 0) {
        return line_err(r, c, dl,
                        "field 2: expected a DOF (1..6) or ENCASTRE, PINNED, XSYMM, YSYMM, "
                        "ZSYMM, XASYMM, YASYMM, ZASYMM, got '%s'",
                        dl->field[1]);
      }
    } else {
      GDR_CALL(gdr_fields_check(r->deck, c, dl, 2, 4));
      GDR_CALL(dof_field(r, c, dl, 1, &first));
      int last = first;
      if (dl->nfields > 2 && dl->field[2][0] != '\0') {
        GDR_CALL(dof_field(r, c, dl, 2, &last));
        if (last < first) {
          return line_err(r, c, dl, "expected last DOF >= first DOF, got %d < %d", last, first);
        }
      }
      if (dl->nfields > 3 && dl->field[3][0] != '\0') {
        GDR_CALL(gdr_deck_field_double(r->deck, c, dl, 3, &value));
      }
      for (int d = first; d <= last; d++) {
        dofs[nd++] = d;
      }
    }
    const int *items = NULL;
    int n = 0;
    GDR_CALL(targets(r, c, dl, 0, 0, &items, &n));
    GDR_CALL(grow((void **)&r->bc, &r->bc_cap, r->nbc + n * nd, sizeof *r->bc));
    for (int j = 0; j < n; j++) {
      for (int d = 0; d < nd; d++) {
        gdr_bc *b = &r->bc[r->nbc++];
        b->node = items[j];
        b->dof = dofs[d] - 1;
        b->value = value;
        b->src_file = dl->file;
        b->src_line = dl->line;
      }
    }
  }
  return 0;
}

static int need_step(const rd *r, const gdr_deck_card *c)
{
  if (r->step < 0) {
    return card_err(r, c, "expected *%s inside *STEP ... *END STEP", c->keyword);
  }
  return 0;
}

/* Common start of *CLOAD / *DLOAD: inside a step, only OP= known, OP=NEW clears the list. */
static int load_card_start(rd *r, const gdr_deck_card *c, int *count)
{
  GDR_CALL(need_step(r, c));
  GDR_CALL(rd_params(r, c));
  int is_new = 0, rc = 0;
  op_value(r, c, &is_new, &rc);
  GDR_CALL(rc);
  if (is_new) {
    *count = 0;
  }
  return 0;
}

static int rd_cload(rd *r, const gdr_deck_card *c)
{
  GDR_CALL(load_card_start(r, c, &r->ncl));
  for (int i = 0; i < c->ndata; i++) {
    const gdr_deck_line *dl = &c->data[i];
    if (dl->nfields < 3) {
      return line_err(r, c, dl, "expected node or node set, DOF, value");
    }
    GDR_CALL(gdr_fields_check(r->deck, c, dl, 3, 3));
    int dof = 0;
    double value = 0.0;
    GDR_CALL(dof_field(r, c, dl, 1, &dof));
    GDR_CALL(gdr_deck_field_double(r->deck, c, dl, 2, &value));
    const int *items = NULL;
    int n = 0;
    GDR_CALL(targets(r, c, dl, 0, 0, &items, &n));
    GDR_CALL(grow((void **)&r->cl, &r->cl_cap, r->ncl + n, sizeof *r->cl));
    for (int j = 0; j < n; j++) {
      gdr_cload *l = &r->cl[r->ncl++];
      l->node = items[j];
      l->dof = dof - 1;
      l->value = value;
      l->src_file = dl->file;
      l->src_line = dl->line;
    }
  }
  return 0;
}

static int rd_dload(rd *r, const gdr_deck_card *c)
{
  GDR_CALL(load_card_start(r, c, &r->ndl));
  for (int i = 0; i < c->ndata; i++) {
    const gdr_deck_line *dl = &c->data[i];
    if (dl->nfields < 3) {
      return line_err(r, c, dl,
                      "expected element or element set, P, pressure or element set, GRAV, g, "
                      "dx, dy, dz");
    }
    gdr_dload ld;
    memset(&ld, 0, sizeof ld);
    if (upper_eq(dl->field[1], "P")) {
      GDR_CALL(gdr_fields_check(r->deck, c, dl, 3, 3));
      ld.kind = GDR_DLOAD_P;
      GDR_CALL(gdr_deck_field_double(r->deck, c, dl, 2, &ld.value));
    } else if (upper_eq(dl->field[1], "GRAV")) {
      ld.kind = GDR_DLOAD_GRAV;
      if (dl->nfields < 6) {
        return line_err(r, c, dl, "expected element set, GRAV, g, dx, dy, dz, got %d fields",
                        dl->nfields);
      }
      GDR_CALL(gdr_fields_check(r->deck, c, dl, 6, 6));
      GDR_CALL(gdr_deck_field_double(r->deck, c, dl, 2, &ld.value));
      for (int k = 0; k < 3; k++) {
        GDR_CALL(gdr_deck_field_double(r->deck, c, dl, 3 + k, &ld.dir[k]));
      }
      double len = sqrt(ld.dir[0] * ld.dir[0] + ld.dir[1] * ld.dir[1] + ld.dir[2] * ld.dir[2]);
      if (!(len > 0.0)) {
        return line_err(r, c, dl, "expected a non-zero GRAV direction, got (0, 0, 0)");
      }
      for (int k = 0; k < 3; k++) {
        ld.dir[k] /= len;
      }
    } else {
      return line_err(r, c, dl, "field 2: expected load type P or GRAV, got '%s'", dl->field[1]);
    }
    const int *items = NULL;
    int n = 0;
    GDR_CALL(targets(r, c, dl, 0, 1, &items, &n));
    GDR_CALL(grow((void **)&r->dl, &r->dl_cap, r->ndl + n, sizeof *r->dl));
    for (int j = 0; j < n; j++) {
      ld.element = items[j];
      r->dl[r->ndl++] = ld;
    }
  }
  return 0;
}

/* Keep the last of each (a, b) key, in key order: Abaqus "a condition given again replaces the
 * earlier one". pos breaks ties so that the sort needs no stability. */
typedef struct rd_key {
  int a, b, pos;
} rd_key;

static int cmp_key(const void *x, const void *y)
{
  const rd_key *p = x, *q = y;
  if (p->a != q->a) {
    return (p->a > q->a) - (p->a < q->a);
  }
  if (p->b != q->b) {
    return (p->b > q->b) - (p->b < q->b);
  }
  return (p->pos > q->pos) - (p->pos < q->pos);
}

/* Sort keys and compact them to the survivors; returns their number. */
static int keep_last(rd_key *k, int n)
{
  qsort(k, (size_t)n, sizeof *k, cmp_key);
  int m = 0;
  for (int i = 0; i < n; i++) {
    if (i + 1 < n && k[i + 1].a == k[i].a && k[i + 1].b == k[i].b) {
      continue;
    }
    k[m++] = k[i];
  }
  return m;
}

/* Keep, of the n items of arr (elsize bytes each) keyed by k, the last one given for each key,
 * in key order (keep_last); tmp holds n items. Returns the new count. */
static int keep_last_items(void *arr, size_t elsize, rd_key *k, int n, void *tmp)
{
  n = keep_last(k, n);
  for (int i = 0; i < n; i++) {
    memcpy((char *)tmp + (size_t)i * elsize, (const char *)arr + (size_t)k[i].pos * elsize, elsize);
  }
  if (n > 0) {
    memcpy(arr, tmp, elsize * (size_t)n);
  }
  return n;
}

static int dedupe_all(rd *r)
{
  int nmax = r->nbc;
  if (r->ncl > nmax) {
    nmax = r->ncl;
  }
  if (r->ndl > nmax) {
    nmax = r->ndl;
  }
  if (nmax == 0) {
    return 0;
  }
  rd_key *k = malloc(sizeof *k * (size_t)nmax);
  void *tmp = malloc(sizeof(gdr_dload) * (size_t)nmax + sizeof(gdr_bc) * (size_t)nmax);
  if (!k || !tmp) {
    free(k);
    free(tmp);
    return GDR_ERR_NOMEM;
  }
  for (int i = 0; i < r->nbc; i++) {
    k[i] = (rd_key){r->bc[i].node, r->bc[i].dof, i};
  }
  r->nbc = keep_last_items(r->bc, sizeof *r->bc, k, r->nbc, tmp);
  for (int i = 0; i < r->ncl; i++) {
    k[i] = (rd_key){r->cl[i].node, r->cl[i].dof, i};
  }
  r->ncl = keep_last_items(r->cl, sizeof *r->cl, k, r->ncl, tmp);
  for (int i = 0; i < r->ndl; i++) {
    k[i] = (rd_key){r->dl[i].element, r->dl[i].kind, i};
  }
  r->ndl = keep_last_items(r->dl, sizeof *r->dl, k, r->ndl, tmp);
  free(k);
  free(tmp);
  return 0;
}

static void *dup_array(const void *p, int n, size_t elsize, int *rc)
{
  *rc = 0;
  if (n == 0) {
    return NULL;
  }
  void *q = malloc(elsize * (size_t)n);
  if (!q) {
    *rc = GDR_ERR_NOMEM;
    return NULL;
  }
  memcpy(q, p, elsize * (size_t)n);
  return q;
}

/* Freeze the model-level boundary conditions (at the first *STEP or at the end of the deck). */
static int snapshot_model_bc(rd *r)
{
  GDR_CALL(dedupe_all(r));
  int rc = 0;
  free(r->m->bc);
  r->m->bc = dup_array(r->bc, r->nbc, sizeof *r->bc, &rc);
  GDR_CALL(rc);
  r->m->nbc = r->nbc;
  return 0;
}

/* ---------------------------------------------------------------- steps */

static int rd_step(rd *r, const gdr_deck_card *c)
{
  gdr_model *m = r->m;
  if (r->step >= 0) {
    char buf[300];
    return card_err(
        r, c, "expected *END STEP before the next *STEP (step '%s' opened at %s)",
        m->steps[r->step].name,
        where(r, m->steps[r->step].src_file, m->steps[r->step].src_line, buf, sizeof buf));
  }
  GDR_CALL(rd_params(r, c));
  int has_nlgeom = 0;
  const char *nlgeom = gdr_deck_param_get(c, "NLGEOM", &has_nlgeom);
  if (has_nlgeom && (!nlgeom || !upper_eq(nlgeom, "NO"))) {
    return card_err(r, c, "NLGEOM%s%s: girder's analyses are geometrically linear (give "
                          "NLGEOM=NO or leave it out)",
                    nlgeom ? "=" : "", nlgeom ? nlgeom : "");
  }
  if (c->ndata > 1) { /* one data line is the step's description, as in Abaqus */
    return line_err(r, c, &c->data[1], "*STEP takes at most one data line (its description)");
  }
  if (m->nsteps == 0) {
    GDR_CALL(snapshot_model_bc(r));
  }
  GDR_CALL(grow((void **)&m->steps, &r->step_cap, m->nsteps + 1, sizeof *m->steps));
  gdr_step *s = &m->steps[m->nsteps];
  memset(s, 0, sizeof *s);
  const char *name = gdr_deck_param_get(c, "NAME", NULL);
  if (name && name[0] != '\0') {
    if (strlen(name) >= GDR_NAME_LEN) {
      return card_err(r, c, "expected a step name of at most %d characters", GDR_NAME_LEN - 1);
    }
    snprintf(s->name, sizeof s->name, "%s", name);
  } else {
    snprintf(s->name, sizeof s->name, "Step-%d", m->nsteps + 1);
  }
  s->kind = -1;
  s->src_file = c->file;
  s->src_line = c->line;
  s->ext_card = -1;
  r->step = m->nsteps++;
  r->step_proc = -1;
  r->nrq = 0;
  return 0;
}

static int set_procedure(rd *r, const gdr_deck_card *c, int card_index)
{
  if (r->step_proc >= 0) {
    const gdr_deck_card *p = &r->deck->cards[r->step_proc];
    char buf[300];
    return card_err(r, c, "step '%s' already has the procedure *%s (%s); expected one per step",
                    r->m->steps[r->step].name, p->keyword,
                    where(r, p->file, p->line, buf, sizeof buf));
  }
  r->step_proc = card_index;
  r->m->steps[r->step].proc_file = c->file;
  r->m->steps[r->step].proc_line = c->line;
  return 0;
}

static int rd_static(rd *r, const gdr_deck_card *c, int ci)
{
  GDR_CALL(need_step(r, c));
  GDR_CALL(set_procedure(r, c, ci));
  GDR_CALL(rd_params(r, c));
  r->m->steps[r->step].kind = GDR_STEP_STATIC;
  if (c->ndata > 0) {
    gdr_deck_warn(r->deck, c->data[0].file, c->data[0].line, c->keyword,
                  "the time incrementation is ignored (a linear static step is one solve)");
  }
  return 0;
}

/* SOLVER= of *FREQUENCY (its words were checked against the table): girder's eigen solvers,
 * or a linear solver of CalculiX, which girder reads as its default with a warning. */
static int rd_freq_solver(const rd *r, const gdr_deck_card *c, gdr_step *s)
{
  const char *v = gdr_deck_param_get(c, "SOLVER", NULL);
  s->solver = GDR_FREQ_LANCZOS;
  if (!v || upper_eq(v, "LANCZOS")) {
    return 0;
  }
  if (upper_eq(v, "ARPACK")) {
    s->solver = GDR_FREQ_ARPACK;
  } else if (upper_eq(v, "SLEPC")) {
    s->solver = GDR_FREQ_SLEPC;
  } else {
    gdr_deck_warn(r->deck, c->file, c->line, c->keyword,
                  "SOLVER=%s is another solver's linear solver: girder factors with CHOLMOD "
                  "and solves with SOLVER=LANCZOS",
                  v);
  }
  return 0;
}

static int rd_frequency(rd *r, const gdr_deck_card *c, int ci)
{
  GDR_CALL(need_step(r, c));
  GDR_CALL(set_procedure(r, c, ci));
  GDR_CALL(rd_params(r, c));
  gdr_step *s = &r->m->steps[r->step];
  s->kind = GDR_STEP_FREQUENCY;
  /* MASS=LUMPED|CONSISTENT is a girder extension (CalculiX and Abaqus choose the mass matrix
   * elsewhere); consistent mass is the default. */
  const char *mass = gdr_deck_param_get(c, "MASS", NULL);
  if (mass) {
    if (upper_eq(mass, "LUMPED")) {
      s->lumped_mass = 1;
    } else if (!upper_eq(mass, "CONSISTENT")) {
      return card_err(r, c, "expected MASS=LUMPED or MASS=CONSISTENT, got MASS=%s", mass);
    }
  }
  GDR_CALL(rd_freq_solver(r, c, s));
  GDR_CALL(need_data(r, c, "the number of modes[, lowest Hz[, highest Hz]]"));
  const gdr_deck_line *dl = &c->data[0];
  GDR_CALL(gdr_deck_field_int(r->deck, c, dl, 0, &s->nmodes));
  if (s->nmodes < 1) {
    return line_err(r, c, dl, "expected a number of modes >= 1, got %d", s->nmodes);
  }
  if (dl->nfields > 1 && dl->field[1][0] != '\0') {
    GDR_CALL(gdr_deck_field_double(r->deck, c, dl, 1, &s->fmin_hz));
  }
  if (dl->nfields > 2 && dl->field[2][0] != '\0') {
    GDR_CALL(gdr_deck_field_double(r->deck, c, dl, 2, &s->fmax_hz));
  }
  if (s->fmin_hz < 0.0 || s->fmax_hz < 0.0 || (s->fmax_hz > 0.0 && s->fmax_hz <= s->fmin_hz)) {
    return line_err(r, c, dl, "expected 0 <= lowest < highest frequency, got %g, %g Hz", s->fmin_hz,
                    s->fmax_hz);
  }
  if (dl->nfields > 3) {
    gdr_deck_warn(r->deck, dl->file, dl->line, c->keyword,
                  "fields after the highest frequency are ignored");
  }
  return 0;
}

/* The keys of an output request's data lines into q->keys: U, RF on nodes, S, SF on elements. */
static int request_keys(rd *r, const gdr_deck_card *c, gdr_outreq *q)
{
  for (int i = 0; i < c->ndata; i++) {
    const gdr_deck_line *dl = &c->data[i];
    for (int f = 0; f < dl->nfields; f++) {
      const char *key = dl->field[f];
      int k = 0;
      if (key[0] == '\0') {
        continue;
      }
      while (k < GDR_OUT_NKEYS && (gdr_out_key_on_elements(k) != q->elements ||
                                   !upper_eq(key, gdr_out_key_name(k)))) {
        k++;
      }
      if (k == GDR_OUT_NKEYS) {
        return line_err(r, c, dl, "output key '%s' is not available: girder writes %s", key,
                        q->elements ? "S (stresses at the shell faces, von Mises), SF "
                                      "(section forces and moments) and E (strains)"
                                    : "U (displacements and rotations) and RF (reactions)");
      }
      q->keys |= 1u << k;
    }
  }
  if (q->keys == 0) {
    return card_err(r, c, "expected output keys (%s) on the data line",
                    q->elements ? "S, SF, E" : "U, RF");
  }
  return 0;
}

/* every key at the nodes (U, RF; U alone in a frequency step, which has no reactions) or in the
 * elements (S, SF) */
static unsigned every_key(const rd *r, int elements)
{
  if (elements) {
    return 1u << GDR_OUT_S | 1u << GDR_OUT_SF | 1u << GDR_OUT_E;
  }
  int freq = r->step >= 0 && r->m->steps[r->step].kind == GDR_STEP_FREQUENCY;
  return 1u << GDR_OUT_U | (freq ? 0u : 1u << GDR_OUT_RF);
}

static int add_request(rd *r, const gdr_outreq *q)
{
  GDR_CALL(grow((void **)&r->rq, &r->rq_cap, r->nrq + 1, sizeof *r->rq));
  r->rq[r->nrq++] = *q;
  return 0;
}

/* *NODE FILE, *EL FILE, *NODE PRINT, *EL PRINT, *NODE OUTPUT, *ELEMENT OUTPUT: one request of
 * the open step. The Abaqus cards without data lines take VARIABLE=PRESELECT or ALL as every
 * key. */
static int rd_output_request(rd *r, const gdr_deck_card *c)
{
  GDR_CALL(need_step(r, c));
  gdr_param_value v[RD_MAXVALS];
  GDR_CALL(rd_params_values(r, c, v));
  const char *k = c->keyword;
  gdr_outreq q = {strstr(k, "PRINT") ? GDR_OUT_PRINT : GDR_OUT_FILE, k[0] == 'E', 0, -1, 1,
                  c->file, c->line, (int)(c - r->deck->cards), -1};
  const gdr_param_value *sv = rd_value(c, v, q.elements ? "ELSET" : "NSET");
  if (sv && sv->given) {
    char name[GDR_NAME_LEN];
    GDR_CALL(make_name(r, c, c->file, c->line, q.elements ? "an element set name" : "a node set name",
                       sv->text, name));
    q.set = set_get(r, q.elements, name, 0);
    if (q.set < 0 && q.elements && dset_get(r, name, 0) >= 0) {
      /* a set of beams, springs or masses: the section forces of its B31 beams, no stresses
       * (and, standing for the step's element requests, no shell table) */
      q.dset = dset_get(r, name, 0);
      int nb = 0;
      for (int i = 0; i < r->m->dsets[q.dset].n; i++) {
        nb += r->m->discrete[r->m->dsets[q.dset].item[i]].type == GDR_DISC_B31;
      }
      gdr_deck_warn(r->deck, c->file, c->line, c->keyword,
                    nb > 0 ? "element set '%s' holds beams, springs or masses: this request "
                             "writes the section forces of its B31 beams (beam_forces.csv of a "
                             "static step), no stresses"
                           : "element set '%s' holds springs or masses, whose forces girder "
                             "does not write: this request writes nothing",
                    name);
      GDR_CALL(request_keys(r, c, &q));
      q.keys = 0;
      return add_request(r, &q);
    }
    if (q.set < 0) {
      return card_err(r, c, "%s set '%s' is not defined", q.elements ? "element" : "node", name);
    }
  }
  const gdr_param_value *fv = rd_value(c, v, "FREQUENCY");
  q.frequency = fv && fv->given ? fv->integer : 1;
  const gdr_param_value *var = rd_value(c, v, "VARIABLE");
  if (var && var->given && c->ndata == 0) {
    q.keys = every_key(r, q.elements);
  } else {
    GDR_CALL(request_keys(r, c, &q));
  }
  return add_request(r, &q);
}

/* *OUTPUT, FIELD, VARIABLE=PRESELECT | ALL: every key at the nodes and in the elements; any
 * other *OUTPUT only opens the section its *NODE / *ELEMENT OUTPUT cards fill. */
static int rd_output_section(rd *r, const gdr_deck_card *c)
{
  GDR_CALL(need_step(r, c));
  GDR_CALL(no_data(r, c));
  gdr_param_value v[RD_MAXVALS];
  GDR_CALL(rd_params_values(r, c, v));
  if (!rd_value(c, v, "VARIABLE")->given) {
    return 0;
  }
  const gdr_param_value *fv = rd_value(c, v, "FREQUENCY");
  for (int el = 0; el < 2; el++) {
    gdr_outreq q = {GDR_OUT_FILE, el, every_key(r, el), -1, fv->given ? fv->integer : 1,
                    c->file, c->line, (int)(c - r->deck->cards), -1};
    GDR_CALL(add_request(r, &q));
  }
  return 0;
}

/* The closing step's output requests: its own, then the previous step's of each card (node /
 * element, FILE / PRINT) it gives none of. Own requests in a step another module runs (it
 * writes its own files) and RF in a frequency step (no reactions) are errors at their line. */
static int step_requests(rd *r, gdr_step *s)
{
  const gdr_step *prev = r->step > 0 ? &r->m->steps[r->step - 1] : NULL;
  for (int i = 0; i < r->nrq; i++) {
    const gdr_outreq *q = &r->rq[i];
    const char *kw = r->deck->cards[q->card].keyword;
    if (s->kind == GDR_STEP_EXTENSION) {
      return gdr_deck_error(r->deck, q->src_file, q->src_line, kw,
                            "output requests select what a *STATIC or *FREQUENCY step writes; "
                            "*%s writes its own files (its keyword reference says which)",
                            r->deck->cards[r->step_proc].keyword);
    }
    if (s->kind == GDR_STEP_FREQUENCY && (q->keys & 1u << GDR_OUT_RF)) {
      return gdr_deck_error(r->deck, q->src_file, q->src_line, kw,
                            "output key RF: a frequency step has no reactions (request U)");
    }
  }
  int n = r->nrq, np = prev ? prev->nreq : 0;
  s->req = malloc(sizeof *s->req * (size_t)(n + np + 1));
  GDR_CHECK(s->req, GDR_ERR_NOMEM, "out of memory for the output requests");
  if (n > 0) {
    memcpy(s->req, r->rq, sizeof *s->req * (size_t)n);
  }
  for (int i = 0; i < np; i++) {
    const gdr_outreq *q = &prev->req[i];
    int own = 0;
    for (int j = 0; j < r->nrq; j++) {
      own |= r->rq[j].dest == q->dest && r->rq[j].elements == q->elements;
    }
    if (!own) {
      s->req[n++] = *q;
    }
  }
  s->nreq = n;
  s->own_req = r->nrq;
  return 0;
}

static int rd_end_step(rd *r, const gdr_deck_card *c)
{
  GDR_CALL(rd_params(r, c));
  GDR_CALL(no_data(r, c));
  if (r->step < 0) {
    return card_err(r, c, "expected *STEP before *END STEP");
  }
  gdr_step *s = &r->m->steps[r->step];
  if (r->step_proc < 0) {
    return gdr_deck_error(r->deck, s->src_file, s->src_line, "STEP",
                          "step '%s' has no procedure (expected *STATIC, *FREQUENCY or an "
                          "extension procedure before *END STEP)",
                          s->name);
  }
  GDR_CALL(dedupe_all(r));
  int rc = 0;
  s->bc = dup_array(r->bc, r->nbc, sizeof *r->bc, &rc);
  GDR_CALL(rc);
  s->nbc = r->nbc;
  s->cload = dup_array(r->cl, r->ncl, sizeof *r->cl, &rc);
  GDR_CALL(rc);
  s->ncload = r->ncl;
  s->dload = dup_array(r->dl, r->ndl, sizeof *r->dl, &rc);
  GDR_CALL(rc);
  s->ndload = r->ndl;
  GDR_CALL(step_requests(r, s));
  r->step = -1;
  r->step_proc = -1;
  return 0;
}

/* After a hook changed the model: capacities to the counts (the next append reallocs), side
 * tables for new sets / materials / sections, id maps, element sources. */
static int resync(rd *r, const gdr_deck_card *c, int nmat0, int nsec0)
{
  gdr_model *m = r->m;
  r->node_cap = m->nnodes;
  r->elem_cap = m->nelems;
  int n = m->nmaterials > 0 ? m->nmaterials : 1;
  rd_matinfo *mi = realloc(r->mat, sizeof *mi * (size_t)n);
  if (!mi) {
    return GDR_ERR_NOMEM;
  }
  r->mat = mi;
  r->mat_cap = m->nmaterials;
  for (int i = nmat0; i < m->nmaterials; i++) {
    mi[i].file = c->file;
    mi[i].line = c->line;
  }
  n = m->nsections > 0 ? m->nsections : 1;
  rd_secinfo *si = realloc(r->sec, sizeof *si * (size_t)n);
  if (!si) {
    return GDR_ERR_NOMEM;
  }
  r->sec = si;
  r->sec_cap = m->nsections;
  for (int i = nsec0; i < m->nsections; i++) {
    const gdr_section *s = &m->sections[i];
    if (s->elset < 0 || s->elset >= m->nelsets || s->material < 0 || s->material >= m->nmaterials) {
      return card_err(r, c, "generated section %d has no valid element set or material", i);
    }
    snprintf(si[i].elset, sizeof si[i].elset, "%s", m->elsets[s->elset].name);
    snprintf(si[i].material, sizeof si[i].material, "%s", m->materials[s->material].name);
    si[i].preset = 1;
    if (s->src_line <= 0) {
      m->sections[i].src_file = c->file;
      m->sections[i].src_line = c->line;
    }
  }
  for (int pass = 0; pass < 2; pass++) {
    int count = pass ? m->nelsets : m->nnsets;
    rd_setinfo **tab = pass ? &r->esi : &r->nsi;
    rd_setinfo *t = realloc(*tab, sizeof *t * (size_t)(count > 0 ? count : 1));
    if (!t) {
      return GDR_ERR_NOMEM;
    }
    *tab = t;
    for (int i = 0; i < count; i++) {
      t[i].cap = (pass ? m->elsets : m->nsets)[i].n;
      t[i].dirty = 1;
    }
    if (pass) {
      r->elset_cap = count;
    } else {
      r->nset_cap = count;
    }
  }
  for (int i = 0; i < m->nelems; i++) {
    gdr_element *e = &m->elems[i];
    if (e->src_line <= 0) {
      e->src_file = c->file;
      e->src_line = c->line;
    }
  }
  if (m->node_map.count != m->nnodes || m->elem_map.count != m->nelems) {
    int rc = gdr_model_build_index(m);
    if (rc < 0) {
      return rc == GDR_ERR_NOMEM ? rc : card_err(r, c, "%s", gdr_error_last());
    }
  }
  return 0;
}

static int run_hook(rd *r, const gdr_deck_card *c, int ci)
{
  gdr_model *m = r->m;
  int nmat0 = m->nmaterials, nsec0 = m->nsections;
  int rc = r->hook(r->deck, ci, m, r->hook_ctx);
  if (rc == GDR_ERR_PARSE || rc == GDR_ERR_NOMEM) {
    GDR_CALL(rc); /* a deck error names its card already; out of memory has nothing to add */
  }
  if (rc < 0) { /* any other failure is about this card: say so, once */
    char msg[GDR_ERROR_LEN];
    snprintf(msg, sizeof msg, "%s", gdr_error_count() > 0 ? gdr_error_first() : gdr_status_name(rc));
    gdr_error_clear();
    return card_err(r, c, "%s", msg);
  }
  return resync(r, c, nmat0, nsec0);
}

static int rd_extension(rd *r, const gdr_deck_card *c, int ci)
{
  if (r->step < 0) {
    if (r->hook && r->m->nsteps == 0) {
      r->cur_mat = -1;
      return run_hook(r, c, ci);
    }
    return 0;
  }
  gdr_step *s = &r->m->steps[r->step];
  if (s->kind == GDR_STEP_EXTENSION) {
    return 0; /* further cards of the same extension procedure */
  }
  if (r->step_proc >= 0) { /* a *STATIC or *FREQUENCY step */
    const gdr_deck_card *p = &r->deck->cards[r->step_proc];
    char buf[300];
    return card_err(r, c, "*%s cannot stand in step '%s', whose procedure is *%s (%s): a girder "
                    "procedure and its cards (such as *PASSAGE with *PASSAGE MONITOR and "
                    "*FATIGUE) take a step of their own",
                    c->keyword, s->name, p->keyword, where(r, p->file, p->line, buf, sizeof buf));
  }
  GDR_CALL(set_procedure(r, c, ci));
  s->kind = GDR_STEP_EXTENSION;
  s->ext_card = ci;
  return 0;
}

/* ---------------------------------------------------------------- end-of-deck checks */

static int assign_sections(rd *r)
{
  gdr_model *m = r->m;
  for (int i = 0; i < m->nsections; i++) {
    gdr_section *s = &m->sections[i];
    const rd_secinfo *si = &r->sec[i];
    if (si->preset) {
      continue; /* its elements were assigned by the hook that made it */
    }
    s->elset = gdr_model_find_elset(m, si->elset);
    if (s->elset < 0) {
      return gdr_deck_error(r->deck, s->src_file, s->src_line, "SHELL SECTION",
                            "element set '%s' is not defined", si->elset);
    }
    for (int k = 0; k < m->nmaterials; k++) {
      if (strcmp(m->materials[k].name, si->material) == 0) {
        s->material = k;
        break;
      }
    }
    if (s->material < 0) {
      return gdr_deck_error(r->deck, s->src_file, s->src_line, "SHELL SECTION",
                            "material '%s' is not defined", si->material);
    }
    const gdr_material *mt = &m->materials[s->material];
    if (!mt->has_elastic) {
      char buf[300];
      return gdr_deck_error(
          r->deck, s->src_file, s->src_line, "SHELL SECTION", "material '%s' (%s) has no *ELASTIC",
          mt->name, where(r, r->mat[s->material].file, r->mat[s->material].line, buf, sizeof buf));
    }
    gdr_set *set = &m->elsets[s->elset];
    set_normalize(set, &r->esi[s->elset]);
    if (set->n == 0) {
      gdr_deck_warn(r->deck, s->src_file, s->src_line, "SHELL SECTION", "element set '%s' is empty",
                    set->name);
    }
    for (int j = 0; j < set->n; j++) {
      gdr_element *e = &m->elems[set->item[j]];
      if (e->section >= 0) {
        const gdr_section *o = &m->sections[e->section];
        char b1[300], b2[300];
        return gdr_deck_error(r->deck, e->src_file, e->src_line, "ELEMENT",
                              "element %d is in two shell sections: ELSET=%s (%s) and "
                              "ELSET=%s (%s)",
                              e->id, m->elsets[o->elset].name,
                              where(r, o->src_file, o->src_line, b1, sizeof b1), set->name,
                              where(r, s->src_file, s->src_line, b2, sizeof b2));
      }
      e->section = i;
    }
  }
  for (int i = 0; i < m->nelems; i++) {
    const gdr_element *e = &m->elems[i];
    if (e->section < 0) {
      return gdr_deck_error(r->deck, e->src_file, e->src_line, "ELEMENT",
                            "element %d has no section (expected it in the ELSET of a "
                            "*SHELL SECTION)",
                            e->id);
    }
  }
  return 0;
}

/* Every *NONSTRUCTURAL MASS as mass per area of each element of its set: MASS PER AREA as
 * given; TOTAL MASS shared over the set in proportion to the elements' structural masses
 * (rho t A, MASS PROPORTIONAL) or volumes (t A, VOLUME PROPORTIONAL). Cards add up. */
static int apply_nsm(rd *r)
{
  gdr_model *m = r->m;
  if (r->nnsm == 0) {
    return 0;
  }
  m->elem_nsm = calloc((size_t)m->nelems, sizeof *m->elem_nsm);
  if (!m->elem_nsm && m->nelems > 0) {
    return GDR_ERR_NOMEM;
  }
  for (int k = 0; k < r->nnsm; k++) {
    const struct rd_nsm *n = &r->nsm[k];
    const gdr_deck_card *c = &r->deck->cards[n->card];
    char name[GDR_NAME_LEN];
    GDR_CALL(make_name(r, c, c->file, c->line, "an element set name after ELSET=",
                       gdr_deck_param_get(c, "ELSET", NULL), name));
    int es = gdr_model_find_elset(m, name);
    if (es < 0) {
      return card_err(r, c, "element set '%s' is not defined", name);
    }
    gdr_set *set = &m->elsets[es];
    set_normalize(set, &r->esi[es]);
    if (set->n == 0) {
      return card_err(r, c, "element set '%s' is empty", name);
    }
    double sum = 0.0; /* sum of w_e A_e: the weights of a TOTAL MASS */
    for (int j = 0; j < set->n && n->total; j++) {
      int e = set->item[j];
      double w = gdr_model_elem_thickness(m, e);
      w *= n->by_volume ? 1.0 : gdr_model_elem_material(m, e)->rho;
      sum += w * gdr_model_elem_area(m, e);
    }
    if (n->total && !(sum > 0.0)) {
      return card_err(r, c, "the elements of '%s' have no %s to share a TOTAL MASS by "
                      "(DISTRIBUTION=%s)", name, n->by_volume ? "volume" : "structural mass",
                      n->by_volume ? "VOLUME PROPORTIONAL" : "MASS PROPORTIONAL");
    }
    for (int j = 0; j < set->n; j++) {
      int e = set->item[j];
      double w = n->by_volume ? 1.0 : gdr_model_elem_material(m, e)->rho;
      m->elem_nsm[e] += n->total ? n->value * w * gdr_model_elem_thickness(m, e) / sum
                                 : n->value;
    }
  }
  return 0;
}

/* The data lines of one property card for elements of type t (checked by the caller). */
static int dprop_values(rd *r, const gdr_deck_card *c, int t, gdr_discrete_prop *p)
{
  int nl = t == GDR_DISC_SPRING1 || t == GDR_DISC_SPRING2 ? 2 : 1;
  if (c->ndata != nl) {
    return line_err(r, c, &c->data[c->ndata > nl ? nl : 0],
                    "expected %d data line%s for %s elements, got %d", nl, nl > 1 ? "s" : "",
                    t == GDR_DISC_SPRINGA ? "SPRINGA (the stiffness; Abaqus' blank DOF line "
                                            "may stand before it)"
                    : t == GDR_DISC_SPRING1 ? "SPRING1 (the DOF, then the stiffness)"
                    : t == GDR_DISC_SPRING2 ? "SPRING2 (the two DOFs, then the stiffness)"
                                            : "these",
                    c->ndata);
  }
  p->dof[0] = p->dof[1] = -1;
  for (int k = 0; k < nl - 1 + (t == GDR_DISC_SPRING2); k++) {
    const gdr_deck_line *dl = &c->data[0];
    if (k == 0) {
      GDR_CALL(gdr_fields_check(r->deck, c, dl, 1 + (t == GDR_DISC_SPRING2),
                                1 + (t == GDR_DISC_SPRING2)));
    }
    int dof = 0;
    GDR_CALL(gdr_deck_field_int(r->deck, c, dl, k, &dof));
    if (dof < 1 || dof > 6) {
      return line_err(r, c, dl, "field %d: expected a DOF 1 ... 6, got %d", k + 1, dof);
    }
    p->dof[k] = dof - 1;
  }
  const gdr_deck_line *dl = &c->data[nl - 1];
  int nmax = t == GDR_DISC_ROTARYI ? 6 : 1;
  GDR_CALL(gdr_fields_check(r->deck, c, dl, t == GDR_DISC_ROTARYI ? 3 : 1, nmax));
  for (int k = 0; k < 6; k++) {
    p->value[k] = 0.0;
    if (k < dl->nfields) {
      GDR_CALL(gdr_deck_field_double(r->deck, c, dl, k, &p->value[k]));
    }
    if (k < (t == GDR_DISC_ROTARYI ? 3 : 1) && !(p->value[k] >= 0.0)) {
      return line_err(r, c, dl, "field %d: expected a %s >= 0, got %g", k + 1,
                      t <= GDR_DISC_SPRINGA ? "stiffness" : t == GDR_DISC_MASS ? "mass"
                                                                               : "moment of inertia",
                      p->value[k]);
    }
  }
  return 0;
}

/* The local axes (rows of R, orthonormal, right-handed) of the *ORIENTATION card c: local 1
 * along c -> a, local 3 normal to the plane of a, b, c (1 x (b - c)), local 2 = 3 x 1; then
 * the optional rotation by an angle [deg] about local axis 1, 2 or 3 (Abaqus' second line). */
static int orientation_axes(rd *r, const gdr_deck_card *c, double R[3][3])
{
  if (c->ndata < 1 || c->ndata > 2) {
    return card_err(r, c, "expected 1 or 2 data lines (a, b[, c]; then an axis and an angle), "
                    "got %d", c->ndata);
  }
  const gdr_deck_line *dl = &c->data[0];
  GDR_CALL(gdr_fields_check(r->deck, c, dl, 6, 9));
  double v[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  for (int k = 0; k < dl->nfields; k++) {
    GDR_CALL(gdr_deck_field_double(r->deck, c, dl, k, &v[k]));
  }
  double e1[3], d2[3], e3[3];
  for (int k = 0; k < 3; k++) {
    e1[k] = v[k] - v[6 + k];
    d2[k] = v[3 + k] - v[6 + k];
  }
  gdr_cross3(e1, d2, e3);
  double n1 = sqrt(gdr_dot3(e1, e1)), n3 = sqrt(gdr_dot3(e3, e3));
  if (!(n1 > 0.0) || !(n3 > 1e-9 * n1 * sqrt(gdr_dot3(d2, d2)))) {
    return line_err(r, c, dl, "point a must differ from the origin and b must lie off the line "
                    "through them");
  }
  for (int k = 0; k < 3; k++) {
    R[0][k] = e1[k] / n1;
    R[2][k] = e3[k] / n3;
  }
  gdr_cross3(R[2], R[0], R[1]);
  if (c->ndata == 1) {
    return 0;
  }
  dl = &c->data[1];
  GDR_CALL(gdr_fields_check(r->deck, c, dl, 2, 2));
  int ax = 0;
  double deg = 0.0;
  GDR_CALL(gdr_deck_field_int(r->deck, c, dl, 0, &ax));
  GDR_CALL(gdr_deck_field_double(r->deck, c, dl, 1, &deg));
  if (ax < 1 || ax > 3) {
    return line_err(r, c, dl, "field 1: expected the local axis 1, 2 or 3, got %d", ax);
  }
  /* the two other axes turn about axis ax by deg, right-handed */
  int i = ax % 3, j = (ax + 1) % 3;
  double cs = cos(deg * GDR_PI / 180.0), sn = sin(deg * GDR_PI / 180.0), a[3], b[3];
  for (int k = 0; k < 3; k++) {
    a[k] = cs * R[i][k] + sn * R[j][k];
    b[k] = -sn * R[i][k] + cs * R[j][k];
  }
  memcpy(R[i], a, sizeof a);
  memcpy(R[j], b, sizeof b);
  return 0;
}

/* The first *ORIENTATION card before card `upto` whose NAME= is name (case-insensitive), -1 */
static int find_orientation(const rd *r, const char *name, int upto)
{
  for (int k = 0; k < upto; k++) {
    const gdr_deck_card *o = &r->deck->cards[k];
    const char *on = strcmp(o->keyword, "ORIENTATION") == 0 ? gdr_deck_param_get(o, "NAME", NULL)
                                                            : NULL;
    if (on && upper_eq(on, name)) {
      return k;
    }
  }
  return -1;
}

/* *ORIENTATION: checked where it stands (its name unique, its axes well defined); used where
 * an ORIENTATION= names it (orientation_of) */
static int rd_orientation(rd *r, const gdr_deck_card *c, int ci)
{
  gdr_param_value v[RD_MAXVALS];
  GDR_CALL(rd_params_values(r, c, v));
  const char *name = rd_value(c, v, "NAME")->text;
  int k = find_orientation(r, name, ci);
  if (k >= 0) {
    const gdr_deck_card *o = &r->deck->cards[k];
    char buf[300];
    return card_err(r, c, "orientation '%s' is already defined (%s)", name,
                    where(r, o->file, o->line, buf, sizeof buf));
  }
  double R[3][3];
  return orientation_axes(r, c, R);
}

/* p->R of the *ORIENTATION that card c's ORIENTATION= names (none: p->oriented = 0) */
static int orientation_of(rd *r, const gdr_deck_card *c, int t, gdr_discrete_prop *p)
{
  p->oriented = 0;
  const char *name = gdr_deck_param_get(c, "ORIENTATION", NULL);
  if (!name || t == GDR_DISC_MASS) {
    return 0; /* a point mass is the same in every orientation */
  }
  if (t == GDR_DISC_SPRINGA) {
    return card_err(r, c, "ORIENTATION= does not apply to SPRINGA elements (they act along the "
                    "line between their nodes)");
  }
  int k = find_orientation(r, name, r->deck->ncards);
  if (k < 0) {
    return card_err(r, c, "ORIENTATION=%s: no *ORIENTATION of that name", name);
  }
  p->oriented = 1;
  return orientation_axes(r, &r->deck->cards[k], p->R);
}

/* A beam section's n1 from data line dl (3 components, non-zero), or Abaqus' default 0, 0, -1
 * when dl is NULL. */
static int beam_n1(rd *r, const gdr_deck_card *c, const gdr_deck_line *dl, gdr_discrete_prop *p)
{
  const double n1[3] = {0.0, 0.0, -1.0};
  memcpy(p->n1, n1, sizeof n1);
  if (!dl) {
    return 0;
  }
  GDR_CALL(gdr_fields_check(r->deck, c, dl, 3, 3));
  for (int k = 0; k < 3; k++) {
    GDR_CALL(gdr_deck_field_double(r->deck, c, dl, k, &p->n1[k]));
  }
  if (!(gdr_dot3(p->n1, p->n1) > 0.0)) {
    return line_err(r, c, dl, "expected a non-zero n1 direction");
  }
  return 0;
}

static int beam_suboptions(rd *r, const gdr_deck_card *c, gdr_discrete_prop *p);

/* *BEAM SECTION's data: the dimensions of its SECTION=, then optionally n1; its material; then
 * its *BEAM SECTION OFFSET. */
static int beam_values(rd *r, const gdr_deck_card *c, gdr_discrete_prop *p)
{
  static const int ndim[4] = {2, 2, 6, 7};
  gdr_param_value v[RD_MAXVALS];
  GDR_CALL(rd_params_values(r, c, v));
  p->section = rd_value(c, v, "SECTION")->integer;
  char mat[GDR_NAME_LEN];
  GDR_CALL(make_name(r, c, c->file, c->line, "a material name after MATERIAL=",
                     rd_value(c, v, "MATERIAL")->text, mat));
  p->material = -1;
  for (int k = 0; k < r->m->nmaterials; k++) {
    if (strcmp(r->m->materials[k].name, mat) == 0) {
      p->material = k;
    }
  }
  if (p->material < 0 || !r->m->materials[p->material].has_elastic) {
    return card_err(r, c, "material '%s' is not defined or has no *ELASTIC", mat);
  }
  if (c->ndata > 2) {
    return line_err(r, c, &c->data[2], "expected at most 2 data lines (the dimensions, then n1)");
  }
  const gdr_deck_line *dl = &c->data[0];
  int nd = ndim[p->section];
  GDR_CALL(gdr_fields_check(r->deck, c, dl, nd, nd));
  for (int k = 0; k < 7; k++) {
    p->value[k] = 0.0;
    if (k < nd) {
      GDR_CALL(gdr_deck_field_double(r->deck, c, dl, k, &p->value[k]));
      if (!(p->value[k] > 0.0) && !(p->section == 3 && k == 0 && p->value[k] >= 0.0)) {
        return line_err(r, c, dl, "field %d: expected a dimension > 0, got %g", k + 1,
                        p->value[k]);
      }
    }
  }
  GDR_CALL(beam_n1(r, c, c->ndata == 2 ? &c->data[1] : NULL, p));
  return beam_suboptions(r, c, p);
}

/* The sub-option cards after the section c, in any order, each at most once:
 * *BEAM SECTION OFFSET x1, x2 of the section's origin in its axes n1, n2 from the nodes (into
 * p->off; 0, 0 without it; Abaqus' keyword), and after a *BEAM GENERAL SECTION *CENTROID x1, x2
 * of the centroid from the origin (into p->value[5], [6]) and *TRANSVERSE SHEAR STIFFNESS K23,
 * K13 [N] (the shear stiffness with the shear force along n2 and along n1; G A without it) into
 * p->k2, p->k1 as factors of G A; Abaqus' slenderness compensation factor, a third value, is
 * accepted: the element's stiffness is the exact Timoshenko beam's, which needs none. */
static int beam_suboptions(rd *r, const gdr_deck_card *c, gdr_discrete_prop *p)
{
  if (p->section == 4) {
    p->value[5] = p->value[6] = 0.0;
  }
  p->k1 = p->k2 = 1.0;
  p->off[0] = p->off[1] = 0.0;
  int seen[3] = {0, 0, 0};
  for (const gdr_deck_card *n = c + 1;
       n < r->deck->cards + r->deck->ncards && is_beam_suboption(n->keyword); n++) {
    const int kind = n->keyword[0] == 'T' ? 1 : n->keyword[0] == 'B' ? 2 : 0;
    const int shear = kind == 1;
    if (seen[kind]++) {
      return card_err(r, n, "a second *%s for this *%s", n->keyword, c->keyword);
    }
    if (n->ndata != 1) {
      return card_err(r, n, "expected one data line (%s), got %d",
                      shear ? "K23, K13 [N]" : "x1, x2 [m]", n->ndata);
    }
    const gdr_deck_line *dl = &n->data[0];
    GDR_CALL(gdr_fields_check(r->deck, n, dl, 2, shear ? 3 : 2));
    double v[2];
    for (int k = 0; k < 2; k++) {
      GDR_CALL(gdr_deck_field_double(r->deck, n, dl, k, &v[k]));
    }
    if (kind == 2) {
      p->off[0] = v[0];
      p->off[1] = v[1];
    } else if (!shear) {
      p->value[5] = v[0];
      p->value[6] = v[1];
    } else if (!(v[0] > 0.0 && v[1] > 0.0)) {
      return line_err(r, n, dl, "K23 and K13 must be > 0 (got %g, %g)", v[0], v[1]);
    } else {
      p->k2 = v[0] / (p->G * p->value[0]);
      p->k1 = v[1] / (p->G * p->value[0]);
    }
  }
  return 0;
}

/* *BEAM GENERAL SECTION's data: A, I11, I12, I22, J (Gamma0, Gammaw of open sections accepted
 * and not used: a B31 has no warping DOF); optionally n1; E, G (the thermal expansion accepted,
 * girder has no thermal loads). Blank lines are no data lines, so Abaqus' empty n1 line leaves
 * two lines: the second is then E, G. */
static int beam_general_values(rd *r, const gdr_deck_card *c, gdr_discrete_prop *p)
{
  gdr_param_value v[RD_MAXVALS];
  GDR_CALL(rd_params_values(r, c, v));
  p->section = 4;
  p->material = -1;
  p->rho = rd_value(c, v, "DENSITY")->real;
  if (c->ndata < 2 || c->ndata > 3) {
    return card_err(r, c, "expected 2 or 3 data lines (A, I11, I12, I22, J; optionally n1; E, "
                    "G), got %d", c->ndata);
  }
  const gdr_deck_line *dl = &c->data[0];
  GDR_CALL(gdr_fields_check(r->deck, c, dl, 5, 7));
  for (int k = 0; k < 7; k++) {
    p->value[k] = 0.0;
    if (k < 5) {
      GDR_CALL(gdr_deck_field_double(r->deck, c, dl, k, &p->value[k]));
    }
  }
  const double *q = p->value;
  if (!(q[0] > 0.0 && q[1] > 0.0 && q[3] > 0.0 && q[4] > 0.0)) {
    return line_err(r, c, dl, "A, I11, I22 and J must be > 0 (got %g, %g, %g, %g)", q[0], q[1],
                    q[3], q[4]);
  }
  if (!(q[1] * q[3] > q[2] * q[2])) {
    return line_err(r, c, dl, "I11 I22 must exceed I12^2 (got I11 %g, I12 %g, I22 %g)", q[1],
                    q[2], q[3]);
  }
  dl = &c->data[c->ndata - 1];
  GDR_CALL(gdr_fields_check(r->deck, c, dl, 2, 3));
  GDR_CALL(gdr_deck_field_double(r->deck, c, dl, 0, &p->E));
  GDR_CALL(gdr_deck_field_double(r->deck, c, dl, 1, &p->G));
  if (!(p->E > 0.0 && p->G > 0.0)) {
    return line_err(r, c, dl, "E and G must be > 0 (got %g, %g)%s", p->E, p->G,
                    c->ndata == 2 ? "; with two data lines the second is E, G (n1 goes between "
                                    "them)"
                                  : "");
  }
  GDR_CALL(beam_n1(r, c, c->ndata == 3 ? &c->data[1] : NULL, p));
  return beam_suboptions(r, c, p);
}

/* Every *SPRING, *MASS and *ROTARY INERTIA on its set of discrete elements (all of the type the
 * keyword is for, all of one type); every discrete element needs exactly one. */
static int apply_dprops(rd *r)
{
  gdr_model *m = r->m;
  static const char *kname[5] = {"SPRING1, SPRING2 or SPRINGA", "MASS", "ROTARYI", "B31", "B31"};
  for (int k = 0; k < r->ndp; k++) {
    const gdr_deck_card *c = &r->deck->cards[r->dp[k].card];
    int kind = r->dp[k].kind;
    char name[GDR_NAME_LEN];
    GDR_CALL(make_name(r, c, c->file, c->line, "an element set name after ELSET=",
                       gdr_deck_param_get(c, "ELSET", NULL), name));
    int s = dset_get(r, name, 0);
    if (s < 0 || m->dsets[s].n == 0) {
      return card_err(r, c, "no %s elements in a set '%s' (the ELSET= of their *ELEMENT card)",
                      kname[kind], name);
    }
    const gdr_set *set = &m->dsets[s];
    int t = m->discrete[set->item[0]].type;
    for (int j = 0; j < set->n; j++) {
      const gdr_discrete *d = &m->discrete[set->item[j]];
      int want = kind == 0 ? d->type <= GDR_DISC_SPRINGA : d->type == GDR_DISC_MASS + kind - 1;
      want = kind >= 3 ? d->type == GDR_DISC_B31 : want;
      if (!want || d->type != t) {
        return card_err(r, c, "*%s is for %s elements, all of one type: element %d of set '%s' "
                        "is a %s", c->keyword, kname[kind], d->id, name,
                        gdr_discrete_type_name(d->type));
      }
    }
    GDR_CALL(grow((void **)&m->dprops, &r->dprop_cap, m->ndprops + 1, sizeof *m->dprops));
    gdr_discrete_prop *p = &m->dprops[m->ndprops];
    memset(p, 0, sizeof *p); /* every field defined whatever the kind (oriented, E, ...) */
    p->dset = s;
    p->kind = kind;
    p->src_file = c->file;
    p->src_line = c->line;
    GDR_CALL(kind == 4   ? beam_general_values(r, c, p)
             : kind == 3 ? beam_values(r, c, p)
                         : dprop_values(r, c, t, p));
    GDR_CALL(kind <= 2 ? orientation_of(r, c, t, p) : 0);
    for (int j = 0; j < set->n; j++) {
      gdr_discrete *d = &m->discrete[set->item[j]];
      if (d->prop >= 0) {
        return card_err(r, c, "element %d already has its property (from line %d)", d->id,
                        m->dprops[d->prop].src_line);
      }
      d->prop = m->ndprops;
    }
    m->ndprops++;
  }
  for (int i = 0; i < m->ndiscrete; i++) {
    const gdr_discrete *d = &m->discrete[i];
    if (d->prop < 0) {
      return gdr_deck_error(r->deck, d->src_file, d->src_line, "ELEMENT",
                            "element %d has no property (expected a *%s on the ELSET of its "
                            "*ELEMENT card)", d->id,
                            d->type <= GDR_DISC_SPRINGA ? "SPRING"
                            : d->type == GDR_DISC_MASS  ? "MASS"
                            : d->type == GDR_DISC_B31   ? "BEAM SECTION or *BEAM GENERAL SECTION"
                                                        : "ROTARY INERTIA");
    }
  }
  return 0;
}

static int check_frequency_density(rd *r)
{
  gdr_model *m = r->m;
  for (int i = 0; i < m->nsteps; i++) {
    const gdr_step *s = &m->steps[i];
    if (s->kind != GDR_STEP_FREQUENCY) {
      continue;
    }
    for (int k = 0; k < m->nsections; k++) {
      const gdr_material *mt = &m->materials[m->sections[k].material];
      if (!mt->has_density) {
        return gdr_deck_error(r->deck, s->src_file, s->src_line, "STEP",
                              "frequency step '%s' needs *DENSITY for material '%s'", s->name,
                              mt->name);
      }
    }
  }
  return 0;
}

static void shape_warn(rd *r, int kind, const gdr_element *e, const char *fmt, double v)
{
  r->nshape[kind]++;
  if (r->nshape[kind] > RD_WARN_LIST_MAX) {
    return;
  }
  char buf[300], msg[200];
  snprintf(msg, sizeof msg, fmt, v);
  gdr_warn("element %d (%s): %s", e->id, where(r, e->src_file, e->src_line, buf, sizeof buf), msg);
}

/* Distortion warnings shared by quads and triangles: interior angles and edge aspect. */
static void shape_limits(rd *r, const gdr_element *e, double amin, double amax, double lmin,
                         double lmax)
{
  if (amin < RD_ANGLE_MIN_DEG) {
    shape_warn(r, RD_ANGLE, e, "distorted: interior angle %.1f degrees (limit 15)", amin);
  } else if (amax > RD_ANGLE_MAX_DEG) {
    shape_warn(r, RD_ANGLE, e, "distorted: interior angle %.1f degrees (limit 165)", amax);
  }
  if (lmax / lmin > RD_ASPECT_MAX) {
    shape_warn(r, RD_ASPECT, e, "elongated: aspect ratio %.3g (limit 20)", lmax / lmin);
  }
}

/* The element's nn corner coordinates x and edge lengths (edge k from corner k to k + 1), their
 * extremes; coincident corners are an error at the element's line. */
static int elem_edges(rd *r, const gdr_element *e, int nn, const double *x[4], double edge[4],
                      double *lmin, double *lmax)
{
  const gdr_model *m = r->m;
  for (int k = 0; k < nn; k++) {
    x[k] = m->nodes[e->node[k]].x;
  }
  *lmax = 0.0;
  *lmin = HUGE_VAL;
  for (int k = 0; k < nn; k++) {
    double t[3];
    gdr_sub3(x[(k + 1) % nn], x[k], t);
    edge[k] = sqrt(gdr_dot3(t, t));
    *lmax = fmax(*lmax, edge[k]);
    *lmin = fmin(*lmin, edge[k]);
  }
  for (int k = 0; k < nn; k++) {
    if (edge[k] <= RD_DEGENERATE_REL * *lmax || *lmax == 0.0) {
      return gdr_deck_error(r->deck, e->src_file, e->src_line, "ELEMENT",
                            "element %d: nodes %d and %d coincide (degenerate element)", e->id,
                            m->nodes[e->node[k]].id, m->nodes[e->node[(k + 1) % nn]].id);
    }
  }
  return 0;
}

/* Geometry of one triangle: coincident nodes and zero area are errors; extreme angles and
 * aspect are warnings (a triangle is flat and convex). */
static int check_triangle(rd *r, const gdr_element *e)
{
  const double *x[4];
  double edge[4], lmax, lmin;
  GDR_CALL(elem_edges(r, e, 3, x, edge, &lmin, &lmax));
  double d1[3], d2[3], nv[3];
  gdr_sub3(x[1], x[0], d1);
  gdr_sub3(x[2], x[0], d2);
  gdr_cross3(d1, d2, nv);
  if (sqrt(gdr_dot3(nv, nv)) <= RD_DEGENERATE_REL * lmax * lmax) {
    return gdr_deck_error(r->deck, e->src_file, e->src_line, "ELEMENT",
                          "element %d has zero area (its three nodes are on one line)", e->id);
  }
  double amin = 180.0, amax = 0.0;
  for (int k = 0; k < 3; k++) {
    double e1[3], e2[3];
    gdr_sub3(x[(k + 1) % 3], x[k], e1);
    gdr_sub3(x[(k + 2) % 3], x[k], e2);
    double c = gdr_dot3(e1, e2) / (edge[k] * edge[(k + 2) % 3]);
    double ang = acos(fmax(-1.0, fmin(1.0, c))) * 180.0 / GDR_PI;
    amin = fmin(amin, ang);
    amax = fmax(amax, ang);
  }
  shape_limits(r, e, amin, amax, lmin, lmax);
  return 0;
}

/* An S8R's midside nodes: each must lie near the middle of its edge, its projection on the
 * corners' chord within the middle half (beyond a quarter the isoparametric map folds at the
 * corner) and off the chord by less than the chord (a curved edge, not a fold). */
static int check_midside(rd *r, const gdr_element *e)
{
  const gdr_model *m = r->m;
  for (int k = 0; k < 4; k++) {
    const double *a = m->nodes[e->node[k]].x, *b = m->nodes[e->node[(k + 1) % 4]].x;
    const double *c = m->nodes[e->node[4 + k]].x;
    double ab[3], ac[3];
    gdr_sub3(b, a, ab);
    gdr_sub3(c, a, ac);
    double l2 = gdr_dot3(ab, ab), t = gdr_dot3(ac, ab) / l2;
    double off[3] = {ac[0] - t * ab[0], ac[1] - t * ab[1], ac[2] - t * ab[2]};
    double h = sqrt(gdr_dot3(off, off) / l2);
    if (!(t > 0.25 && t < 0.75) || !(h < 1.0)) {
      return gdr_deck_error(r->deck, e->src_file, e->src_line, "ELEMENT",
                            "element %d: midside node %d is not near the middle of the edge from "
                            "node %d to node %d (at %.3g of its length, %.3g of it off the line; "
                            "expected 0.25 ... 0.75 along it: nodes 5-8 are the midside nodes of "
                            "edges 1-2, 2-3, 3-4, 4-1)",
                            e->id, m->nodes[e->node[4 + k]].id, m->nodes[e->node[k]].id,
                            m->nodes[e->node[(k + 1) % 4]].id, t, h);
    }
  }
  /* the map's Jacobian at the nodes and the centre, against the corners' normal: a midside node
   * pushed far across the element folds it there, which the Gauss points alone may not see */
  double d1[3], d2[3], n[3];
  gdr_sub3(m->nodes[e->node[2]].x, m->nodes[e->node[0]].x, d1);
  gdr_sub3(m->nodes[e->node[3]].x, m->nodes[e->node[1]].x, d2);
  gdr_cross3(d1, d2, n);
  for (int p = 0; p < 9; p++) {
    double xi = p % 3 - 1.0, eta = p / 3 - 1.0, N[8], dN[8][2], t1[3] = {0}, t2[3] = {0}, c[3];
    gdr_serendipity8(xi, eta, N, dN);
    for (int i = 0; i < 8; i++) {
      for (int d = 0; d < 3; d++) {
        t1[d] += dN[i][0] * m->nodes[e->node[i]].x[d];
        t2[d] += dN[i][1] * m->nodes[e->node[i]].x[d];
      }
    }
    gdr_cross3(t1, t2, c);
    if (gdr_dot3(c, n) <= RD_DEGENERATE_REL * gdr_norm3(t1) * gdr_norm3(t2) * gdr_norm3(n)) {
      return gdr_deck_error(r->deck, e->src_file, e->src_line, "ELEMENT",
                            "element %d: its midside nodes fold it (the isoparametric map turns "
                            "over at natural coordinates (%g, %g)); move them towards the "
                            "middles of their edges",
                            e->id, xi, eta);
    }
  }
  return 0;
}

/* Geometry of one quad: zero area, coincident nodes and concave corners are errors (the
 * element has no valid isoparametric map); warping, extreme angles and aspect are warnings.
 * An S8R: its corners' quad, and its midside nodes; a curved S8R is not warped. */
static int check_element(rd *r, const gdr_element *e)
{
  if (e->type == GDR_ELEM_S3) {
    return check_triangle(r, e);
  }
  if (e->type == GDR_ELEM_S8R) {
    GDR_CALL(check_midside(r, e));
  }
  const gdr_model *m = r->m;
  const double *x[4];
  double edge[4], lmax, lmin;
  GDR_CALL(elem_edges(r, e, 4, x, edge, &lmin, &lmax));
  double d1[3], d2[3], nv[3];
  gdr_sub3(x[2], x[0], d1);
  gdr_sub3(x[3], x[1], d2);
  gdr_cross3(d1, d2, nv);
  double twice_area = sqrt(gdr_dot3(nv, nv));
  if (twice_area <= RD_DEGENERATE_REL * lmax * lmax) {
    return gdr_deck_error(r->deck, e->src_file, e->src_line, "ELEMENT",
                          "element %d has zero area (degenerate or crossed element)", e->id);
  }
  double n[3] = {nv[0] / twice_area, nv[1] / twice_area, nv[2] / twice_area};
  double area = 0.5 * twice_area;
  double amin = 180.0, amax = 0.0;
  for (int k = 0; k < 4; k++) {
    double e1[3], e2[3], cr[3];
    gdr_sub3(x[(k + 1) % 4], x[k], e1);
    gdr_sub3(x[(k + 3) % 4], x[k], e2);
    gdr_cross3(e1, e2, cr);
    double s = gdr_dot3(cr, n) / (edge[k] * edge[(k + 3) % 4]);
    double c = gdr_dot3(e1, e2) / (edge[k] * edge[(k + 3) % 4]);
    double ang = atan2(s, c) * 180.0 / GDR_PI;
    if (s <= RD_DEGENERATE_REL) {
      double reflex = ang < 0.0 ? ang + 360.0 : ang;
      return gdr_deck_error(r->deck, e->src_file, e->src_line, "ELEMENT",
                            "element %d is concave or degenerate at node %d (interior angle "
                            "%.1f degrees; expected a convex quad numbered around its normal)",
                            e->id, m->nodes[e->node[k]].id, reflex);
    }
    amin = fmin(amin, ang);
    amax = fmax(amax, ang);
  }
  double c0[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k < 4; k++) {
    for (int j = 0; j < 3; j++) {
      c0[j] += 0.25 * x[k][j];
    }
  }
  double hmax = 0.0;
  for (int k = 0; k < 4; k++) {
    double t[3];
    gdr_sub3(x[k], c0, t);
    hmax = fmax(hmax, fabs(gdr_dot3(t, n)));
  }
  double warp = hmax / sqrt(area);
  if (warp > RD_WARP_MAX && e->type != GDR_ELEM_S8R) {
    shape_warn(r, RD_WARP, e, "warped: warping ratio %.3g (limit 0.05)", warp);
  }
  shape_limits(r, e, amin, amax, lmin, lmax);
  return 0;
}

/* S8R beside a linear shell: an edge of the one does not conform to an edge of the other
 * (its midside node has no partner), so a node shared between the kinds is an error at the
 * linear element's line. */
static int check_s8r_mix(rd *r)
{
  const gdr_model *m = r->m;
  int n8 = 0;
  for (int e = 0; e < m->nelems; e++) {
    n8 += m->elems[e].type == GDR_ELEM_S8R;
  }
  if (n8 == 0 || n8 == m->nelems) {
    return 0;
  }
  int *by8 = malloc(sizeof(int) * ((size_t)m->nnodes + 1));
  GDR_CHECK(by8, GDR_ERR_NOMEM, "out of memory checking the S8R elements");
  for (int i = 0; i < m->nnodes; i++) {
    by8[i] = -1;
  }
  for (int e = 0; e < m->nelems; e++) {
    for (int k = 0; k < 8 && m->elems[e].type == GDR_ELEM_S8R; k++) {
      by8[m->elems[e].node[k]] = e;
    }
  }
  int rc = 0;
  for (int e = 0; e < m->nelems && rc == 0; e++) {
    const gdr_element *el = &m->elems[e];
    for (int k = 0; k < gdr_elem_nnodes(el->type) && el->type != GDR_ELEM_S8R && rc == 0; k++) {
      int q = by8[el->node[k]];
      if (q >= 0) {
        rc = gdr_deck_error(r->deck, el->src_file, el->src_line, "ELEMENT",
                            "element %d (%s) shares node %d with the S8R element %d (line %d): "
                            "a linear and a quadratic shell do not conform along an edge; mesh "
                            "the shell with one kind",
                            el->id, gdr_elem_type_name(el->type), m->nodes[el->node[k]].id,
                            m->elems[q].id, m->elems[q].src_line);
      }
    }
  }
  free(by8);
  return rc;
}

static int check_geometry(rd *r)
{
  for (int i = 0; i < r->m->nelems; i++) {
    GDR_CALL(check_element(r, &r->m->elems[i]));
  }
  GDR_CALL(check_s8r_mix(r));
  static const char *const what[RD_NSHAPE] = {"warped", "distorted", "elongated"};
  for (int k = 0; k < RD_NSHAPE; k++) {
    if (r->nshape[k] > RD_WARN_LIST_MAX) {
      gdr_warn("%d more %s elements not listed", r->nshape[k] - RD_WARN_LIST_MAX, what[k]);
    }
  }
  return 0;
}

/* A boundary condition or a concentrated load on a node that no element uses acts on nothing:
 * an error at the deck line that gave it, in every step it holds. */
static int check_condition_nodes(rd *r)
{
  gdr_model *m = r->m;
  unsigned char *used = calloc((size_t)m->nnodes + 1, 1);
  GDR_CHECK(used, GDR_ERR_NOMEM, "out of memory checking the boundary conditions");
  for (int e = 0; e < m->nelems; e++) {
    for (int k = 0; k < gdr_elem_nnodes(m->elems[e].type); k++) {
      used[m->elems[e].node[k]] = 1;
    }
  }
  for (int e = 0; e < m->ndiscrete; e++) {
    for (int k = 0; k < 2 && m->discrete[e].node[k] >= 0; k++) {
      used[m->discrete[e].node[k]] = 1;
    }
  }
  int rc = 0;
  for (int s = 0; s < m->nsteps && rc == 0 && m->nelems + m->ndiscrete > 0; s++) {
    const gdr_step *st = &m->steps[s];
    for (int b = 0; b < st->nbc && rc == 0; b++) {
      const gdr_bc *c = &st->bc[b];
      if (!used[c->node]) {
        rc = gdr_deck_error(r->deck, c->src_file, c->src_line, "BOUNDARY",
                            "node %d belongs to no element: its DOF %d cannot be prescribed",
                            m->nodes[c->node].id, c->dof + 1);
      }
    }
    for (int l = 0; l < st->ncload && rc == 0; l++) {
      const gdr_cload *c = &st->cload[l];
      if (!used[c->node]) {
        rc = gdr_deck_error(r->deck, c->src_file, c->src_line, "CLOAD",
                            "node %d belongs to no element: a load there would act on nothing",
                            m->nodes[c->node].id);
      }
    }
  }
  free(used);
  return rc;
}

static void finish_sets(rd *r)
{
  for (int i = 0; i < r->m->nnsets; i++) {
    set_normalize(&r->m->nsets[i], &r->nsi[i]);
  }
  for (int i = 0; i < r->m->nelsets; i++) {
    set_normalize(&r->m->elsets[i], &r->esi[i]);
  }
}

/* ---------------------------------------------------------------- dispatch */

static int is_material_keyword(const char *k)
{
  static const char *const list[] = {"ELASTIC",      "DENSITY",       "EXPANSION", "DAMPING",
                                     "CONDUCTIVITY", "SPECIFIC HEAT", NULL};
  for (int i = 0; list[i]; i++) {
    if (strcmp(k, list[i]) == 0) {
      return 1;
    }
  }
  return 0;
}

static int is_model_data(const char *k)
{
  static const char *const list[] = {"NODE",           "ELEMENT",
                                     "MATERIAL",       "SHELL SECTION",
                                     "SHELL CONTROLS", "NONSTRUCTURAL MASS",
                                     "SPRING",         "MASS",
                                     "ROTARY INERTIA", "BEAM SECTION",
                                     "BEAM GENERAL SECTION", "CENTROID",
                                     "TRANSVERSE SHEAR STIFFNESS", "ORIENTATION",
                                     NULL};
  for (int i = 0; list[i]; i++) {
    if (strcmp(k, list[i]) == 0) {
      return 1;
    }
  }
  return is_material_keyword(k);
}

static int is_output_request(const char *k)
{
  static const char *const list[] = {"NODE FILE",   "EL FILE",        "NODE PRINT", "EL PRINT",
                                     "NODE OUTPUT", "ELEMENT OUTPUT", NULL};
  for (int i = 0; list[i]; i++) {
    if (strcmp(k, list[i]) == 0) {
      return 1;
    }
  }
  return 0;
}

static int read_card(rd *r, int ci)
{
  const gdr_deck_card *c = &r->deck->cards[ci];
  const char *k = c->keyword;
  if (is_ext(r, k)) {
    return rd_extension(r, c, ci);
  }
  if (!is_material_keyword(k)) {
    r->cur_mat = -1;
  }
  if (is_model_data(k) && (r->step >= 0 || r->m->nsteps > 0)) {
    return card_err(r, c, "expected model data (*%s) before the first *STEP", k);
  }
  if (strcmp(k, "HEADING") == 0) {
    return rd_heading(r, c);
  }
  if (strcmp(k, "NODE") == 0) {
    return rd_node(r, c);
  }
  if (strcmp(k, "ELEMENT") == 0) {
    return rd_element(r, c);
  }
  if (strcmp(k, "NSET") == 0) {
    return rd_set(r, c, 0);
  }
  if (strcmp(k, "ELSET") == 0) {
    return rd_set(r, c, 1);
  }
  if (strcmp(k, "MATERIAL") == 0) {
    return rd_material(r, c);
  }
  if (strcmp(k, "ELASTIC") == 0) {
    return rd_elastic(r, c);
  }
  if (strcmp(k, "DENSITY") == 0) {
    return rd_density(r, c);
  }
  if (is_material_keyword(k)) {
    return rd_material_ignored(r, c);
  }
  if (strcmp(k, "SHELL SECTION") == 0) {
    return rd_shell_section(r, c);
  }
  if (is_beam_suboption(k)) {
    return rd_beam_suboption(r, c, ci);
  }
  if (strcmp(k, "ORIENTATION") == 0) {
    return rd_orientation(r, c, ci);
  }
  if (strcmp(k, "SHELL CONTROLS") == 0) {
    return rd_shell_controls(r, c);
  }
  if (strcmp(k, "NONSTRUCTURAL MASS") == 0) {
    return rd_nonstructural(r, c, ci);
  }
  if (strcmp(k, "SPRING") == 0 || strcmp(k, "MASS") == 0 || strcmp(k, "ROTARY INERTIA") == 0 ||
      strcmp(k, "BEAM SECTION") == 0 || strcmp(k, "BEAM GENERAL SECTION") == 0) {
    return rd_discrete_prop(r, c, ci,
                            k[0] == 'S'                        ? 0
                            : k[0] == 'M'                      ? 1
                            : k[0] == 'R'                      ? 2
                            : strcmp(k, "BEAM SECTION") == 0 ? 3
                                                               : 4);
  }
  if (strcmp(k, "BOUNDARY") == 0) {
    return rd_boundary(r, c);
  }
  if (strcmp(k, "CLOAD") == 0) {
    return rd_cload(r, c);
  }
  if (strcmp(k, "DLOAD") == 0) {
    return rd_dload(r, c);
  }
  if (strcmp(k, "STEP") == 0) {
    return rd_step(r, c);
  }
  if (strcmp(k, "STATIC") == 0) {
    return rd_static(r, c, ci);
  }
  if (strcmp(k, "FREQUENCY") == 0) {
    return rd_frequency(r, c, ci);
  }
  if (strcmp(k, "END STEP") == 0) {
    return rd_end_step(r, c);
  }
  if (is_output_request(k)) {
    return rd_output_request(r, c);
  }
  if (strcmp(k, "OUTPUT") == 0) {
    return rd_output_section(r, c);
  }
  return card_err(r, c, "unknown or unsupported keyword");
}

static void rd_free(rd *r)
{
  free(r->nsi);
  free(r->esi);
  free(r->sec);
  free(r->mat);
  free(r->bc);
  free(r->cl);
  free(r->dl);
  free(r->rq);
  free(r->nsm);
  free(r->dp);
  gdr_id_map_free(&r->dmap);
}

static int copy_files(rd *r)
{
  gdr_model *m = r->m;
  if (r->deck->nfiles == 0) {
    return 0;
  }
  m->files = calloc((size_t)r->deck->nfiles, sizeof *m->files);
  if (!m->files) {
    return GDR_ERR_NOMEM;
  }
  for (int i = 0; i < r->deck->nfiles; i++) {
    size_t n = strlen(r->deck->files[i]);
    m->files[i] = malloc(n + 1);
    if (!m->files[i]) {
      return GDR_ERR_NOMEM;
    }
    memcpy(m->files[i], r->deck->files[i], n + 1);
    m->nfiles = i + 1;
  }
  return 0;
}

int gdr_reader_from_deck(const gdr_deck *deck, const char *const *ext_keywords, gdr_model **out)
{
  return gdr_reader_from_deck_hook(deck, ext_keywords, NULL, NULL, out);
}

int gdr_reader_from_deck_hook(const gdr_deck *deck, const char *const *ext_keywords,
                              gdr_reader_hook hook, void *ctx, gdr_model **out)
{
  GDR_CHECK(deck && out, GDR_ERR_ARG, "gdr_reader_from_deck: deck and out are required");
  *out = NULL;
  rd r;
  memset(&r, 0, sizeof r);
  r.deck = deck;
  r.ext = ext_keywords;
  r.hook = hook;
  r.hook_ctx = ctx;
  r.cur_mat = -1;
  r.step = -1;
  r.step_proc = -1;
  int rc = gdr_model_create(&r.m);
  if (rc < 0) {
    return rc;
  }
  GDR_CALL_GOTO(rc, fail, copy_files(&r));
  for (int ci = 0; ci < deck->ncards; ci++) {
    GDR_CALL_GOTO(rc, fail, read_card(&r, ci));
  }
  if (r.step >= 0) {
    const gdr_step *s = &r.m->steps[r.step];
    rc = gdr_deck_error(deck, s->src_file, s->src_line, "STEP",
                        "step '%s' is not closed (expected *END STEP before the end of the deck)",
                        s->name);
    goto fail;
  }
  if (r.m->nsteps == 0) {
    GDR_CALL_GOTO(rc, fail, snapshot_model_bc(&r));
  }
  GDR_CALL_GOTO(rc, fail, assign_sections(&r));
  GDR_CALL_GOTO(rc, fail, apply_nsm(&r));
  GDR_CALL_GOTO(rc, fail, apply_dprops(&r));
  GDR_CALL_GOTO(rc, fail, check_frequency_density(&r));
  GDR_CALL_GOTO(rc, fail, check_geometry(&r));
  GDR_CALL_GOTO(rc, fail, gdr_model_mark_s3_edges(r.m));
  GDR_CALL_GOTO(rc, fail, check_condition_nodes(&r));
  finish_sets(&r);
  rd_free(&r);
  *out = r.m;
  return 0;
fail:
  if (rc == GDR_ERR_NOMEM) {
    gdr_error_push(rc, __func__, __FILE__, __LINE__, "out of memory while reading %s",
                   deck->nfiles > 0 ? deck->files[0] : "the deck");
  }
  rd_free(&r);
  gdr_model_destroy(&r.m);
  return rc;
}

int gdr_reader_read(const char *path, const char *const *ext_keywords, gdr_model **out)
{
  GDR_CHECK(path && out, GDR_ERR_ARG, "gdr_reader_read: path and out are required");
  *out = NULL;
  gdr_deck *deck = NULL;
  GDR_CALL(gdr_deck_read(path, &deck));
  int rc = gdr_reader_from_deck(deck, ext_keywords, out);
  gdr_deck_destroy(&deck);
  return rc;
}

/* test_reader.c — the model reader: nodes, elements, sets (GENERATE, set of sets), materials,
 * sections, controls, BC/load propagation across steps (OP=NEW, symmetry words, GRAV), extension
 * keywords, shape warnings, and every deck error path with its file:line and keyword. */
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "girder/box_girder.h"
#include "girder/deck.h"
#include "girder/error.h"
#include "girder/model.h"
#include "girder/reader.h"
#include "../testutil.h"

/* A 2 x 2 plate of S4R elements, 24 lines; line numbers below refer to this text. */
static const char *const base_lines[] = {
    "*HEADING",                                    /* 1 */
    "Reader test plate, span 2.385 m",             /* 2 */
    "*NODE, NSET=NALL",                            /* 3 */
    "1, 0.0, 0.0, 0.0",                            /* 4 */
    "2, 1.25, 0.0, 0.0",                           /* 5 */
    "3, 2.385, 0.0, 0.0",                          /* 6 */
    "4, 0.0, 0.9, 0.0",                            /* 7 */
    "5, 1.25, 0.95, 0.0",                          /* 8 */
    "6, 2.385, 0.9, 0.0",                          /* 9 */
    "7, 0.0, 1.8, 0.0",                            /* 10 */
    "8, 1.25, 1.8, 0.0",                           /* 11 */
    "9, 2.385, 1.8",                               /* 12 */
    "*ELEMENT, TYPE=S4R, ELSET=PLATE",             /* 13 */
    "11, 1, 2, 5, 4",                              /* 14 */
    "12, 2, 3, 6, 5",                              /* 15 */
    "13, 4, 5, 8, 7",                              /* 16 */
    "14, 5, 6, 9, 8",                              /* 17 */
    "*MATERIAL, NAME=Steel",                       /* 18 */
    "*ELASTIC",                                    /* 19 */
    "2.1e11, 0.3",                                 /* 20 */
    "*DENSITY",                                    /* 21 */
    "7850.",                                       /* 22 */
    "*SHELL SECTION, ELSET=Plate, MATERIAL=steel", /* 23 */
    "0.0125",                                      /* 24 */
};
#define NBASE ((int)(sizeof base_lines / sizeof base_lines[0]))

static const char *scratch(void)
{
  static const char *dir = NULL;
  if (!dir) {
    dir = tu_scratch_dir("reader");
  }
  return dir;
}

/* Base deck with line `replace` (1-based, 0 = none) replaced by `with` (any number of lines,
 * "" deletes it) and `append` added at the end. Returned string is malloc'd. */
static char *variant(int replace, const char *with, const char *append)
{
  size_t cap = 4096 + (with ? strlen(with) : 0) + (append ? strlen(append) : 0);
  char *s = malloc(cap);
  size_t n = 0;
  for (int i = 0; i < NBASE; i++) {
    if (i + 1 == replace) {
      if (with[0] != '\0') {
        n += (size_t)snprintf(s + n, cap - n, "%s\n", with);
      }
      continue;
    }
    n += (size_t)snprintf(s + n, cap - n, "%s\n", base_lines[i]);
  }
  if (append) {
    snprintf(s + n, cap - n, "%s", append);
  }
  return s;
}

static char *deck_path(const char *name)
{
  size_t len = strlen(scratch()) + strlen(name) + 2;
  char *p = malloc(len);
  snprintf(p, len, "%s/%s", scratch(), name);
  return p;
}

static int read_text(const char *name, const char *text, const char *const *ext, gdr_model **m)
{
  char *p = deck_path(name);
  ck_assert_int_eq(tu_write_file(p, text), 0);
  int rc = gdr_reader_read(p, ext, m);
  free(p);
  return rc;
}

static gdr_model *read_ok(const char *name, const char *text, const char *const *ext)
{
  gdr_model *m = NULL;
  gdr_error_clear();
  int rc = read_text(name, text, ext, &m);
  ck_assert_msg(rc == 0, "reading %s failed: %s", name, gdr_error_last());
  ck_assert_ptr_nonnull(m);
  return m;
}

/* The deck must fail with GDR_ERR_PARSE and a message "name:line: *KEYWORD: ...phrase...". */
static void expect_fail(const char *name, char *text, int line, const char *keyword,
                        const char *phrase)
{
  gdr_model *m = NULL;
  gdr_error_clear();
  int rc = read_text(name, text, NULL, &m);
  free(text);
  ck_assert_msg(rc == GDR_ERR_PARSE, "%s: expected a parse error, got %d", name, rc);
  ck_assert_ptr_null(m);
  const char *msg = gdr_error_last();
  char loc[128];
  snprintf(loc, sizeof loc, "%s:%d: ", name, line);
  ck_assert_msg(strstr(msg, loc), "%s: '%s' not in '%s'", name, loc, msg);
  char kw[128];
  snprintf(kw, sizeof kw, "*%s: ", keyword);
  ck_assert_msg(strstr(msg, kw), "%s: '%s' not in '%s'", name, kw, msg);
  ck_assert_msg(strstr(msg, phrase), "%s: '%s' not in '%s'", name, phrase, msg);
  gdr_error_clear();
}

static int node(const gdr_model *m, int id)
{
  int i = gdr_model_node_index(m, id);
  ck_assert_int_ge(i, 0);
  return i;
}

static int has_bc(const gdr_step *s, const gdr_model *m, int id, int dof, double value)
{
  int ni = gdr_model_node_index(m, id);
  for (int i = 0; i < s->nbc; i++) {
    if (s->bc[i].node == ni && s->bc[i].dof == dof) {
      return fabs(s->bc[i].value - value) <= 1e-12 * (1.0 + fabs(value));
    }
  }
  return 0;
}

static const gdr_cload *find_cload(const gdr_step *s, const gdr_model *m, int id, int dof)
{
  int ni = gdr_model_node_index(m, id);
  for (int i = 0; i < s->ncload; i++) {
    if (s->cload[i].node == ni && s->cload[i].dof == dof) {
      return &s->cload[i];
    }
  }
  return NULL;
}

/* ---------------------------------------------------------------- model data */

START_TEST(test_basic_model)
{
  char *text = variant(0, NULL, NULL);
  gdr_model *m = read_ok("plate.inp", text, NULL);
  free(text);
  ck_assert_str_eq(m->heading, "Reader test plate, span 2.385 m");
  ck_assert_int_eq(m->nnodes, 9);
  ck_assert_int_eq(m->nelems, 4);
  ck_assert_int_eq(m->nfiles, 1);
  ck_assert_ptr_nonnull(strstr(m->files[0], "plate.inp"));
  int n5 = node(m, 5);
  ck_assert_double_eq_tol(m->nodes[n5].x[0], 1.25, 1e-15);
  ck_assert_double_eq_tol(m->nodes[n5].x[1], 0.95, 1e-15);
  ck_assert_double_eq(m->nodes[node(m, 9)].x[2], 0.0); /* z omitted */
  ck_assert_int_eq(gdr_model_node_index(m, 10), -1);
  ck_assert_int_eq(gdr_model_node_index(m, -3), -1);

  int e = gdr_model_elem_index(m, 14);
  ck_assert_int_eq(e, 3);
  ck_assert_int_eq(gdr_model_elem_index(m, 1), -1);
  const gdr_element *el = &m->elems[e];
  ck_assert_int_eq(el->type, GDR_ELEM_S4R);
  ck_assert_int_eq(m->nodes[el->node[0]].id, 5);
  ck_assert_int_eq(m->nodes[el->node[3]].id, 8);
  char buf[256];
  ck_assert_ptr_nonnull(strstr(gdr_model_elem_where(m, e, buf, sizeof buf), "plate.inp:17"));

  ck_assert_int_eq(m->nmaterials, 1);
  ck_assert_str_eq(m->materials[0].name, "STEEL");
  ck_assert_double_eq_tol(m->materials[0].E, 2.1e11, 1.0);
  ck_assert_double_eq_tol(m->materials[0].nu, 0.3, 1e-15);
  ck_assert_double_eq_tol(m->materials[0].rho, 7850.0, 1e-12);
  ck_assert_int_eq(m->nsections, 1);
  const gdr_material *mt = gdr_model_elem_material(m, 2);
  ck_assert_ptr_nonnull(mt);
  ck_assert_str_eq(mt->name, "STEEL");
  ck_assert_double_eq_tol(gdr_model_elem_thickness(m, 2), 0.0125, 1e-15);
  ck_assert_ptr_null(gdr_model_elem_material(m, 99));
  ck_assert_double_eq(gdr_model_elem_thickness(m, -1), 0.0);

  int s = gdr_model_find_nset(m, "nall");
  ck_assert_int_ge(s, 0);
  ck_assert_int_eq(m->nsets[s].n, 9);
  s = gdr_model_find_elset(m, "Plate");
  ck_assert_int_ge(s, 0);
  ck_assert_int_eq(m->elsets[s].n, 4);
  ck_assert_int_eq(gdr_model_find_elset(m, "NALL"), -1);

  gdr_controls d = gdr_controls_default();
  ck_assert_double_eq(m->controls.drill, d.drill);
  ck_assert_double_eq(m->controls.drill, 1.0); /* documented default (README, shell.h) */
  ck_assert_double_eq(m->controls.hourglass, 1.0);
  ck_assert_int_eq(m->nsteps, 0);
  gdr_model_destroy(&m);
  ck_assert_ptr_null(m);
  gdr_model_destroy(&m);
}
END_TEST

START_TEST(test_sets_generate)
{
  char *text = variant(0, NULL,
                       "*NSET, NSET=Row\n"
                       "1, 2, 3\n"
                       "*NSET, NSET=odd, GENERATE\n"
                       "1, 9, 2\n"
                       "*NSET, NSET=Combo\n"
                       "row, 8,\n"
                       "ODD, 2, combo\n"
                       "*NSET, NSET=Combo\n"
                       "4\n"
                       "*ELSET, ELSET=Corners, GENERATE\n"
                       "11, 14, 3\n"
                       "*ELSET, ELSET=Both\n"
                       "CORNERS, 12\n"
                       "*NSET, NSET=CornerNodes, ELSET=Corners\n"
                       "*NSET, NSET=SPARSE, GENERATE\n"
                       "8, 20\n");
  gdr_warn_set_quiet(1);
  gdr_model *m = read_ok("sets.inp", text, NULL);
  free(text);
  const gdr_set *s = &m->nsets[gdr_model_find_nset(m, "COMBO")];
  int want[] = {1, 2, 3, 4, 5, 7, 8, 9};
  ck_assert_int_eq(s->n, 8);
  for (int i = 0; i < s->n; i++) {
    ck_assert_int_eq(m->nodes[s->item[i]].id, want[i]);
    if (i > 0) {
      ck_assert_int_lt(s->item[i - 1], s->item[i]);
    }
  }
  s = &m->elsets[gdr_model_find_elset(m, "corners")];
  ck_assert_int_eq(s->n, 2);
  ck_assert_int_eq(m->elems[s->item[0]].id, 11);
  ck_assert_int_eq(m->elems[s->item[1]].id, 14);
  s = &m->elsets[gdr_model_find_elset(m, "BOTH")];
  ck_assert_int_eq(s->n, 3);
  s = &m->nsets[gdr_model_find_nset(m, "CORNERNODES")];
  ck_assert_int_eq(s->n, 7); /* elements 11 and 14 touch nodes 1, 2, 4, 5, 6, 8, 9 */
  gdr_model_destroy(&m);
}
END_TEST

START_TEST(test_case_crlf_include)
{
  /* the mesh in a sub-folder, included relatively, keywords in mixed case, CRLF endings */
  char *sub = deck_path("mesh");
  mkdir(sub, 0755);
  char *mesh = deck_path("mesh/plate_mesh.inp");
  char *text = variant(0, NULL, NULL);
  /* turn the mesh into CRLF and lower case keywords */
  size_t n = strlen(text);
  char *crlf = malloc(2 * n + 1);
  size_t k = 0;
  for (size_t i = 0; i < n; i++) {
    if (text[i] == '\n') {
      crlf[k++] = '\r';
    }
    crlf[k++] = text[i];
  }
  crlf[k] = '\0';
  char *p = strstr(crlf, "*ELEMENT, TYPE=S4R");
  memcpy(p, "*element, type=s4r", 18);
  p = strstr(crlf, "*SHELL SECTION");
  memcpy(p, "*sHELL sECTION", 14);
  ck_assert_int_eq(tu_write_file(mesh, crlf), 0);
  free(crlf);
  free(text);
  gdr_model *m = read_ok("incl.inp",
                         "** main deck\r\n*Include, Input=mesh/plate_mesh.inp\r\n"
                         "*Boundary\r\nnall, 3\r\n*step\r\n*static\r\n*cload\r\n5, 3, -1.5e3\r\n"
                         "*end step\r\n",
                         NULL);
  ck_assert_int_eq(m->nfiles, 2);
  ck_assert_int_eq(m->nelems, 4);
  ck_assert_int_eq(m->elems[0].src_file, 1);
  ck_assert_int_eq(m->nsteps, 1);
  ck_assert_int_eq(m->steps[0].nbc, 9);
  ck_assert_int_eq(m->nbc, 9);
  gdr_model_destroy(&m);

  /* an error inside the included file names that file */
  char *bad = variant(17, "14, 5, 6, 99, 8", NULL);
  ck_assert_int_eq(tu_write_file(mesh, bad), 0);
  free(bad);
  gdr_error_clear();
  ck_assert_int_eq(read_text("incl2.inp", "*INCLUDE, INPUT=mesh/plate_mesh.inp\n", NULL, &m),
                   GDR_ERR_PARSE);
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "plate_mesh.inp:17: *ELEMENT:"));
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "node 99"));
  gdr_error_clear();
  free(mesh);
  free(sub);
}
END_TEST

START_TEST(test_controls)
{
  /* an *ELEMENT card without data lines is fine */
  char *text = variant(0, NULL,
                       "*SHELL CONTROLS, drill=2.385e-3, HOURGLASS=0.75\n"
                       "*ELEMENT, TYPE=S4, ELSET=NONE_YET\n");
  gdr_model *m = read_ok("controls.inp", text, NULL);
  free(text);
  ck_assert_double_eq_tol(m->controls.drill, 2.385e-3, 1e-18);
  ck_assert_double_eq_tol(m->controls.hourglass, 0.75, 1e-15);
  ck_assert_int_eq(m->nelems, 4);
  ck_assert_int_eq(m->elsets[gdr_model_find_elset(m, "NONE_YET")].n, 0);
  gdr_model_destroy(&m);
}
END_TEST

/* *SHELL SECTION OFFSET= (SPOS 0.5, SNEG -0.5, a number, none 0) and *NONSTRUCTURAL MASS:
 * per area as given, TOTAL MASS shared by volume (t A) or by structural mass (rho t A), cards
 * adding up. Element 1 is 1 x 1 m, t = 0.2, rho = 2500; element 2 is 2 x 1 m, t = 0.1,
 * rho = 7850; element 3 (1 x 1, OFFSET=1.25) carries none. */
START_TEST(test_offset_nonstructural)
{
  const char *text = "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 1, 1, 0\n4, 0, 1, 0\n5, 3, 0, 0\n"
                     "6, 3, 1, 0\n7, 0, 2, 0\n8, 1, 2, 0\n"
                     "*ELEMENT, TYPE=S4, ELSET=A\n1, 1, 2, 3, 4\n"
                     "*ELEMENT, TYPE=S4R, ELSET=B\n2, 2, 5, 6, 3\n"
                     "*ELEMENT, TYPE=S4, ELSET=C\n3, 4, 3, 8, 7\n"
                     "*ELSET, ELSET=AB\nA, B\n"
                     "*MATERIAL, NAME=CONC\n*ELASTIC\n3e10, 0.2\n*DENSITY\n2500\n"
                     "*MATERIAL, NAME=STEEL\n*ELASTIC\n2e11, 0.3\n*DENSITY\n7850\n"
                     "*SHELL SECTION, ELSET=A, MATERIAL=CONC, OFFSET=sneg\n0.2\n"
                     "*SHELL SECTION, ELSET=B, MATERIAL=STEEL, OFFSET=SPOS\n0.1\n"
                     "*SHELL SECTION, ELSET=C, MATERIAL=STEEL, OFFSET=1.25\n0.1\n"
                     "*NONSTRUCTURAL MASS, ELSET=AB, UNITS=MASS PER AREA\n10\n"
                     "*NONSTRUCTURAL MASS, ELSET=AB, UNITS=TOTAL MASS, "
                     "DISTRIBUTION=VOLUME PROPORTIONAL\n400\n"
                     "*NONSTRUCTURAL MASS, ELSET=B, UNITS=total mass\n300\n";
  gdr_model *m = read_ok("nsm.inp", text, NULL);
  ck_assert_ptr_nonnull(m->elem_nsm);
  int e1 = gdr_model_elem_index(m, 1), e2 = gdr_model_elem_index(m, 2);
  int e3 = gdr_model_elem_index(m, 3);
  ck_assert_double_eq(m->sections[m->elems[e1].section].offset, -0.5);
  ck_assert_double_eq(m->sections[m->elems[e2].section].offset, 0.5);
  ck_assert_double_eq(m->sections[m->elems[e3].section].offset, 1.25);
  ck_assert_double_eq(gdr_model_elem_area(m, e2), 2.0);
  /* 400 kg by volume: volumes 0.2 and 0.2, 200 kg each: 200 / 1 and 200 / 2 per area */
  double n1 = 10.0 + 200.0, n2 = 10.0 + 100.0 + 300.0 / 2.0;
  ck_assert_double_eq_tol(gdr_model_elem_nsm(m, e1), n1, 1e-12);
  ck_assert_double_eq_tol(gdr_model_elem_nsm(m, e2), n2, 1e-12);
  ck_assert_double_eq(gdr_model_elem_nsm(m, e3), 0.0);
  gdr_model_destroy(&m);
  m = read_ok("no-nsm.inp", "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 1, 1, 0\n4, 0, 1, 0\n"
                            "*ELEMENT, TYPE=S4, ELSET=A\n1, 1, 2, 3, 4\n"
                            "*MATERIAL, NAME=S\n*ELASTIC\n2e11, 0.3\n"
                            "*SHELL SECTION, ELSET=A, MATERIAL=S\n0.01\n", NULL);
  ck_assert_ptr_null(m->elem_nsm);
  ck_assert_double_eq(m->sections[0].offset, 0.0);
  gdr_model_destroy(&m);
}
END_TEST

/* ---------------------------------------------------------------- steps and conditions */

START_TEST(test_propagation)
{
  char *text = variant(0, NULL,
                       "*NSET, NSET=LEFT\n"
                       "1, 4, 7\n"
                       "*BOUNDARY\n"
                       "LEFT, ENCASTRE\n"
                       "*STEP, NAME=Dead load, INC=100\n"
                       "*STATIC, SOLVER=SPOOLES\n"
                       "*CLOAD\n"
                       "9, 3, -2385.5\n"
                       "*DLOAD\n"
                       "PLATE, GRAV, 9.81, 0, 0, -2\n"
                       "*NODE FILE\n"
                       "U\n"
                       "*EL PRINT, ELSET=PLATE\n"
                       "S\n"
                       "*END STEP\n"
                       "*STEP\n"
                       "*STATIC\n"
                       "*BOUNDARY\n"
                       "3, 2, 3, 0.0125\n"
                       "4, 1, 1, 0.0031\n"
                       "*CLOAD\n"
                       "9, 3, -100.25\n"
                       "6, 1, 7.5\n"
                       "*DLOAD\n"
                       "13, P, 4.75e3\n"
                       "*END STEP\n"
                       "*STEP, NAME=Fresh\n"
                       "*STATIC\n"
                       "*CLOAD, OP=NEW\n"
                       "5, 3, 1.5\n"
                       "*BOUNDARY, OP=NEW\n"
                       "7, PINNED\n"
                       "*END STEP\n"
                       "*STEP\n"
                       "*FREQUENCY, MASS=LUMPED, STORAGE=YES\n"
                       "12, 0.5, 80.\n"
                       "*DLOAD, OP=NEW\n"
                       "*END STEP\n"
                       "*STEP\n"
                       "*FREQUENCY\n"
                       "7\n"
                       "*END STEP\n");
  gdr_warn_set_quiet(1);
  int w0 = gdr_warn_count();
  gdr_model *m = read_ok("steps.inp", text, NULL);
  free(text);
  ck_assert_int_ge(gdr_warn_count() - w0, 3); /* INC=, SOLVER=, STORAGE= */
  ck_assert_int_eq(m->nbc, 18);
  ck_assert_int_eq(m->nsteps, 5);

  const gdr_step *s = &m->steps[0];
  ck_assert_str_eq(s->name, "Dead load");
  ck_assert_int_eq(s->kind, GDR_STEP_STATIC);
  ck_assert_int_eq(s->ext_card, -1);
  ck_assert_int_eq(s->nbc, 18);
  ck_assert(has_bc(s, m, 4, 5, 0.0));
  ck_assert_int_eq(s->ncload, 1);
  ck_assert_double_eq_tol(find_cload(s, m, 9, 2)->value, -2385.5, 1e-12);
  ck_assert_int_eq(s->ndload, 4);
  for (int i = 0; i < s->ndload; i++) {
    ck_assert_int_eq(s->dload[i].kind, GDR_DLOAD_GRAV);
    ck_assert_double_eq_tol(s->dload[i].value, 9.81, 1e-15);
    ck_assert_double_eq_tol(s->dload[i].dir[2], -1.0, 1e-15);
    ck_assert_double_eq_tol(s->dload[i].dir[0], 0.0, 1e-15);
  }

  s = &m->steps[1];
  ck_assert_str_eq(s->name, "Step-2");
  ck_assert_int_eq(s->nbc, 20); /* 18 + node 3 dofs 2, 3; node 4 dof 1 replaced */
  ck_assert(has_bc(s, m, 3, 1, 0.0125));
  ck_assert(has_bc(s, m, 3, 2, 0.0125));
  ck_assert(has_bc(s, m, 4, 0, 0.0031)); /* the later value wins */
  ck_assert(has_bc(s, m, 4, 1, 0.0));
  ck_assert_int_eq(s->ncload, 2);
  ck_assert_double_eq_tol(find_cload(s, m, 9, 2)->value, -100.25, 1e-12);
  ck_assert_double_eq_tol(find_cload(s, m, 6, 0)->value, 7.5, 1e-12);
  ck_assert_int_eq(s->ndload, 5);
  int np = 0;
  for (int i = 0; i < s->ndload; i++) {
    if (s->dload[i].kind == GDR_DLOAD_P) {
      np++;
      ck_assert_int_eq(m->elems[s->dload[i].element].id, 13);
      ck_assert_double_eq_tol(s->dload[i].value, 4750.0, 1e-9);
    }
  }
  ck_assert_int_eq(np, 1);

  s = &m->steps[2];
  ck_assert_str_eq(s->name, "Fresh");
  ck_assert_int_eq(s->ncload, 1);
  ck_assert_double_eq_tol(find_cload(s, m, 5, 2)->value, 1.5, 1e-15);
  ck_assert_int_eq(s->nbc, 3);
  ck_assert(has_bc(s, m, 7, 0, 0.0) && has_bc(s, m, 7, 1, 0.0) && has_bc(s, m, 7, 2, 0.0));
  ck_assert_int_eq(s->ndload, 5); /* loads of other kinds are kept */

  s = &m->steps[3];
  ck_assert_int_eq(s->kind, GDR_STEP_FREQUENCY);
  ck_assert_int_eq(s->nmodes, 12);
  ck_assert_double_eq_tol(s->fmin_hz, 0.5, 1e-15);
  ck_assert_double_eq_tol(s->fmax_hz, 80.0, 1e-15);
  ck_assert_int_eq(s->lumped_mass, 1);
  ck_assert_int_eq(s->nbc, 3);
  ck_assert_int_eq(s->ncload, 1);
  ck_assert_int_eq(s->ndload, 0);

  s = &m->steps[4];
  ck_assert_int_eq(s->nmodes, 7);
  ck_assert_double_eq(s->fmin_hz, 0.0);
  ck_assert_double_eq(s->fmax_hz, 0.0);
  ck_assert_int_eq(s->lumped_mass, 0);
  gdr_model_destroy(&m);
}
END_TEST

/* SOLVER= of *FREQUENCY: girder's three eigen solvers, LANCZOS by default, CalculiX's linear
 * solvers read as LANCZOS with one warning each; the procedure card's line is kept for the
 * messages of later checks. */
START_TEST(test_frequency_solver)
{
  static const struct {
    const char *param;
    int solver;
    int warns;
  } c[] = {{"", GDR_FREQ_LANCZOS, 0},
           {", SOLVER=LANCZOS", GDR_FREQ_LANCZOS, 0},
           {", SOLVER=arpack", GDR_FREQ_ARPACK, 0},
           {", SOLVER=SLEPC", GDR_FREQ_SLEPC, 0},
           {", SOLVER=SPOOLES", GDR_FREQ_LANCZOS, 1},
           {", SOLVER=PARDISO", GDR_FREQ_LANCZOS, 1}};
  gdr_warn_set_quiet(1);
  for (size_t i = 0; i < sizeof c / sizeof c[0]; i++) {
    char step[200];
    snprintf(step, sizeof step, "*STEP\n*FREQUENCY%s\n4\n*END STEP\n", c[i].param);
    char *text = variant(0, NULL, step);
    int w0 = gdr_warn_count();
    gdr_model *m = read_ok("solver.inp", text, NULL);
    ck_assert_int_eq(gdr_warn_count() - w0, c[i].warns);
    ck_assert_int_eq(m->steps[0].solver, c[i].solver);
    ck_assert_int_eq(m->steps[0].proc_line, NBASE + 2);
    gdr_model_destroy(&m);
    free(text);
  }
  gdr_warn_set_quiet(0);
}
END_TEST

START_TEST(test_symmetry_words)
{
  char *text = variant(0, NULL,
                       "*BOUNDARY\n"
                       "1, XSYMM\n"
                       "2, ysymm\n"
                       "3, ZSymm\n"
                       "5, 1, 6\n"
                       "6, 4\n"
                       "*STEP\n*STATIC\n*END STEP\n");
  gdr_model *m = read_ok("symm.inp", text, NULL);
  free(text);
  const gdr_step *s = &m->steps[0];
  ck_assert_int_eq(s->nbc, 3 + 3 + 3 + 6 + 1);
  int x[] = {0, 4, 5}, y[] = {1, 3, 5}, z[] = {2, 3, 4};
  for (int i = 0; i < 3; i++) {
    ck_assert(has_bc(s, m, 1, x[i], 0.0));
    ck_assert(has_bc(s, m, 2, y[i], 0.0));
    ck_assert(has_bc(s, m, 3, z[i], 0.0));
  }
  ck_assert(!has_bc(s, m, 1, 1, 0.0));
  ck_assert(has_bc(s, m, 6, 3, 0.0));
  ck_assert(!has_bc(s, m, 6, 4, 0.0));
  gdr_model_destroy(&m);
}
END_TEST

START_TEST(test_grav_normalised)
{
  char *text =
      variant(0, NULL, "*STEP\n*STATIC\n*DLOAD\nPLATE, GRAV, 9.81, 0.6, -0.8, 2.4\n*END STEP\n");
  gdr_model *m = read_ok("grav.inp", text, NULL);
  free(text);
  const gdr_dload *d = &m->steps[0].dload[0];
  double len = sqrt(0.36 + 0.64 + 5.76);
  ck_assert_double_eq_tol(d->dir[0], 0.6 / len, 1e-15);
  ck_assert_double_eq_tol(d->dir[1], -0.8 / len, 1e-15);
  ck_assert_double_eq_tol(d->dir[2], 2.4 / len, 1e-15);
  ck_assert_double_eq_tol(d->value, 9.81, 1e-15);
  gdr_model_destroy(&m);
}
END_TEST

START_TEST(test_extension_keywords)
{
  static const char *const ext[] = {"box  girder", "*vbi", "TRAFFIC", NULL};
  char *text = variant(0, NULL,
                       "*BOX GIRDER, SPAN=40.0\n"
                       "2.385, 1.5\n"
                       "*STEP, NAME=Modes\n*FREQUENCY\n10\n*END STEP\n"
                       "*STEP, NAME=Crossing\n"
                       "*VBI, SPEED=80\n"
                       "0.001, 2.0\n"
                       "*TRAFFIC\n"
                       "1, 2\n"
                       "*END STEP\n");
  gdr_model *m = read_ok("ext.inp", text, ext);
  ck_assert_int_eq(m->nsteps, 2);
  ck_assert_int_eq(m->steps[0].kind, GDR_STEP_FREQUENCY);
  ck_assert_int_eq(m->steps[1].kind, GDR_STEP_EXTENSION);
  ck_assert_int_ge(m->steps[1].ext_card, 0);
  gdr_model_destroy(&m);

  /* ext_card indexes the deck the caller holds */
  char *p = deck_path("ext.inp");
  gdr_deck *d = NULL;
  ck_assert_int_eq(gdr_deck_read(p, &d), 0);
  ck_assert_int_eq(gdr_reader_from_deck(d, ext, &m), 0);
  const gdr_deck_card *c = &d->cards[m->steps[1].ext_card];
  ck_assert_str_eq(c->keyword, "VBI");
  ck_assert_str_eq(gdr_deck_param_get(c, "SPEED", NULL), "80");
  gdr_model_destroy(&m);
  gdr_deck_destroy(&d);
  free(p);

  /* without the list the keyword is unknown */
  expect_fail("ext.inp", text, 25, "BOX GIRDER", "unknown");

  /* a step may not mix a standard procedure and an extension one */
  text = variant(0, NULL, "*STEP\n*STATIC\n*VBI\n*END STEP\n");
  gdr_error_clear();
  ck_assert_int_eq(read_text("mix.inp", text, ext, &m), GDR_ERR_PARSE);
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "mix.inp:27: *VBI:"));
  ck_assert_ptr_nonnull(
      strstr(gdr_error_last(), "cannot stand in step 'Step-1', whose procedure is *STATIC"));
  gdr_error_clear();
  free(text);
}
END_TEST

START_TEST(test_shape_warnings)
{
  gdr_warn_set_quiet(1);
  /* node 5 lifted out of plane: elements around it are warped */
  char *text = variant(8, "5, 1.25, 0.95, 0.3", NULL);
  int w0 = gdr_warn_count();
  gdr_model *m = read_ok("warp.inp", text, NULL);
  free(text);
  ck_assert_int_eq(gdr_warn_count() - w0, 4);
  gdr_model_destroy(&m);

  /* a flat parallelogram with 11.8 degree corners */
  w0 = gdr_warn_count();
  m = read_ok("angle.inp",
              "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 3.385, 0.5, 0\n4, 2.385, 0.5, 0\n"
              "*ELEMENT, TYPE=S4R, ELSET=E\n1, 1, 2, 3, 4\n"
              "*MATERIAL, NAME=C\n*ELASTIC\n3.45e10, 0.2\n*SHELL SECTION, ELSET=E, MATERIAL=C\n"
              "0.25\n",
              NULL);
  ck_assert_int_eq(gdr_warn_count() - w0, 1);
  gdr_model_destroy(&m);

  /* a long thin strip */
  w0 = gdr_warn_count();
  m = read_ok("aspect.inp",
              "*NODE\n1, 0, 0, 0\n2, 2.385, 0, 0\n3, 2.385, 0.1, 0\n4, 0, 0.1, 0\n"
              "*ELEMENT, TYPE=S4, ELSET=E\n1, 1, 2, 3, 4\n"
              "*MATERIAL, NAME=C\n*ELASTIC\n3.45e10, 0.2\n*SHELL SECTION, ELSET=E, MATERIAL=C\n"
              "0.25\n",
              NULL);
  ck_assert_int_eq(gdr_warn_count() - w0, 1);
  ck_assert_int_eq(m->elems[0].type, GDR_ELEM_S4);
  gdr_model_destroy(&m);

  /* Abaqus' nodal normals (fields 5-7): read as numbers, ignored with one warning per card */
  w0 = gdr_warn_count();
  m = read_ok("normals.inp",
              "*NODE\n1, 0, 0, 0, 0, 0, 1\n2, 1, 0, 0, 0, 0, 1\n3, 1, 1, 0\n4, 0, 1, 0, 0\n"
              "*ELEMENT, TYPE=S4, ELSET=E\n1, 1, 2, 3, 4\n"
              "*MATERIAL, NAME=C\n*ELASTIC\n3.45e10, 0.2\n*SHELL SECTION, ELSET=E, MATERIAL=C\n"
              "0.25\n",
              NULL);
  ck_assert_int_eq(gdr_warn_count() - w0, 1);
  ck_assert_double_eq(m->nodes[1].x[0], 1.0);
  ck_assert_double_eq(m->nodes[1].x[2], 0.0);
  gdr_model_destroy(&m);

  /* triangles: a 10 degree sliver warns once, a right triangle not at all */
  w0 = gdr_warn_count();
  m = read_ok("sliver.inp",
              "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 0.5, 0.0437, 0\n4, 0, 1, 0\n"
              "*ELEMENT, TYPE=S3, ELSET=E\n1, 1, 2, 3\n2, 1, 2, 4\n"
              "*MATERIAL, NAME=C\n*ELASTIC\n3.45e10, 0.2\n*SHELL SECTION, ELSET=E, MATERIAL=C\n"
              "0.25\n",
              NULL);
  ck_assert_int_eq(gdr_warn_count() - w0, 1);
  gdr_model_destroy(&m);
}
END_TEST

/* S3 and S4R in one deck: each element keeps its type and nodes (an S3's fourth is -1),
 * *NSET, ELSET= takes a triangle's three nodes, and the edge 5-2 that triangle 3 shares with
 * the quad is marked straight (its third edge: bit 2), the others not. */
/* S8R: eight nodes, corners then midsides; a flat one's area is its corners' quad. */
START_TEST(test_s8r)
{
  gdr_model *m = read_ok("s8r-ok.inp",
                         "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 2, 0, 0\n4, 0, 1, 0\n"
                         "6, 2, 1, 0\n7, 0, 2, 0\n8, 1, 2, 0\n9, 2, 2, 0\n"
                         "*ELEMENT, TYPE=S8R, ELSET=E\n1, 1, 3, 9, 7, 2, 6, 8, 4\n"
                         "*NSET, NSET=EN, ELSET=E\n"
                         "*MATERIAL, NAME=C\n*ELASTIC\n3.45e10, 0.2\n"
                         "*SHELL SECTION, ELSET=E, MATERIAL=C\n0.25\n",
                         NULL);
  ck_assert_int_eq(m->nelems, 1);
  ck_assert_int_eq(m->elems[0].type, GDR_ELEM_S8R);
  ck_assert_int_eq(gdr_elem_nnodes(m->elems[0].type), 8);
  ck_assert_int_eq(gdr_elem_ncorners(m->elems[0].type), 4);
  ck_assert_int_eq(m->nodes[m->elems[0].node[4]].id, 2);
  ck_assert_int_eq(m->nodes[m->elems[0].node[7]].id, 4);
  int en = gdr_model_find_nset(m, "EN");
  ck_assert_int_ge(en, 0);
  ck_assert_int_eq(m->nsets[en].n, 8);
  ck_assert_double_eq_tol(gdr_model_elem_area(m, 0), 4.0, 1e-14);
  gdr_model_destroy(&m);
}
END_TEST

START_TEST(test_triangles_mixed)
{
  gdr_model *m = read_ok("mixed.inp",
                         "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 2, 0, 0\n4, 0, 1, 0\n5, 1, 1, 0\n"
                         "6, 2, 1, 0\n*ELEMENT, TYPE=S4R, ELSET=E\n1, 1, 2, 5, 4\n"
                         "*ELEMENT, TYPE=S3, ELSET=T\n2, 2, 3, 6\n3, 2, 6, 5\n"
                         "*ELSET, ELSET=E\nT\n*NSET, NSET=TN, ELSET=T\n"
                         "*MATERIAL, NAME=C\n*ELASTIC\n3.45e10, 0.2\n"
                         "*SHELL SECTION, ELSET=E, MATERIAL=C\n0.25\n",
                         NULL);
  ck_assert_int_eq(m->nelems, 3);
  ck_assert_int_eq(m->elems[0].type, GDR_ELEM_S4R);
  ck_assert_int_eq(m->elems[1].type, GDR_ELEM_S3);
  ck_assert_int_eq(gdr_elem_nnodes(m->elems[1].type), 3);
  ck_assert_int_eq(m->elems[2].node[3], -1);
  ck_assert_int_eq(m->nodes[m->elems[2].node[1]].id, 6);
  int tn = gdr_model_find_nset(m, "TN");
  ck_assert_int_ge(tn, 0);
  ck_assert_int_eq(m->nsets[tn].n, 4); /* nodes 2, 3, 5, 6 */
  ck_assert_double_eq_tol(gdr_model_elem_area(m, 2), 0.5, 1e-15);
  ck_assert_int_eq(m->elems[0].straight, 0);
  ck_assert_int_eq(m->elems[1].straight, 0);
  ck_assert_int_eq(m->elems[2].straight, 4);
  gdr_model_destroy(&m);
}
END_TEST

/* Output requests: keys, sets and FREQUENCY= read into the step; a step without a card of a
 * kind takes the previous step's (CalculiX's propagation), one with its own replaces them. */
START_TEST(test_output_requests)
{
  static const char *const ext[] = {"VBI", NULL};
  char *text = variant(0, NULL,
                       "*NSET, NSET=TOP\n7, 8, 9\n"
                       "*STEP\n*STATIC\n*NODE PRINT, NSET=TOP\nU, RF\n*EL FILE\nS\nSF\n"
                       "*NODE FILE, FREQUENCY=0\nU\n*END STEP\n"
                       "*STEP\n*STATIC\n*NODE PRINT\nRF\n*END STEP\n"
                       "*STEP\n*FREQUENCY\n3\n*OUTPUT, FIELD, VARIABLE=PRESELECT\n*END STEP\n"
                       "*STEP\n*VBI\n*END STEP\n");
  gdr_model *m = read_ok("req.inp", text, ext);
  free(text);
  const gdr_step *s = m->steps;
  ck_assert_int_eq(s[0].nreq, 3);
  ck_assert_int_eq(s[0].own_req, 3);
  ck_assert_int_eq(s[0].req[0].dest, GDR_OUT_PRINT);
  ck_assert_int_eq(s[0].req[0].elements, 0);
  ck_assert_uint_eq(s[0].req[0].keys, 1u << GDR_OUT_U | 1u << GDR_OUT_RF);
  ck_assert_int_eq(s[0].req[0].set, gdr_model_find_nset(m, "TOP"));
  ck_assert_int_eq(s[0].req[0].src_line, 29);
  ck_assert_uint_eq(s[0].req[1].keys, 1u << GDR_OUT_S | 1u << GDR_OUT_SF);
  ck_assert_int_eq(s[0].req[1].set, -1);
  ck_assert_int_eq(s[0].req[2].frequency, 0);
  /* step 2: its own node print; the element and node FILE requests of step 1 */
  ck_assert_int_eq(s[1].own_req, 1);
  ck_assert_int_eq(s[1].nreq, 3);
  ck_assert_uint_eq(s[1].req[0].keys, 1u << GDR_OUT_RF);
  ck_assert_int_eq(s[1].req[0].set, -1);
  ck_assert_int_eq(s[1].req[1].dest, GDR_OUT_FILE);
  /* step 3: *OUTPUT, FIELD, VARIABLE=PRESELECT replaces both FILE requests (U alone at the
   * nodes: a frequency step has no reactions) and keeps step 2's node print */
  ck_assert_int_eq(s[2].own_req, 2);
  ck_assert_int_eq(s[2].nreq, 3);
  ck_assert_uint_eq(s[2].req[0].keys, 1u << GDR_OUT_U);
  ck_assert_uint_eq(s[2].req[1].keys, 1u << GDR_OUT_S | 1u << GDR_OUT_SF | 1u << GDR_OUT_E);
  ck_assert_int_eq(s[2].req[2].dest, GDR_OUT_PRINT);
  /* the *VBI step carries them on to any step after it */
  ck_assert_int_eq(s[3].own_req, 0);
  ck_assert_int_eq(s[3].nreq, 3);
  gdr_model_destroy(&m);

  /* errors, each at its line */
  const char *base = "*STEP\n*STATIC\n";
  static const struct {
    const char *cards;
    int line;
    const char *kw, *msg;
  } bad[] = {
      {"*EL PRINT\nS, ENER\n*END STEP\n", 28, "EL PRINT",
       "output key 'ENER' is not available: girder writes S (stresses"},
      {"*NODE FILE\nS\n*END STEP\n", 28, "NODE FILE", "output key 'S' is not available"},
      {"*NODE PRINT, NSET=NOPE\nU\n*END STEP\n", 27, "NODE PRINT", "node set 'NOPE' is not defined"},
      {"*EL FILE, ELSET=NALL\nS\n*END STEP\n", 27, "EL FILE", "element set 'NALL' is not defined"},
      {"*NODE PRINT\n*END STEP\n", 27, "NODE PRINT", "expected output keys (U, RF) on the data line"},
      {"*NODE PRINT, FREQUENCY=-1\nU\n*END STEP\n", 27, "NODE PRINT", "FREQUENCY"},
      {"*NODE PRINT, TOTALS=YES\nU\n*END STEP\n", 27, "NODE PRINT", "TOTALS"},
  };
  for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
    char buf[512];
    snprintf(buf, sizeof buf, "%s%s", base, bad[k].cards);
    expect_fail("reqbad.inp", variant(0, NULL, buf), bad[k].line, bad[k].kw, bad[k].msg);
  }
  expect_fail("reqout.inp", variant(0, NULL, "*NODE FILE\nU\n"), 25, "NODE FILE",
              "expected *NODE FILE inside *STEP");
  expect_fail("reqfreq.inp", variant(0, NULL, "*STEP\n*FREQUENCY\n2\n*NODE PRINT\nRF\n*END STEP\n"),
              28, "NODE PRINT", "a frequency step has no reactions");
  /* in a step another module runs */
  text = variant(0, NULL, "*STEP\n*VBI\n*EL PRINT\nS\n*END STEP\n");
  gdr_error_clear();
  ck_assert_int_eq(read_text("reqvbi.inp", text, ext, &m), GDR_ERR_PARSE);
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "reqvbi.inp:27: *EL PRINT: output requests"));
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "*VBI writes its own files"));
  gdr_error_clear();
  free(text);
}
END_TEST

/* ---------------------------------------------------------------- extension hooks */

/* A toy generator for "*PANEL, SIZE=a[, SECTION=YES]": one a x a S4 element (id 201, nodes
 * 101..104) in element set GEN, node set GEN_EDGE (101, 104); with SECTION=YES it also adds
 * material GENMAT and a section it assigns itself. */
static int panel_hook(const gdr_deck *deck, int card, gdr_model *m, void *ctx)
{
  int *calls = ctx;
  (*calls)++;
  const gdr_deck_card *c = &deck->cards[card];
  double a = 0.0;
  if (gdr_parse_double(gdr_deck_param_get(c, "SIZE", NULL), &a) != 0 || a <= 0.0) {
    return gdr_error_push(GDR_ERR_ARG, __func__, __FILE__, __LINE__, "SIZE: expected a length > 0");
  }
  int with_section = gdr_deck_param_get(c, "SECTION", NULL) != NULL;
  m->nodes = realloc(m->nodes, sizeof *m->nodes * (size_t)(m->nnodes + 4));
  double xy[4][2] = {{0, 0}, {a, 0}, {a, a}, {0, a}};
  for (int k = 0; k < 4; k++) {
    gdr_node *n = &m->nodes[m->nnodes + k];
    n->id = 101 + k;
    n->x[0] = 10.0 + xy[k][0];
    n->x[1] = xy[k][1];
    n->x[2] = 0.0;
  }
  m->elems = realloc(m->elems, sizeof *m->elems * (size_t)(m->nelems + 1));
  gdr_element *e = &m->elems[m->nelems];
  e->id = 201;
  e->type = GDR_ELEM_S4;
  for (int k = 0; k < 4; k++) {
    e->node[k] = m->nnodes + k;
  }
  e->section = -1;
  e->src_line = 0;
  e->src_file = 0;
  m->elsets = realloc(m->elsets, sizeof *m->elsets * (size_t)(m->nelsets + 1));
  gdr_set *es = &m->elsets[m->nelsets];
  snprintf(es->name, sizeof es->name, "GEN");
  es->n = 1;
  es->item = malloc(sizeof(int));
  es->item[0] = m->nelems;
  m->nsets = realloc(m->nsets, sizeof *m->nsets * (size_t)(m->nnsets + 1));
  gdr_set *ns = &m->nsets[m->nnsets];
  snprintf(ns->name, sizeof ns->name, "GEN_EDGE");
  ns->n = 2;
  ns->item = malloc(2 * sizeof(int));
  ns->item[0] = m->nnodes + 3; /* unsorted on purpose: the reader sorts */
  ns->item[1] = m->nnodes;
  if (with_section) {
    m->materials = realloc(m->materials, sizeof *m->materials * (size_t)(m->nmaterials + 1));
    gdr_material *mt = &m->materials[m->nmaterials];
    memset(mt, 0, sizeof *mt);
    snprintf(mt->name, sizeof mt->name, "GENMAT");
    mt->E = 3.45e10;
    mt->nu = 0.2;
    mt->rho = 2450.0;
    mt->has_elastic = mt->has_density = 1;
    m->sections = realloc(m->sections, sizeof *m->sections * (size_t)(m->nsections + 1));
    gdr_section *sc = &m->sections[m->nsections];
    sc->elset = m->nelsets;
    sc->material = m->nmaterials;
    sc->thickness = 0.275;
    sc->src_line = 0;
    sc->src_file = 0;
    e->section = m->nsections;
    m->nmaterials++;
    m->nsections++;
  }
  m->nnodes += 4;
  m->nelems++;
  m->nelsets++;
  m->nnsets++;
  return 0;
}

static gdr_model *read_hook(const char *name, const char *text, const char *const *ext, int *calls,
                            int expect)
{
  char *p = deck_path(name);
  ck_assert_int_eq(tu_write_file(p, text), 0);
  gdr_deck *d = NULL;
  ck_assert_int_eq(gdr_deck_read(p, &d), 0);
  free(p);
  gdr_model *m = NULL;
  gdr_error_clear();
  int rc = gdr_reader_from_deck_hook(d, ext, panel_hook, calls, &m);
  ck_assert_msg(rc == expect, "%s: got %d (%s)", name, rc, gdr_error_last());
  gdr_deck_destroy(&d);
  return m;
}

START_TEST(test_hook_generator)
{
  static const char *const ext[] = {"PANEL", NULL};
  int calls = 0;
  /* the generated set is used by a later *BOUNDARY and gets its section from the deck */
  char *text = variant(0, NULL,
                       "*PANEL, SIZE=2.385\n"
                       "*SHELL SECTION, ELSET=GEN, MATERIAL=STEEL\n0.0175\n"
                       "*BOUNDARY\nGEN_EDGE, ENCASTRE\n"
                       "*NODE\n105, 0.5, 0.5, 0.5\n"
                       "*STEP\n*STATIC\n*CLOAD\n103, 3, -4.75e3\n*END STEP\n");
  gdr_model *m = read_hook("hook.inp", text, ext, &calls, 0);
  free(text);
  ck_assert_int_eq(calls, 1);
  ck_assert_int_eq(m->nnodes, 14);
  ck_assert_int_eq(m->nelems, 5);
  ck_assert_int_eq(gdr_model_node_index(m, 103), 11);
  ck_assert_int_eq(gdr_model_node_index(m, 105), 13);
  int e = gdr_model_elem_index(m, 201);
  ck_assert_int_eq(e, 4);
  ck_assert_double_eq_tol(gdr_model_elem_thickness(m, e), 0.0175, 1e-15);
  ck_assert_int_eq(m->elems[e].src_line, 25);
  const gdr_set *ns = &m->nsets[gdr_model_find_nset(m, "GEN_EDGE")];
  ck_assert_int_eq(ns->n, 2);
  ck_assert_int_lt(ns->item[0], ns->item[1]);
  ck_assert_int_eq(m->steps[0].nbc, 12);
  ck_assert_int_eq(m->steps[0].ncload, 1);
  gdr_model_destroy(&m);

  /* a generator that assigns its own section; a second section on its set is an error */
  text = variant(0, NULL, "*PANEL, SIZE=1.5, SECTION=YES\n");
  m = read_hook("hook2.inp", text, ext, &calls, 0);
  free(text);
  ck_assert_int_eq(m->nmaterials, 2);
  ck_assert_str_eq(gdr_model_elem_material(m, 4)->name, "GENMAT");
  ck_assert_double_eq_tol(gdr_model_elem_thickness(m, 4), 0.275, 1e-15);
  gdr_model_destroy(&m);
  text = variant(
      0, NULL, "*PANEL, SIZE=1.5, SECTION=YES\n*SHELL SECTION, ELSET=GEN, MATERIAL=STEEL\n0.01\n");
  m = read_hook("hook3.inp", text, ext, &calls, GDR_ERR_PARSE);
  free(text);
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "hook3.inp:25: *ELEMENT: element 201 is in two"));
  gdr_error_clear();

  /* a generated node id that clashes with a deck node, and a failing generator */
  text = variant(0, NULL, "*PANEL, SIZE=1.5\n*NODE\n102, 0, 0, 0\n");
  m = read_hook("hook4.inp", text, ext, &calls, GDR_ERR_PARSE);
  free(text);
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "hook4.inp:27: *NODE: node 102 is already"));
  text = variant(0, NULL, "*PANEL, SIZE=-1\n");
  m = read_hook("hook5.inp", text, ext, &calls, GDR_ERR_PARSE);
  free(text);
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "hook5.inp:25: *PANEL: SIZE: expected"));
  ck_assert_ptr_null(m);
  gdr_error_clear();
}
END_TEST

/* The real generator behind the hook: *BOX GIRDER sets used by *BOUNDARY further down. */
static int box_hook(const gdr_deck *deck, int card, gdr_model *m, void *ctx)
{
  (void)ctx;
  const gdr_deck_card *c = &deck->cards[card];
  gdr_box_params p = gdr_box_params_default();
  char err[256];
  for (int i = 0; i < c->nparams; i++) {
    if (gdr_box_params_set(&p, c->param[i].name, c->param[i].value, err, sizeof err) != 0) {
      return gdr_error_push(GDR_ERR_ARG, __func__, __FILE__, __LINE__, "%s", err);
    }
  }
  p.src_file = c->file;
  p.src_line = c->line;
  return gdr_box_girder_generate(&p, m);
}

START_TEST(test_hook_box_girder)
{
  static const char *const ext[] = {"BOX GIRDER", NULL};
  char *p = deck_path("box.inp");
  ck_assert_int_eq(tu_write_file(p, "*HEADING\nsmall box\n"
                                    "*BOX GIRDER, SPAN=12.5, NX=10, NAROUND=24\n"
                                    "*BOUNDARY\nSUPPORT_A, 1, 3\nSUPPORT_B, 2, 3\n"
                                    "*STEP\n*FREQUENCY\n6\n*END STEP\n"),
                   0);
  gdr_deck *d = NULL;
  ck_assert_int_eq(gdr_deck_read(p, &d), 0);
  free(p);
  gdr_model *m = NULL;
  gdr_error_clear();
  int rc = gdr_reader_from_deck_hook(d, ext, box_hook, NULL, &m);
  ck_assert_msg(rc == 0, "%s", gdr_error_last());
  ck_assert_int_eq(m->nelems, 10 * 24);
  ck_assert_int_gt(m->nbc, 0);
  ck_assert_int_eq(m->steps[0].nbc, m->nbc);
  for (int e = 0; e < m->nelems; e++) {
    ck_assert_ptr_nonnull(gdr_model_elem_material(m, e));
  }
  gdr_model_destroy(&m);
  gdr_deck_destroy(&d);
}
END_TEST

/* ---------------------------------------------------------------- errors */

START_TEST(test_errors_nodes_elements)
{
  expect_fail("nonnum.inp", variant(8, "5, 1.25x, 0.95, 0.0", NULL), 8, "NODE",
              "field 2: expected a number, got '1.25x'");
  expect_fail("fewfields.inp", variant(8, "5, 1.25", NULL), 8, "NODE", "expected node id, x, y");
  expect_fail("dupnode.inp", variant(8, "4, 1.25, 0.95, 0.0", NULL), 8, "NODE",
              "node 4 is already defined");
  expect_fail("badid.inp", variant(8, "five, 1.25, 0.95", NULL), 8, "NODE", "expected an integer");
  expect_fail("notype.inp", variant(13, "*ELEMENT, ELSET=PLATE", NULL), 13, "ELEMENT",
              "parameter TYPE is required");
  expect_fail("s8r.inp", variant(13, "*ELEMENT, TYPE=S8R, ELSET=PLATE", NULL), 14, "ELEMENT",
              "element 11: expected 8 nodes (id, n1, ..., n8), got 4");
  expect_fail("s8-type.inp", variant(13, "*ELEMENT, TYPE=S9R5, ELSET=PLATE", NULL), 13, "ELEMENT",
              "TYPE: expected S4R, S4, S3, S8R, SPRING1, SPRING2, SPRINGA, MASS, ROTARYI or B31, "
              "got 'S9R5'");
  /* the whole plate as one S8R beside the S4R of the base deck */
  expect_fail("s8-mix.inp", variant(0, NULL, "*ELEMENT, TYPE=S8R, ELSET=PLATE\n15, 1, 3, 9, 7, 2, 6, 8, 4\n"),
              14, "ELEMENT",
              "element 11 (S4R) shares node 1 with the S8R element 15 (line 26): a linear and a "
              "quadratic shell do not conform");
  expect_fail("s8-midside.inp",
              variant(13,
                      "*ELEMENT, TYPE=S8R, ELSET=PLATE\n21, 1, 3, 9, 7, 6, 2, 8, 4\n"
                      "*ELEMENT, TYPE=S4R, ELSET=PLATE",
                      NULL),
              14, "ELEMENT",
              "element 21: midside node 6 is not near the middle of the edge from node 1 to node 3 "
              "(at 1 of its length");
  expect_fail("undefnode.inp", variant(15, "12, 2, 3, 66, 5", NULL), 15, "ELEMENT",
              "node 66 is not defined");
  expect_fail("repeat.inp", variant(15, "12, 2, 3, 6, 3", NULL), 15, "ELEMENT",
              "node 3 appears twice");
  expect_fail("missing.inp", variant(15, "12, 2, 3, 6", NULL), 15, "ELEMENT", "expected 4 nodes");
  expect_fail("s3-four.inp", variant(0, NULL, "*ELEMENT, TYPE=S3, ELSET=EXTRA\n15, 1, 2, 5, 4\n"),
              26, "ELEMENT", "element 15: expected 3 nodes (id, n1, ..., n3), got 4");
  expect_fail("s3-line.inp", variant(0, NULL, "*ELEMENT, TYPE=S3, ELSET=PLATE\n15, 1, 2, 3\n"),
              26, "ELEMENT", "element 15 has zero area (its three nodes are on one line)");
  expect_fail("dupelem.inp", variant(16, "12, 4, 5, 8, 7", NULL), 16, "ELEMENT",
              "element 12 is already defined");
  expect_fail("concave.inp", variant(8, "5, 0.3, 0.3, 0.0", NULL), 14, "ELEMENT",
              "element 11 is concave");
  expect_fail("crossed.inp", variant(14, "11, 1, 2, 4, 5", NULL), 14, "ELEMENT", "element 11");
  expect_fail("coincide.inp", variant(8, "5, 2.385, 0.9, 0.0", NULL), 15, "ELEMENT", "coincide");
  expect_fail("nosection.inp",
              variant(0, NULL, "*ELEMENT, TYPE=S4R, ELSET=EXTRA\n15, 1, 2, 5, 4\n"), 26, "ELEMENT",
              "element 15 has no section");
  expect_fail(
      "twosections.inp",
      variant(0, NULL, "*ELSET, ELSET=WEB\n12\n*SHELL SECTION, ELSET=WEB, MATERIAL=STEEL\n0.02\n"),
      15, "ELEMENT", "element 12 is in two shell sections");
}
END_TEST

START_TEST(test_errors_materials_sections)
{
  expect_fail("nomatname.inp", variant(18, "*MATERIAL", NULL), 18, "MATERIAL",
              "parameter NAME is required");
  expect_fail("dupmat.inp", variant(0, NULL, "*MATERIAL, NAME=STEEL\n*ELASTIC\n2e11, 0.3\n"), 25,
              "MATERIAL", "material 'STEEL' is already defined at");
  expect_fail("ezero.inp", variant(20, "0.0, 0.3", NULL), 20, "ELASTIC",
              "expected Young's modulus E > 0");
  expect_fail("eneg.inp", variant(20, "-2.1e11, 0.3", NULL), 20, "ELASTIC", "E > 0");
  expect_fail("nuhigh.inp", variant(20, "2.1e11, 0.5", NULL), 20, "ELASTIC", "(-1, 0.5)");
  expect_fail("nulow.inp", variant(20, "2.1e11, -1.0", NULL), 20, "ELASTIC", "(-1, 0.5)");
  expect_fail("nunum.inp", variant(20, "2.1e11, abc", NULL), 20, "ELASTIC", "field 2");
  expect_fail("ortho.inp", variant(19, "*ELASTIC, TYPE=ORTHOTROPIC", NULL), 19, "ELASTIC",
              "ISOTROPIC");
  expect_fail("rhoneg.inp", variant(22, "-7850.", NULL), 22, "DENSITY", "density >= 0");
  expect_fail("elastic_alone.inp", variant(0, NULL, "*ELASTIC\n2e11, 0.3\n"), 25, "ELASTIC",
              "directly after *MATERIAL");
  expect_fail("density_alone.inp", variant(0, NULL, "*NSET, NSET=X\n1\n*DENSITY\n2400\n"), 27,
              "DENSITY", "directly after *MATERIAL");
  gdr_warn_set_quiet(1); /* *EXPANSION is read past with a warning */
  expect_fail("noelastic.inp", variant(19, "*EXPANSION", NULL), 23, "SHELL SECTION",
              "material 'STEEL'");
  gdr_warn_set_quiet(0);
  /* without its keyword, the *ELASTIC data line would belong to *MATERIAL */
  expect_fail("strayline.inp", variant(19, "", NULL), 19, "MATERIAL",
              "*MATERIAL takes no data lines, got '2.1e11'");
  expect_fail("thick0.inp", variant(24, "0.0", NULL), 24, "SHELL SECTION", "thickness > 0");
  expect_fail("thickneg.inp", variant(24, "-0.0125", NULL), 24, "SHELL SECTION", "thickness > 0");
  expect_fail("nothick.inp", variant(24, "", NULL), 23, "SHELL SECTION", "expected a data line");
  expect_fail("secnomat.inp", variant(23, "*SHELL SECTION, ELSET=PLATE", NULL), 23, "SHELL SECTION",
              "parameter MATERIAL is required");
  expect_fail("secundefmat.inp",
              variant(23, "*SHELL SECTION, ELSET=PLATE, MATERIAL=Concrete", NULL), 23,
              "SHELL SECTION", "material 'CONCRETE' is not defined");
  expect_fail("secundefset.inp", variant(23, "*SHELL SECTION, ELSET=DECK, MATERIAL=STEEL", NULL),
              23, "SHELL SECTION", "element set 'DECK' is not defined");
  expect_fail("controls.inp", variant(0, NULL, "*SHELL CONTROLS, DRILLING=0.1\n"), 25,
              "SHELL CONTROLS", "unknown parameter 'DRILLING'");
  expect_fail("controls2.inp", variant(0, NULL, "*SHELL CONTROLS, DRILL=lots\n"), 25,
              "SHELL CONTROLS", "DRILL: expected a number >= 0, got 'lots'");
  expect_fail("freqrho.inp", variant(21, "*EXPANSION", "*STEP\n*FREQUENCY\n5\n*END STEP\n"), 25,
              "STEP", "needs *DENSITY");
}
END_TEST

START_TEST(test_errors_sets_conditions)
{
  expect_fail("nsetname.inp", variant(0, NULL, "*NSET\n1, 2\n"), 25, "NSET",
              "parameter NSET is required");
  expect_fail("undefset.inp", variant(0, NULL, "*NSET, NSET=A\n1, GHOST\n"), 26, "NSET",
              "node set 'GHOST' is not defined");
  expect_fail("undefnset.inp", variant(0, NULL, "*NSET, NSET=A\n1, 42\n"), 26, "NSET",
              "node 42 is not defined");
  expect_fail("gen.inp", variant(0, NULL, "*ELSET, ELSET=A, GENERATE\n14, 11\n"), 26, "ELSET",
              "first <= last");
  expect_fail("gen2.inp", variant(0, NULL, "*NSET, NSET=A, GENERATE\n100, 200, 5\n"), 26, "NSET",
              "no node with an id");
  expect_fail("bcset.inp", variant(0, NULL, "*BOUNDARY\nNOPE, 1\n"), 26, "BOUNDARY",
              "node set 'NOPE' is not defined");
  expect_fail("bcnode.inp", variant(0, NULL, "*BOUNDARY\n77, 1, 3\n"), 26, "BOUNDARY",
              "node 77 is not defined");
  expect_fail("bcdof.inp", variant(0, NULL, "*BOUNDARY\n1, 7\n"), 26, "BOUNDARY",
              "expected a DOF in 1..6, got 7");
  expect_fail("bcdof0.inp", variant(0, NULL, "*BOUNDARY\n1, 0\n"), 26, "BOUNDARY", "got 0");
  expect_fail("bclast.inp", variant(0, NULL, "*BOUNDARY\n1, 4, 2\n"), 26, "BOUNDARY",
              "last DOF >= first DOF");
  expect_fail("bcword.inp", variant(0, NULL, "*BOUNDARY\n1, CLAMPED\n"), 26, "BOUNDARY",
              "ENCASTRE");
  expect_fail("bcfew.inp", variant(0, NULL, "*BOUNDARY\n1\n"), 26, "BOUNDARY",
              "expected node or node set");
  expect_fail("bcvalue.inp", variant(0, NULL, "*BOUNDARY\n1, 1, 1, 0.0x\n"), 26, "BOUNDARY",
              "field 4: expected a number");
  expect_fail("bcafter.inp", variant(0, NULL, "*STEP\n*STATIC\n*END STEP\n*BOUNDARY\n1, 1\n"), 28,
              "BOUNDARY", "before the first *STEP");
  expect_fail("cloadout.inp", variant(0, NULL, "*CLOAD\n9, 3, -1.5\n"), 25, "CLOAD",
              "inside *STEP");
  expect_fail("dloadout.inp", variant(0, NULL, "*DLOAD\nPLATE, P, 2.5\n"), 25, "DLOAD",
              "inside *STEP");
  expect_fail("cloaddof.inp", variant(0, NULL, "*STEP\n*STATIC\n*CLOAD\n9, 9, -1.5\n*END STEP\n"),
              28, "CLOAD", "expected a DOF in 1..6, got 9");
  expect_fail("cloadfew.inp", variant(0, NULL, "*STEP\n*STATIC\n*CLOAD\n9, 3\n*END STEP\n"), 28,
              "CLOAD", "expected node or node set, DOF, value");
  expect_fail("cloadnum.inp", variant(0, NULL, "*STEP\n*STATIC\n*CLOAD\n9, 3, heavy\n*END STEP\n"),
              28, "CLOAD", "got 'heavy'");
  expect_fail("cloadop.inp",
              variant(0, NULL, "*STEP\n*STATIC\n*CLOAD, OP=ADD\n9, 3, 1\n*END STEP\n"), 27, "CLOAD",
              "OP: expected MOD or NEW, got 'ADD'");
  expect_fail("dloadset.inp", variant(0, NULL, "*STEP\n*STATIC\n*DLOAD\nDECK, P, 2.5\n*END STEP\n"),
              28, "DLOAD", "element set 'DECK' is not defined");
  expect_fail("dloadel.inp", variant(0, NULL, "*STEP\n*STATIC\n*DLOAD\n99, P, 2.5\n*END STEP\n"),
              28, "DLOAD", "element 99 is not defined");
  expect_fail("dloadtype.inp",
              variant(0, NULL, "*STEP\n*STATIC\n*DLOAD\nPLATE, BZ, 2.5\n*END STEP\n"), 28, "DLOAD",
              "expected load type P or GRAV");
  expect_fail("gravzero.inp",
              variant(0, NULL, "*STEP\n*STATIC\n*DLOAD\nPLATE, GRAV, 9.81, 0, 0, 0\n*END STEP\n"),
              28, "DLOAD", "non-zero GRAV direction");
  expect_fail("gravfew.inp",
              variant(0, NULL, "*STEP\n*STATIC\n*DLOAD\nPLATE, GRAV, 9.81, 0, 0\n*END STEP\n"), 28,
              "DLOAD", "GRAV, g, dx, dy, dz");
}
END_TEST

START_TEST(test_errors_steps_structure)
{
  expect_fail("unclosed.inp", variant(0, NULL, "*STEP, NAME=Open\n*STATIC\n"), 25, "STEP",
              "expected *END STEP");
  expect_fail("noproc.inp", variant(0, NULL, "*STEP\n*CLOAD\n9, 3, 1\n*END STEP\n"), 25, "STEP",
              "has no procedure");
  expect_fail("nested.inp", variant(0, NULL, "*STEP\n*STATIC\n*STEP\n*STATIC\n*END STEP\n"), 27,
              "STEP", "expected *END STEP before the next *STEP");
  expect_fail("endonly.inp", variant(0, NULL, "*END STEP\n"), 25, "END STEP",
              "expected *STEP before *END STEP");
  expect_fail("twoproc.inp", variant(0, NULL, "*STEP\n*STATIC\n*FREQUENCY\n4\n*END STEP\n"), 27,
              "FREQUENCY", "already has the procedure *STATIC");
  expect_fail("staticout.inp", variant(0, NULL, "*STATIC\n"), 25, "STATIC", "inside *STEP");
  expect_fail("freqnone.inp", variant(0, NULL, "*STEP\n*FREQUENCY\n*END STEP\n"), 26, "FREQUENCY",
              "number of modes");
  expect_fail("freqzero.inp", variant(0, NULL, "*STEP\n*FREQUENCY\n0\n*END STEP\n"), 27,
              "FREQUENCY", "number of modes >= 1");
  expect_fail("freqrange.inp", variant(0, NULL, "*STEP\n*FREQUENCY\n5, 20.5, 3.25\n*END STEP\n"),
              27, "FREQUENCY", "lowest < highest");
  expect_fail("freqmass.inp", variant(0, NULL, "*STEP\n*FREQUENCY, MASS=DIAGONAL\n5\n*END STEP\n"),
              26, "FREQUENCY", "MASS: expected CONSISTENT or LUMPED, got 'DIAGONAL'");
  expect_fail("nodeafter.inp", variant(0, NULL, "*STEP\n*STATIC\n*END STEP\n*NODE\n10, 0, 0, 0\n"),
              28, "NODE", "before the first *STEP");
  expect_fail("unknown.inp", variant(0, NULL, "*SURFACE, NAME=S1\n1, S1\n"), 25, "SURFACE",
              "unknown or unsupported keyword");
}
END_TEST

START_TEST(test_errors_files)
{
  gdr_model *m = NULL;
  gdr_error_clear();
  ck_assert_int_eq(read_text("empty.inp", "", NULL, &m), GDR_ERR_PARSE);
  ck_assert_ptr_null(m);
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "empty.inp"));
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "deck is empty"));
  gdr_error_clear();
  ck_assert_int_eq(read_text("comments.inp", "** only\n** comments\n", NULL, &m), GDR_ERR_PARSE);
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "deck is empty"));
  gdr_error_clear();
  char *p = deck_path("absent.inp");
  ck_assert_int_eq(gdr_reader_read(p, NULL, &m), GDR_ERR_IO);
  ck_assert_ptr_null(m);
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "absent.inp"));
  gdr_error_clear();
  free(p);
  /* a truncated deck: the last node line lost its coordinates */
  char *text = variant(0, NULL, NULL);
  char *cut = strstr(text, "9, 2.385, 1.8");
  cut[2] = '\0';
  expect_fail("truncated.inp", text, 12, "NODE", "expected node id, x, y");
}
END_TEST

START_TEST(test_committed_decks)
{
  /* decks kept under tests/decks: an include from a sub-folder and an error inside it */
  const char *src = getenv("GIRDER_SRC");
  char path[1024];
  snprintf(path, sizeof path, "%s/tests/decks/reader_include.inp", src ? src : ".");
  gdr_model *m = NULL;
  gdr_error_clear();
  ck_assert_msg(gdr_reader_read(path, NULL, &m) == 0, "%s", gdr_error_last());
  ck_assert_int_eq(m->nnodes, 4);
  ck_assert_int_eq(m->nelems, 1);
  ck_assert_int_eq(m->nsteps, 1);
  ck_assert_int_eq(m->steps[0].ncload, 2);
  gdr_model_destroy(&m);
  snprintf(path, sizeof path, "%s/tests/decks/reader_bad_include.inp", src ? src : ".");
  ck_assert_int_eq(gdr_reader_read(path, NULL, &m), GDR_ERR_PARSE);
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "reader_mesh_bad.inp:4: *ELEMENT:"));
  gdr_error_clear();
}
END_TEST

START_TEST(test_large_sparse_ids)
{
  /* 200 x 200 nodes with strided ids: lookups must stay O(1) and exact */
  int nx = 200;
  size_t cap = (size_t)nx * nx * 128 + 4096;
  char *text = malloc(cap);
  size_t n = (size_t)sprintf(text, "*NODE, NSET=ALL\n");
  for (int j = 0; j < nx; j++) {
    for (int i = 0; i < nx; i++) {
      n += (size_t)sprintf(text + n, "%d, %.6f, %.6f, 0\n", 1000 * (j * nx + i) + 7, 0.25 * i,
                           0.2 * j);
    }
  }
  n += (size_t)sprintf(text + n, "*ELEMENT, TYPE=S4R, ELSET=ALLE\n");
  for (int j = 0; j + 1 < nx; j++) {
    for (int i = 0; i + 1 < nx; i++) {
      int a = 1000 * (j * nx + i) + 7;
      n += (size_t)sprintf(text + n, "%d, %d, %d, %d, %d\n", 5 * (j * nx + i) + 3, a, a + 1000,
                           a + 1000 * (nx + 1), a + 1000 * nx);
    }
  }
  sprintf(text + n, "*MATERIAL, NAME=C\n*ELASTIC\n3.45e10, 0.2\n*SHELL SECTION, ELSET=ALLE, "
                    "MATERIAL=C\n0.25\n");
  gdr_model *m = read_ok("big.inp", text, NULL);
  free(text);
  ck_assert_int_eq(m->nnodes, nx * nx);
  ck_assert_int_eq(m->nelems, (nx - 1) * (nx - 1));
  for (int k = 0; k < nx * nx; k += 7) {
    ck_assert_int_eq(gdr_model_node_index(m, 1000 * k + 7), k);
    ck_assert_int_eq(gdr_model_node_index(m, 1000 * k + 8), -1);
  }
  ck_assert_int_eq(gdr_model_elem_index(m, 3), 0);
  /* rebuilding the index gives the same answers */
  ck_assert_int_eq(gdr_model_build_index(m), 0);
  ck_assert_int_eq(gdr_model_node_index(m, 1000 * 1234 + 7), 1234);
  m->nodes[5].id = m->nodes[4].id;
  gdr_error_clear();
  ck_assert_int_eq(gdr_model_build_index(m), GDR_ERR_ARG);
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "defined twice"));
  gdr_error_clear();
  gdr_model_destroy(&m);
}
END_TEST

/* ------------------------------------------- *ELEMENT data continued on the next data lines */

/* text with every *ELEMENT data line cut after each of its fields: one field a line, every line
 * of an element but its last ending with a comma, a comment line after the id; *nlines counts
 * the lines cut (malloc'd) */
static char *continue_elements(const char *text, int *nlines)
{
  size_t cap = 8 * strlen(text) + 64, n = 0;
  char *out = malloc(cap);
  int in_elem = 0;
  *nlines = 0;
  for (const char *p = text; *p;) {
    const char *e = strchr(p, '\n');
    size_t len = e ? (size_t)(e - p) : strlen(p);
    if (p[0] == '*' && (len < 2 || p[1] != '*')) {
      in_elem = len >= 8 && strncmp(p, "*ELEMENT", 8) == 0 && (len == 8 || p[8] == ',');
    }
    if (!in_elem || p[0] == '*' || !memchr(p, ',', len)) {
      n += (size_t)snprintf(out + n, cap - n, "%.*s\n", (int)len, p);
    } else {
      (*nlines)++;
      for (size_t a = 0, k = 0; a < len; k++) {
        size_t b = a;
        while (b < len && p[b] != ',') {
          b++;
        }
        n += (size_t)snprintf(out + n, cap - n, "  %.*s%s\n%s", (int)(b - a), p + a,
                              b < len ? "," : "", k == 0 ? "** the element's nodes\n" : "");
        a = b + 1;
      }
    }
    p += len + (e != NULL);
  }
  return out;
}

/* Every file under a equals its namesake under b byte for byte (run.json, which names the
 * deck, aside); the files compared are counted in *n. */
static void same_tree(const char *a, const char *b, int *n)
{
  DIR *d = opendir(a);
  ck_assert_msg(d != NULL, "cannot read %s", a);
  struct dirent *de;
  while ((de = readdir(d)) != NULL) {
    if (de->d_name[0] == '.' || strcmp(de->d_name, "run.json") == 0) {
      continue;
    }
    char pa[1024], pb[1024];
    snprintf(pa, sizeof pa, "%s/%s", a, de->d_name);
    snprintf(pb, sizeof pb, "%s/%s", b, de->d_name);
    struct stat st;
    ck_assert_int_eq(stat(pa, &st), 0);
    if (S_ISDIR(st.st_mode)) {
      same_tree(pa, pb, n);
      continue;
    }
    long na = 0, nb = 0;
    char *x = tu_read_file(pa, &na), *y = tu_read_file(pb, &nb);
    ck_assert_msg(na == nb && memcmp(x, y, (size_t)na) == 0, "%s differs from %s", pb, pa);
    free(x);
    free(y);
    (*n)++;
  }
  closedir(d);
}

/* the same elements, of the same types, on the same nodes, with the same sections and sets */
static void same_elements(const gdr_model *a, const gdr_model *b)
{
  ck_assert_int_eq(a->nnodes, b->nnodes);
  ck_assert_int_eq(a->nelems, b->nelems);
  ck_assert_int_eq(a->ndiscrete, b->ndiscrete);
  ck_assert_int_eq(a->nelsets, b->nelsets);
  for (int e = 0; e < a->nelems; e++) {
    const gdr_element *x = &a->elems[e], *y = &b->elems[e];
    ck_assert_int_eq(x->id, y->id);
    ck_assert_int_eq(x->type, y->type);
    ck_assert_int_eq(x->section, y->section);
    ck_assert_int_eq(memcmp(x->node, y->node, sizeof x->node), 0);
  }
  for (int e = 0; e < a->ndiscrete; e++) {
    const gdr_discrete *x = &a->discrete[e], *y = &b->discrete[e];
    ck_assert_int_eq(x->id, y->id);
    ck_assert_int_eq(x->type, y->type);
    ck_assert_int_eq(x->node[0], y->node[0]);
    ck_assert_int_eq(x->node[1], y->node[1]);
    ck_assert_int_eq(x->dset, y->dset);
    ck_assert_int_eq(x->prop, y->prop);
  }
  for (int s = 0; s < a->nelsets; s++) {
    ck_assert_int_eq(a->elsets[s].n, b->elsets[s].n);
    ck_assert_int_eq(memcmp(a->elsets[s].item, b->elsets[s].item,
                            sizeof(int) * (size_t)a->elsets[s].n), 0);
  }
}

/* Decks of every element type girder reads, once as written (an element a line) and once with
 * every element continued over a line per field: the same model, and the same result files. */
START_TEST(test_element_continuation)
{
  static const char *const decks[] = {"mixed-strip", "springs-plate", "beam-rect",
                                      "twisted-beam-6x1-s8r"};
  for (int i = 0; i < 4; i++) {
    char path[256], tag[64];
    snprintf(path, sizeof path, "input/verification/%s.inp", decks[i]);
    char *text = tu_read_file(path, NULL);
    int ncut = 0;
    char *cont = continue_elements(text, &ncut);
    ck_assert_int_gt(ncut, 0);
    snprintf(tag, sizeof tag, "one-%s", decks[i]);
    const char *one = tu_scratch_deck(tag, text);
    snprintf(tag, sizeof tag, "cont-%s", decks[i]);
    const char *many = tu_scratch_deck(tag, cont);
    gdr_model *a = NULL, *b = NULL;
    ck_assert_msg(gdr_reader_read(one, NULL, &a) == 0, "%s: %s", one, gdr_error_last());
    ck_assert_msg(gdr_reader_read(many, NULL, &b) == 0, "%s: %s", many, gdr_error_last());
    same_elements(a, b);
    gdr_model_destroy(&a);
    gdr_model_destroy(&b);
    snprintf(tag, sizeof tag, "run-one-%s", decks[i]);
    const char *out_one = tu_run_deck(tag, one);
    snprintf(tag, sizeof tag, "run-cont-%s", decks[i]);
    const char *out_many = tu_run_deck(tag, many);
    int nfiles = 0;
    same_tree(out_one, out_many, &nfiles);
    ck_assert_int_gt(nfiles, 0);
    printf("reader: %s: %d element lines continued field by field, the same model and %d "
           "result files\n", decks[i], ncut, nfiles);
    free(text);
    free(cont);
  }
  /* a continuation split anywhere; a comma after an element's last node continues nothing */
  char *split = variant(14, "11, 1,\n** two more\n2, 5,\n4,", NULL);
  gdr_model *m = read_ok("cont-split.inp", split, NULL);
  free(split);
  ck_assert_int_eq(m->nelems, 4);
  ck_assert_int_eq(m->elems[0].src_line, 14);
  ck_assert_int_eq(m->nodes[m->elems[0].node[3]].id, 4);
  ck_assert_int_eq(m->elems[1].id, 12);
  ck_assert_int_eq(m->elems[1].src_line, 18);
  gdr_model_destroy(&m);
}
END_TEST

/* A continued element with too many or too few nodes, or cut by a keyword line or the end of
 * the deck, is an error at the line concerned. */
START_TEST(test_errors_element_continuation)
{
  expect_fail("cont-cut.inp", variant(17, "14, 5, 6,", NULL), 17, "ELEMENT",
              "element 14: the line ends with a comma, which continues the element on the next "
              "data line, but the keyword line *MATERIAL (line 18) follows (2 of its 4 nodes "
              "given)");
  expect_fail("cont-eof.inp", variant(0, NULL, "*ELEMENT, TYPE=S3, ELSET=PLATE\n15, 1, 2,\n"), 26,
              "ELEMENT", "element 15: the line ends with a comma, which continues the element on "
              "the next data line, but the deck ends there (2 of its 3 nodes given)");
  expect_fail("cont-many.inp", variant(17, "14, 5, 6,\n9, 8, 7", NULL), 18, "ELEMENT",
              "element 14: expected 4 nodes (id, n1, ..., n4), got 5 on lines 17-18");
  expect_fail("cont-few.inp", variant(17, "14, 5,\n6, 9", NULL), 18, "ELEMENT",
              "element 14: expected 4 nodes (id, n1, ..., n4), got 3 on lines 17-18");
  expect_fail("cont-node.inp", variant(17, "14, 5, 6,\n99, 8", NULL), 18, "ELEMENT",
              "element 14: node 99 is not defined");
  expect_fail("cont-field.inp", variant(17, "14, 5,\n6, x9, 8", NULL), 18, "ELEMENT",
              "field 2: expected an integer");
  expect_fail("cont-twice.inp", variant(17, "14, 5, 6,\n9, 5", NULL), 18, "ELEMENT",
              "element 14: node 5 appears twice");
  expect_fail("cont-spring.inp",
              variant(0, NULL, "*ELEMENT, TYPE=SPRING2, ELSET=S\n21, 1,\n*NSET, NSET=N\n1\n"), 26,
              "ELEMENT", "element 21: the line ends with a comma, which continues the element on "
              "the next data line, but the keyword line *NSET (line 27) follows (1 of its 2 nodes "
              "given)");
  expect_fail("cont-mass.inp", variant(0, NULL, "*ELEMENT, TYPE=MASS, ELSET=M\n21,\n1, 2\n"), 27,
              "ELEMENT", "element 21: a MASS has 1 node, got 2 on lines 26-27");
}
END_TEST

int main(void)
{
  gdr_warn_set_quiet(1);
  Suite *s = suite_create("reader");
  TCase *tm = tcase_create("model");
  tcase_add_test(tm, test_basic_model);
  tcase_add_test(tm, test_sets_generate);
  tcase_add_test(tm, test_case_crlf_include);
  tcase_add_test(tm, test_controls);
  tcase_add_test(tm, test_offset_nonstructural);
  tcase_add_test(tm, test_shape_warnings);
  tcase_add_test(tm, test_triangles_mixed);
  tcase_add_test(tm, test_s8r);
  tcase_add_test(tm, test_element_continuation);
  tcase_add_test(tm, test_output_requests);
  tcase_add_test(tm, test_committed_decks);
  tcase_add_test(tm, test_large_sparse_ids);
  tcase_set_timeout(tm, 60);
  suite_add_tcase(s, tm);
  TCase *ts = tcase_create("steps");
  tcase_add_test(ts, test_propagation);
  tcase_add_test(ts, test_frequency_solver);
  tcase_add_test(ts, test_symmetry_words);
  tcase_add_test(ts, test_grav_normalised);
  tcase_add_test(ts, test_extension_keywords);
  tcase_add_test(ts, test_hook_generator);
  tcase_add_test(ts, test_hook_box_girder);
  suite_add_tcase(s, ts);
  TCase *te = tcase_create("errors");
  tcase_add_test(te, test_errors_nodes_elements);
  tcase_add_test(te, test_errors_materials_sections);
  tcase_add_test(te, test_errors_sets_conditions);
  tcase_add_test(te, test_errors_steps_structure);
  tcase_add_test(te, test_errors_files);
  tcase_add_test(te, test_errors_element_continuation);
  suite_add_tcase(s, te);
  Suite *all[] = {s, NULL};
  return tu_run_suites(all);
}

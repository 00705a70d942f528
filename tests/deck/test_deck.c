/* test_deck.c — the keyword-deck tokenizer: cards, parameters, fields, comments, CRLF, includes
 * (relative paths, cycles, missing files), number parsing and every tokenizer error path. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "girder/deck.h"
#include "girder/error.h"
#include "../testutil.h"

static char *join(const char *dir, const char *name)
{
  size_t n = strlen(dir) + strlen(name) + 2;
  char *p = malloc(n);
  snprintf(p, n, "%s/%s", dir, name);
  return p;
}

/* Write text to dir/name and return the path (caller frees). */
static char *put(const char *dir, const char *name, const char *text)
{
  char *p = join(dir, name);
  ck_assert_int_eq(tu_write_file(p, text), 0);
  return p;
}

/* Expect gdr_deck_read to fail with code and a message containing every given piece. */
static void expect_error(const char *path, int code, const char *a, const char *b, const char *c)
{
  gdr_deck *d = NULL;
  gdr_error_clear();
  int rc = gdr_deck_read(path, &d);
  ck_assert_int_eq(rc, code);
  ck_assert_ptr_null(d);
  const char *msg = gdr_error_last();
  ck_assert_msg(a == NULL || strstr(msg, a), "'%s' not in '%s'", a, msg);
  ck_assert_msg(b == NULL || strstr(msg, b), "'%s' not in '%s'", b, msg);
  ck_assert_msg(c == NULL || strstr(msg, c), "'%s' not in '%s'", c, msg);
  gdr_error_clear();
}

START_TEST(test_basic_cards)
{
  char *dir = (char *)tu_scratch_dir("deck"); /* owned here */
  char *p = put(dir, "a.inp",
                "** a comment\n"
                "*Heading\n"
                "Twin cell, 40 m\n"
                "\n"
                "*node ,  nset = Deck_Nodes\n"
                " 1, 0.0, 2.385, -1.5e-3\n"
                "\t2,\t1.25D2 ,0.75,\n"
                "*SHELL   section, ELSET=Web, material=\"C50 Concrete\", OFFSET\n"
                "0.35,,\n"
                "*Step\n"
                "*End Step");
  gdr_deck *d = NULL;
  ck_assert_int_eq(gdr_deck_read(p, &d), 0);
  ck_assert_int_eq(d->nfiles, 1);
  ck_assert_int_eq(d->ncards, 5);
  ck_assert_str_eq(d->cards[0].keyword, "HEADING");
  ck_assert_int_eq(d->cards[0].line, 2);
  ck_assert_int_eq(d->cards[0].ndata, 1);
  ck_assert_int_eq(d->cards[0].data[0].nfields, 2);
  ck_assert_str_eq(d->cards[0].data[0].field[1], "40 m");

  const gdr_deck_card *n = &d->cards[1];
  ck_assert_str_eq(n->keyword, "NODE");
  ck_assert_int_eq(n->nparams, 1);
  ck_assert_str_eq(n->param[0].name, "NSET");
  ck_assert_str_eq(n->param[0].value, "Deck_Nodes");
  ck_assert_int_eq(n->ndata, 2);
  ck_assert_int_eq(n->data[0].nfields, 4);
  ck_assert_int_eq(n->data[0].line, 6);
  ck_assert_int_eq(n->data[1].nfields, 3); /* trailing comma dropped */
  ck_assert_int_eq(n->data[0].comma_end, 0);
  ck_assert_int_eq(n->data[1].comma_end, 1); /* and kept as the line's end */
  double x = 0.0;
  ck_assert_int_eq(gdr_deck_field_double(d, n, &n->data[1], 1, &x), 0);
  ck_assert_double_eq_tol(x, 125.0, 1e-12);
  int id = 0;
  ck_assert_int_eq(gdr_deck_field_int(d, n, &n->data[1], 0, &id), 0);
  ck_assert_int_eq(id, 2);

  const gdr_deck_card *s = &d->cards[2];
  ck_assert_str_eq(s->keyword, "SHELL SECTION");
  ck_assert_int_eq(s->nparams, 3);
  int present = 0;
  ck_assert_str_eq(gdr_deck_param_get(s, "MATERIAL", &present), "C50 Concrete");
  ck_assert_int_eq(present, 1);
  ck_assert_ptr_null(gdr_deck_param_get(s, "OFFSET", &present));
  ck_assert_int_eq(present, 1);
  ck_assert_ptr_null(gdr_deck_param_get(s, "NOPE", &present));
  ck_assert_int_eq(present, 0);
  ck_assert_int_eq(s->data[0].nfields, 1);
  ck_assert_int_eq(s->data[0].comma_end, 1);
  ck_assert_str_eq(d->cards[4].keyword, "END STEP");
  ck_assert_int_eq(d->cards[4].line, 11);
  gdr_deck_destroy(&d);
  ck_assert_ptr_null(d);
  gdr_deck_destroy(&d); /* NULL accepted */
  free(p);
  free(dir);
}
END_TEST

START_TEST(test_crlf_and_long_lines)
{
  char *dir = (char *)tu_scratch_dir("deck"); /* owned here */
  size_t big = 200000;
  char *text = malloc(big + 200);
  strcpy(text, "*NSET, NSET=Long\r\n");
  size_t n = strlen(text);
  int count = 0;
  while (n < big) {
    n += (size_t)sprintf(text + n, "%d, ", 1000 + count);
    count++;
  }
  strcpy(text + n, "\r\n*ELSET, ELSET=E\r\n7,\r\n");
  char *p = put(dir, "crlf.inp", text);
  free(text);
  gdr_deck *d = NULL;
  ck_assert_int_eq(gdr_deck_read(p, &d), 0);
  ck_assert_int_eq(d->ncards, 2);
  ck_assert_int_eq(d->cards[0].data[0].nfields, count);
  char last[32];
  snprintf(last, sizeof last, "%d", 1000 + count - 1);
  ck_assert_str_eq(d->cards[0].data[0].field[count - 1], last);
  ck_assert_str_eq(d->cards[1].data[0].field[0], "7");
  gdr_deck_destroy(&d);
  free(p);
  free(dir);
}
END_TEST

START_TEST(test_crlf_fields)
{
  char *dir = (char *)tu_scratch_dir("deck"); /* owned here */
  char *p = put(dir, "crlf2.inp", "*ELSET, ELSET=E\r\n7, 9\r\n8, \t\r\n*STATIC\r\n");
  gdr_deck *d = NULL;
  ck_assert_int_eq(gdr_deck_read(p, &d), 0);
  ck_assert_int_eq(d->ncards, 2);
  ck_assert_str_eq(d->cards[0].param[0].value, "E");
  ck_assert_int_eq(d->cards[0].data[0].nfields, 2);
  ck_assert_str_eq(d->cards[0].data[0].field[1], "9");
  ck_assert_int_eq(d->cards[0].data[0].comma_end, 0);
  ck_assert_int_eq(d->cards[0].data[1].nfields, 1);
  ck_assert_int_eq(d->cards[0].data[1].comma_end, 1); /* the comma before the blanks and CR */
  ck_assert_str_eq(d->cards[1].keyword, "STATIC");
  gdr_deck_destroy(&d);
  free(p);
  free(dir);
}
END_TEST

START_TEST(test_include_relative)
{
  char *dir = (char *)tu_scratch_dir("deck"); /* owned here */
  char *sub = join(dir, "mesh");
  ck_assert_int_eq(mkdir(sub, 0755), 0);
  char *inner = put(sub, "nodes.inp", "1, 0.5, 0.25, 0.125\n*INCLUDE, INPUT=more/extra.inp\n");
  char *more = join(sub, "more");
  ck_assert_int_eq(mkdir(more, 0755), 0);
  char *extra = put(more, "extra.inp", "2, 3.75, 0, 0\n*ELSET, ELSET=A\n5");
  char *p = put(dir, "main.inp", "*NODE\n*include, input=mesh/nodes.inp\n3, 1, 2, 3\n");
  gdr_deck *d = NULL;
  ck_assert_int_eq(gdr_deck_read(p, &d), 0);
  ck_assert_int_eq(d->nfiles, 3);
  ck_assert_int_eq(d->ncards, 2);
  const gdr_deck_card *c = &d->cards[0];
  ck_assert_str_eq(c->keyword, "NODE");
  ck_assert_int_eq(c->ndata, 2); /* data from both included files */
  ck_assert_int_eq(c->data[0].file, 1);
  ck_assert_int_eq(c->data[1].file, 2);
  ck_assert_ptr_nonnull(strstr(d->files[2], "more/extra.inp"));
  /* the line after the include continues the last card read (the *ELSET of extra.inp) */
  ck_assert_int_eq(d->cards[1].ndata, 2);
  ck_assert_int_eq(d->cards[1].data[1].file, 0);
  ck_assert_int_eq(d->cards[1].data[1].line, 3);
  gdr_deck_destroy(&d);
  free(sub);
  free(inner);
  free(more);
  free(extra);
  free(p);
  free(dir);
}
END_TEST

START_TEST(test_include_errors)
{
  char *dir = (char *)tu_scratch_dir("deck"); /* owned here */
  char *p = put(dir, "miss.inp", "*NODE\n1, 0, 0\n*INCLUDE, INPUT=nowhere.inp\n");
  expect_error(p, GDR_ERR_IO, "miss.inp:3", "*INCLUDE", "nowhere.inp");
  free(p);
  p = put(dir, "noinput.inp", "*NODE\n*INCLUDE, FILE=x\n");
  expect_error(p, GDR_ERR_PARSE, "noinput.inp:2", "*INCLUDE", "INPUT");
  free(p);
  char *b = put(dir, "b.inp", "*NSET, NSET=B\n1\n*INCLUDE, INPUT=c.inp\n");
  char *c = put(dir, "c.inp", "** loops back\n*INCLUDE, INPUT=b.inp\n");
  expect_error(b, GDR_ERR_PARSE, "c.inp:2", "*INCLUDE", "cycle");
  free(b);
  free(c);
  char *self = put(dir, "self.inp", "*NODE\n*INCLUDE,INPUT=./self.inp\n");
  expect_error(self, GDR_ERR_PARSE, "self.inp:2", "cycle", NULL);
  free(self);
  free(dir);
}
END_TEST

START_TEST(test_deck_errors)
{
  char *dir = (char *)tu_scratch_dir("deck"); /* owned here */
  char *p = put(dir, "empty.inp", "");
  expect_error(p, GDR_ERR_PARSE, "empty.inp", "deck is empty", NULL);
  free(p);
  p = put(dir, "comments.inp", "** nothing\n\n   \n** here\r\n");
  expect_error(p, GDR_ERR_PARSE, "comments.inp", "deck is empty", NULL);
  free(p);
  p = put(dir, "early.inp", "** header\n1, 2.385, 0\n*NODE\n");
  expect_error(p, GDR_ERR_PARSE, "early.inp:2", "keyword", NULL);
  free(p);
  p = put(dir, "star.inp", "*NODE\n* , A=1\n");
  expect_error(p, GDR_ERR_PARSE, "star.inp:2", "keyword", NULL);
  free(p);
  p = put(dir, "noname.inp", "*NODE, =3\n");
  expect_error(p, GDR_ERR_PARSE, "noname.inp:1", "*NODE", "parameter name");
  free(p);
  /* GDR_DECK_MAXPARAM (40) + 1 parameters */
  p = put(dir, "many.inp",
          "*STEP, A, B, C, D, E, F, G, H, I, J, K, L, M, N, O, P, Q, R, S, T, U, V, W, X, Y, Z, "
          "AA, AB, AC, AD, AE, AF, AG, AH, AI, AJ, AK, AL, AM, AN, AO\n");
  expect_error(p, GDR_ERR_PARSE, "many.inp:1", "*STEP", "at most");
  free(p);
  char *missing = join(dir, "does-not-exist.inp");
  expect_error(missing, GDR_ERR_IO, "does-not-exist.inp", "cannot open", NULL);
  free(missing);
  free(dir);
}
END_TEST

START_TEST(test_field_errors)
{
  char *dir = (char *)tu_scratch_dir("deck"); /* owned here */
  char *p = put(dir, "f.inp", "*NODE\n17, 2.385x, , 4\n");
  gdr_deck *d = NULL;
  ck_assert_int_eq(gdr_deck_read(p, &d), 0);
  const gdr_deck_card *c = &d->cards[0];
  const gdr_deck_line *dl = &c->data[0];
  ck_assert_int_eq(dl->nfields, 4);
  double x = 0.0;
  int k = 0;
  gdr_error_clear();
  ck_assert_int_eq(gdr_deck_field_double(d, c, dl, 1, &x), GDR_ERR_PARSE);
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "f.inp:2: *NODE: field 2"));
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "'2.385x'"));
  ck_assert_int_eq(gdr_deck_field_double(d, c, dl, 2, &x), GDR_ERR_PARSE);
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "got nothing"));
  ck_assert_int_eq(gdr_deck_field_double(d, c, dl, 7, &x), GDR_ERR_PARSE);
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "field 8"));
  ck_assert_int_eq(gdr_deck_field_int(d, c, dl, 1, &k), GDR_ERR_PARSE);
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "expected an integer"));
  ck_assert_int_eq(gdr_deck_field_int(d, c, dl, 3, &k), 0);
  ck_assert_int_eq(k, 4);
  gdr_error_clear();
  gdr_deck_destroy(&d);
  free(p);
  free(dir);
}
END_TEST

START_TEST(test_parse_numbers)
{
  double x = 0.0;
  int k = 0;
  ck_assert_int_eq(gdr_parse_double(" 2.385e-3 ", &x), 0);
  ck_assert_double_eq_tol(x, 2.385e-3, 1e-18);
  ck_assert_int_eq(gdr_parse_double("-7.5d2", &x), 0);
  ck_assert_double_eq_tol(x, -750.0, 1e-12);
  ck_assert_int_eq(gdr_parse_double("3.", &x), 0);
  ck_assert_double_eq(x, 3.0);
  ck_assert_int_eq(gdr_parse_double("", &x), -1);
  ck_assert_int_eq(gdr_parse_double("1.2.3", &x), -1);
  ck_assert_int_eq(gdr_parse_double("nan", &x), -1);
  ck_assert_int_eq(gdr_parse_double("inf", &x), -1);
  ck_assert_int_eq(gdr_parse_double("1e999", &x), -1);
  ck_assert_int_eq(gdr_parse_double(NULL, &x), -1);
  ck_assert_int_eq(gdr_parse_int("+42", &k), 0);
  ck_assert_int_eq(k, 42);
  ck_assert_int_eq(gdr_parse_int("-3", &k), 0);
  ck_assert_int_eq(k, -3);
  ck_assert_int_eq(gdr_parse_int("4.0", &k), -1);
  ck_assert_int_eq(gdr_parse_int("99999999999", &k), -1);
  ck_assert_int_eq(gdr_parse_int("EALL", &k), -1);
  ck_assert_int_eq(gdr_parse_int("", &k), -1);
}
END_TEST

START_TEST(test_bom_and_no_newline)
{
  char *dir = (char *)tu_scratch_dir("deck"); /* owned here */
  char *p = put(dir, "bom.inp", "\xEF\xBB\xBF*Material, name=Steel\n*Elastic\n2.1e11, 0.3");
  gdr_deck *d = NULL;
  ck_assert_int_eq(gdr_deck_read(p, &d), 0);
  ck_assert_int_eq(d->ncards, 2);
  ck_assert_str_eq(d->cards[0].keyword, "MATERIAL");
  ck_assert_str_eq(d->cards[0].param[0].value, "Steel");
  ck_assert_int_eq(d->cards[1].ndata, 1);
  ck_assert_str_eq(d->cards[1].data[0].field[1], "0.3");
  gdr_deck_destroy(&d);
  free(p);
  free(dir);
}
END_TEST

/* a keyword line that ends with a comma continues on the next line (Abaqus input syntax), past
 * comment lines; a keyword line after it means the comma was the end */
START_TEST(test_continuation)
{
  const char *dir = tu_scratch_dir("deck-cont");
  char *p = put(dir, "cont.inp",
                "*BOX GIRDER, SPAN=40.0,\n"
                "** a comment between\n"
                "   WIDTH=12.0, DEPTH=2.5,\n"
                "   NX=400\n"
                "40.0, 50.0, 40.0\n"
                "*NODE, NSET=A,\n"
                "*ELEMENT, TYPE=S4R,\n"
                "  ELSET=E,\n");
  gdr_deck *d = NULL;
  gdr_error_clear();
  ck_assert_int_eq(gdr_deck_read(p, &d), 0);
  ck_assert_int_eq(d->ncards, 3);
  ck_assert_str_eq(d->cards[0].keyword, "BOX GIRDER");
  ck_assert_int_eq(d->cards[0].nparams, 4);
  ck_assert_str_eq(d->cards[0].param[3].name, "NX");
  ck_assert_str_eq(d->cards[0].param[3].value, "400");
  ck_assert_int_eq(d->cards[0].line, 1);
  ck_assert_int_eq(d->cards[0].ndata, 1);
  ck_assert_int_eq(d->cards[0].data[0].line, 5);
  /* each parameter knows its own line, so that a message about it names that line */
  const int lines[4] = {1, 3, 3, 4};
  for (int k = 0; k < 4; k++) {
    ck_assert_int_eq(d->cards[0].param[k].line, lines[k]);
  }
  ck_assert_int_eq(d->cards[1].nparams, 1);
  ck_assert_int_eq(d->cards[1].param[0].line, 6);
  ck_assert_int_eq(d->cards[2].nparams, 2);
  ck_assert_str_eq(d->cards[2].param[1].name, "ELSET");
  ck_assert_int_eq(d->cards[2].param[1].line, 8);
  gdr_deck_destroy(&d);
  free(p);
}
END_TEST

/* the limits of a deck: line length, total size, include depth; each an error naming it */
START_TEST(test_limits)
{
  const char *dir = tu_scratch_dir("deck-limits");
  size_t n = (size_t)GDR_DECK_MAX_LINE + 10;
  char *text = malloc(n + 32);
  strcpy(text, "*HEADING\n");
  memset(text + 9, 'x', n);
  strcpy(text + 9 + n, "\n");
  char *p = put(dir, "long.inp", text);
  free(text);
  expect_error(p, GDR_ERR_PARSE, "long.inp:2:", "line longer than 1048576 bytes", NULL);
  free(p);
  /* a line just under the limit is fine */
  text = malloc(GDR_DECK_MAX_LINE + 32);
  strcpy(text, "*HEADING\n");
  memset(text + 9, 'y', GDR_DECK_MAX_LINE - 2);
  strcpy(text + 9 + GDR_DECK_MAX_LINE - 2, "\n");
  p = put(dir, "almost.inp", text);
  free(text);
  gdr_deck *d = NULL;
  ck_assert_int_eq(gdr_deck_read(p, &d), 0);
  gdr_deck_destroy(&d);
  free(p);
  /* the size of the deck with its includes */
  char *inc = put(dir, "big-inc.inp", "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 2, 0, 0\n");
  char *main_deck = put(dir, "big.inp", "*HEADING\nsize\n*INCLUDE, INPUT=big-inc.inp\n");
  gdr_error_clear();
  ck_assert_int_eq(gdr_deck_read_limited(main_deck, 50, &d), GDR_ERR_PARSE);
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "big-inc.inp:2: "));
  ck_assert_ptr_nonnull(strstr(gdr_error_last(), "larger than 50 bytes (the limit)"));
  gdr_error_clear();
  ck_assert_int_eq(gdr_deck_read_limited(main_deck, 4096, &d), 0);
  gdr_deck_destroy(&d);
  free(inc);
  free(main_deck);
  /* GDR_DECK_MAX_INCLUDE + 1 nested includes */
  for (int k = 0; k <= GDR_DECK_MAX_INCLUDE + 1; k++) {
    char name[64], body[128];
    snprintf(name, sizeof name, "nest%d.inp", k);
    snprintf(body, sizeof body, "*HEADING\nlevel %d\n*INCLUDE, INPUT=nest%d.inp\n", k, k + 1);
    free(put(dir, name, body));
  }
  p = join(dir, "nest0.inp");
  expect_error(p, GDR_ERR_PARSE, "*INCLUDE: more than 16 nested includes (the limit)", NULL,
               NULL);
  free(p);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("deck");
  TCase *tc = tcase_create("tokenizer");
  tcase_add_test(tc, test_basic_cards);
  tcase_add_test(tc, test_crlf_and_long_lines);
  tcase_add_test(tc, test_crlf_fields);
  tcase_add_test(tc, test_include_relative);
  tcase_add_test(tc, test_include_errors);
  tcase_add_test(tc, test_deck_errors);
  tcase_add_test(tc, test_field_errors);
  tcase_add_test(tc, test_parse_numbers);
  tcase_add_test(tc, test_bom_and_no_newline);
  tcase_add_test(tc, test_limits);
  tcase_add_test(tc, test_continuation);
  suite_add_tcase(s, tc);
  gdr_warn_set_quiet(1);
  Suite *all[] = {s, NULL};
  return tu_run_suites(all);
}

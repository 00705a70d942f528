/* testutil.c — shared helpers for girder's Check suites (see testutil.h). */
#define _XOPEN_SOURCE 700 /* nftw */
#include "testutil.h"

#include <errno.h>
#include <ftw.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

const char *tu_girder_exe(void)
{
  const char *e = getenv("GIRDER_EXE");
  return e ? e : "build/girder";
}

#define TU_KEEP_MAX 4096
static void *kept[TU_KEEP_MAX];
static int nkept;

void *tu_keep(void *p)
{
  ck_assert_msg(nkept < TU_KEEP_MAX, "tu_keep: table full");
  kept[nkept++] = p;
  return p;
}

/* Every scratch directory of one test process lives under one root (made by tu_run_suites and
 * inherited by the forked test cases), removed when every test passed, kept for a look when
 * one failed or when GIRDER_KEEP_SCRATCH is set. */
static char scratch_root[256];

const char *tu_scratch_dir(const char *tag)
{
  char tmpl[512];
  snprintf(tmpl, sizeof tmpl, "%s/girder-test-%s-XXXXXX", scratch_root[0] ? scratch_root : "/tmp",
           tag);
  char *d = mkdtemp(tmpl);
  ck_assert_msg(d != NULL, "mkdtemp failed: %s", strerror(errno));
  return tu_keep(strdup(d));
}

char *tu_read_file(const char *path, long *n)
{
  FILE *f = fopen(path, "rb");
  ck_assert_msg(f != NULL, "cannot open %s", path);
  fseek(f, 0, SEEK_END);
  long len = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *s = malloc((size_t)len + 1);
  ck_assert_msg(s && fread(s, 1, (size_t)len, f) == (size_t)len, "cannot read %s", path);
  s[len] = '\0';
  fclose(f);
  if (n) {
    *n = len;
  }
  return s;
}

const char *tu_run_deck(const char *tag, const char *deck)
{
  const char *dir = tu_scratch_dir(tag);
  char *out = tu_keep(malloc(strlen(dir) + 8)), args[2400], *log = NULL;
  sprintf(out, "%s/out", dir);
  snprintf(args, sizeof args, "run %s -o %s", deck, out);
  int st = tu_run_girder(args, &log);
  ck_assert_msg(st == 0, "exit %d:\n%s", st, log);
  free(log);
  return out;
}

char *tu_deck_model(const char *path)
{
  char *text = tu_read_file(path, NULL);
  char *step = strstr(text, "\n*STEP");
  ck_assert_msg(step != NULL, "%s: no *STEP", path);
  step[1] = '\0';
  return text;
}

const char *tu_scratch_deck(const char *tag, const char *text)
{
  const char *dir = tu_scratch_dir(tag);
  char *path = tu_keep(malloc(strlen(dir) + 16));
  sprintf(path, "%s/deck.inp", dir);
  ck_assert_int_eq(tu_write_file(path, text), 0);
  return path;
}

int tu_write_file(const char *path, const char *text)
{
  FILE *f = fopen(path, "w");
  if (!f) {
    return -1;
  }
  fputs(text, f);
  return fclose(f) == 0 ? 0 : -1;
}

int tu_run_girder(const char *args, char **output)
{
  size_t len = strlen(args) + strlen(tu_girder_exe()) + 32;
  char *cmd = malloc(len);
  snprintf(cmd, len, "%s %s 2>&1", tu_girder_exe(), args);
  FILE *p = popen(cmd, "r");
  free(cmd);
  if (!p) {
    return -1;
  }
  size_t cap = 4096, n = 0;
  char *buf = malloc(cap);
  size_t got;
  while ((got = fread(buf + n, 1, cap - n - 1, p)) > 0) {
    n += got;
    if (cap - n < 2) {
      cap *= 2;
      buf = realloc(buf, cap);
    }
  }
  buf[n] = '\0';
  int st = pclose(p);
  if (output) {
    *output = buf;
  } else {
    free(buf);
  }
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static char *dup_range(const char *a, const char *b)
{
  char *s = malloc((size_t)(b - a) + 1);
  memcpy(s, a, (size_t)(b - a));
  s[b - a] = '\0';
  return s;
}

static int split_line(char *line, char ***out)
{
  int n = 0, cap = 16;
  char **f = malloc(sizeof *f * (size_t)cap);
  char *s = line;
  for (;;) {
    char *c = strchr(s, ',');
    char *end = c ? c : s + strlen(s);
    while (end > s && (end[-1] == '\n' || end[-1] == '\r')) {
      end--;
    }
    if (n == cap) {
      cap *= 2;
      f = realloc(f, sizeof *f * (size_t)cap);
    }
    f[n++] = dup_range(s, end);
    if (!c) {
      break;
    }
    s = c + 1;
  }
  *out = f;
  return n;
}

int tu_csv_read(const char *path, tu_csv *csv)
{
  memset(csv, 0, sizeof *csv);
  FILE *f = fopen(path, "r");
  if (!f) {
    return -1;
  }
  char *line = NULL;
  size_t lcap = 0;
  if (getline(&line, &lcap, f) < 0) {
    fclose(f);
    free(line);
    return -1;
  }
  csv->ncols = split_line(line, &csv->header);
  size_t rcap = 64;
  csv->v = malloc(sizeof(double) * rcap * (size_t)csv->ncols);
  csv->text = malloc(sizeof(char *) * rcap * (size_t)csv->ncols);
  while (getline(&line, &lcap, f) >= 0) {
    if (line[0] == '\n' || line[0] == '\0') {
      continue;
    }
    char **fld;
    int nf = split_line(line, &fld);
    if ((size_t)csv->nrows == rcap) {
      rcap *= 2;
      csv->v = realloc(csv->v, sizeof(double) * rcap * (size_t)csv->ncols);
      csv->text = realloc(csv->text, sizeof(char *) * rcap * (size_t)csv->ncols);
    }
    for (int c = 0; c < csv->ncols; c++) {
      size_t k = (size_t)csv->nrows * (size_t)csv->ncols + (size_t)c;
      char *end = NULL;
      const char *s = c < nf ? fld[c] : "";
      double x = strtod(s, &end);
      csv->v[k] = (end != s && *end == '\0') ? x : NAN;
      csv->text[k] = strdup(s);
    }
    for (int c = 0; c < nf; c++) {
      free(fld[c]);
    }
    free(fld);
    csv->nrows++;
  }
  free(line);
  fclose(f);
  return csv->nrows;
}

void tu_csv_free(tu_csv *csv)
{
  for (int c = 0; c < csv->ncols; c++) {
    free(csv->header[c]);
  }
  for (size_t k = 0; k < (size_t)csv->nrows * (size_t)csv->ncols; k++) {
    free(csv->text[k]);
  }
  free(csv->header);
  free(csv->v);
  free(csv->text);
  memset(csv, 0, sizeof *csv);
}

int tu_csv_col(const tu_csv *csv, const char *name)
{
  for (int c = 0; c < csv->ncols; c++) {
    if (strcmp(csv->header[c], name) == 0) {
      return c;
    }
  }
  return -1;
}

double tu_csv_get(const tu_csv *csv, int r, const char *name)
{
  int c = tu_csv_col(csv, name);
  ck_assert_msg(c >= 0, "CSV has no column '%s'", name);
  ck_assert_int_lt(r, csv->nrows);
  return csv->v[(size_t)r * (size_t)csv->ncols + (size_t)c];
}

int tu_csv_find_row(const tu_csv *csv, double key)
{
  for (int r = 0; r < csv->nrows; r++) {
    if (csv->v[(size_t)r * (size_t)csv->ncols] == key) {
      return r;
    }
  }
  return -1;
}

double tu_rel(double a, double b) { return fabs(a - b) / fabs(b); }

static int rm_entry(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
  (void)st;
  (void)flag;
  (void)ftw;
  return remove(path);
}

int tu_run_suites(Suite **suites)
{
  const char *tmp = getenv("TMPDIR");
  snprintf(scratch_root, sizeof scratch_root, "%s/girder-tests-XXXXXX", tmp && *tmp ? tmp : "/tmp");
  if (!mkdtemp(scratch_root)) {
    fprintf(stderr, "cannot make a scratch root %s: %s\n", scratch_root, strerror(errno));
    return EXIT_FAILURE;
  }
  SRunner *sr = srunner_create(suites[0]);
  for (int i = 1; suites[i]; i++) {
    srunner_add_suite(sr, suites[i]);
  }
  srunner_run_all(sr, CK_NORMAL);
  int failed = srunner_ntests_failed(sr);
  srunner_free(sr);
  if (failed == 0 && !getenv("GIRDER_KEEP_SCRATCH")) {
    nftw(scratch_root, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
  } else {
    fprintf(stderr, "scratch files kept in %s\n", scratch_root);
  }
  return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

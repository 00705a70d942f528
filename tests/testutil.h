/* testutil.h — shared helpers for girder's Check suites: running the CLI on a deck, making
 * scratch directories, reading CSV results back. */
#ifndef GIRDER_TESTUTIL_H
#define GIRDER_TESTUTIL_H

#include <check.h>
#include <stddef.h>

/* Path of the built girder executable (from $GIRDER_EXE, else "build/girder"). */
const char *tu_girder_exe(void);

/* Keep a heap block alive until the test process ends (reachable from a table, so leak checkers
 * do not report it). Returns p. */
void *tu_keep(void *p);

/* A fresh empty scratch directory under /tmp; the string lives as long as the process. */
const char *tu_scratch_dir(const char *tag);

/* Write text to path (overwrites). Returns 0 on success. */
int tu_write_file(const char *path, const char *text);
/* The whole file at path, NUL-terminated (malloc'd; asserts it reads); *n its length (n may be
 * NULL). */
char *tu_read_file(const char *path, long *n);
/* text written as deck.inp into the scratch directory of tag: its path (kept until exit). */
const char *tu_scratch_deck(const char *tag, const char *text);
/* The model data of the deck at path: its text before the first *STEP card (malloc'd). */
char *tu_deck_model(const char *path);
/* `girder run deck -o <scratch of tag>/out`, which must succeed: the output directory (kept). */
const char *tu_run_deck(const char *tag, const char *deck);

/* Run "girder <args>" with stdout+stderr captured into *output (malloc'd, caller frees);
 * returns the exit status (or -1 if the process did not exit normally). */
int tu_run_girder(const char *args, char **output);

/* Read a CSV file fully: header names and a row-major table of numbers. Non-numeric cells
 * (e.g. "top") become NaN; their text is kept in *text (same layout, may be NULL).
 * Returns number of rows, -1 on failure. Caller frees with tu_csv_free. */
typedef struct tu_csv {
  int ncols;
  int nrows;
  char **header;
  double *v;   /* nrows * ncols */
  char **text; /* nrows * ncols */
} tu_csv;
int tu_csv_read(const char *path, tu_csv *csv);
void tu_csv_free(tu_csv *csv);
/* Column index by header name, -1 if absent. */
int tu_csv_col(const tu_csv *csv, const char *name);
/* Value at row r of column name (asserts the column exists). */
double tu_csv_get(const tu_csv *csv, int r, const char *name);
/* Row whose first column equals key (numeric), -1 if none. */
int tu_csv_find_row(const tu_csv *csv, double key);

/* Relative difference |a - b| / |b|. */
double tu_rel(double a, double b);

/* Run every suite in the NULL-terminated list; returns exit status for main. */
int tu_run_suites(Suite **suites);

#endif

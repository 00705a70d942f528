/* deck.c — tokenizer for Abaqus/CalculiX keyword decks: keyword lines with parameters, comma
 * separated data lines, "**" comments, *INCLUDE relative to the including file (cycles detected).
 * Syntax as in the Abaqus Keywords Reference, "Input syntax rules"; see deck.h for the layout. */
#define _XOPEN_SOURCE 700 /* realpath() for include-cycle detection */
#include "girder/deck.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "girder/error.h"

#define DECK_MAX_INCLUDE_DEPTH GDR_DECK_MAX_INCLUDE
#define DECK_MSG_LEN 400

/* One file being read, for the include stack (cycle detection compares resolved paths). */
typedef struct deck_frame {
  char *real; /* realpath() of the file, or the path itself if it cannot be resolved */
} deck_frame;

typedef struct deck_reader {
  gdr_deck *deck;
  int card_cap;
  int *data_cap; /* capacity of deck->cards[i].data, parallel to cards */
  int current;   /* card receiving data lines, -1 before the first keyword */
  size_t bytes;  /* bytes read so far, the includes counted */
  size_t max_bytes; /* the limit of bytes */
  int in_memory;    /* the deck came from memory: it has no folder to include from */
  int kw_open;      /* a keyword line ended with a comma: its continuation is being read */
  int kw_file, kw_line; /* where that keyword line started */
  char *kw;         /* the keyword line so far; owned */
  size_t kw_len, kw_cap;
  size_t *kw_off;   /* where each of its lines starts in kw; owned */
  int *kw_lno;      /* and that line's number; owned */
  int kw_nseg, kw_segcap;
  int depth;
  deck_frame stack[DECK_MAX_INCLUDE_DEPTH];
} deck_reader;

static int deck_push_error(int code, const gdr_deck *deck, int file, int line, const char *keyword,
                           const char *fmt, va_list ap)
{
  char msg[DECK_MSG_LEN];
  vsnprintf(msg, sizeof msg, fmt, ap);
  const char *path = (deck && file >= 0 && file < deck->nfiles) ? deck->files[file] : "?";
  char where[DECK_MSG_LEN];
  if (line > 0) {
    snprintf(where, sizeof where, "%s:%d", path, line);
  } else {
    snprintf(where, sizeof where, "%s", path);
  }
  if (keyword) {
    return gdr_error_push(code, __func__, __FILE__, __LINE__, "%s: *%s: %s", where, keyword, msg);
  }
  return gdr_error_push(code, __func__, __FILE__, __LINE__, "%s: %s", where, msg);
}

int gdr_deck_error(const gdr_deck *deck, int file, int line, const char *keyword, const char *fmt,
                   ...)
{
  va_list ap;
  va_start(ap, fmt);
  int rc = deck_push_error(GDR_ERR_PARSE, deck, file, line, keyword, fmt, ap);
  va_end(ap);
  return rc;
}

static int deck_io_error(const gdr_deck *deck, int file, int line, const char *keyword,
                         const char *fmt, ...) __attribute__((format(printf, 5, 6)));
static int deck_io_error(const gdr_deck *deck, int file, int line, const char *keyword,
                         const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  int rc = deck_push_error(GDR_ERR_IO, deck, file, line, keyword, fmt, ap);
  va_end(ap);
  return rc;
}

void gdr_deck_warn(const gdr_deck *deck, int file, int line, const char *keyword, const char *fmt,
                   ...)
{
  char msg[DECK_MSG_LEN];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  const char *path = (deck && file >= 0 && file < deck->nfiles) ? deck->files[file] : "?";
  if (keyword) {
    gdr_warn("%s:%d: *%s: %s", path, line, keyword, msg);
  } else {
    gdr_warn("%s:%d: %s", path, line, msg);
  }
}

static int is_blank(int c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

static char *dup_range(const char *a, size_t n)
{
  char *s = malloc(n + 1);
  if (s) {
    memcpy(s, a, n);
    s[n] = '\0';
  }
  return s;
}

/* Trim [*a, *b) in place (pointers move inward). */
static void trim_range(const char **a, const char **b)
{
  while (*a < *b && is_blank((unsigned char)**a)) {
    (*a)++;
  }
  while (*b > *a && is_blank((unsigned char)(*b)[-1])) {
    (*b)--;
  }
}

/* Upper-case copy of [a, b) with runs of blanks collapsed to one space; trimmed. */
static char *dup_upper_collapsed(const char *a, const char *b)
{
  trim_range(&a, &b);
  char *s = malloc((size_t)(b - a) + 1);
  if (!s) {
    return NULL;
  }
  size_t n = 0;
  int in_blank = 0;
  for (const char *p = a; p < b; p++) {
    if (is_blank((unsigned char)*p)) {
      in_blank = 1;
      continue;
    }
    if (in_blank && n > 0) {
      s[n++] = ' ';
    }
    in_blank = 0;
    s[n++] = (char)toupper((unsigned char)*p);
  }
  s[n] = '\0';
  return s;
}

/* Length of the decimal number at s: [+-] digits [. digits] [(e|E|d|D) [+-] digits], with at
 * least one digit in the mantissa; 0 if s does not start with one. strtod alone would also take
 * hexadecimal numbers, "inf" and "nan". */
static size_t decimal_length(const char *s)
{
  size_t i = 0, digits = 0;
  if (s[i] == '+' || s[i] == '-') {
    i++;
  }
  while (isdigit((unsigned char)s[i])) {
    i++;
    digits++;
  }
  if (s[i] == '.') {
    i++;
    while (isdigit((unsigned char)s[i])) {
      i++;
      digits++;
    }
  }
  if (digits == 0) {
    return 0;
  }
  if (strchr("eEdD", s[i]) && s[i]) {
    size_t j = i + 1;
    if (s[j] == '+' || s[j] == '-') {
      j++;
    }
    if (!isdigit((unsigned char)s[j])) {
      return 0; /* "1e" or "1e+" */
    }
    while (isdigit((unsigned char)s[j])) {
      j++;
    }
    i = j;
  }
  return i;
}

int gdr_parse_double(const char *s, double *out)
{
  if (!s) {
    return -1;
  }
  while (is_blank((unsigned char)*s)) {
    s++;
  }
  size_t n = decimal_length(s);
  if (n == 0 || n >= 128) {
    return -1;
  }
  for (const char *p = s + n; *p; p++) {
    if (!is_blank((unsigned char)*p)) {
      return -1;
    }
  }
  char num[128]; /* the number alone, with a Fortran exponent letter (1.5D3) made an 'e' */
  memcpy(num, s, n);
  num[n] = '\0';
  for (size_t i = 0; i < n; i++) {
    if (num[i] == 'd' || num[i] == 'D') {
      num[i] = 'e';
    }
  }
  char *end = NULL;
  double v = strtod(num, &end);
  if (end != num + n || !isfinite(v)) {
    return -1;
  }
  *out = v;
  return 0;
}

int gdr_parse_int(const char *s, int *out)
{
  if (!s) {
    return -1;
  }
  while (is_blank((unsigned char)*s)) {
    s++;
  }
  if (*s == '\0') {
    return -1;
  }
  char *end = NULL;
  errno = 0;
  long v = strtol(s, &end, 10);
  if (end == s || errno == ERANGE || v < INT_MIN || v > INT_MAX) {
    return -1;
  }
  while (is_blank((unsigned char)*end)) {
    end++;
  }
  if (*end != '\0') {
    return -1;
  }
  *out = (int)v;
  return 0;
}

const char *gdr_deck_param_get(const gdr_deck_card *card, const char *name, int *present)
{
  if (present) {
    *present = 0;
  }
  for (int i = 0; i < card->nparams; i++) {
    if (strcmp(card->param[i].name, name) == 0) {
      if (present) {
        *present = 1;
      }
      return card->param[i].value;
    }
  }
  return NULL;
}

int gdr_deck_field_double(const gdr_deck *deck, const gdr_deck_card *card, const gdr_deck_line *dl,
                          int k, double *out)
{
  if (k < 0 || k >= dl->nfields || dl->field[k][0] == '\0') {
    return gdr_deck_error(deck, dl->file, dl->line, card->keyword,
                          "field %d: expected a number, got nothing", k + 1);
  }
  if (gdr_parse_double(dl->field[k], out) != 0) {
    return gdr_deck_error(deck, dl->file, dl->line, card->keyword,
                          "field %d: expected a number, got '%s'", k + 1, dl->field[k]);
  }
  return 0;
}

int gdr_deck_field_int(const gdr_deck *deck, const gdr_deck_card *card, const gdr_deck_line *dl,
                       int k, int *out)
{
  if (k < 0 || k >= dl->nfields || dl->field[k][0] == '\0') {
    return gdr_deck_error(deck, dl->file, dl->line, card->keyword,
                          "field %d: expected an integer, got nothing", k + 1);
  }
  if (gdr_parse_int(dl->field[k], out) != 0) {
    return gdr_deck_error(deck, dl->file, dl->line, card->keyword,
                          "field %d: expected an integer, got '%s'", k + 1, dl->field[k]);
  }
  return 0;
}

static void card_free(gdr_deck_card *c)
{
  free(c->keyword);
  for (int i = 0; i < c->nparams; i++) {
    free(c->param[i].name);
    free(c->param[i].value);
  }
  for (int i = 0; i < c->ndata; i++) {
    free(c->data[i].field);
  }
  free(c->data);
}

void gdr_deck_destroy(gdr_deck **deck)
{
  if (!deck || !*deck) {
    return;
  }
  gdr_deck *d = *deck;
  for (int i = 0; i < d->ncards; i++) {
    card_free(&d->cards[i]);
  }
  free(d->cards);
  for (int i = 0; i < d->nfiles; i++) {
    free(d->files[i]);
  }
  free(d->files);
  free(d);
  *deck = NULL;
}

static int add_file(gdr_deck *d, const char *path)
{
  char **f = realloc(d->files, sizeof *f * (size_t)(d->nfiles + 1));
  if (!f) {
    return GDR_ERR_NOMEM;
  }
  d->files = f;
  f[d->nfiles] = dup_range(path, strlen(path));
  if (!f[d->nfiles]) {
    return GDR_ERR_NOMEM;
  }
  return d->nfiles++;
}

/* Split a data line at commas into one allocation (pointer array followed by the texts).
 * Trailing empty fields are dropped; *nf = 0 means the line holds nothing but commas. */
static int split_data(const char *s, size_t len, gdr_deck_line *dl)
{
  int n = 1;
  for (size_t i = 0; i < len; i++) {
    if (s[i] == ',') {
      n++;
    }
  }
  size_t ptrs = sizeof(char *) * (size_t)n;
  char *block = malloc(ptrs + len + 1);
  if (!block) {
    return GDR_ERR_NOMEM;
  }
  char **field = (char **)(void *)block;
  char *text = block + ptrs;
  const char *p = s, *end = s + len;
  int k = 0;
  while (k < n) {
    const char *q = p;
    while (q < end && *q != ',') {
      q++;
    }
    const char *a = p, *b = q;
    trim_range(&a, &b);
    memcpy(text, a, (size_t)(b - a));
    text[b - a] = '\0';
    field[k++] = text;
    text += (b - a) + 1;
    p = q + 1;
  }
  while (n > 0 && field[n - 1][0] == '\0') {
    n--;
  }
  if (n == 0) {
    free(block);
    dl->field = NULL;
    dl->nfields = 0;
    return 0;
  }
  dl->field = field;
  dl->nfields = n;
  return 0;
}

static int add_card(deck_reader *r, int file, int line)
{
  gdr_deck *d = r->deck;
  if (d->ncards == r->card_cap) {
    int cap = r->card_cap ? 2 * r->card_cap : 64;
    gdr_deck_card *c = realloc(d->cards, sizeof *c * (size_t)cap);
    if (!c) {
      return GDR_ERR_NOMEM;
    }
    d->cards = c;
    int *dc = realloc(r->data_cap, sizeof *dc * (size_t)cap);
    if (!dc) {
      return GDR_ERR_NOMEM;
    }
    r->data_cap = dc;
    r->card_cap = cap;
  }
  gdr_deck_card *c = &d->cards[d->ncards];
  memset(c, 0, sizeof *c);
  c->file = file;
  c->line = line;
  r->data_cap[d->ncards] = 0;
  return d->ncards++;
}

/* The line a parameter starting at na of the keyword line s is written on: a continued
 * keyword line (s is the reader's joined buffer) knows where each of its lines starts. */
static int param_line(const deck_reader *r, const gdr_deck_card *c, const char *s,
                      const char *na)
{
  if (s != r->kw || r->kw_nseg == 0) {
    return c->line;
  }
  size_t off = (size_t)(na - s);
  int k = 0;
  while (k + 1 < r->kw_nseg && r->kw_off[k + 1] <= off) {
    k++;
  }
  return r->kw_lno[k];
}

/* Parse a keyword line "*KEY, A=1, B" into card (keyword and parameters). */
static int parse_keyword(deck_reader *r, gdr_deck_card *c, const char *s, size_t len)
{
  const char *end = s + len;
  const char *p = s + 1; /* skip '*' */
  const char *q = p;
  while (q < end && *q != ',') {
    q++;
  }
  c->keyword = dup_upper_collapsed(p, q);
  if (!c->keyword) {
    return GDR_ERR_NOMEM;
  }
  if (c->keyword[0] == '\0') {
    return gdr_deck_error(r->deck, c->file, c->line, NULL,
                          "expected a keyword after '*', got nothing");
  }
  while (q < end) {
    p = q + 1;
    q = p;
    while (q < end && *q != ',') {
      q++;
    }
    const char *eq = p;
    while (eq < q && *eq != '=') {
      eq++;
    }
    const char *na = p, *nb = eq;
    trim_range(&na, &nb);
    if (na == nb) {
      if (eq < q) {
        return gdr_deck_error(r->deck, c->file, c->line, c->keyword,
                              "expected a parameter name before '='");
      }
      continue; /* empty parameter, e.g. from a trailing comma */
    }
    if (c->nparams == GDR_DECK_MAXPARAM) {
      return gdr_deck_error(r->deck, c->file, c->line, c->keyword, "expected at most %d parameters",
                            GDR_DECK_MAXPARAM);
    }
    gdr_deck_param *pm = &c->param[c->nparams];
    pm->name = dup_upper_collapsed(na, nb);
    pm->value = NULL;
    pm->line = param_line(r, c, s, na);
    c->nparams++;
    if (!pm->name) {
      return GDR_ERR_NOMEM;
    }
    if (eq < q) {
      const char *va = eq + 1, *vb = q;
      trim_range(&va, &vb);
      if (vb - va >= 2 && *va == '"' && vb[-1] == '"') {
        va++;
        vb--;
      }
      pm->value = dup_range(va, (size_t)(vb - va));
      if (!pm->value) {
        return GDR_ERR_NOMEM;
      }
    }
  }
  return 0;
}

static int add_data(deck_reader *r, int file, int line, const char *s, size_t len)
{
  gdr_deck *d = r->deck;
  if (r->current < 0) {
    return gdr_deck_error(d, file, line, NULL,
                          "expected a keyword line (*KEYWORD) before the first data line");
  }
  gdr_deck_line dl = {file, line, 0, NULL, len > 0 && s[len - 1] == ','};
  GDR_CALL(split_data(s, len, &dl));
  if (dl.nfields == 0) {
    return 0;
  }
  gdr_deck_card *c = &d->cards[r->current];
  if (c->ndata == r->data_cap[r->current]) {
    int cap = c->ndata ? 2 * c->ndata : 8;
    gdr_deck_line *nd = realloc(c->data, sizeof *nd * (size_t)cap);
    if (!nd) {
      free(dl.field);
      return GDR_ERR_NOMEM;
    }
    c->data = nd;
    r->data_cap[r->current] = cap;
  }
  c->data[c->ndata++] = dl;
  return 0;
}

static char *resolve_real(const char *path)
{
  char *rp = realpath(path, NULL);
  if (!rp) {
    rp = dup_range(path, strlen(path));
  }
  return rp;
}

/* Path of an include: absolute as given, otherwise relative to the including file's folder. */
static char *include_path(const char *including, const char *input)
{
  if (input[0] == '/') {
    return dup_range(input, strlen(input));
  }
  const char *slash = strrchr(including, '/');
  size_t dlen = slash ? (size_t)(slash - including) + 1 : 0;
  size_t ilen = strlen(input);
  char *p = malloc(dlen + ilen + 1);
  if (!p) {
    return NULL;
  }
  memcpy(p, including, dlen);
  memcpy(p + dlen, input, ilen + 1);
  return p;
}

static int read_file(deck_reader *r, const char *path, int from_file, int from_line);

static int do_include(deck_reader *r, int file, int line, const char *s, size_t len)
{
  if (r->in_memory) {
    return gdr_deck_error(r->deck, file, line, "INCLUDE",
                          "a deck read from memory cannot include files");
  }
  gdr_deck_card tmp;
  memset(&tmp, 0, sizeof tmp);
  tmp.file = file;
  tmp.line = line;
  int rc = parse_keyword(r, &tmp, s, len);
  if (rc < 0) {
    card_free(&tmp);
    return rc;
  }
  int present = 0;
  const char *input = gdr_deck_param_get(&tmp, "INPUT", &present);
  if (!input || input[0] == '\0') {
    card_free(&tmp);
    return gdr_deck_error(r->deck, file, line, "INCLUDE", "expected parameter INPUT=<file>");
  }
  char *p = include_path(r->deck->files[file], input);
  card_free(&tmp);
  if (!p) {
    return GDR_ERR_NOMEM;
  }
  rc = read_file(r, p, file, line);
  free(p);
  return rc;
}

static int is_include(const char *s, size_t len)
{
  const char *p = s + 1, *end = s + len;
  const char *q = p;
  while (q < end && *q != ',') {
    q++;
  }
  char *kw = dup_upper_collapsed(p, q);
  int yes = kw && strcmp(kw, "INCLUDE") == 0;
  free(kw);
  return yes;
}

/* a whole keyword line (its continuations joined): an *INCLUDE, or a new card */
static int keyword_line(deck_reader *r, int file, int line, const char *a, size_t n)
{
  if (is_include(a, n)) {
    return do_include(r, file, line, a, n);
  }
  int ci = add_card(r, file, line);
  if (ci < 0) {
    return ci;
  }
  r->current = ci;
  return parse_keyword(r, &r->deck->cards[ci], a, n);
}

/* the keyword line that continues (it ended with a comma) is complete: read it */
static int flush_keyword(deck_reader *r)
{
  if (!r->kw_open) {
    return 0;
  }
  r->kw_open = 0;
  return keyword_line(r, r->kw_file, r->kw_line, r->kw, r->kw_len);
}

/* a keyword line that ends with a comma continues on the next line (Abaqus input syntax) */
static int continue_keyword(deck_reader *r, int file, int line, const char *a, size_t n)
{
  if (!r->kw_open) {
    r->kw_file = file;
    r->kw_line = line;
    r->kw_len = 0;
    r->kw_nseg = 0;
    r->kw_open = 1;
  }
  if (r->kw_nseg == r->kw_segcap) {
    int cap = r->kw_segcap ? 2 * r->kw_segcap : 8;
    size_t *o = realloc(r->kw_off, (size_t)cap * sizeof *o);
    if (o) {
      r->kw_off = o;
    }
    int *l = o ? realloc(r->kw_lno, (size_t)cap * sizeof *l) : NULL;
    GDR_CHECK(o && l, GDR_ERR_NOMEM, "out of memory reading the deck");
    r->kw_lno = l;
    r->kw_segcap = cap;
  }
  r->kw_off[r->kw_nseg] = r->kw_len;
  r->kw_lno[r->kw_nseg++] = line;
  if (r->kw_len + n + 2 > r->kw_cap) {
    size_t cap = 2 * (r->kw_len + n + 2);
    GDR_CHECK(cap <= GDR_DECK_MAX_LINE, GDR_ERR_PARSE,
              "%s:%d: a keyword line with its continuations is longer than %d bytes (the limit)",
              r->deck->files[r->kw_file], r->kw_line, GDR_DECK_MAX_LINE);
    char *k = realloc(r->kw, cap);
    GDR_CHECK(k, GDR_ERR_NOMEM, "out of memory reading the deck");
    r->kw = k;
    r->kw_cap = cap;
  }
  memcpy(r->kw + r->kw_len, a, n);
  r->kw_len += n;
  r->kw[r->kw_len] = '\0';
  return 0;
}

static int process_line(deck_reader *r, int file, int line, char *buf, size_t len)
{
  const char *a = buf, *b = buf + len;
  trim_range(&a, &b);
  if (a == b) {
    return 0;
  }
  if (a[0] == '*' && b - a >= 2 && a[1] == '*') {
    return 0;
  }
  size_t n = (size_t)(b - a);
  if (r->kw_open && a[0] != '*') { /* the rest of a keyword line that ended with a comma */
    GDR_CALL(continue_keyword(r, file, line, a, n));
    return b[-1] == ',' ? 0 : flush_keyword(r);
  }
  GDR_CALL(flush_keyword(r)); /* a keyword line after a trailing comma: the comma was all */
  if (a[0] == '*') {
    if (b[-1] == ',') {
      return continue_keyword(r, file, line, a, n);
    }
    return keyword_line(r, file, line, a, n);
  }
  return add_data(r, file, line, a, n);
}

/* ---- reading a file: bounded, byte-checked lines ---------------------------------------- */

/* Length of the UTF-8 sequence starting at s (at most n bytes), 0 if it is not well formed
 * (overlong forms, surrogates and code points above U+10FFFF included; RFC 3629). */
static size_t utf8_length(const unsigned char *s, size_t n)
{
  unsigned c = s[0];
  size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
  if (len == 0 || len > n) {
    return 0;
  }
  unsigned cp = len == 1 ? c : len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
  for (size_t i = 1; i < len; i++) {
    if ((s[i] & 0xC0) != 0x80) {
      return 0;
    }
    cp = (cp << 6) | (s[i] & 0x3F);
  }
  static const unsigned min_cp[5] = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < min_cp[len] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
    return 0;
  }
  return len;
}

/* Every byte of a line must be deck text: no NUL, no control character but tab (and the CR of
 * a CRLF line end), well-formed UTF-8 outside comment lines. */
static int check_bytes(deck_reader *r, int file, int line, const char *buf, size_t len)
{
  const unsigned char *s = (const unsigned char *)buf;
  size_t i0 = 0;
  while (i0 < len && (s[i0] == ' ' || s[i0] == '\t')) {
    i0++;
  }
  const int comment = i0 + 1 < len && s[i0] == '*' && s[i0 + 1] == '*';
  for (size_t i = 0; i < len;) {
    unsigned c = s[i];
    if (c == 0) {
      return gdr_deck_error(r->deck, file, line, NULL, "NUL byte at column %zu: not deck text",
                            i + 1);
    }
    if ((c < 0x20 && c != '\t' && !(c == '\r' && i + 1 == len)) || c == 0x7F) {
      return gdr_deck_error(r->deck, file, line, NULL,
                            "control character 0x%02X at column %zu: not deck text", c, i + 1);
    }
    size_t k = c < 0x80 ? 1 : utf8_length(s + i, len - i);
    if (k == 0) {
      if (!comment) {
        return gdr_deck_error(r->deck, file, line, NULL,
                              "byte 0x%02X at column %zu is not UTF-8 text", c, i + 1);
      }
      k = 1; /* a comment may hold any other text encoding */
    }
    i += k;
  }
  return 0;
}

/* Read the next line of f (without its '\n') into *buf. Returns its length, -1 at the end of the
 * file, or a negative status with the error set (too long, out of memory, read error). */
static long read_line(deck_reader *r, FILE *f, int file, int line, char **buf, size_t *cap)
{
  size_t n = 0;
  int c;
  while ((c = getc_unlocked(f)) != EOF && c != '\n') {
    if (n + 1 >= *cap) {
      if (*cap >= GDR_DECK_MAX_LINE) {
        return gdr_deck_error(r->deck, file, line, NULL,
                              "line longer than %d bytes (the limit of a deck line)",
                              GDR_DECK_MAX_LINE);
      }
      size_t nc = *cap ? 2 * *cap : 256;
      char *nb = realloc(*buf, nc);
      GDR_CHECK(nb, GDR_ERR_NOMEM, "%s:%d: out of memory reading the deck",
                r->deck->files[file], line);
      *buf = nb;
      *cap = nc;
    }
    (*buf)[n++] = (char)c;
  }
  if (c == EOF && ferror(f)) {
    return deck_io_error(r->deck, file, line, NULL, "read error: %s", strerror(errno));
  }
  if (c == EOF && n == 0) {
    return -1;
  }
  r->bytes += n + 1;
  if (r->bytes > r->max_bytes) {
    return gdr_deck_error(r->deck, file, line, NULL,
                          "the deck with its includes is larger than %zu bytes (the limit)",
                          r->max_bytes);
  }
  if (*cap == 0) {
    char *nb = malloc(1);
    GDR_CHECK(nb, GDR_ERR_NOMEM, "out of memory reading the deck");
    *buf = nb;
    *cap = 1;
  }
  (*buf)[n] = '\0';
  return (long)n;
}

/* Open path for reading if it is a regular file; an error names the including line. */
static int open_deck_file(deck_reader *r, const char *path, int from_file, int from_line,
                          FILE **out)
{
  const char *what = from_file < 0 ? "deck" : "include file";
  FILE *f = fopen(path, "r");
  struct stat st;
  int err = f ? (fstat(fileno(f), &st) == 0 ? 0 : errno) : errno;
  if (f && err == 0 && !S_ISREG(st.st_mode)) {
    fclose(f);
    f = NULL;
    err = -1;
  }
  if (f) {
    *out = f;
    return 0;
  }
  char reason[256];
  snprintf(reason, sizeof reason, "%s", err < 0 ? "not a regular file (a directory, device or "
                                                  "pipe)" : strerror(err));
  if (from_file < 0) {
    if (err > 0) {
      GDR_CHECK(0, GDR_ERR_IO, "%s: cannot open %s: %s", path, what, reason);
    }
    GDR_CHECK(0, GDR_ERR_PARSE, "%s: cannot read the %s: %s", path, what, reason);
  }
  if (err > 0) {
    return deck_io_error(r->deck, from_file, from_line, "INCLUDE", "cannot open '%s': %s", path,
                         reason);
  }
  return gdr_deck_error(r->deck, from_file, from_line, "INCLUDE", "cannot read '%s': %s", path,
                        reason);
}

static int read_lines(deck_reader *r, FILE *f, int file)
{
  char *buf = NULL;
  size_t cap = 0;
  int rc = 0;
  for (int line = 1;; line++) {
    long n = read_line(r, f, file, line, &buf, &cap);
    if (n == -1) {
      break;
    }
    if (n < 0) {
      rc = (int)n;
      break;
    }
    char *s = buf;
    size_t len = (size_t)n;
    if (line == 1 && len >= 3 && (unsigned char)s[0] == 0xEF && (unsigned char)s[1] == 0xBB &&
        (unsigned char)s[2] == 0xBF) {
      s += 3; /* a UTF-8 byte order mark */
      len -= 3;
    }
    GDR_CALL_GOTO(rc, done, check_bytes(r, file, line, s, len));
    GDR_CALL_GOTO(rc, done, process_line(r, file, line, s, len));
  }
  if (rc == 0) {
    rc = flush_keyword(r); /* a last keyword line that ended with a comma */
  }
done:
  free(buf);
  return rc;
}

static int read_file(deck_reader *r, const char *path, int from_file, int from_line)
{
  gdr_deck *d = r->deck;
  if (r->depth == DECK_MAX_INCLUDE_DEPTH) {
    return gdr_deck_error(d, from_file, from_line, "INCLUDE",
                          "more than %d nested includes (the limit)", DECK_MAX_INCLUDE_DEPTH);
  }
  FILE *f = NULL;
  GDR_CALL(open_deck_file(r, path, from_file, from_line, &f));
  char *real = resolve_real(path);
  if (!real) {
    fclose(f);
    GDR_CHECK(0, GDR_ERR_NOMEM, "out of memory opening %s", path);
  }
  for (int i = 0; i < r->depth; i++) {
    if (strcmp(r->stack[i].real, real) == 0) {
      free(real);
      fclose(f);
      return gdr_deck_error(d, from_file, from_line, "INCLUDE",
                            "include cycle: '%s' is already being read", path);
    }
  }
  int file = add_file(d, path);
  if (file < 0) {
    free(real);
    fclose(f);
    GDR_CHECK(0, GDR_ERR_NOMEM, "out of memory opening %s", path);
  }
  r->stack[r->depth++].real = real;
  int rc = read_lines(r, f, file);
  fclose(f);
  r->depth--;
  free(r->stack[r->depth].real);
  r->stack[r->depth].real = NULL;
  return rc;
}

int gdr_deck_read(const char *path, gdr_deck **out)
{
  return gdr_deck_read_limited(path, GDR_DECK_MAX_BYTES, out);
}

/* the end of a read: an empty deck is an error; the reader's state is released */
static int finish_read(deck_reader *r, int rc, gdr_deck **out)
{
  free(r->kw);
  free(r->kw_off);
  free(r->kw_lno);
  if (rc == 0 && r->deck->ncards == 0) {
    rc = gdr_deck_error(r->deck, 0, 0, NULL, "deck is empty (no keyword lines)");
  }
  free(r->data_cap);
  if (rc < 0) {
    gdr_deck_destroy(&r->deck);
    return rc;
  }
  *out = r->deck;
  return 0;
}

int gdr_deck_read_mem(const char *name, const char *data, size_t size, gdr_deck **out)
{
  GDR_CHECK(name && out && (data || size == 0), GDR_ERR_ARG,
            "gdr_deck_read_mem: name, data and out are required");
  *out = NULL;
  deck_reader r;
  memset(&r, 0, sizeof r);
  r.current = -1;
  r.max_bytes = GDR_DECK_MAX_BYTES;
  r.in_memory = 1;
  r.deck = calloc(1, sizeof *r.deck);
  GDR_CHECK(r.deck, GDR_ERR_NOMEM, "out of memory reading %s", name);
  int rc = 0;
  int file = add_file(r.deck, name);
  FILE *f = file >= 0 && size > 0 ? fmemopen((void *)data, size, "r") : NULL;
  if (file < 0 || (size > 0 && !f)) {
    rc = gdr_error_push(GDR_ERR_NOMEM, __func__, __FILE__, __LINE__, "out of memory reading %s",
                        name);
  } else if (f) {
    rc = read_lines(&r, f, file);
    fclose(f);
  }
  return finish_read(&r, rc, out);
}

int gdr_deck_read_limited(const char *path, size_t max_bytes, gdr_deck **out)
{
  GDR_CHECK(path && out, GDR_ERR_ARG, "gdr_deck_read: path and out are required");
  *out = NULL;
  deck_reader r;
  memset(&r, 0, sizeof r);
  r.current = -1;
  r.max_bytes = max_bytes;
  r.deck = calloc(1, sizeof *r.deck);
  GDR_CHECK(r.deck, GDR_ERR_NOMEM, "out of memory reading %s", path);
  int rc = read_file(&r, path, -1, 0);
  return finish_read(&r, rc, out);
}

const char *gdr_deck_param_value(const gdr_deck_card *card, const char *name)
{
  const char *v = gdr_deck_param_get(card, name, NULL);
  return (v && v[0]) ? v : NULL;
}

int gdr_deck_param_double(const gdr_deck *deck, const gdr_deck_card *card, const char *name,
                          double def, double *out)
{
  const char *v = gdr_deck_param_value(card, name);
  if (!v) {
    *out = def;
    return 0;
  }
  if (gdr_parse_double(v, out) < 0 || !isfinite(*out)) {
    return gdr_deck_error(deck, card->file, card->line, card->keyword, "%s=%s: expected a number",
                          name, v);
  }
  return 0;
}

void gdr_deck_upper_copy(char *dst, size_t n, const char *s)
{
  size_t i = 0;
  for (; s && s[i] && i + 1 < n; i++) {
    dst[i] = (char)toupper((unsigned char)s[i]);
  }
  dst[i] = '\0';
}

/* deck.h — Abaqus/CalculiX keyword-deck tokenizer.
 *
 * Reads a deck (following *INCLUDE, INPUT= relative to the including file) into a flat list of
 * cards: a keyword line with its parameters followed by its data lines, each split at commas.
 * "**" lines are comments; blank lines are skipped; keywords and parameter names are
 * upper-cased; parameter values keep their case (names of sets/materials are upper-cased by
 * the model reader, as Abaqus does). Every card and data line remembers file and line. */
#ifndef GIRDER_DECK_H
#define GIRDER_DECK_H

#include <stddef.h>

/* Parameters per keyword line: 40 holds all 33 *BOX GIRDER parameters on one card
 * (input/box40.inp names 15, 18 with the split around the section given by N CANTILEVER,
 * N BAY, N WEB). */
#define GDR_DECK_MAXPARAM 40

/* Limits of what a deck may be (each an error naming the limit): */
#define GDR_DECK_MAX_LINE (1 << 20)    /* bytes of one line */
#define GDR_DECK_MAX_BYTES (1 << 30)   /* bytes of the deck with all its includes */
#define GDR_DECK_MAX_INCLUDE 16        /* nested *INCLUDE levels */

/* Longest name (set, material, step, vehicle ...) a deck may give, incl. the NUL. */
#define GDR_DECK_NAME_LEN 80

typedef struct gdr_deck_param {
  char *name;  /* upper-cased, trimmed; owned by the deck */
  char *value; /* trimmed, NULL if the parameter has no "=value"; owned by the deck */
  int line;    /* 1-based line the parameter is written on (a keyword line's continuation, in
                * the card's file); 0 = the card's line */
} gdr_deck_param;

typedef struct gdr_deck_line {
  int file;      /* index into deck->files */
  int line;      /* 1-based line number */
  int nfields;   /* comma-separated fields (trailing empty fields after a comma dropped) */
  char **field;  /* trimmed fields; one allocation holding the pointers and the text, owned */
  int comma_end; /* 1 if the line ends with a comma (an *ELEMENT record continues on the next
                  * data line while its element lacks nodes), else 0 */
} gdr_deck_line;

typedef struct gdr_deck_card {
  char *keyword;  /* upper-cased, without '*', internal blanks collapsed ("SHELL SECTION") */
  int file;       /* index into deck->files */
  int line;       /* line of the keyword */
  int nparams;
  gdr_deck_param param[GDR_DECK_MAXPARAM];
  int ndata;
  gdr_deck_line *data; /* data lines; owned */
} gdr_deck_card;

typedef struct gdr_deck {
  int nfiles;
  char **files;  /* paths as opened ([0] = main deck); owned */
  int ncards;
  gdr_deck_card *cards; /* owned */
} gdr_deck;

/* Read and tokenize path (a regular file; includes too). Lines are UTF-8 text: a NUL byte, a
 * control character other than tab (and the CR of CRLF) or, outside comment lines, a byte that
 * is not UTF-8 is an error naming file:line; so are the limits above. Tabs, a UTF-8 byte order
 * mark and a last line without newline are accepted. A keyword line that ends with a comma
 * continues on the next line that is not a comment (Abaqus input syntax). Data lines read from an *INCLUDE file continue the card
 * that precedes the *INCLUDE (the *INCLUDE card itself is not stored). Errors name file:line:
 * unreadable deck or include file (GDR_ERR_IO), empty deck, data before the first keyword,
 * include cycles, more than GDR_DECK_MAXPARAM parameters (GDR_ERR_PARSE).
 * [out] *out owned by the caller, free with gdr_deck_destroy (which sets it to NULL). */
int gdr_deck_read(const char *path, gdr_deck **out);
/* A deck held in memory (size bytes, no NUL needed), named name in messages; *INCLUDE is an
 * error (there is no folder to include from). The same rules and limits as gdr_deck_read. */
int gdr_deck_read_mem(const char *name, const char *data, size_t size, gdr_deck **out);
/* gdr_deck_read with another limit of bytes than GDR_DECK_MAX_BYTES. */
int gdr_deck_read_limited(const char *path, size_t max_bytes, gdr_deck **out);
void gdr_deck_destroy(gdr_deck **deck);

/* Parameter value by (upper-case) name, or NULL if absent / valueless. *present set if given. */
const char *gdr_deck_param_get(const gdr_deck_card *card, const char *name, int *present);

/* Value of a parameter given with a non-empty "=value", else NULL. */
const char *gdr_deck_param_value(const gdr_deck_card *card, const char *name);
/* A numeric parameter: def when absent; a deck error naming file:line when not a finite number. */
int gdr_deck_param_double(const gdr_deck *deck, const gdr_deck_card *card, const char *name,
                          double def, double *out);
/* Upper-cased copy of s (NULL = "") into dst of n bytes, truncated. */
void gdr_deck_upper_copy(char *dst, size_t n, const char *s);

/* Field parsers that report "file:line: *KEYWORD: field k+1: expected ..., got '...'" on error
 * (k is 0-based; a missing or empty field is reported as such). Return 0 or GDR_ERR_PARSE. */
int gdr_deck_field_double(const gdr_deck *deck, const gdr_deck_card *card,
                          const gdr_deck_line *dl, int k, double *out);
int gdr_deck_field_int(const gdr_deck *deck, const gdr_deck_card *card, const gdr_deck_line *dl,
                       int k, int *out);
/* Parse a whole string as double/int; 0 on success, -1 if not a number (no message).
 * Numbers are decimal: [+-]digits[.digits][(e|E|d|D)[+-]digits], Fortran exponents (1.5D3)
 * included; hexadecimal, NaN, infinities and values that overflow are rejected. */
int gdr_parse_double(const char *s, double *out);
int gdr_parse_int(const char *s, int *out);

/* Record a deck error at file:line with the keyword: "file:line: *KEY: <message>" and return
 * GDR_ERR_PARSE. keyword may be NULL ("file:line: <message>"); line <= 0 omits the line. */
int gdr_deck_error(const gdr_deck *deck, int file, int line, const char *keyword,
                   const char *fmt, ...) __attribute__((format(printf, 5, 6)));
/* Warning in the same form. */
void gdr_deck_warn(const gdr_deck *deck, int file, int line, const char *keyword,
                   const char *fmt, ...) __attribute__((format(printf, 5, 6)));

#endif

/* sweep_partial.h — the partial results of a study (*PASSAGE SWEEP, *TRAFFIC) while it runs, so
 * that a run that was stopped resumes where it was (girder run --resume): in DIR.partial/ beside
 * the output directory DIR, written by rank 0 alone,
 *   deck.sha256      the digest of the deck's files (run.c refuses another deck's),
 *   step-<k>.cases   a header line naming girder's version, the record's layout, the deck's
 *                    digest, the step and its number of cases,
 *                    then one record per finished case in case order (8-byte length, bytes),
 *                    flushed as each is added: a record cut short by a kill is not counted,
 *   step-<k>.envelope  the envelope over the first n cases (n, bytes), replaced whole (written
 *                    beside and renamed) after a record when PSG_PARTIAL_ENV_INTERVAL has
 *                    passed since the last; a resumed study takes the cases it covers.
 * The files never stand for results: the output directory is complete only when its run.json is
 * there (run.c), and DIR.partial/ goes when the run is whole. */
#ifndef GIRDER_SWEEP_PARTIAL_H
#define GIRDER_SWEEP_PARTIAL_H

#include <stddef.h>
#include <stdio.h>

typedef struct psg_partial psg_partial;

/* Seconds between two envelopes written (each is 24 bytes a stress row and element surface). */
#define PSG_PARTIAL_ENV_INTERVAL 2.0

/* What a resumed study finds: the records of cases 0 ... n-1 and, with an envelope, the
 * envelope over exactly those cases. */
typedef struct psg_partial_found {
  long n;
  char **rec;  /* n records; owned */
  size_t *len; /* their bytes */
  char *env;   /* the envelope (NULL: none asked or none there); owned */
  size_t envlen;
} psg_partial_found;

/* Rank 0 at the start of study step (from 0) of ncase cases: the partial results under dir
 * (made when missing) for deck digest sha; rec_size: the size of the fixed part of a record
 * (records of another layout are refused). resume 0: they start empty; 1: *found gets the cases
 * already there (envelope: 1 when the study has an envelope, so that only the cases the saved
 * envelope covers are taken), and the records after them are dropped. GDR_ERR_IO, or
 * GDR_ERR_ARG naming the file when it is another deck's or another step's. */
int psg_partial_open(const char *dir, const char *sha, int step, long ncase, size_t rec_size,
                     int resume, int envelope, psg_partial **out, psg_partial_found *found);

/* The record of the next case, flushed to the file. */
int psg_partial_add(psg_partial *p, const void *rec, size_t n);

/* 1 when the envelope is due (the first, or PSG_PARTIAL_ENV_INTERVAL since the last). */
int psg_partial_envelope_due(const psg_partial *p);

/* The envelope over the first ncases cases, in place of the one before. */
int psg_partial_envelope(psg_partial *p, long ncases, const void *env, size_t n);

void psg_partial_close(psg_partial **p);
void psg_partial_found_free(psg_partial_found *f);

#endif

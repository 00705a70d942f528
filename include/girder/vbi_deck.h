/* vbi_deck.h — the VBI keywords of a deck and the VBI step procedures.
 *
 * Model-level keywords (anywhere outside *STEP): *BRIDGE BEAM, *VEHICLE, *ROAD, *TMD.
 * Step procedures (the ext_card of a GDR_STEP_EXTENSION step): *VBI and *VBI SWEEP.
 * Speeds are km/h in the deck and m/s inside. Every card is read through its table
 * (gdr_vbi_keyword_specs); docs/vbi.md documents each form and the limits.
 *
 * A step is computed, written and reported apart, so that a driver decides where files go and
 * what is printed:
 *   gdr_vbi_step *s;
 *   GDR_CALL(gdr_vbi_step_run(deck, card, nthreads, &s));      computes; no file, no output
 *   rc = gdr_vbi_step_write(s, stepdir);                        the step's CSV files
 *   if (rc == 0) gdr_vbi_step_report(s, log);                   the summary (log NULL: none)
 *   gdr_vbi_step_destroy(&s);
 * gdr_vbi_run_step does the four in that order. The FE reader skips the keywords listed by
 * gdr_vbi_keywords(). */
#ifndef GIRDER_VBI_DECK_H
#define GIRDER_VBI_DECK_H

#include <stdio.h>

#include "girder/beam.h"
#include "girder/deck.h"
#include "girder/progress.h"
#include "girder/params.h"
#include "girder/road.h"
#include "girder/vehicle.h"

/* Results of one *VBI or *VBI SWEEP step (opaque): the summary rows of its cases, the history
 * of a *VBI step, and what its summary prints. */
typedef struct gdr_vbi_step gdr_vbi_step;

/* Compute the step whose procedure card is deck->cards[card] (*VBI or *VBI SWEEP). Writes no
 * file and prints nothing. nthreads: workers for the cases of a sweep (0 = 2, at most
 * GDR_THREADS_MAX of threads.h); results do not depend on it. progress (may be NULL): a
 * sweep's cases as they finish. [in] deck borrowed, only during
 * the call. [out] *out: a new step owned by the caller (gdr_vbi_step_destroy), NULL on failure.
 * Deck errors name file:line (GDR_ERR_PARSE); a case that fails is named with its card (for a
 * sweep "sweep case N (v km/h, road, seed, mass factor, damping, headway) failed"), the run's
 * own message beneath, and keeps a numerical status (GDR_ERR_NUMERIC for a result that is not
 * finite, GDR_ERR_SINGULAR). */
int gdr_vbi_step_run(const gdr_deck *deck, int card, int nthreads, gdr_progress *progress,
                     gdr_vbi_step **out);

/* Write the step's files into stepdir, which must exist: history.csv and summary.csv (*VBI),
 * or sweep.csv, sweep_stats.csv and summary.csv (*VBI SWEEP); each appears under its final
 * name only when complete (csv.h). [in] s, stepdir borrowed. GDR_ERR_IO names the path. */
int gdr_vbi_step_write(const gdr_vbi_step *s, const char *stepdir);

/* Print the step's human summary to log (bridge frequencies and resonance speeds, maxima and
 * DAFs, contact events, design-code factors); log == NULL prints nothing. [in] s borrowed. */
void gdr_vbi_step_report(const gdr_vbi_step *s, FILE *log);

/* Free a step of gdr_vbi_step_run and set *s to NULL; accepts NULL and *s == NULL. */
void gdr_vbi_step_destroy(gdr_vbi_step **s);

typedef struct gdr_vbi_options {
  int nthreads;  /* worker threads for sweeps (0 = 2) [-] */
  FILE *out;     /* human summary stream, NULL = no summary [-] */
} gdr_vbi_options;

/* NULL-terminated list of the keywords this module reads (upper case, without '*'). */
const char *const *gdr_vbi_keywords(void);

/* The tables of those keywords, in the same order, ended by an entry with a NULL name: every
 * parameter with its kind, limits, unit, default and a line of documentation, the data lines
 * with their units and limits, one line of summary (params.h). Every card is read through its
 * table, so these are also the keyword reference. */
const gdr_keyword_spec *gdr_vbi_keyword_specs(void);

/* 1 if keyword (upper case, no '*') is a VBI step procedure (*VBI, *VBI SWEEP). */
int gdr_vbi_is_step_keyword(const char *keyword);

/* Run the VBI step of deck->cards[card]: gdr_vbi_step_run, gdr_vbi_step_write into stepdir
 * (which must exist), then gdr_vbi_step_report to opt->out. opt may be NULL (2 threads, no
 * summary). Nothing is written when the deck is wrong. */
int gdr_vbi_run_step(const gdr_deck *deck, int card, const char *stepdir,
                     const gdr_vbi_options *opt);

/* The *BRIDGE BEAM called name (any case) as the deck defines it, e.g. one whose properties
 * come from the *BOX GIRDER card (SECTION=BOX). [out] *out. GDR_ERR_PARSE on a deck error,
 * GDR_ERR_ARG when there is no beam of that name. */
int gdr_vbi_deck_beam(const gdr_deck *deck, const char *name, gdr_beam *out);

/* The *ROAD called name (any case) as the deck defines it, made for the stretch x0 ... x0 +
 * length [m] (an ISO realisation covers it; gdr_vbi_road_extent of vbi.h gives a case's). For
 * other modules that drive vehicles over the deck's roads, so that *ROAD has one reader.
 * [out] *out owns its samples (gdr_road_free). GDR_ERR_PARSE on a deck error (file:line),
 * GDR_ERR_ARG when there is no road of that name. */
int gdr_vbi_deck_road(const gdr_deck *deck, const char *name, double x0, double length,
                      gdr_road *out);

/* The vehicle defined by the *VEHICLE card deck->cards[card] (errors name file:line). */
int gdr_vbi_deck_vehicle(const gdr_deck *deck, int card, gdr_vehicle *v);

/* The quantity of a sweep's data line (its first field, read by key: *q the word's index), a
 * deck error at the line when an earlier line gave it; seen[q] then holds this line. */
int gdr_sweep_line_key(const gdr_deck *d, const gdr_deck_card *c, const gdr_deck_line *dl,
                       const gdr_param_spec *key, int *seen, int *q);

/* A sweep's data line `QUANTITY, values ...` (the form *VBI SWEEP and *PASSAGE SWEEP share): the
 * values after the first field, each read by f, into v (1 ... max of them, else a deck error at
 * the line); *n of them. */
int gdr_sweep_line_values(const gdr_deck *d, const gdr_deck_card *c, const gdr_deck_line *dl,
                          const gdr_param_spec *f, int max, gdr_param_value *v, int *n);

/* The values of a SPEED line, from, to, step [km/h] or one speed, expanded into speed (at most
 * max, else a deck error at the line) [km/h]; *count of them. */
int gdr_sweep_speeds(const gdr_deck *d, const gdr_deck_card *c, const gdr_deck_line *dl,
                     const gdr_param_value *pv, int n, int max, double *speed, int *count);

/* Check every VBI card of the deck without running anything: the definitions (*BRIDGE BEAM,
 * *VEHICLE, *ROAD with its profile file, *TMD; names unique per keyword, outside *STEP), and
 * every *VBI / *VBI SWEEP card as its step will read it (inside a step, one a step), its
 * cases' number, steps and time step included. Errors name file:line (GDR_ERR_PARSE). */
int gdr_vbi_check_deck(const gdr_deck *deck);

#endif

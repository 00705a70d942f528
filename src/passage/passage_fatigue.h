/* passage_fatigue.h — fatigue damage of a passage (passage_fatigue.c): the rows the envelope
 * counts, the per-tile rainflow counters it drives, the element monitors' counts. */
#ifndef GIRDER_PASSAGE_FATIGUE_H
#define GIRDER_PASSAGE_FATIGUE_H

#include "girder/fatigue.h"
#include "girder/modalstress.h"
#include "girder/rainflow.h"
#include "passage_internal.h"

#define PSG_FAT_P1 6     /* COMPONENT=P1 */
#define PSG_FAT_SMISES 7 /* COMPONENT=SMISES */

/* The name of the stress comp counts ("sxx" ... "sxz", "p1", "smises"), and how many surfaces
 * of each element of the set fa counts. */
const char *psg_fatigue_comp_name(int comp);
int psg_fatigue_nsurf(const psg_fatigue *fa);

/* What fa will count, one line indented by `indent` blanks (nothing without *FATIGUE). */
void psg_fatigue_describe(const gdr_model *m, const psg_fatigue *fa, int indent, FILE *o);

/* The stress *FATIGUE counts from an element surface's tensor s (XX YY ZZ XY YZ XZ) [Pa]. */
double psg_fat_value(int comp, const double s[6]);

/* The counted element surfaces of *FATIGUE's set into r (fat_elem, fat_surf, zeroed fat_damage
 * and fat_cycles: every element of the set, each counted surface) and *slot: for a tensor
 * component the slot of each live row (ms->nlive), for P1 and SMISES of each element surface
 * (ms->nrow / 6); -1 for one not counted; malloc'd, NULL without a set. */
int psg_fatigue_rows(const gdr_model *m, const psg_spec *sp, const gdr_modalstress *ms,
                     psg_result *r, int **slot);

/* The rainflow counters of one envelope worker: one per row of a tile, each on its own stack
 * (grown as the history needs it), and the cycles closed by the latest block. */
typedef struct psg_fat_tile {
  int rows;          /* room: rows of the largest tile [-] */
  int by_group;      /* 1: the items are element surfaces (P1, SMISES), 0: live rows [-] */
  int comp;          /* the counted stress (psg_fatigue.comp) [-] */
  const gdr_modalstress *ms; /* the rows (by_group: the live row of each component) [-] */
  int l0, g0;        /* the tile's first live row and first element surface [-] */
  int rb;            /* items of the current tile: its live rows, or its element surfaces [-] */
  int nactive;       /* of them counted [-] */
  int *slot;         /* rb: the counted row of each, -1 for none [-] */
  gdr_rainflow *rf;  /* rows: counters [-] */
  double **stack;    /* rows: their stacks (NULL until the row is fed) [Pa] */
  double *x;         /* a row's block of samples [Pa] */
  gdr_cycles cyc;    /* cycles closed by one feed [Pa] */
  long cyc_cap;      /* [-] */
} psg_fat_tile;

int psg_fat_tile_alloc(psg_fat_tile *ft, int rows, int steps);
void psg_fat_tile_free(psg_fat_tile *ft);
/* A new tile: rb live rows from l0, ng element surfaces from g0; slot as psg_fatigue_rows gave. */
void psg_fat_tile_begin(psg_fat_tile *ft, const int *slot, const psg_fatigue *fa,
                        const gdr_modalstress *ms, int l0, int rb, int g0, int ng);
/* The tile's stresses of tb steps (C: its rb live rows x tb, column per step) fed to the
 * counted items; the cycles they close added to r->fat_damage and r->fat_cycles. */
int psg_fat_tile_feed(psg_fat_tile *ft, const gdr_sn_curve *curve, const double *C, int rb,
                      int tb, psg_result *r);
/* The end of the history: each counted row's residue as half cycles, into r. */
int psg_fat_tile_finish(psg_fat_tile *ft, const gdr_sn_curve *curve, psg_result *r);

/* Every element monitor's component history of r->mon (column mon_col[k] + the component) counted
 * whole: r->mon_cycles, r->mon_damage. */
int psg_fatigue_monitors(const psg_spec *sp, const int *mon_col, psg_result *r);

/* The damage scaled to the design life (DESIGN LIFE x LORRIES PER YEAR crossings), or the
 * damage itself without a design life. */
double psg_fatigue_life(const psg_fatigue *fa, double damage);

void psg_fatigue_result_free(psg_result *r);

/* fatigue_output.c: the step's fatigue files into dir (nothing without *FATIGUE); the mesh as
 * the other VTU files of the step have it */
int psg_fatigue_write(const char *dir, const gdr_model *m, const psg_spec *sp,
                      const psg_result *r, const double *xyz, const int *conn, const int *eid);
/* The counted element surfaces of r worst first (by damage, then by slot): nfat slots, malloc'd
 * (NULL: out of memory). */
long *psg_fatigue_worst_order(const psg_result *r);
/* its lines of the printed summary */
void psg_fatigue_report(const gdr_model *m, const psg_spec *sp, const psg_result *r, FILE *log);

#endif

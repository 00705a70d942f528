/* passage_sweep.h — a *PASSAGE step with a *PASSAGE SWEEP: its crossings on one set-up
 * (passage_sweep.c) and its files and printed summary (sweep_output.c). */
#ifndef GIRDER_PASSAGE_SWEEP_H
#define GIRDER_PASSAGE_SWEEP_H

#include <stdio.h>

#include "passage_internal.h"
#include "passage_work.h"

/* Every case of sp->sweep crossed on the set-up in w and r (psg_setup done), folded in case
 * order: *out their rows; r then holds the envelope over the cases (time indices: the cases)
 * and, with *FATIGUE, the damage and cycles summed over them. In girder-mpi each rank crosses
 * its cases and rank 0 alone holds the rows and the sums afterwards. With w->study->partial
 * the cases are saved there as they are folded and, with resume, those found there are taken
 * (sweep_partial.h). Collective in girder-mpi; an error names the case, on every rank. */
int psg_sweep_run(const gdr_model *m, const psg_spec *sp, const gdr_modal_result *modes, work *w,
                  psg_result *r, psg_sweep_result **out);
void psg_sweep_result_free(psg_sweep_result **sw);

/* sweep.csv, sweep_stats.csv and extremes.csv (the extremes over the cases) into dir. */
int psg_sweep_write(const char *dir, const gdr_model *m, const psg_spec *sp, const psg_result *r,
                    const psg_sweep_result *sw);

/* The sweep's lines of the printed summary. */
void psg_sweep_report(const gdr_model *m, const psg_spec *sp, const psg_result *r,
                      const psg_sweep_result *sw, FILE *log);

#endif

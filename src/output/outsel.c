/* outsel.c — a step's output requests resolved to what each of its files holds (outsel.h). */
#include "girder/outsel.h"

#include <stdlib.h>
#include <string.h>

#include "girder/error.h"

void gdr_outsel_all(gdr_outsel *sel)
{
  memset(sel, 0, sizeof *sel);
  for (int d = 0; d < GDR_OUT_NDEST; d++) {
    for (int k = 0; k < GDR_OUT_NKEYS; k++) {
      sel->on[d][k] = 1;
    }
  }
  sel->beams_on = 1;
}

void gdr_outsel_free(gdr_outsel *sel)
{
  for (int d = 0; d < GDR_OUT_NDEST; d++) {
    for (int k = 0; k < GDR_OUT_NKEYS; k++) {
      free(sel->mask[d][k]);
      sel->mask[d][k] = NULL;
    }
  }
  free(sel->beam);
  sel->beam = NULL;
}

/* Request q's members added to key k's mask of its destination (a whole-model request drops
 * the mask: everything). */
static int add_members(const gdr_model *m, const gdr_outreq *q, int k, gdr_outsel *sel,
                       unsigned char *whole)
{
  const int d = q->dest;
  if (q->set < 0) {
    whole[d * GDR_OUT_NKEYS + k] = 1;
    return 0;
  }
  const gdr_set *set = q->elements ? &m->elsets[q->set] : &m->nsets[q->set];
  const int n = q->elements ? m->nelems : m->nnodes;
  if (!sel->mask[d][k]) {
    sel->mask[d][k] = calloc((size_t)n + 1, 1);
    GDR_CHECK(sel->mask[d][k], GDR_ERR_NOMEM, "out of memory for the output requests");
  }
  for (int i = 0; i < set->n; i++) {
    sel->mask[d][k][set->item[i]] = 1;
  }
  return 0;
}

/* The beams whose section forces are written: every one without element requests, else those
 * of the requests on sets of beams (none when there are none). */
static int beam_selection(const gdr_model *m, const gdr_step *st, gdr_outsel *sel)
{
  int elements = 0, onbeams = 0;
  for (int i = 0; i < st->nreq; i++) {
    elements |= st->req[i].elements;
    onbeams |= st->req[i].dset >= 0 && st->req[i].frequency != 0;
  }
  sel->beams_on = !elements || onbeams;
  if (!elements || !onbeams) {
    return 0;
  }
  sel->beam = calloc((size_t)m->ndiscrete + 1, 1);
  GDR_CHECK(sel->beam, GDR_ERR_NOMEM, "out of memory for the output requests");
  for (int i = 0; i < st->nreq; i++) {
    const gdr_outreq *q = &st->req[i];
    if (q->dset < 0 || q->frequency == 0) {
      continue;
    }
    for (int j = 0; j < m->dsets[q->dset].n; j++) {
      sel->beam[m->dsets[q->dset].item[j]] = 1;
    }
  }
  return 0;
}

int gdr_outsel_build(const gdr_model *m, const gdr_step *st, gdr_outsel *sel)
{
  gdr_outsel_all(sel);
  for (int i = 0; i < st->nreq; i++) {
    sel->given[st->req[i].dest][st->req[i].elements] = 1;
  }
  unsigned char whole[GDR_OUT_NDEST * GDR_OUT_NKEYS];
  memset(whole, 0, sizeof whole);
  for (int d = 0; d < GDR_OUT_NDEST; d++) {
    for (int k = 0; k < GDR_OUT_NKEYS; k++) {
      sel->on[d][k] = !sel->given[d][gdr_out_key_on_elements(k)];
    }
  }
  int rc = 0;
  for (int i = 0; i < st->nreq && rc == 0; i++) {
    const gdr_outreq *q = &st->req[i];
    for (int k = 0; k < GDR_OUT_NKEYS && rc == 0; k++) {
      if (!((q->keys >> k) & 1u) || q->frequency == 0) {
        continue;
      }
      sel->on[q->dest][k] = 1;
      rc = add_members(m, q, k, sel, whole);
    }
  }
  for (int d = 0; d < GDR_OUT_NDEST; d++) {
    for (int k = 0; k < GDR_OUT_NKEYS; k++) {
      if (whole[d * GDR_OUT_NKEYS + k]) {
        free(sel->mask[d][k]);
        sel->mask[d][k] = NULL;
      }
    }
  }
  if (rc == 0) {
    rc = beam_selection(m, st, sel);
  }
  if (rc < 0) {
    gdr_outsel_free(sel);
  }
  return rc;
}

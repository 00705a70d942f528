/* supersolve.h — triangular solves with a supernodal L L' factor, on the factor's arrays alone
 * (no CHOLMOD types: factor.c hands them over), with the supernodal elimination tree split
 * between workers so that each streams its own part of L.
 *
 * Layout (CHOLMOD's supernodal factor, the CHOLMOD 3.0 user guide): supernode s holds columns
 * super[s] .. super[s+1]-1; its row indices are rows[pi[s] .. pi[s+1]) (its own columns first,
 * then the rows below, increasing), its values x[px[s] ..], column-major with leading
 * dimension pi[s+1]-pi[s]. */
#ifndef GIRDER_SUPERSOLVE_H
#define GIRDER_SUPERSOLVE_H

#include <stddef.h>

typedef struct gdr_ss_factor {
  size_t n, nsuper, maxesize; /* equations, supernodes, most rows below a diagonal block */
  const long *super, *pi, *px, *rows;
  const double *x;
} gdr_ss_factor;

/* The split of the tree into GDR_SS_PARTS subtree sets and the top (the supernodes above
 * them), with the workspaces of a solve. The split depends on the factor alone, so a solve
 * gives the same digits on any number of threads. */
#define GDR_SS_PARTS 2
typedef struct gdr_ss_plan gdr_ss_plan;

int gdr_ss_plan_create(const gdr_ss_factor *L, gdr_ss_plan **out);
void gdr_ss_plan_destroy(gdr_ss_plan **p);

/* Make room in the plan's workspaces for solves of up to nc columns (not thread-safe). */
int gdr_ss_plan_reserve(gdr_ss_plan *p, int nc, size_t maxesize);

/* L L' X = Y in place for the nc columns of Y (n x nc, leading dimension n, in the factor's
 * order: the caller permutes), the parts on up to nthreads threads; L the factor the plan was
 * made for (its values may have changed since). nc <= the reserved width. */
int gdr_ss_solve(const gdr_ss_factor *L, gdr_ss_plan *p, double *Y, int nc, int nthreads);

/* L Y = Y in place on one thread, past every supernode whose rows are zero in every column
 * (a load reaches only the supernodes on its path to the root). W: maxesize x nc doubles. */
void gdr_ss_lsolve_sparse(const gdr_ss_factor *L, double *Y, int nc, double *W);

#endif

/* quadratic.h — a 4-node shell mesh made quadratic: every quad of a range becomes an S8R with a
 * node at the middle of each of its edges (shared between the quads on the edge), and a node set
 * that holds both ends of an edge takes its midside node too (a line or a region of nodes stays
 * the same line or region). The midside nodes lie on the straight edges: the S8R mesh has the
 * 4-node mesh's faceted geometry. */
#ifndef GIRDER_QUADRATIC_H
#define GIRDER_QUADRATIC_H

#include "girder/model.h"

/* Elements e0 ... nelems - 1 (4-node quads, or S8R records whose corners alone are set;
 * GDR_ERR_ARG for another type) made S8R; the node sets ns0 ... nnsets - 1 extended. The new
 * nodes take the ids after the model's largest, ordered by their edges' end nodes. The id maps
 * are rebuilt. On GDR_ERR_NOMEM the model is incomplete (a failed generation). */
int gdr_mesh_quadratic(gdr_model *model, int e0, int ns0);

#endif

/* dist.h — the cases of a study over the ranks of an MPI job (girder-mpi) or, in girder and the
 * library, over the one process (rank 0 of 1). Case k belongs to rank k mod size; every rank
 * runs the deck, rank 0 alone writes files and folds the other ranks' case results in case order,
 * so that the files do not depend on the number of ranks (docs/cluster.md, "Studies over MPI").
 *
 * Failures: every rank reaches the same agreement points (gdr_dist_agree) in the same order, and
 * a failure on one rank becomes the same failure, with the failing rank's message, on all of
 * them; a failure of the transfer itself ends the job (gdr_dist_abort). */
#ifndef GIRDER_DIST_H
#define GIRDER_DIST_H

#include <stddef.h>

/* This process's rank and the ranks of the job that share its studies (0 and 1 outside MPI). */
int gdr_dist_rank(void);
int gdr_dist_size(void);

/* Collective: rc of every rank compared. 0 when every rank had 0; otherwise the status of the
 * lowest failing rank, whose error chain (its messages) replaces the chain of every other rank,
 * so that rank 0 prints the failing rank's message. */
int gdr_dist_agree(int rc);

/* Rank r > 0: n bytes to rank 0 (a size, then the bytes). Rank 0: the next message from rank
 * `from` into a new buffer *buf (free) of *n bytes. Point to point in the order both sides
 * agree on (each rank sends its cases in case order). A transfer that fails ends the job. */
int gdr_dist_send(const void *buf, size_t n);
int gdr_dist_recv(int from, void **buf, size_t *n);

/* Rank r > 0: buf (n bytes, from malloc; this layer frees it) on its way to rank 0 without
 * waiting for rank 0 to take it, received there by gdr_dist_recv in the order posted;
 * gdr_dist_wait_posted waits until every posted message has gone. */
int gdr_dist_post(void *buf, size_t n);
int gdr_dist_wait_posted(void);

/* Rank 0: 1 and the sender in *from when a message is waiting, else 0. */
int gdr_dist_probe(int *from);

/* Collective: *v of rank 0 on every rank; v of every rank into all[rank] on rank 0 (all: size
 * entries there, unused elsewhere). */
int gdr_dist_bcast_long(long *v);
int gdr_dist_gather_long(long v, long *all);

/* Collective: every rank waits for the others (girder-mpi's ranks before they exit, so that
 * rank 0 has printed a failure before the job ends). */
void gdr_dist_barrier(void);

/* The error chain printed with the rank, and the job ended (a failure that leaves the ranks
 * out of step); a plain return outside MPI. */
void gdr_dist_abort(int rc);

/* From here on this process studies alone (rank 0 of 1): the ranks serve the distributed
 * frequency solve instead (a deck with SOLVER=SLEPC). */
void gdr_dist_set_alone(void);

#endif

/* dist.c — dist.h in girder and the library: one process, rank 0 of 1. girder-mpi links
 * dist_mpi.c in its place. */
#include "girder/dist.h"

#include <stdlib.h>

#include "girder/error.h"

int gdr_dist_rank(void) { return 0; }

int gdr_dist_size(void) { return 1; }

int gdr_dist_agree(int rc) { return rc; }

int gdr_dist_send(const void *buf, size_t n)
{
  (void)buf;
  (void)n;
  GDR_CHECK(0, GDR_ERR_UNSUPPORTED, "no MPI in this build: nothing to send to rank 0");
  return 0;
}

int gdr_dist_recv(int from, void **buf, size_t *n)
{
  *buf = NULL;
  *n = 0;
  GDR_CHECK(0, GDR_ERR_UNSUPPORTED, "no MPI in this build: no rank %d to receive from", from);
  return 0;
}

void gdr_dist_abort(int rc) { (void)rc; }

void gdr_dist_set_alone(void) {}

int gdr_dist_post(void *buf, size_t n)
{
  (void)n;
  free(buf);
  GDR_CHECK(0, GDR_ERR_UNSUPPORTED, "no MPI in this build: nothing to send to rank 0");
  return 0;
}

int gdr_dist_wait_posted(void) { return 0; }

int gdr_dist_probe(int *from)
{
  *from = 0;
  return 0;
}

int gdr_dist_bcast_long(long *v)
{
  (void)v;
  return 0;
}

int gdr_dist_gather_long(long v, long *all)
{
  all[0] = v;
  return 0;
}

void gdr_dist_barrier(void) {}

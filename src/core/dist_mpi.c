/* dist_mpi.c — dist.h over MPI_COMM_WORLD, in girder-mpi (in place of dist.c). MPI is started
 * by gdr_slepc_init (eigen_slepc.c) before the deck is read; without it this is one process.
 * A rank that waits for the others (the agreement after its cases, the last records) does not
 * spin on a core as MPI's blocking calls do, but tests its request and sleeps between tests
 * (DIST_POLL_NS), so that the ranks still crossing have the cores. */
#include <mpi.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "girder/dist.h"
#include "girder/error.h"

static int alone;

#define DIST_POLL_NS 200000L /* between two tests of a request that is not done [ns] */

#define WIRE_FUNC 64  /* bytes of a function's name sent with an error entry */
#define WIRE_FILE 160 /* bytes of a source file's name */

/* The error chain as it crosses ranks: codes, lines, messages, and the function and source file
 * of every entry by their text (the entries' pointers are addresses of the sending process). */
typedef struct wire_chain {
  int code, n;
  struct {
    int code, line;
    char func[WIRE_FUNC];
    char file[WIRE_FILE];
    char msg[GDR_ERROR_LEN];
  } e[GDR_ERROR_DEPTH];
} wire_chain;

/* The names of the entries another rank's chain put on this one, its function marked with its
 * rank ("rank 1: fn", printed "rank 1: fn() at src/x.c:12" by --trace): error entries hold
 * static strings; the next failed agreement, which clears the chain first, reuses them. */
static char wire_func[GDR_ERROR_DEPTH][WIRE_FUNC + 24];
static char wire_file[GDR_ERROR_DEPTH][WIRE_FILE];

static int started(void)
{
  int on = 0, off = 0;
  MPI_Initialized(&on);
  if (on) {
    MPI_Finalized(&off);
  }
  return on && !off && !alone;
}

int gdr_dist_rank(void)
{
  int r = 0;
  if (started()) {
    MPI_Comm_rank(MPI_COMM_WORLD, &r);
  }
  return r;
}

int gdr_dist_size(void)
{
  int s = 1;
  if (started()) {
    MPI_Comm_size(MPI_COMM_WORLD, &s);
  }
  return s;
}

void gdr_dist_set_alone(void) { alone = 1; }

void gdr_dist_abort(int rc)
{
  if (gdr_dist_size() == 1) {
    return;
  }
  fprintf(stderr, "girder: rank %d: ", gdr_dist_rank());
  gdr_error_print(stderr);
  fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, rc == GDR_ERR_NUMERIC || rc == GDR_ERR_SINGULAR ||
                                    rc == GDR_ERR_NOT_CONVERGED ? 2 : 1);
}

/* a failed MPI call: the job cannot stay in step */
static void mpi_failed(const char *what)
{
  gdr_error_push(GDR_ERR_IO, __func__, __FILE__, __LINE__, "MPI: %s failed", what);
  gdr_dist_abort(GDR_ERR_IO);
  exit(1);
}

/* until the n requests r are done, testing them every DIST_POLL_NS */
static void wait_idle(int n, MPI_Request *r, const char *what)
{
  const struct timespec pause = {0, DIST_POLL_NS};
  for (;;) {
    int done = 0;
    if (MPI_Testall(n, r, &done, MPI_STATUSES_IGNORE) != MPI_SUCCESS) {
      mpi_failed(what);
    }
    if (done) {
      return;
    }
    nanosleep(&pause, NULL);
  }
}

int gdr_dist_agree(int rc)
{
  const int size = gdr_dist_size(), rank = gdr_dist_rank();
  if (size == 1) {
    return rc;
  }
  int mine = rc < 0 ? rank : size, first = size;
  MPI_Request req;
  if (MPI_Iallreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD, &req) != MPI_SUCCESS) {
    mpi_failed("the agreement on a step's status");
  }
  wait_idle(1, &req, "the agreement on a step's status");
  if (first == size) {
    return 0;
  }
  wire_chain *w = calloc(1, sizeof *w);
  if (!w) {
    gdr_error_push(GDR_ERR_NOMEM, __func__, __FILE__, __LINE__, "out of memory");
    gdr_dist_abort(GDR_ERR_NOMEM);
    exit(1);
  }
  if (rank == first) {
    gdr_error_chain c;
    gdr_error_save(&c); /* which empties the chain: put back */
    gdr_error_restore(&c);
    w->code = rc;
    w->n = c.n;
    for (int i = 0; i < c.n; i++) {
      w->e[i].code = c.entry[i].code;
      w->e[i].line = c.entry[i].line;
      snprintf(w->e[i].func, sizeof w->e[i].func, "%s", c.entry[i].func ? c.entry[i].func : "?");
      snprintf(w->e[i].file, sizeof w->e[i].file, "%s", c.entry[i].file ? c.entry[i].file : "?");
      memcpy(w->e[i].msg, c.entry[i].msg, sizeof w->e[i].msg);
    }
  }
  if (MPI_Bcast(w, (int)sizeof *w, MPI_BYTE, first, MPI_COMM_WORLD) != MPI_SUCCESS) {
    mpi_failed("the broadcast of a failing rank's message");
  }
  const int code = w->code;
  if (rank != first) {
    gdr_error_clear();
    for (int i = 0; i < w->n; i++) {
      snprintf(wire_func[i], sizeof wire_func[i], "rank %d: %s", first, w->e[i].func);
      snprintf(wire_file[i], sizeof wire_file[i], "%s", w->e[i].file);
      if (w->e[i].msg[0]) {
        gdr_error_push(w->e[i].code, wire_func[i], wire_file[i], w->e[i].line, "%s",
                       w->e[i].msg);
      } else {
        gdr_error_frame(w->e[i].code, wire_func[i], wire_file[i], w->e[i].line);
      }
    }
  }
  free(w);
  return code;
}

int gdr_dist_send(const void *buf, size_t n)
{
  uint64_t len = n;
  if (MPI_Send(&len, 1, MPI_UINT64_T, 0, 1, MPI_COMM_WORLD) != MPI_SUCCESS) {
    mpi_failed("a case's size to rank 0");
  }
  for (size_t off = 0; off < n;) { /* in pieces below INT_MAX bytes */
    const size_t piece = n - off < (size_t)1 << 30 ? n - off : (size_t)1 << 30;
    if (MPI_Send((const char *)buf + off, (int)piece, MPI_BYTE, 0, 2, MPI_COMM_WORLD) !=
        MPI_SUCCESS) {
      mpi_failed("a case's results to rank 0");
    }
    off += piece;
  }
  return 0;
}

int gdr_dist_recv(int from, void **buf, size_t *n)
{
  uint64_t len = 0;
  *buf = NULL;
  *n = 0;
  MPI_Request req;
  if (MPI_Irecv(&len, 1, MPI_UINT64_T, from, 1, MPI_COMM_WORLD, &req) != MPI_SUCCESS) {
    mpi_failed("a case's size from a rank");
  }
  wait_idle(1, &req, "a case's size from a rank");
  char *p = malloc((size_t)len + 1);
  if (!p) {
    gdr_error_push(GDR_ERR_NOMEM, __func__, __FILE__, __LINE__,
                   "out of memory for %llu bytes of rank %d's cases", (unsigned long long)len,
                   from);
    gdr_dist_abort(GDR_ERR_NOMEM);
    exit(1);
  }
  for (size_t off = 0; off < len;) {
    const size_t piece = len - off < (size_t)1 << 30 ? len - off : (size_t)1 << 30;
    if (MPI_Recv(p + off, (int)piece, MPI_BYTE, from, 2, MPI_COMM_WORLD, MPI_STATUS_IGNORE) !=
        MPI_SUCCESS) {
      mpi_failed("a case's results from a rank");
    }
    off += piece;
  }
  *buf = p;
  *n = (size_t)len;
  return 0;
}

/* the messages a rank has posted and not yet seen go */
typedef struct posted {
  uint64_t len;
  void *buf;
  MPI_Request req[2];
} posted;

static posted *post_q;
static long post_n, post_cap;

/* the posted messages that have gone, freed (all: wait for every one) */
static void post_reap(int all)
{
  long kept = 0;
  for (long i = 0; i < post_n; i++) {
    int done = 0;
    if (all) {
      wait_idle(2, post_q[i].req, "a case's results to rank 0");
      done = 1;
    } else if (MPI_Testall(2, post_q[i].req, &done, MPI_STATUSES_IGNORE) != MPI_SUCCESS) {
      mpi_failed("a case's results to rank 0");
    }
    if (done) {
      free(post_q[i].buf);
    } else {
      post_q[kept++] = post_q[i];
    }
  }
  post_n = kept;
}

int gdr_dist_post(void *buf, size_t n)
{
  GDR_CHECK(n < ((size_t)1 << 31), GDR_ERR_ARG, "a case's results of %zu bytes: too large for "
            "one message", n);
  post_reap(0);
  if (post_n == post_cap) {
    long cap = 2 * post_cap + 16;
    posted *q = realloc(post_q, sizeof *q * (size_t)cap);
    if (!q) {
      free(buf);
      GDR_CHECK(0, GDR_ERR_NOMEM, "out of memory for the cases on their way to rank 0");
    }
    post_q = q;
    post_cap = cap;
  }
  posted *m = &post_q[post_n++];
  m->len = n;
  m->buf = buf;
  if (MPI_Isend(&m->len, 1, MPI_UINT64_T, 0, 1, MPI_COMM_WORLD, &m->req[0]) != MPI_SUCCESS ||
      MPI_Isend(buf, (int)n, MPI_BYTE, 0, 2, MPI_COMM_WORLD, &m->req[1]) != MPI_SUCCESS) {
    mpi_failed("a case's results to rank 0");
  }
  return 0;
}

int gdr_dist_wait_posted(void)
{
  post_reap(1);
  free(post_q);
  post_q = NULL;
  post_n = post_cap = 0;
  return 0;
}

int gdr_dist_probe(int *from)
{
  int flag = 0;
  MPI_Status st;
  *from = 0;
  if (MPI_Iprobe(MPI_ANY_SOURCE, 1, MPI_COMM_WORLD, &flag, &st) != MPI_SUCCESS) {
    mpi_failed("a look for the other ranks' cases");
  }
  if (flag) {
    *from = st.MPI_SOURCE;
  }
  return flag;
}

int gdr_dist_bcast_long(long *v)
{
  if (gdr_dist_size() > 1 && MPI_Bcast(v, 1, MPI_LONG, 0, MPI_COMM_WORLD) != MPI_SUCCESS) {
    mpi_failed("a broadcast from rank 0");
  }
  return 0;
}

int gdr_dist_gather_long(long v, long *all)
{
  if (gdr_dist_size() == 1) {
    all[0] = v;
    return 0;
  }
  if (MPI_Gather(&v, 1, MPI_LONG, all, 1, MPI_LONG, 0, MPI_COMM_WORLD) != MPI_SUCCESS) {
    mpi_failed("a gather on rank 0");
  }
  return 0;
}

void gdr_dist_barrier(void)
{
  MPI_Request req;
  if (gdr_dist_size() == 1) {
    return;
  }
  if (MPI_Ibarrier(MPI_COMM_WORLD, &req) != MPI_SUCCESS) {
    mpi_failed("the barrier before the end");
  }
  wait_idle(1, &req, "the barrier before the end");
}

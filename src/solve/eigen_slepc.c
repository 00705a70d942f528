/* eigen_slepc.c — the distributed frequency solve of eigen_slepc.h: METIS on the node graph,
 * each rank's rows of K and M assembled from the elements that touch its nodes (PETSc MPIAIJ),
 * Krylov-Schur with shift-and-invert on a MUMPS Cholesky factor (SLEPc Users Manual, ch. 2-3;
 * MUMPS 5.5 Users' guide for the ICNTL / INFOG entries), modes gathered on rank 0.
 *
 * Why so:
 *  - the rows of a rank are assembled by that rank from every element touching one of its
 *    nodes, boundary elements on both sides: no entry is sent between ranks at assembly, and
 *    preallocation is exact from the local elements alone;
 *  - equations are numbered part by part (each rank owns a contiguous range, as PETSc wants),
 *    node by node within a part; the permutation to girder's equation order is kept on rank 0
 *    only, which scatters start vectors and gathers modes through it, so the start vector, and
 *    with it the Krylov space, is the same for any number of ranks;
 *  - MUMPS orders with METIS (ICNTL(7) = 5) rather than its automatic choice, so that the
 *    factor, and the last digits, do not change with what the automatic choice sees. */
#include "girder/eigen_slepc.h"

#include <math.h>
#include <metis.h>
#include <petscmat.h>
#include <slepceps.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "girder/assembly.h"
#include "girder/error.h"
#include "girder/memory.h"
#include "girder/shell.h"
#include "girder/timing.h"
#include "girder/units.h"

/* Auto shift after a failed factorisation of K, as the serial path's (eigen.c). */
#define SLP_TAU 1e-6
#define SLP_TOL_DEFAULT 1e-10
#define SLP_MAXITER 300
/* Denominator switch for rigid-body residuals (eigen.h). */
#define SLP_RIGID_REL 1e-8
#define NDOF GDR_SHELL_MAXDOF /* the element layout: 8 nodes x 6, the nodes past an element's own
                              * padded (eq -1, zero matrix entries) */

enum { CMD_QUIT = 0, CMD_SOLVE = 1 };

/* One element as a rank needs it: everything to compute K_e, M_e and put them in place. */
typedef struct slp_elem {
  int type;
  int nn;        /* nodes: 4, 3 for an S3, 8 for an S8R (node[nn..] repeat node[0], their eq
                    -1) */
  int node[GDR_ELEM_MAXNODES]; /* model node indices (for the adjacency of the preallocation) */
  int eq[NDOF];  /* equation in the part-by-part numbering, -1 where prescribed */
  int counted;   /* 1 on exactly one rank: its share of the total mass */
  double X[GDR_ELEM_MAXNODES][3];
  gdr_shell_props p;
} slp_elem;

/* What rank 0 broadcasts before a solve. */
typedef struct slp_params {
  int nev, ncv, maxiter, lumped, sigma_mode;
  int N;          /* equations */
  int nnodes;     /* nodes of the model (adjacency arrays are indexed by node) */
  double tol, sigma, f_min;
} slp_params;

/* A rank's part of the problem. */
typedef struct slp_part {
  int lo, hi;        /* owned equations [lo, hi) */
  int nel;
  slp_elem *el;
  double *old_eq;    /* hi - lo: girder's equation of each owned row (as double: hashed) */
} slp_part;

static int slp_started, slp_rank, slp_size, slp_broken;

#define SLP_PETSC(call)                                                                     \
  do {                                                                                      \
    PetscErrorCode ierr_ = (call);                                                          \
    if (ierr_) {                                                                            \
      const char *text_ = NULL;                                                             \
      PetscErrorMessage(ierr_, &text_, NULL);                                               \
      return gdr_error_push(ierr_ == PETSC_ERR_MEM ? GDR_ERR_NOMEM : GDR_ERR_NUMERIC,      \
                            __func__, __FILE__, __LINE__, "PETSc: %s failed: %s", #call,    \
                            text_ ? text_ : "unknown error");                               \
    }                                                                                       \
  } while (0)

#define SLP_MPI(call)                                                                       \
  GDR_CHECK((call) == MPI_SUCCESS, GDR_ERR_NUMERIC, "MPI: %s failed", #call)

int gdr_slepc_available(void)
{
  return 1;
}

int gdr_slepc_ranks(void)
{
  return slp_started ? slp_size : 1;
}

static int worker_solve(void);

/* Rank 0 at exit: release the workers, then finalise. After a failure inside a collective
 * phase the workers cannot be reached in step, so the job is aborted instead. When every rank
 * runs the deck (slp_serving 0: studies over the ranks, dist.h) each one finalises itself. */
static int slp_serving;

static void slp_finish(void)
{
  if (slp_broken && slp_size > 1) {
    MPI_Abort(PETSC_COMM_WORLD, 2);
  }
  if (slp_serving && slp_rank == 0) {
    int cmd = CMD_QUIT;
    (void)MPI_Bcast(&cmd, 1, MPI_INT, 0, PETSC_COMM_WORLD); /* nothing to do if it fails */
  }
  SlepcFinalize();
}

/* The life of a worker: solve when rank 0 says so, until it says quit. */
static void serve(void)
{
  for (;;) {
    int cmd = CMD_QUIT;
    if (MPI_Bcast(&cmd, 1, MPI_INT, 0, PETSC_COMM_WORLD) != MPI_SUCCESS || cmd == CMD_QUIT) {
      break;
    }
    if (worker_solve() < 0) {
      fprintf(stderr, "girder: rank %d: ", slp_rank);
      gdr_error_print(stderr);
      MPI_Abort(PETSC_COMM_WORLD, 2);
    }
  }
  exit(0); /* slp_finish finalises */
}

int gdr_slepc_init(void)
{
  if (slp_started) {
    return 0;
  }
  /* girder keeps its own SIGINT / SIGTERM handling; PETSc's handler would print a traceback
   * for every signal and its options database is not read from a deck */
  PetscErrorCode ierr = PetscOptionsSetValue(NULL, "-no_signal_handler", NULL);
  GDR_CHECK(ierr == 0, GDR_ERR_NUMERIC, "PETSc options could not be set (error %d)", (int)ierr);
  ierr = SlepcInitializeNoArguments();
  GDR_CHECK(ierr == 0, GDR_ERR_NUMERIC, "SLEPc could not be initialised (error %d)", (int)ierr);
  PetscPushErrorHandler(PetscReturnErrorHandler, NULL); /* errors become girder's messages */
  slp_started = 1;
  MPI_Comm_rank(PETSC_COMM_WORLD, &slp_rank);
  MPI_Comm_size(PETSC_COMM_WORLD, &slp_size);
  atexit(slp_finish);
  return 0;
}

void gdr_slepc_serve(void)
{
  slp_serving = 1;
  if (slp_rank != 0) {
    serve(); /* does not return */
  }
}

int gdr_slepc_start(void)
{
  if (slp_started) {
    return 0;
  }
  GDR_CALL(gdr_slepc_init());
  gdr_slepc_serve();
  return 0;
}

static int cmp_u64(const void *x, const void *y)
{
  uint64_t a = *(const uint64_t *)x, b = *(const uint64_t *)y;
  return a < b ? -1 : a > b;
}

/* Sorted unique pairs (hi 32 bits, lo 32 bits) of pr[0..k): [out] their count. */
static size_t unique_pairs(uint64_t *pr, size_t k)
{
  qsort(pr, k, sizeof *pr, cmp_u64);
  size_t u = 0;
  for (size_t q = 0; q < k; q++) {
    if (u == 0 || pr[q] != pr[u - 1]) {
      pr[u++] = pr[q];
    }
  }
  return u;
}

/* Node graph of the model's elements in CSR (xadj, adjncy), for METIS. */
static int node_graph(const gdr_model *model, idx_t *xadj, idx_t **adjncy)
{
  const int nn = model->nnodes;
  size_t npr = 0;
  for (int e = 0; e < model->nelems; e++) {
    const size_t ne = (size_t)gdr_elem_nnodes(model->elems[e].type);
    npr += ne * (ne - 1);
  }
  uint64_t *pr = malloc((npr + 1) * sizeof *pr);
  GDR_CHECK(pr, GDR_ERR_NOMEM, "out of memory for the node graph");
  size_t k = 0;
  for (int e = 0; e < model->nelems; e++) {
    const int *v = model->elems[e].node, ne = gdr_elem_nnodes(model->elems[e].type);
    for (int a = 0; a < ne; a++) {
      for (int b = 0; b < ne; b++) {
        if (v[a] != v[b]) {
          pr[k++] = ((uint64_t)(uint32_t)v[a] << 32) | (uint32_t)v[b];
        }
      }
    }
  }
  size_t u = unique_pairs(pr, k);
  *adjncy = malloc((u + 1) * sizeof **adjncy);
  if (!*adjncy) {
    free(pr);
    GDR_CHECK(0, GDR_ERR_NOMEM, "out of memory for the node graph");
  }
  memset(xadj, 0, ((size_t)nn + 1) * sizeof *xadj);
  for (size_t q = 0; q < u; q++) {
    xadj[(pr[q] >> 32) + 1]++;
    (*adjncy)[q] = (idx_t)(pr[q] & 0xffffffffu);
  }
  for (int i = 0; i < nn; i++) {
    xadj[i + 1] += xadj[i];
  }
  free(pr);
  return 0;
}

/* part[i] (model nodes) for nparts ranks: METIS k-way on the node graph, each node weighed by
 * its free equations so that the parts own about as many rows (fixed seed: the same parts in
 * every run). */
static int partition(const gdr_model *model, const gdr_dofmap *map, int nparts, int *part)
{
  const int nn = model->nnodes;
  if (nparts == 1) {
    memset(part, 0, (size_t)nn * sizeof *part);
    return 0;
  }
  idx_t *xadj = malloc(((size_t)nn + 1) * sizeof *xadj);
  idx_t *vwgt = malloc(((size_t)nn + 1) * sizeof *vwgt);
  idx_t *pt = malloc(((size_t)nn + 1) * sizeof *pt);
  idx_t *adjncy = NULL;
  int rc = 0;
  GDR_CHECK_GOTO(rc, done, xadj && vwgt && pt, GDR_ERR_NOMEM, "out of memory for the partition");
  GDR_CALL_GOTO(rc, done, node_graph(model, xadj, &adjncy));
  for (int i = 0; i < nn; i++) {
    vwgt[i] = 0;
    for (int d = 0; d < GDR_NDOF; d++) {
      vwgt[i] += map->eq[GDR_NDOF * i + d] >= 0;
    }
  }
  idx_t nv = nn, ncon = 1, np = nparts, cut = 0, opt[METIS_NOPTIONS];
  METIS_SetDefaultOptions(opt);
  opt[METIS_OPTION_SEED] = 1;
  int mrc = METIS_PartGraphKway(&nv, &ncon, xadj, adjncy, vwgt, NULL, NULL, &np, NULL, NULL, opt,
                                &cut, pt);
  GDR_CHECK_GOTO(rc, done, mrc == METIS_OK, mrc == METIS_ERROR_MEMORY ? GDR_ERR_NOMEM : GDR_ERR_NUMERIC,
                 "METIS could not partition the node graph in %d parts (status %d)", nparts, mrc);
  for (int i = 0; i < nn; i++) {
    part[i] = (int)pt[i];
  }
done:
  free(xadj);
  free(vwgt);
  free(pt);
  free(adjncy);
  return rc;
}

/* Part-by-part equation numbers: neweq[q] of girder's equation q, perm[new] = q, and
 * start[p] the first equation of part p (start[nparts] = neq). */
static void numbering(const gdr_model *model, const gdr_dofmap *map, const int *part, int nparts,
                      int *neweq, int *perm, int *start)
{
  int k = 0;
  for (int p = 0; p < nparts; p++) {
    start[p] = k;
    for (int i = 0; i < model->nnodes; i++) {
      if (part[i] != p) {
        continue;
      }
      for (int d = 0; d < GDR_NDOF; d++) {
        int q = map->eq[GDR_NDOF * i + d];
        if (q >= 0) {
          neweq[q] = k;
          perm[k++] = q;
        }
      }
    }
  }
  start[nparts] = k;
}

/* Part p: the elements with a node in p (counted on the part of their first node), and the
 * girder equations of its rows. */
static int pack_part(const gdr_model *model, const gdr_dofmap *map, const int *part,
                     const int *neweq, const int *perm, const int *start, int p, slp_part *P)
{
  memset(P, 0, sizeof *P);
  P->lo = start[p];
  P->hi = start[p + 1];
  for (int e = 0; e < model->nelems; e++) {
    const int *v = model->elems[e].node, nn = gdr_elem_nnodes(model->elems[e].type);
    int mine = 0;
    for (int a = 0; a < nn; a++) {
      mine |= part[v[a]] == p;
    }
    P->nel += mine;
  }
  P->el = malloc(((size_t)P->nel + 1) * sizeof *P->el);
  P->old_eq = malloc(((size_t)(P->hi - P->lo) + 1) * sizeof *P->old_eq);
  GDR_CHECK(P->el && P->old_eq, GDR_ERR_NOMEM, "out of memory for the elements of part %d", p);
  int k = 0;
  for (int e = 0; e < model->nelems; e++) {
    const int *v = model->elems[e].node, nn = gdr_elem_nnodes(model->elems[e].type);
    int mine = 0;
    for (int a = 0; a < nn; a++) {
      mine |= part[v[a]] == p;
    }
    if (!mine) {
      continue;
    }
    slp_elem *E = &P->el[k++];
    memset(E, 0, sizeof *E);
    E->type = model->elems[e].type;
    E->nn = nn;
    E->counted = part[v[0]] == p;
    for (int a = 0; a < GDR_ELEM_MAXNODES; a++) {
      E->node[a] = a < nn ? v[a] : v[0];
      for (int d = 0; d < GDR_NDOF; d++) {
        int q = a < nn ? map->eq[GDR_NDOF * v[a] + d] : -1;
        E->eq[GDR_NDOF * a + d] = q >= 0 ? neweq[q] : -1;
      }
    }
    gdr_assembly_elem_coords(model, e, E->X);
    gdr_assembly_elem_props(model, e, &E->p);
  }
  for (int r = P->lo; r < P->hi; r++) {
    P->old_eq[r - P->lo] = (double)perm[r];
  }
  return 0;
}

static void part_free(slp_part *P)
{
  free(P->el);
  free(P->old_eq);
  memset(P, 0, sizeof *P);
}

/* Rank 0 to rank p: the bounds, the elements, the rows' equations (MPI_BYTE for the
 * elements: the ranks of one job run the same binary on the same architecture). */
static int send_part(const slp_part *P, int p)
{
  int hdr[3] = {P->lo, P->hi, P->nel};
  SLP_MPI(MPI_Send(hdr, 3, MPI_INT, p, 1, PETSC_COMM_WORLD));
  SLP_MPI(MPI_Send(P->el, P->nel * (int)sizeof *P->el, MPI_BYTE, p, 2, PETSC_COMM_WORLD));
  SLP_MPI(MPI_Send(P->old_eq, P->hi - P->lo, MPI_DOUBLE, p, 3, PETSC_COMM_WORLD));
  return 0;
}

static int recv_part(slp_part *P)
{
  int hdr[3];
  memset(P, 0, sizeof *P);
  SLP_MPI(MPI_Recv(hdr, 3, MPI_INT, 0, 1, PETSC_COMM_WORLD, MPI_STATUS_IGNORE));
  P->lo = hdr[0];
  P->hi = hdr[1];
  P->nel = hdr[2];
  P->el = malloc(((size_t)P->nel + 1) * sizeof *P->el);
  P->old_eq = malloc(((size_t)(P->hi - P->lo) + 1) * sizeof *P->old_eq);
  GDR_CHECK(P->el && P->old_eq, GDR_ERR_NOMEM, "out of memory for %d elements", P->nel);
  SLP_MPI(MPI_Recv(P->el, P->nel * (int)sizeof *P->el, MPI_BYTE, 0, 2, PETSC_COMM_WORLD,
                   MPI_STATUS_IGNORE));
  SLP_MPI(MPI_Recv(P->old_eq, P->hi - P->lo, MPI_DOUBLE, 0, 3, PETSC_COMM_WORLD,
                   MPI_STATUS_IGNORE));
  return 0;
}

/* Exact preallocation of the owned rows: for each owned node its neighbours through the local
 * elements, each neighbour's free equations counted inside (d_nnz) or outside (o_nnz) the
 * owned range. first[i], nfree[i] (model nodes, nnodes entries each): the node's equations. */
static int preallocation(const slp_part *P, int nnodes, PetscInt *d_nnz, PetscInt *o_nnz)
{
  int *first = malloc(((size_t)nnodes + 1) * sizeof *first);
  int *nfree = calloc((size_t)nnodes + 1, sizeof *nfree);
  size_t npr = 0;
  for (int e = 0; e < P->nel; e++) {
    npr += (size_t)P->el[e].nn * (size_t)P->el[e].nn;
  }
  uint64_t *pr = malloc((npr + 1) * sizeof *pr);
  int rc = 0;
  GDR_CHECK_GOTO(rc, done, first && nfree && pr, GDR_ERR_NOMEM,
                 "out of memory for the preallocation of %d rows", P->hi - P->lo);
  for (int e = 0; e < P->nel; e++) {
    for (int a = 0; a < P->el[e].nn; a++) {
      int i = P->el[e].node[a], f = -1, c = 0;
      for (int d = 0; d < GDR_NDOF; d++) {
        int q = P->el[e].eq[GDR_NDOF * a + d];
        f = f < 0 && q >= 0 ? q : f;
        c += q >= 0;
      }
      first[i] = f;
      nfree[i] = c;
    }
  }
  size_t k = 0;
  for (int e = 0; e < P->nel; e++) {
    const int *v = P->el[e].node, nn = P->el[e].nn;
    for (int a = 0; a < nn; a++) {
      if (nfree[v[a]] > 0 && first[v[a]] >= P->lo && first[v[a]] < P->hi) {
        for (int b = 0; b < nn; b++) {
          pr[k++] = ((uint64_t)(uint32_t)v[a] << 32) | (uint32_t)v[b];
        }
      }
    }
  }
  size_t u = unique_pairs(pr, k);
  memset(d_nnz, 0, (size_t)(P->hi - P->lo) * sizeof *d_nnz);
  memset(o_nnz, 0, (size_t)(P->hi - P->lo) * sizeof *o_nnz);
  for (size_t q = 0; q < u; q++) {
    int a = (int)(pr[q] >> 32), b = (int)(pr[q] & 0xffffffffu);
    int inside = first[b] >= P->lo && first[b] < P->hi;
    for (int r = 0; r < nfree[a]; r++) {
      PetscInt *cnt = inside ? d_nnz : o_nnz;
      cnt[first[a] - P->lo + r] += nfree[b];
    }
  }
done:
  free(first);
  free(nfree);
  free(pr);
  return rc;
}

/* Entry (k, l) of an element matrix as the serial assembly takes it (assembly.c): from the
 * triangle that is upper in the model's node order, so that K and M are exactly symmetric. */
static double elem_entry(const slp_elem *E, const double *A, int k, int l)
{
  int i = E->node[k / GDR_NDOF], j = E->node[l / GDR_NDOF];
  int upper = i < j || (i == j && k % GDR_NDOF <= l % GDR_NDOF);
  return upper ? A[(size_t)k * NDOF + (size_t)l] : A[(size_t)l * NDOF + (size_t)k];
}

/* The element's free DOFs ordered by equation: [out] their count, col[] the equations and
 * dof[] the element DOFs. PETSc's insertion searches each row from the last column it placed,
 * so columns in ascending order are found in one pass (unsorted, box40 x4 assembled in 33 s
 * on the loaded machine). */
static int sorted_dofs(const slp_elem *E, PetscInt *col, int *dof)
{
  int m = 0;
  for (int k = 0; k < NDOF; k++) {
    if (E->eq[k] < 0) {
      continue;
    }
    int j = m++;
    while (j > 0 && col[j - 1] > E->eq[k]) {
      col[j] = col[j - 1];
      dof[j] = dof[j - 1];
      j--;
    }
    col[j] = E->eq[k];
    dof[j] = k;
  }
  return m;
}

/* An n3 x n3 row-major matrix (n3 = 6 nodes: 18, 24) in the first n3^2 entries of A, spread
 * in place to the leading block of the NDOF x NDOF layout, the rest zero. */
static void pad_matrix(double *A, int n3)
{
  for (int r = n3 - 1; r >= 0; r--) {
    memmove(A + (size_t)r * NDOF, A + (size_t)r * n3, (size_t)n3 * sizeof *A);
    memset(A + (size_t)r * NDOF + n3, 0, (size_t)(NDOF - n3) * sizeof *A);
  }
  memset(A + (size_t)n3 * NDOF, 0, (size_t)(NDOF - n3) * NDOF * sizeof *A);
}

/* One element into the owned rows of K and M, as one block of rows each; its M r rows into mr
 * (3 x (hi - lo)) and, when counted, its r' M r into total. */
static int add_element(const slp_part *P, const slp_elem *E, int lumped, Mat K, Mat M, double *mr,
                       double total[3])
{
  double Ke[NDOF * NDOF], Me[NDOF * NDOF], kv[NDOF * NDOF], mv[NDOF * NDOF];
  PetscInt col[NDOF], row[NDOF];
  int dof[NDOF];
  int rc = gdr_shell_stiffness(E->type, E->X, &E->p, Ke);
  if (rc == 0) {
    rc = gdr_shell_mass(E->type, E->X, &E->p, lumped, Me);
  }
  GDR_CHECK(rc == 0, rc, "element with nodes %d, %d, %d, %d (model indices): degenerate",
            E->node[0], E->node[1], E->node[2], E->nn >= 4 ? E->node[3] : -1);
  if (E->nn < GDR_ELEM_MAXNODES) { /* 18 x 18, 24 x 24 matrices zero-padded to the layout */
    pad_matrix(Ke, GDR_NDOF * E->nn);
    pad_matrix(Me, GDR_NDOF * E->nn);
  }
  const size_t m = (size_t)(P->hi - P->lo);
  const int nc = sorted_dofs(E, col, dof);
  int nr = 0;
  for (int k = 0; k < NDOF; k++) {
    int owned = E->eq[k] >= P->lo && E->eq[k] < P->hi;
    for (int d = 0; d < 3 && (owned || E->counted); d++) {
      double s = 0.0;
      for (int b = 0; b < E->nn; b++) {
        s += elem_entry(E, Me, k, GDR_NDOF * b + d);
      }
      if (owned) {
        mr[(size_t)d * m + (size_t)(E->eq[k] - P->lo)] += s;
      }
      if (E->counted && k % GDR_NDOF == d) {
        total[d] += s;
      }
    }
    if (owned) {
      for (int c = 0; c < nc; c++) {
        kv[nr * nc + c] = elem_entry(E, Ke, k, dof[c]);
        mv[nr * nc + c] = elem_entry(E, Me, k, dof[c]);
      }
      row[nr++] = E->eq[k];
    }
  }
  if (nr > 0) {
    SLP_PETSC(MatSetValues(K, nr, row, nc, col, kv, ADD_VALUES));
    SLP_PETSC(MatSetValues(M, nr, row, nc, col, mv, ADD_VALUES));
  }
  return 0;
}

/* K and M of the part (MPIAIJ, exact preallocation, the same pattern: a lumped mass keeps its
 * zeros, so K - sigma M needs no new entries), mr and the part's total. */
static int make_matrices(const slp_params *prm, const slp_part *P, Mat *K, Mat *M, double *mr,
                         double total[3])
{
  const PetscInt m = P->hi - P->lo;
  PetscInt *d_nnz = malloc(((size_t)m + 1) * sizeof *d_nnz);
  PetscInt *o_nnz = malloc(((size_t)m + 1) * sizeof *o_nnz);
  int rc = 0;
  GDR_CHECK_GOTO(rc, done, d_nnz && o_nnz, GDR_ERR_NOMEM, "out of memory for %d rows", (int)m);
  GDR_CALL_GOTO(rc, done, preallocation(P, prm->nnodes, d_nnz, o_nnz));
  for (int w = 0; w < 2 && rc == 0; w++) {
    Mat *A = w == 0 ? K : M;
    if (MatCreateAIJ(PETSC_COMM_WORLD, m, m, prm->N, prm->N, 0, d_nnz, 0, o_nnz, A) ||
        MatSetOption(*A, MAT_NO_OFF_PROC_ENTRIES, PETSC_TRUE)) {
      GDR_CHECK_GOTO(rc, done, 0, GDR_ERR_NOMEM, "PETSc could not create a %d x %d matrix",
                     prm->N, prm->N);
    }
  }
  memset(mr, 0, 3 * (size_t)m * sizeof *mr);
  total[0] = total[1] = total[2] = 0.0;
  for (int e = 0; e < P->nel; e++) {
    GDR_CALL_GOTO(rc, done, add_element(P, &P->el[e], prm->lumped, *K, *M, mr, total));
  }
  for (int w = 0; w < 2; w++) {
    Mat A = w == 0 ? *K : *M;
    if (MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY) || MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY) ||
        MatSetOption(A, MAT_SYMMETRIC, PETSC_TRUE) ||
        (w == 0 && MatSetOption(A, MAT_SPD, PETSC_TRUE))) {
      GDR_CHECK_GOTO(rc, done, 0, GDR_ERR_NUMERIC, "PETSc matrix assembly failed");
    }
  }
done:
  free(d_nnz);
  free(o_nnz);
  return rc;
}

/* EPS for the lowest nev pairs: Krylov-Schur, shift-and-invert at sigma, each solve a MUMPS
 * Cholesky factor (METIS ordering); EPSSetUp factorises. [out] *failed 1 when the factor is
 * not usable (K - sigma M not positive definite), the same on every rank. */
static int make_eps(const slp_params *prm, Mat K, Mat M, double sigma, EPS *eps, int *failed,
                    double *t_factor)
{
  ST st;
  KSP ksp;
  PC pc;
  Mat F;
  SLP_PETSC(EPSCreate(PETSC_COMM_WORLD, eps));
  SLP_PETSC(EPSSetOptionsPrefix(*eps, "gdr_"));
  SLP_PETSC(EPSSetOperators(*eps, K, M));
  SLP_PETSC(EPSSetProblemType(*eps, EPS_GHEP));
  SLP_PETSC(EPSSetType(*eps, EPSKRYLOVSCHUR));
  SLP_PETSC(EPSSetDimensions(*eps, prm->nev, prm->ncv > 0 ? prm->ncv : PETSC_DEFAULT,
                             PETSC_DEFAULT));
  SLP_PETSC(EPSSetTolerances(*eps, prm->tol, prm->maxiter));
  SLP_PETSC(EPSSetWhichEigenpairs(*eps, EPS_TARGET_MAGNITUDE));
  SLP_PETSC(EPSSetTarget(*eps, sigma));
  SLP_PETSC(EPSGetST(*eps, &st));
  SLP_PETSC(STSetType(st, STSINVERT));
  SLP_PETSC(STSetMatStructure(st, SAME_NONZERO_PATTERN));
  SLP_PETSC(STGetKSP(st, &ksp));
  SLP_PETSC(KSPSetType(ksp, KSPPREONLY));
  SLP_PETSC(KSPGetPC(ksp, &pc));
  SLP_PETSC(PCSetType(pc, PCCHOLESKY));
  SLP_PETSC(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
  /* MUMPS reads its controls when it analyses, through the factor's options prefix (the factor
   * does not exist before ST's set-up): METIS ordering, null pivots counted instead of divided
   * by */
  SLP_PETSC(PetscOptionsSetValue(NULL, "-gdr_st_mat_mumps_icntl_7", "5"));
  SLP_PETSC(PetscOptionsSetValue(NULL, "-gdr_st_mat_mumps_icntl_24", "1"));
  double t0 = gdr_timing_now();
  PetscErrorCode ierr = EPSSetUp(*eps);
  PCFailedReason why = PC_NOERROR;
  PetscInt nneg = 0, nnull = 0;
  if (ierr == 0) {
    SLP_PETSC(PCGetFailedReason(pc, &why));
  }
  if (ierr == 0 && why == PC_NOERROR) {
    SLP_PETSC(PCFactorGetMatrix(pc, &F));
    /* the inertia: a negative pivot (LDL', as for a shifted matrix) or a null one means
     * K - sigma M is not positive definite */
    SLP_PETSC(MatMumpsGetInfog(F, 12, &nneg));
    SLP_PETSC(MatMumpsGetInfog(F, 28, &nnull));
  }
  *t_factor = gdr_timing_now() - t0;
  int bad = ierr != 0 || why != PC_NOERROR || nneg > 0 || nnull > 0, any = 0;
  SLP_MPI(MPI_Allreduce(&bad, &any, 1, MPI_INT, MPI_MAX, PETSC_COMM_WORLD));
  *failed = any;
  return 0;
}

/* Start vector from girder's equation numbers (a hash of each row's equation), so that the
 * Krylov space does not depend on the partition. */
static int start_vector(const slp_part *P, Vec v)
{
  PetscScalar *a;
  SLP_PETSC(VecGetArray(v, &a));
  for (int r = 0; r < P->hi - P->lo; r++) {
    uint64_t h = (uint64_t)P->old_eq[r] * 0x9E3779B97F4A7C15ULL + 0x2545F4914F6CDD1DULL;
    h ^= h >> 31;
    h *= 0xBF58476D1CE4E5B9ULL;
    h ^= h >> 29;
    a[r] = 0.5 + (double)(h >> 11) / 9007199254740992.0;
  }
  SLP_PETSC(VecRestoreArray(v, &a));
  return 0;
}

/* What rank 0 collects (every pointer NULL on the workers). */
typedef struct slp_result {
  const int *perm;  /* N: girder's equation of each row */
  const int *start; /* nranks + 1: the parts' first rows */
  double *lambda, *phi, *residual; /* nev, N x nev (girder's order), nev */
  double *mr;       /* 3 x N, girder's order */
  double total[3];
  gdr_eigen_stats *st;
} slp_result;

/* Pair i: Rayleigh quotient, M-normalisation, residual and sign as on the serial path
 * (eigen.h), the vector gathered on rank 0 into column i of R->phi. */
static int collect_pair(EPS eps, Mat K, Mat M, int i, double kscale, Vec x, Vec kx, Vec mx,
                        VecScatter sc, Vec x0, int N, slp_result *R)
{
  PetscScalar kr, ki, xmx, xkx;
  PetscReal kn, mn, zn, rn;
  SLP_PETSC(EPSGetEigenpair(eps, i, &kr, &ki, x, NULL));
  SLP_PETSC(MatMult(K, x, kx));
  SLP_PETSC(MatMult(M, x, mx));
  SLP_PETSC(VecDot(x, mx, &xmx));
  SLP_PETSC(VecDot(x, kx, &xkx));
  GDR_CHECK(xmx > 0.0, GDR_ERR_NUMERIC, "eigenvector %d has non-positive mass z'Mz = %g", i + 1,
            (double)xmx);
  double lam = xkx / xmx, s = 1.0 / sqrt(xmx);
  SLP_PETSC(VecScale(x, s));
  SLP_PETSC(VecScale(kx, s));
  SLP_PETSC(VecScale(mx, s));
  SLP_PETSC(VecNorm(kx, NORM_2, &kn));
  SLP_PETSC(VecNorm(mx, NORM_2, &mn));
  SLP_PETSC(VecNorm(x, NORM_2, &zn));
  SLP_PETSC(VecAXPY(kx, -lam, mx));
  SLP_PETSC(VecNorm(kx, NORM_2, &rn));
  double den = fmax(kn, fabs(lam) * mn);
  if (den < SLP_RIGID_REL * kscale * zn) {
    den = kscale * zn;
  }
  SLP_PETSC(VecScatterBegin(sc, x, x0, INSERT_VALUES, SCATTER_FORWARD));
  SLP_PETSC(VecScatterEnd(sc, x, x0, INSERT_VALUES, SCATTER_FORWARD));
  if (R->phi) {
    const PetscScalar *a;
    SLP_PETSC(VecGetArrayRead(x0, &a));
    double *ph = R->phi + (size_t)i * (size_t)N;
    for (int r = 0; r < N; r++) {
      ph[R->perm[r]] = a[r];
    }
    gdr_eigen_orient(ph, N);
    SLP_PETSC(VecRestoreArrayRead(x0, &a));
    R->lambda[i] = lam;
    R->residual[i] = den > 0.0 ? rn / den : rn;
  }
  return 0;
}

/* Every pair, collectively. */
static int collect_pairs(const slp_params *prm, EPS eps, Mat K, Mat M, slp_result *R)
{
  Vec x, kx, mx, x0, dg;
  VecScatter sc;
  PetscReal kscale;
  SLP_PETSC(MatCreateVecs(K, &x, &kx));
  SLP_PETSC(VecDuplicate(kx, &mx));
  SLP_PETSC(VecDuplicate(kx, &dg));
  SLP_PETSC(MatGetDiagonal(K, dg));
  SLP_PETSC(VecNorm(dg, NORM_INFINITY, &kscale));
  SLP_PETSC(VecScatterCreateToZero(x, &sc, &x0));
  int rc = 0;
  for (int i = 0; i < prm->nev && rc == 0; i++) {
    rc = collect_pair(eps, K, M, i, kscale, x, kx, mx, sc, x0, prm->N, R);
  }
  VecScatterDestroy(&sc);
  VecDestroy(&x0);
  VecDestroy(&x);
  VecDestroy(&kx);
  VecDestroy(&mx);
  VecDestroy(&dg);
  GDR_CALL(rc);
  return 0;
}

/* M r of every part into rank 0's R->mr (girder's order), the total mass summed there. */
static int gather_mass(const slp_params *prm, const slp_part *P, const double *mr,
                       const double total[3], slp_result *R)
{
  const int m = P->hi - P->lo;
  int *cnt = NULL, *dsp = NULL;
  double *buf = NULL;
  int rc = 0;
  if (slp_rank == 0) {
    cnt = malloc((size_t)slp_size * sizeof *cnt);
    dsp = malloc((size_t)slp_size * sizeof *dsp);
    buf = malloc(((size_t)prm->N + 1) * sizeof *buf);
    GDR_CHECK_GOTO(rc, done, cnt && dsp && buf, GDR_ERR_NOMEM, "out of memory for M r");
    for (int p = 0; p < slp_size; p++) {
      cnt[p] = R->start[p + 1] - R->start[p];
      dsp[p] = R->start[p];
    }
  }
  for (int d = 0; d < 3; d++) {
    GDR_CHECK_GOTO(rc, done,
                   MPI_Gatherv(mr + (size_t)d * (size_t)m, m, MPI_DOUBLE, buf, cnt, dsp,
                               MPI_DOUBLE, 0, PETSC_COMM_WORLD) == MPI_SUCCESS,
                   GDR_ERR_NUMERIC, "MPI: gathering M r failed");
    for (int r = 0; R->mr && r < prm->N; r++) {
      R->mr[(size_t)d * (size_t)prm->N + (size_t)R->perm[r]] = buf[r];
    }
  }
  GDR_CHECK_GOTO(rc, done,
                 MPI_Reduce(total, R->total, 3, MPI_DOUBLE, MPI_SUM, 0, PETSC_COMM_WORLD) ==
                     MPI_SUCCESS,
                 GDR_ERR_NUMERIC, "MPI: summing the mass failed");
done:
  free(cnt);
  free(dsp);
  free(buf);
  return rc;
}

/* The MUMPS factor's size, flops and memory, and SLEPc's counts, into st (rank 0). */
static int factor_stats(EPS eps, const slp_params *prm, gdr_eigen_stats *st)
{
  ST sto;
  KSP ksp;
  PC pc;
  Mat F;
  PetscInt its, nsolve, ncv, mpd, nev, nl, mmax, msum;
  PetscReal fl;
  SLP_PETSC(EPSGetST(eps, &sto));
  SLP_PETSC(STGetKSP(sto, &ksp));
  SLP_PETSC(KSPGetPC(ksp, &pc));
  SLP_PETSC(PCFactorGetMatrix(pc, &F));
  SLP_PETSC(MatMumpsGetInfog(F, 29, &nl));
  SLP_PETSC(MatMumpsGetInfog(F, 21, &mmax));
  SLP_PETSC(MatMumpsGetInfog(F, 22, &msum));
  SLP_PETSC(MatMumpsGetRinfog(F, 3, &fl));
  SLP_PETSC(EPSGetIterationNumber(eps, &its));
  SLP_PETSC(KSPGetTotalIterations(ksp, &nsolve));
  SLP_PETSC(EPSGetDimensions(eps, &nev, &ncv, &mpd));
  if (st) {
    st->ncv = (int)ncv;
    st->n_restarts = (int)its;
    st->n_op = (int)nsolve;
    st->n_solve = nsolve;
    st->n_solve_calls = nsolve;
    st->nranks = slp_size;
    st->factor.n = prm->N;
    st->factor.nnz_l = nl >= 0 ? (double)nl : -1e6 * (double)nl; /* MUMPS: < 0 in millions */
    st->factor.nnz_l_stored = st->factor.nnz_l;
    st->factor.flops = fl;
    st->factor.ordering_used = "METIS (MUMPS)";
    st->factor.n_factor = 1;
    st->factor.min_pivot_eq = -1;
    st->mem_factor_max_mb = (double)mmax;
    st->mem_factor_sum_mb = (double)msum;
  }
  return 0;
}

/* The shift of prm for a first try; after a failed factorisation of K (auto shift only) the
 * negative shift of eigen.c from the traces. */
static int shift_for(const slp_params *prm, Mat K, Mat M, int retry, double *sigma)
{
  if (prm->sigma_mode == GDR_SIGMA_GIVEN) {
    *sigma = prm->sigma;
  } else if (prm->f_min > 0.0) {
    *sigma = (GDR_TWO_PI * prm->f_min) * (GDR_TWO_PI * prm->f_min);
  } else if (!retry) {
    *sigma = 0.0;
  } else {
    PetscScalar tk, tm;
    SLP_PETSC(MatGetTrace(K, &tk));
    SLP_PETSC(MatGetTrace(M, &tm));
    GDR_CHECK(tm > 0.0, GDR_ERR_ARG, "mass matrix has a zero diagonal");
    *sigma = -SLP_TAU * (tk > 0.0 ? tk / tm : 1.0);
  }
  return 0;
}

/* The factor and the iteration, collectively: [out] *eps solved, with sigma in R->st. */
static int solve_eps(const slp_params *prm, const slp_part *P, Mat K, Mat M, EPS *eps,
                     slp_result *R)
{
  double sigma = 0.0, t_factor = 0.0;
  int failed = 1, tries = 0;
  int may_retry = prm->sigma_mode != GDR_SIGMA_GIVEN && !(prm->f_min > 0.0);
  while (failed && tries < 1 + may_retry) {
    GDR_CALL(shift_for(prm, K, M, tries, &sigma));
    if (*eps) {
      EPSDestroy(eps);
    }
    GDR_CALL(make_eps(prm, K, M, sigma, eps, &failed, &t_factor));
    tries++;
  }
  GDR_CHECK(!failed, GDR_ERR_SINGULAR,
            "K - sigma M (sigma = %.6g rad^2/s^2) cannot be factorised as positive definite "
            "(MUMPS): %s",
            sigma,
            may_retry ? "a DOF without stiffness and mass" : "choose a shift below the lowest "
                                                            "eigenvalue");
  Vec v0;
  SLP_PETSC(MatCreateVecs(K, &v0, NULL));
  int rc = start_vector(P, v0);
  if (rc == 0 && EPSSetInitialSpace(*eps, 1, &v0)) {
    rc = gdr_error_push(GDR_ERR_NUMERIC, __func__, __FILE__, __LINE__,
                        "PETSc: the start vector was refused");
  }
  VecDestroy(&v0);
  GDR_CALL(rc);
  double t0 = gdr_timing_now();
  SLP_PETSC(EPSSolve(*eps));
  PetscInt nconv;
  SLP_PETSC(EPSGetConverged(*eps, &nconv));
  if (R->st) {
    R->st->sigma = sigma;
    R->st->n_shift_tries = tries;
    R->st->t_factor = t_factor;
    R->st->factor.t_factor = t_factor;
    R->st->t_solve = gdr_timing_now() - t0; /* the whole EPSSolve: solves and SLEPc's work */
    R->st->nconv = (int)nconv;
  }
  GDR_CHECK(nconv >= prm->nev, GDR_ERR_NOT_CONVERGED,
            "SLEPc Krylov-Schur converged %d of %d eigenpairs (maxit %d, tol %g)", (int)nconv,
            prm->nev, prm->maxiter, prm->tol);
  return 0;
}

/* Everything every rank does for one solve, on its part P. */
static int collective_solve(const slp_params *prm, const slp_part *P, slp_result *R)
{
  Mat K = NULL, M = NULL;
  EPS eps = NULL;
  const size_t m = (size_t)(P->hi - P->lo);
  double *mr = malloc((3 * m + 1) * sizeof *mr), total[3];
  int rc = 0;
  GDR_CHECK_GOTO(rc, done, mr, GDR_ERR_NOMEM, "out of memory for M r of %zu rows", m);
  double t0 = gdr_timing_now();
  GDR_CALL_GOTO(rc, done, make_matrices(prm, P, &K, &M, mr, total));
  MatInfo info;
  if (MatGetInfo(K, MAT_GLOBAL_SUM, &info) == 0 && R->st) {
    R->st->t_assemble = gdr_timing_now() - t0;
    R->st->factor.nnz_a = (size_t)((info.nz_used + prm->N) / 2); /* the upper triangle */
  }
  GDR_CALL_GOTO(rc, done, gather_mass(prm, P, mr, total, R));
  GDR_CALL_GOTO(rc, done, solve_eps(prm, P, K, M, &eps, R));
  GDR_CALL_GOTO(rc, done, collect_pairs(prm, eps, K, M, R));
  GDR_CALL_GOTO(rc, done, factor_stats(eps, prm, R->st));
done:
  if (eps) {
    EPSDestroy(&eps);
  }
  if (K) {
    MatDestroy(&K);
  }
  if (M) {
    MatDestroy(&M);
  }
  free(mr);
  return rc;
}

static int worker_solve(void)
{
  slp_params prm;
  slp_part P;
  slp_result R;
  memset(&R, 0, sizeof R);
  SLP_MPI(MPI_Bcast(&prm, (int)sizeof prm, MPI_BYTE, 0, PETSC_COMM_WORLD));
  GDR_CALL(recv_part(&P));
  int rc = collective_solve(&prm, &P, &R);
  part_free(&P);
  GDR_CALL(rc);
  return 0;
}

/* Rank 0: the parameters of a solve from o and the problem. */
static slp_params params_of(const gdr_model *model, const gdr_dofmap *map, int lumped,
                            const gdr_eigen_opts *o)
{
  slp_params prm;
  memset(&prm, 0, sizeof prm);
  prm.nev = o->nev;
  prm.ncv = o->ncv;
  prm.maxiter = o->maxiter > 0 ? o->maxiter : SLP_MAXITER;
  prm.lumped = lumped;
  prm.sigma_mode = o->sigma_mode;
  prm.N = map->neq;
  prm.nnodes = model->nnodes;
  prm.tol = o->tol > 0.0 ? o->tol : SLP_TOL_DEFAULT;
  prm.sigma = o->sigma;
  prm.f_min = o->f_min;
  return prm;
}

/* Ascending eigenvalues (Rayleigh quotients of nearly equal neighbours can swap), with their
 * residuals and columns. */
static int sort_pairs(gdr_eigen_result *r)
{
  const size_t n = (size_t)r->n;
  double *tmp = malloc((n + 1) * sizeof *tmp);
  GDR_CHECK(tmp, GDR_ERR_NOMEM, "out of memory for sorting %d modes", r->nev);
  for (int a = 1; a < r->nev; a++) {
    for (int b = a; b > 0 && r->lambda[b - 1] > r->lambda[b]; b--) {
      double t = r->lambda[b];
      r->lambda[b] = r->lambda[b - 1];
      r->lambda[b - 1] = t;
      t = r->residual[b];
      r->residual[b] = r->residual[b - 1];
      r->residual[b - 1] = t;
      memcpy(tmp, r->phi + (size_t)b * n, n * sizeof *tmp);
      memcpy(r->phi + (size_t)b * n, r->phi + (size_t)(b - 1) * n, n * sizeof *tmp);
      memcpy(r->phi + (size_t)(b - 1) * n, tmp, n * sizeof *tmp);
    }
  }
  free(tmp);
  return 0;
}

/* Rank 0 from the broadcast on: the parts to the workers, its own part, the solve. */
static int root_solve(const gdr_model *model, const gdr_dofmap *map, const slp_params *prm,
                      const int *part, const int *neweq, const int *perm, const int *start,
                      slp_result *R)
{
  int cmd = CMD_SOLVE;
  slp_part P;
  slp_broken = slp_size > 1; /* from here on a failure leaves the workers out of step */
  SLP_MPI(MPI_Bcast(&cmd, 1, MPI_INT, 0, PETSC_COMM_WORLD));
  SLP_MPI(MPI_Bcast((void *)prm, (int)sizeof *prm, MPI_BYTE, 0, PETSC_COMM_WORLD));
  for (int p = 1; p < slp_size; p++) {
    GDR_CALL(pack_part(model, map, part, neweq, perm, start, p, &P));
    int rc = send_part(&P, p);
    part_free(&P);
    GDR_CALL(rc);
  }
  GDR_CALL(pack_part(model, map, part, neweq, perm, start, 0, &P));
  int rc = collective_solve(prm, &P, R);
  part_free(&P);
  GDR_CALL(rc);
  slp_broken = 0;
  return 0;
}

int gdr_eigen_slepc_solve(const gdr_model *model, const gdr_dofmap *map, int lumped,
                          const gdr_eigen_opts *o, gdr_eigen_result **out, double *mr,
                          double total[3])
{
  *out = NULL;
  double t0 = gdr_timing_now();
  GDR_CHECK(model && map && o && mr, GDR_ERR_ARG, "NULL model, equations, options or M r");
  GDR_CHECK(o->nev >= 1 && o->nev < map->neq, GDR_ERR_ARG,
            "nev = %d eigenpairs requested of a problem of order %d (need 1 <= nev < n)", o->nev,
            map->neq);
  GDR_CALL(gdr_slepc_start()); /* a single rank when the command line did not start MPI */
  const slp_params prm = params_of(model, map, lumped, o);
  const size_t N = (size_t)map->neq;
  int *part = malloc(((size_t)model->nnodes + 1) * sizeof *part);
  int *neweq = malloc((N + 1) * sizeof *neweq), *perm = malloc((N + 1) * sizeof *perm);
  int *start = malloc(((size_t)slp_size + 1) * sizeof *start);
  gdr_eigen_result *res = calloc(1, sizeof *res);
  int rc = 0;
  GDR_CHECK_GOTO(rc, done, part && neweq && perm && start && res, GDR_ERR_NOMEM,
                 "out of memory for the partition of %zu equations", N);
  res->lambda = malloc((size_t)o->nev * sizeof *res->lambda);
  res->residual = malloc((size_t)o->nev * sizeof *res->residual);
  res->phi = gdr_mem_calloc(N * (size_t)o->nev, sizeof *res->phi);
  GDR_CHECK_GOTO(rc, done, res->lambda && res->residual && res->phi, GDR_ERR_NOMEM,
                 "out of memory for %d eigenvectors of order %zu", o->nev, N);
  GDR_CALL_GOTO(rc, done, partition(model, map, slp_size, part));
  numbering(model, map, part, slp_size, neweq, perm, start);
  slp_result R = {perm, start, res->lambda, res->phi, res->residual, mr, {0, 0, 0}, &res->stats};
  GDR_CALL_GOTO(rc, done, root_solve(model, map, &prm, part, neweq, perm, start, &R));
  res->n = map->neq;
  res->nev = o->nev;
  GDR_CALL_GOTO(rc, done, sort_pairs(res));
  for (int d = 0; d < 3; d++) {
    total[d] = R.total[d];
  }
  res->stats.method = GDR_EIGEN_SLEPC;
  res->stats.t_total = gdr_timing_now() - t0;
  *out = res;
  res = NULL;
done:
  gdr_eigen_result_destroy(&res);
  free(part);
  free(neweq);
  free(perm);
  free(start);
  return rc;
}

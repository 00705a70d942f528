/* eigen_slepc.h — the lowest modes of a model beyond one machine: K and M assembled in parts on
 * MPI ranks (the nodes partitioned by METIS on the node graph), Krylov-Schur with shift-and-invert
 * on a MUMPS factor (SLEPc 3.18, PETSc 3.18), the modes gathered on rank 0. In the girder-mpi
 * command (meson option slepc, auto-detected); in girder and the library without SLEPc every
 * entry point reports GDR_ERR_UNSUPPORTED.
 *
 * Process model (docs/cluster.md): every rank starts the girder-mpi command; gdr_slepc_start, called
 * before anything is read or printed, initialises MPI and PETSc and turns every rank but 0 into
 * a worker that only serves the distributed solves rank 0 asks for and then exits. Rank 0 reads
 * the deck, runs every step, and writes every file: a worker never touches the file system.
 * Rank 0 sends each worker the elements that touch its nodes (coordinates, section properties,
 * equation numbers): a worker never holds the model. */
#ifndef GIRDER_EIGEN_SLEPC_H
#define GIRDER_EIGEN_SLEPC_H

#include "girder/dofmap.h"
#include "girder/eigen.h"
#include "girder/model.h"

/* 1 if this build has the SLEPc path. */
int gdr_slepc_available(void);

/* Initialise MPI, PETSc and SLEPc once per process (later calls do nothing). On rank 0 it
 * returns 0 and registers the finalisation (which releases the workers) with atexit; on every
 * other rank it serves rank 0's solves and exits the process (status 0, or 2 after a failure
 * it has printed). Errors: GDR_ERR_UNSUPPORTED without SLEPc, GDR_ERR_NUMERIC when PETSc
 * cannot start. */
int gdr_slepc_start(void);

/* The two halves of gdr_slepc_start: gdr_slepc_init starts MPI, PETSc and SLEPc on every rank
 * and returns on all of them (each finalises at exit); gdr_slepc_serve then turns every rank
 * but 0 into a worker of the distributed solves (it does not return there). girder-mpi calls
 * gdr_slepc_serve only for a deck that asks for the distributed solve; otherwise every rank runs
 * the deck and shares its studies' cases (dist.h). Both do nothing without SLEPc. */
int gdr_slepc_init(void);
void gdr_slepc_serve(void);

/* Number of MPI ranks (1 before gdr_slepc_start or without SLEPc). */
int gdr_slepc_ranks(void);

/* The lowest o->nev pairs of the free equations of map (map->neq) on every rank of the job,
 * collective; starts PETSc itself on a single rank when gdr_slepc_start was not called.
 * Used options of o: nev, ncv (0 = SLEPc's default), tol (0 = 1e-10), maxiter, sigma_mode,
 * sigma, f_min (the shift (2 pi f_min)^2). The auto shift is 0, or -1e-6 trace(K) / trace(M)
 * when K's factorisation fails (a free structure). lumped: the lumped mass.
 * [out] *out as from gdr_eigen_solve (lambda Rayleigh quotients, phi M-normalised in map's
 * equation order, residuals; factor NULL; stats.method GDR_EIGEN_SLEPC, stats.factor the
 * MUMPS factor's entries, flops and memory); mr (3 x neq, caller's) receives M r for the unit
 * translations and total the mass moving with them (as gdr_assembly_mass_eq gives them).
 * Errors: GDR_ERR_UNSUPPORTED (no SLEPc), GDR_ERR_NOT_CONVERGED, GDR_ERR_SINGULAR, GDR_ERR_NOMEM,
 * GDR_ERR_NUMERIC (PETSc's own errors, with its message), GDR_ERR_ELEMENT. */
int gdr_eigen_slepc_solve(const gdr_model *model, const gdr_dofmap *map, int lumped,
                          const gdr_eigen_opts *o, gdr_eigen_result **out, double *mr,
                          double total[3]);

#endif

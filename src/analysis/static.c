/* static.c — linear static step: assemble K over all DOFs, restrict to the free equations,
 * move prescribed displacements to the right-hand side, factorise (CHOLMOD), solve, recover
 * reactions r = K u - f at prescribed DOFs and the element stresses. */
#include "girder/static.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "girder/assembly.h"
#include "girder/dofmap.h"
#include "girder/error.h"
#include "girder/loads.h"
#include "girder/shell.h"
#include "girder/timing.h"

int gdr_static_stresses(const gdr_model *model, const double *u, double *stress, double *mises,
                        double *section)
{
  for (int e = 0; e < model->nelems; e++) {
    double X[GDR_ELEM_MAXNODES][3], ue[GDR_SHELL_MAXDOF], st[3][6], sec[8];
    gdr_shell_props p;
    gdr_assembly_elem_coords(model, e, X);
    gdr_assembly_elem_props(model, e, &p);
    for (int k = 0; k < gdr_elem_nnodes(model->elems[e].type); k++) {
      memcpy(ue + 6 * k, u + 6 * (size_t)model->elems[e].node[k], 6 * sizeof(double));
    }
    GDR_CALL(gdr_shell_stress(model->elems[e].type, X, &p, ue, st, sec));
    for (int s = 0; s < GDR_NSURF; s++) {
      memcpy(stress + ((size_t)e * GDR_NSURF + (size_t)s) * GDR_NSTRESS, st[s],
             GDR_NSTRESS * sizeof(double));
      mises[(size_t)e * GDR_NSURF + (size_t)s] = gdr_mises(st[s]);
    }
    memcpy(section + (size_t)e * GDR_NSECTION, sec, GDR_NSECTION * sizeof(double));
  }
  return 0;
}

void gdr_static_elem_strains(const gdr_model *model, const double *stress, int e, double *eps)
{
  gdr_shell_props p;
  gdr_assembly_elem_props(model, e, &p);
  for (int s = 0; s < GDR_NSURF; s++) {
    const size_t k = ((size_t)e * GDR_NSURF + (size_t)s) * GDR_NSTRESS;
    gdr_strain_of_stress(p.E, p.nu, stress + k, eps + s * GDR_NSTRESS);
  }
}

static int recover_stresses(const gdr_model *model, gdr_static_result *r)
{
  return gdr_static_stresses(model, r->u, r->stress, r->mises, r->section);
}

/* The system of the free equations from K over all DOFs: Kff and b = f_f - K_fp u_p. f, y
 * (6 nnodes each) receive the loads and K u_p; b has neq entries. */
static int free_system(const gdr_model *model, const gdr_step *step, const gdr_dofmap *map,
                       const gdr_csc *K, gdr_csc **Kff, double *f, double *y, double *b)
{
  GDR_CALL(gdr_loads_assemble(model, step, f));
  gdr_csc_symv(K, map->uprescribed, y);
  for (int k = 0; k < map->neq; k++) {
    b[k] = f[map->eq_dof[k]] - y[map->eq_dof[k]];
  }
  GDR_CALL(gdr_assembly_restrict(K, map, Kff));
  return 0;
}

/* Cholesky factor of Kff, ordered on the node graph (same fill as the equation graph, far
 * cheaper analysis); a singular matrix is reported at its node and DOF. */
static int factor_free(const gdr_model *model, const gdr_dofmap *map, const gdr_csc *Kff,
                       const gdr_factor_opts *opts, gdr_factor **F)
{
  gdr_factor_opts so = *opts;
  int *group = malloc(sizeof(int) * ((size_t)map->neq + 1));
  GDR_CHECK(group, GDR_ERR_NOMEM, "out of memory for the node groups");
  for (int k = 0; k < map->neq; k++) {
    group[k] = map->eq_dof[k] / 6;
  }
  so.group = group;
  so.ngroups = model->nnodes;
  int bad_eq = -1;
  int rc = gdr_factor_create(Kff, &so, F, &bad_eq);
  free(group);
  if (rc == GDR_ERR_SINGULAR) {
    GDR_CHECK(bad_eq >= 0 && bad_eq < map->neq, rc,
              "stiffness matrix is singular (no equation identified)");
    int g = map->eq_dof[bad_eq];
    GDR_CHECK(0, rc,
              "stiffness matrix is singular at node %d, DOF %d (%s): the model can move as a "
              "rigid body or mechanism there; check *BOUNDARY",
              model->nodes[g / 6].id, g % 6 + 1, gdr_dof_name(g % 6));
  }
  GDR_CALL(rc);
  return 0;
}

/* u over all DOFs from the free solution x and the prescribed values, then the reactions
 * r = K u - f at the prescribed DOFs (y: workspace of 6 nnodes). */
static int displacements(const gdr_model *model, const gdr_dofmap *map, const gdr_csc *K,
                         const double *f, const double *x, double *y, gdr_static_result *r)
{
  size_t nd = 6 * (size_t)model->nnodes;
  for (size_t g = 0; g < nd; g++) {
    int k = map->eq[g];
    r->u[g] = k >= 0 ? x[k] : map->uprescribed[g];
    r->constrained[g] = map->fixed[g];
  }
  for (size_t g = 0; g < nd; g++) {
    GDR_CHECK(isfinite(r->u[g]), GDR_ERR_NUMERIC, "solution is not finite at node %d, DOF %d (%s)",
              model->nodes[g / 6].id, (int)(g % 6) + 1, gdr_dof_name((int)(g % 6)));
  }
  gdr_csc_symv(K, r->u, y);
  for (size_t g = 0; g < nd; g++) {
    r->reaction[g] = map->fixed[g] ? y[g] - f[g] : 0.0;
  }
  return 0;
}

int gdr_static_solve(const gdr_model *model, const gdr_step *step, const gdr_factor_opts *opts,
                     gdr_static_result **out, gdr_static_info *info)
{
  *out = NULL;
  int rc = 0;
  gdr_static_info inf;
  memset(&inf, 0, sizeof inf);
  inf.nnodes = model->nnodes;
  inf.nelems = model->nelems;
  gdr_dofmap *map = NULL;
  gdr_csc *K = NULL, *Kff = NULL;
  gdr_factor *F = NULL;
  gdr_static_result *r = NULL;
  double *f = NULL, *y = NULL, *b = NULL;
  size_t nd = 6 * (size_t)model->nnodes;

  double t0 = gdr_timing_now();
  GDR_CALL_GOTO(rc, done, gdr_dofmap_create(model, step, &map));
  GDR_CHECK_GOTO(rc, done, map->neq > 0, GDR_ERR_ARG, "the model has no free equations");
  GDR_CALL_GOTO(rc, done, gdr_assembly_pattern(model, &K));
  GDR_CALL_GOTO(rc, done, gdr_assembly_stiffness(model, K));
  f = malloc(sizeof(double) * (nd + 1));
  y = malloc(sizeof(double) * (nd + 1));
  b = malloc(sizeof(double) * ((size_t)map->neq + 1));
  GDR_CHECK_GOTO(rc, done, f && y && b, GDR_ERR_NOMEM, "out of memory for load vectors");
  GDR_CALL_GOTO(rc, done, free_system(model, step, map, K, &Kff, f, y, b));
  inf.neq = map->neq;
  inf.nnz_k = gdr_csc_nnz(Kff);
  inf.t_assemble = gdr_timing_now() - t0;
  inf.rss_assemble = gdr_timing_peak_rss_mib();

  GDR_CALL_GOTO(rc, done, factor_free(model, map, Kff, opts, &F));
  gdr_factor_stats fs;
  gdr_factor_get_stats(F, &fs);
  inf.nnz_l = fs.nnz_l;
  inf.flops = fs.flops;
  inf.ordering = fs.ordering_used;
  inf.t_analyse = fs.t_analyse;
  inf.t_factor = fs.t_factor;
  inf.rss_factor = gdr_timing_peak_rss_mib();

  double t1 = gdr_timing_now();
  GDR_CALL_GOTO(rc, done, gdr_factor_solve(F, b, b, 1));
  GDR_CALL_GOTO(rc, done, gdr_static_result_create(model->nnodes, model->nelems, &r));
  GDR_CALL_GOTO(rc, done, displacements(model, map, K, f, b, y, r));
  inf.t_solve = gdr_timing_now() - t1;
  double t2 = gdr_timing_now();
  GDR_CALL_GOTO(rc, done, recover_stresses(model, r));
  inf.t_stress = gdr_timing_now() - t2;
  inf.rss_stress = gdr_timing_peak_rss_mib();
  *out = r;
  r = NULL;

done:
  if (info) {
    *info = inf;
  }
  gdr_static_result_destroy(&r);
  gdr_factor_destroy(&F);
  gdr_csc_destroy(&Kff);
  gdr_csc_destroy(&K);
  gdr_dofmap_destroy(&map);
  free(f);
  free(y);
  free(b);
  return rc;
}

int gdr_static_result_create(int nnodes, int nelems, gdr_static_result **out)
{
  *out = NULL;
  GDR_CHECK(nnodes >= 0 && nelems >= 0, GDR_ERR_ARG, "negative result size");
  gdr_static_result *r = calloc(1, sizeof *r);
  GDR_CHECK(r, GDR_ERR_NOMEM, "out of memory for results");
  size_t nn = (size_t)nnodes, ne = (size_t)nelems;
  r->nnodes = nnodes;
  r->nelems = nelems;
  r->u = calloc(nn * 6 + 1, sizeof(double));
  r->reaction = calloc(nn * 6 + 1, sizeof(double));
  r->constrained = calloc(nn * 6 + 1, 1);
  r->stress = calloc(ne * GDR_NSURF * GDR_NSTRESS + 1, sizeof(double));
  r->mises = calloc(ne * GDR_NSURF + 1, sizeof(double));
  r->section = calloc(ne * GDR_NSECTION + 1, sizeof(double));
  if (!r->u || !r->reaction || !r->constrained || !r->stress || !r->mises || !r->section) {
    gdr_static_result_destroy(&r);
    GDR_CHECK(0, GDR_ERR_NOMEM, "out of memory for results of %d nodes, %d elements", nnodes,
              nelems);
  }
  *out = r;
  return 0;
}

void gdr_static_result_destroy(gdr_static_result **r)
{
  if (!r || !*r) {
    return;
  }
  free((*r)->u);
  free((*r)->reaction);
  free((*r)->constrained);
  free((*r)->stress);
  free((*r)->mises);
  free((*r)->section);
  free(*r);
  *r = NULL;
}

/* static_output.c — the files of a static step: CSV tables and the .vtu file (layouts in static.h,
 * gdr_static_write), each written atomically through file.h. */
#include "girder/static.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "girder/assembly.h"
#include "girder/csv.h"
#include "girder/error.h"
#include "girder/file.h"
#include "girder/outsel.h"
#include "girder/vtu.h"

/* ---- static step ------------------------------------------------------------------------ */

static const char *const step_files[] = {"displacements.csv",  "reactions.csv", "stress.csv",
                                         "section_forces.csv", "strain.csv",    "result.vtu",
                                         "beam_forces.csv"};
enum { FILE_VTU = 5, FILE_BEAMS = 6 };
#define NSTEP_FILES (sizeof step_files / sizeof step_files[0])

static const char *const surface_name[GDR_NSURF] = {"top", "mid", "bottom"};
static const char *const tensor_comp[GDR_NSTRESS] = {"XX", "YY", "ZZ", "XY", "YZ", "XZ"};

static int write_displacements(const char *path, const gdr_model *m, const gdr_static_result *r,
                               const gdr_outsel *sel)
{
  gdr_csv *w;
  GDR_CALL(gdr_csv_open(path, "node,ux_m,uy_m,uz_m,rx_rad,ry_rad,rz_rad", &w));
  int rc = 0;
  for (int i = 0; i < m->nnodes; i++) {
    if (!gdr_outsel_at(sel, GDR_OUT_PRINT, GDR_OUT_U, i)) {
      continue;
    }
    GDR_CALL_GOTO(rc, fail, gdr_csv_int(w, m->nodes[i].id));
    GDR_CALL_GOTO(rc, fail, gdr_csv_doubles(w, GDR_NDOF, r->u + (size_t)i * GDR_NDOF));
    GDR_CALL_GOTO(rc, fail, gdr_csv_endrow(w));
  }
  return gdr_csv_close(&w);
fail:
  gdr_csv_abort(&w);
  return rc;
}

static int write_reactions(const char *path, const gdr_model *m, const gdr_static_result *r,
                           const gdr_outsel *sel)
{
  gdr_csv *w;
  GDR_CALL(gdr_csv_open(path, "node,fx_n,fy_n,fz_n,mx_nm,my_nm,mz_nm", &w));
  int rc = 0;
  for (int i = 0; i < m->nnodes; i++) {
    const unsigned char *c = r->constrained + (size_t)i * GDR_NDOF;
    const double *f = r->reaction + (size_t)i * GDR_NDOF;
    int any = 0;
    for (int d = 0; d < GDR_NDOF; d++) {
      any |= c[d] != 0;
    }
    if (!any || !gdr_outsel_at(sel, GDR_OUT_PRINT, GDR_OUT_RF, i)) {
      continue;
    }
    GDR_CALL_GOTO(rc, fail, gdr_csv_int(w, m->nodes[i].id));
    for (int d = 0; d < GDR_NDOF; d++) {
      /* A free DOF carries no reaction; print 0 rather than assembly round-off. */
      GDR_CALL_GOTO(rc, fail, gdr_csv_double(w, c[d] ? f[d] : 0.0));
    }
    GDR_CALL_GOTO(rc, fail, gdr_csv_endrow(w));
  }
  return gdr_csv_close(&w);
fail:
  gdr_csv_abort(&w);
  return rc;
}

static int write_stress(const char *path, const gdr_model *m, const gdr_static_result *r,
                        const gdr_outsel *sel)
{
  gdr_csv *w;
  GDR_CALL(
      gdr_csv_open(path, "element,surface,sxx_pa,syy_pa,szz_pa,sxy_pa,syz_pa,sxz_pa,mises_pa", &w));
  int rc = 0;
  for (int e = 0; e < m->nelems; e++) {
    if (!gdr_outsel_at(sel, GDR_OUT_PRINT, GDR_OUT_S, e)) {
      continue;
    }
    for (int s = 0; s < GDR_NSURF; s++) {
      size_t k = (size_t)e * GDR_NSURF + (size_t)s;
      GDR_CALL_GOTO(rc, fail, gdr_csv_int(w, m->elems[e].id));
      GDR_CALL_GOTO(rc, fail, gdr_csv_str(w, surface_name[s]));
      GDR_CALL_GOTO(rc, fail, gdr_csv_doubles(w, GDR_NSTRESS, r->stress + k * GDR_NSTRESS));
      GDR_CALL_GOTO(rc, fail, gdr_csv_double(w, r->mises[k]));
      GDR_CALL_GOTO(rc, fail, gdr_csv_endrow(w));
    }
  }
  return gdr_csv_close(&w);
fail:
  gdr_csv_abort(&w);
  return rc;
}

/* 1 if key k is asked for at destination d by the step's own cards of its kind (RF in the .vtu,
 * E anywhere: written on request only) */
static int requested(const gdr_outsel *sel, int d, int k)
{
  return sel && sel->given[d][gdr_out_key_on_elements(k)] && sel->on[d][k];
}

static int write_strain(const char *path, const gdr_model *m, const gdr_static_result *r,
                        const gdr_outsel *sel)
{
  gdr_csv *w;
  GDR_CALL(gdr_csv_open(path, "element,surface,exx,eyy,ezz,exy,eyz,exz", &w));
  int rc = 0;
  for (int e = 0; e < m->nelems; e++) {
    if (!gdr_outsel_at(sel, GDR_OUT_PRINT, GDR_OUT_E, e)) {
      continue;
    }
    double eps[GDR_NSURF * GDR_NSTRESS];
    gdr_static_elem_strains(m, r->stress, e, eps);
    for (int s = 0; s < GDR_NSURF; s++) {
      GDR_CALL_GOTO(rc, fail, gdr_csv_int(w, m->elems[e].id));
      GDR_CALL_GOTO(rc, fail, gdr_csv_str(w, surface_name[s]));
      GDR_CALL_GOTO(rc, fail, gdr_csv_doubles(w, GDR_NSTRESS, eps + s * GDR_NSTRESS));
      GDR_CALL_GOTO(rc, fail, gdr_csv_endrow(w));
    }
  }
  return gdr_csv_close(&w);
fail:
  gdr_csv_abort(&w);
  return rc;
}

static int write_section(const char *path, const gdr_model *m, const gdr_static_result *r,
                         const gdr_outsel *sel)
{
  gdr_csv *w;
  GDR_CALL(gdr_csv_open(
      path, "element,n11_n_m,n22_n_m,n12_n_m,m11_nm_m,m22_nm_m,m12_nm_m,q1_n_m,q2_n_m", &w));
  int rc = 0;
  for (int e = 0; e < m->nelems; e++) {
    if (!gdr_outsel_at(sel, GDR_OUT_PRINT, GDR_OUT_SF, e)) {
      continue;
    }
    GDR_CALL_GOTO(rc, fail, gdr_csv_int(w, m->elems[e].id));
    GDR_CALL_GOTO(rc, fail,
                  gdr_csv_doubles(w, GDR_NSECTION, r->section + (size_t)e * GDR_NSECTION));
    GDR_CALL_GOTO(rc, fail, gdr_csv_endrow(w));
  }
  return gdr_csv_close(&w);
fail:
  gdr_csv_abort(&w);
  return rc;
}

/* Copy ncomp columns starting at first from rows of width stride into dst (n x ncomp); NaN in
 * the rows that key k's .vtu request leaves out. */
static void gather(double *dst, const double *src, size_t n, int stride, int first, int ncomp,
                   const gdr_outsel *sel, int k)
{
  for (size_t i = 0; i < n; i++) {
    int in = gdr_outsel_at(sel, GDR_OUT_FILE, k, (int)i);
    for (int c = 0; c < ncomp; c++) {
      dst[i * (size_t)ncomp + (size_t)c] =
          in ? src[i * (size_t)stride + (size_t)(first + c)] : NAN;
    }
  }
}

/* the stress and von Mises arrays of the three surfaces, named prefix + stress_top ... */
static int vtu_stresses(gdr_vtu *w, const double *stress, const double *mises, size_t ne,
                        const char *prefix, double *buf, const gdr_outsel *sel)
{
  for (int s = 0; s < GDR_NSURF; s++) {
    char name[48];
    snprintf(name, sizeof name, "%sstress_%s", prefix, surface_name[s]);
    gather(buf, stress + (size_t)s * GDR_NSTRESS, ne, GDR_NSURF * GDR_NSTRESS, 0, GDR_NSTRESS,
           sel, GDR_OUT_S);
    GDR_CALL(gdr_vtu_cell_data(w, name, GDR_NSTRESS, buf));
    GDR_CALL(gdr_vtu_component_names(w, tensor_comp));
  }
  for (int s = 0; s < GDR_NSURF; s++) {
    char name[48];
    snprintf(name, sizeof name, "%smises_%s", prefix, surface_name[s]);
    gather(buf, mises, ne, GDR_NSURF, s, 1, sel, GDR_OUT_S);
    GDR_CALL(gdr_vtu_cell_data(w, name, 1, buf));
  }
  return 0;
}

/* prefix + strain_top, strain_mid, strain_bottom: each element's strains once (its material
 * looked up once), then the three surfaces */
static int vtu_strains(gdr_vtu *w, const gdr_model *m, const double *stress, const char *prefix,
                       double *buf, const gdr_outsel *sel)
{
  const size_t ne = (size_t)m->nelems;
  double *eps = malloc((GDR_NSURF * GDR_NSTRESS * ne + 1) * sizeof *eps);
  GDR_CHECK(eps, GDR_ERR_NOMEM, "out of memory for the strains");
  for (size_t e = 0; e < ne; e++) {
    gdr_static_elem_strains(m, stress, (int)e, eps + e * GDR_NSURF * GDR_NSTRESS);
  }
  int rc = 0;
  for (int s = 0; s < GDR_NSURF && rc == 0; s++) {
    char name[48];
    snprintf(name, sizeof name, "%sstrain_%s", prefix, surface_name[s]);
    gather(buf, eps + (size_t)s * GDR_NSTRESS, ne, GDR_NSURF * GDR_NSTRESS, 0, GDR_NSTRESS, sel,
           GDR_OUT_E);
    rc = gdr_vtu_cell_data(w, name, GDR_NSTRESS, buf);
    rc = rc < 0 ? rc : gdr_vtu_component_names(w, tensor_comp);
  }
  free(eps);
  return rc;
}

/* prefix + section_N, section_M, section_Q */
static int vtu_sections(gdr_vtu *w, const double *section, size_t ne, const char *prefix,
                        double *buf, const gdr_outsel *sel)
{
  static const char *const what[3] = {"N", "M", "Q"};
  static const char *const comp[3][3] = {{"n11", "n22", "n12"}, {"m11", "m22", "m12"},
                                         {"q1", "q2", NULL}};
  static const int first[3] = {0, 3, 6}, ncomp[3] = {3, 3, 2};
  for (int q = 0; q < 3; q++) {
    char name[48];
    snprintf(name, sizeof name, "%ssection_%s", prefix, what[q]);
    gather(buf, section, ne, GDR_NSECTION, first[q], ncomp[q], sel, GDR_OUT_SF);
    GDR_CALL(gdr_vtu_cell_data(w, name, ncomp[q], buf));
    GDR_CALL(gdr_vtu_component_names(w, comp[q]));
  }
  return 0;
}

int gdr_static_vtu_cells(gdr_vtu *w, const gdr_model *m, const double *stress,
                         const double *mises, const double *section, const char *prefix,
                         const gdr_outsel *sel, double *buf)
{
  const size_t ne = (size_t)m->nelems;
  if (gdr_outsel_any(sel, GDR_OUT_FILE, GDR_OUT_S)) {
    GDR_CALL(vtu_stresses(w, stress, mises, ne, prefix, buf, sel));
  }
  if (requested(sel, GDR_OUT_FILE, GDR_OUT_E)) {
    GDR_CALL(vtu_strains(w, m, stress, prefix, buf, sel));
  }
  if (gdr_outsel_any(sel, GDR_OUT_FILE, GDR_OUT_SF)) {
    GDR_CALL(vtu_sections(w, section, ne, prefix, buf, sel));
  }
  return 0;
}

/* The .vtu of the step: U and R, the stresses and section forces (girder's default set), or
 * what the step's *NODE FILE / *EL FILE requests ask for, RF and RM (reactions, 0 at free
 * DOFs) among them. */
static int write_vtu(const char *path, const gdr_model *m, const gdr_static_result *r,
                     const gdr_outsel *sel)
{
  size_t nn = (size_t)m->nnodes, ne = (size_t)m->nelems;
  size_t nbuf = nn * 3 > ne * GDR_NSTRESS ? nn * 3 : ne * GDR_NSTRESS;
  double *buf = malloc((nbuf + 1) * sizeof *buf);
  double *rf = NULL;
  gdr_vtu *w = NULL;
  int rc = 0;
  const int reactions = requested(sel, GDR_OUT_FILE, GDR_OUT_RF);
  GDR_CHECK_GOTO(rc, done, buf, GDR_ERR_NOMEM, "out of memory writing %s", path);
  GDR_CALL_GOTO(rc, done, gdr_vtu_begin_model(path, m, &w));
  GDR_CALL_GOTO(rc, done,
                gdr_vtu_field_text(w, "units", "U [m]; R [rad]; RF [N]; RM [N m]; stress_*, "
                                               "mises_* [Pa]; strain_* [-]; section_N, "
                                               "section_Q [N/m]; section_M [N m/m]; NaN: not "
                                               "requested there"));
  if (gdr_outsel_any(sel, GDR_OUT_FILE, GDR_OUT_U)) {
    gather(buf, r->u, nn, GDR_NDOF, 0, 3, sel, GDR_OUT_U);
    GDR_CALL_GOTO(rc, done, gdr_vtu_point_data(w, "U", 3, buf));
    gather(buf, r->u, nn, GDR_NDOF, 3, 3, sel, GDR_OUT_U);
    GDR_CALL_GOTO(rc, done, gdr_vtu_point_data(w, "R", 3, buf));
  }
  if (reactions) {
    rf = malloc((GDR_NDOF * nn + 1) * sizeof *rf);
    GDR_CHECK_GOTO(rc, done, rf, GDR_ERR_NOMEM, "out of memory writing %s", path);
    for (size_t i = 0; i < GDR_NDOF * nn; i++) {
      rf[i] = r->constrained[i] ? r->reaction[i] : 0.0;
    }
    gather(buf, rf, nn, GDR_NDOF, 0, 3, sel, GDR_OUT_RF);
    GDR_CALL_GOTO(rc, done, gdr_vtu_point_data(w, "RF", 3, buf));
    gather(buf, rf, nn, GDR_NDOF, 3, 3, sel, GDR_OUT_RF);
    GDR_CALL_GOTO(rc, done, gdr_vtu_point_data(w, "RM", 3, buf));
  }
  GDR_CALL_GOTO(rc, done, gdr_static_vtu_cells(w, m, r->stress, r->mises, r->section, "", sel,
                                               buf));
  GDR_CALL_GOTO(rc, done, gdr_vtu_model_ids(w, m));
  rc = gdr_vtu_end(&w);
done:
  gdr_vtu_abort(&w);
  free(buf);
  free(rf);
  return rc;
}

typedef int (*step_writer)(const char *, const gdr_model *, const gdr_static_result *,
                           const gdr_outsel *);

/* 1 if file k of step_files is written under selection sel */
/* The B31 beams of the model whose section forces the step writes. */
static int beams_written(const gdr_model *m, const gdr_outsel *sel)
{
  int n = 0;
  for (int k = 0; k < m->ndiscrete; k++) {
    n += m->discrete[k].type == GDR_DISC_B31 && gdr_outsel_beam(sel, k);
  }
  return n;
}

/* beam_forces.csv: both ends of each B31 in its own frame (t along n1 -> n2, n1, n2 = t x n1),
 * N > 0 in tension. */
static int write_beam_forces(const char *path, const gdr_model *m, const gdr_static_result *r,
                             const gdr_outsel *sel)
{
  gdr_csv *w;
  GDR_CALL(gdr_csv_open(path, "element,end,node,n_n,v1_n,v2_n,t_nm,m1_nm,m2_nm", &w));
  int rc = 0;
  for (int k = 0; k < m->ndiscrete; k++) {
    if (m->discrete[k].type != GDR_DISC_B31 || !gdr_outsel_beam(sel, k)) {
      continue;
    }
    double sf[2][6];
    GDR_CALL_GOTO(rc, fail, gdr_assembly_beam_forces(m, k, r->u, sf));
    for (int a = 0; a < 2; a++) {
      for (int j = 0; j < 6; j++) {
        sf[a][j] += 0.0; /* -0 (a force the load does not make) written as 0 */
      }
      GDR_CALL_GOTO(rc, fail, gdr_csv_int(w, m->discrete[k].id));
      GDR_CALL_GOTO(rc, fail, gdr_csv_int(w, a + 1));
      GDR_CALL_GOTO(rc, fail, gdr_csv_int(w, m->nodes[m->discrete[k].node[a]].id));
      GDR_CALL_GOTO(rc, fail, gdr_csv_doubles(w, 6, sf[a]));
      GDR_CALL_GOTO(rc, fail, gdr_csv_endrow(w));
    }
  }
  return gdr_csv_close(&w);
fail:
  gdr_csv_abort(&w);
  return rc;
}

static int file_selected(const gdr_model *m, const gdr_outsel *sel, size_t k)
{
  static const int key[FILE_VTU] = {GDR_OUT_U, GDR_OUT_RF, GDR_OUT_S, GDR_OUT_SF, GDR_OUT_E};
  if (k == FILE_BEAMS) {
    return beams_written(m, sel) > 0;
  }
  if (k < FILE_VTU) {
    return key[k] == GDR_OUT_E ? requested(sel, GDR_OUT_PRINT, GDR_OUT_E)
                               : gdr_outsel_any(sel, GDR_OUT_PRINT, key[k]);
  }
  int any = 0;
  for (int j = 0; j < GDR_OUT_NKEYS; j++) {
    any |= j == GDR_OUT_E ? requested(sel, GDR_OUT_FILE, j) : gdr_outsel_any(sel, GDR_OUT_FILE, j);
  }
  return any;
}

int gdr_static_write(const char *stepdir, const gdr_model *model, const gdr_static_result *r,
                     const gdr_outsel *sel)
{
  GDR_CHECK(stepdir && stepdir[0] && model && r, GDR_ERR_ARG,
            "gdr_static_write: missing argument");
  GDR_CHECK(r->nnodes == model->nnodes && r->nelems == model->nelems, GDR_ERR_ARG,
            "%s: result has %d nodes / %d elements, model %d / %d", stepdir, r->nnodes, r->nelems,
            model->nnodes, model->nelems);
  GDR_CHECK((model->nnodes == 0 || (model->nodes && r->u && r->reaction && r->constrained)) &&
                (model->nelems == 0 || (model->elems && r->stress && r->mises && r->section)),
            GDR_ERR_ARG, "%s: model or result arrays missing", stepdir);
  for (int e = 0; e < model->nelems; e++) {
    for (int k = 0; k < gdr_elem_nnodes(model->elems[e].type); k++) {
      int n = model->elems[e].node[k];
      GDR_CHECK(n >= 0 && n < model->nnodes, GDR_ERR_ARG,
                "%s: element %d refers to node index %d, model has %d nodes", stepdir,
                model->elems[e].id, n, model->nnodes);
    }
  }
  static const step_writer writer[NSTEP_FILES] = {write_displacements, write_reactions,
                                                  write_stress,        write_section,
                                                  write_strain,        write_vtu,
                                                  write_beam_forces};
  int created = 0;
  GDR_CALL(gdr_file_mkdir(stepdir, &created));
  int rc = 0;
  for (size_t k = 0; k < NSTEP_FILES && rc == 0; k++) {
    char *p = gdr_file_join(stepdir, step_files[k]);
    if (!p) {
      rc = gdr_error_push(GDR_ERR_NOMEM, __func__, __FILE__, __LINE__,
                          "out of memory for paths in %s", stepdir);
      break;
    }
    if (file_selected(model, sel, k)) {
      rc = writer[k](p, model, r, sel);
    } else {
      unlink(p); /* not requested: an earlier run's file would pass for this one's */
    }
    free(p);
  }
  if (rc < 0) {
    /* Leave no mix of this run's and an earlier run's files: a failed step has no results. */
    for (size_t k = 0; k < NSTEP_FILES; k++) {
      char *p = gdr_file_join(stepdir, step_files[k]);
      if (p) {
        unlink(p);
        free(p);
      }
    }
    (void)gdr_file_clean_tmp(stepdir); /* its own failure is already in the chain */
    if (created) {
      rmdir(stepdir); /* only if now empty */
    }
    gdr_error_push(rc, __func__, __FILE__, __LINE__, "writing static step results to %s", stepdir);
  }
  return rc;
}

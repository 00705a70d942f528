/* passage_output.c — the files of a *PASSAGE step (gdr_passage_step_write): envelope.vtu,
 * passage.pvd with frame-<k>.vtu, monitors.csv, extremes.csv, summary.csv; and the human
 * summary (gdr_passage_step_report: DAF, peak sigma_x and tau_xz with element, surface, time and
 * vehicle position). VTK layout of vtu.h: tensors XX YY ZZ XY YZ XZ, one quad per element in
 * model order. */
#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

#include "girder/csv.h"
#include "girder/error.h"
#include "girder/shell.h"
#include "girder/static.h"
#include "girder/threads.h"
#include "girder/timing.h"
#include "girder/vtu.h"
#include "passage_fatigue.h"
#include "passage_internal.h"
#include "passage_sweep.h"

static const char *const surf_name[3] = {"top", "mid", "bottom"};
/* the tensor components, then the von Mises stress (psg_extreme.comp) */
static const char *const comp_name[7] = {"sxx", "syy", "szz", "sxy", "syz", "sxz", "mises"};
static const char *const kind_name[2] = {"max", "min"};
static const char *const tensor_names[6] = {"XX", "YY", "ZZ", "XY", "YZ", "XZ"};

/* what the writers read */
typedef struct out_ctx {
  const gdr_model *m;
  const psg_spec *sp;
  const psg_result *r;
  int by_case; /* the envelope of a sweep: r's time axis holds the case numbers */
} out_ctx;

/* ------------------------------------------------------------------ VTU */

typedef struct mesh {
  double *xyz;
  int *conn;
  int *eid;
} mesh;

static void mesh_free(mesh *g)
{
  free(g->xyz);
  free(g->conn);
  free(g->eid);
}

static int mesh_make(const gdr_model *m, mesh *g)
{
  g->xyz = malloc(sizeof(double) * 3 * (size_t)m->nnodes);
  g->conn = malloc(sizeof(int) * GDR_ELEM_MAXNODES * (size_t)m->nelems);
  g->eid = malloc(sizeof(int) * (size_t)m->nelems);
  if (!g->xyz || !g->conn || !g->eid) {
    mesh_free(g);
    return gdr_error_push(GDR_ERR_NOMEM, __func__, __FILE__, __LINE__, "out of memory");
  }
  for (int i = 0; i < m->nnodes; i++) {
    memcpy(g->xyz + 3 * (size_t)i, m->nodes[i].x, 3 * sizeof(double));
  }
  for (int e = 0; e < m->nelems; e++) {
    gdr_vtu_elem_cell(&m->elems[e], g->conn + GDR_ELEM_MAXNODES * (size_t)e);
    g->eid[e] = m->elems[e].id;
  }
  return 0;
}

/* per element (model order) one value of surface s from a row-order array: comp c of the
 * 6-tensor (c >= 0) or the per-group array (c < 0) */
static void gather(const psg_result *r, const double *rows, int s, int c, double *out)
{
  const gdr_modalstress *ms = r->ms;
  for (int k = 0; k < ms->nelems; k++) {
    size_t base = (size_t)k * GDR_MS_ROWS + 6 * (size_t)s;
    out[ms->order[k]] = c >= 0 ? rows[base + (size_t)c] : rows[base / 6];
  }
}

/* the same for the time of a row-order array of time indices */
static void gather_t(const psg_result *r, const int *it, int s, int c, double *out)
{
  const gdr_modalstress *ms = r->ms;
  for (int k = 0; k < ms->nelems; k++) {
    size_t base = (size_t)k * GDR_MS_ROWS + 6 * (size_t)s;
    out[ms->order[k]] = r->t[c >= 0 ? it[base + (size_t)c] : it[base / 6]];
  }
}

static void gather_tensor(const psg_result *r, const double *rows, int s, double *out)
{
  const gdr_modalstress *ms = r->ms;
  for (int k = 0; k < ms->nelems; k++) {
    memcpy(out + 6 * (size_t)ms->order[k], rows + (size_t)k * GDR_MS_ROWS + 6 * (size_t)s,
           6 * sizeof(double));
  }
}

/* the tensor array `name` of surface s from row-order rows, with its component names; a: work of
 * 6 nelems doubles */
static int put_tensor(gdr_vtu *w, const psg_result *r, const char *name, const double *rows, int s,
                      double *a)
{
  gather_tensor(r, rows, s, a);
  GDR_CALL(gdr_vtu_cell_data(w, name, 6, a));
  GDR_CALL(gdr_vtu_component_names(w, tensor_names));
  return 0;
}

/* The envelope arrays of surface s: max and min of sigma_x and tau_xz with their times, the von
 * Mises max and its time, the max and min tensors. a: work of 6 nelems doubles. */
static int envelope_surface(gdr_vtu *w, const psg_result *r, int by_case, int s, double *a)
{
  const char *at = by_case ? "case" : "t";
  static const int comps[2] = {0, 5};
  const double *val[2] = {r->env_max, r->env_min};
  const int *step[2] = {r->env_imax, r->env_imin};
  char name[64];
  for (int q = 0; q < 2; q++) {
    int c = comps[q];
    for (int k = 0; k < 2; k++) {
      snprintf(name, sizeof name, "%s_%s_%s", comp_name[c], kind_name[k], surf_name[s]);
      gather(r, val[k], s, c, a);
      GDR_CALL(gdr_vtu_cell_data(w, name, 1, a));
    }
    for (int k = 0; k < 2; k++) {
      snprintf(name, sizeof name, "%s_%s%s_%s", comp_name[c], at, kind_name[k], surf_name[s]);
      gather_t(r, step[k], s, c, a);
      GDR_CALL(gdr_vtu_cell_data(w, name, 1, a));
    }
  }
  snprintf(name, sizeof name, "mises_max_%s", surf_name[s]);
  gather(r, r->mis_max, s, -1, a);
  GDR_CALL(gdr_vtu_cell_data(w, name, 1, a));
  snprintf(name, sizeof name, "mises_%smax_%s", at, surf_name[s]);
  gather_t(r, r->mis_imax, s, -1, a);
  GDR_CALL(gdr_vtu_cell_data(w, name, 1, a));
  for (int k = 0; k < 2; k++) {
    snprintf(name, sizeof name, "stress_%s_%s", kind_name[k], surf_name[s]);
    GDR_CALL(put_tensor(w, r, name, val[k], s, a));
  }
  return 0;
}

static int write_envelope(const char *dir, const out_ctx *o, const mesh *g)
{
  const gdr_model *m = o->m;
  char path[4200];
  snprintf(path, sizeof path, "%s/envelope.vtu", dir);
  gdr_vtu *w = NULL;
  GDR_CALL(gdr_vtu_begin_cells(path, m->nnodes, g->xyz, m->nelems, g->conn, GDR_ELEM_MAXNODES, &w));
  int rc = 0;
  double *a = malloc(sizeof(double) * 6 * (size_t)m->nelems);
  GDR_CHECK_GOTO(rc, fail, a, GDR_ERR_NOMEM, "envelope: out of memory");
  /* the first entry that names an array gives its unit (the times before the stresses) */
  GDR_CALL_GOTO(rc, fail,
                gdr_vtu_field_text(w, "units",
                                   o->by_case ? "*_casemax_*, *_casemin_* [-] (the sweep's case, "
                                                "from 1); sxx_*, sxz_*, mises_*, stress_* [Pa]; "
                                                "element_id [-]"
                                              : "*_tmax_*, *_tmin_* [s]; sxx_*, sxz_*, mises_*, "
                                                "stress_* [Pa]; element_id [-]"));
  for (int s = 0; s < 3; s++) {
    GDR_CALL_GOTO(rc, fail, envelope_surface(w, o->r, o->by_case, s, a));
  }
  GDR_CALL_GOTO(rc, fail, gdr_vtu_cell_data_int(w, "element_id", 1, g->eid));
  free(a);
  GDR_CALL(gdr_vtu_end(&w));
  return 0;
fail:
  free(a);
  gdr_vtu_abort(&w);
  return rc;
}

/* Frame f into path: the displacements U, and per surface the stress tensor and the von Mises
 * stress. a: work of 6 nelems doubles, u: of 3 nnodes. */
static int write_frame(const char *path, const out_ctx *o, const mesh *g, int f, double *a,
                       double *u)
{
  const gdr_model *m = o->m;
  const psg_result *r = o->r;
  size_t nn = (size_t)m->nnodes;
  gdr_vtu *w = NULL;
  GDR_CALL(gdr_vtu_begin_cells(path, m->nnodes, g->xyz, m->nelems, g->conn, GDR_ELEM_MAXNODES, &w));
  int rc = 0;
  GDR_CALL_GOTO(rc, fail, gdr_vtu_field_value(w, "time_s", r->t[r->frame_it[f]]));
  GDR_CALL_GOTO(rc, fail, gdr_vtu_field_text(w, "units", "U [m]; stress_*, mises_* [Pa]; "
                                                         "element_id [-]"));
  const double *uf = r->frame_u + (size_t)f * 6 * nn;
  for (size_t i = 0; i < nn; i++) {
    memcpy(u + 3 * i, uf + 6 * i, 3 * sizeof(double));
  }
  GDR_CALL_GOTO(rc, fail, gdr_vtu_point_data(w, "U", 3, u));
  const double *sf = r->frame_s + (size_t)f * (size_t)r->nrow;
  for (int s = 0; s < 3; s++) {
    char name[32];
    snprintf(name, sizeof name, "stress_%s", surf_name[s]);
    GDR_CALL_GOTO(rc, fail, put_tensor(w, r, name, sf, s, a));
    for (int k = 0; k < m->nelems; k++) {
      a[k] = gdr_mises(a + 6 * (size_t)k); /* in place: a[k] read before overwritten */
    }
    snprintf(name, sizeof name, "mises_%s", surf_name[s]);
    GDR_CALL_GOTO(rc, fail, gdr_vtu_cell_data(w, name, 1, a));
  }
  GDR_CALL_GOTO(rc, fail, gdr_vtu_cell_data_int(w, "element_id", 1, g->eid));
  GDR_CALL(gdr_vtu_end(&w));
  return 0;
fail:
  gdr_vtu_abort(&w);
  return rc;
}

/* The frames' writers: frames taken in turn from *next, each worker with its own work arrays.
 * Each frame is its own file, written whole by one worker, so the files do not depend on which
 * worker wrote which (the digests of the run's manifest are kept under a lock, file.c). */
typedef struct frame_job {
  const char *dir;
  const out_ctx *o;
  const mesh *g;
  atomic_int *next;
} frame_job;

static int frame_worker(void *arg)
{
  const frame_job *j = arg;
  const psg_result *r = j->o->r;
  double *a = malloc(sizeof(double) * 6 * (size_t)j->o->m->nelems);
  double *u = malloc(sizeof(double) * 3 * (size_t)j->o->m->nnodes);
  int rc = 0;
  GDR_CHECK_GOTO(rc, done, a && u, GDR_ERR_NOMEM, "frames: out of memory");
  char path[4200];
  for (int f; (f = atomic_fetch_add(j->next, 1)) < r->nframes;) {
    snprintf(path, sizeof path, "%s/frame-%d.vtu", j->dir, f);
    GDR_CALL_GOTO(rc, done, write_frame(path, j->o, j->g, f, a, u));
  }
done:
  if (rc < 0) {
    atomic_store(j->next, r->nframes); /* the other workers stop after their frame */
  }
  free(a);
  free(u);
  return rc;
}

/* frame-<k>.vtu, on up to nthreads threads, and the passage.pvd that lists them with their times
 * (none without frames) */
static int write_frames(const char *dir, const out_ctx *o, const mesh *g, int nthreads)
{
  const psg_result *r = o->r;
  if (r->nframes == 0) {
    return 0;
  }
  double *times = malloc(sizeof(double) * (size_t)r->nframes);
  char(*names)[32] = malloc(sizeof *names * (size_t)r->nframes);
  const char **files = malloc(sizeof(char *) * (size_t)r->nframes);
  int rc = 0;
  GDR_CHECK_GOTO(rc, done, times && names && files, GDR_ERR_NOMEM, "frames: out of memory");
  for (int f = 0; f < r->nframes; f++) {
    snprintf(names[f], sizeof names[f], "frame-%d.vtu", f);
    files[f] = names[f];
    times[f] = r->t[r->frame_it[f]];
  }
  atomic_int next;
  atomic_init(&next, 0);
  int nt = nthreads < 1 ? 1 : nthreads > GDR_THREADS_MAX ? GDR_THREADS_MAX : nthreads;
  nt = nt > r->nframes ? r->nframes : nt;
  frame_job job[GDR_THREADS_MAX];
  for (int k = 0; k < nt; k++) {
    job[k] = (frame_job){dir, o, g, &next};
  }
  GDR_CALL_GOTO(rc, done, gdr_threads_run(nt, frame_worker, job, sizeof job[0]));
  char path[4200];
  snprintf(path, sizeof path, "%s/passage.pvd", dir);
  GDR_CALL_GOTO(rc, done, gdr_vtu_write_pvd(path, r->nframes, times, files));
done:
  free(times);
  free(names);
  free(files);
  return rc;
}

/* ------------------------------------------------------------------ finite results */

/* GDR_ERR_NUMERIC: quantity what (formatted by the caller) is v at step n of r; n < 0: a value
 * of the whole passage */
static int not_finite(const psg_result *r, const char *what, double v, long n)
{
  if (n < 0 || n >= r->nt) {
    return gdr_error_push(GDR_ERR_NUMERIC, __func__, __FILE__, __LINE__,
                          "*PASSAGE: %s is not finite (%g)", what, v);
  }
  return gdr_error_push(GDR_ERR_NUMERIC, __func__, __FILE__, __LINE__,
                        "*PASSAGE: %s is not finite (%g) at step %ld of %d (t = %.6g s)", what, v,
                        n + 1, r->nt, r->t[n]);
}

/* every value of monitors.csv, step by step: the first non-finite one with its column */
static int check_monitors(const psg_result *r)
{
  for (long n = 0; n < r->nt; n++) {
    const double *row = r->mon + (size_t)n * r->nmoncol;
    for (int c = 0; c < r->nmoncol; c++) {
      if (!isfinite(row[c])) {
        const char *col = r->moncol[c];
        size_t len = strlen(col);
        char what[GDR_NAME_LEN + 64];
        snprintf(what, sizeof what, "the %s %s of monitors.csv",
                 len > 3 && strcmp(col + len - 3, "_pa") == 0 ? "stress"
                 : strncmp(col, "w_mid", 5) == 0              ? "deflection"
                                                              : "displacement",
                 col);
        return not_finite(r, what, row[c], n);
      }
    }
  }
  return 0;
}

/* the displacements and stresses of every frame */
static int check_frames(const gdr_model *m, const psg_result *r)
{
  static const char *const dof[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  size_t nd = 6 * (size_t)m->nnodes;
  char what[160];
  for (int f = 0; f < r->nframes; f++) {
    const double *u = r->frame_u + (size_t)f * nd, *sf = r->frame_s + (size_t)f * r->nrow;
    for (size_t g = 0; g < nd; g++) {
      if (!isfinite(u[g])) {
        snprintf(what, sizeof what, "the displacement %s of node %d in frame %d", dof[g % 6],
                 m->nodes[g / 6].id, f);
        return not_finite(r, what, u[g], r->frame_it[f]);
      }
    }
    for (int row = 0; row < r->nrow; row++) {
      if (!isfinite(sf[row])) {
        snprintf(what, sizeof what, "the stress %s at element %d (%s) in frame %d",
                 comp_name[row % 6], m->elems[r->ms->order[row / GDR_MS_ROWS]].id,
                 surf_name[(row % GDR_MS_ROWS) / 6], f);
        return not_finite(r, what, sf[row], r->frame_it[f]);
      }
    }
  }
  return 0;
}

/* the first step at which monitor column col has the magnitude of v, -1 if none */
static long step_of(const psg_result *r, int col, double v)
{
  for (long n = 0; n < r->nt; n++) {
    if (fabs(r->mon[(size_t)n * r->nmoncol + col]) == fabs(v)) {
      return n;
    }
  }
  return -1;
}

/* the extremes and the summary: peaks, their quasi-static values, the DAFs (at the step of the
 * dynamic peak), the beam */
static int check_summary(const gdr_model *m, const psg_result *r)
{
  char what[160];
  for (int i = 0; i < PSG_NEXTREME; i++) {
    const psg_extreme *e = &r->ex[i];
    if (!isfinite(e->v)) {
      snprintf(what, sizeof what, "the %s %s stress (extremes.csv, element %d, %s)",
               kind_name[e->kind], comp_name[e->comp], m->elems[e->elem].id, surf_name[e->surf]);
      return not_finite(r, what, e->v, e->it);
    }
  }
  const struct {
    const char *what;
    double v;
    long n;
  } q[] = {
      {"the quasi-static sigma_x at the peak element", r->sx_peak_static, r->ex[0].it},
      {"the DAF of sigma_x at the peak element", r->daf_s, r->ex[0].it},
      {"the beam's first frequency", r->has_beam ? r->f_beam : 0.0, -1},
      {"the beam's bending stiffness EI", r->has_beam ? r->beam_EI : 0.0, -1},
      {"the beam's mass per length", r->has_beam ? r->beam_mu : 0.0, -1},
  };
  for (size_t k = 0; k < sizeof q / sizeof q[0]; k++) {
    if (!isfinite(q[k].v)) {
      return not_finite(r, q[k].what, q[k].v, q[k].n);
    }
  }
  for (int k = 0; k < r->nspan; k++) {
    long nw = step_of(r, r->col_span + 2 * k, r->w_span_max[k]);
    snprintf(what, sizeof what, "the DAF of the midspan deflection of span %d", k + 1);
    if (!isfinite(r->daf_span[k])) {
      return not_finite(r, what, r->daf_span[k], nw);
    }
  }
  if (r->col_beam >= 0) {
    long nb = step_of(r, r->col_beam, r->beam_w_max);
    if (!isfinite(r->beam_w_max) || !isfinite(r->beam_w_static) || !isfinite(r->daf_beam)) {
      return not_finite(r, "the DAF of the VBI's midspan deflection", r->daf_beam, nb);
    }
  }
  for (int k = 0; k < r->ndaf; k++) {
    const psg_daf *d = &r->daf[k];
    snprintf(what, sizeof what, "the DAF of %s %s (daf.csv)", d->name, d->qty);
    if (!isfinite(d->daf) || !isfinite(d->stat)) {
      return not_finite(r, what, isfinite(d->daf) ? d->stat : d->daf, d->it);
    }
  }
  return 0;
}

/* the contact histories (contact.csv) */
static int check_contacts(const psg_result *r)
{
  for (long n = 0; n < r->nt; n++) {
    for (int a = 0; a < r->ncontact; a++) {
      double f = r->cf[(size_t)n * r->ncontact + a], w = r->cw ? r->cw[(size_t)n * r->ncontact + a] : 0.0;
      if (!isfinite(f) || !isfinite(w)) {
        char what[96];
        snprintf(what, sizeof what, "the %s of axle %d (contact.csv)",
                 isfinite(f) ? "deflection under the wheels" : "contact force", a + 1);
        return not_finite(r, what, isfinite(f) ? w : f, n);
      }
    }
  }
  return 0;
}

int psg_result_check(const gdr_model *m, const psg_result *r)
{
  GDR_CALL(check_monitors(r));
  GDR_CALL(check_frames(m, r));
  GDR_CALL(check_summary(m, r));
  GDR_CALL(check_contacts(r));
  return 0;
}

/* ------------------------------------------------------------------ CSV */

int psg_write_csv(const char *dir, const char *file, const char *header, int digits,
                  int (*rows)(gdr_csv *w, const void *arg), const void *arg)
{
  char path[4200];
  snprintf(path, sizeof path, "%s/%s", dir, file);
  gdr_csv *w = NULL;
  GDR_CALL(gdr_csv_open(path, header, &w));
  int rc = 0;
  if (digits > 0) {
    GDR_CALL_GOTO(rc, fail, gdr_csv_set_digits(w, digits));
  }
  GDR_CALL_GOTO(rc, fail, rows(w, arg));
  GDR_CALL(gdr_csv_close(&w));
  return 0;
fail:
  gdr_csv_abort(&w);
  return rc;
}

static int monitor_rows(gdr_csv *w, const void *arg)
{
  const out_ctx *o = arg;
  const psg_result *r = o->r;
  for (int t = 0; t < r->nt; t++) {
    GDR_CALL(gdr_csv_double(w, r->t[t]));
    GDR_CALL(gdr_csv_double(w, r->xfront[t]));
    GDR_CALL(gdr_csv_doubles(w, r->nmoncol, r->mon + (size_t)t * r->nmoncol));
    GDR_CALL(gdr_csv_endrow(w));
  }
  return 0;
}

static int write_monitors(const char *dir, const out_ctx *o)
{
  const psg_result *r = o->r;
  size_t cap = 64 + (size_t)r->nmoncol * (GDR_NAME_LEN + 18);
  char *hdr = malloc(cap);
  GDR_CHECK(hdr, GDR_ERR_NOMEM, "monitors: out of memory");
  size_t n = (size_t)snprintf(hdr, cap, "t_s,x_front_m");
  for (int c = 0; c < r->nmoncol; c++) {
    n += (size_t)snprintf(hdr + n, cap - n, ",%s", r->moncol[c]);
  }
  int rc = 0;
  /* with *FATIGUE every digit: the history it counted, recounted from the file, gives the same
   * cycles and damage */
  GDR_CALL_GOTO(rc, done,
                psg_write_csv(dir, "monitors.csv", hdr, o->sp->fat.on ? 17 : 0, monitor_rows, o));
done:
  free(hdr);
  return rc;
}

static int extreme_rows(gdr_csv *w, const void *arg)
{
  const out_ctx *o = arg;
  const psg_result *r = o->r;
  for (int i = 0; i < PSG_NEXTREME; i++) {
    const psg_extreme *e = &r->ex[i];
    GDR_CALL(gdr_csv_str(w, comp_name[e->comp]));
    GDR_CALL(gdr_csv_str(w, kind_name[e->kind]));
    GDR_CALL(gdr_csv_double(w, e->v));
    GDR_CALL(gdr_csv_int(w, o->m->elems[e->elem].id));
    GDR_CALL(gdr_csv_str(w, surf_name[e->surf]));
    GDR_CALL(gdr_csv_double(w, r->t[e->it]));
    GDR_CALL(gdr_csv_double(w, r->xfront[e->it]));
    GDR_CALL(gdr_csv_doubles(w, 3, e->c));
    GDR_CALL(gdr_csv_endrow(w));
  }
  return 0;
}

/* The columns of summary.csv with their values: the modes, the beam (when one was given or
 * derived), the midspan deflection of each span with its DAF, the VBI's own midspan deflection
 * with its DAF, the peak sigma_x with its element, quasi-static value and DAF, the steps and
 * times. A simply supported girder gives the columns it always gave. */
typedef struct sum_col {
  char name[48];
  double v;
  int is_int; /* an element id */
} sum_col;

static int summary_cols(const out_ctx *o, sum_col *c)
{
  const psg_result *r = o->r;
  int n = 0;
#define COL(nm, val, isint) (snprintf(c[n].name, sizeof c[n].name, "%s", nm), c[n].v = (val), c[n++].is_int = (isint))
  COL("modes", (double)r->nmodes, 0);
  COL("zeta", o->sp->zeta, 0);
  if (r->has_beam) {
    COL("f1_beam_hz", r->f_beam, 0);
    COL("beam_ei_nm2", r->beam_EI, 0);
    COL("beam_mu_kg_m", r->beam_mu, 0);
  }
  for (int k = 0; k < r->nspan; k++) {
    char a[48], b[48], d[48];
    snprintf(a, sizeof a, r->nspan == 1 ? "w_mid_m" : "w_mid_%d_m", k + 1);
    snprintf(b, sizeof b, r->nspan == 1 ? "w_mid_static_m" : "w_mid_%d_static_m", k + 1);
    snprintf(d, sizeof d, r->nspan == 1 ? "daf_w_shell" : "daf_w_%d", k + 1);
    COL(a, r->w_span_max[k], 0);
    COL(b, r->w_span_static[k], 0);
    COL(d, r->daf_span[k], 0);
  }
  if (r->col_beam >= 0) {
    COL("w_mid_beam_m", r->beam_w_max, 0);
    COL("w_mid_beam_static_m", r->beam_w_static, 0);
    COL("daf_w_beam", r->daf_beam, 0);
  }
  const psg_extreme *sx = &r->ex[0]; /* the max of sigma_x (ENVELOPE=NO: none) */
  if (o->sp->envelope) {
    COL("sxx_max_pa", sx->v, 0);
    COL("sxx_max_element", (double)o->m->elems[sx->elem].id, 1);
    COL("sxx_max_static_pa", r->sx_peak_static, 0);
    COL("daf_sxx", r->daf_s, 0);
  }
  COL("steps", (double)r->nt, 0);
  COL("t_setup_s", r->t_setup, 0);
  COL(o->sp->envelope ? "t_envelope_s" : "t_monitors_s", r->t_envelope, 0);
#undef COL
  return n;
}

#define SUM_MAXCOL (16 + 3 * PSG_MAXSPAN)

static int summary_rows(gdr_csv *w, const void *arg)
{
  const out_ctx *o = arg;
  sum_col c[SUM_MAXCOL];
  int n = summary_cols(o, c);
  for (int k = 0; k < n; k++) {
    GDR_CALL(c[k].is_int ? gdr_csv_int(w, (long long)c[k].v) : gdr_csv_double(w, c[k].v));
  }
  GDR_CALL(gdr_csv_endrow(w));
  return 0;
}

static int write_summary(const char *dir, const out_ctx *o)
{
  sum_col c[SUM_MAXCOL];
  int n = summary_cols(o, c);
  char hdr[SUM_MAXCOL * 50];
  size_t len = 0;
  for (int k = 0; k < n; k++) {
    len += (size_t)snprintf(hdr + len, sizeof hdr - len, "%s%s", k ? "," : "", c[k].name);
  }
  return psg_write_csv(dir, "summary.csv", hdr, 0, summary_rows, o);
}

/* daf.csv: one row per monitored quantity, then per span */
static int daf_rows(gdr_csv *w, const void *arg)
{
  const out_ctx *o = arg;
  const psg_result *r = o->r;
  for (int k = 0; k < r->ndaf; k++) {
    const psg_daf *d = &r->daf[k];
    GDR_CALL(gdr_csv_str(w, d->name));
    GDR_CALL(gdr_csv_str(w, d->qty));
    GDR_CALL(gdr_csv_str(w, d->stress ? "pa" : "m"));
    double v[4] = {d->dyn, d->stat, d->daf, r->t[d->it]};
    GDR_CALL(gdr_csv_doubles(w, 4, v));
    GDR_CALL(gdr_csv_endrow(w));
  }
  return 0;
}

/* the label of traffic line i in column names: the vehicle's name, with the line number when
 * the name is on several lines (as history.csv of *VBI) */
static void vehicle_label(const psg_spec *sp, int i, char *label, size_t len)
{
  int dup = 0;
  for (int k = 0; k < sp->ntraffic; k++) {
    dup += strcmp(sp->veh[k].name, sp->veh[i].name) == 0;
  }
  if (dup > 1) {
    snprintf(label, len, "%s_%d", sp->veh[i].name, i + 1);
  } else {
    snprintf(label, len, "%s", sp->veh[i].name);
  }
}

static int contact_rows(gdr_csv *w, const void *arg)
{
  const out_ctx *o = arg;
  const psg_result *r = o->r;
  const psg_spec *sp = o->sp;
  for (long n = 0; n < r->nt; n++) {
    GDR_CALL(gdr_csv_double(w, r->t[n]));
    for (int i = 0, a = 0; i < sp->ntraffic; i++) {
      GDR_CALL(gdr_csv_double(w, r->cx[(size_t)n * sp->ntraffic + i]));
      GDR_CALL(gdr_csv_doubles(w, sp->veh[i].naxles, r->cf + (size_t)n * r->ncontact + a));
      if (r->cw) {
        GDR_CALL(gdr_csv_doubles(w, sp->veh[i].naxles, r->cw + (size_t)n * r->ncontact + a));
      }
      a += sp->veh[i].naxles;
    }
    GDR_CALL(gdr_csv_endrow(w));
  }
  return 0;
}

/* contact.csv: t_s, then per vehicle x_<v>_m, its axles' fc_<v>_<a>_n and, with
 * COUPLING=SHELL, w_<v>_<a>_m (a vehicle that rolls: its wheels', <a> = 1L, 1R, 2L ...) */
static int write_contacts(const char *dir, const out_ctx *o)
{
  const psg_spec *sp = o->sp;
  size_t cap = 64 + (size_t)(sp->ntraffic + 2 * GDR_VBI_MAXCONTACT) * (GDR_NAME_LEN + 24);
  char *hdr = malloc(cap);
  GDR_CHECK(hdr, GDR_ERR_NOMEM, "contact.csv: out of memory");
  size_t n = (size_t)snprintf(hdr, cap, "t_s");
  for (int i = 0; i < sp->ntraffic; i++) {
    char lab[GDR_NAME_LEN + 16];
    vehicle_label(sp, i, lab, sizeof lab);
    n += (size_t)snprintf(hdr + n, cap - n, ",x_%s_m", lab);
    for (int q = 0; q < (o->r->cw ? 2 : 1); q++) {
      for (int a = 0; a < sp->veh[i].naxles; a++) {
        char ax[16]; /* an axle, or a wheel (left or right of an axle) of a vehicle that rolls */
        if (sp->veh[i].rolls) {
          snprintf(ax, sizeof ax, "%d%c", a / 2 + 1, a % 2 ? 'R' : 'L');
        } else {
          snprintf(ax, sizeof ax, "%d", a + 1);
        }
        n += (size_t)snprintf(hdr + n, cap - n, q ? ",w_%s_%s_m" : ",fc_%s_%s_n", lab, ax);
      }
    }
  }
  int rc = psg_write_csv(dir, "contact.csv", hdr, 0, contact_rows, o);
  free(hdr);
  return rc;
}

/* monitor_points.csv: each monitor's element (surface) or node, its place and, for one given by
 * a point, that point and the distance to it (empty for a monitor given by its id) */
static int monitor_point_rows(gdr_csv *w, const void *arg)
{
  const out_ctx *o = arg;
  for (int k = 0; k < o->sp->nmon; k++) {
    const psg_monitor *mo = &o->sp->mon[k];
    const int node = mo->kind == PSG_MON_NODE;
    GDR_CALL(gdr_csv_str(w, mo->name));
    GDR_CALL(gdr_csv_str(w, node ? "node" : "element"));
    GDR_CALL(gdr_csv_int(w, node ? o->m->nodes[mo->index].id : o->m->elems[mo->index].id));
    GDR_CALL(gdr_csv_str(w, node ? "" : surf_name[mo->surface]));
    GDR_CALL(gdr_csv_doubles(w, 3, mo->place));
    for (int j = 0; j < 4; j++) {
      const double v = j < 3 ? mo->at[j] : mo->dist;
      GDR_CALL(mo->by_point ? gdr_csv_double(w, v) : gdr_csv_str(w, ""));
    }
    GDR_CALL(gdr_csv_endrow(w));
  }
  return 0;
}

/* lanes.csv: where s = 0 and s = length of each *LANE lie */
static int lane_rows(gdr_csv *w, const void *arg)
{
  const out_ctx *o = arg;
  for (int l = 0; l < o->sp->nlanes; l++) {
    GDR_CALL(gdr_csv_str(w, o->sp->lane[l].name));
    GDR_CALL(gdr_csv_str(w, o->sp->lane[l].backward ? "BACKWARD" : "FORWARD"));
    GDR_CALL(gdr_csv_doubles(w, 6, o->r->lane_ends[l]));
    GDR_CALL(gdr_csv_double(w, o->sp->lane[l].length));
    GDR_CALL(gdr_csv_endrow(w));
  }
  return 0;
}

/* lanes.csv (*LANE paths) and monitor_points.csv */
static int write_places(const char *dir, const out_ctx *o)
{
  if (o->sp->named_lanes) {
    GDR_CALL(psg_write_csv(dir, "lanes.csv",
                           "lane,direction,x_start_m,y_start_m,z_start_m,x_end_m,y_end_m,z_end_m,"
                           "length_m",
                           0, lane_rows, o));
  }
  GDR_CALL(psg_write_csv(dir, "monitor_points.csv",
                         "monitor,kind,id,surface,x_m,y_m,z_m,given_x_m,given_y_m,given_z_m,"
                         "distance_m",
                         0, monitor_point_rows, o));
  return 0;
}

int gdr_passage_step_write(const gdr_passage_step *s, const char *stepdir)
{
  GDR_CHECK(s && stepdir, GDR_ERR_ARG, "gdr_passage_step_write: bad arguments");
  const out_ctx o = {s->model, s->sp, &s->r, s->sw != NULL};
  mesh g;
  GDR_CALL(mesh_make(s->model, &g));
  int rc = 0;
  const int env = s->sp->envelope; /* ENVELOPE=NO: no envelope, extremes or frames */
  if (env) {
    GDR_CALL_GOTO(rc, done, write_envelope(stepdir, &o, &g));
  }
  if (s->sw) { /* a sweep: its tables, the lanes, the monitors' places and the summed damage */
    GDR_CALL_GOTO(rc, done, psg_sweep_write(stepdir, s->model, s->sp, &s->r, s->sw));
    GDR_CALL_GOTO(rc, done, write_places(stepdir, &o));
    GDR_CALL_GOTO(rc, done,
                  psg_fatigue_write(stepdir, s->model, s->sp, &s->r, g.xyz, g.conn, g.eid));
    goto done;
  }
  GDR_CALL_GOTO(rc, done, write_frames(stepdir, &o, &g, s->nthreads));
  GDR_CALL_GOTO(rc, done, write_monitors(stepdir, &o));
  if (env) {
    GDR_CALL_GOTO(rc, done,
                  psg_write_csv(stepdir, "extremes.csv",
                                "quantity,kind,value_pa,element,surface,t_s,x_front_m,x_m,y_m,z_m",
                                0, extreme_rows, &o));
  }
  GDR_CALL_GOTO(rc, done, write_summary(stepdir, &o));
  GDR_CALL_GOTO(rc, done,
                psg_write_csv(stepdir, "daf.csv",
                          "monitor,quantity,unit,max_dynamic,max_static,daf,t_max_dynamic_s",
                          0, daf_rows, &o));
  GDR_CALL_GOTO(rc, done, write_contacts(stepdir, &o));
  GDR_CALL_GOTO(rc, done, write_places(stepdir, &o));
  GDR_CALL_GOTO(rc, done,
                psg_fatigue_write(stepdir, s->model, s->sp, &s->r, g.xyz, g.conn, g.eid));
done:
  mesh_free(&g);
  return rc;
}

/* ------------------------------------------------------------------ the printed summary */

/* the VBI, the beam and the shell superposition of the step */
static void report_settings(const psg_spec *sp, const psg_result *r, FILE *log)
{
  if (sp->coupling == PSG_COUPLE_SHELL) {
    if (sp->track > 0.0) {
      fprintf(log,
              "  VBI on the first %d shell modes (COUPLING=SHELL), each axle on two wheels at "
              "its lane centre -/+ %.4g m\n",
              r->nmodes, 0.5 * sp->track);
    } else {
      fprintf(log,
              "  VBI on the first %d shell modes (COUPLING=SHELL), each axle on its lane "
              "centre line\n",
              r->nmodes);
    }
  }
  char veh[48];
  snprintf(veh, sizeof veh, sp->stream.on ? "the lorries of the stream" : "%d vehicle(s)",
           sp->ntraffic);
  if (r->has_beam) {
    fprintf(log,
            "  beam VBI: %s beam, L %.4g m, EI %.4g N m2, %.5g kg/m, f1 %.4g Hz; %s, dt %g s\n",
            sp->beam_given ? "given" : "shell-derived", r->beam_L, r->beam_EI, r->beam_mu,
            r->f_beam, veh, sp->dt);
  } else {
    fprintf(log, "  %s on %d lane(s), dt %g s\n", veh, sp->nlanes, sp->dt);
  }
  for (int l = 0; l < sp->nlanes && sp->named_lanes; l++) {
    const double *e = r->lane_ends[l];
    fprintf(log, "  lane %-8s s = 0 at (%.4g, %.4g, %.4g) m, s = %.4g m at (%.4g, %.4g, %.4g) m\n",
            sp->lane[l].name, e[0], e[1], e[2], sp->lane[l].length, e[3], e[4], e[5]);
  }
  fprintf(log,
          "  shell: %d modes, zeta %.3g, %s integration, static correction %s (%d fields, "
          "%.1f %% of their nonzero rows stored at CORRECTION TOL %.0e), %d %s\n",
          r->nmodes, sp->zeta, sp->integration == PSG_EXACT ? "exact" : "Newmark",
          sp->correction ? "mode acceleration" : "none", r->nfield, 100.0 * r->corr_fill,
          sp->corr_tol, r->nt, psg_ncase(sp) > 0 ? "crossings" : "steps");
}

/* the midspan deflection of each span the model defines with its DAF (or why there is none), and
 * the VBI's own midspan deflection */
static void report_midspans(const psg_result *r, FILE *log)
{
  if (r->nspan == 1 && r->col_beam >= 0) {
    fprintf(log,
            "  midspan deflection: shell %.4g m (static %.4g m) DAF %.4f; beam %.4g m "
            "(static %.4g m) DAF %.4f\n",
            r->w_mid_max, r->w_mid_static, r->daf_w, r->beam_w_max, r->beam_w_static,
            r->daf_beam);
    return;
  }
  if (r->nspan == 0) {
    fprintf(log, "  midspan deflection: not reported, the model defines no span (no axis, no "
                 "MIDSPAN node sets); the monitors' DAFs below\n");
  }
  for (int k = 0; k < r->nspan; k++) {
    fprintf(log, "  midspan deflection, span %d of %d (%s): shell %.4g m (static %.4g m) DAF %.4f\n",
            k + 1, r->nspan, r->span_from, r->w_span_max[k], r->w_span_static[k], r->daf_span[k]);
  }
  if (r->col_beam >= 0) {
    fprintf(log, "  VBI midspan deflection: %.4g m (static %.4g m) DAF %.4f\n", r->beam_w_max,
            r->beam_w_static, r->daf_beam);
  }
}

/* the DAF of every monitored quantity (daf.csv), one line per monitor */
static void report_dafs(const psg_result *r, FILE *log)
{
  for (int k = 0; k < r->ndaf;) {
    const char *name = r->daf[k].name;
    if (strncmp(name, "midspan", 7) == 0) {
      k++;
      continue;
    }
    fprintf(log, "  DAF %-12s", name);
    for (; k < r->ndaf && strcmp(r->daf[k].name, name) == 0; k++) {
      fprintf(log, " %s %.4f", r->daf[k].qty, r->daf[k].daf);
    }
    fprintf(log, "\n");
  }
}

void gdr_passage_step_report(const gdr_passage_step *s, double t_write_s, FILE *log)
{
  if (!s || !log) {
    return;
  }
  const gdr_model *m = s->model;
  const psg_spec *sp = s->sp;
  const psg_result *r = &s->r;
  report_settings(sp, r, log);
  psg_describe_monitors(m, sp, 2, log);
  if (s->sw) {
    psg_sweep_report(m, sp, r, s->sw, log);
    psg_fatigue_report(m, sp, r, log);
    return;
  }
  report_midspans(r, log);
  if (sp->ex_elset >= 0) {
    fprintf(log, "  extremes outside element set %s (%d of %d elements left out; envelope.vtu "
            "has them all)\n", m->elsets[sp->ex_elset].name, m->elsets[sp->ex_elset].n,
            m->nelems);
  }
  for (int i = 0; i < PSG_NEXTREME && sp->envelope; i++) {
    const psg_extreme *e = &r->ex[i];
    if (e->comp != 0 && e->comp != 5 && e->comp != 6) {
      continue; /* sigma_x, tau_xz and von Mises only */
    }
    if (psg_extreme_zero(r->ex, e->comp)) {
      if (e->kind == 0) {
        fprintf(log, "  %-5s 0 in every element at every step (no element of the mesh carries it)\n",
                comp_name[e->comp]);
      }
      continue;
    }
    fprintf(log,
            "  %-5s %s %9.4g MPa at element %d (%s; x %.2f, y %.2f, z %.2f m), t = %.3f s, "
            "front axle at %s = %.2f m%s%s\n",
            comp_name[e->comp], kind_name[e->kind], e->v * 1e-6, m->elems[e->elem].id,
            surf_name[e->surf], e->c[0], e->c[1], e->c[2], r->t[e->it],
            sp->named_lanes ? "s" : "x", r->xfront[e->it], sp->named_lanes ? " along lane " : "",
            sp->named_lanes ? sp->lane[sp->lane_of[0]].name : "");
  }
  if (sp->envelope) {
    fprintf(log, "  sigma_x DAF at the peak element: %.4f (quasi-static %.4g MPa)\n", r->daf_s,
            r->sx_peak_static * 1e-6);
  } else {
    fprintf(log, "  ENVELOPE=NO: the monitors' histories only (no envelope, no extremes)\n");
  }
  report_dafs(r, log);
  psg_fatigue_report(m, sp, r, log);
  fprintf(log,
          "  time [s]: VBI %.3f, setup %.3f, integration %.3f, stress %s %.3f (cpu "
          "%.3f), output %.3f; peak memory %.1f MiB\n",
          r->t_vbi, r->t_setup, r->t_integrate, sp->envelope ? "envelope" : "monitors", r->t_envelope, r->cpu_envelope, t_write_s,
          gdr_timing_peak_rss_mib());
  if (sp->correction) {
    fprintf(log,
            "  setup [s]: stress operators %.3f, correction fields %.3f (%s), their stresses "
            "%.3f\n",
            r->t_operators, r->t_corr_solve,
            r->corr_factor_reused ? "the frequency solve's factor of K"
                                  : "K assembled and factorised here",
            r->t_corr_stress);
  }
}

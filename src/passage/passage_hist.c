/* passage_hist.c — what follows from a *PASSAGE step's modal coordinates besides the stress
 * envelope: the frames' displacements, the node monitors, the midspan deflection of every span
 * the model defines, the dynamic amplification of every monitored quantity against its
 * quasi-static passage, the quasi-static sigma_x at the peak element, and the contact forces
 * (and, with COUPLING=SHELL, the deflection under each axle) of the VBI.
 *
 * Every quantity is a linear functional a of the displacements: its history is a . phi_j q_j(t)
 * plus, with the static correction, the correction fields' values a . r_f times their
 * coefficients (passage.c, load_histories). The quasi-static history takes the static modal
 * coordinates and coefficients of the same static axle loads at the same positions: the
 * influence surfaces of the same shell model, evaluated along the vehicles' paths. */
#include <cblas.h>
#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

#include "girder/error.h"
#include "girder/shell.h"
#include "girder/threads.h"
#include "passage_work.h"

/* value of a linear functional (a . phi_j for the modes, a . r_f for the fields) over time */
static void functional_history(const work *w, const double *aphi, const double *ar, int dynamic,
                               int correction, double *out)
{
  const double *Q = dynamic ? w->Q : w->Qs;
  const double *cc = dynamic ? w->ce_c : w->ce_cs;
  for (long n = 0; n < w->nt; n++) {
    double v = cblas_ddot(w->M, aphi, 1, Q + (size_t)n * w->M, 1);
    if (correction) {
      const int *ef = w->ce_f + (size_t)n * 2 * w->nc;
      const double *ec = cc + (size_t)n * 2 * w->nc;
      for (int e = 0; e < w->ce_n[n]; e++) {
        v += ec[e] * ar[ef[e]];
      }
    }
    out[n] = v;
  }
}

/* A linear functional and its history (functional_history). */
typedef struct functional {
  double *aphi; /* M: its value on each mode */
  double *ar;   /* nfield: its value on each correction field */
  double *hist; /* nt: its value at each step */
} functional;

/* the largest |h| of n values and its first index */
static double max_abs(long n, const double *h, int *at)
{
  double m = 0.0;
  *at = 0;
  for (long k = 0; k < n; k++) {
    if (fabs(h[k]) > m) {
      m = fabs(h[k]);
      *at = (int)k;
    }
  }
  return m;
}

/* one row of daf.csv */
static void daf_add(psg_result *r, const char *name, const char *qty, int stress, double dyn,
                    int it, double stat)
{
  psg_daf *d = &r->daf[r->ndaf++];
  snprintf(d->name, sizeof d->name, "%s", name);
  snprintf(d->qty, sizeof d->qty, "%s", qty);
  d->stress = stress;
  d->dyn = dyn;
  d->stat = stat;
  d->daf = stat > 0.0 ? dyn / stat : 0.0;
  d->it = it;
}

/* A quantity whose quasi-static peak is below PSG_DAF_SIGNIFICANT of the largest of its monitor
 * (of its unit) is not excited by the traffic (the in-plane displacements of a flat deck under
 * vertical loads: 1e-34 m, rounding): its ratio would be rounding over rounding, 1e14, so its DAF
 * is given as 0. */
#define PSG_DAF_SIGNIFICANT 1e-6

static void daf_significance(psg_result *r)
{
  for (int k = 0; k < r->ndaf; k++) {
    double top = 0.0;
    for (int q = 0; q < r->ndaf; q++) {
      if (strcmp(r->daf[q].name, r->daf[k].name) == 0 && r->daf[q].stress == r->daf[k].stress) {
        top = fmax(top, r->daf[q].stat);
      }
    }
    if (!(r->daf[k].stat > PSG_DAF_SIGNIFICANT * top)) {
      r->daf[k].daf = 0.0;
    }
  }
}

/* The displacements of the frames: phi q plus the correction fields' part, frame by frame from
 * *next (each frame computed whole by one worker, so that the values do not depend on which). */
typedef struct frame_u_job {
  const psg_spec *sp;
  const gdr_modal_result *modes;
  const work *w;
  psg_result *r;
  atomic_int *next;
} frame_u_job;

static int frame_u_worker(void *arg)
{
  const frame_u_job *j = arg;
  const work *w = j->w;
  psg_result *r = j->r;
  size_t nd = (size_t)w->nd;
  for (int f; (f = atomic_fetch_add(j->next, 1)) < r->nframes;) {
    long n = r->frame_it[f];
    double *u = r->frame_u + (size_t)f * nd;
    cblas_dgemv(CblasColMajor, CblasNoTrans, (int)nd, w->M, 1.0, j->modes->phi, (int)nd,
                w->Q + (size_t)n * w->M, 1, 0.0, u, 1);
    if (j->sp->correction) {
      const int *ef = w->ce_f + (size_t)n * 2 * w->nc;
      const double *ec = w->ce_c + (size_t)n * 2 * w->nc;
      for (int e = 0; e < w->ce_n[n]; e++) {
        cblas_daxpy((int)nd, ec[e], w->Rd + (size_t)ef[e] * nd, 1, u, 1);
      }
    }
  }
  return 0;
}

/* the frames' displacements on the step's worker threads */
static int frame_displacements(const psg_spec *sp, const gdr_modal_result *modes, const work *w,
                               psg_result *r)
{
  atomic_int next;
  atomic_init(&next, 0);
  int nt = w->nthreads < 1 ? 1 : w->nthreads > GDR_THREADS_MAX ? GDR_THREADS_MAX : w->nthreads;
  frame_u_job job[GDR_THREADS_MAX];
  for (int k = 0; k < nt; k++) {
    job[k] = (frame_u_job){sp, modes, w, r, &next};
  }
  GDR_CALL(gdr_threads_run(nt, frame_u_worker, job, sizeof job[0]));
  return 0;
}

/* the displacement histories of the node monitors, and their DAFs */
static void node_monitors(const psg_spec *sp, const gdr_modal_result *modes, const work *w,
                          psg_result *r, const mon_map *mm, functional *fn)
{
  static const char *const q[3] = {"ux", "uy", "uz"};
  size_t nd = (size_t)w->nd;
  for (int k = 0; k < sp->nmon; k++) {
    if (sp->mon[k].kind != PSG_MON_NODE) {
      continue;
    }
    for (int d = 0; d < 3; d++) {
      size_t g = 6 * (size_t)sp->mon[k].index + (size_t)d;
      for (int j = 0; j < w->M; j++) {
        fn->aphi[j] = modes->phi[(size_t)j * nd + g];
      }
      for (int f = 0; f < w->nfield && sp->correction; f++) {
        fn->ar[f] = w->Rd[(size_t)f * nd + g];
      }
      functional_history(w, fn->aphi, fn->ar, 1, sp->correction, fn->hist);
      for (long n = 0; n < w->nt; n++) {
        r->mon[(size_t)n * r->nmoncol + mm[k].col + d] = fn->hist[n];
      }
      int it, is;
      double dyn = max_abs(w->nt, fn->hist, &it);
      functional_history(w, fn->aphi, fn->ar, 0, sp->correction, fn->hist);
      daf_add(r, sp->mon[k].name, q[d], 0, dyn, it, max_abs(w->nt, fn->hist, &is));
    }
  }
}

/* The quasi-static stresses of the element monitors (the six components at the monitored
 * surface, from the modal stresses and the stored correction fields, and von Mises of them) and
 * the DAF of each against its dynamic history in r->mon. st: 6 nt doubles. */
static void element_monitors(const psg_spec *sp, const work *w, psg_result *r, const mon_map *mm,
                             functional *fn, double *st)
{
  static const char *const q[7] = {"sxx", "syy", "szz", "sxy", "syz", "sxz", "mises"};
  const gdr_modalstress *ms = w->ms;
  int nlive = ms->nlive;
  for (int k = 0; k < sp->nmon; k++) {
    if (sp->mon[k].kind != PSG_MON_ELEMENT) {
      continue;
    }
    for (int c = 0; c < 6; c++) {
      int l = ms->live[mm[k].row + c];
      for (int j = 0; j < w->M; j++) {
        fn->aphi[j] = l >= 0 ? w->S[(size_t)j * nlive + l] : 0.0;
      }
      for (int f = 0; f < w->nfield && sp->correction; f++) {
        fn->ar[f] = l >= 0 ? psg_corr_at(&w->cs, f, l) : 0.0;
      }
      functional_history(w, fn->aphi, fn->ar, 0, sp->correction, st + (size_t)c * w->nt);
    }
    for (int c = 0; c < 7; c++) {
      double dyn = 0.0, stat = 0.0;
      int it = 0;
      for (long n = 0; n < w->nt; n++) {
        double v = fabs(r->mon[(size_t)n * r->nmoncol + mm[k].col + c]), s6[6];
        for (int i = 0; i < 6; i++) {
          s6[i] = st[(size_t)i * w->nt + n];
        }
        double vs = fabs(c < 6 ? s6[c] : gdr_mises(s6));
        if (v > dyn) {
          dyn = v;
          it = (int)n;
        }
        stat = fmax(stat, vs);
      }
      daf_add(r, sp->mon[k].name, q[c], 1, dyn, it, stat);
    }
  }
}

/* The nodes of span k's midspan section when no node set names them: on the axis's point halfway
 * between the span's supports, the nodes nearest the plane normal to the axis there (within half
 * a span of that point, so that a curved bridge's other end is not taken). in: nnodes flags. */
static int axis_section(const gdr_model *m, int k, char *in)
{
  const gdr_axis *ax = &m->axis;
  double sm = 0.5 * (ax->support_s[k] + ax->support_s[k + 1]);
  double half = 0.5 * (ax->support_s[k + 1] - ax->support_s[k]);
  int i = 0;
  while (i + 2 < ax->n && ax->s[i + 1] < sm) {
    i++;
  }
  const double *a = ax->xyz + 3 * i, *b = a + 3;
  double h = ax->s[i + 1] - ax->s[i], u = h > 0 ? (sm - ax->s[i]) / h : 0.0;
  double P[2] = {a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1])};
  double t[2] = {b[0] - a[0], b[1] - a[1]}, lt = hypot(t[0], t[1]);
  double best = HUGE_VAL;
  for (int pass = 0; pass < 2; pass++) {
    for (int n = 0; n < m->nnodes; n++) {
      const double *x = m->nodes[n].x;
      double d = fabs((x[0] - P[0]) * t[0] + (x[1] - P[1]) * t[1]) / lt;
      if (hypot(x[0] - P[0], x[1] - P[1]) > half) {
        continue;
      }
      if (pass == 0) {
        best = fmin(best, d);
      } else {
        in[n] = d <= best + 1e-9 * (1.0 + half);
      }
    }
  }
  return 0;
}

/* The midspan of span k as a functional: the mean -uz over its section's nodes (set >= 0: a node
 * set; else the axis's section). */
static void span_functional(const gdr_model *m, const psg_spec *sp, const gdr_modal_result *modes,
                            int set, const char *in, const work *w, functional *fn)
{
  size_t nd = (size_t)w->nd;
  int M = w->M, nmid = 0;
  memset(fn->aphi, 0, sizeof(double) * (size_t)M);
  memset(fn->ar, 0, sizeof(double) * (size_t)w->nfield);
  for (int i = 0; i < m->nnodes; i++) {
    if (set >= 0) {
      if (!gdr_set_has(&m->nsets[set], i)) {
        continue;
      }
    } else if (!in[i]) {
      continue;
    }
    nmid++;
    size_t g = 6 * (size_t)i + 2;
    for (int j = 0; j < M; j++) {
      fn->aphi[j] -= modes->phi[(size_t)j * nd + g];
    }
    for (int f = 0; f < w->nfield && sp->correction; f++) {
      fn->ar[f] -= w->Rd[(size_t)f * nd + g];
    }
  }
  for (int j = 0; j < M; j++) {
    fn->aphi[j] /= nmid;
  }
  for (int f = 0; f < w->nfield; f++) {
    fn->ar[f] /= nmid;
  }
}

/* The midspan sections the model defines: with an axis, one per span (node set MIDSPAN_<k>, for
 * one span also MIDSPAN, else the axis's section); without one, the node sets MIDSPAN_1,
 * MIDSPAN_2, ... or MIDSPAN (a generated girder); none else, and then no midspan is reported
 * (the middle of the model's x extent may be a pier). set[k]: the node set or -1 (the axis's
 * section); *from: what defines them, for the log. */
static int midspan_sets(const gdr_model *m, int *set, const char **from)
{
  int nax = m->axis.n >= 2 ? m->axis.nspans : 0, all = gdr_model_find_nset(m, "MIDSPAN");
  char name[32];
  if (nax > 0) {
    int n = nax < PSG_MAXSPAN ? nax : PSG_MAXSPAN, given = 0;
    for (int k = 0; k < n; k++) {
      snprintf(name, sizeof name, "MIDSPAN_%d", k + 1);
      set[k] = gdr_model_find_nset(m, name);
      if (n == 1 && set[0] < 0) {
        set[0] = all;
      }
      given += set[k] >= 0;
    }
    *from = given == n ? "the midspan node sets" : "the sections of the axis at mid-span";
    return n;
  }
  int n = 0;
  for (; n < PSG_MAXSPAN; n++) {
    snprintf(name, sizeof name, "MIDSPAN_%d", n + 1);
    if ((set[n] = gdr_model_find_nset(m, name)) < 0) {
      break;
    }
  }
  if (n == 0 && all >= 0) {
    set[0] = all;
    n = 1;
  }
  *from = n > 1 ? "node sets MIDSPAN_1 ..." : n ? "node set MIDSPAN" : "nothing";
  return n;
}

/* The midspan deflection of every span, dynamic and quasi-static, into its monitor columns, with
 * its peaks and DAF. */
static int span_deflections(const gdr_model *m, const psg_spec *sp, const gdr_modal_result *modes,
                            const work *w, psg_result *r, functional *fn)
{
  int set[PSG_MAXSPAN];
  char *in = calloc((size_t)m->nnodes + 1, 1);
  GDR_CHECK(in, GDR_ERR_NOMEM, "*PASSAGE: out of memory");
  midspan_sets(m, set, &r->span_from);
  for (int k = 0; k < r->nspan; k++) {
    if (set[k] < 0) {
      memset(in, 0, (size_t)m->nnodes);
      axis_section(m, k, in);
    }
    span_functional(m, sp, modes, set[k], in, w, fn);
    int c = r->col_span + 2 * k, ncol = r->nmoncol;
    for (int dyn = 1; dyn >= 0; dyn--) {
      functional_history(w, fn->aphi, fn->ar, dyn, sp->correction, fn->hist);
      double peak = 0.0;
      for (long n = 0; n < w->nt; n++) {
        r->mon[(size_t)n * ncol + c + !dyn] = fn->hist[n];
        if (fabs(fn->hist[n]) > fabs(peak)) {
          peak = fn->hist[n];
          r->it_span[k] = dyn ? (int)n : r->it_span[k];
        }
      }
      *(dyn ? &r->w_span_max[k] : &r->w_span_static[k]) = peak;
    }
    r->daf_span[k] = r->w_span_static[k] != 0 ? r->w_span_max[k] / r->w_span_static[k] : 0.0;
    char name[32];
    snprintf(name, sizeof name, r->nspan == 1 ? "midspan" : "midspan_%d", k + 1);
    daf_add(r, name, "w", 0, fabs(r->w_span_max[k]), r->it_span[k], fabs(r->w_span_static[k]));
  }
  free(in);
  if (r->nspan == 1) { /* the one span's figures under the names of a simply supported bridge */
    r->w_mid_max = r->w_span_max[0];
    r->w_mid_static = r->w_span_static[0];
    r->t_w_mid = r->t[r->it_span[0]];
    r->daf_w = r->daf_span[0];
  }
  return 0;
}

/* the quasi-static sigma_x history at the row of the largest sigma_x (outside the EXTREMES
 * EXCLUDE set, as the extremes): its maximum */
static void peak_sx_static(const gdr_model *m, const psg_spec *sp, const work *w, psg_result *r,
                           functional *fn)
{
  int best = -1, nlive = w->ms->nlive;
  for (int k = 0; k < r->nrow; k += 6) {
    if (psg_excluded(m, sp, w->ms->order[k / GDR_MS_ROWS])) {
      continue;
    }
    if (best < 0 || r->env_max[k] > r->env_max[best]) {
      best = k;
    }
  }
  int lbest = w->ms->live[best];
  for (int j = 0; j < w->M; j++) {
    fn->aphi[j] = lbest >= 0 ? w->S[(size_t)j * nlive + lbest] : 0.0;
  }
  for (int f = 0; f < w->nfield && sp->correction; f++) {
    fn->ar[f] = lbest >= 0 ? psg_corr_at(&w->cs, f, lbest) : 0.0;
  }
  functional_history(w, fn->aphi, fn->ar, 0, sp->correction, fn->hist);
  r->sx_peak_static = -HUGE_VAL;
  for (long n = 0; n < w->nt; n++) {
    r->sx_peak_static = fmax(r->sx_peak_static, fn->hist[n]);
  }
}

/* The VBI's own midspan deflection (beam, or the shell modes under the first lane's middle) into
 * its two monitor columns. */
static void beam_deflection(const work *w, psg_result *r, const gdr_vbi_result *vr)
{
  int ncol = r->nmoncol, c = r->col_beam;
  for (long n = 0; n < w->nt; n++) {
    r->mon[(size_t)n * ncol + c] = w->cap.w[w->it0 + n];
    r->mon[(size_t)n * ncol + c + 1] = w->cap.ws[w->it0 + n];
  }
  r->beam_w_max = vr->max_w;
  r->beam_w_static = vr->static_w;
}

/* The VBI's contact histories over the passage: each vehicle's front-axle position along its
 * lane, each axle's force and, with COUPLING=SHELL, the deflection its wheels see. */
static int contact_histories(const psg_spec *sp, const work *w, psg_result *r)
{
  int nc = w->nc, nt = (int)w->nt;
  r->ncontact = nc;
  r->cx = malloc(sizeof(double) * (size_t)nt * (size_t)sp->ntraffic + 1);
  r->cf = malloc(sizeof(double) * (size_t)nt * (size_t)nc + 1);
  GDR_CHECK(r->cx && r->cf, GDR_ERR_NOMEM, "*PASSAGE: out of memory for the contact forces");
  for (long n = 0; n < nt; n++) {
    long cn = w->it0 + n;
    memcpy(r->cf + (size_t)n * nc, w->cap.f + (size_t)cn * nc, sizeof(double) * (size_t)nc);
    for (int i = 0, a = 0; i < sp->ntraffic; a += sp->veh[i].naxles, i++) {
      r->cx[(size_t)n * sp->ntraffic + i] = w->cap.x[(size_t)cn * nc + a] + w->ll->org[w->clane[a]];
    }
  }
  if (w->cap.N == 0) {
    return 0;
  }
  int N = w->cap.N;
  r->cw = malloc(sizeof(double) * (size_t)nt * (size_t)nc + 1);
  GDR_CHECK(r->cw, GDR_ERR_NOMEM, "*PASSAGE: out of memory for the contact deflections");
  double phi[GDR_BEAM_MAXMODES], dphi[GDR_BEAM_MAXMODES], R[GDR_VBI_MAXCONTACT * GDR_VBI_MAXCONTACT];
  int on[GDR_VBI_MAXCONTACT];
  for (int a = 0; a < nc; a++) {
    on[a] = 1;
  }
  for (long n = 0; n < nt; n++) {
    long cn = w->it0 + n;
    const double *x = w->cap.x + (size_t)cn * nc, *F = w->cap.f + (size_t)cn * nc;
    if (w->sb.T) {
      psg_shell_flex((void *)&w->sb, nc, x, on, R);
    }
    for (int a = 0; a < nc; a++) {
      psg_shell_shape((void *)&w->sb, a, x[a], phi, dphi);
      double v = cblas_ddot(N, phi, 1, w->cap.q + (size_t)cn * N, 1);
      for (int b = 0; b < nc && w->sb.T; b++) {
        v += R[a * nc + b] * F[b];
      }
      r->cw[(size_t)n * nc + a] = v;
    }
  }
  return 0;
}

/* the headers of the monitor columns */
static void monitor_names(const psg_spec *sp, psg_result *r, const mon_map *mm)
{
  for (int k = 0; k < sp->nmon; k++) {
    static const char *ec[7] = {"sxx_pa", "syy_pa", "szz_pa",  "sxy_pa",
                                "syz_pa", "sxz_pa", "mises_pa"};
    static const char *nc[3] = {"ux_m", "uy_m", "uz_m"};
    int n = sp->mon[k].kind == PSG_MON_ELEMENT ? 7 : 3;
    for (int c = 0; c < n; c++) {
      snprintf(r->moncol[mm[k].col + c], sizeof r->moncol[0], "%s_%s", sp->mon[k].name,
               n == 7 ? ec[c] : nc[c]);
    }
  }
  for (int k = 0; k < r->nspan; k++) {
    char *a = r->moncol[r->col_span + 2 * k], *b = r->moncol[r->col_span + 2 * k + 1];
    if (r->nspan == 1) {
      snprintf(a, sizeof r->moncol[0], "w_mid_m");
      snprintf(b, sizeof r->moncol[0], "w_mid_static_m");
    } else {
      snprintf(a, sizeof r->moncol[0], "w_mid_%d_m", k + 1);
      snprintf(b, sizeof r->moncol[0], "w_mid_%d_static_m", k + 1);
    }
  }
  if (r->col_beam >= 0) {
    snprintf(r->moncol[r->col_beam], sizeof r->moncol[0], "w_mid_beam_m");
    snprintf(r->moncol[r->col_beam + 1], sizeof r->moncol[0], "w_mid_beam_static_m");
  }
}

/* The monitor columns (element: 7, the tensor and von Mises; node: 3, ux uy uz; then per span
 * its midspan deflection, dynamic and quasi-static; then the VBI's own midspan deflection,
 * dynamic and quasi-static, when it runs on a beam or on one simply supported span) and mm,
 * each monitor's first row and column; room for the DAF rows. */
int psg_monitors_alloc(const gdr_model *m, const psg_spec *sp, const work *w, psg_result *r,
                       mon_map *mm)
{
  int ncol = 0, set[PSG_MAXSPAN];
  for (int k = 0; k < sp->nmon; k++) {
    mm[k].col = ncol;
    mm[k].row = psg_monitor_row(sp, w->ms, k);
    ncol += sp->mon[k].kind == PSG_MON_ELEMENT ? 7 : 3;
  }
  r->nspan = midspan_sets(m, set, &r->span_from);
  r->col_span = r->nspan > 0 ? ncol : -1;
  ncol += 2 * r->nspan;
  r->col_beam = sp->coupling == PSG_COUPLE_BEAM || sp->single_span ? ncol : -1;
  ncol += r->col_beam >= 0 ? 2 : 0;
  r->nmoncol = ncol;
  r->moncol = calloc((size_t)ncol + 1, sizeof *r->moncol);
  r->mon = calloc((size_t)ncol * (size_t)w->nt + 1, sizeof(double));
  r->daf = calloc((size_t)(7 * sp->nmon + r->nspan + 1), sizeof(psg_daf));
  GDR_CHECK(r->moncol && r->mon && r->daf, GDR_ERR_NOMEM,
            "*PASSAGE: out of memory for the monitors");
  return 0;
}

int psg_monitor_stresses(const psg_spec *sp, const work *w, psg_result *r, const mon_map *mm)
{
  const gdr_modalstress *ms = w->ms;
  const int nlive = ms->nlive;
  functional fn = {malloc(sizeof(double) * (size_t)w->M),
                   calloc((size_t)w->nfield + 1, sizeof(double)),
                   malloc(sizeof(double) * (size_t)w->nt)};
  int rc = 0;
  GDR_CHECK_GOTO(rc, done, fn.aphi && fn.ar && fn.hist, GDR_ERR_NOMEM,
                 "*PASSAGE: out of memory");
  for (int k = 0; k < sp->nmon; k++) {
    if (sp->mon[k].kind != PSG_MON_ELEMENT) {
      continue;
    }
    double *o = r->mon + mm[k].col;
    for (int c = 0; c < 6; c++) {
      const int l = ms->live[mm[k].row + c];
      for (int j = 0; j < w->M; j++) {
        fn.aphi[j] = l >= 0 ? w->S[(size_t)j * nlive + l] : 0.0;
      }
      for (int f = 0; f < w->nfield && sp->correction; f++) {
        fn.ar[f] = l >= 0 ? psg_corr_at(&w->cs, f, l) : 0.0;
      }
      functional_history(w, fn.aphi, fn.ar, 1, sp->correction, fn.hist);
      for (long n = 0; n < w->nt; n++) {
        o[(size_t)n * r->nmoncol + c] = fn.hist[n];
      }
    }
    for (long n = 0; n < w->nt; n++) {
      double *v = o + (size_t)n * r->nmoncol;
      v[6] = gdr_mises(v);
    }
  }
done:
  free(fn.aphi);
  free(fn.ar);
  free(fn.hist);
  return rc;
}

int psg_histories(const gdr_model *m, const psg_spec *sp, const gdr_modal_result *modes,
                  const gdr_vbi_result *vr, const work *w, psg_result *r, const mon_map *mm)
{
  GDR_CALL(frame_displacements(sp, modes, w, r));
  functional fn = {malloc(sizeof(double) * (size_t)w->M),
                   calloc((size_t)w->nfield + 1, sizeof(double)),
                   malloc(sizeof(double) * (size_t)w->nt)};
  double *st = malloc(sizeof(double) * 6 * (size_t)w->nt);
  int rc = 0;
  GDR_CHECK_GOTO(rc, done, fn.aphi && fn.ar && fn.hist && st, GDR_ERR_NOMEM,
                 "*PASSAGE: out of memory");
  node_monitors(sp, modes, w, r, mm, &fn);
  element_monitors(sp, w, r, mm, &fn, st);
  GDR_CALL_GOTO(rc, done, span_deflections(m, sp, modes, w, r, &fn));
  if (r->col_beam >= 0) {
    beam_deflection(w, r, vr);
  }
  daf_significance(r);
  if (sp->envelope) {
    peak_sx_static(m, sp, w, r, &fn);
  }
  monitor_names(sp, r, mm);
  GDR_CALL_GOTO(rc, done, contact_histories(sp, w, r));
done:
  free(fn.aphi);
  free(fn.ar);
  free(fn.hist);
  free(st);
  return rc;
}

/* passage.c — the *PASSAGE step: beam VBI contact forces (vbi.h) as moving lane loads on the
 * shell, modal superposition of M mass-normalised modes with modal damping (exact integration
 * for piecewise-linear loads, Chopra, Dynamics of Structures, sec. 5.2, or Newmark average
 * acceleration), mode-acceleration static correction (Craig & Kurdila, Fundamentals of
 * Structural Dynamics, sec. 14.5) and stresses sigma(t) = S q(t) + sum F R in dgemm tiles. */
#include <cblas.h>
#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "girder/assembly.h"
#include "girder/dofmap.h"
#include "girder/error.h"
#include "girder/factor.h"
#include "girder/laneload.h"
#include "girder/memory.h"
#include "girder/modalstress.h"
#include "girder/passage.h"
#include "girder/progress.h"
#include "girder/sparse.h"
#include "girder/static.h"
#include "girder/threads.h"
#include "girder/timing.h"
#include "core/simd.h"
#include "deckgeom.h"
#include "passage_corr.h"
#include "passage_fatigue.h"
#include "passage_internal.h"
#include "passage_sweep.h"
#include "passage_work.h"

#define PSG_TILE_ELEMS 128 /* element blocks per row tile (18 rows each) [-] */
#define PSG_TILE_STEPS 64  /* time steps per tile [-] */
#define PSG_SPAN_TOL 0.01  /* |L_beam / L_shell - 1| above this is warned about [-] */

void psg_result_free(psg_result *r)
{
  gdr_modalstress_destroy(&r->ms);
  free(r->t);
  free(r->xfront);
  free(r->env_max);
  free(r->env_min);
  free(r->env_imax);
  free(r->env_imin);
  free(r->mis_max);
  free(r->mis_min);
  free(r->mis_imax);
  free(r->mis_imin);
  free(r->frame_it);
  free(r->frame_s);
  free(r->frame_u);
  free(r->moncol);
  free(r->mon);
  free(r->daf);
  free(r->cx);
  free(r->cf);
  free(r->cw);
  psg_fatigue_result_free(r);
  memset(r, 0, sizeof *r);
}

/* ------------------------------------------------------------------ VBI capture */

static void capture_observe(void *ctx, const gdr_vbi_state *s)
{
  capture *c = ctx;
  if (c->n >= c->cap) {
    return;
  }
  long n = c->n++;
  c->t[n] = s->t;
  memcpy(c->x + n * c->nc, s->x, sizeof(double) * (size_t)c->nc);
  memcpy(c->f + n * c->nc, s->force, sizeof(double) * (size_t)c->nc);
  c->w[n] = s->w_mid;
  c->ws[n] = s->w_mid_static;
  if (c->N > 0) {
    memcpy(c->q + n * c->N, s->q, sizeof(double) * (size_t)c->N);
  }
}

static void capture_free(capture *c)
{
  free(c->t);
  free(c->x);
  free(c->f);
  free(c->w);
  free(c->ws);
  free(c->q);
}

/* ------------------------------------------------------------------ modal integration */

typedef struct sdof {
  double A, B, C, D, Ap, Bp, Cp, Dp; /* exact recurrence (Chopra Table 5.2.1) */
} sdof;

static void exact_coeffs(double w, double z, double h, sdof *c)
{
  double k = w * w, sq = sqrt(1.0 - z * z), wd = w * sq;
  double e = exp(-z * w * h), s = sin(wd * h), co = cos(wd * h);
  c->A = e * (z / sq * s + co);
  c->B = e * s / wd;
  c->C = (2 * z / (w * h) +
          e * (((1 - 2 * z * z) / (wd * h) - z / sq) * s - (1 + 2 * z / (w * h)) * co)) /
         k;
  c->D = (1 - 2 * z / (w * h) + e * ((2 * z * z - 1) / (wd * h) * s + 2 * z / (w * h) * co)) / k;
  c->Ap = -e * (w / sq * s);
  c->Bp = e * (co - z / sq * s);
  c->Cp = (-1 / h + e * ((w / sq + z / (h * sq)) * s + co / h)) / k;
  c->Dp = (1 - e * (z / sq * s + co)) / (k * h);
}

/* q (M x nt, column-major) from modal forces p (M x nt); zero initial state */
static void integrate(int M, long nt, const double *omega, double zeta, double h, int method,
                      const double *p, double *q)
{
  for (int j = 0; j < M; j++) {
    double w = omega[j], u = 0.0, v = 0.0;
    q[j] = 0.0;
    if (method == PSG_EXACT) {
      sdof c;
      exact_coeffs(w, zeta, h, &c);
      for (long n = 0; n + 1 < nt; n++) {
        double p0 = p[n * M + j], p1 = p[(n + 1) * M + j];
        double un = c.A * u + c.B * v + c.C * p0 + c.D * p1;
        v = c.Ap * u + c.Bp * v + c.Cp * p0 + c.Dp * p1;
        u = un;
        q[(n + 1) * M + j] = u;
      }
    } else {
      const double beta = 0.25, gam = 0.5, cc = 2 * zeta * w, kk = w * w;
      double keff = kk + cc * gam / (beta * h) + 1.0 / (beta * h * h);
      double a = p[j];
      for (long n = 0; n + 1 < nt; n++) {
        double p1 = p[(n + 1) * M + j];
        double rhs =
            p1 + (u / (beta * h * h) + v / (beta * h) + (0.5 / beta - 1) * a) +
            cc * (gam / (beta * h) * u + (gam / beta - 1) * v + h * (0.5 * gam / beta - 1) * a);
        double un = rhs / keff;
        double an = (un - u) / (beta * h * h) - v / (beta * h) - (0.5 / beta - 1) * a;
        v += h * ((1 - gam) * a + gam * an);
        u = un;
        a = an;
        q[(n + 1) * M + j] = u;
      }
    }
  }
}

/* ------------------------------------------------------------------ the computation */

void psg_work_free(work *w)
{
  gdr_laneload_destroy(&w->ll);
  free(w->sb.tab);
  free(w->sb.st);
  free(w->sb.T);
  free(w->S);
  free(w->emx);
  free(w->emn);
  free(w->eimx);
  free(w->eimn);
  free(w->G);
  free(w->Rd);
  psg_corr_free(&w->cs);
  free(w->P);
  free(w->Q);
  free(w->Ps);
  free(w->Qs);
  free(w->ce_n);
  free(w->ce_f);
  free(w->ce_c);
  free(w->ce_cs);
  free(w->fat_of_live);
  capture_free(&w->cap);
}

/* ------------------------------------------------------------------ finite values */

/* Where a non-finite value was found: step n (0-based) of nt, at time t. */
static void step_text(long n, long nt, double t, char *buf, size_t len)
{
  snprintf(buf, len, "step %ld of %ld (t = %.6g s)", n + 1, nt, t);
}

/* The VBI's contact forces and positions and its midspan deflections at every step it took:
 * everything the shell takes from it. */
static int check_vbi(const psg_spec *sp, const capture *c)
{
  for (long n = 0; n < c->n; n++) {
    for (int i = 0, a = 0; i < sp->ntraffic; i++) {
      for (int k = 0; k < sp->veh[i].naxles && a < c->nc; k++, a++) {
        double F = c->f[n * c->nc + a], x = c->x[n * c->nc + a];
        GDR_CHECK(isfinite(F) && isfinite(x), GDR_ERR_NUMERIC,
                  "*PASSAGE: the VBI's contact %s of %s %d of vehicle %s (traffic line %d) is "
                  "not finite (%g) at VBI step %ld (t = %.6g s)",
                  isfinite(F) ? "position" : "force", sp->veh[i].rolls ? "wheel" : "axle", k + 1,
                  sp->veh[i].name, i + 1,
                  isfinite(F) ? x : F, n, c->t[n]);
      }
    }
    GDR_CHECK(isfinite(c->w[n]) && isfinite(c->ws[n]), GDR_ERR_NUMERIC,
              "*PASSAGE: the beam VBI's %smidspan deflection is not finite (%g) at VBI step %ld "
              "(t = %.6g s)",
              isfinite(c->w[n]) ? "quasi-static " : "", isfinite(c->w[n]) ? c->ws[n] : c->w[n],
              n, c->t[n]);
  }
  return 0;
}

/* The modal coordinates of every step, dynamic and quasi-static (the stresses, deflections and
 * monitors are sums of them). */
static int check_modal(int M, long nt, const double *Q, const double *Qs, const double *t)
{
  for (long n = 0; n < nt; n++) {
    for (int j = 0; j < M; j++) {
      double q = Q[(size_t)n * M + j], qs = Qs[(size_t)n * M + j];
      if (!isfinite(q) || !isfinite(qs)) {
        char at[96];
        step_text(n, nt, t[n], at, sizeof at);
        return gdr_error_push(GDR_ERR_NUMERIC, __func__, __FILE__, __LINE__,
                              "*PASSAGE: the %smodal coordinate q_%d is not finite (%g) at %s",
                              isfinite(q) ? "quasi-static " : "", j + 1, isfinite(q) ? qs : q,
                              at);
      }
    }
  }
  return 0;
}

static int derive_beam(const gdr_modal_result *modes, const psg_spec *sp, double L, gdr_beam *b)
{
  if (sp->beam_given) {
    *b = sp->beam;
    if (fabs(b->length / L - 1.0) > PSG_SPAN_TOL) {
      gdr_warn("*PASSAGE: beam %s spans %.4g m, the shell model %.4g m", sp->beam_name, b->length,
               L);
    }
    return 0;
  }
  double mu = modes->total_mass[2] / L, f1 = 0.0;
  for (int k = 0; k < modes->nmodes; k++) {
    const gdr_modal_mode *md = &modes->mode[k];
    if (md->shape_info.cls == GDR_MODE_VERTICAL && md->shape_info.half_waves == 1) {
      f1 = md->freq_hz;
      break;
    }
  }
  GDR_CHECK(f1 > 0.0, GDR_ERR_ARG,
            "*PASSAGE: no first vertical bending mode among the %d shell modes to derive the "
            "beam from (give BRIDGE=)",
            modes->nmodes);
  double r = 2.0 * L * L * f1 / GDR_PI;
  return gdr_beam_init(L, mu * r * r, mu, sp->zeta, sp->beam_modes, b);
}

/* The beam of the passage: COUPLING=BEAM runs the VBI on it (the given one, or derived from the
 * shell modes over the first lane's length); COUPLING=SHELL needs none, and on one simply
 * supported span reports the derived one when the modes give it (r->has_beam). */
static int passage_beam(const gdr_modal_result *modes, const psg_spec *sp, gdr_beam *beam,
                        psg_result *r)
{
  double L = sp->lane[0].length;
  if (sp->coupling == PSG_COUPLE_BEAM) {
    GDR_CALL(derive_beam(modes, sp, L, beam));
  } else if (!sp->single_span) {
    return 0;
  } else {
    gdr_error_chain saved;
    gdr_error_save(&saved);
    int rc = derive_beam(modes, sp, L, beam);
    gdr_error_clear();
    gdr_error_restore(&saved);
    if (rc < 0) {
      return 0;
    }
  }
  r->has_beam = 1;
  r->f_beam = gdr_beam_freq_hz(beam, 1);
  r->beam_L = beam->length;
  r->beam_EI = beam->EI;
  r->beam_mu = beam->mass;
  return 0;
}

/* ------------------------------------------------------------------ lanes */

/* The lanes of the traffic (sp->lane: distinct centre y values or *LANE cards, in the order the
 * traffic lines first use them) and the unit load of every lane at every sample: w->ll and its
 * w->nfield fields. xmin: the shell x of the VBI's x = 0 on a straight lane along x. */
static int make_lanes(const gdr_model *m, const psg_spec *sp, double xmin, work *w)
{
  GDR_CALL(psg_lane_loads(m, sp, xmin, &w->ll));
  const gdr_laneload *ll = w->ll;
  for (int l = 0; l < sp->nlanes && ll->nst > 0; l++) {
    for (int f = ll->foff[l]; f < ll->foff[l + 1]; f++) {
      if (fabs(ll->total[f] - 1.0) > 1e-6) {
        gdr_warn("*PASSAGE: lane at y = %g m (width %g m) is not fully on the loaded elements "
                 "at x = %g m: %.1f %% of the load is applied",
                 ll->yc[l], sp->lane_width, ll->xs[f - ll->foff[l]], 100.0 * ll->total[f]);
        l = sp->nlanes;
        break;
      }
    }
  }
  /* a path's ends may hang over a skewed deck's end: only a lane that never carries its whole
   * load (hanging over the deck's side) is worth a word */
  for (int l = 0; l < sp->nlanes && ll->nst == 0; l++) {
    double on = 0.0;
    for (int f = ll->foff[l]; f < ll->foff[l + 1]; f++) {
      on = fmax(on, ll->total[f]);
    }
    if (on < 1.0 - 1e-6) {
      gdr_warn("*PASSAGE: lane %s (width %g m) is nowhere fully on the loaded elements: at most "
               "%.1f %% of its load is applied",
               sp->lane[l].name, sp->lane_width, 100.0 * on);
    }
  }
  w->nfield = ll->nfield;
  return 0;
}

/* The loaded lane of every contact (the axles of the traffic lines in turn): its traffic line's
 * lane, or for a wheel of a vehicle that rolls that lane's half on the wheel's side. */
static void contact_lanes(const psg_spec *sp, int lane[GDR_VBI_MAXCONTACT])
{
  int a = 0;
  for (int i = 0; i < sp->ntraffic; i++) {
    const gdr_vehicle *v = &sp->veh[i];
    for (int k = 0; k < v->naxles && a < GDR_VBI_MAXCONTACT; k++, a++) {
      lane[a] = v->rolls ? psg_half_lane(sp, sp->lane_of[i], v->lateral[k] > 0.0 ? 0 : 1)
                         : sp->lane_of[i];
    }
  }
}

/* ------------------------------------------------------------------ shell-coupled VBI */

/* -(mean over the wheels of u_z) of the full-DOF vector u under stencil st */
static double stencil_apply(const wheel_stencil *st, const double *u)
{
  double v = 0.0;
  for (int q = 0; q < st->nw; q++) {
    if (st->nt[q] == 0) {
      continue;
    }
    double a = st->N[q][0] * u[6 * (size_t)st->node[q][0] + 2];
    for (int k = 1; k < st->nt[q]; k++) {
      a += st->N[q][k] * u[6 * (size_t)st->node[q][k] + 2];
    }
    v -= a / st->nw;
  }
  return v;
}

/* the modes' downward displacement under an axle at x on loaded lane `lane` (*hint: where the
 * lookup starts, gdr_laneload_locate_lane_near) */
static void lane_shape(const shell_basis *sb, int lane, double x, int *hint, double *phi,
                       double *dphi)
{
  int N = sb->N, f;
  double s;
  if (gdr_laneload_locate_lane_near(sb->ll, lane, x, hint, &f, &s) < 0) {
    for (int j = 0; j < N; j++) {
      phi[j] = 0.0;
      dphi[j] = 0.0;
    }
    return;
  }
  double h = sb->ll->pos[f + 1] - sb->ll->pos[f];
  const double *a = sb->tab + (size_t)f * N, *b = a + N;
  for (int j = 0; j < N; j++) {
    phi[j] = (1.0 - s) * a[j] + s * b[j];
    dphi[j] = (b[j] - a[j]) / h;
  }
}

void psg_shell_shape(void *ctx, int contact, double x, double *phi, double *dphi)
{
  shell_basis *sb = ctx;
  lane_shape(sb, sb->lane[contact], x, &sb->hint[contact], phi, dphi);
}

/* station index of x (nearest), -1 if none within tol */
static int station_of(const gdr_laneload *ll, double x, double tol)
{
  int best = -1;
  double d = tol;
  for (int i = 0; i < ll->nst; i++) {
    if (fabs(ll->xs[i] - x) <= d) {
      d = fabs(ll->xs[i] - x);
      best = i;
    }
  }
  return best;
}

/* Stencils of straight lanes over stations: each wheel at y = lane centre -/+ track / 2 on the
 * station edge under it, interpolated linearly along that edge. */
static int station_stencils(const gdr_model *m, const gdr_laneload *ll, double track,
                            wheel_stencil *st)
{
  int nl = ll->nlanes, n = ll->nst, nw = track > 0.0 ? 2 : 1;
  const double dy[2] = {nw == 2 ? -0.5 * track : 0.0, 0.5 * track};
  double span = ll->xs[n - 1] - ll->xs[0], tol = 1e-6 * (span > 0 ? span : 1.0);
  for (int f = 0; f < nl * n; f++) {
    st[f].nw = nw;
  }
  for (int k = 0; k < ll->nloaded; k++) {
    const gdr_element *e = &m->elems[ll->loaded[k]];
    for (int c = 0; c < 4; c++) {
      int na = e->node[c], nb = e->node[(c + 1) % 4];
      const double *pa = m->nodes[na].x, *pb = m->nodes[nb].x;
      if (fabs(pa[0] - pb[0]) > tol || fabs(pa[1] - pb[1]) <= tol) {
        continue; /* not an edge across the span */
      }
      int i = station_of(ll, 0.5 * (pa[0] + pb[0]), 1e3 * tol);
      for (int q = 0; q < nl * nw && i >= 0; q++) {
        int l = q / nw;
        double yw = ll->yc[l] + dy[q % nw], t = (yw - pa[1]) / (pb[1] - pa[1]);
        wheel_stencil *w = &st[l * n + i];
        if (t < -1e-9 || t > 1.0 + 1e-9 || w->nt[q % nw]) {
          continue;
        }
        w->nt[q % nw] = 2;
        w->node[q % nw][0] = na;
        w->node[q % nw][1] = nb;
        w->N[q % nw][0] = 1.0 - t;
        w->N[q % nw][1] = t;
      }
    }
  }
  int missing = 0;
  for (int f = 0; f < nl * n; f++) {
    missing += (st[f].nt[0] == 0) + (nw == 2 && st[f].nt[1] == 0);
  }
  GDR_CHECK(missing == 0, GDR_ERR_ARG,
            "*PASSAGE: COUPLING=SHELL: %d wheel positions (lane stations x wheels, TRACK=%g m) "
            "have no loaded element edge under them",
            missing, track);
  return 0;
}

/* Stencils of paths: each wheel at the sample's point -/+ track / 2 along the lane's plan normal,
 * on the highest loaded element there (a wheel beyond the deck's edge, at a skewed end, stands on
 * the abutment: no term). */
static int path_stencils(const gdr_model *m, const gdr_laneload *ll, double track, wheel_stencil *st)
{
  psg_deckgeom g;
  GDR_CALL(psg_deckgeom_create(m, ll->loaded, ll->nloaded, &g));
  int nw = track > 0.0 ? 2 : 1, on = 0;
  for (int f = 0; f < ll->nfield; f++) {
    st[f].nw = nw;
    for (int q = 0; q < nw; q++) {
      double d = nw == 2 ? (q ? 0.5 : -0.5) * track : 0.0, z, N[GDR_ELEM_MAXNODES];
      double p[2] = {ll->pt[3 * f] + d * ll->nrm[2 * f], ll->pt[3 * f + 1] + d * ll->nrm[2 * f + 1]};
      int ntop, e = psg_deck_at(&g, p, N, &z, &ntop);
      st[f].nt[q] = e >= 0 ? gdr_elem_nnodes(m->elems[e].type) : 0;
      for (int k = 0; k < st[f].nt[q]; k++) {
        st[f].node[q][k] = m->elems[e].node[k];
        st[f].N[q][k] = N[k];
      }
      on += e >= 0;
    }
  }
  psg_deckgeom_free(&g);
  GDR_CHECK(on > 0, GDR_ERR_ARG, "*PASSAGE: COUPLING=SHELL: no wheel stands on the deck");
  return 0;
}

/* The wheels under an axle at every sample of the lanes (COUPLING=SHELL); on the halves of the
 * lanes (lanes nlanes ... of ll, where a vehicle rolls) the one wheel on that side: the left one
 * (+track / 2 along the lane's left normal, the stencil's second wheel) on a left half. */
static int shell_wheels(const gdr_model *m, const gdr_laneload *ll, double track, int nlanes,
                        shell_basis *sb)
{
  sb->ll = ll;
  sb->st = calloc((size_t)ll->nfield + 1, sizeof(wheel_stencil));
  GDR_CHECK(sb->st, GDR_ERR_NOMEM, "*PASSAGE: out of memory");
  if (ll->nst > 0) {
    GDR_CALL(station_stencils(m, ll, track, sb->st));
  } else {
    GDR_CALL(path_stencils(m, ll, track, sb->st));
  }
  for (int k = nlanes; k < ll->nlanes; k++) {
    int keep = (k - nlanes) % 2 == 0 ? 1 : 0;
    for (int f = ll->foff[k]; f < ll->foff[k + 1]; f++) {
      wheel_stencil *st = &sb->st[f];
      st->nt[0] = st->nt[keep];
      memmove(st->node[0], st->node[keep], sizeof st->node[0]);
      memmove(st->N[0], st->N[keep], sizeof st->N[0]);
      st->nt[1] = 0;
      st->nw = 1;
    }
  }
  return 0;
}

/* With COUPLING=SHELL the deck carries each axle where the VBI puts it, half its force on each
 * wheel as a point load (the consistent nodal loads of a point: the shape functions of the
 * element under it, the wheel's stencil): the load the modes are driven by, the correction
 * fields are solved for and the contact's deflection is measured under are then one and the
 * same, so that the VBI's deflection under the wheels is the corrected shell deflection there.
 * The lane's line loads of the samples are replaced. */
static int wheel_loads(const shell_basis *sb, gdr_laneload *ll)
{
  int nf = ll->nfield, nz = 0;
  const size_t room = 2 * GDR_ELEM_MAXNODES * (size_t)nf + 1; /* two wheels' nodes a field */
  int *dof = malloc(sizeof(int) * room);
  double *val = malloc(sizeof(double) * room);
  if (!dof || !val) {
    free(dof);
    free(val);
    return gdr_error_push(GDR_ERR_NOMEM, __func__, __FILE__, __LINE__, "*PASSAGE: out of memory");
  }
  for (int f = 0; f < nf; f++) {
    const wheel_stencil *st = &sb->st[f];
    int first = nz;
    ll->ptr[f] = nz;
    ll->total[f] = 0.0;
    for (int q = 0; q < st->nw; q++) {
      for (int k = 0; k < st->nt[q]; k++) {
        int d = 6 * st->node[q][k] + 2, p;
        for (p = first; p < nz && dof[p] != d; p++) {
        }
        if (p == nz) {
          dof[nz] = d;
          val[nz++] = 0.0;
        }
        val[p] -= st->N[q][k] / st->nw; /* downwards */
        ll->total[f] += st->N[q][k] / st->nw;
      }
    }
  }
  ll->ptr[nf] = nz;
  free(ll->dof);
  free(ll->val);
  ll->dof = dof;
  ll->val = val;
  return 0;
}

/* The modes' downward displacement under an axle at each lane sample (the wheel stencils), for
 * the VBI on the shell modes. */
static int shell_basis_build(const gdr_model *m, const gdr_modal_result *modes, int M,
                             shell_basis *sb)
{
  size_t nd = 6 * (size_t)m->nnodes, nf = (size_t)sb->ll->nfield;
  sb->N = M;
  sb->tab = calloc(nf * M + 1, sizeof(double));
  GDR_CHECK(sb->tab, GDR_ERR_NOMEM, "*PASSAGE: out of memory");
  for (size_t f = 0; f < nf; f++) {
    double *row = sb->tab + f * M;
    for (int j = 0; j < M; j++) {
      row[j] = stencil_apply(&sb->st[f], modes->phi + (size_t)j * nd);
    }
  }
  return 0;
}

static int run_vbi(const psg_spec *sp, const gdr_beam *b, const shell_basis *sb,
                   const double *mid_shape, gdr_vbi_result *vr, capture *cap, double *t_vbi)
{
  double t0 = gdr_timing_now();
  gdr_vbi_case cs;
  memset(&cs, 0, sizeof cs);
  cs.beam = b;
  cs.ntraffic = sp->ntraffic;
  cs.traffic = sp->tr;
  cs.dt = sp->dt;
  cs.free_time = sp->free_time;
  cs.approach = sp->approach;
  if (sb) {
    cs.shape = psg_shell_shape;
    cs.shape_ctx = (void *)sb;
    cs.mid_shape = mid_shape;
    cs.flex = sb->T ? psg_shell_flex : NULL;
    cs.flex_ctx = (void *)sb;
  }
  double ta, tb;
  GDR_CALL(gdr_vbi_time_span(&cs, &ta, &tb) < 0 ? gdr_vbi_run(&cs, vr) : 0);
  double x0, len;
  gdr_vbi_road_extent(&cs, &x0, &len);
  gdr_road road;
  GDR_CALL(psg_build_road(sp, x0, len, &road));
  cs.road = &road;
  int nc = 0;
  for (int i = 0; i < sp->ntraffic; i++) {
    nc += sp->veh[i].naxles;
  }
  cap->nc = nc;
  cap->cap = (long)ceil((tb - ta) / sp->dt) + 3;
  cap->t = malloc(sizeof(double) * (size_t)cap->cap);
  cap->x = malloc(sizeof(double) * (size_t)cap->cap * (size_t)nc);
  cap->f = malloc(sizeof(double) * (size_t)cap->cap * (size_t)nc);
  cap->w = malloc(sizeof(double) * (size_t)cap->cap);
  cap->ws = malloc(sizeof(double) * (size_t)cap->cap);
  cap->N = sb ? b->nmodes : 0;
  cap->q = malloc(sizeof(double) * ((size_t)cap->cap * (size_t)cap->N + 1));
  if (!cap->t || !cap->x || !cap->f || !cap->w || !cap->ws || !cap->q) {
    gdr_road_free(&road);
    return gdr_error_push(GDR_ERR_NOMEM, __func__, __FILE__, __LINE__,
                          "*PASSAGE: out of memory for %ld VBI steps", cap->cap);
  }
  cs.observe = capture_observe;
  cs.ctx = cap;
  int rc = gdr_vbi_run(&cs, vr);
  gdr_road_free(&road);
  *t_vbi = gdr_timing_now() - t0;
  return rc;
}

/* The deflection under the axles at every sample of the correction fields: the table of the
 * residual flexibility (shell_basis.T). */
static int residual_table(const work *w, shell_basis *sb)
{
  size_t nf = (size_t)w->nfield, nd = (size_t)w->nd;
  sb->T = malloc(sizeof(double) * (nf * nf + 1));
  GDR_CHECK(sb->T, GDR_ERR_NOMEM, "*PASSAGE: out of memory for the residual flexibility of %zu "
            "samples", nf);
  for (size_t g = 0; g < nf; g++) {
    const double *r = w->Rd + g * nd;
    for (size_t f = 0; f < nf; f++) {
      sb->T[f * nf + g] = stencil_apply(&sb->st[f], r);
    }
  }
  return 0;
}

void psg_shell_flex(void *ctx, int nc, const double *x, const int *on, double *R)
{
  shell_basis *sb = ctx;
  const int nf = sb->ll->nfield;
  int f[GDR_VBI_MAXCONTACT], ok[GDR_VBI_MAXCONTACT];
  double s[GDR_VBI_MAXCONTACT];
  for (int p = 0; p < nc; p++) {
    ok[p] = on[p] && gdr_laneload_locate_lane_near(sb->ll, sb->lane[p], x[p], &sb->hint[p], &f[p],
                                                   &s[p]) == 0;
  }
  for (int p = 0; p < nc; p++) {
    for (int q = 0; q < nc; q++) {
      if (!ok[p] || !ok[q]) {
        R[p * nc + q] = 0.0;
        continue;
      }
      const double *t0 = sb->T + (size_t)f[p] * nf + f[q], *t1 = t0 + nf;
      R[p * nc + q] = (1.0 - s[p]) * ((1.0 - s[q]) * t0[0] + s[q] * t0[1]) +
                      s[p] * ((1.0 - s[q]) * t1[0] + s[q] * t1[1]);
    }
  }
}

/* The shell modes and wheels under the axles along the lanes (COUPLING=SHELL): the VBI's shape
 * table, each contact's lane and, with RESIDUAL=YES, the residual flexibility table; the same
 * for every crossing on the set-up. */
static int shell_vbi_setup(const gdr_model *m, const psg_spec *sp, const gdr_modal_result *modes,
                           work *w)
{
  GDR_CHECK(w->M <= GDR_BEAM_MAXMODES, GDR_ERR_ARG,
            "*PASSAGE: COUPLING=SHELL takes at most %d modes", GDR_BEAM_MAXMODES);
  shell_basis *sb = &w->sb;
  GDR_CALL(shell_basis_build(m, modes, w->M, sb));
  memcpy(sb->lane, w->clane, sizeof sb->lane);
  if (sp->residual) {
    GDR_CALL(residual_table(w, sb));
  }
  return 0;
}

/* The VBI on the first M shell modes (mass-normalised, their frequencies), each axle on its
 * lane's wheels (COUPLING=SHELL; shell_vbi_setup made the tables). It needs no beam: the VBI's
 * "beam" only carries the modes' frequencies, unit modal masses, the damping and the longest
 * lane (the VBI's span L). */
static int vbi_on_shell(const psg_spec *sp, const gdr_modal_result *modes, double L, work *w,
                        gdr_vbi_result *vr, double *t_vbi)
{
  int M = w->M;
  shell_basis *sb = &w->sb;
  memcpy(sb->lane, w->clane, sizeof sb->lane);
  gdr_beam vb;
  GDR_CALL(gdr_beam_init(L, 1.0, 1.0, sp->zeta, M, &vb));
  vb.modal_mass = 1.0;
  for (int j = 0; j < M; j++) {
    vb.omega[j] = modes->mode[j].omega;
  }
  double mid[GDR_BEAM_MAXMODES], dmid[GDR_BEAM_MAXMODES];
  /* the midspan of the first traffic line's lane, under both wheels of an axle */
  int h = 0;
  lane_shape(sb, sp->lane_of[0], 0.5 * sp->lane[sp->lane_of[0]].length, &h, mid, dmid);
  memset(sb->hint, 0, sizeof sb->hint);
  GDR_CALL(run_vbi(sp, &vb, sb, mid, vr, &w->cap, t_vbi));
  return 0;
}

/* The contact forces of every axle at every VBI step (w->cap): the VBI on the beam, or on the
 * shell modes under the lanes' wheels. */
static int passage_vbi(const psg_spec *sp, const gdr_modal_result *modes, work *w,
                       gdr_vbi_result *vr, double *t_vbi)
{
  if (sp->coupling == PSG_COUPLE_SHELL) {
    GDR_CALL(vbi_on_shell(sp, modes, w->Lvbi, w, vr, t_vbi));
  } else {
    GDR_CALL(run_vbi(sp, &w->beam, NULL, NULL, vr, &w->cap, t_vbi));
  }
  w->nc = w->cap.nc;
  return 0;
}

/* G = phi' g: the modal forces of every field's unit load. */
static int modal_loads(const gdr_modal_result *modes, work *w)
{
  int M = w->M;
  size_t nd = (size_t)w->nd;
  const gdr_laneload *ll = w->ll;
  w->G = calloc((size_t)w->nfield * M + 1, sizeof(double));
  GDR_CHECK(w->G, GDR_ERR_NOMEM, "*PASSAGE: out of memory");
  for (int f = 0; f < w->nfield; f++) {
    for (int p = ll->ptr[f]; p < ll->ptr[f + 1]; p++) {
      for (int j = 0; j < M; j++) {
        w->G[(size_t)f * M + j] += modes->phi[(size_t)j * nd + ll->dof[p]] * ll->val[p];
      }
    }
  }
  return 0;
}

/* The passage's time range: from the VBI step before the first axle reaches the deck to the end
 * (w->it0, w->nt). */
static int passage_range(work *w)
{
  long nsteps = w->cap.n, first = -1;
  for (long n = 0; n < nsteps && first < 0; n++) {
    for (int a = 0; a < w->nc; a++) {
      int i;
      double s;
      if (gdr_laneload_locate_lane(w->ll, w->clane[a], w->cap.x[n * w->nc + a], &i, &s) == 0) {
        first = n;
        break;
      }
    }
  }
  GDR_CHECK(first >= 0, GDR_ERR_ARG, "*PASSAGE: no axle ever reaches the loaded deck");
  w->it0 = first > 0 ? first - 1 : 0;
  w->nt = nsteps - w->it0;
  return 0;
}

/* ------------------------------------------------------------------ static correction */

/* The factor of K the correction solves with (*kf): the frequency step's when it is on the same
 * equations, else K assembled on the free equations, as the frequency step assembles it, and
 * factorised here (*Kf and *fac, which the caller destroys). */
static int correction_factor(const gdr_model *m, const gdr_dofmap *map, const gdr_factor_opts *so,
                             const gdr_modal_result *modes, gdr_csc **Kf, gdr_factor **fac,
                             const gdr_factor **kf)
{
  if (modes->kfactor && modes->map && modes->map->ndof == map->ndof &&
      modes->map->neq == map->neq &&
      memcmp(modes->map->eq, map->eq, sizeof(int) * (size_t)map->ndof) == 0) {
    *kf = modes->kfactor;
    return 0;
  }
  GDR_CALL(gdr_assembly_pattern_eq(m, map, Kf));
  GDR_CALL(gdr_assembly_stiffness_eq(m, map, *Kf));
  gdr_factor_opts o = *so;
  o.group = NULL;
  int bad = -1;
  int rc = gdr_factor_create(*Kf, &o, fac, &bad);
  if (rc < 0) {
    int g = bad >= 0 && bad < map->neq ? map->eq_dof[bad] : -1;
    return gdr_error_push(rc, __func__, __FILE__, __LINE__,
                          "*PASSAGE: stiffness for the static correction is singular%s%d",
                          g >= 0 ? " at node " : " (equation ", g >= 0 ? m->nodes[g / 6].id : bad);
  }
  *kf = *fac;
  return 0;
}

/* The solutions x (neq x nf) expanded to full DOF vectors R (nd x nf) in the same block, in
 * place, last field and last DOF first: equation numbers increase with the DOF (q <= g,
 * checked), so every write lands at or after the entries still to be read. */
static int expand_fields(const gdr_dofmap *map, size_t nd, int nf, double *R)
{
  int neq = map->neq, inorder = 1;
  for (size_t g = 0, qn = 0; g < nd; g++) {
    int q = map->eq[g];
    if (q >= 0) {
      inorder = inorder && (size_t)q == qn;
      qn++;
    }
  }
  GDR_CHECK(inorder, GDR_ERR_ARG, "*PASSAGE: equations not in DOF order");
  for (int f = nf - 1; f >= 0; f--) {
    double *r = R + (size_t)f * nd;
    const double *x = R + (size_t)f * neq;
    for (size_t g = nd; g-- > 0;) {
      int q = map->eq[g];
      r[g] = q >= 0 ? x[q] : 0.0;
    }
  }
  return 0;
}

/* R -= phi Lambda^-1 G' in one dgemm: the part of K^-1 g the M modes carry. */
static int subtract_modal_part(const gdr_modal_result *modes, work *w)
{
  int M = w->M, nf = w->nfield;
  size_t nd = (size_t)w->nd;
  double *gl = malloc(sizeof(double) * (size_t)M * (size_t)nf + 1);
  GDR_CHECK(gl, GDR_ERR_NOMEM, "*PASSAGE: out of memory");
  for (int f = 0; f < nf; f++) {
    for (int j = 0; j < M; j++) {
      gl[(size_t)f * M + j] = w->G[(size_t)f * M + j] / modes->mode[j].lambda;
    }
  }
  cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, (int)nd, nf, M, -1.0, modes->phi, (int)nd,
              gl, M, 1.0, w->Rd, (int)nd);
  free(gl);
  return 0;
}

/* The right-hand sides of fields f0 .. f1-1 (their columns of rhs, neq each, zero before). */
typedef struct fill_job {
  const gdr_laneload *ll;
  const int *eq; /* equation of each DOF, -1 where fixed */
  int neq, f0, f1;
  double *rhs;
} fill_job;

static int fill_worker(void *arg)
{
  const fill_job *j = arg;
  const gdr_laneload *ll = j->ll;
  for (int f = j->f0; f < j->f1; f++) {
    for (int p = ll->ptr[f]; p < ll->ptr[f + 1]; p++) {
      int q = j->eq[ll->dof[p]];
      if (q >= 0) {
        j->rhs[(size_t)f * j->neq + q] += ll->val[p];
      }
    }
  }
  return 0;
}

/* The unit loads of the nf fields into rhs (neq x nf, zero and not yet touched), the fields split
 * between nthreads threads: each column's loads are summed by one thread in the same order, and
 * the pages of each thread's columns are faulted in by it. */
static int fill_loads(const gdr_laneload *ll, const int *eq, int neq, int nf, double *rhs,
                      int nthreads)
{
  fill_job job[GDR_THREADS_MAX];
  int nt = nthreads < 1 ? 1 : nthreads > GDR_THREADS_MAX ? GDR_THREADS_MAX : nthreads;
  for (int k = 0; k < nt; k++) {
    job[k] = (fill_job){ll, eq, neq, (int)((long)nf * k / nt), (int)((long)nf * (k + 1) / nt),
                        rhs};
  }
  GDR_CALL(gdr_threads_run(nt, fill_worker, job, sizeof job[0]));
  return 0;
}

/* correction displacement fields r_f = K^-1 g_f - sum_j phi_j G_fj / omega_j^2 */
static int correction_fields(const gdr_model *m, const gdr_step *step, const gdr_factor_opts *so,
                             const gdr_modal_result *modes, work *w, int *reused)
{
  int rc = 0;
  gdr_dofmap *map = NULL;
  gdr_csc *Kf = NULL;
  gdr_factor *fac = NULL;
  size_t nd = (size_t)w->nd;
  GDR_CALL_GOTO(rc, done, gdr_dofmap_create(m, step, &map));
  const gdr_factor *kf = NULL;
  GDR_CALL_GOTO(rc, done, correction_factor(m, map, so, modes, &Kf, &fac, &kf));
  *reused = kf != fac;
  int neq = map->neq, nf = w->nfield;
  /* the solutions (neq x nf) are expanded to full DOF vectors (nd x nf) in the same block */
  /* zero from gdr_mem_calloc, untouched: the loads' threads fault its pages in (a serial memset
   * of the 812 MB of input/viaduct3.inp's fields took 2 s) */
  w->Rd = gdr_mem_calloc(nd * (size_t)nf + 1, sizeof(double));
  double *rhs = w->Rd;
  GDR_CHECK_GOTO(rc, done, w->Rd, GDR_ERR_NOMEM, "*PASSAGE: out of memory for %d correction fields",
                 nf);
  GDR_CALL_GOTO(rc, done, fill_loads(w->ll, map->eq, neq, nf, rhs, w->nthreads));
  GDR_CALL_GOTO(rc, done, gdr_factor_solve_sparse_threads(kf, rhs, rhs, nf, w->nthreads));
  GDR_CALL_GOTO(rc, done, expand_fields(map, nd, nf, w->Rd));
  GDR_CALL_GOTO(rc, done, subtract_modal_part(modes, w));
done:
  gdr_factor_destroy(&fac);
  gdr_csc_destroy(&Kf);
  gdr_dofmap_destroy(&map);
  return rc;
}

/* ------------------------------------------------------------------ stress fields */

/* With the correction, its displacement fields r_f (w->Rd), solved before the VBI so that the
 * wheels' contact can see them (the residual flexibility), with their time into r. */
static int correction_solve(const gdr_model *m, int step, const psg_spec *sp,
                            const gdr_modal_result *modes, const gdr_factor_opts *so, work *w,
                            psg_result *r)
{
  if (!sp->correction) {
    return 0;
  }
  double tc = gdr_timing_now();
  int reused = 0;
  gdr_progress_begin(w->progress, "passage: static correction fields", 0);
  int rc = correction_fields(m, &m->steps[step], so, modes, w, &reused);
  gdr_progress_end(w->progress);
  GDR_CALL(rc);
  r->corr_factor_reused = reused;
  r->t_corr_solve = gdr_timing_now() - tc;
  return 0;
}

/* full[r] = 1 for the rows of the element surfaces whose histories are results in their own
 * right: every component of the element monitors' surfaces, and of the surfaces *FATIGUE counts
 * on its element set every component (component_only = 0) or the counted one (1; every one for
 * P1 and the signed von Mises stress). */
static void result_rows(const gdr_model *m, const psg_spec *sp, const gdr_modalstress *ms,
                        int component_only, unsigned char *full)
{
  for (int k = 0; k < sp->nmon; k++) {
    const int row = psg_monitor_row(sp, ms, k);
    for (int c = 0; c < 6 && row >= 0; c++) {
      full[row + c] = 1;
    }
  }
  const psg_fatigue *fa = &sp->fat;
  for (int i = 0; fa->on && fa->elset >= 0 && i < m->elsets[fa->elset].n; i++) {
    const int b = ms->block[m->elsets[fa->elset].item[i]];
    for (int q = 0; q < GDR_MS_ROWS && b >= 0; q++) {
      const int counted = !component_only || fa->comp >= 6 || q % 6 == fa->comp;
      full[b * GDR_MS_ROWS + q] |= (unsigned char)(((fa->surf_mask >> (q / 6)) & 1) && counted);
    }
  }
}

/* keep[l] = 1 for the live rows of result_rows' surfaces (every component), stored whole in the
 * correction fields whatever CORRECTION TOL says (a monitor's or a counted detail's stress is
 * then free of the threshold's error, which at a small component far from the wheels reached a
 * fifth of its peak). */
static int keep_rows(const gdr_model *m, const psg_spec *sp, const gdr_modalstress *ms,
                     unsigned char *keep)
{
  unsigned char *full = calloc((size_t)ms->nrow + 1, 1);
  GDR_CHECK(full, GDR_ERR_NOMEM, "*PASSAGE: out of memory");
  result_rows(m, sp, ms, 0, full);
  for (int r = 0; r < ms->nrow; r++) {
    if (full[r] && ms->live[r] >= 0) {
      keep[ms->live[r]] = 1;
    }
  }
  free(full);
  return 0;
}

/* ENVELOPE=NO: only the rows of result_rows (the counted component of *FATIGUE's surfaces) stay
 * live; the stresses of no other row are needed. */
static int restrict_rows(const gdr_model *m, const psg_spec *sp, gdr_modalstress *ms)
{
  unsigned char *keep = calloc((size_t)ms->nrow + 1, 1);
  GDR_CHECK(keep, GDR_ERR_NOMEM, "*PASSAGE: out of memory");
  result_rows(m, sp, ms, 1, keep);
  int rc = gdr_modalstress_restrict(ms, keep);
  free(keep);
  return rc;
}

/* stress_fields' work */
static int stress_fields_make(const gdr_model *m, const psg_spec *sp,
                              const gdr_modal_result *modes, work *w, psg_result *r)
{
  int M = w->M;
  double tset = gdr_timing_now();
  GDR_CALL(gdr_modalstress_create(m, &r->ms));
  w->ms = r->ms;
  r->nrow = w->ms->nrow;
  if (!sp->envelope) {
    GDR_CALL(restrict_rows(m, sp, r->ms));
  }
  int nlive = w->ms->nlive;
  w->S = gdr_mem_alloc(sizeof(double) * ((size_t)nlive * M + 1));
  double *wk = malloc(sizeof(double) * (size_t)w->ms->ncol * (size_t)M);
  if (!w->S || !wk) {
    free(wk);
    return gdr_error_push(GDR_ERR_NOMEM, __func__, __FILE__, __LINE__,
                          "*PASSAGE: out of memory for %d modal stress fields", M);
  }
  gdr_modalstress_apply_live(w->ms, M, modes->phi, (size_t)w->nd, w->S, (size_t)nlive, wk);
  free(wk);
  r->t_operators = gdr_timing_now() - tset;
  if (sp->correction) {
    double tc = gdr_timing_now();
    unsigned char *keep = calloc((size_t)nlive + 1, 1);
    GDR_CHECK(keep, GDR_ERR_NOMEM, "*PASSAGE: out of memory");
    int rc = keep_rows(m, sp, w->ms, keep);
    if (rc == 0) {
      rc = psg_corr_build(&w->cs, w->ms, w->Rd, w->nd, w->nfield, sp->corr_tol, keep,
                          w->nthreads);
    }
    free(keep);
    GDR_CALL(rc);
    r->t_corr_stress = gdr_timing_now() - tc;
    r->corr_fill = (double)w->cs.nval / ((double)nlive * w->nfield);
    r->nfield = w->nfield;
  }
  return 0;
}

/* The modal stress fields S on the live rows and, with the correction, the correction fields'
 * stresses; their times into r. */
static int stress_fields(const gdr_model *m, const psg_spec *sp, const gdr_modal_result *modes,
                         work *w, psg_result *r)
{
  gdr_progress_begin(w->progress, "passage: modal and correction stress fields", 0);
  int rc = stress_fields_make(m, sp, modes, w, r);
  gdr_progress_end(w->progress);
  GDR_CALL(rc);
  return 0;
}

/* ------------------------------------------------------------------ loads and modal coordinates */

/* modal forces and correction coefficients of every passage step, dynamic and static */
static int load_histories(const psg_spec *sp, work *w)
{
  int M = w->M, nc = w->nc;
  long nt = w->nt;
  size_t sz = (size_t)M * (size_t)nt;
  w->P = calloc(sz, sizeof(double));
  w->Q = calloc(sz, sizeof(double));
  w->Ps = calloc(sz, sizeof(double));
  w->Qs = calloc(sz, sizeof(double));
  w->ce_n = calloc((size_t)nt, sizeof(int));
  w->ce_f = malloc(sizeof(int) * (size_t)nt * 2 * (size_t)nc);
  w->ce_c = malloc(sizeof(double) * (size_t)nt * 2 * (size_t)nc);
  w->ce_cs = malloc(sizeof(double) * (size_t)nt * 2 * (size_t)nc);
  GDR_CHECK(w->P && w->Q && w->Ps && w->Qs && w->ce_n && w->ce_f && w->ce_c && w->ce_cs,
            GDR_ERR_NOMEM, "*PASSAGE: out of memory for %ld steps", nt);
  int a = 0, hint[GDR_VBI_MAXCONTACT] = {0};
  double wst[GDR_VBI_MAXCONTACT];
  for (int i = 0; i < sp->ntraffic; i++) {
    for (int k = 0; k < sp->veh[i].naxles; k++, a++) {
      wst[a] = sp->veh[i].static_load[k];
    }
  }
  for (long n = 0; n < nt; n++) {
    long cn = w->it0 + n;
    double *p = w->P + (size_t)n * M, *ps = w->Ps + (size_t)n * M;
    int *ef = w->ce_f + (size_t)n * 2 * nc;
    double *ec = w->ce_c + (size_t)n * 2 * nc, *ecs = w->ce_cs + (size_t)n * 2 * nc;
    int ne = 0;
    for (a = 0; a < nc; a++) {
      int i;
      double s;
      double x = w->cap.x[cn * nc + a], F = w->cap.f[cn * nc + a];
      if (gdr_laneload_locate_lane_near(w->ll, w->clane[a], x, &hint[a], &i, &s) < 0) {
        continue;
      }
      for (int side = 0; side < 2; side++) {
        int f = i + side;
        double sh = side ? s : 1.0 - s;
        const double *g = w->G + (size_t)f * M;
        cblas_daxpy(M, F * sh, g, 1, p, 1);
        cblas_daxpy(M, wst[a] * sh, g, 1, ps, 1);
        ef[ne] = f;
        ec[ne] = F * sh;
        ecs[ne++] = wst[a] * sh;
      }
    }
    w->ce_n[n] = ne;
  }
  return 0;
}

/* Modal forces and coordinates of the passage, dynamic (integrated) and static (P_s / lambda),
 * and its time axis and front-axle positions in r. */
static int modal_histories(const psg_spec *sp, const gdr_modal_result *modes, work *w,
                           psg_result *r)
{
  int M = w->M;
  double tint = gdr_timing_now();
  GDR_CALL(load_histories(sp, w));
  double omega[GDR_BEAM_MAXMODES * 16];
  double *om = M <= (int)(sizeof omega / sizeof omega[0]) ? omega : malloc(sizeof(double) * M);
  GDR_CHECK(om, GDR_ERR_NOMEM, "*PASSAGE: out of memory");
  for (int j = 0; j < M; j++) {
    om[j] = modes->mode[j].omega;
  }
  integrate(M, w->nt, om, sp->zeta, sp->dt, sp->integration, w->P, w->Q);
  for (long n = 0; n < w->nt; n++) {
    for (int j = 0; j < M; j++) {
      w->Qs[(size_t)n * M + j] = w->Ps[(size_t)n * M + j] / modes->mode[j].lambda;
    }
  }
  if (om != omega) {
    free(om);
  }
  r->t = malloc(sizeof(double) * (size_t)w->nt);
  r->xfront = malloc(sizeof(double) * (size_t)w->nt);
  GDR_CHECK(r->t && r->xfront, GDR_ERR_NOMEM, "*PASSAGE: out of memory");
  for (long n = 0; n < w->nt; n++) {
    r->t[n] = w->cap.t[w->it0 + n];
    r->xfront[n] = w->cap.x[(w->it0 + n) * w->nc] + w->ll->org[w->clane[0]];
  }
  r->t_integrate = gdr_timing_now() - tint;
  return 0;
}

/* ------------------------------------------------------------------ the envelope in tiles */

/* value of full row i from a tile's column holding the live rows l0 .. */
static inline double row_value(const gdr_modalstress *ms, const double *col, int l0, int i)
{
  int l = ms->live[i];
  return l >= 0 ? col[l - l0] : 0.0;
}

/* The work arrays of one envelope worker. */
typedef struct tile_buf {
  double *C;           /* live rows x PSG_TILE_STEPS: a tile's stresses over a block [Pa] */
  double *J2;          /* groups x PSG_TILE_STEPS: the squared von Mises stress [Pa^2] */
  double *old;         /* the storage of the four below */
  double *omx, *omn;   /* live rows: the tile's extremes before the block [Pa] */
  double *ovmx, *ovmn; /* groups: the same for the squared von Mises stress [Pa^2] */
  int *start;          /* correction fields: the first run of each in the tile */
  int *goff;           /* groups x 6: each component's live row in the tile (0 where dead) */
  unsigned char *gon;  /* groups x 6: 1 where that row is live, 0 where its stress is zero */
  psg_fat_tile ft;     /* *FATIGUE with a set: the rows' rainflow counters */
} tile_buf;

static void tile_buf_free(tile_buf *b)
{
  psg_fat_tile_free(&b->ft);
  free(b->C);
  free(b->J2);
  free(b->old);
  free(b->start);
  free(b->goff);
  free(b->gon);
}

static int tile_buf_alloc(const work *w, tile_buf *b)
{
  int RB = PSG_TILE_ELEMS * GDR_MS_ROWS, GB = PSG_TILE_ELEMS * 3;
  memset(b, 0, sizeof *b);
  b->C = malloc(sizeof(double) * (size_t)RB * PSG_TILE_STEPS);
  b->J2 = malloc(sizeof(double) * (size_t)GB * PSG_TILE_STEPS);
  b->old = malloc(sizeof(double) * (size_t)(2 * RB + 2 * GB));
  b->start = malloc(sizeof(int) * ((size_t)w->cs.nf + 1));
  b->goff = malloc(sizeof(int) * 6 * (size_t)GB);
  b->gon = malloc(6 * (size_t)GB);
  GDR_CHECK(b->C && b->J2 && b->old && b->start && b->goff && b->gon, GDR_ERR_NOMEM,
            "*PASSAGE: out of memory for a stress tile");
  b->omx = b->old;
  b->omn = b->old + RB;
  b->ovmx = b->old + 2 * RB;
  b->ovmn = b->old + 2 * RB + GB;
  if (w->fat_of_live) {
    GDR_CALL(psg_fat_tile_alloc(&b->ft, RB, PSG_TILE_STEPS));
  }
  return 0;
}

/* One row tile: element blocks k0 .. k1-1, their live rows l0 .. l0+rb-1 and element surfaces
 * (groups of 6 rows) g0 .. g0+ng-1, with the parts of the envelopes the tile owns. */
typedef struct tile {
  int k0, k1, l0, rb, g0, ng;
  double *mx, *mn;   /* rb: extremes of the live rows [Pa] */
  int *imx, *imn;    /* rb: their steps */
  double *vmx, *vmn; /* ng: extremes of the squared von Mises stress [Pa^2] */
  int *ivmx, *ivmn;  /* ng: their steps */
} tile;

static void tile_begin(const work *w, psg_result *r, int k0, tile_buf *b, tile *t)
{
  const gdr_modalstress *ms = w->ms;
  int ne = ms->nelems;
  t->k0 = k0;
  t->k1 = ne - k0 < PSG_TILE_ELEMS ? ne : k0 + PSG_TILE_ELEMS;
  t->l0 = ms->eoff[k0];
  t->rb = ms->eoff[t->k1] - t->l0;
  t->g0 = 3 * k0;
  t->ng = 3 * (t->k1 - k0);
  t->mx = w->emx + t->l0;
  t->mn = w->emn + t->l0;
  t->imx = w->eimx + t->l0;
  t->imn = w->eimn + t->l0;
  t->vmx = r->mis_max + t->g0;
  t->vmn = r->mis_min + t->g0;
  t->ivmx = r->mis_imax + t->g0;
  t->ivmn = r->mis_imin + t->g0;
  for (int f = 0; f < w->cs.nf; f++) {
    b->start[f] = psg_corr_first_run(&w->cs, f, t->l0);
  }
  for (int i = 0; i < 6 * t->ng; i++) { /* the groups' components, gathered without a branch */
    const int l = ms->live[6 * t->g0 + i];
    b->goff[i] = l >= 0 ? l - t->l0 : 0;
    b->gon[i] = l >= 0;
  }
  memcpy(b->omx, t->mx, sizeof(double) * (size_t)t->rb);
  memcpy(b->omn, t->mn, sizeof(double) * (size_t)t->rb);
  memcpy(b->ovmx, t->vmx, sizeof(double) * (size_t)t->ng);
  memcpy(b->ovmn, t->vmn, sizeof(double) * (size_t)t->ng);
}

/* Step n of a tile from the modal part of its live rows col: the correction added, the extremes
 * by value, the squared von Mises stress of each group into j2, element monitors and the frame's
 * stresses. */
GDR_SIMD_CLONES
static void tile_step(const psg_spec *sp, const work *w, psg_result *r, const mon_map *mm,
                      const int *frame_of, const tile *t, const tile_buf *b, long n, double *col,
                      double *j2)
{
  const int *start = b->start, *goff = b->goff;
  const unsigned char *gon = b->gon;
  const gdr_modalstress *ms = w->ms;
  int l0 = t->l0, rb = t->rb, ng = t->ng;
  if (sp->correction) {
    const int *ef = w->ce_f + (size_t)n * 2 * w->nc;
    const double *ec = w->ce_c + (size_t)n * 2 * w->nc;
    for (int e = 0; e < w->ce_n[n]; e++) {
      psg_corr_axpy(&w->cs, ef[e], start[ef[e]], l0, rb, ec[e], col);
    }
  }
  /* extremes by value only (vectorisable); their times are found after the block. A NaN is
   * taken and then kept (no comparison replaces it), so that a non-finite stress at any step
   * stays in the envelope for check_envelope to find */
  double *mx = t->mx, *mn = t->mn, *vmx = t->vmx, *vmn = t->vmn;
  for (int k = 0; k < rb; k++) {
    double v = col[k]; /* ternaries, not fmax/fmin, and '|', not '||': libm calls and
                          branches do not vectorise */
    mx[k] = (v > mx[k]) | (v != v) ? v : mx[k];
    mn[k] = (v < mn[k]) | (v != v) ? v : mn[k];
  }
  if (!sp->envelope) {
    return; /* ENVELOPE=NO with *FATIGUE on a set: its rows' stresses (and their check) only */
  }
  for (int g = 0; g < ng; g++) {
    double s[6];
    for (int c = 0; c < 6; c++) {
      s[c] = gon[6 * g + c] ? col[goff[6 * g + c]] : 0.0; /* a select: the load is always valid */
    }
    double a = s[0] - s[1], bb = s[1] - s[2], c = s[2] - s[0];
    double v = 0.5 * (a * a + bb * bb + c * c) + 3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]);
    j2[g] = v;
    vmx[g] = (v > vmx[g]) | (v != v) ? v : vmx[g];
    vmn[g] = (v < vmn[g]) | (v != v) ? v : vmn[g];
  }
  for (int k = 0; k < sp->nmon && sp->stress_every == 1; k++) { /* else: psg_monitor_stresses */
    int row = mm[k].row;
    if (sp->mon[k].kind == PSG_MON_ELEMENT && row >= t->k0 * GDR_MS_ROWS &&
        row < t->k1 * GDR_MS_ROWS) {
      double *o = r->mon + (size_t)n * r->nmoncol + mm[k].col;
      for (int c = 0; c < 6; c++) {
        o[c] = row_value(ms, col, l0, row + c);
      }
      o[6] = gdr_mises(o);
    }
  }
  if (frame_of[n] >= 0) {
    double *fs = r->frame_s + (size_t)frame_of[n] * ms->nrow;
    for (int k = 0; k < rb; k++) {
      fs[ms->full[l0 + k]] = col[k]; /* the other rows stay zero */
    }
  }
}

/* a and b equal, or both NaN (an extreme that is NaN stays so: tile_step) */
static inline int same_value(double a, double b)
{
  return a == b || (a != a && b != b);
}

/* Steps of the extremes ext (n values; X: a block of tb columns of leading dimension n from step
 * t0) that changed in the block, old holding them before: their first occurrence. */
static void extreme_steps(const double *X, int n, long t0, int tb, int stride, const double *ext,
                          double *old, int *it)
{
  for (int k = 0; k < n; k++) {
    if (!same_value(ext[k], old[k])) {
      int b = 0;
      for (; b + 1 < tb && !same_value(X[(size_t)b * n + k], ext[k]); b++) {
      }
      it[k] = (int)((t0 + b) * stride);
      old[k] = ext[k];
    }
  }
}

/* Row tiles of the envelope, each PSG_TILE_ELEMS element blocks (their live rows), taken in turn
 * from *next until none is left. Tiles own disjoint rows of every output (envelopes, frames,
 * element monitors), so workers never write the same memory and the result does not depend on
 * which worker takes which tile. The envelopes of live rows are kept in w->emx .. (live-row
 * order) and expanded after. */
static int tile_rows(const psg_spec *sp, work *w, psg_result *r, const mon_map *mm,
                     const int *frame_of, atomic_int *next)
{
  int nlive = w->ms->nlive, M = w->M, ne = w->ms->nelems, rc = 0;
  long nt = w->nt;
  tile_buf b;
  GDR_CALL_GOTO(rc, done, tile_buf_alloc(w, &b));
  for (int k0; (k0 = atomic_fetch_add(next, 1) * PSG_TILE_ELEMS) < ne;) {
    tile t;
    tile_begin(w, r, k0, &b, &t);
    if (w->fat_of_live) {
      psg_fat_tile_begin(&b.ft, w->fat_of_live, &sp->fat, w->ms, t.l0, t.rb, t.g0, t.ng);
    }
    gdr_progress_add(w->progress, ne - k0 < PSG_TILE_ELEMS ? ne - k0 : PSG_TILE_ELEMS);
    /* the sampled steps n = s k (STRESS INTERVAL = k DT), s = 0 ... ns - 1, in blocks */
    const int k = sp->stress_every;
    const long ns = (nt - 1) / k + 1;
    for (long t0 = 0; t0 < ns; t0 += PSG_TILE_STEPS) {
      int tb = ns - t0 < PSG_TILE_STEPS ? (int)(ns - t0) : PSG_TILE_STEPS;
      if (t.rb > 0) {
        cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, t.rb, tb, M, 1.0, w->S + t.l0, nlive,
                    w->Q + (size_t)(t0 * k) * M, k * M, 0.0, b.C, t.rb);
      }
      for (int c = 0; c < tb; c++) {
        tile_step(sp, w, r, mm, frame_of, &t, &b, (t0 + c) * k, b.C + (size_t)c * t.rb,
                  b.J2 + (size_t)c * t.ng);
      }
      extreme_steps(b.C, t.rb, t0, tb, k, t.mx, b.omx, t.imx);
      extreme_steps(b.C, t.rb, t0, tb, k, t.mn, b.omn, t.imn);
      if (sp->envelope) {
        extreme_steps(b.J2, t.ng, t0, tb, k, t.vmx, b.ovmx, t.ivmx);
        extreme_steps(b.J2, t.ng, t0, tb, k, t.vmn, b.ovmn, t.ivmn);
      }
      if (w->fat_of_live) {
        GDR_CALL_GOTO(rc, done, psg_fat_tile_feed(&b.ft, &sp->fat.curve, b.C, t.rb, tb, r));
      }
    }
    if (w->fat_of_live) {
      GDR_CALL_GOTO(rc, done, psg_fat_tile_finish(&b.ft, &sp->fat.curve, r));
    }
  }
done:
  tile_buf_free(&b);
  return rc;
}

typedef struct tile_job {
  const psg_spec *sp;
  work *w;
  psg_result *r;
  const mon_map *mm;
  const int *frame_of;
  atomic_int *next;
} tile_job;

static int tile_worker(void *arg)
{
  tile_job *j = arg;
  GDR_CALL(tile_rows(j->sp, j->w, j->r, j->mm, j->frame_of, j->next));
  return 0;
}

/* The envelope over w->nthreads workers (the calling thread is one of them); a worker run after
 * the others (its thread could not be started) finds no tile left. */
static int tile_loop(const psg_spec *sp, work *w, psg_result *r, const mon_map *mm,
                     const int *frame_of)
{
  tile_job job[GDR_THREADS_MAX];
  atomic_int next;
  atomic_init(&next, 0);
  int nt = w->nthreads < 1 ? 1 : w->nthreads > GDR_THREADS_MAX ? GDR_THREADS_MAX : w->nthreads;
  for (int k = 0; k < nt; k++) {
    job[k] = (tile_job){sp, w, r, mm, frame_of, &next};
  }
  GDR_CALL(gdr_threads_run(nt, tile_worker, job, sizeof job[0]));
  return 0;
}

/* The envelopes' storage: extremes of every row and of the von Mises stress of every element
 * surface in r, those of the live rows in w (all started at -/+ HUGE_VAL). */
static int envelope_alloc(work *w, psg_result *r)
{
  int nrow = r->nrow, ng = nrow / 6, nlive = w->ms->nlive;
  r->env_max = malloc(sizeof(double) * (size_t)nrow);
  r->env_min = malloc(sizeof(double) * (size_t)nrow);
  r->env_imax = calloc((size_t)nrow, sizeof(int));
  r->env_imin = calloc((size_t)nrow, sizeof(int));
  r->mis_max = malloc(sizeof(double) * (size_t)ng);
  r->mis_min = malloc(sizeof(double) * (size_t)ng);
  r->mis_imax = calloc((size_t)ng, sizeof(int));
  r->mis_imin = calloc((size_t)ng, sizeof(int));
  w->emx = malloc(sizeof(double) * ((size_t)nlive + 1));
  w->emn = malloc(sizeof(double) * ((size_t)nlive + 1));
  w->eimx = calloc((size_t)nlive + 1, sizeof(int));
  w->eimn = calloc((size_t)nlive + 1, sizeof(int));
  GDR_CHECK(r->env_max && r->env_min && r->env_imax && r->env_imin && r->mis_max && r->mis_min &&
                r->mis_imax && r->mis_imin && w->emx && w->emn && w->eimx && w->eimn,
            GDR_ERR_NOMEM, "*PASSAGE: out of memory for envelopes");
  for (int k = 0; k < nlive; k++) {
    w->emx[k] = -HUGE_VAL;
    w->emn[k] = HUGE_VAL;
  }
  for (int g = 0; g < ng; g++) {
    r->mis_max[g] = -HUGE_VAL;
    r->mis_min[g] = HUGE_VAL;
  }
  return 0;
}

/* The frames, one every OUTPUT INTERVAL: *frame_of (nt: the frame of each step, -1 for none;
 * the caller frees it) and the frames' storage in r. */
static int frames_alloc(const psg_spec *sp, const work *w, psg_result *r, int **frame_of)
{
  int *fo = malloc(sizeof(int) * (size_t)w->nt);
  *frame_of = fo;
  GDR_CHECK(fo, GDR_ERR_NOMEM, "*PASSAGE: out of memory for envelopes");
  long every = sp->out_interval > 0 ? (long)floor(sp->out_interval / sp->dt + 0.5) : 0;
  if (sp->out_interval > 0 && every < 1) {
    every = 1;
  }
  r->nframes = 0;
  for (long n = 0; n < w->nt; n++) {
    fo[n] = (every > 0 && n % every == 0) ? r->nframes++ : -1;
  }
  r->frame_it = malloc(sizeof(int) * ((size_t)r->nframes + 1));
  r->frame_s = gdr_mem_calloc((size_t)r->nframes * r->nrow + 1, sizeof(double));
  r->frame_u = gdr_mem_calloc((size_t)r->nframes * w->nd + 1, sizeof(double));
  GDR_CHECK(r->frame_it && r->frame_s && r->frame_u, GDR_ERR_NOMEM,
            "*PASSAGE: out of memory for %d frames", r->nframes);
  for (long n = 0; n < w->nt; n++) {
    if (fo[n] >= 0) {
      r->frame_it[fo[n]] = (int)n;
    }
  }
  return 0;
}

/* The first (in time) non-finite extreme among n extremes ext with steps it: *n_first, *k_first
 * updated when one comes earlier. */
static void first_nonfinite(int n, const double *ext, const int *it, long *n_first, int *k_first)
{
  for (int k = 0; k < n; k++) {
    if (!isfinite(ext[k]) && it[k] < *n_first) {
      *n_first = it[k];
      *k_first = k;
    }
  }
}

/* The envelopes hold every step's stresses and squared von Mises stresses, a NaN included
 * (tile_step keeps it), so a non-finite stress at any step of any element is found here, the
 * earliest with its element, surface and step (before the von Mises square roots). */
static int check_envelope(const gdr_model *m, const psg_spec *sp, const work *w,
                          const psg_result *r)
{
  static const char *const comp[6] = {"sxx", "syy", "szz", "sxy", "syz", "sxz"};
  static const char *const surf[3] = {"top", "mid", "bottom"};
  const gdr_modalstress *ms = w->ms;
  long n = w->nt;
  int k[3] = {-1, -1, -1}; /* live row of a max, of a min; group of a von Mises max */
  first_nonfinite(ms->nlive, w->emx, w->eimx, &n, &k[0]);
  first_nonfinite(ms->nlive, w->emn, w->eimn, &n, &k[1]);
  first_nonfinite(sp->envelope ? ms->nrow / 6 : 0, r->mis_max, r->mis_imax, &n, &k[2]);
  if (n >= w->nt) {
    return 0;
  }
  int which = k[2] >= 0 && r->mis_imax[k[2]] == n ? 2 : (k[1] >= 0 && w->eimn[k[1]] == n ? 1 : 0);
  int row = which == 2 ? 6 * k[2] : ms->full[k[which]];
  double v = which == 2 ? r->mis_max[k[2]] : (which ? w->emn : w->emx)[k[which]];
  char at[96];
  step_text(n, w->nt, r->t[n], at, sizeof at);
  return gdr_error_push(GDR_ERR_NUMERIC, __func__, __FILE__, __LINE__,
                        "*PASSAGE: the %s%s at element %d (%s) is not finite (%g %s) at %s",
                        which == 2 ? "squared von Mises stress" : "stress ",
                        which == 2 ? "" : comp[row % 6], m->elems[ms->order[row / GDR_MS_ROWS]].id,
                        surf[(row % GDR_MS_ROWS) / 6], v, which == 2 ? "Pa^2" : "Pa", at);
}

/* The stress envelope of the passage with the frames' stresses and the element monitors. */
static int envelope(const gdr_model *m, const psg_spec *sp, work *w, psg_result *r, mon_map *mm)
{
  double tenv = gdr_timing_now();
  clock_t cenv = clock();
  int *frame_of = NULL, rc = 0;
  GDR_CALL_GOTO(rc, done, envelope_alloc(w, r));
  GDR_CALL_GOTO(rc, done, frames_alloc(sp, w, r, &frame_of));
  GDR_CALL_GOTO(rc, done, psg_monitors_alloc(m, sp, w, r, mm));
  GDR_CALL_GOTO(rc, done, psg_fatigue_rows(m, sp, w->ms, r, &w->fat_of_live));
  gdr_progress_begin(w->progress, "passage: stress envelope (elements)", w->ms->nelems);
  rc = tile_loop(sp, w, r, mm, frame_of);
  gdr_progress_end(w->progress);
  GDR_CALL_GOTO(rc, done, rc);
  GDR_CALL_GOTO(rc, done, check_envelope(m, sp, w, r));
  /* envelopes of every row: a row that is zero in every field is zero at every step (its
   * extreme first reached at step 0) */
  for (int k = 0; k < r->nrow; k++) {
    int l = w->ms->live[k];
    r->env_max[k] = l >= 0 ? w->emx[l] : 0.0;
    r->env_min[k] = l >= 0 ? w->emn[l] : 0.0;
    r->env_imax[k] = l >= 0 ? w->eimx[l] : 0;
    r->env_imin[k] = l >= 0 ? w->eimn[l] : 0;
  }
  for (int g = 0; g < r->nrow / 6; g++) {
    r->mis_max[g] = sqrt(fmax(r->mis_max[g], 0.0));
    r->mis_min[g] = sqrt(fmax(r->mis_min[g], 0.0));
  }
  r->t_envelope = gdr_timing_now() - tenv;
  r->cpu_envelope = (double)(clock() - cenv) / CLOCKS_PER_SEC;
done:
  free(frame_of);
  return rc;
}

/* ------------------------------------------------------------------ the passage */

int psg_setup(const gdr_model *m, int step, const psg_spec *sp, const gdr_modal_result *modes,
              const gdr_factor_opts *so, work *w, psg_result *r)
{
  int M = sp->nmodes;
  GDR_CHECK(M <= modes->nmodes, GDR_ERR_ARG, "*PASSAGE: MODES=%d but only %d modes available", M,
            modes->nmodes);
  for (int j = 0; j < M; j++) {
    GDR_CHECK(modes->mode[j].lambda > 0.0, GDR_ERR_ARG,
              "*PASSAGE: mode %d is a rigid-body mode (%.3g Hz): the bridge must be supported",
              j + 1, modes->mode[j].freq_hz);
  }
  w->M = M;
  w->nd = 6 * m->nnodes;
  double xmin = HUGE_VAL; /* the shell x of a straight lane's x = 0 */
  for (int i = 0; i < m->nnodes; i++) {
    xmin = fmin(xmin, m->nodes[i].x[0]);
  }
  GDR_CALL(passage_beam(modes, sp, &w->beam, r));
  r->nmodes = M;
  double tset = gdr_timing_now();
  GDR_CALL(make_lanes(m, sp, xmin, w));
  for (int l = 0; l < sp->nlanes && w->ll->nst == 0; l++) {
    memcpy(r->lane_ends[l], w->ll->pt + 3 * w->ll->foff[l], 3 * sizeof(double));
    memcpy(r->lane_ends[l] + 3, w->ll->pt + 3 * (w->ll->foff[l + 1] - 1), 3 * sizeof(double));
  }
  contact_lanes(sp, w->clane);
  if (sp->coupling == PSG_COUPLE_SHELL) {
    GDR_CALL(shell_wheels(m, w->ll, sp->track, sp->nlanes, &w->sb));
    GDR_CALL(wheel_loads(&w->sb, w->ll));
  }
  GDR_CALL(modal_loads(modes, w));
  GDR_CALL(correction_solve(m, step, sp, modes, so, w, r));
  if (sp->coupling == PSG_COUPLE_SHELL) {
    GDR_CALL(shell_vbi_setup(m, sp, modes, w));
  }
  GDR_CALL(stress_fields(m, sp, modes, w, r));
  r->t_setup = gdr_timing_now() - tset;
  return 0;
}

int psg_crossing(const gdr_model *m, const psg_spec *sp, const gdr_modal_result *modes, work *w,
                 psg_result *r)
{
  int M = w->M;
  contact_lanes(sp, w->clane);
  w->Lvbi = 0.0; /* the longest lane the traffic drives on */
  for (int i = 0; i < sp->ntraffic; i++) {
    w->Lvbi = fmax(w->Lvbi, sp->lane[sp->lane_of[i]].length);
  }
  gdr_vbi_result vr;
  gdr_progress_begin(w->progress, "passage: vehicle-bridge interaction", 0);
  int rc = passage_vbi(sp, modes, w, &vr, &r->t_vbi);
  gdr_progress_end(w->progress);
  GDR_CALL(rc);
  GDR_CALL(check_vbi(sp, &w->cap));
  GDR_CALL(passage_range(w));
  r->nt = (int)w->nt;
  GDR_CALL(modal_histories(sp, modes, w, r));
  GDR_CALL(check_modal(M, w->nt, w->Q, w->Qs, r->t));
  mon_map mm[PSG_MAXMON];
  if (sp->envelope || psg_fat_set(sp)) { /* ENVELOPE=NO: the counted rows of *FATIGUE's set */
    GDR_CALL(envelope(m, sp, w, r, mm));
    if (sp->stress_every > 1 || !sp->envelope) { /* the monitors at every step */
      GDR_CALL(psg_monitor_stresses(sp, w, r, mm));
    }
  } else {
    double tenv = gdr_timing_now();
    GDR_CALL(psg_monitors_alloc(m, sp, w, r, mm));
    GDR_CALL(psg_monitor_stresses(sp, w, r, mm));
    r->t_envelope = gdr_timing_now() - tenv;
  }
  GDR_CALL(psg_histories(m, sp, modes, &vr, w, r, mm));
  r->min_force = vr.min_force;
  r->contact_lost = vr.contact_lost;
  int mon_col[PSG_MAXMON];
  for (int k = 0; k < sp->nmon; k++) {
    mon_col[k] = mm[k].col;
  }
  GDR_CALL(psg_fatigue_monitors(sp, mon_col, r));
  return 0;
}

void psg_crossing_free(work *w, psg_result *r)
{
  void **wa[] = {(void **)&w->P,    (void **)&w->Q,    (void **)&w->Ps,   (void **)&w->Qs,
                 (void **)&w->ce_n, (void **)&w->ce_f, (void **)&w->ce_c, (void **)&w->ce_cs,
                 (void **)&w->emx,  (void **)&w->emn,  (void **)&w->eimx, (void **)&w->eimn,
                 (void **)&w->fat_of_live};
  for (size_t i = 0; i < sizeof wa / sizeof wa[0]; i++) {
    free(*wa[i]);
    *wa[i] = NULL;
  }
  capture_free(&w->cap);
  memset(&w->cap, 0, sizeof w->cap);
  /* the set-up's part of r stays: the rows, the beam, the lanes' ends and the set-up times */
  psg_result keep = *r;
  r->ms = NULL;
  psg_result_free(r);
  r->ms = keep.ms;
  r->nrow = keep.nrow;
  r->nmodes = keep.nmodes;
  r->has_beam = keep.has_beam;
  r->f_beam = keep.f_beam;
  r->beam_L = keep.beam_L;
  r->beam_EI = keep.beam_EI;
  r->beam_mu = keep.beam_mu;
  memcpy(r->lane_ends, keep.lane_ends, sizeof r->lane_ends);
  r->t_setup = keep.t_setup;
  r->nfield = keep.nfield;
  r->corr_fill = keep.corr_fill;
  r->t_operators = keep.t_operators;
  r->t_corr_solve = keep.t_corr_solve;
  r->t_corr_stress = keep.t_corr_stress;
  r->corr_factor_reused = keep.corr_factor_reused;
}

/* The extremes of the envelope (max and min of every tensor component, the von Mises max) with
 * their element, surface and step, outside the EXTREMES EXCLUDE set, and the dynamic
 * amplification factors. */
void psg_summarise(const gdr_model *m, const psg_spec *sp, psg_result *r)
{
  r->daf_w = r->w_mid_static != 0 ? r->w_mid_max / r->w_mid_static : 0.0;
  r->daf_beam = r->beam_w_static > 0 ? r->beam_w_max / r->beam_w_static : 0.0;
  if (!sp->envelope) { /* no extremes without the envelope */
    r->daf_s = 0.0;
    return;
  }
  int n = 0;
  for (int c = 0; c < 6; c++) {
    for (int kind = 0; kind < 2; kind++) {
      psg_extreme e = {c, kind, kind ? HUGE_VAL : -HUGE_VAL, 0, 0, 0, {0, 0, 0}};
      for (int row = c; row < r->nrow; row += 6) {
        if (psg_excluded(m, sp, r->ms->order[row / GDR_MS_ROWS])) {
          continue;
        }
        double v = kind ? r->env_min[row] : r->env_max[row];
        if (kind ? v < e.v : v > e.v) {
          e.v = v;
          e.elem = r->ms->order[row / GDR_MS_ROWS];
          e.surf = (row % GDR_MS_ROWS) / 6;
          e.it = kind ? r->env_imin[row] : r->env_imax[row];
        }
      }
      r->ex[n++] = e;
    }
  }
  psg_extreme e = {6, 0, -HUGE_VAL, 0, 0, 0, {0, 0, 0}};
  for (int gi = 0; gi < r->nrow / 6; gi++) {
    if (r->mis_max[gi] > e.v && !psg_excluded(m, sp, r->ms->order[gi / 3])) {
      e.v = r->mis_max[gi];
      e.elem = r->ms->order[gi / 3];
      e.surf = gi % 3;
      e.it = r->mis_imax[gi];
    }
  }
  r->ex[n++] = e;
  for (int i = 0; i < n; i++) {
    psg_elem_centroid(m, r->ex[i].elem, r->ex[i].c);
  }
  r->daf_s = r->sx_peak_static > 0 ? r->ex[0].v / r->sx_peak_static : 0.0;
}

/* ------------------------------------------------------------------ the step */

/* The modes the passage superposes (*modes): those of frequency step sp->freq_step
 * (gdr_passage_frequency_step) when the run kept them, else solved here (*own, which the caller
 * destroys) with that step's settings, or MODES modes with consistent mass when the passage
 * names no frequency step. */
static int passage_modes(const gdr_model *model, int step, const psg_spec *sp,
                         const gdr_modal_result *const *modal_by_step, const gdr_solve_opts *solver,
                         FILE *log, gdr_modal_result **own, const gdr_modal_result **modes)
{
  if (sp->freq_step >= 0 && modal_by_step && modal_by_step[sp->freq_step]) {
    *modes = modal_by_step[sp->freq_step];
    return 0;
  }
  gdr_step fs = model->steps[sp->freq_step >= 0 ? sp->freq_step : step];
  fs.kind = GDR_STEP_FREQUENCY;
  if (sp->freq_step < 0) {
    fs.nmodes = sp->nmodes;
    fs.fmin_hz = fs.fmax_hz = 0.0;
    fs.lumped_mass = 0;
  }
  if (log) {
    fprintf(log, "  *PASSAGE: solving %d modes\n", fs.nmodes);
  }
  GDR_CALL(gdr_modal_solve(model, &fs, solver, own));
  *modes = *own;
  return 0;
}

int gdr_passage_step_run(const gdr_deck *deck, const gdr_model *model, int step,
                         const gdr_modal_result *const *modal_by_step, const gdr_solve_opts *solver,
                         FILE *log, gdr_passage_step **out)
{
  if (out) {
    *out = NULL;
  }
  GDR_CHECK(deck && model && step >= 0 && step < model->nsteps && solver && out, GDR_ERR_ARG,
            "gdr_passage_step_run: bad arguments");
  gdr_passage_step *s = calloc(1, sizeof *s);
  GDR_CHECK(s, GDR_ERR_NOMEM, "*PASSAGE: out of memory");
  s->model = model;
  int rc = 0;
  gdr_modal_result *own = NULL;
  const gdr_modal_result *modes = NULL;
  work w;
  memset(&w, 0, sizeof w);
  w.nthreads = solver->workers > 0 ? solver->workers : 1;
  s->nthreads = w.nthreads;
  w.progress = solver->progress;
  w.study = solver;
  w.step = step;
  s->sp = malloc(sizeof *s->sp);
  GDR_CHECK_GOTO(rc, done, s->sp, GDR_ERR_NOMEM, "*PASSAGE: out of memory");
  GDR_CALL_GOTO(rc, done, psg_parse(deck, model, step, s->sp));
  rc = passage_modes(model, step, s->sp, modal_by_step, solver, log, &own, &modes);
  rc = rc < 0 ? rc : psg_setup(model, step, s->sp, modes, &solver->factor, &w, &s->r);
  if (rc == 0 && psg_ncase(s->sp) > 0) {
    rc = psg_sweep_run(model, s->sp, modes, &w, &s->r, &s->sw);
  } else if (rc == 0) {
    rc = psg_crossing(model, s->sp, modes, &w, &s->r);
    if (rc == 0) {
      psg_summarise(model, s->sp, &s->r);
      rc = psg_result_check(model, &s->r);
    }
  }
  if (rc < 0) { /* what failed while computing is named at the step's *PASSAGE card */
    const gdr_deck_card *c = &deck->cards[s->sp->card];
    gdr_error_push(rc, __func__, __FILE__, __LINE__, "%s:%d: *PASSAGE (step %s)",
                   deck->files[c->file], c->line, model->steps[step].name);
  }
done:
  psg_work_free(&w);
  gdr_modal_result_destroy(&own);
  if (rc < 0) {
    gdr_passage_step_destroy(&s);
  }
  *out = s;
  return rc;
}

void gdr_passage_step_destroy(gdr_passage_step **s)
{
  if (!s || !*s) {
    return;
  }
  psg_result_free(&(*s)->r);
  psg_sweep_result_free(&(*s)->sw);
  psg_spec_free((*s)->sp);
  free((*s)->sp);
  free(*s);
  *s = NULL;
}

int gdr_passage_run_step(const gdr_deck *deck, const gdr_model *model, int step,
                         const char *stepdir, const gdr_modal_result *const *modal_by_step,
                         const gdr_solve_opts *solver, FILE *log)
{
  GDR_CHECK(deck && model && step >= 0 && step < model->nsteps && stepdir && solver, GDR_ERR_ARG,
            "gdr_passage_run_step: bad arguments");
  gdr_passage_step *s = NULL;
  GDR_CALL(gdr_passage_step_run(deck, model, step, modal_by_step, solver, log, &s));
  int rc = 0;
  double t0 = gdr_timing_now();
  GDR_CALL_GOTO(rc, done, gdr_passage_step_write(s, stepdir));
  gdr_passage_step_report(s, gdr_timing_now() - t0, log);
  if (log) {
    fprintf(log, "  results in %s/\n", stepdir);
  }
done:
  gdr_passage_step_destroy(&s);
  return rc;
}

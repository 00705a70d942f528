/* vbi.c — coupled vehicle–bridge interaction on the modal beam (Eqs. 3–8 of the source paper,
 * "Dynamic Response Analysis of Box Girder Bridges Under High-Speed Vehicle Passages") with
 * Newmark's average-acceleration rule (beta = 1/4, gamma = 1/2); contact forces are condensed
 * per step (Schur complement of the diagonal modal block and the constant vehicle blocks).
 *
 * A run sets up its bodies, contacts and one workspace block (work_init and the set-up steps
 * below), starts every vehicle in static equilibrium, then takes either the general time loop
 * (any number of contacts) or the one-contact kernel (one vehicle on one tyre or one force, no
 * TMD), which performs the general loop's operations for that case without its bookkeeping. Both
 * share the Newmark update and the response bookkeeping (midspan, quasi-static, stations). */
#include "girder/vbi.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "girder/dense.h"
#include "girder/error.h"

#define NM_BETA 0.25
#define NM_GAMMA 0.5
#define CONTACT_ITER_MAX 8 /* active-set passes per step before accepting the last one */
#define SHAPE_RESYNC 64    /* steps of rotated mode shapes between exact evaluations */
#define MAXBODY (GDR_VBI_MAXCONTACT + 8)
#define MX GDR_BEAM_MAXMODES

typedef struct body {
  int off;         /* first DOF in the stacked vector */
  int n;           /* DOFs */
  const double *M, *C, *K;
  int ainv_off;    /* offset of its n x n inverse effective stiffness in ainv */
} body;

typedef struct contact {
  int body;       /* body index */
  int dof;        /* stacked DOF, -1 = pure force */
  int traffic;    /* traffic index, -1 for a TMD */
  int axle;       /* axle index in its vehicle / TMD index */
  double offset;  /* distance behind the front axle [m] */
  double kt, ct;  /* [N/m], [N s/m] */
  double ks;      /* kt + a1 ct [N/m] */
  double W;       /* static force [N] */
  int uni;        /* unilateral (tyre) */
  int rotate;     /* constant speed: mode shapes advance by a fixed rotation per step */
  double xfix;    /* TMD position [m] */
  int right;      /* the wheel runs on the road's right track (a vehicle that rolls) */
} contact;

/* ---------------------------------------------------------------- Newmark's rule */

/* Coefficients of Newmark's rule in displacement form for a step dt: the new acceleration is
 * a0 (x_new - x) - a2 x' - a3 x'', the effective damping force uses a1 x + a4 x' + a5 x''. */
typedef struct newmark {
  double a0, a1, a2, a3, a4, a5; /* [1/s^2], [1/s], [1/s], [-], [-], [s] */
  double dtg0, dtg1;             /* dt (1 - gamma), dt gamma [s] */
} newmark;

static newmark newmark_init(double dt)
{
  newmark nm;
  nm.a0 = 1.0 / (NM_BETA * dt * dt);
  nm.a1 = NM_GAMMA / (NM_BETA * dt);
  nm.a2 = 1.0 / (NM_BETA * dt);
  nm.a3 = 1.0 / (2.0 * NM_BETA) - 1.0;
  nm.a4 = NM_GAMMA / NM_BETA - 1.0;
  nm.a5 = dt * (NM_GAMMA / (2.0 * NM_BETA) - 1.0);
  nm.dtg0 = dt * (1.0 - NM_GAMMA);
  nm.dtg1 = dt * NM_GAMMA;
  return nm;
}

/* inertia predictor a0 x + a2 x' + a3 x'' */
static inline double newmark_inertia(const newmark *nm, double x, double xd, double xdd)
{
  return nm->a0 * x + nm->a2 * xd + nm->a3 * xdd;
}

/* damping predictor a1 x + a4 x' + a5 x'' */
static inline double newmark_damping(const newmark *nm, double x, double xd, double xdd)
{
  return nm->a1 * x + nm->a4 * xd + nm->a5 * xdd;
}

/* Advance n DOFs to the new displacements xn: acceleration from the displacement increment,
 * velocity by the trapezoidal rule of the two accelerations. */
static inline void newmark_advance(const newmark *nm, int n, const double *xn, double *x,
                                   double *xd, double *xdd)
{
  const double a0 = nm->a0, a2 = nm->a2, a3 = nm->a3, dtg0 = nm->dtg0, dtg1 = nm->dtg1;
  for (int j = 0; j < n; j++) {
    double xnew = xn[j];
    double xddn = a0 * (xnew - x[j]) - a2 * xd[j] - a3 * xdd[j];
    xd[j] += dtg0 * xdd[j] + dtg1 * xddn;
    xdd[j] = xddn;
    x[j] = xnew;
  }
}

/* ---------------------------------------------------------------- traffic and the case */

/* front-axle position, speed and acceleration of traffic line tr at time t */
static void traffic_kinematics(const gdr_vbi_traffic *tr, double t, double *x, double *v,
                               double *a)
{
  double tau = t - tr->entry_time;
  if (tau <= 0.0 || tr->accel == 0.0) {
    *x = tr->speed * tau;
    *v = tr->speed;
    *a = 0.0;
    return;
  }
  double a0 = tr->accel;
  if (a0 < 0.0 && tau > -tr->speed / a0) {
    tau = -tr->speed / a0; /* stopped */
    *x = tr->speed * tau + 0.5 * a0 * tau * tau;
    *v = 0.0;
    *a = 0.0;
    return;
  }
  *x = tr->speed * tau + 0.5 * a0 * tau * tau;
  *v = tr->speed + a0 * tau;
  *a = a0;
}

double gdr_vbi_travel_time(const gdr_vbi_traffic *tr, double s)
{
  if (tr->accel == 0.0) {
    return s / tr->speed;
  }
  double disc = tr->speed * tr->speed + 2.0 * tr->accel * s;
  if (disc < 0.0) {
    return -1.0;
  }
  return (-tr->speed + sqrt(disc)) / tr->accel;
}

/* steps of the interval [t_start, t_end] at dt, as the run takes them (a double: an absurd dt
 * gives more than a long holds) */
static double steps_of(double t_start, double t_end, double dt)
{
  return ceil((t_end - t_start) / dt - 1e-9);
}

int gdr_vbi_case_span(const gdr_vbi_case *c, double *t_start, double *t_end, double *nsteps)
{
  GDR_CHECK(c && c->beam && c->ntraffic >= 0 && (c->ntraffic == 0 || c->traffic) &&
                c->ntmd >= 0 && (c->ntmd == 0 || c->tmd),
            GDR_ERR_ARG, "VBI: incomplete case");
  GDR_CHECK(c->dt > 0.0 && isfinite(c->dt), GDR_ERR_ARG,
            "VBI: time step must be positive, got %g s", c->dt);
  GDR_CHECK(c->free_time >= 0.0 && c->approach >= 0.0, GDR_ERR_ARG,
            "VBI: free time and approach must not be negative");
  GDR_CHECK(c->ntraffic >= 1, GDR_ERR_ARG, "VBI: no vehicle");
  int nc = c->ntmd;
  double ts = INFINITY, te = -INFINITY;
  for (int i = 0; i < c->ntraffic; i++) {
    const gdr_vbi_traffic *tr = &c->traffic[i];
    GDR_CHECK(tr->vehicle, GDR_ERR_ARG, "VBI: traffic line %d has no vehicle", i + 1);
    GDR_CHECK(tr->speed > 0.0 && isfinite(tr->speed), GDR_ERR_ARG,
              "VBI: vehicle %s: speed must be positive, got %g m/s", tr->vehicle->name,
              tr->speed);
    nc += tr->vehicle->naxles;
    double tau = gdr_vbi_travel_time(tr, c->beam->length + tr->vehicle->length);
    GDR_CHECK(!(tau < 0.0), GDR_ERR_ARG,
              "VBI: vehicle %s stops (deceleration %g m/s2) before leaving the span",
              tr->vehicle->name, tr->accel);
    ts = fmin(ts, tr->entry_time - c->approach / tr->speed);
    te = fmax(te, tr->entry_time + tau);
  }
  GDR_CHECK(nc <= GDR_VBI_MAXCONTACT, GDR_ERR_ARG, "VBI: %d contacts (axles + TMDs), at most %d",
            nc, GDR_VBI_MAXCONTACT);
  *t_start = ts;
  *t_end = te + c->free_time;
  *nsteps = steps_of(*t_start, *t_end, c->dt);
  return 0;
}

/* Check a case and give its simulated interval. */
static int validate(const gdr_vbi_case *c, double *t_start, double *t_end)
{
  double n;
  GDR_CALL(gdr_vbi_case_span(c, t_start, t_end, &n));
  /* written so that a NaN count fails too */
  GDR_CHECK(n <= (double)GDR_VBI_MAX_STEPS, GDR_ERR_ARG,
            "VBI: %.3g time steps requested, more than the limit of %ld; time step too small", n,
            (long)GDR_VBI_MAX_STEPS);
  return 0;
}

/* validate, leaving the calling thread's error chain as it was */
static int validate_silently(const gdr_vbi_case *c, double *t_start, double *t_end)
{
  gdr_error_chain saved;
  gdr_error_save(&saved);
  int rc = validate(c, t_start, t_end);
  gdr_error_clear();
  gdr_error_restore(&saved);
  return rc;
}

int gdr_vbi_time_span(const gdr_vbi_case *c, double *t_start, double *t_end)
{
  return validate_silently(c, t_start, t_end);
}

void gdr_vbi_road_extent(const gdr_vbi_case *c, double *x0, double *length)
{
  double maxlen = 0.0, xmax = c->beam->length;
  double ts = 0.0, te = 0.0;
  if (validate_silently(c, &ts, &te) < 0) {
    te = 0.0;
  }
  for (int i = 0; i < c->ntraffic; i++) {
    const gdr_vbi_traffic *tr = &c->traffic[i];
    if (!tr->vehicle) {
      continue;
    }
    maxlen = fmax(maxlen, tr->vehicle->length);
    double x, v, a;
    traffic_kinematics(tr, te, &x, &v, &a);
    xmax = fmax(xmax, x);
  }
  *x0 = -(c->approach + maxlen + 2.0);
  *length = xmax - *x0 + 2.0;
}

/* ---------------------------------------------------------------- shared step pieces */

static void record_event(gdr_vbi_result *r, double t, const contact *ct, int lost)
{
  if (lost) {
    r->contact_lost++;
  }
  if (r->nevents < GDR_VBI_MAXEVENTS) {
    gdr_vbi_event *e = &r->event[r->nevents++];
    e->t = t;
    e->traffic = ct->traffic;
    e->axle = ct->axle;
    e->lost = lost;
  }
}

static double dot(int n, const double *a, const double *b)
{
  double s = 0.0;
  for (int j = 0; j < n; j++) {
    s += a[j] * b[j];
  }
  return s;
}

static inline void keep_max(double v, double t, double *m, double *tm)
{
  if (fabs(v) > *m) {
    *m = fabs(v);
    *tm = t;
  }
}

static inline void keep_max_abs(double v, double *m)
{
  if (fabs(v) > *m) {
    *m = fabs(v);
  }
}

/* Sine shapes ph and their cosines cs at x for the next step of a moving contact: exact every
 * SHAPE_RESYNC steps and on entering the span (*age < 0), otherwise rotated by the constant
 * per-step angles (rc, rs) of a contact at constant speed. */
static void advance_shapes(int N, double kx, double x, int rotate, int *age, const double *rc,
                           const double *rs, double *ph, double *cs)
{
  if (!rotate || *age < 0 || *age >= SHAPE_RESYNC) {
    gdr_beam_sin_cos(N, kx, x, ph, cs);
    *age = 0;
    return;
  }
  for (int j = 0; j < N; j++) {
    double s0 = ph[j], c0 = cs[j];
    ph[j] = s0 * rc[j] + c0 * rs[j];
    cs[j] = c0 * rc[j] - s0 * rs[j];
  }
  (*age)++;
}

/* Modal quantities of a moving contact on the span: slopes dph = ck cs (ck == NULL: dph given),
 * dv = Dinv ph, ps = ks ph + cv dph; returns psi.u in *su and ph.hq in *sh. */
static void contact_modal(int N, double ks, double cv, const double *ck, const double *cs,
                          const double *Dinv, const double *u, const double *hq,
                          const double *ph, double *dph, double *dv, double *ps, double *su,
                          double *sh)
{
  double a = 0.0, b = 0.0;
  for (int j = 0; j < N; j++) {
    dph[j] = ck ? ck[j] * cs[j] : dph[j];
    dv[j] = Dinv[j] * ph[j];
    ps[j] = ks * ph[j] + cv * dph[j];
    a += ps[j] * u[j];
    b += ph[j] * hq[j];
  }
  *su = a;
  *sh = b;
}

/* Midspan and quasi-static responses of one step. */
typedef struct response {
  double wm, mm, am;    /* midspan deflection [m], moment [N m], acceleration [m/s^2] */
  double wms, mms, ams; /* their quasi-static counterparts */
} response;

/* midspan deflection, moment and acceleration of the modal state */
static void midspan(int N, const double *pm, const double *pmk, const double *q,
                    const double *qdd, double *wm, double *mm, double *am)
{
  double w = 0.0, m = 0.0, a = 0.0;
  for (int j = 0; j < N; j++) {
    w += pm[j] * q[j];
    m += pmk[j] * q[j];
    a += pm[j] * qdd[j];
  }
  *wm = w;
  *mm = m;
  *am = a;
}

/* add the quasi-static modal load of weight W at shapes ph, slopes dph moving at v2 = v^2 with
 * acceleration a to qst, qsta (scaled by the inverse modal stiffness in static_finish); the
 * curvatures are ddph, or -kappa ph for sine modes (ddph NULL) */
static void static_add(int N, double W, double v2, double a, const double *kappa,
                       const double *ph, const double *dph, const double *ddph, double *qst,
                       double *qsta)
{
  for (int j = 0; j < N; j++) {
    qst[j] += W * ph[j];
    qsta[j] += ddph ? W * (ddph[j] * v2 + dph[j] * a) : W * (-kappa[j] * ph[j] * v2 + dph[j] * a);
  }
}

/* scale the quasi-static loads to modal responses; their midspan deflection, moment and
 * acceleration into x */
static void static_finish(int N, const double *kbinv, const double *pm, const double *pmk,
                          double *qst, double *qsta, response *x)
{
  double w = 0.0, m = 0.0, a = 0.0;
  for (int j = 0; j < N; j++) {
    qst[j] *= kbinv[j];
    qsta[j] *= kbinv[j];
    w += pm[j] * qst[j];
    m += pmk[j] * qst[j];
    a += pm[j] * qsta[j];
  }
  x->wms = w;
  x->mms = m;
  x->ams = a;
}

/* Span envelopes at the ns stations (shapes st, shapes times curvature stk, ns x N) of the
 * modal state; of the quasi-static response qst too unless it is NULL. */
static void station_envelopes(const gdr_beam *bm, int N, int ns, const double *st,
                              const double *stk, const double *q, const double *qdd,
                              const double *qst, gdr_vbi_result *r)
{
  for (int i = 0; i < ns; i++) {
    const double *sh = st + (size_t)i * N, *shk = stk + (size_t)i * N;
    double xs = bm->length * (i + 1) / (ns + 1);
    double ws = 0.0, ms = 0.0, as = 0.0, wss = 0.0, mss = 0.0;
    for (int j = 0; j < N; j++) {
      ws += sh[j] * q[j];
      ms += shk[j] * q[j];
      as += sh[j] * qdd[j];
    }
    if (qst) {
      for (int j = 0; j < N; j++) {
        wss += sh[j] * qst[j];
        mss += shk[j] * qst[j];
      }
    }
    ms *= bm->EI;
    mss *= bm->EI;
    keep_max(ws, xs, &r->env_w, &r->x_env_w);
    keep_max(ms, xs, &r->env_m, &r->x_env_m);
    keep_max(as, xs, &r->env_a, &r->x_env_a);
    keep_max_abs(wss, &r->env_w_static);
    keep_max_abs(mss, &r->env_m_static);
  }
}

/* the maxima of step n at time t, then the observer */
static void record_step(const gdr_vbi_case *c, gdr_vbi_state *s, long n, double t,
                        const response *x, gdr_vbi_result *r)
{
  keep_max(x->wm, t, &r->max_w, &r->t_max_w);
  keep_max(x->mm, t, &r->max_m, &r->t_max_m);
  keep_max(x->am, t, &r->max_a, &r->t_max_a);
  keep_max_abs(x->wms, &r->static_w);
  keep_max_abs(x->mms, &r->static_m);
  keep_max_abs(x->ams, &r->static_a);
  if (c->observe) {
    s->step = n;
    s->t = t;
    s->w_mid = x->wm;
    s->m_mid = x->mm;
    s->a_mid = x->am;
    s->w_mid_static = x->wms;
    s->m_mid_static = x->mms;
    c->observe(c->ctx, s);
  }
}

/* ---------------------------------------------------------------- the run's workspace */

/* Everything a run keeps: its case, bodies and contacts, constants and one workspace block. */
typedef struct vbi_work {
  const gdr_vbi_case *c;
  const gdr_beam *bm;
  const gdr_road *road;       /* the case's road or smooth */
  gdr_road smooth;
  newmark nm;
  int N, ns;                  /* modes, envelope stations */
  int nbody, nc, ny, nai;     /* bodies, contacts, stacked DOFs, entries of ainv */
  int cont;                   /* the beam is continuous: shapes from gdr_beam_shapes2 */
  double L, kx, mj;           /* span [m], pi / L [1/m], modal mass [kg] */
  double t_start, t_end;      /* simulated interval [s] */
  long nsteps;
  body bodies[MAXBODY];
  contact cts[GDR_VBI_MAXCONTACT];
  double tmdM[GDR_VBI_MAXCONTACT], tmd0[GDR_VBI_MAXCONTACT]; /* TMD mass, zero blocks */
  double *blk;                /* the one allocation; every array below points into it */
  double *q, *qd, *qdd, *hq, *u;   /* modal state and predictors (N) */
  double *Dinv, *cb, *pm, *pmk;    /* 1 / effective stiffness, damping, midspan shapes (N) */
  double *qst, *qsta, *kbinv, *ck; /* quasi-static response, 1 / stiffness, j pi / L (N) */
  double *y, *yd, *ydd, *hy, *y0, *ytmp; /* stacked vehicle and TMD DOFs (ny) */
  double *ainv;                          /* inverse effective stiffness per body (nai) */
  double *phi, *dphi, *dv, *psi, *csn, *rotc, *rots; /* per contact (nc x N) */
  double *ddphi;                         /* curvatures per contact, continuous beam (nc x N) */
  double *xc, *vc, *ac, *rr, *rdot;      /* contact kinematics and road (nc) */
  double *F, *Ft, *rhs, *psiu, *phihq;   /* forces, their part beyond W, solve (nc) */
  double *H, *S, *G, *KG;                /* couplings and the contact system (nc x nc) */
  double *R;                             /* residual flexibility between contacts (nc x nc) */
  double *Slu;                           /* the LU factors of the contact system (nc x nc) */
  int lu_na, lu_ok;                      /* their size; 1: they hold the system of lu_act with
                                            H zero (constant while no axle is on the span) */
  int lu_act[GDR_VBI_MAXCONTACT];        /* the active set they were made for */
  double *st, *stk;                      /* station shapes, times curvature (ns x N) */
  int onspan[GDR_VBI_MAXCONTACT], incontact[GDR_VBI_MAXCONTACT], act[GDR_VBI_MAXCONTACT];
  int fixed[GDR_VBI_MAXCONTACT], age[GDR_VBI_MAXCONTACT], piv[GDR_VBI_MAXCONTACT];
  double tx[GDR_VBI_MAXCONTACT], tv[GDR_VBI_MAXCONTACT], ta[GDR_VBI_MAXCONTACT]; /* traffic */
  int rest;                   /* the beam has stayed exactly at rest so far */
  int h_zero;                 /* H holds zeros */
  gdr_vbi_state s;            /* what the observer sees */
} vbi_work;

/* bodies and contacts: every vehicle's axles in traffic order, then the TMDs */
static int setup_contacts(vbi_work *w)
{
  const gdr_vbi_case *c = w->c;
  w->nbody = c->ntraffic + c->ntmd;
  GDR_CHECK(w->nbody <= MAXBODY, GDR_ERR_ARG, "VBI: too many vehicles");
  int ny = 0, nai = 0, nc = 0;
  for (int i = 0; i < c->ntraffic; i++) {
    const gdr_vehicle *veh = c->traffic[i].vehicle;
    w->bodies[i] = (body){ny, veh->ndof, veh->M, veh->C, veh->K, nai};
    for (int a = 0; a < veh->naxles; a++) {
      contact *p = &w->cts[nc++];
      p->body = i;
      p->dof = veh->axle_dof[a] >= 0 ? ny + veh->axle_dof[a] : -1;
      p->traffic = i;
      p->axle = a;
      p->offset = veh->axle_offset[a];
      p->kt = veh->kt[a];
      p->ct = veh->ct[a];
      p->W = veh->static_load[a];
      p->uni = p->dof >= 0;
      p->rotate = c->traffic[i].accel == 0.0 && !c->shape && !w->cont;
      p->xfix = 0.0;
      p->right = veh->lateral[a] < 0.0;
    }
    ny += veh->ndof;
    nai += veh->ndof * veh->ndof;
  }
  for (int k = 0; k < c->ntmd; k++) {
    const gdr_tmd *td = &c->tmd[k];
    w->tmdM[k] = td->mass;
    w->tmd0[k] = 0.0;
    w->bodies[c->ntraffic + k] = (body){ny, 1, &w->tmdM[k], &w->tmd0[k], &w->tmd0[k], nai};
    contact *p = &w->cts[nc++];
    p->body = c->ntraffic + k;
    p->dof = ny;
    p->traffic = -1;
    p->axle = k;
    p->offset = 0.0;
    p->kt = td->k;
    p->ct = td->c;
    p->W = 0.0;
    p->uni = 0;
    p->rotate = 0;
    p->xfix = td->position;
    ny += 1;
    nai += 1;
  }
  for (int p = 0; p < nc; p++) {
    w->cts[p].ks = w->cts[p].kt + w->nm.a1 * w->cts[p].ct;
  }
  w->ny = ny;
  w->nai = nai;
  w->nc = nc;
  return 0;
}

/* the one workspace block, zeroed, and the arrays in it */
static int alloc_workspace(vbi_work *w)
{
  const size_t N = (size_t)w->N, ny = (size_t)w->ny, nc = (size_t)w->nc, ns = (size_t)w->ns;
  size_t nd = 13 * N + 6 * ny + (size_t)w->nai + 8 * nc * N + 10 * nc + 6 * nc * nc + 2 * ns * N;
  w->blk = calloc(nd, sizeof(double));
  GDR_CHECK(w->blk, GDR_ERR_NOMEM, "VBI: no memory for the workspace");
  double *b = w->blk;
#define TAKE(n) (b += (n), b - (n))
  w->q = TAKE(N), w->qd = TAKE(N), w->qdd = TAKE(N), w->hq = TAKE(N), w->u = TAKE(N);
  w->Dinv = TAKE(N), w->cb = TAKE(N), w->pm = TAKE(N), w->pmk = TAKE(N);
  w->qst = TAKE(N), w->qsta = TAKE(N), w->kbinv = TAKE(N), w->ck = TAKE(N);
  w->y = TAKE(ny), w->yd = TAKE(ny), w->ydd = TAKE(ny), w->hy = TAKE(ny), w->y0 = TAKE(ny);
  w->ytmp = TAKE(ny);
  w->ainv = TAKE((size_t)w->nai);
  w->phi = TAKE(nc * N), w->dphi = TAKE(nc * N), w->dv = TAKE(nc * N);
  w->psi = TAKE(nc * N), w->csn = TAKE(nc * N), w->rotc = TAKE(nc * N), w->rots = TAKE(nc * N);
  w->ddphi = TAKE(nc * N);
  w->xc = TAKE(nc), w->vc = TAKE(nc), w->ac = TAKE(nc), w->rr = TAKE(nc), w->rdot = TAKE(nc);
  w->F = TAKE(nc), w->Ft = TAKE(nc), w->rhs = TAKE(nc), w->psiu = TAKE(nc);
  w->phihq = TAKE(nc);
  w->H = TAKE(nc * nc), w->S = TAKE(nc * nc), w->G = TAKE(nc * nc), w->KG = TAKE(nc * nc);
  w->R = TAKE(nc * nc), w->Slu = TAKE(nc * nc);
  w->st = TAKE(ns * N), w->stk = TAKE(ns * N);
#undef TAKE
  return 0;
}

/* The run's constants, bodies, contacts and workspace (c validated, simulated from t_start to
 * t_end). On failure w->blk may still need to be freed. */
static int work_init(const gdr_vbi_case *c, double t_start, double t_end, vbi_work *w)
{
  memset(w, 0, sizeof *w);
  w->c = c;
  w->t_start = t_start;
  w->t_end = t_end;
  w->bm = c->beam;
  w->road = c->road;
  if (!w->road) {
    gdr_road_smooth("smooth", &w->smooth);
    w->road = &w->smooth;
  }
  w->N = c->beam->nmodes;
  w->nm = newmark_init(c->dt);
  w->L = c->beam->length;
  w->kx = GDR_PI / c->beam->length;
  w->mj = c->beam->modal_mass;
  w->cont = gdr_beam_is_continuous(c->beam) && !c->shape;
  GDR_CALL(setup_contacts(w));
  w->ns = c->nstations > 0 ? c->nstations : 0;
  GDR_CALL(alloc_workspace(w));
  return 0;
}

/* ---------------------------------------------------------------- set-up */

/* The midspan (the middle of the longest span) and station shapes of a continuous beam, whose
 * moments come from the curvatures: M = -EI sum phi_j'' q_j. */
static void continuous_constants(vbi_work *w)
{
  const gdr_beam *bm = w->bm;
  const int N = w->N;
  double dd[GDR_BEAM_MAXMODES];
  gdr_beam_shapes2(bm, bm->x_mid, w->pm, NULL, dd);
  for (int j = 0; j < N; j++) {
    w->pmk[j] = -bm->EI * dd[j];
  }
  for (int i = 0; i < w->ns; i++) {
    double *sk = w->stk + (size_t)i * N;
    gdr_beam_shapes2(bm, bm->length * (i + 1) / (w->ns + 1), w->st + (size_t)i * N, NULL, sk);
    for (int j = 0; j < N; j++) {
      sk[j] = -sk[j];
    }
  }
}

/* modal stiffness, damping and the shapes of the midspan and the stations */
static void modal_constants(vbi_work *w)
{
  const gdr_beam *bm = w->bm;
  const int N = w->N, ns = w->ns;
  const double a0 = w->nm.a0, a1 = w->nm.a1, mj = w->mj;
  for (int j = 0; j < N; j++) {
    double om = bm->omega[j];
    double kb = mj * om * om;
    w->cb[j] = 2.0 * bm->zeta * om * mj;
    w->Dinv[j] = 1.0 / (kb + a0 * mj + a1 * w->cb[j]);
    w->kbinv[j] = 1.0 / kb;
    w->ck[j] = (j + 1) * w->kx;
  }
  if (w->cont) {
    continuous_constants(w);
    return;
  }
  gdr_beam_shapes(bm, 0.5 * bm->length, w->pm, NULL);
  if (w->c->mid_shape) {
    memcpy(w->pm, w->c->mid_shape, sizeof(double) * (size_t)N);
  }
  for (int j = 0; j < N; j++) {
    w->pmk[j] = bm->EI * bm->kappa[j] * w->pm[j];
  }
  for (int i = 0; i < ns; i++) {
    gdr_beam_shapes(bm, bm->length * (i + 1) / (ns + 1), w->st + (size_t)i * N, NULL);
    for (int j = 0; j < N; j++) {
      w->stk[(size_t)i * N + j] = w->st[(size_t)i * N + j] * bm->kappa[j];
    }
  }
}

/* inverse effective stiffness K + a0 M + a1 C of every body */
static int vehicle_blocks(vbi_work *w)
{
  for (int b = 0; b < w->nbody; b++) {
    const body *bd = &w->bodies[b];
    int n = bd->n;
    if (n == 0) {
      continue;
    }
    double A[GDR_VEH_MAXDOF * GDR_VEH_MAXDOF], wk[GDR_VEH_MAXDOF * GDR_VEH_MAXDOF];
    int pv[GDR_VEH_MAXDOF];
    for (int k = 0; k < n * n; k++) {
      A[k] = bd->K[k] + w->nm.a0 * bd->M[k] + w->nm.a1 * bd->C[k];
    }
    GDR_CALL_MSG(gdr_dense_inverse(n, A, w->ainv + bd->ainv_off, wk, pv),
                 "VBI: singular vehicle effective stiffness");
  }
  return 0;
}

/* constant couplings between contacts through their vehicle: G_pq = dy_p / dF_q */
static void contact_couplings(vbi_work *w)
{
  const int nc = w->nc;
  for (int p = 0; p < nc; p++) {
    const contact *cp = &w->cts[p];
    for (int q2 = 0; q2 < nc; q2++) {
      const contact *cq = &w->cts[q2];
      double g = 0.0;
      if (cp->dof >= 0 && cq->dof >= 0 && cq->body == cp->body) {
        const body *bd = &w->bodies[cp->body];
        g = w->ainv[bd->ainv_off + (cp->dof - bd->off) * bd->n + (cq->dof - bd->off)];
      }
      w->G[p * nc + q2] = g;
      w->KG[p * nc + q2] = cp->ks * g;
    }
  }
}

/* rotations that advance the shapes of a constant-speed contact by one step, and the fixed
 * shapes of the TMD attachments */
static void fixed_shapes(vbi_work *w)
{
  const gdr_vbi_case *c = w->c;
  const int N = w->N;
  for (int p = 0; p < w->nc; p++) {
    const contact *cp = &w->cts[p];
    double *ph = w->phi + (size_t)p * N, *cs = w->csn + (size_t)p * N;
    if (cp->rotate) {
      double delta = w->kx * c->traffic[cp->traffic].speed * c->dt;
      for (int j = 0; j < N; j++) {
        w->rotc[(size_t)p * N + j] = cos((j + 1) * delta);
        w->rots[(size_t)p * N + j] = sin((j + 1) * delta);
      }
    }
    if (cp->traffic < 0) {
      double *dph = w->dphi + (size_t)p * N, *dvp = w->dv + (size_t)p * N;
      double *ps = w->psi + (size_t)p * N;
      int given = c->shape || w->cont; /* slopes come with the shapes */
      if (c->shape) {
        c->shape(c->shape_ctx, p, cp->xfix, ph, dph);
      } else if (w->cont) {
        gdr_beam_shapes2(w->bm, cp->xfix, ph, dph, NULL);
      } else {
        gdr_beam_sin_cos(N, w->kx, cp->xfix, ph, cs);
      }
      for (int j = 0; j < N; j++) {
        dph[j] = given ? dph[j] : w->ck[j] * cs[j];
        dvp[j] = w->Dinv[j] * ph[j];
        ps[j] = cp->ks * ph[j];
      }
    }
    w->age[p] = -1; /* off the span: exact shapes on entry */
  }
}

/* contact positions, speeds and the road under each axle at the start */
static void initial_positions(vbi_work *w)
{
  for (int p = 0; p < w->nc; p++) {
    const contact *cp = &w->cts[p];
    w->incontact[p] = 1;
    if (cp->traffic >= 0) {
      double x, v, a;
      traffic_kinematics(&w->c->traffic[cp->traffic], w->t_start, &x, &v, &a);
      w->xc[p] = x - cp->offset;
      w->vc[p] = v;
      w->ac[p] = a;
      double sl;
      gdr_road_eval_track(w->road, w->cts[p].right, w->xc[p], &w->rr[p], &sl);
      w->rdot[p] = v * sl;
    } else {
      w->xc[p] = cp->xfix;
      w->vc[p] = w->ac[p] = w->rr[p] = w->rdot[p] = 0.0;
    }
  }
}

/* static equilibrium of vehicle b on the road under it, and its acceleration from the tyre
 * dampers' ct dr/dt */
static int vehicle_equilibrium(vbi_work *w, int b)
{
  const body *bd = &w->bodies[b];
  int n = bd->n, o = bd->off;
  if (n == 0) {
    return 0;
  }
  double A[GDR_VEH_MAXDOF * GDR_VEH_MAXDOF], Mc[GDR_VEH_MAXDOF * GDR_VEH_MAXDOF];
  double rhs0[GDR_VEH_MAXDOF] = {0}, acc0[GDR_VEH_MAXDOF] = {0};
  int pv[GDR_VEH_MAXDOF];
  memcpy(A, bd->K, sizeof(double) * (size_t)(n * n));
  for (int p = 0; p < w->nc; p++) {
    const contact *cp = &w->cts[p];
    if (cp->body == b && cp->dof >= 0) {
      int d = cp->dof - o;
      A[d * n + d] += cp->kt;
      rhs0[d] -= cp->kt * w->rr[p];
      acc0[d] -= cp->ct * w->rdot[p];
    }
  }
  GDR_CALL(gdr_dense_lu(n, A, pv));
  gdr_dense_lu_solve(n, A, pv, rhs0);
  memcpy(Mc, bd->M, sizeof(double) * (size_t)(n * n));
  GDR_CALL(gdr_dense_lu(n, Mc, pv));
  gdr_dense_lu_solve(n, Mc, pv, acc0);
  for (int k = 0; k < n; k++) {
    w->y[o + k] = rhs0[k];
    w->ydd[o + k] = acc0[k];
  }
  return 0;
}

/* Vehicles in static equilibrium, the start forces, the result's interval and step 0 seen by
 * the observer. */
static int static_start(vbi_work *w, gdr_vbi_result *r)
{
  const gdr_vbi_case *c = w->c;
  initial_positions(w);
  for (int b = 0; b < c->ntraffic; b++) {
    GDR_CALL_MSG(vehicle_equilibrium(w, b), "VBI: vehicle has no static equilibrium");
  }
  for (int p = 0; p < w->nc; p++) {
    const contact *cp = &w->cts[p];
    w->F[p] = cp->W;
    if (cp->dof >= 0) {
      w->F[p] += cp->kt * (w->y[cp->dof] + w->rr[p]) + cp->ct * w->rdot[p];
    }
  }
  r->t_start = w->t_start;
  r->t_end = w->t_end;
  r->min_force = INFINITY;
  w->nsteps = (long)steps_of(w->t_start, w->t_end, c->dt);
  gdr_vbi_state *s = &w->s;
  s->nmodes = w->N;
  s->q = w->q;
  s->qd = w->qd;
  s->qdd = w->qdd;
  s->ny = w->ny;
  s->y = w->y;
  s->yd = w->yd;
  s->ncontact = w->nc;
  s->x = w->xc;
  s->v = w->vc;
  s->force = w->F;
  if (c->observe) {
    s->step = 0;
    s->t = w->t_start;
    s->w_mid = s->m_mid = s->a_mid = s->w_mid_static = s->m_mid_static = 0.0;
    c->observe(c->ctx, s);
  }
  /* The beam starts at rest (q = q' = q'' = 0, TMDs too) and stays exactly at rest until the
   * first axle reaches the span: those steps skip every modal operation, whose results would
   * be zeros. */
  w->rest = 1;
  w->h_zero = 1;
  return 0;
}

/* ---------------------------------------------------------------- one-contact kernel */

/* Modal arrays of the one-contact kernel at fixed offsets from one base pointer (one index
 * register in the loops, no aliasing between them). */
typedef struct one_modal {
  double q[MX], qd[MX], qdd[MX]; /* modal state [m], [m/s], [m/s^2] */
  double hq[MX], u[MX];          /* predictor terms [m/s], [m] */
  double uq[MX], uqd[MX], uqdd[MX]; /* u = uq q + uqd q' + uqdd q'' [-], [s], [s^2] */
  double Dinv[MX], cb[MX];       /* 1 / effective stiffness [1/(N/m)], damping [N s/m] */
  double pm[MX], pmk[MX];        /* midspan shape [-] and EI kappa phi(L/2) [N m / m] */
  double kbinv[MX], ck[MX];      /* 1 / modal stiffness [m/N], j pi / L [1/m] */
  double kappa[MX];              /* (j pi / L)^2 [1/m^2] */
  double ph[MX], cs[MX], dph[MX]; /* sin, cos and slope at the contact [-], [-], [1/m] */
  double dv[MX], ps[MX];         /* Dinv phi [m/N], ks phi + ct v phi' [N/m] */
  double rc[MX], rs[MX];         /* cos, sin of the per-step rotation [-] */
  double qst[MX], qsta[MX];      /* quasi-static modal response [m], its acceleration [m/s^2] */
  double qn[MX];                 /* new modal displacement [m] */
} one_modal;

/* What the one-contact kernel needs besides its modal arrays. */
typedef struct one_kernel {
  const gdr_vbi_case *c;
  const gdr_road *road;
  const contact *cp;
  int nv;                  /* vehicle DOFs (0: a pure force) */
  int d;                   /* DOF of the tyre in the vehicle (tyre only) */
  double A[4];             /* inverse effective stiffness of the vehicle, padded 2 x 2 */
  double P[4], Q[4], R[4]; /* A (a0 M + a1 C), A (a2 M + a4 C), A (a3 M + a5 C), padded */
  double G, KG;            /* dy_d / dF and ks G */
  double t_start;
  long nsteps;
  int N, ns;
  newmark nm;
  double L, kx;
  const double *st, *stk;  /* station shapes and shapes times curvature (ns x N) */
  double y[2], yd[2], ydd[2]; /* vehicle state, padded */
  double *xc, *vc, *F;     /* contact arrays of gdr_vbi_state */
  int rest;                /* the beam has stayed exactly at rest so far */
  int incontact;           /* the tyre touches the road */
  int age;                 /* steps since the exact shapes, -1 = off the span */
  one_modal *m;
} one_kernel;

/* What one step of the kernel computes before its contact force. */
typedef struct one_step {
  double t, x, v, acc;  /* time [s], contact position [m], speed [m/s], acceleration [m/s^2] */
  double rr, rdot;      /* road under the tyre [m] and its rate [m/s] */
  int onspan;
  double y0[2];         /* vehicle displacement without the tyre force [m | rad] */
  double hyd;           /* damping predictor of the tyre DOF [m/s] */
  double psiu, phihq, H; /* contact terms of the beam predictor and flexibility */
} one_step;

/* the kernel's copy of the run's constants and vehicle blocks */
static void one_setup(const vbi_work *w, one_kernel *k)
{
  const int N = w->N;
  const newmark *nm = &w->nm;
  const gdr_vehicle *veh0 = w->c->traffic[0].vehicle;
  one_modal *m = k->m;
  for (int j = 0; j < N; j++) {
    m->Dinv[j] = w->Dinv[j];
    m->cb[j] = w->cb[j];
    m->pm[j] = w->pm[j];
    m->pmk[j] = w->pmk[j];
    m->kbinv[j] = w->kbinv[j];
    m->ck[j] = w->ck[j];
    m->kappa[j] = w->bm->kappa[j];
    m->rc[j] = w->rotc[j];
    m->rs[j] = w->rots[j];
    m->uq[j] = w->Dinv[j] * (w->mj * nm->a0 + w->cb[j] * nm->a1);
    m->uqd[j] = w->Dinv[j] * (w->mj * nm->a2 + w->cb[j] * nm->a4);
    m->uqdd[j] = w->Dinv[j] * (w->mj * nm->a3 + w->cb[j] * nm->a5);
  }
  k->c = w->c;
  k->road = w->road;
  k->cp = &w->cts[0];
  k->nv = w->cts[0].dof >= 0 ? veh0->ndof : 0;
  k->d = w->cts[0].dof >= 0 ? w->cts[0].dof : 0;
  k->G = w->G[0];
  k->KG = w->KG[0];
  /* padded 2 x 2 blocks; the extra DOF of a sprung mass has unit mass and no coupling */
  double Mp[4] = {0, 0, 0, 1.0}, Cp[4] = {0};
  k->A[3] = 1.0 / nm->a0;
  for (int i = 0; i < k->nv; i++) {
    for (int j = 0; j < k->nv; j++) {
      Mp[2 * i + j] = veh0->M[i * k->nv + j];
      Cp[2 * i + j] = veh0->C[i * k->nv + j];
      k->A[2 * i + j] = w->ainv[i * k->nv + j];
    }
    k->y[i] = w->y[i];
    k->yd[i] = w->yd[i];
    k->ydd[i] = w->ydd[i];
  }
  for (int i = 0; i < 2; i++) {
    for (int j = 0; j < 2; j++) {
      double p = 0.0, qq = 0.0, rr2 = 0.0;
      for (int l = 0; l < 2; l++) {
        p += k->A[2 * i + l] * (nm->a0 * Mp[2 * l + j] + nm->a1 * Cp[2 * l + j]);
        qq += k->A[2 * i + l] * (nm->a2 * Mp[2 * l + j] + nm->a4 * Cp[2 * l + j]);
        rr2 += k->A[2 * i + l] * (nm->a3 * Mp[2 * l + j] + nm->a5 * Cp[2 * l + j]);
      }
      k->P[2 * i + j] = p;
      k->Q[2 * i + j] = qq;
      k->R[2 * i + j] = rr2;
    }
  }
  k->t_start = w->t_start;
  k->nsteps = w->nsteps;
  k->N = N;
  k->ns = w->ns;
  k->nm = *nm;
  k->L = w->L;
  k->kx = w->kx;
  k->st = w->st;
  k->stk = w->stk;
  k->xc = w->xc;
  k->vc = w->vc;
  k->F = w->F;
  k->rest = 1;
  k->incontact = 1;
  k->age = -1;
}

/* kinematics, beam and vehicle predictors and the contact's modal terms of step n */
static void one_predict(one_kernel *k, long n, one_step *p)
{
  const gdr_vbi_case *c = k->c;
  const contact *cp = k->cp;
  one_modal *restrict m = k->m;
  const int N = k->N, d = k->d;
  const double *P = k->P, *Q = k->Q, *R = k->R;
  const double *y = k->y, *yd = k->yd, *ydd = k->ydd;
  double sl;
  p->t = k->t_start + (double)n * c->dt;
  traffic_kinematics(&c->traffic[0], p->t, &p->x, &p->v, &p->acc);
  p->x -= cp->offset;
  gdr_road_eval(k->road, p->x, &p->rr, &sl);
  p->rdot = p->v * sl;
  k->xc[0] = p->x;
  k->vc[0] = p->v;
  p->onspan = !c->rigid && p->x >= 0.0 && p->x <= k->L;
  if (p->onspan) {
    k->rest = 0;
  } else {
    k->age = -1;
  }
  if (!k->rest) {
    for (int j = 0; j < N; j++) {
      m->u[j] = m->uq[j] * m->q[j] + m->uqd[j] * m->qd[j] + m->uqdd[j] * m->qdd[j];
    }
  }
  /* y0 = Ainv (M (a0 y + a2 y' + a3 y'') + C (a1 y + a4 y' + a5 y'')), premultiplied */
  for (int i = 0; i < 2; i++) {
    p->y0[i] = P[2 * i] * y[0] + P[2 * i + 1] * y[1] + Q[2 * i] * yd[0] + Q[2 * i + 1] * yd[1] +
               R[2 * i] * ydd[0] + R[2 * i + 1] * ydd[1];
  }
  p->hyd = newmark_damping(&k->nm, y[d], yd[d], ydd[d]);
  p->psiu = p->phihq = p->H = 0.0;
  if (!p->onspan) {
    return;
  }
  for (int j = 0; j < N; j++) {
    m->hq[j] = newmark_damping(&k->nm, m->q[j], m->qd[j], m->qdd[j]);
  }
  advance_shapes(N, k->kx, p->x, cp->rotate, &k->age, m->rc, m->rs, m->ph, m->cs);
  contact_modal(N, cp->ks, cp->ct * p->v, m->ck, m->cs, m->Dinv, m->u, m->hq, m->ph, m->dph,
                m->dv, m->ps, &p->psiu, &p->phihq);
  p->H = dot(N, m->ps, m->dv);
}

/* Tyre force of the step (active-set passes as in the general loop): Ft beyond the static load,
 * Fc the total (never pulling). */
static void one_contact_force(one_kernel *k, const one_step *p, gdr_vbi_result *r, double *Ft_out,
                              double *Fc_out)
{
  const contact *cp = k->cp;
  const one_modal *m = k->m;
  const int N = k->N, d = k->d;
  const double W = cp->W, kt = cp->kt, ct = cp->ct, ks = cp->ks;
  double Ft = 0.0, Fc = W;
  for (int iter = 0; iter < CONTACT_ITER_MAX; iter++) {
    if (k->incontact) {
      double g = ks * p->y0[d] - ct * p->hyd + kt * p->rr + ct * p->rdot;
      if (p->onspan) {
        g += -p->psiu + ct * p->phihq;
      }
      g -= p->H * W;
      Ft = g / (1.0 + k->KG + p->H);
    } else {
      Ft = -W;
    }
    Fc = W + Ft;
    int changed = 0;
    if (k->incontact && Fc < 0.0) {
      k->incontact = 0;
      record_event(r, p->t, cp, 1);
      changed = 1;
    } else if (!k->incontact) {
      double yu = p->y0[d] - k->G * Ft;
      double wp = 0.0;
      if (p->onspan) {
        wp = dot(N, m->ph, m->u);
        wp += dot(N, m->ph, m->dv) * Fc;
      }
      if (W + kt * (yu - wp + p->rr) > 0.0) {
        k->incontact = 1;
        record_event(r, p->t, cp, 0);
        changed = 1;
      }
    }
    if (!changed) {
      break;
    }
  }
  Fc = W + Ft;
  if (Fc < 0.0) {
    Fc = 0.0;
    Ft = -W;
  }
  if (k->incontact && Fc < r->min_force) {
    r->min_force = Fc;
  }
  if (!k->incontact) {
    r->min_force = 0.0;
  }
  *Ft_out = Ft;
  *Fc_out = Fc;
}

/* Time loop for one vehicle on one contact (force, sprung mass, quarter car) without TMDs: the
 * general loop's operations in the same order, with the contact bookkeeping, the dense contact
 * solve and the per-body loops taken out. A sprung mass is padded to two DOFs with a decoupled
 * DOF that stays exactly zero. */
static void one_contact_loop(one_kernel *k, gdr_vbi_state *s, gdr_vbi_result *r)
{
  const gdr_vbi_case *c = k->c;
  one_modal *restrict m = k->m;
  const int N = k->N, tyre = k->nv > 0, d = k->d;
  const double W = k->cp->W;
  s->q = m->q;
  s->qd = m->qd;
  s->qdd = m->qdd;
  s->y = k->y;
  s->yd = k->yd;
  for (long n = 1; n <= k->nsteps; n++) {
    one_step p;
    one_predict(k, n, &p);
    double Ft = 0.0, Fc = W;
    if (tyre) {
      one_contact_force(k, &p, r, &Ft, &Fc);
    }
    k->F[0] = Fc;
    response x = {0};
    if (!k->rest) {
      const double fq = p.onspan ? Fc : 0.0; /* dv holds the last shapes off the span */
      for (int j = 0; j < N; j++) {
        m->qn[j] = m->u[j] + m->dv[j] * fq;
      }
      newmark_advance(&k->nm, N, m->qn, m->q, m->qd, m->qdd);
      midspan(N, m->pm, m->pmk, m->q, m->qdd, &x.wm, &x.mm, &x.am);
    }
    if (tyre) {
      if (Ft != 0.0) {
        p.y0[0] -= k->A[d] * Ft;
        p.y0[1] -= k->A[2 + d] * Ft;
      }
      newmark_advance(&k->nm, 2, p.y0, k->y, k->yd, k->ydd);
    }
    if (p.onspan) {
      for (int j = 0; j < N; j++) {
        m->qst[j] = 0.0;
        m->qsta[j] = 0.0;
      }
      static_add(N, W, p.v * p.v, p.acc, m->kappa, m->ph, m->dph, NULL, m->qst, m->qsta);
      static_finish(N, m->kbinv, m->pm, m->pmk, m->qst, m->qsta, &x);
    }
    if (!k->rest) {
      station_envelopes(c->beam, N, k->ns, k->st, k->stk, m->q, m->qdd,
                        p.onspan ? m->qst : NULL, r);
    }
    record_step(c, s, n, p.t, &x, r);
  }
}

/* the kernel on its own modal arrays; the final modal displacements back into w->q */
static int one_contact_run(vbi_work *w, gdr_vbi_result *r)
{
  one_kernel k;
  memset(&k, 0, sizeof k);
  k.m = calloc(1, sizeof *k.m);
  GDR_CHECK(k.m, GDR_ERR_NOMEM, "VBI: no memory for the workspace");
  one_setup(w, &k);
  one_contact_loop(&k, &w->s, r);
  memcpy(w->q, k.m->q, sizeof(double) * (size_t)w->N);
  free(k.m);
  return 0;
}

/* ---------------------------------------------------------------- general time loop */

/* contact kinematics at t; returns 1 if an axle is on the span */
static int step_kinematics(vbi_work *w, double t)
{
  const gdr_vbi_case *c = w->c;
  const double L = w->L;
  for (int i = 0; i < c->ntraffic; i++) {
    traffic_kinematics(&c->traffic[i], t, &w->tx[i], &w->tv[i], &w->ta[i]);
  }
  int any_span = 0;
  for (int p = 0; p < w->nc; p++) {
    const contact *cp = &w->cts[p];
    if (cp->traffic < 0) {
      continue;
    }
    w->xc[p] = w->tx[cp->traffic] - cp->offset;
    w->vc[p] = w->tv[cp->traffic];
    w->ac[p] = w->ta[cp->traffic];
    double sl;
    gdr_road_eval_track(w->road, w->cts[p].right, w->xc[p], &w->rr[p], &sl);
    w->rdot[p] = w->vc[p] * sl;
    w->onspan[p] = !c->rigid && w->xc[p] >= 0.0 && w->xc[p] <= L;
    any_span |= w->onspan[p];
    if (!w->onspan[p]) {
      w->age[p] = -1;
    }
  }
  if (any_span) {
    w->rest = 0;
  }
  return any_span;
}

/* beam predictor (no contact forces) and the vehicle displacements without contact forces */
static void step_predictors(vbi_work *w)
{
  const newmark *nm = &w->nm;
  const int N = w->N, ny = w->ny;
  double *hq = w->hq, *u = w->u;
  const double *q = w->q, *qd = w->qd, *qdd = w->qdd, *cb = w->cb, *Dinv = w->Dinv;
  const double mj = w->mj;
  if (!w->rest) {
    for (int j = 0; j < N; j++) {
      hq[j] = newmark_damping(nm, q[j], qd[j], qdd[j]);
      double bj = mj * newmark_inertia(nm, q[j], qd[j], qdd[j]) + cb[j] * hq[j];
      u[j] = Dinv[j] * bj;
    }
  }
  double *hy = w->hy, *ytmp = w->ytmp;
  for (int k = 0; k < ny; k++) {
    hy[k] = newmark_damping(nm, w->y[k], w->yd[k], w->ydd[k]);
    ytmp[k] = newmark_inertia(nm, w->y[k], w->yd[k], w->ydd[k]);
  }
  for (int b = 0; b < w->nbody; b++) {
    int nb = w->bodies[b].n, o = w->bodies[b].off;
    const double *Mb = w->bodies[b].M, *Cb = w->bodies[b].C;
    double by[GDR_VEH_MAXDOF];
    for (int i = 0; i < nb; i++) {
      double sum = 0.0;
      for (int k = 0; k < nb; k++) {
        sum += Mb[i * nb + k] * ytmp[o + k] + Cb[i * nb + k] * hy[o + k];
      }
      by[i] = sum;
    }
    const double *ai = w->ainv + w->bodies[b].ainv_off;
    for (int i = 0; i < nb; i++) {
      double sum = 0.0;
      for (int k = 0; k < nb; k++) {
        sum += ai[i * nb + k] * by[k];
      }
      w->y0[o + i] = sum;
    }
  }
}

/* The residual flexibility R of the contacts on the span (the case's flex) added to their
 * couplings: a tyre's spring kt in series with it, H_pq += kt_p R_pq (its damper sees the modal
 * rate only: ct R dF/dt is a fraction of a newton for a road vehicle's tyre). */
static void residual_flexibility(vbi_work *w)
{
  const int nc = w->nc;
  w->c->flex(w->c->flex_ctx, nc, w->xc, w->onspan, w->R);
  for (int p = 0; p < nc; p++) {
    const contact *cp = &w->cts[p];
    for (int q2 = 0; q2 < nc; q2++) {
      if (!(w->onspan[p] && w->onspan[q2]) || w->cts[q2].traffic < 0 || cp->traffic < 0) {
        w->R[p * nc + q2] = 0.0;
      }
      w->H[p * nc + q2] += cp->kt * w->R[p * nc + q2];
    }
  }
}

/* modal quantities of the contacts on the span and their flexibility H */
static void step_contact_modal(vbi_work *w)
{
  const gdr_vbi_case *c = w->c;
  const int N = w->N, nc = w->nc;
  int any_on = 0;
  for (int p = 0; p < nc; p++) {
    const contact *cp = &w->cts[p];
    double *ph = w->phi + (size_t)p * N, *dph = w->dphi + (size_t)p * N;
    double *dvp = w->dv + (size_t)p * N, *ps = w->psi + (size_t)p * N;
    if (cp->traffic < 0) {
      w->onspan[p] = !c->rigid && !w->rest;
      w->fixed[p] = w->rest;
      if (w->onspan[p]) {
        w->psiu[p] = dot(N, ps, w->u);
        w->phihq[p] = dot(N, ph, w->hq);
        any_on = 1;
      }
      continue;
    }
    w->fixed[p] = cp->dof < 0 || !w->incontact[p];
    if (!w->onspan[p]) {
      continue;
    }
    any_on = 1;
    double *cs = w->csn + (size_t)p * N;
    if (c->shape) {
      c->shape(c->shape_ctx, p, w->xc[p], ph, dph);
    } else if (w->cont) {
      gdr_beam_shapes2(w->bm, w->xc[p], ph, dph, w->ddphi + (size_t)p * N);
    } else {
      advance_shapes(N, w->kx, w->xc[p], cp->rotate, &w->age[p], w->rotc + (size_t)p * N,
                     w->rots + (size_t)p * N, ph, cs);
    }
    contact_modal(N, cp->ks, cp->ct * w->vc[p], c->shape || w->cont ? NULL : w->ck, cs, w->Dinv,
                  w->u, w->hq, ph, dph, dvp, ps, &w->psiu[p], &w->phihq[p]);
  }
  if (any_on) {
    for (int p = 0; p < nc; p++) {
      for (int q2 = 0; q2 < nc; q2++) {
        w->H[p * nc + q2] = (w->onspan[p] && w->onspan[q2])
                                ? dot(N, w->psi + (size_t)p * N, w->dv + (size_t)q2 * N)
                                : 0.0;
      }
    }
    if (c->flex) {
      residual_flexibility(w);
    }
    w->h_zero = 0;
  } else if (!w->h_zero) {
    for (int k = 0; k < nc * nc; k++) {
      w->H[k] = 0.0;
    }
    w->h_zero = 1;
  }
}

/* The dense system S Ft = rhs of the contacts in contact with the current active set
 * (act[0 .. na-1]); returns na. The others keep their force: zero, or -W when released. */
static int contact_system(vbi_work *w)
{
  const int nc = w->nc;
  const contact *cts = w->cts;
  double *Ft = w->Ft, *S = w->S;
  int na = 0;
  for (int p = 0; p < nc; p++) {
    if (cts[p].dof < 0 || (w->rest && cts[p].traffic < 0)) {
      Ft[p] = 0.0;
    } else if (!w->incontact[p]) {
      Ft[p] = -cts[p].W;
    } else {
      w->act[na++] = p;
    }
  }
  for (int ia = 0; ia < na; ia++) {
    int p = w->act[ia];
    const contact *cp = &cts[p];
    double g = cp->ks * w->y0[cp->dof] - cp->ct * w->hy[cp->dof] + cp->kt * w->rr[p] +
               cp->ct * w->rdot[p];
    if (w->onspan[p]) {
      g += -w->psiu[p] + cp->ct * w->phihq[p];
    }
    const double *Hp = w->H + p * nc, *KGp = w->KG + p * nc;
    for (int q2 = 0; q2 < nc; q2++) {
      if (w->fixed[q2]) {
        g -= KGp[q2] * Ft[q2] + Hp[q2] * (cts[q2].W + Ft[q2]);
      } else {
        g -= Hp[q2] * cts[q2].W;
      }
    }
    w->rhs[ia] = g;
    for (int ib = 0; ib < na; ib++) {
      int q2 = w->act[ib];
      S[ia * na + ib] = (ia == ib ? 1.0 : 0.0) + KGp[q2] + Hp[q2];
    }
  }
  return na;
}

/* total forces of the pass; releases tyres that would pull and re-seats separated tyres that
 * would be compressed again; returns 1 if any contact changed */
static int contact_check(vbi_work *w, double t, gdr_vbi_result *r)
{
  const int N = w->N, nc = w->nc;
  const contact *cts = w->cts;
  double *F = w->F;
  int changed = 0;
  for (int p = 0; p < nc; p++) {
    F[p] = cts[p].W + w->Ft[p];
  }
  for (int p = 0; p < nc; p++) {
    const contact *cp = &cts[p];
    if (!cp->uni) {
      continue;
    }
    if (w->incontact[p] && F[p] < 0.0) {
      w->incontact[p] = 0;
      w->fixed[p] = 1;
      record_event(r, t, cp, 1);
      changed = 1;
    } else if (!w->incontact[p]) {
      /* tyre compression with the state this pass gives */
      double yu = w->y0[cp->dof];
      for (int q2 = 0; q2 < nc; q2++) {
        if (cts[q2].body == cp->body && cts[q2].dof >= 0) {
          yu -= w->G[p * nc + q2] * w->Ft[q2];
        }
      }
      double wp = 0.0;
      if (w->onspan[p]) {
        const double *ph = w->phi + (size_t)p * N;
        wp = dot(N, ph, w->u);
        for (int q2 = 0; q2 < nc; q2++) {
          if (w->onspan[q2]) {
            wp += dot(N, ph, w->dv + (size_t)q2 * N) * F[q2];
            wp += w->c->flex ? w->R[p * nc + q2] * F[q2] : 0.0;
          }
        }
      }
      if (cp->W + cp->kt * (yu - wp + w->rr[p]) > 0.0) {
        w->incontact[p] = 1;
        w->fixed[p] = 0;
        record_event(r, t, cp, 0);
        changed = 1;
      }
    }
  }
  return changed;
}

/* contact forces of the step at t: active-set passes, then the forces of the last one (a tyre
 * never pulls) and the smallest tyre force */
static int step_contact_forces(vbi_work *w, double t, gdr_vbi_result *r)
{
  const int nc = w->nc;
  const contact *cts = w->cts;
  double *F = w->F, *Ft = w->Ft, *rhs = w->rhs;
  for (int iter = 0; iter < CONTACT_ITER_MAX; iter++) {
    int na = contact_system(w);
    if (na == 1) {
      rhs[0] /= w->S[0];
    } else if (na > 1) {
      /* the system is I + KG (constant) + H: with H zero and the same active set its factors
       * are the last ones */
      const int reuse = w->lu_ok && w->h_zero && na == w->lu_na &&
                        memcmp(w->act, w->lu_act, sizeof(int) * (size_t)na) == 0;
      if (!reuse) {
        memcpy(w->Slu, w->S, sizeof(double) * (size_t)na * (size_t)na);
        GDR_CHECK(gdr_dense_lu(na, w->Slu, w->piv) >= 0, GDR_ERR_SINGULAR,
                  "VBI: singular contact system at t = %g s", t);
        w->lu_ok = w->h_zero;
        w->lu_na = na;
        memcpy(w->lu_act, w->act, sizeof(int) * (size_t)na);
      }
      gdr_dense_lu_solve(na, w->Slu, w->piv, rhs);
    }
    for (int ia = 0; ia < na; ia++) {
      Ft[w->act[ia]] = rhs[ia];
    }
    if (!contact_check(w, t, r)) {
      break;
    }
  }
  for (int p = 0; p < nc; p++) {
    F[p] = cts[p].W + Ft[p];
    if (cts[p].uni && F[p] < 0.0) {
      F[p] = 0.0; /* last pass undecided: never pull */
      Ft[p] = -cts[p].W;
    }
    if (cts[p].uni && w->incontact[p] && F[p] < r->min_force) {
      r->min_force = F[p];
    }
    if (cts[p].uni && !w->incontact[p]) {
      r->min_force = 0.0;
    }
  }
  return 0;
}

/* beam and vehicles to the end of the step under the contact forces */
static void step_update(vbi_work *w)
{
  const int N = w->N, nc = w->nc, ny = w->ny;
  if (!w->rest) {
    double *qst = w->qst;
    for (int j = 0; j < N; j++) {
      qst[j] = w->u[j];
    }
    for (int p = 0; p < nc; p++) {
      if (w->onspan[p]) {
        const double *dvp = w->dv + (size_t)p * N;
        double Fp = w->F[p];
        for (int j = 0; j < N; j++) {
          qst[j] += dvp[j] * Fp;
        }
      }
    }
    newmark_advance(&w->nm, N, qst, w->q, w->qd, w->qdd);
  }
  double *ytmp = w->ytmp;
  for (int k = 0; k < ny; k++) {
    ytmp[k] = w->y0[k];
  }
  for (int p = 0; p < nc; p++) {
    if (w->cts[p].dof < 0 || w->Ft[p] == 0.0) {
      continue;
    }
    const body *bd = &w->bodies[w->cts[p].body];
    const double *ai = w->ainv + bd->ainv_off;
    int col = w->cts[p].dof - bd->off;
    for (int i = 0; i < bd->n; i++) {
      ytmp[bd->off + i] -= ai[i * bd->n + col] * w->Ft[p];
    }
  }
  newmark_advance(&w->nm, ny, ytmp, w->y, w->yd, w->ydd);
}

/* responses of step n at t: midspan, quasi-static, station envelopes, observer */
static void step_responses(vbi_work *w, long n, double t, int any_span, gdr_vbi_result *r)
{
  const int N = w->N;
  response x = {0};
  if (!w->rest) {
    midspan(N, w->pm, w->pmk, w->q, w->qdd, &x.wm, &x.mm, &x.am);
  }
  if (any_span) {
    for (int j = 0; j < N; j++) {
      w->qst[j] = 0.0;
      w->qsta[j] = 0.0;
    }
    for (int p = 0; p < w->nc; p++) {
      if (w->onspan[p] && w->cts[p].traffic >= 0) {
        static_add(N, w->cts[p].W, w->vc[p] * w->vc[p], w->ac[p], w->bm->kappa,
                   w->phi + (size_t)p * N, w->dphi + (size_t)p * N,
                   w->cont ? w->ddphi + (size_t)p * N : NULL, w->qst, w->qsta);
      }
    }
    static_finish(N, w->kbinv, w->pm, w->pmk, w->qst, w->qsta, &x);
  }
  if (!w->rest) {
    station_envelopes(w->bm, N, w->ns, w->st, w->stk, w->q, w->qdd, any_span ? w->qst : NULL,
                      r);
  }
  record_step(w->c, &w->s, n, t, &x, r);
}

static int general_loop(vbi_work *w, gdr_vbi_result *r)
{
  for (long n = 1; n <= w->nsteps; n++) {
    double t = w->t_start + (double)n * w->c->dt;
    int any_span = step_kinematics(w, t);
    step_predictors(w);
    step_contact_modal(w);
    GDR_CALL(step_contact_forces(w, t, r));
    step_update(w);
    step_responses(w, n, t, any_span, r);
  }
  return 0;
}

/* ---------------------------------------------------------------- the run */

/* Every quantity a result reports, the final contact forces and the modal state finite: a
 * non-finite one is a numerical breakdown, never a number in a table. A DAF is undefined (NaN)
 * only where its static value may be zero: no bridge (rigid) or a generic modal basis. */
static int check_finite(const vbi_work *w, const gdr_vbi_result *r)
{
  const int may_vanish = w->c->rigid || w->c->shape != NULL;
  const struct {
    const char *name;
    double v;
    int undefined; /* NaN allowed: a DAF over a zero static value */
  } q[] = {
      {"midspan deflection [m]", r->max_w, 0},
      {"static midspan deflection [m]", r->static_w, 0},
      {"midspan moment [N m]", r->max_m, 0},
      {"static midspan moment [N m]", r->static_m, 0},
      {"midspan acceleration [m/s2]", r->max_a, 0},
      {"quasi-static midspan acceleration [m/s2]", r->static_a, 0},
      {"deflection DAF", r->daf_w, may_vanish && r->static_w == 0.0},
      {"moment DAF", r->daf_m, may_vanish && r->static_m == 0.0},
      {"acceleration DAF", r->daf_a, may_vanish && r->static_a == 0.0},
      {"span maximum of the deflection [m]", r->env_w, 0},
      {"span maximum of the moment [N m]", r->env_m, 0},
      {"span maximum of the acceleration [m/s2]", r->env_a, 0},
      {"smallest contact force [N]", r->min_force, 0},
  };
  for (size_t i = 0; i < sizeof q / sizeof q[0]; i++) {
    GDR_CHECK(isfinite(q[i].v) || q[i].undefined, GDR_ERR_NUMERIC,
              "VBI: the %s is %g at the end of the run", q[i].name, q[i].v);
  }
  for (int p = 0; p < w->nc; p++) {
    const contact *cp = &w->cts[p];
    if (cp->traffic >= 0) {
      GDR_CHECK(isfinite(w->F[p]), GDR_ERR_NUMERIC,
                "VBI: the contact force of vehicle %s (traffic line %d), axle %d is %g N at the "
                "end of the run",
                w->c->traffic[cp->traffic].vehicle->name, cp->traffic + 1, cp->axle + 1,
                w->F[p]);
    } else {
      GDR_CHECK(isfinite(w->F[p]), GDR_ERR_NUMERIC,
                "VBI: the force of TMD %s is %g N at the end of the run",
                w->c->tmd[cp->axle].name, w->F[p]);
    }
  }
  for (int j = 0; j < w->N; j++) {
    GDR_CHECK(isfinite(w->q[j]), GDR_ERR_NUMERIC,
              "VBI: the modal displacement of mode %d is %g m at the end of the run", j + 1,
              w->q[j]);
  }
  return 0;
}

/* DAFs and the check of the final state */
static int finish(const vbi_work *w, gdr_vbi_result *r)
{
  r->nsteps = w->nsteps;
  r->daf_w = r->static_w > 0.0 ? r->max_w / r->static_w : NAN;
  r->daf_m = r->static_m > 0.0 ? r->max_m / r->static_m : NAN;
  r->daf_a = r->static_a > 0.0 ? r->max_a / r->static_a : NAN;
  if (r->min_force == INFINITY) {
    r->min_force = 0.0; /* no tyre: pure forces only */
  }
  GDR_CALL(check_finite(w, r));
  return 0;
}

int gdr_vbi_run(const gdr_vbi_case *c, gdr_vbi_result *r)
{
  double t_start, t_end;
  GDR_CALL(validate(c, &t_start, &t_end));
  memset(r, 0, sizeof *r);
  vbi_work w;
  int rc = 0;
  GDR_CALL_GOTO(rc, done, work_init(c, t_start, t_end, &w));
  modal_constants(&w);
  GDR_CALL_GOTO(rc, done, vehicle_blocks(&w));
  contact_couplings(&w);
  fixed_shapes(&w);
  GDR_CALL_GOTO(rc, done, static_start(&w, r));
  const gdr_vehicle *veh0 = c->traffic[0].vehicle;
  const int one = w.nc == 1 && c->ntraffic == 1 && c->ntmd == 0 && veh0->ndof <= 2 &&
                  !c->general && !c->shape && !w.cont && !c->flex;
  if (one) {
    GDR_CALL_GOTO(rc, done, one_contact_run(&w, r));
  } else {
    GDR_CALL_GOTO(rc, done, general_loop(&w, r));
  }
  GDR_CALL_GOTO(rc, done, finish(&w, r));
done:
  free(w.blk);
  return rc;
}

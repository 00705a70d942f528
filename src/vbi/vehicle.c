/* vehicle.c — linear vehicle models reduced to M y'' + C y' + K y = -E (F - W) (Eqs. 4-6 of
 * the source paper, REPRODUCTION.md, for the quarter car; pitch-plane rigid bodies on suspended
 * axles for multi-axle trucks, the semitrailer hinged to the tractor at the kingpin by exact
 * elimination of one DOF; the same bodies with roll on two wheels an axle). */
#include "girder/vehicle.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "girder/dense.h"
#include "girder/error.h"

#define NF_MAX (3 * 2 + 2 * GDR_VEH_MAXAXLE) /* full DOFs before the kingpin elimination */

static void set_name(gdr_vehicle *v, const char *name)
{
  size_t i = 0;
  for (; name && name[i] && i + 1 < sizeof v->name; i++) {
    v->name[i] = (char)toupper((unsigned char)name[i]);
  }
  v->name[i] = '\0';
}

/* Static axle loads: solve (K + sum kt e e^T) y = g (gravity on every translational DOF) and
 * take W_a = kt_a y_dof(a). gvec: gravity load per DOF [N]. */
static int static_loads(gdr_vehicle *v, const double *gvec)
{
  int n = v->ndof;
  double a[GDR_VEH_MAXDOF * GDR_VEH_MAXDOF], y[GDR_VEH_MAXDOF];
  int piv[GDR_VEH_MAXDOF];
  memcpy(a, v->K, sizeof(double) * (size_t)(n * n));
  for (int k = 0; k < v->naxles; k++) {
    int d = v->axle_dof[k];
    a[d * n + d] += v->kt[k];
  }
  for (int i = 0; i < n; i++) {
    y[i] = gvec[i];
  }
  GDR_CHECK(gdr_dense_lu(n, a, piv) >= 0, GDR_ERR_ARG,
            "vehicle %s: not statically stable on its tyres (a body without enough axles to "
            "resist bounce and pitch)", v->name);
  gdr_dense_lu_solve(n, a, piv, y);
  double total = 0.0;
  for (int k = 0; k < v->naxles; k++) {
    v->static_load[k] = v->kt[k] * y[v->axle_dof[k]];
    total += v->static_load[k];
  }
  v->mass_total = total / GDR_GRAVITY;
  return 0;
}

int gdr_vehicle_force(const char *name, double force, gdr_vehicle *v)
{
  memset(v, 0, sizeof *v);
  set_name(v, name);
  GDR_CHECK(force > 0.0 && isfinite(force), GDR_ERR_ARG,
            "vehicle %s: force must be positive, got %g N", v->name, force);
  v->type = GDR_VEH_FORCE;
  v->naxles = 1;
  v->axle_dof[0] = -1;
  v->static_load[0] = force;
  v->mass_total = force / GDR_GRAVITY;
  return 0;
}

int gdr_vehicle_sprung_mass(const char *name, double m, double k, double c, gdr_vehicle *v)
{
  memset(v, 0, sizeof *v);
  set_name(v, name);
  GDR_CHECK(m > 0.0, GDR_ERR_ARG, "vehicle %s: mass must be positive, got %g kg", v->name, m);
  GDR_CHECK(k > 0.0, GDR_ERR_ARG, "vehicle %s: stiffness must be positive, got %g N/m", v->name,
            k);
  GDR_CHECK(c >= 0.0, GDR_ERR_ARG, "vehicle %s: damping must not be negative, got %g N s/m",
            v->name, c);
  v->type = GDR_VEH_SPRUNG_MASS;
  v->ndof = 1;
  v->M[0] = m;
  v->naxles = 1;
  v->axle_dof[0] = 0;
  v->kt[0] = k;
  v->ct[0] = c;
  double g = m * GDR_GRAVITY;
  return static_loads(v, &g);
}

int gdr_vehicle_quarter_car(const char *name, double m_s, double m_u, double ks, double cs,
                            double kt, double ct, gdr_vehicle *v)
{
  memset(v, 0, sizeof *v);
  set_name(v, name);
  GDR_CHECK(m_s > 0.0 && m_u > 0.0, GDR_ERR_ARG,
            "vehicle %s: sprung and unsprung masses must be positive, got %g, %g kg", v->name,
            m_s, m_u);
  GDR_CHECK(ks > 0.0 && kt > 0.0, GDR_ERR_ARG,
            "vehicle %s: suspension and tyre stiffness must be positive, got %g, %g N/m",
            v->name, ks, kt);
  GDR_CHECK(cs >= 0.0 && ct >= 0.0, GDR_ERR_ARG,
            "vehicle %s: damping must not be negative, got %g, %g N s/m", v->name, cs, ct);
  v->type = GDR_VEH_QUARTER_CAR;
  v->ndof = 2;
  v->M[0] = m_s;
  v->M[3] = m_u;
  v->K[0] = ks;
  v->K[1] = -ks;
  v->K[2] = -ks;
  v->K[3] = ks;
  v->C[0] = cs;
  v->C[1] = -cs;
  v->C[2] = -cs;
  v->C[3] = cs;
  v->naxles = 1;
  v->axle_dof[0] = 1;
  v->kt[0] = kt;
  v->ct[0] = ct;
  double g[2] = {m_s * GDR_GRAVITY, m_u * GDR_GRAVITY};
  return static_loads(v, g);
}

/* add s * l l^T to the nf x nf matrix a */
static void add_outer(int nf, double *a, const double *l, double s)
{
  for (int i = 0; i < nf; i++) {
    if (l[i] == 0.0) {
      continue;
    }
    for (int j = 0; j < nf; j++) {
      a[i * nf + j] += s * l[i] * l[j];
    }
  }
}

/* c (m x n, row-major) = A B with A(i, k) = a[i * ai + k * ak] and B (p x n, row-major) */
static void mat_mul(int m, int n, int p, const double *a, int ai, int ak, const double *b,
                    double *c)
{
  for (int i = 0; i < m; i++) {
    for (int j = 0; j < n; j++) {
      double s = 0.0;
      for (int k = 0; k < p; k++) {
        s += a[i * ai + k * ak] * b[k * n + j];
      }
      c[i * n + j] = s;
    }
  }
}

/* b (nr x nr) = T^T a T with T nf x nr */
static void congruence(int nf, int nr, const double *T, const double *a, double *b)
{
  double at[NF_MAX * NF_MAX];
  mat_mul(nf, nr, nf, a, nf, 1, T, at);
  mat_mul(nr, nr, nf, T, 1, nr, at, b);
}

/* v's M, C, K = T^T (full) T and the reduced gravity load gr = T^T gf (T nf x nr) */
static int reduce(gdr_vehicle *v, int nf, int nr, const double *T, const double *Mf,
                  const double *Cf, const double *Kf, const double *gf, double *gr)
{
  GDR_CHECK(nr <= GDR_VEH_MAXDOF, GDR_ERR_ARG, "vehicle %s: too many DOFs (%d)", v->name, nr);
  v->type = GDR_VEH_RIGID_BODIES;
  v->ndof = nr;
  congruence(nf, nr, T, Mf, v->M);
  congruence(nf, nr, T, Cf, v->C);
  congruence(nf, nr, T, Kf, v->K);
  for (int j = 0; j < nr; j++) {
    for (int k = 0; k < nf; k++) {
      gr[j] += T[k * nr + j] * gf[k];
    }
  }
  return 0;
}

/* the checks of a rigid-body vehicle's bodies and axles */
static int check_rigid(const gdr_vehicle *v, int nbodies, const gdr_body_spec *bodies,
                       int naxles, const gdr_axle_spec *axles)
{
  GDR_CHECK(nbodies == 1 || nbodies == 2, GDR_ERR_ARG, "vehicle %s: 1 or 2 bodies, got %d",
            v->name, nbodies);
  GDR_CHECK(naxles >= 2 && naxles <= GDR_VEH_MAXAXLE, GDR_ERR_ARG,
            "vehicle %s: 2..%d axles, got %d", v->name, GDR_VEH_MAXAXLE, naxles);
  for (int b = 0; b < nbodies; b++) {
    GDR_CHECK(bodies[b].mass > 0.0 && bodies[b].inertia > 0.0, GDR_ERR_ARG,
              "vehicle %s: body %d mass and pitch inertia must be positive, got %g kg, "
              "%g kg m2", v->name, b + 1, bodies[b].mass, bodies[b].inertia);
  }
  for (int a = 0; a < naxles; a++) {
    const gdr_axle_spec *s = &axles[a];
    GDR_CHECK(s->body >= 0 && s->body < nbodies, GDR_ERR_ARG,
              "vehicle %s: axle %d on body %d, which does not exist", v->name, a + 1,
              s->body + 1);
    GDR_CHECK(s->m_u > 0.0, GDR_ERR_ARG, "vehicle %s: axle %d unsprung mass must be positive, "
              "got %g kg", v->name, a + 1, s->m_u);
    GDR_CHECK(s->ks > 0.0 && s->kt > 0.0, GDR_ERR_ARG,
              "vehicle %s: axle %d suspension and tyre stiffness must be positive, got %g, "
              "%g N/m", v->name, a + 1, s->ks, s->kt);
    GDR_CHECK(s->cs >= 0.0 && s->ct >= 0.0, GDR_ERR_ARG,
              "vehicle %s: axle %d damping must not be negative, got %g, %g N s/m", v->name,
              a + 1, s->cs, s->ct);
    GDR_CHECK(s->offset >= 0.0 && (a == 0 || s->offset >= axles[a - 1].offset), GDR_ERR_ARG,
              "vehicle %s: axle %d offset %g m: axles are listed front to rear, offsets >= 0",
              v->name, a + 1, s->offset);
  }
  return 0;
}

int gdr_vehicle_rigid_bodies(const char *name, int nbodies, const gdr_body_spec *bodies,
                             double kingpin, int naxles, const gdr_axle_spec *axles,
                             gdr_vehicle *v)
{
  memset(v, 0, sizeof *v);
  set_name(v, name);
  GDR_CALL(check_rigid(v, nbodies, bodies, naxles, axles));
  /* full DOFs: z_b, theta_b per body, then one unsprung mass per axle */
  int nf = 2 * nbodies + naxles;
  double Mf[NF_MAX * NF_MAX] = {0}, Cf[NF_MAX * NF_MAX] = {0}, Kf[NF_MAX * NF_MAX] = {0};
  double gf[NF_MAX] = {0};
  for (int b = 0; b < nbodies; b++) {
    Mf[(2 * b) * nf + 2 * b] = bodies[b].mass;
    Mf[(2 * b + 1) * nf + 2 * b + 1] = bodies[b].inertia;
    gf[2 * b] = bodies[b].mass * GDR_GRAVITY;
  }
  for (int a = 0; a < naxles; a++) {
    const gdr_axle_spec *s = &axles[a];
    int u = 2 * nbodies + a;
    Mf[u * nf + u] = s->m_u;
    gf[u] = s->m_u * GDR_GRAVITY;
    double l[NF_MAX] = {0};
    l[2 * s->body] = 1.0;
    l[2 * s->body + 1] = s->offset - bodies[s->body].cg;
    l[u] = -1.0;
    add_outer(nf, Kf, l, s->ks);
    add_outer(nf, Cf, l, s->cs);
  }
  /* reduction y_full = T y_red: the trailer bounce follows from the kingpin condition
   * z1 + (kp - cg1) th1 = z0 + (kp - cg0) th0 */
  int nr = nbodies == 2 ? nf - 1 : nf;
  double T[NF_MAX * NF_MAX] = {0};
  if (nbodies == 1) {
    for (int i = 0; i < nf; i++) {
      T[i * nr + i] = 1.0;
    }
  } else {
    /* reduced order: z0, th0, th1, u... ; full order: z0, th0, z1, th1, u... */
    T[0 * nr + 0] = 1.0;
    T[1 * nr + 1] = 1.0;
    T[2 * nr + 0] = 1.0;
    T[2 * nr + 1] = kingpin - bodies[0].cg;
    T[2 * nr + 2] = -(kingpin - bodies[1].cg);
    T[3 * nr + 2] = 1.0;
    for (int a = 0; a < naxles; a++) {
      T[(4 + a) * nr + 3 + a] = 1.0;
    }
  }
  double gr[GDR_VEH_MAXDOF] = {0};
  GDR_CALL(reduce(v, nf, nr, T, Mf, Cf, Kf, gf, gr));
  v->naxles = naxles;
  for (int a = 0; a < naxles; a++) {
    v->axle_offset[a] = axles[a].offset - axles[0].offset;
    v->axle_dof[a] = nr - naxles + a;
    v->kt[a] = axles[a].kt;
    v->ct[a] = axles[a].ct;
  }
  v->length = v->axle_offset[naxles - 1];
  return static_loads(v, gr);
}

/* the roll parameters beyond the planar ones */
static int check_roll(const gdr_vehicle *v, int nbodies, int naxles, const gdr_roll_spec *r)
{
  GDR_CHECK(r->track > 0.0 && isfinite(r->track) && r->spring_track > 0.0 &&
                isfinite(r->spring_track),
            GDR_ERR_ARG, "vehicle %s: track and spring track must be positive, got %g, %g m",
            v->name, r->track, r->spring_track);
  for (int b = 0; b < nbodies; b++) {
    GDR_CHECK(r->roll_inertia[b] > 0.0 && isfinite(r->roll_inertia[b]), GDR_ERR_ARG,
              "vehicle %s: body %d roll inertia must be positive, got %g kg m2", v->name, b + 1,
              r->roll_inertia[b]);
    GDR_CHECK(fabs(r->cg_lateral[b]) < 0.5 * r->track, GDR_ERR_ARG,
              "vehicle %s: body %d centre of gravity %g m to the left lies outside the wheels "
              "(track %g m)", v->name, b + 1, r->cg_lateral[b], r->track);
  }
  for (int a = 0; a < naxles; a++) {
    const double *q = r->right[a];
    GDR_CHECK(q[0] > 0.0 && q[2] > 0.0 && q[1] >= 0.0 && q[3] >= 0.0 && isfinite(q[0] + q[1] +
                  q[2] + q[3]), GDR_ERR_ARG,
              "vehicle %s: axle %d right wheel: stiffnesses must be positive and dampings not "
              "negative, got ks %g, cs %g, kt %g, ct %g", v->name, a + 1, q[0], q[1], q[2], q[3]);
    GDR_CHECK(r->axle_roll[a] >= 0.0 && isfinite(r->axle_roll[a]), GDR_ERR_ARG,
              "vehicle %s: axle %d roll inertia must not be negative, got %g kg m2", v->name,
              a + 1, r->axle_roll[a]);
  }
  return 0;
}

/* Full-DOF matrices of a rolling vehicle: body b's bounce, pitch, roll at 3b .. 3b + 2, axle a's
 * left and right wheel ends at 3 nbodies + 2a, + 1. An axle's mass in wheel-end coordinates:
 * z_u = (u_L + u_R) / 2, phi_u = (u_L - u_R) / track, so m_u / 4 [1 1; 1 1] + J / track^2
 * [1 -1; -1 1]. The spring of a side at lateral e (+-spring_track / 2) joins the body's point
 * z_b + (x - cg) theta_b + (e - e_cg) phi_b to the axle's z_u + e phi_u. */
static void roll_matrices(int nbodies, const gdr_body_spec *bodies, int naxles,
                          const gdr_axle_spec *axles, const gdr_roll_spec *r, int nf, double *Mf,
                          double *Cf, double *Kf, double *gf)
{
  for (int b = 0; b < nbodies; b++) {
    Mf[(3 * b) * nf + 3 * b] = bodies[b].mass;
    Mf[(3 * b + 1) * nf + 3 * b + 1] = bodies[b].inertia;
    Mf[(3 * b + 2) * nf + 3 * b + 2] = r->roll_inertia[b];
    gf[3 * b] = bodies[b].mass * GDR_GRAVITY;
  }
  const double T = r->track;
  for (int a = 0; a < naxles; a++) {
    const gdr_axle_spec *s = &axles[a];
    int uL = 3 * nbodies + 2 * a, uR = uL + 1, b = s->body;
    double J = r->axle_roll[a] > 0.0 ? r->axle_roll[a] : 0.25 * s->m_u * T * T;
    double mu4 = 0.25 * s->m_u, jt = J / (T * T);
    Mf[uL * nf + uL] += mu4 + jt;
    Mf[uR * nf + uR] += mu4 + jt;
    Mf[uL * nf + uR] += mu4 - jt;
    Mf[uR * nf + uL] += mu4 - jt;
    gf[uL] += 0.5 * s->m_u * GDR_GRAVITY;
    gf[uR] += 0.5 * s->m_u * GDR_GRAVITY;
    for (int side = 0; side < 2; side++) {
      double e = (side == 0 ? 0.5 : -0.5) * r->spring_track, l[NF_MAX] = {0};
      l[3 * b] = 1.0;
      l[3 * b + 1] = s->offset - bodies[b].cg;
      l[3 * b + 2] = e - r->cg_lateral[b];
      l[uL] = -(0.5 + e / T);
      l[uR] = -(0.5 - e / T);
      add_outer(nf, Kf, l, side == 0 ? s->ks : r->right[a][0]);
      add_outer(nf, Cf, l, side == 0 ? s->cs : r->right[a][1]);
    }
  }
}

int gdr_vehicle_rigid_bodies_roll(const char *name, int nbodies, const gdr_body_spec *bodies,
                                  double kingpin, int naxles, const gdr_axle_spec *axles,
                                  const gdr_roll_spec *roll, gdr_vehicle *v)
{
  memset(v, 0, sizeof *v);
  set_name(v, name);
  GDR_CALL(check_rigid(v, nbodies, bodies, naxles, axles));
  GDR_CALL(check_roll(v, nbodies, naxles, roll));
  int nf = 3 * nbodies + 2 * naxles;
  double Mf[NF_MAX * NF_MAX] = {0}, Cf[NF_MAX * NF_MAX] = {0}, Kf[NF_MAX * NF_MAX] = {0};
  double gf[NF_MAX] = {0};
  roll_matrices(nbodies, bodies, naxles, axles, roll, nf, Mf, Cf, Kf, gf);
  /* the semitrailer's bounce and roll follow from the kingpin (on the centre line):
   * z1 - e1 phi1 + (kp - cg1) th1 = z0 - e0 phi0 + (kp - cg0) th0, phi1 = phi0; reduced order
   * z0, th0, phi0, th1, wheel ends */
  int nr = nbodies == 2 ? nf - 2 : nf;
  double T[NF_MAX * NF_MAX] = {0};
  if (nbodies == 1) {
    for (int i = 0; i < nf; i++) {
      T[i * nr + i] = 1.0;
    }
  } else {
    T[0 * nr + 0] = 1.0;
    T[1 * nr + 1] = 1.0;
    T[2 * nr + 2] = 1.0;
    T[3 * nr + 0] = 1.0;
    T[3 * nr + 1] = kingpin - bodies[0].cg;
    T[3 * nr + 2] = roll->cg_lateral[1] - roll->cg_lateral[0];
    T[3 * nr + 3] = -(kingpin - bodies[1].cg);
    T[4 * nr + 3] = 1.0;
    T[5 * nr + 2] = 1.0;
    for (int k = 0; k < 2 * naxles; k++) {
      T[(6 + k) * nr + 4 + k] = 1.0;
    }
  }
  double gr[GDR_VEH_MAXDOF] = {0};
  GDR_CALL(reduce(v, nf, nr, T, Mf, Cf, Kf, gf, gr));
  v->rolls = 1;
  v->naxles = 2 * naxles;
  for (int a = 0; a < naxles; a++) {
    for (int side = 0; side < 2; side++) {
      int w = 2 * a + side;
      v->axle_offset[w] = axles[a].offset - axles[0].offset;
      v->lateral[w] = (side == 0 ? 0.5 : -0.5) * roll->track;
      v->axle_dof[w] = nr - 2 * naxles + w;
      v->kt[w] = side == 0 ? axles[a].kt : roll->right[a][2];
      v->ct[w] = side == 0 ? axles[a].ct : roll->right[a][3];
    }
  }
  v->length = v->axle_offset[2 * naxles - 1];
  return static_loads(v, gr);
}

int gdr_vehicle_scale_mass(gdr_vehicle *v, double factor)
{
  GDR_CHECK(factor > 0.0 && isfinite(factor), GDR_ERR_ARG,
            "vehicle %s: mass factor must be positive, got %g", v->name, factor);
  for (int i = 0; i < v->ndof * v->ndof; i++) {
    v->M[i] *= factor;
  }
  for (int a = 0; a < v->naxles; a++) {
    v->static_load[a] *= factor;
  }
  v->mass_total *= factor;
  return 0;
}

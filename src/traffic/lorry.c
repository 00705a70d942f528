/* lorry.c — a lorry of a traffic stream as girder vehicles (vehicle.h): moving axle forces, or
 * pitching rigid bodies on suspended axles whose static axle loads are the lorry's.
 *
 * Why the suspension is scaled with the axle load: a body on three or more axles is statically
 * indeterminate, its axle loads set by the stiffnesses. With every axle's unsprung mass,
 * suspension and tyre in proportion to its static load W_a, every axle deflects by the same
 * amount under its load, so a body whose centre of gravity sits at the centroid of its sprung
 * loads stands level on its axles with exactly the loads W_a (and the kingpin load P of an
 * articulated lorry, chosen below, is carried the same way). */
#include "girder/traffic.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "girder/error.h"
#include "girder/units.h"

gdr_lorry_suspension gdr_lorry_suspension_default(void)
{
  gdr_lorry_suspension s;
  s.w_ref = (6000.0 + 1200.0) * GDR_GRAVITY;
  s.m_u = 1200.0;
  s.ks = 850e3;
  s.cs = 18e3;
  s.kt = 1400e3;
  s.ct = 2.8e3;
  s.overhang = 1.0;
  s.kingpin_ahead = 0.5;
  s.tractor_cg = 0.4;
  return s;
}

static int check_suspension(const gdr_lorry_suspension *s)
{
  GDR_CHECK(s->w_ref > 0.0 && s->m_u > 0.0 && s->m_u * GDR_GRAVITY < s->w_ref, GDR_ERR_ARG,
            "lorry: reference axle of %g N with an unsprung mass of %g kg: the unsprung weight "
            "must be positive and less than the axle load", s->w_ref, s->m_u);
  GDR_CHECK(s->ks > 0.0 && s->kt > 0.0 && s->cs >= 0.0 && s->ct >= 0.0, GDR_ERR_ARG,
            "lorry: suspension and tyre stiffness must be positive, damping not negative");
  GDR_CHECK(s->overhang >= 0.0 && s->kingpin_ahead >= 0.0 && s->tractor_cg > 0.0 &&
                s->tractor_cg < 1.0,
            GDR_ERR_ARG,
            "lorry: overhang (%g m) and kingpin offset (%g m) must not be negative, the "
            "tractor's centre of gravity fraction (%g) must be in (0, 1)", s->overhang,
            s->kingpin_ahead, s->tractor_cg);
  return 0;
}

/* Axle a of the lorry with its load-scaled suspension, on body b, at offset x. */
static gdr_axle_spec axle_spec(const gdr_lorry_suspension *s, double w, int b, double x)
{
  double r = w / s->w_ref;
  return (gdr_axle_spec){x, b, s->m_u * r, s->ks * r, s->cs * r, s->kt * r, s->ct * r};
}

/* Sprung load of an axle (its load less its unsprung weight) [N]. */
static double sprung(const gdr_lorry_suspension *s, double w)
{
  return w * (1.0 - s->m_u * GDR_GRAVITY / s->w_ref);
}

/* The bodies on their axles as a planar vehicle or (roll) one rolling on two wheels an axle,
 * each wheel half of its axle (GDR_LORRY_ROLL's constants) */
static int bodies_vehicle(const char *name, int nb, const gdr_body_spec *b, double kingpin, int na,
                          const gdr_axle_spec *ax, int roll, gdr_vehicle *v)
{
  if (!roll) {
    return gdr_vehicle_rigid_bodies(name, nb, b, kingpin, na, ax, v);
  }
  gdr_roll_spec r = {.track = GDR_LORRY_TRACK, .spring_track = GDR_LORRY_SPRING_TRACK};
  const double wh = GDR_LORRY_BODY_WIDTH * GDR_LORRY_BODY_WIDTH +
                    GDR_LORRY_BODY_HEIGHT * GDR_LORRY_BODY_HEIGHT;
  for (int k = 0; k < nb; k++) {
    r.roll_inertia[k] = b[k].mass * wh / 12.0;
  }
  gdr_axle_spec half[GDR_VEH_MAXAXLE];
  for (int a = 0; a < na; a++) {
    half[a] = ax[a];
    half[a].ks *= 0.5;
    half[a].cs *= 0.5;
    half[a].kt *= 0.5;
    half[a].ct *= 0.5;
    const double q[4] = {half[a].ks, half[a].cs, half[a].kt, half[a].ct};
    memcpy(r.right[a], q, sizeof q);
  }
  return gdr_vehicle_rigid_bodies_roll(name, nb, b, kingpin, na, half, &r, v);
}

/* One body on axles [a0, a1) of the lorry, offsets relative to axle a0. */
static int rigid_unit(const gdr_lorry *l, int a0, int a1, const gdr_lorry_suspension *s,
                      int roll, const char *name, gdr_vehicle *v)
{
  GDR_CHECK(a1 - a0 >= 2, GDR_ERR_ARG,
            "lorry %s: a body on %d axle cannot stand (a rigid body needs 2 or more)", l->name,
            a1 - a0);
  gdr_axle_spec ax[GDR_VEH_MAXAXLE];
  double sum = 0.0, mom = 0.0, x0 = l->offset[a0];
  for (int a = a0; a < a1; a++) {
    double x = l->offset[a] - x0, p = sprung(s, l->load[a]);
    ax[a - a0] = axle_spec(s, l->load[a], 0, x);
    sum += p;
    mom += p * x;
  }
  double m = sum / GDR_GRAVITY, len = l->offset[a1 - 1] - x0 + 2.0 * s->overhang;
  gdr_body_spec body = {m, m * len * len / 12.0, mom / sum};
  GDR_CALL(bodies_vehicle(name, 1, &body, 0.0, a1 - a0, ax, roll, v));
  return 0;
}

/* Tractor (axles [0, nfront)) and semitrailer on the kingpin. The kingpin sits kingpin_ahead
 * before the centroid of the tractor's rear axles; the tractor body's centre of gravity at
 * tractor_cg of the way to the kingpin fixes the kingpin load P from the tractor's moment
 * balance, P = S_T (x_T - c1) / (x_k - c1), S_T and x_T the tractor's sprung load and its
 * centroid. */
static int articulated_unit(const gdr_lorry *l, const gdr_lorry_suspension *s, int roll,
                            gdr_vehicle *v)
{
  int nf = l->nfront, n = l->naxles;
  GDR_CHECK(nf >= 2 && n - nf >= 1, GDR_ERR_ARG,
            "lorry %s: an articulated lorry needs 2 or more tractor axles and a trailer axle",
            l->name);
  double xr = 0.0;
  for (int a = 1; a < nf; a++) {
    xr += l->offset[a] / (nf - 1);
  }
  double xk = xr - s->kingpin_ahead, c1 = s->tractor_cg * xk;
  double st = 0.0, mt = 0.0, sr = 0.0, mr = 0.0;
  gdr_axle_spec ax[GDR_VEH_MAXAXLE];
  for (int a = 0; a < n; a++) {
    double p = sprung(s, l->load[a]);
    ax[a] = axle_spec(s, l->load[a], a < nf ? 0 : 1, l->offset[a]);
    if (a < nf) {
      st += p;
      mt += p * l->offset[a];
    } else {
      sr += p;
      mr += p * l->offset[a];
    }
  }
  double pk = st * (mt / st - c1) / (xk - c1);
  GDR_CHECK(xk > 0.0 && pk > 0.0 && pk < st, GDR_ERR_ARG,
            "lorry %s: with the kingpin %g m behind the front axle the tractor's loads give a "
            "kingpin load of %g N, not between 0 and %g N", l->name, xk, pk, st);
  double m1 = (st - pk) / GDR_GRAVITY, m2 = (pk + sr) / GDR_GRAVITY;
  double l1 = fmax(xk, l->offset[nf - 1]) + 2.0 * s->overhang;
  double l2 = l->offset[n - 1] - xk + 2.0 * s->overhang;
  gdr_body_spec b[2] = {{m1, m1 * l1 * l1 / 12.0, c1},
                        {m2, m2 * l2 * l2 / 12.0, (pk * xk + mr) / (pk + sr)}};
  GDR_CALL(bodies_vehicle(l->name, 2, b, xk, n, ax, roll, v));
  return 0;
}

static int dynamic_units(const gdr_lorry *l, const gdr_lorry_suspension *s, int roll,
                         gdr_lorry_units *u)
{
  GDR_CALL(check_suspension(s));
  u->offset[0] = 0.0;
  if (l->layout == GDR_LORRY_ARTICULATED) {
    u->n = 1;
    return articulated_unit(l, s, roll, &u->v[0]);
  }
  if (l->layout == GDR_LORRY_DRAWBAR) {
    char name[GDR_NAME_LEN];
    snprintf(name, sizeof name, "%.60s TRAILER", l->name);
    u->n = 2;
    u->offset[1] = l->offset[l->nfront];
    GDR_CALL(rigid_unit(l, 0, l->nfront, s, roll, l->name, &u->v[0]));
    return rigid_unit(l, l->nfront, l->naxles, s, roll, name, &u->v[1]);
  }
  GDR_CHECK(l->layout == GDR_LORRY_RIGID, GDR_ERR_ARG, "lorry %s: layout %d is unknown",
            l->name, l->layout);
  u->n = 1;
  return rigid_unit(l, 0, l->naxles, s, roll, l->name, &u->v[0]);
}

int gdr_lorry_vehicles(const gdr_lorry *l, int model, const gdr_lorry_suspension *s,
                       gdr_lorry_units *u)
{
  u->n = 0;
  GDR_CHECK(l->naxles >= 1 && l->naxles <= GDR_VEH_MAXAXLE, GDR_ERR_ARG,
            "lorry %s: %d axles, need 1 .. %d", l->name, l->naxles, GDR_VEH_MAXAXLE);
  if (model == GDR_LORRY_FORCES) {
    for (int a = 0; a < l->naxles; a++) {
      char name[GDR_NAME_LEN];
      snprintf(name, sizeof name, "%.60s AXLE %d", l->name, a + 1);
      GDR_CALL(gdr_vehicle_force(name, l->load[a], &u->v[a]));
      u->offset[a] = l->offset[a];
    }
    u->n = l->naxles;
    return 0;
  }
  GDR_CHECK(model == GDR_LORRY_DYNAMIC || model == GDR_LORRY_ROLL, GDR_ERR_ARG,
            "lorry %s: model %d is none of FORCES (0), DYNAMIC (1), ROLL (2)", l->name, model);
  gdr_lorry_suspension def = gdr_lorry_suspension_default();
  int rc = dynamic_units(l, s ? s : &def, model == GDR_LORRY_ROLL, u);
  if (rc < 0) {
    u->n = 0;
    return gdr_error_frame(rc, __func__, __FILE__, __LINE__);
  }
  return 0;
}

/* vehicle.h — linear vehicle models for vehicle–bridge interaction: a constant force, a sprung
 * mass, the quarter car of the source paper (Eqs. 4–6; REPRODUCTION.md), and rigid bodies
 * with pitch on several suspended axles (two-axle truck; tractor–semitrailer articulated at
 * the kingpin).
 *
 * Every model is reduced to the same form, so the VBI engine treats all alike:
 *   M y'' + C y' + K y = -sum_a e_{dof(a)} (F_a - W_a)
 * y: vehicle DOFs measured downwards from static equilibrium on a smooth rigid road (bounce [m],
 * pitch [rad] with positive pitch lowering points behind the body's centre of gravity);
 * F_a: contact force of axle a on the road (downwards, >= 0) [N];
 * W_a: its static value [N]; the tyre of axle a acts on DOF dof(a) (-1: a pure force, no tyre):
 *   F_a = W_a + kt_a (y_dof - w + r) + ct_a d/dt (y_dof - w + r),
 * w the bridge deflection (downwards) and r the road elevation (upwards) under the axle. */
#ifndef GIRDER_VEHICLE_H
#define GIRDER_VEHICLE_H

#include "girder/model.h" /* GDR_NAME_LEN */
#include "girder/units.h" /* GDR_GRAVITY */

#define GDR_VEH_MAXDOF 20  /* most DOFs of one vehicle */
#define GDR_VEH_MAXAXLE 8  /* most axles of one vehicle */
#define GDR_VEH_MAXWHEEL (2 * GDR_VEH_MAXAXLE) /* most contacts: both wheels of every axle */

enum gdr_vehicle_type {
  GDR_VEH_FORCE = 0,        /* constant downward force, no DOF */
  GDR_VEH_SPRUNG_MASS = 1,  /* one mass on a spring-damper standing on the road */
  GDR_VEH_QUARTER_CAR = 2,  /* sprung + unsprung mass, suspension and tyre (paper Eqs. 4-6) */
  GDR_VEH_RIGID_BODIES = 3  /* 1 or 2 pitching bodies (2 = articulated) on suspended axles */
};

typedef struct gdr_vehicle {
  char name[GDR_NAME_LEN];             /* deck name, upper-cased [-] */
  int type;                            /* enum gdr_vehicle_type [-] */
  int ndof;                            /* DOFs [-] */
  double M[GDR_VEH_MAXDOF * GDR_VEH_MAXDOF]; /* mass matrix, row-major [kg | kg m | kg m^2] */
  double C[GDR_VEH_MAXDOF * GDR_VEH_MAXDOF]; /* damping matrix without tyres [N s/m ...] */
  double K[GDR_VEH_MAXDOF * GDR_VEH_MAXDOF]; /* stiffness matrix without tyres [N/m ...] */
  /* Contacts with the road: one per axle, or for a vehicle that rolls (rolls = 1) one per
   * wheel, the left and then the right wheel of each axle (left of the direction of travel). */
  int naxles;                           /* contacts [-] */
  int rolls;                            /* 1: 3-D vehicle with roll, two wheels an axle [-] */
  double axle_offset[GDR_VEH_MAXWHEEL]; /* distance behind the front axle [m] */
  double lateral[GDR_VEH_MAXWHEEL];     /* offset to the left of the centre line (0 planar) [m] */
  int axle_dof[GDR_VEH_MAXWHEEL];       /* DOF the tyre acts on, -1 for a pure force [-] */
  double kt[GDR_VEH_MAXWHEEL];          /* tyre stiffness [N/m] */
  double ct[GDR_VEH_MAXWHEEL];          /* tyre damping [N s/m] */
  double static_load[GDR_VEH_MAXWHEEL]; /* W_a, static contact force on a smooth rigid road [N] */
  double mass_total;                   /* gross mass (static loads / g) [kg] */
  double length;                       /* distance front to last axle [m] */
} gdr_vehicle;

/* Axle of a rigid-body vehicle (gdr_vehicle_rigid_bodies). */
typedef struct gdr_axle_spec {
  double offset;   /* distance behind the front axle [m] */
  int body;        /* 0 = first body (tractor), 1 = second (semitrailer) [-] */
  double m_u;      /* unsprung mass [kg] */
  double ks, cs;   /* suspension stiffness [N/m] and damping [N s/m] */
  double kt, ct;   /* tyre stiffness [N/m] and damping [N s/m] */
} gdr_axle_spec;

/* Pitching body of a rigid-body vehicle. */
typedef struct gdr_body_spec {
  double mass;     /* body (sprung) mass [kg] */
  double inertia;  /* pitch moment of inertia about its centre of gravity [kg m^2] */
  double cg;       /* centre of gravity behind the front axle [m] */
} gdr_body_spec;

/* Builders: each fills *v (name copied, upper-cased) and computes the static axle loads.
 * GDR_ERR_ARG names the offending value (negative mass, stiffness or damping, ...). */
int gdr_vehicle_force(const char *name, double force, gdr_vehicle *v);
int gdr_vehicle_sprung_mass(const char *name, double m, double k, double c, gdr_vehicle *v);
int gdr_vehicle_quarter_car(const char *name, double m_s, double m_u, double ks, double cs,
                            double kt, double ct, gdr_vehicle *v);
/* nbodies = 1: one body on naxles axles (two-axle truck: naxles = 2).
 * nbodies = 2: tractor (bodies[0]) and semitrailer (bodies[1]) joined at the kingpin, a
 * hinge free in pitch that carries vertical force; kingpin = its distance behind the front
 * axle [m]. The kingpin constraint is eliminated exactly (no penalty spring). */
int gdr_vehicle_rigid_bodies(const char *name, int nbodies, const gdr_body_spec *bodies,
                             double kingpin, int naxles, const gdr_axle_spec *axles,
                             gdr_vehicle *v);

/* Roll of a rigid-body vehicle (gdr_vehicle_rigid_bodies_roll): each axle a rigid beam with a
 * wheel at either end, track apart, hung from its body by a spring and damper at either side,
 * spring_track apart; each body rolls about the longitudinal axis through its centre of gravity.
 * The axle's ks, cs, kt, ct (gdr_axle_spec) are its left wheel's, right[a] its right wheel's
 * (per wheel: an axle's bounce stiffness is the sum of its sides'). The kingpin of an
 * articulated vehicle is a hinge in pitch only: the fifth wheel carries roll moment, so
 * tractor and semitrailer roll together. Gravity acts at the centres of gravity (no term in the
 * roll angle: the linear model about the static state has no pendulum stiffness). */
typedef struct gdr_roll_spec {
  double track;                      /* tyre track, centre to centre of the wheels [m] */
  double spring_track;               /* distance between the springs [m] */
  double roll_inertia[2];            /* each body's, about its axis through the CG [kg m^2] */
  double cg_lateral[2];              /* each body's CG to the left of the centre line [m] */
  double axle_roll[GDR_VEH_MAXAXLE]; /* each axle's roll inertia about its centre [kg m^2] */
  double right[GDR_VEH_MAXAXLE][4];  /* right wheel's ks [N/m], cs [N s/m], kt [N/m], ct */
} gdr_roll_spec;

/* The vehicle of gdr_vehicle_rigid_bodies with roll: DOFs bounce, pitch and roll of each body
 * (the semitrailer's bounce and roll eliminated at the kingpin) and the vertical displacement of
 * each wheel end of every axle; contacts the wheels, left then right of each axle, at +-track/2
 * (lateral[]). With right[a] equal to the left wheel's values, those values each half of the
 * planar axle's, and the tracks under both wheels equal, it moves as the planar vehicle with
 * every axle force split in halves. */
int gdr_vehicle_rigid_bodies_roll(const char *name, int nbodies, const gdr_body_spec *bodies,
                                  double kingpin, int naxles, const gdr_axle_spec *axles,
                                  const gdr_roll_spec *roll, gdr_vehicle *v);

/* The distance between the wheels of a vehicle that rolls [m], 0 for a planar one. */
static inline double gdr_vehicle_track(const gdr_vehicle *v)
{
  return v->rolls ? v->lateral[0] - v->lateral[1] : 0.0;
}

/* Scale every mass (and hence the static loads) by factor > 0 (sweeps over vehicle mass). */
int gdr_vehicle_scale_mass(gdr_vehicle *v, double factor);

#endif

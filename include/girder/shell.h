/* shell.h — 4-node flat shell element kernels S4R and S4 (6 DOF per node).
 *
 * Element matrices are 24 x 24, row-major, global frame, DOF order per node
 * ux uy uz rx ry rz, nodes in element order. Kernels never allocate and never print; the
 * caller passes the workspace-free fixed-size arrays below.
 *
 * Formulation (see src/shell.c for references):
 *   local frame: e3 = normal of the diagonals' cross product, e1 = projection of global X onto
 *   the element plane (global Z when X is within 0.1 deg of the normal; Abaqus' default shell
 *   directions), e2 = e3 x e1. Nodes are projected to the mean plane; the out-of-plane node
 *   offsets are bridged by rigid links (warping correction, MacNeal 1978).
 *   membrane: S4 = 2x2 Gauss with Wilson/Taylor incompatible modes (no in-plane bending
 *   locking); S4R = one-point quadrature + hourglass stiffness on the two membrane hourglass
 *   modes, its magnitude the S4 membrane energy of those modes on the element's centre
 *   parallelogram (Belytschko-Bindeman assumed-strain stabilisation): S4R = S4 exactly on
 *   parallelograms, simpler on distorted elements.
 *   bending: S4 = 2x2 Gauss; S4R = one-point + hourglass stiffness of the two rotation
 *   hourglass modes taken from the 2x2 bending energy of the centre parallelogram.
 *   transverse shear: MITC4 assumed covariant strains tied at the edge midpoints (Bathe and
 *   Dvorkin 1985) for both, so thin shells do not lock.
 *   drilling: penalty alpha_d G t / 2 * integral (rz - omega)^2 dA at the 2x2 Gauss points, rz
 *   bilinear from the nodes and omega = (dv/dx - du/dy) / 2 from the compatible and the
 *   incompatible in-plane displacements, condensed with the incompatible modes (Hughes and
 *   Brezzi, CMAME 72 (1989) 105-121, with gamma = alpha_d G). Pure in-plane bending leaves
 *   rz - omega = 0, so the penalty does not stiffen it; alpha_d is gdr_controls.drill
 *   (default 1). S4R takes the same drilling term (the part it adds to the S4 in-plane
 *   matrix).
 *   offset (gdr_shell_props.offset): the element is formed on the mid-surface, z0 = -offset t
 *   along e3 from the nodes, and joined to the nodes by rigid links along e3 (u_mid = u + theta
 *   x z0 e3), for stiffness and mass alike: the offset shell's own matrices, exact. Stresses
 *   come from the mid-surface strains, so top and bottom are the shell's true faces; section
 *   forces are about the mid-surface. */
#ifndef GIRDER_SHELL_H
#define GIRDER_SHELL_H

#include "girder/model.h"

#define GDR_SHELL_NDOF 24     /* DOF of a 4-node shell (S4R, S4) */
#define GDR_SHELL_MAXDOF 48   /* DOF of the largest shell element (S8R: 8 nodes x 6) */
#define GDR_SHEAR_CORRECTION (5.0 / 6.0) /* Reissner-Mindlin shear correction factor [-] */

typedef struct gdr_shell_props {
  double E;         /* Young's modulus [Pa] */
  double nu;        /* Poisson's ratio [-] */
  double t;         /* thickness [m] */
  double rho;       /* density [kg/m^3] */
  double drill;     /* drilling penalty factor alpha_d of S4 / S4R (S3: unused) [-] */
  double hourglass; /* S4R hourglass stiffness scale [-] (1 = calibrated value) */
  double offset;    /* reference surface (the nodes) to mid-surface, as a fraction of t: the
                       mid-surface lies at z0 = -offset t along the normal (*SHELL SECTION,
                       OFFSET=: SPOS = 0.5, SNEG = -0.5, 0 = the mid-surface) [-] */
  unsigned straight; /* S3 only: bit k keeps the edge from node k to node k + 1 straight (no
                        drilling bulge), set where an S4 / S4R shares the edge (shell3.h) */
} gdr_shell_props;

/* Local frame and projected flat geometry of one element. */
typedef struct gdr_shell_geom {
  double e[3][3];  /* rows: local axes e1, e2, e3 in global components [-] */
  double xc[3];    /* centroid of the four nodes [m] */
  double xl[4][2]; /* node coordinates projected on the mean plane, local axes [m] */
  double zoff[4];  /* node offsets from the mean plane along e3 (warping) [m] */
  double area;     /* area of the projected element [m^2] */
  double warp;     /* max |zoff| / sqrt(area): warping measure [-] */
} gdr_shell_geom;

/* Strains at the element centre in the local frame. */
typedef struct gdr_shell_strain {
  double eps[3];   /* membrane exx eyy gxy [-] */
  double kappa[3]; /* curvatures kxx kyy kxy [1/m]: strain at z = eps + z kappa */
  double gamma[2]; /* transverse shear gxz gyz [-] */
} gdr_shell_strain;

/* Build the local frame of the element with node coordinates X (4 x 3, global).
 * Returns GDR_ERR_ELEMENT for a degenerate, collapsed or non-convex element (the message
 * names no element: the caller adds which one). */
int gdr_shell_geom_build(const double X[4][3], gdr_shell_geom *g);

/* Element stiffness K (24 x 24, global frame). type = enum gdr_elem_type. The entry points
 * below (stiffness, mass, area and pressure weights, stress) take every shell type, X holding
 * gdr_elem_nnodes(type) rows: for GDR_ELEM_S3 the triangle's 18 x 18 matrices and 3 weights
 * (shell3.h), for GDR_ELEM_S8R the 48 x 48 matrices and 8 weights (shell8.h). */
int gdr_shell_stiffness(int type, const double X[][3], const gdr_shell_props *p, double *K);

/* Element mass M (24 x 24, global frame): consistent (2x2 Gauss, translational rho t N N
 * and rotary rho t^3/12 N N for all three rotations) or lumped (row sums). */
int gdr_shell_mass(int type, const double X[][3], const gdr_shell_props *p, int lumped,
                   double *M);

/* Nodal weights w_i = integral of N_i dA over the element [m^2] and the unit normal e3 of a
 * flat element (S4R, S4, S3; GDR_ERR_ARG for an S8R). */
int gdr_shell_area_weights(int type, const double X[][3], double w[4], double normal[3]);

/* The same for every shell type, with the unit normal at each node (e3 of a flat element at
 * every node; an S8R's nodal directors). */
int gdr_shell_node_weights(int type, const double X[][3], double w[GDR_ELEM_MAXNODES],
                           double normal[GDR_ELEM_MAXNODES][3]);

/* Consistent nodal loads of a unit pressure along the surface normal [m^2]: W_i = integral
 * N_i n dA (w_i e3 on a flat element). */
int gdr_shell_pressure_weights(int type, const double X[][3], double Wp[GDR_ELEM_MAXNODES][3]);

/* Centre strains of the element for global nodal displacements ue (24); S4R / S4 only (S3 and
 * S8R: GDR_ERR_ARG, their strains need the section: gdr_shell3_strain, gdr_shell8_strain). */
int gdr_shell_strain_at_centre(int type, const double X[4][3], const double *ue,
                               gdr_shell_strain *s);

/* Stress recovery at the centre: global-frame stress tensors (XX YY ZZ XY YZ XZ) at top
 * (z = +t/2 along e3), mid and bottom; transverse shear appears at mid only, as the peak of
 * the parabolic distribution 1.5 q / t. Section forces in the element frame:
 * n11 n22 n12 [N/m], m11 m22 m12 [N m/m] (m = integral sigma z dz), q1 q2 [N/m]. */
int gdr_shell_stress(int type, const double X[][3], const gdr_shell_props *p,
                     const double *ue, double stress[3][6], double section[8]);

/* The operator of gdr_shell_stress: op[d] = the stresses for the unit displacement of element
 * DOF d, d < 6 gdr_elem_nnodes(type) (the same values, bit for bit; an S8R's geometry is
 * evaluated once for all 48). */
int gdr_shell_stress_operator(int type, const double X[][3], const gdr_shell_props *p,
                              double op[GDR_SHELL_MAXDOF][3][6]);

/* von Mises equivalent of a symmetric tensor (XX YY ZZ XY YZ XZ). */
double gdr_mises(const double s[6]);

#endif

/* shell8.h — S8R: the 8-node curved shell with reduced (2x2) integration and transverse shear
 * (6 DOF per node). A kernel: the deck reader and the assembly do not use it yet.
 *
 * Element matrices are 48 x 48, row-major, global frame, DOF order ux uy uz rx ry rz per node.
 * Node order (Abaqus S8R): corners 1-4 counter-clockwise about the normal, then the midside
 * nodes 5 = 1-2, 6 = 2-3, 7 = 3-4, 8 = 4-1. Kernels never allocate and never print. Properties
 * are the S4's (gdr_shell_props: E, nu, t, rho, drill, offset; hourglass is unused).
 *
 * Formulation (the degenerated shell of Ahmad, Irons & Zienkiewicz, IJNME 2 (1970) 419-451,
 * in resultant form):
 *   geometry: x(xi, eta, z) = sum N_i (X_i + z V_i), N_i the 8-node serendipity functions, V_i
 *   the unit normal of the quadratic surface at node i (x,xi x x,eta there), z the distance
 *   from the mid-surface along the director.
 *   kinematics: u = sum N_i (u_i + z theta_i x V_i) with the global nodal rotations theta_i
 *   (the rotation about V_i moves nothing). The displacement gradient grad u = A J^-1 (A, J
 *   the derivatives of u and x with respect to xi, eta, z) is expanded to first order in z,
 *   grad u = G0 + z G1, G0 = A0 J0^-1, G1 = (A1 - G0 J1) J0^-1: exact for rigid motions of a
 *   curved element. In the frame of the point (el_shell_frame of the surface normal) the
 *   in-plane strains are eps + z kappa, the transverse shear strains those of G0; plane
 *   stress.
 *   section: integrated exactly through the thickness (z over -+ t/2): t C, t^3/12 C and the
 *   shear 5/6 G t.
 *   offset: the nodes lie on the reference surface, the mid-surface at z0 = -offset t along
 *   the directors V_i of the reference surface; the element is formed on the mid-surface
 *   nodes X_i + z0 V_i and carried by rigid links along V_i (u_mid = u + theta x z0 V_i),
 *   stiffness and mass alike, as the S4 does. On a flat element this equals the section
 *   integrated about the reference surface (B = t z0 C, D = (t^3/12 + t z0^2) C) exactly;
 *   on a curved one the mid-surface keeps its own area and curvature.
 *   quadrature: 2x2 Gauss in-plane (reduced) for membrane, bending and shear; a single
 *   element keeps spurious zero-energy modes of the reduced 8-node rule (one when flat, the
 *   known rotation mode of the 8-node Mindlin plate; two when curved, that and a drilling /
 *   tangential mode), which do not communicate: meshes of 2x1 and 2x2 elements have exactly
 *   six zero eigenvalues. Limits of the
 *   reduced serendipity element, measured (tests/element/test_shell8.c): the constant-
 *   curvature patch is exact only on parallelograms (a quadratic w needs an affine map), and
 *   thin clamped plates converge slowly (t/a = 0.001: 0.31, 0.65, 0.99 of Kirchhoff on 4x4,
 *   8x8, 16x16 elements; 0.9945 at 8x8 for t/a = 0.01).
 *   drilling: a penalty kd / 2 * integral (theta . n - omega)^2 dA at the 3x3 Gauss points,
 *   theta = sum N_i theta_i, n the surface normal, omega = (e2 . G0 e1 - e1 . G0 e2) / 2 the
 *   in-plane rotation of the mid-surface (Hughes & Brezzi, CMAME 72 (1989) 105-121), with
 *   kd = GDR_SHELL8_DRILL alpha_d G t (the S4's penalty): zero for every rigid motion and for
 *   in-plane fields whose rotation the nodes carry. The drilling rotations' own modes (their
 *   rotary inertia on the penalty) lie near sqrt(12 kd / (rho t^3)): with kd = G t far above
 *   a deck's structural modes (a smaller penalty put a band of them among the first modes of
 *   a thick slab).
 *   mass: consistent, 3x3 Gauss: rho t N_i N_j on the translations and rho t^3/12 N_i N_j on
 *   all three rotations (the S4 choice); lumped: HRZ (Hinton, Rock & Zienkiewicz, Earthq. Eng.
 *   Struct. Dyn. 4 (1976) 245-249), the consistent diagonal scaled to the element's total
 *   mass and rotary inertia (all positive, unlike the row sums of the serendipity element).
 *   With an offset the mid-surface element's mass, carried by the same rigid links.
 *   stress recovery: at the element centre, in the frame e1 = global X projected on the
 *   tangent plane (global Z when X is within 0.1 deg of the normal), e3 = the normal;
 *   membrane strain and curvature at the centre, transverse shear the mean of the four 2x2
 *   points (where the reduced rule samples it; between them the compatible shear of a thin
 *   shell oscillates). */
#ifndef GIRDER_SHELL8_H
#define GIRDER_SHELL8_H

#include "girder/shell.h"

#define GDR_SHELL8_NDOF 48
#define GDR_SHELL8_DRILL 1.0 /* drilling penalty kd = GDR_SHELL8_DRILL alpha_d G t [-] */

/* Element stiffness K (48 x 48) for the nodes on the reference surface (p->offset as for the
 * S4: a fraction of t, SPOS = 0.5, SNEG = -0.5, 0 = the mid-surface). GDR_ERR_ELEMENT for a
 * degenerate element (collapsed, folded, or a non-positive Jacobian, of the reference or of
 * the mid-surface). */
int gdr_shell8_stiffness(const double X[8][3], const gdr_shell_props *p, double *K);

/* Element mass M (48 x 48): consistent (lumped = 0) or HRZ lumped (lumped != 0; with an
 * offset the rigid links couple each node's translations and rotations: node-block
 * diagonal). */
int gdr_shell8_mass(const double X[8][3], const gdr_shell_props *p, int lumped, double *M);

/* Consistent nodal weights w_i = integral N_i dA (negative at the corners of the serendipity
 * element: a uniform pressure gives corner loads of the opposite sign) and the unit nodal
 * directors V_i. */
int gdr_shell8_area_weights(const double X[8][3], double w[8], double normal[8][3]);

/* Consistent load of a unit pressure along the surface normal: W_i = integral N_i n dA [m^2]
 * (3x3 Gauss, the normal of each point; on a curved element not w_i V_i). */
int gdr_shell8_pressure_weights(const double X[8][3], double W[8][3]);

/* Mid-surface strains at the centre (xi = eta = 0) of the mid-surface element in its centre
 * frame: membrane and curvature at the centre, transverse shear the mean of the 2x2 points'
 * (each point's shear vector projected on the centre frame), for global nodal displacements
 * ue (48) at the nodes (carried to the mid-surface by the offset's links). */
int gdr_shell8_strain(const double X[8][3], const gdr_shell_props *p, const double *ue,
                      gdr_shell_strain *s);

/* Stress recovery at the centre as gdr_shell_stress: global tensors (XX YY ZZ XY YZ XZ) at the
 * top (z0 + t/2), middle (z0) and bottom (z0 - t/2) faces, transverse shear at the middle only
 * (the parabolic peak 1.5 q / t); section forces n11 n22 n12, m11 m22 m12, q1 q2 in the centre
 * frame about the mid-surface. */
int gdr_shell8_stress(const double X[8][3], const gdr_shell_props *p, const double *ue,
                      double stress[3][6], double section[8]);

/* The stress recovery's operator: op[d] = the stresses of gdr_shell8_stress for the unit
 * displacement of element DOF d (the same values, bit for bit), the element's geometry and
 * strain rows evaluated once instead of once per DOF. */
int gdr_shell8_stress_operator(const double X[8][3], const gdr_shell_props *p,
                               double op[GDR_SHELL8_NDOF][3][6]);

#endif

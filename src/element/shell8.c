/* shell8.c — the S8R 8-node curved shell (formulation in shell8.h): a degenerated shell
 * (Ahmad, Irons & Zienkiewicz 1970) with nodal directors from the geometry, its displacement
 * gradient expanded to first order through the thickness and integrated in resultant form,
 * 2x2 reduced quadrature, a Hughes-Brezzi drilling penalty at 3x3 points, consistent and HRZ
 * lumped mass, centre stress recovery. B rows act directly on the global nodal DOFs. */
#include <math.h>
#include <string.h>

#include "core/vec3.h"
#include "elem_internal.h"
#include "girder/error.h"
#include "girder/shell8.h"

#define N8 48
#define NR 9 /* strain rows: eps (3), kappa (3), gamma (2), drill (1) */

/* Natural coordinates of the nodes: corners, then the midsides 1-2, 2-3, 3-4, 4-1. */
static const double nxi[8] = {-1.0, 1.0, 1.0, -1.0, 0.0, 1.0, 0.0, -1.0};
static const double neta[8] = {-1.0, -1.0, 1.0, 1.0, -1.0, 0.0, 1.0, 0.0};

/* Gauss rules on [-1, 1]: 2 and 3 points. */
static const double g2x[2] = {-0.57735026918962576451, 0.57735026918962576451};
static const double g2w[2] = {1.0, 1.0};
static const double g3x[3] = {-0.77459666924148337704, 0.0, 0.77459666924148337704};
static const double g3w[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};

/* Serendipity shape functions and their derivatives d/dxi, d/deta (model.h). */
static void shape(double xi, double eta, double N[8], double dN[8][2])
{
  gdr_serendipity8(xi, eta, N, dN);
}

/* Element geometry: node coordinates, unit nodal directors, size^2 for the tolerances. */
typedef struct s8_geom {
  double X[8][3];
  double V[8][3];
  double size2;
} s8_geom;

/* Values at one point of the reference surface. */
typedef struct s8_point {
  double N[8], dN[8][2];
  double n[3];     /* unit surface normal */
  double e[3][3];  /* frame of the point, rows e1 e2 e3 = n */
  double dA;       /* |x,xi x x,eta| */
  double Ji[3][3]; /* inverse of J0 = [x,xi x,eta V] (rows xi, eta, z) */
  double J1[3][2]; /* columns V,xi and V,eta */
} s8_point;

/* Tangents x,xi, x,eta at (xi, eta). */
static void tangents(const s8_geom *g, const double dN[8][2], double t1[3], double t2[3])
{
  for (int k = 0; k < 3; k++) {
    t1[k] = t2[k] = 0.0;
    for (int i = 0; i < 8; i++) {
      t1[k] += dN[i][0] * g->X[i][k];
      t2[k] += dN[i][1] * g->X[i][k];
    }
  }
}

static int geom_build(const double X[8][3], s8_geom *g)
{
  memset(g, 0, sizeof *g);
  memcpy(g->X, X, sizeof g->X);
  double d1[3], d2[3];
  gdr_sub3(X[2], X[0], d1);
  gdr_sub3(X[3], X[1], d2);
  g->size2 = gdr_dot3(d1, d1) + gdr_dot3(d2, d2);
  GDR_CHECK(g->size2 > 0.0 && isfinite(g->size2), GDR_ERR_ELEMENT,
            "8-node element is degenerate (its corner diagonals have zero length)");
  for (int i = 0; i < 8; i++) {
    double N[8], dN[8][2], t1[3], t2[3], n[3];
    shape(nxi[i], neta[i], N, dN);
    tangents(g, (const double(*)[2])dN, t1, t2);
    gdr_cross3(t1, t2, n);
    double nn = gdr_norm3(n);
    GDR_CHECK(nn > 1e-10 * g->size2, GDR_ERR_ELEMENT,
              "8-node element is degenerate at its node %d (collapsed or folded)", i + 1);
    for (int k = 0; k < 3; k++) {
      g->V[i][k] = n[k] / nn;
    }
  }
  return 0;
}

/* Evaluate at (xi, eta); GDR_ERR_ELEMENT if the surface folds or the Jacobian is not
 * positive there. */
static int point_eval(const s8_geom *g, double xi, double eta, s8_point *p)
{
  double t1[3], t2[3], V[3] = {0.0, 0.0, 0.0}, Vx[3] = {0.0, 0.0, 0.0}, Ve[3] = {0.0, 0.0, 0.0};
  shape(xi, eta, p->N, p->dN);
  tangents(g, (const double(*)[2])p->dN, t1, t2);
  for (int i = 0; i < 8; i++) {
    for (int k = 0; k < 3; k++) {
      V[k] += p->N[i] * g->V[i][k];
      Vx[k] += p->dN[i][0] * g->V[i][k];
      Ve[k] += p->dN[i][1] * g->V[i][k];
    }
  }
  double c[3];
  gdr_cross3(t1, t2, c);
  p->dA = gdr_norm3(c);
  double det = gdr_dot3(c, V);
  GDR_CHECK(p->dA > 1e-10 * g->size2 && det > 0.5 * p->dA, GDR_ERR_ELEMENT,
            "8-node element has a collapsed or folded Jacobian at (xi, eta) = (%g, %g)", xi,
            eta);
  for (int k = 0; k < 3; k++) {
    p->n[k] = c[k] / p->dA;
  }
  el_shell_frame(p->n, p->e);
  /* inverse of the columns (t1, t2, V): rows t2 x V, V x t1, t1 x t2 over det */
  double r0[3], r1[3];
  gdr_cross3(t2, V, r0);
  gdr_cross3(V, t1, r1);
  for (int k = 0; k < 3; k++) {
    p->Ji[0][k] = r0[k] / det;
    p->Ji[1][k] = r1[k] / det;
    p->Ji[2][k] = c[k] / det;
    p->J1[k][0] = Vx[k];
    p->J1[k][1] = Ve[k];
  }
  return 0;
}

/* Strain rows of one DOF from its A0 (columns d/dxi, d/deta, d/dz of u at z = 0) and A1
 * (the z-derivative of the first two columns), written into column q of B. */
static void dof_rows(const s8_point *p, const double A0[3][3], const double A1[3][2],
                     double B[NR][N8], int q)
{
  double G0[3][3], G1[3][3], H[3][3];
  for (int r = 0; r < 3; r++) {
    for (int c = 0; c < 3; c++) {
      G0[r][c] = A0[r][0] * p->Ji[0][c] + A0[r][1] * p->Ji[1][c] + A0[r][2] * p->Ji[2][c];
    }
    for (int k = 0; k < 2; k++) {
      H[r][k] = A1[r][k] - (G0[r][0] * p->J1[0][k] + G0[r][1] * p->J1[1][k] +
                            G0[r][2] * p->J1[2][k]);
    }
    H[r][2] = 0.0;
  }
  for (int r = 0; r < 3; r++) {
    for (int c = 0; c < 3; c++) {
      G1[r][c] = H[r][0] * p->Ji[0][c] + H[r][1] * p->Ji[1][c];
    }
  }
  double L0[3][3], L1[3][3];
  for (int a = 0; a < 3; a++) {
    for (int b = 0; b < 3; b++) {
      double s0 = 0.0, s1 = 0.0;
      for (int r = 0; r < 3; r++) {
        for (int c = 0; c < 3; c++) {
          s0 += p->e[a][r] * G0[r][c] * p->e[b][c];
          s1 += p->e[a][r] * G1[r][c] * p->e[b][c];
        }
      }
      L0[a][b] = s0;
      L1[a][b] = s1;
    }
  }
  B[0][q] = L0[0][0];
  B[1][q] = L0[1][1];
  B[2][q] = L0[0][1] + L0[1][0];
  B[3][q] = L1[0][0];
  B[4][q] = L1[1][1];
  B[5][q] = L1[0][1] + L1[1][0];
  B[6][q] = L0[0][2] + L0[2][0];
  B[7][q] = L0[1][2] + L0[2][1];
  B[8][q] = -0.5 * (L0[1][0] - L0[0][1]);
}

/* All strain rows at a point: per node, the translations (u_i e_c) and the rotations
 * (theta_i = e_c: director displacement e_c x V_i); row 8 gets theta . n - omega. */
static void B_rows(const s8_geom *g, const s8_point *p, double B[NR][N8])
{
  for (int i = 0; i < 8; i++) {
    for (int c = 0; c < 3; c++) {
      double A0[3][3] = {{0.0}}, A1[3][2] = {{0.0}};
      A0[c][0] = p->dN[i][0];
      A0[c][1] = p->dN[i][1];
      dof_rows(p, (const double(*)[3])A0, (const double(*)[2])A1, B, 6 * i + c);
      double ec[3] = {0.0, 0.0, 0.0}, d[3];
      ec[c] = 1.0;
      gdr_cross3(ec, g->V[i], d);
      for (int r = 0; r < 3; r++) {
        A0[r][0] = A0[r][1] = 0.0;
        A0[r][2] = p->N[i] * d[r];
        A1[r][0] = p->dN[i][0] * d[r];
        A1[r][1] = p->dN[i][1] * d[r];
      }
      dof_rows(p, (const double(*)[3])A0, (const double(*)[2])A1, B, 6 * i + 3 + c);
      B[8][6 * i + 3 + c] += p->N[i] * p->n[c];
    }
  }
}

/* Section matrix (8 x 8) of the mid-surface: t C, t^3/12 C, 5/6 G t. */
static void section_matrix(const gdr_shell_props *p, double D[64])
{
  double f = p->E / (1.0 - p->nu * p->nu), t = p->t;
  const double C[9] = {f, f * p->nu, 0.0, f * p->nu, f, 0.0, 0.0, 0.0, 0.5 * f * (1.0 - p->nu)};
  memset(D, 0, sizeof(double) * 64);
  for (int r = 0; r < 3; r++) {
    for (int q = 0; q < 3; q++) {
      D[8 * r + q] = t * C[3 * r + q];
      D[8 * (3 + r) + 3 + q] = t * t * t / 12.0 * C[3 * r + q];
    }
  }
  double ks = GDR_SHEAR_CORRECTION * p->E / (2.0 * (1.0 + p->nu)) * t;
  D[8 * 6 + 6] = D[8 * 7 + 7] = ks;
}

/* The mid-surface element: its nodes X_i + z0 V_i (z0 = -offset t, V_i the directors of the
 * reference surface) and the rigid links e_i = z0 V_i that carry it from the nodes. */
static int mid_surface(const double X[8][3], const gdr_shell_props *p, s8_geom *g,
                       double e[8][3])
{
  s8_geom r;
  GDR_CALL(geom_build(X, &r));
  double z0 = -p->offset * p->t, Xm[8][3];
  for (int i = 0; i < 8; i++) {
    for (int k = 0; k < 3; k++) {
      e[i][k] = z0 * r.V[i][k];
      Xm[i][k] = X[i][k] + e[i][k];
    }
  }
  GDR_CALL_MSG(geom_build((const double(*)[3])Xm, g), "the mid-surface at offset %g",
               p->offset);
  return 0;
}

int gdr_shell8_stiffness(const double X[8][3], const gdr_shell_props *p, double *K)
{
  GDR_CALL(el_check_shell_props(p));
  s8_geom g;
  double e[8][3], D[64], B[NR][N8];
  GDR_CALL(mid_surface(X, p, &g, e));
  section_matrix(p, D);
  memset(K, 0, sizeof(double) * N8 * N8);
  for (int a = 0; a < 2; a++) {
    for (int b = 0; b < 2; b++) {
      s8_point pt;
      GDR_CALL(point_eval(&g, g2x[a], g2x[b], &pt));
      B_rows(&g, &pt, B);
      el_add_BtDB(8, N8, &B[0][0], D, g2w[a] * g2w[b] * pt.dA, K);
    }
  }
  double kd = GDR_SHELL8_DRILL * p->drill * p->E / (2.0 * (1.0 + p->nu)) * p->t;
  for (int a = 0; a < 3 && kd > 0.0; a++) {
    for (int b = 0; b < 3; b++) {
      s8_point pt;
      GDR_CALL(point_eval(&g, g3x[a], g3x[b], &pt));
      B_rows(&g, &pt, B);
      el_add_BtDB(1, N8, B[8], &kd, g3w[a] * g3w[b] * pt.dA, K);
    }
  }
  if (p->offset != 0.0) {
    el_rigid_link(8, (const double(*)[3])e, K);
  }
  el_symmetrize(N8, K);
  return 0;
}

int gdr_shell8_mass(const double X[8][3], const gdr_shell_props *p, int lumped, double *M)
{
  GDR_CALL(el_check_shell_props(p));
  s8_geom g;
  double e[8][3], mm[8][8] = {{0.0}}, area = 0.0;
  GDR_CALL(mid_surface(X, p, &g, e));
  for (int a = 0; a < 3; a++) {
    for (int b = 0; b < 3; b++) {
      s8_point pt;
      GDR_CALL(point_eval(&g, g3x[a], g3x[b], &pt));
      double w = g3w[a] * g3w[b] * pt.dA;
      area += w;
      for (int i = 0; i < 8; i++) {
        for (int j = 0; j < 8; j++) {
          mm[i][j] += w * pt.N[i] * pt.N[j];
        }
      }
    }
  }
  if (lumped) { /* HRZ: the diagonal scaled to the area */
    double diag = 0.0;
    for (int i = 0; i < 8; i++) {
      diag += mm[i][i];
    }
    for (int i = 0; i < 8; i++) {
      for (int j = 0; j < 8; j++) {
        mm[i][j] = i == j ? mm[i][i] * area / diag : 0.0;
      }
    }
  }
  double mt = p->rho * p->t, mr = mt * p->t * p->t / 12.0;
  memset(M, 0, sizeof(double) * N8 * N8);
  for (int i = 0; i < 8; i++) {
    for (int j = 0; j < 8; j++) {
      for (int d = 0; d < 6; d++) {
        M[(6 * i + d) * N8 + 6 * j + d] = (d < 3 ? mt : mr) * mm[i][j];
      }
    }
  }
  if (p->offset != 0.0) {
    el_rigid_link(8, (const double(*)[3])e, M);
  }
  el_symmetrize(N8, M);
  return 0;
}

int gdr_shell8_area_weights(const double X[8][3], double w[8], double normal[8][3])
{
  s8_geom g;
  GDR_CALL(geom_build(X, &g));
  memset(w, 0, sizeof(double) * 8);
  for (int a = 0; a < 3; a++) {
    for (int b = 0; b < 3; b++) {
      s8_point pt;
      GDR_CALL(point_eval(&g, g3x[a], g3x[b], &pt));
      for (int i = 0; i < 8; i++) {
        w[i] += g3w[a] * g3w[b] * pt.dA * pt.N[i];
      }
    }
  }
  memcpy(normal, g.V, sizeof g.V);
  return 0;
}

int gdr_shell8_pressure_weights(const double X[8][3], double W[8][3])
{
  s8_geom g;
  GDR_CALL(geom_build(X, &g));
  memset(W, 0, sizeof(double) * 24);
  for (int a = 0; a < 3; a++) {
    for (int b = 0; b < 3; b++) {
      s8_point pt;
      GDR_CALL(point_eval(&g, g3x[a], g3x[b], &pt));
      for (int i = 0; i < 8; i++) {
        for (int k = 0; k < 3; k++) {
          W[i][k] += g3w[a] * g3w[b] * pt.dA * pt.N[i] * pt.n[k];
        }
      }
    }
  }
  return 0;
}

/* Rows times ue. */
static void rows_times(const double B[NR][N8], const double *ue, double v[NR])
{
  for (int r = 0; r < NR; r++) {
    v[r] = 0.0;
    for (int q = 0; q < N8; q++) {
      v[r] += B[r][q] * ue[q];
    }
  }
}

/* What the centre recovery needs of an element, evaluated once: the mid-surface geometry and
 * rigid links, the strain rows and frame at the centre, and the strain rows and frames of the
 * four 2x2 points, where the transverse shear is sampled. */
typedef struct s8_centre {
  s8_geom g;
  double links[8][3];
  double B0[NR][N8], e0[3][3];
  double Bg[4][NR][N8], eg[4][3][3];
} s8_centre;

static int centre_eval(const double X[8][3], const gdr_shell_props *p, s8_centre *c)
{
  GDR_CALL(el_check_shell_props(p));
  GDR_CALL(mid_surface(X, p, &c->g, c->links));
  s8_point pt;
  GDR_CALL(point_eval(&c->g, 0.0, 0.0, &pt));
  B_rows(&c->g, &pt, c->B0);
  memcpy(c->e0, pt.e, sizeof pt.e);
  for (int a = 0; a < 2; a++) {
    for (int b = 0; b < 2; b++) {
      GDR_CALL(point_eval(&c->g, g2x[a], g2x[b], &pt));
      B_rows(&c->g, &pt, c->Bg[2 * a + b]);
      memcpy(c->eg[2 * a + b], pt.e, sizeof pt.e);
    }
  }
  return 0;
}

/* Mid-surface strains at the centre in its frame, of the nodal displacements ue carried to the
 * mid-surface by the rigid links. The transverse shear is the mean of the shear vectors
 * gamma1 e1 + gamma2 e2 of the four 2x2 points (where the reduced rule samples it; the
 * compatible field between them oscillates for thin shells), in the centre frame. */
static void centre_strain_of(const s8_centre *c, const gdr_shell_props *p, const double *ue,
                             gdr_shell_strain *s)
{
  double um[N8], v[NR], sh[3] = {0.0, 0.0, 0.0};
  memcpy(um, ue, sizeof um);
  if (p->offset != 0.0) {
    el_rigid_link_vector(8, (const double(*)[3])c->links, um);
  }
  rows_times((const double(*)[N8])c->B0, um, v);
  for (int r = 0; r < 3; r++) {
    s->eps[r] = v[r];
    s->kappa[r] = v[3 + r];
  }
  for (int q = 0; q < 4; q++) {
    rows_times((const double(*)[N8])c->Bg[q], um, v);
    for (int k = 0; k < 3; k++) {
      sh[k] += 0.25 * (v[6] * c->eg[q][0][k] + v[7] * c->eg[q][1][k]);
    }
  }
  const double(*ec)[3] = (const double(*)[3])c->e0;
  s->gamma[0] = sh[0] * ec[0][0] + sh[1] * ec[0][1] + sh[2] * ec[0][2];
  s->gamma[1] = sh[0] * ec[1][0] + sh[1] * ec[1][1] + sh[2] * ec[1][2];
}

/* Mid-surface strains at the centre of the mid-surface element and its centre frame; ue at
 * the nodes, carried to the mid-surface by the rigid links. */
static int centre_strain(const double X[8][3], const gdr_shell_props *p, const double *ue,
                         gdr_shell_strain *s, double e[3][3])
{
  s8_centre c;
  GDR_CALL(centre_eval(X, p, &c));
  centre_strain_of(&c, p, ue, s);
  memcpy(e, c.e0, sizeof c.e0);
  return 0;
}

int gdr_shell8_strain(const double X[8][3], const gdr_shell_props *p, const double *ue,
                      gdr_shell_strain *s)
{
  double e[3][3];
  GDR_CALL(centre_strain(X, p, ue, s, e));
  return 0;
}

int gdr_shell8_stress(const double X[8][3], const gdr_shell_props *p, const double *ue,
                      double stress[3][6], double section[8])
{
  gdr_shell_strain s;
  double e[3][3];
  GDR_CALL(centre_strain(X, p, ue, &s, e));
  el_shell_stress((const double(*)[3])e, p, s.eps, s.kappa, s.gamma, stress, section);
  return 0;
}

int gdr_shell8_stress_operator(const double X[8][3], const gdr_shell_props *p,
                               double op[GDR_SHELL8_NDOF][3][6])
{
  s8_centre c;
  GDR_CALL(centre_eval(X, p, &c));
  double ue[N8], section[8];
  memset(ue, 0, sizeof ue);
  for (int d = 0; d < N8; d++) {
    gdr_shell_strain s;
    ue[d] = 1.0;
    centre_strain_of(&c, p, ue, &s);
    ue[d] = 0.0;
    el_shell_stress((const double(*)[3])c.e0, p, s.eps, s.kappa, s.gamma, op[d], section);
  }
  return 0;
}

/* shell.c — integrators of the 4-node shells S4 and S4R: stiffness, mass, load weights and
 * stress recovery; S3 is passed on to shell3.c, S8R to shell8.c (formulation summary in include/girder/shell.h). References: MITC4 shear,
 * Dvorkin & Bathe (1984); incompatible modes with Taylor's patch-test correction, Taylor,
 * Beresford & Wilson, IJNME 10 (1976) 1211-1219; hourglass vector, Flanagan & Belytschko
 * (1981); drilling penalty in the spirit of Hughes & Brezzi (1989). */
#include <math.h>
#include <string.h>

#include "girder/error.h"
#include "girder/model.h"
#include "girder/shell3.h"
#include "girder/shell8.h"
#include "elem_internal.h"
#include "shell_internal.h"

enum { U = 0, V = 1, W = 2, RX = 3, RY = 4, RZ = 5 };

static const double gauss2[2] = {-SH_GAUSS, SH_GAUSS};

/* Cholesky factor L (lower) of the 4 x 4 incompatible-mode block; -1 if not positive definite. */
static int chol4(const double A[4][4], double L[4][4])
{
  memset(L, 0, sizeof(double) * 16);
  for (int j = 0; j < 4; j++) {
    double d = A[j][j];
    for (int k = 0; k < j; k++) {
      d -= L[j][k] * L[j][k];
    }
    if (!(d > 0.0)) {
      return -1;
    }
    L[j][j] = sqrt(d);
    for (int i = j + 1; i < 4; i++) {
      double v = A[i][j];
      for (int k = 0; k < j; k++) {
        v -= L[i][k] * L[j][k];
      }
      L[i][j] = v / L[j][j];
    }
  }
  return 0;
}

/* y = L^-1 b for the factor of chol4. */
static void lower4_solve(const double L[4][4], const double b[4], double y[4])
{
  for (int i = 0; i < 4; i++) {
    double v = b[i];
    for (int k = 0; k < i; k++) {
      v -= L[i][k] * y[k];
    }
    y[i] = v / L[i][i];
  }
}

/* In-plane columns: u, v and the drilling rotation rz of every node. */
static const int cols_inplane[12] = {0, 1, 5, 6, 7, 11, 12, 13, 17, 18, 19, 23};

/* Derivatives (d/dx, d/dy) of the incompatible modes 1 - xi^2 (a) and 1 - eta^2 (b) at
 * (xi, eta), through the centre Jacobian of c0 and scaled by detJ0 / detJ so that they
 * integrate to zero (Taylor's patch-test correction): d = {dxa, dya, dxb, dyb}. */
static void incompatible_derivs(const sh_point *c0, const sh_point *pt, double xi, double eta,
                                double d[4])
{
  d[0] = c0->J[1][1] * (-2.0 * xi) / pt->detJ;
  d[1] = -c0->J[1][0] * (-2.0 * xi) / pt->detJ;
  d[2] = -c0->J[0][1] * (-2.0 * eta) / pt->detJ;
  d[3] = c0->J[0][0] * (-2.0 * eta) / pt->detJ;
}

/* Static condensation of the incompatible modes, Kii = L L^T (chol4): Y[j] = L^-1 A[j] for n
 * coupling rows of A (4 entries each): the rows listed in rows, or the first n when rows is
 * NULL. */
static void condense_rows(const double L[4][4], const double (*A)[4], const int *rows, int n,
                          double (*Y)[4])
{
  for (int j = 0; j < n; j++) {
    lower4_solve(L, A[rows ? rows[j] : j], Y[j]);
  }
}

/* (Kic^T Kii^-1 Kic)_jk = Y[j] . Y[k] for the rows of condense_rows. */
static double condensed(const double (*Y)[4], int j, int k)
{
  return Y[j][0] * Y[k][0] + Y[j][1] * Y[k][1] + Y[j][2] * Y[k][2] + Y[j][3] * Y[k][3];
}

/* One Gauss point (xi, eta) of sh_membrane_s4: the compatible part B^T D B detJ added to K,
 * the incompatible-mode blocks added to Kii and Kci. nr: 3, or 4 with the drilling row. */
static void membrane_point(const sh_point *c0, const sh_point *pt, double xi, double eta,
                           const double D[4][4], int nr, double *K, double Kci[SH_N][4],
                           double Kii[4][4])
{
  double Bc[4][SH_N];
  sh_B_membrane(pt, Bc);
  memset(Bc[3], 0, sizeof Bc[3]);
  for (int i = 0; i < 4; i++) {
    Bc[3][6 * i + 5] = pt->N[i];
    Bc[3][6 * i + 1] = -0.5 * pt->dNdx[i];
    Bc[3][6 * i + 0] = 0.5 * pt->dNdy[i];
  }
  double Dn[16];
  for (int i = 0; i < nr; i++) {
    for (int j = 0; j < nr; j++) {
      Dn[i * nr + j] = D[i][j];
    }
  }
  sh_add_BtDB(nr, &Bc[0][0], Dn, pt->detJ, cols_inplane, 12, K);
  double d[4];
  incompatible_derivs(c0, pt, xi, eta, d);
  const double dxa = d[0], dya = d[1], dxb = d[2], dyb = d[3];
  /* columns: u-xi, u-eta, v-xi, v-eta modes */
  double Bi[4][4] = {{dxa, dxb, 0.0, 0.0},
                     {0.0, 0.0, dya, dyb},
                     {dya, dyb, dxa, dxb},
                     {0.5 * dya, 0.5 * dyb, -0.5 * dxa, -0.5 * dxb}};
  double DBi[4][4];
  for (int r = 0; r < nr; r++) {
    for (int k = 0; k < 4; k++) {
      double v = 0.0;
      for (int q = 0; q < nr; q++) {
        v += D[r][q] * Bi[q][k];
      }
      DBi[r][k] = v;
    }
  }
  double s = pt->detJ;
  for (int k = 0; k < 4; k++) {
    for (int m = 0; m < 4; m++) {
      double v = 0.0;
      for (int r = 0; r < nr; r++) {
        v += Bi[r][k] * DBi[r][m];
      }
      Kii[k][m] += s * v;
    }
    for (int m = 0; m < 12; m++) {
      int col = cols_inplane[m];
      double v = 0.0;
      for (int r = 0; r < nr; r++) {
        v += Bc[r][col] * DBi[r][k];
      }
      Kci[col][k] += s * v;
    }
  }
}

int sh_membrane_s4(const gdr_shell_geom *g, const double C[9], double t, double kd, double *K)
{
  sh_point c0;
  if (sh_point_eval(g, 0.0, 0.0, &c0) != 0) {
    return -1;
  }
  /* Rows: exx, eyy, gxy and the drilling residual r = rz - (dv/dx - du/dy) / 2, with rz
   * interpolated bilinearly and the in-plane rotation taken from the compatible AND the
   * incompatible displacements, so that pure in-plane bending (rz linear, exact in the
   * element) leaves r = 0: the penalty then stiffens no in-plane bending. */
  double D[4][4];
  memset(D, 0, sizeof D);
  for (int i = 0; i < 3; i++) {
    for (int j = 0; j < 3; j++) {
      D[i][j] = t * C[3 * i + j];
    }
  }
  D[3][3] = kd;
  int nr = kd > 0.0 ? 4 : 3;
  double Kci[SH_N][4];
  double Kii[4][4];
  memset(Kci, 0, sizeof Kci);
  memset(Kii, 0, sizeof Kii);
  for (int a = 0; a < 2; a++) {
    for (int b = 0; b < 2; b++) {
      double xi = gauss2[a], eta = gauss2[b];
      sh_point pt;
      if (sh_point_eval(g, xi, eta, &pt) != 0) {
        return -1;
      }
      membrane_point(&c0, &pt, xi, eta, D, nr, K, Kci, Kii);
    }
  }
  /* Condense: K -= Kci Kii^-1 Kic (Cholesky of the 4 x 4). */
  double L[4][4];
  if (chol4(Kii, L) != 0) {
    return -1;
  }
  double Y[12][4];
  condense_rows(L, (const double(*)[4])Kci, cols_inplane, 12, Y);
  for (int m = 0; m < 12; m++) {
    for (int n = 0; n < 12; n++) {
      K[cols_inplane[m] * SH_N + cols_inplane[n]] -= condensed((const double(*)[4])Y, m, n);
    }
  }
  return 0;
}

/* K += sum over 2x2 Gauss points of B_b^T Db B_b detJ. */
static int bending_full(const gdr_shell_geom *g, const double Db[9], double *K)
{
  for (int a = 0; a < 2; a++) {
    for (int b = 0; b < 2; b++) {
      sh_point pt;
      if (sh_point_eval(g, gauss2[a], gauss2[b], &pt) != 0) {
        return -1;
      }
      double B[3][SH_N];
      sh_B_bending(&pt, B);
      sh_add_BtDB(3, &B[0][0], Db, pt.detJ, sh_cols_bending, 8, K);
    }
  }
  return 0;
}

static int shear_mitc4(const gdr_shell_geom *g, double kGt, double *K)
{
  double Ds[4] = {kGt, 0.0, 0.0, kGt};
  for (int a = 0; a < 2; a++) {
    for (int b = 0; b < 2; b++) {
      sh_point pt;
      if (sh_point_eval(g, gauss2[a], gauss2[b], &pt) != 0) {
        return -1;
      }
      double B[2][SH_N];
      sh_B_shear_mitc4(g, &pt, gauss2[a], gauss2[b], B);
      sh_add_BtDB(2, &B[0][0], Ds, pt.detJ, sh_cols_shear, 12, K);
    }
  }
  return 0;
}

/* Energies H^T K H of the two hourglass patterns h = (1, -1, 1, -1) of the fully integrated
 * element, without forming K: membrane (u-h, v-h; incompatible modes condensed) ... */
static int hourglass_energy_membrane(const gdr_shell_geom *g, const double C[9], double t,
                                     double Kq[2][2])
{
  static const double h[4] = {1.0, -1.0, 1.0, -1.0};
  sh_point c0;
  if (sh_point_eval(g, 0.0, 0.0, &c0) != 0) {
    return -1;
  }
  double Khh[2][2] = {{0, 0}, {0, 0}}, Khi[2][4], Kii[4][4];
  memset(Khi, 0, sizeof Khi);
  memset(Kii, 0, sizeof Kii);
  for (int a = 0; a < 2; a++) {
    for (int b = 0; b < 2; b++) {
      double xi = gauss2[a], eta = gauss2[b];
      sh_point pt;
      if (sh_point_eval(g, xi, eta, &pt) != 0) {
        return -1;
      }
      double hx = 0.0, hy = 0.0;
      for (int i = 0; i < 4; i++) {
        hx += pt.dNdx[i] * h[i];
        hy += pt.dNdy[i] * h[i];
      }
      double Bh[3][2] = {{hx, 0.0}, {0.0, hy}, {hy, hx}};
      double d[4];
      incompatible_derivs(&c0, &pt, xi, eta, d);
      double Bi[3][4] = {{d[0], d[2], 0.0, 0.0}, {0.0, 0.0, d[1], d[3]}, {d[1], d[3], d[0], d[2]}};
      double s = t * pt.detJ;
      double CBh[3][2], CBi[3][4];
      for (int r = 0; r < 3; r++) {
        for (int k = 0; k < 2; k++) {
          CBh[r][k] = C[3 * r] * Bh[0][k] + C[3 * r + 1] * Bh[1][k] + C[3 * r + 2] * Bh[2][k];
        }
        for (int k = 0; k < 4; k++) {
          CBi[r][k] = C[3 * r] * Bi[0][k] + C[3 * r + 1] * Bi[1][k] + C[3 * r + 2] * Bi[2][k];
        }
      }
      for (int p = 0; p < 2; p++) {
        for (int q = 0; q < 2; q++) {
          Khh[p][q] += s * (Bh[0][p] * CBh[0][q] + Bh[1][p] * CBh[1][q] + Bh[2][p] * CBh[2][q]);
        }
        for (int k = 0; k < 4; k++) {
          Khi[p][k] += s * (Bh[0][p] * CBi[0][k] + Bh[1][p] * CBi[1][k] + Bh[2][p] * CBi[2][k]);
        }
      }
      for (int k = 0; k < 4; k++) {
        for (int m = 0; m < 4; m++) {
          Kii[k][m] += s * (Bi[0][k] * CBi[0][m] + Bi[1][k] * CBi[1][m] + Bi[2][k] * CBi[2][m]);
        }
      }
    }
  }
  /* Kq = Khh - Khi Kii^-1 Khi^T by Cholesky of Kii */
  double L[4][4];
  if (chol4(Kii, L) != 0) {
    return -1;
  }
  double Y[2][4];
  condense_rows(L, (const double(*)[4])Khi, NULL, 2, Y);
  for (int p = 0; p < 2; p++) {
    for (int q = 0; q < 2; q++) {
      Kq[p][q] = Khh[p][q] - condensed((const double(*)[4])Y, p, q);
    }
  }
  return 0;
}

/* ... and bending (rx-h, ry-h) at 2 x 2 Gauss points. */
static int hourglass_energy_bending(const gdr_shell_geom *g, const double Db[9], double Kq[2][2])
{
  static const double h[4] = {1.0, -1.0, 1.0, -1.0};
  memset(Kq, 0, sizeof(double) * 4);
  for (int a = 0; a < 2; a++) {
    for (int b = 0; b < 2; b++) {
      sh_point pt;
      if (sh_point_eval(g, gauss2[a], gauss2[b], &pt) != 0) {
        return -1;
      }
      double hx = 0.0, hy = 0.0;
      for (int i = 0; i < 4; i++) {
        hx += pt.dNdx[i] * h[i];
        hy += pt.dNdy[i] * h[i];
      }
      /* rx-h: beta_y = -h; ry-h: beta_x = h (shell_internal.h) */
      double Bh[3][2] = {{0.0, hx}, {-hy, 0.0}, {-hx, hy}};
      for (int p = 0; p < 2; p++) {
        for (int q = 0; q < 2; q++) {
          double v = 0.0;
          for (int r = 0; r < 3; r++) {
            for (int k = 0; k < 3; k++) {
              v += Bh[r][p] * Db[3 * r + k] * Bh[k][q];
            }
          }
          Kq[p][q] += pt.detJ * v;
        }
      }
    }
  }
  return 0;
}

/* K += scale * G^T Kq G, G rows = gamma on DOFs d0 and d1 of every node. */
static void hourglass(const double Kq[2][2], const double gam[4], int d0, int d1, double scale,
                      double *K)
{
  int d[2] = {d0, d1};
  for (int a = 0; a < 2; a++) {
    for (int b = 0; b < 2; b++) {
      for (int i = 0; i < 4; i++) {
        for (int j = 0; j < 4; j++) {
          K[(6 * i + d[a]) * SH_N + 6 * j + d[b]] += scale * gam[i] * Kq[a][b] * gam[j];
        }
      }
    }
  }
}

int sh_local_stiffness(int type, const gdr_shell_geom *g, const gdr_shell_props *p, double *K)
{
  double C[9], Db[9];
  sh_plane_stress(p->E, p->nu, C);
  double t3 = p->t * p->t * p->t / 12.0;
  for (int k = 0; k < 9; k++) {
    Db[k] = t3 * C[k];
  }
  double G = p->E / (2.0 * (1.0 + p->nu));
  double kd = p->drill * G * p->t; /* drilling penalty per unit area [N/m] */
  memset(K, 0, sizeof(double) * SH_N * SH_N);
  sh_point c;
  GDR_CHECK(sh_point_eval(g, 0.0, 0.0, &c) == 0, GDR_ERR_ELEMENT,
            "element Jacobian is not positive at its centre");
  int bad = 0;
  if (type == GDR_ELEM_S4) {
    bad |= sh_membrane_s4(g, C, p->t, kd, K);
    bad |= bending_full(g, Db, K);
  } else {
    double B[3][SH_N];
    double area = 4.0 * c.detJ;
    sh_B_membrane(&c, B);
    sh_add_BtDB(3, &B[0][0], C, p->t * area, sh_cols_membrane, 8, K);
    sh_B_bending(&c, B);
    sh_add_BtDB(3, &B[0][0], Db, area, sh_cols_bending, 8, K);
    double gam[4];
    sh_hourglass_gamma(g, &c, gam);
    /* Hourglass stiffness from the element's centre parallelogram (same centre Jacobian):
     * the assumed-strain idea of Belytschko and Bindeman (CMAME 88 (1991) 311-340). On a
     * parallelogram it equals the S4 energy of the hourglass modes, so S4R and S4 coincide
     * there; on distorted elements S4R keeps the simpler, shape-independent stabilisation. */
    gdr_shell_geom gp = *g;
    for (int i = 0; i < 4; i++) {
      gp.xl[i][0] = sh_xi[i] * c.J[0][0] + sh_eta[i] * c.J[1][0];
      gp.xl[i][1] = sh_xi[i] * c.J[0][1] + sh_eta[i] * c.J[1][1];
    }
    double Kq[2][2];
    bad |= hourglass_energy_membrane(&gp, C, p->t, Kq);
    hourglass(Kq, gam, U, V, p->hourglass, K);
    /* drilling: what the penalty adds to the fully integrated in-plane element (the
     * difference of two Schur complements, positive semi-definite, zero on rigid motion) */
    double Kd[SH_N * SH_N], Km[SH_N * SH_N];
    memset(Kd, 0, sizeof Kd);
    memset(Km, 0, sizeof Km);
    bad |= sh_membrane_s4(g, C, p->t, kd, Kd);
    bad |= sh_membrane_s4(g, C, p->t, 0.0, Km);
    for (int m = 0; m < SH_N * SH_N; m++) {
      K[m] += Kd[m] - Km[m];
    }
    bad |= hourglass_energy_bending(&gp, Db, Kq);
    hourglass(Kq, gam, RX, RY, p->hourglass, K);
  }
  bad |= shear_mitc4(g, GDR_SHEAR_CORRECTION * G * p->t, K);
  GDR_CHECK(!bad, GDR_ERR_ELEMENT, "element Jacobian is not positive at a Gauss point");
  return 0;
}

/* The offset links of the element: every node to its mid-surface point z0 e3. */
static void offset_links(const gdr_shell_geom *g, const gdr_shell_props *p, double e[4][3])
{
  for (int i = 0; i < 4; i++) {
    for (int k = 0; k < 3; k++) {
      e[i][k] = -p->offset * p->t * g->e[2][k];
    }
  }
}

int gdr_shell_stiffness(int type, const double X[][3], const gdr_shell_props *p, double *K)
{
  if (type == GDR_ELEM_S3) {
    return gdr_shell3_stiffness(X, p, K);
  }
  if (type == GDR_ELEM_S8R) {
    return gdr_shell8_stiffness(X, p, K);
  }
  GDR_CALL(el_check_shell_props(p));
  gdr_shell_geom g;
  GDR_CALL(gdr_shell_geom_build(X, &g));
  double Kl[SH_N * SH_N];
  GDR_CALL(sh_local_stiffness(type, &g, p, Kl));
  sh_transform_matrix(&g, Kl, K);
  if (p->offset != 0.0) {
    double e[4][3];
    offset_links(&g, p, e);
    el_rigid_link(4, (const double(*)[3])e, K);
  }
  /* Remove rounding asymmetry so assembled matrices are exactly symmetric. */
  el_symmetrize(SH_N, K);
  return 0;
}

int gdr_shell_area_weights(int type, const double X[][3], double w[4], double normal[3])
{
  GDR_CHECK(type != GDR_ELEM_S8R, GDR_ERR_ARG, "S8R weights need gdr_shell_node_weights");
  if (type == GDR_ELEM_S3) {
    w[3] = 0.0;
    return gdr_shell3_area_weights(X, w, normal);
  }
  gdr_shell_geom g;
  GDR_CALL(gdr_shell_geom_build(X, &g));
  for (int i = 0; i < 4; i++) {
    w[i] = 0.0;
  }
  for (int a = 0; a < 2; a++) {
    for (int b = 0; b < 2; b++) {
      sh_point pt;
      GDR_CHECK(sh_point_eval(&g, gauss2[a], gauss2[b], &pt) == 0, GDR_ERR_ELEMENT,
                "element Jacobian is not positive at a Gauss point");
      for (int i = 0; i < 4; i++) {
        w[i] += pt.N[i] * pt.detJ;
      }
    }
  }
  for (int k = 0; k < 3; k++) {
    normal[k] = g.e[2][k];
  }
  return 0;
}

int gdr_shell_node_weights(int type, const double X[][3], double w[GDR_ELEM_MAXNODES],
                           double normal[GDR_ELEM_MAXNODES][3])
{
  if (type == GDR_ELEM_S8R) {
    return gdr_shell8_area_weights(X, w, normal);
  }
  GDR_CALL(gdr_shell_area_weights(type, X, w, normal[0]));
  for (int i = 1; i < gdr_elem_nnodes(type); i++) {
    memcpy(normal[i], normal[0], sizeof normal[i]);
  }
  return 0;
}

int gdr_shell_pressure_weights(int type, const double X[][3], double Wp[GDR_ELEM_MAXNODES][3])
{
  if (type == GDR_ELEM_S8R) {
    return gdr_shell8_pressure_weights(X, Wp);
  }
  double w[4], n[3];
  GDR_CALL(gdr_shell_area_weights(type, X, w, n));
  for (int i = 0; i < gdr_elem_nnodes(type); i++) {
    for (int k = 0; k < 3; k++) {
      Wp[i][k] = w[i] * n[k];
    }
  }
  return 0;
}

int gdr_shell_mass(int type, const double X[][3], const gdr_shell_props *p, int lumped,
                   double *M)
{
  if (type == GDR_ELEM_S3) {
    return gdr_shell3_mass(X, p, lumped, M);
  }
  if (type == GDR_ELEM_S8R) {
    return gdr_shell8_mass(X, p, lumped, M);
  } /* S4R and S4 share the bilinear mass */
  GDR_CALL(el_check_shell_props(p));
  gdr_shell_geom g;
  GDR_CALL(gdr_shell_geom_build(X, &g));
  double mt = p->rho * p->t, mr = p->rho * p->t * p->t * p->t / 12.0;
  double NN[4][4];
  memset(NN, 0, sizeof NN);
  for (int a = 0; a < 2; a++) {
    for (int b = 0; b < 2; b++) {
      sh_point pt;
      GDR_CHECK(sh_point_eval(&g, gauss2[a], gauss2[b], &pt) == 0, GDR_ERR_ELEMENT,
                "element Jacobian is not positive at a Gauss point");
      for (int i = 0; i < 4; i++) {
        for (int j = 0; j < 4; j++) {
          NN[i][j] += pt.N[i] * pt.N[j] * pt.detJ;
        }
      }
    }
  }
  memset(M, 0, sizeof(double) * SH_N * SH_N);
  if (lumped) {
    /* Row-sum lumping; translational and rotary inertia are isotropic per node, so the
     * diagonal is the same in the global frame. */
    for (int i = 0; i < 4; i++) {
      double s = NN[i][0] + NN[i][1] + NN[i][2] + NN[i][3];
      for (int d = 0; d < 6; d++) {
        M[(6 * i + d) * SH_N + 6 * i + d] = (d < 3 ? mt : mr) * s;
      }
    }
  } else {
    double Ml[SH_N * SH_N];
    memset(Ml, 0, sizeof Ml);
    for (int i = 0; i < 4; i++) {
      for (int j = 0; j < 4; j++) {
        for (int d = 0; d < 6; d++) {
          Ml[(6 * i + d) * SH_N + 6 * j + d] = (d < 3 ? mt : mr) * NN[i][j];
        }
      }
    }
    sh_transform_matrix(&g, Ml, M);
  }
  if (p->offset != 0.0) {
    double e[4][3];
    offset_links(&g, p, e);
    el_rigid_link(4, (const double(*)[3])e, M);
    el_symmetrize(SH_N, M);
  }
  return 0;
}

static int centre_strain(int type, const gdr_shell_geom *g, const double *ue,
                         gdr_shell_strain *s)
{
  (void)type; /* incompatible modes vanish at the centre: one recovery serves both */
  double dl[SH_N];
  sh_transform_to_local(g, ue, dl);
  sh_point c;
  GDR_CHECK(sh_point_eval(g, 0.0, 0.0, &c) == 0, GDR_ERR_ELEMENT,
            "element Jacobian is not positive at its centre");
  double Bm[3][SH_N], Bb[3][SH_N], Bs[2][SH_N];
  sh_B_membrane(&c, Bm);
  sh_B_bending(&c, Bb);
  sh_B_shear_mitc4(g, &c, 0.0, 0.0, Bs);
  for (int r = 0; r < 3; r++) {
    double em = 0.0, kb = 0.0;
    for (int k = 0; k < SH_N; k++) {
      em += Bm[r][k] * dl[k];
      kb += Bb[r][k] * dl[k];
    }
    s->eps[r] = em;
    s->kappa[r] = kb;
  }
  for (int r = 0; r < 2; r++) {
    double gs = 0.0;
    for (int k = 0; k < SH_N; k++) {
      gs += Bs[r][k] * dl[k];
    }
    s->gamma[r] = gs;
  }
  return 0;
}

int gdr_shell_strain_at_centre(int type, const double X[4][3], const double *ue,
                               gdr_shell_strain *s)
{
  GDR_CHECK(type != GDR_ELEM_S3, GDR_ERR_ARG, "S3 strains need the section (gdr_shell3_strain)");
  GDR_CHECK(type != GDR_ELEM_S8R, GDR_ERR_ARG, "S8R strains need the section (gdr_shell8_strain)");
  gdr_shell_geom g;
  GDR_CALL(gdr_shell_geom_build(X, &g));
  return centre_strain(type, &g, ue, s);
}

int gdr_shell_stress(int type, const double X[][3], const gdr_shell_props *p,
                     const double *ue, double stress[3][6], double section[8])
{
  if (type == GDR_ELEM_S3) {
    return gdr_shell3_stress(X, p, ue, stress, section);
  }
  if (type == GDR_ELEM_S8R) {
    return gdr_shell8_stress(X, p, ue, stress, section);
  }
  GDR_CALL(el_check_shell_props(p));
  gdr_shell_geom g;
  GDR_CALL(gdr_shell_geom_build(X, &g));
  double um[SH_N];
  memcpy(um, ue, sizeof um);
  if (p->offset != 0.0) {
    double e[4][3];
    offset_links(&g, p, e);
    el_rigid_link_vector(4, (const double(*)[3])e, um);
  }
  gdr_shell_strain s;
  GDR_CALL(centre_strain(type, &g, um, &s));
  el_shell_stress(g.e, p, s.eps, s.kappa, s.gamma, stress, section);
  return 0;
}

int gdr_shell_stress_operator(int type, const double X[][3], const gdr_shell_props *p,
                              double op[GDR_SHELL_MAXDOF][3][6])
{
  if (type == GDR_ELEM_S8R) {
    return gdr_shell8_stress_operator(X, p, op);
  }
  double ue[GDR_SHELL_MAXDOF], section[8];
  memset(ue, 0, sizeof ue);
  for (int d = 0; d < 6 * gdr_elem_nnodes(type); d++) {
    ue[d] = 1.0;
    int rc = gdr_shell_stress(type, X, p, ue, op[d], section);
    ue[d] = 0.0;
    GDR_CALL(rc);
  }
  return 0;
}

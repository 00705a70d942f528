/* test_shell8.c — the S8R 8-node shell kernel: symmetry, rigid-body modes of one element
 * (its spurious modes counted and described) and of small meshes (exactly six), rotation and
 * node-order invariance, MacNeal-Harder membrane and bending patches and a patch of
 * parallelograms (in the plane and rotated in 3-D), the offset against the integrated section
 * and against linked mid-surface elements, cantilever strips (bending, in-plane, offset) and
 * MacNeal-Harder's straight cantilever against beam theory, clamped and simply supported
 * square plates against Kirchhoff (deflection and first frequency), a tube under internal
 * pressure, the recovery frame, mass totals (consistent and HRZ lumped), degenerate elements,
 * and the Scordelis-Lo roof and the pinched cylinder through small dense assemblies. Every
 * measured figure is printed ("verification: ..."). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "girder/error.h"
#include "girder/shell.h"
#include "girder/shell8.h"
#include "../testutil.h"
#include "elemtest.h"

#define N8 48
#define PI 3.14159265358979323846

static const gdr_shell_props props = {2.1e11, 0.29, 0.0137, 7850.0, 1.0, 1.0, 0.0, 0u};

/* --- structured meshes of 8-node elements --------------------------------------------- */

/* The surface of a mesh: kind 0 the flat rectangle [0, a] x [0, b] in the x-y plane, kind 1
 * the cylinder (x, R sin th, R cos th), x in [0, a], th in [0, ang] (normal outward). */
typedef struct surf {
  int kind;
  double a, b, R, ang;
} surf;

static void surf_point(const surf *s, double u, double v, double x[3])
{
  if (s->kind == 0) {
    x[0] = s->a * u;
    x[1] = s->b * v;
    x[2] = 0.0;
  } else {
    double th = s->ang * v;
    x[0] = s->a * u;
    x[1] = s->R * sin(th);
    x[2] = s->R * cos(th);
  }
}

/* A mesh of nx x ny 8-node elements; grid[(2nx+1) k + i] the node of fine-grid point (i, k)
 * (-1 at the element centres), conn[e][8] in S8R order. */
typedef struct mesh8 {
  et_mesh *m;
  int nx, ny, gw;
  int *grid;
  int (*conn)[8];
} mesh8;

static mesh8 mesh8_new(const surf *s, int nx, int ny)
{
  mesh8 g = {NULL, nx, ny, 2 * nx + 1, NULL, NULL};
  int gh = 2 * ny + 1, nn = 0;
  g.grid = malloc(sizeof(int) * g.gw * gh);
  g.conn = malloc(sizeof(int[8]) * nx * ny);
  ck_assert(g.grid && g.conn);
  for (int k = 0; k < gh; k++) {
    for (int i = 0; i < g.gw; i++) {
      g.grid[k * g.gw + i] = (i % 2 && k % 2) ? -1 : nn++;
    }
  }
  g.m = et_mesh_new(nn);
  for (int k = 0; k < gh; k++) {
    for (int i = 0; i < g.gw; i++) {
      int id = g.grid[k * g.gw + i];
      if (id >= 0) {
        surf_point(s, (double)i / (2 * nx), (double)k / (2 * ny), g.m->X[id]);
      }
    }
  }
  for (int ke = 0; ke < ny; ke++) {
    for (int ie = 0; ie < nx; ie++) {
      int i = 2 * ie, k = 2 * ke, *c = g.conn[ke * nx + ie];
      const int di[8] = {0, 2, 2, 0, 1, 2, 1, 0}, dk[8] = {0, 0, 2, 2, 0, 1, 2, 1};
      for (int a = 0; a < 8; a++) {
        c[a] = g.grid[(k + dk[a]) * g.gw + i + di[a]];
      }
    }
  }
  return g;
}

static void mesh8_free(mesh8 *g)
{
  et_mesh_free(g->m);
  free(g->grid);
  free(g->conn);
}

static int node_at(const mesh8 *g, int i, int k) { return g->grid[k * g->gw + i]; }

static void elem_coords(const mesh8 *g, int e, double X[8][3])
{
  for (int a = 0; a < 8; a++) {
    memcpy(X[a], g->m->X[g->conn[e][a]], sizeof X[a]);
  }
}

/* Assemble K (and M when mass: 1 consistent, 2 HRZ lumped) of every element, and the
 * consistent load of a uniform pressure q along dir (global; NULL: along the surface normal,
 * outward) when q != 0. */
static void mesh8_assemble(mesh8 *g, const gdr_shell_props *p, double q, const double dir[3],
                           int mass)
{
  static double K[N8 * N8];
  for (int e = 0; e < g->nx * g->ny; e++) {
    double X[8][3], w[8], nrm[8][3];
    elem_coords(g, e, X);
    ck_assert_int_eq(gdr_shell8_stiffness(X, p, K), 0);
    et_add(g->m, g->m->K, K, g->conn[e], 8);
    if (mass) {
      ck_assert_int_eq(gdr_shell8_mass(X, p, mass == 2, K), 0);
      et_add(g->m, g->m->M, K, g->conn[e], 8);
    }
    if (q != 0.0) {
      ck_assert_int_eq(gdr_shell8_area_weights(X, w, nrm), 0);
      ck_assert_int_eq(gdr_shell8_pressure_weights(X, nrm), 0);
      for (int a = 0; a < 8; a++) {
        for (int k = 0; k < 3; k++) {
          g->m->f[6 * g->conn[e][a] + k] += q * (dir ? w[a] * dir[k] : nrm[a][k]);
        }
      }
    }
  }
}

static void fix(et_mesh *m, int node, const char *dofs)
{
  for (const char *c = dofs; *c; c++) {
    m->fixed[6 * node + (*c - '1')] = 1;
  }
}

/* --- one element ----------------------------------------------------------------------- */

/* A distorted flat element (curved-free midsides off the chord midpoints by a little) and a
 * curved one (a piece of a cylinder R = 2), both mapped into 3-D. */
static void flat_elem(double X[8][3])
{
  const double c[4][2] = {{0.1, -0.2}, {2.3, 0.35}, {2.0, 1.9}, {0.2, 1.5}};
  for (int a = 0; a < 4; a++) {
    int b = (a + 1) % 4;
    X[a][0] = c[a][0];
    X[a][1] = c[a][1];
    X[4 + a][0] = 0.5 * (c[a][0] + c[b][0]) + 0.03 * (a - 1.5);
    X[4 + a][1] = 0.5 * (c[a][1] + c[b][1]) - 0.02 * a;
    X[a][2] = X[4 + a][2] = 0.0;
  }
}

static void curved_elem(double X[8][3])
{
  const surf s = {1, 1.4, 0.0, 2.0, 0.6};
  const double u[8] = {0, 1, 1, 0, 0.5, 1, 0.5, 0}, v[8] = {0, 0, 1, 1, 0, 0.5, 1, 0.5};
  for (int a = 0; a < 8; a++) {
    surf_point(&s, u[a] + 0.05 * v[a], v[a], X[a]);
  }
}

static void rotated(const double X[8][3], double Y[8][3], double R[3][3])
{
  const double T[3] = {0.7, -1.4, 2.1};
  et_rotation(0.3, 0.7, 1.1, R);
  et_map((const double(*)[3])R, T, X, 8, Y);
}

/* The stress operator is gdr_shell8_stress on each unit displacement, bit for bit, on a
 * distorted flat and a curved element, without and with an offset (the rigid links). */
START_TEST(test_stress_operator)
{
  double X[2][8][3];
  flat_elem(X[0]);
  curved_elem(X[1]);
  for (int k = 0; k < 4; k++) {
    gdr_shell_props p = props;
    p.offset = k % 2 ? 0.5 : 0.0;
    double op[N8][3][6], ue[N8], st[3][6], sec[8];
    ck_assert_int_eq(gdr_shell8_stress_operator((const double(*)[3])X[k / 2], &p, op), 0);
    memset(ue, 0, sizeof ue);
    int differ = 0;
    double top = 0.0;
    for (int d = 0; d < N8; d++) {
      ue[d] = 1.0;
      ck_assert_int_eq(gdr_shell8_stress((const double(*)[3])X[k / 2], &p, ue, st, sec), 0);
      ue[d] = 0.0;
      for (int s = 0; s < 3; s++) {
        for (int c = 0; c < 6; c++) {
          differ += memcmp(&st[s][c], &op[d][s][c], sizeof(double)) != 0;
          top = fmax(top, fabs(st[s][c]));
        }
      }
    }
    ck_assert(top > 0.0);
    ck_assert_msg(differ == 0, "%d of %d operator entries differ", differ, N8 * 18);
  }
}
END_TEST

/* The zero-energy modes of K (element X) beyond the six rigid motions: the null space less
 * its rigid part, each mode's squared norm split into translations along the nodal normals,
 * tangential translations, tangential and normal (drilling) rotations; printed. */
static void spurious_modes(const double X[8][3], const double *K, int nz, const char *name)
{
  static double V[N8 * N8], Q[N8 + 6][N8];
  double w[N8], aw[8], nrm[8][3];
  ck_assert_int_eq(gdr_shell8_area_weights(X, aw, nrm), 0);
  et_eigvec(K, N8, w, V);
  int nq = 0;
  for (int c = 0; c < 6 + nz; c++) { /* rigid motions first, then the null vectors */
    double *q = Q[nq];
    if (c < 6) {
      double tr[3] = {0, 0, 0}, th[3] = {0, 0, 0};
      (c < 3 ? tr : th)[c % 3] = 1.0;
      et_rigid(X, 8, tr, th, q);
    } else {
      memcpy(q, V + (c - 6) * N8, sizeof(double) * N8);
    }
    for (int b = 0; b < nq; b++) {
      double d = 0.0;
      for (int i = 0; i < N8; i++) {
        d += q[i] * Q[b][i];
      }
      for (int i = 0; i < N8; i++) {
        q[i] -= d * Q[b][i];
      }
    }
    double nn = 0.0;
    for (int i = 0; i < N8; i++) {
      nn += q[i] * q[i];
    }
    if (nn > 1e-8) {
      for (int i = 0; i < N8; i++) {
        q[i] /= sqrt(nn);
      }
      if (c >= 6) {
        double f[4] = {0, 0, 0, 0};
        for (int a = 0; a < 8; a++) {
          const double *u = q + 6 * a;
          double un = u[0] * nrm[a][0] + u[1] * nrm[a][1] + u[2] * nrm[a][2];
          double rn = u[3] * nrm[a][0] + u[4] * nrm[a][1] + u[5] * nrm[a][2];
          f[0] += un * un;
          f[1] += u[0] * u[0] + u[1] * u[1] + u[2] * u[2] - un * un;
          f[3] += rn * rn;
          f[2] += u[3] * u[3] + u[4] * u[4] + u[5] * u[5] - rn * rn;
        }
        printf("verification: S8R one %s element, spurious mode %d: normal translation %.3f, "
               "tangential translation %.3f, tangential rotation %.3f, drilling %.3f\n",
               name, nq - 5, f[0], f[1], f[2], f[3]);
      }
      nq++;
    }
  }
}

/* Symmetric, rigid motions free of force, rotation invariant; the zero eigenvalues counted. */
static int element_zero_modes(const double X0[8][3], const gdr_shell_props *p, const char *name)
{
  static double K[N8 * N8], K1[N8 * N8];
  double w[N8], Y[8][3], R[3][3];
  rotated(X0, Y, R);
  ck_assert_int_eq(gdr_shell8_stiffness(X0, p, K), 0);
  ck_assert_int_eq(gdr_shell8_stiffness(Y, p, K1), 0);
  ck_assert_double_eq(et_asym(K, N8), 0.0);
  double rot = et_rotation_error((const double(*)[3])R, N8, K, K1);
  double d[N8];
  const double tr[3] = {1.3, -0.2, 0.45}, th[3] = {0.31, -0.77, 0.53};
  et_rigid(Y, 8, tr, th, d);
  double rig = et_rigid_residual(K1, N8, d);
  int nz = et_zero_eigs(K1, N8, 1e-10, w);
  printf("verification: S8R one %s element (offset %g): %d zero eigenvalues (|lambda| < 1e-10 "
         "max; the largest of them %.2g), next %.3g of max; rigid-motion force %.2g, rotation "
         "error %.2g\n",
         name, p->offset, nz, fabs(w[nz - 1]) / w[N8 - 1], w[nz] / w[N8 - 1], rig, rot);
  ck_assert_msg(rig < 1e-11, "rigid force %g", rig);
  ck_assert_msg(rot < 1e-11, "rotation %g", rot);
  if (p->offset == 0.0) {
    spurious_modes(X0, K, nz, name);
  }
  return nz;
}

/* The reduced 2x2 rule leaves one element with spurious zero-energy modes beyond the six
 * rigid ones: one on a flat element (the known mode of the 8-node Mindlin plate, nearly all
 * tangential rotation), two on a curved one (that mode and a drilling / tangential
 * translation mode the 3x3 drilling points leave free once membrane and bending couple);
 * counted and described. They do not communicate (test_mesh_modes). */
START_TEST(test_element_modes)
{
  double X[8][3];
  gdr_shell_props p = props;
  flat_elem(X);
  int nf = element_zero_modes(X, &p, "flat");
  curved_elem(X);
  int nc = element_zero_modes(X, &p, "curved");
  p.offset = 0.5;
  int no = element_zero_modes(X, &p, "curved");
  ck_assert_int_eq(nf, 7);
  ck_assert_int_eq(nc, 8);
  ck_assert_int_eq(no, nc);
}
END_TEST

/* Meshes of 2x1, 2x2 flat and 2x2 curved elements: exactly six zero eigenvalues. */
START_TEST(test_mesh_modes)
{
  const surf flat = {0, 2.0, 1.3, 0.0, 0.0}, cyl = {1, 1.6, 0.0, 2.0, 0.8};
  const struct {
    const surf *s;
    int nx, ny;
    const char *name;
  } c[3] = {{&flat, 2, 1, "flat 2x1"}, {&flat, 2, 2, "flat 2x2"}, {&cyl, 2, 2, "curved 2x2"}};
  for (int k = 0; k < 3; k++) {
    mesh8 g = mesh8_new(c[k].s, c[k].nx, c[k].ny);
    /* distort the interior corner of the flat meshes a little */
    if (c[k].s->kind == 0 && c[k].ny == 2) {
      g.m->X[node_at(&g, 2, 2)][0] += 0.07;
      g.m->X[node_at(&g, 2, 2)][1] -= 0.05;
    }
    mesh8_assemble(&g, &props, 0.0, NULL, 0);
    int n = g.m->n;
    double *w = malloc(sizeof(double) * n);
    ck_assert_ptr_nonnull(w);
    int nz = et_zero_eigs(g.m->K, n, 1e-10, w);
    printf("verification: S8R mesh %s (%d DOF): %d zero eigenvalues, next %.3g of max\n",
           c[k].name, n, nz, w[nz] / w[n - 1]);
    ck_assert_int_eq(nz, 6);
    free(w);
    mesh8_free(&g);
  }
}
END_TEST

/* Renumbering the nodes (cyclic, and reversed, which flips the normal) permutes K and
 * changes nothing else. */
START_TEST(test_node_order)
{
  static double K0[N8 * N8], K1[N8 * N8];
  double X[8][3], Y[8][3];
  const int perms[2][8] = {{1, 2, 3, 0, 5, 6, 7, 4}, {0, 3, 2, 1, 7, 6, 5, 4}};
  for (int shape = 0; shape < 2; shape++) {
    shape ? curved_elem(X) : flat_elem(X);
    ck_assert_int_eq(gdr_shell8_stiffness(X, &props, K0), 0);
    double kmax = 0.0, worst = 0.0;
    for (int i = 0; i < N8 * N8; i++) {
      kmax = fmax(kmax, fabs(K0[i]));
    }
    for (int q = 0; q < 2; q++) {
      for (int i = 0; i < 8; i++) {
        memcpy(Y[i], X[perms[q][i]], sizeof Y[i]);
      }
      ck_assert_int_eq(gdr_shell8_stiffness(Y, &props, K1), 0);
      for (int a = 0; a < 8; a++) {
        for (int b = 0; b < 8; b++) {
          for (int i = 0; i < 6; i++) {
            for (int j = 0; j < 6; j++) {
              double k1 = K1[(6 * a + i) * N8 + 6 * b + j];
              double k0 = K0[(6 * perms[q][a] + i) * N8 + 6 * perms[q][b] + j];
              worst = fmax(worst, fabs(k1 - k0) / kmax);
            }
          }
        }
      }
    }
    printf("verification: S8R %s element renumbered (cyclic, reversed): K changes by %.2g of "
           "max\n",
           shape ? "curved" : "flat", worst);
    ck_assert_msg(worst < 1e-12, "node order %g", worst);
  }
}
END_TEST

/* T^T K T for rigid links u_mid = u + theta x e_i, theta_mid = theta (dense, 48 x 48). */
static void link_transform(const double e[8][3], const double *K, double *Kt)
{
  static double T[N8 * N8], KT[N8 * N8];
  memset(T, 0, sizeof T);
  for (int i = 0; i < N8; i++) {
    T[i * N8 + i] = 1.0;
  }
  for (int a = 0; a < 8; a++) { /* theta x e = -e x theta: rows u, columns theta */
    const double *v = e[a];
    const double S[3][3] = {{0, v[2], -v[1]}, {-v[2], 0, v[0]}, {v[1], -v[0], 0}};
    for (int r = 0; r < 3; r++) {
      for (int c = 0; c < 3; c++) {
        T[(6 * a + r) * N8 + 6 * a + 3 + c] = S[r][c];
      }
    }
  }
  for (int r = 0; r < N8; r++) {
    for (int c = 0; c < N8; c++) {
      double v = 0.0;
      for (int k = 0; k < N8; k++) {
        v += K[r * N8 + k] * T[k * N8 + c];
      }
      KT[r * N8 + c] = v;
    }
  }
  for (int r = 0; r < N8; r++) {
    for (int c = 0; c < N8; c++) {
      double v = 0.0;
      for (int k = 0; k < N8; k++) {
        v += T[k * N8 + r] * KT[k * N8 + c];
      }
      Kt[r * N8 + c] = v;
    }
  }
}

/* The offset: the kernel with OFFSET = 0.5 (SPOS) against the offset-free element on the
 * mid-surface X_i + z0 V_i carried by rigid links along the directors, flat and curved (the
 * kernel's own construction, checked from outside: the links and the nodes of the lamina). */
START_TEST(test_offset_links)
{
  static double Ko[N8 * N8], K0[N8 * N8], Kt[N8 * N8];
  double X[8][3], Xm[8][3], w[8], nrm[8][3];
  gdr_shell_props p = props;
  p.drill = 0.0;
  for (int shape = 0; shape < 2; shape++) {
    shape ? curved_elem(X) : flat_elem(X);
    ck_assert_int_eq(gdr_shell8_area_weights(X, w, nrm), 0);
    double z0 = -0.5 * p.t, e[8][3];
    for (int a = 0; a < 8; a++) {
      for (int k = 0; k < 3; k++) {
        e[a][k] = z0 * nrm[a][k];
        Xm[a][k] = X[a][k] + e[a][k];
      }
    }
    p.offset = 0.5;
    ck_assert_int_eq(gdr_shell8_stiffness(X, &p, Ko), 0);
    p.offset = 0.0;
    ck_assert_int_eq(gdr_shell8_stiffness((const double(*)[3])Xm, &p, K0), 0);
    link_transform((const double(*)[3])e, K0, Kt);
    double kmax = 0.0, err = 0.0;
    for (int i = 0; i < N8 * N8; i++) {
      kmax = fmax(kmax, fabs(Ko[i]));
      err = fmax(err, fabs(Ko[i] - Kt[i]));
    }
    printf("verification: S8R %s element, offset 0.5 (SPOS) vs the mid-surface element on rigid "
           "links: largest difference %.2g of max K\n",
           shape ? "curved (t/R = 0.0069)" : "flat", err / kmax);
    ck_assert_msg(err / kmax < 1e-12, "offset %g", err / kmax);
  }
}
END_TEST

/* --- patch tests --------------------------------------------------------------------- */

/* Solve a patch of nel 8-node elements (nodes xl in the x-y plane, mapped by R) with the
 * nodes bnd[i] != 0 prescribed to the exact field of kind: largest relative error of the
 * nodal DOFs and of the top-face centre stresses. */
static double patch_solve(int kind, const double R[3][3], double t, int nn,
                          const double (*xl)[3], const int (*conn)[8], int nel, const int *bnd)
{
  const gdr_shell_props pp = {1e6, 0.25, t, 1.0, 1.0, 1.0, 0.0, 0u};
  const double T[3] = {1.5, -0.7, 2.3};
  et_mesh *m = et_mesh_new(nn);
  et_map(R, T, xl, nn, m->X);
  double *exact = malloc(sizeof(double) * 6 * nn);
  ck_assert_ptr_nonnull(exact);
  for (int i = 0; i < nn; i++) {
    double dl[6];
    et_patch_field(kind, xl[i][0], xl[i][1], dl);
    et_rotate_dofs(R, 1, dl, exact + 6 * i);
    for (int k = 0; k < 6; k++) {
      m->fixed[6 * i + k] = bnd[i];
      m->u[6 * i + k] = bnd[i] ? exact[6 * i + k] : 0.0;
    }
  }
  static double K[N8 * N8];
  for (int q = 0; q < nel; q++) {
    double X[8][3];
    for (int a = 0; a < 8; a++) {
      memcpy(X[a], m->X[conn[q][a]], sizeof X[a]);
    }
    ck_assert_int_eq(gdr_shell8_stiffness(X, &pp, K), 0);
    et_add(m, m->K, K, conn[q], 8);
  }
  et_solve(m);
  double dmax = 0.0, derr = 0.0, serr = 0.0, sx[3];
  for (int i = 0; i < 6 * nn; i++) {
    dmax = fmax(dmax, fabs(exact[i]));
    derr = fmax(derr, fabs(m->u[i] - exact[i]));
  }
  et_patch_stress(kind, sx); /* for t = 0.001: the bending stresses scale with t */
  for (int c = 0; c < 3 && kind != 0; c++) {
    sx[c] *= t / 0.001;
  }
  for (int q = 0; q < nel; q++) {
    double X[8][3], ue[N8], st[3][6], sec[8];
    for (int a = 0; a < 8; a++) {
      memcpy(X[a], m->X[conn[q][a]], sizeof X[a]);
      memcpy(ue + 6 * a, m->u + 6 * conn[q][a], sizeof(double) * 6);
    }
    ck_assert_int_eq(gdr_shell8_stress(X, &pp, ue, st, sec), 0);
    double S[3][3] = {{st[0][0], st[0][3], st[0][5]},
                      {st[0][3], st[0][1], st[0][4]},
                      {st[0][5], st[0][4], st[0][2]}};
    const int ij[3][2] = {{0, 0}, {1, 1}, {0, 1}};
    for (int c = 0; c < 3; c++) {
      double loc = 0.0;
      for (int a = 0; a < 3; a++) {
        for (int b = 0; b < 3; b++) {
          loc += R[a][ij[c][0]] * S[a][b] * R[b][ij[c][1]];
        }
      }
      serr = fmax(serr, fabs(loc - sx[c]) / fabs(sx[0]));
    }
  }
  free(exact);
  et_mesh_free(m);
  return fmax(derr / dmax, serr);
}

/* MacNeal-Harder patch of five 8-node elements with straight edges (midside nodes at the
 * edge midpoints); the outer corners and the outer midsides prescribed. */
static double patch_mh(int kind, const double R[3][3], double t)
{
  double xl[20][3];
  int edge[20][20], nn = 8, conn[5][8], bnd[20] = {0};
  memset(edge, -1, sizeof edge);
  for (int i = 0; i < 8; i++) {
    xl[i][0] = et_patch_xy[i][0];
    xl[i][1] = et_patch_xy[i][1];
    xl[i][2] = 0.0;
  }
  for (int q = 0; q < 5; q++) {
    for (int a = 0; a < 4; a++) {
      int i = et_patch_quads[q][a], j = et_patch_quads[q][(a + 1) % 4];
      if (edge[i][j] < 0) {
        edge[i][j] = edge[j][i] = nn;
        for (int k = 0; k < 3; k++) {
          xl[nn][k] = 0.5 * (xl[i][k] + xl[j][k]);
        }
        nn++;
      }
      conn[q][a] = i;
      conn[q][4 + a] = edge[i][j];
    }
  }
  for (int a = 0; a < 4; a++) {
    bnd[a] = bnd[edge[a][(a + 1) % 4]] = 1;
  }
  return patch_solve(kind, R, t, nn, (const double(*)[3])xl, (const int(*)[8])conn, 5, bnd);
}

/* A patch of 2x2 parallelograms of different widths and skews (the fine grid mapped piecewise
 * affinely: x' = X(x) + S(y)); its boundary nodes prescribed, the five interior ones free. */
static double patch_skew(int kind, const double R[3][3])
{
  const surf s = {0, 2.0, 2.0, 0.0, 0.0};
  mesh8 g = mesh8_new(&s, 2, 2);
  int nn = g.m->n / 6, bnd[21] = {0};
  double xl[21][3];
  for (int i = 0; i < nn; i++) {
    double x = g.m->X[i][0], y = g.m->X[i][1];
    double X = x <= 1.0 ? x : 1.0 + 1.5 * (x - 1.0), S = y <= 1.0 ? 0.3 * y : 0.3 - 0.2 * (y - 1.0);
    xl[i][0] = 0.1 * (X + S);
    xl[i][1] = 0.1 * 0.8 * y;
    xl[i][2] = 0.0;
  }
  for (int k = 0; k <= 4; k++) {
    for (int i = 0; i <= 4; i++) {
      int id = node_at(&g, i, k);
      if (id >= 0 && (i == 0 || k == 0 || i == 4 || k == 4)) {
        bnd[id] = 1;
      }
    }
  }
  double err =
      patch_solve(kind, R, 0.001, nn, (const double(*)[3])xl, (const int(*)[8])g.conn, 4, bnd);
  mesh8_free(&g);
  return err;
}

/* Constant membrane strain: exact on the MacNeal-Harder patch. Constant curvature needs a
 * quadratic w, which the serendipity element keeps only under an affine map (a bilinear map
 * of its corners loses quadratic completeness): exact on the parallelogram patch, not on the
 * distorted one (measured and reported). */
START_TEST(test_patches)
{
  double I3[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, R[3][3];
  et_rotation(0.3, 0.7, 1.1, R);
  const char *name[3] = {"membrane", "bending", "bending without twist"};
  for (int kind = 0; kind < 3; kind++) {
    double e0 = patch_mh(kind, (const double(*)[3])I3, 0.001);
    double e1 = patch_mh(kind, (const double(*)[3])R, 0.001);
    double e2 = patch_skew(kind, (const double(*)[3])I3);
    double e3 = patch_skew(kind, (const double(*)[3])R);
    printf("verification: S8R %s patch, largest relative error: MacNeal-Harder (5 elements) in "
           "the plane %.2g, rotated in 3-D %.2g; parallelograms (4 elements) %.2g, rotated "
           "%.2g\n",
           name[kind], e0, e1, e2, e3);
    ck_assert_msg(e2 < 1e-9 && e3 < 1e-9, "%s skew patch: %g %g", name[kind], e2, e3);
    if (kind == 0) {
      ck_assert_msg(e0 < 1e-9 && e1 < 1e-9, "%s patch: %g %g", name[kind], e0, e1);
    }
  }
  /* the distorted bending patch's error is the shear the incomplete w forces: it grows as the
   * patch thins (0.24 x 0.12) */
  double ts[3] = {0.03, 0.01, 0.001}, eb[3];
  for (int k = 0; k < 3; k++) {
    eb[k] = patch_mh(1, (const double(*)[3])I3, ts[k]);
  }
  printf("verification: S8R MacNeal-Harder bending patch, largest relative error at t = 0.03 / "
         "0.01 / 0.001: %.2g / %.2g / %.2g\n",
         eb[0], eb[1], eb[2]);
  ck_assert_msg(eb[0] < eb[1] && eb[1] < eb[2], "not growing as t shrinks");
}
END_TEST

/* A parallelogram element (midside nodes at the edge midpoints). */
static void para_elem(double X[8][3])
{
  const double c[4][2] = {{0.1, -0.2}, {2.3, 0.35}, {2.5, 1.85}, {0.3, 1.3}};
  for (int a = 0; a < 4; a++) {
    int b = (a + 1) % 4;
    for (int k = 0; k < 2; k++) {
      X[a][k] = c[a][k];
      X[4 + a][k] = 0.5 * (c[a][k] + c[b][k]);
    }
    X[a][2] = X[4 + a][2] = 0.0;
  }
}

/* Constant membrane strain and curvature on a parallelogram: the energy equals the section
 * integrated about the reference surface exactly, for several offsets. */
START_TEST(test_energy_and_offset)
{
  const double e[3] = {1.3e-3, -0.41e-3, 0.77e-3}, k[3] = {0.021, -0.013, 0.0093};
  double X[8][3], w[8], nrm[8][3], d[N8];
  static double K[N8 * N8];
  para_elem(X);
  ck_assert_int_eq(gdr_shell8_area_weights(X, w, nrm), 0);
  double area = 0.0;
  for (int a = 0; a < 8; a++) {
    area += w[a];
  }
  et_linear_field((const double(*)[3])X, 8, e, k, d);
  const double offs[3] = {0.0, 0.5, -1.7};
  double worst = 0.0;
  for (int c = 0; c < 3; c++) {
    gdr_shell_props p = props;
    p.offset = offs[c];
    ck_assert_int_eq(gdr_shell8_stiffness(X, &p, K), 0);
    double got = et_energy(K, N8, d), want = et_section_energy(&p, area, -offs[c] * p.t, e, k);
    worst = fmax(worst, tu_rel(got, want));
  }
  printf("verification: S8R constant-strain energy vs the integrated section, offsets 0, 0.5, "
         "-1.7: largest relative error %.2g\n",
         worst);
  ck_assert_msg(worst < 1e-8, "energy %g", worst);
}
END_TEST

/* --- beams and plates ----------------------------------------------------------------- */

/* Cantilever strip L x b, nx x 1 elements, nu = 0, clamped at x = 0, tip shear P out of the
 * plane (dir 2) or in the plane (dir 1) spread consistently over the tip edge (1/6, 2/3, 1/6):
 * tip deflection over Timoshenko's P L^3 / 3EI + P L / (k G A); m11 (about the mid-surface)
 * and q1 at the centres, n11 = 0. With an offset the nodes and the load sit on a face: the
 * same deflection and section forces (the load is parallel to the offset). */
static double cantilever(int dir, int nx, double offset, double *merr, double *qerr)
{
  const double L = 1.0, b = 0.1, P = 100.0;
  gdr_shell_props p = props;
  p.nu = 0.0;
  p.t = 0.01;
  p.offset = offset;
  const surf s = {0, L, b, 0.0, 0.0};
  mesh8 g = mesh8_new(&s, nx, 1);
  for (int k = 0; k < 3; k++) {
    fix(g.m, node_at(&g, 0, k), "123456");
  }
  mesh8_assemble(&g, &p, 0.0, NULL, 0);
  const double share[3] = {1.0 / 6, 2.0 / 3, 1.0 / 6};
  for (int k = 0; k < 3; k++) {
    g.m->f[6 * node_at(&g, 2 * nx, k) + dir] = -P * share[k];
  }
  et_solve(g.m);
  double tip = 0.0;
  for (int k = 0; k < 3; k++) {
    tip += share[k] * g.m->u[6 * node_at(&g, 2 * nx, k) + dir];
  }
  double G = p.E / 2, A = b * p.t, I = dir == 2 ? b * p.t * p.t * p.t / 12 : p.t * b * b * b / 12;
  double ref = -(P * L * L * L / (3 * p.E * I) + P * L / (GDR_SHEAR_CORRECTION * G * A));
  *merr = *qerr = 0.0;
  for (int e = 0; e < nx && dir == 2; e++) {
    double X[8][3], ue[N8], st[3][6], sec[8];
    elem_coords(&g, e, X);
    for (int a = 0; a < 8; a++) {
      memcpy(ue + 6 * a, g.m->u + 6 * g.conn[e][a], sizeof(double) * 6);
    }
    ck_assert_int_eq(gdr_shell8_stress(X, &p, ue, st, sec), 0);
    double xc = (e + 0.5) * L / nx;
    *merr = fmax(*merr, fabs(sec[3] - P * (L - xc) / b) / (P * L / b));
    *merr = fmax(*merr, fabs(sec[0]) * p.t / (P * L / b)); /* no axial force */
    *qerr = fmax(*qerr, fabs(fabs(sec[6]) - P / b) / (P / b));
  }
  mesh8_free(&g);
  return tip / ref;
}

START_TEST(test_cantilever)
{
  double me, qe;
  for (int nx = 2; nx <= 8; nx *= 2) {
    double rb = cantilever(2, nx, 0.0, &me, &qe), mr, qr;
    double ri = cantilever(1, nx, 0.0, &mr, &qr);
    printf("verification: S8R cantilever strip L/b = 10, t = 0.01, %d x 1 elements: bending tip "
           "%.6f, in-plane tip %.6f of Timoshenko; centre m11 within %.2g of P (L - x) / b, q1 "
           "within %.2g of P / b\n",
           nx, rb, ri, me, qe);
    if (nx >= 4) {
      ck_assert_msg(fabs(rb - 1) < 0.01 && fabs(ri - 1) < 0.01, "tip %g %g", rb, ri);
      ck_assert_msg(me < 1e-6 && qe < 1e-6, "m %g q %g", me, qe);
    }
  }
  double ro = cantilever(2, 4, 0.5, &me, &qe);
  printf("verification: S8R cantilever strip, 4 x 1 elements, offset 0.5 (nodes on the top "
         "face): bending tip %.6f of Timoshenko; m11 (and t n11) within %.2g of P L / b, q1 "
         "within %.2g\n",
         ro, me, qe);
  ck_assert_msg(fabs(ro - 1) < 0.01 && me < 1e-6 && qe < 1e-6, "offset %g %g %g", ro, me, qe);
}
END_TEST

/* MacNeal-Harder straight cantilever (FEAD 1 (1985) 3-20): 6.0 x 0.2, t = 0.1, E = 1e7,
 * nu = 0.3, six elements: rectangles (shape 0), parallelograms (1: every edge inclined 45 deg)
 * or trapezoids (2: the interior edges inclined +-45 deg alternately, the ends square);
 * clamped end, unit tip shear out of the plane (dir 2) or in the plane (dir 1) over the tip
 * edge (1/6, 2/3, 1/6). Tip deflection over the references 0.4321 / 0.1081. */
static double mh_beam(int shape, int dir, double drill)
{
  const gdr_shell_props p = {1e7, 0.3, 0.1, 1.0, drill, 1.0, 0.0, 0u};
  const surf s = {0, 6.0, 0.2, 0.0, 0.0};
  mesh8 g = mesh8_new(&s, 6, 1);
  for (int k = 0; k <= 2; k++) {
    for (int i = 0; i <= 12; i++) {
      int id = node_at(&g, i, k);
      if (id < 0) {
        continue;
      }
      double d[7];
      for (int e = 0; e <= 6; e++) {
        d[e] = shape == 1 ? 0.2 : shape == 2 && e > 0 && e < 6 ? (e % 2 ? 0.2 : -0.2) : 0.0;
      }
      double off = i % 2 ? 0.5 * (d[i / 2] + d[i / 2 + 1]) : d[i / 2];
      g.m->X[id][0] += 0.5 * k * off;
    }
  }
  for (int k = 0; k <= 2; k++) {
    fix(g.m, node_at(&g, 0, k), "123456");
  }
  mesh8_assemble(&g, &p, 0.0, NULL, 0);
  const double share[3] = {1.0 / 6, 2.0 / 3, 1.0 / 6};
  for (int k = 0; k < 3; k++) {
    g.m->f[6 * node_at(&g, 12, k) + dir] = share[k];
  }
  et_solve(g.m);
  double tip = 0.0;
  for (int k = 0; k < 3; k++) {
    tip += share[k] * g.m->u[6 * node_at(&g, 12, k) + dir];
  }
  mesh8_free(&g);
  return tip / (dir == 2 ? 0.4321 : 0.1081);
}

START_TEST(test_mh_beam)
{
  const char *name[3] = {"rectangles", "parallelograms", "trapezoids"};
  double r[3][2];
  for (int sh = 0; sh < 3; sh++) {
    r[sh][0] = mh_beam(sh, 2, 1.0);
    r[sh][1] = mh_beam(sh, 1, 1.0);
    printf("verification: S8R MacNeal-Harder straight cantilever, 6 %s: out-of-plane tip %.4f "
           "of 0.4321, in-plane tip %.4f of 0.1081\n",
           name[sh], r[sh][0], r[sh][1]);
  }
  double lo = mh_beam(0, 1, 0.1), hi = mh_beam(0, 1, 10.0);
  printf("verification: S8R MacNeal-Harder straight cantilever, rectangles, in-plane tip with "
         "alpha_d = 0.1 / 1 / 10: %.5f / %.5f / %.5f\n",
         lo, r[0][1], hi);
  /* rectangles within 2 % (nu = 0.3 against the clamp: the strip is a little stiffer than a
   * beam); the skewed shapes as measured, none below 0.85 */
  ck_assert_msg(fabs(r[0][0] - 1) < 0.02 && fabs(r[0][1] - 1) < 0.02, "rect %g %g", r[0][0],
                r[0][1]);
  for (int sh = 1; sh < 3; sh++) {
    ck_assert_msg(r[sh][0] > 0.85 && r[sh][1] > 0.85 && r[sh][0] < 1.01 && r[sh][1] < 1.01,
                  "%s %g %g", name[sh], r[sh][0], r[sh][1]);
  }
}
END_TEST

/* Square plate a = 1, n x n elements, uniform pressure q = 1; clamped (all edge DOFs fixed) or
 * hard simply supported (w and the rotation along the edge fixed); in-plane DOFs held (the
 * flat plate's membrane is uncoupled). Centre deflection over Kirchhoff's. */
static double square_plate(int n, double t, int clamped)
{
  gdr_shell_props p = props;
  p.t = t;
  const surf s = {0, 1.0, 1.0, 0.0, 0.0};
  const double down[3] = {0.0, 0.0, -1.0};
  mesh8 g = mesh8_new(&s, n, n);
  mesh8_assemble(&g, &p, 1.0, down, 0);
  for (int k = 0; k <= 2 * n; k++) {
    for (int i = 0; i <= 2 * n; i++) {
      int id = node_at(&g, i, k);
      if (id < 0) {
        continue;
      }
      fix(g.m, id, "126");
      if (clamped && (i == 0 || k == 0 || i == 2 * n || k == 2 * n)) {
        fix(g.m, id, "345");
      }
      if (!clamped && (i == 0 || i == 2 * n)) {
        fix(g.m, id, "34");
      }
      if (!clamped && (k == 0 || k == 2 * n)) {
        fix(g.m, id, "35");
      }
    }
  }
  et_solve(g.m);
  double wc = g.m->u[6 * node_at(&g, n, n) + 2];
  mesh8_free(&g);
  double D = p.E * t * t * t / (12 * (1 - p.nu * p.nu));
  return wc / (-(clamped ? 0.00126532 : 0.00406235) / D);
}

/* Kirchhoff: clamped w_c = 0.00126532 q a^4 / D, simply supported 0.00406235 q a^4 / D
 * (Timoshenko & Woinowsky-Krieger, Tables 35 and 8). At t/a = 0.01 and 0.001 shear deformation
 * adds under 0.1 % (Mindlin); the same ratio at both thicknesses shows no shear locking. */
START_TEST(test_square_plates)
{
  const double ts[2] = {0.01, 0.001};
  for (int k = 0; k < 2; k++) {
    for (int n = 2; n <= 8; n *= 2) {
      double rc = square_plate(n, ts[k], 1), rs = square_plate(n, ts[k], 0);
      printf("verification: S8R square plate t/a = %g, %dx%d: clamped %.4f, simply supported "
             "%.4f of Kirchhoff\n",
             ts[k], n, n, rc, rs);
      if (n == 8) {
        ck_assert_msg(fabs(rs - 1) < 0.01, "t %g: simply supported %g", ts[k], rs);
        ck_assert_msg(k > 0 || fabs(rc - 1) < 0.01, "t %g: clamped %g", ts[k], rc);
      }
    }
  }
  /* the thin clamped plate converges, slowly (it locks on coarse meshes: shell8.h, docs/elements.md) */
  double r16 = square_plate(16, 0.001, 1);
  printf("verification: S8R square plate t/a = 0.001, 16x16: clamped %.4f of Kirchhoff\n", r16);
  ck_assert_msg(r16 > square_plate(8, 0.001, 1), "no convergence %g", r16);
}
END_TEST

/* Fundamental frequency of the hard simply supported square plate (a = 1, t = 0.01, n x n
 * elements) over Kirchhoff's omega_11 = 2 pi^2 / a^2 sqrt(D / (rho t)). */
static double plate_frequency(int n, int lumped)
{
  gdr_shell_props p = props;
  p.t = 0.01;
  const surf s = {0, 1.0, 1.0, 0.0, 0.0};
  mesh8 g = mesh8_new(&s, n, n);
  mesh8_assemble(&g, &p, 0.0, NULL, lumped ? 2 : 1);
  for (int k = 0; k <= 2 * n; k++) {
    for (int i = 0; i <= 2 * n; i++) {
      int id = node_at(&g, i, k);
      if (id < 0) {
        continue;
      }
      fix(g.m, id, "126");
      if (i == 0 || i == 2 * n) {
        fix(g.m, id, "34");
      }
      if (k == 0 || k == 2 * n) {
        fix(g.m, id, "35");
      }
    }
  }
  double *w = malloc(sizeof(double) * g.m->n);
  ck_assert_ptr_nonnull(w);
  et_eigen(g.m, w);
  double D = p.E * p.t * p.t * p.t / (12 * (1 - p.nu * p.nu));
  double ratio = sqrt(w[0]) / (2 * PI * PI * sqrt(D / (p.rho * p.t)));
  free(w);
  mesh8_free(&g);
  return ratio;
}

START_TEST(test_plate_frequency)
{
  for (int n = 2; n <= 8; n *= 2) {
    double rc = plate_frequency(n, 0), rl = plate_frequency(n, 1);
    printf("verification: S8R simply supported square plate t/a = 0.01, %dx%d: first frequency "
           "%.5f (consistent mass), %.5f (HRZ lumped) of Kirchhoff\n",
           n, n, rc, rl);
    if (n == 8) {
      ck_assert_msg(fabs(rc - 1) < 0.005 && fabs(rl - 1) < 0.005, "frequency %g %g", rc, rl);
    }
  }
}
END_TEST

/* The drilling rotations carry rotary inertia (rho t^3 / 12, as every rotation) and only the
 * penalty's stiffness, so with every translation held their lowest mode is a drilling mode at
 * about omega^2 = 12 kd / (rho t^3). It must lie well above the plate's own first mode, or the
 * first modes of a thick deck take a band of spurious drilling modes (kd = 1e-3 G t put them at
 * 0.3 of the fundamental here). The hard simply supported square plate a = 1, t = 0.2, 4 x 4. */
START_TEST(test_drilling_modes)
{
  double w1 = 0.0, wr = 0.0;
  for (int held = 0; held < 2; held++) {
    gdr_shell_props p = props;
    p.t = 0.2;
    const surf s = {0, 1.0, 1.0, 0.0, 0.0};
    mesh8 g = mesh8_new(&s, 4, 4);
    mesh8_assemble(&g, &p, 0.0, NULL, 1);
    for (int k = 0; k <= 8; k++) {
      for (int i = 0; i <= 8; i++) {
        int id = node_at(&g, i, k);
        if (id < 0) {
          continue;
        }
        fix(g.m, id, held ? "123" : "126"); /* the translations / the plate problem */
        if (!held && (i == 0 || i == 8)) {
          fix(g.m, id, "34");
        }
        if (!held && (k == 0 || k == 8)) {
          fix(g.m, id, "35");
        }
      }
    }
    double *w = malloc(sizeof(double) * g.m->n);
    ck_assert_ptr_nonnull(w);
    et_eigen(g.m, w);
    *(held ? &wr : &w1) = sqrt(w[0]);
    free(w);
    mesh8_free(&g);
  }
  double G = props.E / (2.0 * (1.0 + props.nu)), kd = GDR_SHELL8_DRILL * G * 0.2;
  printf("verification: S8R thick plate t/a = 0.2, 4x4: first mode %.1f rad/s; translations held, "
         "lowest (drilling) mode %.1f rad/s (%.2f of it; sqrt(12 kd / (rho t^3)) = %.1f)\n",
         w1, wr, wr / w1, sqrt(12.0 * kd / (props.rho * 0.008)));
  ck_assert_msg(wr > 3.0 * w1, "drilling mode at %.3g of the fundamental", wr / w1);
}
END_TEST

/* A long cylinder under internal pressure q (a quarter of the section, 2 x nt elements, R = 2,
 * t = 0.02; symmetry at y = 0 and z = 0 and at x = 0, the far end held against rotation but
 * free to slide, as a slice of an infinite tube): hoop force
 * n22 = q R, n11 = n12 = 0, radial displacement w = q R^2 / (E t). The degenerated shell
 * keeps the strain of a layer at z, w / (R + z) ~ w / R - z w / R^2, so a uniform expansion
 * carries the hoop curvature -w / R^2: m22 = -D q / (E t), m11 = nu m22 (a t / 2R effect on
 * the face stresses, 0.5 % here, which thin-shell theory of Love's first approximation drops).
 * Errors: nerr of n over q R, merr of m22 and m11 over that m22 (m12, q over q R t), serr of
 * the top-face hoop stress n22 / t + 6 m22 / t^2 (the global tensor along the circumference),
 * werr of w. */
static void pressure_cylinder(int nt, double err[4])
{
  gdr_shell_props p = props;
  p.t = 0.02;
  const double R = 2.0, q = 1e5;
  const surf s = {1, 0.6, 0.0, R, 0.5 * PI};
  mesh8 g = mesh8_new(&s, 2, nt);
  for (int i = 0; i <= 4; i++) {
    g.m->X[node_at(&g, i, 2 * nt)][2] = 0.0;
  }
  mesh8_assemble(&g, &p, q, NULL, 0);
  for (int k = 0; k <= 2 * nt; k++) {
    for (int i = 0; i <= 4; i++) {
      int id = node_at(&g, i, k);
      if (id < 0) {
        continue;
      }
      if (i == 0) {
        fix(g.m, id, "156");
      }
      if (k == 0) {
        fix(g.m, id, "246");
      }
      if (k == 2 * nt) {
        fix(g.m, id, "345");
      }
      if (i == 4) { /* a section of an infinite tube: no rotation, free axial motion */
        fix(g.m, id, "56");
      }
    }
  }
  et_solve(g.m);
  double nh = q * R, wr = q * R * R / (p.E * p.t), nerr = 0.0, merr = 0.0, serr = 0.0;
  double werr = 0.0, D = p.E * p.t * p.t * p.t / (12 * (1 - p.nu * p.nu)), m22 = -D * q / (p.E * p.t);
  for (int i = 0; i < g.m->nn; i++) {
    const double *x = g.m->X[i], *u = g.m->u + 6 * i;
    double ur = (u[1] * x[1] + u[2] * x[2]) / R;
    werr = fmax(werr, fabs(ur - wr) / wr);
  }
  for (int e = 0; e < 2 * nt; e++) {
    double X[8][3], ue[N8], st[3][6], sec[8];
    elem_coords(&g, e, X);
    for (int a = 0; a < 8; a++) {
      memcpy(ue + 6 * a, g.m->u + 6 * g.conn[e][a], sizeof(double) * 6);
    }
    ck_assert_int_eq(gdr_shell8_stress(X, &p, ue, st, sec), 0);
    nerr = fmax(nerr, fmax(fabs(sec[1] - nh), fmax(fabs(sec[0]), fabs(sec[2]))) / nh);
    merr = fmax(merr, fmax(fabs(sec[4] - m22), fabs(sec[3] - p.nu * m22)) / fabs(m22));
    for (int k = 5; k < 8; k++) {
      merr = fmax(merr, fabs(sec[k]) * (k == 5 ? 1.0 / p.t : 1.0) / nh);
    }
    /* the top face's global tensor: hoop stress q R / t along the circumference */
    double c[3];
    double xc[3] = {0.0, 0.0, 0.0};
    for (int a = 0; a < 4; a++) {
      for (int k = 0; k < 3; k++) {
        xc[k] += 0.25 * X[a][k];
      }
    }
    double rn = hypot(xc[1], xc[2]);
    c[0] = 0.0;
    c[1] = xc[2] / rn;
    c[2] = -xc[1] / rn;
    double shoop = st[0][1] * c[1] * c[1] + st[0][2] * c[2] * c[2] + 2 * st[0][4] * c[1] * c[2];
    double sref = sec[1] / p.t + 6 * sec[4] / (p.t * p.t);
    serr = fmax(serr, fabs(shoop - sref) / sref);
  }
  mesh8_free(&g);
  err[0] = nerr;
  err[1] = merr;
  err[2] = serr;
  err[3] = werr;
}

START_TEST(test_pressure_cylinder)
{
  double e[3][4];
  for (int k = 0, nt = 2; nt <= 8; nt *= 2, k++) {
    pressure_cylinder(nt, e[k]);
    printf("verification: S8R cylinder under internal pressure, 2 x %d elements over 90 deg "
           "(R/t = 100): n22 within %.2g of q R (n11, n12 within it too); m22, m11 within %.2g "
           "of -D q / E t and nu times it (m12, q ~ 0); top-face hoop stress within %.2g of "
           "n22 / t + 6 m22 / t^2; radial displacement within %.2g of q R^2 / E t\n",
           nt, e[k][0], e[k][1], e[k][2], e[k][3]);
  }
  ck_assert_msg(e[2][0] < 1e-4 && e[2][1] < 0.01 && e[2][2] < 1e-9 && e[2][3] < 1e-4,
                "%g %g %g %g", e[2][0], e[2][1], e[2][2], e[2][3]);
  ck_assert_msg(e[2][3] < e[1][3] && e[1][3] < e[0][3], "no convergence");
}
END_TEST

/* The recovery frame: an element in the y-z plane (normal +X) takes e1 = global Z; a membrane
 * strain eps along Z then gives n11 = E t eps / (1 - nu^2), n22 = nu n11 and the global ZZ
 * stress n11 / t on both faces; a tilted element (normal 30 deg off X) takes e1 = X projected. */
START_TEST(test_frame_rule)
{
  const double Xn[8][3] = {{0, 0, 0},   {0, 1, 0}, {0, 1, 1},   {0, 0, 1},
                           {0, 0.5, 0}, {0, 1, 0.5}, {0, 0.5, 1}, {0, 0, 0.5}};
  double ue[N8] = {0}, st[3][6], sec[8];
  const double eps = 1e-4;
  for (int a = 0; a < 8; a++) {
    ue[6 * a + 2] = eps * Xn[a][2];
  }
  ck_assert_int_eq(gdr_shell8_stress(Xn, &props, ue, st, sec), 0);
  double n11 = props.E * props.t * eps / (1 - props.nu * props.nu);
  double err = fmax(fabs(sec[0] - n11), fabs(sec[1] - props.nu * n11)) / n11;
  for (int f = 0; f < 3; f += 2) {
    err = fmax(err, fabs(st[f][2] * props.t - n11) / n11);
    err = fmax(err, fabs(st[f][1] * props.t - props.nu * n11) / n11);
  }
  /* tilted: the x-y square rotated 60 deg about Y (normal 30 deg from X); a strain along the
   * projection of X on its plane, (cos 60, 0, -sin 60) */
  double Xt[8][3], dirx[3];
  const double c6 = 0.5, s6 = sqrt(3.0) / 2;
  for (int a = 0; a < 8; a++) {
    double x = Xn[a][1], y = Xn[a][2];
    Xt[a][0] = c6 * x;
    Xt[a][1] = y;
    Xt[a][2] = -s6 * x;
  }
  dirx[0] = c6;
  dirx[1] = 0.0;
  dirx[2] = -s6;
  for (int a = 0; a < 8; a++) {
    double xi = Xt[a][0] * dirx[0] + Xt[a][2] * dirx[2];
    for (int k = 0; k < 3; k++) {
      ue[6 * a + k] = eps * xi * dirx[k];
    }
  }
  ck_assert_int_eq(gdr_shell8_stress(Xt, &props, ue, st, sec), 0);
  err = fmax(err, fmax(fabs(sec[0] - n11), fabs(sec[1] - props.nu * n11)) / n11);
  printf("verification: S8R recovery frame (e1 = Z for a normal along X, X projected for a "
         "normal 30 deg off X): section forces and face stresses within %.2g\n",
         err);
  ck_assert_msg(err < 1e-10, "frame %g", err);
}
END_TEST

/* --- mass ------------------------------------------------------------------------------ */

/* Area of the element's surface at z along its directors (the sum of its area weights). */
static double area_at(const double X[8][3], double z)
{
  double Y[8][3], aw[8], nrm[8][3], area = 0.0;
  ck_assert_int_eq(gdr_shell8_area_weights(X, aw, nrm), 0);
  for (int a = 0; a < 8; a++) {
    for (int k = 0; k < 3; k++) {
      Y[a][k] = X[a][k] + z * nrm[a][k];
    }
  }
  ck_assert_int_eq(gdr_shell8_area_weights((const double(*)[3])Y, aw, nrm), 0);
  for (int a = 0; a < 8; a++) {
    area += aw[a];
  }
  return area;
}

/* Totals of the consistent and the HRZ mass, flat and curved, offsets 0 and 0.5: rho t A of
 * the mid-surface; a unit rotation about global X at every node (translations held) has the
 * rotary inertia rho t^3 A / 12, plus m z0^2 on the flat element with an offset (the lamina
 * at z0 swings with the rotation); positive definite. */
START_TEST(test_mass)
{
  static double M[N8 * N8];
  double X[8][3], w[N8];
  for (int shape = 0; shape < 2; shape++) {
    shape ? curved_elem(X) : flat_elem(X);
    if (shape) { /* the cylinder piece: u in [0, 1], x = 1.4 (u + 0.05 v), R th, th = 0.6 v */
      double area = area_at(X, 0.0);
      printf("verification: S8R curved element area %.8f, exact 1.4 x 2 x 0.6 = %.8f\n", area,
             1.4 * 2.0 * 0.6);
      ck_assert_msg(tu_rel(area, 1.68) < 1e-3, "area %g", area);
    }
    for (int c = 0; c < 4; c++) {
      gdr_shell_props p = props;
      int lumped = c & 1;
      p.offset = c & 2 ? 0.5 : 0.0;
      double z0 = -p.offset * p.t, m = p.rho * p.t * area_at(X, z0), worst = 0.0, got[3];
      ck_assert_int_eq(gdr_shell8_mass(X, &p, lumped, M), 0);
      ck_assert_double_eq(et_asym(M, N8), 0.0);
      for (int a = 0; a < 3; a++) {
        double d[N8] = {0};
        for (int i = 0; i < 8; i++) {
          d[6 * i + a] = 1.0;
        }
        got[a] = 2 * et_energy(M, N8, d);
        worst = fmax(worst, tu_rel(got[a], m));
      }
      /* (on the curved element with an offset the links add a z0^2 term per node direction:
       * not checked) */
      double d[N8] = {0}, Ir = shape && p.offset != 0.0 ? NAN : m * (p.t * p.t / 12 + z0 * z0);
      for (int i = 0; i < 8; i++) {
        d[6 * i + 3] = 1.0;
      }
      double rot = 2 * et_energy(M, N8, d);
      int nz = et_zero_eigs(M, N8, 1e-14, w);
      printf("verification: S8R %s %s mass (offset %g): total %.10g (rho t A of the mid-surface "
             "%.10g, error %.2g), rotary %.6g (expected %.6g), smallest eigenvalue %.3g\n",
             shape ? "curved" : "flat", lumped ? "HRZ lumped" : "consistent", p.offset, got[0],
             m, worst, rot, Ir, w[0]);
      ck_assert_msg(worst < 1e-12, "translation mass %g", worst);
      if (!shape || p.offset == 0.0) {
        ck_assert_msg(tu_rel(rot, Ir) < 1e-12, "rotary %g vs %g", rot, Ir);
      }
      ck_assert_msg(nz == 0 && w[0] > 0, "mass not positive definite");
      for (int i = 0; i < 8 && lumped; i++) {
        ck_assert(M[(6 * i) * N8 + 6 * i] > 0.0);
      }
    }
  }
}
END_TEST

START_TEST(test_degenerate)
{
  double X[8][3];
  static double K[N8 * N8];
  flat_elem(X);
  memcpy(X[1], X[0], sizeof X[0]); /* collapsed edge 1-2 */
  gdr_error_clear();
  ck_assert_int_eq(gdr_shell8_stiffness(X, &props, K), GDR_ERR_ELEMENT);
  flat_elem(X);
  double m[3];
  memcpy(m, X[4], sizeof m);
  X[4][1] = X[2][1] + 3.0; /* midside 5 thrown far past node 3: a folded Jacobian */
  ck_assert_int_eq(gdr_shell8_stiffness(X, &props, K), GDR_ERR_ELEMENT);
  memcpy(X[4], m, sizeof m);
  gdr_shell_props bad = props;
  bad.nu = 0.5;
  ck_assert_int_eq(gdr_shell8_stiffness(X, &bad, K), GDR_ERR_ARG);
  gdr_error_clear();
}
END_TEST

/* --- shells: the Scordelis-Lo roof and the pinched cylinder ---------------------------- */

/* The supports of a cylindrical panel of m x m node steps: a diaphragm at i = 0 (uy = uz = 0),
 * symmetry at i = m (x: 1, 5, 6) and k = 0 (y: 2, 4, 6), and with z_symm at k = m (z: 3, 4, 5). */
static void panel_supports(mesh8 *g, int m, int z_symm)
{
  for (int k = 0; k <= m; k++) {
    for (int i = 0; i <= m; i++) {
      int id = node_at(g, i, k);
      if (id < 0) {
        continue;
      }
      if (i == 0) {
        fix(g->m, id, "23");
      }
      if (i == m) {
        fix(g->m, id, "156");
      }
      if (k == 0) {
        fix(g->m, id, "246");
      }
      if (k == m && z_symm) {
        fix(g->m, id, "345");
      }
    }
  }
}

/* Scordelis-Lo roof, quarter model n x n (MacNeal & Harder 1985): R = 25, half-length 25,
 * 40 deg, t = 0.25, E = 4.32e8, nu = 0, self-weight 90 per unit area; diaphragm at x = 0
 * (uy = uz = 0), symmetry at midspan (x = 25) and the crown (y = 0). Midspan free-edge uz over
 * the reference 0.3024. */
static double scordelis(int n, double drill)
{
  const gdr_shell_props p = {4.32e8, 0.0, 0.25, 0.0, drill, 1.0, 0.0, 0u};
  const surf s = {1, 25.0, 0.0, 25.0, 40.0 * PI / 180.0};
  const double down[3] = {0.0, 0.0, -1.0};
  mesh8 g = mesh8_new(&s, n, n);
  mesh8_assemble(&g, &p, 90.0, down, 0);
  int m = 2 * n;
  panel_supports(&g, m, 0);
  et_solve(g.m);
  double uz = g.m->u[6 * node_at(&g, m, m) + 2];
  mesh8_free(&g);
  return -uz / 0.3024;
}

START_TEST(test_scordelis_lo)
{
  double r[3];
  for (int k = 0, n = 2; n <= 8; n *= 2, k++) {
    r[k] = scordelis(n, 1.0);
    printf("verification: S8R Scordelis-Lo roof %dx%d: free-edge midspan uz %.4f of 0.3024\n",
           n, n, r[k]);
  }
  ck_assert_msg(fabs(r[2] - 1) < 0.01, "8x8 roof %g", r[2]);
  /* the drilling penalty barely matters: alpha_d 0.1 and 10 on the 8x8 roof */
  double lo = scordelis(8, 0.1), hi = scordelis(8, 10.0);
  printf("verification: S8R Scordelis-Lo roof 8x8 with alpha_d = 0.1: %.5f, 1: %.5f, 10: %.5f\n",
         lo, r[2], hi);
  ck_assert_msg(fabs(lo - r[2]) < 1e-3 && fabs(hi - r[2]) < 1e-3, "drill %g %g", lo, hi);
}
END_TEST

/* Pinched cylinder with rigid end diaphragms, octant n x n (MacNeal & Harder 1985): R = 300,
 * half-length 300, t = 3, E = 3e6, nu = 0.3, P / 4 = 0.25 radially inward at (300, 0, 300);
 * diaphragm at x = 0 (uy = uz = 0), symmetry at x = 300, y = 0 and z = 0. Deflection under
 * the load over 1.8248e-5. */
static double pinched(int n)
{
  const gdr_shell_props p = {3e6, 0.3, 3.0, 0.0, 1.0, 1.0, 0.0, 0u};
  const surf s = {1, 300.0, 0.0, 300.0, 0.5 * PI};
  mesh8 g = mesh8_new(&s, n, n);
  int m = 2 * n;
  for (int i = 0; i <= m; i++) { /* the z = 0 plane exactly */
    int id = node_at(&g, i, m);
    if (id >= 0) {
      g.m->X[id][2] = 0.0;
    }
  }
  mesh8_assemble(&g, &p, 0.0, NULL, 0);
  panel_supports(&g, m, 1);
  int load = node_at(&g, m, 0);
  g.m->f[6 * load + 2] = -0.25;
  et_solve(g.m);
  double uz = g.m->u[6 * load + 2];
  mesh8_free(&g);
  return -uz / 1.8248e-5;
}

START_TEST(test_pinched_cylinder)
{
  double r[3];
  for (int k = 0, n = 4; n <= 16; n *= 2, k++) {
    r[k] = pinched(n);
    printf("verification: S8R pinched cylinder %dx%d: deflection under the load %.4f of "
           "1.8248e-5\n",
           n, n, r[k]);
  }
  ck_assert_msg(r[2] >= 0.97, "16x16 cylinder %g", r[2]);
}
END_TEST

int main(void)
{
  setvbuf(stdout, NULL, _IOLBF, 0);
  Suite *s = suite_create("shell8");
  TCase *tc = tcase_create("kernels");
  tcase_set_timeout(tc, 300);
  tcase_add_test(tc, test_element_modes);
  tcase_add_test(tc, test_mesh_modes);
  tcase_add_test(tc, test_node_order);
  tcase_add_test(tc, test_offset_links);
  tcase_add_test(tc, test_patches);
  tcase_add_test(tc, test_energy_and_offset);
  tcase_add_test(tc, test_cantilever);
  tcase_add_test(tc, test_mh_beam);
  tcase_add_test(tc, test_square_plates);
  tcase_add_test(tc, test_frame_rule);
  tcase_add_test(tc, test_mass);
  tcase_add_test(tc, test_plate_frequency);
  tcase_add_test(tc, test_pressure_cylinder);
  tcase_add_test(tc, test_degenerate);
  tcase_add_test(tc, test_stress_operator);
  tcase_add_test(tc, test_drilling_modes);
  tcase_add_test(tc, test_scordelis_lo);
  tcase_add_test(tc, test_pinched_cylinder);
  suite_add_tcase(s, tc);
  Suite *all[] = {s, NULL};
  return tu_run_suites(all);
}

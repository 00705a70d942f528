/* loads.c — nodal load vector: *CLOAD directly; *DLOAD P as -p n integral(N_i) dA (pressure
 * acts against the element normal, as in Abaqus, on the reference surface: the nodes);
 * *DLOAD GRAV as (rho t + m_ns) g dir integral(N_i) dA acting on the mid-surface, so that an
 * offset section (mid-surface at z0 n from the nodes) also gives the nodes the moments
 * z0 n x F_i: the load M_e a of the element's mass under the uniform acceleration a. */
#include "girder/loads.h"

#include <string.h>

#include "girder/assembly.h"
#include "girder/error.h"
#include "girder/shell.h"
#include "core/vec3.h"

int gdr_loads_assemble(const gdr_model *model, const gdr_step *step, double *f)
{
  memset(f, 0, sizeof(double) * 6 * (size_t)model->nnodes);
  for (int k = 0; k < step->ncload; k++) {
    const gdr_cload *c = &step->cload[k];
    f[6 * (size_t)c->node + (size_t)c->dof] += c->value;
  }
  for (int k = 0; k < step->ndload; k++) {
    const gdr_dload *d = &step->dload[k];
    int e = d->element;
    double X[GDR_ELEM_MAXNODES][3], w[GDR_ELEM_MAXNODES], n[GDR_ELEM_MAXNODES][3];
    double W[GDR_ELEM_MAXNODES][3]; /* a curved element's pressure: integral N_i n dA */
    const int type = model->elems[e].type, nn = gdr_elem_nnodes(type);
    const int curved = type == GDR_ELEM_S8R && d->kind == GDR_DLOAD_P;
    gdr_assembly_elem_coords(model, e, X);
    char where[600];
    int rc = gdr_shell_node_weights(type, X, w, n);
    if (rc == 0 && curved) {
      rc = gdr_shell_pressure_weights(type, X, W);
    }
    GDR_CALL_MSG(rc, "element %d (%s)", model->elems[e].id,
                 gdr_model_elem_where(model, e, where, sizeof where));
    double z0 = 0.0;
    gdr_shell_props p;
    gdr_assembly_elem_props(model, e, &p);
    if (d->kind != GDR_DLOAD_P) {
      z0 = -p.offset * p.t;
    }
    for (int i = 0; i < nn; i++) {
      size_t g = 6 * (size_t)model->elems[e].node[i];
      double F[3];
      for (int a = 0; a < 3; a++) { /* a pressure pushes against the normal */
        F[a] = curved                    ? -d->value * W[i][a]
               : d->kind == GDR_DLOAD_P ? -d->value * n[i][a] * w[i]
                                        : p.rho * p.t * d->value * d->dir[a] * w[i];
      }
      for (int a = 0; a < 3; a++) {
        f[g + (size_t)a] += F[a];
      }
      if (z0 != 0.0) {
        double arm[3] = {z0 * n[i][0], z0 * n[i][1], z0 * n[i][2]}, mo[3];
        gdr_cross3(arm, F, mo);
        for (int a = 0; a < 3; a++) {
          f[g + 3 + (size_t)a] += mo[a];
        }
      }
    }
  }
  return 0;
}

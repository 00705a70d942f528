/* describe.c — a read deck in words, for `girder info` and `girder check`: the model (sizes,
 * extent, materials, sections with area and mass, sets), the vehicles (axles, static loads,
 * gross mass) and the steps with their procedures. */
#include "girder/describe.h"

#include <math.h>
#include <string.h>

#include "girder/error.h"
#include "girder/procedure.h"
#include "girder/units.h"
#include "girder/vbi_deck.h"
#include "girder/vehicle.h"

void gdr_describe_model(const gdr_input *in, FILE *o)
{
  const gdr_model *m = in->model;
  int ntype[GDR_ELEM_NTYPES] = {0};
  for (int e = 0; e < m->nelems; e++) {
    if (m->elems[e].type >= 0 && m->elems[e].type < GDR_ELEM_NTYPES) {
      ntype[m->elems[e].type]++;
    }
  }
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for (int i = 0; i < m->nnodes; i++) {
    for (int d = 0; d < 3; d++) {
      double x = m->nodes[i].x[d];
      lo[d] = i == 0 || x < lo[d] ? x : lo[d];
      hi[d] = i == 0 || x > hi[d] ? x : hi[d];
    }
  }
  fprintf(o, "model: %d nodes (%d DOF), %d elements (S4R %d, S4 %d", m->nnodes,
          GDR_NDOF * m->nnodes, m->nelems, ntype[GDR_ELEM_S4R], ntype[GDR_ELEM_S4]);
  if (ntype[GDR_ELEM_S3] > 0) {
    fprintf(o, ", S3 %d", ntype[GDR_ELEM_S3]);
  }
  fprintf(o, ntype[GDR_ELEM_S8R] > 0 ? ", S8R %d)\n" : ")\n", ntype[GDR_ELEM_S8R]);
  if (m->ndiscrete > 0) {
    int nt[6] = {0, 0, 0, 0, 0, 0};
    for (int e = 0; e < m->ndiscrete; e++) {
      nt[m->discrete[e].type]++;
    }
    fprintf(o, "  and %d springs, masses and beams (SPRING1 %d, SPRING2 %d, SPRINGA %d, MASS %d, "
               "ROTARYI %d, B31 %d)\n",
            m->ndiscrete, nt[0], nt[1], nt[2], nt[3], nt[4], nt[5]);
  }
  if (m->nnodes > 0) {
    fprintf(o, "  extent [m]: x %.6g .. %.6g, y %.6g .. %.6g, z %.6g .. %.6g\n", lo[0], hi[0], lo[1],
            hi[1], lo[2], hi[2]);
  }
  fprintf(o, "materials:\n");
  for (int i = 0; i < m->nmaterials; i++) {
    const gdr_material *mt = &m->materials[i];
    fprintf(o, "  %-20s E %.6g Pa, nu %.4g, rho %.6g kg/m3\n", mt->name, mt->E, mt->nu,
            mt->has_density ? mt->rho : 0.0);
  }
  fprintf(o, "sections:        elements  thickness [m]  material             area [m2]   mass [kg]\n");
  double mtot = 0.0, atot = 0.0;
  for (int s = 0; s < m->nsections; s++) {
    const gdr_section *sc = &m->sections[s];
    const gdr_material *mt = &m->materials[sc->material];
    double area = 0.0, mass = 0.0; /* structural and non-structural */
    double rt = mt->has_density ? mt->rho * sc->thickness : 0.0;
    int ne = 0;
    for (int e = 0; e < m->nelems; e++) {
      if (m->elems[e].section == s) {
        double a = gdr_model_elem_area(m, e);
        area += a;
        mass += (rt + gdr_model_elem_nsm(m, e)) * a;
        ne++;
      }
    }
    mtot += mass;
    atot += area;
    fprintf(o, "  %-15s %8d  %13.4g  %-20s %9.5g  %10.6g\n", m->elsets[sc->elset].name, ne,
            sc->thickness, mt->name, area, mass);
  }
  fprintf(o, "  total shell area %.6g m2, mass %.6g kg\n", atot, mtot);
  fprintf(o, "node sets (%d):", m->nnsets);
  for (int i = 0; i < m->nnsets; i++) {
    fprintf(o, " %s(%d)", m->nsets[i].name, m->nsets[i].n);
  }
  fprintf(o, "\nelement sets (%d):", m->nelsets);
  for (int i = 0; i < m->nelsets; i++) {
    fprintf(o, " %s(%d)", m->elsets[i].name, m->elsets[i].n);
  }
  fprintf(o, "\nmodel-level boundary conditions: %d prescribed DOFs\n", m->nbc);
}

static const char *vehicle_type(int type)
{
  switch (type) {
  case GDR_VEH_FORCE:
    return "moving force";
  case GDR_VEH_SPRUNG_MASS:
    return "sprung mass";
  case GDR_VEH_QUARTER_CAR:
    return "quarter car";
  default:
    return "rigid bodies on suspended axles";
  }
}

int gdr_describe_vehicles(const gdr_input *in, FILE *o)
{
  const gdr_deck *d = in->deck;
  int n = 0;
  for (int c = 0; c < d->ncards; c++) {
    n += strcmp(d->cards[c].keyword, "VEHICLE") == 0;
  }
  if (n == 0) {
    return 0;
  }
  fprintf(o, "vehicles (%d):\n", n);
  for (int c = 0; c < d->ncards; c++) {
    if (strcmp(d->cards[c].keyword, "VEHICLE") != 0) {
      continue;
    }
    gdr_vehicle v;
    GDR_CALL(gdr_vbi_deck_vehicle(d, c, &v));
    const int w = v.rolls ? 2 : 1, na = v.naxles / w;
    fprintf(o, "  %-16s %s, %d DOF, %d axle%s, gross %.4g t, length %.4g m", v.name,
            vehicle_type(v.type), v.ndof, na, na > 1 ? "s" : "", v.mass_total * 1e-3, v.length);
    if (v.rolls) {
      fprintf(o, ", rolls on wheels %.4g m apart", gdr_vehicle_track(&v));
    }
    fprintf(o, v.rolls ? "\n    axle behind front [m] / static load left + right [kN]:"
                       : "\n    axle behind front [m] / static load [kN]:");
    for (int a = 0; a < na; a++) {
      if (v.rolls) {
        fprintf(o, " %.4g / %.4g + %.4g", v.axle_offset[2 * a], v.static_load[2 * a] * 1e-3,
                v.static_load[2 * a + 1] * 1e-3);
      } else {
        fprintf(o, " %.4g / %.4g", v.axle_offset[a], v.static_load[a] * 1e-3);
      }
      fputs(a + 1 < na ? "," : "\n", o);
    }
  }
  return 0;
}

void gdr_describe_steps(const gdr_input *in, FILE *o)
{
  const gdr_model *m = in->model;
  fprintf(o, "steps (%d):\n", m->nsteps);
  for (int k = 0; k < m->nsteps; k++) {
    const gdr_step *st = &m->steps[k];
    char what[256];
    gdr_procedure_describe(in, k, what, sizeof what);
    const gdr_procedure *p = gdr_procedure_of(in, k);
    fprintf(o, "  %d %-16s *%s: %s", k + 1, st->name, p ? p->keyword : "?", what);
    fprintf(o, "; %d prescribed DOFs, %d concentrated loads, %d distributed loads\n", st->nbc,
            st->ncload, st->ndload);
  }
}

/* assembly.h — global stiffness and mass of the shell model in compressed sparse form.
 * Matrices are over all 6 n DOFs (global DOF 6 i + d), upper triangle, with the node-block
 * pattern of the mesh computed once; gdr_assembly_restrict keeps the free equations, and the
 * _eq variants assemble on the free equations directly. */
#ifndef GIRDER_ASSEMBLY_H
#define GIRDER_ASSEMBLY_H

#include "girder/dofmap.h"
#include "girder/model.h"
#include "girder/shell.h"
#include "girder/sparse.h"

/* Shell properties of element e (section thickness, material, model controls). */
void gdr_assembly_elem_props(const gdr_model *model, int e, gdr_shell_props *p);
/* Section forces at both ends of discrete element k, a B31, for the nodal displacements u
 * (6 nnodes): sf[end] = N, V1, V2, T, M1, M2 in its (t, n1, n2) frame (gdr_beam3d_forces).
 * Failures name the element. */
int gdr_assembly_beam_forces(const gdr_model *model, int k, const double *u, double sf[2][6]);
/* Coordinates of element e's nodes. */
void gdr_assembly_elem_coords(const gdr_model *model, int e, double X[][3]);

/* Zero-valued matrix with the node-block pattern of the mesh. [out] *out owned. */
int gdr_assembly_pattern(const gdr_model *model, gdr_csc **out);

/* Fill A (pattern from gdr_assembly_pattern) with the stiffness, or the mass (lumped or
 * consistent). Element failures name the element and its deck line (GDR_ERR_ELEMENT). */
int gdr_assembly_stiffness(const gdr_model *model, gdr_csc *A);
int gdr_assembly_mass(const gdr_model *model, int lumped, gdr_csc *A);

/* The same on the free equations of map (order map->neq): the pattern of gdr_assembly_restrict
 * applied to the full-DOF matrix, without the full matrix. An element that is a translated copy
 * of an earlier one of the same type and section (node offsets equal to the rounding of the
 * coordinates) reuses its element matrix, so the values equal the restricted full ones to
 * rounding, and bit for bit in a mesh without such copies. The mass variant also gives, when
 * mr is not NULL, the products M r_d with the unit translations r_d (d = x, y, z; 1 on DOF d of
 * every active node, prescribed ones included) on the free equations, mr[d neq + q], and the
 * total masses total[d] = r_d' M r_d. */
int gdr_assembly_pattern_eq(const gdr_model *model, const gdr_dofmap *map, gdr_csc **out);
int gdr_assembly_stiffness_eq(const gdr_model *model, const gdr_dofmap *map, gdr_csc *A);
int gdr_assembly_mass_eq(const gdr_model *model, const gdr_dofmap *map, int lumped, gdr_csc *A,
                         double *mr, double total[3]);

/* The free-equation block A_ff of a full-DOF matrix. [out] *out owned. */
int gdr_assembly_restrict(const gdr_csc *A, const gdr_dofmap *map, gdr_csc **out);

#endif

/* vtu.h — VTK XML writers: UnstructuredGrid (.vtu) files of quadrilateral shell meshes with
 * point and cell data, and ParaView collection (.pvd) files listing them by time or mode.
 *
 * Format: "VTK File Formats", VTK User's Guide / docs.vtk.org, XML section. Quads are VTK cell
 * type 9 (VTK_QUAD). Symmetric tensors go as 6 components in the order XX YY ZZ XY YZ XZ,
 * which ParaView reads as a symmetric tensor. Files are committed atomically (file.h).
 *
 * Typical use:
 *   gdr_vtu *w;
 *   GDR_CALL(gdr_vtu_begin("result.vtu", np, xyz, nc, conn, &w));
 *   rc = gdr_vtu_cell_data(w, "stress_top", 6, s);   (any order of point / cell arrays)
 *   rc = gdr_vtu_point_data(w, "U", 3, u);
 *   rc = gdr_vtu_end(&w);                             (writes everything, commits) */
#ifndef GIRDER_VTU_H
#define GIRDER_VTU_H

#include <stddef.h>

#include "girder/model.h"

typedef struct gdr_vtu gdr_vtu;

enum gdr_vtu_format {
  GDR_VTU_BINARY = 0, /* inline base64 of (UInt64 byte count + raw little/big-endian data) */
  GDR_VTU_ASCII = 1   /* decimal text, doubles with 17 significant digits */
};

#define GDR_VTK_QUAD 9     /* VTK_QUAD cell type */
#define GDR_VTK_TRIANGLE 5 /* VTK_TRIANGLE cell type */
#define GDR_VTK_QUADRATIC_QUAD 23 /* VTK_QUADRATIC_QUAD: corners, then the midside points of
                                   * edges 0-1, 1-2, 2-3, 3-0 (an S8R's order) */

/* Start a .vtu file of npoints points and ncells quads and triangles. [in] xyz: npoints x 3
 * coordinates [m]; conn4: ncells x 4 point indices (0-based, counter-clockwise; a triangle's
 * fourth is -1: the layout of gdr_element.node); both copied.
 * [out] *w owned until gdr_vtu_end / gdr_vtu_abort. GDR_ERR_ARG on bad sizes or indices.
 * Nothing is written until gdr_vtu_end. */
int gdr_vtu_begin(const char *path, int npoints, const double *xyz, int ncells, const int *conn4,
                  gdr_vtu **w);
/* The same with stride entries a cell (4 ... GDR_ELEM_MAXNODES): 3, 4 or 8 point indices, -1
 * after them (gdr_element.node's layout with stride GDR_ELEM_MAXNODES); 8 points make a
 * quadratic quad. */
int gdr_vtu_begin_cells(const char *path, int npoints, const double *xyz, int ncells,
                        const int *conn, int stride, gdr_vtu **w);

/* Output encoding, default GDR_VTU_BINARY. */
int gdr_vtu_set_format(gdr_vtu *w, int format);

/* Add a named array: point data has npoints x ncomp values, cell data ncells x ncomp
 * (row-major, components of one point/cell together). [in] name, data copied. Names must be
 * unique within point data and within cell data (GDR_ERR_ARG). Float64 / Int32 in the file. */
int gdr_vtu_point_data(gdr_vtu *w, const char *name, int ncomp, const double *data);
int gdr_vtu_cell_data(gdr_vtu *w, const char *name, int ncomp, const double *data);
int gdr_vtu_point_data_int(gdr_vtu *w, const char *name, int ncomp, const int *data);
int gdr_vtu_cell_data_int(gdr_vtu *w, const char *name, int ncomp, const int *data);

/* FieldData that describes the whole file (ParaView: Information panel, and usable in filters):
 * a number (e.g. frequency_hz, time_s) or a string (e.g. girder_version, units). Names unique;
 * at most 16 entries. gdr_vtu_begin adds girder_version. */
int gdr_vtu_field_value(gdr_vtu *w, const char *name, double value);
int gdr_vtu_field_text(gdr_vtu *w, const char *name, const char *text);

/* Name the components of the array added last (ComponentName0..; ParaView shows them).
 * [in] names: that array's ncomp strings, copied. */
int gdr_vtu_component_names(gdr_vtu *w, const char *const *names);

/* Write the file (PointData, CellData, Points, Cells) and commit it. On failure nothing is
 * left under path or path.tmp. Frees *w and sets it to NULL, also on failure. */
int gdr_vtu_end(gdr_vtu **w);

/* Drop everything without writing; frees *w, sets it to NULL; accepts NULL. */
void gdr_vtu_abort(gdr_vtu **w);

/* Write a .pvd collection of n datasets: entry i has timestep times[i] (a time [s] or a mode
 * number) and file files[i] (relative to the .pvd's directory). [in] all borrowed.
 * Committed atomically. */
int gdr_vtu_write_pvd(const char *path, int n, const double *times, const char *const *files);

/* Base64 (RFC 4648, with padding) of n bytes into out, which must hold
 * gdr_vtu_base64_len(n) + 1 bytes; NUL-terminates. Returns the number of characters written. */
size_t gdr_vtu_base64_len(size_t n);
size_t gdr_vtu_base64_encode(const void *in, size_t n, char *out);

/* Start a .vtu of the model's mesh (points = nodes, quads = elements); the caller adds point
 * and cell data and ends it. [out] *w owned. */
int gdr_vtu_begin_model(const char *path, const gdr_model *model, gdr_vtu **w);
/* The cell of an element for gdr_vtu_begin_cells (stride GDR_ELEM_MAXNODES): its nodes, -1
 * after them. */
void gdr_vtu_elem_cell(const gdr_element *el, int cell[GDR_ELEM_MAXNODES]);

/* The deck ids of the model's nodes (point data node_id) and elements (cell data element_id). */
int gdr_vtu_model_ids(gdr_vtu *w, const gdr_model *m);

#endif

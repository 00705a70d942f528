/* vtu.c — VTK XML UnstructuredGrid (.vtu) and collection (.pvd) writers for shell meshes.
 * Reference: "VTK File Formats" (docs.vtk.org, XML formats): inline format="binary" data is
 * base64 of one stream holding a header_type="UInt64" byte count followed by the raw array. */
#include "girder/vtu.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "girder/error.h"
#include "girder/file.h"
#include "girder/version.h"

enum { WHERE_POINT = 0, WHERE_CELL = 1 };
enum src_kind { SRC_F64, SRC_I32, SRC_I64, SRC_TYPES };

typedef struct vtu_array {
  char *name;
  int where; /* WHERE_POINT / WHERE_CELL */
  int ncomp;
  int is_int;        /* Int32 (int data) rather than Float64 */
  void *data;        /* n x ncomp doubles or ints; owned */
  char **comp_names; /* ncomp names or NULL; owned */
} vtu_array;

/* A FieldData entry: one number or one string that describes the whole dataset. */
typedef struct vtu_field {
  char *name;
  char *text;   /* a string, or NULL for a number */
  double value;
} vtu_field;

#define VTU_MAX_FIELDS 16

struct gdr_vtu {
  char *path;
  int format;
  int npoints, ncells;
  double *xyz; /* npoints x 3 */
  int *conn;   /* the cells' point indices, packed (3 or 4 per cell) */
  int *end;    /* per cell: the end of its points in conn */
  int narr, cap;
  vtu_array *arr;
  int nfield;
  vtu_field field[VTU_MAX_FIELDS];
};

/* A run of values to put in one DataArray, converted on the fly to the file's type. */
typedef struct vtu_src {
  int kind;      /* enum src_kind */
  const void *p; /* doubles (F64) or ints (I32, I64; TYPES: the cells' ends) */
  size_t n;      /* number of scalar values */
} vtu_src;

static const char b64_alphabet[] =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

size_t gdr_vtu_base64_len(size_t n)
{
  return (n + 2) / 3 * 4;
}

static void b64_quad(const unsigned char *in, size_t n, char *out)
{
  unsigned v = (unsigned)in[0] << 16;
  if (n > 1) {
    v |= (unsigned)in[1] << 8;
  }
  if (n > 2) {
    v |= in[2];
  }
  out[0] = b64_alphabet[(v >> 18) & 63];
  out[1] = b64_alphabet[(v >> 12) & 63];
  out[2] = n > 1 ? b64_alphabet[(v >> 6) & 63] : '=';
  out[3] = n > 2 ? b64_alphabet[v & 63] : '=';
}

size_t gdr_vtu_base64_encode(const void *in, size_t n, char *out)
{
  const unsigned char *b = in;
  size_t k = 0;
  for (size_t i = 0; i < n; i += 3) {
    b64_quad(b + i, n - i < 3 ? n - i : 3, out + k);
    k += 4;
  }
  out[k] = '\0';
  return k;
}

/* Streaming base64: bytes arrive in arbitrary pieces, padding only at the very end, as VTK
 * decodes the header and the data from one stream. */
#define B64_OUT 4096 /* output characters buffered before a write, multiple of 4 */
typedef struct b64_stream {
  gdr_file *of;
  unsigned char pend[3];
  int npend;
  char out[B64_OUT];
  size_t nout;
} b64_stream;

static void b64_flush(b64_stream *s)
{
  if (s->nout > 0 && fwrite(s->out, 1, s->nout, s->of->f) != s->nout) {
    gdr_file_fail(s->of);
  }
  s->nout = 0;
}

static void b64_put(b64_stream *s, const void *data, size_t n)
{
  const unsigned char *b = data;
  size_t i = 0;
  /* Complete a triple left from the previous piece, then encode whole triples in place. */
  while (s->npend > 0 && s->npend < 3 && i < n) {
    s->pend[s->npend++] = b[i++];
  }
  if (s->npend == 3) {
    b64_quad(s->pend, 3, s->out + s->nout);
    s->nout += 4;
    s->npend = 0;
  }
  for (; i + 3 <= n; i += 3) {
    if (s->nout == B64_OUT) {
      b64_flush(s);
    }
    b64_quad(b + i, 3, s->out + s->nout);
    s->nout += 4;
  }
  if (s->nout == B64_OUT) {
    b64_flush(s);
  }
  for (; i < n; i++) {
    s->pend[s->npend++] = b[i];
  }
}

static void b64_finish(b64_stream *s)
{
  if (s->npend > 0) {
    b64_quad(s->pend, (size_t)s->npend, s->out + s->nout);
    s->nout += 4;
    s->npend = 0;
  }
  b64_flush(s);
}

static int host_little_endian(void)
{
  const uint16_t one = 1;
  unsigned char b;
  memcpy(&b, &one, 1);
  return b == 1;
}

static void put_str(gdr_file *of, const char *s)
{
  if (fputs(s, of->f) == EOF) {
    gdr_file_fail(of);
  }
}

/* XML attribute value with the five special characters escaped. */
static void put_escaped(gdr_file *of, const char *s)
{
  for (; *s; s++) {
    const char *rep = NULL;
    switch (*s) {
    case '&':
      rep = "&amp;";
      break;
    case '<':
      rep = "&lt;";
      break;
    case '>':
      rep = "&gt;";
      break;
    case '"':
      rep = "&quot;";
      break;
    case '\'':
      rep = "&apos;";
      break;
    default:
      break;
    }
    if (rep) {
      put_str(of, rep);
    } else if (fputc(*s, of->f) == EOF) {
      gdr_file_fail(of);
    }
  }
}

static size_t src_size(int kind)
{
  switch (kind) {
  case SRC_F64:
  case SRC_I64:
    return 8;
  case SRC_I32:
    return 4;
  default:
    return 1;
  }
}

static const char *src_type_name(int kind)
{
  switch (kind) {
  case SRC_F64:
    return "Float64";
  case SRC_I64:
    return "Int64";
  case SRC_I32:
    return "Int32";
  default:
    return "UInt8";
  }
}

/* Convert values [first, first + count) of src into buf, in the file's type. */
#define CHUNK 512 /* values converted per pass */
static void src_fill(const vtu_src *s, size_t first, size_t count, unsigned char *buf)
{
  for (size_t i = 0; i < count; i++) {
    size_t j = first + i;
    switch (s->kind) {
    case SRC_F64:
      memcpy(buf + 8 * i, (const double *)s->p + j, 8);
      break;
    case SRC_I32: {
      int32_t v = (int32_t)((const int *)s->p)[j];
      memcpy(buf + 4 * i, &v, 4);
      break;
    }
    case SRC_I64: {
      int64_t v = ((const int *)s->p)[j];
      memcpy(buf + 8 * i, &v, 8);
      break;
    }
    default: { /* the cell's type from its length in the connectivity */
      const int *end = s->p;
      int len = end[j] - (j > 0 ? end[j - 1] : 0);
      buf[i] = len == 3 ? GDR_VTK_TRIANGLE : len == 8 ? GDR_VTK_QUADRATIC_QUAD : GDR_VTK_QUAD;
      break;
    }
    }
  }
}

static void put_ascii(gdr_file *of, const vtu_src *s, int ncomp)
{
  unsigned char buf[8];
  for (size_t j = 0; j < s->n; j++) {
    src_fill(s, j, 1, buf);
    int rc;
    if (s->kind == SRC_F64) {
      double v;
      memcpy(&v, buf, 8);
      rc = fprintf(of->f, "%.17g", v);
    } else if (s->kind == SRC_I32) {
      int32_t v;
      memcpy(&v, buf, 4);
      rc = fprintf(of->f, "%ld", (long)v);
    } else if (s->kind == SRC_TYPES) {
      rc = fprintf(of->f, "%u", (unsigned)buf[0]);
    } else {
      int64_t v;
      memcpy(&v, buf, 8);
      rc = fprintf(of->f, "%lld", (long long)v);
    }
    if (rc < 0 || fputc((j + 1) % (size_t)ncomp == 0 ? '\n' : ' ', of->f) == EOF) {
      gdr_file_fail(of);
    }
  }
}

static void put_binary(gdr_file *of, const vtu_src *s)
{
  b64_stream st;
  memset(&st, 0, sizeof st);
  st.of = of;
  uint64_t nbytes = (uint64_t)s->n * src_size(s->kind);
  b64_put(&st, &nbytes, sizeof nbytes);
  unsigned char buf[CHUNK * 8];
  for (size_t j = 0; j < s->n; j += CHUNK) {
    size_t count = s->n - j < CHUNK ? s->n - j : CHUNK;
    src_fill(s, j, count, buf);
    b64_put(&st, buf, count * src_size(s->kind));
  }
  b64_finish(&st);
}

/* One <DataArray> element; name and comp_names may be NULL. */
static void put_data_array(const gdr_vtu *w, gdr_file *of, const char *indent,
                           const char *name, int ncomp, char *const *comp_names, const vtu_src *s)
{
  put_str(of, indent);
  put_str(of, "<DataArray type=\"");
  put_str(of, src_type_name(s->kind));
  put_str(of, "\"");
  if (name) {
    put_str(of, " Name=\"");
    put_escaped(of, name);
    put_str(of, "\"");
  }
  if (fprintf(of->f, " NumberOfComponents=\"%d\"", ncomp) < 0) {
    gdr_file_fail(of);
  }
  for (int c = 0; comp_names && c < ncomp; c++) {
    if (fprintf(of->f, " ComponentName%d=\"", c) < 0) {
      gdr_file_fail(of);
    }
    put_escaped(of, comp_names[c]);
    put_str(of, "\"");
  }
  if (w->format == GDR_VTU_ASCII) {
    put_str(of, " format=\"ascii\">\n");
    put_ascii(of, s, ncomp);
    put_str(of, indent);
  } else {
    put_str(of, " format=\"binary\">");
    put_binary(of, s);
  }
  put_str(of, "</DataArray>\n");
}

static void put_arrays(const gdr_vtu *w, gdr_file *of, int where)
{
  size_t n = (size_t)(where == WHERE_POINT ? w->npoints : w->ncells);
  put_str(of, where == WHERE_POINT ? "      <PointData>\n" : "      <CellData>\n");
  for (int a = 0; a < w->narr; a++) {
    const vtu_array *arr = &w->arr[a];
    if (arr->where != where) {
      continue;
    }
    vtu_src s = {arr->is_int ? SRC_I32 : SRC_F64, arr->data, n * (size_t)arr->ncomp};
    put_data_array(w, of, "        ", arr->name, arr->ncomp, arr->comp_names, &s);
  }
  put_str(of, where == WHERE_POINT ? "      </PointData>\n" : "      </CellData>\n");
}

static void free_array(vtu_array *a)
{
  free(a->name);
  free(a->data);
  if (a->comp_names) {
    for (int c = 0; c < a->ncomp; c++) {
      free(a->comp_names[c]);
    }
    free(a->comp_names);
  }
}

static char *dup_str(const char *s)
{
  size_t n = strlen(s) + 1;
  char *d = malloc(n);
  if (d) {
    memcpy(d, s, n);
  }
  return d;
}

/* The points of cell c of conn (stride entries each): a prefix of non-negative indices below
 * npoints, -1 after it; 3, 4 or 8 of them. -1 when the cell is not so. */
static int cell_length(const int *conn, size_t stride, size_t c, int npoints)
{
  size_t n = 0;
  while (n < stride && conn[stride * c + n] >= 0 && conn[stride * c + n] < npoints) {
    n++;
  }
  for (size_t k = n; k < stride; k++) {
    if (conn[stride * c + k] != -1) {
      return -1;
    }
  }
  return n == 3 || n == 4 || n == 8 ? (int)n : -1;
}

int gdr_vtu_begin(const char *path, int npoints, const double *xyz, int ncells, const int *conn4,
                  gdr_vtu **w)
{
  return gdr_vtu_begin_cells(path, npoints, xyz, ncells, conn4, 4, w);
}

int gdr_vtu_begin_cells(const char *path, int npoints, const double *xyz, int ncells,
                        const int *conn, int stride, gdr_vtu **w)
{
  GDR_CHECK(w, GDR_ERR_ARG, "gdr_vtu_begin: NULL output pointer");
  *w = NULL;
  GDR_CHECK(path && path[0], GDR_ERR_ARG, "gdr_vtu_begin: empty path");
  GDR_CHECK(npoints >= 0 && ncells >= 0, GDR_ERR_ARG, "%s: negative point or cell count", path);
  GDR_CHECK((npoints == 0 || xyz) && (ncells == 0 || conn), GDR_ERR_ARG,
            "%s: missing points or connectivity", path);
  GDR_CHECK(stride >= 4 && stride <= GDR_ELEM_MAXNODES, GDR_ERR_ARG,
            "%s: connectivity of %d entries a cell", path, stride);
  size_t total = 0;
  for (size_t k = 0; k < (size_t)stride * (size_t)ncells; k++) {
    GDR_CHECK(conn[k] < npoints, GDR_ERR_ARG, "%s: cell %zu refers to point %d, mesh has %d points",
              path, k / (size_t)stride, conn[k], npoints);
  }
  for (size_t c = 0; c < (size_t)ncells; c++) {
    int len = cell_length(conn, (size_t)stride, c, npoints);
    GDR_CHECK(len > 0, GDR_ERR_ARG,
              "%s: cell %zu is not 3, 4 or 8 points of the mesh's %d (then -1)", path, c,
              npoints);
    total += (size_t)len;
  }
  gdr_vtu *v = calloc(1, sizeof *v);
  GDR_CHECK(v, GDR_ERR_NOMEM, "out of memory for %s", path);
  v->path = dup_str(path);
  v->xyz = malloc(3 * (size_t)npoints * sizeof(double) + 1);
  v->conn = malloc(total * sizeof(int) + 1);
  v->end = malloc((size_t)ncells * sizeof(int) + 1);
  if (!v->path || !v->xyz || !v->conn || !v->end) {
    gdr_vtu_abort(&v);
    GDR_CHECK(0, GDR_ERR_NOMEM, "out of memory for %s (%d points, %d cells)", path, npoints,
              ncells);
  }
  if (npoints > 0) {
    memcpy(v->xyz, xyz, 3 * (size_t)npoints * sizeof(double));
  }
  int nc = 0;
  for (size_t c = 0; c < (size_t)ncells; c++) {
    for (size_t k = 0; k < (size_t)stride && conn[(size_t)stride * c + k] >= 0; k++) {
      v->conn[nc++] = conn[(size_t)stride * c + k];
    }
    v->end[c] = nc;
  }
  v->npoints = npoints;
  v->ncells = ncells;
  v->format = GDR_VTU_BINARY;
  int rc = gdr_vtu_field_text(v, "girder_version", gdr_version());
  if (rc < 0) {
    gdr_vtu_abort(&v);
    return rc;
  }
  *w = v;
  return 0;
}

int gdr_vtu_set_format(gdr_vtu *w, int format)
{
  GDR_CHECK(w, GDR_ERR_ARG, "gdr_vtu_set_format: NULL writer");
  GDR_CHECK(format == GDR_VTU_BINARY || format == GDR_VTU_ASCII, GDR_ERR_ARG,
            "%s: unknown VTK format %d", w->path, format);
  w->format = format;
  return 0;
}

static int add_array(gdr_vtu *w, int where, const char *name, int ncomp, int is_int,
                     const void *data)
{
  GDR_CHECK(w, GDR_ERR_ARG, "gdr_vtu: NULL writer");
  GDR_CHECK(name && name[0], GDR_ERR_ARG, "%s: data array without a name", w->path);
  GDR_CHECK(ncomp >= 1, GDR_ERR_ARG, "%s: array %s has %d components", w->path, name, ncomp);
  size_t n = (size_t)(where == WHERE_POINT ? w->npoints : w->ncells) * (size_t)ncomp;
  GDR_CHECK(n == 0 || data, GDR_ERR_ARG, "%s: array %s has no data", w->path, name);
  for (int a = 0; a < w->narr; a++) {
    GDR_CHECK(w->arr[a].where != where || strcmp(w->arr[a].name, name) != 0, GDR_ERR_ARG,
              "%s: %s data array %s given twice", w->path, where == WHERE_POINT ? "point" : "cell",
              name);
  }
  if (w->narr == w->cap) {
    int cap = w->cap ? 2 * w->cap : 16;
    vtu_array *arr = realloc(w->arr, (size_t)cap * sizeof *arr);
    GDR_CHECK(arr, GDR_ERR_NOMEM, "out of memory for arrays of %s", w->path);
    w->arr = arr;
    w->cap = cap;
  }
  size_t bytes = n * (is_int ? sizeof(int) : sizeof(double));
  vtu_array a = {dup_str(name), where, ncomp, is_int, malloc(bytes + 1), NULL};
  if (!a.name || !a.data) {
    free_array(&a);
    GDR_CHECK(0, GDR_ERR_NOMEM, "out of memory for array %s of %s", name, w->path);
  }
  if (bytes > 0) {
    memcpy(a.data, data, bytes);
  }
  w->arr[w->narr++] = a;
  return 0;
}

int gdr_vtu_point_data(gdr_vtu *w, const char *name, int ncomp, const double *data)
{
  return add_array(w, WHERE_POINT, name, ncomp, 0, data);
}

int gdr_vtu_cell_data(gdr_vtu *w, const char *name, int ncomp, const double *data)
{
  return add_array(w, WHERE_CELL, name, ncomp, 0, data);
}

int gdr_vtu_point_data_int(gdr_vtu *w, const char *name, int ncomp, const int *data)
{
  return add_array(w, WHERE_POINT, name, ncomp, 1, data);
}

int gdr_vtu_cell_data_int(gdr_vtu *w, const char *name, int ncomp, const int *data)
{
  return add_array(w, WHERE_CELL, name, ncomp, 1, data);
}

static int add_field(gdr_vtu *w, const char *name, const char *text, double value)
{
  GDR_CHECK(w && name, GDR_ERR_ARG, "VTU field data: NULL argument");
  GDR_CHECK(w->nfield < VTU_MAX_FIELDS, GDR_ERR_ARG, "%s: more than %d field data entries",
            w->path, VTU_MAX_FIELDS);
  for (int i = 0; i < w->nfield; i++) {
    GDR_CHECK(strcmp(w->field[i].name, name) != 0, GDR_ERR_ARG, "%s: field data %s twice",
              w->path, name);
  }
  vtu_field *f = &w->field[w->nfield];
  f->name = dup_str(name);
  f->text = text ? dup_str(text) : NULL;
  f->value = value;
  if (!f->name || (text && !f->text)) {
    free(f->name);
    free(f->text);
    GDR_CHECK(0, GDR_ERR_NOMEM, "out of memory for %s", w->path);
  }
  w->nfield++;
  return 0;
}

int gdr_vtu_field_value(gdr_vtu *w, const char *name, double value)
{
  return add_field(w, name, NULL, value);
}

int gdr_vtu_field_text(gdr_vtu *w, const char *name, const char *text)
{
  GDR_CHECK(text, GDR_ERR_ARG, "VTU field data %s: NULL text", name ? name : "?");
  return add_field(w, name, text, 0.0);
}

/* FieldData: numbers in 17 digits, strings as VTK's ASCII string arrays (the byte values,
 * each string ended by a 0) */
static void put_fields(const gdr_vtu *w, gdr_file *of)
{
  if (w->nfield == 0) {
    return;
  }
  put_str(of, "    <FieldData>\n");
  for (int i = 0; i < w->nfield; i++) {
    const vtu_field *f = &w->field[i];
    int bad = 0;
    if (f->text) {
      bad |= fprintf(of->f, "      <DataArray type=\"String\" Name=\"%s\" NumberOfTuples=\"1\" "
                            "format=\"ascii\">", f->name) < 0;
      for (const unsigned char *c = (const unsigned char *)f->text; *c; c++) {
        bad |= fprintf(of->f, "%u ", (unsigned)*c) < 0;
      }
      bad |= fprintf(of->f, "0</DataArray>\n") < 0;
    } else {
      bad |= fprintf(of->f, "      <DataArray type=\"Float64\" Name=\"%s\" NumberOfTuples=\"1\" "
                            "format=\"ascii\">%.17g</DataArray>\n", f->name, f->value) < 0;
    }
    if (bad) {
      gdr_file_fail(of);
    }
  }
  put_str(of, "    </FieldData>\n");
}

int gdr_vtu_component_names(gdr_vtu *w, const char *const *names)
{
  GDR_CHECK(w && names, GDR_ERR_ARG, "gdr_vtu_component_names: NULL argument");
  GDR_CHECK(w->narr > 0, GDR_ERR_ARG, "%s: component names before any array", w->path);
  vtu_array *a = &w->arr[w->narr - 1];
  GDR_CHECK(!a->comp_names, GDR_ERR_ARG, "%s: array %s already has component names", w->path,
            a->name);
  a->comp_names = calloc((size_t)a->ncomp, sizeof *a->comp_names);
  GDR_CHECK(a->comp_names, GDR_ERR_NOMEM, "out of memory for %s", w->path);
  for (int c = 0; c < a->ncomp; c++) {
    a->comp_names[c] = names[c] ? dup_str(names[c]) : NULL;
    if (!a->comp_names[c]) {
      int nomem = names[c] != NULL;
      for (int k = 0; k <= c; k++) {
        free(a->comp_names[k]);
      }
      free(a->comp_names);
      a->comp_names = NULL;
      GDR_CHECK(!nomem, GDR_ERR_NOMEM, "out of memory for %s", w->path);
      GDR_CHECK(0, GDR_ERR_ARG, "%s: array %s: component %d has no name", w->path, a->name, c);
    }
  }
  return 0;
}

int gdr_vtu_end(gdr_vtu **wp)
{
  GDR_CHECK(wp && *wp, GDR_ERR_ARG, "gdr_vtu_end: NULL writer");
  gdr_vtu *w = *wp;
  gdr_file of;
  int rc = gdr_file_open(w->path, &of);
  if (rc < 0) {
    gdr_vtu_abort(wp);
    return rc;
  }
  put_str(&of, "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
               "byte_order=\"");
  put_str(&of, host_little_endian() ? "LittleEndian" : "BigEndian");
  put_str(&of, "\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n");
  put_fields(w, &of);
  if (fprintf(of.f, "    <Piece NumberOfPoints=\"%d\" NumberOfCells=\"%d\">\n", w->npoints,
              w->ncells) < 0) {
    gdr_file_fail(&of);
  }
  put_arrays(w, &of, WHERE_POINT);
  put_arrays(w, &of, WHERE_CELL);

  put_str(&of, "      <Points>\n");
  vtu_src pts = {SRC_F64, w->xyz, 3 * (size_t)w->npoints};
  put_data_array(w, &of, "        ", "Points", 3, NULL, &pts);
  put_str(&of, "      </Points>\n      <Cells>\n");
  size_t nconn = w->ncells > 0 ? (size_t)w->end[w->ncells - 1] : 0;
  vtu_src conn = {SRC_I64, w->conn, nconn};
  put_data_array(w, &of, "        ", "connectivity", 1, NULL, &conn);
  vtu_src offs = {SRC_I64, w->end, (size_t)w->ncells};
  put_data_array(w, &of, "        ", "offsets", 1, NULL, &offs);
  vtu_src types = {SRC_TYPES, w->end, (size_t)w->ncells};
  put_data_array(w, &of, "        ", "types", 1, NULL, &types);
  put_str(&of, "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");

  rc = gdr_file_commit(&of);
  gdr_vtu_abort(wp);
  return rc;
}

void gdr_vtu_abort(gdr_vtu **w)
{
  if (!w || !*w) {
    return;
  }
  gdr_vtu *v = *w;
  for (int a = 0; a < v->narr; a++) {
    free_array(&v->arr[a]);
  }
  free(v->arr);
  for (int f = 0; f < v->nfield; f++) {
    free(v->field[f].name);
    free(v->field[f].text);
  }
  free(v->path);
  free(v->xyz);
  free(v->conn);
  free(v->end);
  free(v);
  *w = NULL;
}

int gdr_vtu_write_pvd(const char *path, int n, const double *times, const char *const *files)
{
  GDR_CHECK(path && path[0], GDR_ERR_ARG, "gdr_vtu_write_pvd: empty path");
  GDR_CHECK(n >= 0 && (n == 0 || (times && files)), GDR_ERR_ARG, "%s: bad collection (n = %d)",
            path, n);
  for (int i = 0; i < n; i++) {
    GDR_CHECK(files[i] && files[i][0], GDR_ERR_ARG, "%s: entry %d has no file name", path, i);
  }
  gdr_file of;
  GDR_CALL(gdr_file_open(path, &of));
  put_str(&of, "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
               "byte_order=\"");
  put_str(&of, host_little_endian() ? "LittleEndian" : "BigEndian");
  put_str(&of, "\">\n  <Collection>\n");
  for (int i = 0; i < n; i++) {
    if (fprintf(of.f, "    <DataSet timestep=\"%.17g\" group=\"\" part=\"0\" file=\"", times[i]) <
        0) {
      gdr_file_fail(&of);
    }
    put_escaped(&of, files[i]);
    put_str(&of, "\"/>\n");
  }
  put_str(&of, "  </Collection>\n</VTKFile>\n");
  return gdr_file_commit(&of);
}

void gdr_vtu_elem_cell(const gdr_element *el, int cell[GDR_ELEM_MAXNODES])
{
  const int nn = gdr_elem_nnodes(el->type);
  for (int k = 0; k < GDR_ELEM_MAXNODES; k++) {
    cell[k] = k < nn ? el->node[k] : -1;
  }
}

int gdr_vtu_begin_model(const char *path, const gdr_model *m, gdr_vtu **w)
{
  *w = NULL;
  size_t nn = (size_t)m->nnodes, ne = (size_t)m->nelems;
  double *xyz = malloc((3 * nn + 1) * sizeof *xyz);
  int *conn = malloc((GDR_ELEM_MAXNODES * ne + 1) * sizeof *conn);
  int rc = 0;
  GDR_CHECK_GOTO(rc, done, xyz && conn, GDR_ERR_NOMEM, "out of memory writing %s", path);
  for (size_t i = 0; i < nn; i++) {
    memcpy(xyz + 3 * i, m->nodes[i].x, 3 * sizeof(double));
  }
  for (size_t e = 0; e < ne; e++) {
    gdr_vtu_elem_cell(&m->elems[e], conn + GDR_ELEM_MAXNODES * e);
  }
  rc = gdr_vtu_begin_cells(path, m->nnodes, xyz, m->nelems, conn, GDR_ELEM_MAXNODES, w);
done:
  free(xyz);
  free(conn);
  return rc;
}

int gdr_vtu_model_ids(gdr_vtu *w, const gdr_model *m)
{
  size_t n = (size_t)(m->nnodes > m->nelems ? m->nnodes : m->nelems);
  int *ids = malloc((n + 1) * sizeof *ids);
  GDR_CHECK(ids, GDR_ERR_NOMEM, "out of memory writing %s", w->path);
  for (int i = 0; i < m->nnodes; i++) {
    ids[i] = m->nodes[i].id;
  }
  int rc = gdr_vtu_point_data_int(w, "node_id", 1, ids);
  for (int e = 0; rc == 0 && e < m->nelems; e++) {
    ids[e] = m->elems[e].id;
  }
  if (rc == 0) {
    rc = gdr_vtu_cell_data_int(w, "element_id", 1, ids);
  }
  free(ids);
  GDR_CALL(rc);
  return 0;
}

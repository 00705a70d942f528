/* model.h — the finite element model as read from a deck: nodes, shell elements, sets,
 * materials, sections, boundary conditions, loads and analysis steps.
 *
 * All quantities SI (m, kg, s, N, Pa, rad). Indices stored in the model are 0-based
 * positions in the model's arrays; deck ids (1-based, possibly sparse) are kept beside them
 * for output. DOF numbering inside girder: 0..5 = ux uy uz rx ry rz (deck DOF 1..6). */
#ifndef GIRDER_MODEL_H
#define GIRDER_MODEL_H

#include <stddef.h>

#include "girder/deck.h" /* GDR_DECK_NAME_LEN */

#define GDR_NAME_LEN GDR_DECK_NAME_LEN /* longest set / material / step name kept, incl. NUL */
#define GDR_NDOF 6      /* DOF per node */
#define GDR_MAX_COORD 1e7 /* largest coordinate a node may have [m]: beyond it, lengths of a
                           * bridge's elements lose their digits in the sums */

enum gdr_elem_type {
  GDR_ELEM_S4R = 0, /* 4-node shell, one-point integration + hourglass control */
  GDR_ELEM_S4 = 1,  /* 4-node shell, 2x2 integration, MITC4 shear, incompatible-mode membrane */
  GDR_ELEM_S3 = 2,  /* 3-node flat shell: DKT bending, ANDES membrane with drilling freedoms */
  GDR_ELEM_S8R = 3  /* 8-node curved shell, 2x2 (reduced) integration, transverse shear */
};
#define GDR_ELEM_NTYPES 4
#define GDR_ELEM_MAXNODES 8 /* nodes of the largest shell element (S8R) */

/* Nodes of a shell element of the given type: 3 for S3, 4 for S4R and S4, 8 for S8R. */
static inline int gdr_elem_nnodes(int type)
{
  return type == GDR_ELEM_S3 ? 3 : type == GDR_ELEM_S8R ? 8 : 4;
}
/* Corner nodes (the first ones of node[]): 3 for S3, 4 for the quadrilaterals. */
static inline int gdr_elem_ncorners(int type) { return type == GDR_ELEM_S3 ? 3 : 4; }

typedef struct gdr_node {
  int id;      /* deck node id */
  double x[3]; /* coordinates [m] */
} gdr_node;

typedef struct gdr_element {
  int id;       /* deck element id */
  int type;     /* enum gdr_elem_type */
  int node[GDR_ELEM_MAXNODES]; /* indices into model->nodes (0-based): the corners
                   counter-clockwise about the normal, then (S8R) the midside nodes of the edges
                   1-2, 2-3, 3-4, 4-1; the unused ones -1 (gdr_elem_nnodes) */
  int section;  /* index into model->sections, -1 until assigned */
  int src_line; /* deck line that defined it (for messages) */
  int src_file; /* index into model->files */
  unsigned char straight; /* S3: bit k set when an S4 / S4R shares the edge node[k] - node[k+1]
                             (gdr_model_mark_s3_edges; gdr_shell_props.straight) */
} gdr_element;

/* Discrete elements (Abaqus' names): springs and point masses, on one or two nodes. */
enum gdr_discrete_type {
  GDR_DISC_SPRING1 = 0, /* node to ground along one DOF */
  GDR_DISC_SPRING2 = 1, /* between a DOF of node 1 and a DOF of node 2 */
  GDR_DISC_SPRINGA = 2, /* axial, along the line joining the nodes */
  GDR_DISC_MASS = 3,    /* translational point mass */
  GDR_DISC_ROTARYI = 4, /* rotary inertia */
  GDR_DISC_B31 = 5      /* 2-node Timoshenko beam */
};

typedef struct gdr_discrete {
  int id;       /* deck element id (unique among all elements) */
  int type;     /* enum gdr_discrete_type */
  int node[2];  /* node indices; node[1] = -1 for SPRING1, MASS, ROTARYI */
  int dset;     /* index into model->dsets (its *ELEMENT card's ELSET=), -1 for none */
  int prop;     /* index into model->dprops, -1 until assigned */
  int src_line; /* deck line that defined it */
  int src_file;
} gdr_discrete;

/* The property of a set of discrete elements: *SPRING, *MASS, *ROTARY INERTIA or *BEAM SECTION. */
typedef struct gdr_discrete_prop {
  int dset;       /* index into model->dsets */
  int kind;       /* 0 *SPRING, 1 *MASS, 2 *ROTARY INERTIA, 3 *BEAM SECTION, 4 *BEAM GENERAL
                     SECTION */
  int dof[2];     /* *SPRING of SPRING1 / SPRING2: the DOFs 0..5 (-1 unused) */
  double value[7]; /* spring stiffness [N/m or N m/rad]; mass [kg]; inertia I11 I22 I33 I12
                      I13 I23 [kg m^2]; beam section dimensions [m] (RECT a b, PIPE r t,
                      BOX a b t1 t2 t3 t4, I l h b1 b2 t1 t2 t3; GENERAL A I11 I12 I22 J,
                      then the *CENTROID x1 x2 [m]) */
  int section;    /* *BEAM SECTION: 0 RECT, 1 PIPE, 2 BOX, 3 I; 4 GENERAL (*BEAM GENERAL SECTION) */
  int material;   /* *BEAM SECTION: index into model->materials; -1 for GENERAL */
  double E, G, rho; /* GENERAL: Young's and shear moduli [Pa], density [kg/m^3] */
  double k1, k2;    /* GENERAL: shear stiffness along n1, n2 as factors of G A (1 unless a
                       *TRANSVERSE SHEAR STIFFNESS gives it) */
  double n1[3];   /* *BEAM (GENERAL) SECTION: approximate n1 direction (default 0, 0, -1) */
  double off[2];  /* *BEAM SECTION OFFSET: the section's origin at x1, x2 [m] along n1, n2 from
                     the nodes (0, 0 without it) */
  int oriented;   /* *SPRING, *ROTARY INERTIA with ORIENTATION= */
  double R[3][3]; /* its local axes 1, 2, 3 (rows) in global components (oriented) */
  int src_line, src_file;
} gdr_discrete_prop;

typedef struct gdr_material {
  char name[GDR_NAME_LEN]; /* upper-cased as Abaqus does */
  double E;                /* Young's modulus [Pa] */
  double nu;               /* Poisson's ratio [-] */
  double rho;              /* density [kg/m^3] */
  int has_elastic;         /* *ELASTIC seen */
  int has_density;         /* *DENSITY seen */
} gdr_material;

typedef struct gdr_section {
  int elset;        /* index into model->elsets */
  int material;     /* index into model->materials */
  double thickness; /* shell thickness [m] */
  double offset;    /* OFFSET=: the mid-surface at -offset * thickness along the element normal
                       from the nodes (SPOS = 0.5, SNEG = -0.5, 0 = mid-surface) [-] */
  int src_line;     /* deck line of *SHELL SECTION */
  int src_file;     /* index into model->files */
} gdr_section;

typedef struct gdr_set {
  char name[GDR_NAME_LEN]; /* upper-cased */
  int n;                   /* number of members */
  int *item;               /* node or element indices (0-based, sorted, unique); owned */
} gdr_set;

/* Element-level controls (girder keyword *SHELL CONTROLS; defaults in gdr_controls_default). */
typedef struct gdr_controls {
  double drill;     /* drilling penalty factor alpha_d of S4 / S4R (S3 does not use it):
                       energy alpha_d G t / 2 * integral of (rz - omega)^2 dA, omega the
                       in-plane rotation [-] */
  double hourglass; /* S4R hourglass stiffness scale (1 = default) [-] */
} gdr_controls;

typedef struct gdr_bc {
  int node;     /* node index */
  int dof;      /* 0..5 */
  double value; /* prescribed displacement [m] or rotation [rad] */
  int src_file; /* deck line that prescribed it (index into files, line) */
  int src_line;
} gdr_bc;

typedef struct gdr_cload {
  int node;     /* node index */
  int dof;      /* 0..5 */
  double value; /* force [N] or moment [N m] */
  int src_file; /* deck line that gave it */
  int src_line;
} gdr_cload;

enum gdr_dload_kind {
  GDR_DLOAD_P = 0,   /* pressure on the element's positive normal face, acts along -normal */
  GDR_DLOAD_GRAV = 1 /* gravity: acceleration magnitude times unit direction */
};

typedef struct gdr_dload {
  int kind;       /* enum gdr_dload_kind */
  int element;    /* element index (sets are expanded by the reader) */
  double value;   /* pressure [Pa] or acceleration magnitude [m/s^2] */
  double dir[3];  /* GRAV: direction (normalised by the reader) [-] */
} gdr_dload;

/* Output requests: what a static or frequency step writes (the CalculiX cards). */
enum gdr_out_dest {
  GDR_OUT_FILE = 0,  /* the .vtu files: *NODE FILE, *EL FILE (and Abaqus' *NODE / ELEMENT OUTPUT) */
  GDR_OUT_PRINT = 1, /* the CSV tables: *NODE PRINT, *EL PRINT */
  GDR_OUT_NDEST = 2
};
enum gdr_out_key {
  GDR_OUT_U = 0,  /* node: displacements and rotations */
  GDR_OUT_RF = 1, /* node: reaction forces and moments (static steps) */
  GDR_OUT_S = 2,  /* element: stresses at the faces and von Mises */
  GDR_OUT_SF = 3, /* element: section forces and moments */
  GDR_OUT_E = 4,  /* element: strains at the faces (tensor components) */
  GDR_OUT_NKEYS = 5
};
/* 1 for the element keys (S, SF, E), 0 for the node keys (U, RF) */
static inline int gdr_out_key_on_elements(int k) { return k >= GDR_OUT_S; }
/* the deck's name of key k ("U", "RF", "S", "SF", "E") */
static inline const char *gdr_out_key_name(int k)
{
  static const char *const name[GDR_OUT_NKEYS] = {"U", "RF", "S", "SF", "E"};
  return k >= 0 && k < GDR_OUT_NKEYS ? name[k] : "?";
}

typedef struct gdr_outreq {
  int dest;      /* enum gdr_out_dest */
  int elements;  /* 0: a node card (U, RF) on a node set; 1: an element card (S, SF) */
  unsigned keys; /* bit k: enum gdr_out_key k requested */
  int set;       /* NSET= / ELSET= index (model->nsets / elsets), -1: the whole model */
  int frequency; /* FREQUENCY= [-]: 0 writes nothing, >= 1 every result of the step */
  int src_file, src_line;
  int card; /* its card in the deck (index into deck->cards) */
  int dset; /* an element card on a set of beams, springs or masses (model->dsets), -1 none:
               it asks for the section forces of the set's B31 beams */
} gdr_outreq;

/* SOLVER= of *FREQUENCY: the eigen solver of the step (a girder parameter). */
enum gdr_freq_solver {
  GDR_FREQ_LANCZOS = 0, /* girder's blocked shift-invert Lanczos on a CHOLMOD factor, ARPACK on
                         * the same factor when it fails (the default) */
  GDR_FREQ_ARPACK = 1,  /* ARPACK's shift-invert Lanczos on the CHOLMOD factor */
  GDR_FREQ_SLEPC = 2    /* the distributed solve of girder-mpi (SLEPc + MUMPS over MPI) */
};

enum gdr_step_kind {
  GDR_STEP_STATIC = 0,
  GDR_STEP_FREQUENCY = 1,
  GDR_STEP_EXTENSION = 2 /* a step whose procedure keyword (e.g. *VBI) another module reads */
};

typedef struct gdr_step {
  char name[GDR_NAME_LEN]; /* from *STEP, NAME= or "Step-k" */
  int kind;                /* enum gdr_step_kind */
  int src_line;            /* line of *STEP */
  int src_file;            /* index into model->files */
  /* *FREQUENCY */
  int nmodes;              /* number of eigenpairs requested */
  double fmin_hz;          /* lowest frequency of interest [Hz] (0 = none) */
  double fmax_hz;          /* highest frequency of interest [Hz] (0 = none) */
  int lumped_mass;         /* 1 = lumped mass requested */
  int solver;              /* enum gdr_freq_solver */
  int proc_file, proc_line; /* where the procedure card (*FREQUENCY, *STATIC, ...) stands */
  /* GDR_STEP_EXTENSION: the deck card of the procedure keyword (index into deck->cards) */
  int ext_card;            /* -1 if none */
  /* Active conditions in this step: model-level ones plus everything propagated from
   * earlier steps and added here (Abaqus propagation; OP=NEW resets loads / BCs). Owned. */
  int nbc;
  gdr_bc *bc;
  int ncload;
  gdr_cload *cload;
  int ndload;
  gdr_dload *dload;
  /* Output requests: the step's own and, for each card (node / element x FILE / PRINT) the
   * step gives none of, those of the step before (CalculiX's propagation). A destination
   * without requests writes everything (girder's defaults). Owned. */
  int nreq;
  gdr_outreq *req;
  int own_req; /* the first own_req of req are the step's own cards */
} gdr_step;

/* Deck id -> array index table (open addressing, linear probing), O(1) lookups for
 * models with millions of nodes. A map whose count differs from the array it indexes is stale;
 * lookups then fall back to a linear scan (see gdr_model_build_index). */
/* Deck id -> array index. Ids of a mesh are mostly dense (1 .. n): those go into a direct table
 * (one access, no hashing); ids far beyond the entries so far go into an open-addressing hash. */
typedef struct gdr_id_map {
  int count; /* entries inserted (direct and hashed) */
  int cap;   /* hash slots, 0 or a power of two */
  int *key;  /* hashed deck ids; owned */
  int *val;  /* their array indices, -1 = empty slot; owned */
  int dcap;  /* ids 0 .. dcap-1 are direct */
  int *dir;  /* dir[id]: array index, -1 = none; owned */
  int nhash; /* entries in the hash */
} gdr_id_map;

/* The bridge's axis as a generator knows it: a polyline on the top surface of the deck along the
 * centre line, from the first support line to the last, and where each support crosses it.
 * Lanes (*LANE, OFFSET=) follow it; spans and mid-spans are measured along it. n = 0: the
 * model has no axis (an imported mesh), and lanes must give their own points. */
typedef struct gdr_axis {
  int n;              /* points [-] */
  double *xyz;        /* n x 3 points [m]; owned */
  double *s;          /* n arc lengths from the first point [m]; owned */
  int nspans;         /* spans [-] */
  double *support_s;  /* nspans + 1 arc lengths of the support lines along the axis [m]; owned */
  double skew_deg;    /* angle of every support line to the normal of the axis [deg] */
} gdr_axis;

typedef struct gdr_model {
  char heading[256]; /* first *HEADING data line */
  int nfiles;
  char **files;      /* deck file paths, [0] = main deck; owned */

  int nnodes;
  gdr_node *nodes;
  int nelems;
  gdr_element *elems;
  int nmaterials;
  gdr_material *materials;
  int nsections;
  gdr_section *sections;
  int nnsets;
  gdr_set *nsets;
  int nelsets;
  gdr_set *elsets;
  /* discrete elements: springs and point masses, with the element sets their *ELEMENT cards
   * name (a namespace of their own: *ELSET lists shell elements) and their properties */
  int ndiscrete;
  gdr_discrete *discrete;
  int ndsets;
  gdr_set *dsets;           /* item: indices into discrete */
  int ndprops;
  gdr_discrete_prop *dprops;
  /* *NONSTRUCTURAL MASS per element as mass per area [kg/m^2] (nelems entries), smeared
   * through the thickness like the section's own mass; NULL when the deck gives none. Owned. */
  double *elem_nsm;

  gdr_controls controls;

  /* Model-level *BOUNDARY (before the first *STEP); also part of every step's list. Owned. */
  int nbc;
  gdr_bc *bc;

  int nsteps;
  gdr_step *steps;

  gdr_id_map node_map; /* node id -> index in nodes (kept by the reader) */
  gdr_id_map elem_map; /* element id -> index in elems */

  gdr_axis axis;       /* the bridge's axis, when a generator made the mesh (n = 0 otherwise) */
} gdr_model;

/* Default element controls (documented in README "Deck reference"). */
gdr_controls gdr_controls_default(void);

/* Allocate an empty model. [out] *model owned by caller, free with gdr_model_destroy. */
int gdr_model_create(gdr_model **model);

/* Free everything the model owns; sets *model to NULL; accepts NULL. */
void gdr_model_destroy(gdr_model **model);

/* Look up node index by deck id; -1 if absent. O(log n) or O(1). */
int gdr_model_node_index(const gdr_model *model, int id);

/* Look up element index by deck id; -1 if absent. O(1). */
int gdr_model_elem_index(const gdr_model *model, int id);

/* (Re)build node_map and elem_map after adding nodes or elements outside the reader (e.g. a
 * mesh generator). Returns GDR_ERR_ARG naming the id if two nodes or elements share one. */
int gdr_model_build_index(gdr_model *model);

/* Set every S3's straight bits (gdr_element.straight) from the mesh: an edge an S4 / S4R
 * shares is kept straight, so the triangle's membrane (drilling freedoms, shell3.h) and the
 * quad's move the edge alike. The reader calls it; a mesh built elsewhere calls it once its
 * elements are in place. GDR_ERR_NOMEM. */
int gdr_model_mark_s3_edges(gdr_model *model);

/* Id maps. insert: 0 if added, 1 if id was already present (*prev = its index, nothing added;
 * prev may be NULL), GDR_ERR_NOMEM. find: index or -1. free: releases the table, zeroes it. */
int gdr_id_map_insert(gdr_id_map *map, int id, int index, int *prev);
int gdr_id_map_find(const gdr_id_map *map, int id);
void gdr_id_map_free(gdr_id_map *map);

/* Abaqus' name of a shell element type (enum gdr_elem_type: "S4R", "S4", "S3", "S8R"), "?" for
 * another value. */
const char *gdr_elem_type_name(int type);
/* Abaqus' name of a discrete element type ("SPRING1" ... "B31"). */
const char *gdr_discrete_type_name(int type);

/* Look up a set by (case-insensitive) name; -1 if absent. */
int gdr_model_find_nset(const gdr_model *model, const char *name);
int gdr_model_find_elset(const gdr_model *model, const char *name);
/* 1 if index i (node or element) is a member of set s, else 0 */
int gdr_set_has(const gdr_set *s, int i);

/* Material of an element through its section. */
const gdr_material *gdr_model_elem_material(const gdr_model *model, int e);
double gdr_model_elem_thickness(const gdr_model *model, int e);
/* The 8-node serendipity functions at (xi, eta) in [-1, 1]^2 and their derivatives d/dxi,
 * d/deta: node order corners (-1,-1), (1,-1), (1,1), (-1,1), then the midsides of edges 1-2,
 * 2-3, 3-4, 4-1 (an S8R's geometry and interpolation). */
void gdr_serendipity8(double xi, double eta, double N[8], double dN[8][2]);

/* Area of element e [m^2]: a quad projected on the plane normal to its diagonals'
 * cross product, |d1 x d2| / 2 (the area the S4 kernels integrate over); an S8R's curved
 * surface by 3 x 3 Gauss points. */
double gdr_model_elem_area(const gdr_model *model, int e);
/* Non-structural mass per area of element e [kg/m^2] (0 without *NONSTRUCTURAL MASS). */
double gdr_model_elem_nsm(const gdr_model *model, int e);

/* Message prefix "file:line" for an element (for warnings / errors). Writes to buf. */
const char *gdr_model_elem_where(const gdr_model *model, int e, char *buf, size_t len);

#endif

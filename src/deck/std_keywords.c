/* std_keywords.c — the standard Abaqus / CalculiX keywords girder reads, as parameter tables
 * (params.h) that the reader checks every card against and the keyword reference prints.
 * Meanings follow the Abaqus Keywords Reference and the CalculiX ccx User's Manual. Parameters
 * that only matter to another solver's procedure are accepted with one warning each
 * (GDR_PF_FOREIGN); ones that would change the answer if ignored are refused
 * (GDR_PF_UNSUPPORTED). */
#include "girder/std_keywords.h"

#include <string.h>

#define END {NULL, 0, 0, 0, 0, NULL, NULL, NULL, NULL}
#define NOLIM 1, 0 /* min > max: no limits */

static const gdr_param_spec p_none[] = {END};

static const gdr_param_spec p_node[] = {
    {"NSET", GDR_PK_NAME, 0, NOLIM, NULL, NULL, NULL, "also put the nodes in this node set"},
    {"SYSTEM", GDR_PK_WORD, 0, NOLIM, "R", NULL, "R", "coordinate system: R, rectangular"},
    END};

static const gdr_param_spec p_element[] = {
    {"TYPE", GDR_PK_WORD, GDR_PF_REQUIRED, NOLIM, "S4R|S4|S3|S8R|SPRING1|SPRING2|SPRINGA|MASS|ROTARYI|B31",
     NULL, NULL,
     "element type: S4R (reduced integration, hourglass-stabilised) or S4 (full integration) "
     "4-node shells, S3 (3-node flat shell, Kirchhoff bending), S8R (8-node curved shell, "
     "reduced integration: corners, then the midside nodes of edges 1-2, 2-3, 3-4, 4-1; not in "
     "one mesh with the linear shells); SPRING1 (node to ground), SPRING2 (node to node, chosen DOFs), SPRINGA (axial, "
     "node to node) springs; MASS point mass; ROTARYI rotary inertia; B31 2-node Timoshenko "
     "beam"},
    {"ELSET", GDR_PK_NAME, 0, NOLIM, NULL, NULL, NULL, "also put the elements in this set"},
    END};

/* output requests: the set, FREQUENCY= (0 writes nothing) and the other solvers' parameters */
#define OUT_FREQ                                                                                   \
  {"FREQUENCY", GDR_PK_INT, 0, 0, 1e9, NULL, "-", "1",                                                \
   "0: nothing; n >= 1: every result of the step (a static step has one, a frequency step one "  \
   "per mode)"}
#define OUT_FOREIGN                                                                                \
  {"GLOBAL", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL,                                \
   "girder's results are in global axes"},                                                        \
      {"OUTPUT", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL,                            \
       "ignored (girder's shells are shells: the 2D form)"},                                      \
      {"TIME POINTS", GDR_PK_TEXT, GDR_PF_UNSUPPORTED, NOLIM, NULL, NULL, NULL,                   \
       "output at time points"},                                                                  \
      {"LAST ITERATIONS", GDR_PK_FLAG, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL, "ignored (linear)"}, \
      {"CONTACT ELEMENTS", GDR_PK_FLAG, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL, "ignored"}
static const gdr_param_spec p_node_file[] = {
    {"NSET", GDR_PK_NAME, 0, NOLIM, NULL, NULL, NULL,
     "only these nodes (the .vtu holds NaN at the others)"},
    OUT_FREQ, OUT_FOREIGN, END};
static const gdr_param_spec p_el_file[] = {
    {"ELSET", GDR_PK_NAME, 0, NOLIM, NULL, NULL, NULL,
     "only these elements (the .vtu holds NaN in the others)"},
    OUT_FREQ, OUT_FOREIGN,
    {"SECTION FORCES", GDR_PK_FLAG, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL,
     "ignored (ask for SF)"},
    END};
static const gdr_param_spec p_node_print[] = {
    {"NSET", GDR_PK_NAME, 0, NOLIM, NULL, NULL, NULL, "the nodes of the tables (default: all)"},
    OUT_FREQ, OUT_FOREIGN,
    {"TOTALS", GDR_PK_TEXT, GDR_PF_UNSUPPORTED, NOLIM, NULL, NULL, NULL, "sums over the set"},
    END};
static const gdr_param_spec p_el_print[] = {
    {"ELSET", GDR_PK_NAME, 0, NOLIM, NULL, NULL, NULL,
     "the elements of the tables (default: all)"},
    OUT_FREQ, OUT_FOREIGN,
    {"TOTALS", GDR_PK_TEXT, GDR_PF_UNSUPPORTED, NOLIM, NULL, NULL, NULL, "sums over the set"},
    END};
#define OUT_VARIABLE                                                                               \
  {"VARIABLE", GDR_PK_WORD, 0, NOLIM, "PRESELECT|ALL", NULL, NULL,                                \
   "without data lines: every key (U, RF or S, SF, E)"}
static const gdr_param_spec p_node_output[] = {
    {"NSET", GDR_PK_NAME, 0, NOLIM, NULL, NULL, NULL, "only these nodes"}, OUT_FREQ, OUT_VARIABLE,
    END};
static const gdr_param_spec p_element_output[] = {
    {"ELSET", GDR_PK_NAME, 0, NOLIM, NULL, NULL, NULL, "only these elements"}, OUT_FREQ,
    OUT_VARIABLE,
    {"DIRECTIONS", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL, "ignored"}, END};
static const gdr_param_spec p_output[] = {
    {"FIELD", GDR_PK_FLAG, 0, NOLIM, NULL, NULL, NULL, "field output (the .vtu files)"},
    {"HISTORY", GDR_PK_FLAG, 0, NOLIM, NULL, NULL, NULL,
     "history output: its requests are read as field output (a static step has one result)"},
    OUT_FREQ, OUT_VARIABLE,
    {"TIME INTERVAL", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL, "ignored"},
    {"NUMBER INTERVAL", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL, "ignored"},
    {"OP", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL, "ignored"},
    END};

static const gdr_param_spec p_nset[] = {
    {"NSET", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL, "name of the node set"},
    {"GENERATE", GDR_PK_FLAG, 0, NOLIM, NULL, NULL, NULL,
     "data lines are first, last[, increment] ranges"},
    {"ELSET", GDR_PK_NAME, 0, NOLIM, NULL, NULL, NULL, "add the nodes of this element set"},
    {"UNSORTED", GDR_PK_FLAG, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL,
     "member order (girder keeps sets sorted)"},
    {"INTERNAL", GDR_PK_FLAG, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL, "Abaqus/CAE bookkeeping"},
    END};

static const gdr_param_spec p_elset[] = {
    {"ELSET", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL, "name of the element set"},
    {"GENERATE", GDR_PK_FLAG, 0, NOLIM, NULL, NULL, NULL,
     "data lines are first, last[, increment] ranges"},
    {"UNSORTED", GDR_PK_FLAG, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL,
     "member order (girder keeps sets sorted)"},
    {"INTERNAL", GDR_PK_FLAG, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL, "Abaqus/CAE bookkeeping"},
    END};

static const gdr_param_spec p_material[] = {
    {"NAME", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL, "name of the material"},
    END};

static const gdr_param_spec p_elastic[] = {
    {"TYPE", GDR_PK_WORD, 0, NOLIM, "ISOTROPIC", NULL, "ISOTROPIC", "isotropic linear elasticity"},
    {"DEPENDENCIES", GDR_PK_INT, GDR_PF_UNSUPPORTED, NOLIM, NULL, NULL, NULL,
     "field-variable dependence"},
    END};

static const gdr_param_spec p_ignored_material[] = {
    {"TYPE", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL, "ignored"},
    {"ALPHA", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL, "ignored"},
    {"BETA", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL, "ignored"},
    {"ZERO", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL, "ignored"},
    END};

static const gdr_param_spec p_shell_section[] = {
    {"ELSET", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL, "elements of the section"},
    {"MATERIAL", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL, "their material"},
    {"OFFSET", GDR_PK_WORD, GDR_PF_OR_REAL, NOLIM, "SPOS|SNEG", "-", "0",
     "the nodes' surface (the reference surface) off the mid-surface, as a fraction of the "
     "thickness: SPOS (0.5) puts the nodes on the top face, SNEG (-0.5) on the bottom face; "
     "the mid-surface lies at -OFFSET * thickness along the element normal"},
    {"NODAL THICKNESS", GDR_PK_FLAG, GDR_PF_UNSUPPORTED, NOLIM, NULL, NULL, NULL,
     "thickness from the nodes"},
    {"COMPOSITE", GDR_PK_FLAG, GDR_PF_UNSUPPORTED, NOLIM, NULL, NULL, NULL, "layered section"},
    {"DENSITY", GDR_PK_TEXT, GDR_PF_UNSUPPORTED, NOLIM, NULL, NULL, NULL, "added mass per area"},
    {"SECTION INTEGRATION", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL,
     "girder integrates the elastic section exactly"},
    {"ORIENTATION", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL,
     "material axes (no effect on an isotropic material)"},
    {"CONTROLS", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL,
     "another solver's section controls (girder's are *SHELL CONTROLS)"},
    {"POISSON", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL,
     "thickness change (geometrically nonlinear analyses only)"},
    {"TEMPERATURE", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL, "temperature points"},
    END};

static const gdr_param_spec p_nonstructural[] = {
    {"ELSET", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL,
     "the elements that carry the mass"},
    {"UNITS", GDR_PK_WORD, GDR_PF_REQUIRED, NOLIM, "MASS PER AREA|TOTAL MASS", NULL, NULL,
     "the data line's value: kg/m2 on every element, or kg shared over the set"},
    {"DISTRIBUTION", GDR_PK_WORD, 0, NOLIM, "MASS PROPORTIONAL|VOLUME PROPORTIONAL", NULL,
     "MASS PROPORTIONAL",
     "how a TOTAL MASS is shared: in proportion to the elements' structural masses or volumes"},
    END};

static const gdr_param_spec p_spring[] = {
    {"ELSET", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL,
     "the spring elements (the ELSET= of their *ELEMENT card)"},
    {"ORIENTATION", GDR_PK_NAME, 0, NOLIM, NULL, NULL, NULL,
     "an *ORIENTATION: the DOFs act along its local axes (SPRING1, SPRING2)"},
    {"NONLINEAR", GDR_PK_FLAG, GDR_PF_UNSUPPORTED, NOLIM, NULL, NULL, NULL,
     "force-displacement table"},
    {"DEPENDENCIES", GDR_PK_INT, GDR_PF_UNSUPPORTED, NOLIM, NULL, NULL, NULL,
     "field-variable dependence"},
    END};

static const gdr_param_spec p_mass[] = {
    {"ELSET", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL,
     "the MASS (or ROTARYI) elements (the ELSET= of their *ELEMENT card)"},
    {"ALPHA", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL,
     "mass-proportional damping (passages take modal damping)"},
    {"ORIENTATION", GDR_PK_NAME, 0, NOLIM, NULL, NULL, NULL,
     "an *ORIENTATION: the inertia tensor in its local axes (ROTARYI; a MASS is isotropic)"},
    END};

static const gdr_param_spec p_beam_section[] = {
    {"ELSET", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL,
     "the B31 elements (the ELSET= of their *ELEMENT card)"},
    {"MATERIAL", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL,
     "their material (E, nu, density)"},
    {"SECTION", GDR_PK_WORD, GDR_PF_REQUIRED, NOLIM, "RECT|PIPE|BOX|I", NULL, NULL,
     "the section's shape"},
    {"TEMPERATURE", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL, "temperature points"},
    {"POISSON", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL,
     "section change (geometrically nonlinear analyses only)"},
    {"SECTION INTEGRATION", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL,
     "girder integrates the elastic section exactly"},
    {"ORIENTATION", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL,
     "the material's orientation: no effect on girder's isotropic materials (the section's "
     "axes are its n1 line)"},
    END};

static const gdr_param_spec p_beam_general[] = {
    {"ELSET", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL,
     "the B31 elements (the ELSET= of their *ELEMENT card)"},
    {"SECTION", GDR_PK_WORD, 0, NOLIM, "GENERAL", NULL, "GENERAL",
     "the section by its properties (the only form girder reads)"},
    {"DENSITY", GDR_PK_REAL, 0, 0.0, 1e5, NULL, "kg/m3", "0",
     "mass density (0: the beams carry no mass)"},
    {"POISSON", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL,
     "section change (geometrically nonlinear analyses only)"},
    {"ZERO", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL,
     "temperature of zero thermal strain (girder has no thermal loads)"},
    END};

static const gdr_param_spec p_orientation[] = {
    {"NAME", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL, "its name"},
    {"SYSTEM", GDR_PK_WORD, 0, NOLIM, "RECTANGULAR", NULL, "RECTANGULAR",
     "a rectangular system (the only one girder reads)"},
    {"DEFINITION", GDR_PK_WORD, 0, NOLIM, "COORDINATES", NULL, "COORDINATES",
     "by the coordinates of points a, b and the origin c"},
    END};

static const gdr_param_spec p_shell_controls[] = {
    {"DRILL", GDR_PK_REAL, 0, 0, 1e300, NULL, "-", "1",
     "drilling penalty factor of S4 / S4R and S8R: stiffness alpha G t per area tying the "
     "drilling rotation to the in-plane rotation of the membrane field (S3 has drilling "
     "stiffness of its own and does not use it)"},
    {"HOURGLASS", GDR_PK_REAL, 0, 0, 1e300, NULL, "-", "1",
     "scale of the S4R hourglass stiffness (1: the calibrated value)"},
    END};

static const gdr_param_spec p_boundary[] = {
    {"OP", GDR_PK_WORD, 0, NOLIM, "MOD|NEW", NULL, "MOD",
     "NEW removes every earlier boundary condition first"},
    {"TYPE", GDR_PK_WORD, 0, NOLIM, "DISPLACEMENT", NULL, "DISPLACEMENT", "prescribed displacements"},
    {"AMPLITUDE", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL,
     "time variation (girder's static steps have no time)"},
    {"LOAD CASE", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL, "ignored"},
    {"FIXED", GDR_PK_TEXT, GDR_PF_UNSUPPORTED, NOLIM, NULL, NULL, NULL,
     "values from the previous step"},
    {"USER", GDR_PK_FLAG, GDR_PF_UNSUPPORTED, NOLIM, NULL, NULL, NULL, "user subroutine"},
    {"SUBMODEL", GDR_PK_FLAG, GDR_PF_UNSUPPORTED, NOLIM, NULL, NULL, NULL, "submodelling"},
    END};

static const gdr_param_spec p_load[] = {
    {"OP", GDR_PK_WORD, 0, NOLIM, "MOD|NEW", NULL, "MOD",
     "NEW removes every earlier load of this kind first"},
    {"AMPLITUDE", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL,
     "time variation (girder's static steps have no time)"},
    {"LOAD CASE", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL, "ignored"},
    {"FOLLOWER", GDR_PK_FLAG, GDR_PF_UNSUPPORTED, NOLIM, NULL, NULL, NULL,
     "follower loads (geometrically nonlinear)"},
    {"USER", GDR_PK_FLAG, GDR_PF_UNSUPPORTED, NOLIM, NULL, NULL, NULL, "user subroutine"},
    END};

static const gdr_param_spec p_step[] = {
    {"NAME", GDR_PK_TEXT, 0, NOLIM, NULL, NULL, "Step-k", "name of the step"},
    {"NLGEOM", GDR_PK_TEXT, GDR_PF_OPTVALUE, NOLIM, NULL, NULL, "NO",
     "geometric nonlinearity: girder's analyses are linear, so only NLGEOM=NO"},
    {"INC", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL,
     "increment limit (linear steps take one)"},
    {"AMPLITUDE", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL, "ignored"},
    {"PERTURBATION", GDR_PK_FLAG, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL,
     "linear perturbation (girder's steps are linear)"},
    {"UNSYMM", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL, "ignored (K is symmetric)"},
    {"EXTRAPOLATION", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL, "ignored"},
    END};

static const gdr_param_spec p_static[] = {
    {"SOLVER", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL,
     "another solver's linear solver (girder: CHOLMOD)"},
    {"DIRECT", GDR_PK_FLAG, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL, "ignored (linear)"},
    {"STABILIZE", GDR_PK_TEXT, GDR_PF_UNSUPPORTED, NOLIM, NULL, NULL, NULL,
     "automatic stabilisation"},
    END};

static const gdr_param_spec p_frequency[] = {
    {"MASS", GDR_PK_WORD, 0, NOLIM, "CONSISTENT|LUMPED", NULL, "CONSISTENT",
     "mass matrix (a girder parameter)"},
    {"EIGENSOLVER", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL,
     "Abaqus' eigen solver (girder's is SOLVER=)"},
    {"SOLVER", GDR_PK_WORD, 0, NOLIM, "LANCZOS|ARPACK|SLEPC|SPOOLES|PARDISO|PASTIX", NULL,
     "LANCZOS",
     "eigen solver (a girder parameter): LANCZOS, girder's blocked shift-invert Lanczos on a "
     "CHOLMOD factor with ARPACK as its fallback; ARPACK, ARPACK alone on the same factor; "
     "SLEPC, the distributed solve of girder-mpi over MPI ranks (docs/cluster.md); CalculiX's "
     "SPOOLES, PARDISO, PASTIX are read as LANCZOS with a warning"},
    {"STORAGE", GDR_PK_TEXT, GDR_PF_FOREIGN, NOLIM, NULL, NULL, NULL, "ignored"},
    {"NORMALIZATION", GDR_PK_WORD, 0, NOLIM, "MASS", NULL, "MASS",
     "mode shapes are normalised to unit generalised mass"},
    END};


static const gdr_keyword_spec table[] = {
    {"HEADING", GDR_KW_MODEL, 0, p_none, "a title (the first line is printed)",
     "title of the analysis"},
    {"NODE", GDR_KW_MODEL, 0, p_node, "id, x, y[, z] [m] (one node per line)", "nodes"},
    {"ELEMENT", GDR_KW_MODEL, 0, p_element,
     "id, n1, n2, n3, n4 (counter-clockwise about the element normal, which defines \"top\"; "
     "S3: 3 nodes, S8R: 8, springs and B31: 2 or 1, MASS, ROTARYI: 1); a line that ends with a "
     "comma continues on the next while the element lacks nodes",
     "shell elements"},
    {"NSET", GDR_KW_MODEL | GDR_KW_STEP, 0, p_nset,
     "node ids and node set names; with GENERATE: first, last[, increment]", "a node set"},
    {"ELSET", GDR_KW_MODEL | GDR_KW_STEP, 0, p_elset,
     "element ids and element set names; with GENERATE: first, last[, increment]",
     "an element set"},
    {"MATERIAL", GDR_KW_MODEL, 0, p_material, NULL,
     "starts a material; its properties follow"},
    {"ELASTIC", GDR_KW_MATERIAL, 0, p_elastic, "E [Pa], nu [-][, temperature (ignored)]",
     "isotropic elasticity: E > 0, -1 < nu < 0.5"},
    {"DENSITY", GDR_KW_MATERIAL, 0, p_none, "rho [kg/m3][, temperature (ignored)]",
     "mass density rho >= 0 (needed for gravity loads and frequency steps)"},
    {"EXPANSION", GDR_KW_MATERIAL, GDR_KWF_IGNORED, p_ignored_material, "ignored",
     "thermal expansion (no thermal loads in girder)"},
    {"DAMPING", GDR_KW_MATERIAL, GDR_KWF_IGNORED, p_ignored_material, "ignored",
     "material damping (passages take modal damping, DAMPING= of *PASSAGE)"},
    {"CONDUCTIVITY", GDR_KW_MATERIAL, GDR_KWF_IGNORED, p_ignored_material, "ignored",
     "heat conduction"},
    {"SPECIFIC HEAT", GDR_KW_MATERIAL, GDR_KWF_IGNORED, p_ignored_material, "ignored",
     "heat capacity"},
    {"SHELL SECTION", GDR_KW_MODEL, 0, p_shell_section,
     "thickness [m][, integration points (ignored)]",
     "shell section of an element set: thickness > 0, one section per element"},
    {"NONSTRUCTURAL MASS", GDR_KW_MODEL, 0, p_nonstructural,
     "mass [kg/m2 with MASS PER AREA, kg with TOTAL MASS] >= 0",
     "mass without stiffness (surfacing, fittings) on shell elements, smeared through the "
     "thickness like the section's own mass: frequency steps and gravity loads; cards add up"},
    {"SPRING", GDR_KW_MODEL, 0, p_spring,
     "SPRING1: DOF; SPRING2: DOF of node 1, DOF of node 2; SPRINGA: no DOF line (a blank "
     "line); then the stiffness [N/m or N m/rad] >= 0",
     "linear stiffness of a set of SPRING1, SPRING2 or SPRINGA elements (global directions)"},
    {"MASS", GDR_KW_MODEL, 0, p_mass, "mass [kg] >= 0",
     "the mass of a set of MASS elements (on ux, uy, uz)"},
    {"ROTARY INERTIA", GDR_KW_MODEL, 0, p_mass,
     "I11, I22, I33[, I12, I13, I23] [kg m2] about the node, global axes (positive "
     "semi-definite)",
     "the rotary inertia of a set of ROTARYI elements"},
    {"BEAM SECTION", GDR_KW_MODEL, 0, p_beam_section,
     "dimensions [m] (RECT: a, b; PIPE: r, t; BOX: a, b, t1, t2, t3, t4; I: l, h, b1, b2, t1, "
     "t2, t3); then optionally n1 (3 components, default 0, 0, -1)",
     "the section of a set of B31 beams (Timoshenko, shear factors of Cowper)"},
    {"BEAM GENERAL SECTION", GDR_KW_MODEL, 0, p_beam_general,
     "A [m2], I11, I12, I22 [m4], J [m4] (then Gamma0, Gammaw of open sections, ignored); then "
     "optionally n1 (3 components, default 0, 0, -1); then E, G [Pa] (then the thermal "
     "expansion, ignored)",
     "the section of a set of B31 beams by its properties (Timoshenko, shear stiffness G A)"},
    {"BEAM SECTION OFFSET", GDR_KW_MODEL, 0, p_none,
     "x1, x2 [m]: the section's origin in its axes n1, n2 from the nodes",
     "right after a *BEAM SECTION or *BEAM GENERAL SECTION: the section off the beam's nodes (an "
     "eccentric stiffener, a cross-beam under a deck; Abaqus' keyword)"},
    {"CENTROID", GDR_KW_MODEL, 0, p_none, "x1, x2 [m]: the centroid in the section's axes n1, n2",
     "right after a *BEAM GENERAL SECTION: its axis off the nodes (an eccentric stiffener)"},
    {"TRANSVERSE SHEAR STIFFNESS", GDR_KW_MODEL, 0, p_none,
     "K23, K13 [N] (shear force along n2, along n1)[, slenderness compensation (not needed)]",
     "right after a *BEAM GENERAL SECTION: its shear stiffness (G A without it)"},
    {"ORIENTATION", GDR_KW_MODEL, 0, p_orientation,
     "a [m] (3), b [m] (3)[, origin c [m] (3), default 0, 0, 0]: local 1 along c -> a, b in the "
     "1-2 plane; then optionally an axis 1 | 2 | 3 and an angle [deg] of a further rotation "
     "about it",
     "a local rectangular system for *SPRING and *ROTARY INERTIA (ORIENTATION=)"},
    {"SHELL CONTROLS", GDR_KW_MODEL, 0, p_shell_controls, NULL,
     "element formulation controls (a girder keyword)"},
    {"BOUNDARY", GDR_KW_MODEL | GDR_KW_STEP, 0, p_boundary,
     "node or node set, first DOF[, last DOF[, value [m or rad]]]; or node or node set, "
     "ENCASTRE | PINNED | XSYMM | YSYMM | ZSYMM | XASYMM | YASYMM | ZASYMM",
     "prescribed displacements; before the first *STEP they hold in every step"},
    {"STEP", GDR_KW_MODEL, 0, p_step, NULL, "starts an analysis step (ends with *END STEP)"},
    {"STATIC", GDR_KW_PROCEDURE, 0, p_static, "time incrementation (ignored: one linear solve)",
     "linear static step"},
    {"FREQUENCY", GDR_KW_PROCEDURE, 0, p_frequency,
     "number of modes[, lowest frequency [Hz][, highest frequency [Hz]]]",
     "natural frequencies and mode shapes"},
    {"CLOAD", GDR_KW_STEP, 0, p_load, "node or node set, DOF, value [N or N m]",
     "concentrated forces and moments"},
    {"DLOAD", GDR_KW_STEP, 0, p_load,
     "element or element set, P, pressure [Pa]; or element or element set, GRAV, g [m/s2], "
     "dx, dy, dz",
     "distributed loads: pressure against the element normal, gravity"},
    {"END STEP", GDR_KW_STEP, 0, p_none, NULL, "ends the step"},
    {"NODE FILE", GDR_KW_STEP, 0, p_node_file, "U, RF: the keys (several per line)",
     "what the step's .vtu files hold at the nodes: U (displacements, rotations), RF (reactions)"},
    {"EL FILE", GDR_KW_STEP, 0, p_el_file, "S, SF, E: the keys",
     "what the step's .vtu files hold in the elements: S (stresses at the faces, von Mises), "
     "SF (section forces), E (strains)"},
    {"NODE PRINT", GDR_KW_STEP, 0, p_node_print, "U, RF: the keys",
     "which node tables the step writes (displacements.csv: U, reactions.csv: RF) and on which "
     "nodes"},
    {"EL PRINT", GDR_KW_STEP, 0, p_el_print, "S, SF, E: the keys",
     "which element tables the step writes (stress.csv: S, section_forces.csv: SF, strain.csv: "
     "E) and on which elements"},
    {"NODE OUTPUT", GDR_KW_STEP, 0, p_node_output, "U, RF: the keys (or VARIABLE= without data)",
     "Abaqus' field output at the nodes: read as *NODE FILE"},
    {"ELEMENT OUTPUT", GDR_KW_STEP, 0, p_element_output,
     "S, SF, E: the keys (or VARIABLE= without data)",
     "Abaqus' field output in the elements: read as *EL FILE"},
    {"OUTPUT", GDR_KW_STEP, 0, p_output, NULL,
     "Abaqus' output section: VARIABLE=PRESELECT or ALL with FIELD requests every .vtu field; "
     "otherwise its *NODE OUTPUT / *ELEMENT OUTPUT cards say what"},
    {NULL, 0, 0, NULL, NULL, NULL},
};

const gdr_keyword_spec *gdr_std_keywords(void) { return table; }

const gdr_keyword_spec *gdr_std_keyword(const char *name)
{
  for (int i = 0; table[i].name; i++) {
    if (strcmp(table[i].name, name) == 0) {
      return &table[i];
    }
  }
  return NULL;
}

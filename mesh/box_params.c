/* box_params.c — the *BOX GIRDER parameters as one gdr_param_spec table (params.h): kind,
 * limits, unit, default and documentation of each, from which the keyword reference is made.
 * A deck card is read through gdr_params_read, one name=value through gdr_param_parse, and a
 * gdr_box_params filled in code is checked against the same limits, so that a value means the
 * same and fails with the same message whichever way it arrives. The rules that need several
 * parameters at once are the cross checks of gdr_box_params_check (box_girder.c). */
#include "box_params.h"

#include <ctype.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "girder/error.h"
#include "girder/params.h"

/* Physical limits: beyond them the numbers describe no box girder, and a value there is most
 * often a unit slip (millimetres for metres, MPa for Pa), which the limit then catches. */
#define BOX_MAX_SPAN                                                                               \
  1000.0 /* m: the longest girder spans built are about 330 m; a longer                            \
          * crossing is cable-supported, not a simply supported girder */
#define BOX_MAX_WIDTH                                                                              \
  100.0 /* m: the widest single box decks carry a dual carriageway of about                        \
         * 40 m; 100 m is a platform, not a deck a box carries */
#define BOX_MAX_DEPTH                                                                              \
  30.0 /* m: the deepest box girders, at the piers of 300 m spans, are                             \
        * about 16 m */
#define BOX_MAX_T                                                                                  \
  3.0 /* m: the thickest slabs of concrete boxes, the bottom slabs at the                          \
       * piers of the longest spans, are about 1.5 m; solid end                                    \
       * diaphragms 2 m */
#define BOX_MIN_E                                                                                  \
  1e8                       /* Pa: the softest structural materials, timber across the grain       \
                             * and the acrylic of scale models, are about 1e9 Pa */
#define BOX_MAX_E 1.2e12    /* Pa: diamond, the stiffest material there is */
#define BOX_MAX_RHO 25000.0 /* kg/m^3: osmium, the densest element, is 22,590 */
#define BOX_MAX_SKEW 60.0   /* deg: beyond 60 degrees a support line runs nearly along the girder;
                             * such crossings are built as frames or slabs, not skewed boxes */
#define BOX_MAX_RADIUS 1e5  /* m: a plan radius beyond 100 km is a straight girder to the
                             * millimetre over any span */

/* The parameters, in the order the reference lists them. */
enum box_param_index {
  BP_SPAN,
  BP_WIDTH,
  BP_DEPTH,
  BP_DEPTH_SUPPORT,
  BP_HAUNCH_LENGTH,
  BP_BOTTOM_WIDTH,
  BP_WEBS,
  BP_CANTILEVER,
  BP_T_TOP,
  BP_T_BOTTOM,
  BP_T_BOTTOM_SUPPORT,
  BP_T_WEB,
  BP_T_CANTILEVER,
  BP_DIAPHRAGMS,
  BP_DIAPHRAGM_SPACING,
  BP_T_DIAPHRAGM,
  BP_STIFFENERS_BOTTOM,
  BP_STIFFENERS_WEB,
  BP_STIFFENER_HEIGHT,
  BP_STIFFENER_T,
  BP_SKEW,
  BP_SKEW_MESH,
  BP_RADIUS,
  BP_NX,
  BP_NAROUND,
  BP_N_CANTILEVER,
  BP_N_BAY,
  BP_N_WEB,
  BP_TYPE,
  BP_BEARINGS,
  BP_BEARING_WIDTH,
  BP_LANE_OFFSET,
  BP_BOX_MATERIAL,
  BP_BOX_E,
  BP_BOX_NU,
  BP_BOX_RHO,
  BP_DECK_MATERIAL,
  BP_DECK_E,
  BP_DECK_NU,
  BP_DECK_RHO,
  BP_MAT_TOP,
  BP_MAT_CANTILEVER,
  BP_MAT_WEB,
  BP_MAT_BOTTOM,
  BP_MAT_DIAPHRAGM,
  BP_MAT_STIFFENER,
  BP_COUNT
};

#define NOLIM 1, 0 /* min > max: no limits */
#define REAL_GT0(max) GDR_PK_REAL, GDR_PF_GT_MIN, 0.0, (max), NULL
#define REAL_GE0(max) GDR_PK_REAL, 0, 0.0, (max), NULL
#define COUNT(max) GDR_PK_INT, 0, 1, (max), NULL, "-"
#define YOUNG GDR_PK_REAL, 0, BOX_MIN_E, BOX_MAX_E, NULL, "Pa"
#define POISSON GDR_PK_REAL, GDR_PF_GT_MIN | GDR_PF_LT_MAX, -1.0, 0.5, NULL, "-"
#define DENSITY GDR_PK_REAL, 0, 0.0, BOX_MAX_RHO, NULL, "kg/m^3"
#define SLOT GDR_PK_WORD, 0, NOLIM, "BOX|DECK", NULL

static const gdr_param_spec box_spec[BP_COUNT + 1] = {
    [BP_SPAN] = {"SPAN", REAL_GT0(BOX_MAX_SPAN), "m", "40",
                 "span L of a single-span girder between its support lines; a data line of "
                 "span lengths (first to last) makes a continuous girder instead, each span "
                 "within the same limits"},
    [BP_WIDTH] = {"WIDTH", REAL_GT0(BOX_MAX_WIDTH), "m", "12",
                  "overall width of the top slab, from tip to tip of the cantilevers"},
    [BP_DEPTH] = {"DEPTH", REAL_GT0(BOX_MAX_DEPTH), "m", "2.5",
                  "overall depth, top face of the top slab to the underside of the bottom "
                  "flange; less than SPAN, and the mid-surface depth DEPTH - (T TOP + T BOTTOM)/2 "
                  "is > 0"},
    [BP_DEPTH_SUPPORT] = {"DEPTH SUPPORT", REAL_GE0(BOX_MAX_DEPTH), "m", "DEPTH",
                          "overall depth over the intermediate supports of a continuous girder "
                          "(DEPTH holds at mid-span and the abutments; the soffit is a parabola "
                          "over HAUNCH LENGTH each side of a support, the top slab flat); 0 = "
                          "DEPTH"},
    [BP_HAUNCH_LENGTH] = {"HAUNCH LENGTH", REAL_GE0(BOX_MAX_SPAN), "m", "half-span",
                          "length of the haunch each side of an intermediate support, at most "
                          "half of either span; 0 = the whole half-span"},
    [BP_BOTTOM_WIDTH] = {"BOTTOM WIDTH", REAL_GT0(BOX_MAX_WIDTH), "m", "6",
                         "distance between the outer web feet (mid-surface lines); the webs lean "
                         "when it differs from WIDTH - 2 CANTILEVER"},
    [BP_WEBS] = {"WEBS", GDR_PK_INT, 0, 2, GDR_BOX_MAX_WEBS, NULL, "-", "3",
                 "number of webs, equally spaced at the top and at the bottom: 2 = single cell, "
                 "3 = twin cell"},
    [BP_CANTILEVER] = {"CANTILEVER", REAL_GE0(0.5 * BOX_MAX_WIDTH), "m", "2",
                       "top slab beyond each outer web top, 0 = none; 2 CANTILEVER < WIDTH "
                       "leaves the box between the webs"},
    [BP_T_TOP] = {"T TOP", GDR_PK_REAL, 0, BOX_MIN_T, BOX_MAX_T, NULL, "m", "0.25",
                  "top slab thickness between the outer webs"},
    [BP_T_BOTTOM] = {"T BOTTOM", GDR_PK_REAL, 0, BOX_MIN_T, BOX_MAX_T, NULL, "m", "0.2",
                     "bottom flange thickness"},
    [BP_T_BOTTOM_SUPPORT] = {"T BOTTOM SUPPORT", REAL_GE0(BOX_MAX_T), "m", "T BOTTOM",
                             "bottom flange thickness over the intermediate supports, linear to "
                             "T BOTTOM over the haunch length; 0 = T BOTTOM"},
    [BP_T_WEB] = {"T WEB", GDR_PK_REAL, 0, BOX_MIN_T, BOX_MAX_T, NULL, "m", "0.2",
                  "web thickness, less than the bay between adjacent webs at the top and at the "
                  "bottom"},
    [BP_T_CANTILEVER] = {"T CANTILEVER", REAL_GE0(BOX_MAX_T), "m", "T TOP",
                         "cantilever thickness; 0 = T TOP"},
    [BP_DIAPHRAGMS] = {"DIAPHRAGMS", GDR_PK_WORD, GDR_PF_OR_REAL, 0.0, BOX_MAX_T, "YES|NO", "m",
                       "NO",
                       "end diaphragms in every cell at x = 0 and x = L: YES (as thick as the "
                       "webs), NO, or their thickness (0 = none); also over every intermediate "
                       "support of a continuous girder"},
    [BP_DIAPHRAGM_SPACING] = {"DIAPHRAGM SPACING", REAL_GE0(BOX_MAX_SPAN), "m", "0",
                              "intermediate diaphragms in every cell along each span, equally "
                              "spaced at the spacing nearest to the value that divides the span "
                              "evenly; 0 = none"},
    [BP_T_DIAPHRAGM] = {"T DIAPHRAGM", REAL_GE0(BOX_MAX_T), "m", "as DIAPHRAGMS",
                        "thickness of the intermediate diaphragms; 0 = as the support "
                        "diaphragms (T WEB when DIAPHRAGMS=YES or NO)"},
    [BP_STIFFENERS_BOTTOM] = {"STIFFENERS BOTTOM", GDR_PK_INT, 0, 0, GDR_BOX_MAX_STIFFENERS, NULL,
                              "-", "0",
                              "flat longitudinal stiffeners on the bottom panel of every cell, "
                              "equally spaced, standing up from the flange"},
    [BP_STIFFENERS_WEB] = {"STIFFENERS WEB", GDR_PK_INT, 0, 0, GDR_BOX_MAX_STIFFENERS, NULL, "-",
                           "0",
                           "flat longitudinal stiffeners on each web face inside every cell, "
                           "equally spaced down the web, normal to it"},
    [BP_STIFFENER_HEIGHT] = {"STIFFENER HEIGHT", REAL_GE0(BOX_MAX_DEPTH), "m", "none",
                             "height of the stiffeners, normal to their plate; required with "
                             "stiffeners"},
    [BP_STIFFENER_T] = {"STIFFENER T", REAL_GE0(BOX_MAX_T), "m", "none",
                        "thickness of the stiffeners; required with stiffeners"},
    [BP_SKEW] = {"SKEW", GDR_PK_REAL, 0, 0.0, BOX_MAX_SKEW, NULL, "deg", "0",
                 "angle of every support line to the normal of the axis (the line's +y end "
                 "ahead along the axis); the end and support sections, their diaphragms and "
                 "bearings follow it"},
    [BP_SKEW_MESH] = {"SKEW MESH", GDR_PK_WORD, 0, NOLIM, "SUPPORTS|ALL", NULL, "SUPPORTS",
                      "SUPPORTS: station lines skewed at the supports, turning to the normal of "
                      "the axis within 2 WIDTH tan(SKEW) (at most a half-span); ALL: every "
                      "station skewed"},
    [BP_RADIUS] = {"RADIUS", GDR_PK_REAL, 0, -BOX_MAX_RADIUS, BOX_MAX_RADIUS, NULL, "m", "0",
                   "plan radius of the axis, stations along the arc and the sections normal to "
                   "it: > 0 curves towards +y, < 0 towards -y, 0 straight; |RADIUS| >= WIDTH"},
    [BP_NX] = {"NX", GDR_PK_INT, GDR_PF_EVEN, 2, BOX_MAX_NX, NULL, "-", "200",
               "elements along the girder, shared among the spans in proportion to their "
               "lengths, an even number and at least 4 each (a node section at every support "
               "and mid-span)"},
    [BP_NAROUND] = {"NAROUND", GDR_PK_INT, 0, 4, BOX_MAX_NAROUND, NULL, "-",
                    "24, or 2 N CANTILEVER + 2 (WEBS-1) N BAY + WEBS N WEB",
                    "elements around the section, split among cantilevers, bays and webs by "
                    "wall length; with N BAY and N WEB it follows from them (a value that "
                    "disagrees is an error)"},
    [BP_N_CANTILEVER] = {"N CANTILEVER", COUNT(BOX_MAX_NAROUND), "from NAROUND",
                         "elements across each cantilever; with N BAY and N WEB, required when "
                         "CANTILEVER > 0 and an error when CANTILEVER = 0"},
    [BP_N_BAY] = {"N BAY", COUNT(BOX_MAX_NAROUND), "from NAROUND",
                  "elements across each bay of the top slab and of the bottom flange; only "
                  "together with N WEB"},
    [BP_N_WEB] = {"N WEB", COUNT(BOX_MAX_NAROUND), "from NAROUND",
                  "elements down each web; only together with N BAY"},
    [BP_TYPE] = {"TYPE", GDR_PK_WORD, 0, NOLIM, "S4R|S4|S8R", NULL, "S4R",
                 "shell element: S4R (reduced integration, hourglass-stabilised), S4 (full "
                 "integration) or S8R (8-node, the same NX x NAROUND elements with a node at the "
                 "middle of every edge: three times the nodes)"},
    [BP_BEARINGS] = {"BEARINGS", GDR_PK_WORD, 0, NOLIM, "WEBS|OUTER", NULL, "WEBS",
                     "bearings at the web feet of every support line (both end sections of a "
                     "single span): under every web (WEBS) or under the two outer webs (OUTER)"},
    [BP_BEARING_WIDTH] = {"BEARING WIDTH", REAL_GE0(BOX_MAX_WIDTH), "m", "0",
                          "bearing plate across the bottom flange, at most BOTTOM WIDTH: the "
                          "support sets take the support sections' bottom-flange nodes within "
                          "value/2 of a bearing's web foot; 0 = the web foot alone"},
    [BP_LANE_OFFSET] = {"LANE OFFSET", REAL_GE0(0.5 * BOX_MAX_WIDTH), "m", "1.5",
                        "LANE_1 / LANE_2 are the top-slab node lines nearest to y = -value / "
                        "+value, at most WIDTH/2"},
    [BP_BOX_MATERIAL] = {"BOX MATERIAL", GDR_PK_NAME, 0, NOLIM, NULL, NULL, "STEEL_S355",
                         "name of the BOX material slot's material in the model"},
    [BP_BOX_E] = {"BOX E", YOUNG, "200e9", "Young's modulus of the BOX material"},
    [BP_BOX_NU] = {"BOX NU", POISSON, "0.3", "Poisson's ratio of the BOX material"},
    [BP_BOX_RHO] = {"BOX RHO", DENSITY, "7850",
                    "density of the BOX material; 0 = massless, else at least 100"},
    [BP_DECK_MATERIAL] = {"DECK MATERIAL", GDR_PK_NAME, 0, NOLIM, NULL, NULL, "CONCRETE_C40_50",
                          "name of the DECK material slot's material in the model"},
    [BP_DECK_E] = {"DECK E", YOUNG, "35e9", "Young's modulus of the DECK material"},
    [BP_DECK_NU] = {"DECK NU", POISSON, "0.2", "Poisson's ratio of the DECK material"},
    [BP_DECK_RHO] = {"DECK RHO", DENSITY, "2500",
                     "density of the DECK material; 0 = massless, else at least 100"},
    [BP_MAT_TOP] = {"MAT TOP", SLOT, "DECK", "material slot of the top slab between the webs"},
    [BP_MAT_CANTILEVER] = {"MAT CANTILEVER", SLOT, "DECK", "material slot of the cantilevers"},
    [BP_MAT_WEB] = {"MAT WEB", SLOT, "BOX", "material slot of the webs"},
    [BP_MAT_BOTTOM] = {"MAT BOTTOM", SLOT, "BOX", "material slot of the bottom flange"},
    [BP_MAT_DIAPHRAGM] = {"MAT DIAPHRAGM", SLOT, "BOX", "material slot of the diaphragms"},
    [BP_MAT_STIFFENER] = {"MAT STIFFENER", SLOT, "BOX", "material slot of the stiffeners"},
    [BP_COUNT] = {NULL, 0, 0, 0, 0, NULL, NULL, NULL, NULL},
};

#undef NOLIM
#undef REAL_GT0
#undef REAL_GE0
#undef COUNT
#undef YOUNG
#undef POISSON
#undef DENSITY
#undef SLOT

static const gdr_keyword_spec box_keywords[] = {
    {"BOX GIRDER", GDR_KW_MODEL, 0, box_spec,
     "optional, one line: the span lengths [m], first to last, of a continuous girder",
     "generates a single- or multi-cell box girder of one or more spans, straight or curved in "
     "plan, skewed, haunched, with diaphragms and stiffeners: S4R / S4 shells, a set and a "
     "section per part, support, mid-span and lane node sets, its materials and axis (the "
     "defaults are the reference bridge, input/box40.inp)"},
    {NULL, 0, 0, NULL, NULL, NULL},
};

const gdr_keyword_spec *gdr_box_keyword_specs(void)
{
  return box_keywords;
}

/* ------------------------------------------------------------------------------------------ */
/* where each parameter goes                                                                   */

enum box_dst_kind {
  DST_REAL,      /* a double */
  DST_INT,       /* an int; NAROUND also sets naround_given */
  DST_WORD,      /* an int: the enum value of the word */
  DST_NAME,      /* a material name, upper-cased */
  DST_DIAPHRAGMS /* diaphragms (the switch) and t_diaphragm */
};

typedef struct box_dst {
  int kind;     /* enum box_dst_kind */
  size_t off;   /* offset of the field in gdr_box_params */
  int value[3]; /* DST_WORD: the enum value of each word of the spec, in its order */
} box_dst;

#define F(field) offsetof(gdr_box_params, field)
#define REAL(field)                                                                                \
  {                                                                                                \
    DST_REAL, F(field),                                                                            \
    {                                                                                              \
      0, 0                                                                                         \
    }                                                                                              \
  }
#define INT(field)                                                                                 \
  {                                                                                                \
    DST_INT, F(field),                                                                             \
    {                                                                                              \
      0, 0                                                                                         \
    }                                                                                              \
  }
#define MAT_SLOT(part)                                                                             \
  {                                                                                                \
    DST_WORD, F(part_mat[part]),                                                                   \
    {                                                                                              \
      GDR_BOX_MAT_BOX, GDR_BOX_MAT_DECK                                                            \
    }                                                                                              \
  }

static const box_dst box_dst_table[BP_COUNT] = {
    [BP_SPAN] = REAL(span),
    [BP_WIDTH] = REAL(width),
    [BP_DEPTH] = REAL(depth),
    [BP_DEPTH_SUPPORT] = REAL(depth_support),
    [BP_HAUNCH_LENGTH] = REAL(haunch_length),
    [BP_BOTTOM_WIDTH] = REAL(bottom_width),
    [BP_WEBS] = INT(nwebs),
    [BP_CANTILEVER] = REAL(cantilever),
    [BP_T_TOP] = REAL(t_top),
    [BP_T_BOTTOM] = REAL(t_bottom),
    [BP_T_BOTTOM_SUPPORT] = REAL(t_bottom_support),
    [BP_T_WEB] = REAL(t_web),
    [BP_T_CANTILEVER] = REAL(t_cantilever),
    [BP_DIAPHRAGMS] = {DST_DIAPHRAGMS, F(t_diaphragm), {0, 0}},
    [BP_DIAPHRAGM_SPACING] = REAL(diaphragm_spacing),
    [BP_T_DIAPHRAGM] = REAL(t_span_diaphragm),
    [BP_STIFFENERS_BOTTOM] = INT(stiff_bottom),
    [BP_STIFFENERS_WEB] = INT(stiff_web),
    [BP_STIFFENER_HEIGHT] = REAL(stiff_height),
    [BP_STIFFENER_T] = REAL(stiff_t),
    [BP_SKEW] = REAL(skew_deg),
    [BP_SKEW_MESH] = {DST_WORD, F(skew_mesh), {GDR_BOX_SKEW_SUPPORTS, GDR_BOX_SKEW_ALL}},
    [BP_RADIUS] = REAL(radius),
    [BP_NX] = INT(nx),
    [BP_NAROUND] = INT(naround),
    [BP_N_CANTILEVER] = INT(n_cantilever),
    [BP_N_BAY] = INT(n_bay),
    [BP_N_WEB] = INT(n_web),
    [BP_TYPE] = {DST_WORD, F(elem_type), {GDR_ELEM_S4R, GDR_ELEM_S4, GDR_ELEM_S8R}},
    [BP_BEARINGS] = {DST_WORD, F(bearings), {GDR_BOX_BEARINGS_WEBS, GDR_BOX_BEARINGS_OUTER}},
    [BP_BEARING_WIDTH] = REAL(bearing_width),
    [BP_LANE_OFFSET] = REAL(lane_offset),
    [BP_BOX_MATERIAL] = {DST_NAME, F(mat[GDR_BOX_MAT_BOX].name), {0, 0}},
    [BP_BOX_E] = REAL(mat[GDR_BOX_MAT_BOX].E),
    [BP_BOX_NU] = REAL(mat[GDR_BOX_MAT_BOX].nu),
    [BP_BOX_RHO] = REAL(mat[GDR_BOX_MAT_BOX].rho),
    [BP_DECK_MATERIAL] = {DST_NAME, F(mat[GDR_BOX_MAT_DECK].name), {0, 0}},
    [BP_DECK_E] = REAL(mat[GDR_BOX_MAT_DECK].E),
    [BP_DECK_NU] = REAL(mat[GDR_BOX_MAT_DECK].nu),
    [BP_DECK_RHO] = REAL(mat[GDR_BOX_MAT_DECK].rho),
    [BP_MAT_TOP] = MAT_SLOT(GDR_BOX_PART_TOP),
    [BP_MAT_CANTILEVER] = MAT_SLOT(GDR_BOX_PART_CANTILEVER),
    [BP_MAT_WEB] = MAT_SLOT(GDR_BOX_PART_WEB),
    [BP_MAT_BOTTOM] = MAT_SLOT(GDR_BOX_PART_BOTTOM),
    [BP_MAT_DIAPHRAGM] = MAT_SLOT(GDR_BOX_PART_DIAPHRAGM),
    [BP_MAT_STIFFENER] = MAT_SLOT(GDR_BOX_PART_STIFFENER),
};

#undef F
#undef REAL
#undef INT
#undef MAT_SLOT

static void copy_name(char *dst, const char *src)
{
  size_t i = 0;
  for (; src[i] != '\0' && i + 1 < GDR_NAME_LEN; i++) {
    dst[i] = (char)toupper((unsigned char)src[i]);
  }
  dst[i] = '\0';
}

/* Put a value that gdr_param_parse accepted for parameter i into p. */
static void box_apply(int i, const gdr_param_value *v, gdr_box_params *p)
{
  const box_dst *d = &box_dst_table[i];
  char *field = (char *)p + d->off;
  switch (d->kind) {
  case DST_REAL:
    *(double *)field = v->real;
    break;
  case DST_INT:
    *(int *)field = v->integer;
    p->naround_given |= i == BP_NAROUND;
    break;
  case DST_WORD:
    *(int *)field = d->value[v->integer];
    break;
  case DST_NAME:
    copy_name(field, v->text);
    break;
  default: /* YES, NO or a thickness; YES keeps 0 so that the webs' thickness is taken */
    p->diaphragms = v->integer >= 0 ? v->integer == 0 : v->real > 0.0;
    p->t_diaphragm = v->integer >= 0 ? 0.0 : v->real;
    break;
  }
}

gdr_box_params gdr_box_params_default(void)
{
  gdr_box_params p;
  memset(&p, 0, sizeof p);
  p.span = 40.0;
  p.width = 12.0;
  p.depth = 2.5;
  p.bottom_width = 6.0;
  p.nwebs = 3;
  p.cantilever = 2.0;
  p.t_top = 0.25;
  p.t_bottom = 0.20;
  p.t_web = 0.20;
  p.t_cantilever = 0.0;
  p.diaphragms = 0;
  p.t_diaphragm = 0.0;
  p.nx = 200;
  p.naround = 24;
  p.elem_type = GDR_ELEM_S4R;
  p.bearings = GDR_BOX_BEARINGS_WEBS;
  p.lane_offset = 1.5;
  copy_name(p.mat[GDR_BOX_MAT_BOX].name, "STEEL_S355");
  p.mat[GDR_BOX_MAT_BOX].E = 200e9;
  p.mat[GDR_BOX_MAT_BOX].nu = 0.3;
  p.mat[GDR_BOX_MAT_BOX].rho = 7850.0;
  copy_name(p.mat[GDR_BOX_MAT_DECK].name, "CONCRETE_C40_50");
  p.mat[GDR_BOX_MAT_DECK].E = 35e9;
  p.mat[GDR_BOX_MAT_DECK].nu = 0.2;
  p.mat[GDR_BOX_MAT_DECK].rho = 2500.0;
  p.part_mat[GDR_BOX_PART_TOP] = GDR_BOX_MAT_DECK;
  p.part_mat[GDR_BOX_PART_CANTILEVER] = GDR_BOX_MAT_DECK;
  p.part_mat[GDR_BOX_PART_WEB] = GDR_BOX_MAT_BOX;
  p.part_mat[GDR_BOX_PART_BOTTOM] = GDR_BOX_MAT_BOX;
  p.part_mat[GDR_BOX_PART_DIAPHRAGM] = GDR_BOX_MAT_BOX;
  p.part_mat[GDR_BOX_PART_STIFFENER] = GDR_BOX_MAT_BOX;
  p.skew_mesh = GDR_BOX_SKEW_SUPPORTS;
  p.src_line = 0;
  p.src_file = 0;
  return p;
}

int gdr_box_msg(char *errbuf, size_t errlen, int code, const char *fmt, ...)
{
  if (errbuf && errlen > 0) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(errbuf, errlen, fmt, ap);
    va_end(ap);
  }
  return code;
}

/* ------------------------------------------------------------------------------------------ */
/* reading                                                                                     */

/* The name as the table spells it: upper case, '_' read as ' ' (T_TOP = T TOP, as the
 * header promises), blanks collapsed and trimmed. Returns 0, or -1 if it does not fit. */
static int normalise_name(const char *in, char *out, size_t len)
{
  size_t n = 0;
  int pending_blank = 0;
  for (const char *s = in; *s != '\0'; s++) {
    int c = (unsigned char)*s;
    if (c == '_' || isspace(c)) {
      pending_blank = (n > 0);
      continue;
    }
    if (n + 1 + (size_t)pending_blank >= len) {
      return -1;
    }
    if (pending_blank) {
      out[n++] = ' ';
      pending_blank = 0;
    }
    out[n++] = (char)toupper(c);
  }
  out[n] = '\0';
  return 0;
}

int gdr_box_params_set(gdr_box_params *p, const char *name, const char *value, char *errbuf,
                       size_t errlen)
{
  char key[48];
  if (errbuf && errlen > 0) {
    errbuf[0] = '\0';
  }
  if (!p || !name) {
    return gdr_box_msg(errbuf, errlen, GDR_ERR_PARSE, "missing parameter name");
  }
  int i = normalise_name(name, key, sizeof key) == 0 ? gdr_params_index(box_spec, key) : -1;
  if (i < 0) {
    return gdr_box_msg(errbuf, errlen, GDR_ERR_PARSE, "unknown *BOX GIRDER parameter '%s'", name);
  }
  gdr_param_value v;
  char msg[512];
  if (gdr_param_parse(&box_spec[i], value, &v, msg, sizeof msg) != 0) {
    return gdr_box_msg(errbuf, errlen, GDR_ERR_PARSE, "%s", msg);
  }
  box_apply(i, &v, p);
  return 0;
}

/* The card's one optional data line: the span lengths of a continuous girder, each within
 * SPAN's limits; SPAN= and a data line together, or a second data line, are errors at the
 * line. Sets p->nspans, p->spans and p->span (their sum). */
static int read_spans(const gdr_deck *deck, const gdr_deck_card *c, int span_given,
                      gdr_box_params *p)
{
  if (c->ndata == 0) {
    return 0;
  }
  const gdr_deck_line *dl = &c->data[0];
  if (c->ndata > 1) {
    const gdr_deck_line *d2 = &c->data[1];
    return gdr_deck_error(deck, d2->file, d2->line, c->keyword,
                          "takes one data line (the span lengths, first to last), got a second "
                          "('%s%s'): its parameters all go on the keyword line",
                          d2->nfields > 0 ? d2->field[0] : "", d2->nfields > 1 ? ", ..." : "");
  }
  if (span_given) {
    return gdr_deck_error(deck, dl->file, dl->line, c->keyword,
                          "SPAN= and a data line of span lengths: give one or the other");
  }
  GDR_CALL(gdr_fields_check(deck, c, dl, 1, GDR_BOX_MAX_SPANS));
  double total = 0.0;
  for (int j = 0; j < dl->nfields; j++) {
    gdr_param_value v;
    char msg[512];
    if (gdr_param_parse(&box_spec[BP_SPAN], dl->field[j], &v, msg, sizeof msg) != 0) {
      return gdr_deck_error(deck, dl->file, dl->line, c->keyword, "span %d: %s", j + 1, msg);
    }
    p->spans[j] = v.real;
    total += v.real;
  }
  p->nspans = dl->nfields;
  p->span = total;
  return 0;
}

int gdr_box_params_from_card(const gdr_deck *deck, int card, gdr_box_params *p)
{
  GDR_CHECK(deck && p && card >= 0 && card < deck->ncards, GDR_ERR_ARG,
            "no deck, card or parameters");
  const gdr_deck_card *c = &deck->cards[card];
  /* the card with its parameter names spelt as the table spells them; a name that does not
   * fit the buffer cannot be in the table and stays as written for the message */
  gdr_deck_card named = *c;
  char names[GDR_DECK_MAXPARAM][48];
  for (int k = 0; k < c->nparams && k < GDR_DECK_MAXPARAM; k++) {
    if (normalise_name(c->param[k].name, names[k], sizeof names[k]) == 0) {
      named.param[k].name = names[k];
    }
  }
  gdr_param_value v[BP_COUNT];
  GDR_CALL(gdr_params_read(deck, &named, box_spec, v));
  *p = gdr_box_params_default();
  for (int i = 0; i < BP_COUNT; i++) {
    if (v[i].given) {
      box_apply(i, &v[i], p);
    }
  }
  GDR_CALL(read_spans(deck, c, v[BP_SPAN].given, p));
  char err[512];
  if (gdr_box_params_check(p, err, sizeof err) != 0) {
    return gdr_deck_error(deck, c->file, c->line, c->keyword, "%s", err);
  }
  p->src_file = c->file;
  p->src_line = c->line;
  return 0;
}

/* ------------------------------------------------------------------------------------------ */
/* a filled gdr_box_params against the table                                                   */

/* The shortest decimal text that reads back as v (a NaN or infinity gives text that
 * gdr_param_parse refuses, as a deck's would be). */
static void real_text(double v, char *buf, size_t len)
{
  for (int prec = 6; prec <= 17; prec++) {
    snprintf(buf, len, "%.*g", prec, v);
    double back = 0.0;
    if (gdr_parse_double(buf, &back) != 0 || back == v) {
      return;
    }
  }
}

/* Field i of p as a deck would write it, into buf. Returns 0, or 1 when the field holds its
 * "not given" value, which the table does not describe. */
static int field_text(const gdr_box_params *p, int i, char *buf, size_t len)
{
  const box_dst *d = &box_dst_table[i];
  const char *field = (const char *)p + d->off;
  const int split_given = p->n_cantilever != 0 || p->n_bay != 0 || p->n_web != 0;
  const int is_split = i == BP_N_CANTILEVER || i == BP_N_BAY || i == BP_N_WEB;
  switch (d->kind) {
  case DST_REAL:
    if (i == BP_SPAN && p->nspans > 0) {
      return 1; /* the sum of the spans, each checked on its own */
    }
    real_text(*(const double *)field, buf, len);
    return 0;
  case DST_INT:
    /* N CANTILEVER, N BAY, N WEB = 0: not given; NAROUND: follows from a given split */
    if ((is_split && *(const int *)field == 0) ||
        (i == BP_NAROUND && split_given && !p->naround_given)) {
      return 1;
    }
    snprintf(buf, len, "%d", *(const int *)field);
    return 0;
  case DST_WORD: {
    int w = *(const int *)field;
    /* the word of the value, or the number itself, which the word list refuses */
    const char *words = box_spec[i].words;
    for (int k = 0; words && *words; k++) {
      const char *bar = strchr(words, '|');
      int n = bar ? (int)(bar - words) : (int)strlen(words);
      if (k < (int)(sizeof d->value / sizeof d->value[0]) && w == d->value[k]) {
        snprintf(buf, len, "%.*s", n, words);
        return 0;
      }
      words = bar ? bar + 1 : words + n;
    }
    snprintf(buf, len, "%d", w);
    return 0;
  }
  case DST_NAME:
    snprintf(buf, len, "%s", field);
    return 0;
  default:
    if (p->t_diaphragm != 0.0) {
      real_text(p->t_diaphragm, buf, len);
    } else {
      snprintf(buf, len, "%s", p->diaphragms ? "YES" : "NO");
    }
    return 0;
  }
}

int gdr_box_params_check_limits(const gdr_box_params *p, char *errbuf, size_t errlen)
{
  if (p->diaphragms != 0 && p->diaphragms != 1) {
    return gdr_box_msg(errbuf, errlen, GDR_ERR_ARG, "diaphragms must be 0 or 1, got %d",
                       p->diaphragms);
  }
  for (int i = 0; i < BP_COUNT; i++) {
    char text[GDR_NAME_LEN + 32], msg[512];
    gdr_param_value v;
    if (field_text(p, i, text, sizeof text) == 0 &&
        gdr_param_parse(&box_spec[i], text, &v, msg, sizeof msg) != 0) {
      return gdr_box_msg(errbuf, errlen, GDR_ERR_ARG, "%s", msg);
    }
  }
  if (p->nspans < 0 || p->nspans > GDR_BOX_MAX_SPANS) {
    return gdr_box_msg(errbuf, errlen, GDR_ERR_ARG, "nspans must be 0 … %d, got %d",
                       GDR_BOX_MAX_SPANS, p->nspans);
  }
  for (int j = 0; j < p->nspans; j++) {
    char text[64], msg[512];
    gdr_param_value v;
    real_text(p->spans[j], text, sizeof text);
    if (gdr_param_parse(&box_spec[BP_SPAN], text, &v, msg, sizeof msg) != 0) {
      return gdr_box_msg(errbuf, errlen, GDR_ERR_ARG, "span %d: %s", j + 1, msg);
    }
  }
  return 0;
}

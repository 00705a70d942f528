/* vbi_deck.c — reads the VBI keywords of a deck (*BRIDGE BEAM, *VEHICLE, *ROAD, *TMD, *VBI,
 * *VBI SWEEP), computes VBI steps and sweeps (cases on gdr_threads_run workers), writes their
 * tables and prints their summaries, each apart (vbi_deck.h). km/h are converted here;
 * everything below is SI.
 *
 * Every card is read through its parameter table (gdr_params_read) and every data line field
 * through a table of the same kind (gdr_param_parse), so that a misspelt parameter, an empty
 * value, an extra field or a value outside the limits below is an error at file:line. */
#include "girder/vbi_deck.h"

#include <ctype.h>
#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "girder/box_girder.h"
#include "girder/csv.h"
#include "girder/dist.h"
#include "girder/error.h"
#include "girder/params.h"
#include "girder/progress.h"
#include "girder/section_props.h"
#include "girder/threads.h"
#include "girder/units.h"
#include "girder/vbi.h"
#include "girder/vbi_output.h"

#define XSTR(x) #x
#define STR(x) XSTR(x) /* a limit's macro as the keyword reference prints it */

/* ---------------------------------------------------------------- defaults and limits */

#define DEFAULT_DT 0.002      /* time step [s] */
#define DEFAULT_FREE 2.0      /* free vibration after the last axle leaves [s] */
#define DEFAULT_APPROACH 50.0 /* road driven before the span [m] */
#define DEFAULT_STATIONS 39   /* envelope stations (every L/40) */
#define DEFAULT_N1 0.01       /* ISO band [cycle/m] */
#define DEFAULT_N2 10.0
#define DEFAULT_SEED 1
#define DEFAULT_REALISATIONS 10
#define MAX_SWEEP_VALUES 64   /* values per sweep dimension */
#define MAX_SWEEP_SPEEDS 256  /* speeds of a SPEED, from, to, step line */

/* Limits of a meaningful problem, each generous by an order of magnitude or more and each a
 * deck error naming it (docs/vbi.md, "Limits"): values beyond them are typing errors or units
 * mixed up, and some would overflow (a 1e308 N force gave inf). */
#define SPAN_MIN 0.1          /* [m] laboratory beams are metres long */
#define SPAN_MAX 1e4          /* [m] five times the longest span built (2,023 m) */
#define EI_MIN 1              /* [N m2] a 50 x 5 mm aluminium strip has 36 N m2 */
#define EI_MAX 1e16           /* [N m2] stiffest decks are about 1e13-1e14 */
#define MU_MIN 0.1            /* [kg/m] a laboratory strip has about 0.7 kg/m */
#define MU_MAX 1e6            /* [kg/m] heaviest concrete boxes are some 100-200 t/m */
#define MASS_MIN 1e-3         /* [kg] lighter than the model vehicles of laboratory tests */
#define MASS_MAX 1e8          /* [kg] 100,000 t, seven times the heaviest load moved by road */
#define FORCE_MIN 1e-2        /* [N] about g MASS_MIN */
#define FORCE_MAX 1e9         /* [N] about g MASS_MAX */
#define INERTIA_MIN 1e-6      /* [kg m2] */
#define INERTIA_MAX 1e12      /* [kg m2] MASS_MAX at a radius of gyration of 100 m */
#define STIFF_MIN 1           /* [N/m] softer than any spring that carries a wheel */
#define STIFF_MAX 1e10        /* [N/m] ten times a steel wheel on a rail (about 1e9) */
#define DAMP_MAX 1e10         /* [N s/m] above the critical damping of MASS_MAX on STIFF_MAX */
#define TRACK_MIN 0.1         /* [m] a laboratory model vehicle's wheels */
#define TRACK_MAX 5           /* [m] wider than any road vehicle (2.55 m body in the EU) */
#define DIST_MAX 1e3          /* [m] axle and body positions: road trains are 54 m long */
#define SPEED_MAX 1000        /* [km/h] faster than anything that crosses a bridge */
#define TIME_MAX 86400        /* [s] entry times within a day of the time origin */
#define LATERAL_MAX 100       /* [m] lateral offset: wider than any deck */
#define ACCEL_MAX 50          /* [m/s2] five times what a tyre's grip allows */
#define DT_MIN 1e-6           /* [s] resolves 100 kHz, far above any mode of interest */
#define DT_MAX 1              /* [s] */
#define FREE_MAX 3600         /* [s] an hour of free vibration */
#define APPROACH_MAX 1e4      /* [m] 10 km of road before the span */
#define STATIONS_MAX 1000     /* [-] envelope stations */
#define TMD_MU_MAX 1          /* [-] a damper as heavy as the modal mass it tunes */
#define TMD_FREQ_MAX 1000     /* [Hz] */
#define TMD_ZETA_MAX 1        /* [-] critically damped */
#define GD0_MAX 1             /* [m3] twice the upper bound of ISO class H */
#define BAND_MIN 1e-3         /* [cycle/m] 1 km wavelength */
#define BAND_MAX 100          /* [cycle/m] 1 cm wavelength, far below a tyre's contact patch */
#define AMP_MAX 1             /* [m] sine amplitude */
#define WAVE_MIN 0.01         /* [m] sine wavelength */
#define WAVE_MAX 1e4          /* [m] */
#define SEED_MAX 9007199254740992.0 /* 2^53: every whole number up to it is a double */
#define FACTOR_MIN 0.01       /* [-] sweep mass factors */
#define FACTOR_MAX 100
#define HEADWAY_MAX 1e4       /* [m] */
#define MIN_CROSSING_STEPS 10 /* [-] time steps while a front axle crosses the span: fewer
                                   sample the moving load too coarsely for a DAF (typical decks
                                   take hundreds) */
#define MAX_SWEEP_CASES 100000  /* [-] a hundred times the 1,000 passages of the paper's sweep;
                                   each case keeps its row (some 2 kB) */

/* ---------------------------------------------------------------- keyword tables */

#define END_SPEC {NULL, 0, 0, 0, 0, NULL, NULL, NULL, NULL}
#define NOLIM 1, 0 /* min > max: no limits */
#define REAL_FIELD(name, flags, lo, hi, unit, doc)                                              \
  { name, GDR_PK_REAL, flags, lo, hi, NULL, unit, NULL, doc }

static const gdr_param_spec p_bridge_beam[] = {
    {"NAME", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL,
     "name of the beam, for BRIDGE= of *VBI, *VBI SWEEP and *PASSAGE"},
    {"SECTION", GDR_PK_WORD, 0, NOLIM, "BOX|BOX GIRDER|BOX_GIRDER", NULL, NULL,
     "span, EI and mass per length from the deck's one *BOX GIRDER card (modulus-weighted "
     "section, its BOX material as reference); without it the data line gives them"},
    END_SPEC};

#define F_ZETA                                                                                  \
  REAL_FIELD("damping ratio", GDR_PF_LT_MAX, 0, 1, "-", "modal damping ratio of every mode")
#define F_MODES                                                                                 \
  {"modes", GDR_PK_INT, 0, 1, GDR_BEAM_MAXMODES, NULL, "-", NULL, "number of modes kept"}

static const gdr_param_spec f_beam[] = {
    REAL_FIELD("span", 0, SPAN_MIN, SPAN_MAX, "m",
               "length L between the end supports (of a continuous beam: the sum of its spans)"),
    REAL_FIELD("EI", 0, EI_MIN, EI_MAX, "N m2", "bending stiffness"),
    REAL_FIELD("mass per length", 0, MU_MIN, MU_MAX, "kg/m", "mass per unit length mu"),
    F_ZETA, F_MODES, END_SPEC};

static const gdr_param_spec f_beam_box[] = {F_ZETA, F_MODES, END_SPEC};

/* every field of the optional second line of *BRIDGE BEAM: a continuous beam's spans */
static const gdr_param_spec f_span =
    REAL_FIELD("span length", 0, SPAN_MIN, SPAN_MAX, "m", "one span, first to last");

enum { VT_FORCE, VT_SPRUNG, VT_QUARTER, VT_TWO_AXLE, VT_SEMITRAILER };

static const gdr_param_spec p_vehicle[] = {
    {"NAME", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL,
     "name of the vehicle, for the data lines of *VBI and *PASSAGE and VEHICLE= of *VBI SWEEP"},
    {"TYPE", GDR_PK_WORD, GDR_PF_REQUIRED, NOLIM,
     "FORCE|SPRUNG MASS|QUARTER CAR|TWO AXLE|TRACTOR SEMITRAILER", NULL, NULL,
     "the model: a constant force, a mass on its tyre, the quarter car, a pitching body on two "
     "axles, or a tractor and semitrailer hinged at the kingpin"},
    {"TRACK", GDR_PK_REAL, 0, TRACK_MIN, TRACK_MAX, NULL, "m", NULL,
     "TWO AXLE, TRACTOR SEMITRAILER: the vehicle rolls, on two wheels an axle this far apart "
     "(centre to centre), each on its own wheel track of the road; the body lines then give "
     "each body's roll inertia, and the axle lines each wheel's suspension and tyre"},
    {"SPRING TRACK", GDR_PK_REAL, 0, TRACK_MIN, TRACK_MAX, NULL, "m", NULL,
     "with TRACK: distance between the suspension springs of an axle (default: TRACK)"},
    END_SPEC};

#define F_MASS(name, doc) REAL_FIELD(name, 0, MASS_MIN, MASS_MAX, "kg", doc)
#define F_STIFF(name, doc) REAL_FIELD(name, 0, STIFF_MIN, STIFF_MAX, "N/m", doc)
#define F_DAMP(name, doc) REAL_FIELD(name, 0, 0, DAMP_MAX, "N s/m", doc)
#define F_INERTIA REAL_FIELD("pitch inertia", 0, INERTIA_MIN, INERTIA_MAX, "kg m2", \
                             "pitch moment of inertia about the centre of gravity")
#define F_POS(name, doc) REAL_FIELD(name, 0, -DIST_MAX, DIST_MAX, "m", doc)
#define F_AXLE_AT REAL_FIELD("axle position", 0, 0, DIST_MAX, "m", \
                             "distance behind the front axle (axles front to rear)")
#define F_SUSPENSION                                                                            \
  F_MASS("unsprung mass", "axle and wheels"), F_STIFF("ks", "suspension stiffness"),           \
      F_DAMP("cs", "suspension damping"), F_STIFF("kt", "tyre stiffness"),                    \
      F_DAMP("ct", "tyre damping")

static const gdr_param_spec f_force[] = {
    REAL_FIELD("force", 0, FORCE_MIN, FORCE_MAX, "N", "constant downward force"), END_SPEC};
static const gdr_param_spec f_sprung[] = {
    F_MASS("mass", "the mass"), F_STIFF("stiffness", "its spring (the tyre)"),
    F_DAMP("damping", "its damper"), END_SPEC};
static const gdr_param_spec f_quarter[] = {
    F_MASS("sprung mass", "body"), F_MASS("unsprung mass", "axle and wheel"),
    F_STIFF("ks", "suspension stiffness"), F_DAMP("cs", "suspension damping"),
    F_STIFF("kt", "tyre stiffness"), F_DAMP("ct", "tyre damping"), END_SPEC};
static const gdr_param_spec f_body[] = {
    F_MASS("body mass", "sprung mass"), F_INERTIA,
    F_POS("CG", "centre of gravity behind the front axle"), END_SPEC};
static const gdr_param_spec f_tractor[] = {
    F_MASS("tractor mass", "sprung mass of the tractor"), F_INERTIA,
    F_POS("CG", "centre of gravity behind the steer axle"),
    F_POS("kingpin", "kingpin behind the steer axle"), END_SPEC};
static const gdr_param_spec f_trailer[] = {
    F_MASS("semitrailer mass", "sprung mass of the semitrailer"), F_INERTIA,
    F_POS("CG", "centre of gravity behind the steer axle"), END_SPEC};
static const gdr_param_spec f_axle_two[] = {F_AXLE_AT, F_SUSPENSION, END_SPEC};
#define F_BODY_ON                                                                               \
  {"body", GDR_PK_INT, 0, 1, 2, NULL, "-", NULL, "1: on the tractor, 2: on the semitrailer"}
static const gdr_param_spec f_axle_semi[] = {F_AXLE_AT, F_BODY_ON, F_SUSPENSION, END_SPEC};
/* TRACK=: the bodies' roll and each wheel's suspension */
#define F_ROLL                                                                                  \
  REAL_FIELD("roll inertia", 0, INERTIA_MIN, INERTIA_MAX, "kg m2",                             \
             "roll moment of inertia about the longitudinal axis through the CG"),              \
      F_POS("CG left", "centre of gravity to the left of the centre line (default 0)")
#define F_WHEELS                                                                                \
  F_MASS("unsprung mass", "axle and both wheels"),                                             \
      F_STIFF("ks", "suspension stiffness of the left wheel (per wheel)"),                    \
      F_DAMP("cs", "suspension damping of the left wheel"),                                    \
      F_STIFF("kt", "tyre stiffness of the left wheel"), F_DAMP("ct", "its tyre damping"),     \
      F_STIFF("ks right", "the right wheel's (default: the left's)"),                          \
      F_DAMP("cs right", "the right wheel's"), F_STIFF("kt right", "the right wheel's"),       \
      F_DAMP("ct right", "the right wheel's"),                                                 \
      REAL_FIELD("axle roll inertia", 0, 0, INERTIA_MAX, "kg m2",                              \
                 "about its centre (default: unsprung mass x track^2 / 4, the wheels' masses "  \
                 "at the wheels)")
static const gdr_param_spec f_body_roll[] = {
    F_MASS("body mass", "sprung mass"), F_INERTIA,
    F_POS("CG", "centre of gravity behind the front axle"), F_ROLL, END_SPEC};
static const gdr_param_spec f_tractor_roll[] = {
    F_MASS("tractor mass", "sprung mass of the tractor"), F_INERTIA,
    F_POS("CG", "centre of gravity behind the steer axle"),
    F_POS("kingpin", "kingpin behind the steer axle"), F_ROLL, END_SPEC};
static const gdr_param_spec f_trailer_roll[] = {
    F_MASS("semitrailer mass", "sprung mass of the semitrailer"), F_INERTIA,
    F_POS("CG", "centre of gravity behind the steer axle"), F_ROLL, END_SPEC};
static const gdr_param_spec f_axle_two_roll[] = {F_AXLE_AT, F_WHEELS, END_SPEC};
static const gdr_param_spec f_axle_semi_roll[] = {F_AXLE_AT, F_BODY_ON, F_WHEELS, END_SPEC};

enum { RT_ISO, RT_SMOOTH, RT_SINE, RT_PROFILE };

static const gdr_param_spec p_road[] = {
    {"NAME", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL,
     "name of the road, for ROAD= of *VBI and *PASSAGE"},
    {"TYPE", GDR_PK_WORD, 0, NOLIM, "ISO|SMOOTH|SINE", NULL, "ISO",
     "ISO: an ISO 8608 realisation (CLASS= or GD0=); SMOOTH: r = 0; SINE: r = a sin(2 pi x / "
     "wavelength); omit it with PROFILE="},
    {"CLASS", GDR_PK_WORD, 0, NOLIM, "A|B|C|D|E|F|G|H", NULL, NULL,
     "ISO 8608 class: G_d(n0) is its geometric mean, 16e-6 m3 (A) ... 262144e-6 m3 (H)"},
    REAL_FIELD("GD0", GDR_PF_GT_MIN, 0, GD0_MAX, "m3",
               "G_d(n0) at n0 = 0.1 cycle/m (instead of the class value)"),
    {"N1", GDR_PK_REAL, 0, BAND_MIN, BAND_MAX, NULL, "cycle/m", STR(DEFAULT_N1),
     "lowest spatial frequency of the realisation"},
    {"N2", GDR_PK_REAL, 0, BAND_MIN, BAND_MAX, NULL, "cycle/m", STR(DEFAULT_N2),
     "highest spatial frequency (> N1); the profile's spacing is 1 / (4 N2)"},
    {"SEED", GDR_PK_REAL, 0, 0, SEED_MAX, NULL, "-", STR(DEFAULT_SEED),
     "whole number seeding the phases (xoshiro256** through splitmix64)"},
    REAL_FIELD("AMPLITUDE", 0, -AMP_MAX, AMP_MAX, "m", "TYPE=SINE: amplitude a"),
    REAL_FIELD("WAVELENGTH", 0, WAVE_MIN, WAVE_MAX, "m", "TYPE=SINE: wavelength"),
    {"TRACK WIDTH", GDR_PK_REAL, 0, 0, TRACK_MAX, NULL, "m", NULL,
     "ISO: distance between the road's two wheel tracks, whose coherence is that of an "
     "isotropic surface (0: both tracks the same; default: the TRACK of the step's first "
     "vehicle that rolls); vehicles that roll run on them, planar ones on the left track"},
    {"PROFILE", GDR_PK_TEXT, 0, NOLIM, NULL, NULL, NULL,
     "a measured profile: CSV file of x_m,z_m, relative to the deck's folder"},
    END_SPEC};

static const gdr_param_spec p_tmd[] = {
    {"NAME", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL,
     "name of the damper, for TMD= of *VBI and *VBI SWEEP"},
    END_SPEC};

static const gdr_param_spec f_tmd[] = {
    REAL_FIELD("position", GDR_PF_GT_MIN | GDR_PF_LT_MAX, 0, SPAN_MAX, "m",
               "attachment point, inside the span"),
    REAL_FIELD("mass ratio", GDR_PF_GT_MIN, 0, TMD_MU_MAX, "-",
               "damper mass over the modal mass mu L / 2 of its mode"),
    {"mode", GDR_PK_INT, 0, 1, GDR_BEAM_MAXMODES, NULL, "-", "1", "mode it is tuned to"},
    REAL_FIELD("frequency", 0, -INFINITY, TMD_FREQ_MAX, "Hz",
               "its frequency; omitted or <= 0: Den Hartog's f_i / (1 + mu)"),
    REAL_FIELD("damping ratio", 0, -INFINITY, TMD_ZETA_MAX, "-",
               "referred to its own frequency; omitted or < 0: Den Hartog's optimum"),
    END_SPEC};

/* the parameters *VBI and *VBI SWEEP share */
#define STEP_COMMON_PARAMS                                                                     \
  {"BRIDGE", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL, "a *BRIDGE BEAM"},          \
      {"DT", GDR_PK_REAL, 0, DT_MIN, DT_MAX, NULL, "s", STR(DEFAULT_DT),                        \
       "time step: a run takes at most " STR(GDR_VBI_MAX_STEPS) " steps, and at least " STR(     \
           MIN_CROSSING_STEPS) " while a front axle crosses the span"},                          \
      {"FREE", GDR_PK_REAL, 0, 0, FREE_MAX, NULL, "s", STR(DEFAULT_FREE),                       \
       "free vibration after the last axle leaves the span"},                                  \
      {"APPROACH", GDR_PK_REAL, 0, 0, APPROACH_MAX, NULL, "m", STR(DEFAULT_APPROACH),           \
       "road driven before the span (vehicles start in equilibrium on it)"},                   \
      {"TMD", GDR_PK_NAME, 0, NOLIM, NULL, NULL, NULL, "a *TMD on the bridge"}

static const gdr_param_spec p_vbi[] = {
    STEP_COMMON_PARAMS,
    {"ROAD", GDR_PK_NAME, 0, NOLIM, NULL, NULL, "smooth", "a *ROAD"},
    {"STATIONS", GDR_PK_INT, 0, 0, STATIONS_MAX, NULL, "-", STR(DEFAULT_STATIONS),
     "span stations for the maxima over the span (39: every L/40; 0: midspan only)"},
    END_SPEC};

static const gdr_param_spec f_traffic[] = {
    {"vehicle", GDR_PK_NAME, 0, NOLIM, NULL, NULL, NULL, "a *VEHICLE"},
    REAL_FIELD("speed", GDR_PF_GT_MIN, 0, SPEED_MAX, "km/h", "speed entering the span"),
    REAL_FIELD("entry time", 0, -TIME_MAX, TIME_MAX, "s", "time the front axle reaches x = 0"),
    REAL_FIELD("lateral offset", 0, -LATERAL_MAX, LATERAL_MAX, "m",
               "kept for the shell superposition; the beam ignores it"),
    REAL_FIELD("acceleration", 0, -ACCEL_MAX, ACCEL_MAX, "m/s2",
               "from the span entry on (negative: braking)"),
    END_SPEC};

static const gdr_param_spec p_vbi_sweep[] = {
    STEP_COMMON_PARAMS,
    {"VEHICLE", GDR_PK_NAME, GDR_PF_REQUIRED, NOLIM, NULL, NULL, NULL, "the *VEHICLE swept"},
    {"REALISATIONS", GDR_PK_INT, 0, 1, 1024, NULL, "-", STR(DEFAULT_REALISATIONS),
     "road realisations per group (1 when every class is SMOOTH)"},
    {"SEED", GDR_PK_REAL, 0, 0, SEED_MAX, NULL, "-", STR(DEFAULT_SEED),
     "whole number: realisation r uses seed SEED + r"},
    {"VEHICLES", GDR_PK_INT, 0, 1, GDR_VBI_MAXCONTACT - 1, NULL, "-", "1",
     "convoy of that many vehicles (needs a HEADWAY line)"},
    END_SPEC};

/* the first field of a *VBI SWEEP data line and the values after it */
enum { SW_SPEED, SW_CLASS, SW_MASS, SW_DAMPING, SW_HEADWAY };
static const gdr_param_spec s_key = {"quantity", GDR_PK_WORD, 0, NOLIM,
                                     "SPEED|CLASS|MASS|DAMPING|HEADWAY", NULL, NULL,
                                     "what the line sweeps"};
static const gdr_param_spec s_values[] = {
    REAL_FIELD("speed", GDR_PF_GT_MIN, 0, SPEED_MAX, "km/h", "speeds: from, to, step or one"),
    {"class", GDR_PK_WORD, 0, NOLIM, "A|B|C|D|E|F|G|H|SMOOTH", NULL, NULL,
     "ISO 8608 classes or SMOOTH"},
    REAL_FIELD("mass factor", 0, FACTOR_MIN, FACTOR_MAX, "-",
               "vehicle masses and static loads scaled, stiffnesses kept"),
    REAL_FIELD("damping ratio", GDR_PF_LT_MAX, 0, 1, "-", "bridge damping ratios"),
    REAL_FIELD("headway", GDR_PF_GT_MIN, 0, HEADWAY_MAX, "m",
               "convoy headway, front axle to front axle"),
};

static const gdr_keyword_spec keyword_specs[] = {
    {"BRIDGE BEAM", GDR_KW_MODEL, 0, p_bridge_beam,
     "one line: span [m] (" STR(SPAN_MIN) " ... " STR(SPAN_MAX) "), EI [N m2] (" STR(EI_MIN)
     " ... " STR(EI_MAX) "), mass per length [kg/m] (" STR(MU_MIN) " ... " STR(MU_MAX)
     "), damping ratio [-] (0 <= zeta < 1, every mode), number of modes (1 ... " STR(
         GDR_BEAM_MAXMODES) "); with SECTION=BOX: damping ratio, number of modes. A second "
     "line makes the beam continuous: the lengths of its 2 ... " STR(GDR_BEAM_MAXSPANS)
     " spans [m], first to last, adding up to the span of the first line (the *BOX GIRDER's "
     "SPAN with SECTION=BOX)",
     "Euler-Bernoulli beam in modal coordinates, simply supported or continuous over pinned "
     "supports (the bridge of VBI steps)"},
    {"VEHICLE", GDR_KW_MODEL, 0, p_vehicle,
     "by TYPE, one line unless said: FORCE: force [N] (" STR(FORCE_MIN) " ... " STR(FORCE_MAX)
     "); SPRUNG MASS: mass [kg], stiffness [N/m], damping [N s/m]; QUARTER CAR: sprung mass, "
     "unsprung mass [kg], ks [N/m], cs [N s/m], kt [N/m], ct [N s/m]; TWO AXLE: body mass [kg], "
     "pitch inertia [kg m2], CG behind the front axle [m], then 2 axle lines: position behind "
     "the front axle [m], unsprung mass, ks, cs, kt, ct; TRACTOR SEMITRAILER: tractor mass, "
     "pitch inertia, CG, kingpin behind the steer axle [m], then the semitrailer's mass, "
     "pitch inertia, CG, then 2 ... " STR(GDR_VEH_MAXAXLE) " axle lines: position, body (1 "
     "tractor, 2 semitrailer), unsprung mass, ks, cs, kt, ct. Masses " STR(MASS_MIN) " ... " STR(
         MASS_MAX) " kg, pitch inertias " STR(INERTIA_MIN) " ... " STR(INERTIA_MAX)
     " kg m2, stiffnesses " STR(STIFF_MIN) " ... " STR(STIFF_MAX) " N/m, dampings 0 ... " STR(
         DAMP_MAX) " N s/m, CG and kingpin within +-" STR(DIST_MAX) " m, axle positions 0 "
     "... " STR(DIST_MAX) " m. With TRACK= (a vehicle that rolls) each body line ends with "
     "its roll inertia [kg m2] and optionally its CG to the left of the centre line [m], and "
     "each axle line's ks, cs, kt, ct are its left wheel's, optionally followed by the right "
     "wheel's ks, cs, kt, ct (default: the left's) and the axle's roll inertia [kg m2]",
     "a vehicle model: force, sprung mass, quarter car or pitching rigid bodies on axles"},
    {"ROAD", GDR_KW_MODEL, 0, p_road, NULL,
     "road profile under the wheels: smooth, sine, ISO 8608 realisation or measured "
     "(TYPE=SMOOTH takes no other parameter, TYPE=SINE AMPLITUDE and WAVELENGTH, ISO CLASS or "
     "GD0 with N1, N2, SEED, PROFILE= nothing else)"},
    {"TMD", GDR_KW_MODEL, 0, p_tmd,
     "one line: position [m] (inside the span), mass ratio [-] (0 < mu <= " STR(TMD_MU_MAX)
     ")[, mode (1 ... " STR(GDR_BEAM_MAXMODES) ")[, frequency [Hz] (<= " STR(TMD_FREQ_MAX)
     "; <= 0: Den Hartog)[, damping ratio [-] (<= " STR(TMD_ZETA_MAX) "; < 0: Den Hartog)]]]",
     "tuned mass damper on the bridge (Den Hartog tuning by default)"},
    {"VBI", GDR_KW_PROCEDURE, 0, p_vbi,
     "1 ... " STR(GDR_VBI_MAXCONTACT) " lines (at most " STR(GDR_VBI_MAXCONTACT)
     " axles and TMDs in all): vehicle, speed [km/h] (0 < v <= " STR(SPEED_MAX)
     "), entry time [s] (|t| <= " STR(TIME_MAX) ")[, lateral offset [m] (|y| <= " STR(
         LATERAL_MAX) ")[, acceleration [m/s2] (|a| <= " STR(ACCEL_MAX) ")]]",
     "vehicles crossing the modal beam: history, maxima and DAFs"},
    {"VBI SWEEP", GDR_KW_PROCEDURE, 0, p_vbi_sweep,
     "one line each, SPEED required: SPEED, from, to, step [km/h] (or SPEED, v; 0 < v <= " STR(
         SPEED_MAX) ", at most " STR(MAX_SWEEP_SPEEDS) " speeds); CLASS, A ... H or SMOOTH; "
     "MASS, factors [-] (" STR(FACTOR_MIN) " ... " STR(FACTOR_MAX) "); DAMPING, ratios [-] "
     "(0 <= zeta < 1); HEADWAY, headways [m] (0 < h <= " STR(HEADWAY_MAX) "); at most " STR(
         MAX_SWEEP_VALUES) " values a line and " STR(MAX_SWEEP_CASES) " cases in all",
     "every combination of speeds, road classes, mass factors, damping ratios and headways, "
     "over road realisations"},
    {NULL, 0, 0, NULL, NULL, NULL},
};

const gdr_keyword_spec *gdr_vbi_keyword_specs(void) { return keyword_specs; }

static const char *const keywords[] = {"BRIDGE BEAM", "VEHICLE", "ROAD", "TMD", "VBI",
                                       "VBI SWEEP", NULL};

const char *const *gdr_vbi_keywords(void) { return keywords; }

int gdr_vbi_is_step_keyword(const char *kw)
{
  return kw && (strcmp(kw, "VBI") == 0 || strcmp(kw, "VBI SWEEP") == 0);
}

/* ---------------------------------------------------------------- reading cards */

typedef struct road_spec {
  char name[GDR_NAME_LEN];
  int type;          /* enum gdr_road_type */
  char cls;          /* ISO class or 0 */
  double gd0;        /* [m^3] */
  double n1, n2;     /* [cycle/m] */
  unsigned long long seed;
  double amp, wl;    /* SINE [m] */
  char path[1024];   /* PROFILE, resolved */
  double track_width; /* ISO: TRACK WIDTH [m], < 0: the step's (its first rolling vehicle's) */
  int card;          /* the *ROAD card */
} road_spec;

typedef struct tmd_spec {
  char name[GDR_NAME_LEN];
  double x, mu, f, zeta; /* [m], [-], [Hz] (<= 0: Den Hartog), [-] (< 0: Den Hartog) */
  int mode;
  int file, line;
} tmd_spec;

typedef struct defs {
  int nbeam, nveh, nroad, ntmd;
  char (*beam_name)[GDR_NAME_LEN];
  gdr_beam *beam;
  gdr_vehicle *veh;
  road_spec *road;
  tmd_spec *tmd;
} defs;

static void defs_free(defs *d)
{
  free(d->beam_name);
  free(d->beam);
  free(d->veh);
  free(d->road);
  free(d->tmd);
  memset(d, 0, sizeof *d);
}

/* the table of keyword kw (upper case, no '*'), NULL for a keyword of another module */
static const gdr_keyword_spec *keyword_spec(const char *kw)
{
  for (int i = 0; keyword_specs[i].name; i++) {
    if (strcmp(keyword_specs[i].name, kw) == 0) {
      return &keyword_specs[i];
    }
  }
  return NULL;
}

#define MAX_TABLE 16 /* entries of the longest parameter or field table */

/* a card's parameters as read against its keyword's table */
typedef struct card_params {
  const gdr_param_spec *spec;
  gdr_param_value v[MAX_TABLE];
} card_params;

static int card_read(const gdr_deck *d, const gdr_deck_card *c, card_params *p)
{
  const gdr_keyword_spec *k = keyword_spec(c->keyword);
  GDR_CHECK(k && gdr_params_count(k->params) <= MAX_TABLE, GDR_ERR_ARG,
            "*%s: no parameter table", c->keyword);
  p->spec = k->params;
  GDR_CALL(gdr_params_read(d, c, k->params, p->v));
  return 0;
}

/* what the card gave for parameter name of its table */
static const gdr_param_value *param(const card_params *p, const char *name)
{
  static const gdr_param_value none = {0, 0.0, -1, NULL};
  int i = gdr_params_index(p->spec, name);
  return i >= 0 ? &p->v[i] : &none;
}

static double param_real(const card_params *p, const char *name, double def)
{
  const gdr_param_value *v = param(p, name);
  return v->given ? v->real : def;
}

/* parameter name as a whole number (SEED=), def when absent */
static int param_whole(const gdr_deck *d, const gdr_deck_card *c, const card_params *p,
                       const char *name, double def, unsigned long long *out)
{
  double v = param_real(p, name, def);
  if (v != floor(v)) {
    return gdr_deck_error(d, c->file, c->line, c->keyword, "%s: expected a whole number, got '%s'",
                          name, param(p, name)->text);
  }
  *out = (unsigned long long)v;
  return 0;
}

/* the card has min ... max data lines (what: the lines it takes, for the message) */
static int lines_check(const gdr_deck *d, const gdr_deck_card *c, int min, int max,
                       const char *what)
{
  if (c->ndata < min) {
    return gdr_deck_error(d, c->file, c->line, c->keyword, "expected %s, got %d data line%s", what,
                          c->ndata, c->ndata == 1 ? "" : "s");
  }
  if (c->ndata > max) {
    const gdr_deck_line *dl = &c->data[max];
    return gdr_deck_error(d, dl->file, dl->line, c->keyword,
                          "expected %s, got %d data line%s (extra: '%s')", what, c->ndata,
                          c->ndata == 1 ? "" : "s", dl->nfields > 0 ? dl->field[0] : "");
  }
  return 0;
}


/* data line dl against the field table f: at least nreq fields, at most the table's; v[k] for
 * each field of the table (given 0 past the line's end) */
static int line_read(const gdr_deck *d, const gdr_deck_card *c, const gdr_deck_line *dl,
                     const gdr_param_spec *f, int nreq, gdr_param_value *v)
{
  const int n = gdr_params_count(f);
  GDR_CALL(gdr_fields_check(d, c, dl, nreq, n));
  for (int k = 0; k < n; k++) {
    memset(&v[k], 0, sizeof v[k]);
    v[k].integer = -1;
    if (k < dl->nfields) {
      GDR_CALL(gdr_field_read(d, c, dl, k, &f[k], &v[k]));
    }
  }
  return 0;
}

/* line_read for numbers: x[k] for the fields given, the caller's defaults kept for the others */
static int line_numbers(const gdr_deck *d, const gdr_deck_card *c, const gdr_deck_line *dl,
                        const gdr_param_spec *f, int nreq, double *x)
{
  gdr_param_value v[MAX_TABLE];
  GDR_CHECK(gdr_params_count(f) <= MAX_TABLE, GDR_ERR_ARG, "*%s: field table too long",
            c->keyword);
  GDR_CALL(line_read(d, c, dl, f, nreq, v));
  for (int k = 0; f[k].name; k++) {
    if (v[k].given) {
      x[k] = v[k].real;
    }
  }
  return 0;
}

/* 1 if a failure named at a card keeps its status: numerical ones (the command line exits 2
 * for them) and a lack of memory; the others are deck errors */
static int keeps_status(int rc)
{
  return rc == GDR_ERR_NUMERIC || rc == GDR_ERR_SINGULAR || rc == GDR_ERR_NOT_CONVERGED ||
         rc == GDR_ERR_NOMEM;
}

/* a failure rc of a computation started from card c, named at file:line */
static int at_line(const gdr_deck *d, const gdr_deck_card *c, int file, int line, int rc)
{
  if (rc >= 0) {
    return rc;
  }
  char msg[GDR_ERROR_LEN];
  snprintf(msg, sizeof msg, "%s", gdr_error_last());
  gdr_error_clear(); /* the message once, where it belongs in the deck */
  int e = gdr_deck_error(d, file, line, c->keyword, "%s", msg);
  return keeps_status(rc) ? rc : e;
}

/* ---------------------------------------------------------------- definitions */

/* The body lines of a TWO AXLE (one body) or TRACTOR SEMITRAILER (two) into bodies, the
 * kingpin, and with roll (r not NULL) each body's roll inertia and lateral CG. */
static int parse_bodies(const gdr_deck *d, const gdr_deck_card *c, int semi, gdr_body_spec *bodies,
                        double *kingpin, gdr_roll_spec *r)
{
  for (int b = 0; b < (semi ? 2 : 1); b++) {
    const gdr_param_spec *f = b == 1  ? (r ? f_trailer_roll : f_trailer)
                              : semi ? (r ? f_tractor_roll : f_tractor)
                                     : (r ? f_body_roll : f_body);
    int nbase = b == 0 && semi ? 4 : 3;
    double x[6] = {0};
    GDR_CALL(line_numbers(d, c, &c->data[b], f, nbase + (r ? 1 : 0), x));
    bodies[b] = (gdr_body_spec){x[0], x[1], x[2]};
    if (b == 0 && semi) {
      *kingpin = x[3];
    }
    if (r) {
      r->roll_inertia[b] = x[nbase];
      r->cg_lateral[b] = x[nbase + 1];
    }
  }
  return 0;
}

/* Axle line a (al) into ax, and with roll (r not NULL) the right wheel's values (default the
 * left's) and the axle's roll inertia (0: the default). */
static int parse_axle(const gdr_deck *d, const gdr_deck_card *c, const gdr_deck_line *al,
                      int semi, int a, gdr_axle_spec *ax, gdr_roll_spec *r)
{
  const int o = semi ? 1 : 0; /* the body field */
  double x[12] = {0};
  for (int k = 0; k < 12; k++) {
    x[k] = NAN;
  }
  const gdr_param_spec *f = semi ? (r ? f_axle_semi_roll : f_axle_semi)
                                 : (r ? f_axle_two_roll : f_axle_two);
  GDR_CALL(line_numbers(d, c, al, f, 6 + o, x));
  *ax = (gdr_axle_spec){x[0], semi ? (int)x[1] - 1 : 0, x[1 + o], x[2 + o], x[3 + o], x[4 + o],
                        x[5 + o]};
  if (r) {
    for (int k = 0; k < 4; k++) {
      r->right[a][k] = isnan(x[6 + o + k]) ? x[2 + o + k] : x[6 + o + k];
    }
    r->axle_roll[a] = isnan(x[10 + o]) ? 0.0 : x[10 + o];
  }
  return 0;
}

/* TWO AXLE (one body on two axles) or TRACTOR SEMITRAILER (two bodies on 2 ... 8 axles); with
 * TRACK= (track > 0) rolling on two wheels an axle */
static int parse_rigid(const gdr_deck *d, const gdr_deck_card *c, const char *name, int semi,
                       double track, double spring_track, gdr_vehicle *v)
{
  const int nbody = semi ? 2 : 1;
  if (semi) {
    GDR_CALL(lines_check(d, c, 4, 2 + GDR_VEH_MAXAXLE,
                         "a tractor line, a semitrailer line and 2 ... " STR(
                             GDR_VEH_MAXAXLE) " axle lines"));
  } else {
    GDR_CALL(lines_check(d, c, 3, 3, "a body line and 2 axle lines"));
  }
  gdr_body_spec bodies[2];
  double kingpin = 0.0;
  gdr_roll_spec roll = {.track = track, .spring_track = spring_track};
  gdr_roll_spec *r = track > 0.0 ? &roll : NULL;
  GDR_CALL(parse_bodies(d, c, semi, bodies, &kingpin, r));
  const int na = c->ndata - nbody;
  gdr_axle_spec ax[GDR_VEH_MAXAXLE];
  for (int a = 0; a < na; a++) {
    GDR_CALL(parse_axle(d, c, &c->data[nbody + a], semi, a, &ax[a], r));
  }
  int rc = r ? gdr_vehicle_rigid_bodies_roll(name, nbody, bodies, kingpin, na, ax, r, v)
             : gdr_vehicle_rigid_bodies(name, nbody, bodies, kingpin, na, ax, v);
  return at_line(d, c, c->file, c->line, rc);
}

static int parse_vehicle(const gdr_deck *d, const gdr_deck_card *c, gdr_vehicle *v)
{
  card_params p;
  GDR_CALL(card_read(d, c, &p));
  char name[GDR_NAME_LEN];
  gdr_deck_upper_copy(name, sizeof name, param(&p, "NAME")->text);
  const int type = param(&p, "TYPE")->integer;
  const double track = param_real(&p, "TRACK", 0.0);
  if (param(&p, "SPRING TRACK")->given && !(track > 0.0)) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "vehicle %s: SPRING TRACK= without TRACK= (a planar vehicle has no "
                          "springs side by side)", name);
  }
  if (type == VT_TWO_AXLE || type == VT_SEMITRAILER) {
    return parse_rigid(d, c, name, type == VT_SEMITRAILER, track,
                       param_real(&p, "SPRING TRACK", track), v);
  }
  if (track > 0.0 || param(&p, "SPRING TRACK")->given) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "vehicle %s: TRACK= and SPRING TRACK= are for TYPE=TWO AXLE and "
                          "TRACTOR SEMITRAILER (a vehicle with axles to roll on)", name);
  }

  GDR_CALL(lines_check(d, c, 1, 1, "one data line"));
  const gdr_deck_line *dl = &c->data[0];
  double x[6] = {0};
  int rc;
  if (type == VT_FORCE) {
    GDR_CALL(line_numbers(d, c, dl, f_force, 1, x));
    rc = gdr_vehicle_force(name, x[0], v);
  } else if (type == VT_SPRUNG) {
    GDR_CALL(line_numbers(d, c, dl, f_sprung, 3, x));
    rc = gdr_vehicle_sprung_mass(name, x[0], x[1], x[2], v);
  } else {
    GDR_CALL(line_numbers(d, c, dl, f_quarter, 6, x));
    rc = gdr_vehicle_quarter_car(name, x[0], x[1], x[2], x[3], x[4], x[5], v);
  }
  return at_line(d, c, dl->file, dl->line, rc);
}

int gdr_vbi_deck_vehicle(const gdr_deck *deck, int card, gdr_vehicle *v)
{
  return parse_vehicle(deck, &deck->cards[card], v);
}

/* the parameters each form of *ROAD takes: one given for another form would be ignored */
static const char *const road_iso[] = {"NAME", "TYPE",  "CLASS",       "GD0",
                                       "N1",   "N2",    "SEED",        "TRACK WIDTH",
                                       NULL};
static const char *const road_smooth[] = {"NAME", "TYPE", NULL};
static const char *const road_sine[] = {"NAME", "TYPE", "AMPLITUDE", "WAVELENGTH", NULL};
static const char *const road_profile[] = {"NAME", "PROFILE", NULL};

/* every parameter the card gave belongs to its form (form: the form's name) */
static int form_check(const gdr_deck *d, const gdr_deck_card *c, const card_params *p,
                      const char *const *allowed, const char *form)
{
  for (int i = 0; p->spec[i].name; i++) {
    int ok = !p->v[i].given;
    for (int k = 0; allowed[k] && !ok; k++) {
      ok = strcmp(allowed[k], p->spec[i].name) == 0;
    }
    if (!ok) {
      return gdr_deck_error(d, c->file, c->line, c->keyword, "%s does not apply to %s",
                            p->spec[i].name, form);
    }
  }
  return 0;
}

/* the ISO 8608 form: CLASS= or GD0=, band and seed */
static int road_iso_params(const gdr_deck *d, const gdr_deck_card *c, const card_params *p,
                           road_spec *r)
{
  r->type = GDR_ROAD_ISO;
  GDR_CALL(param_whole(d, c, p, "SEED", DEFAULT_SEED, &r->seed));
  r->track_width = param_real(p, "TRACK WIDTH", -1.0);
  r->n1 = param_real(p, "N1", DEFAULT_N1);
  r->n2 = param_real(p, "N2", DEFAULT_N2);
  const gdr_param_value *cls = param(p, "CLASS");
  if (cls->given) {
    r->cls = (char)('A' + cls->integer);
    r->gd0 = gdr_iso_class_gd0(r->cls);
  }
  r->gd0 = param_real(p, "GD0", r->gd0);
  if (!(r->gd0 > 0.0)) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "road %s: expected CLASS=A..H or GD0= [m3] (or TYPE=SMOOTH, TYPE=SINE, "
                          "PROFILE=)",
                          r->name);
  }
  if (!(r->n2 > r->n1)) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "road %s: band needs N1 < N2 [cycle/m], got %g, %g", r->name, r->n1,
                          r->n2);
  }
  return 0;
}

static int parse_road(const gdr_deck *d, int card, road_spec *r)
{
  static const struct {
    const char *const *allowed;
    const char *name;
  } forms[] = {[RT_ISO] = {road_iso, "an ISO 8608 road"},
               [RT_SMOOTH] = {road_smooth, "TYPE=SMOOTH"},
               [RT_SINE] = {road_sine, "TYPE=SINE"},
               [RT_PROFILE] = {road_profile, "a measured profile (PROFILE=)"}};
  const gdr_deck_card *c = &d->cards[card];
  memset(r, 0, sizeof *r);
  r->card = card;
  card_params p;
  GDR_CALL(card_read(d, c, &p));
  GDR_CALL(lines_check(d, c, 0, 0, "no data lines"));
  gdr_deck_upper_copy(r->name, sizeof r->name, param(&p, "NAME")->text);
  const gdr_param_value *type = param(&p, "TYPE");
  const int form = type->given                   ? type->integer
                   : param(&p, "PROFILE")->given ? RT_PROFILE
                                                 : RT_ISO;
  GDR_CALL(form_check(d, c, &p, forms[form].allowed, forms[form].name));
  if (form == RT_SMOOTH) {
    r->type = GDR_ROAD_SMOOTH;
    return 0;
  }
  if (form == RT_SINE) {
    r->type = GDR_ROAD_SINE;
    if (!param(&p, "AMPLITUDE")->given || !param(&p, "WAVELENGTH")->given) {
      return gdr_deck_error(d, c->file, c->line, c->keyword,
                            "road %s: TYPE=SINE needs AMPLITUDE= [m] and WAVELENGTH= [m]",
                            r->name);
    }
    r->amp = param_real(&p, "AMPLITUDE", 0.0);
    r->wl = param_real(&p, "WAVELENGTH", 0.0);
    return 0;
  }
  if (form == RT_PROFILE) {
    r->type = GDR_ROAD_PROFILE;
    const char *prof = param(&p, "PROFILE")->text;
    const char *base = d->files[c->file];
    const char *slash = strrchr(base, '/');
    if (prof[0] == '/' || !slash) {
      snprintf(r->path, sizeof r->path, "%s", prof);
    } else {
      snprintf(r->path, sizeof r->path, "%.*s/%s", (int)(slash - base), base, prof);
    }
    return 0;
  }
  return road_iso_params(d, c, &p, r);
}

/* The spans of a continuous beam, the second data line of *BRIDGE BEAM: 2 ... GDR_BEAM_MAXSPANS
 * lengths within the span limits that add up to the beam's length L (the first line's span): a
 * sum that differs is a typing error in one of them. */
static int parse_spans(const gdr_deck *d, const gdr_deck_card *c, const gdr_deck_line *dl,
                       double L, double *spans, int *n)
{
  if (dl->nfields < 2 || dl->nfields > GDR_BEAM_MAXSPANS) {
    return gdr_deck_error(d, dl->file, dl->line, c->keyword,
                          "the spans of a continuous beam: expected 2 ... %d lengths [m], got %d",
                          GDR_BEAM_MAXSPANS, dl->nfields);
  }
  double sum = 0.0;
  for (int k = 0; k < dl->nfields; k++) {
    gdr_param_value v;
    GDR_CALL(gdr_field_read(d, c, dl, k, &f_span, &v));
    spans[k] = v.real;
    sum += v.real;
  }
  if (!(fabs(sum - L) <= 1e-9 * L)) {
    return gdr_deck_error(d, dl->file, dl->line, c->keyword,
                          "the spans add up to %.10g m, the beam's length (the span of the first "
                          "line, or the *BOX GIRDER's SPAN) is %.10g m",
                          sum, L);
  }
  *n = dl->nfields;
  return 0;
}

/* The beam of a *BRIDGE BEAM card of length L from its properties: simply supported, or
 * continuous over the spans of its second data line. */
static int beam_make(const gdr_deck *d, const gdr_deck_card *c, double L, double EI, double mu,
                     double zeta, int nmodes, gdr_beam *b)
{
  const gdr_deck_line *dl = &c->data[0];
  if (c->ndata < 2) {
    return at_line(d, c, dl->file, dl->line, gdr_beam_init(L, EI, mu, zeta, nmodes, b));
  }
  double spans[GDR_BEAM_MAXSPANS];
  int n = 0;
  GDR_CALL(parse_spans(d, c, &c->data[1], L, spans, &n));
  return at_line(d, c, c->data[1].file, c->data[1].line,
                 gdr_beam_init_continuous(n, spans, EI, mu, zeta, nmodes, b));
}

/* *BRIDGE BEAM, SECTION=BOX: span, EI (modulus-weighted, BOX material as reference) and mass
 * per length of the deck's one *BOX GIRDER card (section_props.h); the data line gives the
 * damping ratio and the number of modes. */
static int beam_from_box(const gdr_deck *d, const gdr_deck_card *c, gdr_beam *b)
{
  int nbox = 0, first = -1;
  for (int i = 0; i < d->ncards; i++) {
    if (strcmp(d->cards[i].keyword, "BOX GIRDER") == 0) {
      first = first < 0 ? i : first;
      nbox++;
    }
  }
  if (nbox != 1) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "SECTION=BOX needs exactly one *BOX GIRDER card in the deck, found %d",
                          nbox);
  }
  const gdr_deck_card *bc = &d->cards[first];
  gdr_box_params bp;
  GDR_CALL(gdr_box_params_from_card(d, first, &bp)); /* its data line of spans too */
  if (bp.nspans > 1) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "SECTION=BOX: the *BOX GIRDER at %s:%d is continuous over %d spans, "
                          "the modal beam is simply supported over one: give span, EI and mass "
                          "per length on the data line",
                          d->files[bc->file], bc->line, bp.nspans);
  }
  GDR_CALL(lines_check(d, c, 1, 2,
                       "a data line: damping ratio, number of modes, and a second with the spans "
                       "of a continuous beam"));
  const gdr_deck_line *dl = &c->data[0];
  double x[2];
  GDR_CALL(line_numbers(d, c, dl, f_beam_box, 2, x));
  gdr_section_props sp;
  GDR_CALL(at_line(d, c, bc->file, bc->line, gdr_box_section_props(&bp, &sp)));
  return beam_make(d, c, bp.span, sp.EIyy, sp.mass_per_length, x[0], (int)x[1], b);
}

/* *BRIDGE BEAM: span, EI, mass per length, damping ratio, modes; or SECTION=BOX */
static int parse_beam(const gdr_deck *d, const gdr_deck_card *c, char *name, gdr_beam *b)
{
  card_params p;
  GDR_CALL(card_read(d, c, &p));
  gdr_deck_upper_copy(name, GDR_NAME_LEN, param(&p, "NAME")->text);
  if (param(&p, "SECTION")->given) {
    return beam_from_box(d, c, b);
  }
  GDR_CALL(lines_check(d, c, 1, 2,
                       "a data line: span [m], EI [N m2], mass [kg/m], damping ratio, modes, and a "
                       "second with the spans of a continuous beam"));
  const gdr_deck_line *dl = &c->data[0];
  double x[5];
  GDR_CALL(line_numbers(d, c, dl, f_beam, 5, x));
  return beam_make(d, c, x[0], x[1], x[2], x[3], (int)x[4], b);
}

/* *TMD: position [m], mass ratio [, mode [, frequency Hz [, damping ratio]]] */
static int parse_tmd(const gdr_deck *d, const gdr_deck_card *c, tmd_spec *t)
{
  card_params p;
  GDR_CALL(card_read(d, c, &p));
  gdr_deck_upper_copy(t->name, sizeof t->name, param(&p, "NAME")->text);
  GDR_CALL(lines_check(d, c, 1, 1, "one data line: position [m], mass ratio [, mode [, "
                                   "frequency Hz [, damping ratio]]]"));
  const gdr_deck_line *dl = &c->data[0];
  double x[5] = {0, 0, 1, 0, -1};
  GDR_CALL(line_numbers(d, c, dl, f_tmd, 2, x));
  t->x = x[0];
  t->mu = x[1];
  t->mode = (int)x[2];
  t->f = x[3];
  t->zeta = x[4];
  t->file = dl->file;
  t->line = dl->line;
  return 0;
}

/* index of the entry named name (any case) among n entries stride bytes apart whose first
 * (upper-case) name is at names, or -1 */
static int find_name(const char *names, size_t stride, int n, const char *name)
{
  char up[GDR_NAME_LEN];
  gdr_deck_upper_copy(up, sizeof up, name);
  for (int i = 0; i < n; i++) {
    if (strcmp(names + (size_t)i * stride, up) == 0) {
      return i;
    }
  }
  return -1;
}

static int find_beam(const defs *df, const char *name)
{
  return find_name(df->beam_name[0], sizeof df->beam_name[0], df->nbeam, name);
}

static int find_vehicle(const defs *df, const char *name)
{
  return find_name(df->veh[0].name, sizeof df->veh[0], df->nveh, name);
}

static int find_road(const defs *df, const char *name)
{
  return find_name(df->road[0].name, sizeof df->road[0], df->nroad, name);
}

static int find_tmd(const defs *df, const char *name)
{
  return find_name(df->tmd[0].name, sizeof df->tmd[0], df->ntmd, name);
}

/* Where a VBI card stands: definitions outside *STEP ... *END STEP, a procedure inside, one a
 * step. The FE reader would take a definition inside a step for the step's procedure, and
 * skip a procedure outside a step or after the first. step: the open *STEP card or -1; proc:
 * its VBI procedure card or -1. */
static int place_card(const gdr_deck *d, int i, int *step, int *proc)
{
  const gdr_deck_card *c = &d->cards[i];
  if (strcmp(c->keyword, "STEP") == 0 || strcmp(c->keyword, "END STEP") == 0) {
    *step = c->keyword[0] == 'S' ? i : -1;
    *proc = -1;
    return 0;
  }
  if (!keyword_spec(c->keyword)) {
    return 0;
  }
  if (!gdr_vbi_is_step_keyword(c->keyword)) {
    if (*step >= 0) {
      return gdr_deck_error(d, c->file, c->line, c->keyword,
                            "model data: expected outside *STEP ... *END STEP (step of line %d)",
                            d->cards[*step].line);
    }
    return 0;
  }
  if (*step < 0) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "a step procedure: expected inside *STEP ... *END STEP");
  }
  if (*proc >= 0) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "the step of line %d has its procedure already (*%s, line %d)",
                          d->cards[*step].line, d->cards[*proc].keyword, d->cards[*proc].line);
  }
  *proc = i;
  return 0;
}

/* A name defined on card i was defined before, on another card of the same keyword: the
 * second would never be used. */
static int name_unique(const gdr_deck *d, int i, int found)
{
  if (found < 0) {
    return 0;
  }
  const gdr_deck_card *c = &d->cards[i];
  const char *name = gdr_deck_param_value(c, "NAME");
  for (int k = 0; k < i; k++) {
    const gdr_deck_card *o = &d->cards[k];
    const char *other = gdr_deck_param_value(o, "NAME");
    if (strcmp(o->keyword, c->keyword) == 0 && other && strcasecmp(other, name) == 0) {
      return gdr_deck_error(d, c->file, c->line, c->keyword,
                            "NAME=%s: defined before, at %s:%d", name, d->files[o->file],
                            o->line);
    }
  }
  return 0;
}

/* one definition card into df (names unique per keyword) */
static int parse_def(const gdr_deck *d, int i, defs *df)
{
  const gdr_deck_card *c = &d->cards[i];
  const char *name = gdr_deck_param_value(c, "NAME");
  if (strcmp(c->keyword, "BRIDGE BEAM") == 0) {
    GDR_CALL(name_unique(d, i, name ? find_beam(df, name) : -1));
    GDR_CALL(parse_beam(d, c, df->beam_name[df->nbeam], &df->beam[df->nbeam]));
    df->nbeam++;
  } else if (strcmp(c->keyword, "VEHICLE") == 0) {
    GDR_CALL(name_unique(d, i, name ? find_vehicle(df, name) : -1));
    GDR_CALL(parse_vehicle(d, c, &df->veh[df->nveh]));
    df->nveh++;
  } else if (strcmp(c->keyword, "ROAD") == 0) {
    GDR_CALL(name_unique(d, i, name ? find_road(df, name) : -1));
    GDR_CALL(parse_road(d, i, &df->road[df->nroad]));
    df->nroad++;
  } else if (strcmp(c->keyword, "TMD") == 0) {
    GDR_CALL(name_unique(d, i, name ? find_tmd(df, name) : -1));
    GDR_CALL(parse_tmd(d, c, &df->tmd[df->ntmd]));
    df->ntmd++;
  }
  return 0;
}

/* Every definition card of the deck, in deck order, and where every VBI card stands; the first
 * error stops. [out] *df, freed by the caller (defs_free) on success, already freed on
 * failure. */
static int parse_defs(const gdr_deck *d, defs *df)
{
  memset(df, 0, sizeof *df);
  int n = d->ncards, rc = 0;
  df->beam_name = calloc((size_t)n + 1, sizeof *df->beam_name);
  df->beam = calloc((size_t)n + 1, sizeof *df->beam);
  df->veh = calloc((size_t)n + 1, sizeof *df->veh);
  df->road = calloc((size_t)n + 1, sizeof *df->road);
  df->tmd = calloc((size_t)n + 1, sizeof *df->tmd);
  GDR_CHECK_GOTO(rc, fail, df->beam_name && df->beam && df->veh && df->road && df->tmd,
                 GDR_ERR_NOMEM, "VBI: no memory");
  int step = -1, proc = -1;
  for (int i = 0; i < n; i++) {
    GDR_CALL_GOTO(rc, fail, place_card(d, i, &step, &proc));
    GDR_CALL_GOTO(rc, fail, parse_def(d, i, df));
  }
  return 0;
fail:
  defs_free(df);
  return rc;
}
/* The road of spec s over [x0, x0 + len]; an ISO road with a right wheel track (TRACK WIDTH=,
 * by default track) when track > 0, the track of the step's first vehicle that rolls (0: none
 * rolls, one track). */
static int build_road(const road_spec *s, double x0, double len, double track, gdr_road *r)
{
  switch (s->type) {
  case GDR_ROAD_SMOOTH:
    gdr_road_smooth(s->name, r);
    return 0;
  case GDR_ROAD_SINE:
    return gdr_road_sine(s->name, s->amp, s->wl, r);
  case GDR_ROAD_PROFILE:
    return gdr_road_profile_csv(s->name, s->path, r);
  default:
    GDR_CALL(gdr_road_iso_tracks(s->name, s->gd0, s->n1, s->n2, s->seed, x0, len,
                                 track > 0.0 ? (s->track_width >= 0.0 ? s->track_width : track)
                                             : 0.0,
                                 r));
    r->iso_class = s->cls;
    return 0;
  }
}

/* common step parameters */
typedef struct step_common {
  int beam;           /* index in defs */
  int tmd;            /* index or -1 */
  double dt, free_time, approach;
  int nstations;
} step_common;

/* the parameters *VBI and *VBI SWEEP share (their card read into p) */
static int parse_common(const gdr_deck *d, const gdr_deck_card *c, const card_params *p,
                        const defs *df, step_common *sc)
{
  const char *b = param(p, "BRIDGE")->text;
  sc->beam = find_beam(df, b);
  if (sc->beam < 0) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "BRIDGE=%s: no *BRIDGE BEAM of that name", b);
  }
  sc->dt = param_real(p, "DT", DEFAULT_DT);
  sc->free_time = param_real(p, "FREE", DEFAULT_FREE);
  sc->approach = param_real(p, "APPROACH", DEFAULT_APPROACH);
  sc->nstations = (int)param_real(p, "STATIONS", DEFAULT_STATIONS);
  sc->tmd = -1;
  const gdr_param_value *t = param(p, "TMD");
  if (t->given) {
    sc->tmd = find_tmd(df, t->text);
    if (sc->tmd < 0) {
      return gdr_deck_error(d, c->file, c->line, c->keyword, "TMD=%s: no *TMD of that name",
                            t->text);
    }
  }
  return 0;
}

/* Case cs of card c checked as the run will check it, its steps against the limit and its
 * time step against each vehicle's crossing of the span, all named at the card; what: the case
 * within the card ("" for *VBI). [out] its interval. */
static int case_span(const gdr_deck *d, const gdr_deck_card *c, const gdr_vbi_case *cs,
                     const char *what, double *t0, double *t1)
{
  double n;
  GDR_CALL(at_line(d, c, c->file, c->line, gdr_vbi_case_span(cs, t0, t1, &n)));
  if (!(n <= (double)GDR_VBI_MAX_STEPS)) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "%sDT=%g s gives %.3g time steps (t = %.6g s ... %.6g s), more than the "
                          "limit of %d: a larger DT, a shorter FREE or faster vehicles",
                          what, cs->dt, n, *t0, *t1, GDR_VBI_MAX_STEPS);
  }
  for (int i = 0; i < cs->ntraffic; i++) {
    const gdr_vbi_traffic *tr = &cs->traffic[i];
    double tau = gdr_vbi_travel_time(tr, cs->beam->length);
    if (!(tau >= MIN_CROSSING_STEPS * cs->dt)) {
      return gdr_deck_error(d, c->file, c->line, c->keyword,
                            "%sDT=%g s: vehicle %s crosses the %g m span in %.3g s, fewer than "
                            "%d time steps",
                            what, cs->dt, tr->vehicle->name, cs->beam->length, tau,
                            MIN_CROSSING_STEPS);
    }
  }
  return 0;
}

static int make_tmd(const gdr_deck *d, const gdr_deck_card *c, const defs *df, int k,
                    const gdr_beam *b, gdr_tmd *t)
{
  const tmd_spec *s = &df->tmd[k];
  return at_line(d, c, s->file, s->line,
                 gdr_tmd_tune(s->name, b, s->x, s->mu, s->mode, s->f, s->zeta, t));
}

static void print_bridge(FILE *out, const gdr_beam *b)
{
  fprintf(out, "VBI bridge: span %.3g m, EI %.4g N m2, %.4g kg/m, zeta %.3g, %d modes\n",
          b->length, b->EI, b->mass, b->zeta, b->nmodes);
  if (gdr_beam_is_continuous(b)) {
    fprintf(out, "  continuous over %d spans (m):", b->nspans);
    for (int i = 0; i < b->nspans; i++) {
      fprintf(out, " %.4g", b->support[i + 1] - b->support[i]);
    }
    fprintf(out, "; midspan responses at x = %.4g m (the longest span), resonance speeds with "
                 "its length\n",
            b->x_mid);
  }
  for (int i = 1; i <= b->nmodes && i <= 3; i++) {
    fprintf(out, "  f_%d = %.4g Hz; resonance speeds v = f_%d L / n:", i, gdr_beam_freq_hz(b, i),
            i);
    for (int n = 1; n <= 4; n++) {
      fprintf(out, " %.0f", gdr_beam_resonance_speed(b, i, n) * GDR_KMH);
    }
    fprintf(out, " km/h (n = 1..4)\n");
  }
  fprintf(out, "  moving-force critical speed (Fryba alpha = 1): %.0f km/h\n",
          2.0 * gdr_beam_resonance_speed(b, 1, 1) * GDR_KMH);
}

static void print_codes(FILE *out)
{
  fprintf(out, "  design codes: AASHTO LRFD 3.6.2.1 (Table 3.6.2.1-1) 1 + IM = 1.33 (all other "
               "components), 1.15 (fatigue and fracture), 1.75 (deck joints);\n"
               "  EN 1991-2: the road load models LM1-LM4 (4.3) already include dynamic "
               "amplification; no separate factor applies to road bridges\n");
}

/* ---------------------------------------------------------------- results of a step */

struct gdr_vbi_step {
  int sweep;                 /* 0 = *VBI, 1 = *VBI SWEEP */
  gdr_beam beam;             /* the deck's bridge [-] */
  double dt;                 /* time step [s] */
  int nstations;             /* envelope stations of *VBI [-] */
  int ntraffic;              /* *VBI: traffic lines; *VBI SWEEP: 1 (the swept vehicle) [-] */
  char vehicle[GDR_VBI_MAXCONTACT][GDR_NAME_LEN]; /* vehicle name of each traffic line */
  int naxles[GDR_VBI_MAXCONTACT];                 /* its contacts (axles or wheels) [-] */
  int rolls[GDR_VBI_MAXCONTACT];                  /* the vehicle rolls (wheels) [-] */
  int ncol;                  /* *VBI: columns of history.csv [-] */
  long nhist;                /* *VBI: rows of history.csv [-] */
  double *hist;              /* *VBI: nhist x ncol values (owned) */
  char road[GDR_NAME_LEN];   /* *VBI: the road's name [-] */
  double road_x0, road_dx;   /* *VBI: first sample and spacing of road_z [m] */
  long nroad;                /* *VBI: samples of road_z [-] */
  double *road_z;            /* *VBI: the road's elevation under the wheels (owned) [m] */
  double *road_z2;           /* *VBI: its right wheel track (owned), NULL: one track [m] */
  long nrows;                /* cases: 1 for *VBI [-] */
  gdr_vbi_row *rows;         /* nrows cases (owned) */
  int nveh;                  /* sweep: vehicles in the convoy [-] */
  int nspeed, nclass, nmass, ndamp, nhead, nreal; /* sweep: values per dimension [-] */
};

/* history buffer filled by the observer */
typedef struct history {
  long cap, n;
  int ncol;
  int ntraffic;
  const int *first_contact; /* per traffic line */
  const int *naxles;
  double *v;
} history;

static void hist_observe(void *ctx, const gdr_vbi_state *s)
{
  history *h = ctx;
  if (h->n >= h->cap) {
    return;
  }
  double *row = h->v + (size_t)h->n * (size_t)h->ncol;
  int k = 0;
  row[k++] = s->t;
  row[k++] = s->w_mid;
  row[k++] = s->m_mid;
  row[k++] = s->a_mid;
  for (int i = 0; i < h->ntraffic; i++) {
    int p0 = h->first_contact[i];
    row[k++] = s->x[p0];
    for (int a = 0; a < h->naxles[i]; a++) {
      row[k++] = s->force[p0 + a];
    }
  }
  h->n++;
}

/* ---------------------------------------------------------------- *VBI */

/* a *VBI card as read: common parameters, road and traffic lines (vehicles borrowed from defs) */
typedef struct vbi_spec {
  step_common sc;
  int road; /* index in defs, -1 = smooth */
  int ntraffic;
  gdr_vbi_traffic tr[GDR_VBI_MAXCONTACT];
} vbi_spec;

static int parse_vbi(const gdr_deck *d, const gdr_deck_card *c, const defs *df, vbi_spec *sp)
{
  card_params p;
  GDR_CALL(card_read(d, c, &p));
  GDR_CALL(parse_common(d, c, &p, df, &sp->sc));
  const gdr_param_value *rn = param(&p, "ROAD");
  sp->road = -1;
  if (rn->given) {
    sp->road = find_road(df, rn->text);
    if (sp->road < 0) {
      return gdr_deck_error(d, c->file, c->line, c->keyword, "ROAD=%s: no *ROAD of that name",
                            rn->text);
    }
  }
  GDR_CALL(lines_check(d, c, 1, GDR_VBI_MAXCONTACT,
                       "1 ... " STR(GDR_VBI_MAXCONTACT) " lines: vehicle, speed [km/h], entry "
                       "time [s] [, lateral offset [m] [, acceleration [m/s2]]]"));
  for (int i = 0; i < c->ndata; i++) {
    const gdr_deck_line *dl = &c->data[i];
    gdr_param_value v[MAX_TABLE];
    GDR_CALL(line_read(d, c, dl, f_traffic, 3, v));
    int vi = find_vehicle(df, v[0].text);
    if (vi < 0) {
      return gdr_deck_error(d, dl->file, dl->line, c->keyword, "unknown vehicle '%s'",
                            v[0].text);
    }
    sp->tr[i] = (gdr_vbi_traffic){&df->veh[vi], v[1].real / GDR_KMH, v[2].real, v[3].real,
                                  v[4].real};
  }
  sp->ntraffic = c->ndata;
  return 0;
}

/* A *VBI card as it will run: read, its case (road still unset) in *cs with the TMD in *tmd,
 * checked, and its interval. */
static int vbi_setup(const gdr_deck *d, const gdr_deck_card *c, const defs *df, vbi_spec *sp,
                     gdr_tmd *tmd, gdr_vbi_case *cs, double *t0, double *t1)
{
  GDR_CALL(parse_vbi(d, c, df, sp));
  const gdr_beam *b = &df->beam[sp->sc.beam];
  if (sp->sc.tmd >= 0) {
    GDR_CALL(make_tmd(d, c, df, sp->sc.tmd, b, tmd));
  }
  memset(cs, 0, sizeof *cs);
  cs->beam = b;
  cs->ntraffic = sp->ntraffic;
  cs->traffic = sp->tr;
  cs->ntmd = sp->sc.tmd >= 0;
  cs->tmd = tmd;
  cs->dt = sp->sc.dt;
  cs->free_time = sp->sc.free_time;
  cs->approach = sp->sc.approach;
  cs->nstations = sp->sc.nstations;
  return case_span(d, c, cs, "", t0, t1);
}

/* Run case cs (simulated from t0 to t1) recording every step into s->hist and the result into
 * s->rows[0]; a failed run's message names the card. */
static int run_history(const gdr_deck *d, const gdr_deck_card *c, const gdr_vbi_case *cs,
                       double t0, double t1, gdr_vbi_step *s)
{
  int first[GDR_VBI_MAXCONTACT];
  int ncont = 0;
  for (int i = 0; i < s->ntraffic; i++) {
    first[i] = ncont;
    ncont += s->naxles[i];
  }
  history h = {0};
  h.cap = (long)ceil((t1 - t0) / cs->dt) + 2;
  h.ncol = s->ncol;
  h.ntraffic = s->ntraffic;
  h.first_contact = first;
  h.naxles = s->naxles;
  h.v = malloc(sizeof(double) * (size_t)h.cap * (size_t)h.ncol);
  GDR_CHECK(h.v, GDR_ERR_NOMEM, "VBI: no memory for %ld history rows", h.cap);
  s->hist = h.v;
  gdr_vbi_case run = *cs;
  run.observe = hist_observe;
  run.ctx = &h;
  int rc = gdr_vbi_run(&run, &s->rows[0].res);
  s->nhist = h.n;
  return at_line(d, c, c->file, c->line, rc);
}

/* The road under the wheels, [x0, x0 + len] at its own spacing (5 cm for a road without samples),
 * kept in s for road.csv. */
static int sample_road(const gdr_road *r, double x0, double len, gdr_vbi_step *s)
{
  double dx = r->n > 0 ? r->dx : 0.05;
  long n = (long)floor(len / dx + 1e-9) + 1;
  s->road_z = malloc((size_t)n * sizeof *s->road_z);
  s->road_z2 = r->z2 ? malloc((size_t)n * sizeof *s->road_z2) : NULL;
  GDR_CHECK(s->road_z && (s->road_z2 || !r->z2), GDR_ERR_NOMEM,
            "VBI: no memory for the road's samples");
  snprintf(s->road, sizeof s->road, "%s", r->name);
  s->road_x0 = x0;
  s->road_dx = dx;
  s->nroad = n;
  for (long i = 0; i < n; i++) {
    double slope;
    gdr_road_eval(r, x0 + (double)i * dx, &s->road_z[i], &slope);
    if (s->road_z2) {
      gdr_road_eval_track(r, 1, x0 + (double)i * dx, &s->road_z2[i], &slope);
    }
  }
  return 0;
}

/* Compute a *VBI step into s: the case, its road, the run with its history and the summary row. */
static int step_vbi(const gdr_deck *d, const gdr_deck_card *c, const defs *df, gdr_vbi_step *s)
{
  vbi_spec sp;
  gdr_tmd tmd;
  gdr_vbi_case cs;
  double t0, t1;
  GDR_CALL(vbi_setup(d, c, df, &sp, &tmd, &cs, &t0, &t1));
  const gdr_beam *b = cs.beam;
  s->beam = *b;
  s->dt = sp.sc.dt;
  s->nstations = sp.sc.nstations;
  s->ntraffic = sp.ntraffic;
  s->ncol = 4;
  for (int i = 0; i < sp.ntraffic; i++) {
    snprintf(s->vehicle[i], sizeof s->vehicle[i], "%s", sp.tr[i].vehicle->name);
    s->naxles[i] = sp.tr[i].vehicle->naxles;
    s->rolls[i] = sp.tr[i].vehicle->rolls;
    s->ncol += 1 + s->naxles[i];
  }
  s->rows = calloc(1, sizeof *s->rows);
  GDR_CHECK(s->rows, GDR_ERR_NOMEM, "VBI: no memory");
  s->nrows = 1;
  double x0, len;
  gdr_vbi_road_extent(&cs, &x0, &len);
  gdr_road road;
  gdr_road_smooth("SMOOTH", &road);
  if (sp.road >= 0) {
    double track = 0.0;
    for (int i = 0; i < sp.ntraffic && track == 0.0; i++) {
      track = gdr_vehicle_track(sp.tr[i].vehicle);
    }
    GDR_CALL(at_line(d, c, c->file, c->line,
                     build_road(&df->road[sp.road], x0, len, track, &road)));
  }
  cs.road = &road;
  int rc = sample_road(&road, x0, len, s);
  if (rc == 0) {
    rc = run_history(d, c, &cs, t0, t1, s);
  }
  gdr_road_free(&road);
  GDR_CALL(rc);
  gdr_vbi_row *row = &s->rows[0];
  const road_spec *rs = sp.road >= 0 ? &df->road[sp.road] : NULL;
  row->speed_kmh = sp.tr[0].speed * GDR_KMH;
  snprintf(row->road, sizeof row->road, "%s", rs ? rs->name : "SMOOTH");
  row->seed = (rs && rs->type == GDR_ROAD_ISO) ? rs->seed : 0;
  row->mass_factor = 1.0;
  row->damping = b->zeta;
  return 0;
}

/* the summary of a *VBI step */
static void report_vbi(const gdr_vbi_step *s, FILE *out)
{
  const gdr_vbi_row *row = &s->rows[0];
  const gdr_vbi_result *r = &row->res;
  print_bridge(out, &s->beam);
  fprintf(out, "  %d vehicle(s), road %s, dt %g s, %ld steps from t = %.3f s to %.3f s\n",
          s->ntraffic, row->road, s->dt, r->nsteps, r->t_start, r->t_end);
  fprintf(out, "  midspan deflection %.4g m (static %.4g m): DAF %.4f\n", r->max_w, r->static_w,
          r->daf_w);
  fprintf(out, "  midspan moment %.4g N m (static %.4g N m): DAF %.4f\n", r->max_m, r->static_m,
          r->daf_m);
  fprintf(out, "  midspan acceleration %.4g m/s2 (quasi-static %.3g m/s2): DAF %.4g\n", r->max_a,
          r->static_a, r->daf_a);
  if (s->nstations > 0) {
    fprintf(out, "  span maxima: |w| %.4g m at x = %.2f m, |M| %.4g N m at x = %.2f m, "
                 "|a| %.4g m/s2 at x = %.2f m\n",
            r->env_w, r->x_env_w, r->env_m, r->x_env_m, r->env_a, r->x_env_a);
  }
  for (int e = 0; e < r->nevents && e < 10; e++) {
    const gdr_vbi_event *ev = &r->event[e];
    fprintf(out, "  contact %s: t = %.4f s, vehicle %s (line %d), axle %d\n",
            ev->lost ? "lost" : "regained", ev->t, ev->traffic >= 0 ? s->vehicle[ev->traffic] : "-",
            ev->traffic + 1, ev->axle + 1);
  }
  fprintf(out, "  contact lost %d time(s)\n", r->contact_lost);
  print_codes(out);
}

/* ---------------------------------------------------------------- *VBI SWEEP */

typedef struct sweep {
  const gdr_beam *beam;
  const gdr_vehicle *veh;
  const gdr_tmd *tmd;     /* NULL = none */
  gdr_tmd tmd_store;
  step_common sc;
  int nveh;               /* convoy size */
  int nspeed, nclass, nreal, nmass, ndamp, nhead;
  double speed[MAX_SWEEP_VALUES * 4];
  char cls[MAX_SWEEP_VALUES];
  double mass[MAX_SWEEP_VALUES], damp[MAX_SWEEP_VALUES], head[MAX_SWEEP_VALUES];
  unsigned long long seed0;
  int all_smooth;         /* every class SMOOTH: one realisation, no profiles */
  gdr_road *unit;         /* nreal unit-level (G_d(n0) = 1 m^3) realisations */
  gdr_vbi_row *rows;
  long ncase;
  atomic_long next;       /* next case to run: off + stride next (this rank's, dist.h) */
  long off, stride;
  atomic_int failed;      /* a case failed: take no more */
  gdr_progress *progress; /* cases done, for a long sweep (NULL: silent) */
} sweep;

/* one worker of a sweep and the case it failed on */
typedef struct sweep_job {
  sweep *sw;
  long failed_case; /* -1 = none */
} sweep_job;

/* the sweep's indices of case idx; order: speed, class, mass, damping, headway, realisation
 * (fastest) */
typedef struct sweep_index {
  int is, ic, im, id, ih, ir;
} sweep_index;

static sweep_index sweep_index_of(const sweep *sw, long idx)
{
  sweep_index x;
  long k = idx;
  x.ir = (int)(k % sw->nreal);
  k /= sw->nreal;
  x.ih = (int)(k % sw->nhead);
  k /= sw->nhead;
  x.id = (int)(k % sw->ndamp);
  k /= sw->ndamp;
  x.im = (int)(k % sw->nmass);
  k /= sw->nmass;
  x.ic = (int)(k % sw->nclass);
  k /= sw->nclass;
  x.is = (int)k;
  return x;
}

/* What case x of a sweep runs on: its beam (damping), vehicle (mass factor), convoy and road,
 * and the case pointing at them. The road is smooth while the realisations are not made yet
 * (sw->unit NULL: the case's interval does not depend on it). */
typedef struct sweep_setup {
  gdr_beam beam;
  gdr_vehicle veh;
  gdr_vbi_traffic tr[GDR_VBI_MAXCONTACT];
  gdr_road road;
  gdr_vbi_case cs;
} sweep_setup;

static int sweep_setup_make(const sweep *sw, sweep_index x, sweep_setup *u)
{
  const char cl = sw->cls[x.ic];
  u->beam = *sw->beam;
  u->beam.zeta = sw->damp[x.id];
  u->veh = *sw->veh;
  GDR_CALL(gdr_vehicle_scale_mass(&u->veh, sw->mass[x.im]));
  double spd = sw->speed[x.is] / GDR_KMH;
  for (int i = 0; i < sw->nveh; i++) {
    u->tr[i] = (gdr_vbi_traffic){&u->veh, spd, i * sw->head[x.ih] / spd, 0.0, 0.0};
  }
  if (cl == 'S' || !sw->unit) {
    gdr_road_smooth("SMOOTH", &u->road);
  } else {
    u->road = sw->unit[x.ir];
    u->road.gain = sqrt(gdr_iso_class_gd0(cl));
  }
  gdr_vbi_case *cs = &u->cs;
  memset(cs, 0, sizeof *cs);
  cs->beam = &u->beam;
  cs->road = &u->road;
  cs->ntraffic = sw->nveh;
  cs->traffic = u->tr;
  cs->ntmd = sw->tmd != NULL;
  cs->tmd = sw->tmd;
  cs->dt = sw->sc.dt;
  cs->free_time = sw->sc.free_time;
  cs->approach = sw->sc.approach;
  cs->nstations = 0;
  return 0;
}

/* case idx -> row */
static int sweep_case(const sweep *sw, long idx, gdr_vbi_row *row)
{
  const sweep_index x = sweep_index_of(sw, idx);
  const char cl = sw->cls[x.ic];
  memset(row, 0, sizeof *row);
  row->speed_kmh = sw->speed[x.is];
  if (cl == 'S') {
    snprintf(row->road, sizeof row->road, "SMOOTH");
  } else {
    snprintf(row->road, sizeof row->road, "%c", cl);
    row->seed = sw->seed0 + (unsigned long long)x.ir;
  }
  row->realisation = x.ir;
  row->mass_factor = sw->mass[x.im];
  row->damping = sw->damp[x.id];
  row->headway = sw->nveh > 1 ? sw->head[x.ih] : 0.0;
  sweep_setup u;
  GDR_CALL(sweep_setup_make(sw, x, &u));
  return gdr_vbi_run(&u.cs, &row->res);
}

/* a worker: cases in the order of the shared counter until none is left or one has failed;
 * every case is stored by its index, so which worker ran it does not matter */
static int sweep_job_run(void *arg)
{
  sweep_job *job = arg;
  sweep *sw = job->sw;
  while (!atomic_load(&sw->failed)) {
    long i = sw->off + sw->stride * atomic_fetch_add(&sw->next, 1);
    if (i >= sw->ncase) {
      break;
    }
    int rc = sweep_case(sw, i, &sw->rows[i]);
    if (rc < 0) {
      atomic_store(&sw->failed, 1);
      job->failed_case = i;
    }
    GDR_CALL(rc);
    gdr_progress_add(sw->progress, 1);
  }
  return 0;
}

/* girder-mpi: the other ranks' rows to rank 0, each rank's in case order (their cases are
 * k mod ranks = rank); a failed transfer ends the job */
static int sweep_gather(sweep *sw)
{
  const int rank = gdr_dist_rank(), size = gdr_dist_size();
  if (rank != 0) {
    long n = 0;
    for (long i = rank; i < sw->ncase; i += size) {
      sw->rows[n++] = sw->rows[i]; /* packed in place: this rank's alone are read after */
    }
    return gdr_dist_send(sw->rows, sizeof sw->rows[0] * (size_t)n);
  }
  for (int p = 1; p < size; p++) {
    void *buf;
    size_t n;
    GDR_CALL(gdr_dist_recv(p, &buf, &n));
    const gdr_vbi_row *got = buf;
    long j = 0;
    for (long i = p; i < sw->ncase && (size_t)(j + 1) * sizeof *got <= n; i += size) {
      sw->rows[i] = got[j++];
    }
    free(buf);
    GDR_CHECK(n == (size_t)j * sizeof *got, GDR_ERR_IO,
              "*VBI SWEEP: rank %d sent %zu bytes of rows, not %ld rows", p, n, j);
  }
  return 0;
}

/* every case on nthreads workers (0 = 2), in girder-mpi this rank's cases; a failed case is
 * named with its card, on every rank */
static int sweep_run_cases(const gdr_deck *d, const gdr_deck_card *c, sweep *sw, int nthreads)
{
  sweep_job jobs[GDR_THREADS_MAX];
  int nth = nthreads > 0 ? nthreads : 2;
  nth = nth < GDR_THREADS_MAX ? nth : GDR_THREADS_MAX;
  for (int k = 0; k < nth; k++) {
    jobs[k] = (sweep_job){sw, -1};
  }
  atomic_init(&sw->next, 0);
  atomic_init(&sw->failed, 0);
  sw->off = gdr_dist_rank();
  sw->stride = gdr_dist_size();
  gdr_progress_begin(sw->progress, "sweep cases", sw->ncase);
  int rc = gdr_threads_run(nth, sweep_job_run, jobs, sizeof jobs[0]);
  gdr_progress_end(sw->progress);
  if (rc < 0) {
    long idx = 0;
    for (int k = 0; k < nth; k++) { /* the first failed job in job order: the chain is its */
      if (jobs[k].failed_case >= 0) {
        idx = jobs[k].failed_case;
        break;
      }
    }
    const gdr_vbi_row *row = &sw->rows[idx];
    int e = gdr_deck_error(d, c->file, c->line, c->keyword,
                           "sweep case %ld (%.4g km/h, road %s, seed %llu, mass factor %g, "
                           "damping %g, headway %g m) failed: %s",
                           idx + 1, row->speed_kmh, row->road, row->seed, row->mass_factor,
                           row->damping, row->headway, gdr_status_name(rc));
    rc = keeps_status(rc) ? rc : e;
  }
  GDR_CALL(gdr_dist_agree(rc));
  if (sw->stride > 1) {
    rc = sweep_gather(sw);
    if (rc < 0) {
      gdr_dist_abort(rc);
    }
    GDR_CALL(rc);
  }
  return 0;
}

/* the values after the first field of dl, each against f: 1 ... MAX_SWEEP_VALUES of them */
int gdr_sweep_line_key(const gdr_deck *d, const gdr_deck_card *c, const gdr_deck_line *dl,
                       const gdr_param_spec *key, int *seen, int *q)
{
  gdr_param_value k;
  GDR_CALL(gdr_fields_check(d, c, dl, 1, -1));
  GDR_CALL(gdr_field_read(d, c, dl, 0, key, &k));
  *q = k.integer;
  if (seen[*q]) {
    return gdr_deck_error(d, dl->file, dl->line, c->keyword,
                          "a second %s line (the first: line %d)", dl->field[0], seen[*q]);
  }
  seen[*q] = dl->line;
  return 0;
}

int gdr_sweep_line_values(const gdr_deck *d, const gdr_deck_card *c, const gdr_deck_line *dl,
                          const gdr_param_spec *f, int max, gdr_param_value *v, int *n)
{
  *n = dl->nfields - 1;
  if (*n < 1) {
    return gdr_deck_error(d, dl->file, dl->line, c->keyword, "%s: expected values",
                          dl->field[0]);
  }
  if (*n > max) {
    return gdr_deck_error(d, dl->file, dl->line, c->keyword, "%s: at most %d values, got %d",
                          dl->field[0], max, *n);
  }
  for (int k = 0; k < *n; k++) {
    GDR_CALL(gdr_field_read(d, c, dl, k + 1, f, &v[k]));
  }
  return 0;
}

int gdr_sweep_speeds(const gdr_deck *d, const gdr_deck_card *c, const gdr_deck_line *dl,
                     const gdr_param_value *pv, int n, int max, double *speed, int *count)
{
  if (n != 3 && n != 1) {
    return gdr_deck_error(d, dl->file, dl->line, c->keyword,
                          "SPEED: expected from, to, step [km/h] (or one speed), got %d values", n);
  }
  double v[3] = {pv[0].real, pv[0].real, 1.0};
  if (n == 3) {
    v[1] = pv[1].real;
    v[2] = pv[2].real;
  }
  if (v[1] < v[0]) {
    return gdr_deck_error(d, dl->file, dl->line, c->keyword,
                          "SPEED: expected from <= to, got %g, %g km/h", v[0], v[1]);
  }
  *count = 0;
  for (double s = v[0]; s <= v[1] + 1e-9 * v[1]; s += v[2]) {
    if (*count >= max) {
      return gdr_deck_error(d, dl->file, dl->line, c->keyword,
                            "SPEED: %g ... %g km/h in steps of %g km/h: more than %d speeds",
                            v[0], v[1], v[2], max);
    }
    speed[(*count)++] = s;
  }
  return 0;
}

/* one data line of *VBI SWEEP; seen[]: the line of each quantity so far (0: none) */
static int sweep_line(const gdr_deck *d, const gdr_deck_card *c, const gdr_deck_line *dl,
                      int *seen, sweep *sw)
{
  gdr_param_value v[MAX_SWEEP_VALUES];
  int q = 0;
  GDR_CALL(gdr_sweep_line_key(d, c, dl, &s_key, seen, &q));
  int n = 0;
  GDR_CALL(gdr_sweep_line_values(d, c, dl, &s_values[q], MAX_SWEEP_VALUES, v, &n));
  double *dst[] = {[SW_MASS] = sw->mass, [SW_DAMPING] = sw->damp, [SW_HEADWAY] = sw->head};
  int *cnt[] = {[SW_MASS] = &sw->nmass, [SW_DAMPING] = &sw->ndamp, [SW_HEADWAY] = &sw->nhead};
  switch (q) {
  case SW_SPEED:
    return gdr_sweep_speeds(d, c, dl, v, n, MAX_SWEEP_SPEEDS, sw->speed, &sw->nspeed);
  case SW_CLASS:
    for (int k = 0; k < n; k++) {
      sw->cls[k] = v[k].integer < 8 ? (char)('A' + v[k].integer) : 'S'; /* 'S': SMOOTH */
    }
    sw->nclass = n;
    return 0;
  default:
    for (int k = 0; k < n; k++) {
      dst[q][k] = v[k].real;
    }
    *cnt[q] = n;
    return 0;
  }
}

/* the card's parameters: bridge, vehicle, realisations, convoy, seed; one value per dimension
 * until the data lines say otherwise */
static int sweep_params(const gdr_deck *d, const gdr_deck_card *c, const defs *df, sweep *sw)
{
  card_params p;
  GDR_CALL(card_read(d, c, &p));
  GDR_CALL(parse_common(d, c, &p, df, &sw->sc));
  const char *vn = param(&p, "VEHICLE")->text;
  int vi = find_vehicle(df, vn);
  if (vi < 0) {
    return gdr_deck_error(d, c->file, c->line, c->keyword, "VEHICLE=%s: no *VEHICLE of that name",
                          vn);
  }
  const int nveh = (int)param_real(&p, "VEHICLES", 1);
  GDR_CALL(param_whole(d, c, &p, "SEED", DEFAULT_SEED, &sw->seed0));
  if (nveh * df->veh[vi].naxles > GDR_VBI_MAXCONTACT - 1) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "VEHICLES=%d: %d axles, more than the %d contacts of a run", nveh,
                          nveh * df->veh[vi].naxles, GDR_VBI_MAXCONTACT - 1);
  }
  sw->beam = &df->beam[sw->sc.beam];
  sw->veh = &df->veh[vi];
  sw->nveh = nveh;
  sw->nreal = (int)param_real(&p, "REALISATIONS", DEFAULT_REALISATIONS);
  sw->nclass = 1;
  sw->cls[0] = 'S';
  sw->nmass = sw->ndamp = sw->nhead = 1;
  sw->mass[0] = 1.0;
  sw->head[0] = 0.0;
  sw->damp[0] = sw->beam->zeta;
  return 0;
}

/* every case's steps against the limit (the interval depends on speed and headway only) */
static int sweep_check_steps(const gdr_deck *d, const gdr_deck_card *c, const sweep *sw)
{
  for (int is = 0; is < sw->nspeed; is++) {
    for (int ih = 0; ih < sw->nhead; ih++) {
      sweep_setup u;
      GDR_CALL(sweep_setup_make(sw, (sweep_index){is, 0, 0, 0, ih, 0}, &u));
      char what[160];
      if (sw->nveh > 1) {
        snprintf(what, sizeof what, "at %g km/h, headway %g m: ", sw->speed[is], sw->head[ih]);
      } else {
        snprintf(what, sizeof what, "at %g km/h: ", sw->speed[is]);
      }
      double t0, t1;
      GDR_CALL(case_span(d, c, &u.cs, what, &t0, &t1));
    }
  }
  return 0;
}

/* the whole card: parameters, data lines and their consistency, the TMD, the number of cases
 * and their steps */
static int sweep_parse(const gdr_deck *d, const gdr_deck_card *c, const defs *df, sweep *sw)
{
  GDR_CALL(sweep_params(d, c, df, sw));
  int seen[SW_HEADWAY + 1] = {0};
  for (int i = 0; i < c->ndata; i++) {
    GDR_CALL(sweep_line(d, c, &c->data[i], seen, sw));
  }
  if (sw->nspeed == 0) {
    return gdr_deck_error(d, c->file, c->line, c->keyword, "expected a SPEED line");
  }
  if ((sw->nveh > 1) != (seen[SW_HEADWAY] > 0)) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          sw->nveh > 1 ? "VEHICLES > 1 needs a HEADWAY line"
                                       : "a HEADWAY line needs VEHICLES > 1 (a convoy)");
  }
  sw->all_smooth = 1;
  for (int k = 0; k < sw->nclass; k++) {
    sw->all_smooth &= sw->cls[k] == 'S';
  }
  if (sw->all_smooth) {
    sw->nreal = 1;
  }
  if (sw->sc.tmd >= 0) {
    GDR_CALL(make_tmd(d, c, df, sw->sc.tmd, sw->beam, &sw->tmd_store));
    sw->tmd = &sw->tmd_store;
  }
  sw->ncase = (long)sw->nspeed * sw->nclass * sw->nmass * sw->ndamp * sw->nhead * sw->nreal;
  if (sw->ncase > MAX_SWEEP_CASES) {
    return gdr_deck_error(d, c->file, c->line, c->keyword,
                          "%ld cases (%d speeds x %d classes x %d masses x %d damping x %d "
                          "headways x %d realisations), more than the limit of %d",
                          sw->ncase, sw->nspeed, sw->nclass, sw->nmass, sw->ndamp, sw->nhead,
                          sw->nreal, MAX_SWEEP_CASES);
  }
  return sweep_check_steps(d, c, sw);
}

/* the rows of every case and the unit road realisations, shared read-only by all cases (each
 * class scales them through the road's gain) */
static int sweep_prepare(sweep *sw)
{
  sw->rows = calloc((size_t)sw->ncase, sizeof *sw->rows);
  sw->unit = calloc((size_t)sw->nreal, sizeof *sw->unit);
  GDR_CHECK(sw->rows && sw->unit, GDR_ERR_NOMEM, "VBI sweep: no memory for %ld cases",
            sw->ncase);
  double hmax = 0.0;
  for (int k = 0; k < sw->nhead; k++) {
    hmax = fmax(hmax, sw->head[k]);
  }
  double x0 = -(sw->sc.approach + (sw->nveh - 1) * hmax + sw->veh->length + 5.0);
  double len = sw->beam->length - x0 + 100.0;
  for (int r = 0; r < sw->nreal && !sw->all_smooth; r++) {
    GDR_CALL(gdr_road_iso_tracks("UNIT", 1.0, 0.01, 10.0, sw->seed0 + (unsigned long long)r, x0,
                                 len, gdr_vehicle_track(sw->veh), &sw->unit[r]));
  }
  return 0;
}

static void sweep_free(sweep *sw)
{
  for (int r = 0; sw->unit && r < sw->nreal; r++) {
    gdr_road_free(&sw->unit[r]);
  }
  free(sw->unit);
  free(sw->rows);
  free(sw);
}

/* Compute a *VBI SWEEP step into s: every case on nthreads workers. */
static int step_sweep(const gdr_deck *d, const gdr_deck_card *c, const defs *df, int nthreads,
                      gdr_progress *progress, gdr_vbi_step *s)
{
  sweep *sw = calloc(1, sizeof *sw);
  GDR_CHECK(sw, GDR_ERR_NOMEM, "VBI sweep: no memory");
  sw->progress = progress;
  int rc = 0;
  GDR_CALL_GOTO(rc, done, sweep_parse(d, c, df, sw));
  GDR_CALL_GOTO(rc, done, sweep_prepare(sw));
  GDR_CALL_GOTO(rc, done, sweep_run_cases(d, c, sw, nthreads));
  s->sweep = 1;
  s->beam = *sw->beam;
  s->ntraffic = 1;
  snprintf(s->vehicle[0], sizeof s->vehicle[0], "%s", sw->veh->name);
  s->naxles[0] = sw->veh->naxles;
  s->nveh = sw->nveh;
  s->nspeed = sw->nspeed;
  s->nclass = sw->nclass;
  s->nmass = sw->nmass;
  s->ndamp = sw->ndamp;
  s->nhead = sw->nhead;
  s->nreal = sw->nreal;
  s->nrows = sw->ncase;
  s->rows = sw->rows;
  sw->rows = NULL;
done:
  sweep_free(sw);
  return rc;
}

/* the summary of a *VBI SWEEP step */
static void report_sweep(const gdr_vbi_step *s, FILE *out)
{
  print_bridge(out, &s->beam);
  fprintf(out, "  sweep: %ld cases (%d speeds x %d classes x %d masses x %d damping x %d "
               "headways x %d realisations), vehicle %s x %d\n",
          s->nrows, s->nspeed, s->nclass, s->nmass, s->ndamp, s->nhead, s->nreal, s->vehicle[0],
          s->nveh);
  double dmax = 0.0;
  long imax = 0;
  for (long i = 0; i < s->nrows; i++) {
    if (s->rows[i].res.daf_w > dmax) {
      dmax = s->rows[i].res.daf_w;
      imax = i;
    }
  }
  fprintf(out, "  largest deflection DAF %.4f at %.4g km/h, road %s (seed %llu)\n", dmax,
          s->rows[imax].speed_kmh, s->rows[imax].road, s->rows[imax].seed);
  print_codes(out);
}

/* ---------------------------------------------------------------- the step interface */

int gdr_vbi_deck_beam(const gdr_deck *deck, const char *name, gdr_beam *out)
{
  GDR_CHECK(deck && name && out, GDR_ERR_ARG, "gdr_vbi_deck_beam: bad arguments");
  defs df;
  GDR_CALL(parse_defs(deck, &df));
  int i = find_beam(&df, name);
  if (i >= 0) {
    *out = df.beam[i];
  }
  defs_free(&df);
  GDR_CHECK(i >= 0, GDR_ERR_ARG, "no *BRIDGE BEAM named %s", name);
  return 0;
}

int gdr_vbi_deck_road(const gdr_deck *deck, const char *name, double x0, double length,
                      gdr_road *out)
{
  GDR_CHECK(deck && name && out, GDR_ERR_ARG, "gdr_vbi_deck_road: bad arguments");
  defs df;
  GDR_CALL(parse_defs(deck, &df));
  int i = find_road(&df, name), rc = 0;
  if (i >= 0) {
    const gdr_deck_card *c = &deck->cards[df.road[i].card];
    rc = at_line(deck, c, c->file, c->line, build_road(&df.road[i], x0, length, 0.0, out));
  }
  defs_free(&df);
  GDR_CHECK(i >= 0, GDR_ERR_ARG, "no *ROAD named %s", name);
  return rc;
}

/* every measured profile of the deck's roads read, so that a missing or wrong file is found
 * before any step runs */
static int check_profiles(const gdr_deck *deck, const defs *df)
{
  for (int i = 0; i < df->nroad; i++) {
    const road_spec *rs = &df->road[i];
    if (rs->type == GDR_ROAD_PROFILE) {
      gdr_road r;
      int rc = gdr_road_profile_csv(rs->name, rs->path, &r);
      gdr_road_free(&r);
      const gdr_deck_card *c = &deck->cards[rs->card];
      GDR_CALL(at_line(deck, c, c->file, c->line, rc));
    }
  }
  return 0;
}

/* a step card read and checked as its step will be, without running it */
static int check_step(const gdr_deck *deck, const gdr_deck_card *c, const defs *df)
{
  if (strcmp(c->keyword, "VBI") == 0) {
    vbi_spec sp;
    gdr_tmd tmd;
    gdr_vbi_case cs;
    double t0, t1;
    return vbi_setup(deck, c, df, &sp, &tmd, &cs, &t0, &t1);
  }
  sweep *sw = calloc(1, sizeof *sw);
  GDR_CHECK(sw, GDR_ERR_NOMEM, "VBI sweep: no memory");
  int rc = sweep_parse(deck, c, df, sw);
  sweep_free(sw);
  return rc;
}

int gdr_vbi_check_deck(const gdr_deck *deck)
{
  defs df;
  GDR_CALL(parse_defs(deck, &df));
  int rc = 0;
  GDR_CALL_GOTO(rc, done, check_profiles(deck, &df));
  for (int i = 0; i < deck->ncards; i++) {
    if (gdr_vbi_is_step_keyword(deck->cards[i].keyword)) {
      GDR_CALL_GOTO(rc, done, check_step(deck, &deck->cards[i], &df));
    }
  }
done:
  defs_free(&df);
  return rc;
}

/* card is a *VBI or *VBI SWEEP card of deck (who: the caller, for the message) */
static int check_step_card(const gdr_deck *deck, int card, const char *who)
{
  GDR_CHECK(card >= 0 && card < deck->ncards, GDR_ERR_ARG, "%s: bad arguments", who);
  const gdr_deck_card *c = &deck->cards[card];
  GDR_CHECK(gdr_vbi_is_step_keyword(c->keyword), GDR_ERR_ARG,
            "%s: card %d is *%s, not *VBI / *VBI SWEEP", who, card, c->keyword);
  return 0;
}

int gdr_vbi_step_run(const gdr_deck *deck, int card, int nthreads, gdr_progress *progress,
                     gdr_vbi_step **out)
{
  GDR_CHECK(deck && out, GDR_ERR_ARG, "gdr_vbi_step_run: bad arguments");
  *out = NULL;
  GDR_CALL(check_step_card(deck, card, "gdr_vbi_step_run"));
  const gdr_deck_card *c = &deck->cards[card];
  defs df;
  GDR_CALL(parse_defs(deck, &df));
  gdr_vbi_step *s = calloc(1, sizeof *s);
  int rc = 0;
  GDR_CHECK_GOTO(rc, done, s, GDR_ERR_NOMEM, "VBI: no memory");
  if (strcmp(c->keyword, "VBI") == 0) {
    GDR_CALL_GOTO(rc, done, step_vbi(deck, c, &df, s));
  } else {
    GDR_CALL_GOTO(rc, done, step_sweep(deck, c, &df, nthreads, progress, s));
  }
done:
  defs_free(&df);
  if (rc < 0) {
    gdr_vbi_step_destroy(&s);
  }
  *out = s;
  return rc;
}

int gdr_vbi_step_write(const gdr_vbi_step *s, const char *stepdir)
{
  GDR_CHECK(s && stepdir, GDR_ERR_ARG, "gdr_vbi_step_write: bad arguments");
  if (s->sweep) {
    GDR_CALL(gdr_vbi_write_sweep(stepdir, (int)s->nrows, s->rows, s->nreal));
  } else {
    GDR_CALL(gdr_vbi_write_history(stepdir, s->ntraffic, (const char(*)[GDR_NAME_LEN])s->vehicle,
                                   s->naxles, s->rolls, s->nhist, s->hist));
    GDR_CALL(gdr_vbi_write_road(stepdir, s->road, s->road_x0, s->road_dx, s->nroad, s->road_z,
                                s->road_z2));
  }
  GDR_CALL(gdr_vbi_write_summary(stepdir, (int)s->nrows, s->rows));
  return 0;
}

void gdr_vbi_step_report(const gdr_vbi_step *s, FILE *log)
{
  if (!s || !log) {
    return;
  }
  if (s->sweep) {
    report_sweep(s, log);
  } else {
    report_vbi(s, log);
  }
}

void gdr_vbi_step_destroy(gdr_vbi_step **s)
{
  if (s && *s) {
    free((*s)->hist);
    free((*s)->road_z);
    free((*s)->road_z2);
    free((*s)->rows);
    free(*s);
    *s = NULL;
  }
}

int gdr_vbi_run_step(const gdr_deck *deck, int card, const char *stepdir,
                     const gdr_vbi_options *opt)
{
  GDR_CHECK(deck && stepdir, GDR_ERR_ARG, "gdr_vbi_run_step: bad arguments");
  GDR_CALL(check_step_card(deck, card, "gdr_vbi_run_step"));
  gdr_vbi_step *s = NULL;
  GDR_CALL(gdr_vbi_step_run(deck, card, opt ? opt->nthreads : 0, NULL, &s));
  int rc = gdr_vbi_step_write(s, stepdir);
  if (rc == 0) {
    gdr_vbi_step_report(s, opt ? opt->out : NULL);
  }
  gdr_vbi_step_destroy(&s);
  GDR_CALL(rc);
  return 0;
}

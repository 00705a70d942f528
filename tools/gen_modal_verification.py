#!/usr/bin/python3
"""Write the free-vibration verification decks of input/verification/ (references:
docs/verification.md, "Free vibration of plates").

Problems (every deck as S4R and S4 unless said):
  fv52-N-TYPE[-lumped].inp     NAFEMS FV52 shell variant: 10 x 10 x 1 m steel plate, hard simply
                               supported, N x N elements (N = 8, 16, 32), 10 modes; consistent
                               mass, and lumped mass for N = 16
  ssplate-thin-N-TYPE.inp      thin 10 x 10 x 0.05 m steel plate, hard simply supported, N x N
                               (N = 16, 32)
  freeplate-TYPE.inp           free-floating 2.0 x 1.3 x 0.02 m steel plate, 12 x 8, 12 modes
  freeplate-fine-TYPE.inp      the same plate at 24 x 16 and 48 x 32 (freeplate-finer-TYPE.inp),
                               the three levels of a convergence study
  nsm-ssplate-16-TYPE.inp      the thin plate at 16 x 16 with *NONSTRUCTURAL MASS of 0.6 rho h per
                               area (UNITS=MASS PER AREA)
  nsm-total-ssplate-16-TYPE.inp the same mass as 0.2 rho h per area plus a TOTAL MASS of
                               0.4 rho h a b shared in proportion to the structural mass
  fv15-N-TYPE.inp              NAFEMS FV15 clamped thin rhombic plate: side 10 m, 45 deg skew,
                               t = 0.05 m, N x N parallelograms, 6 modes; S4 and S3 (each
                               parallelogram split along its short diagonal) at N = 12, 24, 48,
                               S4R at N = 12 (on parallelograms S4R is S4), S8R at N = 6, 12
  fv52-N-s8r.inp               FV52 with S8R at N = 4, 8, 16 (consistent mass)
  eigen-err-nmodes.inp         *FREQUENCY asking for more modes than the model has equations
  eigen-err-density.inp        frequency step on a material without *DENSITY

Plates lie in the x-y plane, elements counter-clockwise about +z.  Only standard Abaqus
keywords are used, except the girder extension parameter MASS=LUMPED on *FREQUENCY.

Usage:
  gen_modal_verification.py                 write every deck into input/verification/
  gen_modal_verification.py --outdir DIR    the same into DIR
  gen_modal_verification.py --check         regenerate in memory and compare byte for byte with
                                            the committed decks (exit 1 on any difference),
                                            and re-read the FV15 decks to check their geometry
Output is deterministic: numbers are written with '%.15g'.
"""

import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_OUTDIR = os.path.normpath(os.path.join(HERE, "..", "input", "verification"))
GENERATOR = "tools/gen_modal_verification.py"

ELEMENT_TYPES = {"s4r": "S4R", "s4": "S4", "s3": "S3", "s8r": "S8R"}
PER_LINE = 8

STEEL_E = 200.0e9
STEEL_NU = 0.3
STEEL_RHO = 8000.0
KAPPA = 5.0 / 6.0

# NAFEMS FV52 (shell variant, "Test 21") targets, Hz
FV52_NAFEMS = [45.897, 109.44, 109.44, 167.89, 204.51, 204.51, 256.50, 256.50]

# NAFEMS FV15 (clamped thin rhombic plate) targets, Hz
FV15_NAFEMS = [7.938, 12.835, 17.941, 19.133, 24.009, 27.922]
FV15_SIDE, FV15_SKEW_DEG, FV15_H = 10.0, 45.0, 0.05
# S4R coincides with S4 on parallelograms (include/girder/shell.h), so it has the 12 x 12 deck only
FV15_MESHES = {"s4": (12, 24, 48), "s4r": (12,), "s3": (12, 24, 48), "s8r": (6, 12)}


def fmt(x):
    """Fixed, round-trip-safe number format; never writes '-0'."""
    s = "%.15g" % x
    if s in ("-0", "0"):
        return "0"
    return s


# ---------------------------------------------------------------------------------------------
# Closed forms (docs/verification.md), for the deck comments; the tests recompute them in C.

def kirchhoff_hz(a, b, h, m, n, e=STEEL_E, nu=STEEL_NU, rho=STEEL_RHO):
    d = e * h ** 3 / (12.0 * (1.0 - nu * nu))
    return 0.5 * math.pi * ((m / a) ** 2 + (n / b) ** 2) * math.sqrt(d / (rho * h))


def mindlin_hz(a, b, h, m, n, e=STEEL_E, nu=STEEL_NU, rho=STEEL_RHO, kappa=KAPPA):
    """Smaller root of J M w^4 - [J kGh k^2 + M (D k^2 + kGh)] w^2 + D kGh k^4 = 0."""
    d = e * h ** 3 / (12.0 * (1.0 - nu * nu))
    kgh = kappa * e / (2.0 * (1.0 + nu)) * h
    mm = rho * h
    jj = rho * h ** 3 / 12.0
    k2 = (m * math.pi / a) ** 2 + (n * math.pi / b) ** 2
    qa = jj * mm
    qb = jj * kgh * k2 + mm * (d * k2 + kgh)
    qc = d * kgh * k2 * k2
    w2 = (qb - math.sqrt(qb * qb - 4.0 * qa * qc)) / (2.0 * qa)
    return math.sqrt(w2) / (2.0 * math.pi)


def lowest(fun, count, nmax=8):
    vals = []
    for m in range(1, nmax + 1):
        for n in range(1, nmax + 1):
            vals.append((fun(m, n), m, n))
    vals.sort()
    return vals[:count]


# ---------------------------------------------------------------------------------------------
# Deck writing

class Deck:
    def __init__(self):
        self.lines = []

    def comment(self, *texts):
        for t in texts:
            self.lines.append(("** " + t).rstrip())

    def add(self, *lines):
        self.lines.extend(lines)

    def id_list(self, ids):
        ids = list(ids)
        for k in range(0, len(ids), PER_LINE):
            self.lines.append(", ".join(str(i) for i in ids[k:k + PER_LINE]))

    def nset(self, name, ids):
        self.add("*NSET, NSET=%s" % name)
        self.id_list(sorted(ids))

    def text(self):
        return "\n".join(self.lines) + "\n"


def order(etype):
    """Node intervals per element side: 2 for the 8-node S8R, 1 for the others."""
    return 2 if etype == "s8r" else 1


def s8_mesh(deck, nx, ny, point):
    """Nodes (NSET NALL) and S8R elements (ELSET EALL) of an nx x ny grid of 8-node elements:
    node (i, j) of the grid of half-elements (0 <= i <= 2 nx, 0 <= j <= 2 ny, no node where
    both are odd: the element centres) at point(i / (2 nx), j / (2 ny)) has id
    j (2 nx + 1) + i + 1; element corners counter-clockwise, then the midsides of edges 1-2,
    2-3, 3-4, 4-1.  Returns the node id map on the half-element grid."""
    mx, my = 2 * nx, 2 * ny

    def nid(i, j):
        return j * (mx + 1) + i + 1

    deck.add("*NODE, NSET=NALL")
    for j in range(my + 1):
        for i in range(mx + 1):
            if i % 2 == 1 and j % 2 == 1:
                continue
            x, y = point(i / mx, j / my)
            deck.add("%d, %s, %s, 0" % (nid(i, j), fmt(x), fmt(y)))
    deck.add("*ELEMENT, TYPE=S8R, ELSET=EALL")
    eid = 1
    for j in range(0, my, 2):
        for i in range(0, mx, 2):
            q = (nid(i, j), nid(i + 2, j), nid(i + 2, j + 2), nid(i, j + 2),
                 nid(i + 1, j), nid(i + 2, j + 1), nid(i + 1, j + 2), nid(i, j + 1))
            deck.add("%d, %s" % (eid, ", ".join("%d" % v for v in q)))
            eid += 1
    return nid


def plate_mesh(deck, a, b, nx, ny, etype):
    """Nodes (NSET NALL) and elements (ELSET EALL) of an a x b plate in the x-y plane; node
    (i, j) at x = i a / nx, y = j b / ny has id j (nx + 1) + i + 1.  Returns the node id map.
    S8R: s8_mesh, the map on the grid of half-elements."""
    if etype == "s8r":
        return s8_mesh(deck, nx, ny, lambda u, v: (a * u, b * v))

    def nid(i, j):
        return j * (nx + 1) + i + 1

    deck.add("*NODE, NSET=NALL")
    for j in range(ny + 1):
        for i in range(nx + 1):
            deck.add("%d, %s, %s, 0" % (nid(i, j), fmt(a * i / nx), fmt(b * j / ny)))
    deck.add("*ELEMENT, TYPE=%s, ELSET=EALL" % ELEMENT_TYPES[etype])
    eid = 1
    for j in range(ny):
        for i in range(nx):
            deck.add("%d, %d, %d, %d, %d" % (eid, nid(i, j), nid(i + 1, j), nid(i + 1, j + 1),
                                             nid(i, j + 1)))
            eid += 1
    return nid


def steel(deck, name="STEEL", density=True):
    deck.add("*MATERIAL, NAME=%s" % name, "*ELASTIC", "%s, %s" % (fmt(STEEL_E), fmt(STEEL_NU)))
    if density:
        deck.add("*DENSITY", fmt(STEEL_RHO))


def edge_sets(deck, nid, nx, ny):
    deck.nset("EDGEX0", [nid(0, j) for j in range(ny + 1)])
    deck.nset("EDGEX1", [nid(nx, j) for j in range(ny + 1)])
    deck.nset("EDGEY0", [nid(i, 0) for i in range(nx + 1)])
    deck.nset("EDGEY1", [nid(i, ny) for i in range(nx + 1)])


HARD_SS_COMMENT = (
    "Boundary (hard simple support): uz = 0 on all four edges; rx = 0 on the edges x = 0 and",
    "  x = a (EDGEX0, EDGEX1) and ry = 0 on y = 0 and y = b (EDGEY0, EDGEY1), i.e. the rotation",
    "  about the edge normal is fixed; in-plane ux, uy and drilling rz fixed at every node.",
)


def hard_ss_boundary(deck):
    deck.add("*BOUNDARY",
             "NALL, 1, 2",
             "NALL, 6, 6",
             "EDGEX0, 3, 4",
             "EDGEX1, 3, 4",
             "EDGEY0, 3, 3",
             "EDGEY0, 5, 5",
             "EDGEY1, 3, 3",
             "EDGEY1, 5, 5")


def frequency_step(deck, nmodes, lumped=False):
    deck.add("*STEP", "*FREQUENCY" + (", MASS=LUMPED" if lumped else ""), "%d" % nmodes,
             "*END STEP")


def ref_table(vals):
    return ", ".join("%.3f (%d,%d)" % v for v in vals)


def ss_plate_model(deck, title, a, b, n, etype, h):
    """Heading, n x n mesh with its edge sets, steel and the section of a plate a x b x h."""
    deck.add("*HEADING", title)
    nid = plate_mesh(deck, a, b, n, n, etype)
    edge_sets(deck, nid, n * order(etype), n * order(etype))
    steel(deck)
    deck.add("*SHELL SECTION, ELSET=EALL, MATERIAL=STEEL", fmt(h))


def fv52_deck(n, etype, lumped):
    a = b = 10.0
    h = 1.0
    title = "NAFEMS FV52 shell variant, %dx%d, %s, %s mass" % (
        n, n, ELEMENT_TYPES[etype], "lumped" if lumped else "consistent")
    d = Deck()
    d.comment(title,
              "Source: NAFEMS R0015, Selected Benchmarks for Natural Frequency Analysis (1987), "
              "FV52 shell variant (\"Test 21\"); docs/verification.md.",
              "Plate 10 m x 10 m x 1 m in the x-y plane, E = 200 GPa, nu = 0.3, rho = 8000 kg/m^3.",
              *HARD_SS_COMMENT)
    d.comment("Reference (NAFEMS), Hz: " + ", ".join("%.3f" % f for f in FV52_NAFEMS) + ".",
              "Mindlin closed form (kappa = 5/6, rotary inertia), Hz (m,n): "
              + ref_table(lowest(lambda m, k: mindlin_hz(a, b, h, m, k), 10)) + ".",
              "Quantity: the 10 lowest natural frequencies (step-1/frequencies.csv).",
              "Generated by %s." % GENERATOR)
    ss_plate_model(d, title, a, b, n, etype, h)
    hard_ss_boundary(d)
    frequency_step(d, 10, lumped)
    return d.text()


def rhombus_mesh(deck, side, skew_deg, n, etype):
    """Nodes (NSET NALL) and elements (ELSET EALL) of a rhombic plate in the x-y plane with sides
    along (1, 0) and (cos a, sin a), a = skew_deg: node (i, j) at i s (1, 0) + j s (cos a, sin a),
    s = side / n, has id j (n + 1) + i + 1.  Quadrilaterals (i, j), (i+1, j), (i+1, j+1),
    (i, j+1) are counter-clockwise about +z; a triangle deck splits each of them along its short
    diagonal, (i+1, j)-(i, j+1) for a < 90 deg, into two counter-clockwise triangles.  Returns
    the node id map.  S8R: s8_mesh, the map on the grid of half-elements."""
    ca, sa = math.cos(math.radians(skew_deg)), math.sin(math.radians(skew_deg))
    if etype == "s8r":
        return s8_mesh(deck, n, n, lambda u, v: (side * (u + v * ca), side * v * sa))

    def nid(i, j):
        return j * (n + 1) + i + 1

    deck.add("*NODE, NSET=NALL")
    for j in range(n + 1):
        for i in range(n + 1):
            deck.add("%d, %s, %s, 0" % (nid(i, j), fmt(side * (i + j * ca) / n),
                                        fmt(side * j * sa / n)))
    deck.add("*ELEMENT, TYPE=%s, ELSET=EALL" % ELEMENT_TYPES[etype])
    eid = 1
    for j in range(n):
        for i in range(n):
            q = (nid(i, j), nid(i + 1, j), nid(i + 1, j + 1), nid(i, j + 1))
            if etype == "s3":
                for tri in ((q[0], q[1], q[3]), (q[1], q[2], q[3])):
                    deck.add("%d, %d, %d, %d" % ((eid,) + tri))
                    eid += 1
            else:
                deck.add("%d, %d, %d, %d, %d" % ((eid,) + q))
                eid += 1
    return nid


def fv15_deck(n, etype):
    a, skew, h = FV15_SIDE, FV15_SKEW_DEG, FV15_H
    title = "NAFEMS FV15 clamped thin rhombic plate, %dx%d, %s" % (n, n, ELEMENT_TYPES[etype])
    d = Deck()
    d.comment(title,
              "Source: NAFEMS, The Standard NAFEMS Benchmarks, TNSB Rev. 3 (1990), and NAFEMS "
              "R0015, Selected Benchmarks",
              "  for Natural Frequency Analysis (1987), test FV15; docs/verification.md.",
              "Rhombic plate, side 10 m, skew 45 deg: corners (0, 0), (10, 0), (10 + 10 cos 45, "
              "10 sin 45), (10 cos 45, 10 sin 45);",
              "  t = 0.05 m (side / t = 200, thin), E = 200 GPa, nu = 0.3, rho = 8000 kg/m^3.",
              "Boundary: in-plane ux, uy and drilling rz fixed at every node (NALL 1, 2, 6); the "
              "four edges (NSET=EDGES)",
              "  clamped: uz, rx, ry fixed (3, 4, 5).",
              "Mesh: %d x %d divisions along the sides; every element is a 45 deg parallelogram."
              % (n, n))
    if etype == "s3":
        d.comment("Triangles: each parallelogram is split along its short diagonal "
                  "(i+1, j)-(i, j+1), the same direction",
                  "  throughout, which keeps the plate's symmetry under a half-turn about its "
                  "centre; no union-jack",
                  "  pattern, every inner node has six triangles.")
    d.comment("Reference (NAFEMS), Hz: " + ", ".join("%.3f" % f for f in FV15_NAFEMS) + ".",
              "Quantity: the 6 lowest natural frequencies (step-1/frequencies.csv), well "
              "separated, compared in ascending order.",
              "Generated by %s." % GENERATOR)
    d.add("*HEADING", title)
    nid = rhombus_mesh(d, a, skew, n, etype)
    m = n * order(etype)
    d.nset("EDGES", sorted({nid(i, j) for i in range(m + 1) for j in range(m + 1)
                            if i in (0, m) or j in (0, m)}))
    steel(d)
    d.add("*SHELL SECTION, ELSET=EALL, MATERIAL=STEEL", fmt(h),
          "*BOUNDARY", "NALL, 1, 2", "NALL, 6, 6", "EDGES, 3, 5")
    frequency_step(d, 6)
    return d.text()


def ssplate_thin_deck(n, etype):
    a = b = 10.0
    h = 0.05
    title = "Thin simply supported plate, %dx%d, %s" % (n, n, ELEMENT_TYPES[etype])
    d = Deck()
    d.comment(title,
              "Source: Kirchhoff plate, f_mn = (pi/2) [(m/a)^2 + (n/b)^2] sqrt(D / (rho h)), "
              "D = E h^3 / (12 (1 - nu^2)); docs/verification.md.",
              "Plate 10 m x 10 m x 0.05 m in the x-y plane, E = 200 GPa, nu = 0.3, "
              "rho = 8000 kg/m^3.",
              *HARD_SS_COMMENT)
    d.comment("Reference (Kirchhoff), Hz (m,n): "
              + ref_table(lowest(lambda m, k: kirchhoff_hz(a, b, h, m, k), 8)) + ".",
              "Quantity: the 8 lowest natural frequencies; the first 6 are checked.",
              "Generated by %s." % GENERATOR)
    ss_plate_model(d, title, a, b, n, etype, h)
    hard_ss_boundary(d)
    frequency_step(d, 8)
    return d.text()


NSM_FRACTION = 0.6  # non-structural mass per area / rho h of the nsm decks


def nsm_ssplate_deck(n, etype, total):
    """The thin plate of ssplate_thin_deck with a non-structural mass of NSM_FRACTION rho h per
    area, given per area (total = False) or as 1/3 per area plus 2/3 as a TOTAL MASS."""
    a = b = 10.0
    h = 0.05
    mns = NSM_FRACTION * STEEL_RHO * h
    ratio = math.sqrt(1.0 / (1.0 + NSM_FRACTION))
    title = "Thin simply supported plate with non-structural mass, %dx%d, %s%s" % (
        n, n, ELEMENT_TYPES[etype], ", per area and total" if total else "")
    d = Deck()
    d.comment(title,
              "The plate of ssplate-thin-%d-%s.inp with a non-structural mass of %s kg/m^2"
              % (n, etype, fmt(mns)),
              "  (%s rho h) on every element, smeared through the thickness like the plate's own"
              % fmt(NSM_FRACTION),
              "  mass, so M scales by 1 + %s and every frequency by sqrt(m / (m + m_ns)) = %.12f"
              % (fmt(NSM_FRACTION), ratio),
              "  of the plain plate's (same mesh, same element); docs/elements.md.",
              *HARD_SS_COMMENT)
    if total:
        d.comment("The mass is given as %s kg/m^2 (UNITS=MASS PER AREA) plus a TOTAL MASS of %s kg"
                  % (fmt(mns / 3.0), fmt(2.0 * mns / 3.0 * a * b)),
                  "  shared over the elements in proportion to their structural mass (default"
                  " DISTRIBUTION).")
    d.comment("Quantity: the 8 lowest natural frequencies against ssplate-thin-%d-%s.inp."
              % (n, etype),
              "Generated by %s." % GENERATOR)
    ss_plate_model(d, title, a, b, n, etype, h)
    if total:
        d.add("*NONSTRUCTURAL MASS, ELSET=EALL, UNITS=MASS PER AREA", fmt(mns / 3.0))
        d.add("*NONSTRUCTURAL MASS, ELSET=EALL, UNITS=TOTAL MASS", fmt(2.0 * mns / 3.0 * a * b))
    else:
        d.add("*NONSTRUCTURAL MASS, ELSET=EALL, UNITS=MASS PER AREA", fmt(mns))
    hard_ss_boundary(d)
    frequency_step(d, 8)
    return d.text()


def freeplate_deck(nx, ny, etype, level):
    a, b, h = 2.0, 1.3, 0.02
    title = "Free-floating plate, %dx%d, %s" % (nx, ny, ELEMENT_TYPES[etype])
    d = Deck()
    d.comment(title,
              "Source: an unsupported structure has six rigid-body modes at 0 Hz; no simple "
              "closed form exists for the free plate's elastic modes (docs/verification.md).",
              "Plate 2.0 m x 1.3 m x 0.02 m in the x-y plane, E = 200 GPa, nu = 0.3, "
              "rho = 8000 kg/m^3; mass 416 kg.",
              "Boundary: none (all six DOFs free at every node).",
              "Reference: modes 1-6 are rigid-body modes, 0 Hz; modes 7-12 are the elastic "
              "bending modes, checked by",
              "  convergence over the meshes 12x8 (freeplate-%s.inp), 24x16 (freeplate-fine-%s.inp)"
              % (etype, etype),
              "  and 48x32 (freeplate-finer-%s.inp); this deck is level %d of the three." % (etype, level),
              "Quantity: the 12 lowest natural frequencies.",
              "Generated by %s." % GENERATOR)
    d.add("*HEADING", title)
    plate_mesh(d, a, b, nx, ny, etype)
    steel(d)
    d.add("*SHELL SECTION, ELSET=EALL, MATERIAL=STEEL", fmt(h))
    frequency_step(d, 12)
    return d.text()


ERR_NMODES_ASKED = 500


def eigen_err_nmodes_deck():
    d = Deck()
    d.comment("Error path: *FREQUENCY asks for more modes than the model has free equations",
              "Source: girder's error contract (README, Errors and exit status): an input error "
              "names its deck and line, exit status 1.",
              "Plate 1 m x 1 m x 0.01 m steel, 2x2 S4R, every edge node clamped: 1 free node, 6 "
              "equations.",
              "Boundary: EDGES all six DOFs 0.",
              "Reference: girder exits with status 1 and a message naming this deck and line, "
              "%d modes asked." % ERR_NMODES_ASKED,
              "Generated by %s." % GENERATOR)
    d.add("*HEADING", "Error path: too many modes")
    nid = plate_mesh(d, 1.0, 1.0, 2, 2, "s4r")
    d.nset("EDGES", [nid(i, j) for j in range(3) for i in range(3) if (i, j) != (1, 1)])
    steel(d)
    d.add("*SHELL SECTION, ELSET=EALL, MATERIAL=STEEL", "0.01")
    d.add("*BOUNDARY", "EDGES, 1, 6")
    frequency_step(d, ERR_NMODES_ASKED)
    return d.text()


def eigen_err_density_deck():
    d = Deck()
    d.comment("Error path: frequency step on a material without *DENSITY",
              "Source: girder's error contract (README, Errors and exit status): a frequency "
              "step needs mass; error named, exit status 1.",
              "Plate 1 m x 1 m x 0.01 m, 2x2 S4R, material NODENSITY_STEEL has *ELASTIC only.",
              "Boundary: EDGES all six DOFs 0.",
              "Reference: girder exits with status 1 and a message naming NODENSITY_STEEL.",
              "Generated by %s." % GENERATOR)
    d.add("*HEADING", "Error path: no density")
    nid = plate_mesh(d, 1.0, 1.0, 2, 2, "s4r")
    d.nset("EDGES", [nid(i, j) for j in range(3) for i in range(3) if (i, j) != (1, 1)])
    steel(d, name="NODENSITY_STEEL", density=False)
    d.add("*SHELL SECTION, ELSET=EALL, MATERIAL=NODENSITY_STEEL", "0.01")
    d.add("*BOUNDARY", "EDGES, 1, 6")
    frequency_step(d, 3)
    return d.text()


def all_files():
    files = {}
    for etype in ("s4r", "s4"):
        for n in (8, 16, 32):
            files["fv52-%d-%s.inp" % (n, etype)] = fv52_deck(n, etype, False)
        files["fv52-16-%s-lumped.inp" % etype] = fv52_deck(16, etype, True)
        for n in (16, 32):
            files["ssplate-thin-%d-%s.inp" % (n, etype)] = ssplate_thin_deck(n, etype)
        files["nsm-ssplate-16-%s.inp" % etype] = nsm_ssplate_deck(16, etype, False)
        files["nsm-total-ssplate-16-%s.inp" % etype] = nsm_ssplate_deck(16, etype, True)
        files["freeplate-%s.inp" % etype] = freeplate_deck(12, 8, etype, 1)
        files["freeplate-fine-%s.inp" % etype] = freeplate_deck(24, 16, etype, 2)
        files["freeplate-finer-%s.inp" % etype] = freeplate_deck(48, 32, etype, 3)
    for n in (4, 8, 16):
        files["fv52-%d-s8r.inp" % n] = fv52_deck(n, "s8r", False)
    for etype, meshes in FV15_MESHES.items():
        for n in meshes:
            files["fv15-%d-%s.inp" % (n, etype)] = fv15_deck(n, etype)
    files["eigen-err-nmodes.inp"] = eigen_err_nmodes_deck()
    files["eigen-err-density.inp"] = eigen_err_density_deck()
    return files


def read_plate_deck(path):
    """Nodes, elements, node sets and element type of a plate deck written above."""
    nodes, elems, nsets, etype, kw, name = {}, {}, {}, None, None, None
    with open(path, encoding="ascii") as f:
        for raw in f:
            line = raw.strip()
            if not line or line.startswith("**"):
                continue
            if line.startswith("*"):
                parts = [p.strip().upper() for p in line.split(",")]
                kw = parts[0]
                opts = dict(p.split("=", 1) for p in parts[1:] if "=" in p)
                if kw == "*ELEMENT":
                    etype = opts["TYPE"]
                if kw == "*NSET":
                    name = opts["NSET"]
                    nsets[name] = set()
                continue
            vals = [v.strip() for v in line.split(",") if v.strip()]
            if kw == "*NODE":
                nodes[int(vals[0])] = tuple(float(v) for v in vals[1:4])
            elif kw == "*ELEMENT":
                elems[int(vals[0])] = [int(v) for v in vals[1:]]
            elif kw == "*NSET":
                nsets[name].update(int(v) for v in vals)
    return nodes, elems, nsets, etype


def check_fv15(path, n, etype):
    """Geometry of an FV15 deck as read back: every element counter-clockwise about +z, convex,
    the elements tile the rhombus exactly, EDGES is exactly the nodes on its four sides and a
    triangle's edges include its parallelogram's short diagonal.  Returns the failures."""
    nodes, elems, nsets, written = read_plate_deck(path)
    fails = []
    if written != ELEMENT_TYPES[etype]:
        fails.append("element type %s" % written)
    a, th = FV15_SIDE, math.radians(FV15_SKEW_DEG)
    area = 0.0
    for eid, conn in elems.items():
        p = [nodes[k] for k in conn[:4]]   # an S8R: its corners (midside nodes checked below)
        if len(conn) == 8:
            for j in range(4):
                mid = [(p[j][k] + p[(j + 1) % 4][k]) / 2.0 for k in range(3)]
                if math.dist(mid, nodes[conn[4 + j]]) > 1e-9 * a:
                    fails.append("element %d: midside node %d off its edge's middle"
                                 % (eid, conn[4 + j]))
        for j in range(len(p)):
            q0, q1, q2 = p[j], p[(j + 1) % len(p)], p[(j + 2) % len(p)]
            turn = (q1[0] - q0[0]) * (q2[1] - q1[1]) - (q1[1] - q0[1]) * (q2[0] - q1[0])
            if turn <= 0.0:
                fails.append("element %d not convex counter-clockwise about +z" % eid)
                break
        area += 0.5 * sum(p[j][0] * p[(j + 1) % len(p)][1] - p[(j + 1) % len(p)][0] * p[j][1]
                          for j in range(len(p)))
        if len(conn) == 3:
            # the longest side of each triangle is a side of the parallelogram or its short
            # diagonal: the long diagonal would be longer than both sides
            side = max(math.dist(p[j][:2], p[(j + 1) % 3][:2]) for j in range(3))
            if side > a / n * (1 + 1e-9):
                fails.append("triangle %d spans the long diagonal" % eid)
    if abs(area - a * a * math.sin(th)) > 1e-9 * a * a:
        fails.append("elements cover %.12g m^2, the rhombus %.12g" % (area, a * a * math.sin(th)))
    if len(elems) != n * n * (2 if etype == "s3" else 1):
        fails.append("%d elements" % len(elems))

    def on_side(x, y):
        t = y / math.sin(th)          # coordinate along the skewed side
        s = x - t * math.cos(th)      # coordinate along the x axis
        return min(abs(s), abs(s - a), abs(t), abs(t - a)) < 1e-9 * a

    edges = {k for k, q in nodes.items() if on_side(q[0], q[1])}
    if nsets.get("EDGES") != edges or len(edges) != 4 * n * order(etype):
        fails.append("EDGES is not exactly the %d nodes of the four sides"
                     % (4 * n * order(etype)))
    if any(q[2] != 0.0 for q in nodes.values()):
        fails.append("a node off the plane z = 0")
    return ["%s: %s" % (os.path.basename(path), f) for f in fails]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
        epilog="Runs with Debian's python3 by its shebang (tools/gen_modal_verification.py ...); standard library only.")
    ap.add_argument("--outdir", default=DEFAULT_OUTDIR)
    ap.add_argument("--check", action="store_true",
                    help="compare the decks in --outdir with a fresh generation")
    args = ap.parse_args()
    files = all_files()
    if args.check:
        bad = 0
        for name in sorted(files):
            path = os.path.join(args.outdir, name)
            try:
                with open(path, encoding="ascii", newline="") as f:
                    same = f.read() == files[name]
            except OSError:
                same = False
            if not same:
                print("differs or missing: %s" % path)
                bad += 1
        print("%d decks checked, %d differ" % (len(files), bad))
        geometry = 0
        for etype, meshes in FV15_MESHES.items():
            for n in meshes:
                path = os.path.join(args.outdir, "fv15-%d-%s.inp" % (n, etype))
                if os.path.exists(path):
                    fails = check_fv15(path, n, etype)
                    for f in fails:
                        print("FAIL: " + f)
                    geometry += len(fails)
        print("FV15 geometry: %d failures" % geometry)
        return 1 if bad or geometry else 0
    os.makedirs(args.outdir, exist_ok=True)
    for name in sorted(files):
        with open(os.path.join(args.outdir, name), "w", encoding="ascii", newline="\n") as f:
            f.write(files[name])
    print("wrote %d decks into %s" % (len(files), args.outdir))
    return 0


if __name__ == "__main__":
    sys.exit(main())

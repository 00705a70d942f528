#!/usr/bin/python3
"""ccx_interop.py — run girder's verification decks that use only standard keywords through
CalculiX (ccx) as they are, and compare the two programs' results deck by deck.

For every deck of input/verification/ (or those given) whose cards are all standard Abaqus /
CalculiX keywords (girder's own keywords and parameters make a deck girder-only: it is listed
as skipped, with the keyword), the script runs `girder run` and `ccx -i` on an unchanged copy
and compares:
  - a static step: the displacements ccx prints for the deck's *NODE PRINT sets (its .dat)
    against girder's displacements.csv of the same step (written for the same sets): the
    component of largest magnitude in girder's table, as the ratio ccx / girder;
  - a frequency step: the first (up to six) frequencies of ccx's eigenvalue table against
    girder's frequencies.csv, as the largest |ratio - 1|.
Each deck is then classed by what ccx makes of its elements (ccx expands shells into one layer
of bricks: S4 into C3D8I, S4R into C3D8R, S3 into C3D6; beams into C3D20R; springs and masses
are its own) and by its boundary conditions (rotations prescribed at shell nodes reach ccx's
expanded nodes through its "knots", which stiffen symmetry planes badly: the quarter and octant
models of the classical shell problems, the rotated patches). Where ccx is a fair reference,
the S4 plates, the decks form mesh series of one problem; --bands checks that in each series
the two programs converge to one answer (the deviation shrinks with every refinement and is
within 2 % on the finest mesh) and exits 1 otherwise; every other deck is printed with its
class.

With --examples DIR (Debian's calculix-ccx-test puts CalculiX's own test decks in
/usr/share/doc/calculix-ccx-test/examples/test) it runs instead every deck there with girder's
element types (S4, S4R, S3, S8R, B31), unchanged, through girder, and says which run and why
the others do not (girder's first error); exit 1 when girder refuses one for another reason than
a keyword or parameter it names as not supported.

usage: ccx_interop.py [DECK ...] [--girder PATH] [--ccx PATH] [--keep DIR] [--bands]
                      [--skip-missing] [--timeout S]
       ccx_interop.py --examples DIR [--girder PATH]
Standard library only.
"""

import argparse
import csv
import glob
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# the keywords ccx 2.20 reads with the meaning girder gives them
STANDARD = {"HEADING", "NODE", "ELEMENT", "NSET", "ELSET", "MATERIAL", "ELASTIC", "DENSITY",
            "SHELL SECTION", "BEAM SECTION", "SPRING", "MASS", "BOUNDARY", "STEP", "END STEP",
            "STATIC", "FREQUENCY", "CLOAD", "DLOAD", "NODE PRINT", "EL PRINT", "NODE FILE",
            "EL FILE", "INCLUDE", "ORIENTATION"}
# girder's own parameters of standard keywords (a deck using one is girder-only)
GIRDER_PARAMS = {("FREQUENCY", "MASS"), ("FREQUENCY", "SOLVER")}

# The mesh series of S4 plates, coarse to fine: ccx (C3D8I bricks) and girder must converge to
# one answer on each (docs/verification.md, "Every standard deck through CalculiX").
SERIES = {
    "free plate": ["freeplate-s4.inp", "freeplate-fine-s4.inp", "freeplate-finer-s4.inp"],
    "FV15 rhombic plate": ["fv15-12-s4.inp", "fv15-24-s4.inp", "fv15-48-s4.inp"],
    "FV52 plate": ["fv52-8-s4.inp", "fv52-16-s4.inp", "fv52-32-s4.inp"],
    "thin simply supported plate": ["ssplate-thin-16-s4.inp", "ssplate-thin-32-s4.inp"],
}
FINEST_BAND = 0.02
CLASSES = ["S4, no prescribed rotations", "S4, prescribed rotations", "S4R", "S3", "S8R",
           "beams, springs, masses"]


def cards(path, seen=None):
    """(keyword, {param: value}, line) of a deck and its *INCLUDE files, comments left out."""
    seen = seen if seen is not None else set()
    out = []
    path = os.path.abspath(path)
    if path in seen:
        return out
    seen.add(path)
    with open(path, encoding="utf-8", errors="replace") as f:
        for no, line in enumerate(f, 1):
            if not line.startswith("*") or line.startswith("**"):
                continue
            parts = [p.strip() for p in line[1:].split(",")]
            kw = re.sub(r"\s+", " ", parts[0]).upper()
            params = {}
            for p in parts[1:]:
                k, _, v = p.partition("=")
                if k:
                    params[re.sub(r"\s+", " ", k).upper()] = v.strip()
            out.append((kw, params, no))
            if kw == "INCLUDE" and "INPUT" in params:
                out += cards(os.path.join(os.path.dirname(path), params["INPUT"]), seen)
    return out


def classify(cs):
    """None and the class of a standard deck, or the reason it is girder-only."""
    types, rotations = set(), False
    in_boundary = False
    for kw, params, no in cs:
        if kw not in STANDARD:
            return f"*{kw} (line {no})", None
        for k in params:
            if (kw, k) in GIRDER_PARAMS:
                return f"*{kw}, {k}= (line {no})", None
        if kw == "ELEMENT":
            types.add(params.get("TYPE", "").upper())
        in_boundary = kw == "BOUNDARY"
    del in_boundary
    return None, types


def boundary_rotations(path):
    """1 if the deck prescribes a rotation DOF (4-6) of some node."""
    text = open(path, encoding="utf-8", errors="replace").read()
    block = re.findall(r"^\*BOUNDARY[^\n]*\n((?:[^*\n][^\n]*\n|\*\*[^\n]*\n)*)", text,
                       re.M | re.I)
    for b in block:
        for line in b.splitlines():
            if line.startswith("**") or not line.strip():
                continue
            f = [x.strip().upper() for x in line.split(",")]
            if len(f) >= 2 and f[1] in ("ENCASTRE", "XSYMM", "YSYMM", "ZSYMM"):
                return True
            try:
                a = int(f[1])
                b2 = int(f[2]) if len(f) > 2 and f[2] else a
            except (ValueError, IndexError):
                continue
            if b2 >= 4 or a >= 4:
                return True
    return False


def deck_class(types, rot):
    if "S8R" in types:
        return "S8R"
    shells = types & {"S4", "S4R", "S3"}
    if shells - {"S4"}:
        return "S4R" if "S4R" in shells else "S3"
    if types - shells:
        return "beams, springs, masses"
    return "S4, prescribed rotations" if rot else "S4, no prescribed rotations"


def steps_of(cs):
    """The procedure of each step: 'static' or 'frequency'."""
    out = []
    for kw, _, _ in cs:
        if kw == "STATIC":
            out.append("static")
        elif kw == "FREQUENCY":
            out.append("frequency")
    return out


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def ccx_displacements(dat):
    """{(node, component): value} of the first time's displacement blocks of a ccx .dat."""
    out, t0 = {}, None
    lines = open(dat, errors="replace").read().splitlines()
    i = 0
    while i < len(lines):
        m = re.match(r"\s*displacements \(vx,vy,vz\) for set (\S+) and time\s+(\S+)", lines[i])
        if not m:
            i += 1
            continue
        t = float(m.group(2))
        if t0 is None:
            t0 = t
        i += 1
        while i < len(lines) and not lines[i].strip():
            i += 1
        while i < len(lines) and lines[i].strip():
            f = lines[i].split()
            if t == t0 and len(f) >= 4:
                for c in range(3):
                    out[(int(f[0]), c)] = float(f[1 + c])
            i += 1
    return out


def ccx_frequencies(dat):
    """The frequencies [Hz] of the first eigenvalue table of a ccx .dat."""
    lines = open(dat, errors="replace").read().splitlines()
    for i, line in enumerate(lines):
        if "E I G E N V A L U E   O U T P U T" in line:
            out = []
            for row in lines[i + 1:]:
                f = row.split()
                if len(f) >= 4 and f[0].isdigit():
                    out.append(float(f[3]))
                elif out and not row.strip():
                    break
            return out
    return []


def compare(deck, work, girder, ccx, timeout):
    """(quantity, girder value, ccx value, deviation) of the deck's first step, or an error."""
    name = os.path.splitext(os.path.basename(deck))[0]
    gdir = os.path.join(work, "girder")
    r = subprocess.run([girder, "run", deck, "-o", gdir, "--quiet"], capture_output=True,
                       text=True, timeout=timeout)
    if r.returncode != 0:
        return ("girder failed: " + (r.stderr.strip().splitlines() or ["?"])[-1],)
    cdir = os.path.join(work, "ccx")
    os.makedirs(cdir)
    src = os.path.dirname(os.path.abspath(deck))
    for f in os.listdir(src):
        if f.endswith((".inp", ".inc")):
            shutil.copy(os.path.join(src, f), cdir)
    try:
        r = subprocess.run([ccx, "-i", name], cwd=cdir, capture_output=True, text=True,
                           timeout=timeout)
    except subprocess.TimeoutExpired:
        return (f"ccx took more than {timeout} s",)
    dat = os.path.join(cdir, name + ".dat")
    if r.returncode != 0 or not os.path.exists(dat) or "*ERROR" in r.stdout:
        err = [ln for ln in r.stdout.splitlines() if "ERROR" in ln] or ["exit %d" % r.returncode]
        return ("ccx refused: " + err[0].strip(),)
    kind = steps_of(cards(deck))[0]
    if kind == "frequency":
        g = [float(row["freq_hz"]) for row in read_csv(os.path.join(gdir, "step-1",
                                                                    "frequencies.csv"))]
        c = ccx_frequencies(dat)
        top = max(g + c + [0.0])
        g = [f for f in g if f > 1e-4 * top]  # rigid-body modes (a free plate) left out
        c = [f for f in c if f > 1e-4 * top]
        n = min(6, len(g), len(c))
        if n == 0:
            return ("no frequencies to compare",)
        dev = max(abs(c[k] / g[k] - 1) for k in range(n))
        return (f"f1..f{n} [Hz]", g[0], c[0], dev)
    rows = read_csv(os.path.join(gdir, "step-1", "displacements.csv"))
    cd = ccx_displacements(dat)
    best = None
    for row in rows:
        for k, col in enumerate(("ux_m", "uy_m", "uz_m")):
            v = float(row[col])
            key = (int(row["node"]), k)
            if key in cd and (best is None or abs(v) > abs(best[1])):
                best = (key, v)
    if best is None or best[1] == 0.0:
        return ("no printed displacements to compare (*NODE PRINT)",)
    c = cd[best[0]]
    comp = "xyz"[best[0][1]]
    return (f"u{comp} node {best[0][0]} [m]", best[1], c, c / best[1] - 1)


def run_examples(folder, girder, timeout):
    """CalculiX's example decks with shell or beam elements through girder, unchanged; the number
    of them that girder refuses for another reason than a keyword or parameter it does not have
    (those it names: the deck uses what girder does not support)."""
    decks = []
    for path in sorted(glob.glob(os.path.join(folder, "*.inp"))):
        types = {p.get("TYPE", "").upper() for kw, p, _ in cards(path) if kw == "ELEMENT"}
        if types & {"S4", "S4R", "S3", "S8R", "B31"}:
            decks.append((path, types))
    ok, bad = 0, 0
    with tempfile.TemporaryDirectory(prefix="girder-ccx-examples-") as tmp:
        for path, types in decks:
            name = os.path.basename(path)
            shutil.copy(path, tmp)
            r = subprocess.run([girder, "run", os.path.join(tmp, name), "-o",
                                os.path.join(tmp, name + ".out"), "--quiet"],
                               capture_output=True, text=True, timeout=timeout)
            err = [ln for ln in r.stderr.splitlines() if ln.startswith("error:")]
            ok += r.returncode == 0
            unsupported = any("unknown or unsupported keyword" in e or
                              "is not supported by girder" in e for e in err)
            bad += r.returncode != 0 and not unsupported
            print(f"{name:24s} {','.join(sorted(types)):12s} " +
                  ("runs" if r.returncode == 0 else
                   "girder refuses: " + (err[0] if err else "exit %d" % r.returncode)))
    print(f"ccx examples: {ok} of {len(decks)} shell and beam decks run in girder unchanged")
    return bad


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("decks", nargs="*")
    ap.add_argument("--girder", default=os.path.join(ROOT, "build", "girder"))
    ap.add_argument("--ccx", default="ccx")
    ap.add_argument("--keep")
    ap.add_argument("--bands", action="store_true")
    ap.add_argument("--skip-missing", action="store_true")
    ap.add_argument("--timeout", type=float, default=600)
    ap.add_argument("--examples")
    a = ap.parse_args()
    if a.examples:
        if not os.path.isdir(a.examples):
            print(f"ccx_interop: {a.examples} not found" + (": skipped" if a.skip_missing else ""))
            return 0 if a.skip_missing else 2
        return 1 if run_examples(a.examples, a.girder, a.timeout) else 0
    if shutil.which(a.ccx) is None:
        print(f"ccx_interop: {a.ccx} not found" + (": skipped" if a.skip_missing else ""))
        return 0 if a.skip_missing else 2
    decks = a.decks or sorted(glob.glob(os.path.join(ROOT, "input", "verification", "*.inp")))
    tmp = a.keep or tempfile.mkdtemp(prefix="girder-ccx-interop-")
    rows = []
    for deck in decks:
        name = os.path.basename(deck)
        cs = cards(deck)
        why, types = classify(cs)
        if why:
            print(f"{name:40s} girder-only: {why}")
            continue
        cls = deck_class(types, boundary_rotations(deck))
        work = os.path.join(tmp, os.path.splitext(name)[0])
        shutil.rmtree(work, ignore_errors=True)
        os.makedirs(work)
        res = compare(deck, work, a.girder, a.ccx, a.timeout)
        if len(res) == 1:
            print(f"{name:40s} {cls:28s} {res[0]}")
            rows.append((name, cls, None))
            continue
        q, g, c, dev = res
        sign = " (opposite sign)" if g * c < 0 else ""
        print(f"{name:40s} {cls:28s} {q:22s} girder {g:.6g} ccx {c:.6g} "
              f"({100 * dev:+.2f} %){sign}")
        rows.append((name, cls, dev))
    if not a.keep:
        shutil.rmtree(tmp, ignore_errors=True)
    for cls in CLASSES:
        devs = [abs(d) for n, c, d in rows if c == cls and d is not None]
        if devs:
            print(f"class {cls}: {len(devs)} decks compared, |deviation| {100 * min(devs):.2f} "
                  f".. {100 * max(devs):.2f} %")
    bad = check_series({n: d for n, c, d in rows})
    return 1 if a.bands and bad else 0


def check_series(dev):
    """Each series of S4 plates: |deviation| shrinking with the mesh, the finest within
    FINEST_BAND; the number of series that fail (a series whose decks were not run is
    skipped)."""
    bad = 0
    for name, decks in SERIES.items():
        d = [dev.get(k) for k in decks]
        if any(v is None for v in d):
            if any(k in dev for k in decks):
                print(f"series {name}: a deck was not compared")
                bad += 1
            continue
        shrinks = all(abs(d[k + 1]) < abs(d[k]) for k in range(len(d) - 1))
        ok = shrinks and abs(d[-1]) <= FINEST_BAND
        print(f"series {name}: " + ", ".join(f"{100 * v:+.2f} %" for v in d) +
              (" converging, finest within %.0f %%" % (100 * FINEST_BAND) if ok else
               " NOT converging to one answer within %.0f %%" % (100 * FINEST_BAND)))
        bad += not ok
    return bad


if __name__ == "__main__":
    sys.exit(main())

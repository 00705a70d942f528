#!/usr/bin/python3
"""S8R against S4R on a *BOX GIRDER deck: accuracy per equation and per second (docs/elements.md,
"S8R on the box girder").

The reference is the S4R girder refined: levels x1, x2, x4 of tools/refine.py (NX and the split
around the section doubled per level), for each mode the Richardson extrapolation from the three
with the order they show when that order lies in 1 ... 2.5, else the x4 value (a mode that does
not converge at a regular rate, such as one governed by point bearings, which are log-singular
in the plane); the finest level's mode shapes for matching. Against it run, each with the deck's frequency step
only:
  S4R x1, S4R x2      the deck as given and once refined (the levels above);
  S8R same mesh       TYPE=S8R on the deck's own NX and split (the same elements, about three
                      times the nodes);
  S8R same DOF        TYPE=S8R on NX / 2 and the split of NAROUND * 2 / 3 (about the deck's own
                      node count, so the same equations as S4R x1).
Every run's modes are matched to the reference's first N by shape (MAC of the translations at
each run's nodes against the nearest node of the reference mesh at the same station x), pairs by
decreasing MAC, each mode once. Per run: equations, the frequency step's time (assembly, factor
and eigen solve as girder prints them, asking for the N modes compared; the median of --repeat
runs; the modes for the matching, 10 more, come from one further run), the error of each
matched mode against the reference, their RMS and largest.

Output: OUT.csv (one row per reference mode: the reference, and per run its frequency, error
and MAC) and a summary per run on stdout.

Usage: s8r_study.py DECK [--modes 20] [--repeat 3] [-o OUT] [--girder build/girder] [--keep DIR]
                    [--reuse]
Needs Debian's python3-numpy and python3-vtk9 (tools/setup.sh). The x4 level of box40 is
76,800 elements (about 460,000 equations): a few minutes and about 3 GiB on one core.
"""

import argparse
import csv
import math
import os
import re
import statistics
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import refine  # noqa: E402  (the refinement levels, runs and readers of tools/refine.py)

STEP_TIME = re.compile(r"time \[s\]: assembly ([0-9.]+), factor ([0-9.]+), Lanczos ([0-9.]+)")


def with_card(text, changes):
    """The deck text with the *BOX GIRDER card's parameters changed (name -> value; None
    removes the parameter)."""
    out = []
    for line, _ in refine.joined_lines(text):
        s = line.strip()
        if re.match(r"^\*\s*BOX\s+GIRDER\b", s.upper()):
            head, params = refine.box_card_params(s)
            kept = [(n, v) for n, v in params if refine.norm_name(n) not in changes]
            kept += [(n, v) for n, v in changes.items() if v is not None]
            out.append(", ".join([head] + [n if v is None else "%s=%s" % (n, v)
                                           for n, v in kept]))
        else:
            out.append(line)
    return "\n".join(refine.frequency_step_only(out)) + "\n"


def set_modes(text, nmodes):
    """The first *FREQUENCY asking nmodes."""
    lines, out, in_freq = text.split("\n"), [], False
    for line in lines:
        s = line.strip()
        if in_freq and s and not s.startswith("**"):
            f = [x.strip() for x in s.split(",")]
            f[0] = str(nmodes)
            line, in_freq = ", ".join(f), False
        elif re.match(r"^\*\s*FREQUENCY\b", s.upper()):
            in_freq = True
        out.append(line)
    return "\n".join(out)


def run(girder, text, name, work, env, repeat, reuse, timed=None):
    """Run the deck: repeat timed runs of `timed` (the same deck asking the compared number of
    modes; None: text itself), then text once for the results if it differs (it asks more modes
    for the matching; reuse: read the results and times an earlier call left in work). Returns
    its equations, frequency step times, frequencies, node coordinates and mode shapes."""
    path = os.path.join(work, name + ".inp")
    tpath = os.path.join(work, name + ".times")
    step = os.path.join(work, name, "step-1")
    if reuse and os.path.exists(tpath):
        with open(tpath) as f:
            neq, *times = [float(v) for v in f.read().split()]
        neq = int(neq)
    else:
        times = []
        tp = os.path.join(work, name + "-timed.inp")
        with open(tp if timed else path, "w") as f:
            f.write(timed or text)
        for r in range(repeat):
            step, _, neq, log = refine.run_level(girder, tp if timed else path,
                                                 os.path.join(work, name), None, env)
            m = STEP_TIME.search(log)
            if not m:
                raise SystemExit("s8r_study.py: no frequency step times in the log of %s" % name)
            times.append(sum(float(g) for g in m.groups()))
        if timed:
            with open(path, "w") as f:
                f.write(text)
            step, _, neq, _ = refine.run_level(girder, path, os.path.join(work, name), None, env)
        with open(tpath, "w") as f:
            f.write(" ".join(str(v) for v in [neq] + times) + "\n")
    freqs, _ = refine.read_freqs(os.path.join(step, "frequencies.csv"))
    shapes, x = [], None
    for k in range(len(freqs)):
        x, u = refine.read_vtu(os.path.join(step, "mode-%d.vtu" % (k + 1)))
        shapes.append(u)
    return {"name": name, "neq": neq, "times": times, "freqs": freqs, "x": x, "shapes": shapes}


def nearest(xr, xs):
    """For each point of xs the index of the nearest point of xr at the same station x (the
    nearest station when none matches to 1 mm)."""
    key = np.round(xr[:, 0] * 1000.0).astype(np.int64)
    order = np.argsort(key, kind="stable")
    keys = key[order]
    out = np.empty(len(xs), dtype=np.int64)
    for i, p in enumerate(xs):
        k = int(round(p[0] * 1000.0))
        lo, hi = np.searchsorted(keys, k), np.searchsorted(keys, k, side="right")
        if lo == hi:  # no node at this station: the nearest station
            j = min(max(lo, 1), len(keys) - 1)
            k = keys[j] if abs(keys[j] - k) < abs(keys[j - 1] - k) else keys[j - 1]
            lo, hi = np.searchsorted(keys, k), np.searchsorted(keys, k, side="right")
        cand = order[lo:hi]
        d = np.sum((xr[cand] - p) ** 2, axis=1)
        out[i] = cand[int(np.argmin(d))]
    return out


def match(ref, r, nmodes):
    """Reference mode -> (run's mode index, MAC), pairs by decreasing MAC, each once."""
    idx = nearest(ref["x"], r["x"])
    pairs = []
    for a in range(nmodes):
        ua = ref["shapes"][a][idx].ravel()
        for b in range(len(r["freqs"])):
            pairs.append((refine.mac(ua, r["shapes"][b].ravel()), a, b))
    pairs.sort(reverse=True)
    got, used = {}, set()
    for m, a, b in pairs:
        if a not in got and b not in used:
            got[a] = (b, m)
            used.add(b)
    return got


# Observed orders taken as credible for the extrapolation (bilinear elements converge at 2 on
# smooth modes; point bearings and re-entrant corners lower it).
ORDER_RANGE = (1.0, 2.5)


def reference(f1, f2, f4):
    """(reference frequency, observed order, kind): the Richardson extrapolation of the three
    levels with their observed order when it lies in ORDER_RANGE, else the finest level (a mode
    that does not converge at a regular rate: its extrapolation would not be a reference)."""
    d1, d2 = f1 - f2, f2 - f4
    p = math.log2(d1 / d2) if d1 * d2 > 0 else float("nan")
    if ORDER_RANGE[0] <= p <= ORDER_RANGE[1]:
        return f4 - d2 / (2.0 ** p - 1.0), p, "richardson"
    return f4, p, "x4"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("deck")
    ap.add_argument("--modes", type=int, default=20)
    ap.add_argument("--repeat", type=int, default=3, help="timed runs of each compared mesh")
    ap.add_argument("-o", "--out", default=None)
    ap.add_argument("--girder", default=os.path.join(refine.ROOT, "build", "girder"))
    ap.add_argument("--keep", default=None)
    ap.add_argument("--reuse", action="store_true",
                    help="take the runs an earlier call left in --keep instead of running again")
    a = ap.parse_args()
    with open(a.deck) as f:
        text = f.read()
    out = a.out or os.path.splitext(os.path.basename(a.deck))[0] + "-s8r"
    work = a.keep or tempfile.mkdtemp(prefix="girder-s8r-")
    os.makedirs(work, exist_ok=True)
    env = dict(os.environ)
    env.setdefault("OMP_THREAD_LIMIT", "1")
    env.setdefault("OPENBLAS_NUM_THREADS", "1")
    nx, c, k, w, how = refine.base_split(a.girder, a.deck, text, work, env)
    print("base mesh: NX %d, c, k, w = %d, %d, %d (%s)" % (nx, c, k, w, how), flush=True)
    nm, extra = a.modes, a.modes + 10
    lev = {}
    for f in (1, 2, 4):
        print("S4R x%d ..." % f, flush=True)
        timed = refine.refine_deck(text, f, nm, (nx, c, k, w)) if f == 2 else None
        lev[f] = run(a.girder, refine.refine_deck(text, f, nm if f == 1 else extra,
                                                  (nx, c, k, w)),
                     "s4r-x%d" % f, work, env, a.repeat if f < 4 else 1, a.reuse, timed)
    split = {"N CANTILEVER": c, "N BAY": k, "N WEB": w, "NAROUND": None}
    same_mesh = dict(split, **{"TYPE": "S8R"})
    naround = 2 * c + 4 * k + 3 * w  # the deck's own split around (three webs, two cells)
    same_dof = {"TYPE": "S8R", "NX": nx // 2, "NAROUND": int(round(naround * 2 / 3)),
                "N CANTILEVER": None, "N BAY": None, "N WEB": None}
    runs = [lev[1], lev[2]]
    for name, ch in (("s8r-same-mesh", same_mesh), ("s8r-same-dof", same_dof)):
        print("%s ..." % name, flush=True)
        runs.append(run(a.girder, set_modes(with_card(text, ch), extra), name, work, env,
                        a.repeat, a.reuse, set_modes(with_card(text, ch), nm)))
    ref = lev[4]
    fref = []
    m12, m14 = match(ref, lev[1], nm), match(ref, lev[2], nm)
    for q in range(nm):
        f1, f2, f4 = lev[1]["freqs"][m12[q][0]], lev[2]["freqs"][m14[q][0]], ref["freqs"][q]
        fref.append(reference(f1, f2, f4))
    cols = ["mode", "ref_hz", "order", "ref_kind", "s4r_x4_hz"]
    rows = [[q + 1, fref[q][0], fref[q][1], fref[q][2], ref["freqs"][q]] for q in range(nm)]
    reg = [q for q in range(nm) if fref[q][2] == "richardson"]
    print("reference: %d of %d modes the Richardson value (observed order %.1f ... %.1f), the "
          "others the x4 value (modes %s)" % (len(reg), nm, ORDER_RANGE[0], ORDER_RANGE[1],
                                              ", ".join(str(q + 1) for q in range(nm)
                                                        if q not in reg)))
    for r in runs:
        got = match(ref, r, nm)
        err = []
        for q in range(nm):
            b, m = got[q]
            e = 100.0 * (r["freqs"][b] / fref[q][0] - 1.0)
            err.append(e)
            rows[q] += [r["freqs"][b], e, m]
        cols += ["%s_hz" % r["name"], "%s_err_pct" % r["name"], "%s_mac" % r["name"]]
        t = r["times"]
        worst = max(range(nm), key=lambda q: abs(err[q]))
        wr = max(reg, key=lambda q: abs(err[q]))
        print("%-14s %7d equations, frequency step %.3f s (median of %d: %s); modes 1-%d: RMS "
              "%.2f %%, max %+.2f %% (mode %d), min MAC %.3f; the %d Richardson modes: RMS "
              "%.2f %%, max %+.2f %% (mode %d)"
              % (r["name"], r["neq"], statistics.median(t), len(t),
                 " ".join("%.3f" % v for v in t), nm,
                 math.sqrt(sum(e * e for e in err) / nm), err[worst], worst + 1,
                 min(got[q][1] for q in range(nm)), len(reg),
                 math.sqrt(sum(err[q] ** 2 for q in reg) / len(reg)), err[wr], wr + 1))
    with open(out + ".csv", "w", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(["# s8r_study.py %s: frequencies [Hz], errors [%%] against ref_hz (Richardson "
                     "of S4R x1/x2/x4 where ref_kind says so, else the x4 value), MAC against the x4 shape"
                     % a.deck])
        wr.writerow(cols)
        for row in rows:
            wr.writerow([("%.6g" % v) if isinstance(v, float) else v for v in row])
    print("wrote %s.csv; work files in %s" % (out, work))
    return 0


if __name__ == "__main__":
    sys.exit(main())

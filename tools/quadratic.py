#!/usr/bin/python3
"""quadratic.py — write a copy of a deck whose S4 / S4R elements are S8R.

    tools/quadratic.py IN.inp OUT.inp

Each quadrilateral n1 n2 n3 n4 becomes an S8R n1 n2 n3 n4 m12 m23 m34 m41 with the same id,
its midside nodes at the middle of the straight edges (one node per edge, shared by the two
elements on it), numbered from the largest node id of the file up, in the order the edges are
first met. The new nodes are written as a *NODE card right after the first *NODE card's data,
taking that card's NSET=. Each node set listed on *NSET data lines that holds both ends of an
edge also takes the edge's midside node (a support line or a section keeps its whole edge).
Only the given file is read: a deck that keeps its mesh in an *INCLUDE file is converted by
running this on the included file. *NSET, GENERATE ranges are refused (their midside nodes
would not be a range), and so are files with quads beside other shells (S3), which an S8R
mesh cannot share nodes with. Standard library only.
"""
import sys

from deckfile import card_name, is_data, param


def scan(lines):
    """Nodes (id -> coordinates), the quads (id -> 4 nodes) and the node sets (name -> ids)."""
    nodes, quads, sets, card, quad_card, nset = {}, {}, {}, None, False, None
    for no, line in enumerate(lines, 1):
        if line.startswith("*") and not line.startswith("**"):
            card = card_name(line)
            t = (param(line, "TYPE") or "").upper()
            quad_card = card == "ELEMENT" and t in ("S4", "S4R")
            if card == "ELEMENT" and t == "S3":
                sys.exit(f"line {no}: S3 elements cannot share nodes with S8R")
            if card == "NSET":
                nset = (param(line, "NSET") or "").upper()
                if any(p.strip().upper() == "GENERATE" for p in line.split(",")[1:]):
                    sys.exit(f"line {no}: *NSET, GENERATE is not supported")
            continue
        if not is_data(line):
            continue
        f = [x.strip() for x in line.split(",") if x.strip()]
        if card == "NODE":
            nodes[int(f[0])] = [float(x) for x in f[1:4]] + [0.0] * (3 - len(f[1:4]))
        elif card == "ELEMENT" and quad_card:
            if len(f) != 5:
                sys.exit(f"line {no}: expected an element id and 4 nodes")
            quads[int(f[0])] = [int(x) for x in f[1:]]
        elif card == "NSET":
            sets.setdefault(nset, set()).update(int(x) for x in f if x.lstrip("-").isdigit())
    return nodes, quads, sets


def midsides(nodes, quads):
    """Edge (a, b), a < b -> its midside node id and coordinates, in the order first met."""
    nxt, mid = max(nodes) + 1, {}
    for q in quads.values():
        for k in range(4):
            a, b = q[k], q[(k + 1) % 4]
            key = (min(a, b), max(a, b))
            if key not in mid:
                x = [0.5 * (u + v) for u, v in zip(nodes[a], nodes[b])]
                mid[key] = (nxt, x)
                nxt += 1
    return mid


def convert(lines):
    nodes, quads, sets = scan(lines)
    mid = midsides(nodes, quads)
    out, card, quad_card, node_cards, nset = [], None, False, 0, None
    pending = False  # the new nodes go after the first *NODE card's data

    def flush():
        out.append("*NODE" + (", NSET=" + first_nset if first_nset else ""))
        for (n, x) in mid.values():
            out.append("%d, %.17g, %.17g, %.17g" % (n, x[0], x[1], x[2]))

    first_nset = None
    for line in lines:
        keyword = line.startswith("*") and not line.startswith("**")
        if keyword and pending:
            flush()
            pending = False
        if keyword:
            card = card_name(line)
            quad_card = False
            if card == "NODE":
                node_cards += 1
                if node_cards == 1:
                    first_nset = param(line, "NSET")
                    pending = True
            if card == "ELEMENT" and (param(line, "TYPE") or "").upper() in ("S4", "S4R"):
                quad_card = True
                line = ", ".join("TYPE=S8R" if p.strip().upper().startswith("TYPE") else p.strip()
                                 for p in line.split(","))
            if card == "NSET":
                nset = (param(line, "NSET") or "").upper()
            out.append(line)
            continue
        if quad_card and is_data(line):
            eid = int(line.split(",")[0])
            q = quads[eid]
            m = [mid[(min(q[k], q[(k + 1) % 4]), max(q[k], q[(k + 1) % 4]))][0] for k in range(4)]
            out.append(", ".join(str(v) for v in [eid] + q + m))
            continue
        if card == "NSET" and is_data(line) and sets.get(nset) is not None:
            s = sets[nset]
            more = [str(n) for (a, b), (n, _) in mid.items() if a in s and b in s]
            sets[nset] = None  # the midside nodes once, after the set's first data line
            out.append(line)
            for k in range(0, len(more), 16):  # Abaqus's 16 entries per data line
                out.append(", ".join(more[k:k + 16]))
            continue
        out.append(line)
    if pending:
        flush()
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        lines = f.read().splitlines()
    with open(sys.argv[2], "w") as f:
        f.write("\n".join(convert(lines)) + "\n")


if __name__ == "__main__":
    main()

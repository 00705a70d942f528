#!/usr/bin/python3
"""triangulate.py — write a copy of a deck whose S4 / S4R elements are S3 pairs.

    tools/triangulate.py IN.inp OUT.inp [--diagonal short|13|24]

Each quadrilateral n1 n2 n3 n4 becomes two triangles numbered the same way round (so their
normals are the quad's): split along its shorter diagonal by default, or always along n1-n3
(--diagonal 13: n1 n2 n3, n1 n3 n4) or n2-n4 (--diagonal 24: n1 n2 n4, n2 n3 n4). The first
triangle keeps the quad's id, the second takes the quad's id plus an offset (the smallest
power of ten above every element id of the file), and each element set that lists the quad's
id (an *ELEMENT card's ELSET=, an *ELSET data line) lists both. Only the given file is read
(node coordinates for the short diagonal too): a deck that keeps its mesh in an *INCLUDE
file is triangulated by running this on the included file. *ELSET, GENERATE ranges of
quads are refused (their second triangles would not be a range). Standard library only.
"""
import math
import sys

from deckfile import card_name, is_data, param


def read_nodes_and_ids(lines):
    """The nodes' coordinates, the largest element id and the ids of the quads."""
    nodes, max_id, card, quads, quad_card = {}, 0, None, set(), False
    for line in lines:
        if line.startswith("*") and not line.startswith("**"):
            card = card_name(line)
            quad_card = card == "ELEMENT" and (param(line, "TYPE") or "").upper() in ("S4", "S4R")
            continue
        if not is_data(line):
            continue
        f = [x.strip() for x in line.split(",")]
        if card == "NODE":
            nodes[int(f[0])] = [float(x) for x in f[1:4]] + [0.0] * (3 - len(f[1:4]))
        elif card == "ELEMENT":
            max_id = max(max_id, int(f[0]))
            if quad_card:
                quads.add(int(f[0]))
    return nodes, max_id, quads


def split(quad, nodes, diagonal):
    n1, n2, n3, n4 = quad
    if diagonal == "short":
        d13 = math.dist(nodes[n1], nodes[n3])
        d24 = math.dist(nodes[n2], nodes[n4])
        diagonal = "13" if d13 <= d24 else "24"
    if diagonal == "13":
        return (n1, n2, n3), (n1, n3, n4)
    return (n1, n2, n4), (n2, n3, n4)


def triangulate(lines, diagonal):
    nodes, max_id, quads = read_nodes_and_ids(lines)
    offset = 10 ** (len(str(max_id)))
    out, card, split_card, gen = [], None, False, False
    for no, line in enumerate(lines, 1):
        if line.startswith("*") and not line.startswith("**"):
            card = card_name(line)
            split_card = False
            if card == "ELEMENT":
                t = (param(line, "TYPE") or "").upper()
                if t in ("S4", "S4R"):
                    split_card = True
                    line = ", ".join(
                        "TYPE=S3" if p.strip().upper().startswith("TYPE") else p.strip()
                        for p in line.split(","))
            if card == "ELSET":
                gen = any(p.strip().upper() == "GENERATE" for p in line.split(",")[1:])
            out.append(line)
            continue
        if split_card and is_data(line):
            f = [int(x) for x in line.split(",") if x.strip()]
            if len(f) != 5:
                sys.exit(f"line {no}: expected an element id and 4 nodes")
            a, b = split(f[1:], nodes, diagonal)
            out.append("%d, %d, %d, %d" % ((f[0],) + a))
            out.append("%d, %d, %d, %d" % ((f[0] + offset,) + b))
            continue
        if card == "ELSET" and is_data(line):
            ids = [x.strip() for x in line.split(",") if x.strip()]
            if gen:
                if any(x.isdigit() and int(x) in quads for x in ids):
                    sys.exit(f"line {no}: *ELSET, GENERATE over split elements is not supported")
            else:
                more = [str(int(x) + offset) for x in ids if x.isdigit() and int(x) in quads]
                line = ", ".join(ids + more)
        out.append(line)
    return out


def main():
    args = sys.argv[1:]
    diagonal = "short"
    if "--diagonal" in args:
        i = args.index("--diagonal")
        diagonal = args[i + 1]
        del args[i:i + 2]
    if len(args) != 2 or diagonal not in ("short", "13", "24"):
        sys.exit(__doc__)
    with open(args[0]) as f:
        lines = f.read().splitlines()
    with open(args[1], "w") as f:
        f.write("\n".join(triangulate(lines, diagonal)) + "\n")


if __name__ == "__main__":
    main()

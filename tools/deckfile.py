"""deckfile.py — the few line-level helpers of an Abaqus-style deck shared by the mesh
rewriting tools (tools/triangulate.py, tools/quadratic.py). Standard library only."""


def card_name(line):
    """The keyword of a keyword line, upper case, without the star."""
    return line[1:].split(",")[0].strip().upper()


def param(line, name):
    """The value of parameter name (upper case) on a keyword line, or None."""
    for p in line.split(",")[1:]:
        k, _, v = p.partition("=")
        if k.strip().upper() == name:
            return v.strip()
    return None


def is_data(line):
    """True for a data line (not blank, not a keyword or comment line)."""
    s = line.strip()
    return s != "" and not s.startswith("*")

"""Readers of OpenFOAM ascii files the case tests check: the lists of a
lagrangian cloud's fields and its positions (v1912 'positions' format),
plain or gzip-compressed (a case with writeCompression on writes name.gz)."""
import gzip
import os
import re


def read_text(path):
    """The text of an OpenFOAM file, from path or, if absent, path.gz."""
    if not os.path.exists(path) and os.path.exists(path + ".gz"):
        with gzip.open(path + ".gz", "rt") as f:
            return f.read()
    with open(path) as f:
        return f.read()


def field(path):
    """An OpenFOAM ascii list after the FoamFile header: "N ( entries )",
    or "N{value}" when all N entries are equal (scalars, labels, vectors)."""
    text = read_text(path)
    text = text[text.index("}", text.index("FoamFile")) + 1:]
    text = re.sub(r"//.*", "", text)
    uniform = re.search(r"(\d+)\s*\{([^}]*)\}", text)
    if uniform:
        value = uniform.group(2).strip()
        value = tuple(map(float, value[1:-1].split())) if value.startswith("(") else float(value)
        return [value] * int(uniform.group(1))
    if "(" not in text:
        return []
    body = text[text.index("(") + 1:text.rindex(")")].strip()
    if body.startswith("("):
        return [tuple(map(float, v.split())) for v in re.findall(r"\(([^()]*)\)", body)]
    return [float(v) for v in body.split()]


def positions(path):
    """The points of a cloud's positions file: '(x y z) celli' entries."""
    text = read_text(path)
    return [tuple(map(float, m)) for m in
            re.findall(r"\(([-0-9.eE+]+) ([-0-9.eE+]+) ([-0-9.eE+]+)\) -?\d+", text)]

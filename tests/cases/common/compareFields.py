#!/usr/bin/python3
"""Compare OpenFOAM ASCII fields of two time folders cell by cell.

    compareFields.py [--tol REL] TIMEDIR_A TIMEDIR_B FIELD [FIELD ...]
        For each field: max |a - b| (vector norm for vectors) over the
        internalField, divided by max |a|. Prints one line per field and
        exits 1 if any relative difference exceeds REL (default 1e-6).

    compareFields.py --patch-sum FILE PATCH
        Prints "sum=<sum of values> sumAbs=<sum of |values|> n=<count>" of the
        patch's value entry of FILE (e.g. phi on a cyclic patch).

Reads volScalarField / volVectorField / surfaceScalarField files written with
writeFormat ascii, internalField uniform or nonuniform (also the N{value}
short form). Only the Python standard library and numpy.
"""

import argparse
import os
import re
import sys

import numpy as np

_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|[-+]?(?:nan|inf)",
                     re.IGNORECASE)
_NCOMP = {"scalar": 1, "vector": 3, "symmTensor": 6, "sphericalTensor": 1,
          "tensor": 9}


def _strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.DOTALL)
    return re.sub(r"//[^\n]*", " ", text)


def _field_class(text):
    m = re.search(r"\bclass\s+(\w+)\s*;", text)
    return m.group(1) if m else ""


def _ncomp_of_class(cls):
    for name, n in _NCOMP.items():
        if name[0].upper() + name[1:] in cls:
            return n
    return 1


def _parse_value(text, pos, ncomp):
    """Parse 'uniform v' or 'nonuniform List<T> N (...)' starting at pos.
    Returns an (n, ncomp) array (n = 1 for uniform)."""
    m = re.compile(r"\s*(uniform|nonuniform)\s*").match(text, pos)
    if not m:
        raise ValueError("expected uniform/nonuniform at offset %d" % pos)
    pos = m.end()
    if m.group(1) == "uniform":
        if ncomp == 1:
            n = _NUMBER.match(text, pos)
            return np.array([[float(n.group(0))]])
        end = text.index(")", pos)
        vals = [float(x) for x in _NUMBER.findall(text[pos:end + 1])]
        return np.array([vals[:ncomp]])

    m = re.compile(r"List<(\w+)>\s*(\d+)\s*([({])").match(text, pos)
    if not m:
        raise ValueError("cannot parse nonuniform list at offset %d" % pos)
    ncomp = _NCOMP.get(m.group(1), ncomp)
    size = int(m.group(2))
    pos = m.end()
    if m.group(3) == "{":            # N{value}: all entries equal
        end = text.index("}", pos)
        vals = [float(x) for x in _NUMBER.findall(text[pos:end])]
        return np.tile(np.array(vals[:ncomp]), (size, 1))
    # The list body holds only numbers and parentheses; find its end.
    end = text.index(";", pos)
    nums = _NUMBER.findall(text[pos:end])
    if len(nums) < size * ncomp:
        raise ValueError("list has %d numbers, expected %d" % (len(nums), size * ncomp))
    return np.array(nums[:size * ncomp], dtype=float).reshape(size, ncomp)


def read_file(path):
    with open(path) as f:
        text = _strip_comments(f.read())
    if re.search(r"\bformat\s+binary\s*;", text):
        raise ValueError("%s: binary format, need writeFormat ascii" % path)
    return text


def read_internal(path):
    """internalField of a field file as an (nCells, ncomp) array; a uniform
    field gives one row (broadcasts against the other field)."""
    text = read_file(path)
    m = re.search(r"\binternalField\b", text)
    if not m:
        raise ValueError("%s: no internalField" % path)
    return _parse_value(text, m.end(), _ncomp_of_class(_field_class(text)))


def read_patch_value(path, patch):
    text = read_file(path)
    b = re.search(r"\bboundaryField\b", text)
    if not b:
        raise ValueError("%s: no boundaryField" % path)
    m = re.compile(r"\b%s\s*\{" % re.escape(patch)).search(text, b.end())
    if not m:
        raise ValueError("%s: no patch %s" % (path, patch))
    v = re.compile(r"\bvalue\b").search(text, m.end())
    close = text.index("}", m.end())
    if not v or v.start() > close:
        raise ValueError("%s: patch %s has no value entry" % (path, patch))
    return _parse_value(text, v.end(), _ncomp_of_class(_field_class(text)))


def magnitude(a):
    return np.sqrt((a * a).sum(axis=1))


def compare(dir_a, dir_b, fields, tol):
    ok = True
    for name in fields:
        a = read_internal(os.path.join(dir_a, name))
        b = read_internal(os.path.join(dir_b, name))
        if a.shape[0] != b.shape[0] and 1 not in (a.shape[0], b.shape[0]):
            print("%-4s size mismatch: %d vs %d" % (name, a.shape[0], b.shape[0]))
            ok = False
            continue
        diff = magnitude(a - b).max()
        scale = max(magnitude(a).max(), magnitude(b).max())
        rel = diff / scale if scale > 0 else diff
        passed = rel <= tol
        ok = ok and passed
        print("%-4s n=%d  max|a-b| = %.3e  max|a| = %.3e  relative = %.3e  (tol %.1e) %s"
              % (name, max(a.shape[0], b.shape[0]), diff, scale, rel, tol,
                 "ok" if passed else "FAIL"))
    return ok


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--tol", type=float, default=1e-6)
    p.add_argument("--patch-sum", nargs=2, metavar=("FILE", "PATCH"))
    p.add_argument("args", nargs="*")
    o = p.parse_args()
    try:
        if o.patch_sum:
            v = read_patch_value(*o.patch_sum)
            print("sum=%.6e sumAbs=%.6e n=%d" % (v.sum(), np.abs(v).sum(), v.shape[0]))
            return 0
        if len(o.args) < 3:
            p.error("need TIMEDIR_A TIMEDIR_B FIELD...")
        return 0 if compare(o.args[0], o.args[1], o.args[2:], o.tol) else 1
    except (OSError, ValueError) as e:
        print("compareFields.py: error: %s" % e, file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())

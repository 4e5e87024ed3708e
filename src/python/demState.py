"""The one reader (and writer) of burdenFoam's DEM state files
(src/dem/Simulation.C, version 2) in Python, used by burdenAnalysis, the
case tests and the benchmarks, and the case tables a state is checked
against. On PYTHONPATH once etc/bashrc is sourced: `import demState`.

A state names its materials (with density) and size classes, which
processor's part of how many it is, and its particle columns, and ends with
the CRC-32 of everything before the checksum line: the reader checks it.
"""
import gzip
import math
import os
import zlib

from foamDictionary import foam_dict  # noqa: F401 (case_tables; callers use it too)

HEADER = "burdenFoamDemState 2"
COLUMNS = ("id material sizeClass radius x y z vx vy vz wx wy wz fx fy fz tx ty tz"
           " rtx rty rtz rollingLimit imageX imageY imageZ asleep quietSteps"
           " 4*(wall [nx ny nz sx sy sz])")


class StateError(ValueError):
    pass


def verified_text(path):
    """The lines of a state before its checksum line, checked against it
    (gzip-compressed or not)."""
    if not os.path.isfile(path):
        raise StateError(f"DEM state file '{path}' not found")
    with open(path, "rb") as f:
        data = f.read()
    if data[:2] == b"\x1f\x8b":     # written with writeCompression on
        try:
            data = gzip.decompress(data)
        except (OSError, EOFError) as error:
            raise StateError(f"'{path}': compressed DEM state cannot be read "
                             f"({error}): cut short or damaged")
    if not data.startswith(HEADER.encode() + b"\n"):
        raise StateError(f"'{path}' is not a burdenFoam DEM state of version 2 "
                         f"(first line is not '{HEADER}')")
    cut = data.rfind(b"\nchecksum ")
    try:
        stored = int(data[cut + 10:].split()[0], 16) if cut >= 0 else None
    except (ValueError, IndexError):
        stored = None
    if stored is None or zlib.crc32(data[:cut + 1]) != stored:
        raise StateError(f"'{path}': checksum missing or wrong: the file is "
                         "cut short, or was changed after it was written")
    return data[:cut + 1].decode().split("\n")


def read_arrays(path):
    """The particles as numpy arrays id, material, sizeClass, radius, x, y,
    z, speed, with the state's own tables: densities and materialNames (by
    material index), classNames (by size class index)."""
    import numpy as np
    lines = verified_text(path)
    try:
        k = 4
        n_mat = int(lines[k].split()[1])
        mat_rows = [line.split() for line in lines[k + 1:k + 1 + n_mat]]
        densities = [float.fromhex(t[2]) for t in mat_rows]
        material_names = [t[0] for t in mat_rows]
        k += 1 + n_mat
        n_cls = int(lines[k].split()[1])
        class_names = [line.split()[0] for line in lines[k + 1:k + 1 + n_cls]]
        k += 1 + n_cls + 1
        if not lines[k].startswith("particles "):
            raise ValueError("no 'particles' line after the tables")
        n = int(lines[k].split()[1])
        rows = lines[k + 1:k + 1 + n]
        if len(rows) < n:
            raise ValueError("file ends before the last particle")
        ids = np.empty(n, dtype=np.int64)
        mat = np.empty(n, dtype=np.int64)
        cls = np.empty(n, dtype=np.int64)
        h = np.empty((n, 7))
        fromhex = float.fromhex
        for j, line in enumerate(rows):
            t = line.split()
            ids[j], mat[j], cls[j] = int(t[0]), int(t[1]), int(t[2])
            h[j] = [fromhex(v) for v in t[3:10]]
    except (ValueError, IndexError) as e:
        raise StateError(f"'{path}': cannot read the particles ({e})")
    if n and (mat.min() < 0 or mat.max() >= len(densities)):
        raise StateError(f"'{path}': a particle's material index is not in "
                         f"the state's {len(densities)} materials")
    if n and class_names and (cls.min() < 0 or cls.max() >= len(class_names)):
        raise StateError(f"'{path}': a particle's size class index "
                         f"{int(cls.max())} is not in the state's "
                         f"{len(class_names)} size classes")
    return {"id": ids, "material": mat, "sizeClass": cls, "radius": h[:, 0],
            "x": h[:, 1], "y": h[:, 2], "z": h[:, 3],
            "speed": np.sqrt((h[:, 4:7]**2).sum(axis=1)),
            "densities": densities, "materialNames": material_names,
            "classNames": class_names}


def read_state(path):
    """dict: materials [(name, density)], sizeClasses [(name, diameter,
    material)], part (rank, of), particles [dict per particle with id,
    material, sizeClass, radius, x, y, z, vx, vy, vz, speed]."""
    lines = verified_text(path)
    k = 3
    part = tuple(int(v) for v in lines[k].split()[1::2])
    k += 1
    n_mat = int(lines[k].split()[1])
    materials = []
    for line in lines[k + 1:k + 1 + n_mat]:
        t = line.split()
        materials.append((t[0], float.fromhex(t[2])))
    k += 1 + n_mat
    n_cls = int(lines[k].split()[1])
    classes = []
    for line in lines[k + 1:k + 1 + n_cls]:
        t = line.split()
        classes.append((t[0], float.fromhex(t[2]), t[4]))
    k += 1 + n_cls + 1                  # the columns line
    n = int(lines[k].split()[1])
    particles = []
    for line in lines[k + 1:k + 1 + n]:
        t = line.split()
        h = [float.fromhex(v) for v in t[3:10]]
        particles.append({
            "id": int(t[0]), "material": int(t[1]), "sizeClass": int(t[2]),
            "radius": h[0], "x": h[1], "y": h[2], "z": h[3],
            "vx": h[4], "vy": h[5], "vz": h[6],
            "speed": math.sqrt(h[4]**2 + h[5]**2 + h[6]**2),
        })
    if len(particles) != n:
        raise StateError(f"{path}: {len(particles)} particles, the header says {n}")
    return {"materials": materials, "sizeClasses": classes, "part": part,
            "particles": particles}


def read_particles(path):
    return read_state(path)["particles"]


def case_tables(case):
    """(materials [(name, density)], sizeClasses [(name, diameter,
    material)]) of a case's constant/demProperties, in the case's order."""
    d = foam_dict(os.path.join(case, "constant", "demProperties"))
    materials = [(name, float(m["density"])) for name, m in d["materials"].items()
                 if isinstance(m, dict)]
    classes = [(name, float(c["diameter"]), c["material"])
               for name, c in d["sizeClasses"].items() if isinstance(c, dict)]
    return materials, classes


def write_particles(path, particles, case):
    """Writes a DEM state holding only the given particles at rest, for
    demProperties' initialState or a restart of `case` (its materials and
    size classes are written as the state's tables): dicts with radius, x,
    y, z and optional material, sizeClass (the case's indices, default 0)
    and vx, vy, vz."""
    materials, classes = case_tables(case)
    h = float.hex
    lines = [HEADER, f"time {h(0.0)} steps 0 nextId {len(particles)}",
             f"initial 0 {h(0.0)}", "part 0 of 1", f"materials {len(materials)}"]
    lines += [f"{name} density {h(rho)} shearModulus {h(0.0)} poissonRatio {h(0.0)}"
              f" restitution {h(0.0)} slidingFriction {h(0.0)}"
              f" rollingFriction {h(0.0)} wall 0" for name, rho in materials]
    lines.append(f"sizeClasses {len(classes)}")
    lines += [f"{name} diameter {h(d)} material {m}" for name, d, m in classes]
    lines += [f"columns {COLUMNS}", f"particles {len(particles)}"]
    for i, p in enumerate(particles):
        values = [p["radius"], p["x"], p["y"], p["z"],
                  p.get("vx", 0.0), p.get("vy", 0.0), p.get("vz", 0.0)] + [0.0]*13
        lines.append(f"{i} {p.get('material', 0)} {p.get('sizeClass', 0)} "
                     + " ".join(h(float(v)) for v in values)
                     + " 0 0 0 0 0 -1 -1 -1 -1")
    lines.append("springs 0")
    body = ("\n".join(lines) + "\n").encode()
    with open(path, "wb") as f:
        f.write(body + f"checksum {zlib.crc32(body):08x}\n".encode())


def read_decomposed(case, time):
    """The particles of a parallel run's processor*/<time>/demState files,
    by id; raises if an id is on two processors."""
    import glob
    merged = {}
    for path in sorted(glob.glob(os.path.join(case, "processor*", time, "demState"))):
        for p in read_particles(path):
            if p["id"] in merged:
                raise ValueError(f"particle {p['id']} on two processors")
            p["processor"] = path.split(os.sep)[-3]
            merged[p["id"]] = p
    return merged

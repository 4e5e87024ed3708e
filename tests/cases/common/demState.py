"""Reader and writer of burdenFoam's DEM state files (src/dem/Simulation.C,
version 2), and the case tables a state is checked against.

A state names its materials (with density) and size classes, which
processor's part of how many it is, and its particle columns, and ends with
the CRC-32 of everything before the checksum line: the reader checks it.
"""
import gzip
import math
import os
import re
import subprocess
import zlib

HEADER = "burdenFoamDemState 2"
COLUMNS = ("id material sizeClass radius x y z vx vy vz wx wy wz fx fy fz tx ty tz"
           " rtx rty rtz rollingLimit imageX imageY imageZ asleep quietSteps"
           " 4*(wall [nx ny nz sx sy sz])")


class StateError(ValueError):
    pass


def verified_text(path):
    """The lines of a state before its checksum line, checked against it."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:2] == b"\x1f\x8b":     # written with writeCompression on
        data = gzip.decompress(data)
    if not data.startswith(HEADER.encode() + b"\n"):
        raise StateError(f"{path}: not a burdenFoam DEM state of version 2")
    cut = data.rfind(b"\nchecksum ")
    if cut < 0:
        raise StateError(f"{path}: no checksum line (cut short?)")
    body = data[:cut + 1]
    stored = int(data[cut + 10:].split()[0], 16)
    if zlib.crc32(body) != stored:
        raise StateError(f"{path}: checksum does not match the contents")
    return body.decode().split("\n")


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


def foam_dict(path):
    """An OpenFOAM dictionary file as nested Python dicts of strings, read
    through `foamDictionary -expand` (#include, $variables and #eval done by
    OpenFOAM itself)."""
    text = subprocess.run(["foamDictionary", "-precision", "17", "-expand", path], check=True,
                          capture_output=True, text=True).stdout
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    root, stack, current, word = {}, [], None, ""
    current = root
    for ch in text:
        if ch == "{":
            child = {}
            current[word.strip()] = child
            stack.append(current)
            current, word = child, ""
        elif ch == "}":
            current, word = stack.pop(), ""
        elif ch == ";":
            parts = word.split(None, 1)
            if parts:
                current[parts[0]] = parts[1].strip() if len(parts) == 2 else ""
            word = ""
        else:
            word += ch
    root.pop("", None)
    return root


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

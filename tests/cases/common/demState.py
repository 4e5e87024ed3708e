"""Reader of burdenFoam's DEM state files (src/dem/Simulation.C, version 1):
the particles with id, size class, radius, position and velocity."""
import math


def read_particles(path):
    with open(path) as f:
        lines = f.read().split("\n")
    if lines[0] != "burdenFoamDemState 1":
        raise ValueError(f"{path}: not a burdenFoam DEM state")
    i = next(k for k, line in enumerate(lines) if line.startswith("particles "))
    n = int(lines[i].split()[1])
    particles = []
    for line in lines[i + 1:i + 1 + n]:
        t = line.split()
        h = [float.fromhex(v) for v in t[3:10]]
        particles.append({
            "id": int(t[0]), "material": int(t[1]), "sizeClass": int(t[2]),
            "radius": h[0], "x": h[1], "y": h[2], "z": h[3],
            "vx": h[4], "vy": h[5], "vz": h[6],
            "speed": math.sqrt(h[4]**2 + h[5]**2 + h[6]**2),
        })
    return particles


def write_particles(path, particles):
    """Writes a DEM state holding only the given particles at rest, for
    demProperties' initialState: dicts with radius, x, y, z and optional
    material, sizeClass (indices, default 0) and vx, vy, vz."""
    h = float.hex
    lines = ["burdenFoamDemState 1", f"time {h(0.0)} steps 0 nextId {len(particles)}",
             f"initial 0 {h(0.0)}", f"particles {len(particles)}"]
    for i, p in enumerate(particles):
        values = [p["radius"], p["x"], p["y"], p["z"],
                  p.get("vx", 0.0), p.get("vy", 0.0), p.get("vz", 0.0)] + [0.0]*13
        lines.append(f"{i} {p.get('material', 0)} {p.get('sizeClass', 0)} "
                     + " ".join(h(float(v)) for v in values)
                     + " 0 0 0 0 0 -1 -1 -1 -1")
    lines.append("springs 0")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def read_decomposed(case, time):
    """The particles of a parallel run's processor*/<time>/demState files,
    by id; raises if an id is on two processors."""
    import glob
    import os
    merged = {}
    for path in sorted(glob.glob(os.path.join(case, "processor*", time, "demState"))):
        for p in read_particles(path):
            if p["id"] in merged:
                raise ValueError(f"particle {p['id']} on two processors")
            p["processor"] = path.split(os.sep)[-3]
            merged[p["id"]] = p
    return merged

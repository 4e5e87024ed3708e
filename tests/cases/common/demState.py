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
            "speed": math.sqrt(h[4]**2 + h[5]**2 + h[6]**2),
        })
    return particles

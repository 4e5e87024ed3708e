#!/usr/bin/python3
"""Deterministic scene for the DEM-vs-LIGGGHTS speed benchmark.

Writes into OUTDIR (all lengths in m, SI units throughout):

  scene.json     every parameter of the scene (materials, geometry, dt, step
                 counts of the three phases, neighbour settings, file names);
                 this is the single source of truth for both engines.
  scene.in       the same numbers as LIGGGHTS `variable` commands
                 (included by liggghts/in.bench).
  scene.txt      scene.json flattened to key=value lines
                 (phases.0.steps=21852, material.particle.G=10000000.0, ...),
                 read by ourDem.C (our engine's driver).
  bed.data       LIGGGHTS data file (atom_style sphere:
                 id type diameter density x y z), the bed particles.
  particles.csv  the same bed particles for our engine:
                 id,x,y,z,diameter,density   (zero initial velocity)
  stream.csv     the falling-stream particles, added at the start of phase 3:
                 id,x,y,z,diameter,density,vx,vy,vz
  stream.in      the same stream as LIGGGHTS commands (create_atoms + set).

Everything is generated from a fixed seed with numpy's PCG64 generator, so the
files are identical on every run with the same arguments.
"""

import argparse
import json
import math
import os

import numpy as np

# ---------------------------------------------------------------- parameters
SEED = 20240521

DIAMETERS = [0.005, 0.008, 0.011]   # m, equal MASS fractions
DENSITY = 3500.0                    # kg/m^3

# particle material (paper Table 1)
G_P = 1.0e7                         # shear modulus, Pa
NU_P = 0.25
E_P = 2.0 * G_P * (1.0 + NU_P)      # 2.5e7 Pa
REST_PP = 0.5                       # coefficient of restitution p-p
MUS_PP = 0.5                        # sliding friction p-p
MUR_PP = 0.05                       # rolling friction p-p (paper convention)

# wall material (steel)
E_W = 2.0e11
NU_W = 0.3
REST_PW = 0.5
MUS_PW = 0.4
MUR_PW = 0.05

GRAVITY = 9.81                      # along -z
DT_FRACTION = 0.2                   # dt = 0.2 * Rayleigh time of smallest particle

# initial loose packing: random, non-overlapping, solid fraction PHI_FILL
PHI_FILL = 0.30
GAP = 0.0005                        # min. clearance particle-particle / particle-wall at t=0

# falling stream (phase 3)
STREAM_MASS_FLOW = 0.14             # kg/s through the release plane
STREAM_RADIUS = 0.02                # m, radius of the stream's circular cross section
STREAM_V0 = 0.5                     # m/s downward speed at the release plane
STREAM_CLEARANCE = 0.10             # release plane this far above the expected bed top

NEIGH_SKIN_FACTOR = 0.5             # skin = 0.5 * smallest radius


def rayleigh_time(radius, density, shear_modulus, nu):
    return math.pi * radius * math.sqrt(density / shear_modulus) / (0.1631 * nu + 0.8766)


def class_counts(n_total, diameters):
    """Equal mass fractions -> number fractions proportional to 1/d^3."""
    w = np.array([1.0 / d ** 3 for d in diameters])
    w /= w.sum()
    n = np.floor(n_total * w).astype(int)
    # distribute the remainder by largest fractional part (deterministic)
    rest = n_total - n.sum()
    order = np.argsort(-(n_total * w - n), kind="stable")
    for k in order[:rest]:
        n[k] += 1
    return [int(v) for v in n]


class Grid:
    """Uniform cell list for overlap checks during random sequential placement
    (plain Python floats: much faster than numpy for one point at a time)."""

    def __init__(self, lo, hi, cell):
        self.lo = [float(v) for v in lo]
        self.cell = float(cell)
        self.n = [max(1, int(math.ceil((h - l) / cell))) for l, h in zip(self.lo, hi)]
        self.cells = {}
        self.pts = []          # (x, y, z, r) of every added point

    def key(self, p):
        return tuple(min(max(int((p[a] - self.lo[a]) / self.cell), 0), self.n[a] - 1) for a in range(3))

    def add(self, p, r):
        self.cells.setdefault(self.key(p), []).append(len(self.pts))
        self.pts.append((p[0], p[1], p[2], r))

    def fits(self, p, r, gap):
        kx, ky, kz = self.key(p)
        x, y, z = p
        pts, cells = self.pts, self.cells
        for i in (kx - 1, kx, kx + 1):
            for j in (ky - 1, ky, ky + 1):
                for k in (kz - 1, kz, kz + 1):
                    for m in cells.get((i, j, k), ()):
                        qx, qy, qz, qr = pts[m]
                        s = r + qr + gap
                        if (x - qx) ** 2 + (y - qy) ** 2 + (z - qz) ** 2 < s * s:
                            return False
        return True


def make_bed(rng, diam, floor, fill_height):
    """Random sequential addition, largest particles first: each particle gets
    uniform random trial centres in the fill box until it clears the walls,
    the floor and every particle placed so far by at least GAP."""
    n = len(diam)
    order = np.argsort(-diam, kind="stable")
    pos = np.zeros((n, 3))
    grid = Grid([0, 0, 0], [floor, floor, fill_height], float(diam.max()) + GAP)
    for i in order:
        r = float(diam[i]) / 2.0
        lo = (r + GAP, r + GAP, r + GAP)
        ext = (floor - 2 * (r + GAP), floor - 2 * (r + GAP), fill_height - 2 * r - GAP)
        placed = False
        for block in range(2000):       # trial centres are drawn 64 at a time
            for u in rng.random((64, 3)).tolist():
                p = (lo[0] + u[0] * ext[0], lo[1] + u[1] * ext[1], lo[2] + u[2] * ext[2])
                if grid.fits(p, r, GAP):
                    placed = True
                    break
            if placed:
                break
        else:
            raise RuntimeError("could not place bed particle; lower PHI_FILL")
        pos[i] = p
        grid.add(p, r)
    # write the bed sorted bottom-up (z, then y, then x): a neutral, engine
    # independent memory order
    srt = np.lexsort((pos[:, 0], pos[:, 1], pos[:, 2]))
    return pos[srt], diam[srt]


def make_stream(rng, n_classes, floor, z_release, duration):
    """Pre-formed falling stream.

    Particles are drawn (same size mix as the bed) one after the other; particle
    k gets a release time t_k = (mass of particles 0..k-1)/mass_flow, in
    [0, duration).  At the start of phase 3 (t = 0) all stream particles have
    the same velocity (0, 0, -V0) and particle k sits at
        z_k = z_release + V0*t_k + g*t_k^2/2
    so that, falling freely, it crosses the release plane z_release at time
    t_k: the stream crosses that plane at the constant mass flow, and since all
    stream particles move with the same velocity they never touch each other
    before they reach the bed.  x, y are uniform in the disc of radius
    STREAM_RADIUS - r around the floor centre, non-overlapping (if no room is
    found at z_k the particle is moved up in 0.5 mm steps).
    """
    probs = np.array(n_classes, float) / sum(n_classes)
    cx = cy = floor / 2.0
    pos, diam = [], []
    t, mass = 0.0, 0.0
    grid = Grid([0, 0, z_release - 0.02], [floor, floor, z_release + 10.0], max(DIAMETERS) + GAP)
    while True:
        t = mass / STREAM_MASS_FLOW
        if t >= duration:
            break
        d = DIAMETERS[rng.choice(len(DIAMETERS), p=probs)]
        r = d / 2.0
        z = z_release + STREAM_V0 * t + 0.5 * GRAVITY * t * t
        ok = False
        while not ok:
            for attempt in range(200):
                rho = (STREAM_RADIUS - r) * math.sqrt(rng.random())
                phi = 2 * math.pi * rng.random()
                p = (cx + rho * math.cos(phi), cy + rho * math.sin(phi), z)
                if grid.fits(p, r, GAP):
                    ok = True
                    break
            if not ok:
                z += 0.0005
        grid.add(p, r)
        pos.append(p)
        diam.append(d)
        mass += DENSITY * math.pi / 6.0 * d ** 3
    return np.array(pos), np.array(diam)


def flatten(obj, prefix=""):
    """scene dict -> [(dotted key, text)]: floats as repr (round-trips
    exactly, as in the json), strings as they are (no newlines)."""
    if isinstance(obj, dict):
        items = list(obj.items())
    elif isinstance(obj, (list, tuple)):
        items = list(enumerate(obj))
    else:
        return [(prefix, repr(float(obj)) if isinstance(obj, float) else str(obj))]
    out = []
    for k, v in items:
        out += flatten(v, f"{prefix}.{k}" if prefix else str(k))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir")
    ap.add_argument("--n", type=int, default=20000, help="number of bed particles")
    ap.add_argument("--floor", type=float, default=0.20, help="side of the square floor, m")
    ap.add_argument("--t-pour", type=float, default=0.7, help="phase 1 (pour and settle), simulated s")
    ap.add_argument("--t-static", type=float, default=0.4, help="phase 2 (static bed), simulated s")
    ap.add_argument("--t-stream", type=float, default=0.3, help="phase 3 (falling stream), simulated s")
    ap.add_argument("--seed", type=int, default=SEED)
    a = ap.parse_args()
    os.makedirs(a.outdir, exist_ok=True)
    rng = np.random.default_rng(a.seed)

    rmin = min(DIAMETERS) / 2.0
    t_r = rayleigh_time(rmin, DENSITY, G_P, NU_P)
    dt = DT_FRACTION * t_r
    skin = NEIGH_SKIN_FACTOR * rmin
    steps = [int(round(t / dt)) for t in (a.t_pour, a.t_static, a.t_stream)]

    counts = class_counts(a.n, DIAMETERS)
    diam = np.concatenate([np.full(c, d) for c, d in zip(counts, DIAMETERS)])
    v_solid = float(np.sum(math.pi / 6.0 * diam ** 3))
    fill_height = v_solid / (a.floor ** 2 * PHI_FILL)
    bed_pos, bed_d = make_bed(rng, diam, a.floor, fill_height)

    bed_est = v_solid / (a.floor ** 2 * 0.60)         # expected bed height (phi ~ 0.6)
    z_release = round(bed_est + STREAM_CLEARANCE, 2)
    s_pos, s_d = make_stream(rng, counts, a.floor, z_release, a.t_stream)

    zmax = max(fill_height, float((s_pos[:, 2] + s_d / 2).max())) + 0.05
    box = [[-0.01, a.floor + 0.01], [-0.01, a.floor + 0.01], [-0.01, round(zmax + 0.005, 2)]]

    n_bed = len(bed_d)
    # ---- LIGGGHTS data file
    with open(os.path.join(a.outdir, "bed.data"), "w") as f:
        f.write("burdenFoam dem-vs-liggghts bench: bed particles (atom_style sphere)\n\n")
        f.write(f"{n_bed} atoms\n2 atom types\n\n")
        for lab, (lo, hi) in zip("xyz", box):
            f.write(f"{lo:.6f} {hi:.6f} {lab}lo {lab}hi\n")
        f.write("\nAtoms\n\n")
        for i in range(n_bed):
            x, y, z = bed_pos[i]
            f.write(f"{i + 1} 1 {bed_d[i]:.6g} {DENSITY:.6g} {x:.9f} {y:.9f} {z:.9f}\n")
    # ---- our engine
    with open(os.path.join(a.outdir, "particles.csv"), "w") as f:
        f.write("id,x,y,z,diameter,density\n")
        for i in range(n_bed):
            x, y, z = bed_pos[i]
            f.write(f"{i + 1},{x:.9f},{y:.9f},{z:.9f},{bed_d[i]:.6g},{DENSITY:.6g}\n")
    n_stream = len(s_d)
    with open(os.path.join(a.outdir, "stream.csv"), "w") as f:
        f.write("id,x,y,z,diameter,density,vx,vy,vz\n")
        for k in range(n_stream):
            x, y, z = s_pos[k]
            f.write(f"{n_bed + k + 1},{x:.9f},{y:.9f},{z:.9f},{s_d[k]:.6g},{DENSITY:.6g},0,0,{-STREAM_V0:.6g}\n")
    with open(os.path.join(a.outdir, "stream.in"), "w") as f:
        f.write("# falling stream, added at the start of phase 3 (generated by makeScene.py)\n")
        for k in range(n_stream):
            x, y, z = s_pos[k]
            f.write(f"create_atoms 1 single {x:.9f} {y:.9f} {z:.9f} units box\n")
            f.write(f"set atom {n_bed + k + 1} diameter {s_d[k]:.6g} density {DENSITY:.6g} "
                    f"vx 0 vy 0 vz {-STREAM_V0:.6g}\n")

    bed_count = {f"{d * 1000:g}mm": int(np.sum(bed_d == d)) for d in DIAMETERS}
    stream_count = {f"{d * 1000:g}mm": int(np.sum(s_d == d)) for d in DIAMETERS}
    scene = {
        "description": "poured, settling, static bed + falling stream; see README.md",
        "seed": a.seed,
        "units": "SI",
        "gravity": [0.0, 0.0, -GRAVITY],
        "container": {
            "floor": {"z": 0.0},
            "walls": {"x": [0.0, a.floor], "y": [0.0, a.floor]},
            "kind": "infinite analytic planes (x=0, x=L, y=0, y=L, z=0); no lid",
        },
        "liggghts_box": box,
        "particles": {
            "diameters": DIAMETERS, "density": DENSITY, "mass_fractions": "equal",
            "bed_count": n_bed, "bed_count_per_class": bed_count,
            "bed_solid_volume": v_solid, "bed_mass": v_solid * DENSITY,
            "initial_fill": {"solid_fraction": PHI_FILL, "height": fill_height, "min_gap": GAP,
                             "velocity": [0, 0, 0]},
            "stream_count": n_stream, "stream_count_per_class": stream_count,
            "stream_mass": float(np.sum(math.pi / 6 * s_d ** 3) * DENSITY),
        },
        "stream": {
            "mass_flow": STREAM_MASS_FLOW, "radius": STREAM_RADIUS, "v0": STREAM_V0,
            "release_plane_z": z_release, "centre": [a.floor / 2, a.floor / 2],
            "added_at": "start of phase 3, all at once, from stream.csv (velocity given there)",
        },
        "material": {
            "particle": {"G": G_P, "E": E_P, "nu": NU_P},
            "wall": {"E": E_W, "nu": NU_W},
            "particle_particle": {"restitution": REST_PP, "sliding_friction": MUS_PP,
                                  "rolling_friction_paper": MUR_PP,
                                  "rolling_friction_liggghts": 2 * MUR_PP},
            "particle_wall": {"restitution": REST_PW, "sliding_friction": MUS_PW,
                              "rolling_friction_paper": MUR_PW,
                              "rolling_friction_liggghts": MUR_PW},
        },
        "contact_law": "Hertz-Mindlin (no-slip) with history, viscoelastic damping "
                       "2*sqrt(5/6)*beta*sqrt(S*m*) normal and tangential, Coulomb limit, "
                       "CDT rolling friction",
        "rayleigh_time": t_r,
        "dt": dt,
        "dt_fraction_of_rayleigh": DT_FRACTION,
        "neighbour": {"skin": skin, "style": "bin", "check_every_step": True, "delay": 0,
                      "rebuild_when": "any particle moved more than skin/2 since last build",
                      "pair_cutoff": "ri + rj + skin"},
        "phases": [
            {"name": "pour+settle", "sim_time": a.t_pour, "steps": steps[0]},
            {"name": "static bed", "sim_time": a.t_static, "steps": steps[1]},
            {"name": "stream", "sim_time": a.t_stream, "steps": steps[2]},
        ],
        "files": {"liggghts_data": "bed.data", "bed": "particles.csv",
                  "stream": "stream.csv", "liggghts_stream": "stream.in"},
    }
    with open(os.path.join(a.outdir, "scene.json"), "w") as f:
        json.dump(scene, f, indent=2)
    # the same content flattened to key=value lines (nested keys joined with
    # '.', list items by index: phases.0.steps=...), for ourDem.C
    with open(os.path.join(a.outdir, "scene.txt"), "w") as f:
        f.write("# generated by makeScene.py from the same values as scene.json -- do not edit\n")
        for key, val in flatten(scene):
            f.write(f"{key}={val}\n")

    with open(os.path.join(a.outdir, "scene.in"), "w") as f:
        f.write("# generated by makeScene.py -- do not edit (all values also in scene.json)\n")
        v = {
            "dt": f"{dt:.10g}", "skin": f"{skin:.10g}", "L": f"{a.floor:.10g}",
            "gravity": f"{GRAVITY:.10g}",
            "E_p": f"{E_P:.10g}", "nu_p": f"{NU_P:.10g}", "E_w": f"{E_W:.10g}", "nu_w": f"{NU_W:.10g}",
            "e_pp": f"{REST_PP:.10g}", "e_pw": f"{REST_PW:.10g}",
            "mus_pp": f"{MUS_PP:.10g}", "mus_pw": f"{MUS_PW:.10g}",
            "mur_pp": f"{2 * MUR_PP:.10g}", "mur_pw": f"{MUR_PW:.10g}",
            "n_pour": str(steps[0]), "n_static": str(steps[1]), "n_stream": str(steps[2]),
            "n_bed": str(n_bed), "n_stream_particles": str(n_stream),
        }
        for k, val in v.items():
            f.write(f"variable {k} index {val}\n")

    print(f"Rayleigh time (R = {rmin * 1000:g} mm) = {t_r:.6e} s ; dt = {DT_FRACTION} T_R = {dt:.6e} s")
    print(f"bed particles: {n_bed} {bed_count}; fill height {fill_height:.4f} m (phi {PHI_FILL})")
    print(f"stream particles: {n_stream} {stream_count}; release plane z = {z_release} m")
    print(f"steps per phase: {steps}; skin = {skin:.6g} m")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""The charging window of benchmarks/charging-speed as a LIGGGHTS scene, and
LIGGGHTS' end state back as a burdenFoam DEM state.

  toLiggghts.py scene <case> <state> <steps> <dt> <out folder>
      writes scene.in (the numbers in.window uses), state.data (the state's
      particles with velocity and spin), side.stl (the sector's side face at
      its angle, a wall in place of the cyclic pair), feed.stl (the insertion
      face: the case's feed region's cross-section, 1 m/s down the pipe) and
      copies the distributor's STL files.
  toLiggghts.py state <case> <end.dump> <start state> <out demState>
      writes LIGGGHTS' end dump as a DEM state of the case (ids kept, so
      burdenAnalysis tells the charged particles from the bed's).
"""
import math
import os
import shutil
import sys
import zlib

from demState import COLUMNS, HEADER, case_tables, foam_dict, verified_text  # (src/python, etc/bashrc)


def vector(text):
    return [float(v) for v in text.strip("() ").split()]


def state_particles(path):
    """(id, material, sizeClass, radius, x, y, z, vx, vy, vz, wx, wy, wz) rows."""
    lines = verified_text(path)
    k = next(i for i, l in enumerate(lines) if l.startswith("particles "))
    n = int(lines[k].split()[1])

    def number(t):
        return float.fromhex(t) if "x" in t else float(t)
    return [[int(t[0]), int(t[1]), int(t[2])] + [number(v) for v in t[3:13]]
            for t in (l.split() for l in lines[k + 1:k + 1 + n])]


def stl_facets(name, triangles):
    out = [f"solid {name}"]
    for a, b, c in triangles:
        u = [b[i] - a[i] for i in range(3)]
        v = [c[i] - a[i] for i in range(3)]
        n = [u[1]*v[2] - u[2]*v[1], u[2]*v[0] - u[0]*v[2], u[0]*v[1] - u[1]*v[0]]
        norm = math.sqrt(sum(x*x for x in n)) or 1.0
        out.append("  facet normal " + " ".join(f"{x/norm:.12g}" for x in n))
        out.append("    outer loop")
        out += ["      vertex " + " ".join(f"{x:.12g}" for x in p) for p in (a, b, c)]
        out.append("    endloop")
        out.append("  endfacet")
    out.append(f"endsolid {name}")
    return "\n".join(out) + "\n"


def scene(case, state, steps, dt, out):
    os.makedirs(out, exist_ok=True)
    d = foam_dict(os.path.join(case, "constant", "demProperties"))
    dri, steel = d["materials"]["DRI"], d["materials"]["steel"]
    e_p = 2*float(dri["shearModulus"])*(1 + float(dri["poissonRatio"]))
    classes = [c for c in d["sizeClasses"].values() if isinstance(c, dict)]
    radius, height = float(d["radius"]), float(d["height"])
    angle = math.radians(360/float(d["periodic"]["sectors"]))
    charge = d["insertion"]["charge"]
    region = charge["region"]
    base, axis = vector(region["base"]), vector(region["axis"])
    axis_len = math.sqrt(sum(a*a for a in axis))
    axis = [a/axis_len for a in axis]
    feed_radius, length = float(region["radius"]), float(region["length"])
    velocity = vector(charge["velocity"])

    # LIGGGHTS' rolling friction (cdt) takes R* = RiRj/(Ri+Rj): twice the
    # coefficient gives the same torque for equal spheres (as in
    # benchmarks/dem-vs-liggghts); against a wall R* = Ri.
    numbers = {
        "skin": d["skin"], "dt": repr(dt), "nSteps": str(steps),
        "E_p": repr(e_p), "E_w": steel["youngsModulus"],
        "nu_p": dri["poissonRatio"], "nu_w": steel["poissonRatio"],
        "e_pp": dri["restitution"], "e_pw": steel["restitution"],
        "mus_pp": dri["slidingFriction"], "mus_pw": steel["slidingFriction"],
        "mur_pp": repr(2*float(dri["rollingFriction"])), "mur_pw": steel["rollingFriction"],
        "rho": dri["density"], "R": repr(radius),
        "r5": repr(float(classes[0]["diameter"])/2),
        "r8": repr(float(classes[1]["diameter"])/2),
        "r11": repr(float(classes[2]["diameter"])/2),
        "f5": classes[0]["massFraction"], "f8": classes[1]["massFraction"],
        "f11": classes[2]["massFraction"],
        "massRate": charge["massFlowRate"],
        "vx": repr(velocity[0]), "vy": repr(velocity[1]), "vz": repr(velocity[2]),
        "extrude": repr(length),
    }
    with open(os.path.join(out, "scene.in"), "w") as f:
        f.write("# written by toLiggghts.py from " + case + "\n")
        for k, v in numbers.items():
            f.write(f"variable {k} equal {v}\n")

    # Particles of the periodic state that straddle a cyclic face would
    # overlap the plane wall put there: left out (their number is printed).
    c, s = math.cos(angle), math.sin(angle)
    everything = state_particles(state)
    rows = [r for r in everything
            if r[5] >= r[3] and (r[4]*s - r[5]*c) >= r[3]]
    print(f"toLiggghts: {len(everything) - len(rows)} of {len(everything)} particles "
          f"straddle a cyclic face and are left out")
    with open(os.path.join(out, "leftOut"), "w") as f:
        f.write(f"{len(everything) - len(rows)}\n")
    box = (-0.05, radius + 0.05, -0.05, radius*math.sin(angle) + 0.05, -0.02, height + 0.2)
    with open(os.path.join(out, "state.data"), "w") as f:
        f.write(f"burdenFoam charging window from {state}\n\n{len(rows)} atoms\n2 atom types\n\n")
        f.write(f"{box[0]} {box[1]} xlo xhi\n{box[2]} {box[3]} ylo yhi\n{box[4]} {box[5]} zlo zhi\n\n")
        f.write("Atoms\n\n")
        density = float(dri["density"])
        for r in rows:
            f.write(f"{r[0] + 1} 1 {2*r[3]!r} {density!r} {r[4]!r} {r[5]!r} {r[6]!r}\n")
        f.write("\nVelocities\n\n")
        for r in rows:
            f.write(f"{r[0] + 1} {r[7]!r} {r[8]!r} {r[9]!r} {r[10]!r} {r[11]!r} {r[12]!r}\n")

    # The side face at the sector angle: a rectangle from the axis to beyond
    # the vessel wall, below the floor to the top.
    far = radius + 0.02
    p = [(0.0, 0.0, -0.02), (far*c, far*s, -0.02), (far*c, far*s, height), (0.0, 0.0, height)]
    with open(os.path.join(out, "side.stl"), "w") as f:
        f.write(stl_facets("side", [(p[0], p[1], p[2]), (p[0], p[2], p[3])]))
    # The feed face: a disc across the pipe, the region's length down from
    # its base, so the extruded insertion volume lies in the pipe whichever
    # way LIGGGHTS extrudes it.
    centre = [base[i] + length*axis[i] for i in range(3)]
    helper = [0.0, 0.0, 1.0] if abs(axis[2]) < 0.9 else [1.0, 0.0, 0.0]
    u = [axis[1]*helper[2] - axis[2]*helper[1], axis[2]*helper[0] - axis[0]*helper[2],
         axis[0]*helper[1] - axis[1]*helper[0]]
    un = math.sqrt(sum(x*x for x in u))
    u = [x/un for x in u]
    v = [axis[1]*u[2] - axis[2]*u[1], axis[2]*u[0] - axis[0]*u[2], axis[0]*u[1] - axis[1]*u[0]]
    ring = [[centre[i] + feed_radius*(math.cos(2*math.pi*k/24)*u[i] + math.sin(2*math.pi*k/24)*v[i])
             for i in range(3)] for k in range(24)]
    with open(os.path.join(out, "feed.stl"), "w") as f:
        f.write(stl_facets("feed", [(centre, ring[k], ring[(k + 1) % 24]) for k in range(24)]))
    for name in ("innerPipe", "outerPipe", "flap"):
        shutil.copy(os.path.join(case, "constant", "geometry", name + ".stl"), out)


def end_state(case, dump, start_state, out):
    """LIGGGHTS' end dump as a DEM state of the case, at rest, ids kept."""
    materials, classes = case_tables(case)
    with open(dump) as f:
        lines = f.read().split("\n")
    k = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    names = lines[k].split()[2:]
    particles = []
    for line in lines[k + 1:]:
        if line.strip():
            p = dict(zip(names, (float(v) for v in line.split())))
            diameter = 2*p["radius"]
            size = min(range(len(classes)), key=lambda c: abs(classes[c][1] - diameter))
            particles.append((int(p["id"]) - 1, size, p["radius"], p["x"], p["y"], p["z"]))
    h = float.hex
    body = [HEADER, f"time {h(0.0)} steps 0 nextId {max(p[0] for p in particles) + 1}",
            f"initial 0 {h(0.0)}", "part 0 of 1", f"materials {len(materials)}"]
    body += [f"{name} density {h(rho)} shearModulus {h(0.0)} poissonRatio {h(0.0)}"
             f" restitution {h(0.0)} slidingFriction {h(0.0)} rollingFriction {h(0.0)} wall 0"
             for name, rho in materials]
    body.append(f"sizeClasses {len(classes)}")
    body += [f"{name} diameter {h(dia)} material {m}" for name, dia, m in classes]
    body += [f"columns {COLUMNS}", f"particles {len(particles)}"]
    for pid, size, r, x, y, z in particles:
        body.append(f"{pid} 0 {size} " + " ".join(h(v) for v in (r, x, y, z))
                    + " 0"*16 + " 0 0 0 0 0 -1 -1 -1 -1")
    body.append("springs 0")
    data = ("\n".join(body) + "\n").encode()
    with open(out, "wb") as f:
        f.write(data + f"checksum {zlib.crc32(data):08x}\n".encode())


if __name__ == "__main__":
    if len(sys.argv) == 7 and sys.argv[1] == "scene":
        scene(sys.argv[2], sys.argv[3], int(sys.argv[4]), float(sys.argv[5]), sys.argv[6])
    elif len(sys.argv) == 6 and sys.argv[1] == "state":
        end_state(sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5])
    else:
        sys.exit(__doc__)

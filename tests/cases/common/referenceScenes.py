"""The particles and analytic references of two coupled verification
scenes, shared by their tests and benchmarks/accuracy-vs-cost:

- the Ergun bed (tests/cases/coupledErgunBed): a jittered body-centred
  cubic lattice of spheres of diameter d, lattice constant a;
- the settling sphere (tests/cases/coupledSettlingSphere): one 2 mm glass
  sphere in water at rest, its drag laws and their terminal velocity."""
import math

import numpy as np


def ergun_lattice_bed(a, d):
    """4 x 4 x 16 lattice cubes of side a from z = 8a, two spheres in each
    (voidage 1 - 2 (pi d^3/6)/a^3), each moved by up to +-0.02 d (seeded),
    which keeps neighbours apart"""
    random = np.random.default_rng(7)
    particles = []
    for i in range(4):
        for j in range(4):
            for k in range(8, 24):
                for offset in (0.25, 0.75):
                    x = (np.array([i, j, k]) + offset)*a + random.uniform(-0.02*d, 0.02*d, 3)
                    particles.append({"radius": d/2, "x": x[0], "y": x[1], "z": x[2]})
    return particles


# The settling sphere and its fluid
SPHERE = {"rho": 1000.0, "mu": 1e-3, "rhoP": 2500.0, "d": 0.002, "g": 9.81, "cell": 0.02}


def settling_drag(drag, w, eps):
    """Drag coefficient K (force = K w) of the sphere at speed w and voidage
    eps: GidaspowErgunWenYu (its Wen-Yu branch, eps >= 0.8) or DiFelice"""
    rho, mu, d = SPHERE["rho"], SPHERE["mu"], SPHERE["d"]
    V = math.pi/6*d**3
    re = max(eps*rho*w*d/mu, 1e-12)
    if drag == "GidaspowErgunWenYu":
        cd = 24/re*(1 + 0.15*re**0.687) if re < 1000 else 0.44
        return V*0.75*cd*rho*w/d*eps**-1.65
    cd = (0.63 + 4.8/math.sqrt(re))**2
    chi = 3.7 - 0.65*math.exp(-0.5*(1.5 - math.log10(re))**2)
    return 0.5*cd*rho*math.pi/4*d*d*eps**(2 - chi)*w


def settling_weight():
    """Buoyant weight (rho_p - rho) V g of the sphere"""
    d = SPHERE["d"]
    return (SPHERE["rhoP"] - SPHERE["rho"])*math.pi/6*d**3*SPHERE["g"]


def settling_voidage():
    """The centre scheme's voidage at the sphere: 1 - V/V_cell"""
    return 1 - math.pi/6*SPHERE["d"]**3/SPHERE["cell"]**3


def terminal_velocity(drag, eps):
    """The root w of (rho_p - rho) V g = K(eps, w) w, by bisection"""
    weight = settling_weight()
    lo, hi = 1e-6, 10.0
    for _ in range(200):
        mid = 0.5*(lo + hi)
        lo, hi = (mid, hi) if settling_drag(drag, mid, eps)*mid < weight else (lo, mid)
    return 0.5*(lo + hi)

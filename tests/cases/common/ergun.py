"""Ergun's equation (Ergun 1952) for a packed bed of spheres of diameter d,
void fraction eps and height L at superficial velocity U:

    dp = L [150 mu (1-eps)^2 U/(eps^3 d^2) + 1.75 rho (1-eps) U^2/(eps^3 d)]

and its sum over a bed's layers in series. Ergun is convex in the void
fraction, so a bed looser at the plate and at its surface drops more than
Ergun at its mean void fraction says; the layers' sum holds that."""
import math

import numpy as np


def ergun(eps, L, U, d, mu, rho):
    return L*(150*mu*(1 - eps)**2/(eps**3*d*d)*U + 1.75*rho*(1 - eps)/(eps**3*d)*U*U)


def layered_ergun(particles, area, U, d, mu, rho):
    """Ergun summed over slices one diameter thick from z = 0 to the top of
    the highest sphere, each at its own void fraction (the exact volume of
    each sphere inside the slice); particles as demState.read_particles."""
    z = np.array([p["z"] for p in particles])
    r = np.array([p["radius"] for p in particles])
    n = int(math.ceil((z + r).max()/d))

    def below(c):   # volume of each sphere below the plane z = c
        s = np.clip(c - z, -r, r)
        return math.pi*(r**2*(s + r) - (s**3 + r**3)/3)

    solid = np.diff([below(c).sum() for c in np.linspace(0.0, n*d, n + 1)])
    return sum(ergun(e, d, U, d, mu, rho) for e in 1 - solid/(area*d))

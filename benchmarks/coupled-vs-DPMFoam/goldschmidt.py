"""What benchmarks/coupled-vs-DPMFoam's scripts share about the Goldschmidt
scene: the gas and column constants, the bed's pressure drop from the
patch means, and OpenFOAM's lists of vectors (cloud positions, velocities)."""
import os
import re

import numpy as np

rho, g, H = 1.2, 9.81, 0.45     # air density, gravity, column height

_number = r"([-0-9.eE+]+)"
_vector = re.compile(rf"\(\s*{_number}\s+{_number}\s+{_number}\s*\)")


def pressureDrop(case):
    """The bed's dynamic pressure drop rho (p_bottom - p_top) - rho g H of
    every step (surfaceFieldValue patch means): time, dp."""
    def patchMean(name):
        return np.loadtxt(os.path.join(case, "postProcessing", name, "0", "surfaceFieldValue.dat"))
    bottom, top = patchMean("bottomPressure"), patchMean("topPressure")
    n = min(len(bottom), len(top))
    return bottom[:n, 0], rho*(bottom[:n, 1] - top[:n, 1]) - rho*g*H


def vectors(path):
    """The vectors '(x y z)' of an OpenFOAM list file, in order."""
    return [tuple(map(float, v)) for v in _vector.findall(open(path).read())]

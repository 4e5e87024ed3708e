#!/usr/bin/python3
"""The gas of both codes on the same particles (benchmarks/coupled-vs-DPMFoam).

A free-running comparison mixes two things: how each code's gas responds to
a bed, and the bed each code's collisions form (DPMFoam's spring-slider-
dashpot against our Hertz-Mindlin). Near a packed bed's void fraction of 0.4
Ergun's (1 - eps)^2/eps^3 changes by 20% for 0.02 in eps, so a small
difference in packing moves the pressure drop more than the gas coupling
does. This script takes DPMFoam's particles (positions and velocities) at
its written times and lets burdenFoam solve the gas through them, held
fixed (couplingProperties holdParticles: the drag still sees each
particle's velocity), for 100 CFD steps; the pressure drop of the last 50
steps is compared with DPMFoam's mean over the millisecond before that
time (its step-to-step scatter of several hundred Pa averages out there).

Usage:
  sameParticles.py state DPMFOAM_TIME_FOLDER DEMSTATE   DPMFoam's cloud -> our DEM state
  sameParticles.py report WORK TIME [TIME ...]          the comparison table
"""
import os
import sys

from goldschmidt import pressureDrop, vectors


def writeState(timeFolder, statePath):
    sys.path.insert(0, os.path.join(os.environ["BURDENFOAM_DIR"], "tests", "cases", "common"))
    from demState import write_particles
    cloud = os.path.join(timeFolder, "lagrangian", "kinematicCloud")
    positions, velocities = vectors(os.path.join(cloud, "positions")), vectors(os.path.join(cloud, "U"))
    if len(positions) != len(velocities) or not positions:
        sys.exit(f"sameParticles.py: {timeFolder}: {len(positions)} positions, {len(velocities)} velocities")
    write_particles(statePath, [{"radius": 0.00125, "x": x, "y": y, "z": z, "vx": u, "vy": v, "vz": w}
                                for (x, y, z), (u, v, w) in zip(positions, velocities)],
                    os.path.dirname(os.path.dirname(statePath)))
    print(f"sameParticles: {len(positions)} particles of DPMFoam at {os.path.basename(timeFolder)} s")


def report(work, times):
    t, dp = pressureDrop(os.path.join(work, "DPMFoam"))
    print("the gas of both codes on DPMFoam's particles (ours held fixed, 100 steps):")
    print(f"{'time [s]':>9} {'DPMFoam [Pa]':>13} {'ours, DPMFoam sampling [Pa]':>28} {'ours, our settings [Pa]':>24}")
    for time in times:
        window = (t > float(time) - 1e-3) & (t <= float(time) + 1e-9)
        reference = dp[window].mean()
        cells = [f"{time:>9} {reference:13.1f}"]
        for variant, width in (("matched", 28), ("own", 24)):
            _, held = pressureDrop(os.path.join(work, f"sameParticles-{time}-{variant}"))
            steady = held[-50:].mean()
            drift = abs(held[-1] - held[-50])/steady
            cells.append(f"{f'{steady:.1f} ({100*(steady - reference)/reference:+.1f}%)':>{width}}")
            if drift > 0.01:
                cells.append(f"(not steady: {100*drift:.1f}% over the last 50 steps)")
        print(" ".join(cells))
    print("(DPMFoam: mean of its steps over the millisecond before the time)")


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "state":
        writeState(sys.argv[2], sys.argv[3])
    elif len(sys.argv) >= 4 and sys.argv[1] == "report":
        report(sys.argv[2], sys.argv[3:])
    else:
        sys.exit(__doc__)

#!/usr/bin/python3
"""Report of benchmarks/coupled-vs-DPMFoam/run: the wall times, their ratio,
the bed pressure drop of both cases and a PNG of it against time.

Usage: report.py DPMFOAM_CASE BURDENFOAM_CASE SIMULATED_S DPMFOAM_WALL_S BURDENFOAM_WALL_S
                 [SECOND_BURDENFOAM_CASE SECOND_WALL_S]
The first burdenFoam case is the one compared (it samples the gas as DPMFoam
does); a second one (other coupling settings) is reported beside it.
"""
import os
import re
import sys

import numpy as np

from goldschmidt import H, g, pressureDrop, rho

dpm, ours, simTime, dpmWall, oursWall = sys.argv[1], sys.argv[2], *map(float, sys.argv[3:6])
second, secondWall = (sys.argv[6], float(sys.argv[7])) if len(sys.argv) > 7 else (None, None)
cases = [dpm, ours] + ([second] if second else [])
def meanOver(series, lo, hi):
    """dp averaged over the steps with lo < t <= hi."""
    t, p = series
    return p[(t > lo) & (t <= hi)].mean()

def voidageProfile(case, time):
    """The void fraction of each cell layer (the tutorial's 2 x 30 x 90
    cells, x fastest, z slowest) at a written time, from DPMFoam's
    alpha.air or our voidage; None if that time was not written."""
    folder = os.path.join(case, f"{time:g}")
    for name in ("alpha.air", "voidage"):
        path = os.path.join(folder, name)
        if os.path.isfile(path):
            text = open(path).read()
            match = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(", text)
            values = np.array(text[match.end():].split(")")[0].split(), float)
            if len(values) != int(match.group(1)) or len(values) != 90*30*2:
                sys.exit(f"report.py: {path}: expected 5400 cells (2 x 30 x 90)")
            return values.reshape(90, 30*2).mean(axis=1)
    return None

def describeBed(profile):
    """The packed layer (cell layers below eps 0.6) and the cloud's top
    (the highest layer below 0.8) of a void fraction profile."""
    dz = H/len(profile)
    packed = profile < 0.6
    packedHeight = packed.sum()*dz
    top = (np.nonzero(profile < 0.8)[0].max() + 1)*dz if (profile < 0.8).any() else 0.0
    packedVoidage = profile[packed].mean() if packed.any() else float("nan")
    return (f"packed layer (eps < 0.6) {1000*packedHeight:.0f} mm at mean eps {packedVoidage:.3f}, "
            f"lowest 10 mm at {profile[:2].mean():.3f}, cloud top (eps < 0.8) {1000*top:.0f} mm")

series = {case: pressureDrop(case) for case in cases}
weight = 24750*np.pi/6*0.0025**3*(2526 - rho)*g/(0.015*0.15)   # buoyant, per area
# The second half of the run: the first holds the start of the flow and the
# initial cloud settling.
dpDpm, dpOurs = (meanOver(series[case], 0.5*simTime, simTime) for case in (dpm, ours))
lastDpm, lastOurs = (series[case][1][-1] for case in (dpm, ours))
timing = [l for l in open(f"{ours}/log.burdenFoam") if l.startswith("Timing of")][-1].strip()
print(f"simulated time {simTime} s (CFD step 2e-5 s)")
print(f"DPMFoam:    wall {dpmWall:8.1f} s, {dpmWall/simTime:10.0f} s per simulated s, "
      f"bed dp {dpDpm:8.2f} Pa (mean over the second half; last step {lastDpm:.2f})")
print(f"burdenFoam: wall {oursWall:8.1f} s, {oursWall/simTime:10.0f} s per simulated s, "
      f"bed dp {dpOurs:8.2f} Pa (mean over the second half; last step {lastOurs:.2f})")
print(f"speed ratio DPMFoam/burdenFoam {dpmWall/oursWall:.2f} (target 20); "
      f"dp difference {100*(dpOurs - dpDpm)/dpDpm:+.1f}% (target 5%)")
print(f"burdenFoam split: {timing}")
if second:
    dpSecond = meanOver(series[second], 0.5*simTime, simTime)
    print(f"burdenFoam, gas velocity of the particle's cell and one smoothing pass: wall {secondWall:.1f} s "
          f"({dpmWall/secondWall:.1f}x faster than DPMFoam), "
          f"bed dp {dpSecond:.2f} Pa ({100*(dpSecond - dpDpm)/dpDpm:+.1f}%; last step {series[second][1][-1]:.2f})")
# Before the cloud reaches the plate (2-10 ms) the flow is steady, free of
# the bubbling's step-to-step scatter; then the cloud lands (10-50 ms), the
# bed packs and its pressure drop climbs (0.05-0.1 s) and it lifts towards
# its weight (0.1-0.2 s).
for lo, hi in ((0.002, 0.01), (0.01, 0.05), (0.05, 0.1), (0.1, 0.2)):
    if simTime <= lo:
        continue
    hi = min(hi, simTime)
    reference = meanOver(series[dpm], lo, hi)
    line = f"bed dp over {lo}-{hi} s: DPMFoam {reference:.1f} Pa"
    for case, label in ((ours, "burdenFoam"), (second, "the second")):
        if case:
            value = meanOver(series[case], lo, hi)
            line += f", {label} {value:.1f} Pa ({100*(value - reference)/reference:+.1f}%)"
    print(line)
print(f"(buoyant bed weight over the cross-section: {weight:.1f} Pa)")
# The bed each code has formed: its pressure drop follows the packed layer
# (Ergun's (1 - eps)^2/eps^3 changes by 20% for 0.02 in eps near 0.4)
names = {dpm: "DPMFoam", ours: "burdenFoam", second: "the second"}
profileTimes = (0.5*simTime, simTime)
profiles = {}
for time in profileTimes:
    for case in cases:
        profile = voidageProfile(case, time)
        if profile is not None:
            profiles[case, time] = profile
            print(f"bed at {time:g} s, {names[case]}: {describeBed(profile)}")

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
figure, (axes, profileAxes) = plt.subplots(1, 2, figsize=(11, 4.5), gridspec_kw={"width_ratios": [3, 1]})
window = 50   # steps: 1 ms
curves = [(dpm, "DPMFoam", "tab:blue"), (ours, "burdenFoam", "tab:orange")]
if second:
    curves.append((second, "burdenFoam, cell gas velocity, 1 smoothing pass", "tab:green"))
meanTop = 0.0
for case, label, colour in curves:
    t, p = series[case]
    axes.plot(t, p, color=colour, lw=0.3, alpha=0.3)
    if len(p) >= window:
        mean = np.convolve(p, np.ones(window)/window, "valid")
        axes.plot(t[window - 1:], mean, color=colour, lw=1.5, label=f"{label} (1 ms running mean; every step faint)",
                  zorder=3 if case == dpm else 2)
        meanTop = max(meanTop, mean.max())
axes.axhline(weight, color="k", ls="--", lw=0.8, label="buoyant bed weight / area")
axes.set_xlabel("simulated time [s]")
axes.set_ylabel("bed pressure drop [Pa]")
axes.set_ylim(0, max(1.5*weight, 1.1*meanTop))
axes.legend(fontsize=8, loc="lower right")
axes.set_title("Goldschmidt column, 24,750 spheres of 2.5 mm, 1.875 m/s")
layerHeights = (np.arange(90) + 0.5)*H/90
for case, label, colour in curves:
    for time, style in zip(profileTimes, (":", "-")):
        if (case, time) in profiles:
            profileAxes.plot(profiles[case, time], 1000*layerHeights, color=colour, ls=style, lw=1.2,
                             label=f"{label.split(',')[0]}, {time:g} s" if case != second else None)
profileAxes.set_xlabel("void fraction (mean of a cell layer)")
profileAxes.set_ylabel("height [mm]")
profileAxes.set_xlim(0.3, 1.0)
profileAxes.set_ylim(0, 1000*H)
profileAxes.legend(fontsize=7, loc="upper left")
profileAxes.set_title("the bed", fontsize=10)
figure.tight_layout()
png = os.path.join(os.path.dirname(os.path.abspath(dpm)), "pressureDrop.png")
figure.savefig(png, dpi=120)
print(f"pressure drop against time of all: {png}")

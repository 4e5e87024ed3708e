#!/usr/bin/python3
"""Helpers for benchmarks/dem-vs-liggghts/run.

  benchTools.py liggghts-rows LOG      timing rows (TSV) from a LIGGGHTS log
  benchTools.py liggghts-info LOG      per-phase diagnostics from that log
  benchTools.py bed DUMP L             bed statistics from a LIGGGHTS text dump
  benchTools.py table ROWS...          the result table (+ ratio line)

A timing row is one line of tab separated fields
    engine  phase  particles  steps  wall_seconds  [cpu_seconds]
where wall_seconds is the wall time of the time-stepping loop of that phase
only (for LIGGGHTS the "Loop time of X on P procs for N steps with M atoms"
of its `run` command; set-up before the loop is not counted).  The optional
cpu_seconds is the process CPU time (user+system) of the phase (for LIGGGHTS
from cpustamp.sh around the `run`, so it includes the run's set-up); it is
only a diagnostic for a shared core: cpu/wall well below 1 means the engine
did not have the core to itself and the wall figure is pessimistic.
"""

import math
import os
import re
import sys

import numpy as np

LOOP_RE = re.compile(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
PHASE_RE = re.compile(r"^BENCH phase=(\S+) steps=(\d+)")
END_RE = re.compile(r"^BENCH end=(\S+) (.*)$")


def parse_liggghts(log):
    """Return a list of dicts, one per benchmark phase, in log order."""
    phases, cur = [], None
    with open(log) as f:
        for line in f:
            line = line.rstrip("\n")
            m = PHASE_RE.match(line)
            if m:
                cur = {"phase": m.group(1), "steps_asked": int(m.group(2))}
                phases.append(cur)
                continue
            if cur is None:
                continue
            m = LOOP_RE.match(line)
            if m and "wall" not in cur:
                cur.update(wall=float(m.group(1)), procs=int(m.group(2)),
                           steps=int(m.group(3)), atoms=int(m.group(4)))
                continue
            m = END_RE.match(line)
            if m:
                cur["end"] = dict(kv.split("=", 1) for kv in m.group(2).split())
                continue
            for key, pat in (("pair_pct", r"^Pair\s+time \(%\) = \S+ \(([0-9.]+)\)"),
                             ("neigh_pct", r"^Neigh time \(%\) = \S+ \(([0-9.]+)\)"),
                             ("builds", r"^Neighbor list builds = (\d+)"),
                             ("dangerous", r"^Dangerous builds = (\d+)"),
                             ("neighs_per_atom", r"^Ave neighs/atom = (\S+)")):
                m = re.match(pat, line)
                if m and key not in cur:
                    cur[key] = m.group(1)
    for p in phases:
        if "wall" not in p:
            raise SystemExit(f"no 'Loop time' line for phase {p['phase']} in {log}")
        if p["procs"] != 1:
            raise SystemExit(f"phase {p['phase']} ran on {p['procs']} procs, not 1")
    return phases


def read_cpu_stamps(path):
    """cpu.txt of cpustamp.sh -> {phase: cpu seconds} (missing file: {})."""
    stamps = {}
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                lab, val = line.split()
                stamps[lab] = float(val)
    return {lab[:-4]: stamps[lab] - stamps[lab[:-4] + "_begin"]
            for lab in stamps if lab.endswith("_end") and lab[:-4] + "_begin" in stamps}


def cmd_liggghts_rows(log):
    cpu = read_cpu_stamps(os.path.join(os.path.dirname(os.path.abspath(log)), "cpu.txt"))
    for p in parse_liggghts(log):
        row = f"LIGGGHTS\t{p['phase']}\t{p['atoms']}\t{p['steps']}\t{p['wall']:.6g}"
        if p["phase"] in cpu:
            row += f"\t{cpu[p['phase']]:.6g}"
        print(row)


def cmd_liggghts_info(log):
    print(f"{'phase':<8} {'nbr builds':>10} {'dangerous':>9} {'neigh/atom':>10} "
          f"{'pair %':>7} {'neigh %':>7}  end of phase: vmax [m/s], mean speed, ztop [m]")
    for p in parse_liggghts(log):
        e = p.get("end", {})
        print(f"{p['phase']:<8} {p.get('builds', '?'):>10} {p.get('dangerous', '?'):>9} "
              f"{p.get('neighs_per_atom', '?'):>10} {p.get('pair_pct', '?'):>7} "
              f"{p.get('neigh_pct', '?'):>7}  {float(e.get('vmax', 'nan')):.3g}, "
              f"{float(e.get('vave', 'nan')):.3g}, {float(e.get('ztop', 'nan')):.4f}")


def read_dump(path):
    """LIGGGHTS/LAMMPS text dump (custom style) -> dict of numpy columns."""
    with open(path) as f:
        lines = f.read().splitlines()
    i = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[i].split()[2:]
    data = np.loadtxt(lines[i + 1:], ndmin=2)
    return {c: data[:, k] for k, c in enumerate(cols)}


def bed_stats(z, r, floor, dz=0.001):
    """Bed height from the horizontally averaged solid fraction profile.

    phi(z) is computed exactly (sphere/slab intersection volumes) in slabs of
    dz; phi_bulk is the median of phi over 0.25..0.65 of the highest particle
    top; the bed height is the first height above the bed middle where phi
    falls below phi_bulk/2.  Also returned: highest particle top, mean z.
    """
    top = float((z + r).max())
    edges = np.arange(0.0, top + dz, dz)
    vol = np.zeros(len(edges) - 1)
    for zi, ri in zip(z, r):
        a, b = zi - ri, zi + ri
        k0, k1 = int(a // dz), int(b // dz)
        for k in range(max(k0, 0), min(k1, len(vol) - 1) + 1):
            lo, hi = max(edges[k], a) - zi, min(edges[k + 1], b) - zi
            if hi > lo:       # volume of the sphere between heights lo and hi
                vol[k] += math.pi * (ri * ri * (hi - lo) - (hi ** 3 - lo ** 3) / 3.0)
    phi = vol / (floor * floor * dz)
    zc = 0.5 * (edges[:-1] + edges[1:])
    mid = (zc > 0.25 * top) & (zc < 0.65 * top)
    phi_bulk = float(np.median(phi[mid]))
    above = np.nonzero((zc > 0.5 * top) & (phi < 0.5 * phi_bulk))[0]
    height = float(zc[above[0]]) if len(above) else top
    return {"height": height, "phi_bulk": phi_bulk, "ztop": top, "zmean": float(z.mean())}


def cmd_bed(dump, floor):
    d = read_dump(dump)
    s = bed_stats(d["z"], d["radius"], float(floor))
    v = np.sqrt(d["vx"] ** 2 + d["vy"] ** 2 + d["vz"] ** 2)
    print(f"particles {len(v)}; bed height (phi drops to phi_bulk/2) {s['height']:.4f} m; "
          f"bulk solid fraction {s['phi_bulk']:.3f}; highest particle top {s['ztop']:.4f} m; "
          f"mean centre height {s['zmean']:.4f} m; speed max {v.max():.3g} m/s, "
          f"mean {v.mean():.3g} m/s, 99th pct {np.percentile(v, 99):.3g} m/s")


def print_table(rows):
    """rows: list of (engine, phase, particles, steps, wall_s[, cpu_s]).  Prints
    the table; if there are exactly two engines, one of them LIGGGHTS, the
    last line is the ratio other/LIGGGHTS of particle-steps/s over all phases
    (wall time of the stepping loops; the line before it gives the same ratio
    on CPU time when both engines reported it)."""
    hdr = (f"{'engine':<10} {'phase':<8} {'particles':>9} {'steps':>7} {'wall s':>9} "
           f"{'particle-steps/s':>17} {'cpu/wall':>8} {'p-steps/cpu-s':>13}")
    print(hdr)
    print("-" * len(hdr))
    tot = {}
    for row in rows:
        eng, ph, n, st, w = row[:5]
        n, st, w = int(n), int(st), float(w)
        cpu = float(row[5]) if len(row) > 5 and row[5] else None
        extra = (f"{cpu / w:8.2f} {n * st / cpu:13.4g}" if cpu else f"{'-':>8} {'-':>13}")
        print(f"{eng:<10} {ph:<8} {n:>9} {st:>7} {w:>9.2f} {n * st / w:>17.4g} {extra}")
        a = tot.setdefault(eng, [0, 0.0, 0.0])
        a[0] += n * st
        a[1] += w
        a[2] = a[2] + cpu if (cpu and a[2] is not None) else None
    for eng, (ps, w, c) in tot.items():
        extra = f"{c / w:8.2f} {ps / c:13.4g}" if c else f"{'-':>8} {'-':>13}"
        print(f"{eng:<10} {'all':<8} {'':>9} {'':>7} {w:>9.2f} {ps / w:>17.4g} {extra}")
    others = [e for e in tot if e != "LIGGGHTS"]
    if "LIGGGHTS" in tot and len(others) == 1:
        o, L = tot[others[0]], tot["LIGGGHTS"]
        if o[2] and L[2]:
            print(f"(same ratio on CPU time: {(o[0] / o[2]) / (L[0] / L[2]):.3f})")
        print(f"ratio {others[0]}/LIGGGHTS particle-steps/s (1 core, all phases): "
              f"{(o[0] / o[1]) / (L[0] / L[1]):.3f}")


def cmd_table(*files):
    rows = []
    for fn in files:
        with open(fn) as f:
            rows += [l.rstrip("\n").split("\t") for l in f if l.strip()]
    print_table(rows)


if __name__ == "__main__":
    cmds = {"liggghts-rows": cmd_liggghts_rows, "liggghts-info": cmd_liggghts_info,
            "bed": cmd_bed, "table": cmd_table}
    if len(sys.argv) < 2 or sys.argv[1] not in cmds:
        raise SystemExit(__doc__)
    cmds[sys.argv[1]](*sys.argv[2:])

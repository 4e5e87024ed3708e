#!/usr/bin/python3
"""How fast each core of this machine is, for benchmarks/parallel/run.

A virtual machine's cores need not be equal: the host may give one of them
less time. A decomposed run whose processors hold equal shares of the work
then waits for the slowest core, so NP processors can be at most
NP x (slowest speed / the serial run's core speed) faster than serial, and
that ceiling, not NP, is what a measured speed-up is to be judged against.

The probe, pinned to each core in turn (3 rounds, alternating cores, the
median kept): an interpreted integer loop (branchy scalar work) and a
streaming update of a 32 MB array (memory traffic), the two kinds of work
a DEM step mixes. Prints one line per core and, last, the fastest core and
the ceiling:

    core <k>: <seconds> s, speed <relative to the fastest>
    fastest core <k>; ceiling on <np> processors with equal shares <x>x

Usage: coreSpeeds.py [np]   (np: processors of the decomposed runs, 2)
"""
import os
import statistics
import sys
import time

import numpy as np


def probe_seconds(core):
    os.sched_setaffinity(0, {core})
    start = time.perf_counter()
    total = 0
    for i in range(2_000_000):
        total += i & 7
    array = np.full(4_000_000, 1.0)
    for _ in range(20):
        array = array * 1.0000001 + 0.5
    return time.perf_counter() - start


def main():
    np_runs = int(sys.argv[1]) if len(sys.argv) > 1 else 2
    cores = sorted(os.sched_getaffinity(0))
    times = {core: [] for core in cores}
    for _ in range(3):
        for core in cores:
            times[core].append(probe_seconds(core))
    median = {core: statistics.median(t) for core, t in times.items()}
    fastest = min(median, key=median.get)
    speed = {core: median[fastest] / median[core] for core in cores}
    for core in cores:
        print(f"core {core}: {median[core]:.3f} s, speed {speed[core]:.2f}")
    # (with fewer processors than cores, mpirun may still bind one to the
    # slowest: the ceiling is then a lower bound)
    ceiling = np_runs * min(speed.values())
    print(f"fastest core {fastest}; ceiling on {np_runs} processors with equal shares {ceiling:.2f}x")
    # shares in proportion to the cores' speeds (the charge's balanced
    # wedges): the sum of the np fastest
    by_speed = sum(sorted(speed.values(), reverse=True)[:np_runs])
    print(f"ceiling on {np_runs} processors with shares by speed {by_speed:.2f}x")


if __name__ == "__main__":
    main()

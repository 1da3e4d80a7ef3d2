#!/usr/bin/python3
"""scipy 1.10's per-element cost of the batch jobs issue 7 compares against, at N = 1e6 on this
machine: Rotation.as_euler("ZYX"), composition of two stacks, and applying a stack of rotations
to as many vectors. Prints the median of 5 runs per job in µs per element.
Run with Debian's python (python3-scipy): /usr/bin/python3 benchmarks/scipy_batch.py [N]"""
import statistics
import sys
import time

import numpy as np
from scipy.spatial.transform import Rotation

n = int(float(sys.argv[1])) if len(sys.argv) > 1 else 1_000_000
rng = np.random.default_rng(20261214)
a = Rotation.random(n, random_state=rng)
b = Rotation.random(n, random_state=rng)
v = rng.standard_normal((n, 3))


def median_us(job):
    times = []
    for _ in range(5):
        t0 = time.perf_counter()
        job()
        times.append(time.perf_counter() - t0)
    return statistics.median(times) / n * 1e6


print(f"scipy {__import__('scipy').__version__}, N = {n:g}, median of 5, µs per element")
print(f"as_euler ZYX     {median_us(lambda: a.as_euler('ZYX')):.3f}")
print(f"compose a * b    {median_us(lambda: a * b):.3f}")
print(f"apply a.apply(v) {median_us(lambda: a.apply(v)):.3f}")

#!/usr/bin/python3
"""quatframe.scipy beside scipy 1.10 in one run, on the same arrays: per-element time of each job
at N = 1, 1e3 and 1e6 (median of the repeats, timeit), the ratio scipy ÷ quatframe, and two
threads against one. Prints a Markdown table (docs/performance.md, "Python").

    PYTHONPATH=build/python /usr/bin/python3 benchmarks/python_vs_scipy.py [--repeats R] [--sizes 1,1e3,1e6]

Build type matters: scripts/setup builds RelWithDebInfo (-O2 -g), as the README's set-up does;
the numbers in docs/performance.md are from that build."""

import argparse
import statistics
import threading
import time
import timeit
import warnings

import numpy as np
import scipy
from scipy.spatial.transform import Rotation as SR

import quatframe
from quatframe.scipy import Rotation as QR

parser = argparse.ArgumentParser()
parser.add_argument("--repeats", type=int, default=7)
parser.add_argument("--sizes", default="1,1e3,1e6")
args = parser.parse_args()
sizes = [int(float(s)) for s in args.sizes.split(",")]
rng = np.random.default_rng(20261216)


def jobs(R, n):
    """Each job as a closure over inputs built once: the operation alone is timed."""
    q = rng.normal(size=(n, 4))
    r, s = R.from_quat(q), R.from_quat(rng.normal(size=(n, 4)))
    m = r.as_matrix()
    v = rng.normal(size=(n, 3))
    one = R.from_quat(q[0])
    a, b = rng.normal(size=(max(n, 3), 3)), rng.normal(size=(max(n, 3), 3))
    return {
        "from_quat → as_euler ZYX": lambda: R.from_quat(q).as_euler("ZYX"),
        "from_euler ZYX": lambda: R.from_euler("ZYX", v),
        "from_rotvec": lambda: R.from_rotvec(v),
        "as_matrix": lambda: r.as_matrix(),
        "from_matrix": lambda: R.from_matrix(m),
        "apply, one rotation": lambda: one.apply(v),
        "apply, N rotations": lambda: r.apply(v),
        "composition r * s": lambda: r * s,
        "mean": lambda: r.mean(),
        "align_vectors": lambda: R.align_vectors(a, b),
    }


def per_element(f, n):
    """Median seconds per element over the repeats, each repeat long enough to time."""
    f()  # warm up
    number = max(1, int(2e5 // n))
    times = timeit.repeat(f, number=number, repeat=args.repeats)
    return statistics.median(times) / number / n


def two_threads(f):
    """How much faster two threads each doing f are than one thread doing f twice."""
    t0 = time.perf_counter()
    f()
    f()
    serial = time.perf_counter() - t0
    threads = [threading.Thread(target=f) for _ in range(2)]
    t0 = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return serial / (time.perf_counter() - t0)


warnings.simplefilter("ignore", UserWarning)
print(f"scipy {scipy.__version__}, numpy {np.__version__}, quatframe batch target {quatframe.batch_target()}; "
      f"median of {args.repeats} repeats; time per element")
print()
print("| job | N | scipy | quatframe.scipy | scipy ÷ quatframe |")
print("|---|---:|---:|---:|---:|")


def fmt(seconds):
    return f"{seconds * 1e9:.1f} ns" if seconds < 1e-6 else f"{seconds * 1e6:.2f} µs"


for n in sizes:
    ours, theirs = jobs(QR, n), jobs(SR, n)
    for name in ours:
        if name == "mean" and n == 1:
            continue  # a stack of one: scipy's mean of one rotation
        t_scipy = per_element(theirs[name], n)
        t_ours = per_element(ours[name], n)
        print(f"| {name} | {n:g} | {fmt(t_scipy)} | {fmt(t_ours)} | {t_scipy / t_ours:.1f} |")

q0 = rng.normal(size=4)
single_scipy = statistics.median(timeit.repeat(lambda: SR.from_quat(q0).as_matrix(), number=20000,
                                               repeat=args.repeats)) / 20000
single_ours = statistics.median(timeit.repeat(lambda: QR.from_quat(q0).as_matrix(), number=20000,
                                              repeat=args.repeats)) / 20000
print(f"| `Rotation.from_quat(q).as_matrix()`, one call | 1 | {fmt(single_scipy)} | {fmt(single_ours)} | "
      f"{single_scipy / single_ours:.1f} |")
m_big = SR.random(1_000_000, random_state=1).as_matrix()
copy = statistics.median(timeit.repeat(lambda: m_big.copy(), number=1, repeat=args.repeats)) / 1_000_000
print(f"| copy of the (N, 3, 3) input, for scale (numpy) | 1e+06 | {fmt(copy)} | | |")
print()
big = rng.normal(size=(1_000_000, 4))
ours_r, theirs_r = QR.from_quat(big), SR.from_quat(big)
s_ours = statistics.median(two_threads(lambda: ours_r.as_euler("ZYX")) for _ in range(args.repeats))
s_theirs = statistics.median(two_threads(lambda: theirs_r.as_euler("ZYX")) for _ in range(args.repeats))
print(f"Two threads, each `as_euler('ZYX')` on its own 1e6 rotations, against one thread doing both "
      f"(median of {args.repeats}): quatframe.scipy {s_ours:.2f}× faster, scipy {s_theirs:.2f}×.")

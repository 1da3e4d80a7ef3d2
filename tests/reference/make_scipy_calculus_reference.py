#!/usr/bin/python3
"""Writes scipy_calculus_reference.json: scipy's Slerp, RotationSpline, Rotation.mean and
Rotation.align_vectors on random and degenerate inputs, for tests/calculus_reference_test.cpp.

Run with Debian's interpreter (it has python3-scipy):
    /usr/bin/python3 tests/reference/make_scipy_calculus_reference.py

Conventions of the file (every quaternion is quatframe's: scalar first, a frame rotation):
* slerp, spline, mean: each scipy Rotation R is the orientation of frame B in frame A (it turns
  A's axes onto B's), so quatframe's ^A_B q is its conjugate: (w, -x, -y, -z) of R.as_quat().
  The spline's angular rate and acceleration are scipy's, the angular velocity of B relative
  to A in B coordinates.
* align: directions a_i seen in frame A and b_i in frame B; scipy is asked for the C with
  b_i = C a_i (align_vectors(b, a)), which is ^A_B M itself, so the quaternion is R.as_quat()
  reordered (w, x, y, z). "sensitivity" is scipy's matrix (mean(w) times the covariance of the
  rotation error in B coordinates).
"""
import json
import os
import warnings

import numpy as np
import scipy
from scipy.spatial.transform import Rotation, RotationSpline, Slerp

rng = np.random.default_rng(6)


def frame_quat(r):
    """quatframe's ^A_B q of scipy's orientation R of B in A."""
    x, y, z, w = r.as_quat()
    return [w, -x, -y, -z]


def matrix_quat(r):
    """quatframe's quaternion whose matrix equals R.as_matrix()."""
    x, y, z, w = r.as_quat()
    return [w, x, y, z]


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


# ---- slerp: pairs at several fractions, including nearly equal and nearly opposite ----
slerp_cases = []
fractions = [0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 1.0]


def add_slerp(kind, r0, r1):
    s = Slerp([0.0, 1.0], Rotation.concatenate([r0, r1]))
    slerp_cases.append({
        "kind": kind,
        "q0": frame_quat(r0),
        "q1": frame_quat(r1),
        "t": fractions,
        "result": [frame_quat(s(t)) for t in fractions],
    })


for _ in range(20):
    add_slerp("random", Rotation.random(random_state=rng), Rotation.random(random_state=rng))
for delta in [1e-3, 1e-7, 1e-10]:
    r0 = Rotation.random(random_state=rng)
    add_slerp(f"nearly equal {delta}", r0, r0 * Rotation.from_rotvec(delta * unit(rng.normal(size=3))))
for delta in [1e-3, 1e-6]:
    # 180° minus delta apart: the shorter arc is still defined.
    r0 = Rotation.random(random_state=rng)
    add_slerp(f"nearly opposite {delta}", r0, r0 * Rotation.from_rotvec((np.pi - delta) * unit(rng.normal(size=3))))

# ---- spline: random keys at uneven times, evaluated at knots and between ----
spline_cases = []


def add_spline(kind, times, rotations):
    spline = RotationSpline(times, rotations)
    t0, t1 = times[0], times[-1]
    ts = sorted(set(list(times) + list(np.linspace(t0, t1, 23))))
    spline_cases.append({
        "kind": kind,
        "times": list(map(float, times)),
        "keys": [frame_quat(r) for r in rotations],
        "t": ts,
        "rotation": [frame_quat(spline(t)) for t in ts],
        "rate": [spline(t, 1).tolist() for t in ts],
        "acceleration": [spline(t, 2).tolist() for t in ts],
    })


for n in [2, 3, 5, 8]:
    times = np.cumsum(rng.uniform(0.2, 1.5, size=n)) - 0.3
    # Keys within a moderate turn of each other, as sampled attitude data is.
    steps = [Rotation.from_rotvec(rng.uniform(-0.8, 0.8, size=3)) for _ in range(n - 1)]
    keys = [Rotation.random(random_state=rng)]
    for s in steps:
        keys.append(keys[-1] * s)
    add_spline(f"random {n}", times, Rotation.concatenate(keys))
# Keys on one axis at a constant rate: the spline is the uniform rotation.
add_spline("uniform", np.array([0.0, 1.0, 2.0, 3.0]),
           Rotation.from_rotvec(np.outer([0.0, 0.4, 0.8, 1.2], unit([1, 2, 2]))))

# ---- mean: weighted and unweighted, spread and clustered, signs flipped ----
mean_cases = []


def add_mean(kind, rotations, weights):
    r = rotations.mean(weights=weights)
    quats = [frame_quat(x) for x in rotations]
    mean_cases.append({
        "kind": kind,
        "quats": quats,
        "weights": None if weights is None else list(map(float, weights)),
        "mean": frame_quat(r),
    })


for n in [1, 2, 5, 30]:
    add_mean(f"random {n}", Rotation.random(n, random_state=rng), None)
    add_mean(f"random weighted {n}", Rotation.random(n, random_state=rng), rng.uniform(0.1, 3.0, size=n))
centre = Rotation.random(random_state=rng)
cluster = centre * Rotation.from_rotvec(rng.normal(scale=0.1, size=(12, 3)))
add_mean("cluster", cluster, None)
add_mean("cluster weighted", cluster, rng.uniform(0.0, 2.0, size=12))

# ---- align: noisy and exact, weighted, two pairs; degenerate cases are hand-checked in C++ ----
align_cases = []


def add_align(kind, a, b, weights):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        r, rssd, sens = Rotation.align_vectors(b, a, weights=weights, return_sensitivity=True)
    align_cases.append({
        "kind": kind,
        "a": a.tolist(),
        "b": b.tolist(),
        "weights": None if weights is None else list(map(float, weights)),
        "quat": matrix_quat(r),
        "rssd": float(rssd),
        "sensitivity": sens.tolist(),
    })


for n in [2, 3, 10, 50]:
    truth = Rotation.random(random_state=rng).as_matrix()
    a = rng.normal(size=(n, 3))
    a /= np.linalg.norm(a, axis=1)[:, None]
    b = a @ truth.T + rng.normal(scale=0.01, size=(n, 3))
    add_align(f"noisy {n}", a, b, None)
    add_align(f"noisy weighted {n}", a, b, rng.uniform(0.5, 2.0, size=n))
truth = Rotation.random(random_state=rng).as_matrix()
a = rng.normal(size=(6, 3))
add_align("exact, unnormalised", a, a @ truth.T, None)

out = {
    "generator": "tests/reference/make_scipy_calculus_reference.py",
    "scipy": scipy.__version__,
    "numpy": np.__version__,
    "slerp": slerp_cases,
    "spline": spline_cases,
    "mean": mean_cases,
    "align": align_cases,
}
path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scipy_calculus_reference.json")
with open(path, "w") as f:
    json.dump(out, f, indent=1)
print(f"wrote {path}: {len(slerp_cases)} slerp, {len(spline_cases)} spline, {len(mean_cases)} mean, "
      f"{len(align_cases)} align cases")

#!/usr/bin/python3
"""Writes scipy_reference.json: reference rotations computed by scipy (python3-scipy), an
implementation independent of quatframe, for tests/scipy_reference_test.cpp.

Run with Debian's interpreter (it has python3-scipy):  /usr/bin/python3 tests/reference/make_scipy_reference.py

Every scipy value is of the *active* rotation that turns frame A's axes onto frame B's:
`as_quat()` is scalar last, `as_matrix()` is ^B_A M (the transpose of quatframe's ^A_B M), and
`as_rotvec()`, `as_mrp()`, `as_euler()` have quatframe's values. Upper-case sequences are
intrinsic, lower-case extrinsic (scipy's rule).
"""
import json
import os
import warnings

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

SEQUENCES = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"]
rng = np.random.default_rng(20261214)


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def random_axis():
    return unit(rng.normal(size=3))


def describe(r):
    """Every representation scipy gives of one rotation."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # scipy warns at gimbal lock; the tests handle it
        euler = {}
        for s in SEQUENCES:
            euler[s.upper()] = r.as_euler(s.upper()).tolist()  # intrinsic
            euler[s] = r.as_euler(s).tolist()  # extrinsic
    return {
        "quat": r.as_quat().tolist(),
        "matrix": r.as_matrix().tolist(),
        "rotvec": r.as_rotvec().tolist(),
        "mrp": r.as_mrp().tolist(),
        "euler": euler,
    }


rotations = []


def add(kind, r):
    case = describe(r)
    case["kind"] = kind
    rotations.append(case)


add("identity", Rotation.identity())
for axis in np.eye(3):
    add("half turn about a basis axis", Rotation.from_rotvec(np.pi * axis))
for _ in range(5):
    add("half turn", Rotation.from_rotvec(np.pi * random_axis()))
for _ in range(5):
    add("pi - 1e-7", Rotation.from_rotvec((np.pi - 1e-7) * random_axis()))
for angle in [1e-9, 1e-9, 1e-9, 1e-12, 1e-12]:
    add(f"tiny turn {angle:g}", Rotation.from_rotvec(angle * random_axis()))
for _ in range(200):
    add("random", Rotation.random(random_state=rng))

# Euler angles into rotations: random, at every gimbal lock, and just beside it.
from_euler = []
for s in SEQUENCES:
    proper = s[0] == s[2]
    locks = [0.0, np.pi] if proper else [-np.pi / 2, np.pi / 2]
    for intrinsic in [True, False]:
        name = s.upper() if intrinsic else s
        cases = []
        for _ in range(10):
            middle = rng.uniform(0.01, np.pi - 0.01) if proper else rng.uniform(-np.pi / 2 + 0.01, np.pi / 2 - 0.01)
            cases.append(("random", [rng.uniform(-np.pi, np.pi), middle, rng.uniform(-np.pi, np.pi)]))
        for lock in locks:
            for _ in range(2):
                cases.append(("gimbal lock", [rng.uniform(-np.pi, np.pi), lock, rng.uniform(-np.pi, np.pi)]))
            for delta in [1e-9, -1e-9, 1e-6]:
                middle = lock + delta
                if (proper and not 0 <= middle <= np.pi) or (not proper and abs(middle) > np.pi / 2):
                    middle = lock - delta
                cases.append(("near gimbal lock", [rng.uniform(-np.pi, np.pi), middle, rng.uniform(-np.pi, np.pi)]))
        for kind, angles in cases:
            r = Rotation.from_euler(name, angles)
            entry = {"kind": kind, "seq": s, "intrinsic": intrinsic, "angles": angles, "quat": r.as_quat().tolist()}
            from_euler.append(entry)
            case = describe(r)
            case["kind"] = f"{kind} {name}"
            rotations.append(case)

# Slightly non-orthonormal matrices (noise 1e-8, inside quatframe's default tolerance).
near_matrices = []
for _ in range(20):
    m = Rotation.random(random_state=rng).as_matrix() + rng.normal(scale=1e-8, size=(3, 3))
    near_matrices.append({"matrix": m.tolist(), "quat": Rotation.from_matrix(m).as_quat().tolist()})

out = {
    "generator": "tests/reference/make_scipy_reference.py",
    "scipy": scipy.__version__,
    "rotations": rotations,
    "from_euler": from_euler,
    "near_orthonormal_matrices": near_matrices,
}
path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scipy_reference.json")
with open(path, "w") as f:
    json.dump(out, f, indent=0)
    f.write("\n")
print(f"wrote {path}: {len(rotations)} rotations, {len(from_euler)} Euler cases, {len(near_matrices)} near-orthonormal matrices")

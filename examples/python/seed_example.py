"""The seed's worked example (READING.md ① to ⑥) with quatframe's native API.

    PYTHONPATH=build/python python3 examples/python/seed_example.py

Frames carry their names: B_from_A is the seed's ^A_B q, it carries A coordinates to B.
"""

import math

import numpy as np

import quatframe as qf


def show(x: object) -> object:
    """Rounded to 6 digits, without negative zeros."""
    return np.round(np.asarray(x, dtype=float), 6) + 0.0


# ① B is A turned +90° about A's z; C is A turned +90° about A's y.
B_from_A = qf.FrameRotation.from_axis_angle([0, 0, 1], 90, degrees=True, to="B", from_="A")
C_from_A = qf.FrameRotation.from_axis_angle([0, 1, 0], 90, degrees=True, to="C", from_="A")
print("① ^A_B q =", show(B_from_A.q_wxyz), " ^A_C q =", show(C_from_A.q_wxyz))

# ② A's x axis seen in B and in C; the turn from B to C.
print("② A's x in B:", show(B_from_A.apply([1, 0, 0])), " in C:", show(C_from_A.apply([1, 0, 0])))
C_from_B: qf.FrameRotation = C_from_A * B_from_A.inverse()  # (C ← A) · (A ← B)
print("   ^B_C q =", show(C_from_B.q_wxyz))
try:
    B_from_A * C_from_A  # A ← ? : the frames do not chain
except qf.FrameMismatchError as e:
    print("   refused:", e)

# ③ and ④: matrices; the printed ④ matrix is a reflection and is refused.
print("③ ^A_B M =\n", show(B_from_A.as_matrix()))
print("④ ^B_C M =\n", show(C_from_B.as_matrix()))
try:
    qf.FrameRotation.from_matrix([[0, 0, -1], [1, 0, 0], [0, 1, 0]], to="C", from_="B")
except ValueError as e:
    print("   the printed ④:", e)

# ⑤ Euler angles zyx, intrinsic: (−90°, 90°, 0) is C relative to B, at the gimbal lock.
euler = C_from_B.as_euler("zyx", frame="intrinsic", degrees=True)
print("⑤ zyx intrinsic:", show(euler.angles), "gimbal lock" if euler.gimbal_lock else "")

# ⑥ How B is turned relative to A, both attitudes in C.
rel = qf.relative_rotation(C_from_A, C_from_B)
print(f"⑥ angle {math.degrees(rel.angle):.6f}°, axis in C {show(rel.axis_in_global)}, "
      f"in A {show(rel.axis_in_first)}")
assert np.allclose(C_from_B.q_wxyz, [0.5, -0.5, -0.5, 0.5], atol=1e-15)

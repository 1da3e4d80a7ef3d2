"""The seed's worked example (READING.md ① to ⑥) through the native API, to 1e-15. The references
are READING.md's hand-worked values, never the code under test."""

import math

import numpy as np
import pytest

import quatframe as qf

TOL = 1e-15
h = math.sqrt(2) / 2
pi = math.pi

# ① B is A turned +90° about A's z; C is A turned +90° about A's y.
B_from_A = qf.FrameRotation.from_axis_angle([0, 0, 1], pi / 2, to="B", from_="A")
C_from_A = qf.FrameRotation.from_axis_angle([0, 1, 0], pi / 2, to="C", from_="A")


def close(a, b, tol=TOL):
    np.testing.assert_allclose(np.asarray(a, dtype=float), np.asarray(b, dtype=float), rtol=0, atol=tol)


def test_1_frame_quaternions_from_axis_angle():
    close(B_from_A.q_wxyz, [h, 0, 0, -h])
    close(C_from_A.q_wxyz, [h, 0, -h, 0])
    assert (B_from_A.to, B_from_A.from_) == ("B", "A")


def test_2_x_axis_of_A_in_B_and_C():
    close(B_from_A.apply([1, 0, 0]), [0, -1, 0])  # −y of B
    close(C_from_A.apply([1, 0, 0]), [0, 0, 1])   # z of C


def test_2_composition_B_to_C_errata_2():
    C_from_B = C_from_A * B_from_A.inverse()
    assert (C_from_B.to, C_from_B.from_) == ("C", "B")
    close(C_from_B.q_wxyz, [0.5, -0.5, -0.5, 0.5])
    close(C_from_B.apply([1, 0, 0]), [0, 1, 0])
    close((C_from_B * B_from_A).q_wxyz, [h, 0, -h, 0])
    close(B_from_A.inverse().q_wxyz, [h, 0, 0, h])


def test_2_frames_that_do_not_chain_are_refused_with_both_names():
    with pytest.raises(qf.FrameMismatchError, match="B_from_A.*C_from_A|'A' == 'C'"):
        B_from_A * C_from_A
    with pytest.raises(ValueError):  # FrameMismatchError is a ValueError
        C_from_A * C_from_A


def test_3_matrix_from_quaternion():
    close(B_from_A.as_matrix(), [[0, 1, 0], [-1, 0, 0], [0, 0, 1]])
    close(C_from_A.as_matrix(), [[0, 0, -1], [0, 1, 0], [1, 0, 0]])
    m = B_from_A.as_matrix()
    close(m[:, 0], [0, -1, 0])  # x_A = −y_B
    close(m[:, 1], [1, 0, 0])   # y_A = x_B


def test_4_matrix_transform_and_compose_errata_3():
    M_BC = np.array([[0, 0, -1], [1, 0, 0], [0, -1, 0]], dtype=float)
    close(C_from_A.as_matrix() @ B_from_A.as_matrix().T, M_BC)
    close((C_from_A * B_from_A.inverse()).as_matrix(), M_BC)
    close(qf.FrameRotation.from_matrix(M_BC, to="C", from_="B").q_wxyz, [0.5, -0.5, -0.5, 0.5])


def test_4_printed_matrix_is_a_reflection():
    printed = [[0, 0, -1], [1, 0, 0], [0, 1, 0]]
    with pytest.raises(ValueError, match="determinant -1"):
        qf.FrameRotation.from_matrix(printed, to="C", from_="B")


def Rx(t):
    return np.array([[1, 0, 0], [0, math.cos(t), -math.sin(t)], [0, math.sin(t), math.cos(t)]])


def Ry(t):
    return np.array([[math.cos(t), 0, math.sin(t)], [0, 1, 0], [-math.sin(t), 0, math.cos(t)]])


def Rz(t):
    return np.array([[math.cos(t), -math.sin(t), 0], [math.sin(t), math.cos(t), 0], [0, 0, 1]])


def test_5_intrinsic_zyx():
    r, beta, alpha = 0.3, -0.7, 1.1
    B = qf.FrameRotation.from_euler("zyx", [r, beta, alpha], frame="intrinsic", to="B", from_="A")
    close(B.as_matrix(), (Rz(r) @ Ry(beta) @ Rx(alpha)).T, 4e-16)


def test_5_C_from_B_by_zyx_minus90_90_0_and_its_gimbal_lock():
    C_from_B = qf.FrameRotation.from_euler("zyx", [-90, 90, 0], frame="intrinsic", degrees=True, to="C", from_="B")
    close(C_from_B.q_wxyz, [0.5, -0.5, -0.5, 0.5])
    e = C_from_B.as_euler("zyx", frame="intrinsic")
    assert e.gimbal_lock is True
    close(e.angles, [-pi / 2, pi / 2, 0])
    assert e.angles[2] == 0.0


def test_6_relative_rotation_errata_5_and_6():
    C_from_C = qf.FrameRotation.identity(to="C", from_="C")
    close(C_from_A.apply([0, 0, 1]), [-1, 0, 0])  # method 1: A's z written in C
    C_from_B = C_from_A * B_from_A.inverse()
    rel = qf.relative_rotation(C_from_A, C_from_B)
    assert abs(rel.angle - pi / 2) <= TOL
    close(rel.axis_in_global, [-1, 0, 0])  # C's −x
    close(rel.axis_in_first, [0, 0, 1])    # A's own z
    close(C_from_C.q_wxyz, [1, 0, 0, 0])
    with pytest.raises(qf.FrameMismatchError):
        qf.relative_rotation(C_from_A, B_from_A)


def test_conventions_of_the_seed_quaternion():
    # ^A_B q = (h, 0, 0, −h): active (Eigen) is its conjugate; scipy/ROS scalar last; JPL.
    close(B_from_A.as_quaternion(convention="frame"), [h, 0, 0, -h])
    close(B_from_A.as_quaternion(convention="eigen"), [h, 0, 0, h])
    close(B_from_A.as_quaternion(convention="scipy"), [0, 0, h, h])
    close(B_from_A.as_quaternion(convention="ros"), [0, 0, h, h])
    jpl = B_from_A.as_quaternion(convention="jpl")
    close(jpl, [0, 0, h, h])
    # JPL's attitude matrix C(q̄) = (2w² − 1)I − 2w[v]× + 2vvᵀ (Trawny & Roumeliotis 2005) is ^A_B M.
    v, w = jpl[:3], jpl[3]
    cross = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    close((2 * w * w - 1) * np.eye(3) - 2 * w * cross + 2 * np.outer(v, v), B_from_A.as_matrix())
    for c in qf.CONVENTIONS:
        back = qf.FrameRotation.from_quaternion(B_from_A.as_quaternion(convention=c), convention=c, to="B", from_="A")
        close(back.q_wxyz, B_from_A.q_wxyz)


def test_frames_file_of_the_seed(repo_root):
    graph = qf.load_frames(repo_root / "examples" / "frames" / "seed.toml")
    names = [f[0] for f in graph.frames()]
    assert {"A", "B", "C"} <= set(names)
    C_from_B = graph.lookup(to="C", from_="B")
    close(C_from_B.rotation.q_wxyz, [0.5, -0.5, -0.5, 0.5])

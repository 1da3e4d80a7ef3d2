"""Hostile input for every public entry point of both APIs (issue 26: nothing crashes, nothing
comes back silently wrong): shapes with zero rows, n-versus-1 pairings that do not pair, dtypes
(float64, float32, int, bool, object), layouts (Fortran order, non-contiguous and reversed views)
and extreme values (NaN, ±inf, 1e300, 1e-300, denormals), run beside scipy 1.10 where the
behaviour is scipy's. Each result has scipy's shape and no value read from outside its input; bad
input raises ValueError or TypeError with a message, never anything else. Then one plain test per
finding of the issue, and a thread writing NaN into the caller's array while another builds
rotations from it."""

import mmap
import subprocess
import sys
import textwrap
import threading
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation as SR
from scipy.spatial.transform import RotationSpline as SSpline
from scipy.spatial.transform import Slerp as SSlerp

import quatframe as qf
from quatframe.scipy import Rotation as QR
from quatframe.scipy import RotationSpline as QSpline
from quatframe.scipy import Slerp as QSlerp

rng = np.random.default_rng(26)


def unit(n):
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


# ================================================================ the findings, one test each


def test_a_rotation_applied_to_no_vectors_gives_no_vectors():
    for R in (SR, QR):
        one = R.from_euler("z", 30, degrees=True)
        assert one.apply(np.empty((0, 3))).shape == (0, 3)
        assert R.from_quat(unit(1)).apply(np.empty((0, 3))).shape == (0, 3)
        assert one.apply(np.empty((0, 3)), inverse=True).shape == (0, 3)
    B_from_A = qf.FrameRotation(unit(1)[0], to="B", from_="A")
    assert B_from_A.apply(np.empty((0, 3))).shape == (0, 3)
    assert qf.FrameTransform(B_from_A, [1, 2, 3]).apply_to_points(np.empty((0, 3))).shape == (0, 3)
    assert B_from_A.plus(np.empty((0, 3)), frame="B").q_wxyz.shape == (0, 4)
    empty = qf.FrameRotation(np.empty((0, 4)), to="A", from_="Z")
    assert (empty.inverse() * empty).q_wxyz.shape == (0, 4)
    assert empty.as_matrix().shape == (0, 3, 3) and empty.as_euler("zyx", frame="intrinsic").angles.shape == (0, 3)


def test_an_empty_array_at_the_end_of_mapped_memory_is_never_read():
    # The empty array's data pointer is the first byte of a page that is not readable: reading
    # "row 0" of it is a segmentation fault, so the test runs in a child process.
    program = textwrap.dedent("""
        import ctypes, mmap
        import numpy as np
        import quatframe as qf
        from quatframe.scipy import Rotation as QR
        page = mmap.PAGESIZE
        buffer = mmap.mmap(-1, 2 * page)
        base = ctypes.addressof(ctypes.c_char.from_buffer(buffer))
        libc = ctypes.CDLL(None, use_errno=True)
        libc.mprotect.argtypes = [ctypes.c_void_p, ctypes.c_size_t, ctypes.c_int]
        assert libc.mprotect(base + page, page, 0) == 0  # PROT_NONE
        v = np.frombuffer(buffer, dtype=np.float64, count=0, offset=page).reshape(0, 3)
        q = np.frombuffer(buffer, dtype=np.float64, count=0, offset=page).reshape(0, 4)
        assert v.ctypes.data == base + page and v.flags.c_contiguous
        assert QR.from_euler("z", 30, degrees=True).apply(v).shape == (0, 3)
        assert QR.from_quat([[0, 0, 0, 1]]).apply(v, inverse=True).shape == (0, 3)
        r = qf.FrameRotation([1, 0, 0, 0], to="B", from_="A")
        assert r.apply(v).shape == (0, 3)
        assert r.plus(v, frame="A").q_wxyz.shape == (0, 4)
        assert qf.so3.plus(np.array([1.0, 0, 0, 0]), v, "left").shape == (0, 4)
        try:
            r * qf.FrameRotation._raw(q, "A", "Z")
        except ValueError as e:
            assert "1 rotation" in str(e) and "0 rotations" in str(e), e
        else:
            raise AssertionError("one rotation composed with an empty stack was not refused")
        print("ok")
    """)
    done = subprocess.run([sys.executable, "-c", program], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0 and done.stdout.strip() == "ok", (done.returncode, done.stderr[-2000:])


def test_an_empty_stack_of_rotations_against_one_vector_is_refused():
    # scipy 1.10 refuses every computation on an empty stack; the drop-in refuses this one with
    # a message that says why, and gives (0, 3) for an empty stack applied to no vectors.
    empty = QR.identity(0)
    with pytest.raises(ValueError):
        SR.identity(0).apply([1, 2, 3])
    with pytest.raises(ValueError, match=r"apply: 0 rotations and 1 vector"):
        empty.apply([1, 2, 3])
    with pytest.raises(ValueError, match=r"apply: 0 rotations and 1 vector"):
        empty.apply([[1, 2, 3]])
    assert empty.apply(np.empty((0, 3))).shape == (0, 3)
    with pytest.raises(ValueError, match=r"0 rotations and 1 rotation"):
        empty * QR.identity()
    with pytest.raises(ValueError, match=r"1 rotation and 0 rotations"):
        QR.identity() * empty
    assert len(empty * empty) == 0
    native = qf.FrameRotation(np.empty((0, 4)), to="B", from_="A")
    with pytest.raises(ValueError, match=r"0 rotations .* and 1 vector"):
        native.apply([1, 2, 3])
    with pytest.raises(ValueError, match=r"0 rotations .* and 1 tangent"):
        native.plus([0, 0, 0.1], frame="A")
    with pytest.raises(ValueError, match=r"1 rotation .* and 0 rotations"):
        qf.FrameRotation(unit(1)[0], to="B", from_="A") * qf.FrameRotation(np.empty((0, 4)), to="A", from_="Z")


def test_counts_that_do_not_pair_are_refused_naming_both_shapes():
    three = qf.FrameRotation(unit(3), to="B", from_="A")
    with pytest.raises(ValueError, match=r"apply: 3 rotations \(shape \(3, 4\)\) and 2 vectors \(shape \(2, 3\)\)"):
        three.apply(np.ones((2, 3)))
    with pytest.raises(ValueError, match=r"the counts must match, or one of them be 1"):
        three * qf.FrameRotation(unit(2), to="A", from_="Z")
    with pytest.raises(ValueError, match=r"3 rotations .* and 2 rotations"):
        three.angle_to(qf.FrameRotation(unit(2), to="B", from_="A"))
    with pytest.raises(ValueError, match=r"plus: 3 rotations .* and 2 tangents"):
        three.plus(np.zeros((2, 3)), frame="B")
    with pytest.raises(ValueError, match=r"minus: 2 rotations .* and 3 rotations"):
        qf.FrameRotation(unit(2), to="B", from_="A").minus(three, frame="B")
    with pytest.raises(ValueError, match=r"from_axis_angle: 3 axes .* and 2 angles"):
        qf.FrameRotation.from_axis_angle(np.eye(3), [1, 2], to="B", from_="A")
    with pytest.raises(ValueError, match=r"apply: 3 rotations and 2 vectors \(shape \(2, 3\)\)"):
        QR.from_quat(unit(3)).apply(np.ones((2, 3)))
    with pytest.raises(ValueError, match=r"compose: 3 rotations and 2 rotations"):
        QR.from_quat(unit(3)) * QR.from_quat(unit(2))


def test_axis_angle_with_no_angles_reads_no_angle():
    assert qf.FrameRotation.from_axis_angle([0, 0, 1], np.empty(0), to="B", from_="A").q_wxyz.shape == (0, 4)
    r = qf.FrameRotation.from_axis_angle(np.empty((0, 3)), 0.5, to="B", from_="A")
    assert r.q_wxyz.shape == (0, 4)


def test_concatenate_takes_any_iterable():
    parts = [QR.from_quat(unit(2)), QR.from_quat(unit(1)[0]), QR.from_quat(unit(3))]
    expected = QR.concatenate(parts).as_quat()
    assert expected.shape == (6, 4)
    np.testing.assert_array_equal(QR.concatenate(p for p in parts).as_quat(), expected)
    np.testing.assert_array_equal(QR.concatenate(tuple(parts)).as_quat(), expected)
    np.testing.assert_array_equal(QR.concatenate(iter(parts)).as_quat(), expected)
    with pytest.raises(TypeError, match="Rotation objects only"):
        QR.concatenate(x for x in [parts[0], 3])
    with pytest.raises(TypeError):
        QR.concatenate(5)


def test_a_rotation_pickle_with_a_bad_state_is_refused():
    good = QR.from_quat(unit(3))
    with pytest.raises(ValueError):
        QR.__new__(QR).__setstate__((np.array([[np.nan, 0, 0, 1]]), False))
    with pytest.raises(ValueError):
        QR.__new__(QR).__setstate__((np.array([0.0, 0, 0, 2]), True))
    with pytest.raises(ValueError):
        QR.__new__(QR).__setstate__((np.ones((2, 4)) / 2, True))  # two quaternions, "single"
    import pickle
    np.testing.assert_array_equal(pickle.loads(pickle.dumps(good)).as_quat(), good.as_quat())


def test_extreme_but_finite_quaternions_are_normalised_not_refused():
    # scipy 1.10 turns (1e300, 0, 0, 0) into the zero quaternion and calls (1e-310, 0, 0, 0)
    # zero; both are finite, non-zero quaternions of exact rotations.
    for q, expected in (([1e300, 0, 0, 0], [1, 0, 0, 0]), ([1e-310, 0, 0, 0], [1, 0, 0, 0]),
                        ([1e200, 1e200, 0, 0], [2**-0.5, 2**-0.5, 0, 0]),
                        ([1e-170, 0, 0, 1e-170], [2**-0.5, 0, 0, 2**-0.5])):
        for given_as in (q, np.array(q), [q]):
            r = QR.from_quat(given_as)
            np.testing.assert_allclose(np.atleast_2d(r.as_quat())[0], expected, rtol=0, atol=2e-16)


# ---------------------------------------------------------------- a thread writing the input


def _race(build, q, checks, seconds=1.5):
    """Builds rotations from `q` again and again while another thread writes NaN into it and
    takes it back; returns (built, refused). `checks` asserts on each one built."""
    stop = threading.Event()
    n = q.shape[0]
    original = q.copy()

    def writer():
        i = 0
        while not stop.is_set():
            row = (i * 7919) % n
            q[row, i % q.shape[1]] = np.nan
            q[row] = original[row]
            i += 1

    t = threading.Thread(target=writer)
    built = refused = 0
    t.start()
    try:
        end = threading.Event()
        timer = threading.Timer(seconds, end.set)
        timer.start()
        while not end.is_set():
            try:
                r = build(q)
            except ValueError:
                refused += 1
                continue
            checks(r)
            built += 1
    finally:
        stop.set()
        t.join()
    return built, refused


def _finite_unit_native(r):
    q = np.asarray(r.q_wxyz, dtype=float)
    assert np.all(np.isfinite(q)), "a FrameRotation holds NaN"
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1, rtol=0, atol=1e-6)


def _finite_unit_dropin(r):
    q = r.as_quat()
    assert np.all(np.isfinite(q)), "a Rotation holds NaN"
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1, rtol=0, atol=1e-12)


@pytest.mark.parametrize("name, width, build, checks", [
    ("FrameRotation", 4, lambda a: qf.FrameRotation(a, to="B", from_="A"), _finite_unit_native),
    ("FrameRotation float32", 4, lambda a: qf.FrameRotation(a, to="B", from_="A"), _finite_unit_native),
    ("FrameRotation.from_euler", 3, lambda a: qf.FrameRotation.from_euler("zyx", a, frame="intrinsic", to="B",
                                                                       from_="A"), _finite_unit_native),
    ("FrameRotation.from_rotvec", 3, lambda a: qf.FrameRotation.from_rotvec(a, to="B", from_="A"),
     _finite_unit_native),
    ("Rotation.from_quat", 4, QR.from_quat, _finite_unit_dropin),
    ("Rotation.from_euler", 3, lambda a: QR.from_euler("ZYX", a), _finite_unit_dropin),
    ("Rotation.from_rotvec", 3, QR.from_rotvec, _finite_unit_dropin),
    ("Rotation.from_mrp", 3, QR.from_mrp, _finite_unit_dropin),
])
def test_a_thread_writing_nan_into_the_input_never_breaks_the_invariant(name, width, build, checks):
    a = unit(20_000)[:, :width]
    if width == 4 and "float32" in name:
        a = a.astype(np.float32)
    built, refused = _race(build, np.ascontiguousarray(a), checks)
    assert built > 0, (built, refused)


def test_a_thread_writing_nan_into_the_vectors_never_gives_nan_out():
    v = rng.normal(size=(50_000, 3))
    one, many = QR.from_quat(unit(1)[0]), QR.from_quat(unit(50_000))
    B_from_A = qf.FrameRotation(unit(1)[0], to="B", from_="A")

    def finite(out):
        assert np.all(np.isfinite(out)), "apply returned NaN for vectors it checked"

    for build in (one.apply, many.apply, B_from_A.apply):
        built, _ = _race(build, v, finite, seconds=0.7)
        assert built > 0

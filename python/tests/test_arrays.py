"""Shapes, dtypes, memory layout, threads and bad input: a clear ValueError (or scipy's exception
type) that says what was wrong, never a crash or a silently wrong rotation."""

import pickle
import threading
import tracemalloc

import numpy as np
import pytest
from scipy.spatial.transform import Rotation as SR

import quatframe as qf
from quatframe import _core
from quatframe.scipy import Rotation as QR

rng = np.random.default_rng(7)


def unit(n):
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


# ---------------------------------------------------------------- bad input


@pytest.mark.parametrize("bad, message", [
    ([np.nan, 0, 0, 1], "NaN or an infinity"),
    ([0, np.inf, 0, 1], "NaN or an infinity"),
    ([0, 0, 0, 0], "zero norm"),
    ([1, 2, 3], r"shape \(4,\) or \(N x 4\), got \(3,\)"),
    ([[[1, 0, 0, 0]]], r"got \(1, 1, 4\)"),
])
def test_dropin_rejects_bad_quaternions(bad, message):
    with pytest.raises(ValueError, match=message):
        QR.from_quat(bad)
    # The same quaternion as a float64 (4,) array, the case the single-rotation fast path takes
    # when the quaternion is good: a bad one must still reach the same error.
    with pytest.raises(ValueError, match=message):
        QR.from_quat(np.array(bad, dtype=np.float64))


@pytest.mark.parametrize("row", [0, 2047, 2048, 5000, 9999])
@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_apply_names_the_bad_vector_in_any_block(row, bad):
    # One rotation applied to many vectors checks them a block (2048) at a time, just before
    # rotating each: the row in the message is the row of the whole array.
    v = rng.normal(size=(10000, 3))
    v[row, 1] = bad
    with pytest.raises(ValueError, match=rf"NaN or an infinity in `vectors` \(row {row}, value 1\)"):
        QR.from_quat([0, 0, 0.6, 0.8]).apply(v)
    with pytest.raises(ValueError, match=rf"\(row {row}, value 1\)"):
        QR.from_quat([[0, 0, 0.6, 0.8]] * 10000).apply(v)


def test_single_rotation_fast_path_is_the_general_path_bit_for_bit():
    # from_quat of a float64 (4,) array and as_matrix of a single rotation are plain CPython
    # functions; a list, float32 input and a stack go through the general path. Same numbers.
    for q in rng.normal(size=(200, 4)) * np.exp(rng.uniform(-30, 30, size=(200, 1))):
        fast = QR.from_quat(q)
        general = QR.from_quat(q.tolist())
        assert fast.single and general.single
        np.testing.assert_array_equal(fast.as_quat(), general.as_quat())
        # (a stack's matrices come from the batch kernel, whose sums may round one ulp apart)
        np.testing.assert_allclose(fast.as_matrix(), QR.from_quat(q[None, :]).as_matrix()[0], rtol=0, atol=3e-16)
        np.testing.assert_allclose(fast.as_matrix(), SR.from_quat(q).as_matrix(), rtol=0, atol=1e-15)
    strided = np.array([[0.0, 9.0], [0.0, 9.0], [1.0, 9.0], [1.0, 9.0]])[:, 0]
    np.testing.assert_allclose(QR.from_quat(strided).as_quat(), [0, 0, 2**-0.5, 2**-0.5], rtol=0, atol=2e-16)
    assert QR.from_quat(np.float32([0, 0, 0, 2])).as_quat().tolist() == [0, 0, 0, 1]
    with pytest.raises(TypeError):
        QR.as_matrix(3)
    with pytest.raises(TypeError):
        QR.from_quat()


def test_dropin_names_the_bad_row():
    q = unit(5)
    q[3, 1] = np.nan
    with pytest.raises(ValueError, match="quaternion 3"):
        QR.from_quat(q)
    v = np.ones((5, 3))
    v[2, 0] = np.inf
    with pytest.raises(ValueError, match=r"row 2"):
        QR.from_quat(unit(5)).apply(v)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_dropin_rejects_a_bad_entry_anywhere_in_a_matrix(bad):
    for k in range(9):
        m = np.tile(np.eye(3), (3, 1, 1))
        m[1].flat[k] = bad
        with pytest.raises(ValueError, match=r"NaN or an infinity in `matrix` \(matrix 1\)"):
            QR.from_matrix(m)


def test_dropin_exception_types_are_scipys():
    r = QR.from_quat(unit(3))
    for bad in (lambda m: m.from_quat([1, 2]), lambda m: m.from_matrix(np.eye(2)), lambda m: m.from_rotvec([1, 2]),
                lambda m: m.from_euler("xyz", [1, 2]), lambda m: m.from_euler("xxz", [1, 2, 3]),
                lambda m: m.from_euler("xYz", [1, 2, 3]), lambda m: m.from_quat(unit(2)).as_euler("xyzz"),
                lambda m: m.from_quat(unit(2)) * m.from_quat(unit(3)), lambda m: m.from_quat(unit(2)).mean([-1, 1])):
        with pytest.raises(ValueError):
            bad(SR)
        with pytest.raises(ValueError):
            bad(QR)
    for bad in (lambda m: len(m.from_quat([0, 0, 0, 1])), lambda m: m.from_quat([0, 0, 0, 1])[0],
                lambda m: m.concatenate([1]), lambda m: m.from_quat([0, 0, 0, 1]) * 3):
        with pytest.raises(TypeError):
            bad(SR)
        with pytest.raises(TypeError):
            bad(QR)
    with pytest.raises(IndexError):
        r[5]


def test_native_rejects_bad_input_with_what_and_where():
    with pytest.raises(ValueError, match="not unit|norm"):
        qf.FrameRotation([1, 0, 0, 0.5], to="B", from_="A")
    with pytest.raises(ValueError, match="quaternion 1"):
        qf.FrameRotation([[1, 0, 0, 0], [0, 0, 0, 0]], to="B", from_="A")
    with pytest.raises(ValueError, match="NaN|finite"):
        qf.FrameRotation([np.nan, 0, 0, 1], to="B", from_="A")
    with pytest.raises(ValueError, match="orthonormal"):
        qf.FrameRotation.from_matrix(np.ones((3, 3)), to="B", from_="A")
    with pytest.raises(ValueError, match="unknown Euler sequence 'xxy'"):
        qf.FrameRotation.from_euler("xxy", [1, 2, 3], frame="intrinsic", to="B", from_="A")
    with pytest.raises(ValueError, match="'intrinsic' or 'extrinsic'"):
        qf.FrameRotation.from_euler("zyx", [1, 2, 3], frame="body", to="B", from_="A")
    with pytest.raises(ValueError, match=r"shape \(3,\) or \(N, 3\)"):
        qf.FrameRotation.from_rotvec([1, 2], to="B", from_="A")
    with pytest.raises(ValueError, match="convention must be one of"):
        qf.FrameRotation.from_quaternion([0, 0, 0, 1], convention="hamilton", to="B", from_="A")
    with pytest.raises(ValueError, match="frame name"):
        qf.FrameRotation([1, 0, 0, 0], to="", from_="A")
    with pytest.raises(TypeError):
        qf.FrameRotation([1, 0, 0, 0], "B", "A")  # to= and from_= are keyword-only
    with pytest.raises(ValueError, match="array of numbers|could not convert"):
        qf.FrameRotation(["w", "x", "y", "z"], to="B", from_="A")
    r = qf.FrameRotation([0, 0, 0, 1], to="B", from_="A")  # an exact half turn about z
    with pytest.raises(ValueError, match="Gibbs|half turn|singular|infinite"):
        r.as_gibbs()
    with pytest.raises(qf.FrameMismatchError, match="'B' or 'A', not 'C'"):
        r.plus([0, 0, 0.1], frame="C")
    with pytest.raises(ValueError, match="frames file|line|No such|cannot"):
        qf.load_frames("/nonexistent/frames.toml")


# ---------------------------------------------------------------- shapes, dtypes, layout


def test_single_and_stacked_shapes():
    one = qf.FrameRotation(unit(1)[0], to="B", from_="A")
    many = qf.FrameRotation(unit(6), to="B", from_="A")
    assert one.as_matrix().shape == (3, 3) and many.as_matrix().shape == (6, 3, 3)
    e = many.as_euler("zyx", frame="extrinsic")
    assert e.angles.shape == (6, 3) and e.gimbal_lock.shape == (6,)
    assert isinstance(one.as_euler("zyx", frame="extrinsic").gimbal_lock, bool)
    assert one.apply(np.ones((4, 3))).shape == (4, 3)
    assert many.apply(np.ones(3)).shape == (6, 3)
    assert len(many[1:4]) == 3 and many[2].single
    assert QR.from_quat(unit(1)).apply(np.ones(3)).shape == (1, 3)  # scipy's rule for a stack of one
    assert QR.from_quat(unit(1)[0]).apply(np.ones((1, 3))).shape == (1, 3)


def test_float32_stays_float32_through_the_batch_kernels():
    q32 = unit(100).astype(np.float32)
    r = qf.FrameRotation(q32, to="B", from_="A")
    assert r.q_wxyz.dtype == np.float32
    assert r.as_matrix().dtype == np.float32
    assert r.as_euler("zyx", frame="intrinsic").angles.dtype == np.float32
    assert r.apply(np.ones((100, 3), dtype=np.float32)).dtype == np.float32
    assert (r * qf.FrameRotation(q32, to="A", from_="Z")).q_wxyz.dtype == np.float32
    r64 = qf.FrameRotation(q32.astype(float), to="B", from_="A")
    np.testing.assert_allclose(r.as_matrix(), r64.as_matrix(), atol=4e-7)


def test_other_layouts_are_accepted():
    q = unit(50)
    fortran = np.asfortranarray(q)
    strided = np.concatenate([q, q], axis=1)[:, ::2]  # a non-contiguous view
    reference = QR.from_quat(q).as_matrix()
    np.testing.assert_array_equal(QR.from_quat(fortran).as_matrix(), reference)
    np.testing.assert_array_equal(QR.from_quat(np.concatenate([q, q], axis=1)[:, 0:4]).as_matrix(), reference)
    assert QR.from_quat(strided).as_matrix().shape == (50, 3, 3)
    np.testing.assert_array_equal(QR.from_quat(q.tolist()).as_matrix(), reference)
    np.testing.assert_array_equal(QR.from_quat((q * 1e6).astype(np.int64)).as_quat().shape, (50, 4))


def peak_bytes(f):
    tracemalloc.start()
    tracemalloc.reset_peak()
    before = tracemalloc.get_traced_memory()[0]
    result = f()
    peak = tracemalloc.get_traced_memory()[1] - before
    tracemalloc.stop()
    return result, peak


def test_contiguous_float64_goes_to_the_kernels_without_a_copy():
    n = 200_000
    q = unit(n)  # C-contiguous float64: 6.4 MB
    out_bytes = n * 3 * 8 + n  # angles and lock flags
    _, peak = peak_bytes(lambda: _core.euler(q, "zyx", "intrinsic", 1e-7))
    assert peak < out_bytes + 1_000_000, peak  # the output only: the input was not copied
    fortran_input = np.asfortranarray(q)
    _, peak_f = peak_bytes(lambda: _core.euler(fortran_input, "zyx", "intrinsic", 1e-7))
    assert out_bytes + q.nbytes - 1_000_000 < peak_f < out_bytes + q.nbytes + 1_000_000, peak_f  # one copy


def test_pickle_and_copy_keep_the_rotation():
    r = QR.from_quat(unit(4))
    s = pickle.loads(pickle.dumps(r))
    np.testing.assert_array_equal(s.as_quat(), r.as_quat())
    assert not s.single
    one = pickle.loads(pickle.dumps(QR.from_quat(unit(1)[0])))
    assert one.single


def test_threads_give_the_same_answers_as_one_thread():
    q = unit(100_000)
    expected = QR.from_quat(q).as_euler("ZYX")
    results = [None] * 4

    def work(i):
        results[i] = QR.from_quat(q).as_euler("ZYX")

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        np.testing.assert_array_equal(r, expected)


def test_frame_transform_points_and_directions():
    B_from_A = qf.FrameRotation.from_axis_angle([0, 0, 1], np.pi / 2, to="B", from_="A")
    T = qf.FrameTransform(B_from_A, [1, 2, 3])  # A's origin is at (1, 2, 3) in B
    np.testing.assert_allclose(T.apply_to_points([1, 0, 0]), [1, 1, 3], atol=1e-15)
    np.testing.assert_allclose(T.apply_to_directions([1, 0, 0]), [0, -1, 0], atol=1e-15)
    back = T.inverse()
    assert (back.to, back.from_) == ("A", "B")
    np.testing.assert_allclose(back.apply_to_points(T.apply_to_points([0.3, -2, 5])), [0.3, -2, 5], atol=1e-14)
    np.testing.assert_allclose((T * back).as_matrix(), np.eye(4), atol=1e-15)
    with pytest.raises(qf.FrameMismatchError):
        T * T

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


def test_a_checked_input_is_copied_a_chunk_at_a_time_not_whole():
    # What is checked and then built into a rotation is copied into a buffer a chunk at a time (in
    # cache), so that another thread cannot change it in between: a C-contiguous float64 input
    # costs no copy of its own, a Fortran-order one numpy's conversion only.
    import tracemalloc

    def peak(f):
        tracemalloc.start()
        tracemalloc.reset_peak()
        before = tracemalloc.get_traced_memory()[0]
        f()
        used = tracemalloc.get_traced_memory()[1] - before
        tracemalloc.stop()
        return used

    q = unit(200_000)  # 6.4 MB
    out = q.nbytes
    fortran = np.asfortranarray(q)
    for build in (lambda a: qf.FrameRotation(a, to="B", from_="A"), QR.from_quat):
        in_place = peak(lambda: build(q))  # (a Rotation's own storage is not numpy's: not counted)
        assert in_place < out + 500_000
        assert q.nbytes - 500_000 < peak(lambda: build(fortran)) - in_place < q.nbytes + 500_000
    v = q[:, :3].copy()
    for build in (lambda a: qf.FrameRotation.from_euler("zyx", a, frame="intrinsic", to="B", from_="A"),
                  lambda a: qf.FrameRotation.from_rotvec(a, to="B", from_="A"), QR.from_rotvec,
                  lambda a: QR.from_euler("ZYX", a)):
        assert peak(lambda: build(v)) < out + 500_000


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


def test_a_frames_file_nested_too_deep_is_refused_not_a_crash():
    # 100 000 dotted parts once overflowed the TOML parser's stack (a segfault in parse_frames).
    with pytest.raises(ValueError, match="nested deeper than 128 levels"):
        qf.parse_frames("[frames.A]\n" + "x." * 100_000 + "x = 1\n")


def test_a_frames_file_with_a_deep_chain_and_shuffled_samples_loads():
    # A 20 000-deep parent chain once recursed (and copied the chain) per level; samples in any
    # order are sorted once; two at the same time are an error naming both lines.
    chain = "[frames.f0]\n" + "".join(f'[frames.f{i}]\nparent = "f{i - 1}"\n' for i in range(1, 20_000))
    g = qf.parse_frames(chain)
    assert len(g.frames()) == 20_000
    twice = ("[frames.w]\n[frames.r]\nparent = \"w\"\n"
             "[[frames.r.samples]]\ntime = 2\n[[frames.r.samples]]\ntime = 1\n[[frames.r.samples]]\ntime = 2\n")
    with pytest.raises(ValueError, match="time 2 is given twice, on lines 5 and 9"):
        qf.parse_frames(twice)


# ================================================================ properties (hypothesis)

PROPERTY = settings(max_examples=150, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])

EXTREMES = [np.nan, np.inf, -np.inf, 1e300, -1e300, 1e-300, -1e-300, 5e-324, 1e-310, 0.0, -0.0]
TAME = st.floats(min_value=-10, max_value=10, allow_nan=False).filter(lambda x: x == 0 or abs(x) > 1e-6)
COUNTS = [0, 1, 2, 3, 7]


@st.composite
def hostile(draw, width, extra_ndim=True):
    """An array-like meant for an input of shape (width,) or (N, width): often that, sometimes
    another shape; float64, float32, int, bool, object of numbers or of junk; C or Fortran order,
    a non-contiguous or a reversed view; tame values or extreme ones."""
    n = draw(st.sampled_from(COUNTS))
    shapes = [(width,), (n, width), (n, width), (n, width)]
    if extra_ndim:
        shapes += [(), (n,), (n, width + 1), (n, max(width - 1, 1)), (2, n, width), (width, 1)]
    shape = draw(st.sampled_from(shapes))
    size = int(np.prod(shape))
    extreme = draw(st.booleans())
    values = draw(st.lists(st.one_of(TAME, st.sampled_from(EXTREMES)) if extreme else TAME,
                           min_size=size, max_size=size))
    a = np.array(values, dtype=np.float64).reshape(shape)
    kind = draw(st.sampled_from(["float64", "float64", "float64", "float32", "int", "bool", "object", "junk", "list"]))
    if kind == "float32":
        with np.errstate(over="ignore"):
            a = a.astype(np.float32)
    elif kind == "int":
        a = np.nan_to_num(a, posinf=3, neginf=-3).clip(-5, 5).round().astype(np.int64)
    elif kind == "bool":
        a = a != 0
    elif kind == "object":
        a = a.astype(object)
    elif kind == "junk":
        a = np.array([draw(st.sampled_from(["x", None, "1e3", b"\x00", (1,)])) for _ in range(size)] or ["x"],
                     dtype=object)[:size].reshape(shape) if size else np.array("junk", dtype=object)
    elif kind == "list":
        return a.tolist()
    layout = draw(st.sampled_from(["C", "F", "strided", "reversed"]))
    if a.ndim >= 1 and layout == "F":
        a = np.asfortranarray(a)
    elif a.ndim >= 1 and layout == "strided":
        wide = np.repeat(a, 2, axis=-1)
        a = wide[..., ::2]
        assert a.ndim == 0 or not a.flags.c_contiguous or a.size <= 1
    elif a.ndim >= 1 and layout == "reversed":
        a = a[::-1]
    return a


def outcome(f):
    """(result, None) or (None, exception), warnings silenced (scipy's ComplexWarning and the like)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            return f(), None
        except Exception as e:  # noqa: BLE001 (the test inspects which)
            return None, e


def refused_cleanly(e):
    assert isinstance(e, (ValueError, TypeError)), f"{type(e).__name__}: {e}"
    assert str(e), f"{type(e).__name__} without a message"


def tame(x):
    """Whether x is an array of finite numbers of moderate size (where scipy's values are the reference)."""
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        return False
    return bool(np.all(np.isfinite(a)) and np.all((a == 0) | (np.abs(a) > 1e-6)) and np.all(np.abs(a) < 1e6))


def arrays_of(result):
    if isinstance(result, (QR, SR)):
        return [result.as_quat()]
    if isinstance(result, tuple):
        return [np.asarray(r) for r in result if not isinstance(r, (QR, SR))]
    return [np.asarray(result)]


def check_beside_scipy(call, inputs, atol=1e-9, differs_on_purpose=()):
    """call(Rotation class) on both: quatframe.scipy refuses cleanly or gives finite numbers, with
    scipy's shape where scipy gives a result, and scipy's values on tame input; it refuses tame
    input only where scipy does too (or for a reason of docs/python.md, `differs_on_purpose`);
    the same call twice gives the same bits."""
    ours, error = outcome(lambda: call(QR))
    theirs, their_error = outcome(lambda: call(SR))
    if error is not None:
        refused_cleanly(error)
        if any(reason in str(error) for reason in differs_on_purpose):
            return
        if all(tame(x) for x in inputs) and their_error is None:
            assert not all(np.all(np.isfinite(a)) for a in arrays_of(theirs)), \
                f"refused what scipy computes: {error}"
        return
    again, _ = outcome(lambda: call(QR))
    for a, b in zip(arrays_of(ours), arrays_of(again)):
        np.testing.assert_array_equal(a, b)  # nothing read from outside the input
    for a in arrays_of(ours):
        assert a.dtype != object and np.all(np.isfinite(a)), a
    if isinstance(ours, QR):
        q = np.atleast_2d(ours.as_quat())
        np.testing.assert_allclose(np.linalg.norm(q, axis=-1), 1, atol=1e-12)
    if their_error is not None:
        return
    assert isinstance(ours, QR) == isinstance(theirs, SR)
    if isinstance(ours, QR):
        assert ours.single == theirs.single
    for a, b in zip(arrays_of(ours), arrays_of(theirs)):
        assert a.shape == b.shape, (a.shape, b.shape)
        if all(tame(x) for x in inputs) and np.all(np.isfinite(b)):
            if isinstance(ours, QR):  # quaternions: equal up to sign
                d = np.minimum(np.abs(a - b).max(axis=-1, initial=0), np.abs(a + b).max(axis=-1, initial=0))
                assert np.all(d <= atol), d
            else:
                np.testing.assert_allclose(a, b, rtol=1e-9, atol=atol)


def stack(R, n):
    """n rotations (a single one for None) of the class R from the same numbers."""
    q = np.random.default_rng(100 if n is None else n).normal(size=4 if n is None else (n, 4))
    q /= np.linalg.norm(q, axis=-1, keepdims=True) if q.size else 1
    return R.from_quat(q) if n != 0 else R.from_quat(np.empty((0, 4)))


STACKS = st.sampled_from([None, 0, 1, 2, 3, 7])


@PROPERTY
@given(a=hostile(4))
def test_from_quat_beside_scipy(a):
    check_beside_scipy(lambda R: R.from_quat(a), [a])
    check_beside_scipy(lambda R: R(a), [a])


@PROPERTY
@given(a=hostile(3), degrees=st.booleans())
def test_from_rotvec_and_mrp_beside_scipy(a, degrees):
    check_beside_scipy(lambda R: R.from_rotvec(a, degrees=degrees), [a])
    check_beside_scipy(lambda R: R.from_mrp(a), [a])


@PROPERTY
@given(data=st.data(), seq=st.sampled_from(["z", "X", "xy", "YZ", "ZYX", "xyz", "zxz", "YXY"]),
       degrees=st.booleans())
def test_from_euler_beside_scipy(data, seq, degrees):
    a = data.draw(hostile(len(seq)))
    if len(seq) == 1 and data.draw(st.booleans()):
        a = data.draw(st.one_of(TAME, st.sampled_from(EXTREMES)))  # a bare angle
    check_beside_scipy(lambda R: R.from_euler(seq, a, degrees=degrees), [a])


@st.composite
def matrices(draw):
    n = draw(st.sampled_from([None, 0, 1, 2, 5]))
    m = SR.random(n, random_state=draw(st.integers(0, 9))).as_matrix() if n != 0 else np.empty((0, 3, 3))
    change = draw(st.sampled_from(["none", "value", "shape", "layout", "float32", "list"]))
    if change == "value" and m.size:
        m = m.copy()
        m.flat[draw(st.integers(0, m.size - 1))] = draw(st.sampled_from(EXTREMES))
    elif change == "shape":
        m = draw(st.sampled_from([np.eye(2), np.ones((2, 3, 4)), np.ones((3,)), np.ones((2, 2, 3, 3)), np.ones(())]))
    elif change == "layout" and m.ndim == 3:
        m = np.asfortranarray(m)[::-1]
    elif change == "float32":
        m = m.astype(np.float32)
    elif change == "list":
        return m.tolist()
    return m


@PROPERTY
@given(m=matrices())
def test_from_matrix_beside_scipy(m):
    check_beside_scipy(lambda R: R.from_matrix(m), [m], atol=1e-6)


@PROPERTY
@given(n=STACKS, seq=st.sampled_from(["ZYX", "xyz", "zxz", "XYX"]), degrees=st.booleans())
def test_representations_of_any_stack_beside_scipy(n, seq, degrees):
    for call in (lambda R: stack(R, n).as_quat(), lambda R: stack(R, n).as_matrix(),
                 lambda R: stack(R, n).as_rotvec(degrees=degrees), lambda R: stack(R, n).as_mrp(),
                 lambda R: stack(R, n).as_euler(seq, degrees=degrees), lambda R: stack(R, n).magnitude(),
                 lambda R: stack(R, n).inv(), lambda R: stack(R, n).mean(),
                 lambda R: stack(R, n)[::-1], lambda R: stack(R, 3 if n is None else n).reduce()):
        # (reduce() of a single rotation: scipy 1.10 returns a stack of one, the drop-in a single;
        # the mean of no rotations: scipy 1.10 returns a rotation, the drop-in refuses)
        check_beside_scipy(call, [], differs_on_purpose=("no rotations to average",))
    if n is not None:
        assert len(stack(QR, n)) == n
    r = stack(QR, n)
    expected = () if n is None else (n,)
    assert r.as_matrix().shape == expected + (3, 3) and r.as_euler(seq).shape == expected + (3,)


@PROPERTY
@given(n=STACKS, a=hostile(3), inverse=st.booleans())
def test_apply_beside_scipy(n, a, inverse):
    check_beside_scipy(lambda R: stack(R, n).apply(a, inverse=inverse), [a])
    ours, error = outcome(lambda: stack(QR, n).apply(a, inverse=inverse))
    if error is None:  # scipy's shape rule, said once more: no leading axis only when both are single
        rows = np.shape(a)[0] if np.ndim(a) == 2 else 1
        if n is None and np.ndim(a) == 1:
            assert ours.shape == (3,)
        else:
            assert ours.shape == (rows if n in (None, 1) else n, 3)


@PROPERTY
@given(n=STACKS, m=STACKS)
def test_composition_beside_scipy(n, m):
    check_beside_scipy(lambda R: stack(R, n) * stack(R, m), [])
    ours, error = outcome(lambda: stack(QR, n) * stack(QR, m))
    pairs = n == m or (n in (None, 1) and m not in (0,)) or (m in (None, 1) and n not in (0,))
    assert (error is None) == pairs, (n, m, error)
    if error is not None:
        assert str(error).startswith(f"compose: {1 if n is None else n} rotation"), error


@PROPERTY
@given(n=st.sampled_from([1, 2, 3, 7]), w=hostile(1, extra_ndim=False))
def test_mean_with_hostile_weights_beside_scipy(n, w):
    weights = np.asarray(w).reshape(-1)[:n] if np.asarray(w).dtype != object or np.size(w) else w
    check_beside_scipy(lambda R: stack(R, n).mean(weights), [weights], atol=1e-6,
                       differs_on_purpose=("sum to 0", "not unique"))


@PROPERTY
@given(a=hostile(3), b=hostile(3), sensitivity=st.booleans())
def test_align_vectors_beside_scipy(a, b, sensitivity):
    def call(R):
        return R.align_vectors(a, b, return_sensitivity=sensitivity)
    ours, error = outcome(lambda: call(QR))
    if error is not None:
        refused_cleanly(error)
        return
    for x in arrays_of(ours):
        assert np.all(np.isfinite(x)) or sensitivity, x  # an undetermined sensitivity is infinite, as scipy's
    assert ours[0].single


@PROPERTY
@given(num=st.sampled_from([None, 0, 1, 3]), seed=st.integers(0, 5))
def test_identity_random_concatenate_beside_scipy(num, seed):
    check_beside_scipy(lambda R: R.identity(num), [])
    check_beside_scipy(lambda R: R.random(num, random_state=seed), [], atol=1e-15)
    parts = [n for n in (num, 2, None) if n != 0]
    check_beside_scipy(lambda R: R.concatenate([stack(R, k) for k in parts]), [])
    check_beside_scipy(lambda R: R.concatenate(stack(R, k) for k in parts), [])  # scipy refuses a generator


@PROPERTY
@given(times=hostile(1, extra_ndim=False), keys=st.sampled_from([2, 3, 5]))
def test_slerp_and_spline_with_hostile_times(times, keys):
    t = np.asarray(times, dtype=object).reshape(-1) if np.size(times) else np.asarray(times)
    key_times = np.arange(keys, dtype=float)

    def slerp(R):
        return SSlerp if R is SR else QSlerp

    def spline(R):
        return SSpline if R is SR else QSpline

    for call in (lambda R: slerp(R)(key_times, stack(R, keys))(t),
                 lambda R: spline(R)(key_times, stack(R, keys))(t),
                 lambda R: spline(R)(key_times, stack(R, keys))(t, 1)):
        ours, error = outcome(lambda: call(QR))
        if error is not None:
            refused_cleanly(error)
        else:
            for a in arrays_of(ours):
                assert np.all(np.isfinite(a)) and a.shape[:1] == np.shape(t)[:1]


# ---------------------------------------------------------------- the native API

def check_native(call, width_out=None):
    """call() refuses cleanly, or gives finite numbers; a FrameRotation is unit and finite."""
    result, error = outcome(call)
    if error is not None:
        refused_cleanly(error)
        return None
    if isinstance(result, qf.FrameRotation):
        _finite_unit_native(np.atleast_2d(result.q_wxyz) if False else result if result.single is False else
                            qf.FrameRotation._raw(np.atleast_2d(result.q_wxyz), result.to, result.from_))
        again, _ = outcome(call)
        np.testing.assert_array_equal(result.q_wxyz, again.q_wxyz)
        return result
    for a in arrays_of(result if not isinstance(result, tuple) else tuple(
            x for x in result if not isinstance(x, (bool, qf.FrameRotation)) and x is not None)):
        assert np.all(np.isfinite(a.astype(float))), a
    return result


def rows_of(a, width):
    """What a (width,) or (N, width) input promises: (single, N), or None for another shape."""
    try:
        shape = np.shape(a)
    except Exception:  # noqa: BLE001
        return None
    if shape == (width,):
        return True, 1
    if len(shape) == 2 and shape[1] == width:
        return False, shape[0]
    return None


def native_stack(n, to="B", from_="A"):
    q = np.random.default_rng(100 if n is None else n).normal(size=4 if n is None else (n, 4))
    q /= np.linalg.norm(q, axis=-1, keepdims=True) if q.size else 1
    return qf.FrameRotation(q, to=to, from_=from_)


@PROPERTY
@given(a=hostile(4), convention=st.sampled_from(qf.CONVENTIONS))
def test_native_construction_from_quaternions(a, convention):
    for call in (lambda: qf.FrameRotation(a, to="B", from_="A"),
                 lambda: qf.FrameRotation.from_quaternion(a, convention=convention, to="B", from_="A")):
        r = check_native(call)
        promise = rows_of(a, 4)
        if r is not None:
            assert promise is not None and r.single == promise[0] and (r.single or len(r) == promise[1])


@PROPERTY
@given(a=hostile(3), seq=st.sampled_from(qf.EULER_SEQUENCES), frame=st.sampled_from(["intrinsic", "extrinsic"]))
def test_native_construction_from_three_numbers(a, seq, frame):
    for call in (lambda: qf.FrameRotation.from_rotvec(a, to="B", from_="A"),
                 lambda: qf.FrameRotation.from_mrp(a, to="B", from_="A"),
                 lambda: qf.FrameRotation.from_gibbs(a, to="B", from_="A"),
                 lambda: qf.FrameRotation.from_euler(seq, a, frame=frame, to="B", from_="A"),
                 lambda: qf.FrameRotation.from_axis_angle(a, 0.5, to="B", from_="A")):
        r = check_native(call)
        promise = rows_of(a, 3)
        if r is not None:
            assert promise is not None and r.single == promise[0] and (r.single or len(r) == promise[1])


@PROPERTY
@given(m=matrices())
def test_native_construction_from_matrices(m):
    r = check_native(lambda: qf.FrameRotation.from_matrix(m, to="B", from_="A"))
    if r is not None:
        assert r.single == (np.ndim(m) == 2)


@PROPERTY
@given(n=STACKS, a=hostile(3), angle=hostile(1, extra_ndim=False))
def test_native_operations_with_hostile_vectors(n, a, angle):
    r = native_stack(n)
    for call in (lambda: r.apply(a), lambda: r.plus(a, frame="B"), lambda: r.plus(a, frame="A"),
                 lambda: qf.FrameTransform(native_stack(None), a).apply_to_points(a),
                 lambda: qf.so3.exp(a), lambda: qf.so3.hat(a), lambda: qf.so3.left_jacobian(a),
                 lambda: qf.so3.right_jacobian_inverse(a),
                 lambda: qf.FrameRotation.from_axis_angle([0, 0, 1], np.asarray(angle).reshape(-1)
                                                          if np.asarray(angle).dtype != object else angle,
                                                          to="B", from_="A")):
        check_native(call)
    out, error = outcome(lambda: r.apply(a))
    promise = rows_of(a, 3)
    if error is None:
        assert promise is not None
        single_v, rows = promise
        n_r = 1 if n is None else n
        assert out.shape == ((3,) if (n is None and single_v) else (rows if n_r == 1 else n_r, 3))
    elif promise is not None and tame(a):
        n_r = 1 if n is None else n
        assert not (n_r == promise[1] or (n_r == 1) or (promise[1] == 1 and n_r > 0)), error


@PROPERTY
@given(n=STACKS, m=STACKS)
def test_native_pairs_of_stacks(n, m):
    a, b = native_stack(n), native_stack(m)
    for call in (lambda: a.angle_to(b), lambda: a.minus(b, frame="B"), lambda: a * b.inverse(),
                 lambda: qf.slerp(native_stack(None), native_stack(None), np.linspace(0, 1, 0 if n is None else n))):
        check_native(call)
    out, error = outcome(lambda: a * b.inverse())
    pairs = n == m or (n in (None, 1) and m != 0) or (m in (None, 1) and n != 0)
    assert (error is None) == pairs, (n, m, error)
    if error is None:
        assert out.single == (n is None and m is None)


@PROPERTY
@given(a=hostile(3), b=hostile(3), w=hostile(1, extra_ndim=False))
def test_native_align_and_mean(a, b, w):
    check_native(lambda: qf.align(a, b, A="A", B="B"))
    check_native(lambda: qf.mean(native_stack(3), np.asarray(w).reshape(-1)[:3]
                                 if np.asarray(w).dtype != object else w))


@PROPERTY
@given(n=STACKS, seq=st.sampled_from(qf.EULER_SEQUENCES))
def test_native_representations_of_any_stack(n, seq):
    r = native_stack(n)
    expected = () if n is None else (n,)
    assert r.as_matrix().shape == expected + (3, 3)
    assert r.as_euler(seq, frame="intrinsic").angles.shape == expected + (3,)
    assert r.as_rotvec().shape == r.as_mrp().shape == r.log(frame="A").shape == expected + (3,)
    assert r.as_axis_angle()[0].shape == expected + (3,) and np.shape(r.magnitude()) == expected
    for convention in qf.CONVENTIONS:
        assert r.as_quaternion(convention=convention).shape == expected + (4,)
    check_native(r.as_gibbs)

"""quatframe (both APIs) against scipy 1.10 run side by side on the same inputs: random rotations,
gimbal locks, half turns, tiny angles, antiparallel alignment, weights. scipy is the independent
reference here; quatframe.scipy must give scipy's numbers, the native API the same rotations in
the seed's conventions."""

import warnings

import numpy as np
import pytest
from scipy.spatial.transform import Rotation as SR
from scipy.spatial.transform import RotationSpline as SSpline
from scipy.spatial.transform import Slerp as SSlerp

import quatframe as qf
from quatframe.scipy import Rotation as QR
from quatframe.scipy import RotationSpline as QSpline
from quatframe.scipy import Slerp as QSlerp

rng = np.random.default_rng(20261216)
SEQUENCES = [s for s in qf.EULER_SEQUENCES] + [s.upper() for s in qf.EULER_SEQUENCES]


def random_quats(n):
    return rng.normal(size=(n, 4))


def edge_quats():
    """Half turns, tiny angles, the identity, near gimbal locks of zyx and zxz."""
    out = [[0, 0, 0, 1], [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [1, 1, 0, 0], [1e-9, 0, 0, 1],
           [1e-17, 2e-17, -1e-17, 1], [1, 1, 1, 1e-12]]
    for seq in ("ZYX", "zxz", "XYZ", "yxy"):
        for middle in (90, -90, 0, 180, 90 - 1e-9, 1e-9):
            out.append(SR.from_euler(seq, [30, middle, 40], degrees=True).as_quat())
    return np.array(out, dtype=float)


QUATS = np.concatenate([random_quats(500), edge_quats()])


def same_rotation(q1, q2, atol):
    """Quaternions equal up to sign, row by row."""
    d = np.minimum(np.abs(q1 - q2).max(axis=-1), np.abs(q1 + q2).max(axis=-1))
    assert d.max() <= atol, d.max()


def test_representations_match_scipy():
    a, b = QR.from_quat(QUATS), SR.from_quat(QUATS)
    np.testing.assert_allclose(a.as_quat(), b.as_quat(), rtol=0, atol=1e-16)
    np.testing.assert_allclose(a.as_matrix(), b.as_matrix(), rtol=0, atol=1e-15)
    np.testing.assert_allclose(a.as_rotvec(), b.as_rotvec(), rtol=0, atol=2e-15)
    np.testing.assert_allclose(a.as_mrp(), b.as_mrp(), rtol=0, atol=1e-15)
    np.testing.assert_allclose(a.magnitude(), b.magnitude(), rtol=0, atol=1e-15)
    m = b.as_matrix()
    same_rotation(QR.from_matrix(m).as_quat(), SR.from_matrix(m).as_quat(), 1e-15)
    v = b.as_rotvec()
    same_rotation(QR.from_rotvec(v).as_quat(), SR.from_rotvec(v).as_quat(), 1e-15)
    p = b.as_mrp()
    np.testing.assert_allclose(QR.from_mrp(p).as_quat(), SR.from_mrp(p).as_quat(), rtol=0, atol=1e-15)


@pytest.mark.parametrize("seq", SEQUENCES)
def test_euler_matches_scipy_away_from_locks_and_rebuilds_at_them(seq):
    a, b = QR.from_quat(QUATS), SR.from_quat(QUATS)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        ours, theirs = a.as_euler(seq), b.as_euler(seq)
    middle = theirs[:, 1]
    lock = (np.abs(np.abs(middle) - np.pi / 2) < 1e-6) if seq[0].lower() != seq[2].lower() else \
        (np.minimum(np.abs(middle), np.abs(np.abs(middle) - np.pi)) < 1e-6)
    diff = np.abs(np.angle(np.exp(1j * (ours - theirs))))  # angles modulo 2π
    assert diff[~lock].max() <= 1e-12
    # At a lock only the rotation is defined: ours must rebuild it (more exactly than scipy's).
    rebuilt = QR.from_euler(seq, ours)
    same_rotation(rebuilt.as_quat(), a.as_quat(), 4e-15)
    np.testing.assert_allclose(QR.from_euler(seq, theirs).as_quat(), SR.from_euler(seq, theirs).as_quat(),
                               rtol=0, atol=4e-16)


def test_gimbal_lock_warns_like_scipy():
    r = QR.from_euler("ZYX", [10, 90, 20], degrees=True)
    with pytest.warns(UserWarning, match="Gimbal lock"):
        angles = r.as_euler("ZYX", degrees=True)
    # The zyx lock: only r − α is defined (−10° here); scipy gives (−10, 90, 0).
    np.testing.assert_allclose(angles[0] - angles[2], -10, atol=1e-9)


def test_composition_apply_and_inverse_match_scipy():
    p, q = random_quats(300), random_quats(300)
    v = rng.normal(size=(300, 3))
    a, b = QR.from_quat(p) * QR.from_quat(q), SR.from_quat(p) * SR.from_quat(q)
    np.testing.assert_allclose(a.as_quat(), b.as_quat(), rtol=0, atol=4e-16)
    for inverse in (False, True):
        np.testing.assert_allclose(QR.from_quat(p).apply(v, inverse=inverse), SR.from_quat(p).apply(v, inverse=inverse),
                                   rtol=0, atol=4e-15)
        np.testing.assert_allclose(QR.from_quat(p[0]).apply(v, inverse=inverse),
                                   SR.from_quat(p[0]).apply(v, inverse=inverse), rtol=0, atol=4e-15)
        np.testing.assert_allclose(QR.from_quat(p).apply(v[0], inverse=inverse),
                                   SR.from_quat(p).apply(v[0], inverse=inverse), rtol=0, atol=4e-15)
    # Within an ulp (the norms are summed in another order), and with scipy's sign: −w.
    np.testing.assert_allclose(QR.from_quat(p).inv().as_quat(), SR.from_quat(p).inv().as_quat(), rtol=0, atol=2.3e-16)


def test_half_turn_matrices_give_scipys_rotation():
    for axis in np.eye(3).tolist() + [[1, 1, 0], [1, -1, 1], [1e-9, 1, 0]]:
        m = SR.from_rotvec(np.pi * np.array(axis) / np.linalg.norm(axis)).as_matrix()
        same_rotation(QR.from_matrix(m).as_quat(), SR.from_matrix(m).as_quat(), 1e-15)


def test_mean_with_weights_matches_scipy():
    q = random_quats(50) * [0.1, 0.1, 0.1, 1]  # a cluster near the identity
    w = rng.uniform(0, 2, size=50)
    same_rotation(QR.from_quat(q).mean(w).as_quat(), SR.from_quat(q).mean(w).as_quat(), 1e-14)
    same_rotation(QR.from_quat(q).mean().as_quat(), SR.from_quat(q).mean().as_quat(), 1e-14)


def test_align_vectors_matches_scipy_with_weights_and_sensitivity():
    a = rng.normal(size=(20, 3))
    truth = SR.from_quat(random_quats(1)[0])
    b = truth.inv().apply(a) + 1e-3 * rng.normal(size=(20, 3))
    w = rng.uniform(0.5, 2, size=20)
    ours = QR.align_vectors(a, b, w, return_sensitivity=True)
    theirs = SR.align_vectors(a, b, w, return_sensitivity=True)
    same_rotation(ours[0].as_quat(), theirs[0].as_quat(), 1e-13)
    # scipy takes the rssd from √(Σw(|a|² + |b|²) − 2Σσ), which cancels; quatframe sums the
    # residuals: equal to scipy's within its cancellation, and to the residuals to rounding.
    assert abs(ours[1] - theirs[1]) <= 1e-16 * np.sum(w * (a**2 + b**2).sum(axis=1)) / theirs[1] * 4
    residual = np.sqrt(np.sum(w * ((a - ours[0].apply(b))**2).sum(axis=1)))
    assert abs(ours[1] - residual) <= 1e-15  # (numpy's residual has its own rounding, ~1e-16)
    np.testing.assert_allclose(ours[2], theirs[2], rtol=1e-10, atol=1e-14)


def test_align_vectors_with_an_infinite_weight_holds_that_pair():
    # scipy 1.11's primary vector (scipy 1.10 has no such case to run beside): the pair of infinite
    # weight is aligned exactly, and no turn about it fits the others better.
    a = rng.normal(size=(6, 3))
    truth = SR.from_quat(random_quats(1)[0])
    b = truth.inv().apply(a) + 1e-2 * rng.normal(size=(6, 3))
    w = np.ones(6)
    w[1] = np.inf
    rot, rssd = QR.align_vectors(a, b, w)
    np.testing.assert_allclose(rot.apply(b[1]) / np.linalg.norm(b[1]), a[1] / np.linalg.norm(a[1]), atol=1e-15)
    loss = lambda r: np.sum(np.delete(w, 1)[:, None] * (np.delete(a, 1, 0) - r.apply(np.delete(b, 1, 0)))**2)
    assert abs(np.sqrt(loss(rot)) - rssd) < 1e-14
    axis = a[1] / np.linalg.norm(a[1])
    for t in np.linspace(-np.pi, np.pi, 721):
        assert loss(rot) <= loss(SR.from_rotvec(t * axis) * SR.from_quat(rot.as_quat())) + 1e-12
    with pytest.raises(ValueError, match="infinite weight"):
        QR.align_vectors(a, b, w, return_sensitivity=True)


def test_antiparallel_alignment_gives_an_exact_half_turn():
    # One antiparallel pair: every half turn about an axis normal to it fits exactly. scipy 1.10
    # warns and returns one of them; quatframe returns the minimal one, also with the warning.
    with pytest.warns(UserWarning, match="Optimal rotation is not"):
        r, rssd = QR.align_vectors([[1, 0, 0]], [[-1, 0, 0]])
    np.testing.assert_allclose(r.apply([-1, 0, 0]), [1, 0, 0], atol=1e-15)
    assert rssd <= 1e-15
    assert abs(r.magnitude() - np.pi) <= 1e-15


def test_slerp_and_spline_match_scipy():
    times = np.array([0, 0.7, 1.5, 3, 4.2])
    keys = random_quats(5) * [0.3, 0.3, 0.3, 1]
    t = np.linspace(0, 4.2, 57)
    beyond = np.linspace(-0.6, 4.9, 23)  # the spline extrapolates its end cubics, as scipy's does
    same_rotation(QSpline(times, QR.from_quat(keys))(beyond).as_quat(), SSpline(times, SR.from_quat(keys))(beyond).as_quat(),
                  1e-10)
    same_rotation(QSlerp(times, QR.from_quat(keys))(t).as_quat(), SSlerp(times, SR.from_quat(keys))(t).as_quat(), 1e-15)
    ours, theirs = QSpline(times, QR.from_quat(keys)), SSpline(times, SR.from_quat(keys))
    same_rotation(ours(t).as_quat(), theirs(t).as_quat(), 1e-10)  # scipy iterates to 1e-9
    np.testing.assert_allclose(ours(t, 1), theirs(t, 1), rtol=0, atol=1e-8)
    np.testing.assert_allclose(ours(t, 2), theirs(t, 2), rtol=0, atol=1e-7)


def test_native_api_gives_scipys_rotations_in_the_seeds_convention():
    # scipy's active q (x, y, z, w) is the conjugate of ^A_B q: convention "scipy" says so.
    q = QUATS / np.linalg.norm(QUATS, axis=1, keepdims=True)
    r = qf.FrameRotation.from_quaternion(q, convention="scipy", to="B", from_="A")
    s = SR.from_quat(q)
    # ^A_B M = (scipy's matrix)ᵀ: it carries A coordinates to B.
    np.testing.assert_allclose(r.as_matrix(), np.transpose(s.as_matrix(), (0, 2, 1)), rtol=0, atol=1e-15)
    v = rng.normal(size=(len(q), 3))
    np.testing.assert_allclose(r.apply(v), s.apply(v, inverse=True), rtol=0, atol=4e-15)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        e = s.as_euler("ZYX")
    ours = r.as_euler("zyx", frame="intrinsic")
    ok = ~ours.gimbal_lock
    np.testing.assert_allclose(ours.angles[ok], e[ok], rtol=0, atol=1e-12)
    # The turn of A onto B: scipy's rotation vector of the same quaternion (a half turn about n
    # is also one about −n: there quatframe's canonical sign may pick the other).
    ours_v, theirs_v = r.as_rotvec(), s.as_rotvec()
    half = s.magnitude() > np.pi - 1e-12
    np.testing.assert_allclose(ours_v[~half], theirs_v[~half], rtol=0, atol=2e-15)
    same_rotation(np.abs(ours_v[half]), np.abs(theirs_v[half]), 2e-15)

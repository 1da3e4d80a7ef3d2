"""A drop-in for ``scipy.spatial.transform``: ``Rotation``, ``Slerp`` and ``RotationSpline`` with
scipy 1.10's behaviour, computed by quatframe's C++ core.

Change ``from scipy.spatial.transform import Rotation`` to
``from quatframe.scipy import Rotation`` and nothing else. scipy's conventions hold throughout:
quaternions are ACTIVE (the rotation that turns a vector, ``R(q) @ v``) and SCALAR LAST
``(x, y, z, w)``; matrices ``R`` satisfy ``apply(v) == R @ v``; Euler sequences in upper case are
intrinsic, in lower case extrinsic. Where quatframe differs on purpose (docs/python.md):

* NaN or infinite input raises ``ValueError`` naming the argument and row (scipy passes NaN on,
  or calls it a zero norm).
* ``as_euler`` at a gimbal lock warns as scipy does, but returns angles that still rebuild the
  rotation exactly; the third angle is set to zero only at the lock to rounding (scipy zeroes it
  whenever the middle angle is within 1e-7 rad of the lock, moving the rotation by up to that).
* ``mean`` raises ``ValueError`` when the mean is not unique (scipy returns one of them), and
  returns the quaternion with w >= 0.
* ``align_vectors`` for vectors that all lie on one line returns the minimal rotation between
  them (scipy returns an arbitrary one), with scipy's warning.
"""

from __future__ import annotations

import numbers
from typing import Any, Iterable, Optional, Tuple, Union

import numpy as np

from . import _core

__all__ = ["Rotation", "Slerp", "RotationSpline"]

Rotation = _core.scipy.Rotation
Rotation.__module__ = "quatframe.scipy"
Rotation.__qualname__ = "Rotation"


def _check_random_state(seed: Any) -> Union[np.random.RandomState, np.random.Generator]:
    """numpy's random source for ``seed`` as scipy's functions read it."""
    if seed is None or seed is np.random:
        return np.random.mtrand._rand
    if isinstance(seed, (numbers.Integral, np.integer)):
        return np.random.RandomState(seed)
    if isinstance(seed, (np.random.RandomState, np.random.Generator)):
        return seed
    raise ValueError(f"{seed!r} cannot be used to seed a numpy.random.RandomState instance")


def _random(cls: Any, num: Optional[int] = None, random_state: Any = None) -> Rotation:
    # scipy's sampling: normalised Gaussian 4-vectors (uniform on SO(3)), from the same stream.
    source = _check_random_state(random_state)
    sample = source.normal(size=4) if num is None else source.normal(size=(num, 4))
    return Rotation.from_quat(sample)


def _identity(cls: Any, num: Optional[int] = None) -> Rotation:
    if num is None:
        return Rotation._from_xyzw(np.array([0.0, 0.0, 0.0, 1.0]), True)
    q = np.zeros((num, 4))
    q[:, 3] = 1.0
    return Rotation._from_xyzw(q, False)


def _concatenate(cls: Any, rotations: Iterable[Rotation]) -> Rotation:
    # Any iterable, read once: a generator is consumed here, not by the check below.
    rotations = list(rotations)
    if not all(isinstance(r, Rotation) for r in rotations):
        raise TypeError("input must contain Rotation objects only")
    quats = [np.atleast_2d(r.as_quat()) for r in rotations]
    return Rotation._from_xyzw(np.concatenate(quats) if quats else np.zeros((0, 4)), False)


def _getitem(self: Rotation, indexer: Any) -> Rotation:
    if self.single:
        raise TypeError("Single rotation is not subscriptable.")
    q = self._view()[indexer]
    return Rotation._from_xyzw(np.ascontiguousarray(q), q.ndim == 1)


def _setitem(self: Rotation, indexer: Any, value: Rotation) -> None:
    if self.single:
        raise TypeError("Single rotation is not subscriptable.")
    if not isinstance(value, Rotation):
        raise TypeError("value must be a Rotation object")
    self._view()[indexer] = value.as_quat()


def _scalar_parts(l: np.ndarray, p: np.ndarray, r: np.ndarray) -> np.ndarray:
    """|w| of l_i ⊗ p_k ⊗ r_j for active quaternions (x, y, z, w): shape (len(p), len(l), len(r))."""
    ls, lv = l[:, 3], l[:, :3]
    ps, pv = p[:, 3], p[:, :3]
    rs, rv = r[:, 3], r[:, :3]
    # Scalar part of a product of three: ls ps rs − ls pv·rv − ps lv·rv − rs lv·pv − (lv × pv)·rv.
    lv_pv = np.einsum("ia,ka->ik", lv, pv)
    lv_rv = np.einsum("ia,ja->ij", lv, rv)
    pv_rv = np.einsum("ka,ja->kj", pv, rv)
    cross = np.cross(lv[:, None, :], pv[None, :, :])  # (i, k, 3)
    triple = np.einsum("ika,ja->kij", cross, rv)
    w = (np.einsum("i,k,j->kij", ls, ps, rs) - np.einsum("i,kj->kij", ls, pv_rv)
         - np.einsum("k,ij->kij", ps, lv_rv) - np.einsum("j,ik->kij", rs, lv_pv) - triple)
    return np.abs(w)


def _reduce(self: Rotation, left: Optional[Rotation] = None, right: Optional[Rotation] = None,
            return_indices: bool = False) -> Any:
    """The rotation l·p·r with the smallest magnitude over l in ``left`` and r in ``right``."""
    if left is None and right is None:
        reduced = Rotation._from_xyzw(self.as_quat(), self.single)
        return (reduced, None, None) if return_indices else reduced
    left_group = Rotation.identity() if left is None else left
    right_group = Rotation.identity() if right is None else right
    l = np.atleast_2d(left_group.as_quat())
    r = np.atleast_2d(right_group.as_quat())
    p = np.atleast_2d(self.as_quat())
    w = _scalar_parts(l, p, r).reshape(len(p), -1)
    best = np.argmax(w, axis=1)  # the first of equal ones, in (left, right) order
    left_best = best // len(r)
    right_best = best % len(r)
    reduced = (Rotation._from_xyzw(l[left_best], False) * Rotation._from_xyzw(p, False)
               * Rotation._from_xyzw(r[right_best], False))
    if self.single:
        reduced = reduced[0]
        left_best = left_best[0]
        right_best = right_best[0]
    if return_indices:
        return reduced, (None if left is None else left_best), (None if right is None else right_best)
    return reduced


def _axis_turns(axis: np.ndarray, angles: np.ndarray) -> np.ndarray:
    """Active quaternions (x, y, z, w) turning by each angle about the unit axis."""
    q = np.zeros((len(angles), 4))
    q[:, :3] = np.sin(angles / 2)[:, None] * axis[None, :]
    q[:, 3] = np.cos(angles / 2)
    return q


def _closure(generators: np.ndarray) -> np.ndarray:
    """Every product of the generators (active quaternions), each rotation once (q ~ −q)."""
    found = [np.array([0.0, 0.0, 0.0, 1.0])]

    def known(q: np.ndarray) -> bool:
        return any(abs(abs(np.dot(q, f)) - 1.0) < 1e-9 for f in found)

    frontier = list(found)
    gens = Rotation._from_xyzw(np.ascontiguousarray(generators), False)
    while frontier:
        new = []
        for q in frontier:
            for g in np.atleast_2d((Rotation._from_xyzw(q, True) * gens).as_quat()):
                if not known(g):
                    g = g if g[3] > 0 or (g[3] == 0 and next(c for c in g[:3] if c != 0) > 0) else -g
                    found.append(g)
                    new.append(g)
        frontier = new
    return np.array(found)


def _create_group(cls: Any, group: Any, axis: Any = "Z") -> Rotation:
    """scipy's create_group: the rotations of the cyclic (Cn), dihedral (Dn), tetrahedral (T),
    octahedral (O) and icosahedral (I) groups, the polyhedra in scipy's orientation."""
    if not isinstance(group, str):
        raise ValueError("`group` argument must be a string")
    permitted = ["x", "y", "z", "X", "Y", "Z"]
    if not isinstance(axis, str) or axis not in permitted:
        raise ValueError("`axis` must be one of " + ", ".join(permitted))
    if group in ("I", "O", "T"):
        symbol, order = group, 1
    elif group[:1] in ("C", "D") and group[1:].isdigit():
        symbol, order = group[:1], int(group[1:])
    else:
        raise ValueError("`group` must be one of 'I', 'O', 'T', 'Dn', 'Cn'")
    if order < 1:
        raise ValueError("Group order must be positive")
    k = "xyz".index(axis.lower())
    main = np.eye(3)[k]
    if symbol in ("C", "D"):
        turns = _axis_turns(main, 2 * np.pi * np.arange(order) / order)
        if symbol == "D":
            # Half turns about n axes in the plane normal to the main one, the first along the
            # next coordinate axis (the prism of scipy's tests has a vertex there).
            u, v = np.eye(3)[(k + 1) % 3], np.eye(3)[(k + 2) % 3]
            phis = np.pi * np.arange(order) / order
            halves = np.zeros((order, 4))
            halves[:, :3] = np.cos(phis)[:, None] * u + np.sin(phis)[:, None] * v
            turns = np.concatenate((turns, halves))
        return Rotation._from_xyzw(turns, False)
    third = 2 * np.pi / 3
    generators = [_axis_turns(np.array([1.0, 0, 0]), np.array([np.pi]))[0],
                  _axis_turns(np.ones(3) / np.sqrt(3), np.array([third]))[0]]
    if symbol == "O":
        generators.append(_axis_turns(np.array([0, 0, 1.0]), np.array([np.pi / 2]))[0])
    if symbol == "I":
        golden = (1 + np.sqrt(5)) / 2
        vertex = np.array([0.0, 1.0, golden]) / np.sqrt(1 + golden**2)
        generators.append(_axis_turns(vertex, np.array([2 * np.pi / 5]))[0])
    return Rotation._from_xyzw(_closure(np.array(generators)), False)


Rotation.random = classmethod(_random)
Rotation.identity = classmethod(_identity)
Rotation.concatenate = classmethod(_concatenate)
Rotation.create_group = classmethod(_create_group)
Rotation.__getitem__ = _getitem
Rotation.__setitem__ = _setitem
Rotation.reduce = _reduce


class Slerp:
    """Spherical linear interpolation between consecutive key rotations (scipy 1.10's Slerp):
    constant angular velocity on each interval, along the shorter arc."""

    def __init__(self, times: Any, rotations: Rotation) -> None:
        if not isinstance(rotations, Rotation):
            raise TypeError("`rotations` must be a `Rotation` instance.")
        if rotations.single:
            raise ValueError("`rotations` must be a sequence of rotations.")
        if len(rotations) == 1:
            raise ValueError("`rotations` must contain at least 2 rotations.")
        times = np.asarray(times)
        if times.ndim != 1:
            raise ValueError("Expected times to be specified in a 1 dimensional array, got "
                             f"{times.ndim} dimensions.")
        if times.shape[0] != len(rotations):
            raise ValueError("Expected number of rotations to be equal to number of timestamps given, "
                             f"got {len(rotations)} rotations and {times.shape[0]} timestamps.")
        self.times = times
        self.timedelta = np.diff(times)
        if np.any(self.timedelta <= 0):
            raise ValueError("Times must be in strictly increasing order.")
        self.rotations = rotations[:-1]
        self.rotvecs = (self.rotations.inv() * rotations[1:]).as_rotvec()

    def __call__(self, times: Any) -> Rotation:
        compute_times = np.asarray(times)
        if compute_times.ndim > 1:
            raise ValueError("`times` must be at most 1-dimensional.")
        single_time = compute_times.ndim == 0
        compute_times = np.atleast_1d(compute_times)
        ind = np.searchsorted(self.times, compute_times) - 1
        ind[compute_times == self.times[0]] = 0
        if np.any(np.logical_or(ind < 0, ind > len(self.rotations) - 1)):
            raise ValueError(f"Interpolation times must be within the range [{self.times[0]}, "
                             f"{self.times[-1]}], both inclusive.")
        alpha = (compute_times - self.times[ind]) / self.timedelta[ind]
        result = self.rotations[ind] * Rotation.from_rotvec(self.rotvecs[ind] * alpha[:, None])
        return result[0] if single_time else result


class RotationSpline:
    """A C²-smooth rotation spline through timed keys (scipy 1.10's RotationSpline: the
    construction of N. Mayorov, computed by quatframe's QuaternionSpline). Called with
    ``order`` 0, 1 or 2 it gives the rotations, the angular rates or the angular accelerations
    (rad/s, rad/s², in the frame of scipy's: ``R(t) = R_i · exp(φ(t))``, the rates of φ's body)."""

    MAX_ITER = 10
    TOL = 1e-9

    def __init__(self, times: Any, rotations: Rotation) -> None:
        if not isinstance(rotations, Rotation):
            raise TypeError("`rotations` must be a `Rotation` instance.")
        if rotations.single or len(rotations) == 1:
            raise ValueError("`rotations` must be a sequence of at least 2 rotations.")
        times = np.asarray(times, dtype=float)
        if times.ndim != 1:
            raise ValueError("`times` must be 1-dimensional.")
        if len(times) != len(rotations):
            raise ValueError("Expected number of rotations to be equal to number of timestamps given, "
                             f"got {len(rotations)} rotations and {len(times)} timestamps.")
        if np.any(np.diff(times) <= 0):
            raise ValueError("Values in `times` must be in a strictly increasing order.")
        self.times = times
        q = rotations.as_quat()
        # scipy's active q is the conjugate of quatframe's frame quaternion, scalar first.
        keys = np.column_stack((q[:, 3], -q[:, 0], -q[:, 1], -q[:, 2]))
        self._spline = _core.Spline(times, keys)

    def __call__(self, times: Any, order: int = 0) -> Union[Rotation, np.ndarray]:
        if order not in [0, 1, 2]:
            raise ValueError("`order` must be 0, 1 or 2.")
        t = np.asarray(times, dtype=float)
        if t.ndim > 1:
            raise ValueError("`times` must be at most 1-dimensional.")
        if order == 0:
            q = self._spline.rotation(t, True)
            return Rotation.from_quat(np.stack((-q[..., 1], -q[..., 2], -q[..., 3], q[..., 0]), axis=-1))
        # quatframe's rates are those of the frame B, in B; scipy's are of the active rotation,
        # in the rotated frame: the same vector with the opposite sign.
        if order == 1:
            return self._spline.angular_velocity(t, True)
        return self._spline.angular_acceleration(t, True)

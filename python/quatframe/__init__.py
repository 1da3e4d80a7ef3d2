"""quatframe for Python: rotations that carry their frames, in the seed's notation.

A ``FrameRotation(to="B", from_="A")`` is the seed's ^A_B q: it describes frame B relative to
frame A and CARRIES COORDINATES FROM A TO B (^B v = q ⊗ (0, ^A v) ⊗ q*, ^B v = ^A_B M · ^A v).
Its quaternions are FRAME (passive) rotations, SCALAR FIRST (w, x, y, z); B obtained by turning A
by θ about n (given in A) is (cos θ/2, −sin θ/2 · n). One object holds one rotation or a stack
of N over a numpy array. Composition checks the frames at run time: ``C_from_B * B_from_A`` is
``FrameRotation(to="C", from_="A")``; ``B_from_A * C_from_B`` raises ``FrameMismatchError``
naming both frames. (``from`` is a Python keyword, hence ``from_``.)

For code written against scipy, ``quatframe.scipy`` has scipy's ``Rotation``, ``Slerp`` and
``RotationSpline`` with scipy's conventions (active, scalar last).
"""

from __future__ import annotations

from typing import Any, List, NamedTuple, Optional, Tuple, Union, cast

import numpy as np
import numpy.typing as npt

from . import _core

__all__ = [
    "FrameRotation", "FrameTransform", "FrameGraph", "FrameMismatchError", "EulerAngles",
    "RelativeRotation", "Alignment", "RotationSpline", "relative_rotation", "slerp", "mean",
    "align", "load_frames", "parse_frames", "so3", "batch_target", "DEFAULT_TOLERANCE",
    "GIMBAL_LOCK_TOLERANCE", "CONVENTIONS", "EULER_SEQUENCES",
]

Array = npt.NDArray[Any]
"""A numpy array: float64, or float32 kept as float32 through the batch kernels."""

DEFAULT_TOLERANCE = 1e-6
"""How far from unit (or orthonormal) an input may be and still be normalised: quatframe's
default_tolerance<double>(), max(1e-6, 64 ε)."""

GIMBAL_LOCK_TOLERANCE = 1e-7
"""The middle Euler angle within this many radians of its singular value is a gimbal lock
(scipy's threshold)."""

CONVENTIONS = ("frame", "eigen", "scipy", "ros", "jpl")
"""Quaternion conventions of from_quaternion/as_quaternion: 'frame' is the seed's ^A_B q, scalar
first; 'eigen' is the active quaternion, scalar first; 'scipy' and 'ros' the active quaternion,
scalar last (x, y, z, w); 'jpl' the JPL quaternion, scalar last (docs/conventions.md)."""

EULER_SEQUENCES = ("xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz")

batch_target = _core.batch_target


class FrameMismatchError(ValueError):
    """Two rotations or transforms whose frames do not chain, or a tangent in a frame the
    rotation does not have."""


class EulerAngles(NamedTuple):
    """Angles (radians unless asked in degrees) in the order applied, with the gimbal-lock flag
    (the middle angle within the lock tolerance: first and third are then not unique, but still
    rebuild the rotation)."""

    angles: Array
    gimbal_lock: Union[bool, Array]


class RelativeRotation(NamedTuple):
    """The seed's ⑥: B is A turned by ``angle`` about an axis written in G and in A."""

    angle: float
    axis_in_global: Array
    axis_in_first: Array


def _name(value: Any, what: str) -> str:
    if not isinstance(value, str) or not value:
        raise ValueError(f"{what} must be a non-empty frame name, got {value!r}")
    return value


class FrameRotation:
    """^from_to q — a rotation (or a stack of N) that carries ``from_`` coordinates to ``to``.

    ``FrameRotation(q_wxyz, to="B", from_="A")`` takes frame quaternions ^A_B q, scalar first,
    shape (4,) or (N, 4), unit within ``tolerance`` (then normalised). float64, or float32 kept
    as float32 through the batch kernels (Euler, matrices, composition, vectors)."""

    __slots__ = ("_q", "to", "from_")

    def __init__(self, q_wxyz: Any, *, to: str, from_: str, tolerance: float = DEFAULT_TOLERANCE) -> None:
        self._q = _core.checked_quaternions(q_wxyz, tolerance)
        self.to = _name(to, "to")
        self.from_ = _name(from_, "from_")

    @classmethod
    def _raw(cls, q: Array, to: str, from_: str) -> "FrameRotation":
        r = cls.__new__(cls)
        r._q, r.to, r.from_ = q, to, from_
        return r

    # -- construction -----------------------------------------------------------------------
    @classmethod
    def identity(cls, *, to: str, from_: str) -> "FrameRotation":
        return cls._raw(np.array([1.0, 0.0, 0.0, 0.0]), _name(to, "to"), _name(from_, "from_"))

    @classmethod
    def from_quaternion(cls, q: Any, *, convention: str, to: str, from_: str,
                        tolerance: float = DEFAULT_TOLERANCE) -> "FrameRotation":
        """From quaternions in a named convention (CONVENTIONS), shape (4,) or (N, 4)."""
        return cls(_core.from_convention(q, convention), to=to, from_=from_, tolerance=tolerance)

    @classmethod
    def from_axis_angle(cls, axis: Any, angle: Any, *, to: str, from_: str, degrees: bool = False,
                        tolerance: float = DEFAULT_TOLERANCE) -> "FrameRotation":
        """``to`` is ``from_`` turned by ``angle`` about the unit ``axis`` given in ``from_``."""
        angle = np.asarray(angle, dtype=float)
        if degrees:
            angle = np.deg2rad(angle)
        return cls._raw(_core.quaternions_from_axis_angle(axis, angle, tolerance), _name(to, "to"),
                        _name(from_, "from_"))

    @classmethod
    def from_rotvec(cls, rotvec: Any, *, to: str, from_: str) -> "FrameRotation":
        """``to`` is ``from_`` turned by |r| about r/|r| (r in ``from_``), shape (3,) or (N, 3)."""
        return cls._raw(_core.quaternions_from_rotvec(rotvec), _name(to, "to"), _name(from_, "from_"))

    @classmethod
    def from_mrp(cls, mrp: Any, *, to: str, from_: str) -> "FrameRotation":
        """From modified Rodrigues parameters tan(θ/4)·n of the turn of ``from_`` into ``to``."""
        return cls._raw(_core.quaternions_from_mrp(mrp), _name(to, "to"), _name(from_, "from_"))

    @classmethod
    def from_gibbs(cls, gibbs: Any, *, to: str, from_: str) -> "FrameRotation":
        """From Gibbs vectors tan(θ/2)·n of the turn of ``from_`` into ``to``."""
        return cls._raw(_core.quaternions_from_gibbs(gibbs), _name(to, "to"), _name(from_, "from_"))

    @classmethod
    def from_matrix(cls, matrix: Any, *, to: str, from_: str,
                    tolerance: float = DEFAULT_TOLERANCE) -> "FrameRotation":
        """From ^from_to M (``to`` coordinates = M · ``from_`` coordinates), shape (3, 3) or (N, 3, 3):
        orthonormal within ``tolerance`` with determinant +1, or ValueError (a reflection says so)."""
        return cls._raw(_core.quaternions_from_matrices(matrix, tolerance), _name(to, "to"), _name(from_, "from_"))

    @classmethod
    def from_euler(cls, seq: str, angles: Any, *, frame: str, to: str, from_: str,
                   degrees: bool = False) -> "FrameRotation":
        """From Euler angles in the order applied, ``frame`` 'intrinsic' or 'extrinsic' (always
        said). The seed's intrinsic "zyx (r, β, α)" gives ^to_from M = Rz(r) Ry(β) Rx(α)."""
        a = np.asarray(angles)
        if a.dtype != np.float32:
            a = np.asarray(a, dtype=float)
        if degrees:
            a = np.deg2rad(a)
        return cls._raw(_core.quaternions_from_euler(a, seq, frame), _name(to, "to"), _name(from_, "from_"))

    @classmethod
    def random(cls, num: int, *, seed: int, to: str, from_: str) -> "FrameRotation":
        """``num`` rotations uniform on SO(3) (Shoemake), reproducible from ``seed``."""
        return cls._raw(_core.random_rotations(num, seed), _name(to, "to"), _name(from_, "from_"))

    # -- representations ----------------------------------------------------------------------
    @property
    def q_wxyz(self) -> Array:
        """The frame quaternions ^from_to q, scalar first (a read-only view)."""
        v = self._q.view()
        v.flags.writeable = False
        return v

    @property
    def single(self) -> bool:
        return self._q.ndim == 1

    def __len__(self) -> int:
        if self.single:
            raise TypeError("a single FrameRotation has no len()")
        return int(self._q.shape[0])

    def __getitem__(self, index: Any) -> "FrameRotation":
        if self.single:
            raise TypeError("a single FrameRotation is not subscriptable")
        return FrameRotation._raw(np.ascontiguousarray(self._q[index]), self.to, self.from_)

    def __repr__(self) -> str:
        shape = "" if self.single else f", N={len(self)}"
        return f"FrameRotation(to={self.to!r}, from_={self.from_!r}{shape}, q_wxyz={self._q.tolist()!r})"

    def as_quaternion(self, *, convention: str) -> Array:
        """The quaternions in a named convention (CONVENTIONS)."""
        return _core.to_convention(np.asarray(self._q, dtype=float), convention)

    def as_matrix(self) -> Array:
        """^from_to M: ``to`` coordinates = M · ``from_`` coordinates."""
        return _core.matrices(self._q)

    def as_euler(self, seq: str, *, frame: str, degrees: bool = False,
                 lock_tolerance: float = GIMBAL_LOCK_TOLERANCE) -> EulerAngles:
        """Euler angles (first and third in (−π, π], middle in [−π/2, π/2] or [0, π]) and the
        gimbal-lock flag; ``frame`` 'intrinsic' or 'extrinsic'."""
        angles, lock = _core.euler(self._q, seq, frame, lock_tolerance)
        if degrees:
            angles = np.rad2deg(angles)
        return EulerAngles(angles, bool(lock) if self.single else lock)

    def as_rotvec(self) -> Array:
        return _core.rotvec(np.asarray(self._q, dtype=float))

    def as_mrp(self) -> Array:
        return _core.mrp(np.asarray(self._q, dtype=float))

    def as_gibbs(self) -> Array:
        """Gibbs vectors; ValueError at a half turn, where they are infinite."""
        return _core.gibbs(np.asarray(self._q, dtype=float))

    def as_axis_angle(self, *, degrees: bool = False) -> Tuple[Array, Array]:
        """(axis in ``from_``, angle in [0, π]) of the turn of ``from_`` into ``to``."""
        axis, angle = _core.axis_angle(np.asarray(self._q, dtype=float))
        return axis, (np.rad2deg(angle) if degrees else angle)

    def magnitude(self) -> Union[float, Array]:
        """The angle of each rotation, in [0, π]."""
        return self.as_axis_angle()[1]

    # -- operations ----------------------------------------------------------------------------
    def __mul__(self, other: Any) -> Any:
        if isinstance(other, FrameRotation):
            if self.from_ != other.to:
                raise FrameMismatchError(
                    f"frames do not chain: {self.to}_from_{self.from_} * {other.to}_from_{other.from_} "
                    f"needs '{self.from_}' == '{other.to}'")
            return FrameRotation._raw(_core.compose(self._q, other._q), self.to, other.from_)
        return NotImplemented

    def inverse(self) -> "FrameRotation":
        """^to_from q: carries ``to`` coordinates back to ``from_``."""
        q = self._q.copy()
        q[..., 1:] = -q[..., 1:]
        return FrameRotation._raw(q, self.from_, self.to)

    def apply(self, vectors_in_from: Any) -> Array:
        """The coordinates in ``to`` of vectors given in ``from_``, shape (3,) or (P, 3)."""
        v = np.asarray(vectors_in_from)
        if v.dtype != np.float32 or self._q.dtype != np.float32:
            v = np.asarray(v, dtype=float)
            q = np.asarray(self._q, dtype=float)
        else:
            q = self._q
        return _core.transform(q, v)

    def angle_to(self, other: "FrameRotation") -> Union[float, Array]:
        """The geodesic angle between two rotations of the same frames."""
        self._same_frames(other)
        return cast(Union[float, Array], _core.angular_distance(self._q, other._q))

    def _same_frames(self, other: "FrameRotation") -> None:
        if (self.to, self.from_) != (other.to, other.from_):
            raise FrameMismatchError(f"{self.to}_from_{self.from_} and {other.to}_from_{other.from_} "
                                     "are rotations of different frames")

    # -- calculus (docs/calculus.md: the tangent's frame says the perturbation form) ------------
    def plus(self, tangent: Any, *, frame: str) -> "FrameRotation":
        """``to`` turned further by the rotation vector ``tangent`` written in ``frame``: in
        ``to`` (left form, Exp(φ) ⊗ q) or in ``from_`` (right form, q ⊗ Exp(φ))."""
        return FrameRotation._raw(_core.plus(self._q, tangent, self._form(frame)), self.to, self.from_)

    def minus(self, other: "FrameRotation", *, frame: str) -> Array:
        """The rotation vector, in ``frame`` (``to`` or ``from_``), that turns ``other`` into self."""
        self._same_frames(other)
        return _core.minus(self._q, other._q, self._form(frame))

    def _form(self, frame: str) -> str:
        if frame == self.to:
            return "left"
        if frame == self.from_:
            return "right"
        raise FrameMismatchError(f"a tangent of {self.to}_from_{self.from_} is in '{self.to}' or "
                                 f"'{self.from_}', not '{frame}'")

    def log(self, *, frame: str) -> Array:
        """The rotation vector of the turn of ``from_`` into ``to``; the same numbers in both
        frames (the axis is fixed by the turn), named for the check."""
        self._form(frame)
        return _core.so3_log(np.asarray(self._q, dtype=float))


class FrameTransform:
    """^from_to T — a rigid transform that carries ``from_`` coordinates to ``to``: the rotation
    ^from_to q and ``origin``, the origin of ``from_`` written in ``to``. Points are turned and
    moved (p_to = M p_from + origin), directions only turned."""

    __slots__ = ("rotation", "origin")

    def __init__(self, rotation: FrameRotation, origin_in_to: Any) -> None:
        if not rotation.single:
            raise ValueError("a FrameTransform holds a single rotation")
        self.rotation = rotation
        origin = np.asarray(origin_in_to, dtype=float)
        if origin.shape != (3,) or not np.all(np.isfinite(origin)):
            raise ValueError(f"origin must be 3 finite numbers, got {origin_in_to!r}")
        self.origin = origin

    @property
    def to(self) -> str:
        return self.rotation.to

    @property
    def from_(self) -> str:
        return self.rotation.from_

    def __repr__(self) -> str:
        return f"FrameTransform(to={self.to!r}, from_={self.from_!r}, q_wxyz={self.rotation._q.tolist()!r}, " \
               f"origin={self.origin.tolist()!r})"

    def __mul__(self, other: Any) -> Any:
        if isinstance(other, FrameTransform):
            rotation = self.rotation * other.rotation  # checks the frames
            return FrameTransform(rotation, self.rotation.apply(other.origin) + self.origin)
        return NotImplemented

    def inverse(self) -> "FrameTransform":
        back = self.rotation.inverse()
        return FrameTransform(back, -back.apply(self.origin))

    def apply_to_points(self, points_in_from: Any) -> Array:
        moved: Array = self.rotation.apply(points_in_from) + self.origin
        return moved

    def apply_to_directions(self, directions_in_from: Any) -> Array:
        return self.rotation.apply(directions_in_from)

    def as_matrix(self) -> Array:
        """The 4 × 4 homogeneous matrix [M origin; 0 1]."""
        h = np.eye(4)
        h[:3, :3] = self.rotation.as_matrix()
        h[:3, 3] = self.origin
        return h


class FrameGraph:
    """Named frames in a forest, each a pose in its parent (static, or moving: timed samples
    interpolated by slerp and linearly). ``lookup(to, from_)`` joins any two frames of a tree."""

    def __init__(self, graph: Optional[Any] = None) -> None:
        self._graph = _core.FrameGraph() if graph is None else graph

    def add_root(self, name: str) -> None:
        self._graph.add_root(name)

    def add_frame(self, pose_in_parent: FrameTransform) -> None:
        """A static frame ``pose.from_`` under ``pose.to`` (the pose carries the frame's
        coordinates into its parent)."""
        t = pose_in_parent
        self._graph.add_frame(t.from_, t.to, np.asarray(t.rotation._q, dtype=float), t.origin)

    def add_moving_frame(self, name: str, *, parent: str, window: float) -> None:
        self._graph.add_moving_frame(name, parent, window)

    def add_sample(self, time: float, pose_in_parent: FrameTransform) -> None:
        t = pose_in_parent
        if self._graph.parent(t.from_) != t.to:
            raise FrameMismatchError(f"frame '{t.from_}' has parent '{self._graph.parent(t.from_)}', not '{t.to}'")
        self._graph.add_sample(t.from_, time, np.asarray(t.rotation._q, dtype=float), t.origin)

    def frames(self) -> List[Tuple[str, str, bool, int]]:
        """(name, parent, moving, depth) for every frame, parents first."""
        return cast(List[Tuple[str, str, bool, int]], self._graph.frames())

    def __contains__(self, name: str) -> bool:
        return bool(self._graph.contains(name))

    def lookup(self, *, to: str, from_: str, time: Optional[float] = None,
               extrapolate: bool = False) -> FrameTransform:
        """^from_to T at ``time`` (needed when the path holds a moving frame)."""
        q, origin = self._graph.lookup(to, from_, time, extrapolate)
        return FrameTransform(FrameRotation._raw(q, to, from_), origin)


def load_frames(path: str) -> FrameGraph:
    """Reads a TOML frames file (docs/frames.md); ValueError names the file, line and key."""
    return FrameGraph(_core.load_frames(str(path)))


def parse_frames(text: str) -> FrameGraph:
    return FrameGraph(_core.parse_frames(text))


def relative_rotation(G_from_A: FrameRotation, G_from_B: FrameRotation) -> RelativeRotation:
    """The seed's ⑥: how B is turned relative to A, both attitudes given in the same frame G."""
    if G_from_A.to != G_from_B.to:
        raise FrameMismatchError(f"attitudes in different frames: '{G_from_A.to}' and '{G_from_B.to}'")
    angle, in_g, in_a = _core.relative_rotation(np.asarray(G_from_A._q, dtype=float),
                                                np.asarray(G_from_B._q, dtype=float))
    return RelativeRotation(angle, in_g, in_a)


def slerp(r0: FrameRotation, r1: FrameRotation, fractions: Any) -> FrameRotation:
    """Along the shorter arc from r0 (fraction 0) to r1 (fraction 1), at constant rate."""
    r0._same_frames(r1)
    q = _core.slerp(np.asarray(r0._q, dtype=float), np.asarray(r1._q, dtype=float), np.asarray(fractions, dtype=float))
    return FrameRotation._raw(q, r0.to, r0.from_)


def mean(rotations: FrameRotation, weights: Any = None, *, geodesic: bool = False) -> FrameRotation:
    """The chordal (scipy's) or geodesic (Karcher) weighted mean of a stack."""
    q = _core.mean(np.atleast_2d(np.asarray(rotations._q, dtype=float)), weights, geodesic)
    return FrameRotation._raw(q, rotations.to, rotations.from_)


class Alignment(NamedTuple):
    """``B_from_A`` carries A coordinates to B; ``rssd`` the root of the weighted sum of squared
    residuals; ``unique`` False when all directions lie on one line; ``covariance`` of the error,
    in B (None unless unique)."""

    B_from_A: FrameRotation
    rssd: float
    unique: bool
    covariance: Optional[Array]


def align(a_in_A: Any, b_in_B: Any, weights: Any = None, *, A: str, B: str) -> Alignment:
    """Wahba's problem: the rotation carrying A coordinates to B that best maps each a to its b."""
    q, rssd, unique, cov = _core.align(np.atleast_2d(a_in_A), np.atleast_2d(b_in_B), weights)
    return Alignment(FrameRotation._raw(q, B, A), rssd, unique, cov)


class RotationSpline:
    """C² through timed key rotations (scipy's construction, docs/calculus.md); angular velocity
    and acceleration of ``to`` relative to ``from_``, in ``to`` (what a gyroscope in it reads)."""

    def __init__(self, times: Any, keys: FrameRotation) -> None:
        self.to, self.from_ = keys.to, keys.from_
        self._spline = _core.Spline(np.asarray(times, dtype=float), np.asarray(keys._q, dtype=float))

    def __call__(self, times: Any) -> FrameRotation:
        return FrameRotation._raw(self._spline.rotation(np.asarray(times, dtype=float)), self.to, self.from_)

    def angular_velocity(self, times: Any) -> Array:
        return self._spline.angular_velocity(np.asarray(times, dtype=float))

    def angular_acceleration(self, times: Any) -> Array:
        return self._spline.angular_acceleration(np.asarray(times, dtype=float))


class _SO3:
    """SO(3) calculus on raw frame quaternions (so3.hpp): Exp(φ) is the frame turned by φ."""

    exp = staticmethod(_core.so3_exp)
    log = staticmethod(_core.so3_log)
    hat = staticmethod(_core.hat)
    left_jacobian = staticmethod(_core.left_jacobian)
    right_jacobian = staticmethod(_core.right_jacobian)
    left_jacobian_inverse = staticmethod(_core.left_jacobian_inverse)
    right_jacobian_inverse = staticmethod(_core.right_jacobian_inverse)
    plus = staticmethod(_core.plus)
    minus = staticmethod(_core.minus)


so3 = _SO3()

"""Code written for scipy, switched to quatframe by one import line (checked by mypy --strict).

    PYTHONPATH=build/python python3 examples/python/scipy_switch.py
"""

import numpy as np
import numpy.typing as npt

from quatframe.scipy import Rotation, RotationSpline, Slerp  # was: from scipy.spatial.transform import …

imu = Rotation.from_quat([[0.0, 0.0, 0.3826834, 0.9238795], [0.0, 0.1, 0.0, 0.995]])  # x, y, z, w (active)
rpy: npt.NDArray[np.float64] = imu.as_euler("xyz", degrees=True)  # extrinsic roll, pitch, yaw
gravity_in_body: npt.NDArray[np.float64] = imu.apply([0.0, 0.0, -9.81], inverse=True)
mean: Rotation = imu.mean(weights=[1.0, 2.0])
fit, rssd = Rotation.align_vectors([[1.0, 0, 0], [0, 1.0, 0]], [[0, 1.0, 0], [-1.0, 0, 0]])
path = Slerp([0.0, 1.0], imu)(np.linspace(0.0, 1.0, 5))
spline = RotationSpline([0.0, 1.0, 2.0], Rotation.random(3, random_state=1))
rates: npt.NDArray[np.float64] = spline(np.array([0.5, 1.5]), 1)
print(np.round(rpy, 3), np.round(gravity_in_body, 3), np.round(fit.as_rotvec(), 6), f"{rssd:.1e}", len(path), rates.shape)

#!/usr/bin/python3
"""The numpy/scipy peer of `quatframe convert --from quat --to euler --seq zyx --intrinsic`,
text to text: reads `w x y z` lines (frame quaternions), writes intrinsic zyx angles, one line each.
Run with Debian's python (python3-scipy): /usr/bin/python3 benchmarks/scipy_convert.py IN OUT"""
import sys

import numpy as np
from scipy.spatial.transform import Rotation

q = np.loadtxt(sys.argv[1])                      # (w, x, y, z) of ^A_B q
active_xyzw = np.column_stack([-q[:, 1], -q[:, 2], -q[:, 3], q[:, 0]])  # scipy: active, scalar last
angles = Rotation.from_quat(active_xyzw).as_euler("ZYX")               # intrinsic z-y-x
np.savetxt(sys.argv[2], angles, fmt="%.17g")

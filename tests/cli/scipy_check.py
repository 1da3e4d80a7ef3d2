"""The tool against scipy (Debian's python3-scipy), an independent implementation, on the tasks
of docs/cookbook.md: a ROS IMU log to roll/pitch/yaw, a camera extrinsic pasted from tf2_echo,
and each named convention's quaternion and matrix.

    python3 scipy_check.py QUATFRAME_BINARY REPOSITORY_ROOT
"""
import csv
import io
import subprocess
import sys

import numpy as np
from scipy.spatial.transform import Rotation

tool, data = sys.argv[1], sys.argv[2]
failures = 0
checks = 0


def run(*args, stdin=None):
    r = subprocess.run([tool, *args], input=stdin, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"quatframe {' '.join(args)} exited {r.returncode}: {r.stderr}")
    return r.stdout


def close(name, got, want, tol):
    global failures, checks
    checks += 1
    got, want = np.asarray(got, float), np.asarray(want, float)
    err = np.max(np.abs(got - want))
    if not err <= tol:
        failures += 1
        print(f"FAIL {name}: max error {err:g} > {tol:g}\n  got  {got}\n  want {want}")


rng = np.random.default_rng(13)

# 1. An IMU log: stamp,qx,qy,qz,qw (ROS: active, scalar last) -> stamp,roll,pitch,yaw in degrees.
quats = Rotation.random(200, random_state=13).as_quat()
quats[:5] = Rotation.from_euler("xyz", [[0.3, 90, 0.7], [10, -90, 5], [0, 0, 0], [180, 0, 0], [1, 2, 3]],
                                degrees=True).as_quat()
lines = ["stamp,qx,qy,qz,qw"] + [f"{1000 + 0.01 * i:.2f}," + ",".join(repr(c) for c in q) for i, q in enumerate(quats)]
out = run("convert", "--from", "quat", "--convention", "ros", "--columns", "2-5", "--header", "--to", "euler",
          "--seq", "rpy", "--degrees", stdin="\n".join(lines) + "\n")
rows = list(csv.reader(io.StringIO(out)))
assert rows[0] == ["stamp", "roll", "pitch", "yaw", "gimbal_lock"], rows[0]
for i, (row, q) in enumerate(zip(rows[1:], quats)):
    assert row[0] == lines[i + 1].split(",")[0], (row[0], lines[i + 1])
    ours = np.array([float(x) for x in row[1:4]])
    r = Rotation.from_quat(q)
    # Both are extrinsic xyz of the same rotation: they rebuild it (at a lock scipy zeroes the
    # third angle, quatframe keeps the exact pair, so compare rotations there).
    back = Rotation.from_euler("xyz", ours, degrees=True)
    close(f"imu line {i + 2} rebuilds", (back * r.inv()).magnitude(), 0, 1e-12)
    if row[4] == "false":
        close(f"imu line {i + 2} angles", ours, r.as_euler("xyz", degrees=True), 1e-9)
assert rows[1][4] == "true" and rows[2][4] == "true", (rows[1], rows[2])

# 2. A camera extrinsic pasted from tf2_echo into a frames file (convention = "ros"): the point
#    that tf2 would give, p_base = R p_camera + t (scipy: R.apply).
q_cam, t_cam = np.array([-0.5, 0.5, -0.5, 0.5]), np.array([0.1, 0.0, 0.5])
for p in [np.array([0.0, 0.0, 1.0]), rng.normal(size=3), rng.normal(size=3)]:
    out = run("frames", f"{data}/examples/frames/tf_camera.toml", "--from", "camera", "--to", "base_link", "--point", "--",
              *(repr(float(x)) for x in p))
    close(f"tf camera point {p}", [float(x) for x in out.split()], Rotation.from_quat(q_cam).apply(p) + t_cam, 1e-15)
# frames --from camera --to base_link --convention ros prints what tf2_echo base_link camera prints:
# the camera relative to base_link, the numbers pasted into the file.
out = run("frames", f"{data}/examples/frames/tf_camera.toml", "--from", "camera", "--to", "base_link", "--convention", "ros", "--json")
import json

j = json.loads(out)
close("tf echo translation", j["translation"], t_cam, 1e-15)
close("tf echo quaternion", j["quat"], q_cam, 1e-15)
close("tf echo rpy", j["rpy"], Rotation.from_quat(q_cam).as_euler("xyz"), 1e-14)
close("tf echo matrix", np.array(j["matrix4"])[:3, :3], Rotation.from_quat(q_cam).as_matrix(), 1e-15)

# 3. Each convention: scipy's quaternion and matrix of random rotations, in and out.
for q in Rotation.random(50, random_state=14).as_quat():
    r = Rotation.from_quat(q)
    qs = [repr(float(x)) for x in q]
    m = [float(x) for x in run("convert", "--from", "quat", "--convention", "scipy", "--to", "matrix", "--", *qs).split()]
    close("scipy matrix", np.reshape(m, (3, 3)), r.as_matrix(), 4e-16)
    e = [float(x) for x in run("convert", "--from", "quat", "--from-convention", "scipy", "--to", "quat",
                               "--to-convention", "eigen", "--", *qs).split()]
    close("eigen quaternion (w x y z)", e, np.sign(q[3]) * np.array([q[3], q[0], q[1], q[2]]), 2e-16)
    f = [float(x) for x in run("convert", "--from", "quat", "--from-convention", "scipy", "--to", "quat", "--to-convention",
                               "frame", "--", *qs).split()]
    close("frame quaternion (conjugate, w x y z)", f, np.sign(q[3]) * np.array([q[3], -q[0], -q[1], -q[2]]), 2e-16)
    z = [float(x) for x in run("convert", "--from", "quat", "--convention", "scipy", "--to", "euler", "--seq", "ZYX",
                               "--", *qs).split()[:3]]
    close("scipy ZYX", z, r.as_euler("ZYX"), 1e-9)
    h = [float(x) for x in run("convert", "--from", "xyz-quat", "--convention", "ros", "--to", "matrix4", "--", "1",
                               "2", "3", *qs).split()]
    want = np.eye(4)
    want[:3, :3], want[:3, 3] = r.as_matrix(), [1, 2, 3]
    close("ros matrix4", np.reshape(h, (4, 4)), want, 4e-16)

print(f"{checks - failures} passed, {failures} failed")
sys.exit(1 if failures else 0)

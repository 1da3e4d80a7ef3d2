"""pytest plugin: runs scipy's own tests of Rotation, Slerp and RotationSpline (shipped by
Debian's python3-scipy) against quatframe.scipy, exactly as a user switching the import would.

    pytest -p scipy_dropin /usr/lib/python3/dist-packages/scipy/spatial/transform/tests

Before the test modules are imported, scipy.spatial.transform's public names are pointed at
quatframe.scipy's, so that the tests' own `from scipy.spatial.transform import Rotation` gets
quatframe's; each collected module is then checked to hold quatframe's classes, so that a test
can never pass on scipy's by accident. The tests of scipy's private spline helpers
(`_angular_rate_to_rotvec_dot_matrix` and the like) test scipy's code, not the drop-in: they are
deselected, and listed as such."""

import sys

import pytest

import quatframe.scipy as dropin

PUBLIC = ("Rotation", "Slerp", "RotationSpline")
# Tests of scipy's private functions of _rotation_spline.py, which the drop-in does not replace.
PRIVATE_HELPER_TESTS = {
    "test_angular_rate_to_rotvec_conversions",
    "test_angular_rate_nonlinear_term",
    "test_create_block_3_diagonal_matrix",
}


def pytest_configure(config):
    import scipy.spatial.transform as transform

    for name in PUBLIC:
        setattr(transform, name, getattr(dropin, name))


def pytest_collection_modifyitems(session, config, items):
    kept, dropped = [], []
    for item in items:
        module = item.module
        for name in PUBLIC:
            if hasattr(module, name) and getattr(module, name) is not getattr(dropin, name):
                raise pytest.UsageError(f"{module.__name__}.{name} is not quatframe's: the drop-in was not applied")
        (dropped if item.originalname in PRIVATE_HELPER_TESTS else kept).append(item)
    if dropped:
        config.hook.pytest_deselected(items=dropped)
    items[:] = kept

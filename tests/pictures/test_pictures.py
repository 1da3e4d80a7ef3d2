"""The pictures as a person sees them: every kind of `quatframe draw` SVG is checked by xmllint,
rendered by headless Chromium, and its pixels are read where the frames' axis tips must land.

The expected positions are worked out here, independently of the tool: the 3-D answer from the
seed's text (B = A turned +90° about z puts B's x on A's y, ...) or from a quaternion written by
hand, projected with the view formula that docs/pictures.md states; only the panel's centre and
scale are read from the SVG (its data-* attributes). Environment: QUATFRAME_TOOL (the tool),
QUATFRAME_SOURCE_DIR (the repository), CHROMIUM (default: chromium).
"""
import math
import os
import shutil
import subprocess
import tempfile
import xml.etree.ElementTree as ET

import pytest
from PIL import Image

TOOL = os.environ.get("QUATFRAME_TOOL", "build/tools/quatframe/quatframe")
SOURCE = os.environ.get("QUATFRAME_SOURCE_DIR", ".")
CHROMIUM = os.environ.get("CHROMIUM", "chromium")
SVG_NS = "{http://www.w3.org/2000/svg}"

RED, GREEN, BLUE = (214, 39, 40), (44, 160, 44), (31, 119, 180)
BLACK, ORANGE = (0, 0, 0), (255, 127, 14)


@pytest.fixture(scope="module")
def workdir():
    d = tempfile.mkdtemp(prefix="quatframe-pictures-")
    yield d
    shutil.rmtree(d, ignore_errors=True)


def draw(workdir, name, command, *args, stdin=None):
    """Runs `quatframe draw COMMAND -o NAME.svg ARGS`, checks it with xmllint, renders it in Chromium."""
    svg = os.path.join(workdir, name + ".svg")
    subprocess.run([TOOL, "draw", command, "-o", svg, *args], check=True, input=stdin, text=True)
    subprocess.run(["xmllint", "--noout", svg], check=True)
    root = ET.parse(svg).getroot()
    width, height = int(math.ceil(float(root.get("width")))), int(math.ceil(float(root.get("height"))))
    png = os.path.join(workdir, name + ".png")
    subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                    "--force-device-scale-factor=1", f"--window-size={width},{height}",
                    f"--screenshot={png}", "file://" + os.path.abspath(svg)],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    image = Image.open(png).convert("RGB")
    assert image.size == (width, height)
    return root, image


def panel(root, panel_id):
    for g in root.iter(SVG_NS + "g"):
        if g.get("id") == panel_id:
            return g
    raise AssertionError(f"no panel {panel_id!r} in the SVG")


def project(g, p):
    """Where W's point p is drawn: centre + scale·(p·right, −p·up), right and up from the view."""
    az, el = math.radians(float(g.get("data-azimuth"))), math.radians(float(g.get("data-elevation")))
    right = (-math.sin(az), math.cos(az), 0.0)
    up = (-math.sin(el) * math.cos(az), -math.sin(el) * math.sin(az), math.cos(el))
    dot = lambda a, b: sum(x * y for x, y in zip(a, b))
    s = float(g.get("data-scale"))
    return float(g.get("data-centre-x")) + s * dot(p, right), float(g.get("data-centre-y")) - s * dot(p, up)


def assert_colour_near(image, xy, colour, what, radius=2, tolerance=70):
    x0, y0 = int(round(xy[0])), int(round(xy[1]))
    best = None
    for dx in range(-radius, radius + 1):
        for dy in range(-radius, radius + 1):
            px = image.getpixel((x0 + dx, y0 + dy))
            d = math.dist(px, colour)
            best = d if best is None else min(best, d)
    assert best <= tolerance, f"{what}: no pixel near ({x0}, {y0}) is {colour} (closest colour distance {best:.0f})"


def along(v, t):
    return tuple(t * c for c in v)


def test_example_puts_each_axis_where_the_seed_says(workdir):
    root, image = draw(workdir, "example", "example")
    tip = 0.93  # inside the arrow head, short of its point
    # ① B = A turned +90° about A's z: B's x is A's y, B's y is A's −x, B's z is A's z.
    g = panel(root, "step1-B")
    assert_colour_near(image, project(g, along((0, 1, 0), tip)), RED, "B's x on A's y")
    assert_colour_near(image, project(g, along((-1, 0, 0), tip)), GREEN, "B's y on A's −x")
    assert_colour_near(image, project(g, along((0, 0, 1), tip)), BLUE, "B's z on A's z")
    # ① C = A turned +90° about A's y: C's x is A's −z, C's z is A's x.
    g = panel(root, "step1-C")
    assert_colour_near(image, project(g, along((0, 0, -1), tip)), RED, "C's x on A's −z")
    assert_colour_near(image, project(g, along((1, 0, 0), tip)), BLUE, "C's z on A's x")
    assert_colour_near(image, project(g, along((0, 1, 0), tip)), GREEN, "C's y on A's y")
    # ② A's x axis (black) among B's axes: B's −y, where no axis of B is drawn.
    g = panel(root, "step2")
    assert_colour_near(image, project(g, along((1, 0, 0), 0.8 * tip)), BLACK, "A's x carried into B")
    # ⑥ with C: B's x is still on A's y; C's z on A's x.
    g = panel(root, "step6")
    assert_colour_near(image, project(g, along((1, 0, 0), tip)), BLUE, "C's z in ⑥")


def test_euler_draws_each_turn(workdir):
    # zyx intrinsic (90°, 0, 0): turn 1 takes x onto W's y; turns 2 and 3 change nothing.
    root, image = draw(workdir, "euler", "euler", "--seq", "zyx", "--intrinsic", "--degrees", "--", "90", "0", "0")
    assert_colour_near(image, project(panel(root, "turn1"), along((0, 1, 0), 0.93)), RED, "x after turn 1")
    assert_colour_near(image, project(panel(root, "turn1"), along((-1, 0, 0), 0.93)), GREEN, "y after turn 1")
    assert_colour_near(image, project(panel(root, "turn3"), along((0, 1, 0), 0.93)), RED, "x after turn 3")
    assert "GIMBAL LOCK" not in ET.tostring(root, encoding="unicode")


def test_euler_at_the_lock_says_so(workdir):
    # zyx intrinsic pitch 90°: B's x is W's −z (turn 2 about y takes x to −z).
    root, image = draw(workdir, "euler_lock", "euler", "--seq", "zyx", "--intrinsic", "--degrees", "--", "0", "90", "0")
    text = ET.tostring(root, encoding="unicode")
    assert "GIMBAL LOCK" in text
    assert_colour_near(image, project(panel(root, "turn2"), along((0, 0, -1), 0.93)), RED, "x after the pitch")


def test_frames_file_triads_sit_at_their_origins(workdir):
    robot = os.path.join(SOURCE, "examples", "frames", "robot.toml")
    root, image = draw(workdir, "frames", "frames", robot, "--time", "10", "--axis-length", "0.4")
    g = panel(root, "frames")
    # At t = 10 s the base has turned 90° about the world's z and sits at (2, 0, 0): its x on
    # the world's y. The world's own axes at the origin.
    base = (2.0, 0.0, 0.0)
    assert_colour_near(image, project(g, tuple(b + 0.4 * 0.9 * d for b, d in zip(base, (0, 1, 0)))), RED, "base x")
    assert_colour_near(image, project(g, along((0, 0, 1), 0.4 * 0.9)), BLUE, "world z")
    assert_colour_near(image, project(g, base), BLACK, "base's origin dot", radius=1)
    text = ET.tostring(root, encoding="unicode")
    assert "t = 10 s" in text and "looking along" in text


def test_tree_boxes_are_drawn(workdir):
    robot = os.path.join(SOURCE, "examples", "frames", "robot.toml")
    root, image = draw(workdir, "tree", "tree", robot)
    text = ET.tostring(root, encoding="unicode")
    for name in ("world", "base", "camera", "imu"):
        g = next(g for g in root.iter(SVG_NS + "g") if g.get("id") == "frame-" + name)
        points = [tuple(map(float, p.split(","))) for p in g.find(SVG_NS + "polyline").get("points").split()]
        (x0, y0), (x1, _), (_, y1) = points[0], points[1], points[2]
        assert_colour_near(image, (x0, (y0 + y1) / 2), BLACK, f"left side of {name}'s box", radius=1, tolerance=110)
    # The camera is pitched 30° about the base's y (robot.toml), the base moves 0 … 10 s.
    assert "zyx intrinsic: (0°, 30°, 0°)" in text
    assert "moving: 2 samples, t 0 … 10 s" in text


def test_slerp_path_follows_the_equator(workdir):
    # From the identity to B = A turned 90° about z (frame quaternion ^A_B q = (√2/2, 0, 0, −√2/2)):
    # B's x sweeps from A's x to A's y; half way it points along (√2/2, √2/2, 0).
    h = math.sqrt(0.5)
    root, image = draw(workdir, "slerp", "slerp", "--", "1", "0", "0", "0", f"{h}", "0", "0", f"{-h}")
    g = panel(root, "sphere")
    assert_colour_near(image, project(g, (h, h, 0)), ORANGE, "half way")
    assert_colour_near(image, project(g, (0, 1, 0)), BLACK, "the second key")


def test_spline_marks_its_keys(workdir):
    h = math.sqrt(0.5)
    keys = "0 1 0 0 0\n1 %r 0 0 %r\n2 %r 0 %r 0\n" % (h, -h, h, h)
    # Key 2: B = A turned 90° about z (B's x on A's y); key 3: B = A turned −90° about y
    # (^A_B q = (√2/2, 0, √2/2, 0)): B's x on A's +z.
    root, image = draw(workdir, "spline", "spline", stdin=keys)
    g = panel(root, "sphere")
    assert_colour_near(image, project(g, (0, 1, 0)), BLACK, "key 2")
    assert_colour_near(image, project(g, (0, 0, 1)), BLACK, "key 3")


def test_bad_view_is_a_usage_error(workdir):
    r = subprocess.run([TOOL, "draw", "example", "--view", "10,95"], capture_output=True, text=True)
    assert r.returncode == 2 and "elevation must be within [-90, 90]" in r.stderr


def test_png_through_cairo_has_the_same_geometry(workdir):
    """-o FILE.png: cairo's raster of the same picture, read directly (no browser)."""
    root, _ = draw(workdir, "example_for_png", "example")
    png = os.path.join(workdir, "example.png")
    subprocess.run([TOOL, "draw", "example", "-o", png], check=True)
    image = Image.open(png).convert("RGB")
    assert image.size == (int(math.ceil(float(root.get("width")))), int(math.ceil(float(root.get("height")))))
    g = panel(root, "step1-B")
    assert_colour_near(image, project(g, along((0, 1, 0), 0.93)), RED, "PNG: B's x on A's y")
    assert_colour_near(image, project(g, along((-1, 0, 0), 0.93)), GREEN, "PNG: B's y on A's −x")
    g = panel(root, "step1-C")
    assert_colour_near(image, project(g, along((0, 0, -1), 0.93)), RED, "PNG: C's x on A's −z")

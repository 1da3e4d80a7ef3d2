"""The converter page in headless Chromium, as a person uses it: a driver script types values into
the form (setting the field and firing the same input/change events a keyboard does), reads every
output field back from the DOM, and the test compares each with `quatframe convert` run on the same
input. Also: bad input explained next to the field, the gimbal lock flagged, the picture drawn with
B's axes where the rotation puts them, and the URL fragment reproducing a conversion.

Environment: QUATFRAME_TOOL, QUATFRAME_WEB_DIR (the built page, build/web), CHROMIUM.
"""
import json
import math
import os
import shutil
import subprocess
import tempfile
import xml.etree.ElementTree as ET

import pytest

TOOL = os.environ.get("QUATFRAME_TOOL", "build/tools/quatframe/quatframe")
WEB = os.environ.get("QUATFRAME_WEB_DIR", "build/web")
CHROMIUM = os.environ.get("CHROMIUM", "chromium")

# Each page output and the tool's --to/--convention that must give the same numbers.
TOOL_FORMS = {
    "quat-frame": ["--to", "quat", "--to-convention", "frame"],
    "quat-active": ["--to", "quat", "--to-convention", "scipy"],
    "quat-eigen": ["--to", "quat", "--to-convention", "eigen"],
    "quat-jpl": ["--to", "quat", "--to-convention", "jpl"],
    "matrix-frame": ["--to", "matrix", "--to-convention", "frame"],
    "matrix-active": ["--to", "matrix", "--to-convention", "scipy"],
    "axis-angle": ["--to", "axis-angle"],
    "rotvec": ["--to", "rotvec"],
    "euler": ["--to", "euler"],
    "mrp": ["--to", "mrp"],
    "gibbs": ["--to", "gibbs"],
}

DRIVER = r"""
window.quatframeReady.then(() => {
  const cases = %s;
  const results = [];
  for (const c of cases) {
    for (const [id, value] of Object.entries(c)) {
      const el = document.getElementById(id);
      if (el.type === "checkbox") el.checked = value; else el.value = value;
      el.dispatchEvent(new Event(el.type === "text" ? "input" : "change", {bubbles: true}));
    }
    const outputs = {};
    for (const tr of document.querySelectorAll("#outputs tbody tr")) {
      outputs[tr.id.slice(4)] = {values: tr.querySelector(".values").textContent,
                                  convention: tr.querySelector(".convention").textContent};
    }
    results.push({outputs, error: document.getElementById("error-values").textContent,
                  lock: !document.getElementById("lock").hidden, hash: location.hash,
                  svg: document.querySelector("#picture svg") ? document.querySelector("#picture svg").outerHTML : ""});
  }
  const pre = document.createElement("pre");
  pre.id = "test-result";
  pre.textContent = JSON.stringify(results);
  document.body.append(pre);
});
"""


def copy_page(d, extra_body):
    """The built page copied into d as test.html, with `extra_body` before </body>."""
    for f in ("index.html", "app.js", "style.css", "quatframe.js"):
        shutil.copy(os.path.join(WEB, f), d)
    page = open(os.path.join(d, "index.html")).read()
    with open(os.path.join(d, "test.html"), "w") as f:
        f.write(page.replace("</body>", extra_body + "\n</body>"))


def run_page(cases, fragment=""):
    """Loads a copy of the page with the driver appended; returns the driver's results."""
    d = tempfile.mkdtemp(prefix="quatframe-web-")
    try:
        with open(os.path.join(d, "driver.js"), "w") as f:
            f.write(DRIVER % json.dumps(cases))
        copy_page(d, '<script src="driver.js"></script>')
        dom = subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu",
                              "--dump-dom", "file://" + os.path.join(d, "test.html") + fragment],
                             check=True, capture_output=True, text=True, timeout=120).stdout
    finally:
        shutil.rmtree(d, ignore_errors=True)
    start = dom.find('<pre id="test-result">')
    assert start >= 0, "the driver wrote no result: the page did not load its core\n" + dom[-2000:]
    text = dom[start + len('<pre id="test-result">'):dom.index("</pre>", start)]
    return json.loads(text.replace("&lt;", "<").replace("&gt;", ">").replace("&quot;", '"').replace("&amp;", "&"))


def tool_numbers(args):
    r = subprocess.run([TOOL, "convert", *args], check=True, capture_output=True, text=True)
    return [float(w) for w in r.stdout.split("#")[0].split()]


def page_numbers(text):
    return [float(w) for w in text.split() if w not in ("true", "false")]


def assert_same_as_tool(outputs, from_args, values, euler_args):
    assert set(outputs) == set(TOOL_FORMS), f"outputs {sorted(outputs)}"
    for out_id, to_args in TOOL_FORMS.items():
        extra = euler_args if out_id == "euler" else []
        expected = tool_numbers([*from_args, *to_args, *extra, "--", *values.split()])
        got = page_numbers(outputs[out_id]["values"])
        assert len(got) == len(expected), f"{out_id}: page {got}, tool {expected}"
        for g, e in zip(got, expected):
            assert abs(g - e) <= 1e-12 * max(1.0, abs(e)), f"{out_id}: page {got}, tool {expected}"


def test_typed_values_give_the_tools_answer_in_every_field():
    cases = [
        {"from": "quat", "convention": "frame", "values": "0.9238795325112867 0 0 -0.3826834323650898"},
        {"from": "quat", "convention": "scipy", "values": "0.1 0.2 0.3 0.9273618495495703"},
        {"from": "euler", "convention": "frame", "seq": "zyx", "frame": "intrinsic", "degrees": True,
         "values": "30 -20 45"},
        {"from": "matrix", "convention": "frame", "degrees": False, "values": "0 1 0 -1 0 0 0 0 1"},
    ]
    results = run_page(cases)
    # The tool's arguments for each case: the input side, and the Euler output's sequence.
    tool_from = [
        ["--from", "quat", "--from-convention", "frame"],
        ["--from", "quat", "--from-convention", "scipy"],
        ["--from", "euler", "--from-seq", "zyx", "--intrinsic", "--degrees"],
        ["--from", "matrix", "--from-convention", "frame"],
    ]
    euler_out = [["--to-seq", "zyx", "--intrinsic"], ["--to-seq", "zyx", "--intrinsic"],
                 ["--to-seq", "zyx", "--intrinsic", "--degrees"], ["--to-seq", "zyx", "--intrinsic"]]
    for case, result, from_args, euler_args in zip(cases, results, tool_from, euler_out):
        assert result["error"] == "", result["error"]
        if "--degrees" in from_args:
            # --degrees applies to both sides of the tool, as on the page.
            euler_args = [a for a in euler_args if a != "--degrees"]
        assert_same_as_tool(result["outputs"], from_args, case["values"], euler_args)
    # Every output names its convention in words.
    words = results[0]["outputs"]
    assert "carries A coordinates to B, scalar first" in words["quat-frame"]["convention"]
    assert "scalar last" in words["quat-active"]["convention"]
    assert "columns are B's axes written in A" in words["matrix-active"]["convention"]
    assert "zyx intrinsic" in words["euler"]["convention"]


def test_bad_input_is_explained_next_to_the_field():
    results = run_page([{"from": "quat", "values": "1 0 x 0"}, {"from": "quat", "values": "1 0 0"},
                        {"from": "quat", "values": "2 0 0 0"}])
    assert results[0]["error"] == "value 3 'x' is not a number" and results[0]["outputs"] == {}
    assert "quat takes 4 numbers" in results[1]["error"] and "got 3" in results[1]["error"]
    assert "norm" in results[2]["error"] and results[2]["svg"] == ""


def test_gimbal_lock_is_flagged():
    results = run_page([{"from": "euler", "seq": "zyx", "frame": "intrinsic", "degrees": True, "values": "10 90 20"},
                        {"from": "euler", "seq": "zyx", "frame": "intrinsic", "degrees": True, "values": "10 45 20"}])
    assert results[0]["lock"] is True and results[1]["lock"] is False


def test_the_picture_puts_B_where_the_numbers_say():
    # B = A turned +90° about z (^A_B q = (√2/2, 0, 0, −√2/2)): B's x axis ends on A's y.
    h = math.sqrt(0.5)
    svg = run_page([{"from": "quat", "convention": "frame", "values": f"{h} 0 0 {-h}"}])[0]["svg"]
    root = ET.fromstring(svg)
    ns = "{http://www.w3.org/2000/svg}"
    panel = next(g for g in root.iter(ns + "g") if g.get("id") == "rotation")
    az, el = math.radians(float(panel.get("data-azimuth"))), math.radians(float(panel.get("data-elevation")))
    s, cx, cy = float(panel.get("data-scale")), float(panel.get("data-centre-x")), float(panel.get("data-centre-y"))
    # A's y axis tip (0, 1, 0) projected: right = (−sin az, cos az, 0), up = (−sin el cos az, −sin el sin az, cos el).
    tip = (cx + s * math.cos(az), cy + s * math.sin(el) * math.sin(az))
    bx = next(g for g in root.iter(ns + "g") if g.get("id") == "rotation-B-x")
    head = bx.find(ns + "polygon").get("points").split()[0]
    x, y = map(float, head.split(","))
    assert abs(x - tip[0]) < 0.01 and abs(y - tip[1]) < 0.01, f"B's x head at {(x, y)}, A's y tip at {tip}"


def test_the_fragment_reproduces_a_conversion():
    first = run_page([{"from": "euler", "seq": "zyz", "frame": "extrinsic", "degrees": True, "values": "10 20 30"}])[0]
    assert "from=euler" in first["hash"] and "seq=zyz" in first["hash"]
    again = run_page([{}], fragment=first["hash"])[0]
    assert again["outputs"] == first["outputs"]


def test_the_page_shows_B_where_the_numbers_say():
    """The page itself in Chromium, loaded from a link (the fragment): B = A turned +90° about z, so
    the screenshot is red (B's x) where A's y axis ends, and green (B's y) where A's −x ends. The
    picture is pinned to the window's corner (test-only CSS), so its SVG coordinates are pixels."""
    from PIL import Image
    h = math.sqrt(0.5)
    d = tempfile.mkdtemp(prefix="quatframe-web-shot-")
    try:
        copy_page(d, "<style>#picture { position: fixed; left: 0; top: 0; z-index: 9; background: white; }</style>")
        png = os.path.join(d, "shot.png")
        fragment = f"#from=quat&convention=frame&values={h}+0+0+{-h}"
        subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                        "--force-device-scale-factor=1", "--window-size=420,400", f"--screenshot={png}",
                        "file://" + os.path.join(d, "test.html") + fragment],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=120)
        image = Image.open(png).convert("RGB")
        svg = run_page([{}], fragment=fragment)[0]["svg"]
        with open(os.path.join(d, "page.svg"), "w") as f:
            f.write(svg)
        subprocess.run(["xmllint", "--noout", os.path.join(d, "page.svg")], check=True)
    finally:
        shutil.rmtree(d, ignore_errors=True)
    panel = next(g for g in ET.fromstring(svg).iter("{http://www.w3.org/2000/svg}g") if g.get("id") == "rotation")
    az, el = math.radians(float(panel.get("data-azimuth"))), math.radians(float(panel.get("data-elevation")))
    s, cx, cy = float(panel.get("data-scale")), float(panel.get("data-centre-x")), float(panel.get("data-centre-y"))

    def pixel(p):
        right = (-math.sin(az), math.cos(az), 0.0)
        up = (-math.sin(el) * math.cos(az), -math.sin(el) * math.sin(az), math.cos(el))
        return (cx + s * sum(a * b for a, b in zip(p, right)), cy - s * sum(a * b for a, b in zip(p, up)))

    for p, colour, what in (((0, 0.93, 0), (214, 39, 40), "B's x on A's y"),
                            ((-0.93, 0, 0), (44, 160, 44), "B's y on A's -x")):
        x, y = pixel(p)
        near = min(math.dist(image.getpixel((int(round(x)) + dx, int(round(y)) + dy)), colour)
                   for dx in range(-2, 3) for dy in range(-2, 3))
        assert near <= 70, f"{what}: no pixel near ({x:.0f}, {y:.0f}) is {colour} (closest {near:.0f})"


def test_a_half_turn_shows_every_output_but_the_gibbs_vector():
    """B = A turned 180° about z has no Gibbs vector (tan 90°): that row says so with the tool's
    message, and every other row is still the tool's answer."""
    values = "0 0 0 1"
    outputs = run_page([{"from": "quat", "convention": "frame", "degrees": False, "values": values}])[0]["outputs"]
    r = subprocess.run([TOOL, "convert", "--from", "quat", "--to", "gibbs", "--", *values.split()],
                       capture_output=True, text=True)
    assert r.returncode == 1
    message = r.stderr.strip().removeprefix("quatframe: ")
    assert outputs["gibbs"]["values"] == "none: " + message
    others = {k: v for k, v in outputs.items() if k != "gibbs"}
    for out_id, got in others.items():
        extra = ["--to-seq", "zyx", "--intrinsic"] if out_id == "euler" else []
        expected = tool_numbers(["--from", "quat", "--from-convention", "frame", *TOOL_FORMS[out_id], *extra, "--",
                                 *values.split()])
        assert page_numbers(got["values"]) == pytest.approx(expected, abs=1e-12), out_id

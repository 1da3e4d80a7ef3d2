// The converter page's core, compiled to WebAssembly (scripts/web): one rotation read in any
// representation and convention, written in all of them, with the picture of A and B — the same
// code as `quatframe convert` (tools/quatframe/rotation_io.cpp) and `quatframe draw` (tools/draw).
//
// qf_convert(request) takes and returns JSON text:
//   request:  {"from": "quat", "convention": "frame", "seq": "zyx", "frame": "intrinsic",
//              "degrees": false, "normalize": false, "values": "0.7071 0 0 -0.7071"}
//   response: {"ok": true, "outputs": [{"id", "title", "convention", "columns", "values"[, "error"]}...],
//              "gimbal_lock": bool, "svg": "<svg…>"}
//          or {"ok": false, "field": "values" | "seq" | "from" | "convention", "error": "…"}
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <quatframe/quatframe.hpp>

#include "rotation_io.hpp"
#include "scenes.hpp"

namespace {

using namespace quatframe;
using namespace quatframe::tool;

/// One output of the page: a side (format and convention) and its convention in words.
struct Output {
  const char* id;
  const char* title;
  Format format;
  const char* convention;
  const char* words;
};

// Every description names the direction: ^A_B q is B relative to A and carries A coordinates to B.
const Output kOutputs[] = {
    {"quat-frame", "Quaternion (frame)", Format::quat, "frame",
     "frame rotation ^A_B q (the seed's): carries A coordinates to B, scalar first (w x y z), Hamilton product"},
    {"quat-active", "Quaternion (active, scalar last)", Format::quat, "scipy",
     "active rotation (scipy, ROS/tf2): turns A's axes onto B's, the conjugate of ^A_B q, scalar last (x y z w)"},
    {"quat-eigen", "Quaternion (active, scalar first)", Format::quat, "eigen",
     "active rotation as Eigen::Quaterniond(w, x, y, z): the conjugate of ^A_B q, scalar first"},
    {"quat-jpl", "Quaternion (JPL)", Format::quat, "jpl",
     "JPL: ^A_B with i·j = −k, scalar last (x y z w); the same numbers as the active x y z w"},
    {"matrix-frame", "Matrix (frame)", Format::matrix, "frame",
     "^A_B M: carries A coordinates to B (v_B = M · v_A); its rows are B's axes written in A"},
    {"matrix-active", "Matrix (active)", Format::matrix, "scipy",
     "(^A_B M)ᵀ = ^B_A M (scipy's as_matrix, tf2's getBasis): its columns are B's axes written in A"},
    {"axis-angle", "Axis and angle", Format::axis_angle, "frame",
     "B is A turned by the angle about the axis (written in A), right-handed; angle in [0, π]"},
    {"rotvec", "Rotation vector", Format::rotvec, "frame", "angle · axis of the turn that takes A onto B (in A)"},
    {"euler", "Euler angles", Format::euler, "frame", ""},  // words from the sequence
    {"mrp", "Modified Rodrigues parameters", Format::mrp, "frame", "tan(θ/4) · axis (in A), |p| ≤ 1"},
    {"gibbs", "Gibbs vector", Format::gibbs, "frame", "tan(θ/2) · axis (in A); infinite at a half turn"},
};

Side side_of(Format format, const std::string& convention, const std::string& seq, const std::string& frame,
             const char* option) {
  Side s;
  s.format = format;
  s.convention = parse_convention(convention, option);
  if (format == Format::euler) {
    std::optional<EulerFrame> f;
    if (frame == "intrinsic") f = EulerFrame::intrinsic;
    if (frame == "extrinsic") f = EulerFrame::extrinsic;
    resolve_sequence(s, seq, f, "sequence");
  }
  return s;
}

nlohmann::json failure(const char* field, const std::string& message) {
  return {{"ok", false}, {"field", field}, {"error", message}};
}

nlohmann::json convert(const nlohmann::json& request) {
  const std::string from = request.value("from", "quat");
  const std::string convention = request.value("convention", "frame");
  const std::string seq = request.value("seq", "zyx");
  const std::string frame = request.value("frame", "intrinsic");
  Numeric numeric;
  numeric.degrees = request.value("degrees", false);
  numeric.normalize = request.value("normalize", false);

  Side in;
  try {
    in = side_of(parse_format(from, "representation"), convention, seq, frame, "convention");
  } catch (const std::exception& e) {
    return failure(from == "euler" ? "seq" : "from", e.what());
  }
  if (has_translation(in.format)) return failure("from", "the page converts rotations: choose a rotation format");
  std::vector<Real> values;
  try {
    parse_numbers_into(request.value("values", std::string()), values);
  } catch (const std::exception& e) {
    return failure("values", e.what());
  }
  if (values.size() != value_count(in)) {
    return failure("values", fmt::format("{} takes {} numbers ({}), got {}", from, value_count(in), value_names(in),
                                         values.size()));
  }
  Pose<Real> pose;
  try {
    pose = read_pose<Real>(in, numeric, values.data(), values.size());
  } catch (const std::exception& e) {
    return failure("values", e.what());
  }

  nlohmann::json outputs = nlohmann::json::array();
  bool lock = false;
  for (const Output& o : kOutputs) {
    const Side out = side_of(o.format, o.convention, seq, frame, "convention");
    Record r;
    std::string unavailable;  // an output this rotation has none of: the Gibbs vector of a half turn
    try {
      write_pose(out, numeric, pose, false, r);
    } catch (const Error& e) {
      unavailable = e.what();
      r.clear();
    }
    std::vector<double> v(r.values.begin(), r.values.begin() + static_cast<std::ptrdiff_t>(r.count));
    std::string words = o.words;
    if (o.format == Format::euler && unavailable.empty()) {
      lock = r.flag.value_or(false);
      const bool intrinsic = *out.frame == EulerFrame::intrinsic;
      words = fmt::format("{} {}: B is A turned about {}{}, {}, then {}{}", out.sequence_name,
                          intrinsic ? "intrinsic" : "extrinsic", std::string(1, out.sequence->name()[0]),
                          intrinsic ? " of A" : " of A (fixed)", std::string(1, out.sequence->name()[1]),
                          std::string(1, out.sequence->name()[2]),
                          intrinsic ? ", each about the axis of the frame turned so far" : ", each about A's fixed axis");
    }
    std::vector<std::string> columns = column_names(out, true);
    if (o.format == Format::euler) columns.pop_back();  // the flag column: reported as "gimbal_lock" below
    nlohmann::json row = {{"id", o.id}, {"title", o.title}, {"convention", words}, {"columns", columns}, {"values", v}};
    if (!unavailable.empty()) row["error"] = unavailable;
    outputs.push_back(std::move(row));
  }

  // The picture: A (faded) and B, with the turn that takes A onto B about its axis.
  const Matrix3<Real> M_A_B = matrix_from_quaternion(pose.q_A_B);
  draw::Triad a{"A", draw::Mat3::Identity(), draw::Vec3::Zero(), true};
  draw::Triad b{"B", M_A_B.transpose().cast<double>(), draw::Vec3::Zero(), false};
  const draw::View view(request.value("azimuth", 35.0), request.value("elevation", 25.0));
  draw::Picture pic(420, 400, "A and B");
  const draw::Panel panel{view, {210, 215}, 135};
  pic.begin_group(draw::panel_attributes("rotation", panel));
  const AxisAngle<Real> aa = axis_angle_from_quaternion(pose.q_A_B);
  const draw::Vec3 axis = aa.axis.cast<double>();
  if (aa.angle > Real(1e-9)) {
    pic.begin_group({{"id", "rotation-axis"}});
    pic.line(panel.at(-1.25 * axis), panel.at(1.25 * axis), {draw::kPurple, 2.4, true});
    pic.end_group();
    draw::draw_turn(pic, panel, draw::Vec3::Zero(), axis, draw::Vec3::UnitX(), static_cast<double>(aa.angle), 0.45,
                    draw::kOrange);
  }
  draw::draw_triads(pic, panel, {a, b}, 1.0, "rotation-");
  pic.end_group();
  pic.text({210, 22}, fmt::format("B = A turned {}° about the purple axis", draw::fixed(static_cast<double>(aa.angle) * 180 / 3.14159265358979323846)),
           13, draw::kBlack, draw::Anchor::middle, true);
  pic.text({210, 390}, view.describe("A"), 10, draw::kGrey, draw::Anchor::middle);
  return {{"ok", true}, {"outputs", outputs}, {"gimbal_lock", lock}, {"svg", pic.svg()}};
}

}  // namespace

extern "C" {

/// JSON in, JSON out (see the file's comment); the returned text lives until the next call.
const char* qf_convert(const char* request_text) {
  static std::string reply;
  try {
    reply = convert(nlohmann::json::parse(request_text)).dump();
  } catch (const std::exception& e) {
    reply = failure("request", e.what()).dump();
  }
  return reply.c_str();
}

}  // extern "C"

// quatframe example: the seed's worked example, ① to ⑥, step by step.
#include "command.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <quatframe/quatframe.hpp>

#include "text.hpp"

namespace quatframe::tool {
namespace {

struct A {};
struct B {};
struct C {};

using Q = Quaternion<double>;
using V = Vector3<double>;
using M = Matrix3<double>;

const double kPi = std::acos(-1.0);

std::string q_text(const Q& q) {
  return fmt::format("({}, {}, {}, {})", exact_form(q.w()), exact_form(q.x()), exact_form(q.y()), exact_form(q.z()));
}
std::string v_text(const V& v) {
  return fmt::format("({}, {}, {})", exact_form(v.x()), exact_form(v.y()), exact_form(v.z()));
}
std::string m_text(const M& m) {
  std::string out = "[";
  for (int r = 0; r < 3; ++r) {
    out += fmt::format("[{}, {}, {}]", exact_form(m(r, 0)), exact_form(m(r, 1)), exact_form(m(r, 2)));
    if (r < 2) out += ", ";
  }
  return out + "]";
}
std::string degrees(double radians) {
  const double d = radians * 180 / kPi;
  const double rounded = std::round(d);
  return number(std::abs(d - rounded) < 1e-9 ? rounded : d) + "°";
}

/// "−y axis of B" when v is ± a basis axis to 1e-12, else "".
std::string axis_name(const V& v, const char* frame) {
  for (int i = 0; i < 3; ++i) {
    for (double sign : {1.0, -1.0}) {
      V e = V::Zero();
      e(i) = sign;
      if ((v - e).cwiseAbs().maxCoeff() <= 1e-12) {
        return fmt::format("{}{} axis of {}", sign < 0 ? "-" : "", "xyz"[i], frame);
      }
    }
  }
  return "";
}

// JSON carries the same values as the text: the exact forms as numbers.
nlohmann::json j(const Q& q) {
  return {exact_value(q.w()), exact_value(q.x()), exact_value(q.y()), exact_value(q.z())};
}
nlohmann::json j(const V& v) { return {exact_value(v.x()), exact_value(v.y()), exact_value(v.z())}; }
nlohmann::json j(const M& m) {
  return {j(V(m.row(0).transpose())), j(V(m.row(1).transpose())), j(V(m.row(2).transpose()))};
}

/// The walk through the seed's ① to ⑥, as text (exact forms such as √2/2) or as one JSON object.
std::string run_example(bool json) {
  const V x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  // ① B = A turned +90° about A's z, C = A turned +90° about A's y.
  const auto B_from_A = FrameRotation<B, A>::from_axis_angle(z, kPi / 2);
  const auto C_from_A = FrameRotation<C, A>::from_axis_angle(y, kPi / 2);
  const Q q_AB = B_from_A.quaternion();
  const Q q_AC = C_from_A.quaternion();
  // ② coordinates by the sandwich product, then composition.
  const Q x_A_in_B = q_AB * Q::pure(x) * q_AB.conjugate();
  const Q x_A_in_C = q_AC * Q::pure(x) * q_AC.conjugate();
  const FrameRotation<C, B> C_from_B = C_from_A * B_from_A.inverse();
  const Q q_BC = C_from_B.quaternion();
  const Q x_B_in_C = q_BC * Q::pure(x) * q_BC.conjugate();
  // ③ matrices, ④ coordinates by matrices and the composed matrix.
  const M M_AB = B_from_A.matrix();
  const M M_AC = C_from_A.matrix();
  const V mx_A_in_B = M_AB * x;
  const V mx_A_in_C = M_AC * x;
  const M M_BC = M_AC * M_AB.transpose();
  M printed_M_BC;
  printed_M_BC << 0, 0, -1, 1, 0, 0, 0, 1, 0;
  std::string printed_rejection;
  try {
    (void)FrameRotation<C, B>::from_matrix(printed_M_BC);
    printed_rejection = "accepted (this is a bug)";
  } catch (const Error& e) {
    printed_rejection = e.what();
  }
  // ⑤ C from B by intrinsic zyx (−90°, 90°, 0), and back from the matrix.
  const V euler_in(-kPi / 2, kPi / 2, 0);
  const auto C_from_B_euler = FrameRotation<C, B>::from_euler(euler_in, EulerSequence::zyx(), EulerFrame::intrinsic);
  const M M_BC_euler = C_from_B_euler.matrix();
  const auto euler_back = euler_from_matrix(M_BC_euler, EulerSequence::zyx(), EulerFrame::intrinsic);
  // ⑥ C is global; attitudes ^A_C q and ^B_C q.
  const Q z_A_in_C = q_AC * Q::pure(z) * q_AC.conjugate();
  const Q method2 = q_BC * q_AC.conjugate();
  const RelativeRotation<double> rel = relative_rotation(C_from_A, C_from_B);

  if (json) {
    nlohmann::json out;
    out["frames"] = {
        {"A", "the reference"}, {"B", "A turned +90 degrees about A's z"}, {"C", "A turned +90 degrees about A's y"}};
    out["convention"] = "q_A_B = ^A_B q carries coordinates from A to B; quaternions (w, x, y, z)";
    out["1_construct"] = {{"q_A_B", j(q_AB)}, {"q_A_C", j(q_AC)}};
    out["2_transform"] = {
        {"x_A_in_B", j(x_A_in_B)}, {"x_A_in_C", j(x_A_in_C)}, {"q_B_C", j(q_BC)}, {"x_B_in_C", j(x_B_in_C)}};
    out["3_matrix"] = {{"M_A_B", j(M_AB)}, {"M_A_C", j(M_AC)}};
    out["4_matrix_transform"] = {{"x_A_in_B", j(mx_A_in_B)},
                                 {"x_A_in_C", j(mx_A_in_C)},
                                 {"M_B_C", j(M_BC)},
                                 {"printed_M_B_C_rejected", printed_rejection}};
    out["5_euler"] = {{"seq", "zyx"},
                      {"intrinsic", true},
                      {"angles", j(euler_in)},
                      {"M_B_C", j(M_BC_euler)},
                      {"back", {{"angles", j(euler_back.angles)}, {"gimbal_lock", euler_back.gimbal_lock}}}};
    out["6_relative"] = {
        {"method1_z_A_in_C", j(z_A_in_C)},   {"method2_q", j(method2)}, {"axis_in_C", j(rel.axis_in_global)},
        {"axis_in_A", j(rel.axis_in_first)}, {"angle", rel.angle},      {"angle_degrees", rel.angle * 180 / kPi}};
    return out.dump(2) + "\n";
  }

  std::string s;
  auto line = [&s](const std::string& text) { s += text + "\n"; };
  line("The seed's worked example, step by step.");
  line("Frames (right-handed): A the reference; B = A turned +90° about A's z; C = A turned +90° about A's y.");
  line("^A_B q is B relative to A and carries coordinates from A to B; quaternions are (w, x, y, z).");
  line("");
  line("① Constructing a frame quaternion: B = A turned by θ about n (in A) gives ^A_B q = (cos θ/2, -sin θ/2 · n)");
  line(fmt::format("   ^A_B q = {}        (z, {})", q_text(q_AB), degrees(B_from_A.to_axis_angle().angle)));
  line(fmt::format("   ^A_C q = {}        (y, {})", q_text(q_AC), degrees(C_from_A.to_axis_angle().angle)));
  line("");
  line("② Transforming coordinates, composing: ^B v = ^A_B q ⊗ (0, ^A v) ⊗ (^A_B q)*");
  line(fmt::format("   ^A_B q ⊗ (0, 1, 0, 0) ⊗ (^A_B q)* = {}  → {} = {}", q_text(x_A_in_B), v_text(x_A_in_B.vec()),
                   axis_name(x_A_in_B.vec(), "B")));
  line(fmt::format("   ^A_C q ⊗ (0, 1, 0, 0) ⊗ (^A_C q)* = {}  → {} = {}", q_text(x_A_in_C), v_text(x_A_in_C.vec()),
                   axis_name(x_A_in_C.vec(), "C")));
  line(fmt::format("   ^B_C q = ^A_C q ⊗ (^A_B q)⁻¹ = {}", q_text(q_BC)));
  line(fmt::format("   ^B_C q ⊗ (0, 1, 0, 0) ⊗ (^B_C q)* = {}  → {} = {}", q_text(x_B_in_C), v_text(x_B_in_C.vec()),
                   axis_name(x_B_in_C.vec(), "C")));
  line("   In general ^A_C q = ^B_C q ⊗ ^A_B q and ^B_A q = (^A_B q)*.");
  line("");
  line("③ Quaternion → rotation matrix: ^B v = ^A_B M · ^A v; the columns of ^A_B M are A's axes written in B");
  line(fmt::format("   ^A_B M = {}", m_text(M_AB)));
  line(fmt::format("   ^A_C M = {}", m_text(M_AC)));
  line("");
  line("④ Transforming with matrices, composing");
  line(fmt::format("   ^B x_A = ^A_B M · (1, 0, 0) = {} = {}", v_text(mx_A_in_B), axis_name(mx_A_in_B, "B")));
  line(fmt::format("   ^C x_A = ^A_C M · (1, 0, 0) = {} = {}", v_text(mx_A_in_C), axis_name(mx_A_in_C, "C")));
  line(fmt::format("   ^B_C M = ^A_C M · (^A_B M)ᵀ = {}", m_text(M_BC)));
  line(fmt::format("   The seed prints ^B_C M with third row [0, 1, 0]: {}", m_text(printed_M_BC)));
  line(fmt::format("   quatframe rejects it: {}", printed_rejection));
  line("");
  line("⑤ Euler angles: zyx order (r, β, α), intrinsic, means ^B_A M = Rz(r) · Ry(β) · Rx(α)");
  line(fmt::format("   C = B turned by zyx ({}, {}, {}): ^B_C M = Ry(90°)ᵀ · Rz(-90°)ᵀ = {}", degrees(euler_in(0)),
                   degrees(euler_in(1)), degrees(euler_in(2)), m_text(M_BC_euler)));
  line(fmt::format("   the same as ④: {}", (M_BC_euler - M_BC).cwiseAbs().maxCoeff() <= 1e-15 ? "yes" : "NO"));
  line(fmt::format("   back from ^B_C M: zyx ({}, {}, {}){}", degrees(euler_back.angles(0)),
                   degrees(euler_back.angles(1)), degrees(euler_back.angles(2)),
                   euler_back.gimbal_lock ? ", gimbal lock: β = 90° puts the z and x turns on one axis; only their "
                                            "combination is fixed, so α is set to 0 and r carries it"
                                          : ""));
  line("");
  line("⑥ Relative rotation between two attitudes: C is global; turn A into B");
  line(
      fmt::format("   Method 1: B is A turned +90° about A's z, which in C is ^A_C q ⊗ (0, 0, 0, 1) ⊗ (^A_C q)* = {}"
                  "  → {} = {}",
                  q_text(z_A_in_C), v_text(z_A_in_C.vec()), axis_name(z_A_in_C.vec(), "C")));
  line(fmt::format("   Method 2: ^B_C q ⊗ (^A_C q)* = {} ⊗ {} = {}", q_text(q_BC), q_text(q_AC.conjugate()),
                   q_text(method2)));
  line(fmt::format("   axis in C {} = {}, axis in A {} = {}, θ = 2·asin({}) = {}", v_text(rel.axis_in_global),
                   axis_name(rel.axis_in_global, "C"), v_text(rel.axis_in_first), axis_name(rel.axis_in_first, "A"),
                   exact_form(std::sin(rel.angle / 2)), degrees(rel.angle)));
  return s;
}

}  // namespace

void register_example(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("example", "Walk through the seed's worked example, ① to ⑥");
  cmd->add_flag("--json", *json, "Print the values as one JSON object");
  cmd->callback([json] { standard_output().write(run_example(*json)); });
}

}  // namespace quatframe::tool

#include "frames.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <quatframe/frames_file.hpp>
#include <quatframe/quatframe.hpp>

#include "text.hpp"

namespace quatframe::tool {
namespace {

// Computed in long double, as convert is, and rounded to double when printed.
using V = Vector3<Real>;
using Graph = BasicFrameGraph<Real>;
using Pose = RigidTransform<Real>;

constexpr Real kPi = 3.141592653589793238462643383279502884L;

Real angle_out(const FramesOptions& o, Real radians) { return o.degrees ? radians * (180 / kPi) : radians; }

std::vector<double> clean(const V& v) {
  return {json_number(v(0)), json_number(v(1)), json_number(v(2))};
}
/// Text of a 3-vector. Components smaller than 1e-15 of its largest are rounding residue of the
/// rotation (a 90° turn leaves 2.2e-16 where the answer is 0) and print as 0; --json keeps them.
std::string text(const V& v) {
  const Real largest = v.cwiseAbs().maxCoeff();
  std::string out;
  for (int i = 0; i < 3; ++i) {
    const Real c = std::abs(v(i)) <= Real(1e-15) * largest ? Real(0) : v(i);
    out += (i > 0 ? " " : "") + number(c);
  }
  return out;
}

Pose lookup(const Graph& g, const FramesOptions& o, const std::string& to, const std::string& from) {
  if (o.time) return g.lookup(to, from, Real(*o.time), o.extrapolate ? Extrapolation::allow : Extrapolation::refuse);
  return g.lookup(to, from);
}

void print_tree(const Graph& g, const FramesOptions& o, std::FILE* out) {
  const std::vector<FrameInfo> frames = g.frames();
  if (o.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const FrameInfo& f : frames) {
      nlohmann::json j{{"name", f.name},
                       {"parent", f.parent.empty() ? nlohmann::json() : nlohmann::json(f.parent)},
                       {"moving", f.moving}};
      if (f.moving) {
        const auto [first, last] = g.time_range(f.name);
        j["time_range"] = {static_cast<double>(first), static_cast<double>(last)};
      }
      list.push_back(j);
    }
    write_all(out, nlohmann::json{{"frames", list}}.dump() + "\n");
    return;
  }
  std::string s;
  for (const FrameInfo& f : frames) {
    s += std::string(static_cast<std::size_t>(2 * f.depth), ' ') + f.name;
    if (!f.parent.empty()) s += "  (in " + f.parent + ")";
    if (f.moving) {
      const auto [first, last] = g.time_range(f.name);
      s += fmt::format("  moving: {} samples, t in [{}, {}]", g.sample_count(f.name), number(first), number(last));
    }
    s += "\n";
  }
  write_all(out, s);
}

void print_transform(const Pose& t, const FramesOptions& o, std::FILE* out) {
  const Quaternion<Real> q = canonical(t.rotation);
  const Matrix3<Real> m = matrix_from_quaternion(q);
  const EulerAngles<Real> e = euler_from_quaternion(q, o.sequence, o.frame);
  const V angles(angle_out(o, e.angles(0)), angle_out(o, e.angles(1)), angle_out(o, e.angles(2)));
  const char* kind = o.frame == EulerFrame::intrinsic ? "intrinsic" : "extrinsic";
  if (o.json) {
    nlohmann::json j{
        {"from", o.from},
        {"to", o.to},
        {"quat", {static_cast<double>(q.w()), clean(q.vec())[0], clean(q.vec())[1], clean(q.vec())[2]}},
        {"matrix", {clean(m.row(0).transpose()), clean(m.row(1).transpose()), clean(m.row(2).transpose())}},
        {"euler",
         {{"seq", o.sequence.name()},
          {"intrinsic", o.frame == EulerFrame::intrinsic},
          {"angles", clean(angles)},
          {"gimbal_lock", e.gimbal_lock}}},
        {"origin", clean(t.translation)}};
    if (o.time) j["time"] = *o.time;
    write_all(out, j.dump() + "\n");
    return;
  }
  std::string s = fmt::format("{} from {}: carries {} coordinates to {} (the seed's ^{}_{} q)\n", o.to, o.from, o.from,
                              o.to, o.from, o.to);
  s += fmt::format("quat (w x y z): {} {}\n", number(std::abs(q.w()) <= Real(1e-15) ? Real(0) : q.w()), text(q.vec()));
  s += "matrix:\n";
  for (int r = 0; r < 3; ++r) s += "  " + text(m.row(r).transpose()) + "\n";
  s += fmt::format("euler {} {}{}: {}{}\n", o.sequence.name(), kind, o.degrees ? " (degrees)" : " (radians)",
                   text(angles),
                   e.gimbal_lock ? "  # gimbal lock: first and third axes coincide, third angle set to 0" : "");
  s += fmt::format("origin of {} in {}: {}\n", o.from, o.to, text(t.translation));
  write_all(out, s);
}

std::string map_one(const Pose& t, const FramesOptions& o, const std::vector<Real>& v) {
  if (v.size() != 3) throw InputError(fmt::format("expected 3 numbers (x y z), got {}", v.size()));
  const V in(v[0], v[1], v[2]);
  const V result = o.point ? t.apply_to_point(in) : t.apply_to_direction(in);
  if (o.json) return nlohmann::json{{o.point ? "point" : "vector", clean(result)}}.dump();
  return text(result);
}

void print_relative(const Graph& g, const FramesOptions& o, std::FILE* out) {
  const std::string& a = o.relative[0];
  const std::string& b = o.relative[1];
  // Attitudes in the global frame: ^A_G q carries A coordinates into G.
  const RelativeRotation<Real> rel =
      relative_rotation(lookup(g, o, o.global, a).rotation, lookup(g, o, o.global, b).rotation);
  const double angle = static_cast<double>(angle_out(o, rel.angle));
  if (o.json) {
    write_all(out, nlohmann::json{{"from", a},
                                  {"to", b},
                                  {"global", o.global},
                                  {"angle", angle},
                                  {"degrees", o.degrees},
                                  {"axis_in_global", clean(rel.axis_in_global)},
                                  {"axis_in_from", clean(rel.axis_in_first)}}
                           .dump() +
                       "\n");
    return;
  }
  write_all(out, fmt::format("{} is {} turned by {}{} about\n  {} in {}\n  {} in {}\n", b, a, number(angle),
                             o.degrees ? "°" : " rad", text(rel.axis_in_global), o.global, text(rel.axis_in_first), a));
}

}  // namespace

void run_frames(const FramesOptions& o, std::istream& in, std::FILE* out) {
  const Graph g = load_frames_file<Real>(o.file);
  const bool transform = !o.from.empty() || !o.to.empty();
  if (transform && (o.from.empty() || o.to.empty())) throw InputError("--from and --to go together");
  if (!o.relative.empty() && o.global.empty()) throw InputError("--relative A B needs --global G");
  if (o.relative.empty() && !o.global.empty()) throw InputError("--global goes with --relative A B");
  if (transform && !o.relative.empty()) throw InputError("--relative does not go with --from/--to");
  if ((o.vector || o.point) && !transform) throw InputError("--vector and --point need --from and --to");
  if (o.vector && o.point) throw InputError("give --vector or --point, not both");

  if (!o.relative.empty()) {
    print_relative(g, o, out);
  } else if (!transform) {
    print_tree(g, o, out);
  } else {
    const Pose t = lookup(g, o, o.to, o.from);
    if (!o.vector && !o.point) {
      print_transform(t, o, out);
    } else if (!o.numbers.empty()) {
      write_all(out, map_one(t, o, parse_numbers(o.numbers)) + "\n");
    } else {
      stream_lines(in, out,
                   [&](std::string_view line, std::string& text) { text += map_one(t, o, parse_numbers(line)); });
    }
  }
  std::fflush(out);
}

}  // namespace quatframe::tool

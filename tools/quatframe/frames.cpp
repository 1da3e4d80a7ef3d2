// quatframe frames FILE: questions about the frames declared in a frames file.
#include <algorithm>
#include <cmath>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <quatframe/frames_file.hpp>
#include <quatframe/quatframe.hpp>

#include "command.hpp"

namespace quatframe::tool {
namespace {

struct FramesOptions {
  std::string file;
  std::string from, to;                // --from / --to: the transform to <- from
  bool vector = false, point = false;  // --vector / --point given
  std::vector<std::string> numbers;    // their 3 numbers; none: one triple per stdin line
  std::vector<std::string> relative;   // --relative A B
  std::string global;                  // --global G
  std::optional<double> time;          // --time T, for moving frames
  bool latest = false;                 // --time latest: the latest common time of the path
  bool extrapolate = false;            // --extrapolate
  EulerSequence sequence = EulerSequence::zyx();
  EulerFrame frame = EulerFrame::intrinsic;  // for printing Euler angles
  bool degrees = false;
  bool json = false;
  Convention convention;  // how the transform is printed
  Real gimbal_tolerance = gimbal_lock_tolerance<Real>();
};

// Computed in long double, as convert is, and rounded to double when printed.
using V = Vector3<Real>;
using Graph = BasicFrameGraph<Real>;
using Pose = RigidTransform<Real>;

constexpr Real kPi = 3.141592653589793238462643383279502884L;

Real angle_out(const FramesOptions& o, Real radians) { return o.degrees ? radians * (180 / kPi) : radians; }

std::vector<double> clean(const V& v) { return {json_number(v(0)), json_number(v(1)), json_number(v(2))}; }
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

/// A frame name for the terminal: control characters, NUL and bytes that are not UTF-8 escaped
/// (\x01, \n, …), so that a name from a file cannot move the cursor or clear the screen.
std::string shown(const std::string& name) { return quatframe::detail::printable(name); }
/// A frame name for JSON: as it is (JSON escapes control characters), or escaped as for the
/// terminal when it is not UTF-8 (which JSON cannot hold).
nlohmann::json json_name(const std::string& name) {
  try {
    (void)nlohmann::json(name).dump();
    return name;
  } catch (const nlohmann::json::type_error&) {
    return shown(name);
  }
}

/// The tree's indentation: two spaces a level up to this depth; deeper frames say their depth
/// instead, so that a chain of n frames prints in O(n) characters, not O(n²).
constexpr int kIndentedLevels = 32;

Pose lookup(const Graph& g, const FramesOptions& o, const std::string& to, const std::string& from) {
  if (o.time) return g.lookup(to, from, Real(*o.time), o.extrapolate ? Extrapolation::allow : Extrapolation::refuse);
  return g.lookup(to, from);
}

void print_tree(const Graph& g, const FramesOptions& o, Output& out) {
  const std::vector<FrameInfo> frames = g.frames();
  if (o.json) {
    nlohmann::json list = nlohmann::json::array();
    bool ascii = false;
    for (const FrameInfo& f : frames) {
      nlohmann::json j{{"name", json_name(f.name)},
                       {"parent", f.parent.empty() ? nlohmann::json() : json_name(f.parent)},
                       {"moving", f.moving}};
      if (f.moving) {
        const auto [first, last] = g.time_range(f.name);
        j["time_range"] = {static_cast<double>(first), static_cast<double>(last)};
      }
      list.push_back(j);
      ascii = ascii || shown(f.name) != f.name;
    }
    // A name with control characters (C1 ones included, which JSON keeps raw in UTF-8): the whole
    // line in ASCII, every such character written \uXXXX.
    out.write(nlohmann::json{{"frames", list}}.dump(-1, ' ', ascii) + "\n");
    return;
  }
  std::string s;
  for (const FrameInfo& f : frames) {
    s += std::string(static_cast<std::size_t>(2 * std::min(f.depth, kIndentedLevels)), ' ');
    if (f.depth > kIndentedLevels) s += fmt::format("[depth {}] ", f.depth);
    s += shown(f.name);
    if (!f.parent.empty()) s += "  (in " + shown(f.parent) + ")";
    if (f.moving) {
      const auto [first, last] = g.time_range(f.name);
      s += fmt::format("  moving: {} samples, t in [{}, {}]", g.sample_count(f.name), number(first), number(last));
    }
    s += "\n";
  }
  out.write(s);
}

std::string bracketed(std::initializer_list<Real> values) {
  std::string s = "[";
  for (Real v : values) {
    if (s.size() > 1) s += ", ";
    s += number(std::abs(v) <= Real(1e-15) ? Real(0) : v);
  }
  return s + "]";
}

/// The transform as `tf2_echo TO FROM` prints it (tf2's lookupTransform(TO, FROM)): FROM relative
/// to TO, which carries FROM coordinates into TO, as --vector and --point do. The translation is
/// FROM's origin in TO; the active quaternion (the convention's order) has the numbers of
/// ^from_to q; roll, pitch, yaw are those of FROM relative to TO.
void print_active(const Pose& t, const FramesOptions& o, Output& out) {
  const Quaternion<Real> a = canonical(t.rotation);  // ^from_to q = the active quaternion of from in to
  const V origin = t.translation;                    // from's origin in to
  const bool last = o.convention.scalar_last || o.convention.jpl;
  const EulerAngles<Real> rpy =
      euler_from_quaternion(a.conjugate(), EulerSequence::parse("xyz"), EulerFrame::extrinsic, o.gimbal_tolerance);
  const Matrix3<Real> r = matrix_from_quaternion(a);  // carries `from` coordinates into `to`
  if (o.json) {
    nlohmann::json j{
        {"from", json_name(o.from)},
        {"to", json_name(o.to)},
        {"convention", o.convention.name},
        {"translation", clean(origin)},
        {"quat", last ? nlohmann::json{json_number(a.x()), json_number(a.y()), json_number(a.z()), json_number(a.w())}
                      : nlohmann::json{json_number(a.w()), json_number(a.x()), json_number(a.y()), json_number(a.z())}},
        {"order", last ? "xyzw" : "wxyz"},
        {"rpy", clean(rpy.angles)},
        {"gimbal_lock", rpy.gimbal_lock},
        {"matrix4",
         {{json_number(r(0, 0)), json_number(r(0, 1)), json_number(r(0, 2)), json_number(origin(0))},
          {json_number(r(1, 0)), json_number(r(1, 1)), json_number(r(1, 2)), json_number(origin(1))},
          {json_number(r(2, 0)), json_number(r(2, 1)), json_number(r(2, 2)), json_number(origin(2))},
          {0.0, 0.0, 0.0, 1.0}}}};
    if (o.time) j["time"] = *o.time;
    if (o.latest) j["latest"] = true;
    out.write(j.dump() + "\n");
    return;
  }
  std::string s = fmt::format(
      "{} relative to {} ({} convention, as tf2_echo {} {} prints it): carries {} "
      "coordinates into {}\n",
      shown(o.from), shown(o.to), o.convention.name, shown(o.to), shown(o.from), shown(o.from), shown(o.to));
  if (o.time) s += fmt::format("At time {}{}\n", number(*o.time), o.latest ? " (the latest common time)" : "");
  s += "- Translation: " + bracketed({origin(0), origin(1), origin(2)}) + "\n";
  s += fmt::format("- Rotation: in Quaternion ({}) {}\n", last ? "xyzw" : "wxyz",
                   last ? bracketed({a.x(), a.y(), a.z(), a.w()}) : bracketed({a.w(), a.x(), a.y(), a.z()}));
  s += "- Rotation: in RPY (radian) " + bracketed({rpy.angles(0), rpy.angles(1), rpy.angles(2)}) + "\n";
  s += "- Rotation: in RPY (degree) " +
       bracketed({rpy.angles(0) * 180 / kPi, rpy.angles(1) * 180 / kPi, rpy.angles(2) * 180 / kPi}) +
       (rpy.gimbal_lock ? "  # gimbal lock: roll and yaw are determined only together" : "") + "\n";
  s += "- Matrix:\n";
  for (int row = 0; row < 3; ++row)
    s += "  " + text(V(r(row, 0), r(row, 1), r(row, 2))) + " " +
         number(std::abs(origin(row)) <= Real(1e-15) ? Real(0) : origin(row)) + "\n";
  s += "  0 0 0 1\n";
  out.write(s);
}

void print_transform(const Pose& t, const FramesOptions& o, Output& out) {
  if (o.convention.name != "frame") return print_active(t, o, out);
  const Quaternion<Real> q = canonical(t.rotation);
  const Matrix3<Real> m = matrix_from_quaternion(q);
  const EulerAngles<Real> e = euler_from_quaternion(q, o.sequence, o.frame, o.gimbal_tolerance);
  const V angles(angle_out(o, e.angles(0)), angle_out(o, e.angles(1)), angle_out(o, e.angles(2)));
  const char* kind = o.frame == EulerFrame::intrinsic ? "intrinsic" : "extrinsic";
  if (o.json) {
    nlohmann::json j{
        {"from", json_name(o.from)},
        {"to", json_name(o.to)},
        {"quat", {static_cast<double>(q.w()), clean(q.vec())[0], clean(q.vec())[1], clean(q.vec())[2]}},
        {"matrix", {clean(m.row(0).transpose()), clean(m.row(1).transpose()), clean(m.row(2).transpose())}},
        {"euler",
         {{"seq", o.sequence.name()},
          {"intrinsic", o.frame == EulerFrame::intrinsic},
          {"angles", clean(angles)},
          {"gimbal_lock", e.gimbal_lock},
          {"lock_distance", json_number(angle_out(o, e.lock_distance))}}},
        {"origin", clean(t.translation)}};
    if (o.time) j["time"] = *o.time;
    if (o.latest) j["latest"] = true;
    out.write(j.dump() + "\n");
    return;
  }
  const std::string from = shown(o.from), to = shown(o.to);
  std::string s =
      fmt::format("{} from {}: carries {} coordinates to {} (the seed's ^{}_{} q)\n", to, from, from, to, from, to);
  s += fmt::format("quat (w x y z): {} {}\n", number(std::abs(q.w()) <= Real(1e-15) ? Real(0) : q.w()), text(q.vec()));
  s += "matrix:\n";
  for (int r = 0; r < 3; ++r) s += "  " + text(m.row(r).transpose()) + "\n";
  s += fmt::format("euler {} {}{}: {}{}\n", o.sequence.name(), kind, o.degrees ? " (degrees)" : " (radians)",
                   text(angles),
                   e.third_zeroed  ? "  # gimbal lock: first and third axes coincide, third angle set to 0"
                   : e.gimbal_lock ? "  # gimbal lock: first and third angles are determined only together"
                                   : "");
  s += fmt::format("origin of {} in {}: {}\n", from, to, text(t.translation));
  out.write(s);
}

std::string map_one(const Pose& t, const FramesOptions& o, const std::vector<Real>& v) {
  if (v.size() != 3) throw InputError(fmt::format("expected 3 numbers (x y z), got {}", v.size()));
  const V in(v[0], v[1], v[2]);
  const V result = o.point ? t.apply_to_point(in) : t.apply_to_direction(in);
  if (o.json) return nlohmann::json{{o.point ? "point" : "vector", clean(result)}}.dump();
  return text(result);
}

void print_relative(const Graph& g, const FramesOptions& o, Output& out) {
  const std::string& a = o.relative[0];
  const std::string& b = o.relative[1];
  // Attitudes in the global frame: ^A_G q carries A coordinates into G.
  const RelativeRotation<Real> rel =
      relative_rotation(lookup(g, o, o.global, a).rotation, lookup(g, o, o.global, b).rotation);
  const double angle = static_cast<double>(angle_out(o, rel.angle));
  if (o.json) {
    out.write(nlohmann::json{{"from", json_name(a)},
                             {"to", json_name(b)},
                             {"global", json_name(o.global)},
                             {"angle", angle},
                             {"degrees", o.degrees},
                             {"axis_in_global", clean(rel.axis_in_global)},
                             {"axis_in_from", clean(rel.axis_in_first)}}
                  .dump() +
              "\n");
    return;
  }
  out.write(fmt::format("{} is {} turned by {}{} about\n  {} in {}\n  {} in {}\n", shown(b), shown(a), number(angle),
                        o.degrees ? "°" : " rad", text(rel.axis_in_global), shown(o.global), text(rel.axis_in_first),
                        shown(a)));
}

/// --time latest: the latest time every moving frame on the lookups' paths has data (tf2's
/// Time(0)); none when the paths hold no moving frame (the transforms are static).
std::optional<double> latest_time(const Graph& g, const FramesOptions& o) {
  std::vector<std::pair<std::string, std::string>> paths;
  if (!o.relative.empty()) {
    paths = {{o.global, o.relative[0]}, {o.global, o.relative[1]}};
  } else {
    paths = {{o.to, o.from}};
  }
  std::optional<double> latest;
  for (const auto& [to, from] : paths) {
    if (const std::optional<Real> t = g.latest_common_time(to, from)) {
      if (!latest || static_cast<double>(*t) < *latest) latest = static_cast<double>(*t);
    }
  }
  return latest;
}

void run_frames(const FramesOptions& options, std::istream& in, Output& out) {
  FramesOptions o = options;
  if (o.convention.jpl)
    throw UsageError("frames prints the frame or an active (ros, scipy, eigen) convention, not jpl");
  const bool transform = !o.from.empty() || !o.to.empty();
  if (transform && (o.from.empty() || o.to.empty())) throw UsageError("--from and --to go together");
  if (!o.relative.empty() && o.global.empty()) throw UsageError("--relative A B needs --global G");
  if (o.relative.empty() && !o.global.empty()) throw UsageError("--global goes with --relative A B");
  if (transform && !o.relative.empty()) throw UsageError("--relative does not go with --from/--to");
  if ((o.vector || o.point) && !transform) throw UsageError("--vector and --point need --from and --to");
  if (o.vector && o.point) throw UsageError("give --vector or --point, not both");
  if (o.latest && !transform && o.relative.empty()) {
    throw UsageError("--time latest needs --from/--to or --relative: it is the latest time of their path");
  }
  const Graph g = load_frames_file<Real>(o.file);
  if (o.latest) {
    o.time = latest_time(g, o);
    if (!o.time) o.latest = false;  // no moving frame on the path: a static transform, no time
  }

  if (!o.relative.empty()) {
    print_relative(g, o, out);
  } else if (!transform) {
    print_tree(g, o, out);
  } else {
    const Pose t = lookup(g, o, o.to, o.from);
    if (!o.vector && !o.point) {
      print_transform(t, o, out);
    } else if (!o.numbers.empty()) {
      out.write(map_one(t, o, parse_numbers(o.numbers)) + "\n");
    } else {
      StreamOptions so;
      so.mode = o.json ? Mode::json : Mode::text;
      stream_records(in, out, so, {"x", "y", "z"}, [&](const std::vector<Real>& v, Record& r) {
        if (v.size() != 3) throw InputError(fmt::format("expected 3 numbers (x y z), got {}", v.size()));
        const V p(v[0], v[1], v[2]);
        const V result = o.point ? t.apply_to_point(p) : t.apply_to_direction(p);
        const Real largest = result.cwiseAbs().maxCoeff();
        for (int i = 0; i < 3; ++i) r.push(std::abs(result(i)) <= Real(1e-15) * largest ? Real(0) : result(i));
        if (o.json) r.json = {{o.point ? "point" : "vector", clean(result)}};
      });
    }
  }
}

struct FramesArgs {
  FramesOptions fo;
  std::string seq = "zyx";
  bool intrinsic = false, extrinsic = false;
  std::vector<std::string> vector_numbers, point_numbers, values;
  std::string time;
  std::string convention = "frame";
  CLI::Option* vector_opt = nullptr;
  CLI::Option* point_opt = nullptr;
  CLI::Option* time_opt = nullptr;
};

}  // namespace

void register_frames(CLI::App& app) {
  auto a = std::make_shared<FramesArgs>();
  FramesOptions& fo = a->fo;
  CLI::App* frames = app.add_subcommand(
      "frames",
      "Frames declared in a TOML file (see examples/frames/seed.toml): print the tree; with --from/--to the\n"
      "transform to <- from (quaternion, matrix, Euler angles, origin; --convention ros prints what tf2_echo TO FROM\n"
      "prints); with --vector or --point, carry one (or, given no numbers, one per line of standard input) from\n"
      "--from coordinates to --to coordinates; with --relative A B --global G, the seed's ⑥: the turn from A to B,\n"
      "its axis in G and in A.");
  frames->add_option("file", fo.file, "The frames file (TOML)")->required();
  frames->add_option("--from", fo.from, "Source frame: values are given in its coordinates");
  frames->add_option("--to", fo.to, "Target frame: results are in its coordinates");
  a->vector_opt = frames->add_option("--vector", a->vector_numbers, "A direction X Y Z (rotated, not translated)")
                      ->expected(0, 3)
                      ->allow_extra_args(false);
  a->point_opt = frames->add_option("--point", a->point_numbers, "A point X Y Z (rotated and translated)")
                     ->expected(0, 3)
                     ->allow_extra_args(false);
  a->vector_opt->excludes(a->point_opt);
  frames->add_option("--relative", fo.relative, "Two frames A B: how B is turned from A")->expected(2);
  frames->add_option("--global", fo.global, "The global frame for --relative");
  a->time_opt = frames->add_option("--time", a->time,
                                   "Time (seconds) for moving frames, or 'latest': the latest time all moving frames "
                                   "on the path have data (tf2's Time(0))");
  frames->add_flag("--extrapolate", fo.extrapolate, "Allow times outside a moving frame's data");
  frames->add_option("--seq", a->seq, "Euler sequence for printing (default zyx)");
  auto* fi = frames->add_flag("--intrinsic", a->intrinsic, "Euler turns about the moving axes (default)");
  auto* fe = frames->add_flag("--extrinsic", a->extrinsic, "Euler turns about the fixed axes");
  fi->excludes(fe);
  frames->add_flag("--degrees", fo.degrees, "Angles in degrees");
  frames->add_flag("--json", fo.json, "JSON output");
  frames->add_option("--convention", a->convention,
                     "How the transform is printed: frame (default, the seed's ^from_to q) or ros, scipy, eigen "
                     "(active: translation, quaternion, rpy and 4x4 matrix as tf2_echo TO FROM prints them)");
  frames->add_option("--gimbal-tolerance", fo.gimbal_tolerance, "Report a gimbal lock this close (radians) to it")
      ->check(tolerance_validator(true));
  frames->add_option("values", a->values, "The numbers of --vector or --point, after --");
  frames->callback([a] {
    FramesOptions o = a->fo;
    o.convention = parse_convention(a->convention, "--convention");
    o.vector = a->vector_opt->count() > 0;
    o.point = a->point_opt->count() > 0;
    o.numbers = o.vector ? a->vector_numbers : a->point_numbers;
    // CLI11 records a flag-like use of an option that takes 0..3 values as one empty value.
    o.numbers.erase(std::remove(o.numbers.begin(), o.numbers.end(), std::string()), o.numbers.end());
    if (!a->values.empty()) {
      if (!o.vector && !o.point) throw UsageError("numbers after -- need --vector or --point");
      if (!o.numbers.empty()) throw UsageError("give the numbers after --vector/--point or after --, not both");
      o.numbers = a->values;
    }
    if ((o.vector || o.point) && !o.numbers.empty() && o.numbers.size() != 3) {
      throw UsageError(fmt::format("{} takes 3 numbers (or none, to read standard input), got {}",
                                   o.vector ? "--vector" : "--point", o.numbers.size()));
    }
    if (a->time_opt->count() > 0) {
      if (a->time == "latest") {
        o.latest = true;
      } else {
        std::vector<Real> t;
        try {
          t = parse_numbers(std::vector<std::string>{a->time});
        } catch (const InputError&) {
        }
        if (t.size() != 1 || !std::isfinite(static_cast<double>(t[0]))) {
          throw UsageError(fmt::format("--time takes a number of seconds or 'latest', got '{}'", a->time));
        }
        o.time = static_cast<double>(t[0]);
      }
    }
    std::optional<EulerFrame> frame;
    if (a->intrinsic) frame = EulerFrame::intrinsic;
    if (a->extrinsic) frame = EulerFrame::extrinsic;
    Side side;
    side.format = Format::euler;
    if (a->seq == "rpy" || std::isupper(static_cast<unsigned char>(a->seq[0]))) {
      resolve_sequence(side, a->seq, frame, "--seq");
    } else {
      resolve_sequence(side, a->seq, frame ? frame : EulerFrame::intrinsic, "--seq");
    }
    o.sequence = *side.sequence;
    o.frame = *side.frame;
    std::ios::sync_with_stdio(false);
    run_frames(o, std::cin, standard_output());
  });
}

}  // namespace quatframe::tool

// quatframe draw: pictures of frames as SVG (or PNG through cairo) — the seed's example, a frames
// file's triads and tree, Euler angles as three turns, slerp and spline paths on the unit sphere.
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <unordered_map>

#include <quatframe/frames_file.hpp>
#include <quatframe/interpolation.hpp>
#include <quatframe/quatframe.hpp>
#include <quatframe/spline.hpp>

#include "command.hpp"
#include "lines.hpp"
#include "png.hpp"
#include "scenes.hpp"

namespace quatframe::tool {
namespace {

constexpr Real kPi = 3.141592653589793238462643383279502884L;

struct DrawArgs {
  std::string output;  // -o FILE: .png through cairo, anything else SVG; none: SVG on standard output
  std::string view = "35,25";
};

draw::View parse_view(const std::string& text) {
  const auto comma = text.find(',');
  if (comma == std::string::npos) {
    throw UsageError(fmt::format("--view takes AZ,EL (degrees, e.g. 35,25), got {}", quote_word(text)));
  }
  try {
    const std::vector<Real> v = command_line_numbers({text.substr(0, comma), text.substr(comma + 1)});
    return {static_cast<double>(v[0]), static_cast<double>(v[1])};
  } catch (const std::exception& e) {
    throw UsageError(fmt::format("--view {}: {}", quote_word(text), e.what()));
  }
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// Writes the picture where -o says; a failed open or write is an error naming the file.
void emit(const DrawArgs& a, const draw::Picture& picture) {
  const bool png = ends_with(a.output, ".png") || ends_with(a.output, ".PNG");
  // Written first for PNG too: draw::fixed refuses a coordinate that is not finite, before cairo sees it.
  std::string svg = picture.svg();
  if (a.output.empty()) {
    standard_output().write(svg);
    return;
  }
  const std::string bytes = png ? draw::png_bytes(picture) : std::move(svg);
  std::ofstream file(a.output, std::ios::binary | std::ios::trunc);
  if (!file) throw OutputError(fmt::format("cannot write {}: {}", a.output, std::strerror(errno)));
  file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.close();
  if (!file) throw OutputError(fmt::format("cannot write {}: {}", a.output, std::strerror(errno)));
}

void add_output_options(CLI::App* cmd, DrawArgs& a, bool view) {
  cmd->add_option("-o,--output", a.output,
                  "Write the picture to FILE: PNG when it ends in .png (cairo), SVG otherwise (default: SVG on "
                  "standard output)");
  if (view) {
    cmd->add_option("--view", a.view,
                    "AZ,EL: look from azimuth AZ (degrees about the world's z, from x towards y) and elevation EL "
                    "(degrees above its x-y plane); default 35,25");
  }
}

draw::Vec3 to_double(const Vector3<Real>& v) {
  return {static_cast<double>(v(0)), static_cast<double>(v(1)), static_cast<double>(v(2))};
}
draw::Mat3 to_double(const Matrix3<Real>& m) { return m.cast<double>(); }

// ---- frames and tree ----

struct FramesDrawArgs {
  DrawArgs out;
  std::string file, root;
  std::optional<double> time;
  double axis_length = 0;
  std::string rotation = "euler", seq = "zyx";
  bool intrinsic = false, extrinsic = false, radians = false;
};

using Graph = BasicFrameGraph<Real>;

/// The frames of the tree of `root` (default: the first root), in the file's depth-first order.
std::vector<FrameInfo> tree_of(const Graph& g, std::string& root) {
  std::vector<FrameInfo> all = g.frames();
  if (all.empty()) throw InputError("the frames file declares no frames");
  if (root.empty()) root = all.front().name;
  if (!g.contains(root)) throw InputError(fmt::format("--root {}: no such frame in the file", quote_word(root)));
  if (!g.parent(root).empty()) {
    throw InputError(fmt::format("--root {}: it has a parent ({}); name a root", quote_word(root), g.parent(root)));
  }
  std::vector<FrameInfo> tree;
  bool inside = false;
  for (const FrameInfo& f : all) {
    if (f.depth == 0) inside = f.name == root;
    if (inside) tree.push_back(f);
  }
  return tree;
}

/// The time to draw moving frames at: --time, or else the latest time every moving frame of the tree has.
std::optional<Real> drawing_time(const Graph& g, const std::vector<FrameInfo>& tree, const FramesDrawArgs& a) {
  if (a.time) return Real(*a.time);
  std::optional<Real> latest, earliest;
  for (const FrameInfo& f : tree) {
    if (!f.moving) continue;
    const auto [first, last] = g.time_range(f.name);
    if (!latest || last < *latest) latest = last;
    if (!earliest || first > *earliest) earliest = first;
  }
  if (latest && *earliest > *latest) {
    throw InputError(fmt::format("the moving frames' sample times do not overlap (latest first sample {}, earliest "
                                 "last sample {}): give --time",
                                 number(*earliest), number(*latest)));
  }
  return latest;
}

void run_frames(const FramesDrawArgs& a) {
  const draw::View view = parse_view(a.out.view);
  const Graph g = load_frames_file<Real>(a.file);
  std::string root = a.root;
  const std::vector<FrameInfo> tree = tree_of(g, root);
  const std::optional<Real> time = drawing_time(g, tree, a);
  std::vector<draw::Triad> triads;
  std::vector<std::string> parents;
  // The tree comes parents first (depth first from the root): each frame's pose in the root is
  // its parent's times its one edge, so a chain n deep costs n products, not n²/2.
  std::unordered_map<std::string, RigidTransform<Real>> root_from;
  root_from.reserve(tree.size());
  for (const FrameInfo& f : tree) {
    RigidTransform<Real> root_from_f = RigidTransform<Real>::identity();
    if (!f.parent.empty()) {
      const RigidTransform<Real> parent_from_f = time ? g.lookup(f.parent, f.name, *time) : g.lookup(f.parent, f.name);
      root_from_f = root_from.at(f.parent) * parent_from_f;
    }
    root_from.emplace(f.name, root_from_f);
    // ^f_root M carries f coordinates into the root: its columns are f's axes in the root.
    triads.push_back({f.name, to_double(matrix_from_quaternion(root_from_f.rotation)), to_double(root_from_f.translation)});
    parents.push_back(f.parent);
  }
  const std::string subtitle = time ? fmt::format("at t = {} s", number(*time)) : "all static";
  emit(a.out, draw::frames_picture(triads, parents, root, view, subtitle, a.axis_length));
}

void run_tree(const FramesDrawArgs& a) {
  const Graph g = load_frames_file<Real>(a.file);
  if (a.rotation != "euler" && a.rotation != "quat") {
    throw UsageError(fmt::format("--rotation takes euler or quat, got {}", quote_word(a.rotation)));
  }
  Side side;
  side.format = Format::euler;
  std::optional<EulerFrame> frame;
  if (a.intrinsic && a.extrinsic) throw UsageError("--intrinsic and --extrinsic exclude each other");
  if (a.intrinsic) frame = EulerFrame::intrinsic;
  if (a.extrinsic) frame = EulerFrame::extrinsic;
  const bool lower = !a.seq.empty() && std::islower(static_cast<unsigned char>(a.seq[0]));
  if (lower && !frame && a.seq != "rpy") frame = EulerFrame::intrinsic;  // the seed's zyx is intrinsic
  resolve_sequence(side, a.seq, frame, "--seq");
  const Real unit = a.radians ? Real(1) : Real(180) / kPi;
  const char* unit_name = a.radians ? "" : "°";
  std::vector<draw::TreeFrame> frames;
  for (const FrameInfo& f : g.frames()) {
    draw::TreeFrame t{f.name, f.parent, f.depth, f.moving, {}};
    if (f.moving) {
      const std::size_t n = g.sample_count(f.name);
      if (n == 0) {
        t.edge_lines.push_back("moving: no samples");
      } else {
        const auto [first, last] = g.time_range(f.name);
        t.edge_lines.push_back(fmt::format("moving: {} sample{}, t {} … {} s", n, n == 1 ? "" : "s", number(first),
                                           number(last)));
      }
    } else if (!f.parent.empty()) {
      const RigidTransform<Real> parent_from_f = g.lookup(f.parent, f.name);
      t.edge_lines.emplace_back("static");
      // The frame relative to its parent: ^parent_f q, the conjugate of the carrying rotation.
      const Quaternion<Real> q_parent_f = parent_from_f.rotation.conjugate();
      if (a.rotation == "quat") {
        const Quaternion<Real> q = canonical(q_parent_f);
        t.edge_lines.push_back(fmt::format("^{}_{} q (w x y z) = ({}, {}, {}, {})", f.parent, f.name, number(q.w()),
                                           number(q.x()), number(q.y()), number(q.z())));
      } else {
        const EulerAngles<Real> e = euler_from_quaternion(q_parent_f, *side.sequence, *side.frame);
        t.edge_lines.push_back(fmt::format("{} {}: ({}{}, {}{}, {}{}){}", side.sequence_name,
                                           *side.frame == EulerFrame::intrinsic ? "intrinsic" : "extrinsic",
                                           number(e.angles(0) * unit), unit_name, number(e.angles(1) * unit), unit_name,
                                           number(e.angles(2) * unit), unit_name, e.gimbal_lock ? " (gimbal lock)" : ""));
      }
      const Vector3<Real>& o = parent_from_f.translation;
      t.edge_lines.push_back(fmt::format("origin in {}: ({}, {}, {})", f.parent, number(o(0)), number(o(1)), number(o(2))));
    }
    frames.push_back(std::move(t));
  }
  if (frames.empty()) throw InputError("the frames file declares no frames");
  // The file's name without its directories: the same picture wherever the file lies.
  emit(a.out, draw::tree_picture(frames, "Frame tree of " + std::filesystem::path(a.file).filename().string()));
}

// ---- euler ----

struct EulerDrawArgs {
  DrawArgs out;
  std::string seq;
  bool intrinsic = false, extrinsic = false, degrees = false;
  std::vector<std::string> values;
};

void run_euler(const EulerDrawArgs& a) {
  const draw::View view = parse_view(a.out.view);
  if (a.intrinsic && a.extrinsic) throw UsageError("--intrinsic and --extrinsic exclude each other");
  Side side;
  side.format = Format::euler;
  std::optional<EulerFrame> frame;
  if (a.intrinsic) frame = EulerFrame::intrinsic;
  if (a.extrinsic) frame = EulerFrame::extrinsic;
  resolve_sequence(side, a.seq, frame, "--seq");
  const std::vector<Real> v = command_line_numbers(a.values);
  if (v.size() != 3) throw InputError(fmt::format("draw euler takes three angles, got {}", v.size()));
  const Real unit = a.degrees ? kPi / 180 : Real(1);
  const Vector3<Real> angles(v[0] * unit, v[1] * unit, v[2] * unit);
  const Quaternion<Real> q = quaternion_from_euler(angles, *side.sequence, *side.frame);
  draw::EulerTurns turns;
  turns.axes = {side.sequence->axis(0), side.sequence->axis(1), side.sequence->axis(2)};
  turns.intrinsic = *side.frame == EulerFrame::intrinsic;
  turns.angles = to_double(angles);
  turns.sequence_name = side.sequence_name;
  turns.degrees = a.degrees;
  turns.gimbal_lock = euler_from_quaternion(q, *side.sequence, *side.frame).gimbal_lock;
  emit(a.out, draw::euler_picture(turns, view));
}

// ---- slerp and spline ----

struct PathArgs {
  DrawArgs out;
  RotationOptions rotation;
  std::string axis = "x";
  std::vector<std::string> values;
  std::string file;
  std::size_t max_line_bytes = kDefaultMaxLineBytes;
};

int body_axis(const std::string& axis) {
  if (axis == "x") return 0;
  if (axis == "y") return 1;
  if (axis == "z") return 2;
  throw UsageError(fmt::format("--axis takes x, y or z, got {}", quote_word(axis)));
}

/// B's axis `i` written in A: row i of ^A_B M (column i of ^B_A M).
draw::Vec3 axis_in_A(const Quaternion<Real>& q_A_B, int i) {
  return to_double(Vector3<Real>(matrix_from_quaternion(q_A_B).row(i).transpose()));
}

void run_slerp(const PathArgs& a) {
  const draw::View view = parse_view(a.out.view);
  const int axis = body_axis(a.axis);
  Side in, out;
  a.rotation.resolve(in, out);
  if (has_translation(in.format)) throw UsageError("draw slerp interpolates rotations: use a rotation format");
  const std::size_t k = value_count(in);
  const std::vector<Real> v = command_line_numbers(a.values);
  if (v.size() != 2 * k) {
    throw InputError(fmt::format("draw slerp takes two rotations, {} numbers ({} each: {}), got {}", 2 * k, k,
                                 value_names(in), v.size()));
  }
  Quaternion<Real> q1, q2;
  try {
    q1 = read_pose<Real>(in, a.rotation.numeric, v.data(), k).q_A_B;
    q2 = read_pose<Real>(in, a.rotation.numeric, v.data() + k, k).q_A_B;
  } catch (const std::exception& e) {
    if (!is_overflow(e)) throw;
    throw InputError(failure_message(e, v));
  }
  std::vector<draw::Vec3> path;
  for (int s = 0; s <= 200; ++s) path.push_back(axis_in_A(slerp(q1, q2, Real(s) / 200), axis));
  const Real angle = angular_distance(q1, q2);
  emit(a.out, draw::sphere_path_picture(
                  path, {axis_in_A(q1, axis), axis_in_A(q2, axis)}, view,
                  fmt::format("slerp: B's {} axis from rotation 1 to 2, written in A", a.axis),
                  fmt::format("the shorter arc, {}° of turn; 201 samples", number(angle * 180 / kPi))));
}

void run_spline(const PathArgs& a) {
  const draw::View view = parse_view(a.out.view);
  const int axis = body_axis(a.axis);
  Side in, out;
  a.rotation.resolve(in, out);
  if (has_translation(in.format)) throw UsageError("draw spline interpolates rotations: use a rotation format");
  const std::size_t k = value_count(in);
  std::vector<Real> times;
  std::vector<Quaternion<Real>> keys;
  std::ifstream file;
  if (!a.file.empty()) {
    file.open(a.file);
    if (!file) throw InputError(fmt::format("cannot read {}: {}", a.file, std::strerror(errno)));
  }
  std::istream& input = a.file.empty() ? std::cin : file;
  for_each_numbers_line(input, a.max_line_bytes, [&](const std::vector<Real>& v) {
    if (v.size() != k + 1) {
      throw InputError(fmt::format("expected {} numbers (a time and {}), got {}", k + 1, value_names(in), v.size()));
    }
    times.push_back(v[0]);
    keys.push_back(read_pose<Real>(in, a.rotation.numeric, v.data() + 1, k).q_A_B);
  });
  if (file.bad()) throw InputError(fmt::format("cannot read {}", a.file));
  const QuaternionSpline<Real> spline(times, keys, a.rotation.numeric.tolerance);
  std::vector<draw::Vec3> path;
  const int samples = 400;
  for (int s = 0; s <= samples; ++s) {
    const Real t = times.front() + (times.back() - times.front()) * Real(s) / samples;
    path.push_back(axis_in_A(spline.rotation(std::min(t, times.back())), axis));
  }
  std::vector<draw::Vec3> marks;
  marks.reserve(keys.size());
  for (const Quaternion<Real>& q : keys) marks.push_back(axis_in_A(q, axis));
  emit(a.out, draw::sphere_path_picture(
                  path, marks, view, fmt::format("rotation spline: B's {} axis through {} keys, written in A", a.axis,
                                                 keys.size()),
                  fmt::format("t {} … {} s, C² (scipy's RotationSpline); {} samples", number(times.front()),
                              number(times.back()), samples + 1)));
}

}  // namespace

void register_draw(CLI::App& app) {
  CLI::App* draw = app.add_subcommand(
      "draw",
      "Pictures as SVG (standalone; -o FILE.png for PNG): the seed's example, a frames file's frames and tree,\n"
      "Euler angles as three turns, slerp and spline paths of a body axis on the unit sphere. Axes: x red,\n"
      "y green, z blue; every picture names the frame it is drawn in and the view.");
  draw->require_subcommand(1);

  auto ex = std::make_shared<DrawArgs>();
  CLI::App* example = draw->add_subcommand("example", "The seed's frames A, B, C: the turns ①, ②'s carried axis, ⑥'s axis");
  add_output_options(example, *ex, true);
  example->callback([ex] { emit(*ex, draw::example_sheet(parse_view(ex->view))); });

  auto fr = std::make_shared<FramesDrawArgs>();
  CLI::App* frames = draw->add_subcommand("frames", "Every frame of a frames file as a triad at its origin, in its root");
  frames->add_option("file", fr->file, "The frames file (TOML, as quatframe frames reads)")->required();
  frames->add_option("--time", fr->time, "Draw moving frames at time T (default: the latest time they all have)");
  frames->add_option("--root", fr->root, "The root whose tree to draw (default: the file's first)");
  frames->add_option("--axis-length", fr->axis_length, "Length of the drawn axes (default: a quarter of the spread)");
  add_output_options(frames, fr->out, true);
  frames->callback([fr] { run_frames(*fr); });

  auto tr = std::make_shared<FramesDrawArgs>();
  CLI::App* tree = draw->add_subcommand("tree", "The frame tree, edges labelled with each frame's rotation and origin");
  tree->add_option("file", tr->file, "The frames file")->required();
  tree->add_option("--rotation", tr->rotation, "Label rotations as euler (default) or quat (^parent_frame q, w x y z)");
  tree->add_option("--seq", tr->seq, "Euler sequence of the labels (default zyx, intrinsic)");
  tree->add_flag("--intrinsic", tr->intrinsic, "The sequence's turns about the turned frame's axes");
  tree->add_flag("--extrinsic", tr->extrinsic, "The sequence's turns about the parent's fixed axes");
  tree->add_flag("--radians", tr->radians, "Label angles in radians (default degrees)");
  add_output_options(tree, tr->out, false);
  tree->callback([tr] { run_tree(*tr); });

  auto eu = std::make_shared<EulerDrawArgs>();
  CLI::App* euler = draw->add_subcommand("euler", "Euler angles as three successive turns (a gimbal lock shown)");
  euler->add_option("--seq", eu->seq, "The sequence: zyx, ZYX (scipy's intrinsic), rpy, ...")->required();
  euler->add_flag("--intrinsic", eu->intrinsic, "Turns about the turned frame's own axes");
  euler->add_flag("--extrinsic", eu->extrinsic, "Turns about the fixed frame's axes");
  euler->add_flag("--degrees", eu->degrees, "Angles in degrees");
  euler->add_option("values", eu->values, "The three angles in the order applied (put -- before them)");
  add_output_options(euler, eu->out, true);
  euler->callback([eu] { run_euler(*eu); });

  auto sl = std::make_shared<PathArgs>();
  CLI::App* slerp_cmd = draw->add_subcommand("slerp", "The path of B's axis on the unit sphere along slerp from q1 to q2");
  add_rotation_options(slerp_cmd, sl->rotation, false);
  slerp_cmd->add_option("--axis", sl->axis, "The body axis of B to follow: x (default), y or z");
  slerp_cmd->add_option("values", sl->values, "Two rotations (put -- before them)");
  add_output_options(slerp_cmd, sl->out, true);
  slerp_cmd->callback([sl] { run_slerp(*sl); });

  auto sp = std::make_shared<PathArgs>();
  CLI::App* spline_cmd = draw->add_subcommand(
      "spline", "The path of B's axis along a rotation spline through 't rotation' lines (FILE or standard input)");
  add_rotation_options(spline_cmd, sp->rotation, false);
  spline_cmd->add_option("--axis", sp->axis, "The body axis of B to follow: x (default), y or z");
  spline_cmd->add_option("file", sp->file, "Lines of a time and a rotation (default: standard input)");
  add_output_options(spline_cmd, sp->out, true);
  add_max_line_option(spline_cmd, sp->max_line_bytes);
  spline_cmd->callback([sp] { run_spline(*sp); });
}

}  // namespace quatframe::tool

#include "scenes.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <quatframe/quatframe.hpp>

#include "text.hpp"  // the tool's exact forms (√2/2)

namespace quatframe::draw {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr const char* kAxisNames = "xyz";

std::string angle_text(double radians, bool degrees) {
  if (!degrees) return fixed(radians);
  const double d = radians * 180 / kPi;
  const double rounded = std::round(d);
  return (std::abs(d - rounded) < 1e-9 ? fmt::format("{}", rounded == 0 ? 0.0 : rounded) : fixed(d)) + "°";
}

/// A unit vector perpendicular to n.
Vec3 perpendicular(const Vec3& n) {
  const Vec3 other = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return n.cross(other).normalized();
}

/// The key of a label's position: axes that end within half a pixel share a label.
std::pair<long, long> label_key(const Point& p) { return {std::lround(p.x * 2), std::lround(p.y * 2)}; }

/// The panel's scale and centre that fit the W points `pts` into the box (x0, y0, w, h).
Panel fitted(const View& view, const std::vector<Vec3>& pts, double x0, double y0, double w, double h) {
  double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
  for (const Vec3& p : pts) {
    const Eigen::Vector2d q = view.project(p);
    lo_x = std::min(lo_x, q.x());
    hi_x = std::max(hi_x, q.x());
    lo_y = std::min(lo_y, q.y());
    hi_y = std::max(hi_y, q.y());
  }
  const double span_x = std::max(hi_x - lo_x, 1e-9), span_y = std::max(hi_y - lo_y, 1e-9);
  const double scale = std::min(w / span_x, h / span_y);
  Panel panel{view, {}, scale};
  panel.centre = {x0 + w / 2 - scale * (lo_x + hi_x) / 2, y0 + h / 2 + scale * (lo_y + hi_y) / 2};
  return panel;
}

void reference_triad(Picture& pic, const View& view, Point at, const std::string& world) {
  const Panel panel{view, at, 28};
  std::vector<int> order{0, 1, 2};
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return view.depth(Vec3::Unit(a)) < view.depth(Vec3::Unit(b)); });
  for (int i : order) {
    const Point tip = panel.at(Vec3::Unit(i));
    pic.arrow(at, tip, {axis_colour(i), 1.5}, 6);
    const Point label = panel.at(1.35 * Vec3::Unit(i));
    pic.text({label.x, label.y + 4}, std::string(1, kAxisNames[i]), 10, axis_colour(i), Anchor::middle);
  }
  pic.text({at.x, at.y + 44}, "axes of " + world, 10, kGrey, Anchor::middle);
}

}  // namespace

void draw_triads(Picture& pic, const Panel& panel, const std::vector<Triad>& triads, double length,
                 const std::string& id_prefix) {
  struct Axis {
    const Triad* triad;
    int index;
    Vec3 tip;
  };
  std::vector<Axis> axes;
  for (const Triad& t : triads) {
    for (int i = 0; i < 3; ++i) axes.push_back({&t, i, t.origin + length * t.axes.col(i)});
  }
  std::stable_sort(axes.begin(), axes.end(), [&](const Axis& a, const Axis& b) {
    if (a.triad->faded != b.triad->faded) return a.triad->faded;
    return panel.view.depth(a.tip) < panel.view.depth(b.tip);
  });
  // Labels: one per end point, in the order drawn (the faded frame's name last: "x_B = y_A").
  std::map<std::pair<long, long>, std::pair<Point, std::vector<std::pair<std::string, Colour>>>> labels;
  for (const Axis& a : axes) {
    const Stroke s = a.triad->faded ? Stroke{axis_colour(a.index), 1.6, true, 0.45} : Stroke{axis_colour(a.index), 2.6};
    pic.begin_group({{"id", id_prefix + a.triad->name + "-" + std::string(1, kAxisNames[a.index])}});
    pic.arrow(panel.at(a.triad->origin), panel.at(a.tip), s, 11);
    pic.end_group();
    const Vec3 beyond = a.triad->origin + 1.16 * length * a.triad->axes.col(a.index);
    const Point p = panel.at(beyond);
    auto& entry = labels[label_key(panel.at(a.tip))];
    entry.first = p;
    entry.second.insert(entry.second.begin(),
                        {std::string(1, kAxisNames[a.index]) + "_" + a.triad->name, axis_colour(a.index)});
  }
  for (const auto& [key, entry] : labels) {
    std::string text;
    for (const auto& [name, colour] : entry.second) text += (text.empty() ? "" : " = ") + name;
    pic.text({entry.first.x, entry.first.y + 4}, text, 12, entry.second.front().second, Anchor::middle);
  }
  for (const Triad& t : triads) {
    if (t.faded) continue;
    const Point o = panel.at(t.origin);
    pic.circle(o, 2.5, {kBlack, 1}, true, kBlack);
  }
}

void draw_turn(Picture& pic, const Panel& panel, const Vec3& centre, const Vec3& axis, const Vec3& start,
               double angle, double radius, Colour colour) {
  const Vec3 n = axis.normalized();
  Vec3 u = start - start.dot(n) * n;
  u = u.norm() < 1e-12 ? perpendicular(n) : u.normalized();
  const Vec3 v = n.cross(u);
  std::vector<Point> pts;
  const int steps = std::max(8, static_cast<int>(std::abs(angle) / (kPi / 60)));
  for (int k = 0; k <= steps; ++k) {
    const double t = angle * k / steps;
    pts.push_back(panel.at(centre + radius * (std::cos(t) * u + std::sin(t) * v)));
  }
  const Stroke s{colour, 2};
  const Point last = pts.back(), before = pts[pts.size() - 2];
  pts.pop_back();
  pic.polyline(pts, s);
  pic.arrow(before, last, s, 9);
}

Picture example_sheet(const View& view) {
  struct A {};
  struct B {};
  struct C {};
  const auto B_from_A = FrameRotation<B, A, double>::from_axis_angle(Vec3::UnitZ(), kPi / 2);
  const auto C_from_A = FrameRotation<C, A, double>::from_axis_angle(Vec3::UnitY(), kPi / 2);
  // Axes of B and C written in A: the columns of ^B_A M = (^A_B M)ᵀ.
  const Mat3 B_in_A = B_from_A.inverse().matrix();
  const Mat3 C_in_A = C_from_A.inverse().matrix();
  const FrameRotation<C, B, double> C_from_B = C_from_A * B_from_A.inverse();
  const RelativeRotation<double> rel = relative_rotation(C_from_A, C_from_B);
  const Vec3 x_A_in_B = B_from_A.matrix() * Vec3::UnitX();

  const double pw = 420, ph = 380, top = 40;
  Picture pic(2 * pw, 2 * ph + top + 30, "The seed's worked example: frames A, B, C");
  pic.text({pw, 26}, "The seed's example: B = A turned +90° about A's z, C = A turned +90° about A's y (drawn in A)", 15,
           kBlack, Anchor::middle, true);
  const auto panel_at = [&](int column, int row) {
    return Panel{view, {column * pw + pw / 2, top + row * ph + ph / 2 + 10}, 120};
  };
  const Triad a{"A", Mat3::Identity(), Vec3::Zero(), true};
  const Triad b{"B", B_in_A, Vec3::Zero(), false};
  const Triad c{"C", C_in_A, Vec3::Zero(), false};
  const auto caption = [&](const Panel& p, const std::string& line1, const std::string& line2) {
    pic.text({p.centre.x, p.centre.y - ph / 2 + 22}, line1, 13, kBlack, Anchor::middle, true);
    pic.text({p.centre.x, p.centre.y - ph / 2 + 40}, line2, 12, kBlack, Anchor::middle);
  };
  const auto fmt_v = [](const Vec3& v) {
    return fmt::format("({}, {}, {})", tool::exact_form(v.x()), tool::exact_form(v.y()), tool::exact_form(v.z()));
  };
  const auto fmt_q = [](const Quaternion<double>& q) {
    return fmt::format("({}, {}, {}, {})", tool::exact_form(q.w()), tool::exact_form(q.x()), tool::exact_form(q.y()),
                       tool::exact_form(q.z()));
  };

  // ① B from A.
  Panel p = panel_at(0, 0);
  pic.begin_group(panel_attributes("step1-B", p));
  caption(p, "① B = A turned +90° about z_A", "^A_B q = " + fmt_q(B_from_A.quaternion()) + ": carries A coordinates to B");
  draw_turn(pic, p, Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX(), kPi / 2, 0.55, kOrange);
  draw_triads(pic, p, {a, b}, 1.0, "step1-B-");
  pic.end_group();

  // ① C from A.
  p = panel_at(1, 0);
  pic.begin_group(panel_attributes("step1-C", p));
  caption(p, "① C = A turned +90° about y_A", "^A_C q = " + fmt_q(C_from_A.quaternion()) + ": carries A coordinates to C");
  draw_turn(pic, p, Vec3::Zero(), Vec3::UnitY(), Vec3::UnitX(), kPi / 2, 0.55, kOrange);
  draw_triads(pic, p, {a, c}, 1.0, "step1-C-");
  pic.end_group();

  // ② A's x axis carried into B.
  p = panel_at(0, 1);
  pic.begin_group(panel_attributes("step2", p));
  caption(p, "② A's x axis carried into B", "^A_B q ⊗ (0, 1, 0, 0) ⊗ (^A_B q)* → " + fmt_v(x_A_in_B) + " in B");
  draw_triads(pic, p, {b}, 1.0, "step2-");
  pic.begin_group({{"id", "step2-x_A"}});
  pic.arrow(p.at(Vec3::Zero()), p.at(0.8 * Vec3::UnitX()), {kBlack, 2.2}, 11);
  pic.end_group();
  const Point lx = p.at(0.8 * Vec3::UnitX() + Vec3(0, -0.12, -0.12));
  pic.text({lx.x, lx.y + 14}, "x_A = " + fmt_v(x_A_in_B) + " in B", 12, kBlack, Anchor::middle);
  pic.end_group();

  // ⑥ The axis of the turn A → B, with C the global frame.
  p = panel_at(1, 1);
  pic.begin_group(panel_attributes("step6", p));
  caption(p, fmt::format("⑥ A turns into B by {}° about {} in A", tool::exact_form(rel.angle * 180 / kPi),
                         fmt_v(rel.axis_in_first)),
          "which in C is " + fmt_v(rel.axis_in_global) + ": from ^B_C q ⊗ (^A_C q)*");
  const Vec3 axis_in_A = rel.axis_in_first;
  pic.begin_group({{"id", "step6-axis"}});
  pic.line(p.at(-1.25 * axis_in_A), p.at(1.25 * axis_in_A), {kPurple, 3, true});
  pic.end_group();
  draw_turn(pic, p, Vec3::Zero(), axis_in_A, Vec3::UnitX(), rel.angle, 0.55, kOrange);
  draw_triads(pic, p, {a, b, c}, 1.0, "step6-");
  pic.text({p.centre.x - 200, p.centre.y + 150}, "axis (purple): " + fmt_v(rel.axis_in_global) + " in C, " + fmt_v(axis_in_A) + " in A", 12,
           kPurple, Anchor::start);
  pic.end_group();

  pic.text({pw, 2 * ph + top + 18}, view.describe("A") + "; faded: the frame before the turn", 11, kGrey,
           Anchor::middle);
  return pic;
}

Picture frames_picture(const std::vector<Triad>& frames, const std::vector<std::string>& parents,
                       const std::string& world, const View& view, const std::string& subtitle, double axis_length) {
  double spread = 0;
  for (const Triad& a : frames) {
    for (const Triad& b : frames) spread = std::max(spread, (a.origin - b.origin).norm());
  }
  const double length = axis_length > 0 ? axis_length : (spread > 0 ? 0.25 * spread : 1.0);
  std::vector<Vec3> pts;
  for (const Triad& t : frames) {
    pts.push_back(t.origin);
    for (int i = 0; i < 3; ++i) pts.push_back(t.origin + 1.25 * length * t.axes.col(i));
  }
  const double w = 760, h = 600;
  Picture pic(w, h, "Frames in " + world);
  pic.text({w / 2, 26}, "Frames in " + world + (subtitle.empty() ? "" : " — " + subtitle), 15, kBlack, Anchor::middle,
           true);
  const Panel panel = fitted(view, pts, 40, 50, w - 80, h - 130);
  pic.begin_group(panel_attributes("frames", panel));
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (parents[i].empty()) continue;
    const auto parent = std::find_if(frames.begin(), frames.end(), [&](const Triad& t) { return t.name == parents[i]; });
    if (parent == frames.end() || (parent->origin - frames[i].origin).norm() < 1e-12) continue;
    pic.begin_group({{"id", "link-" + parents[i] + "-" + frames[i].name}});
    pic.arrow(panel.at(parent->origin), panel.at(frames[i].origin), {kGrey, 1.2, true}, 9);
    pic.end_group();
  }
  draw_triads(pic, panel, frames, length, "frame-");
  // Names, one label per origin: frames that share an origin are listed together ("A, B, C").
  std::map<std::pair<long, long>, std::pair<Point, std::string>> names;
  for (const Triad& t : frames) {
    const Point o = panel.at(t.origin);
    auto& entry = names[label_key(o)];
    entry.first = o;
    entry.second += (entry.second.empty() ? "" : ", ") + t.name;
  }
  for (const auto& [key, entry] : names) {
    pic.text({entry.first.x - 6, entry.first.y + 16}, entry.second, 13, kBlack, Anchor::end, true);
  }
  pic.end_group();
  reference_triad(pic, view, {60, h - 80}, world);
  pic.text({w / 2, h - 18}, view.describe(world) + fmt::format("; axes {} long", fixed(length)), 11, kGrey,
           Anchor::middle);
  return pic;
}

Picture tree_picture(const std::vector<TreeFrame>& frames, const std::string& title) {
  const double row = 150, box_h = 30, char_w = 7.2, label_char_w = 6.4;
  // Each frame's slot width: its box and the label of the edge into it.
  std::map<std::string, std::vector<std::size_t>> children;
  std::vector<std::size_t> roots;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].parent.empty()) {
      roots.push_back(i);
    } else {
      children[frames[i].parent].push_back(i);
    }
  }
  std::vector<double> own(frames.size()), x(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    double widest = static_cast<double>(frames[i].name.size()) * char_w + 30;
    for (const std::string& l : frames[i].edge_lines) {
      widest = std::max(widest, static_cast<double>(l.size()) * label_char_w + 20);
    }
    own[i] = widest;
  }
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < frames.size(); ++i) index[frames[i].name] = i;
  // Subtree widths, then positions: children side by side, a parent centred over them.
  std::vector<double> span(frames.size());
  for (std::size_t k = frames.size(); k-- > 0;) {
    double sum = 0;
    for (std::size_t c : children[frames[k].name]) sum += span[c];
    span[k] = std::max(own[k], sum);
  }
  const auto place = [&](auto&& self, std::size_t i, double left) -> void {
    x[i] = left + span[i] / 2;
    double sum = 0;
    for (std::size_t c : children[frames[i].name]) sum += span[c];
    double l = left + (span[i] - sum) / 2;
    for (std::size_t c : children[frames[i].name]) {
      self(self, c, l);
      l += span[c];
    }
  };
  double left = 20;
  for (std::size_t r : roots) {
    place(place, r, left);
    left += span[r];
  }
  int deepest = 0;
  for (const TreeFrame& f : frames) deepest = std::max(deepest, f.depth);
  const double w = std::max({left + 20, 360.0, static_cast<double>(title.size()) * 9.0 + 40}), h = 80 + deepest * row + box_h + 40;
  Picture pic(w, h, title);
  pic.text({w / 2, 26}, title, 15, kBlack, Anchor::middle, true);
  const auto y_of = [&](int depth) { return 60 + depth * row; };
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].parent.empty()) continue;
    const std::size_t p = index.at(frames[i].parent);
    const Point from{x[p], y_of(frames[p].depth) + box_h}, to{x[i], y_of(frames[i].depth)};
    pic.begin_group({{"id", "edge-" + frames[p].name + "-" + frames[i].name}});
    pic.arrow(from, to, {frames[i].moving ? kOrange : kBlack, 1.6, frames[i].moving}, 10);
    // The label sits above the child's box, on a white ground over the arrow, inside the child's slot.
    const auto lines = static_cast<double>(frames[i].edge_lines.size());
    const double ly = to.y - 14 - 13 * lines;
    double widest = 0;
    for (const std::string& l : frames[i].edge_lines) widest = std::max(widest, static_cast<double>(l.size()) * 6.1);
    if (lines > 0) {
      pic.polygon({{to.x - widest / 2 - 3, ly - 1},
                   {to.x + widest / 2 + 3, ly - 1},
                   {to.x + widest / 2 + 3, ly + 13 * lines + 2},
                   {to.x - widest / 2 - 3, ly + 13 * lines + 2}},
                  kWhite, 0.85);
    }
    for (std::size_t k = 0; k < frames[i].edge_lines.size(); ++k) {
      pic.text({to.x, ly + 10 + 13 * static_cast<double>(k)}, frames[i].edge_lines[k], 11,
               k == 0 ? (frames[i].moving ? kOrange : kBlack) : kBlack, Anchor::middle);
    }
    pic.end_group();
  }
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const double bw = static_cast<double>(frames[i].name.size()) * char_w + 24, y = y_of(frames[i].depth);
    pic.begin_group({{"id", "frame-" + frames[i].name}});
    pic.polygon({{x[i] - bw / 2, y}, {x[i] + bw / 2, y}, {x[i] + bw / 2, y + box_h}, {x[i] - bw / 2, y + box_h}},
                kWhite);
    pic.polyline({{x[i] - bw / 2, y},
                  {x[i] + bw / 2, y},
                  {x[i] + bw / 2, y + box_h},
                  {x[i] - bw / 2, y + box_h},
                  {x[i] - bw / 2, y}},
                 {kBlack, 2});
    pic.text({x[i], y + box_h / 2 + 5}, frames[i].name, 13, kBlack, Anchor::middle, true);
    pic.end_group();
  }
  return pic;
}

EulerFrames euler_frames(const EulerTurns& turns) {
  EulerFrames out;
  out.frames[0] = Mat3::Identity();
  for (int k = 0; k < 3; ++k) {
    const Vec3 e = Vec3::Unit(turns.axes[static_cast<std::size_t>(k)]);
    const Mat3& before = out.frames[static_cast<std::size_t>(k)];
    // Intrinsic: about the turned frame's own axis (in W: before·e); extrinsic: about W's.
    const Vec3 axis = turns.intrinsic ? Vec3(before * e) : e;
    out.turn_axes[static_cast<std::size_t>(k)] = axis;
    out.frames[static_cast<std::size_t>(k) + 1] = Eigen::AngleAxisd(turns.angles(k), axis).toRotationMatrix() * before;
  }
  return out;
}

Picture euler_picture(const EulerTurns& turns, const View& view) {
  const EulerFrames ef = euler_frames(turns);
  const double pw = 330, ph = 360, top = 44;
  Picture pic(3 * pw, ph + top + (turns.gimbal_lock ? 62 : 34), "Euler angles as three turns");
  const std::string seq = turns.sequence_name;
  pic.text({1.5 * pw, 26},
           fmt::format("{} {} ({}, {}, {}): three turns about {} axes", seq, turns.intrinsic ? "intrinsic" : "extrinsic",
                       angle_text(turns.angles(0), turns.degrees), angle_text(turns.angles(1), turns.degrees),
                       angle_text(turns.angles(2), turns.degrees),
                       turns.intrinsic ? "the turned frame's own" : "the fixed frame W's"),
           15, kBlack, Anchor::middle, true);
  const std::array<std::string, 4> names{"W", "1", "2", "B"};
  for (int k = 0; k < 3; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    const Panel p{view, {k * pw + pw / 2, top + ph / 2 + 14}, 105};
    pic.begin_group(panel_attributes(fmt::format("turn{}", k + 1), p));
    const char axis = kAxisNames[turns.axes[ku]];
    pic.text({p.centre.x, top + 20},
             fmt::format("turn {}: {} about {}{}", k + 1, angle_text(turns.angles(k), turns.degrees),
                         std::string(1, axis), turns.intrinsic ? "_" + names[ku] : " of W"),
             13, kBlack, Anchor::middle, true);
    const bool locked_axis = turns.gimbal_lock && k != 1;
    pic.begin_group({{"id", fmt::format("turn{}-axis", k + 1)}});
    pic.line(p.at(-1.2 * ef.turn_axes[ku]), p.at(1.2 * ef.turn_axes[ku]), {locked_axis ? kPurple : kGrey, 2.4, true});
    pic.end_group();
    draw_turn(pic, p, Vec3::Zero(), ef.turn_axes[ku], perpendicular(ef.turn_axes[ku]), turns.angles(k), 0.5, kOrange);
    draw_triads(pic, p, {Triad{names[ku], ef.frames[ku], Vec3::Zero(), true}, Triad{names[ku + 1], ef.frames[ku + 1]}},
                1.0, fmt::format("turn{}-", k + 1));
    pic.end_group();
  }
  double y = ph + top + 12;
  if (turns.gimbal_lock) {
    const Vec3& a1 = ef.turn_axes[0];
    pic.text({1.5 * pw, y},
             fmt::format("GIMBAL LOCK: the first and third turn axes are parallel (both along ±({}, {}, {}) in W):",
                         fixed(a1.x()), fixed(a1.y()), fixed(a1.z())),
             13, kPurple, Anchor::middle, true);
    y += 18;
    pic.text({1.5 * pw, y}, "only their sum or difference is fixed; going back, the third angle is set to 0", 12, kPurple,
             Anchor::middle);
    y += 16;
  }
  pic.text({1.5 * pw, y + 8}, view.describe("W") + "; faded: the frame before the turn; B: after all three", 11, kGrey,
           Anchor::middle);
  return pic;
}

Picture sphere_path_picture(const std::vector<Vec3>& path, const std::vector<Vec3>& keys, const View& view,
                            const std::string& title, const std::string& subtitle) {
  const double w = 640, h = 600;
  Picture pic(w, h, title);
  pic.text({w / 2, 26}, title, 15, kBlack, Anchor::middle, true);
  pic.text({w / 2, 46}, subtitle, 12, kBlack, Anchor::middle);
  const Panel panel{view, {w / 2, 320}, 220};
  pic.begin_group(panel_attributes("sphere", panel));
  pic.circle(panel.centre, panel.scale, {kGrey, 1.2});
  // The equator and the meridian through W's x, front solid and back dashed.
  const auto great_circle = [&](const Vec3& u, const Vec3& v) {
    std::vector<Point> front, back;
    for (int k = 0; k <= 120; ++k) {
      const double t = 2 * kPi * k / 120;
      const Vec3 q = std::cos(t) * u + std::sin(t) * v;
      (view.depth(q) >= 0 ? front : back).push_back(panel.at(q));
      if (view.depth(q) >= 0 && back.size() > 1) {
        pic.polyline(back, {kGrey, 0.8, true, 0.6});
        back.clear();
      } else if (view.depth(q) < 0 && front.size() > 1) {
        pic.polyline(front, {kGrey, 0.8, false, 0.6});
        front.clear();
      }
    }
    if (front.size() > 1) pic.polyline(front, {kGrey, 0.8, false, 0.6});
    if (back.size() > 1) pic.polyline(back, {kGrey, 0.8, true, 0.6});
  };
  great_circle(Vec3::UnitX(), Vec3::UnitY());
  great_circle(Vec3::UnitX(), Vec3::UnitZ());
  for (int i = 0; i < 3; ++i) {
    pic.arrow(panel.centre, panel.at(1.18 * Vec3::Unit(i)), {axis_colour(i), 1.2, false, 0.7}, 8);
    const Point l = panel.at(1.26 * Vec3::Unit(i));
    pic.text({l.x, l.y + 4}, std::string(1, kAxisNames[i]) + "_W", 11, axis_colour(i), Anchor::middle);
  }
  // The path: runs of the front half solid, of the back half dashed.
  pic.begin_group({{"id", "path"}});
  std::vector<Point> run;
  bool run_front = true;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const bool front = view.depth(path[k]) >= 0;
    if (!run.empty() && front != run_front) {
      run.push_back(panel.at(path[k]));
      pic.polyline(run, {kOrange, run_front ? 3.0 : 2.0, !run_front});
      run.clear();
    }
    run_front = front;
    run.push_back(panel.at(path[k]));
  }
  if (run.size() > 1) pic.polyline(run, {kOrange, run_front ? 3.0 : 2.0, !run_front});
  pic.end_group();
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const Point c = panel.at(keys[k]);
    pic.begin_group({{"id", fmt::format("key{}", k + 1)}});
    pic.circle(c, 5, {kBlack, 1.2}, true, view.depth(keys[k]) >= 0 ? kBlack : kWhite);
    pic.text({c.x + 8, c.y - 8}, fmt::format("{}", k + 1), 12, kBlack, Anchor::start, true);
    pic.end_group();
  }
  pic.end_group();
  pic.text({w / 2, h - 18}, view.describe("W") + "; dashed: behind the sphere", 11, kGrey, Anchor::middle);
  return pic;
}

}  // namespace quatframe::draw

#include "picture.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <quatframe/error.hpp>

namespace quatframe::draw {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180;

/// Text for an SVG attribute or element: first made printable (control characters, NUL and bytes
/// that are not UTF-8 written as \\x1b, \\0, …, which XML 1.0 could not hold even escaped), then
/// XML-escaped.
std::string escaped(const std::string& text) {
  const std::string s = quatframe::detail::printable(text);
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string stroke_attributes(const Stroke& s) {
  std::string out = fmt::format(R"( stroke="{}" stroke-width="{}")", s.colour.hex(), fixed(s.width));
  if (s.dashed) out += fmt::format(R"( stroke-dasharray="{} {}")", fixed(3 * s.width + 2), fixed(2 * s.width + 2));
  if (s.opacity < 1) out += fmt::format(R"( stroke-opacity="{}")", fixed(s.opacity));
  return out;
}

std::string points_attribute(const std::vector<Point>& points) {
  std::string out;
  for (const Point& p : points) {
    if (!out.empty()) out += ' ';
    out += fixed(p.x) + "," + fixed(p.y);
  }
  return out;
}

}  // namespace

std::string Colour::hex() const { return fmt::format("#{:02x}{:02x}{:02x}", r, g, b); }

Colour axis_colour(int axis) {
  switch (axis) {
    case 0: return kRed;
    case 1: return kGreen;
    default: return kBlue;
  }
}

View::View(double azimuth_degrees, double elevation_degrees)
    : azimuth_(azimuth_degrees), elevation_(elevation_degrees) {
  if (!std::isfinite(azimuth_degrees) || !std::isfinite(elevation_degrees)) {
    throw std::invalid_argument("the view's azimuth and elevation must be finite numbers of degrees");
  }
  if (elevation_degrees < -90 || elevation_degrees > 90) {
    throw std::invalid_argument(fmt::format("the view's elevation must be within [-90, 90] degrees, got {}",
                                            elevation_degrees));
  }
  const double az = azimuth_degrees * kDegree, el = elevation_degrees * kDegree;
  toward_viewer_ = Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  right_ = Vec3(-std::sin(az), std::cos(az), 0);
  up_ = toward_viewer_.cross(right_);
}

std::string View::describe(const std::string& world) const {
  const Vec3 d = -toward_viewer_;
  return fmt::format("view from azimuth {}°, elevation {}°: looking along ({}, {}, {}) of {}", fixed(azimuth_),
                     fixed(elevation_), fixed(d.x()), fixed(d.y()), fixed(d.z()), world);
}

Point Panel::at(const Vec3& p) const {
  const Eigen::Vector2d q = view.project(p);
  return {centre.x + scale * q.x(), centre.y - scale * q.y()};
}

std::string fixed(double v) {
  // Every coordinate and number of the SVG passes here: "nan" or "inf" in it is an error instead.
  if (!std::isfinite(v)) {
    throw std::invalid_argument("a coordinate of the picture is not finite: the input's values are too large to draw");
  }
  std::string s = fmt::format("{:.2f}", v);
  if (s == "-0.00") s = "0.00";
  return s;
}

Picture::Picture(double width, double height, std::string title)
    : width_(width), height_(height), title_(std::move(title)) {}

void Picture::line(Point a, Point b, const Stroke& s) { polyline({a, b}, s); }

void Picture::polyline(std::vector<Point> points, const Stroke& s) {
  Shape shape;
  shape.kind = Shape::Kind::polyline;
  shape.points = std::move(points);
  shape.stroke = s;
  shapes_.push_back(std::move(shape));
}

void Picture::polygon(std::vector<Point> points, Colour fill, double opacity) {
  Shape shape;
  shape.kind = Shape::Kind::polygon;
  shape.points = std::move(points);
  shape.filled = true;
  shape.fill = fill;
  shape.stroke.opacity = opacity;
  shapes_.push_back(std::move(shape));
}

void Picture::circle(Point centre, double radius, const Stroke& s, bool filled, Colour fill) {
  Shape shape;
  shape.kind = Shape::Kind::circle;
  shape.points = {centre};
  shape.radius = radius;
  shape.stroke = s;
  shape.filled = filled;
  shape.fill = fill;
  shapes_.push_back(std::move(shape));
}

void Picture::text(Point at, std::string text, double size, Colour colour, Anchor anchor, bool bold) {
  Shape shape;
  shape.kind = Shape::Kind::text;
  shape.points = {at};
  shape.text = std::move(text);
  shape.font_size = size;
  shape.stroke.colour = colour;
  shape.anchor = anchor;
  shape.bold = bold;
  shapes_.push_back(std::move(shape));
}

void Picture::arrow(Point from, Point to, const Stroke& s, double head) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  const double length = std::hypot(dx, dy);
  if (length < 1e-9) return;  // seen end-on: no line, no head
  const double ux = dx / length, uy = dy / length;
  const double h = std::min(head, 0.6 * length), half = 0.4 * h;
  const Point base{to.x - h * ux, to.y - h * uy};
  line(from, base, s);
  polygon({to, {base.x - half * uy, base.y + half * ux}, {base.x + half * uy, base.y - half * ux}}, s.colour,
          s.opacity);
}

void Picture::begin_group(std::vector<std::pair<std::string, std::string>> attributes) {
  Shape shape;
  shape.kind = Shape::Kind::begin_group;
  shape.attributes = std::move(attributes);
  shapes_.push_back(std::move(shape));
  ++open_groups_;
}

void Picture::end_group() {
  if (open_groups_ == 0) throw std::logic_error("Picture::end_group without begin_group");
  --open_groups_;
  Shape shape;
  shape.kind = Shape::Kind::end_group;
  shapes_.push_back(std::move(shape));
}

std::string Picture::svg() const {
  if (open_groups_ != 0) throw std::logic_error("Picture::svg with a group left open");
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"DejaVu Sans, Arial, sans-serif\">\n"
      "<title>{2}</title>\n"
      "<rect width=\"{0}\" height=\"{1}\" fill=\"#ffffff\"/>\n",
      fixed(width_), fixed(height_), escaped(title_));
  int depth = 0;
  for (const Shape& s : shapes_) {
    const std::string indent(static_cast<std::size_t>(depth), ' ');
    switch (s.kind) {
      case Shape::Kind::polyline:
        out += fmt::format("{}<polyline points=\"{}\" fill=\"none\"{} stroke-linecap=\"round\" "
                           "stroke-linejoin=\"round\"/>\n",
                           indent, points_attribute(s.points), stroke_attributes(s.stroke));
        break;
      case Shape::Kind::polygon:
        out += fmt::format("{}<polygon points=\"{}\" fill=\"{}\"{}/>\n", indent, points_attribute(s.points),
                           s.fill.hex(),
                           s.stroke.opacity < 1 ? fmt::format(" fill-opacity=\"{}\"", fixed(s.stroke.opacity)) : "");
        break;
      case Shape::Kind::circle:
        out += fmt::format("{}<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\"{}/>\n", indent, fixed(s.points[0].x),
                           fixed(s.points[0].y), fixed(s.radius), s.filled ? s.fill.hex() : "none",
                           stroke_attributes(s.stroke));
        break;
      case Shape::Kind::text: {
        const char* anchor = s.anchor == Anchor::start ? "start" : s.anchor == Anchor::middle ? "middle" : "end";
        out += fmt::format("{}<text x=\"{}\" y=\"{}\" font-size=\"{}\" fill=\"{}\" text-anchor=\"{}\"{}>{}</text>\n",
                           indent, fixed(s.points[0].x), fixed(s.points[0].y), fixed(s.font_size), s.stroke.colour.hex(),
                           anchor, s.bold ? " font-weight=\"bold\"" : "", escaped(s.text));
        break;
      }
      case Shape::Kind::begin_group: {
        out += indent + "<g";
        for (const auto& [name, value] : s.attributes) out += fmt::format(" {}=\"{}\"", name, escaped(value));
        out += ">\n";
        ++depth;
        break;
      }
      case Shape::Kind::end_group:
        --depth;
        out += std::string(static_cast<std::size_t>(depth), ' ') + "</g>\n";
        break;
    }
  }
  return out + "</svg>\n";
}

std::vector<std::pair<std::string, std::string>> panel_attributes(const std::string& id, const Panel& panel) {
  return {{"id", id},
          {"class", "panel"},
          {"data-azimuth", fixed(panel.view.azimuth_degrees())},
          {"data-elevation", fixed(panel.view.elevation_degrees())},
          {"data-centre-x", fixed(panel.centre.x)},
          {"data-centre-y", fixed(panel.centre.y)},
          {"data-scale", fixed(panel.scale)}};
}

}  // namespace quatframe::draw

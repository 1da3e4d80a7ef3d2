// quatframe draw: the projection of 3-D frames onto a picture, and the picture itself (lines,
// arrows, polygons, circles, text) written as standalone SVG. Outside the header library: the
// tool (`quatframe draw`) and the converter page (web/) use it; nothing here reads or writes a file.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace quatframe::draw {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

struct Colour {
  std::uint8_t r = 0, g = 0, b = 0;
  [[nodiscard]] std::string hex() const;  ///< "#rrggbb"
};

// Axis colours everywhere: x red, y green, z blue.
inline constexpr Colour kRed{214, 39, 40};
inline constexpr Colour kGreen{44, 160, 44};
inline constexpr Colour kBlue{31, 119, 180};
inline constexpr Colour kBlack{0, 0, 0};
inline constexpr Colour kGrey{140, 140, 140};
inline constexpr Colour kOrange{255, 127, 14};
inline constexpr Colour kPurple{148, 103, 189};
inline constexpr Colour kWhite{255, 255, 255};
[[nodiscard]] Colour axis_colour(int axis);  ///< 0 x red, 1 y green, 2 z blue

/// An orthographic view of the picture's world frame W from azimuth `az` (degrees, about W's z,
/// from W's x towards W's y) and elevation `el` (degrees above W's x–y plane, −90 to 90). The
/// viewer sits along `toward_viewer` = (cos el·cos az, cos el·sin az, sin el) and looks along its
/// negative; `right` = (−sin az, cos az, 0) is the picture's rightward direction and
/// `up` = toward_viewer × right its upward one (W's z points up unless el = ±90°).
class View {
 public:
  /// Throws std::invalid_argument for a non-finite angle or an elevation outside [−90, 90].
  View(double azimuth_degrees, double elevation_degrees);

  [[nodiscard]] double azimuth_degrees() const { return azimuth_; }
  [[nodiscard]] double elevation_degrees() const { return elevation_; }
  [[nodiscard]] const Vec3& right() const { return right_; }
  [[nodiscard]] const Vec3& up() const { return up_; }
  [[nodiscard]] const Vec3& toward_viewer() const { return toward_viewer_; }

  /// (p·right, p·up): where p lands on the picture plane, y upward.
  [[nodiscard]] Eigen::Vector2d project(const Vec3& p) const { return {p.dot(right_), p.dot(up_)}; }
  /// p·toward_viewer: larger is nearer the viewer (drawn later).
  [[nodiscard]] double depth(const Vec3& p) const { return p.dot(toward_viewer_); }
  /// "view from azimuth 35°, elevation 25°: looking along (-0.74, -0.52, -0.42) of W"
  [[nodiscard]] std::string describe(const std::string& world) const;

 private:
  double azimuth_, elevation_;
  Vec3 right_, up_, toward_viewer_;
};

/// A point of the picture, in pixels: x rightward, y downward (SVG's and cairo's convention).
struct Point {
  double x = 0, y = 0;
};

/// One 3-D drawing area of a picture: W's point p lands at
/// (centre.x + scale·(p·right), centre.y − scale·(p·up)).
struct Panel {
  View view;
  Point centre;
  double scale = 1;
  [[nodiscard]] Point at(const Vec3& p) const;
};

struct Stroke {
  Colour colour = kBlack;
  double width = 1.5;
  bool dashed = false;
  double opacity = 1;
};

enum class Anchor { start, middle, end };

/// A drawing element; a group brackets elements (begin/end) and carries attributes (an id, data-*).
struct Shape {
  enum class Kind { polyline, polygon, circle, text, begin_group, end_group };
  Kind kind = Kind::polyline;
  std::vector<Point> points;  ///< polyline/polygon vertices; circle centre; text anchor point
  Stroke stroke;
  bool filled = false;  ///< polygon/circle: filled with `fill`
  Colour fill = kWhite;
  double radius = 0;
  std::string text;
  double font_size = 12;
  Anchor anchor = Anchor::start;
  bool bold = false;
  std::vector<std::pair<std::string, std::string>> attributes;  ///< groups: (name, value)
};

/// A picture of a fixed size on a white background. Numbers are written with two decimals, so
/// the same picture gives the same bytes.
class Picture {
 public:
  Picture(double width, double height, std::string title);

  void line(Point a, Point b, const Stroke& s);
  void polyline(std::vector<Point> points, const Stroke& s);
  void polygon(std::vector<Point> points, Colour fill, double opacity = 1);
  void circle(Point centre, double radius, const Stroke& s, bool filled = false, Colour fill = kWhite);
  void text(Point at, std::string text, double size, Colour colour, Anchor anchor = Anchor::start, bool bold = false);
  /// A line from `from` to `to` ending in a filled head `head` pixels long at `to`.
  void arrow(Point from, Point to, const Stroke& s, double head = 10);
  void begin_group(std::vector<std::pair<std::string, std::string>> attributes);
  void end_group();

  [[nodiscard]] double width() const { return width_; }
  [[nodiscard]] double height() const { return height_; }
  [[nodiscard]] const std::string& title() const { return title_; }
  [[nodiscard]] const std::vector<Shape>& shapes() const { return shapes_; }

  /// The picture as a standalone SVG 1.1 document (no external resources, UTF-8).
  [[nodiscard]] std::string svg() const;

 private:
  double width_, height_;
  std::string title_;
  std::vector<Shape> shapes_;
  int open_groups_ = 0;
};

/// The attributes that publish a panel's mapping in the SVG (data-azimuth, data-elevation,
/// data-centre-x, data-centre-y, data-scale), so that a test or a reader can find where a point
/// of W is drawn.
[[nodiscard]] std::vector<std::pair<std::string, std::string>> panel_attributes(const std::string& id,
                                                                                const Panel& panel);

/// Two decimals, "-0.00" written "0.00": the picture's one number format. Not finite:
/// std::invalid_argument (a picture never holds "nan" or "inf").
[[nodiscard]] std::string fixed(double v);

}  // namespace quatframe::draw

#include "png.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>

#include <cairo.h>

namespace quatframe::draw {
namespace {

void set_colour(cairo_t* cr, Colour c, double opacity) {
  cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, opacity);
}

void trace(cairo_t* cr, const std::vector<Point>& points) {
  cairo_new_path(cr);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i == 0) {
      cairo_move_to(cr, points[i].x, points[i].y);
    } else {
      cairo_line_to(cr, points[i].x, points[i].y);
    }
  }
}

void stroke(cairo_t* cr, const Stroke& s) {
  set_colour(cr, s.colour, s.opacity);
  cairo_set_line_width(cr, s.width);
  if (s.dashed) {
    const double dashes[] = {3 * s.width + 2, 2 * s.width + 2};  // as the SVG's stroke-dasharray
    cairo_set_dash(cr, dashes, 2, 0);
  } else {
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  cairo_stroke(cr);
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

std::string png_bytes(const Picture& picture) {
  const int w = static_cast<int>(std::ceil(picture.width())), h = static_cast<int>(std::ceil(picture.height()));
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h), &cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> context(cairo_create(surface.get()), &cairo_destroy);
  cairo_t* cr = context.get();
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("cairo: ") + cairo_status_to_string(cairo_status(cr)));
  }
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const Shape& s : picture.shapes()) {
    switch (s.kind) {
      case Shape::Kind::polyline:
        trace(cr, s.points);
        stroke(cr, s.stroke);
        break;
      case Shape::Kind::polygon:
        trace(cr, s.points);
        cairo_close_path(cr);
        set_colour(cr, s.fill, s.stroke.opacity);
        cairo_fill(cr);
        break;
      case Shape::Kind::circle:
        cairo_new_path(cr);
        cairo_arc(cr, s.points[0].x, s.points[0].y, s.radius, 0, 2 * 3.14159265358979323846);
        if (s.filled) {
          set_colour(cr, s.fill, 1);
          cairo_fill_preserve(cr);
        }
        stroke(cr, s.stroke);
        break;
      case Shape::Kind::text: {
        cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                               s.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
        cairo_set_font_size(cr, s.font_size);
        cairo_text_extents_t extents;
        cairo_text_extents(cr, s.text.c_str(), &extents);
        const double shift = s.anchor == Anchor::start ? 0 : s.anchor == Anchor::middle ? extents.x_advance / 2
                                                                                         : extents.x_advance;
        cairo_move_to(cr, s.points[0].x - shift, s.points[0].y);
        set_colour(cr, s.stroke.colour, 1);
        cairo_show_text(cr, s.text.c_str());
        break;
      }
      case Shape::Kind::begin_group:
      case Shape::Kind::end_group: break;
    }
  }
  cairo_surface_flush(surface.get());
  std::string bytes;
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface.get(), append, &bytes);
  if (status != CAIRO_STATUS_SUCCESS) throw std::runtime_error(std::string("cairo: ") + cairo_status_to_string(status));
  return bytes;
}

}  // namespace quatframe::draw

#include "convert.hpp"

#include <cmath>
#include <istream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <quatframe/quatframe.hpp>

namespace quatframe::tool {
namespace {

constexpr long double kPi = 3.141592653589793238462643383279502884L;

template <typename T>
T to_radians(const ConvertOptions& o, T a) {
  return o.degrees ? a * (T(kPi) / T(180)) : a;
}
template <typename T>
T from_radians(const ConvertOptions& o, T a) {
  return o.degrees ? a * (T(180) / T(kPi)) : a;
}

std::size_t value_count(Format f) {
  switch (f) {
    case Format::quat:
      return 4;
    case Format::matrix:
      return 9;
    case Format::axis_angle:
      return 4;
    case Format::rotvec:
      return 3;
    case Format::euler:
    case Format::mrp:
    case Format::gibbs:
      return 3;
  }
  return 0;
}

const char* value_names(Format f) {
  switch (f) {
    case Format::quat:
      return "quat (w x y z)";
    case Format::matrix:
      return "matrix (9 entries, row by row)";
    case Format::axis_angle:
      return "axis-angle (ax ay az angle)";
    case Format::rotvec:
      return "rotvec (rx ry rz)";
    case Format::euler:
      return "euler (3 angles in the order applied)";
    case Format::mrp:
      return "mrp (3 modified Rodrigues parameters)";
    case Format::gibbs:
      return "gibbs (3 Gibbs vector components)";
  }
  return "";
}

/// ^A_B q from the input values, validated by the library.
template <typename T>
Quaternion<T> read_rotation(const ConvertOptions& o, const std::vector<Real>& values) {
  using Q = Quaternion<T>;
  using V = Vector3<T>;
  using M = Matrix3<T>;
  const auto v = [&](std::size_t i) { return static_cast<T>(values[i]); };
  if (values.size() != value_count(o.from)) {
    throw InputError(
        fmt::format("expected {} values for {}, got {}", value_count(o.from), value_names(o.from), values.size()));
  }
  switch (o.from) {
    case Format::quat: {
      const Q written = o.scalar_last ? Q(v(3), v(0), v(1), v(2)) : Q(v(0), v(1), v(2), v(3));
      check_unit_quaternion(written, static_cast<T>(o.tolerance));
      const Q q = written.normalized();
      return o.active ? frame_from_active(q) : q;
    }
    case Format::matrix: {
      M m;
      m << v(0), v(1), v(2), v(3), v(4), v(5), v(6), v(7), v(8);
      return quaternion_from_matrix(m, static_cast<T>(o.tolerance));
    }
    case Format::axis_angle:
      return quaternion_from_axis_angle(V(v(0), v(1), v(2)), to_radians(o, v(3)), static_cast<T>(o.tolerance));
    case Format::rotvec:
      return quaternion_from_rotation_vector(V(to_radians(o, v(0)), to_radians(o, v(1)), to_radians(o, v(2))));
    case Format::euler:
      return quaternion_from_euler(V(to_radians(o, v(0)), to_radians(o, v(1)), to_radians(o, v(2))), *o.sequence,
                                   *o.frame);
    case Format::mrp:
      return quaternion_from_mrp(V(v(0), v(1), v(2)));
    case Format::gibbs:
      return quaternion_from_gibbs(V(v(0), v(1), v(2)));
  }
  throw InputError("unknown input format");
}

template <typename T>
std::vector<double> doubles(std::initializer_list<T> values) {
  std::vector<double> out;
  for (T v : values) out.push_back(json_number(static_cast<Real>(v)));
  return out;
}

template <typename T>
void append_line(std::string& out, std::initializer_list<T> values) {
  bool first = true;
  for (T v : values) {
    if (!first) out += ' ';
    first = false;
    append_number(out, static_cast<Real>(v));
  }
}

/// Appends the output line for ^A_B q (no newline) to `out`.
template <typename T>
void write_rotation(const ConvertOptions& o, const Quaternion<T>& q_in, std::string& out) {
  using Q = Quaternion<T>;
  using V = Vector3<T>;
  using M = Matrix3<T>;
  const Q q = canonical(q_in);
  switch (o.to) {
    case Format::quat: {
      const Q written = o.active ? canonical(active_from_frame(q)) : q;
      const Vector4<T> c = o.scalar_last ? to_scalar_last(written) : written.wxyz();
      if (o.json) {
        nlohmann::json j{{"quat", doubles({c(0), c(1), c(2), c(3)})}};
        if (o.active || o.scalar_last) {  // say so whenever it is not the default (w x y z, frame rotation)
          j["order"] = o.scalar_last ? "xyzw" : "wxyz";
          j["active"] = o.active;
        }
        out += j.dump();
        return;
      }

      append_line(out, {c(0), c(1), c(2), c(3)});
      return;
    }
    case Format::matrix: {
      const M m = matrix_from_quaternion(q);
      if (o.json) {
        out += nlohmann::json{{"matrix",
                               {doubles({m(0, 0), m(0, 1), m(0, 2)}), doubles({m(1, 0), m(1, 1), m(1, 2)}),
                                doubles({m(2, 0), m(2, 1), m(2, 2)})}}}
            .dump();
        return;
      }
      append_line(out, {m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)});
      return;
    }
    case Format::axis_angle: {
      const AxisAngle<T> aa = axis_angle_from_quaternion(q);
      const T angle = from_radians(o, aa.angle);
      if (o.json) {
        out += nlohmann::json{
            {"axis_angle",
             {{"axis", doubles({aa.axis.x(), aa.axis.y(), aa.axis.z()})}, {"angle", doubles({angle})[0]}}}}
            .dump();
        return;
      }
      append_line(out, {aa.axis.x(), aa.axis.y(), aa.axis.z(), angle});
      return;
    }
    case Format::rotvec: {
      const V r = rotation_vector_from_quaternion(q);
      const T x = from_radians(o, r.x()), y = from_radians(o, r.y()), z = from_radians(o, r.z());
      if (o.json) {
        out += nlohmann::json{{"rotvec", doubles({x, y, z})}}.dump();
        return;
      }
      append_line(out, {x, y, z});
      return;
    }
    case Format::mrp: {
      const V p = mrp_from_quaternion(q);
      if (o.json) {
        out += nlohmann::json{{"mrp", doubles({p.x(), p.y(), p.z()})}}.dump();
        return;
      }
      append_line(out, {p.x(), p.y(), p.z()});
      return;
    }
    case Format::gibbs: {
      const V g = gibbs_from_quaternion(q);
      if (o.json) {
        out += nlohmann::json{{"gibbs", doubles({g.x(), g.y(), g.z()})}}.dump();
        return;
      }
      append_line(out, {g.x(), g.y(), g.z()});
      return;
    }
    case Format::euler: {
      const EulerAngles<T> e = euler_from_quaternion(q, *o.sequence, *o.frame);
      const T a = from_radians(o, e.angles(0)), b = from_radians(o, e.angles(1)), c = from_radians(o, e.angles(2));
      if (o.json) {
        out += nlohmann::json{{"euler",
                               {{"seq", o.sequence->name()},
                                {"intrinsic", *o.frame == EulerFrame::intrinsic},
                                {"angles", doubles({a, b, c})},
                                {"gimbal_lock", e.gimbal_lock}}}}
            .dump();
        return;
      }
      append_line(out, {a, b, c});
      if (e.gimbal_lock) out += "  # gimbal lock: first and third axes coincide, third angle set to 0";
      return;
    }
  }
  throw InputError("unknown output format");
}

void convert_append(const ConvertOptions& options, const std::vector<Real>& values, std::string& out) {
  if (options.fast) {
    write_rotation<double>(options, read_rotation<double>(options, values), out);
  } else {
    write_rotation<Real>(options, read_rotation<Real>(options, values), out);
  }
}

}  // namespace

Format parse_format(const std::string& name, const char* option) {
  if (name == "quat") return Format::quat;
  if (name == "matrix") return Format::matrix;
  if (name == "axis-angle") return Format::axis_angle;
  if (name == "rotvec") return Format::rotvec;
  if (name == "euler") return Format::euler;
  if (name == "mrp") return Format::mrp;
  if (name == "gibbs") return Format::gibbs;
  throw InputError(fmt::format("unknown format '{}' for {}: use quat, matrix, axis-angle, rotvec, euler, mrp or gibbs",
                               name, option));
}

void check_options(const ConvertOptions& o) {
  const bool euler = o.from == Format::euler || o.to == Format::euler;
  if (euler && !o.sequence)
    throw InputError("euler needs --seq, one of xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz");
  if (euler && !o.frame) throw InputError("euler needs exactly one of --intrinsic or --extrinsic");
  if (!euler && (o.sequence || o.frame)) throw InputError("--seq, --intrinsic and --extrinsic apply only to euler");
  const bool quat = o.from == Format::quat || o.to == Format::quat;
  if (!quat && (o.active || o.scalar_last)) throw InputError("--active, --scalar-last and --jpl apply only to quat");
  if (!(o.tolerance > 0) || !std::isfinite(o.tolerance)) throw InputError("--tolerance must be a positive number");
}

std::string convert_one(const ConvertOptions& options, const std::vector<Real>& values) {
  std::string out;
  convert_append(options, values, out);
  return out;
}

std::size_t convert_stream(const ConvertOptions& options, std::istream& in, std::FILE* out) {
  std::vector<Real> values;  // reused line after line
  return stream_lines(
      in, out,
      [&](std::string_view line, std::string& text) {
        parse_numbers_into(line, values);
        convert_append(options, values, text);
      },
      StreamErrors{options.keep_going, options.json});
}

}  // namespace quatframe::tool

#include "rotation_io.hpp"

#include <cmath>

#include <fmt/format.h>
#include <quatframe/quatframe.hpp>

namespace quatframe::tool {
namespace {

constexpr long double kPi = 3.141592653589793238462643383279502884L;

template <typename T>
T to_radians(const Numeric& o, T a) {
  return o.degrees ? a * (T(kPi) / T(180)) : a;
}
template <typename T>
T from_radians(const Numeric& o, T a) {
  return o.degrees ? a * (T(180) / T(kPi)) : a;
}

bool is_rpy(const Side& s) { return s.sequence_name == "rpy"; }

/// The quaternion's numbers in the side's order and direction.
template <typename T>
Vector4<T> written_quaternion(const Convention& c, const Quaternion<T>& q_A_B) {
  const Quaternion<T> q = c.active || c.jpl ? canonical(active_from_frame(q_A_B)) : canonical(q_A_B);
  return c.scalar_last || c.jpl ? to_scalar_last(q) : q.wxyz();
}

/// ^A_B q from four numbers in the side's order and direction, checked (or, with --normalize,
/// only required non-zero) and normalised.
template <typename T>
Quaternion<T> read_quaternion(const Convention& c, const Numeric& o, const T* v) {
  const bool last = c.scalar_last || c.jpl;
  const Quaternion<T> written = last ? Quaternion<T>(v[3], v[0], v[1], v[2]) : Quaternion<T>(v[0], v[1], v[2], v[3]);
  if (o.normalize) {
    if (written.norm() == T(0)) check_unit_quaternion(written, T(o.tolerance));  // throws zero_norm
  } else {
    check_unit_quaternion(written, T(o.tolerance));
  }
  const Quaternion<T> q = written.normalized();
  // Finite numbers whose norm overflows T must not come out as (0, 0, 0, 0) or NaN: an error
  // (failure_message says the values are finite but too large).
  using std::abs;
  if (!(abs(q.squared_norm() - T(1)) <= T(1e-6))) {
    throw Error(ErrorCode::non_finite, "quaternion's norm overflows: it cannot be normalised");
  }
  return c.active || c.jpl ? frame_from_active(q) : q;
}

/// ^A_B q from the side's matrix (active: its transpose), orthonormal to the tolerance or, with
/// --project, the nearest rotation to any matrix of positive determinant.
template <typename T>
Quaternion<T> read_matrix(const Convention& c, const Numeric& o, const Matrix3<T>& written) {
  const Matrix3<T> m = c.matrix_active ? Matrix3<T>(written.transpose()) : written;
  if (o.project) return quaternion_from_matrix_projected(m);
  if (rotation_matrix_problem(m, T(o.tolerance)) == ErrorCode::not_orthonormal) {
    const T deviation = (m.transpose() * m - Matrix3<T>::Identity()).cwiseAbs().maxCoeff();
    throw Error(ErrorCode::not_orthonormal,
                fmt::format("matrix is not orthonormal: max|MᵀM − I| = {} (tolerance {}); --project takes the "
                            "nearest rotation",
                            number(Real(deviation)), number(Real(o.tolerance))));
  }
  return quaternion_from_matrix(m, T(o.tolerance));
}

template <typename T>
Matrix3<T> written_matrix(const Convention& c, const Quaternion<T>& q_A_B) {
  const Matrix3<T> m = matrix_from_quaternion(q_A_B);
  return c.matrix_active ? Matrix3<T>(m.transpose()) : m;
}

template <typename T>
nlohmann::json array(std::initializer_list<T> values) {
  nlohmann::json a = nlohmann::json::array();
  for (T v : values) a.push_back(json_number(static_cast<Real>(v)));
  return a;
}

template <typename T>
nlohmann::json rows(const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& m) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index k = 0; k < m.cols(); ++k) row.push_back(json_number(static_cast<Real>(m(r, k))));
    a.push_back(row);
  }
  return a;
}

void add_convention(nlohmann::json& j, const Convention& c, bool quaternion) {
  if (c.name != "frame" && c.name != "custom") j["convention"] = c.name;
  if (quaternion && (c.active || c.scalar_last || c.jpl)) {
    j["order"] = c.scalar_last || c.jpl ? "xyzw" : "wxyz";
    j["active"] = c.active;
    if (c.jpl) j["jpl"] = true;
  }
}

const char* axis_letter(int axis) { return axis == 0 ? "x" : axis == 1 ? "y" : "z"; }

}  // namespace

Format parse_format(const std::string& name, const char* option) {
  if (name == "quat") return Format::quat;
  if (name == "matrix") return Format::matrix;
  if (name == "axis-angle") return Format::axis_angle;
  if (name == "rotvec") return Format::rotvec;
  if (name == "euler") return Format::euler;
  if (name == "mrp") return Format::mrp;
  if (name == "gibbs") return Format::gibbs;
  if (name == "matrix4") return Format::matrix4;
  if (name == "xyz-quat") return Format::xyz_quat;
  if (name == "xyz-ypr") return Format::xyz_ypr;
  throw UsageError(fmt::format("unknown format {} for {}: use quat, matrix, axis-angle, rotvec, euler, mrp, gibbs, "
                               "matrix4, xyz-quat or xyz-ypr",
                               quote_word(name), option));
}

bool has_translation(Format f) { return f == Format::matrix4 || f == Format::xyz_quat || f == Format::xyz_ypr; }

Convention parse_convention(const std::string& name, const char* option) {
  Convention c;
  c.name = name;
  if (name == "frame") return c;
  if (name == "ros" || name == "scipy") {
    c.scalar_last = c.active = c.matrix_active = true;
    return c;
  }
  if (name == "eigen") {
    c.active = c.matrix_active = true;
    return c;
  }
  if (name == "jpl") {
    c.jpl = true;
    return c;
  }
  throw UsageError(
      fmt::format("unknown convention {} for {}: use frame, ros, scipy, eigen or jpl", quote_word(name), option));
}

void resolve_sequence(Side& side, const std::string& seq, std::optional<EulerFrame> frame, const char* option) {
  side.sequence_name = seq;
  if (seq == "rpy") {
    if (frame == EulerFrame::intrinsic) {
      throw UsageError(fmt::format("{} rpy is roll, pitch, yaw about the fixed axes x, y, z (extrinsic, as ROS): it "
                                   "does not go with --intrinsic",
                                   option));
    }
    side.sequence = EulerSequence::parse("xyz");
    side.frame = EulerFrame::extrinsic;
    return;
  }
  side.sequence = EulerSequence::parse(seq);  // throws Error(unknown_sequence)
  const bool upper = seq.size() == 3 && std::isupper(static_cast<unsigned char>(seq[0])) &&
                     std::isupper(static_cast<unsigned char>(seq[1])) && std::isupper(static_cast<unsigned char>(seq[2]));
  const bool lower = seq.size() == 3 && std::islower(static_cast<unsigned char>(seq[0])) &&
                     std::islower(static_cast<unsigned char>(seq[1])) && std::islower(static_cast<unsigned char>(seq[2]));
  if (!upper && !lower) {
    throw UsageError(fmt::format("{} {}: mixed case; write it lower case with --intrinsic or --extrinsic, or upper "
                                 "case for intrinsic as scipy does",
                                 option, quote_word(seq)));
  }
  if (upper) {
    if (frame == EulerFrame::extrinsic) {
      throw UsageError(fmt::format("{} {} is intrinsic (scipy's upper case) but --extrinsic was given: write {} "
                                   "--extrinsic, or drop --extrinsic",
                                   option, seq, side.sequence->name()));
    }
    side.frame = EulerFrame::intrinsic;
    return;
  }
  if (!frame) {
    throw UsageError(fmt::format("{} {} needs exactly one of --intrinsic or --extrinsic (scipy's lower case means "
                                 "extrinsic, the seed's zyx intrinsic: say which)",
                                 option, seq));
  }
  side.frame = frame;
}

std::size_t value_count(const Side& s) {
  switch (s.format) {
    case Format::quat:
    case Format::axis_angle:
      return 4;
    case Format::matrix:
      return 9;
    case Format::rotvec:
    case Format::euler:
    case Format::mrp:
    case Format::gibbs:
      return 3;
    case Format::matrix4:
      return 16;
    case Format::xyz_quat:
      return 7;
    case Format::xyz_ypr:
      return 6;
  }
  return 0;
}

std::string value_names(const Side& s) {
  const Convention& c = s.convention;
  const char* quat = c.scalar_last || c.jpl ? "x y z w" : "w x y z";
  switch (s.format) {
    case Format::quat:
      return fmt::format("quat ({})", quat);
    case Format::matrix:
      return "matrix (9 entries, row by row)";
    case Format::axis_angle:
      return "axis-angle (ax ay az angle)";
    case Format::rotvec:
      return "rotvec (rx ry rz)";
    case Format::euler:
      return is_rpy(s) ? "euler (roll pitch yaw)" : "euler (3 angles in the order applied)";
    case Format::mrp:
      return "mrp (3 modified Rodrigues parameters)";
    case Format::gibbs:
      return "gibbs (3 Gibbs vector components)";
    case Format::matrix4:
      return "matrix4 (16 entries, row by row)";
    case Format::xyz_quat:
      return fmt::format("xyz-quat (x y z, then {})", c.scalar_last || c.jpl ? "qx qy qz qw" : "qw qx qy qz");
    case Format::xyz_ypr:
      return "xyz-ypr (x y z yaw pitch roll)";
  }
  return "";
}

std::vector<std::string> column_names(const Side& s, bool delimited) {
  const Convention& c = s.convention;
  const bool last = c.scalar_last || c.jpl;
  std::vector<std::string> quat =
      last ? std::vector<std::string>{"qx", "qy", "qz", "qw"} : std::vector<std::string>{"qw", "qx", "qy", "qz"};
  std::vector<std::string> out;
  switch (s.format) {
    case Format::quat:
      return quat;
    case Format::matrix:
      for (int r = 1; r <= 3; ++r)
        for (int k = 1; k <= 3; ++k) out.push_back(fmt::format("m{}{}", r, k));
      return out;
    case Format::axis_angle:
      return {"axis_x", "axis_y", "axis_z", "angle"};
    case Format::rotvec:
      return {"rotvec_x", "rotvec_y", "rotvec_z"};
    case Format::euler: {
      if (is_rpy(s)) {
        out = {"roll", "pitch", "yaw"};
      } else if (s.sequence->name() == "zyx" && s.frame == EulerFrame::intrinsic) {
        out = {"yaw", "pitch", "roll"};
      } else {
        for (int i = 0; i < 3; ++i) out.push_back(fmt::format("angle{}_{}", i + 1, axis_letter(s.sequence->axis(i))));
      }
      if (delimited) out.emplace_back("gimbal_lock");
      return out;
    }
    case Format::mrp:
      return {"mrp_x", "mrp_y", "mrp_z"};
    case Format::gibbs:
      return {"gibbs_x", "gibbs_y", "gibbs_z"};
    case Format::matrix4:
      for (int r = 1; r <= 4; ++r)
        for (int k = 1; k <= 4; ++k) out.push_back(fmt::format("h{}{}", r, k));
      return out;
    case Format::xyz_quat:
      out = {"x", "y", "z"};
      out.insert(out.end(), quat.begin(), quat.end());
      return out;
    case Format::xyz_ypr:
      return {"x", "y", "z", "yaw", "pitch", "roll"};
  }
  return out;
}

template <typename T>
Pose<T> read_pose(const Side& s, const Numeric& o, const Real* values, std::size_t n) {
  using V = Vector3<T>;
  using M = Matrix3<T>;
  if (n != value_count(s)) {
    throw InputError(fmt::format("expected {} values for {}, got {}", value_count(s), value_names(s), n));
  }
  T v[16];
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<T>(values[i]);
  Pose<T> p;
  const Convention& c = s.convention;
  switch (s.format) {
    case Format::quat:
      p.q_A_B = read_quaternion(c, o, v);
      return p;
    case Format::matrix: {
      M m;
      m << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
      p.q_A_B = read_matrix(c, o, m);
      return p;
    }
    case Format::axis_angle: {
      V axis(v[0], v[1], v[2]);
      // Scaled by the largest component first: (1e308, 1e308, 0) has a norm beyond double.
      const T largest = axis.cwiseAbs().maxCoeff();
      if (o.normalize && largest > T(0)) axis = V(axis / largest).normalized();
      p.q_A_B = quaternion_from_axis_angle(axis, to_radians(o, v[3]), T(o.tolerance));
      return p;
    }
    case Format::rotvec:
      p.q_A_B = quaternion_from_rotation_vector(V(to_radians(o, v[0]), to_radians(o, v[1]), to_radians(o, v[2])));
      return p;
    case Format::euler:
      p.q_A_B = quaternion_from_euler(V(to_radians(o, v[0]), to_radians(o, v[1]), to_radians(o, v[2])), *s.sequence,
                                      *s.frame);
      return p;
    case Format::mrp:
      p.q_A_B = quaternion_from_mrp(V(v[0], v[1], v[2]));
      return p;
    case Format::gibbs:
      p.q_A_B = quaternion_from_gibbs(V(v[0], v[1], v[2]));
      return p;
    case Format::matrix4: {
      for (int k = 12; k < 16; ++k) {
        const T want = k == 15 ? T(1) : T(0);
        if (!(std::abs(v[k] - want) <= T(o.tolerance))) {
          throw Error(ErrorCode::not_orthonormal,
                      fmt::format("matrix4's last row is {} {} {} {}, not 0 0 0 1", number(Real(v[12])),
                                  number(Real(v[13])), number(Real(v[14])), number(Real(v[15]))));
        }
      }
      M m;
      m << v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10];
      const V t(v[3], v[7], v[11]);
      detail::require_finite("matrix4 translation", t(0), t(1), t(2));
      p.q_A_B = read_matrix(c, o, m);
      // Active: the matrix carries B coordinates to A, so t is B's origin in A. Frame: it carries
      // A coordinates to B, so t is A's origin in B: B's origin in A is −Mᵀ·t.
      p.origin_B_in_A = c.matrix_active ? t : V(-(matrix_from_quaternion(p.q_A_B).transpose() * t));
      p.has_translation = true;
      return p;
    }
    case Format::xyz_quat:
      detail::require_finite("translation", v[0], v[1], v[2]);
      p.q_A_B = read_quaternion(c, o, v + 3);
      p.origin_B_in_A = V(v[0], v[1], v[2]);
      p.has_translation = true;
      return p;
    case Format::xyz_ypr:
      detail::require_finite("translation", v[0], v[1], v[2]);
      p.q_A_B = quaternion_from_euler(V(to_radians(o, v[3]), to_radians(o, v[4]), to_radians(o, v[5])),
                                      EulerSequence::zyx(), EulerFrame::intrinsic);
      p.origin_B_in_A = V(v[0], v[1], v[2]);
      p.has_translation = true;
      return p;
  }
  throw InputError("unknown input format");
}

template <typename T>
void write_pose(const Side& s, const Numeric& o, const Pose<T>& pose, bool json, Record& r) {
  using V = Vector3<T>;
  const Convention& c = s.convention;
  const Quaternion<T> q = canonical(pose.q_A_B);
  if (!has_translation(s.format) && pose.has_translation && !pose.origin_B_in_A.isZero(0)) {
    throw InputError(fmt::format("the input's translation ({} {} {}) would be lost in {}: write matrix4, xyz-quat or "
                                 "xyz-ypr",
                                 number(Real(pose.origin_B_in_A(0))), number(Real(pose.origin_B_in_A(1))),
                                 number(Real(pose.origin_B_in_A(2))), value_names(s)));
  }
  const V& t = pose.origin_B_in_A;
  switch (s.format) {
    case Format::quat: {
      const Vector4<T> w = written_quaternion(c, q);
      for (int i = 0; i < 4; ++i) r.push(w(i));
      if (json) {
        r.json = {{"quat", array({w(0), w(1), w(2), w(3)})}};
        add_convention(r.json, c, true);
      }
      return;
    }
    case Format::matrix: {
      const Matrix3<T> m = written_matrix(c, q);
      for (int row = 0; row < 3; ++row)
        for (int k = 0; k < 3; ++k) r.push(m(row, k));
      if (json) {
        r.json = {{"matrix", rows<T>(m)}};
        add_convention(r.json, c, false);
      }
      return;
    }
    case Format::axis_angle: {
      const AxisAngle<T> aa = axis_angle_from_quaternion(q);
      const T angle = from_radians(o, aa.angle);
      for (T x : {aa.axis.x(), aa.axis.y(), aa.axis.z(), angle}) r.push(x);
      if (json) r.json = {{"axis_angle", {{"axis", array({aa.axis.x(), aa.axis.y(), aa.axis.z()})}, {"angle", json_number(angle)}}}};
      return;
    }
    case Format::rotvec: {
      const V v = rotation_vector_from_quaternion(q);
      const T x = from_radians(o, v.x()), y = from_radians(o, v.y()), z = from_radians(o, v.z());
      for (T e : {x, y, z}) r.push(e);
      if (json) r.json = {{"rotvec", array({x, y, z})}};
      return;
    }
    case Format::mrp:
    case Format::gibbs: {
      const V v = s.format == Format::mrp ? mrp_from_quaternion(q) : gibbs_from_quaternion(q);
      for (int i = 0; i < 3; ++i) r.push(v(i));
      if (json) r.json = {{s.format == Format::mrp ? "mrp" : "gibbs", array({v.x(), v.y(), v.z()})}};
      return;
    }
    case Format::euler: {
      const EulerAngles<T> e = euler_from_quaternion(q, *s.sequence, *s.frame, T(o.gimbal_tolerance));
      const T a = from_radians(o, e.angles(0)), b = from_radians(o, e.angles(1)), cc = from_radians(o, e.angles(2));
      for (T x : {a, b, cc}) r.push(x);
      r.flag = e.gimbal_lock;
      if (e.third_zeroed) {
        r.comment = "gimbal lock: first and third axes coincide, third angle set to 0";
      } else if (e.gimbal_lock) {
        r.comment = fmt::format("gimbal lock: the middle angle is {} {} from it; first and third are determined "
                                "only together",
                                number(Real(from_radians(o, e.lock_distance))), o.degrees ? "°" : "rad");
      }
      if (json) {
        nlohmann::json inner{{"seq", is_rpy(s) ? std::string("rpy") : s.sequence->name()},
                             {"intrinsic", *s.frame == EulerFrame::intrinsic},
                             {"angles", array({a, b, cc})},
                             {"gimbal_lock", e.gimbal_lock},
                             {"lock_distance", json_number(from_radians(o, e.lock_distance))}};
        r.json = {{"euler", inner}};
      }
      return;
    }
    case Format::matrix4: {
      const Matrix3<T> m = written_matrix(c, q);
      // Active: carries B to A, last column B's origin in A. Frame: carries A to B, last column A's origin in B.
      const V last = c.matrix_active ? t : V(-(matrix_from_quaternion(q) * t));
      Eigen::Matrix<T, 4, 4> h = Eigen::Matrix<T, 4, 4>::Identity();
      h.template topLeftCorner<3, 3>() = m;
      h.template topRightCorner<3, 1>() = last;
      for (int row = 0; row < 4; ++row)
        for (int k = 0; k < 4; ++k) r.push(h(row, k));
      if (json) {
        r.json = {{"matrix4", rows<T>(h)}};
        add_convention(r.json, c, false);
      }
      return;
    }
    case Format::xyz_quat: {
      const Vector4<T> w = written_quaternion(c, q);
      for (T x : {t(0), t(1), t(2), w(0), w(1), w(2), w(3)}) r.push(x);
      if (json) {
        r.json = {{"translation", array({t(0), t(1), t(2)})}, {"quat", array({w(0), w(1), w(2), w(3)})}};
        add_convention(r.json, c, true);
      }
      return;
    }
    case Format::xyz_ypr: {
      const EulerAngles<T> e = euler_from_quaternion(q, EulerSequence::zyx(), EulerFrame::intrinsic, T(o.gimbal_tolerance));
      const T yaw = from_radians(o, e.angles(0)), pitch = from_radians(o, e.angles(1)), roll = from_radians(o, e.angles(2));
      for (T x : {t(0), t(1), t(2), yaw, pitch, roll}) r.push(x);
      if (e.gimbal_lock) r.comment = "gimbal lock: pitch at ±90°, only yaw ± roll is well determined";
      if (json) {
        r.json = {{"translation", array({t(0), t(1), t(2)})},
                  {"yaw_pitch_roll", array({yaw, pitch, roll})},
                  {"gimbal_lock", e.gimbal_lock}};
      }
      return;
    }
  }
  throw InputError("unknown output format");
}

template Pose<double> read_pose<double>(const Side&, const Numeric&, const Real*, std::size_t);
template Pose<Real> read_pose<Real>(const Side&, const Numeric&, const Real*, std::size_t);
template void write_pose<double>(const Side&, const Numeric&, const Pose<double>&, bool, Record&);
template void write_pose<Real>(const Side&, const Numeric&, const Pose<Real>&, bool, Record&);

}  // namespace quatframe::tool

// quatframe against scipy (tests/reference/scipy_reference.json, written by
// make_scipy_reference.py with python3-scipy). scipy describes the active rotation that turns
// A's axes onto B's; see that script for how its values map onto quatframe's.
// Where the two legitimately differ — the sign of a quaternion, the angles chosen at a gimbal
// lock (scipy 1.10 also calls a middle angle within 1e-7 of the lock a lock), the axis sign
// of a half turn — the rotations are compared instead of the numbers.
#include <cmath>
#include <fstream>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "test_helpers.hpp"

namespace {

using quatframe::EulerFrame;
using quatframe::EulerSequence;
using Q = quatframe::Quaternion<double>;
using V = quatframe::Vector3<double>;
using V4 = quatframe::Vector4<double>;
using M = quatframe::Matrix3<double>;
constexpr double eps = std::numeric_limits<double>::epsilon();
const double pi = std::acos(-1.0);

const nlohmann::json& reference() {
  static const nlohmann::json data = [] {
    std::ifstream in(QUATFRAME_REFERENCE_DIR "/scipy_reference.json");
    if (!in) throw std::runtime_error("cannot open " QUATFRAME_REFERENCE_DIR "/scipy_reference.json");
    return nlohmann::json::parse(in);
  }();
  return data;
}

V vec3(const nlohmann::json& j) { return V(j[0].get<double>(), j[1].get<double>(), j[2].get<double>()); }
V4 vec4(const nlohmann::json& j) {
  return V4(j[0].get<double>(), j[1].get<double>(), j[2].get<double>(), j[3].get<double>());
}
M mat3(const nlohmann::json& j) {
  M m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = j[r][c].get<double>();
  return m;
}

TEST(Scipy, ReferenceIsThere) {
  EXPECT_GE(reference()["rotations"].size(), 600u);
  EXPECT_GE(reference()["from_euler"].size(), 400u);
}

TEST(Scipy, QuaternionAndMatrix) {
  for (const auto& c : reference()["rotations"]) {
    const Q q = quatframe::from_scipy_quat(vec4(c["quat"]));
    const M scipy_B_A = mat3(c["matrix"]);
    // scipy's matrix is ^B_A M; quatframe's ^A_B M is its transpose.
    EXPECT_TRUE(qf_test::near_mat(quatframe::matrix_from_quaternion(q), M(scipy_B_A.transpose()), 4 * eps))
        << c["kind"];
    EXPECT_TRUE(qf_test::same_rotation(quatframe::quaternion_from_matrix(M(scipy_B_A.transpose())), q, 4 * eps))
        << c["kind"];
    EXPECT_TRUE(qf_test::near_mat(quatframe::to_scipy_quat(q), vec4(c["quat"]), 0.0));
  }
}

TEST(Scipy, RotationVectorAndMrp) {
  for (const auto& c : reference()["rotations"]) {
    const Q q = quatframe::from_scipy_quat(vec4(c["quat"]));
    const V rv = vec3(c["rotvec"]);
    const V ours = quatframe::rotation_vector_from_quaternion(q);
    if (rv.norm() < pi - 1e-6) {
      EXPECT_LE((ours - rv).norm(), 4 * eps * std::max(1.0, rv.norm())) << c["kind"];
      // relative precision for the tiny turns
      EXPECT_LE((ours - rv).norm(), 4 * eps * rv.norm() + 1e-300) << c["kind"];
    } else {
      // a half turn: +axis and −axis are the same rotation
      EXPECT_TRUE(qf_test::same_rotation(quatframe::quaternion_from_rotation_vector(ours),
                                         quatframe::quaternion_from_rotation_vector(rv), 4 * eps))
          << c["kind"];
    }
    EXPECT_TRUE(qf_test::same_rotation(quatframe::quaternion_from_rotation_vector(rv), q, 4 * eps)) << c["kind"];
    const V mrp = vec3(c["mrp"]);
    const V ours_mrp = quatframe::mrp_from_quaternion(q);
    if (std::abs(q.w()) > 1e-6) {
      EXPECT_LE((ours_mrp - mrp).norm(), 4 * eps * std::max(1e-300, mrp.norm()) + 1e-300) << c["kind"];
    }
    EXPECT_TRUE(qf_test::same_rotation(quatframe::quaternion_from_mrp(mrp), q, 4 * eps)) << c["kind"];
  }
}

bool wrap_equal(double a, double b, double tol) {
  const double d = std::remainder(a - b, 2 * pi);
  return std::abs(d) <= tol;
}

TEST(Scipy, EulerAnglesAllSequences) {
  int compared_as_angles = 0, compared_as_rotations = 0;
  for (const auto& c : reference()["rotations"]) {
    const Q q = quatframe::from_scipy_quat(vec4(c["quat"]));
    for (const auto& [name, angles_json] : c["euler"].items()) {
      const bool intrinsic = std::isupper(static_cast<unsigned char>(name[0])) != 0;
      const auto seq = EulerSequence::parse(name);
      const auto frame = intrinsic ? EulerFrame::intrinsic : EulerFrame::extrinsic;
      const V scipy_angles = vec3(angles_json);
      const auto e = quatframe::euler_from_quaternion(q, seq, frame);
      const double lock_value =
          seq.is_proper() ? (scipy_angles(1) > 1 ? pi : 0.0) : (scipy_angles(1) > 0 ? pi / 2 : -pi / 2);
      const bool near_lock = std::abs(scipy_angles(1) - lock_value) <= 1e-6;
      // The angles quatframe returns always rebuild the rotation.
      EXPECT_TRUE(qf_test::same_rotation(quatframe::quaternion_from_euler(e.angles, seq, frame), q, 8 * eps))
          << c["kind"] << " " << name;
      if (!near_lock && !e.gimbal_lock) {
        ++compared_as_angles;
        // scipy 1.10's as_euler loses precision as the middle angle nears the lock (its error
        // grows like ε/δ, δ the distance to the lock; 4e-11 seen at δ = 1e-6), so the tolerance
        // follows it. quatframe's own precision there is checked against the exact input angles
        // in FromEulerAllSequences.
        const double delta = std::abs(scipy_angles(1) - lock_value);
        const double tol = 1e-12 + 10 * eps / delta;
        EXPECT_NEAR(e.angles(1), scipy_angles(1), tol) << c["kind"] << " " << name;
        EXPECT_TRUE(wrap_equal(e.angles(0), scipy_angles(0), tol))
            << c["kind"] << " " << name << " " << e.angles(0) << " vs " << scipy_angles(0);
        EXPECT_TRUE(wrap_equal(e.angles(2), scipy_angles(2), tol)) << c["kind"] << " " << name;
      } else {
        ++compared_as_rotations;
        // scipy's angles there are its own choice; they must still be the same rotation (to the
        // precision scipy keeps at its 1e-7 lock threshold).
        EXPECT_LE(quatframe::angular_distance(quatframe::quaternion_from_euler(scipy_angles, seq, frame), q), 1e-6)
            << c["kind"] << " " << name;
      }
    }
  }
  EXPECT_GT(compared_as_angles, 10000);
  EXPECT_GT(compared_as_rotations, 100);
}

TEST(Scipy, FromEulerAllSequences) {
  for (const auto& c : reference()["from_euler"]) {
    const auto seq = EulerSequence::parse(c["seq"].get<std::string>());
    const auto frame = c["intrinsic"].get<bool>() ? EulerFrame::intrinsic : EulerFrame::extrinsic;
    const V angles = vec3(c["angles"]);
    const Q want = quatframe::from_scipy_quat(vec4(c["quat"]));
    const Q got = quatframe::quaternion_from_euler(angles, seq, frame);
    EXPECT_TRUE(qf_test::same_rotation(got, want, 4 * eps)) << c["kind"] << " " << c["seq"];
    // And back: at a lock, quatframe's rule (third angle 0); elsewhere the same angles.
    const auto e = quatframe::euler_from_quaternion(got, seq, frame);
    EXPECT_TRUE(qf_test::same_rotation(quatframe::quaternion_from_euler(e.angles, seq, frame), want, 8 * eps));
    if (c["kind"] == "gimbal lock") {
      EXPECT_TRUE(e.gimbal_lock) << c["seq"] << " " << angles.transpose();
      EXPECT_EQ(e.angles(2), 0.0);
    } else {
      // Reported within 1e-7 rad of the lock (scipy's threshold); the angles are kept all the same.
      const double lock_value =
          seq.is_proper() ? (angles(1) > 1 ? pi : 0.0) : (angles(1) > 0 ? pi / 2 : -pi / 2);
      const double delta = std::abs(angles(1) - lock_value);
      if (delta < 0.5e-7 || delta > 2e-7) {
        EXPECT_EQ(e.gimbal_lock, delta <= 1e-7) << c["kind"] << " " << c["seq"] << " " << angles.transpose();
      }
      EXPECT_FALSE(e.third_zeroed) << c["kind"] << " " << c["seq"] << " " << angles.transpose();
      EXPECT_NEAR(e.angles(1), angles(1), 1e-12);
      if (c["kind"] == "random") {
        EXPECT_TRUE(wrap_equal(e.angles(0), angles(0), 1e-12));
        EXPECT_TRUE(wrap_equal(e.angles(2), angles(2), 1e-12));
      }
    }
  }
}

TEST(Scipy, NearlyOrthonormalMatrices) {
  for (const auto& c : reference()["near_orthonormal_matrices"]) {
    const M scipy_B_A = mat3(c["matrix"]);
    const Q ours = quatframe::quaternion_from_matrix(M(scipy_B_A.transpose()));
    const Q theirs = quatframe::from_scipy_quat(vec4(c["quat"]));
    // Both project a matrix 1e-8 off orthonormal; they may differ by that much, not more.
    EXPECT_LE(quatframe::angular_distance(ours, theirs), 1e-7);
  }
}

}  // namespace

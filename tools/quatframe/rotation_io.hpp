// quatframe tool: rotations and rigid transforms read from numbers and written back, in every
// representation and named convention.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <quatframe/euler.hpp>
#include <quatframe/tolerance.hpp>

#include "record.hpp"
#include "text.hpp"

namespace quatframe::tool {

/// What a line of numbers holds. Every form describes frame B relative to frame A.
enum class Format {
  quat,        ///< 4 numbers, order and direction by the convention
  matrix,      ///< 9 numbers, row by row, direction by the convention
  axis_angle,  ///< ax ay az angle: B = A turned by angle about the axis (given in A)
  rotvec,      ///< angle · axis
  euler,       ///< 3 angles in the order applied
  mrp,         ///< tan(θ/4) · axis
  gibbs,       ///< tan(θ/2) · axis
  matrix4,     ///< 16 numbers, row by row: the homogeneous matrix, direction by the convention
  xyz_quat,    ///< x y z (B's origin in A) then the quaternion (static_transform_publisher's order)
  xyz_ypr,     ///< x y z (B's origin in A) then yaw pitch roll (intrinsic zyx, static_transform_publisher's order)
};

/// Parses a format name; throws UsageError naming `option`.
Format parse_format(const std::string& name, const char* option);
bool has_translation(Format f);

/// A named convention: how a quaternion's four numbers and a matrix's nine are meant.
struct Convention {
  std::string name = "frame";
  bool scalar_last = false;     ///< quaternion written x y z w
  bool active = false;          ///< quaternion is the active one (the conjugate of ^A_B q)
  bool jpl = false;             ///< JPL: x y z w with i·j = −k, of ^A_B (the same numbers as active x y z w)
  bool matrix_active = false;   ///< matrix is the active one, (^A_B M)ᵀ: carries B coordinates to A
};

/// frame (the seed's: ^A_B q scalar first, ^A_B M), ros and scipy (active x y z w, active
/// matrix), eigen (active w x y z as Eigen::Quaterniond(w, x, y, z), active matrix), jpl (JPL
/// x y z w, the matrix ^A_B M as JPL's C(q)). Throws UsageError naming `option`.
Convention parse_convention(const std::string& name, const char* option);

/// One side (input or output) of a conversion.
struct Side {
  Format format = Format::quat;
  std::optional<EulerSequence> sequence;
  std::optional<EulerFrame> frame;
  std::string sequence_name;  ///< as given: "rpy" names its columns roll pitch yaw
  Convention convention;
};

/// What every side shares.
struct Numeric {
  Real tolerance = default_tolerance<Real>();
  Real gimbal_tolerance = gimbal_lock_tolerance<double>();  ///< radians
  bool degrees = false;
  bool normalize = false;  ///< accept any non-zero quaternion (and axis), as scipy does
  bool fast = false;       ///< compute in double instead of long double
  bool project = false;    ///< a matrix input becomes its nearest rotation (any det > 0 matrix)
};

/// A rotation ^A_B q with, for the transform forms, B's origin written in A.
template <typename T>
struct Pose {
  Quaternion<T> q_A_B;
  Vector3<T> origin_B_in_A = Vector3<T>::Zero();
  bool has_translation = false;
};

/// How many numbers a side reads, and their names for messages ("quat (x y z w)").
std::size_t value_count(const Side& side);
std::string value_names(const Side& side);

/// The column names of a side's output (and the gimbal-lock flag column for Euler angles).
std::vector<std::string> column_names(const Side& side, bool delimited);

/// Reads n = value_count(side) numbers; throws InputError (count) or quatframe::Error (not a rotation).
template <typename T>
Pose<T> read_pose(const Side& side, const Numeric& numeric, const Real* values, std::size_t n);

/// Writes the pose as the side's format into `record` (JSON too when `json`). A translation
/// that a rotation-only format would drop is an error.
template <typename T>
void write_pose(const Side& side, const Numeric& numeric, const Pose<T>& pose, bool json, Record& record);

/// Resolves --seq for a side: "rpy" (roll pitch yaw, extrinsic xyz as ROS), scipy's upper-case
/// names (intrinsic), lower-case ones with --intrinsic/--extrinsic. Throws UsageError.
void resolve_sequence(Side& side, const std::string& seq, std::optional<EulerFrame> frame, const char* option);

/// A usage problem (exit code 2), found before any input is read.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace quatframe::tool

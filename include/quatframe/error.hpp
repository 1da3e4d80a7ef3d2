// quatframe: the one exception type the library throws, and what went wrong.
#pragma once

#include <stdexcept>
#include <string>

namespace quatframe {

/// What kind of bad input was met. Every throwing function documents which it may raise.
enum class ErrorCode {
  non_finite,        ///< a NaN or an infinity in the input
  zero_norm,         ///< a zero quaternion or zero axis: no direction, no rotation
  not_unit,          ///< a quaternion or axis whose norm is not 1 within the tolerance
  not_orthonormal,   ///< a matrix M with max|MᵀM − I| above the tolerance
  reflection,        ///< an orthonormal matrix with determinant −1: a mirror, not a rotation
  unknown_sequence,  ///< an Euler sequence name that is not one of the 12
  singular,          ///< the rotation has no value in the asked representation (Gibbs at 180°)
  unknown_frame,     ///< a frame name the graph does not hold
  duplicate_frame,   ///< a frame defined twice
  cycle,             ///< frames whose parents lead back to themselves
  disconnected,      ///< two frames in separate trees: no transform joins them
  needs_time,        ///< a lookup through a moving frame without a time
  out_of_range,      ///< a time outside a moving frame's data (no extrapolation asked)
  bad_file,          ///< a frames file that cannot be read or parsed, or has a wrong or unknown key
  too_few,           ///< not enough data: no rotations to average, a zero total weight, one spline key
  bad_weight,        ///< a weight that is negative, NaN or infinite
  not_increasing,    ///< spline key times that are not strictly increasing
  size_mismatch,     ///< batch arrays (Eigen maps) whose numbers of columns or rows differ
};

/// Thrown for bad input. `what()` is one sentence that says what was wrong and its value.
class Error : public std::invalid_argument {
 public:
  Error(ErrorCode code, const std::string& message) : std::invalid_argument(message), code_(code) {}
  [[nodiscard]] ErrorCode code() const noexcept { return code_; }

 private:
  ErrorCode code_;
};

}  // namespace quatframe

// quatframe: the one exception type the library throws, and what went wrong.
#pragma once

#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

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
  bad_frame_name,    ///< a frame name the frame buffer refuses: empty, or starting with '/' (as tf2)
  bad_axes,          ///< axes that cannot serve: a Davenport axis parallel to the middle one, a skew dihedral axis
};

/// Thrown for bad input. `what()` is one sentence that says what was wrong and its value.
class Error : public std::invalid_argument {
 public:
  Error(ErrorCode code, const std::string& message) : std::invalid_argument(message), code_(code) {}
  [[nodiscard]] ErrorCode code() const noexcept { return code_; }

 private:
  ErrorCode code_;
};

/// The enumerator's name, e.g. "not_unit".
[[nodiscard]] constexpr const char* error_name(ErrorCode code) noexcept {
  switch (code) {
    case ErrorCode::non_finite: return "non_finite";
    case ErrorCode::zero_norm: return "zero_norm";
    case ErrorCode::not_unit: return "not_unit";
    case ErrorCode::not_orthonormal: return "not_orthonormal";
    case ErrorCode::reflection: return "reflection";
    case ErrorCode::unknown_sequence: return "unknown_sequence";
    case ErrorCode::singular: return "singular";
    case ErrorCode::unknown_frame: return "unknown_frame";
    case ErrorCode::duplicate_frame: return "duplicate_frame";
    case ErrorCode::cycle: return "cycle";
    case ErrorCode::disconnected: return "disconnected";
    case ErrorCode::needs_time: return "needs_time";
    case ErrorCode::out_of_range: return "out_of_range";
    case ErrorCode::bad_file: return "bad_file";
    case ErrorCode::too_few: return "too_few";
    case ErrorCode::bad_weight: return "bad_weight";
    case ErrorCode::not_increasing: return "not_increasing";
    case ErrorCode::size_mismatch: return "size_mismatch";
    case ErrorCode::bad_frame_name: return "bad_frame_name";
    case ErrorCode::bad_axes: return "bad_axes";
  }
  return "unknown";
}

namespace detail {
/// Every throwing function of the library throws through here: Error(code, message), or, in a
/// build without exceptions (-fno-exceptions), std::abort() — use the try_ forms there, which
/// report the ErrorCode in a Result instead and never get here.
[[noreturn]] inline void raise(ErrorCode code, const std::string& message) {
#if defined(__cpp_exceptions) || defined(__EXCEPTIONS)
  throw Error(code, message);
#else
  (void)code;
  (void)message;
  std::abort();
#endif
}
}  // namespace detail

/// What a non-throwing (try_) form returns: a value, or the ErrorCode the throwing form would
/// have thrown. Allocates nothing; copying it copies the value.
template <typename V>
class Result {
 public:
  Result(V value) noexcept(std::is_nothrow_move_constructible_v<V>)  // NOLINT(google-explicit-constructor)
      : value_(std::move(value)) {}
  Result(ErrorCode error) noexcept : error_(error) {}  // NOLINT(google-explicit-constructor)

  [[nodiscard]] bool has_value() const noexcept { return value_.has_value(); }
  explicit operator bool() const noexcept { return value_.has_value(); }
  /// The error; meaningful only when there is no value.
  [[nodiscard]] ErrorCode error() const noexcept { return error_; }
  /// The value (precondition: has_value()).
  [[nodiscard]] const V& operator*() const noexcept { return *value_; }
  [[nodiscard]] const V* operator->() const noexcept { return &*value_; }
  /// The value, or Error(error()) thrown (std::abort() without exceptions) when there is none.
  [[nodiscard]] const V& value() const {
    if (!value_) detail::raise(error_, std::string("quatframe::Result has no value: ") + error_name(error_));
    return *value_;
  }
  [[nodiscard]] V value_or(V fallback) const { return value_ ? *value_ : std::move(fallback); }

 private:
  std::optional<V> value_;
  ErrorCode error_ = ErrorCode::non_finite;
};

}  // namespace quatframe

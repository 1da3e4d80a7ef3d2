// quatframe: the one exception type the library throws, and what went wrong.
#pragma once

#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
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

namespace detail {
/// `text` made safe to print on a terminal and whole as a C string: control characters (below
/// 0x20, DEL, and the C1 controls U+0080–U+009F written in UTF-8), NUL and bytes that are not
/// valid UTF-8 become `\0`, `\t`, `\n`, `\r` or `\xNN`; everything else, other UTF-8 text
/// included ("°", "√"), is kept. A backslash is kept as it is, so escaping twice changes nothing:
/// a message built from an escaped message stays the same.
[[nodiscard]] inline std::string printable(std::string_view text) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  const auto escape = [&out](unsigned char b) {
    switch (b) {
      case 0: out += "\\0"; return;
      case '\t': out += "\\t"; return;
      case '\n': out += "\\n"; return;
      case '\r': out += "\\r"; return;
      default: out += "\\x"; out += hex[b >> 4]; out += hex[b & 15]; return;
    }
  };
  const auto byte = [&text](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const auto continuation = [&](std::size_t i) { return i < text.size() && (byte(i) & 0xC0) == 0x80; };
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char b = byte(i);
    if (b >= 0x20 && b < 0x7F) {
      out += static_cast<char>(b);
      ++i;
      continue;
    }
    // A well-formed UTF-8 sequence (no overlong forms, no surrogates, at most U+10FFFF) is kept,
    // but for U+0080–U+009F (C2 80 … C2 9F), which terminals may take as control characters.
    std::size_t n = 0;
    if (b >= 0xC2 && b <= 0xDF) n = 2;
    else if (b >= 0xE0 && b <= 0xEF) n = 3;
    else if (b >= 0xF0 && b <= 0xF4) n = 4;
    bool ok = n != 0;
    for (std::size_t k = 1; ok && k < n; ++k) ok = continuation(i + k);
    if (ok && n == 3) {
      const unsigned char b1 = byte(i + 1);
      ok = !(b == 0xE0 && b1 < 0xA0) && !(b == 0xED && b1 >= 0xA0);
    }
    if (ok && n == 4) {
      const unsigned char b1 = byte(i + 1);
      ok = !(b == 0xF0 && b1 < 0x90) && !(b == 0xF4 && b1 >= 0x90);
    }
    if (ok && n == 2 && b == 0xC2 && byte(i + 1) < 0xA0) ok = false;
    if (!ok) {
      escape(b);
      ++i;
      continue;
    }
    out.append(text.substr(i, n));
    i += n;
  }
  return out;
}
}  // namespace detail

/// Thrown for bad input. `what()` is one sentence that says what was wrong and its value; any
/// text from the input in it is escaped by detail::printable (no raw control characters, no NUL).
class Error : public std::invalid_argument {
 public:
  Error(ErrorCode code, const std::string& message)
      : std::invalid_argument(detail::printable(message)), code_(code) {}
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

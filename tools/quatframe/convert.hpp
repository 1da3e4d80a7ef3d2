// quatframe tool: `quatframe convert`, one rotation from one representation to another.
#pragma once

#include <cstdio>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <quatframe/euler.hpp>

#include "text.hpp"

namespace quatframe::tool {

enum class Format { quat, matrix, axis_angle, rotvec, euler, mrp, gibbs };

/// Parses "quat", "matrix", "axis-angle", "rotvec", "euler", "mrp" or "gibbs"; throws InputError
/// naming `option`.
Format parse_format(const std::string& name, const char* option);

struct ConvertOptions {
  Format from = Format::quat;
  Format to = Format::quat;
  std::optional<EulerSequence> sequence;  // required when either side is euler
  std::optional<EulerFrame> frame;        // intrinsic or extrinsic, required with it
  bool degrees = false;                   // angles in and out in degrees
  bool active = false;                    // quaternions are active: they turn A's axes onto B's (the conjugate)
  bool scalar_last = false;               // quaternions are written (x, y, z, w)
  bool json = false;                      // one JSON object per rotation
  bool keep_going = false;                // streaming: mark a bad line and carry on
  bool fast = false;                      // compute in double instead of long double
  Real tolerance = default_tolerance<Real>();
};

/// Checks that the Euler settings are there exactly when a side is euler; throws InputError.
void check_options(const ConvertOptions& options);

/// Converts one rotation given as numbers; returns its line of output (no newline).
/// Throws InputError (value count) or quatframe::Error (not a rotation).
std::string convert_one(const ConvertOptions& options, const std::vector<Real>& values);

/// Streams `in` line by line to `out`: one output line per input line, blank and comment lines
/// passed through, memory constant in the number of lines. A bad line: see stream_lines
/// (stop, or with keep_going mark it and go on). Returns the number of bad lines.
std::size_t convert_stream(const ConvertOptions& options, std::istream& in, std::FILE* out);

}  // namespace quatframe::tool

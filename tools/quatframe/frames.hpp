// quatframe tool: `quatframe frames FILE …`, questions about the frames of a frames file.
#pragma once

#include <cstdio>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <quatframe/euler.hpp>

namespace quatframe::tool {

struct FramesOptions {
  std::string file;
  std::string from, to;                // --from / --to: the transform to ← from
  bool vector = false, point = false;  // --vector / --point given
  std::vector<std::string> numbers;    // their 3 numbers; none: one triple per stdin line
  std::vector<std::string> relative;   // --relative A B
  std::string global;                  // --global G
  std::optional<double> time;          // --time T, for moving frames
  bool extrapolate = false;            // --extrapolate
  EulerSequence sequence = EulerSequence::zyx();
  EulerFrame frame = EulerFrame::intrinsic;  // for printing Euler angles
  bool degrees = false;
  bool json = false;
};

/// Runs the command, writing to `out` and reading triples from `in` when asked to.
/// Throws quatframe::Error / InputError with a one-line message.
void run_frames(const FramesOptions& options, std::istream& in, std::FILE* out);

}  // namespace quatframe::tool

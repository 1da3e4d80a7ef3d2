// The tool fuzzers' choice of one side of a conversion: a format in a named convention, and for
// Euler angles the seed's zyx intrinsic sequence.
#pragma once

#include "rotation_io.hpp"

namespace fuzz {

inline quatframe::tool::Side side(quatframe::tool::Format f, const char* convention = "frame") {
  quatframe::tool::Side s;
  s.format = f;
  s.convention = quatframe::tool::parse_convention(convention, "--convention");
  if (f == quatframe::tool::Format::euler) {
    s.sequence = quatframe::EulerSequence::zyx();
    s.frame = quatframe::EulerFrame::intrinsic;
  }
  return s;
}

}  // namespace fuzz

// quatframe tool: `quatframe slerp`, `quatframe mean` and `quatframe align`.
#pragma once

#include <cstdio>
#include <iosfwd>
#include <string>
#include <vector>

#include <quatframe/tolerance.hpp>

#include "text.hpp"

namespace quatframe::tool {

struct SlerpOptions {
  Real t = 0;                           // the fraction: 0 gives q1, 1 gives q2, outside extrapolates
  std::vector<Real> values;             // w1 x1 y1 z1 w2 x2 y2 z2
  bool json = false;
  Real tolerance = default_tolerance<Real>();
};

/// The rotation a fraction t of the way from q1 to q2 along the shorter arc, as one line of
/// output (no newline). Throws InputError (count) or quatframe::Error (not a unit quaternion).
std::string run_slerp(const SlerpOptions& options);

struct MeanOptions {
  bool json = false;
  bool geodesic = false;  // the Karcher mean instead of the chordal one (keeps every rotation)
  Real tolerance = default_tolerance<Real>();
};

/// Reads `w x y z [weight]` per line of `in` (blank and '#' lines skipped) and writes the mean
/// rotation to `out`. A bad line throws InputError "line N: …" and nothing is written: a mean
/// missing a line would be silently wrong. The chordal mean keeps memory constant.
void run_mean(const MeanOptions& options, std::istream& in, std::FILE* out);

struct AlignOptions {
  bool json = false;
};

/// Reads `xA yA zA xB yB zB [weight]` per line of `in` (one direction seen in frame A and in frame
/// B) and writes ^A_B q, the frame rotation carrying A coordinates to B coordinates that fits them
/// best, and the root of the weighted sum of squared residuals. Errors as run_mean.
void run_align(const AlignOptions& options, std::istream& in, std::FILE* out);

}  // namespace quatframe::tool

// libFuzzer target: the tool's number and line parsing, and one conversion per parsed line.
// Invariants: nothing but InputError or quatframe::Error escapes; every parsed number is finite;
// no output holds NaN or infinity.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "convert.hpp"
#include "text.hpp"

using namespace quatframe::tool;

namespace {
ConvertOptions options(Format from, Format to) {
  ConvertOptions o;
  o.from = from;
  o.to = to;
  if (from == Format::euler || to == Format::euler) {
    o.sequence = quatframe::EulerSequence::zyx();
    o.frame = quatframe::EulerFrame::intrinsic;
  }
  return o;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ConvertOptions choices[] = {
      options(Format::quat, Format::euler),        options(Format::matrix, Format::quat),
      options(Format::axis_angle, Format::matrix), options(Format::rotvec, Format::mrp),
      options(Format::euler, Format::axis_angle),  options(Format::gibbs, Format::rotvec),
      options(Format::mrp, Format::gibbs)};
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line = text.substr(start, end - start);
    try {
      const auto values = parse_numbers(line);
      for (long double v : values) {
        if (!std::isfinite(v)) std::abort();
      }
      for (const ConvertOptions& o : choices) {
        try {
          const std::string out = convert_one(o, values);
          if (out.find("nan") != std::string::npos || out.find("inf") != std::string::npos) std::abort();
        } catch (const InputError&) {
        } catch (const quatframe::Error&) {
        }
      }
    } catch (const InputError&) {
    }
    start = end + 1;
  }
  return 0;
}

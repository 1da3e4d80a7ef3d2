// libFuzzer target: the tool's number and line parsing, and one conversion per parsed line.
// Invariants: nothing but InputError or quatframe::Error escapes; every parsed number is finite;
// no output holds NaN or infinity.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "fuzz_input.hpp"
#include "fuzz_tool.hpp"
#include "record.hpp"
#include "rotation_io.hpp"
#include "text.hpp"

using namespace quatframe::tool;

namespace {
struct Choice {
  Side from, to;
};
using fuzz::side;
Choice options(Format from, Format to, const char* convention = "frame") {
  return {side(from, convention), side(to, convention)};
}
/// One conversion, written as text and as JSON.
std::string convert_one(const Choice& c, const std::vector<long double>& values) {
  const Numeric n;
  Record r;
  write_pose(c.to, n, read_pose<long double>(c.from, n, values.data(), values.size()), true, r);
  std::string out;
  append_record(out, r, Mode::text, ' ');
  return out + r.json.dump();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Choice choices[] = {
      options(Format::quat, Format::euler),           options(Format::matrix, Format::quat),
      options(Format::axis_angle, Format::matrix),    options(Format::rotvec, Format::mrp),
      options(Format::euler, Format::axis_angle),     options(Format::gibbs, Format::rotvec),
      options(Format::mrp, Format::gibbs),            options(Format::matrix4, Format::xyz_ypr, "ros"),
      options(Format::xyz_quat, Format::matrix4, "ros"), options(Format::xyz_ypr, Format::xyz_quat),
      options(Format::matrix4, Format::matrix4)};
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line = text.substr(start, end - start);
    try {
      const auto values = parse_numbers(line);
      for (long double v : values) {
        fuzz::require(std::isfinite(v));
      }
      for (const Choice& o : choices) {
        try {
          const std::string out = convert_one(o, values);
          fuzz::require(out.find("nan") == std::string::npos && out.find("inf") == std::string::npos);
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

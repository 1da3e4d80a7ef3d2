// libFuzzer target: the tool's line reader and its streaming path (LineReader, parse_numbers,
// parse_columns, stream_records), as `quatframe convert` runs them on standard input. The first
// bytes choose the options — the conversion (or squaring every number, which overflows), text,
// delimited or JSON output, --columns (fixed, or a list read from the input), --header,
// --keep-going — and a small --max-line-bytes (1 to 256), so that lines over the limit are
// common; the rest is standard input. Invariants:
// - LineReader hands out exactly the input's lines (less a first BOM, less a '\r' before each
//   '\n'), none over the limit; a longer one is InputError "line N is longer than L bytes" for
//   its N; memory is its one buffer (scripts/fuzz runs this target with -malloc_limit_mb=64);
// - parse_columns gives fields in 1 .. limit + 1, at most kMostColumns, none twice, or InputError;
// - nothing but InputError or quatframe::Error escapes, and every message (what(), each
//   "# error:" marker, each JSON "error") is printable: no byte below 0x20, no DEL, valid UTF-8
//   without C1 controls — what a terminal cannot take for a command;
// - every result is finite: a text result line reads back as finite numbers, a JSON line parses
//   and holds no null.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fuzz_input.hpp"
#include "fuzz_tool.hpp"
#include "record.hpp"
#include "rotation_io.hpp"
#include "stream.hpp"
#include "text.hpp"

using namespace quatframe::tool;
using fuzz::require;

namespace {

/// Valid UTF-8 (no overlong forms, no surrogates, at most U+10FFFF) without C0, DEL or C1
/// controls. Written apart from detail::printable, which it checks.
bool printable(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    if (b < 0x20 || b == 0x7F) return false;
    if (b < 0x80) {
      ++i;
      continue;
    }
    const std::size_t n = b >= 0xC2 && b <= 0xDF ? 2 : b >= 0xE0 && b <= 0xEF ? 3 : b >= 0xF0 && b <= 0xF4 ? 4 : 0;
    if (n == 0 || i + n > s.size()) return false;
    for (std::size_t k = 1; k < n; ++k) {
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return false;
    }
    const auto c = static_cast<unsigned char>(s[i + 1]);
    if ((b == 0xC2 && c < 0xA0) || (b == 0xE0 && c < 0xA0) || (b == 0xED && c >= 0xA0) || (b == 0xF0 && c < 0x90) ||
        (b == 0xF4 && c >= 0x90)) {
      return false;
    }
    i += n;
  }
  return true;
}

using fuzz::side;

struct Conversion {
  Side from, to;
};

/// Checks that LineReader gives the input's lines, as split here, up to the first one over the
/// limit; returns them.
std::vector<std::string_view> check_reader(std::string_view input, std::size_t limit) {
  std::vector<std::string_view> lines;
  std::istringstream in{std::string(input)};
  LineReader reader(in, limit);
  std::size_t start = 0, number = 0;
  while (start < input.size()) {
    const std::size_t stop = std::min(input.find('\n', start), input.size());
    std::string_view want = input.substr(start, stop - start);
    ++number;
    std::string_view got;
    if (want.size() > limit) {
      try {
        (void)reader.next(got);
      } catch (const InputError& e) {
        require(std::string_view(e.what()) ==
                fmt::format("line {} is longer than {} bytes (--max-line-bytes): not a line of numbers", number, limit));
        return lines;
      }
      require(false);
    }
    if (number == 1 && want.substr(0, 3) == "\xEF\xBB\xBF") want.remove_prefix(3);
    if (!want.empty() && want.back() == '\r') want.remove_suffix(1);
    require(reader.next(got) && got == want && reader.line_number() == number);
    lines.push_back(want);
    start = stop + 1;
  }
  std::string_view got;
  require(!reader.next(got));
  return lines;
}

/// Every line a stream wrote: outside JSON, line k answers input line k — the same text for a
/// blank or comment line, else a printable marker or the result; every result finite.
void check_output(std::string_view out, const std::vector<std::string_view>& input, Mode mode, bool columns,
                  bool header) {
  std::size_t start = 0, k = 0;
  while (start < out.size()) {
    const std::size_t stop = std::min(out.find('\n', start), out.size());
    const std::string_view line = out.substr(start, stop - start);
    start = stop + 1;
    const std::size_t index = k++;
    if (mode != Mode::json) {
      require(index < input.size());
      if (index == 0 && header) continue;  // the result columns' names
      if (is_blank_or_comment(input[index])) {
        require(line == input[index]);
        continue;
      }
    }
    if (mode == Mode::json) {
      const nlohmann::json j = nlohmann::json::parse(line);  // throws (and fails) if it is not JSON
      require(j.is_object());
      if (j.contains("error")) require(printable(j["error"].get<std::string>()));
      // The objects are the tool's own, two levels deep at most: a loop over a small stack.
      std::vector<const nlohmann::json*> stack{&j};
      while (!stack.empty()) {
        const nlohmann::json* v = stack.back();
        stack.pop_back();
        require(!v->is_null());
        if (v->is_number_float()) require(std::isfinite(v->get<double>()));
        if (v->is_structured()) {
          for (const auto& item : *v) stack.push_back(&item);
        }
      }
      continue;
    }
    if (line.substr(0, 9) == "# error: ") {
      require(printable(line));
      continue;
    }
    if (mode == Mode::text && !columns && !is_blank_or_comment(line)) {
      for (Real v : parse_numbers(line)) require(std::isfinite(v));  // throws (and fails) for "inf"
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Conversion conversions[] = {
      {side(Format::quat), side(Format::euler)},          {side(Format::matrix), side(Format::quat)},
      {side(Format::axis_angle), side(Format::rotvec)},   {side(Format::gibbs), side(Format::mrp)},
      {side(Format::xyz_quat, "ros"), side(Format::matrix4, "ros")}};
  constexpr std::size_t kSquare = sizeof conversions / sizeof conversions[0];
  fuzz::Bytes bytes{data, size};
  const std::size_t which = bytes.byte() % (kSquare + 1);
  const std::uint8_t flags = bytes.byte();
  const std::size_t limit = 1 + bytes.byte();
  std::string_view input(reinterpret_cast<const char*>(bytes.data), bytes.size);

  StreamOptions o;
  o.max_line_bytes = limit;
  o.mode = flags & 1 ? Mode::json : flags & 2 ? Mode::delimited : Mode::text;
  o.keep_going = (flags & 4) != 0;
  o.header = (flags & 8) != 0;
  if (flags & 16) {
    // --columns from the input's first line (at most 40 bytes of it).
    const std::size_t stop = std::min({input.find('\n'), input.size(), std::size_t(40)});
    const std::string list(input.substr(0, stop));
    input.remove_prefix(std::min(stop + 1, input.size()));
    try {
      o.columns = parse_columns(list, limit);
      require(!o.columns.empty() && o.columns.size() <= kMostColumns);
      std::vector<std::size_t> sorted = o.columns;
      std::sort(sorted.begin(), sorted.end());
      require(sorted.front() >= 1 && sorted.back() <= limit + 1);
      require(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
    } catch (const InputError& e) {
      require(printable(e.what()));
      return 0;
    }
    if (o.mode == Mode::text) o.mode = Mode::delimited;
  }

  const std::vector<std::string_view> lines = check_reader(input, limit);

  const Numeric n;
  const bool json = o.mode == Mode::json;
  const RecordFn record_of = [&](const std::vector<Real>& v, Record& r) {
    if (which == kSquare) {  // overflows for values beyond 1.3e154
      if (v.size() > 16) throw InputError("too many");
      nlohmann::json a = nlohmann::json::array();
      for (Real x : v) {
        r.push(x * x);
        if (json) a.push_back(json_number(x * x));
      }
      if (json) r.json = {{"squares", a}};
      return;
    }
    const Conversion& c = conversions[which];
    write_pose(c.to, n, read_pose<Real>(c.from, n, v.data(), v.size()), json, r);
  };
  const std::vector<std::string> names =
      which == kSquare ? std::vector<std::string>{"a", "b", "c"} : column_names(conversions[which].to, !json);

  char* buffer = nullptr;
  std::size_t length = 0;
  std::FILE* file = open_memstream(&buffer, &length);
  require(file != nullptr);
  {
    Output out(file);
    std::istringstream in{std::string(input)};
    try {
      (void)stream_records(in, out, o, names, record_of);
    } catch (const InputError& e) {
      require(printable(e.what()));
    } catch (const quatframe::Error& e) {
      require(printable(e.what()));
    }
    out.flush();
  }
  std::fclose(file);
  check_output(std::string_view(buffer, length), lines, o.mode, !o.columns.empty(), o.header);
  std::free(buffer);
  return 0;
}

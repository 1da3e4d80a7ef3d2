// quatframe tool: commands that read all of standard input before they answer (mean, align).
#pragma once

#include <iosfwd>
#include <vector>

#include <fmt/format.h>

#include "stream.hpp"

namespace quatframe::tool {

/// Calls `each(numbers)` for every line of `in` that is not blank or a comment; any exception
/// from parsing or from `each` becomes InputError "line N: …" (failure_message). A line longer
/// than `max_line_bytes` is an error (LineReader). Nothing is written before the whole input is
/// read, so a bad line leaves no partial answer.
template <typename F>
void for_each_numbers_line(std::istream& in, std::size_t max_line_bytes, F&& each) {
  LineReader reader(in, max_line_bytes);
  std::string_view line;
  std::vector<Real> numbers;
  while (reader.next(line)) {
    if (is_blank_or_comment(line)) continue;
    try {
      numbers.clear();
      parse_numbers_into(line, numbers);
      each(numbers);
    } catch (const std::exception& e) {
      throw InputError(fmt::format("line {}: {}", reader.line_number(), failure_message(e, numbers)));
    }
  }
}

}  // namespace quatframe::tool

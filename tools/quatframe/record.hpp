// quatframe tool: one result line, and how it is written (plain text, delimited columns, JSON).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "text.hpp"

namespace quatframe::tool {

/// How results are written: numbers separated by spaces with '#' comments (text), fields
/// separated by one delimiter with flags as columns (delimited: CSV, TSV; also whenever
/// --columns is used), or one JSON object per line (JSON Lines).
enum class Mode { text, delimited, json };

/// The result of one line: its numbers (in the order of the command's column names), an
/// optional flag column (the gimbal lock), the text-mode comment that says the same, and the
/// JSON object (filled only in JSON mode).
struct Record {
  /// Rounded to double as they are computed: the output is double's shortest text anyway, and
  /// doubles avoid the x87 80-bit stores and loads of long double in the stream's hot path.
  std::array<double, 16> values{};
  std::size_t count = 0;
  std::optional<bool> flag;
  std::string comment;
  nlohmann::json json;

  void clear() {
    count = 0;
    flag.reset();
    comment.clear();
    if (!json.is_null()) json = nullptr;  // only JSON mode fills it
  }
  void push(Real v) { values[count++] = static_cast<double>(v); }
};

/// Appends the record's fields joined by `delimiter` (text mode: spaces, then "  # comment").
void append_record(std::string& out, const Record& r, Mode mode, char delimiter);

/// The record's fields as separate strings (for --columns, which puts them among the input's).
void record_fields(const Record& r, std::vector<std::string>& fields);

}  // namespace quatframe::tool

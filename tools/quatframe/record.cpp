#include "record.hpp"

namespace quatframe::tool {

void append_record(std::string& out, const Record& r, Mode mode, char delimiter) {
  if (mode == Mode::json) {
    out += r.json.dump();
    return;
  }
  const char sep = mode == Mode::text ? ' ' : delimiter;
  for (std::size_t i = 0; i < r.count; ++i) {
    if (i > 0) out += sep;
    append_number(out, r.values[i]);
  }
  if (mode == Mode::text) {
    if (!r.comment.empty()) out += "  # " + r.comment;
  } else if (r.flag) {
    out += sep;
    out += *r.flag ? "true" : "false";
  }
}

void record_fields(const Record& r, std::vector<std::string>& fields) {
  fields.clear();
  for (std::size_t i = 0; i < r.count; ++i) fields.push_back(number(r.values[i]));
  if (r.flag) fields.emplace_back(*r.flag ? "true" : "false");
}

}  // namespace quatframe::tool

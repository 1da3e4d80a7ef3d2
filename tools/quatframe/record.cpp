#include "record.hpp"

namespace quatframe::tool {

void append_record(std::string& out, const Record& r, Mode mode, char delimiter) {
  if (mode == Mode::json) {
    out += r.json.dump();
    return;
  }
  const char sep = mode == Mode::text ? ' ' : delimiter;
  // The numbers into one stack buffer, then one append (three appends a line cost 3 % of a stream).
  if (r.count > 0) {
    char buf[16 * (kNumberChars + 1)];
    char* p = write_number(buf, buf + kNumberChars, r.values[0]);
    for (std::size_t i = 1; i < r.count; ++i) {
      *p++ = sep;
      p = write_number(p, p + kNumberChars, r.values[i]);
    }
    out.append(buf, static_cast<std::size_t>(p - buf));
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

#include "stream.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <istream>
#include <string_view>

#include <fmt/format.h>
#include <quatframe/error.hpp>

namespace quatframe::tool {

LineReader::LineReader(std::istream& in, std::size_t max_bytes)
    : in_(in), max_(max_bytes), buffer_(new char[max_bytes + 1]) {}

bool LineReader::next(std::string_view& line) {
  // getline stores at most max_ bytes; a line with more sets failbit there, before the '\n' and
  // before the end of the input, and nothing more of it is read.
  in_.getline(buffer_.get(), static_cast<std::streamsize>(max_ + 1));
  if (in_.bad()) throw InputError("reading standard input failed");
  const auto got = static_cast<std::size_t>(in_.gcount());
  if (in_.fail()) {
    if (got == 0 && in_.eof()) return false;
    throw InputError(fmt::format("line {} is longer than {} bytes (--max-line-bytes): not a line of numbers",
                                 number_ + 1, max_));
  }
  // Without eof the '\n' was read (and counted by gcount); with it, the last line had none.
  line = std::string_view(buffer_.get(), in_.eof() ? got : got - 1);
  ++number_;
  if (number_ == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return true;
}

namespace {

/// The input's field separator, decided once from the first line that has fields.
enum class Split { none, comma, tab, space };

Split split_of(std::string_view line) {
  if (line.find(',') != std::string_view::npos) return Split::comma;
  if (line.find('\t') != std::string_view::npos) return Split::tab;
  return Split::space;
}

char delimiter_of(Split s) { return s == Split::comma ? ',' : s == Split::tab ? '\t' : ' '; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

/// Splits at every comma or tab (fields trimmed; empty fields kept), or at runs of spaces.
void split_fields(std::string_view line, Split s, std::vector<std::string>& fields) {
  fields.clear();
  if (s == Split::space) {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      if (i == line.size()) break;
      const std::size_t start = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
      fields.emplace_back(line.substr(start, i - start));
    }
    return;
  }
  const char d = delimiter_of(s);
  std::size_t start = 0;
  for (;;) {
    const std::size_t stop = line.find(d, start);
    fields.emplace_back(trim(line.substr(start, stop == std::string_view::npos ? std::string_view::npos : stop - start)));
    if (stop == std::string_view::npos) break;
    start = stop + 1;
  }
}

void append_joined(std::string& out, const std::vector<std::string>& fields, char d) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) out += d;
    out += fields[i];
  }
}

/// Which field (or header name) holds bytes that are not UTF-8, which JSON cannot carry: named
/// on the error path only, where dump() has refused the line.
std::string invalid_utf8_field(const std::vector<std::string>& fields, const std::vector<std::string>& header,
                               const std::vector<std::size_t>& columns) {
  const auto picked = [&](std::size_t i) { return std::find(columns.begin(), columns.end(), i + 1) != columns.end(); };
  const auto bad = [](const std::string& s) {
    try {
      (void)nlohmann::json(s).dump();
      return false;
    } catch (const nlohmann::json::type_error&) {
      return true;
    }
  };
  for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) {
    if (!picked(i) && bad(header[i])) return fmt::format("header field {} {} is not UTF-8: JSON cannot carry it", i + 1, quote_word(header[i]));
  }
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (!picked(i) && bad(fields[i])) return fmt::format("field {} {} is not UTF-8: JSON cannot carry it", i + 1, quote_word(fields[i]));
  }
  return "a field is not UTF-8: JSON cannot carry it";
}

/// The output fields of a --columns line: the input fields with the first picked column
/// (the lowest-numbered) replaced by the result's fields and the other picked columns removed.
void replace_columns(const std::vector<std::string>& in, const std::vector<std::size_t>& columns,
                     const std::vector<std::string>& result, std::vector<std::string>& out) {
  out.clear();
  const std::size_t first = *std::min_element(columns.begin(), columns.end());
  for (std::size_t i = 0; i < in.size(); ++i) {
    const std::size_t column = i + 1;
    if (column == first) {
      out.insert(out.end(), result.begin(), result.end());
    } else if (std::find(columns.begin(), columns.end(), column) == columns.end()) {
      out.push_back(in[i]);
    }
  }
}

}  // namespace

std::size_t stream_records(std::istream& in, Output& out, const StreamOptions& o,
                           const std::vector<std::string>& names, const RecordFn& record_of) {
  LineReader reader(in, o.max_line_bytes);
  std::string_view line;
  std::vector<Real> numbers;
  std::vector<std::string> fields, result_fields, out_fields, header_names;
  Record record;
  Split split = Split::none;
  std::size_t bad_lines = 0;
  const bool columns = !o.columns.empty();

  if (o.header && reader.next(line)) {
    split = split_of(line);
    split_fields(line, split, header_names);
    if (columns) {
      for (std::size_t c : o.columns) {
        if (c > header_names.size()) {
          throw InputError(fmt::format("line 1 (the header): --columns names field {}, the header has {}", c,
                                       header_names.size()));
        }
      }
    }
    if (o.mode != Mode::json) {
      const char d = o.delimiter != 0 ? o.delimiter : delimiter_of(split);
      std::string& text = out.text();
      if (columns && o.keep_header_names) {
        // The results are the picked fields themselves (changed in value only): their names stay.
        std::vector<std::string> picked;
        for (std::size_t c : o.columns) picked.push_back(header_names[c - 1]);
        replace_columns(header_names, o.columns, picked, out_fields);
        append_joined(text, out_fields, d);
      } else if (columns) {
        replace_columns(header_names, o.columns, names, out_fields);
        append_joined(text, out_fields, d);
      } else {
        append_joined(text, names, o.mode == Mode::text ? ' ' : d);
      }
      text += '\n';
      out.line_done();
    }
  }

  while (reader.next(line)) {
    std::string& text = out.text();
    const std::size_t line_start = text.size();
    try {
      if (is_blank_or_comment(line)) {
        if (o.mode == Mode::json) continue;
        text += line;
      } else {
        record.clear();
        numbers.clear();
        if (!columns) {
          parse_numbers_into(line, numbers);
          record_of(numbers, record);
          append_record(text, record, o.mode, o.delimiter != 0 ? o.delimiter : ' ');
        } else {
          if (split == Split::none) split = split_of(line);
          split_fields(line, split, fields);
          numbers.clear();
          for (std::size_t c : o.columns) {
            if (c > fields.size()) {
              throw InputError(fmt::format("--columns names field {}, the line has {}", c, fields.size()));
            }
            const std::string& f = fields[c - 1];
            if (trim(f).empty()) throw InputError(fmt::format("field {} is empty", c));
            try {
              const std::vector<Real> one = parse_numbers(f);
              if (one.size() != 1) throw InputError(fmt::format("holds {} numbers, not one", one.size()));
              numbers.push_back(one[0]);
            } catch (const InputError& e) {
              std::string what = e.what();
              if (what.compare(0, 8, "value 1 ") == 0) what.erase(0, 8);
              throw InputError(fmt::format("field {} {}", c, what));
            }
          }
          record_of(numbers, record);
          if (o.mode == Mode::json) {
            nlohmann::json others = nlohmann::json::object();
            for (std::size_t i = 0; i < fields.size(); ++i) {
              if (std::find(o.columns.begin(), o.columns.end(), i + 1) != o.columns.end()) continue;
              const std::string key = i < header_names.size() ? header_names[i] : std::to_string(i + 1);
              others[key] = fields[i];
            }
            record.json["fields"] = others;
            try {
              text += record.json.dump();
            } catch (const nlohmann::json::type_error&) {
              throw InputError(invalid_utf8_field(fields, header_names, o.columns));
            }
          } else {
            record_fields(record, result_fields);
            replace_columns(fields, o.columns, result_fields, out_fields);
            append_joined(text, out_fields, o.delimiter != 0 ? o.delimiter : delimiter_of(split));
          }
        }
      }
    } catch (const std::exception& e) {
      text.resize(line_start);  // drop whatever the bad line had begun to write
      // Printable here too: the marker line goes to standard output (and must be valid JSON).
      const std::string message = ::quatframe::detail::printable(
          "line " + std::to_string(reader.line_number()) + ": " + failure_message(e, numbers));
      if (!o.keep_going) {
        out.flush();
        throw InputError(message);
      }
      ++bad_lines;
      text += o.mode == Mode::json ? nlohmann::json{{"error", message}}.dump() : "# error: " + message;
      print_error(message);
    }
    text += '\n';
    out.line_done();
  }
  return bad_lines;
}

void write_record_line(Output& out, const StreamOptions& o, const Record& record) {
  std::string& text = out.text();
  append_record(text, record, o.mode, o.delimiter != 0 ? o.delimiter : ' ');
  text += '\n';
  out.line_done();
}

std::vector<std::size_t> parse_columns(const std::string& list, std::size_t most_field) {
  std::vector<std::size_t> out;
  const auto bad = [&](const std::string& why) {
    return InputError("--columns " + quote_word(list) + ": " + why + " (give 1-based fields as in cut -f: 2,3,4,5 or 2-5)");
  };
  // A line of at most most_field bytes has at most most_field + 1 fields (all empty).
  const std::size_t last_field = most_field + 1;
  const auto read = [&](std::string_view s) {
    std::size_t v = 0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (!s.empty() && ec == std::errc::result_out_of_range && p == s.data() + s.size()) v = last_field + 1;
    else if (s.empty() || ec != std::errc() || p != s.data() + s.size()) throw bad(quote_word(s) + " is not a field number");
    if (v == 0) throw bad("fields count from 1");
    if (v > last_field) {
      throw bad(fmt::format("field {} is beyond any line of at most {} bytes (--max-line-bytes)", s, most_field));
    }
    return v;
  };
  std::string_view rest(list);
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    const std::size_t dash = item.find('-');
    if (dash == 0) throw bad(quote_word(item) + ": fields count from 1, and a range needs both ends");
    if (dash == std::string_view::npos) {
      out.push_back(read(item));
    } else {
      const std::size_t a = read(item.substr(0, dash)), b = read(item.substr(dash + 1));
      if (b < a) throw bad(fmt::format("the range {} goes down; write {}-{}", quote_word(item), b, a));
      if (b - a >= kMostColumns || out.size() + (b - a + 1) > kMostColumns) {
        throw bad(fmt::format("{} fields picked, at most {} may be (no command reads more numbers from a line)",
                              out.size() + (b - a + 1), kMostColumns));
      }
      for (std::size_t i = a; i <= b; ++i) out.push_back(i);
    }
    if (out.size() > kMostColumns) {
      throw bad(fmt::format("more than {} fields picked (no command reads more numbers from a line)", kMostColumns));
    }
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  std::vector<std::size_t> sorted = out;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) throw bad("a field is named twice");
  return out;
}

std::string failure_message(const std::exception& e, const std::vector<Real>& numbers) {
  if (!is_overflow(e)) return e.what();
  // The tool reads only finite numbers: what is not finite overflowed from finite input, which
  // the note says (where the library's message would speak of "NaN or infinity").
  return std::string(e.what()) + "; " + largest_value_note(numbers);
}

char parse_delimiter(const std::string& name) {
  if (name == "," || name == "comma") return ',';
  if (name == "\t" || name == "tab" || name == "\\t") return '\t';
  if (name == " " || name == "space") return ' ';
  if (name == ";" || name == "semicolon") return ';';
  if (name == "|" || name == "pipe") return '|';
  throw InputError("--delimiter " + quote_word(name) + ": use comma, tab, space, semicolon or pipe");
}

}  // namespace quatframe::tool

#include "text.hpp"

#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <quatframe/detail/scalar.hpp>  // shortest_chars, QUATFRAME_NO_FLOAT_CHARCONV
#include <quatframe/error.hpp>          // detail::printable

namespace quatframe::tool {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
bool is_separator(char c) { return is_space(c) || c == ','; }

[[noreturn]] void bad_value(std::string_view word, std::size_t position, const char* what) {
  throw InputError("value " + std::to_string(position) + " " + quote_word(word) + " " + what);
}

/// Appends the numbers of `line` (up to a '#') to `out`. Numbers are separated by white space
/// or by one comma (with white space around it or not); two commas with nothing between them,
/// or a comma at the start or the end, is an empty value and an error. Each word is read by one
/// from_chars call straight from the line, as the nearest double (libstdc++ 12's from_chars for
/// long double goes through strtold and reads past a buffer that is not NUL-terminated: found by
/// tests/fuzz/fuzz_numbers); a word is good when from_chars ends exactly at a separator, '#' or
/// the end of the line. The word is delimited only when it has to be quoted in an error.
#ifdef QUATFRAME_NO_FLOAT_CHARCONV
/// from_chars for a double where the standard library has none (the converter page's libc++):
/// strtod on a NUL-terminated copy of the word, refusing what from_chars refuses (hex, blanks).
std::from_chars_result read_double(const char* first, const char* last, double& v) {
  const char* q = first;
  while (q != last && !is_separator(*q) && *q != '#') ++q;
  const std::string word(first, q);
  if (word.empty() || word.find_first_of("xX \t") != std::string::npos) return {first, std::errc::invalid_argument};
  errno = 0;
  char* stop = nullptr;
  const double parsed = std::strtod(word.c_str(), &stop);
  if (stop == word.c_str()) return {first, std::errc::invalid_argument};
  const char* const ptr = first + (stop - word.c_str());
  if (errno == ERANGE && (std::isinf(parsed) || parsed == 0)) return {ptr, std::errc::result_out_of_range};
  v = parsed;
  return {ptr, std::errc()};
}
#else
std::from_chars_result read_double(const char* first, const char* last, double& v) {
  return std::from_chars(first, last, v);
}
#endif

void append_numbers(std::string_view line, std::vector<Real>& out) {
  const char* p = line.data();
  const char* const end = p + line.size();
  bool open_comma = true;  // no value since the start or the last comma
  bool any_comma = false;
  for (;;) {
    while (p != end && is_space(*p)) ++p;
    if (p == end || *p == '#') {
      if (any_comma && open_comma) {
        throw InputError("value " + std::to_string(out.size() + 1) + " is empty (a comma with no number after it)");
      }
      return;
    }
    if (*p == ',') {
      if (open_comma) {
        throw InputError("value " + std::to_string(out.size() + 1) + " is empty (a comma with no number before it)");
      }
      open_comma = true;
      any_comma = true;
      ++p;
      continue;
    }
    const char* const word = p;
    const std::size_t position = out.size() + 1;
    auto word_text = [&] {
      const char* q = word;
      while (q != end && !is_separator(*q) && *q != '#') ++q;
      return std::string_view(word, static_cast<std::size_t>(q - word));
    };
    // One leading '+' is accepted ("+1"); from_chars itself takes only '-'.
    const char* digits = *p == '+' ? p + 1 : p;
    if (digits != end && (*digits == '+' || (digits != p && *digits == '-'))) {
      bad_value(word_text(), position, "is not a number");
    }
    double v = 0;
    const auto [stop, ec] = read_double(digits, end, v);
    const bool at_boundary = stop == end || is_separator(*stop) || *stop == '#';
    if (ec == std::errc::result_out_of_range && at_boundary) bad_value(word_text(), position, "is out of range");
    if (ec != std::errc() || !at_boundary) bad_value(word_text(), position, "is not a number");
    if (!std::isfinite(v)) bad_value(word_text(), position, "is not finite");
    out.push_back(Real(v));
    open_comma = false;
    p = stop;
  }
}

}  // namespace

std::vector<Real> parse_numbers(std::string_view line) {
  std::vector<Real> out;
  append_numbers(line, out);
  return out;
}

void parse_numbers_into(std::string_view line, std::vector<Real>& out) {
  out.clear();
  append_numbers(line, out);
}

std::vector<Real> parse_numbers(const std::vector<std::string>& words) {
  std::vector<Real> out;
  out.reserve(words.size());
  for (const std::string& w : words) {
    if (w.find('#') != std::string::npos) throw InputError("value " + quote_word(w) + " contains '#'");
    // A word may itself hold several numbers ("1,0,0"); each counts on its own.
    append_numbers(w, out);
  }
  return out;
}

bool is_overflow(const std::exception& e) {
  if (dynamic_cast<const NonFiniteResult*>(&e) != nullptr) return true;
  const auto* error = dynamic_cast<const Error*>(&e);
  return error != nullptr && error->code() == ErrorCode::non_finite;
}

std::string largest_value_note(const std::vector<Real>& values) {
  if (values.empty()) return "the values are finite but a computation with them overflows";
  std::size_t largest = 0;
  for (std::size_t i = 1; i < values.size(); ++i) {
    if (std::abs(values[i]) > std::abs(values[largest])) largest = i;
  }
  return fmt::format("the values are finite but too large to compute with: the largest is value {} ({})", largest + 1,
                     number(values[largest]));
}

bool is_blank_or_comment(std::string_view line) {
  for (char c : line) {
    if (c == '#') return true;
    if (!is_space(c)) return false;
  }
  return true;
}

namespace {
/// Out of line: the check in write_number and json_number costs one comparison on the hot path.
[[noreturn]] __attribute__((noinline, cold)) void not_finite(double v) {
  if (std::isnan(v)) throw NonFiniteResult("a result is not a number (NaN): the computation overflowed");
  throw NonFiniteResult("a result overflows: its magnitude is beyond 1.8e308, the largest double");
}
}  // namespace

char* write_number(char* first, char* last, double v) {
  if (!std::isfinite(v)) not_finite(v);
  if (v == 0) v = 0;  // no "-0"
  return ::quatframe::detail::shortest_chars(first, last, v);
}

void append_number(std::string& out, Real v) {
  char buf[kNumberChars] = {};
  out.append(buf, static_cast<std::size_t>(write_number(buf, buf + sizeof buf, static_cast<double>(v)) - buf));
}

std::string quote_word(std::string_view word) {
  constexpr std::size_t shown = 40;
  if (word.size() <= shown) return "'" + ::quatframe::detail::printable(word) + "'";
  // Cut at a UTF-8 character boundary.
  std::size_t cut = shown;
  while (cut > 0 && (static_cast<unsigned char>(word[cut]) & 0xC0) == 0x80) --cut;
  return "'" + ::quatframe::detail::printable(word.substr(0, cut)) + "…' (" + std::to_string(word.size()) + " bytes)";
}

std::string number(Real v) {
  std::string out;
  append_number(out, v);
  return out;
}

namespace {
struct Form {
  double value;
  const char* text;
};
const Form* find_form(double v) {
  static const Form forms[] = {
      {0.0, "0"}, {1.0, "1"}, {0.5, "1/2"}, {std::sqrt(2.0) / 2, "√2/2"}, {std::sqrt(3.0) / 2, "√3/2"}};
  for (const Form& f : forms) {
    if (std::abs(std::abs(v) - f.value) <= 1e-13) return &f;
  }
  return nullptr;
}
}  // namespace

double exact_value(double v) {
  const Form* f = find_form(v);
  if (f == nullptr) return v == 0 ? 0.0 : v;
  return v < 0 ? -f->value : f->value;
}

std::string exact_form(double v) {
  const Form* f = find_form(v);
  if (f == nullptr) return number(v);
  return (v < 0 && f->value != 0.0 ? "-" : "") + std::string(f->text);
}

double json_number(Real v) {
  const double d = static_cast<double>(v);
  if (!std::isfinite(d)) not_finite(d);
  return d == 0 ? 0.0 : d;
}

}  // namespace quatframe::tool

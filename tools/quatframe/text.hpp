// quatframe tool: reading numbers from text and writing them back.
#pragma once

#include <cstddef>
#include <exception>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace quatframe::tool {

/// The tool reads numbers as the nearest double, computes in long double and rounds once to
/// double when it prints.
using Real = long double;

/// A problem with the tool's input (as opposed to quatframe::Error from the library).
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A result that is not finite: the computation overflowed (the tool's inputs are always finite).
/// write_number and json_number throw it, so no output ever holds inf, nan or null for a number.
class NonFiniteResult : public InputError {
 public:
  using InputError::InputError;
};

/// Splits `line` at white space and commas, stopping at '#' (the rest is a comment), and parses
/// each piece as a finite number. Throws InputError("value 2 'abc' is not a number") and the like;
/// an empty value between two commas ("1,,0") is an error, not skipped.
std::vector<Real> parse_numbers(std::string_view line);

/// The same into `out` (cleared first), reusing its memory: the streaming hot path.
void parse_numbers_into(std::string_view line, std::vector<Real>& out);

/// Parses each string as one finite number (command-line values); throws InputError naming it.
std::vector<Real> parse_numbers(const std::vector<std::string>& words);

/// True for a failure that says a result overflowed: NonFiniteResult, or the library's
/// Error(non_finite), which from the tool's input (always finite) can only come from overflow.
bool is_overflow(const std::exception& e);

/// For the message of an overflow: "the values are finite but too large to compute with: the
/// largest is value 3 (1e+308)".
std::string largest_value_note(const std::vector<Real>& values);

/// True for a line with nothing but white space or a comment.
bool is_blank_or_comment(std::string_view line);

/// A word for an error message: in quotes, cut to 40 bytes ("'abc…' (10000000 bytes)"), control
/// characters, NUL and invalid UTF-8 escaped by quatframe::detail::printable ('\x1b[31m', '1\0').
std::string quote_word(std::string_view word);

/// Shortest text that reads back as the same double (v rounded to double; −0 printed as 0). A
/// value that is not finite (or overflows double) throws NonFiniteResult: every number the tool
/// writes, in text, JSON or a picture's labels, goes through write_number or json_number.
std::string number(Real v);
/// The same written at `first` (at most kNumberChars bytes); returns the end.
constexpr std::size_t kNumberChars = 32;
char* write_number(char* first, char* last, double v);
/// The same, appended to `out`.
void append_number(std::string& out, Real v);

/// v rounded to double for JSON output, −0 made 0; not finite: NonFiniteResult (nlohmann would
/// write null).
double json_number(Real v);

/// The value of exact_form(v) as a number: v snapped to 0, ±1, ±1/2, ±√2/2 or ±√3/2 (rounded)
/// when within 1e-13 of one, otherwise v; −0 becomes 0.
double exact_value(double v);

/// The seed's exact forms: "0", "1", "-1/2", "√2/2", "-√3/2"…, when v is one of them to 1e-13;
/// otherwise number(v).
std::string exact_form(double v);

}  // namespace quatframe::tool

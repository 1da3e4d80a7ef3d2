// quatframe tool: reading numbers from text and writing them back.
#pragma once

#include <cstddef>
#include <cstdio>
#include <functional>
#include <iosfwd>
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

/// Splits `line` at white space and commas, stopping at '#' (the rest is a comment), and parses
/// each piece as a finite number. Throws InputError("value 2 'abc' is not a number") and the like.
std::vector<Real> parse_numbers(std::string_view line);

/// The same into `out` (cleared first), reusing its memory: the streaming hot path.
void parse_numbers_into(std::string_view line, std::vector<Real>& out);

/// Parses each string as one finite number (command-line values); throws InputError naming it.
std::vector<Real> parse_numbers(const std::vector<std::string>& words);

/// True for a line with nothing but white space or a comment.
bool is_blank_or_comment(std::string_view line);

/// How a stream treats a bad line.
struct StreamErrors {
  bool keep_going = false;  ///< write a marker line for it and carry on, instead of stopping
  bool json = false;        ///< the marker is {"error": "..."} rather than "# error: ..."
};

/// Converts one input line by appending its output line (without the newline) to the string given.
using LineConverter = std::function<void(std::string_view line, std::string& out)>;

/// Streams `in` to `out` line by line: blank and comment lines pass through unchanged, every other
/// line becomes what `convert_line(line, out)` appends (output is buffered, 64 KiB at a time); one output line per input line, in constant memory. On a
/// line that throws: without keep_going, everything before it is written and flushed, then
/// InputError "line N: …" is thrown; with keep_going, its marker line is written in its place
/// (so output lines stay aligned with input lines), the message goes to standard error, and the
/// stream goes on. Returns the number of bad lines.
std::size_t stream_lines(std::istream& in, std::FILE* out,
                         const LineConverter& convert_line, StreamErrors errors = {});

/// Writes all of `s` to `out`; throws InputError when the output fails.
void write_all(std::FILE* out, const std::string& s);

/// Shortest text that reads back as the same double (v rounded to double; −0 printed as 0).
std::string number(Real v);
/// The same, appended to `out`.
void append_number(std::string& out, Real v);

/// v rounded to double for JSON output, −0 made 0.
double json_number(Real v);

/// The value of exact_form(v) as a number: v snapped to 0, ±1, ±1/2, ±√2/2 or ±√3/2 (rounded)
/// when within 1e-13 of one, otherwise v; −0 becomes 0.
double exact_value(double v);

/// The seed's exact forms: "0", "1", "-1/2", "√2/2", "-√3/2"…, when v is one of them to 1e-13;
/// otherwise number(v).
std::string exact_form(double v);

}  // namespace quatframe::tool

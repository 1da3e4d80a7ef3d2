// quatframe tool: reading lines of numbers (or of columns) and writing one result line for each.
#pragma once

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "output.hpp"
#include "record.hpp"

namespace quatframe::tool {

/// The longest input line read by default (--max-line-bytes), and the most it may be set to.
constexpr std::size_t kDefaultMaxLineBytes = std::size_t(1) << 20;
constexpr std::size_t kMostMaxLineBytes = std::size_t(1) << 30;
/// The most fields --columns may pick: no command reads more than 33 numbers from a line.
constexpr std::size_t kMostColumns = 64;

/// Reads standard input line by line: a UTF-8 byte-order mark at the very start is dropped, and
/// so is the '\r' of a CRLF line end. Counts lines from 1. A line longer than `max_bytes` (its
/// '\n' not counted) throws InputError "line N is longer than … bytes" as soon as the limit is
/// passed: memory is one buffer of max_bytes, whatever the input (/dev/zero fails at once).
class LineReader {
 public:
  explicit LineReader(std::istream& in, std::size_t max_bytes = kDefaultMaxLineBytes);
  /// The next line (valid until the next call), false at the end of the input.
  bool next(std::string_view& line);
  std::size_t line_number() const { return number_; }

 private:
  std::istream& in_;
  std::size_t max_;
  std::unique_ptr<char[]> buffer_;  // max_ + 1 bytes, never zeroed: only what is read is touched
  std::size_t number_ = 0;
};

/// How a stream of lines is read and written.
struct StreamOptions {
  Mode mode = Mode::text;
  /// Output delimiter in delimited mode; 0: the input's (',' or tab, else a space).
  char delimiter = 0;
  /// 1-based fields that hold the input numbers (as `cut -f`); empty: the whole line is numbers.
  std::vector<std::size_t> columns;
  /// The first line is a header: it is read (not converted) and a header naming the result
  /// columns is written in its place (not in JSON mode).
  bool header = false;
  /// A bad line gets a marker line in its place and the stream goes on (exit 1 at the end).
  bool keep_going = false;
  /// With --columns and a header, the result fields keep the picked columns' header names (for a
  /// command whose results are those fields changed in value only, as unflip's).
  bool keep_header_names = false;
  /// The longest line read (--max-line-bytes); a longer one stops the stream, even with keep_going.
  std::size_t max_line_bytes = kDefaultMaxLineBytes;
};

/// Computes the record of one line from its numbers; throws InputError / quatframe::Error.
using RecordFn = std::function<void(const std::vector<Real>& numbers, Record& record)>;

/// Streams `in` to `out`: one output line per input line, in constant memory. Blank and comment
/// lines pass through unchanged, except in JSON mode, where they are dropped so that every
/// output line is a JSON object. `names` name the result columns (for the header and for
/// --columns). A bad line without keep_going: everything before it is written, then InputError
/// "line N: …" is thrown; with keep_going, "# error: line N: …" (JSON: {"error": …}) is written
/// in its place, the message also goes to standard error, and the stream goes on. Returns the
/// number of bad lines.
std::size_t stream_records(std::istream& in, Output& out, const StreamOptions& options,
                           const std::vector<std::string>& names, const RecordFn& record_of);

/// Writes one record computed from command-line values as one line.
void write_record_line(Output& out, const StreamOptions& options, const Record& record);

/// Parses a --columns list: "2,3,4,5", "2-5", "5,2-4" (1-based, each at most once, none above
/// `most_field`, at most kMostColumns in all); throws InputError naming what is wrong, before
/// anything is allocated for a range.
std::vector<std::size_t> parse_columns(const std::string& list, std::size_t most_field = kDefaultMaxLineBytes);

/// The message of a line's failure `e`: its what(), and for a result that overflowed
/// (NonFiniteResult, or the library's non_finite from finite input) that the numbers were finite
/// and which is the largest ("…; the values are finite but too large to compute with: the largest
/// is value 3 (1e+308)").
std::string failure_message(const std::exception& e, const std::vector<Real>& numbers);

/// Parses a --delimiter: ',' or 'comma', 'tab' or '\t', ' ' or 'space', ';', '|'.
char parse_delimiter(const std::string& name);

}  // namespace quatframe::tool

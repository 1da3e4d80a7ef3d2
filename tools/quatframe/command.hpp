// quatframe tool: what the subcommands share — registration, rotation options, stream options.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <quatframe/error.hpp>

#include "output.hpp"
#include "rotation_io.hpp"
#include "stream.hpp"

namespace quatframe::tool {

/// Each subcommand's file registers it: its options, and a callback that runs it. A callback
/// validates its options (UsageError, exit 2) before it reads any input, writes through
/// standard_output(), and throws InputError / quatframe::Error for bad data (exit 1). It sets
/// the exit status for a run that went through but found bad lines (--keep-going).
void register_example(CLI::App& app);
void register_convert(CLI::App& app);
void register_frames(CLI::App& app);
void register_slerp(CLI::App& app);
void register_mean(CLI::App& app);
void register_align(CLI::App& app);
void register_compose(CLI::App& app);
void register_inverse(CLI::App& app);
void register_relative(CLI::App& app);
void register_apply(CLI::App& app);
void register_series(CLI::App& app);  // unflip and rates
void register_draw(CLI::App& app);

/// The exit status a callback asks for (1 after bad lines with --keep-going).
int& exit_status();

/// What to add to the library's message of an error `code` met by subcommand `cmd`: options of
/// `cmd` that would change the outcome, and only those it has ("; --tolerance sets how far from 1
/// a norm may be, --normalize accepts any non-zero value" for not_unit), or "".
std::string error_hint(ErrorCode code, const CLI::App& cmd);

/// The one check of every tolerance option: --tolerance takes a finite number > 0,
/// --gimbal-tolerance (zero_allowed) a finite number >= 0; NaN (which compares false and would
/// switch the check off), infinities and negative numbers are usage errors naming the option.
/// frames.cpp's --gimbal-tolerance may use it too.
CLI::Validator tolerance_validator(bool zero_allowed);

/// Registers --max-line-bytes N (default 1 MiB, at most 1 GiB) on a subcommand that reads lines.
void add_max_line_option(CLI::App* app, std::size_t& max_line_bytes);

/// The options that say how a rotation is written, for one or both sides.
struct RotationOptions {
  std::string from = "quat", to;  // formats (convert: --from/--to; others: --format/--to)
  std::string seq, from_seq, to_seq;
  bool intrinsic = false, extrinsic = false;
  std::string convention, from_convention, to_convention;
  bool active = false, scalar_last = false, jpl = false;
  Numeric numeric;

  /// The two sides, validated (UsageError): the Euler settings exactly where a side is euler,
  /// conventions by name or the quaternion flags, not both.
  void resolve(Side& in, Side& out) const;
};

/// Registers the rotation options. `convert`: --from and --to are required formats; otherwise
/// --format (default quat) is the input and --to (default: the same) the output.
void add_rotation_options(CLI::App* app, RotationOptions& o, bool convert);

/// The options of a command that streams lines: --json, --keep-going, --columns, --header,
/// --delimiter, --max-line-bytes.
struct StreamArgs {
  bool json = false, keep_going = false, header = false;
  std::string columns, delimiter;
  std::size_t max_line_bytes = kDefaultMaxLineBytes;
  StreamOptions resolve() const;  // throws UsageError
};
void add_stream_options(CLI::App* app, StreamArgs& s);

/// Reads the numbers given on the command line (after "--" when the first is negative).
std::vector<Real> command_line_numbers(const std::vector<std::string>& words);

/// Finishes a stream that had bad lines under --keep-going: says how many, exit status 1.
void report_bad_lines(std::size_t bad);

/// The shape of every line-by-line command: the numbers given on the command line make one
/// record and one line; with none, standard input is streamed (stream_records), one record a
/// line, and bad lines are reported.
void run_records(const std::vector<std::string>& values, const StreamOptions& options,
                 const std::vector<std::string>& names, const RecordFn& record_of);

}  // namespace quatframe::tool

#include "command.hpp"

#include <cctype>
#include <cstdio>
#include <iostream>

#include <fmt/format.h>

namespace quatframe::tool {

int& exit_status() {
  static int status = 0;
  return status;
}

void report_bad_lines(std::size_t bad) {
  if (bad == 0) return;
  standard_output().flush();
  print_error(fmt::format("{} bad line{}", bad, bad == 1 ? "" : "s"));
  exit_status() = 1;
}

std::string error_hint(ErrorCode code, const CLI::App& cmd) {
  std::vector<std::string> hints;
  const auto has = [&](const char* option) { return cmd.get_option_no_throw(option) != nullptr; };
  if (code == ErrorCode::not_unit) {
    if (has("--tolerance")) hints.emplace_back("--tolerance sets how far from 1 a norm may be");
    if (has("--normalize")) hints.emplace_back("--normalize accepts any non-zero value");
  }
  std::string out;
  for (const std::string& h : hints) out += (out.empty() ? "; " : ", ") + h;
  return out;
}

CLI::Validator tolerance_validator(bool zero_allowed) {
  return CLI::Validator(
      [zero_allowed](std::string& text) -> std::string {
        const char* want = zero_allowed ? "a finite number >= 0" : "a finite number > 0";
        std::vector<Real> v;
        try {
          v = parse_numbers(std::vector<std::string>{text});
        } catch (const InputError&) {
        }
        if (v.size() != 1 || (zero_allowed ? !(v[0] >= 0) : !(v[0] > 0))) {
          return fmt::format("takes {}, got {}", want, quote_word(text));
        }
        return std::string();
      },
      zero_allowed ? "NUMBER >= 0" : "NUMBER > 0");
}

void add_max_line_option(CLI::App* app, std::size_t& max_line_bytes) {
  app->add_option("--max-line-bytes", max_line_bytes,
                  fmt::format("The longest input line accepted, in bytes (default {} = 1 MiB, at most {}); a longer "
                              "line stops the run with an error, even with --keep-going",
                              kDefaultMaxLineBytes, kMostMaxLineBytes))
      ->check(CLI::Range(std::size_t(1), kMostMaxLineBytes));
}

void run_records(const std::vector<std::string>& values, const StreamOptions& options,
                 const std::vector<std::string>& names, const RecordFn& record_of) {
  Output& out = standard_output();
  if (!values.empty()) {
    if (!options.columns.empty() || options.header) {
      throw UsageError("--columns and --header read standard input: give no values");
    }
    Record r;
    const std::vector<Real> numbers = command_line_numbers(values);
    try {
      record_of(numbers, r);
      write_record_line(out, options, r);
    } catch (const std::exception& e) {
      if (!is_overflow(e)) throw;
      throw InputError(failure_message(e, numbers));
    }
    return;
  }
  std::ios::sync_with_stdio(false);
  std::cin.tie(nullptr);
  report_bad_lines(stream_records(std::cin, out, options, names, record_of));
}

std::vector<Real> command_line_numbers(const std::vector<std::string>& words) { return parse_numbers(words); }

void add_rotation_options(CLI::App* app, RotationOptions& o, bool convert) {
  if (convert) {
    app->add_option("--from", o.from,
                    "Input format: quat, matrix, axis-angle, rotvec, euler, mrp, gibbs, matrix4, xyz-quat, xyz-ypr")
        ->required();
    app->add_option("--to", o.to, "Output format (the same names)")->required();
  } else {
    app->add_option("--format", o.from, "Input format (default quat): quat, matrix, axis-angle, rotvec, euler, mrp, "
                                        "gibbs, matrix4, xyz-quat, xyz-ypr");
    app->add_option("--to", o.to, "Output format (default: the input's)");
  }
  auto* seq = app->add_option("--seq", o.seq,
                              "Euler sequence, axes in the order applied: xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz "
                              "zyz with --intrinsic or --extrinsic; upper case (ZYX) is intrinsic as in scipy; rpy is "
                              "ROS's roll, pitch, yaw (extrinsic xyz)");
  auto* from_seq = app->add_option("--from-seq", o.from_seq, "Euler sequence of the input only");
  auto* to_seq = app->add_option("--to-seq", o.to_seq, "Euler sequence of the output only");
  seq->excludes(from_seq)->excludes(to_seq);
  auto* i = app->add_flag("--intrinsic", o.intrinsic, "Euler turns about the moving frame's axes (the seed's)");
  auto* e = app->add_flag("--extrinsic", o.extrinsic, "Euler turns about the fixed start frame's axes");
  i->excludes(e);
  app->add_flag("--degrees", o.numeric.degrees, "Angles (Euler, axis-angle, rotvec, xyz-ypr) in degrees, in and out");
  auto* conv = app->add_option(
      "--convention", o.convention,
      "How quaternions and matrices are meant, both sides: frame (default: the seed's ^A_B q, w x y z, carries A "
      "coordinates to B; matrix ^A_B M), ros and scipy (active x y z w; matrix (^A_B M)^T), eigen (active w x y z; "
      "matrix (^A_B M)^T), jpl (JPL x y z w; matrix ^A_B M)");
  auto* from_conv = app->add_option("--from-convention", o.from_convention, "The input's convention only");
  auto* to_conv = app->add_option("--to-convention", o.to_convention, "The output's convention only");
  conv->excludes(from_conv)->excludes(to_conv);
  auto* active = app->add_flag("--active", o.active,
                               "Quaternions (in and out) are active, the conjugate of ^A_B q (matrices unchanged; "
                               "--convention says both)");
  auto* last = app->add_flag("--scalar-last", o.scalar_last, "Quaternions (in and out) are written x y z w");
  auto* jpl = app->add_flag("--jpl", o.jpl, "Quaternions (in and out) are JPL (x y z w, i·j = -k) of ^A_B");
  jpl->excludes(active)->excludes(last);
  for (CLI::Option* flag : {active, last, jpl}) flag->excludes(conv)->excludes(from_conv)->excludes(to_conv);
  app->add_option("--tolerance", o.numeric.tolerance,
                  "How far from unit norm / orthonormal an input may be (default 1e-6); inputs inside it are "
                  "normalised")
      ->check(tolerance_validator(false));
  app->add_flag("--normalize", o.numeric.normalize,
                "Accept any non-zero quaternion or axis and normalise it (as scipy does), instead of requiring unit "
                "norm to --tolerance");
  app->add_flag("--project", o.numeric.project,
                "A matrix input (matrix, matrix4's rotation block) need not be orthonormal: take the rotation nearest "
                "to it (SVD; a scaled, sheared or drifted matrix, as scipy's from_matrix accepts); a mirror "
                "(determinant <= 0) is still refused");
  app->add_option("--gimbal-tolerance", o.numeric.gimbal_tolerance,
                  "Report a gimbal lock when the middle Euler angle is this close (radians) to its singular value "
                  "(default 1e-7, scipy's); it changes no angle")
      ->check(tolerance_validator(true));
  app->add_flag("--fast", o.numeric.fast,
                "Compute in double instead of long double: several times the throughput, results within a few ulps "
                "instead of correctly rounded in most cases");
}

void RotationOptions::resolve(Side& in, Side& out) const {
  in.format = parse_format(from, "--from");
  out.format = to.empty() ? in.format : parse_format(to, "--to");
  std::optional<EulerFrame> frame;
  if (intrinsic) frame = EulerFrame::intrinsic;
  if (extrinsic) frame = EulerFrame::extrinsic;
  const bool any_euler = in.format == Format::euler || out.format == Format::euler;
  if (!any_euler && (!seq.empty() || frame)) throw UsageError("--seq, --intrinsic and --extrinsic apply only to euler");
  const auto lower_case_euler = [&](const Side& s, const std::string& own) {
    const std::string& name = seq.empty() ? own : seq;
    return s.format == Format::euler && !name.empty() && name != "rpy" &&
           std::islower(static_cast<unsigned char>(name[0])) != 0;
  };
  const bool lower_side_takes_flag = lower_case_euler(in, from_seq) || lower_case_euler(out, to_seq);
  const auto side_seq = [&](Side& s, const std::string& own, const char* option) {
    if (s.format != Format::euler) {
      if (!own.empty()) throw UsageError(fmt::format("{} applies only to an euler side", option));
      return;
    }
    const std::string& name = seq.empty() ? own : seq;
    if (name.empty()) {
      throw UsageError(fmt::format("euler needs --seq (or {}): one of xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz "
                                   "with --intrinsic or --extrinsic, scipy's upper case (ZYX, intrinsic), or rpy",
                                   option));
    }
    // --intrinsic/--extrinsic go to lower-case sequences; an upper-case one (scipy's intrinsic)
    // sees the flag only when no lower-case side takes it, so that a contradiction is an error.
    const bool upper = !name.empty() && std::isupper(static_cast<unsigned char>(name[0])) != 0;
    resolve_sequence(s, name, upper && lower_side_takes_flag ? std::nullopt : frame, seq.empty() ? option : "--seq");
  };
  side_seq(in, from_seq, "--from-seq");
  side_seq(out, to_seq, "--to-seq");
  const auto quat_like = [](Format f) { return f == Format::quat || f == Format::xyz_quat; };
  if (active || scalar_last || jpl) {
    if (!quat_like(in.format) && !quat_like(out.format)) {
      throw UsageError("--active, --scalar-last and --jpl apply only to quat");
    }
    Convention c;
    c.name = jpl ? "jpl" : "custom";
    c.active = active;
    c.scalar_last = scalar_last;
    c.jpl = jpl;
    if (!jpl && !active && !scalar_last) c.name = "frame";
    in.convention = out.convention = c;
  }
  if (!convention.empty()) in.convention = out.convention = parse_convention(convention, "--convention");
  if (!from_convention.empty()) in.convention = parse_convention(from_convention, "--from-convention");
  if (!to_convention.empty()) out.convention = parse_convention(to_convention, "--to-convention");
}

void add_stream_options(CLI::App* app, StreamArgs& s) {
  app->add_flag("--json", s.json, "One JSON object per line (JSON Lines): comment and blank input lines are dropped");
  app->add_flag("--keep-going", s.keep_going,
                "Streaming: for a bad line write '# error: …' (with --json {\"error\": …}) in its place and go on; "
                "exit 1 at the end if any line was bad");
  app->add_option("--columns", s.columns,
                  "1-based fields of each input line that hold the numbers (as cut -f: 2,3,4,5 or 2-5); the output "
                  "line is the input line with those fields replaced by the result");
  app->add_flag("--header", s.header, "The first input line is a header: skip it, write one naming the result columns");
  app->add_option("--delimiter", s.delimiter,
                  "Write fields separated by this (comma, tab, space, semicolon, pipe); with --columns the default is "
                  "the input's");
  add_max_line_option(app, s.max_line_bytes);
}

StreamOptions StreamArgs::resolve() const {
  StreamOptions o;
  try {
    if (!columns.empty()) o.columns = parse_columns(columns, max_line_bytes);
    if (!delimiter.empty()) o.delimiter = parse_delimiter(delimiter);
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  o.keep_going = keep_going;
  o.header = header;
  o.max_line_bytes = max_line_bytes;
  if (json && !delimiter.empty()) throw UsageError("--json does not go with --delimiter");
  o.mode = json ? Mode::json : (!o.columns.empty() || o.delimiter != 0) ? Mode::delimited : Mode::text;
  return o;
}

}  // namespace quatframe::tool

// quatframe slerp: rotations along the shorter arc between two, at one or many fractions.
#include <iostream>

#include <quatframe/interpolation.hpp>
#include <quatframe/unit_quaternion.hpp>

#include "command.hpp"

namespace quatframe::tool {
namespace {

struct SlerpArgs {
  RotationOptions rotation;
  StreamArgs stream;
  std::vector<Real> t;
  std::vector<std::string> values;
};

void run(const SlerpArgs& a) {
  Side in, out;
  a.rotation.resolve(in, out);
  const StreamOptions so = a.stream.resolve();
  const Numeric& n = a.rotation.numeric;
  const std::size_t k = value_count(in);
  const bool json = so.mode == Mode::json;
  if (has_translation(in.format)) throw UsageError("slerp interpolates rotations: use a rotation format");
  // One line: q1 q2 (with --t) or q1 q2 t; the result at fraction t.
  const auto at = [&](const Real* v, Real t, Record& r) {
    Pose<Real> q1, q2;
    try {
      q1 = read_pose<Real>(in, n, v, k);
    } catch (const Error& e) {
      throw Error(e.code(), std::string("first rotation: ") + e.what());
    }
    try {
      q2 = read_pose<Real>(in, n, v + k, k);
    } catch (const Error& e) {
      throw Error(e.code(), std::string("second rotation: ") + e.what());
    }
    Pose<Real> p;
    p.q_A_B = canonical(slerp(q1.q_A_B, q2.q_A_B, t).normalized());
    write_pose(out, n, p, json, r);
    if (json) r.json["t"] = json_number(t);
  };
  const auto names = [&](bool with_t) {
    std::vector<std::string> c = column_names(out, so.mode != Mode::text);
    if (with_t) c.insert(c.begin(), "t");
    return c;
  };
  Output& o = standard_output();
  if (!a.values.empty()) {
    const std::vector<Real> v = command_line_numbers(a.values);
    if (v.size() != 2 * k) {
      throw InputError(fmt::format("slerp takes two rotations, {} numbers ({} each: {}), got {}", 2 * k, k,
                                   value_names(in), v.size()));
    }
    if (a.t.empty()) throw UsageError("--t is required with rotations on the command line (one or more fractions)");
    for (Real t : a.t) {
      Record r;
      try {
        at(v.data(), t, r);
        write_record_line(o, so, r);
      } catch (const std::exception& e) {
        if (!is_overflow(e)) throw;
        std::vector<Real> numbers = v;
        numbers.push_back(t);
        throw InputError(failure_message(e, numbers));
      }
    }
    return;
  }
  if (a.t.size() > 1) throw UsageError("reading standard input, --t takes one fraction (or give t on each line)");
  std::ios::sync_with_stdio(false);
  report_bad_lines(stream_records(std::cin, o, so, names(false), [&](const std::vector<Real>& v, Record& r) {
    if (v.size() == 2 * k + 1) return at(v.data(), v[2 * k], r);
    if (v.size() == 2 * k && !a.t.empty()) return at(v.data(), a.t[0], r);
    throw InputError(fmt::format("expected two rotations ({} numbers, {} each: {}) {}, got {}", 2 * k, k,
                                 value_names(in), a.t.empty() ? "and t" : "(and t, or --t)", v.size()));
  }));
}

}  // namespace

void register_slerp(CLI::App& app) {
  auto args = std::make_shared<SlerpArgs>();
  CLI::App* cmd = app.add_subcommand(
      "slerp",
      "The rotation a fraction T of the way from the first rotation to the second along the shorter arc, at\n"
      "constant rate (T outside [0, 1] extrapolates along the same arc). --t 0,0.25,0.5 gives one line per\n"
      "fraction; with no values, each line of standard input holds two rotations and, without --t, a fraction.");
  cmd->add_option("--t", args->t, "The fraction(s): 0 gives the first, 1 the second")->delimiter(',');
  add_rotation_options(cmd, args->rotation, false);
  add_stream_options(cmd, args->stream);
  cmd->add_option("values", args->values, "Two rotations, e.g. w1 x1 y1 z1 w2 x2 y2 z2 (put -- before them)");
  cmd->callback([args] { run(*args); });
}

}  // namespace quatframe::tool

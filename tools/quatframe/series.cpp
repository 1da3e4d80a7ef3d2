// quatframe unflip and rates: time series of rotations — continuous signs, angular velocity and
// acceleration.
#include <array>
#include <iostream>

#include <quatframe/time_series.hpp>

#include "command.hpp"
#include "lines.hpp"

namespace quatframe::tool {
namespace {

constexpr long double kPi = 3.141592653589793238462643383279502884L;

// ---- unflip ----

struct UnflipArgs {
  RotationOptions rotation;
  StreamArgs stream;
};

void run_unflip(const UnflipArgs& a) {
  Side in, out;
  a.rotation.resolve(in, out);
  if (in.format != Format::quat || out.format != Format::quat) {
    throw UsageError("unflip works on quaternions: use --format quat (the default) and no --to");
  }
  StreamOptions so = a.stream.resolve();
  so.keep_header_names = true;
  const Numeric& n = a.rotation.numeric;
  const bool json = so.mode == Mode::json;
  // The sign rule is the same in every order and convention (negating all four numbers; the dot
  // product of two quaternions is unchanged by reordering or conjugating both), so the numbers
  // are written as read, or all four negated.
  std::array<Real, 4> previous{};  // zeros before the first line: its dot product is 0, no flip
  const auto unflip = [&](const std::vector<Real>& v, Record& r) {
    (void)read_pose<Real>(in, n, v.data(), v.size());  // a unit quaternion to the tolerance, or throws
    Real dot = 0;
    for (std::size_t i = 0; i < 4; ++i) dot += v[i] * previous[i];
    const bool flip = dot < 0;
    nlohmann::json numbers = nlohmann::json::array();
    for (std::size_t i = 0; i < 4; ++i) {
      previous[i] = flip ? -v[i] : v[i];
      r.push(previous[i]);
      if (json) numbers.push_back(json_number(previous[i]));
    }
    if (json) r.json = {{"quat", numbers}, {"flipped", flip}};
  };
  std::ios::sync_with_stdio(false);
  std::cin.tie(nullptr);
  report_bad_lines(stream_records(std::cin, standard_output(), so, column_names(in, so.mode != Mode::text), unflip));
}

// ---- rates ----

struct RatesArgs {
  RotationOptions rotation;
  std::string in_frame = "B";
  bool json = false;
  std::size_t max_line_bytes = kDefaultMaxLineBytes;
};

void run_rates(const RatesArgs& a) {
  Side in, out;
  a.rotation.resolve(in, out);
  if (has_translation(in.format)) throw UsageError("rates differentiates rotations: use a rotation format");
  if (a.in_frame != "A" && a.in_frame != "B") {
    throw UsageError(
        fmt::format("--in takes A (the reference frame) or B (the moving frame), got {}", quote_word(a.in_frame)));
  }
  const Numeric& n = a.rotation.numeric;
  const std::size_t k = value_count(in);
  std::vector<Real> times;
  std::vector<Quaternion<Real>> qs;
  std::ios::sync_with_stdio(false);
  for_each_numbers_line(std::cin, a.max_line_bytes, [&](const std::vector<Real>& v) {
    if (v.size() != k + 1) {
      throw InputError(fmt::format("expected {} numbers (a time and {}), got {}", k + 1, value_names(in), v.size()));
    }
    if (!times.empty() && !(v[0] > times.back())) {
      throw InputError(fmt::format("time {} is not after the one before ({})", number(v[0]), number(times.back())));
    }
    times.push_back(v[0]);
    qs.push_back(read_pose<Real>(in, n, v.data() + 1, k).q_A_B);
  });
  if (times.size() < 3) {
    throw InputError(fmt::format("rates need at least 3 samples (second-order differences), got {}", times.size()));
  }
  const AngularRates<Real> r =
      angular_rates(times, qs, a.in_frame == "B" ? RateFrame::to_frame : RateFrame::from_frame, n.tolerance);
  const Real scale = n.degrees ? Real(180) / Real(kPi) : Real(1);
  StreamOptions so;
  so.mode = a.json ? Mode::json : Mode::text;
  Record rec;
  for (std::size_t i = 0; i < times.size(); ++i) {
    rec.clear();
    rec.push(times[i]);
    for (int c = 0; c < 3; ++c) rec.push(scale * r.velocity[i](c));
    for (int c = 0; c < 3; ++c) rec.push(scale * r.acceleration[i](c));
    if (a.json) {
      rec.json = {{"t", json_number(times[i])},
                  {"angular_velocity",
                   {json_number(scale * r.velocity[i](0)), json_number(scale * r.velocity[i](1)),
                    json_number(scale * r.velocity[i](2))}},
                  {"angular_acceleration",
                   {json_number(scale * r.acceleration[i](0)), json_number(scale * r.acceleration[i](1)),
                    json_number(scale * r.acceleration[i](2))}},
                  {"frame", a.in_frame}};
    }
    write_record_line(standard_output(), so, rec);
  }
}

}  // namespace

void register_series(CLI::App& app) {
  auto u = std::make_shared<UnflipArgs>();
  CLI::App* unflip = app.add_subcommand(
      "unflip",
      "Continuous signs for a stream of quaternions: each line's quaternion is negated when its dot product with\n"
      "the line before (as written out) is negative, so that q and -q do not alternate in a log (which breaks\n"
      "averaging, differencing and plots). The first is kept; the numbers are otherwise written as read, in any\n"
      "order or convention (--scalar-last or --convention only name the columns). --columns picks the four fields\n"
      "of a CSV line and keeps the others.");
  add_rotation_options(unflip, u->rotation, false);
  add_stream_options(unflip, u->stream);
  unflip->callback([u] { run_unflip(*u); });

  auto r = std::make_shared<RatesArgs>();
  CLI::App* rates = app.add_subcommand(
      "rates",
      "Angular velocity and acceleration from timestamped rotations: reads 't rotation' lines (any rotation format\n"
      "and convention, times strictly increasing, each step less than a half turn) from standard input and writes\n"
      "'t wx wy wz ax ay az' per sample: rad/s and rad/s^2 (per unit of t; --degrees: deg). For ^A_B q of a frame B\n"
      "moving relative to A, --in B (default) writes the rates in B (body rates, what a gyroscope on B reads),\n"
      "--in A in the reference frame A. Second-order differences on uneven steps (docs/calculus.md); q and -q alike.");
  add_rotation_options(rates, r->rotation, false);
  rates->add_option("--in", r->in_frame, "Frame the rates are written in: B (the moving frame, default) or A");
  rates->add_flag("--json", r->json, "One JSON object per sample");
  add_max_line_option(rates, r->max_line_bytes);
  rates->callback([r] { run_rates(*r); });
}

}  // namespace quatframe::tool

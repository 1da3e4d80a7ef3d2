// quatframe: the command-line tool. Parse, call the library, print; errors are one line on stderr.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <quatframe/error.hpp>
#include <quatframe_tool/version.hpp>

#include "calculus.hpp"
#include "convert.hpp"
#include "example.hpp"
#include "frames.hpp"

namespace {

int fail(const std::string& message) {
  std::fflush(stdout);
  std::fprintf(stderr, "quatframe: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace quatframe::tool;
  CLI::App app{
      "quatframe: quaternions, rotation matrices, Euler angles and frame rotations in the seed's notation.\n"
      "A rotation ^A_B q is frame B relative to frame A; it carries coordinates from A to B.",
      "quatframe"};
  app.set_version_flag("--version", std::string("quatframe ") + version);
  app.require_subcommand(1);

  CLI::App* example = app.add_subcommand("example", "Walk through the seed's worked example, ① to ⑥");
  bool example_json = false;
  example->add_flag("--json", example_json, "Print the values as one JSON object");

  CLI::App* convert = app.add_subcommand(
      "convert",
      "Convert a rotation ^A_B (B relative to A) between representations.\n"
      "Formats: quat (w x y z), matrix (9 numbers, row-major ^A_B M), axis-angle (ax ay az angle: B = A turned\n"
      "by angle about the axis given in A), rotvec (3 numbers), euler (3 angles in the order applied),\n"
      "mrp (tan(θ/4)·axis), gibbs (tan(θ/2)·axis).\n"
      "With no VALUES, reads one rotation per line from standard input and writes one result per line.");
  std::string from_name, to_name, seq_name;
  bool intrinsic = false, extrinsic = false, degrees = false, json = false;
  bool active = false, scalar_last = false, jpl = false;
  double tolerance = static_cast<double>(quatframe::default_tolerance<Real>());
  std::vector<std::string> values;
  convert->add_option("--from", from_name, "Input format: quat, matrix, axis-angle, rotvec, euler, mrp, gibbs")
      ->required();
  convert->add_option("--to", to_name, "Output format: quat, matrix, axis-angle, rotvec, euler, mrp, gibbs")
      ->required();
  convert->add_option("--seq", seq_name,
                      "Euler sequence, axes in the order applied: xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz");
  auto* intrinsic_flag =
      convert->add_flag("--intrinsic", intrinsic, "Euler turns about the moving frame's axes (the seed's)");
  auto* extrinsic_flag = convert->add_flag("--extrinsic", extrinsic, "Euler turns about the fixed start frame's axes");
  intrinsic_flag->excludes(extrinsic_flag);
  convert->add_flag("--degrees", degrees, "Angles (Euler, axis-angle, rotvec) in degrees, in and out");
  auto* active_flag = convert->add_flag(
      "--active", active,
      "Quaternions (in and out) are active: they turn A's axes onto B's, as Eigen, scipy and ROS build them; "
      "the conjugate of ^A_B q");
  auto* scalar_last_flag = convert->add_flag("--scalar-last", scalar_last,
                                             "Quaternions (in and out) are written x y z w, as scipy and ROS do");
  auto* jpl_flag = convert->add_flag("--jpl", jpl,
                                     "Quaternions (in and out) are JPL (x y z w, i·j = -k) of the same frame rotation; "
                                     "the same numbers as --active --scalar-last");
  jpl_flag->excludes(active_flag)->excludes(scalar_last_flag);
  convert->add_flag("--json", json, "One JSON object per rotation");
  bool keep_going = false, fast = false;
  convert->add_flag("--fast", fast,
                    "Compute in double instead of long double: several times the throughput, results within a few "
                    "ulps instead of correctly rounded in most cases");
  convert->add_flag("--keep-going", keep_going,
                    "Streaming: for a bad line write '# error: …' (with --json {\"error\": …}) in its place and go on; "
                    "exit 1 at the end if any line was bad");
  convert->add_option(
      "--tolerance", tolerance,
      "How far from unit norm / orthonormal an input may be (default 1e-6); inputs inside it are normalised");
  convert->add_option("values", values, "The numbers of one rotation (put -- before them if the first is negative)");

  CLI::App* frames = app.add_subcommand(
      "frames",
      "Frames declared in a TOML file (see examples/frames/seed.toml): print the tree; with --from/--to the\n"
      "transform to <- from (quaternion, matrix, Euler angles, origin); with --vector or --point, carry one\n"
      "(or, given no numbers, one per line of standard input) from --from coordinates to --to coordinates;\n"
      "with --relative A B --global G, the seed's ⑥: the turn from A to B, its axis in G and in A.");
  FramesOptions fo;
  std::string frames_seq = "zyx";
  bool frames_intrinsic = false, frames_extrinsic = false;
  std::vector<std::string> vector_numbers, point_numbers;
  double frames_time = 0;
  frames->add_option("file", fo.file, "The frames file (TOML)")->required();
  frames->add_option("--from", fo.from, "Source frame: values are given in its coordinates");
  frames->add_option("--to", fo.to, "Target frame: results are in its coordinates");
  auto* vector_opt = frames->add_option("--vector", vector_numbers, "A direction X Y Z (rotated, not translated)")
                         ->expected(0, 3)
                         ->allow_extra_args(false);
  auto* point_opt = frames->add_option("--point", point_numbers, "A point X Y Z (rotated and translated)")
                        ->expected(0, 3)
                        ->allow_extra_args(false);
  vector_opt->excludes(point_opt);
  frames->add_option("--relative", fo.relative, "Two frames A B: how B is turned from A")->expected(2);
  frames->add_option("--global", fo.global, "The global frame for --relative");
  auto* time_opt = frames->add_option("--time", frames_time, "Time (seconds) for moving frames");
  frames->add_flag("--extrapolate", fo.extrapolate, "Allow times outside a moving frame's data");
  frames->add_option("--seq", frames_seq, "Euler sequence for printing (default zyx)");
  auto* fi = frames->add_flag("--intrinsic", frames_intrinsic, "Euler turns about the moving axes (default)");
  auto* fe = frames->add_flag("--extrinsic", frames_extrinsic, "Euler turns about the fixed axes");
  fi->excludes(fe);
  frames->add_flag("--degrees", fo.degrees, "Angles in degrees");
  frames->add_flag("--json", fo.json, "JSON output");

  CLI::App* slerp_cmd = app.add_subcommand(
      "slerp",
      "The rotation a fraction T of the way from q1 to q2 along the shorter arc, at constant rate (T outside\n"
      "[0, 1] extrapolates along the same arc). Quaternions w x y z, unit to --tolerance.");
  SlerpOptions so;
  std::vector<std::string> slerp_values;
  double slerp_t = 0;
  double slerp_tolerance = static_cast<double>(so.tolerance);
  slerp_cmd->add_option("--t", slerp_t, "The fraction: 0 gives q1, 1 gives q2")->required();
  slerp_cmd->add_flag("--json", so.json, "Print {\"quat\": [w, x, y, z], \"t\": T}");
  slerp_cmd->add_option("--tolerance", slerp_tolerance, "How far from unit norm an input may be (default 1e-6)");
  slerp_cmd->add_option("values", slerp_values, "w1 x1 y1 z1 w2 x2 y2 z2 (put -- before them)")->required();

  CLI::App* mean_cmd = app.add_subcommand(
      "mean",
      "The mean of many estimates of one rotation ^A_B q: reads 'w x y z [weight]' per line of standard input.\n"
      "Default: the chordal mean (Markley et al. 2007, as scipy's Rotation.mean), in constant memory;\n"
      "--geodesic: the Karcher mean (least squares in the rotation angle). Signs of q do not matter.");
  MeanOptions mo;
  double mean_tolerance = static_cast<double>(mo.tolerance);
  mean_cmd->add_flag("--json", mo.json, "Print {\"quat\": [...], \"method\", \"count\", \"total_weight\"}");
  mean_cmd->add_flag("--geodesic", mo.geodesic, "The geodesic (Karcher) mean instead of the chordal one");
  mean_cmd->add_option("--tolerance", mean_tolerance, "How far from unit norm an input may be (default 1e-6)");

  CLI::App* align_cmd = app.add_subcommand(
      "align",
      "Wahba's problem: reads 'xA yA zA xB yB zB [weight]' per line of standard input (one direction seen in\n"
      "frame A and in frame B) and prints ^A_B q, the frame rotation that best carries A coordinates to B\n"
      "coordinates (minimising the weighted sum of squared residuals ‖b − M·a‖²), then '# rssd R', the root\n"
      "of that sum. With one direction (or all on one line) it prints the smallest rotation and says so.");
  AlignOptions ao;
  align_cmd->add_flag("--json", ao.json,
                      "Print {\"quat\": [...], \"rssd\", \"unique\", \"count\", \"covariance\"} (covariance of the "
                      "error in B coordinates for weights 1/σ², or null)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(e.what());
  }

  try {
    if (example->parsed()) {
      const std::string out = run_example(example_json);
      std::fwrite(out.data(), 1, out.size(), stdout);
      return 0;
    }
    if (slerp_cmd->parsed()) {
      so.t = slerp_t;
      so.tolerance = slerp_tolerance;
      so.values = parse_numbers(slerp_values);
      const std::string line = run_slerp(so) + "\n";
      std::fwrite(line.data(), 1, line.size(), stdout);
      return 0;
    }
    if (mean_cmd->parsed()) {
      mo.tolerance = mean_tolerance;
      std::ios::sync_with_stdio(false);
      run_mean(mo, std::cin, stdout);
      return 0;
    }
    if (align_cmd->parsed()) {
      std::ios::sync_with_stdio(false);
      run_align(ao, std::cin, stdout);
      return 0;
    }
    if (frames->parsed()) {
      fo.vector = vector_opt->count() > 0;
      fo.point = point_opt->count() > 0;
      fo.numbers = fo.vector ? vector_numbers : point_numbers;
      // CLI11 records a flag-like use of an option that takes 0..3 values as one empty value.
      fo.numbers.erase(std::remove(fo.numbers.begin(), fo.numbers.end(), std::string()), fo.numbers.end());
      if (fo.vector || fo.point) {
        if (!fo.numbers.empty() && fo.numbers.size() != 3) {
          throw InputError(fmt::format("{} takes 3 numbers (or none, to read standard input), got {}",
                                       fo.vector ? "--vector" : "--point", fo.numbers.size()));
        }
      }
      if (time_opt->count() > 0) fo.time = frames_time;
      fo.sequence = quatframe::EulerSequence::parse(frames_seq);
      fo.frame = frames_extrinsic ? quatframe::EulerFrame::extrinsic : quatframe::EulerFrame::intrinsic;
      std::ios::sync_with_stdio(false);
      run_frames(fo, std::cin, stdout);
      return 0;
    }
    ConvertOptions options;
    options.from = parse_format(from_name, "--from");
    options.to = parse_format(to_name, "--to");
    if (!seq_name.empty()) options.sequence = quatframe::EulerSequence::parse(seq_name);
    if (intrinsic) options.frame = quatframe::EulerFrame::intrinsic;
    if (extrinsic) options.frame = quatframe::EulerFrame::extrinsic;
    options.degrees = degrees;
    options.active = active || jpl;
    options.scalar_last = scalar_last || jpl;
    options.json = json;
    options.keep_going = keep_going;
    options.fast = fast;
    options.tolerance = tolerance;
    check_options(options);
    if (values.empty()) {
      std::ios::sync_with_stdio(false);
      std::cin.tie(nullptr);
      const std::size_t bad = convert_stream(options, std::cin, stdout);
      if (bad > 0) {
        std::fprintf(stderr, "quatframe: %zu bad line%s\n", bad, bad == 1 ? "" : "s");
        return 1;
      }
    } else {
      const std::string line = convert_one(options, parse_numbers(values)) + "\n";
      std::fwrite(line.data(), 1, line.size(), stdout);
    }
    return 0;
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}

// quatframe mean: the mean of many estimates of one rotation.
#include <iostream>

#include <quatframe/averaging.hpp>

#include "command.hpp"
#include "lines.hpp"

namespace quatframe::tool {
namespace {

struct MeanArgs {
  RotationOptions rotation;
  bool json = false;
  bool geodesic = false;
  std::size_t max_line_bytes = kDefaultMaxLineBytes;
};

void run(const MeanArgs& a) {
  Side in, out;
  a.rotation.resolve(in, out);
  if (has_translation(in.format)) throw UsageError("mean averages rotations: use a rotation format");
  const Numeric& n = a.rotation.numeric;
  const std::size_t k = value_count(in);
  using Q = Quaternion<Real>;
  ChordalMean<Real> chordal;
  std::vector<Q> all;
  std::vector<Real> weights;
  std::ios::sync_with_stdio(false);
  for_each_numbers_line(std::cin, a.max_line_bytes, [&](const std::vector<Real>& v) {
    if (v.size() != k && v.size() != k + 1) {
      throw InputError(fmt::format("expected {} numbers ({}) or {} (with a weight), got {}", k, value_names(in), k + 1,
                                   v.size()));
    }
    const Real weight = v.size() == k + 1 ? v[k] : Real(1);
    const Q q = read_pose<Real>(in, n, v.data(), k).q_A_B;
    chordal.add(q, weight, n.tolerance);  // validates the weight
    if (a.geodesic) {
      all.push_back(q);
      weights.push_back(weight);
    }
  });
  Pose<Real> mean;
  Record r;
  nlohmann::json extra;
  if (a.geodesic) {
    if (all.empty()) throw InputError("no rotations to average on standard input");
    const GeodesicMean<Real> g = geodesic_mean(all, weights, 100, Real(-1), n.tolerance);
    if (!g.converged) {
      throw InputError(fmt::format("the geodesic mean did not converge in {} iterations (last step {} rad); the "
                                   "rotations may be spread over more than a half turn",
                                   g.iterations, number(g.last_step)));
    }
    mean.q_A_B = g.mean;
    extra["method"] = "geodesic";
    extra["iterations"] = g.iterations;
  } else {
    if (chordal.count() == 0) throw InputError("no rotations to average on standard input");
    mean.q_A_B = chordal.mean();
    extra["method"] = "chordal";
  }
  write_pose(out, n, mean, a.json, r);
  if (a.json) {
    r.json.update(extra);
    r.json["count"] = chordal.count();
    r.json["total_weight"] = json_number(chordal.total_weight());
  }
  StreamOptions so;
  so.mode = a.json ? Mode::json : Mode::text;
  write_record_line(standard_output(), so, r);
}

}  // namespace

void register_mean(CLI::App& app) {
  auto args = std::make_shared<MeanArgs>();
  CLI::App* cmd = app.add_subcommand(
      "mean",
      "The mean of many estimates of one rotation: reads one rotation (default w x y z) and an optional weight\n"
      "per line of standard input. Default: the chordal mean (Markley et al. 2007, as scipy's Rotation.mean), in\n"
      "constant memory; --geodesic: the Karcher mean (least squares in the rotation angle). Signs of q do not matter.");
  add_rotation_options(cmd, args->rotation, false);
  cmd->add_flag("--json", args->json, "Print {\"quat\": [...], \"method\", \"count\", \"total_weight\"}");
  cmd->add_flag("--geodesic", args->geodesic, "The geodesic (Karcher) mean instead of the chordal one");
  add_max_line_option(cmd, args->max_line_bytes);
  cmd->callback([args] { run(*args); });
}

}  // namespace quatframe::tool

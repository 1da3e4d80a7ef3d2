// quatframe align: Wahba's problem, the rotation that best carries directions seen in A to the same seen in B.
#include <iostream>

#include <quatframe/alignment.hpp>

#include "command.hpp"
#include "lines.hpp"

namespace quatframe::tool {
namespace {

struct AlignArgs {
  RotationOptions rotation;
  bool json = false;
  std::size_t max_line_bytes = kDefaultMaxLineBytes;
};

void run(const AlignArgs& a) {
  Side in, out;
  a.rotation.resolve(in, out);
  if (has_translation(out.format)) throw UsageError("align finds a rotation: use a rotation format with --to");
  using V = Vector3<Real>;
  std::vector<V> va, vb;
  std::vector<Real> weights;
  std::ios::sync_with_stdio(false);
  for_each_numbers_line(std::cin, a.max_line_bytes, [&](const std::vector<Real>& n) {
    if (n.size() != 6 && n.size() != 7) {
      throw InputError(
          fmt::format("expected 6 numbers (xA yA zA xB yB zB) or 7 (xA yA zA xB yB zB weight), got {}", n.size()));
    }
    const V x(n[0], n[1], n[2]), y(n[3], n[4], n[5]);
    if (x.isZero(0) || y.isZero(0)) throw InputError("a zero vector has no direction");
    const Real weight = n.size() == 7 ? n[6] : Real(1);
    if (!(weight >= 0)) throw InputError(fmt::format("weight {} is not a number ≥ 0", number(weight)));
    va.push_back(x);
    vb.push_back(y);
    weights.push_back(weight);
  });
  if (va.empty()) throw InputError("no directions to align on standard input");
  const Alignment<Real> r = align_directions(va, vb, weights);
  Pose<Real> p;
  p.q_A_B = r.rotation;
  Record rec;
  write_pose(out, a.rotation.numeric, p, a.json, rec);
  Output& o = standard_output();
  if (a.json) {
    rec.json["rssd"] = json_number(r.rssd);
    rec.json["unique"] = r.unique;
    rec.json["count"] = va.size();
    if (r.covariance) {
      const auto& c = *r.covariance;
      rec.json["covariance"] = nlohmann::json::array();
      for (int row = 0; row < 3; ++row) {
        rec.json["covariance"].push_back({json_number(c(row, 0)), json_number(c(row, 1)), json_number(c(row, 2))});
      }
    } else {
      rec.json["covariance"] = nullptr;
    }
    o.write(rec.json.dump() + "\n");
    return;
  }
  append_record(o.text(), rec, Mode::text, ' ');
  std::string tail = "\n# rssd " + number(r.rssd) + "\n";
  if (!r.unique) {
    tail += "# not unique: every direction lies on one line, so any turn about it fits as well; this is the "
            "smallest rotation\n";
  }
  o.write(tail);
}

}  // namespace

void register_align(CLI::App& app) {
  auto args = std::make_shared<AlignArgs>();
  CLI::App* cmd = app.add_subcommand(
      "align",
      "Wahba's problem: reads 'xA yA zA xB yB zB [weight]' per line of standard input (one direction seen in\n"
      "frame A and in frame B) and prints ^A_B q, the frame rotation that best carries A coordinates to B\n"
      "coordinates (minimising the weighted sum of squared residuals ‖b − M·a‖²; --to and --convention choose how\n"
      "it is written), then '# rssd R', the root of that sum. With one direction (or all on one line) it prints the\n"
      "smallest rotation and says so.");
  add_rotation_options(cmd, args->rotation, false);
  cmd->add_flag("--json", args->json,
                "Print {\"quat\": [...], \"rssd\", \"unique\", \"count\", \"covariance\"} (covariance of the error in "
                "B coordinates for weights 1/σ², or null)");
  add_max_line_option(cmd, args->max_line_bytes);
  cmd->callback([args] { run(*args); });
}

}  // namespace quatframe::tool

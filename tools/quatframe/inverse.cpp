// quatframe inverse: A relative to B from B relative to A.
#include <quatframe/unit_quaternion.hpp>

#include "command.hpp"

namespace quatframe::tool {
namespace {

struct InverseArgs {
  RotationOptions rotation;
  StreamArgs stream;
  std::vector<std::string> values;
};

void run(const InverseArgs& a) {
  Side in, out;
  a.rotation.resolve(in, out);
  const StreamOptions so = a.stream.resolve();
  const Numeric& n = a.rotation.numeric;
  const bool json = so.mode == Mode::json;
  const auto invert = [&](const std::vector<Real>& v, Record& r) {
    const Pose<Real> p = read_pose<Real>(in, n, v.data(), v.size());
    Pose<Real> inv;
    inv.q_A_B = p.q_A_B.conjugate();
    // A's origin in B: −(^A_B M)·(B's origin in A).
    inv.origin_B_in_A = -transform(p.q_A_B, p.origin_B_in_A);
    inv.has_translation = p.has_translation;
    write_pose(out, n, inv, json, r);
  };
  run_records(a.values, so, column_names(out, so.mode != Mode::text), invert);
}

}  // namespace

void register_inverse(CLI::App& app) {
  auto args = std::make_shared<InverseArgs>();
  CLI::App* cmd = app.add_subcommand(
      "inverse", "The inverse of each rotation or transform: A relative to B from B relative to A (^B_A q = (^A_B q)*).");
  add_rotation_options(cmd, args->rotation, false);
  add_stream_options(cmd, args->stream);
  cmd->add_option("values", args->values, "One rotation on the command line (put -- before it)");
  cmd->callback([args] { run(*args); });
}

}  // namespace quatframe::tool

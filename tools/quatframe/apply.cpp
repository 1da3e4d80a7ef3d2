// quatframe apply: vectors or points carried by one rotation or transform.
#include <quatframe/unit_quaternion.hpp>

#include "command.hpp"

namespace quatframe::tool {
namespace {

struct ApplyArgs {
  RotationOptions rotation;
  StreamArgs stream;
  std::vector<std::string> by;
  std::string carry;
  bool points = false;
  std::vector<std::string> values;
};

void run(const ApplyArgs& a) {
  Side in, out;
  a.rotation.resolve(in, out);
  if (!a.rotation.to.empty()) throw UsageError("apply prints vectors: it takes no --to");
  const StreamOptions so = a.stream.resolve();
  if (a.carry != "a-to-b" && a.carry != "b-to-a") {
    throw UsageError("--carry takes a-to-b (vectors given in A come out in B) or b-to-a");
  }
  const std::vector<Real> rv = command_line_numbers(a.by);
  Pose<Real> pose;
  try {
    pose = read_pose<Real>(in, a.rotation.numeric, rv.data(), rv.size());
  } catch (const std::exception& e) {
    throw InputError(fmt::format("--by: {}", failure_message(e, rv)));
  }
  const bool to_b = a.carry == "a-to-b";
  const Quaternion<Real> q = to_b ? pose.q_A_B : pose.q_A_B.conjugate();
  using V = Vector3<Real>;
  const auto apply = [&](const std::vector<Real>& v, Record& r) {
    if (v.size() != 3) throw InputError(fmt::format("expected 3 numbers (x y z), got {}", v.size()));
    const V x(v[0], v[1], v[2]);
    V y;
    if (!a.points) {
      y = transform(q, x);
    } else if (to_b) {
      y = transform(q, V(x - pose.origin_B_in_A));  // B coordinates of a point given in A
    } else {
      y = transform(q, x) + pose.origin_B_in_A;  // A coordinates of a point given in B
    }
    // Components below 1e-15 of the largest are rounding residue of the rotation (as in frames).
    const Real largest = y.cwiseAbs().maxCoeff();
    for (int i = 0; i < 3; ++i) r.push(std::abs(y(i)) <= Real(1e-15) * largest ? Real(0) : y(i));
    if (so.mode == Mode::json) {
      r.json = {{a.points ? "point" : "vector", {json_number(y(0)), json_number(y(1)), json_number(y(2))}}};
    }
  };
  run_records(a.values, so, {"x", "y", "z"}, apply);
}

}  // namespace

void register_apply(CLI::App& app) {
  auto args = std::make_shared<ApplyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "apply",
      "Carry vectors (or, with --points, points) between the coordinates of A and B, where --by gives B relative to\n"
      "A (a rotation, or a transform with B's origin in A). --carry a-to-b: each line is given in A, the result is\n"
      "in B (the seed's ②: ^B v = ^A_B q ⊗ v ⊗ q*); b-to-a: the other way (what tf2's doTransform does with the\n"
      "pose of B in A). One vector per line of standard input, or three numbers after --.");
  add_rotation_options(cmd, args->rotation, false);
  add_stream_options(cmd, args->stream);
  cmd->add_option("--by", args->by, "The rotation or transform: B relative to A, in --format and --convention")
      ->required()
      ->allow_extra_args(false)
      ->expected(1, 16);
  cmd->add_option("--carry", args->carry, "a-to-b or b-to-a: which way the coordinates go (required)")->required();
  cmd->add_flag("--points", args->points, "The lines are points (translated too), not directions");
  cmd->add_option("values", args->values, "One vector x y z (put -- before it)");
  cmd->callback([args] { run(*args); });
}

}  // namespace quatframe::tool

// quatframe relative: the seed's ⑥ for two attitudes a line — the turn from A to B, its axis in G and in A.
#include <quatframe/attitude.hpp>

#include "command.hpp"

namespace quatframe::tool {
namespace {

struct RelativeArgs {
  RotationOptions rotation;
  StreamArgs stream;
  std::vector<std::string> values;
};

constexpr Real kPi = 3.141592653589793238462643383279502884L;

void run(const RelativeArgs& a) {
  Side in, out;
  a.rotation.resolve(in, out);
  if (!a.rotation.to.empty()) throw UsageError("relative prints an angle and two axes: it takes no --to");
  const StreamOptions so = a.stream.resolve();
  const Numeric& n = a.rotation.numeric;
  const std::size_t k = value_count(in);
  const auto relative = [&](const std::vector<Real>& v, Record& r) {
    if (v.size() != 2 * k) {
      throw InputError(fmt::format("expected two attitudes, {} numbers ({} each: {}), got {}", 2 * k, k,
                                   value_names(in), v.size()));
    }
    // Each attitude is the body relative to G (^G_A q); ⑥ takes ^A_G q, which carries A coordinates into G.
    const Quaternion<Real> a_to_g = read_pose<Real>(in, n, v.data(), k).q_A_B.conjugate();
    const Quaternion<Real> b_to_g = read_pose<Real>(in, n, v.data() + k, k).q_A_B.conjugate();
    const RelativeRotation<Real> rel = relative_rotation(a_to_g, b_to_g);
    const Real angle = n.degrees ? rel.angle * (180 / kPi) : rel.angle;
    r.push(angle);
    for (int i = 0; i < 3; ++i) r.push(rel.axis_in_global(i));
    for (int i = 0; i < 3; ++i) r.push(rel.axis_in_first(i));
    if (so.mode == Mode::json) {
      const auto arr = [](const Vector3<Real>& x) {
        return nlohmann::json{json_number(x(0)), json_number(x(1)), json_number(x(2))};
      };
      r.json = {{"angle", json_number(angle)},
                {"degrees", n.degrees},
                {"axis_in_global", arr(rel.axis_in_global)},
                {"axis_in_first", arr(rel.axis_in_first)}};
    }
  };
  const std::vector<std::string> names{"angle", "axis_G_x", "axis_G_y", "axis_G_z", "axis_A_x", "axis_A_y", "axis_A_z"};
  run_records(a.values, so, names, relative);
}

}  // namespace

void register_relative(CLI::App& app) {
  auto args = std::make_shared<RelativeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "relative",
      "The seed's ⑥ for two attitudes a line: A relative to G, then B relative to G (as tf gives poses in a\n"
      "global frame). Prints the angle that turns A into B, the axis in G, then the same axis in A's own\n"
      "coordinates: angle gx gy gz ax ay az. (The seed's ^A_C q and ^B_C q, which carry body coordinates into C,\n"
      "are the same numbers as the active quaternions of A and B relative to C: --convention eigen.)");
  add_rotation_options(cmd, args->rotation, false);
  add_stream_options(cmd, args->stream);
  cmd->add_option("values", args->values, "Both attitudes on the command line (put -- before them)");
  cmd->callback([args] { run(*args); });
}

}  // namespace quatframe::tool

// quatframe compose: chains of two rotations or transforms, A → B then B → C.
#include <quatframe/unit_quaternion.hpp>

#include "command.hpp"

namespace quatframe::tool {
namespace {

struct ComposeArgs {
  RotationOptions rotation;
  StreamArgs stream;
  std::vector<std::string> first, then, values;
};

/// C relative to A from B relative to A and C relative to B (in the frame sense ^A_C = ^B_C ⊗ ^A_B;
/// C's origin in A = B's origin in A + (C's origin in B) turned into A coordinates).
Pose<Real> chain(const Pose<Real>& b_in_a, const Pose<Real>& c_in_b) {
  Pose<Real> c;
  c.q_A_B = (c_in_b.q_A_B * b_in_a.q_A_B).normalized();
  c.origin_B_in_A = b_in_a.origin_B_in_A + transform(b_in_a.q_A_B.conjugate(), c_in_b.origin_B_in_A);
  c.has_translation = b_in_a.has_translation || c_in_b.has_translation;
  return c;
}

void run(const ComposeArgs& a) {
  Side in, out;
  a.rotation.resolve(in, out);
  const StreamOptions so = a.stream.resolve();
  const Numeric& n = a.rotation.numeric;
  const std::size_t k = value_count(in);
  const bool json = so.mode == Mode::json;
  if (!a.first.empty() && !a.then.empty()) throw UsageError("give --first or --then, not both");
  std::optional<Pose<Real>> fixed;
  const auto fixed_of = [&](const std::vector<std::string>& words, const char* option) {
    const std::vector<Real> v = command_line_numbers(words);
    try {
      return read_pose<Real>(in, n, v.data(), v.size());
    } catch (const std::exception& e) {
      throw InputError(fmt::format("{}: {}", option, failure_message(e, v)));
    }
  };
  if (!a.first.empty()) fixed = fixed_of(a.first, "--first");
  if (!a.then.empty()) fixed = fixed_of(a.then, "--then");
  const bool fixed_first = !a.first.empty();
  const auto compose = [&](const std::vector<Real>& v, Record& r) {
    if (fixed) {
      const Pose<Real> line = read_pose<Real>(in, n, v.data(), v.size());
      write_pose(out, n, fixed_first ? chain(*fixed, line) : chain(line, *fixed), json, r);
      return;
    }
    if (v.size() != 2 * k) {
      throw InputError(fmt::format("expected two rotations, {} numbers ({} each: {}), got {}", 2 * k, k,
                                   value_names(in), v.size()));
    }
    write_pose(out, n, chain(read_pose<Real>(in, n, v.data(), k), read_pose<Real>(in, n, v.data() + k, k)), json, r);
  };
  run_records(a.values, so, column_names(out, so.mode != Mode::text), compose);
}

}  // namespace

void register_compose(CLI::App& app) {
  auto args = std::make_shared<ComposeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compose",
      "Chain two rotations (or transforms): the first is B relative to A, the second C relative to B; prints C\n"
      "relative to A (the seed's ^A_C q = ^B_C q ⊗ ^A_B q). The order is the chain A → B → C in every convention.\n"
      "Each line of standard input holds both, or --first / --then fixes one and each line holds the other.");
  add_rotation_options(cmd, args->rotation, false);
  add_stream_options(cmd, args->stream);
  cmd->add_option("--first", args->first, "The fixed first link (B relative to A); each line is C relative to B")
      ->allow_extra_args(false)
      ->expected(1, 16);
  cmd->add_option("--then", args->then, "The fixed second link (C relative to B); each line is B relative to A")
      ->allow_extra_args(false)
      ->expected(1, 16);
  cmd->add_option("values", args->values, "Both rotations on the command line (put -- before them)");
  cmd->callback([args] { run(*args); });
}

}  // namespace quatframe::tool

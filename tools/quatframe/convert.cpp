// quatframe convert: one rotation or rigid transform from one representation (and convention) to another.
#include "command.hpp"

namespace quatframe::tool {
namespace {

struct ConvertArgs {
  RotationOptions rotation;
  StreamArgs stream;
  std::vector<std::string> values;
};

void run(const ConvertArgs& a) {
  Side in, out;
  a.rotation.resolve(in, out);
  const StreamOptions so = a.stream.resolve();
  const Numeric& n = a.rotation.numeric;
  const bool json = so.mode == Mode::json;
  const auto convert = [&](const std::vector<Real>& v, Record& r) {
    if (n.fast) {
      write_pose(out, n, read_pose<double>(in, n, v.data(), v.size()), json, r);
    } else {
      write_pose(out, n, read_pose<Real>(in, n, v.data(), v.size()), json, r);
    }
  };
  run_records(a.values, so, column_names(out, so.mode != Mode::text), convert);
}

}  // namespace

void register_convert(CLI::App& app) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* cmd = app.add_subcommand(
      "convert",
      "Convert a rotation ^A_B (B relative to A), or a rigid transform, between representations and conventions.\n"
      "Formats: quat (w x y z, or x y z w by the convention), matrix (9 numbers, row-major), axis-angle (ax ay az\n"
      "angle: B = A turned by angle about the axis given in A), rotvec (3 numbers), euler (3 angles in the order\n"
      "applied), mrp (tan(θ/4)·axis), gibbs (tan(θ/2)·axis), matrix4 (16 numbers, the homogeneous matrix), xyz-quat\n"
      "(B's origin in A, then the quaternion), xyz-ypr (B's origin in A, then yaw pitch roll: static_transform_publisher).\n"
      "With no VALUES, reads one per line from standard input and writes one result per line.");
  add_rotation_options(cmd, args->rotation, true);
  add_stream_options(cmd, args->stream);
  cmd->add_option("values", args->values, "The numbers of one rotation (put -- before them if the first is negative)");
  cmd->callback([args] { run(*args); });
}

}  // namespace quatframe::tool

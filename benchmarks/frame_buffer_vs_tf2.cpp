// quatframe::FrameBuffer beside tf2::BufferCore (Debian libtf2-dev, ROS 1's geometry2 0.7) in one
// binary, on the same tree, the same motion and the same lookups:
//
//   map →(50 Hz) odom →(1 kHz) base_link → torso → shoulder → elbow → wrist → camera (static)
//                                 base_link → laser (static)
//
// 10 s of samples in a 10 s cache. Lookups map ← camera (8 links: two moving, six static) at
// random times inside the data, and at the latest common time; inserts of odom → base_link at
// 1 kHz stream time in the steady state (each insert also drops the oldest). Lookups run in 1 and
// 2 threads on one shared buffer (->Threads). Counters: items/s.
//
//   quatframe_frame_buffer_benchmarks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <geometry_msgs/TransformStamped.h>
#include <tf2/buffer_core.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <quatframe/frame_buffer.hpp>
#include <random>
#include <string>
#include <vector>

namespace {

using ns = std::chrono::nanoseconds;

struct Pose {
  double x, y, z, qx, qy, qz, qw;
};
Pose yawed(double yaw, double x, double y, double z) { return {x, y, z, 0, 0, std::sin(yaw / 2), std::cos(yaw / 2)}; }

struct Link {
  std::string parent, child;
  Pose pose;
};
const std::vector<Link>& static_links() {
  static const std::vector<Link> links = {
      {"base_link", "torso", yawed(0.1, 0.0, 0.0, 0.4)}, {"torso", "shoulder", yawed(-0.2, 0.1, 0.2, 0.3)},
      {"shoulder", "elbow", yawed(0.3, 0.3, 0.0, 0.0)},  {"elbow", "wrist", yawed(-0.4, 0.25, 0.0, 0.0)},
      {"wrist", "camera", yawed(0.5, 0.05, 0.0, 0.02)},  {"base_link", "laser", yawed(0.0, 0.2, 0.0, 0.15)},
  };
  return links;
}
Pose odom_in_map(double t) { return yawed(0.01 * t, 0.02 * t, -0.01 * t, 0); }
Pose base_in_odom(double t) { return yawed(0.5 * t, 0.4 * t, 0.1 * std::sin(t), 0); }

constexpr std::int64_t kSecond = 1000000000;
constexpr std::int64_t kSpan = 10 * kSecond;

struct QuatframeSide {
  quatframe::FrameBuffer buffer{std::chrono::seconds(10)};
  static quatframe::RigidTransform<double> rigid(const Pose& p) {
    return {quatframe::Quaternion<double>(p.qw, p.qx, p.qy, p.qz), quatframe::Vector3<double>(p.x, p.y, p.z)};
  }
  void set(const std::string& parent, const std::string& child, std::int64_t t, const Pose& p) {
    benchmark::DoNotOptimize(buffer.set_transform(parent, child, ns(t), rigid(p)));
  }
  void set_static(const std::string& parent, const std::string& child, const Pose& p) {
    buffer.set_static_transform(parent, child, rigid(p));
  }
  double lookup(const std::string& target, const std::string& source, std::int64_t t) const {
    return buffer.lookup(target, source, ns(t)).target_from_source.translation.x();
  }
  double lookup_latest(const std::string& target, const std::string& source) const {
    return buffer.lookup(target, source, quatframe::FrameBuffer::latest).target_from_source.translation.x();
  }
};

struct Tf2Side {
  tf2::BufferCore buffer{ros::Duration(10.0)};
  static geometry_msgs::TransformStamped stamped(const std::string& parent, const std::string& child, std::int64_t t,
                                                 const Pose& p) {
    geometry_msgs::TransformStamped s;
    s.header.frame_id = parent;
    s.child_frame_id = child;
    s.header.stamp.fromNSec(static_cast<std::uint64_t>(t));
    s.transform.translation.x = p.x;
    s.transform.translation.y = p.y;
    s.transform.translation.z = p.z;
    s.transform.rotation.x = p.qx;
    s.transform.rotation.y = p.qy;
    s.transform.rotation.z = p.qz;
    s.transform.rotation.w = p.qw;
    return s;
  }
  void set(const std::string& parent, const std::string& child, std::int64_t t, const Pose& p) {
    benchmark::DoNotOptimize(buffer.setTransform(stamped(parent, child, t, p), "bench"));
  }
  void set_static(const std::string& parent, const std::string& child, const Pose& p) {
    buffer.setTransform(stamped(parent, child, 0, p), "bench", true);
  }
  double lookup(const std::string& target, const std::string& source, std::int64_t t) const {
    ros::Time at;
    at.fromNSec(static_cast<std::uint64_t>(t));
    return buffer.lookupTransform(target, source, at).transform.translation.x;
  }
  double lookup_latest(const std::string& target, const std::string& source) const {
    return buffer.lookupTransform(target, source, ros::Time(0)).transform.translation.x;
  }
};

/// 10 s of the robot's data, t in (1 s, 11 s]; stamps start at 1 s (tf2's time 0 means "latest").
template <typename Side>
void fill(Side& side) {
  for (const Link& l : static_links()) side.set_static(l.parent, l.child, l.pose);
  for (std::int64_t k = 0; k <= 10000; ++k) {
    const std::int64_t t = kSecond + k * 1000000;
    side.set("odom", "base_link", t, base_in_odom(static_cast<double>(t) * 1e-9));
    if (k % 20 == 0) side.set("map", "odom", t, odom_in_map(static_cast<double>(t) * 1e-9));
  }
}

template <typename Side>
const Side& filled() {
  static const Side* side = [] {
    auto* s = new Side;  // NOLINT(cppcoreguidelines-owning-memory): lives as long as the program
    fill(*s);
    return s;
  }();
  return *side;
}

const std::vector<std::int64_t>& lookup_times() {
  static const std::vector<std::int64_t> times = [] {
    std::mt19937_64 rng(11);
    std::vector<std::int64_t> t(4096);
    for (std::int64_t& v : t) v = kSecond + static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(kSpan));
    return t;
  }();
  return times;
}

template <typename Side>
void BM_LookupInterpolated(benchmark::State& state) {
  const Side& side = filled<Side>();
  const std::vector<std::int64_t>& times = lookup_times();
  std::size_t i = static_cast<std::size_t>(state.thread_index()) * 977;
  for (auto _ : state) {
    benchmark::DoNotOptimize(side.lookup("map", "camera", times[i++ & 4095]));
  }
  state.SetItemsProcessed(state.iterations());
}

template <typename Side>
void BM_LookupLatest(benchmark::State& state) {
  const Side& side = filled<Side>();
  for (auto _ : state) benchmark::DoNotOptimize(side.lookup_latest("map", "camera"));
  state.SetItemsProcessed(state.iterations());
}

template <typename Side>
void BM_Insert(benchmark::State& state) {
  // A buffer of its own, filled, then a stream of new newest samples (each drops the oldest).
  Side side;
  fill(side);
  std::int64_t t = kSecond + kSpan;
  for (auto _ : state) {
    t += 1000000;
    side.set("odom", "base_link", t, base_in_odom(static_cast<double>(t) * 1e-9));
  }
  state.SetItemsProcessed(state.iterations());
}

/// The two agree on every lookup time (translation x to 1e-9), or the comparison is meaningless.
void BM_SidesAgree(benchmark::State& state) {
  double worst = 0;
  for (auto _ : state) {
    for (const std::int64_t t : lookup_times()) {
      worst = std::max(worst, std::abs(filled<QuatframeSide>().lookup("map", "camera", t) -
                                       filled<Tf2Side>().lookup("map", "camera", t)));
    }
  }
  state.counters["max_difference_m"] = worst;
  if (!(worst < 1e-9)) state.SkipWithError("quatframe and tf2 disagree");
}

BENCHMARK(BM_SidesAgree)->Iterations(1);
BENCHMARK_TEMPLATE(BM_LookupInterpolated, QuatframeSide)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK_TEMPLATE(BM_LookupInterpolated, Tf2Side)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK_TEMPLATE(BM_LookupLatest, QuatframeSide)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK_TEMPLATE(BM_LookupLatest, Tf2Side)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK_TEMPLATE(BM_Insert, QuatframeSide);
BENCHMARK_TEMPLATE(BM_Insert, Tf2Side);

}  // namespace

BENCHMARK_MAIN();

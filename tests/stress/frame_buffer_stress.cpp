// Stress test of quatframe::FrameBuffer under real threads, meant to run under ThreadSanitizer
// (scripts/test builds it with clang -fsanitize=thread) and, shorter, in the normal suite.
//
//   frame_buffer_stress [SECONDS] [READERS]
//
// Two writers at 1 kHz of wall time (std::this_thread::sleep_until): "odom → base" (the base
// drives +x at 0.4 m/s, turning 0.5 rad/s about z) and "base → arm" (the arm turns −0.3 rad/s
// about z at (0.2, 0, 0.3)), stamped with the steady clock. A third writer updates the static
// "arm → camera" every 10 ms to the same value. READERS threads (default 2) look up continuously:
// odom ← camera at the latest common time, and at random times of the last 50 ms, and check each
// result against the closed-form motion (slerp and linear interpolation reproduce a constant-rate
// turn about one axis and a straight line, so the answer is known to rounding). At the end: every
// insert was stored (none too old, none lost), each link holds the samples of its window, and no
// result was wrong. Prints lookups and inserts per second. Exit status 0 only when all holds.
#include <quatframe/frame_buffer.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
using quatframe::FrameBuffer;
using RT = quatframe::RigidTransform<double>;
using Q = quatframe::Quaternion<double>;
using V = quatframe::Vector3<double>;

constexpr double kSpeed = 0.4, kBaseTurn = 0.5, kArmTurn = -0.3;

RT turned_z(double angle, const V& origin) { return {Q(std::cos(angle / 2), 0, 0, std::sin(angle / 2)), origin}; }
RT base_in_odom(double t) { return turned_z(kBaseTurn * t, V(kSpeed * t, 0, 0)); }
RT arm_in_base(double t) { return turned_z(kArmTurn * t, V(0.2, 0, 0.3)); }
const RT kCameraInArm = turned_z(0.25, V(0.05, 0.01, 0.1));
/// odom ← camera at t, by hand: yaw (0.5 − 0.3) t + 0.25, origin base + Rz(0.5t)(arm + Rz(−0.3t) camera).
RT camera_in_odom(double t) {
  const double yb = kBaseTurn * t, ya = yb + kArmTurn * t;
  const V arm(kSpeed * t + 0.2 * std::cos(yb), 0.2 * std::sin(yb), 0.3);
  const V cam(arm.x() + 0.05 * std::cos(ya) - 0.01 * std::sin(ya), arm.y() + 0.05 * std::sin(ya) + 0.01 * std::cos(ya),
              0.4);
  return turned_z(ya + 0.25, cam);
}

bool close(const RT& got, const RT& want, double tol) {
  const Q& a = got.rotation;
  const Q& b = want.rotation;
  const double dot = a.w() * b.w() + a.x() * b.x() + a.y() * b.y() + a.z() * b.z();
  return std::abs(std::abs(dot) - 1) < tol && (got.translation - want.translation).norm() < tol;
}

double seconds_of(std::chrono::nanoseconds t) { return static_cast<double>(t.count()) * 1e-9; }
double elapsed_at_stop(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

int main(int argc, char** argv) {
  const double run_seconds = argc > 1 ? std::atof(argv[1]) : 5.0;
  const int readers = argc > 2 ? std::atoi(argv[2]) : 2;
  if (!(run_seconds > 0) || readers < 1) {
    std::fprintf(stderr, "usage: frame_buffer_stress [SECONDS > 0] [READERS >= 1]\n");
    return 2;
  }
  const std::chrono::nanoseconds window = std::chrono::milliseconds(200);
  FrameBuffer buffer(window);
  const Clock::time_point start = Clock::now();
  const Clock::time_point stop =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(run_seconds));
  auto stamp_now = [&] { return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - start); };

  // Seed both links at t = 0 so that readers find a path from the start.
  buffer.set_static_transform("arm", "camera", kCameraInArm);
  (void)buffer.set_transform("odom", "base", std::chrono::nanoseconds(0), base_in_odom(0));
  (void)buffer.set_transform("base", "arm", std::chrono::nanoseconds(0), arm_in_base(0));

  std::atomic<bool> done{false};
  std::atomic<long> inserts{0}, not_stored{0}, lookups{0}, wrong{0}, refused{0};

  auto writer = [&](const char* parent, const char* child, RT (*motion)(double)) {
    Clock::time_point next = start;
    while (Clock::now() < stop) {
      next += std::chrono::milliseconds(1);
      std::this_thread::sleep_until(next);
      const std::chrono::nanoseconds t = stamp_now();
      if (buffer.set_transform(parent, child, t, motion(seconds_of(t))) != quatframe::Insert::added) ++not_stored;
      ++inserts;
    }
  };
  auto static_writer = [&] {
    while (Clock::now() < stop) {
      buffer.set_static_transform("arm", "camera", kCameraInArm);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  };
  auto reader = [&](unsigned seed) {
    std::mt19937_64 rng(seed);
    while (!done.load(std::memory_order_relaxed)) {
      quatframe::Availability why;
      // At the latest common time: refused only when one writer fell so far behind the other that
      // the other's window no longer reaches back to it (a loaded machine), as tf2 would.
      const auto latest = buffer.try_lookup("odom", "camera", FrameBuffer::latest, &why);
      if (!latest) {
        if (why.code != quatframe::ErrorCode::out_of_range) ++wrong;
        ++refused;
        lookups += 1;
        continue;
      }
      if (!close(latest->target_from_source, camera_in_odom(seconds_of(latest->stamp)), 1e-9)) ++wrong;
      const std::chrono::nanoseconds at = latest->stamp - std::chrono::nanoseconds(rng() % 50000000);
      if (const auto r = buffer.try_lookup("odom", "camera", at, &why)) {
        if (r->stamp != at || !close(r->target_from_source, camera_in_odom(seconds_of(at)), 1e-9)) ++wrong;
      } else if (why.code != quatframe::ErrorCode::out_of_range) {
        ++wrong;  // only the window moving past `at` may refuse
      } else {
        ++refused;
      }
      lookups += 2;
    }
  };

  std::vector<std::thread> threads;
  threads.reserve(static_cast<std::size_t>(readers) + 3);
  for (int i = 0; i < readers; ++i) threads.emplace_back(reader, 17U + static_cast<unsigned>(i));
  threads.emplace_back(writer, "odom", "base", &base_in_odom);
  threads.emplace_back(writer, "base", "arm", &arm_in_base);
  threads.emplace_back(static_writer);
  // The writers and the static writer stop by the clock; then the readers.
  for (std::size_t i = static_cast<std::size_t>(readers); i < threads.size(); ++i) threads[i].join();
  done = true;
  for (int i = 0; i < readers; ++i) threads[static_cast<std::size_t>(i)].join();
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();

  // Each link holds its window and no more: the span of its samples is at most the cache time,
  // the newest is recent (within 0.1 s of the end), and no link holds more than was inserted.
  bool window_ok = true;
  std::size_t held = 0;
  for (const char* link : {"base", "arm"}) {
    const auto range = buffer.time_range(link);
    window_ok = window_ok && range && range->second - range->first <= window &&
                seconds_of(range->second) > elapsed_at_stop(start) - 0.1;
    held += buffer.sample_count(link);
  }
  window_ok = window_ok && held <= static_cast<std::size_t>(inserts.load()) + 2;
  const std::size_t base_samples = buffer.sample_count("base");
  const std::size_t arm_samples = buffer.sample_count("arm");

  std::printf(
      "frame_buffer_stress: %.1f s, %d readers: %.0f lookups/s, %.0f inserts/s (%ld inserts), "
      "%ld refused (the window moved past the time), %ld wrong, %ld not stored, window holds %zu and %zu samples\n",
      elapsed, readers, static_cast<double>(lookups.load()) / elapsed, static_cast<double>(inserts.load()) / elapsed,
      inserts.load(), refused.load(), wrong.load(), not_stored.load(), base_samples, arm_samples);
  const bool ok = wrong == 0 && not_stored == 0 && window_ok && lookups > 0 && inserts > 0;
  if (!ok) std::fprintf(stderr, "frame_buffer_stress: FAILED\n");
  return ok ? 0 : 1;
}

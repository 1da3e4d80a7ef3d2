// The runtime frame graph: the seed's frames, chains with origins, errors, moving frames.
// References: the seed's numbers (READING.md) and hand-computed poses.
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "test_helpers.hpp"

namespace {

using quatframe::ErrorCode;
using quatframe::FrameGraph;
using Q = quatframe::Quaternion<double>;
using V = quatframe::Vector3<double>;
using RT = quatframe::RigidTransform<double>;
constexpr double eps = std::numeric_limits<double>::epsilon();
const double pi = std::acos(-1.0);
const double h = std::sqrt(0.5);

/// The pose of a frame that is its parent turned by angle about axis (in the parent), origin o.
RT turned(const V& axis, double angle, const V& origin = V::Zero()) {
  return {quatframe::quaternion_from_axis_angle(axis, angle).conjugate(), origin};
}

FrameGraph seed() {
  FrameGraph g;
  g.add_root("A");
  g.add_frame("B", "A", turned(V(0, 0, 1), pi / 2));
  g.add_frame("C", "A", turned(V(0, 1, 0), pi / 2));
  return g;
}

using qf_test::code_of;

TEST(FrameGraph, EveryPairOfTheSeedsFrames) {
  const FrameGraph g = seed();
  // lookup(to, from).rotation is ^from_to q.
  EXPECT_TRUE(qf_test::same_rotation(g.lookup("B", "A").rotation, Q(h, 0, 0, -h), 4 * eps));
  EXPECT_TRUE(qf_test::same_rotation(g.lookup("C", "A").rotation, Q(h, 0, -h, 0), 4 * eps));
  EXPECT_TRUE(qf_test::same_rotation(g.lookup("C", "B").rotation, Q(0.5, -0.5, -0.5, 0.5), 4 * eps));
  EXPECT_TRUE(qf_test::same_rotation(g.lookup("A", "B").rotation, Q(h, 0, 0, h), 4 * eps));
  EXPECT_TRUE(qf_test::same_rotation(g.lookup("A", "C").rotation, Q(h, 0, h, 0), 4 * eps));
  EXPECT_TRUE(qf_test::same_rotation(g.lookup("B", "C").rotation, Q(0.5, 0.5, 0.5, -0.5), 4 * eps));
  EXPECT_TRUE(qf_test::same_rotation(g.lookup("A", "A").rotation, Q(), 0));
  // A's x in B is −y of B; in C it is z of C; B's x in C is y of C (② and ④).
  EXPECT_TRUE(qf_test::near_mat(g.lookup("B", "A").apply_to_direction(V(1, 0, 0)), V(0, -1, 0), 4 * eps));
  EXPECT_TRUE(qf_test::near_mat(g.lookup("C", "A").apply_to_direction(V(1, 0, 0)), V(0, 0, 1), 4 * eps));
  EXPECT_TRUE(qf_test::near_mat(g.lookup("C", "B").apply_to_direction(V(1, 0, 0)), V(0, 1, 0), 4 * eps));
  Eigen::Matrix3d M_BC;
  M_BC << 0, 0, -1, 1, 0, 0, 0, -1, 0;
  EXPECT_TRUE(qf_test::near_mat(quatframe::matrix_from_quaternion(g.lookup("C", "B").rotation), M_BC, 4 * eps));
  // ⑥ with C as the global frame: axis (−1, 0, 0) in C, (0, 0, 1) in A, 90°.
  const auto rel = quatframe::relative_rotation(g.lookup("C", "A").rotation, g.lookup("C", "B").rotation);
  EXPECT_NEAR(rel.angle, pi / 2, 4 * eps);
  EXPECT_TRUE(qf_test::near_mat(rel.axis_in_global, V(-1, 0, 0), 4 * eps));
  EXPECT_TRUE(qf_test::near_mat(rel.axis_in_first, V(0, 0, 1), 4 * eps));
}

TEST(FrameGraph, ChainsWithOrigins) {
  // world → base (origin (1, 2, 0), turned 90° about z) → camera (origin (0, 0, 1) in base, no turn)
  FrameGraph g;
  g.add_root("world");
  g.add_frame("base", "world", turned(V(0, 0, 1), pi / 2, V(1, 2, 0)));
  g.add_frame("camera", "base", turned(V(1, 0, 0), 0.0, V(0, 0, 1)));
  g.add_frame("wheel", "base", turned(V(0, 0, 1), 0.0, V(0.5, 0, 0)));
  // camera's origin in world: (1, 2, 1); a point 1 m along camera x = base x = world y: (1, 3, 1)
  EXPECT_TRUE(qf_test::near_mat(g.lookup("world", "camera").apply_to_point(V(0, 0, 0)), V(1, 2, 1), 8 * eps));
  EXPECT_TRUE(qf_test::near_mat(g.lookup("world", "camera").apply_to_point(V(1, 0, 0)), V(1, 3, 1), 8 * eps));
  EXPECT_TRUE(qf_test::near_mat(g.lookup("world", "camera").apply_to_direction(V(1, 0, 0)), V(0, 1, 0), 8 * eps));
  // sibling to sibling through base: wheel's origin seen from camera is (0.5, 0, −1)
  EXPECT_TRUE(qf_test::near_mat(g.lookup("camera", "wheel").apply_to_point(V(0, 0, 0)), V(0.5, 0, -1), 8 * eps));
  EXPECT_TRUE(qf_test::near_mat(g.lookup("camera", "world").apply_to_point(V(1, 3, 1)), V(1, 0, 0), 8 * eps));
  const auto list = g.frames();
  ASSERT_EQ(list.size(), 4u);
  EXPECT_EQ(list[0].name, "world");
  EXPECT_EQ(list[1].name, "base");
  EXPECT_EQ(list[1].depth, 1);
  EXPECT_EQ(list[2].name, "camera");
  EXPECT_EQ(list[2].parent, "base");
  EXPECT_EQ(list[3].name, "wheel");
}

TEST(FrameGraph, ErrorsLeaveTheGraphUnchanged) {
  FrameGraph g = seed();
  const auto before = g.frames().size();
  EXPECT_EQ(code_of([&] { g.add_frame("B", "A", RT::identity()); }), ErrorCode::duplicate_frame);
  EXPECT_EQ(code_of([&] { g.add_root("A"); }), ErrorCode::duplicate_frame);
  EXPECT_EQ(code_of([&] { g.add_frame("D", "Z", RT::identity()); }), ErrorCode::unknown_frame);
  EXPECT_EQ(code_of([&] { g.add_frame("D", "D", RT::identity()); }), ErrorCode::cycle);
  EXPECT_EQ(code_of([&] { g.add_frame("D", "A", RT{Q(2, 0, 0, 0), V::Zero()}); }), ErrorCode::not_unit);
  EXPECT_EQ(code_of([&] { g.add_frame("D", "A", RT{Q(), V(0, std::nan(""), 0)}); }), ErrorCode::non_finite);
  EXPECT_EQ(code_of([&] { g.add_frame("", "A", RT::identity()); }), ErrorCode::unknown_frame);
  EXPECT_EQ(g.frames().size(), before);
  EXPECT_FALSE(g.contains("D"));
  g.add_root("R");
  g.add_frame("S", "R", RT::identity());
  try {
    (void)g.lookup("S", "B");
    FAIL();
  } catch (const quatframe::Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::disconnected);
    EXPECT_STREQ(e.what(), "frames 'B' and 'S' are in separate trees (roots 'A' and 'R')");
  }
  EXPECT_EQ(code_of([&] { (void)g.lookup("A", "nowhere"); }), ErrorCode::unknown_frame);
}

TEST(FrameGraph, MovingFrameInterpolatesAndRefusesToExtrapolate) {
  FrameGraph g;
  g.add_root("world");
  g.add_moving_frame("robot", "world", 100.0);
  g.add_frame("sensor", "robot", turned(V(1, 0, 0), 0.0, V(0, 1, 0)));
  g.add_sample("robot", 2.0, turned(V(0, 0, 1), pi / 2, V(2, 0, 0)));  // out of order on purpose
  g.add_sample("robot", 0.0, turned(V(0, 0, 1), 0.0, V(0, 0, 0)));
  // at t = 1: turned 45° about z, origin (1, 0, 0)
  const RT mid = g.lookup("world", "robot", 1.0);
  EXPECT_TRUE(qf_test::same_rotation(mid.rotation, Q(std::cos(pi / 8), 0, 0, std::sin(pi / 8)), 4 * eps));
  EXPECT_TRUE(qf_test::near_mat(mid.translation, V(1, 0, 0), 4 * eps));
  // at t = 0.5 the sensor (1 m along robot y) is at (0.5, 0, 0) + R(22.5°)·(0, 1, 0)
  const V sensor = g.lookup("world", "sensor", 0.5).apply_to_point(V::Zero());
  EXPECT_TRUE(qf_test::near_mat(sensor, V(0.5 - std::sin(pi / 8), std::cos(pi / 8), 0), 8 * eps));
  // exactly at a sample
  EXPECT_TRUE(qf_test::near_mat(g.lookup("world", "robot", 2.0).translation, V(2, 0, 0), 0));
  try {
    (void)g.lookup("world", "sensor", 2.5);
    FAIL();
  } catch (const quatframe::Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::out_of_range);
    EXPECT_STREQ(e.what(), "time 2.5 is outside the data of frame 'robot': [0, 2]");
  }
  EXPECT_EQ(code_of([&] { (void)g.lookup("world", "robot", -0.1); }), ErrorCode::out_of_range);
  EXPECT_EQ(code_of([&] { (void)g.lookup("world", "robot"); }), ErrorCode::needs_time);
  // asked to, it extrapolates: t = 3 is 135°, origin (3, 0, 0)
  const RT ex = g.lookup("world", "robot", 3.0, quatframe::Extrapolation::allow);
  EXPECT_TRUE(qf_test::same_rotation(ex.rotation, Q(std::cos(3 * pi / 8), 0, 0, std::sin(3 * pi / 8)), 8 * eps));
  EXPECT_TRUE(qf_test::near_mat(ex.translation, V(3, 0, 0), 8 * eps));
  EXPECT_EQ(code_of([&] { g.add_sample("sensor", 1.0, RT::identity()); }), ErrorCode::needs_time);
  EXPECT_EQ(code_of([&] { g.add_sample("robot", std::nan(""), RT::identity()); }), ErrorCode::non_finite);
  // static frames answer at any time
  EXPECT_TRUE(qf_test::near_mat(g.lookup("robot", "sensor", 123.0).translation, V(0, 1, 0), 0));
}

TEST(FrameGraph, WindowBoundsMemory) {
  FrameGraph g;
  g.add_root("world");
  g.add_moving_frame("robot", "world", 5.0);
  for (int i = 0; i <= 1000; ++i) g.add_sample("robot", 0.1 * i, turned(V(0, 0, 1), 0.001 * i, V(0.1 * i, 0, 0)));
  EXPECT_LE(g.sample_count("robot"), 52u);
  const auto [first, last] = g.time_range("robot");
  EXPECT_NEAR(last, 100.0, 1e-9);
  EXPECT_GE(first, 95.0 - 1e-9);
  EXPECT_EQ(code_of([&] { (void)g.lookup("world", "robot", 50.0); }), ErrorCode::out_of_range);
  EXPECT_NEAR(g.lookup("world", "robot", 97.05).translation.x(), 97.05, 1e-12);
}

TEST(FrameGraph, LatestCommonTimeOfAPath) {
  // tf2's getLatestCommonTime on the graph: the smallest newest sample time of the moving frames
  // below the lowest common ancestor; none for a static path.
  FrameGraph g;
  g.add_root("world");
  g.add_moving_frame("odom", "world", 0);
  g.add_moving_frame("base", "odom", 0);
  g.add_frame("camera", "base", RT::identity());
  g.add_frame("mast", "world", RT::identity());
  g.add_sample("odom", 1.0, RT::identity());
  g.add_sample("odom", 4.0, RT::identity());
  g.add_sample("base", 2.0, RT::identity());
  g.add_sample("base", 3.5, RT::identity());
  EXPECT_EQ(g.latest_common_time("world", "camera"), 3.5);
  EXPECT_EQ(g.latest_common_time("camera", "world"), 3.5);
  EXPECT_EQ(g.latest_common_time("odom", "world"), 4.0);
  EXPECT_EQ(g.latest_common_time("odom", "camera"), 3.5);  // odom's own link is above the ancestor
  EXPECT_EQ(g.latest_common_time("mast", "world"), std::nullopt);
  EXPECT_EQ(g.latest_common_time("camera", "base"), std::nullopt);
  g.add_moving_frame("drone", "world", 0);
  EXPECT_EQ(qf_test::code_of([&] { (void)g.latest_common_time("drone", "world"); }), ErrorCode::out_of_range);
  EXPECT_EQ(qf_test::code_of([&] { g.add_root("/map"); }), ErrorCode::bad_frame_name);
}

// ---------------------------------------------------------------- issue 26: bounded on any input

TEST(FrameGraph, FramesWalksADeepChainWithoutRecursion) {
  // frames() recursed once per level (and scanned every frame at each): 200 000 levels overflowed.
  FrameGraph g;
  g.add_root("f0");
  const int n = 200000;
  for (int i = 1; i < n; ++i) g.add_frame("f" + std::to_string(i), "f" + std::to_string(i - 1), RT::identity());
  const auto list = g.frames();
  ASSERT_EQ(list.size(), static_cast<std::size_t>(n));
  for (int i = 0; i < n; i += 9999) {
    EXPECT_EQ(list[static_cast<std::size_t>(i)].name, "f" + std::to_string(i));
    EXPECT_EQ(list[static_cast<std::size_t>(i)].depth, i);
  }
  EXPECT_TRUE(qf_test::same_rotation(g.lookup("f0", "f199999").rotation, Q(), 0));
}

TEST(FrameGraph, FramesListsManySiblingsOnce) {
  // Each frame scanned all others for its children: 100 000 siblings took minutes. The order is
  // each tree depth first, children in the order added, interleaved trees included.
  FrameGraph g;
  g.add_root("world");
  g.add_root("other");
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    g.add_frame("s" + std::to_string(i), i % 2 == 0 ? "world" : "other", RT::identity());
    if (i == 10) g.add_frame("child_of_s3", "s3", RT::identity());
  }
  const auto start = std::chrono::steady_clock::now();
  const auto list = g.frames();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(list.size(), static_cast<std::size_t>(n + 3));
  EXPECT_EQ(list[0].name, "world");
  EXPECT_EQ(list[1].name, "s0");
  EXPECT_EQ(list[2].name, "s2");
  EXPECT_EQ(list[3].name, "s4");
  EXPECT_EQ(list[n / 2 + 1].name, "other");
  EXPECT_EQ(list[n / 2 + 2].name, "s1");
  EXPECT_EQ(list[n / 2 + 3].name, "s3");
  EXPECT_EQ(list[n / 2 + 4].name, "child_of_s3");
  EXPECT_EQ(list[n / 2 + 4].depth, 2);
  EXPECT_EQ(list[n / 2 + 5].name, "s5");
  // Linear: well under a second here; the quadratic scan took minutes. (The generous bound is
  // there so that the test fails, rather than hangs, if it ever comes back.)
  EXPECT_LT(seconds, 20.0);
}

TEST(FrameGraph, ASecondSampleAtTheSameTimeIsAnError) {
  // It silently replaced the first.
  FrameGraph g;
  g.add_root("world");
  g.add_moving_frame("robot", "world", 0);
  g.add_sample("robot", 2.0, RT{Q(), V(1, 0, 0)});
  g.add_sample("robot", 1.0, RT{Q(), V(0, 0, 0)});
  try {
    g.add_sample("robot", 2.0, RT{Q(), V(5, 0, 0)});
    FAIL() << "accepted";
  } catch (const quatframe::Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::not_increasing);
    EXPECT_STREQ(e.what(), "moving frame 'robot' already has a sample at time 2: each sample needs its own time");
  }
  EXPECT_EQ(g.sample_count("robot"), 2u);
  EXPECT_EQ(g.lookup("world", "robot", 2.0).translation.x(), 1.0);
}

TEST(FrameGraph, TimeArithmeticAtTheEndsOfTheDoubles) {
  FrameGraph g;
  g.add_root("world");
  // Samples 5e-324 s apart (the smallest double): every lookup between or beyond them is a unit
  // rotation, or an error that says why.
  g.add_moving_frame("tiny", "world", 0);
  g.add_sample("tiny", 0.0, RT{Q(), V(0, 0, 0)});
  g.add_sample("tiny", 5e-324, turned(V(0, 0, 1), 3.0, V(1, 0, 0)));
  for (const double t : {-1.0, -1e-300, 0.0, 5e-324, 1e-320, 1e-300, 1e-10, 1.0, 1e300}) {
    try {
      const RT x = g.lookup("world", "tiny", t, quatframe::Extrapolation::allow);
      EXPECT_NEAR(x.rotation.norm(), 1.0, 4 * eps) << t;
      EXPECT_TRUE(x.translation.allFinite()) << t;
    } catch (const quatframe::Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::out_of_range) << t << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find("too far"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(code_of([&] { (void)g.lookup("world", "tiny", 1e300, quatframe::Extrapolation::allow); }),
            ErrorCode::out_of_range);
  // Samples at ∓1e308: their difference overflows a double, and the interpolation was 0 everywhere.
  g.add_moving_frame("wide", "world", 0);
  g.add_sample("wide", -1e308, RT{Q(), V(0, 0, 0)});
  g.add_sample("wide", 1e308, RT{Q(), V(2, 0, 0)});
  EXPECT_NEAR(g.lookup("world", "wide", 0.0).translation.x(), 1.0, 4 * eps);
  EXPECT_NEAR(g.lookup("world", "wide", 5e307).translation.x(), 1.5, 4 * eps);
  // Origins at ±1e308: the interpolated origin is finite (the difference of the two overflowed).
  g.add_moving_frame("far", "world", 0);
  g.add_sample("far", 0.0, RT{Q(), V(-1e308, 0, 0)});
  g.add_sample("far", 1.0, RT{Q(), V(1e308, 0, 0)});
  EXPECT_NEAR(g.lookup("world", "far", 0.75).translation.x(), 0.5e308, 1e294);
  // An origin that overflows on the way up is an error, not an infinity.
  g.add_frame("a", "world", RT{Q(), V(1.5e308, 0, 0)});
  g.add_frame("b", "a", RT{Q(), V(1.5e308, 0, 0)});
  EXPECT_EQ(code_of([&] { (void)g.lookup("world", "b"); }), ErrorCode::non_finite);
  // A window of any size, infinite included, keeps what it should.
  g.add_moving_frame("forever", "world", std::numeric_limits<double>::max());
  g.add_sample("forever", -1e308, RT::identity());
  g.add_sample("forever", 5e307, RT::identity());
  EXPECT_EQ(g.sample_count("forever"), 2u);
  g.add_sample("forever", 1e308, RT::identity());  // 2e308 after the first: beyond the largest window
  EXPECT_EQ(g.sample_count("forever"), 2u);
  EXPECT_EQ(g.time_range("forever").first, 5e307);
}

}  // namespace

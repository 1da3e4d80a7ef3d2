// The frame buffer (tf2's BufferCore without ROS). Ported from tf2's own tests — the refusals and
// lookups of tf2/test/simple_tf2_core.cpp, the configurations, extrapolation and latest-common-time
// cases of test_tf2/test/buffer_core_test.cpp and the caches of tf2/test/cache_unittest.cpp — with
// tf2's expected values, and hand-computed poses (closed forms) where tf2 only checks one number.
#include <quatframe/frame_buffer.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "test_helpers.hpp"

namespace {

using namespace std::chrono_literals;
using qf_test::code_of;
using quatframe::Error;
using quatframe::ErrorCode;
using quatframe::FrameBuffer;
using quatframe::Insert;
using Q = quatframe::Quaternion<double>;
using V = quatframe::Vector3<double>;
using RT = quatframe::RigidTransform<double>;
using ns = std::chrono::nanoseconds;
const double pi = std::acos(-1.0);

/// A pose as tf2 writes it: the child's origin in the parent, then the quaternion (x, y, z, w)
/// that carries child coordinates into the parent (p_parent = R(q)·p_child + t). The rotation of
/// a quatframe RigidTransform parent_from_child carries them the same way: the same four numbers.
RT ros_pose(double x, double y, double z, double qx = 0, double qy = 0, double qz = 0, double qw = 1) {
  return {Q(qw, qx, qy, qz), V(x, y, z)};
}
RT turned_z(double angle, const V& origin) {
  return ros_pose(origin.x(), origin.y(), origin.z(), 0, 0, std::sin(angle / 2), std::cos(angle / 2));
}
ns sec(double s) { return ns(static_cast<std::int64_t>(std::llround(s * 1e9))); }

/// The same rotation (q or −q) and translation, to tol.
void expect_pose(const RT& got, const RT& want, double tol) {
  const double sign = got.rotation.w() * want.rotation.w() + got.rotation.x() * want.rotation.x() +
                                  got.rotation.y() * want.rotation.y() + got.rotation.z() * want.rotation.z() <
                              0
                          ? -1.0
                          : 1.0;
  EXPECT_NEAR(got.rotation.w(), sign * want.rotation.w(), tol);
  EXPECT_NEAR(got.rotation.x(), sign * want.rotation.x(), tol);
  EXPECT_NEAR(got.rotation.y(), sign * want.rotation.y(), tol);
  EXPECT_NEAR(got.rotation.z(), sign * want.rotation.z(), tol);
  EXPECT_NEAR(got.translation.x(), want.translation.x(), tol);
  EXPECT_NEAR(got.translation.y(), want.translation.y(), tol);
  EXPECT_NEAR(got.translation.z(), want.translation.z(), tol);
}

template <typename F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// ---------------------------------------------------------------- what tf2 refuses

TEST(FrameBuffer, RefusesWhatTf2RefusesAndChangesNothing) {
  FrameBuffer b;
  // simple_tf2_core: setTransformFail (no names), setTransformInvalidQuaternion (w = 0).
  EXPECT_EQ(code_of([&] { (void)b.set_transform("", "", 1s, ros_pose(0, 0, 0)); }), ErrorCode::bad_frame_name);
  EXPECT_EQ(code_of([&] { (void)b.set_transform("foo", "child", 1s, ros_pose(0, 0, 0, 0, 0, 0, 0)); }),
            ErrorCode::zero_norm);
  EXPECT_EQ(code_of([&] { (void)b.set_transform("foo", "child", 1s, ros_pose(0, 0, 0, 0, 0, 0, 0.5)); }),
            ErrorCode::not_unit);
  // buffer_core_test: NoInsertOnSelfTransform, NoInsertWithNan, NoInsertWithNoFrameID/ParentID.
  EXPECT_EQ(code_of([&] { (void)b.set_transform("same_frame", "same_frame", 10ns, ros_pose(0, 0, 0)); }),
            ErrorCode::cycle);
  EXPECT_EQ(b.set_transform("same_frame", "other_frame", 10ns, ros_pose(0, 0, 0)), Insert::added);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(code_of([&] { (void)b.set_transform("same_frame", "other_frame", 11ns, ros_pose(nan, 0, 0)); }),
            ErrorCode::non_finite);
  EXPECT_EQ(code_of([&] { (void)b.set_transform("same_frame", "", 10ns, ros_pose(0, 0, 0)); }),
            ErrorCode::bad_frame_name);
  EXPECT_EQ(code_of([&] { (void)b.set_transform("same_frame", "/", 10ns, ros_pose(0, 0, 0)); }),
            ErrorCode::bad_frame_name);
  EXPECT_EQ(code_of([&] { (void)b.set_transform("", "some_frame", 10ns, ros_pose(0, 0, 0)); }),
            ErrorCode::bad_frame_name);
  EXPECT_EQ(code_of([&] { (void)b.set_transform("/", "some_frame", 10ns, ros_pose(0, 0, 0)); }),
            ErrorCode::bad_frame_name);
  EXPECT_EQ(message_of([&] { (void)b.set_transform("/parent", "b", 10ns, ros_pose(0, 0, 0)); }),
            "the parent frame name '/parent' starts with '/': tf2 refuses it too (tf1's namespace prefix); write "
            "'parent'");
  EXPECT_NE(message_of([&] {
              (void)b.set_transform("foo", "child", 1s, ros_pose(nan, 0, 0));
            }).find("translation of 'child' in 'foo'"),
            std::string::npos);
  // Nothing that was refused left a frame or a sample behind.
  EXPECT_FALSE(b.frame_exists("foo"));
  EXPECT_FALSE(b.frame_exists("child"));
  EXPECT_FALSE(b.frame_exists("some_frame"));
  EXPECT_FALSE(b.frame_exists("/parent"));
  EXPECT_EQ(b.sample_count("other_frame"), 1U);
  EXPECT_EQ(b.frame_names(), (std::vector<std::string>{"other_frame", "same_frame"}));
}

TEST(FrameBuffer, UnknownFramesAreLookupErrorsNamingThem) {
  FrameBuffer b;
  // simple_tf2_core: LookupException_Nothing_Exists, canTransform Nothing_Exists.
  EXPECT_EQ(code_of([&] { (void)b.lookup("a", "b", 1s); }), ErrorCode::unknown_frame);
  const quatframe::Availability none = b.can_transform("a", "b", 1s);
  EXPECT_FALSE(none);
  EXPECT_EQ(none.code, ErrorCode::unknown_frame);
  EXPECT_EQ(none.why, "target frame 'a' does not exist; source frame 'b' does not exist");
  // LookupException_One_Exists, canTransform One_Exists.
  ASSERT_EQ(b.set_transform("foo", "child", 1s, ros_pose(0, 0, 0)), Insert::added);
  EXPECT_EQ(code_of([&] { (void)b.lookup("foo", "bar", 1s); }), ErrorCode::unknown_frame);
  EXPECT_EQ(b.can_transform("foo", "bar", 1s).why, "source frame 'bar' does not exist");
  // A frame and itself: the identity, at any time, as tf2 answers (it is right for any frame).
  EXPECT_TRUE(b.can_transform("some_frame", "some_frame", 0ns));
  const quatframe::StampedTransform self = b.lookup("some_frame", "some_frame", 7s);
  EXPECT_EQ(self.stamp, 7s);
  expect_pose(self.target_from_source, RT::identity(), 0);
}

// ---------------------------------------------------------------- tf2's configurations

/// tf2's test trees (buffer_core_test setupTree): each link a pure translation (dx, dy) of the
/// child in its parent. The positions of the frames in the root, summed by hand from the diagrams.
struct Tree {
  std::vector<std::array<std::string, 2>> links;  // parent, child
  std::vector<V> offsets;
  std::map<std::string, V> position;
};
Tree tree(const std::string& mode) {
  Tree t;
  if (mode == "i") {  // a →(1,0) b →(1,0) c
    t.links = {{"a", "b"}, {"b", "c"}};
    t.offsets = {V(1, 0, 0), V(1, 0, 0)};
    t.position = {{"a", V(0, 0, 0)}, {"b", V(1, 0, 0)}, {"c", V(2, 0, 0)}};
  } else if (mode == "v") {  // a →(1,0) b →(1,0) c;  a →(0,1) f →(0,1) g
    t.links = {{"a", "b"}, {"b", "c"}, {"a", "f"}, {"f", "g"}};
    t.offsets = {V(1, 0, 0), V(1, 0, 0), V(0, 1, 0), V(0, 1, 0)};
    t.position = {{"a", V(0, 0, 0)}, {"b", V(1, 0, 0)}, {"c", V(2, 0, 0)}, {"f", V(0, 1, 0)}, {"g", V(0, 2, 0)}};
  } else {  // "y": a →(1,0) b →(1,0) c;  b →(0,1) d →(0,1) e
    t.links = {{"a", "b"}, {"b", "c"}, {"b", "d"}, {"d", "e"}};
    t.offsets = {V(1, 0, 0), V(1, 0, 0), V(0, 1, 0), V(0, 1, 0)};
    t.position = {{"a", V(0, 0, 0)}, {"b", V(1, 0, 0)}, {"c", V(2, 0, 0)}, {"d", V(1, 1, 0)}, {"e", V(1, 2, 0)}};
  }
  return t;
}

TEST(FrameBuffer, Tf2ConfigurationsIVYGiveTheHandPositions) {
  for (const std::string mode : {"i", "v", "y"}) {
    const Tree t = tree(mode);
    for (const ns eval : {1s, 10s, 0s}) {
      for (const ns spacing : {0ns, 1000000000ns, 1000000ns}) {  // one sample, or two around eval
        FrameBuffer b;
        for (std::size_t i = 0; i < t.links.size(); ++i) {
          const RT pose = ros_pose(t.offsets[i].x(), t.offsets[i].y(), 0);
          ASSERT_EQ(b.set_transform(t.links[i][0], t.links[i][1], eval - spacing / 2, pose), Insert::added);
          if (spacing > 0ns) {
            ASSERT_EQ(b.set_transform(t.links[i][0], t.links[i][1], eval + spacing / 2, pose), Insert::added);
          }
        }
        for (const auto& [target, p_target] : t.position) {
          for (const auto& [source, p_source] : t.position) {
            const quatframe::StampedTransform at = b.lookup(target, source, eval);
            EXPECT_EQ(at.target, target);
            EXPECT_EQ(at.source, source);
            EXPECT_EQ(at.stamp, eval);
            expect_pose(at.target_from_source, RT{Q::identity(), p_source - p_target}, 1e-15);
            if (spacing == 0ns && target != source) {
              // One sample per link: the latest common time is that sample's (tf2's Time(0)).
              const quatframe::StampedTransform latest = b.lookup(target, source, FrameBuffer::latest);
              EXPECT_EQ(latest.stamp, eval);
              EXPECT_FALSE(latest.timeless);
              expect_pose(latest.target_from_source, at.target_from_source, 0);
            }
          }
        }
      }
    }
  }
}

TEST(FrameBuffer, Tf2Ring45IsTheUnitCircle) {
  // buffer_core_test ring_45: links of 45° about z, the child's origin at (√2/2 − 1, √2/2): the
  // frames sit on a unit circle about c = (−1, 0) of frame a, frame k at angle k·45°, turned k·45°
  // (and the inverse ring the other way). Closed form for frame k seen from frame j:
  // rotation (k − j)·45°, origin R(−j·45°)(p_k − p_j), p_k = c + (cos kθ, sin kθ).
  const double theta = pi / 4;
  const std::vector<std::string> names = {"a", "b", "c", "d", "e", "f", "g", "h", "i"};
  FrameBuffer b;
  for (const double direction : {1.0, -1.0}) {
    const std::string prefix = direction > 0 ? "" : "inverse_";
    for (std::size_t k = 1; k < names.size(); ++k) {
      const std::string parent = k > 1 ? prefix + names[k - 1] : names[0];
      const RT link =
          turned_z(direction * theta, V(direction * (std::sqrt(2.0) / 2 - 1), direction * std::sqrt(2.0) / 2, 0));
      ASSERT_EQ(b.set_transform(parent, prefix + names[k], 4500ms, link), Insert::added);
      ASSERT_EQ(b.set_transform(parent, prefix + names[k], 5500ms, link), Insert::added);
    }
  }
  auto frame = [&](const std::string& name) {  // (heading, origin in a)
    // A chain of equal steps t (in the current frame), each turning by α, visits a circle about
    // c = (I − R(α))⁻¹ t: frame k is at c − R(kα)·c, heading kα.
    const bool inverse = name.rfind("inverse_", 0) == 0;
    const std::string base = inverse ? name.substr(8) : name;
    const double k = static_cast<double>(std::find(names.begin(), names.end(), base) - names.begin());
    const double d = inverse ? -1.0 : 1.0;
    const double alpha = d * theta, tx = d * (std::sqrt(2.0) / 2 - 1), ty = d * std::sqrt(2.0) / 2;
    const double det = 2 - 2 * std::cos(alpha);
    const double cx = ((1 - std::cos(alpha)) * tx - std::sin(alpha) * ty) / det;
    const double cy = (std::sin(alpha) * tx + (1 - std::cos(alpha)) * ty) / det;
    const double h = k * alpha;
    return std::pair<double, V>(
        h, V(cx - (std::cos(h) * cx - std::sin(h) * cy), cy - (std::sin(h) * cx + std::cos(h) * cy), 0));
  };
  std::vector<std::string> all = names;
  for (std::size_t k = 1; k < names.size(); ++k) all.push_back("inverse_" + names[k]);
  for (const std::string& target : all) {
    for (const std::string& source : all) {
      const auto [aj, pj] = frame(target);
      const auto [ak, pk] = frame(source);
      const V d = pk - pj;
      const V origin(std::cos(aj) * d.x() + std::sin(aj) * d.y(), -std::sin(aj) * d.x() + std::cos(aj) * d.y(), 0);
      expect_pose(b.lookup(target, source, 5s).target_from_source, turned_z(ak - aj, origin), 2e-15);
    }
  }
  // tf2's own numbers for two of them.
  expect_pose(b.lookup("a", "c", 5s).target_from_source, turned_z(pi / 2, V(-1, 1, 0)), 1e-15);
  expect_pose(b.lookup("a", "i", 5s).target_from_source, RT::identity(), 2e-15);
}

// ---------------------------------------------------------------- any order

TEST(FrameBuffer, ChildBeforeParentAndARootGivenAParentLater) {
  // Every order of the three links of a chain world → a → b → c gives the same lookups.
  const std::vector<std::array<std::string, 2>> links = {{"world", "a"}, {"a", "b"}, {"b", "c"}};
  const std::vector<RT> poses = {turned_z(0.3, V(1, 2, 3)), turned_z(-1.1, V(0.5, 0, 0)), turned_z(2.0, V(0, 0, 1))};
  std::vector<int> order = {0, 1, 2};
  std::vector<RT> results;
  do {
    FrameBuffer b;
    for (const int i : order) {
      b.set_static_transform(links[static_cast<std::size_t>(i)][0], links[static_cast<std::size_t>(i)][1],
                             poses[static_cast<std::size_t>(i)]);
    }
    results.push_back(b.lookup("world", "c", FrameBuffer::latest).target_from_source);
    EXPECT_TRUE(b.lookup("world", "c", FrameBuffer::latest).timeless);
  } while (std::next_permutation(order.begin(), order.end()));
  // Hand value: the angles add about z; c's origin is a's + R(0.3)·(b's + R(−0.8)·c's).
  const V c_in_world = V(1, 2, 3) + V(std::cos(0.3) * 0.5, std::sin(0.3) * 0.5, 0) + V(0, 0, 1);
  for (const RT& r : results) expect_pose(r, turned_z(0.3 - 1.1 + 2.0, c_in_world), 1e-15);

  // A root given a parent later: c's tree was rooted at "a" until "a" gets one.
  FrameBuffer b;
  ASSERT_EQ(b.set_transform("b", "c", 1s, ros_pose(0, 0, 1)), Insert::added);
  ASSERT_EQ(b.set_transform("a", "b", 1s, ros_pose(1, 0, 0)), Insert::added);
  EXPECT_EQ(b.can_transform("world", "c", 1s).code, ErrorCode::unknown_frame);
  ASSERT_EQ(b.set_transform("world", "a", 1s, ros_pose(0, 5, 0)), Insert::added);
  expect_pose(b.lookup("world", "c", 1s).target_from_source, ros_pose(1, 5, 1), 0);
}

TEST(FrameBuffer, SamplesInAnyOrderInterpolateTheSame) {
  // cache_unittest Repeatability / RepeatabilityReverseInsertOrder / RandomInsertOrder: each
  // sample comes back at its own time, whatever the insertion order.
  std::vector<int> order(100);
  for (int i = 0; i < 100; ++i) order[static_cast<std::size_t>(i)] = i;
  std::vector<std::vector<int>> orders = {order, std::vector<int>(order.rbegin(), order.rend())};
  std::vector<int> shuffled = order;
  std::mt19937 rng(5);
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  orders.push_back(shuffled);
  for (const std::vector<int>& o : orders) {
    FrameBuffer b;
    for (const int i : o) ASSERT_EQ(b.set_transform("p", "c", ns(i), ros_pose(i, 0, 0)), Insert::added);
    for (int i = 0; i < 100; ++i) expect_pose(b.lookup("p", "c", ns(i)).target_from_source, ros_pose(i, 0, 0), 0);
    // Between two samples: linear in the origin, slerp in the rotation.
    expect_pose(b.lookup("p", "c", 50ns).target_from_source, ros_pose(50, 0, 0), 0);
  }
}

TEST(FrameBuffer, InterpolatesCartesianAndAngular) {
  // cache_unittest CartesianInterpolation and AngularInterpolation, with exact references: a
  // constant-rate turn about one axis and a straight line are what slerp and lerp reproduce.
  FrameBuffer b;
  ASSERT_EQ(b.set_transform("p", "c", 1000ns, turned_z(0.2, V(1, 2, 3))), Insert::added);
  ASSERT_EQ(b.set_transform("p", "c", 2000ns, turned_z(1.4, V(3, -2, 5))), Insert::added);
  for (int k = 0; k <= 100; ++k) {
    const double s = k / 100.0;
    expect_pose(b.lookup("p", "c", ns(1000 + 10 * k)).target_from_source,
                turned_z(0.2 + 1.2 * s, V(1 + 2 * s, 2 - 4 * s, 3 + 2 * s)), 4e-16 * 8);
  }
}

// ---------------------------------------------------------------- extrapolation

TEST(FrameBuffer, Tf2ExtrapolationCases) {
  // buffer_core_test tf.Exceptions, in nanoseconds as there.
  FrameBuffer b;
  EXPECT_FALSE(b.can_transform("parent", "me", 10000000ns));
  EXPECT_EQ(code_of([&] { (void)b.lookup("parent", "me", 10000000ns); }), ErrorCode::unknown_frame);
  ASSERT_EQ(b.set_transform("parent", "me", 100000ns, ros_pose(0, 0, 0)), Insert::added);
  // One value: no extrapolation.
  const quatframe::Availability one = b.can_transform("parent", "me", 200000ns);
  EXPECT_FALSE(one);
  EXPECT_EQ(one.code, ErrorCode::out_of_range);
  EXPECT_EQ(one.why,
            "looking up 'me' in 'parent' at 0.0002 s would need extrapolation into the future: frame 'me' (in "
            "'parent') has data from 0.0001 s to 0.0001 s");
  ASSERT_EQ(b.set_transform("parent", "me", 300000ns, ros_pose(0, 0, 0)), Insert::added);
  // Interpolation, both directions.
  EXPECT_TRUE(b.can_transform("parent", "me", 200000ns));
  EXPECT_TRUE(b.can_transform("me", "parent", 200000ns));
  // Backwards and forwards of the data, both directions.
  for (const ns t : {1000ns, 350000ns}) {
    EXPECT_FALSE(b.can_transform("parent", "me", t));
    EXPECT_FALSE(b.can_transform("me", "parent", t));
    EXPECT_EQ(code_of([&] { (void)b.lookup("me", "parent", t); }), ErrorCode::out_of_range);
  }
  EXPECT_NE(b.can_transform("me", "parent", 1000ns).why.find("into the past"), std::string::npos);
}

TEST(FrameBuffer, Tf2NoExtrapolationExceptionFromParent) {
  FrameBuffer b(1000000ns);
  for (const ns t : {1000ns, 10000ns}) {
    ASSERT_EQ(b.set_transform("parent", "a", t, ros_pose(0, 0, 0)), Insert::added);
    ASSERT_EQ(b.set_transform("parent", "b", t, ros_pose(0, 0, 0)), Insert::added);
    ASSERT_EQ(b.set_transform("parent's parent", "parent", t, ros_pose(0, 0, 0)), Insert::added);
    ASSERT_EQ(b.set_transform("parent's parent's parent", "parent's parent", t, ros_pose(0, 0, 0)), Insert::added);
  }
  EXPECT_TRUE(b.can_transform("b", "a", 2000ns));
}

TEST(FrameBuffer, Tf2ExtrapolationFromOneValue) {
  FrameBuffer b(1000000ns);
  ASSERT_EQ(b.set_transform("parent", "a", 1000ns, ros_pose(0, 0, 0)), Insert::added);
  ASSERT_EQ(b.set_transform("parent's parent", "parent", 1000ns, ros_pose(0, 0, 0)), Insert::added);
  EXPECT_EQ(b.can_transform("parent", "a", 10ns).code, ErrorCode::out_of_range);              // past
  EXPECT_EQ(b.can_transform("parent", "a", 100000ns).code, ErrorCode::out_of_range);          // future
  EXPECT_EQ(b.can_transform("parent's parent", "a", 1ns).code, ErrorCode::out_of_range);      // past, two links
  EXPECT_EQ(b.can_transform("parent's parent", "a", 10000ns).code, ErrorCode::out_of_range);  // future, two links
  EXPECT_TRUE(b.can_transform("parent", "a", 1000ns));                                        // exactly the one
  ASSERT_EQ(b.set_transform("parent", "a", 20000ns, ros_pose(0, 0, 0)), Insert::added);
  EXPECT_TRUE(b.can_transform("parent", "a", 10000ns));
}

// ---------------------------------------------------------------- latest common time, time travel

TEST(FrameBuffer, Tf2LatestCommonTime) {
  // buffer_core_test tf.getLatestCommonTime.
  FrameBuffer b;
  ASSERT_EQ(b.set_transform("parent", "a", 1000ns, ros_pose(0, 0, 0)), Insert::added);
  ASSERT_EQ(b.set_transform("parent's parent", "parent", 2000ns, ros_pose(0, 0, 0)), Insert::added);
  EXPECT_EQ(b.latest_common_time("a", "parent's parent"), ns(1000));  // simple case
  EXPECT_EQ(code_of([&] { (void)b.latest_common_time("a", "not valid"); }), ErrorCode::unknown_frame);
  ASSERT_EQ(b.set_transform("parent", "a", 3000ns, ros_pose(0, 0, 0)), Insert::added);
  EXPECT_EQ(b.latest_common_time("a", "parent's parent"), ns(2000));  // with an update
  ASSERT_EQ(b.set_transform("parent", "b", 4000ns, ros_pose(0, 0, 0)), Insert::added);
  ASSERT_EQ(b.set_transform("b", "c", 3000ns, ros_pose(0, 0, 0)), Insert::added);
  ASSERT_EQ(b.set_transform("c", "d", 9000ns, ros_pose(0, 0, 0)), Insert::added);
  ASSERT_EQ(b.set_transform("f", "e", 5000ns, ros_pose(0, 0, 0)), Insert::added);
  EXPECT_EQ(b.latest_common_time("a", "b"), ns(3000));  // shared parent
  EXPECT_EQ(b.latest_common_time("a", "c"), ns(3000));  // two degrees
  EXPECT_EQ(b.latest_common_time("c", "a"), ns(3000));
  EXPECT_EQ(b.latest_common_time("a", "d"), ns(3000));  // three degrees
  EXPECT_EQ(b.latest_common_time("d", "a"), ns(3000));
  EXPECT_EQ(b.latest_common_time("e", "f"), ns(5000));  // a tree of its own
  EXPECT_EQ(b.latest_common_time("f", "e"), ns(5000));
  // The stamp of a result at the latest time (tf2: 4000 for parent ← b).
  EXPECT_EQ(b.lookup("parent", "b", FrameBuffer::latest).stamp, ns(4000));
  // Through c the common time is 3000, where b's one sample (4000) gives no data: tf2 refuses it
  // (tf1's test answered, with an extrapolation limit that tf2 dropped).
  EXPECT_EQ(b.can_transform("a", "c", FrameBuffer::latest).why,
            "looking up 'c' in 'a' at 0.000003 s would need extrapolation into the past: frame 'b' (in 'parent') "
            "has data from 0.000004 s to 0.000004 s");
  // A frame and itself: no link, no time (tf2 answers ros::Time::now()).
  EXPECT_EQ(b.latest_common_time("a", "a"), std::nullopt);
  // Not connected: the error names both trees.
  EXPECT_EQ(b.can_transform("a", "e", FrameBuffer::latest).why,
            "frames 'a' and 'e' are not connected: 'a' is in the tree of 'parent's parent', 'e' in the tree of 'f'");
}

TEST(FrameBuffer, Tf2CanTransformBasicAndAdvanced) {
  // buffer_core_test tf.canTransform: a two-link tree with samples at 10 … 19 s. tf2's time 0
  // ("latest") is FrameBuffer::latest, and, in the advanced (time-travel) form, the latest
  // common time of that leg.
  FrameBuffer b;
  for (int i = 10; i < 20; ++i) {
    ASSERT_EQ(b.set_transform("parent", "child", sec(i), turned_z(0.5, V(0, 0, 0))), Insert::added);
    ASSERT_EQ(b.set_transform("parent", "other_child", sec(i), turned_z(0.5, V(0, 0, 0))), Insert::added);
  }
  const ns old_time = sec(5), valid_time = sec(15), future_time = sec(25);
  for (const ns t : {old_time, valid_time, future_time}) EXPECT_TRUE(b.can_transform("some_frame", "some_frame", t));
  EXPECT_TRUE(b.can_transform("some_frame", "some_frame", FrameBuffer::latest));
  // Basic API.
  EXPECT_TRUE(b.can_transform("child", "parent", valid_time));
  EXPECT_TRUE(b.can_transform("child", "other_child", valid_time));
  EXPECT_TRUE(b.can_transform("child", "parent", FrameBuffer::latest));
  EXPECT_TRUE(b.can_transform("child", "other_child", FrameBuffer::latest));
  EXPECT_FALSE(b.can_transform("child", "parent", old_time));
  EXPECT_FALSE(b.can_transform("child", "other_child", old_time));
  EXPECT_FALSE(b.can_transform("child", "parent", future_time));
  EXPECT_FALSE(b.can_transform("child", "other_child", future_time));
  for (const ns t : {old_time, valid_time, future_time}) EXPECT_TRUE(b.can_transform("child", "child", t));
  // Advanced API, source = fixed: the first leg (child ← child) is the identity at any time.
  const ns zero = b.latest_common_time("child", "parent").value();
  EXPECT_EQ(zero, sec(19));
  for (const ns t : {zero, old_time, valid_time, future_time}) {
    EXPECT_TRUE(b.can_transform("child", t, "parent", valid_time, "child"));
    EXPECT_TRUE(b.can_transform("child", t, "other_child", valid_time, "child"));
  }
  EXPECT_FALSE(b.can_transform("child", valid_time, "parent", old_time, "child"));  // into the past
  EXPECT_FALSE(b.can_transform("child", valid_time, "other_child", old_time, "child"));
  EXPECT_FALSE(b.can_transform("child", valid_time, "parent", future_time, "child"));  // into the future
  EXPECT_FALSE(b.can_transform("child", valid_time, "other_child", future_time, "child"));
  // Target = fixed: the second leg (parent ← parent) is the identity at any time.
  EXPECT_TRUE(b.can_transform("child", zero, "parent", valid_time, "parent"));
  EXPECT_FALSE(b.can_transform("child", old_time, "parent", valid_time, "parent"));
  EXPECT_TRUE(b.can_transform("child", valid_time, "parent", valid_time, "parent"));
  EXPECT_FALSE(b.can_transform("child", future_time, "parent", valid_time, "parent"));
  for (const ns t : {zero, old_time, valid_time, future_time}) {
    EXPECT_TRUE(b.can_transform("child", valid_time, "parent", t, "parent"));
  }
}

TEST(FrameBuffer, TimeTravelThroughAFixedFrame) {
  // A base driving +x at 1 m/s in odom, a camera 0.5 m above it. A point the camera saw at t1 is,
  // in the camera at t2 (odom fixed between), (t1 − t2) along x further: the base moved forward.
  FrameBuffer b;
  for (int k = 0; k <= 10; ++k) ASSERT_EQ(b.set_transform("odom", "base", sec(k), ros_pose(k, 0, 0)), Insert::added);
  b.set_static_transform("base", "camera", ros_pose(0, 0, 0.5));
  const quatframe::StampedTransform t = b.lookup("camera", sec(7.25), "camera", sec(2.5), "odom");
  EXPECT_EQ(t.stamp, sec(7.25));
  EXPECT_EQ(t.target, "camera");
  expect_pose(t.target_from_source, ros_pose(2.5 - 7.25, 0, 0), 1e-15);
  EXPECT_EQ(b.can_transform("camera", sec(11), "camera", sec(2.5), "odom").code, ErrorCode::out_of_range);
  EXPECT_TRUE(b.can_transform("camera", sec(10), "camera", sec(0), "odom"));
}

// ---------------------------------------------------------------- updates, re-parenting, memory

TEST(FrameBuffer, RepeatedTimesReplaceAndStaticTransformsUpdate) {
  FrameBuffer b;
  // buffer_core_test RepeatedTimes, cache_unittest DuplicateEntries: the second sample at the same time replaces.
  ASSERT_EQ(b.set_transform("parent", "b", 4000ns, turned_z(1.0, V(0, 0, 0))), Insert::added);
  ASSERT_EQ(b.set_transform("parent", "b", 4000ns, turned_z(0.5, V(1, 0, 0))), Insert::replaced);
  EXPECT_EQ(b.sample_count("b"), 1U);
  expect_pose(b.lookup("parent", "b", 4000ns).target_from_source, turned_z(0.5, V(1, 0, 0)), 0);
  // A static transform updated: the new one at every time.
  b.set_static_transform("base", "laser", ros_pose(1, 0, 0));
  b.set_static_transform("base", "laser", ros_pose(2, 0, 0));
  expect_pose(b.lookup("base", "laser", 123s).target_from_source, ros_pose(2, 0, 0), 0);
  // Static and moving links do not mix; remove_frame first.
  EXPECT_EQ(code_of([&] { (void)b.set_transform("base", "laser", 1s, ros_pose(0, 0, 0)); }), ErrorCode::needs_time);
  EXPECT_EQ(code_of([&] { b.set_static_transform("parent", "b", ros_pose(0, 0, 0)); }), ErrorCode::needs_time);
  EXPECT_EQ(code_of([&] { (void)b.set_transform("new_parent", "laser", 1s, ros_pose(0, 0, 0)); }),
            ErrorCode::needs_time);
  EXPECT_FALSE(b.frame_exists("new_parent"));  // a refused insert adds no name
  b.remove_frame("laser");
  EXPECT_TRUE(b.frame_exists("laser"));
  EXPECT_EQ(b.can_transform("base", "laser", 1s).code, ErrorCode::disconnected);
  ASSERT_EQ(b.set_transform("base", "laser", 1s, ros_pose(3, 0, 0)), Insert::added);
  expect_pose(b.lookup("base", "laser", 1s).target_from_source, ros_pose(3, 0, 0), 0);
  // clear(): every link forgotten, the names kept (tf2).
  b.clear();
  EXPECT_TRUE(b.frame_exists("parent"));
  EXPECT_EQ(b.sample_count("b"), 0U);
  EXPECT_EQ(b.can_transform("parent", "b", 4000ns).code, ErrorCode::disconnected);
  EXPECT_EQ(code_of([&] { b.remove_frame("never"); }), ErrorCode::unknown_frame);
}

TEST(FrameBuffer, ReparentingOverTime) {
  // cache_unittest ReparentingInterpolationProtection: between samples with different parents the
  // earlier one holds (no interpolation across parents).
  FrameBuffer b;
  ASSERT_EQ(b.set_transform("p4", "x", 555ns, ros_pose(1, 2, 3)), Insert::added);
  ASSERT_EQ(b.set_transform("p5", "x", 655ns, ros_pose(7, 8, 9)), Insert::added);
  for (int pos = 0; pos < 100; ++pos) {
    expect_pose(b.lookup("p4", "x", ns(555 + pos)).target_from_source, ros_pose(1, 2, 3), 0);
    EXPECT_EQ(b.parent("x", ns(555 + pos)), "p4");
  }
  EXPECT_EQ(b.parent("x", 655ns), "p5");
  expect_pose(b.lookup("p5", "x", 655ns).target_from_source, ros_pose(7, 8, 9), 0);
  EXPECT_EQ(b.can_transform("p5", "x", 600ns).code, ErrorCode::disconnected);  // x was under p4 then
  // A gripper that picks an object up: the object's parent is the table, then the gripper.
  FrameBuffer g;
  g.set_static_transform("world", "table", ros_pose(0, 0, 1));
  g.set_static_transform("world", "gripper", ros_pose(0, 0, 2));
  ASSERT_EQ(g.set_transform("table", "cup", 1s, ros_pose(0.5, 0, 0)), Insert::added);
  ASSERT_EQ(g.set_transform("gripper", "cup", 2s, ros_pose(0, 0, -0.1)), Insert::added);
  ASSERT_EQ(g.set_transform("gripper", "cup", 3s, ros_pose(0, 0, -0.1)), Insert::added);
  expect_pose(g.lookup("world", "cup", 1500ms).target_from_source, ros_pose(0.5, 0, 1), 0);
  expect_pose(g.lookup("world", "cup", 2500ms).target_from_source, ros_pose(0, 0, 1.9), 1e-15);
  EXPECT_EQ(g.lookup("world", "cup", FrameBuffer::latest).stamp, 3s);
}

TEST(FrameBuffer, LoopsAreErrorsNotHangs) {
  FrameBuffer b;
  b.set_static_transform("a", "b", ros_pose(1, 0, 0));
  b.set_static_transform("b", "c", ros_pose(1, 0, 0));
  b.set_static_transform("c", "a", ros_pose(1, 0, 0));
  b.set_static_transform("x", "y", ros_pose(1, 0, 0));
  EXPECT_EQ(b.can_transform("x", "a", 0ns).code, ErrorCode::cycle);
}

TEST(FrameBuffer, TheCacheWindowBoundsEachLink) {
  FrameBuffer b(1s);
  for (int k = 0; k <= 500; ++k)
    ASSERT_EQ(b.set_transform("odom", "base", ns(k * 10000000LL), ros_pose(k, 0, 0)), Insert::added);
  EXPECT_EQ(b.sample_count("base"), 101U);  // 4.00 s … 5.00 s
  EXPECT_EQ(b.set_transform("odom", "base", 3900ms, ros_pose(0, 0, 0)), Insert::too_old);
  EXPECT_EQ(b.set_transform("map", "base", 3900ms, ros_pose(0, 0, 0)), Insert::too_old);
  EXPECT_FALSE(b.frame_exists("map"));  // a refused sample adds no name
  EXPECT_EQ(b.sample_count("base"), 101U);
  EXPECT_EQ(b.set_transform("odom", "base", 4005ms, ros_pose(400.5, 0, 0)), Insert::added);  // inside the window
  EXPECT_EQ(b.can_transform("odom", "base", 3s).why,
            "looking up 'base' in 'odom' at 3 s would need extrapolation into the past: frame 'base' (in 'odom') has "
            "data from 4 s to 5 s");
  expect_pose(b.lookup("odom", "base", 4500ms).target_from_source, ros_pose(450, 0, 0), 1e-12);
}

TEST(FrameBuffer, AnyCacheTimeAndAnyStampWithoutOverflow) {
  // FrameBuffer{nanoseconds::max()} computed newest − cache_time, which overflowed (UBSan) and
  // refused or dropped samples as too old; any window and any stamp must work.
  constexpr ns lo = ns::min(), hi = ns::max();
  for (const ns window : {hi, hi - 1ns, ns(std::numeric_limits<std::int64_t>::max() / 2 + 1)}) {
    FrameBuffer b(window);
    EXPECT_EQ(b.cache_time(), window);
    EXPECT_EQ(b.set_transform("odom", "base", -5s, ros_pose(-5, 0, 0)), Insert::added);
    EXPECT_EQ(b.set_transform("odom", "base", -1s, ros_pose(-1, 0, 0)), Insert::added);
    EXPECT_EQ(b.set_transform("odom", "base", -3s, ros_pose(-3, 0, 0)), Insert::added);
    EXPECT_EQ(b.set_transform("odom", "base", 1s, ros_pose(1, 0, 0)), Insert::added);
    EXPECT_EQ(b.sample_count("base"), 4U) << window.count();
    expect_pose(b.lookup("odom", "base", -2s).target_from_source, ros_pose(-2, 0, 0), 1e-12);
    // The oldest stamp is more than the largest window before 1 s: too old, whatever the window.
    EXPECT_EQ(b.set_transform("odom", "base", lo, ros_pose(-9, 0, 0)), Insert::too_old);
  }
  // Half the range in one link (the largest window keeps both ends): the interpolation's
  // differences of stamps stay exact.
  FrameBuffer all(hi);
  EXPECT_EQ(all.set_transform("odom", "base", lo, ros_pose(0, 0, 0)), Insert::added);
  EXPECT_EQ(all.set_transform("odom", "base", -1ns, ros_pose(2, 0, 0)), Insert::added);
  EXPECT_EQ(all.sample_count("base"), 2U);
  expect_pose(all.lookup("odom", "base", lo / 2).target_from_source, ros_pose(1, 0, 0), 1e-12);
  expect_pose(all.lookup("odom", "base", lo).target_from_source, ros_pose(0, 0, 0), 0);
  EXPECT_EQ(all.latest_common_time("odom", "base"), -1ns);
  EXPECT_EQ(all.set_transform("odom", "base", 0ns, ros_pose(2, 0, 0)), Insert::added);
  EXPECT_EQ(all.sample_count("base"), 2U);  // lo is now more than the window before the newest: dropped
  EXPECT_EQ(all.time_range("base")->first, -1ns);
  // An ordinary window at the ends of the type: the newest minus the window saturates.
  FrameBuffer ten;
  EXPECT_EQ(ten.set_transform("odom", "base", lo + 1s, ros_pose(1, 0, 0)), Insert::added);
  EXPECT_EQ(ten.set_transform("odom", "base", lo, ros_pose(0, 0, 0)), Insert::added);
  EXPECT_EQ(ten.sample_count("base"), 2U);
  EXPECT_EQ(ten.set_transform("odom", "base", hi, ros_pose(0, 0, 0)), Insert::added);
  EXPECT_EQ(ten.sample_count("base"), 1U);  // the two old ones are far outside 10 s
  EXPECT_EQ(ten.set_transform("odom", "base", lo, ros_pose(0, 0, 0)), Insert::too_old);
  // Windows that cannot be: refused, saying why.
  for (const ns window : {0ns, -1ns, lo}) {
    try {
      FrameBuffer b(window);
      ADD_FAILURE() << window.count() << " accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::out_of_range);
      EXPECT_EQ(std::string(e.what()), "cache time must be positive, got " + std::to_string(window.count()) + " ns");
    }
  }
}

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
TEST(FrameBuffer, TenMillionSamplesInConstantMemory) {
  // 1e7 samples at 1 kHz (2.8 hours) into a 10 s window: the heap in use after 1e6 and after
  // 1e7 samples is the same to a few deque blocks.
  FrameBuffer b;
  b.set_static_transform("base", "camera", ros_pose(0, 0, 0.5));
  auto heap = [] { return static_cast<long long>(mallinfo2().uordblks); };
  long long after_1e6 = 0;
  for (std::int64_t k = 0; k < 10000000; ++k) {
    if (b.set_transform("odom", "base", ns(k * 1000000), ros_pose(static_cast<double>(k) * 1e-3, 0, 0)) !=
        Insert::added) {
      FAIL() << "sample " << k << " not added";
    }
    if (k == 999999) after_1e6 = heap();
  }
  const long long after_1e7 = heap();
  EXPECT_EQ(b.sample_count("base"), 10001U);
  EXPECT_LT(std::llabs(after_1e7 - after_1e6), 16 * 1024) << after_1e6 << " then " << after_1e7 << " bytes";
  expect_pose(b.lookup("odom", "camera", FrameBuffer::latest).target_from_source, ros_pose(9999.999, 0, 0.5), 1e-9);
}
#endif

// ---------------------------------------------------------------- threads (short; the long run is tests/stress)

TEST(FrameBuffer, OneWriterTwoReadersSeeOnlyTheKnownMotion) {
  // The writer puts base at x = t (m, s) in odom, turned t rad about z, one sample a millisecond
  // of stream time, as fast as it can; the readers look up latest and at random times inside the
  // data and check every result against the motion (slerp and lerp are exact for it).
  FrameBuffer b(100ms);
  b.set_static_transform("base", "camera", ros_pose(0, 0, 0.5));
  ASSERT_EQ(b.set_transform("odom", "base", 0ns, turned_z(0, V(0, 0, 0))), Insert::added);
  std::atomic<bool> done{false};
  std::atomic<long> checked{0}, wrong{0};
  auto reader = [&](unsigned seed) {
    std::mt19937 rng(seed);
    while (!done.load()) {
      const quatframe::StampedTransform latest = b.lookup("odom", "base", FrameBuffer::latest);
      const double t = static_cast<double>(latest.stamp.count()) * 1e-9;
      const RT want = turned_z(t, V(t, 0, 0));
      const RT& got = latest.target_from_source;
      if (std::abs(got.translation.x() - want.translation.x()) > 1e-9 ||
          std::abs(std::abs(got.rotation.w()) - std::abs(want.rotation.w())) > 1e-9) {
        ++wrong;
      }
      const ns at = latest.stamp - ns(static_cast<std::int64_t>(rng() % 50000000));
      // (the window may have moved past `at` meanwhile: try_lookup says so instead of throwing)
      if (const std::optional<quatframe::StampedTransform> r = b.try_lookup("odom", "camera", at)) {
        const double s = static_cast<double>(at.count()) * 1e-9;
        const RT want_camera = turned_z(s, V(s, 0, 0.5));
        if (std::abs(r->target_from_source.translation.x() - s) > 1e-9 ||
            std::abs(r->target_from_source.translation.z() - 0.5) > 1e-12 ||
            std::abs(std::abs(r->target_from_source.rotation.z()) - std::abs(want_camera.rotation.z())) > 1e-9 ||
            r->stamp != at) {
          ++wrong;
        }
        ++checked;
      }
    }
  };
  std::thread r1(reader, 1U), r2(reader, 2U);
  for (std::int64_t k = 1; k <= 50000; ++k) {
    const double t = static_cast<double>(k) * 1e-3;
    if (b.set_transform("odom", "base", ns(k * 1000000), turned_z(t, V(t, 0, 0))) != Insert::added) ++wrong;
  }
  done = true;
  r1.join();
  r2.join();
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_GT(checked.load(), 0);
  EXPECT_EQ(b.sample_count("base"), 101U);
}

}  // namespace

// The pictures' geometry: the orthographic view, the panel mapping, and the Euler turns drawn as
// successive frames (against the library's own Euler conversion, which the drawing does not use).
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <quatframe/quatframe.hpp>

#include "picture.hpp"
#include "scenes.hpp"

namespace {

using quatframe::draw::Mat3;
using quatframe::draw::Panel;
using quatframe::draw::Vec3;
using quatframe::draw::View;

constexpr double kPi = 3.14159265358979323846;

TEST(DrawView, HandWorkedDirections) {
  // From azimuth 0, elevation 0 the viewer sits on W's +x: y points right, z up.
  const View front(0, 0);
  EXPECT_NEAR((front.toward_viewer() - Vec3(1, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((front.right() - Vec3(0, 1, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((front.up() - Vec3(0, 0, 1)).norm(), 0, 1e-15);
  // From azimuth 90 (on +y): −x points right.
  const View side(90, 0);
  EXPECT_NEAR((side.right() - Vec3(-1, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((side.toward_viewer() - Vec3(0, 1, 0)).norm(), 0, 1e-15);
  // From straight above (elevation 90, azimuth 0): y right, and x points down the picture.
  const View top(0, 90);
  EXPECT_NEAR((top.up() - Vec3(-1, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR(top.project(Vec3(0, 0, 5)).norm(), 0, 1e-15);
  // 35°, 25° by hand: toward = (cos25 cos35, cos25 sin35, sin25).
  const View v(35, 25);
  const double c25 = std::cos(25 * kPi / 180), s25 = std::sin(25 * kPi / 180);
  const double c35 = std::cos(35 * kPi / 180), s35 = std::sin(35 * kPi / 180);
  EXPECT_NEAR((v.toward_viewer() - Vec3(c25 * c35, c25 * s35, s25)).norm(), 0, 1e-15);
  EXPECT_NEAR((v.up() - Vec3(-s25 * c35, -s25 * s35, c25)).norm(), 0, 1e-15);
  // An orthonormal, right-handed camera basis: right × up = toward the viewer.
  EXPECT_NEAR((v.right().cross(v.up()) - v.toward_viewer()).norm(), 0, 1e-15);
  EXPECT_NEAR(v.depth(Vec3(1, 0, 0)), c25 * c35, 1e-15);
  EXPECT_EQ(v.describe("A"), "view from azimuth 35.00°, elevation 25.00°: looking along (-0.74, -0.52, -0.42) of A");
}

TEST(DrawView, RefusesBadAngles) {
  EXPECT_THROW(View(0, 91), std::invalid_argument);
  EXPECT_THROW(View(std::nan(""), 0), std::invalid_argument);
  EXPECT_THROW(View(0, INFINITY), std::invalid_argument);
}

TEST(DrawPanel, MapsWorldPointsToPixelsWithYDown) {
  const Panel p{View(0, 0), {100, 200}, 50};
  // W's z (up) is 50 px above the centre, W's y 50 px to its right, W's x (toward the viewer) on it.
  const auto z = p.at(Vec3(0, 0, 1)), y = p.at(Vec3(0, 1, 0)), x = p.at(Vec3(1, 0, 0));
  EXPECT_DOUBLE_EQ(z.x, 100);
  EXPECT_DOUBLE_EQ(z.y, 150);
  EXPECT_DOUBLE_EQ(y.x, 150);
  EXPECT_DOUBLE_EQ(y.y, 200);
  EXPECT_NEAR(x.x, 100, 1e-12);
  EXPECT_NEAR(x.y, 200, 1e-12);
}

TEST(DrawFormat, FixedTwoDecimalsAndNoNegativeZero) {
  EXPECT_EQ(quatframe::draw::fixed(-0.001), "0.00");
  EXPECT_EQ(quatframe::draw::fixed(1.005), "1.00");  // binary 1.00499…
  EXPECT_EQ(quatframe::draw::fixed(-2.5), "-2.50");
}

TEST(DrawEuler, TheLastFrameIsTheLibrarysRotationForEverySequence) {
  struct A {};
  struct B {};
  const char* names[] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};
  const Vec3 angles(0.3, -1.1, 2.4);
  for (const char* name : names) {
    const auto seq = quatframe::EulerSequence::parse(name);
    for (const auto frame : {quatframe::EulerFrame::intrinsic, quatframe::EulerFrame::extrinsic}) {
      quatframe::draw::EulerTurns turns;
      turns.axes = {seq.axis(0), seq.axis(1), seq.axis(2)};
      turns.intrinsic = frame == quatframe::EulerFrame::intrinsic;
      turns.angles = angles;
      const auto ef = quatframe::draw::euler_frames(turns);
      // B's axes in A are the columns of ^B_A M = (^A_B M)ᵀ.
      const Mat3 expected =
          quatframe::FrameRotation<B, A, double>::from_euler(angles, seq, frame).matrix().transpose();
      EXPECT_LT((ef.frames[3] - expected).cwiseAbs().maxCoeff(), 1e-15) << name << (turns.intrinsic ? " intrinsic" : " extrinsic");
      // Each turn axis is a unit vector, and intrinsic turn k's axis is frame k's own axis.
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(ef.turn_axes[static_cast<std::size_t>(k)].norm(), 1, 1e-15);
        if (turns.intrinsic) {
          EXPECT_LT((ef.turn_axes[static_cast<std::size_t>(k)] -
                     ef.frames[static_cast<std::size_t>(k)].col(turns.axes[static_cast<std::size_t>(k)]))
                        .norm(),
                    1e-15);
        }
      }
    }
  }
}

TEST(DrawEuler, AtTheLockTheFirstAndThirdTurnAxesAreParallel) {
  quatframe::draw::EulerTurns turns;
  turns.axes = {2, 1, 0};  // zyx intrinsic, pitch 90°
  turns.angles = Vec3(0.4, kPi / 2, -0.2);
  const auto ef = quatframe::draw::euler_frames(turns);
  EXPECT_NEAR(std::abs(ef.turn_axes[0].dot(ef.turn_axes[2])), 1, 1e-15);
}

TEST(DrawExample, TheSheetNamesEveryAxisAndPublishesItsPanels) {
  const std::string svg = quatframe::draw::example_sheet(View(35, 25)).svg();
  for (const char* id : {"step1-B-B-x", "step1-B-A-y", "step1-C-C-z", "step2-x_A", "step6-axis", "step6-C-x"}) {
    EXPECT_NE(svg.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
  }
  // The labels of coinciding axes are merged, the later frame first.
  EXPECT_NE(svg.find(">x_B = y_A<"), std::string::npos);
  EXPECT_NE(svg.find(">z_C = x_A<"), std::string::npos);
  EXPECT_NE(svg.find("data-scale=\"120.00\""), std::string::npos);
  // Stable: the same picture twice gives the same bytes.
  EXPECT_EQ(svg, quatframe::draw::example_sheet(View(35, 25)).svg());
}

TEST(DrawPicture, EscapesTextAndRefusesUnbalancedGroups) {
  quatframe::draw::Picture p(10, 10, "a < b & c");
  p.text({1, 1}, "\"x\" > y", 10, quatframe::draw::kBlack);
  const std::string svg = p.svg();
  EXPECT_NE(svg.find("<title>a &lt; b &amp; c</title>"), std::string::npos);
  EXPECT_NE(svg.find("&quot;x&quot; &gt; y"), std::string::npos);
  p.begin_group({{"id", "g"}});
  EXPECT_THROW((void)p.svg(), std::logic_error);
  p.end_group();
  EXPECT_THROW(p.end_group(), std::logic_error);
}

}  // namespace

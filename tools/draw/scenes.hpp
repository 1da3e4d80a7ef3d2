// quatframe draw: the pictures — the seed's example, the frames of a frames file and their tree,
// Euler angles as three turns, and the path of a body axis on the unit sphere.
//
// Every 3-D picture is drawn in one world frame W (the seed's A, a frames file's root) and says
// which; a frame appears as a triad: its x, y and z axes (red, green, blue) written in W, from its
// origin. Inputs are plain numbers already computed by the library; these functions only lay out.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "picture.hpp"

namespace quatframe::draw {

/// A frame to draw: `axes` holds its x, y, z axes written in W as columns (the matrix that carries
/// the frame's coordinates into W, ^frame_W M in the seed's notation), `origin` its origin in W.
struct Triad {
  std::string name;
  Mat3 axes = Mat3::Identity();
  Vec3 origin = Vec3::Zero();
  bool faded = false;  ///< drawn dashed and light: the frame a turn starts from
};

/// Draws triads of axis length `length` (in W units) in one panel, faded ones first, each axis
/// from the far end of the view to the near one; axes that end at the same point share one label
/// ("x_B = y_A"). Each axis is an element with id "<id_prefix><frame>-<x|y|z>".
void draw_triads(Picture& picture, const Panel& panel, const std::vector<Triad>& triads, double length,
                 const std::string& id_prefix);

/// An arc of `radius` about the unit `axis` (in W, through `centre`), from the direction `start`
/// (made perpendicular to the axis) through `angle` radians by the right-hand rule, ending in an arrow head.
void draw_turn(Picture& picture, const Panel& panel, const Vec3& centre, const Vec3& axis, const Vec3& start,
               double angle, double radius, Colour colour);

/// The seed's worked example on one sheet: ① B = A turned +90° about z and C = A turned +90° about y
/// (the turns as arcs), ② A's x axis carried into B, ⑥ the axis about which A turns into B, drawn
/// with C. W is A. The values are the library's (FrameRotation, relative_rotation).
[[nodiscard]] Picture example_sheet(const View& view);

/// The frames of a frames file in its root's coordinates W: triads at their origins, parent → child
/// arrows, names, a small reference triad of W, the view described. `axis_length` ≤ 0 chooses one
/// from the spread of the origins.
[[nodiscard]] Picture frames_picture(const std::vector<Triad>& frames, const std::vector<std::string>& parents,
                                     const std::string& world, const View& view, const std::string& subtitle,
                                     double axis_length);

/// One frame of the tree diagram and the label lines of the edge from its parent.
struct TreeFrame {
  std::string name;
  std::string parent;  ///< empty for a root
  int depth = 0;
  bool moving = false;
  std::vector<std::string> edge_lines;
};
/// The frame tree top-down as tf2's view_frames draws it: a box per frame, parent → child arrows
/// labelled with `edge_lines`. `frames` in depth-first order (as BasicFrameGraph::frames()).
[[nodiscard]] Picture tree_picture(const std::vector<TreeFrame>& frames, const std::string& title);

/// Euler angles as three successive frames: turn k about axis `axes[k]` (0 x, 1 y, 2 z) by
/// `angles[k]` radians — of the frame turned so far (intrinsic) or of the fixed W (extrinsic).
/// The frames are computed here from the elementary turns, independently of the library's Euler code.
struct EulerTurns {
  std::array<int, 3> axes{};
  bool intrinsic = true;
  Vec3 angles = Vec3::Zero();
  std::string sequence_name;  ///< as the user wrote it, for the title
  bool degrees = false;       ///< label the angles in degrees
  bool gimbal_lock = false;   ///< the library's verdict at its gimbal tolerance
};
/// The frames after 0, 1, 2 and 3 turns (axes in W as columns), and the axis (in W) of each turn.
struct EulerFrames {
  std::array<Mat3, 4> frames;
  std::array<Vec3, 3> turn_axes;
};
[[nodiscard]] EulerFrames euler_frames(const EulerTurns& turns);
[[nodiscard]] Picture euler_picture(const EulerTurns& turns, const View& view);

/// The path of a body axis on the unit sphere of W: `path` sampled densely, `keys` marked and
/// numbered; the part behind the sphere dashed.
[[nodiscard]] Picture sphere_path_picture(const std::vector<Vec3>& path, const std::vector<Vec3>& keys,
                                          const View& view, const std::string& title, const std::string& subtitle);

}  // namespace quatframe::draw

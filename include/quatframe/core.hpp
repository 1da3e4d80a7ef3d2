// quatframe core: every representation, frame-typed rotations and transforms, the SO(3) calculus
// and the frame graph, on Eigen's Core, LU and Geometry modules only (no SVD, eigenvalue or sparse
// solver in the translation unit). Header-only; CMake target quatframe::quatframe.
#pragma once

#include "attitude.hpp"
#include "axis_angle.hpp"
#include "conventions.hpp"
#include "davenport.hpp"
#include "distance.hpp"
#include "dual_quaternion.hpp"
#include "error.hpp"
#include "euler.hpp"
#include "frame_graph.hpp"
#include "frame_rotation.hpp"
#include "interpolation.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "random.hpp"
#include "rigid_transform.hpp"
#include "rodrigues.hpp"
#include "se3.hpp"
#include "so3.hpp"
#include "symmetry.hpp"
#include "tolerance.hpp"
#include "transform.hpp"
#include "unit_quaternion.hpp"

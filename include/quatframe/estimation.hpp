// quatframe estimation: rotation averaging (Eigen's eigenvalue solver), Wahba alignment (its
// SVD), the nearest rotation to a matrix (SVD) and the C² rotation spline (3×3 block elimination), untyped and typed (frame_estimation.hpp), with
// the core they build on. Header-only; CMake target quatframe::quatframe.
#pragma once

#include "alignment.hpp"
#include "averaging.hpp"
#include "core.hpp"
#include "frame_estimation.hpp"
#include "time_series.hpp"
#include "nearest_rotation.hpp"
#include "spline.hpp"

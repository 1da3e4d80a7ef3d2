// quatframe: umbrella header (all but the frames-file loader, <quatframe/frames_file.hpp>, which
// needs toml++ through the quatframe::frames_file target). Conventions: docs/conventions.md.
#pragma once

#include "attitude.hpp"
#include "axis_angle.hpp"
#include "batch.hpp"
#include "conventions.hpp"
#include "distance.hpp"
#include "error.hpp"
#include "euler.hpp"
#include "frame_graph.hpp"
#include "frame_rotation.hpp"
#include "interpolation.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "random.hpp"
#include "rodrigues.hpp"
#include "so3.hpp"
#include "tolerance.hpp"
#include "transform.hpp"
#include "unit_quaternion.hpp"

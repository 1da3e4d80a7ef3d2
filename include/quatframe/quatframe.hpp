// quatframe: umbrella header. Conventions: docs/conventions.md.
#pragma once

#include "error.hpp"
#include "tolerance.hpp"
#include "quaternion.hpp"
#include "unit_quaternion.hpp"
#include "matrix.hpp"
#include "axis_angle.hpp"
#include "euler.hpp"
#include "frame_rotation.hpp"
#include "attitude.hpp"

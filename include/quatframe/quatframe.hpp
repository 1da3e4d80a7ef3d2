// quatframe: umbrella header. Conventions: docs/conventions.md.
#pragma once

#include "attitude.hpp"
#include "axis_angle.hpp"
#include "conventions.hpp"
#include "distance.hpp"
#include "error.hpp"
#include "euler.hpp"
#include "frame_rotation.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "random.hpp"
#include "rodrigues.hpp"
#include "tolerance.hpp"
#include "unit_quaternion.hpp"

// quatframe: everything but the frames-file loader. The core (core.hpp), the estimation parts
// (estimation.hpp) and the batch functions (batch.hpp, whose float and double forms are in the
// compiled component quatframe::batch: link it to call them). For a lighter translation unit
// include core.hpp alone; for TOML frames files, frames_file.hpp (quatframe::frames_file).
#pragma once

#include "batch.hpp"
#include "core.hpp"
#include "eigen_interop.hpp"
#include "estimation.hpp"
#include "frame_buffer.hpp"

// quatframe draw: a Picture rendered to PNG through cairo (the tool's -o FILE.png).
#pragma once

#include <string>

#include "picture.hpp"

namespace quatframe::draw {

/// The picture rasterised at one pixel per unit by cairo, as the bytes of a PNG file (RGB on
/// white). Throws std::runtime_error with cairo's reason if cairo fails.
[[nodiscard]] std::string png_bytes(const Picture& picture);

}  // namespace quatframe::draw

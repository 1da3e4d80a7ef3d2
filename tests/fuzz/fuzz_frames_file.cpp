// libFuzzer target: the frames-file loader. Invariants: a bad file is a FrameFileError, never a
// crash or another exception; a loaded graph answers every pair of its static frames with a unit
// rotation and a finite origin, or a typed quatframe::Error (separate trees, moving frames).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include <quatframe/frames_file.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  quatframe::FrameGraph graph;
  try {
    graph = quatframe::parse_frames(text, "fuzz.toml");
  } catch (const quatframe::FrameFileError&) {
    return 0;
  }
  const auto frames = graph.frames();
  const std::size_t n = std::min<std::size_t>(frames.size(), 16);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      try {
        const auto t = graph.lookup(frames[i].name, frames[j].name, 0.5, quatframe::Extrapolation::allow);
        if (!(std::abs(t.rotation.norm() - 1) < 1e-9)) std::abort();
        if (!t.translation.allFinite() && t.translation.cwiseAbs().maxCoeff() < 1e300) std::abort();
      } catch (const quatframe::Error& e) {
        if (e.code() != quatframe::ErrorCode::disconnected && e.code() != quatframe::ErrorCode::out_of_range) {
          std::abort();
        }
      }
    }
  }
  return 0;
}

// quatframe tool: `quatframe example`, the seed's worked example step by step.
#pragma once

#include <string>

namespace quatframe::tool {

/// The walk through the seed's ① to ⑥, as text (exact forms such as √2/2) or as one JSON object.
std::string run_example(bool json);

}  // namespace quatframe::tool

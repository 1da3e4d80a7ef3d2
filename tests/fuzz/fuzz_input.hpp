// The fuzzers' reading of their input bytes: one byte or one double at a time, zeros once the
// input is used up, so that every input (even an empty one) is a complete test case.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace fuzz {

struct Bytes {
  const std::uint8_t* data;
  std::size_t size;
  std::uint8_t byte() {
    if (size == 0) return 0;
    --size;
    return *data++;
  }
  /// The next 8 bytes as a double (any bit pattern: NaN, infinities, subnormals), or 0.
  double number() {
    double d = 0;
    if (size >= sizeof d) {
      std::memcpy(&d, data, sizeof d);
      data += sizeof d;
      size -= sizeof d;
    }
    return d;
  }
};

/// A broken invariant: abort, so that libFuzzer keeps the input.
inline void require(bool ok) {
  if (!ok) std::abort();
}

}  // namespace fuzz

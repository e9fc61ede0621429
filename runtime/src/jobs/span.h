// The pointer + count pair every job takes its inputs and outputs as (ozz-animation's
// span): a job owns no memory, so its parameter tables can point straight into the model
// bytes (read in place, possibly from flash) and its outputs into the caller's workspace.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace puppet::rt {

template <typename T>
struct Span {
  T* data = nullptr;
  size_t size = 0;

  T& operator[](size_t i) const { return data[i]; }
  // A span a job may read or write: empty, or with somewhere to point.
  bool usable() const { return size == 0 || data != nullptr; }
};

// Blend and similarity weights: unsigned, 1.0 = 2^15 = 32768 (q15 as a magnitude, so that
// 1.0 itself is representable; a signed q15 stops at 1 - 2^-15). Valid range [0, 32768].
using weight_q15_t = uint16_t;
constexpr weight_q15_t kWeightOne = 32768;

// A weight as the q30 interpolation parameter the quaternion functions take (exact).
constexpr int32_t weight_to_q30(weight_q15_t w) {
  return static_cast<int32_t>(uint32_t{w} << 15);
}

}  // namespace puppet::rt

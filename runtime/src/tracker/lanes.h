// Neighbouring working pixels as the lanes of one integer, so that one operation does the work
// of several: four uint16_t depths in a uint64_t (lane k: bits 16 k to 16 k + 15), or N bytes
// (mask values, ages) in one (byte k: bits 8 k to 8 k + 7). A use keeps every lane's value
// inside its bits at every step, so no carry or borrow crosses into the next lane; each says
// why its values allow it. The loads and stores are one copy where the byte order makes lane
// k element k (the compiler's own memcpy of a fixed size is one access: the runtime's memcpy
// would be a call, as it is built freestanding), else element by element, so the lanes mean
// the same on every target, whatever its byte order.
#pragma once

#include <stdint.h>

namespace puppet::rt::tracker::lanes {

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
constexpr bool kCopy = true;
#else
constexpr bool kCopy = false;
#endif

template <uint32_t N>
struct Unsigned;  // the unsigned integer of N bytes
template <>
struct Unsigned<2> {
  using type = uint16_t;
};
template <>
struct Unsigned<4> {
  using type = uint32_t;
};
template <>
struct Unsigned<8> {
  using type = uint64_t;
};

constexpr uint64_t kHigh = 0x8000800080008000ull;  // bit 15 of every uint16_t lane

// v (below 2^16) in every uint16_t lane.
constexpr uint64_t spread(uint32_t v) {
  return v * 0x0001000100010001ull;
}

// Bit 15 set in the lanes that are not 0, each lane below 2^15 (x + 0x7FFF stays below 2^16).
constexpr uint64_t nonzero(uint64_t x) {
  return (x + spread(0x7FFF)) & kHigh;
}

inline uint64_t load4(const uint16_t* p) {
  uint64_t v = 0;
  if (kCopy) {
    __builtin_memcpy(&v, p, 8);
  } else {
    for (uint32_t k = 0; k < 4; ++k) v |= uint64_t{p[k]} << (16 * k);
  }
  return v;
}

inline void store4(uint16_t* p, uint64_t v) {
  if (kCopy) {
    __builtin_memcpy(p, &v, 8);
  } else {
    for (uint32_t k = 0; k < 4; ++k) p[k] = static_cast<uint16_t>(v >> (16 * k));
  }
}

// N bytes (2, 4 or 8).
template <uint32_t N>
uint64_t load_bytes(const uint8_t* p) {
  static_assert(N == 2 || N == 4 || N == 8, "a whole integer's bytes");
  uint64_t v = 0;
  if (kCopy) {
    using Word = typename Unsigned<N>::type;
    Word w;
    __builtin_memcpy(&w, p, N);
    v = w;
  } else {
    for (uint32_t k = 0; k < N; ++k) v |= uint64_t{p[k]} << (8 * k);
  }
  return v;
}

template <uint32_t N>
void store_bytes(uint8_t* p, uint64_t v) {
  static_assert(N == 2 || N == 4 || N == 8, "a whole integer's bytes");
  if (kCopy) {
    const auto w = static_cast<typename Unsigned<N>::type>(v);
    __builtin_memcpy(p, &w, N);
  } else {
    for (uint32_t k = 0; k < N; ++k) p[k] = static_cast<uint8_t>(v >> (8 * k));
  }
}

}  // namespace puppet::rt::tracker::lanes

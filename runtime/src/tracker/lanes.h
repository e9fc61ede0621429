// Four working pixels side by side as the lanes of one uint64_t (lane k: bits 16 k to
// 16 k + 15; bytes as the lanes of a uint32_t), so that one operation does the work of four.
// A use keeps every lane's value inside its 16 bits at every step, so no carry or borrow
// crosses into the next lane; each says why its values allow it. Four uint16_t are loaded or
// stored as one copy where the byte order makes lane k element k (the compiler's own memcpy
// of a fixed size is one access: the runtime's memcpy would be a call, as it is built
// freestanding), else element by element; bytes go element by element, which the compiler
// merges. So the lanes mean the same on every target, whatever its byte order.
#pragma once

#include <stdint.h>

namespace puppet::rt::tracker::lanes {

constexpr uint64_t kHigh = 0x8000800080008000ull;  // bit 15 of every lane

// v (below 2^16) in every lane.
constexpr uint64_t spread(uint32_t v) {
  return v * 0x0001000100010001ull;
}

inline uint64_t load4(const uint16_t* p) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  uint64_t v;
  __builtin_memcpy(&v, p, 8);
  return v;
#else
  return p[0] | uint64_t{p[1]} << 16 | uint64_t{p[2]} << 32 | uint64_t{p[3]} << 48;
#endif
}

inline void store4(uint16_t* p, uint64_t v) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  __builtin_memcpy(p, &v, 8);
#else
  p[0] = static_cast<uint16_t>(v);
  p[1] = static_cast<uint16_t>(v >> 16);
  p[2] = static_cast<uint16_t>(v >> 32);
  p[3] = static_cast<uint16_t>(v >> 48);
#endif
}

inline uint32_t load4(const uint8_t* p) {
  return p[0] | uint32_t{p[1]} << 8 | uint32_t{p[2]} << 16 | uint32_t{p[3]} << 24;
}

inline void store4(uint8_t* p, uint32_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
  p[2] = static_cast<uint8_t>(v >> 16);
  p[3] = static_cast<uint8_t>(v >> 24);
}

// Bit 15 set in the lanes that are not 0, each lane below 2^15 (x + 0x7FFF stays below 2^16).
constexpr uint64_t nonzero(uint64_t x) {
  return (x + spread(0x7FFF)) & kHigh;
}

}  // namespace puppet::rt::tracker::lanes

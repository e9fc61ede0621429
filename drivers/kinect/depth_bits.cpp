#include "kinect/depth_bits.h"

namespace puppet::drivers::kinect {

void unpack_depth_11bit(const std::uint8_t* packed, std::size_t pixels, std::uint16_t* out) {
  // Eight pixels at a time: load the 11 bytes into one 88-bit window (a 64-bit word for the
  // first 8 bytes, then 3 more), and cut it from the top.
  for (std::size_t group = 0; group < pixels / 8; ++group) {
    const std::uint8_t* b = packed + group * 11;
    std::uint64_t high = 0;
    for (int i = 0; i < 8; ++i) high = high << 8 | b[i];
    const std::uint32_t low = static_cast<std::uint32_t>(b[8]) << 16 |
                              static_cast<std::uint32_t>(b[9]) << 8 | b[10];
    std::uint16_t* o = out + group * 8;
    // Bits 0..63 of the group are in `high` (bit 0 = its MSB), 64..87 in `low`'s 24 bits.
    o[0] = static_cast<std::uint16_t>(high >> 53);
    o[1] = static_cast<std::uint16_t>(high >> 42 & 0x7FF);
    o[2] = static_cast<std::uint16_t>(high >> 31 & 0x7FF);
    o[3] = static_cast<std::uint16_t>(high >> 20 & 0x7FF);
    o[4] = static_cast<std::uint16_t>(high >> 9 & 0x7FF);
    // Pixel 5 = the last 9 bits of high, then the first 2 of low.
    o[5] = static_cast<std::uint16_t>((high & 0x1FF) << 2 | low >> 22);
    o[6] = static_cast<std::uint16_t>(low >> 11 & 0x7FF);
    o[7] = static_cast<std::uint16_t>(low & 0x7FF);
  }
}

void pack_depth_11bit(const std::uint16_t* values, std::size_t pixels, std::uint8_t* packed) {
  // Written bit by bit on purpose: a second, obviously-right formulation to test the fast
  // unpacker against.
  const std::size_t bytes = pixels * 11 / 8;
  for (std::size_t i = 0; i < bytes; ++i) packed[i] = 0;
  for (std::size_t k = 0; k < pixels; ++k) {
    const unsigned v = values[k] & 0x7FFu;
    for (unsigned bit = 0; bit < 11; ++bit) {
      if (v >> (10 - bit) & 1u) {
        const std::size_t at = k * 11 + bit;
        packed[at / 8] = static_cast<std::uint8_t>(packed[at / 8] | 0x80u >> (at % 8));
      }
    }
  }
}

}  // namespace puppet::drivers::kinect

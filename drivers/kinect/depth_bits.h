// 11-bit packed depth (§3 "Pixel formats"): one MSB-first bitstream, pixel k is the 11 bits
// starting at bit 11k from the top of byte 0, so every 8 pixels fill exactly 11 bytes.
#pragma once

#include <cstddef>
#include <cstdint>

namespace puppet::drivers::kinect {

// `pixels` must be a multiple of 8; reads pixels * 11 / 8 bytes.
void unpack_depth_11bit(const std::uint8_t* packed, std::size_t pixels, std::uint16_t* out);
// The inverse, for generators of test traffic; values are masked to 11 bits.
void pack_depth_11bit(const std::uint16_t* values, std::size_t pixels, std::uint8_t* packed);

}  // namespace puppet::drivers::kinect

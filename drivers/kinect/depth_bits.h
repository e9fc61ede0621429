// 11-bit packed depth (§3 "Pixel formats"): one MSB-first bitstream, pixel k is the 11 bits
// starting at bit 11k from the top of byte 0, so every 8 pixels fill exactly 11 bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace puppet::drivers::kinect {

// Bytes that `pixels` packed values take: a last partial byte counts.
constexpr std::size_t packed_11bit_bytes(std::size_t pixels) {
  return (pixels * 11 + 7) / 8;
}

// Reads packed_11bit_bytes(pixels) bytes, never more; any pixel count.
void unpack_depth_11bit(const std::uint8_t* packed, std::size_t pixels, std::uint16_t* out);
// The inverse, for generators of test traffic; values are masked to 11 bits, and the bits of
// a last partial byte past the last value are zero.
void pack_depth_11bit(const std::uint16_t* values, std::size_t pixels, std::uint8_t* packed);

// The ways of unpacking, so tests can hold each one to the bit-by-bit packer: unpack_depth_11bit
// takes the fastest the CPU runs, the vector ones are x86-64 only and chosen at run time
// (the build targets baseline x86-64, which has neither).
enum class UnpackKernel { Portable, Ssse3, Avx2 };
std::vector<UnpackKernel> unpack_kernels_available();  // Portable first, fastest last
const char* to_string(UnpackKernel kernel);
void unpack_depth_11bit_with(UnpackKernel kernel, const std::uint8_t* packed, std::size_t pixels,
                             std::uint16_t* out);

}  // namespace puppet::drivers::kinect

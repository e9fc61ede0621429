#include "container/crc32.h"

namespace puppet::rt::container {
namespace {

// The CRC of each 4-bit value: two lookups per byte keep the table at 64 bytes (a 256-entry
// table would be 1 KB of a microcontroller's flash for a check that runs once per init).
constexpr uint32_t kNibbleTable[16] = {
    0x00000000, 0x1db71064, 0x3b6e20c8, 0x26d930ac, 0x76dc4190, 0x6b6b51f4, 0x4db26158, 0x5005713c,
    0xedb88320, 0xf00f9344, 0xd6d6a3e8, 0xcb61b38c, 0x9b64c2b0, 0x86d3d2d4, 0xa00ae278, 0xbdbdf21c};

}  // namespace

uint32_t crc32(const uint8_t* bytes, size_t size, uint32_t crc) {
  uint32_t c = ~crc;
  for (size_t i = 0; i < size; ++i) {
    c ^= bytes[i];
    c = (c >> 4) ^ kNibbleTable[c & 15u];
    c = (c >> 4) ^ kNibbleTable[c & 15u];
  }
  return ~c;
}

}  // namespace puppet::rt::container

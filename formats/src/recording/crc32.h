// CRC-32 as zlib, PNG and Ethernet define it (reflected polynomial 0xEDB88320, initial value
// and final XOR 0xFFFFFFFF): the check value of every record of a binary recording.
#pragma once

#include <cstdint>
#include <string_view>

namespace puppet::formats {

// The CRC of `bytes`. Pass a previous result as `crc` to continue over more bytes:
// crc32(b, crc32(a)) == crc32(a + b).
std::uint32_t crc32(std::string_view bytes, std::uint32_t crc = 0);

}  // namespace puppet::formats

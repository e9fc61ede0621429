// CRC-32 as zlib, PNG and Ethernet define it (reflected polynomial 0xEDB88320, initial value
// and final XOR 0xFFFFFFFF): the payload checksum of every puppet file (container_format.h).
// The runtime cannot use the formats room's copy (it depends on nothing), so the trainer uses
// this one when it writes.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace puppet::rt::container {

// The CRC of `size` bytes. Pass a previous result as `crc` to continue over more bytes.
uint32_t crc32(const uint8_t* bytes, size_t size, uint32_t crc = 0);

}  // namespace puppet::rt::container

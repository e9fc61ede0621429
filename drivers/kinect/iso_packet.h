// One isochronous packet of a camera stream (§3): a 12-byte header, then data.
#pragma once

#include <cstddef>
#include <cstdint>

#include "kinect/protocol.h"

namespace puppet::drivers::kinect {

struct PacketHeader {
  std::uint8_t stream = 0;      // high nibble of the flag: 0x70 depth, 0x80 video
  std::uint8_t position = 0;    // low nibble: 1 start, 2 middle, 5 end of frame
  std::uint8_t sequence = 0;    // +1 per packet per stream, wraps at 256
  std::uint32_t timestamp = 0;  // the camera's counter, units undocumented
};

enum class PacketCheck {
  Ok,
  Empty,     // zero-length: normal on an iso stream, skipped
  TooShort,  // shorter than the header
  BadMagic,  // not "RB"
};

// Reads the header of `data` (length bytes) into `header`; only Ok fills it. Inline: it runs
// for every packet, about 8 000 a second, in the assembler's loop.
inline PacketCheck parse_packet_header(const std::uint8_t* data, std::size_t length,
                                       PacketHeader& header) {
  if (length == 0) return PacketCheck::Empty;
  if (length < kPacketHeaderBytes) return PacketCheck::TooShort;
  if (data[0] != kReplyMagic[0] || data[1] != kReplyMagic[1]) return PacketCheck::BadMagic;
  // Bytes 2, 4, 6 and 7 have no known meaning (§7) and are not checked.
  header.stream = data[3] & 0xF0;
  header.position = data[3] & 0x0F;
  header.sequence = data[5];
  header.timestamp =
      static_cast<std::uint32_t>(data[8]) | static_cast<std::uint32_t>(data[9]) << 8 |
      static_cast<std::uint32_t>(data[10]) << 16 | static_cast<std::uint32_t>(data[11]) << 24;
  return PacketCheck::Ok;
}

// The inverse, for generators of test traffic: writes 12 header bytes.
void write_packet_header(const PacketHeader& header, std::uint8_t* out);

}  // namespace puppet::drivers::kinect

#include "kinect/iso_packet.h"

#include "kinect/protocol.h"

namespace puppet::drivers::kinect {

PacketCheck parse_packet_header(const std::uint8_t* data, std::size_t length,
                                PacketHeader& header) {
  if (length == 0) return PacketCheck::Empty;
  if (length < kPacketHeaderBytes) return PacketCheck::TooShort;
  if (data[0] != kReplyMagic[0] || data[1] != kReplyMagic[1]) return PacketCheck::BadMagic;
  // Bytes 2, 4, 6 and 7 have no known meaning (§7) and are not checked.
  header.stream = data[3] & 0xF0;
  header.position = data[3] & 0x0F;
  header.sequence = data[5];
  header.timestamp = static_cast<std::uint32_t>(data[8]) |
                     static_cast<std::uint32_t>(data[9]) << 8 |
                     static_cast<std::uint32_t>(data[10]) << 16 |
                     static_cast<std::uint32_t>(data[11]) << 24;
  return PacketCheck::Ok;
}

void write_packet_header(const PacketHeader& header, std::uint8_t* out) {
  out[0] = kReplyMagic[0];
  out[1] = kReplyMagic[1];
  out[2] = 0;
  out[3] = static_cast<std::uint8_t>(header.stream | header.position);
  out[4] = 0;
  out[5] = header.sequence;
  out[6] = 0;
  out[7] = 0;
  for (int i = 0; i < 4; ++i) out[8 + i] = static_cast<std::uint8_t>(header.timestamp >> (8 * i));
}

}  // namespace puppet::drivers::kinect

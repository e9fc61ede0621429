#include "kinect/iso_packet.h"

namespace puppet::drivers::kinect {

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

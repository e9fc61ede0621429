// The input of fuzz_kinect_stream, shared by the target and the seed maker (make_seeds.cpp):
//
//   byte 0      bit 0: synthesized payloads; bit 1: the camera's 640 x 480 11-bit layout,
//               else bytes 1..3 make a small one (so that whole frames fit in an input)
//   bytes 1..3  small layout only: packet data 1 + b1 % 32, packets 1 + b2 % 8, the last
//               packet's data 1 + b3 % (packet data)
//   records     a u16 LE word w; w = kStreamFinish ends the stream (FrameAssembler::finish),
//               else the packet is w % 2048 bytes long:
//                 raw: the next (w % 2048) bytes are the packet, fewer at the input's end;
//                 synthesized: the next 12 bytes are its header (the first w % 2048 of them
//                 when fewer), and every data byte after them is the header's sequence byte.
//
// Synthesized data makes a delivered frame checkable: its packets arrived in order with
// consecutive sequence numbers, so packet block i holds (block 0's value + i) mod 256.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "kinect/frame_assembler.h"

namespace puppet::fuzz {

constexpr std::uint8_t kStreamSynthesized = 1;
constexpr std::uint8_t kStreamCameraLayout = 2;
constexpr std::uint16_t kStreamFinish = 0xFFFF;
constexpr std::size_t kStreamMaxPacket = 2047;

inline void put_stream_word(std::vector<std::uint8_t>& out, std::uint16_t w) {
  out.push_back(static_cast<std::uint8_t>(w & 0xFF));
  out.push_back(static_cast<std::uint8_t>(w >> 8));
}

// The layout bytes 0..3 select (advances `at` past them).
inline drivers::kinect::StreamLayout stream_layout(const std::uint8_t* data, std::size_t size,
                                                   std::size_t& at) {
  at = 1;
  if (data[0] & kStreamCameraLayout) return drivers::kinect::depth_11bit_layout();
  std::uint8_t b[3] = {0, 0, 0};
  for (int i = 0; i < 3 && at < size; ++i) b[i] = data[at++];
  drivers::kinect::StreamLayout layout;
  layout.stream = drivers::kinect::kStreamDepth;
  layout.packet_data = 1 + b[0] % 32u;
  const std::size_t packets = 1 + b[1] % 8u;
  layout.frame_bytes = layout.packet_data * (packets - 1) + 1 + b[2] % layout.packet_data;
  return layout;
}

}  // namespace puppet::fuzz

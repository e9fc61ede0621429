#include "kinect/sim/depth_traffic.h"

#include <algorithm>
#include <utility>

#include "kinect/depth_bits.h"
#include "kinect/iso_packet.h"
#include "kinect/protocol.h"

namespace puppet::drivers::kinect::sim {

std::uint16_t synthetic_depth(std::uint64_t frame, int x, int y) {
  const int shadow_x = static_cast<int>((frame * 13) % 560);
  if (x >= shadow_x && x < shadow_x + 80 && y >= 200 && y < 280) return kDepthNoReading;
  return static_cast<std::uint16_t>((static_cast<std::uint64_t>(x) * 3 + y * 5 + frame * 37) %
                                    kDepthNoReading);
}

std::vector<std::uint16_t> synthetic_depth_frame(std::uint64_t frame) {
  std::vector<std::uint16_t> values(kDepthPixels);
  for (int y = 0; y < kDepthHeight; ++y) {
    for (int x = 0; x < kDepthWidth; ++x) {
      values[static_cast<std::size_t>(y * kDepthWidth + x)] = synthetic_depth(frame, x, y);
    }
  }
  return values;
}

std::vector<Packet> depth_frame_packets(std::uint64_t frame, std::uint8_t& sequence) {
  return depth_frame_packets(synthetic_depth_frame(frame).data(), frame, sequence);
}

std::vector<Packet> depth_frame_packets(const std::uint16_t* values, std::uint64_t frame,
                                        std::uint8_t& sequence) {
  std::vector<std::uint8_t> packed(kDepth11BitFrameBytes);
  pack_depth_11bit(values, kDepthPixels, packed.data());

  std::vector<Packet> packets(kDepthPacketsPerFrame);
  for (std::size_t i = 0; i < kDepthPacketsPerFrame; ++i) {
    const std::size_t offset = i * kDepthPacketData;
    const std::size_t bytes = std::min(kDepthPacketData, kDepth11BitFrameBytes - offset);
    PacketHeader header;
    header.stream = kStreamDepth;
    header.position =
        i == 0 ? kPositionStart : (i + 1 == kDepthPacketsPerFrame ? kPositionEnd : kPositionMiddle);
    header.sequence = sequence++;
    header.timestamp = timestamp_of(frame);
    Packet& p = packets[i];
    p.resize(kPacketHeaderBytes + bytes);
    write_packet_header(header, p.data());
    std::copy(packed.begin() + static_cast<std::ptrdiff_t>(offset),
              packed.begin() + static_cast<std::ptrdiff_t>(offset + bytes),
              p.begin() + kPacketHeaderBytes);
  }
  return packets;
}

FrameTraffic::FrameTraffic(FrameSupplier frames, bool filler, std::uint8_t first_sequence)
    : frames_(std::move(frames)), filler_(filler), sequence_(first_sequence) {}

bool FrameTraffic::next(Packet& packet) {
  if (at_ == pending_.size()) {
    values_.resize(kDepthPixels);
    // This runs on the bus's stream thread: a supplier that breaks its contract ends the
    // traffic rather than throwing where nothing would catch it.
    if (!frames_(values_) || values_.size() != kDepthPixels) return false;
    pending_ = depth_frame_packets(values_.data(), frame_++, sequence_);
    // 8000 microframes / 30 frames = 266.7: the rest of a frame's microframes are empty.
    if (filler_) pending_.resize(267);
    at_ = 0;
  }
  packet = pending_[at_++];
  return true;
}

DepthTrafficGenerator::DepthTrafficGenerator(std::uint64_t frames, bool filler,
                                             std::uint8_t first_sequence)
    : FrameTraffic(
          [frames, n = std::uint64_t{0}](std::vector<std::uint16_t>& values) mutable {
            if (frames != 0 && n == frames) return false;
            values = synthetic_depth_frame(n++);
            return true;
          },
          filler, first_sequence) {}

bool PacketList::next(Packet& packet) {
  if (at_ == packets_.size()) return false;
  packet = packets_[at_++];
  return true;
}

}  // namespace puppet::drivers::kinect::sim

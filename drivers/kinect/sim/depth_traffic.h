// Generated depth traffic, built from the protocol facts alone (§3): synthetic 640x480
// frames whose every value is known, packed to 11 bits, cut into 242 packets with headers,
// flags and sequence numbers as the camera sends them. Tests compare what the driver
// delivers against synthetic_depth(); the simulator and the benchmark stream it.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace puppet::drivers::kinect::sim {

// The truth: raw value of pixel (x, y) in frame n. Changes every frame and every pixel, and
// holds a moving "shadow" of 2047 (no reading) so both kinds of value are exercised.
std::uint16_t synthetic_depth(std::uint64_t frame, int x, int y);
std::vector<std::uint16_t> synthetic_depth_frame(std::uint64_t frame);

// Timestamps advance by this per frame, so a delivered frame names its generator frame.
constexpr std::uint32_t kTicksPerFrame = 10000;
constexpr std::uint32_t kFirstTimestamp = 5000;
inline std::uint32_t timestamp_of(std::uint64_t frame) {
  return static_cast<std::uint32_t>(kFirstTimestamp + frame * kTicksPerFrame);
}
inline std::uint64_t frame_of(std::uint32_t timestamp) {
  return (timestamp - kFirstTimestamp) / kTicksPerFrame;
}

using Packet = std::vector<std::uint8_t>;

// The 242 packets of one frame of 640 x 480 raw values, stamped timestamp_of(frame);
// `sequence` is the first packet's and comes back advanced.
std::vector<Packet> depth_frame_packets(const std::uint16_t* values, std::uint64_t frame,
                                        std::uint8_t& sequence);
// ... of synthetic_depth_frame(frame).
std::vector<Packet> depth_frame_packets(std::uint64_t frame, std::uint8_t& sequence);

class PacketSource {
 public:
  virtual ~PacketSource() = default;
  virtual bool next(Packet& packet) = 0;  // false: no more traffic
};

// Fills the next frame's 640 x 480 raw values; false when there are no more frames. It runs
// on the bus's stream thread and must not throw.
using FrameSupplier = std::function<bool(std::vector<std::uint16_t>& values)>;

// The traffic of the frames a supplier gives, one after another, as the camera sends them.
// With filler, zero-length packets pad each frame to the 267 microframes a 30 fps frame
// occupies on a high-speed bus (so a bus paced at 125 us per microframe runs at 30 fps).
class FrameTraffic : public PacketSource {
 public:
  explicit FrameTraffic(FrameSupplier frames, bool filler = true, std::uint8_t first_sequence = 0);
  bool next(Packet& packet) override;

 private:
  FrameSupplier frames_;
  bool filler_;
  std::uint8_t sequence_;
  std::uint64_t frame_ = 0;
  std::vector<std::uint16_t> values_;
  std::vector<Packet> pending_;
  std::size_t at_ = 0;
};

// Synthetic frames 0, 1, 2, ... (forever when frames == 0).
class DepthTrafficGenerator : public FrameTraffic {
 public:
  explicit DepthTrafficGenerator(std::uint64_t frames = 0, bool filler = true,
                                 std::uint8_t first_sequence = 0);
};

// A fixed list of packets (recorded, or generated and then edited by a test).
class PacketList : public PacketSource {
 public:
  explicit PacketList(std::vector<Packet> packets) : packets_(std::move(packets)) {}
  bool next(Packet& packet) override;

 private:
  std::vector<Packet> packets_;
  std::size_t at_ = 0;
};

}  // namespace puppet::drivers::kinect::sim

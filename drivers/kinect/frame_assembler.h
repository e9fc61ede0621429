// Reassembles a camera stream's frames from its isochronous packets (§3).
//
// Policy (ours; libfreenect emits frames with holes, we do not): a frame is delivered only
// when every one of its packets arrived, in sequence, with the expected sizes, between a
// start-of-frame and an end-of-frame. Anything else drops the frame, and each dropped frame
// is counted once. The counts let a caller report exactly what the bus lost.
//
// Sequence numbers (8 bits) classify every packet against the last one accepted:
// +1 in order, +2..+128 a gap (the missing ones are counted lost), 0 a repeat (ignored),
// beyond +128 a late, reordered packet (ignored: it was already counted lost at the gap).
// Sequence numbers repeat every 256 packets, about one frame, so a packet from the next
// frame can carry the very number expected here; the timestamp (§3: a monotonic counter)
// catches it: a frame whose packets' timestamps go backwards is dropped.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "kinect/iso_packet.h"

namespace puppet::drivers::kinect {

struct StreamLayout {
  std::uint8_t stream = 0;      // expected high nibble of the flag
  std::size_t packet_data = 0;  // data bytes of every packet but the last
  std::size_t frame_bytes = 0;  // bytes of one whole frame
  std::size_t packets_per_frame() const { return (frame_bytes + packet_data - 1) / packet_data; }
};

StreamLayout depth_11bit_layout();  // 640x480 11-bit: 242 packets, 422 400 bytes

struct AssemblerStats {
  std::uint64_t packets = 0;  // every on_packet call, zero-length included
  std::uint64_t zero_length = 0;
  std::uint64_t bad_header = 0;      // too short or wrong magic
  std::uint64_t other_stream = 0;    // right magic, another stream's flag nibble
  std::uint64_t bad_position = 0;    // flag low nibble not 1, 2 or 5
  std::uint64_t time_backwards = 0;  // a packet older than the one before it in a frame
  std::uint64_t repeated = 0;
  std::uint64_t late = 0;         // arrived after a later packet
  std::uint64_t lost = 0;         // sequence numbers never seen
  std::uint64_t before_sync = 0;  // discarded before the first start of frame
  std::uint64_t frames_delivered = 0;
  std::uint64_t frames_dropped = 0;  // started (or ended) but incomplete
};

struct AssembledFrame {
  const std::uint8_t* bytes = nullptr;  // frame_bytes, valid during the callback only
  std::size_t size = 0;
  std::uint32_t timestamp = 0;       // the end-of-frame packet's timestamp
  std::uint64_t dropped_before = 0;  // frames dropped since the previous delivered one
  std::uint64_t lost_before = 0;     // packets lost since the previous delivered one
};

class FrameAssembler {
 public:
  using FrameCallback = std::function<void(const AssembledFrame&)>;
  FrameAssembler(const StreamLayout& layout, FrameCallback on_frame);

  void feed(const std::uint8_t* data, std::size_t length);
  // The stream ended (or is restarted after a reconnect): a frame still being assembled is
  // dropped and the next packet starts afresh. Counts are kept.
  void finish();

  const AssemblerStats& stats() const { return stats_; }

 private:
  enum class State { NeverSynced, Awaiting, InFrame };
  bool accept_sequence(std::uint8_t sequence);
  void drop_frame();
  bool place(std::size_t index, const std::uint8_t* data, std::size_t length);

  StreamLayout layout_;
  std::size_t packets_;      // layout_.packets_per_frame(), divided once, not per packet
  std::size_t last_packet_;  // data bytes of the frame's last packet
  FrameCallback on_frame_;
  std::vector<std::uint8_t> frame_;
  AssemblerStats stats_;
  State state_ = State::NeverSynced;
  bool have_sequence_ = false;
  std::uint8_t last_sequence_ = 0;
  std::size_t next_index_ = 0;        // packet index the next in-order packet will have
  bool damaged_ = false;              // the frame in progress lost a packet or had a bad size
  std::uint32_t last_timestamp_ = 0;  // of the frame's previous packet
  std::uint64_t dropped_since_ = 0;
  std::uint64_t lost_since_ = 0;
};

}  // namespace puppet::drivers::kinect

#include "kinect/frame_assembler.h"

#include <cstring>

#include "kinect/protocol.h"

namespace puppet::drivers::kinect {

StreamLayout depth_11bit_layout() {
  return StreamLayout{kStreamDepth, kDepthPacketData, kDepth11BitFrameBytes};
}

FrameAssembler::FrameAssembler(const StreamLayout& layout, FrameCallback on_frame)
    : layout_(layout),
      packets_(layout.packets_per_frame()),
      last_packet_(layout.frame_bytes - (packets_ - 1) * layout.packet_data),
      on_frame_(std::move(on_frame)),
      frame_(layout.frame_bytes) {}

void FrameAssembler::feed(const std::uint8_t* data, std::size_t length) {
  ++stats_.packets;
  PacketHeader header;
  switch (parse_packet_header(data, length, header)) {
    case PacketCheck::Empty:
      ++stats_.zero_length;
      return;
    case PacketCheck::TooShort:
    case PacketCheck::BadMagic:
      ++stats_.bad_header;
      return;
    case PacketCheck::Ok:
      break;
  }
  if (header.stream != layout_.stream) {
    ++stats_.other_stream;
    return;
  }
  if (!accept_sequence(header.sequence)) return;

  if (state_ == State::InFrame && header.position != kPositionStart) {
    // Wrap-safe comparison of the 32-bit counter.
    if (static_cast<std::int32_t>(header.timestamp - last_timestamp_) < 0) {
      ++stats_.time_backwards;
      damaged_ = true;
    }
  }
  last_timestamp_ = header.timestamp;

  const std::uint8_t* payload = data + kPacketHeaderBytes;
  const std::size_t payload_length = length - kPacketHeaderBytes;
  switch (header.position) {
    case kPositionStart:
      if (state_ == State::InFrame) drop_frame();  // the previous frame never ended
      state_ = State::InFrame;
      damaged_ = false;
      next_index_ = 0;
      if (place(next_index_, payload, payload_length)) ++next_index_;
      return;
    case kPositionMiddle:
      if (state_ == State::NeverSynced) ++stats_.before_sync;
      if (state_ != State::InFrame) return;  // the rest of a frame already given up
      if (place(next_index_, payload, payload_length)) ++next_index_;
      return;
    case kPositionEnd:
      if (state_ == State::NeverSynced) {
        ++stats_.before_sync;
        return;
      }
      if (state_ == State::Awaiting) {  // a frame whose start we never saw
        drop_frame();
        return;
      }
      if (!place(next_index_, payload, payload_length)) {
        drop_frame();  // more packets than a frame has: this end belongs to a later frame
        return;
      }
      if (damaged_ || next_index_ + 1 != packets_) {
        drop_frame();
        return;
      }
      ++stats_.frames_delivered;
      {
        AssembledFrame frame{frame_.data(), frame_.size(), header.timestamp, dropped_since_,
                             lost_since_};
        dropped_since_ = 0;
        lost_since_ = 0;
        state_ = State::Awaiting;
        on_frame_(frame);
      }
      return;
    default:
      ++stats_.bad_position;
      if (state_ == State::InFrame) {
        damaged_ = true;
        ++next_index_;  // it took a place in the frame
      }
      return;
  }
}

bool FrameAssembler::accept_sequence(std::uint8_t sequence) {
  if (!have_sequence_) {
    have_sequence_ = true;
    last_sequence_ = sequence;
    return true;
  }
  const std::uint8_t step = static_cast<std::uint8_t>(sequence - last_sequence_);
  if (step == 0) {
    ++stats_.repeated;
    return false;
  }
  if (step > 128) {
    ++stats_.late;
    return false;
  }
  const std::uint8_t gap = static_cast<std::uint8_t>(step - 1);
  if (gap != 0) {
    stats_.lost += gap;
    lost_since_ += gap;
    if (state_ == State::InFrame) {
      damaged_ = true;
      next_index_ += gap;  // keep later packets at their own offsets
    }
  }
  last_sequence_ = sequence;
  return true;
}

// Copies one packet's data to its place; false (and the frame dropped) when the index is
// past the frame's last packet.
bool FrameAssembler::place(std::size_t index, const std::uint8_t* data, std::size_t length) {
  if (index >= packets_) {
    drop_frame();
    return false;
  }
  const std::size_t expected = index + 1 == packets_ ? last_packet_ : layout_.packet_data;
  if (length != expected) damaged_ = true;
  std::memcpy(frame_.data() + index * layout_.packet_data, data,
              length < expected ? length : expected);
  return true;
}

void FrameAssembler::drop_frame() {
  ++stats_.frames_dropped;
  ++dropped_since_;
  state_ = State::Awaiting;
}

void FrameAssembler::finish() {
  if (state_ == State::InFrame) drop_frame();
  state_ = State::NeverSynced;
  have_sequence_ = false;
}

}  // namespace puppet::drivers::kinect

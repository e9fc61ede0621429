// Byte layout of the binary recording format (docs/formats/recording.md is the spec).
// All integers and floats are little-endian.
//
//   file   := magic[8] major:u16 minor:u16 record*
//   record := type:u8 length:u32 payload[length] crc:u32   (CRC-32 of type, length, payload)
//
// The first record is the header; frame and segment records follow in any mix; a cleanly
// closed file ends with an end record.
#pragma once

#include <cstddef>
#include <cstdint>

namespace puppet::formats::recording_layout {

// 0x89 is not ASCII (a text-mode transfer or a text file is not taken for a recording),
// the LF catches newline translation.
constexpr unsigned char kMagic[8] = {0x89, 'P', 'U', 'P', 'R', 'E', 'C', '\n'};
constexpr std::size_t kFileHeaderBytes = 12;  // magic, major, minor

enum RecordType : std::uint8_t {
  kHeader = 1,   // joint set and metadata; exactly once, first
  kFrame = 2,    // one UserFrame
  kSegment = 3,  // one Segment, only over frames already in the file
  kEnd = 4,      // frame and segment counts; last; marks a cleanly closed file
};

constexpr std::size_t kRecordHeadBytes = 5;  // type, length
constexpr std::size_t kRecordCrcBytes = 4;
// A length above this is damage, never a cut: no record of a valid file is that big.
constexpr std::size_t kMaxPayloadBytes = std::size_t{16} << 20;

// Joint set kinds in the header record.
constexpr std::uint8_t kBuiltinSet = 0;
constexpr std::uint8_t kCustomSet = 1;

// Frame payload: time f64, then per joint x y z f64 (mm), then per joint a state byte.
constexpr std::size_t kFrameTimeBytes = 8;
constexpr std::size_t kJointPositionBytes = 24;
constexpr std::size_t kJointBytes = kJointPositionBytes + 1;
constexpr std::size_t frame_payload_bytes(std::size_t joints) {
  return kFrameTimeBytes + joints * kJointBytes;
}

// Segment payload: label (u32 length + bytes), first u64, last u64.
constexpr std::size_t kSegmentFixedBytes = 4 + 8 + 8;
// End payload: frame count u64, segment count u64.
constexpr std::size_t kEndPayloadBytes = 16;

}  // namespace puppet::formats::recording_layout

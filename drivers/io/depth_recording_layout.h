// Field layout shared by the depth recording's reader and writer (their only common code).
#pragma once

#include <cstddef>

namespace puppet::drivers::io::depth_layout {

constexpr char kHeaderRecord = 'H';
constexpr char kFrameRecord = 'F';
constexpr int kMaxSide = 4096;
constexpr std::size_t kMaxHeaderBody = 1 << 16;
constexpr std::size_t kFrameFixedBytes = 8 + 4 + 8 + 4 + 4;  // number, timestamp, time, drops, lost
constexpr std::size_t kRecordOverhead = 4 + 4;               // length + CRC around the body
constexpr unsigned kPixelFormatRaw11 = 1;                    // u16 LE raw values, 2047 = none

}  // namespace puppet::drivers::io::depth_layout

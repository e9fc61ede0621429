// Test-side helpers to build and inspect binary recordings byte by byte. They follow the
// spec (docs/formats/recording.md) on their own rather than calling the writer, so the
// tests check the layout and not only the writer's agreement with the reader.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "recording/crc32.h"

namespace puppet::test {

inline void le(std::string& out, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
inline void le_f64(std::string& out, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, 8);
  le(out, bits, 8);
}
inline std::uint64_t load_le(const std::string& s, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i)
    v |= std::uint64_t{static_cast<unsigned char>(s[at + i])} << (8 * i);
  return v;
}

// type, length, payload, CRC-32 of the three.
inline std::string record(std::uint8_t type, const std::string& payload) {
  std::string r;
  le(r, type, 1);
  le(r, payload.size(), 4);
  r += payload;
  le(r, puppet::formats::crc32(r), 4);
  return r;
}

struct RecordSpan {
  std::uint8_t type;
  std::size_t start, end;  // end is past the CRC
};

// The records of a well-formed file, walked by their lengths.
inline std::vector<RecordSpan> record_spans(const std::string& file) {
  std::vector<RecordSpan> spans;
  std::size_t at = 12;
  while (at + 5 <= file.size()) {
    const std::size_t end = at + 5 + load_le(file, at + 1, 4) + 4;
    if (end > file.size()) break;
    spans.push_back({static_cast<std::uint8_t>(file[at]), at, end});
    at = end;
  }
  return spans;
}

// Recomputes the CRC of every record whose length still fits the file (mutation tests use
// it to get past the CRC to the checks behind it).
inline void reseal(std::string& file) {
  for (const RecordSpan& s : record_spans(file)) {
    std::string crc;
    le(crc, puppet::formats::crc32(std::string_view(file).substr(s.start, s.end - 4 - s.start)), 4);
    file.replace(s.end - 4, 4, crc);
  }
}

}  // namespace puppet::test

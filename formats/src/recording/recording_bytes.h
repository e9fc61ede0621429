// Little-endian encoding of the binary recording's fields, independent of the host's byte
// order and alignment (values are assembled from bytes; doubles go through memcpy).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace puppet::formats::recording_bytes {

inline void put_uint(std::string& out, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
}
inline void put_u8(std::string& out, std::uint8_t v) {
  put_uint(out, v, 1);
}
inline void put_u32(std::string& out, std::uint32_t v) {
  put_uint(out, v, 4);
}
inline void put_u64(std::string& out, std::uint64_t v) {
  put_uint(out, v, 8);
}
inline void put_i32(std::string& out, std::int32_t v) {
  put_uint(out, static_cast<std::uint32_t>(v), 4);
}
inline void put_f64(std::string& out, double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  put_u64(out, bits);
}
inline void put_string(std::string& out, std::string_view s) {
  put_u32(out, static_cast<std::uint32_t>(s.size()));
  out.append(s);
}

// `bytes` must hold at least `count` bytes from `at`; callers check first.
inline std::uint64_t load_uint(std::string_view bytes, std::size_t at, int count) {
  std::uint64_t v = 0;
  for (int i = 0; i < count; ++i) {
    v |= std::uint64_t{static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(i)])}
         << (8 * i);
  }
  return v;
}
inline double bits_to_f64(std::uint64_t bits) {
  double v = 0;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

}  // namespace puppet::formats::recording_bytes

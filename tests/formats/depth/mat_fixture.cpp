#include "mat_fixture.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include <zlib.h>

namespace puppet::test::mat {

namespace {

std::string bytes_of(const void* p, std::size_t n, bool big) {
  std::string s(static_cast<const char*>(p), n);
  // The tests run on little-endian hosts (x86-64, aarch64).
  if (big) std::reverse(s.begin(), s.end());
  return s;
}

}  // namespace

std::string Encoder::u16(std::uint16_t v) const {
  return bytes_of(&v, 2, big_);
}
std::string Encoder::u32(std::uint32_t v) const {
  return bytes_of(&v, 4, big_);
}
std::string Encoder::f64(double v) const {
  return bytes_of(&v, 8, big_);
}

std::string Encoder::header(std::string_view text) const {
  std::string h(text.substr(0, 116));
  h.resize(116, ' ');
  h += std::string(8, '\0');  // subsystem data offset: none
  h += u16(0x0100);
  h += big_ ? "MI" : "IM";
  return h;
}

std::string Encoder::element(std::uint32_t type, std::string_view data, bool small) const {
  std::string e;
  if (small && data.size() <= 4) {
    e = u32(static_cast<std::uint32_t>(data.size()) << 16 | type);
    e += data;
    e.resize(8, '\0');
    return e;
  }
  e = u32(type) + u32(static_cast<std::uint32_t>(data.size()));
  e += data;
  e.resize(8 + (data.size() + 7) / 8 * 8, '\0');
  return e;
}

std::string Encoder::matrix(std::string_view name, std::uint8_t mx_class,
                            const std::vector<std::uint32_t>& dims, const std::string& parts,
                            std::uint32_t flag_bits) const {
  std::string dim_bytes;
  for (std::uint32_t d : dims) dim_bytes += u32(d);
  const std::string body = element(miUINT32, u32(mx_class | flag_bits) + u32(0), false) +
                           element(miINT32, dim_bytes) + element(miINT8, name) + parts;
  return element(miMATRIX, body, false);
}

std::string Encoder::uint16_matrix(std::string_view name, std::uint8_t mx_class,
                                   const std::vector<std::uint32_t>& dims,
                                   const std::vector<std::uint16_t>& values) const {
  std::string data;
  for (std::uint16_t v : values) data += u16(v);
  return matrix(name, mx_class, dims, element(miUINT16, data));
}

std::string Encoder::compressed(std::string_view element) const {
  const std::string z = deflate(element);
  return u32(miCOMPRESSED) + u32(static_cast<std::uint32_t>(z.size())) + z;
}

std::string deflate(std::string_view bytes) {
  uLongf size = compressBound(static_cast<uLong>(bytes.size()));
  std::string out(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &size,
                reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uLong>(bytes.size()),
                Z_BEST_COMPRESSION) != Z_OK) {
    throw std::runtime_error("zlib compress2 failed");
  }
  out.resize(size);
  return out;
}

std::uint16_t fixture_value(std::uint32_t r, std::uint32_t c, std::uint32_t f) {
  return static_cast<std::uint16_t>(100 * f + 10 * r + c + 1);
}

std::vector<std::uint16_t> fixture_column_major() {
  std::vector<std::uint16_t> v;
  for (std::uint32_t f = 0; f < kFrames; ++f)
    for (std::uint32_t c = 0; c < kCols; ++c)
      for (std::uint32_t r = 0; r < kRows; ++r) v.push_back(fixture_value(r, c, f));
  return v;
}

std::string fixture_matrix(bool big_endian) {
  return Encoder(big_endian)
      .uint16_matrix("depth", mxDOUBLE, {kRows, kCols, kFrames}, fixture_column_major());
}

std::string fixture_file(bool compressed, bool big_endian) {
  const Encoder e(big_endian);
  const std::string m = fixture_matrix(big_endian);
  return e.header() + (compressed ? e.compressed(m) : m);
}

}  // namespace puppet::test::mat

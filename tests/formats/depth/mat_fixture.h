// A tiny MAT v5 encoder for the depth tests: the 128-byte header, data elements (normal and
// small form, padded to 8), miMATRIX numeric arrays and miCOMPRESSED (zlib) variables, in
// either byte order. The tests build every fixture from these pieces, so a malformed variant
// differs from a valid one in exactly the field under test.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace puppet::test::mat {

// MAT type and class ids the fixtures use (values from the MAT-file format).
enum : std::uint32_t {
  miINT8 = 1,
  miUINT8 = 2,
  miINT16 = 3,
  miUINT16 = 4,
  miINT32 = 5,
  miUINT32 = 6,
  miDOUBLE = 9,
  miMATRIX = 14,
  miCOMPRESSED = 15
};
enum : std::uint8_t {
  mxCELL = 1,
  mxCHAR = 4,
  mxSPARSE = 5,
  mxDOUBLE = 6,
  mxUINT8 = 9,
  mxUINT16 = 11
};
constexpr std::uint32_t kComplex = 0x0800, kLogical = 0x0200;

class Encoder {
 public:
  explicit Encoder(bool big_endian = false) : big_(big_endian) {}

  std::string header(std::string_view text = "MATLAB 5.0 MAT-file, Platform: test") const;
  std::string u16(std::uint16_t v) const;
  std::string u32(std::uint32_t v) const;
  std::string f64(double v) const;
  // Tag + data + zero padding to 8; the small form when `data` has at most 4 bytes and
  // `small` is set (MATLAB's choice for short names and tiny arrays).
  std::string element(std::uint32_t type, std::string_view data, bool small = true) const;
  // A whole miMATRIX element: flags (class | extra flag bits), dims, name, then `parts`
  // (already encoded real/imaginary elements).
  std::string matrix(std::string_view name, std::uint8_t mx_class,
                     const std::vector<std::uint32_t>& dims, const std::string& parts,
                     std::uint32_t flag_bits = 0) const;
  // A uint16-stored numeric array (class `mx_class`).
  std::string uint16_matrix(std::string_view name, std::uint8_t mx_class,
                            const std::vector<std::uint32_t>& dims,
                            const std::vector<std::uint16_t>& values) const;
  // miCOMPRESSED around `element` (no padding, as MATLAB writes it).
  std::string compressed(std::string_view element) const;

 private:
  bool big_;
};

// zlib stream (deflate with the zlib wrapper) of `bytes`.
std::string deflate(std::string_view bytes);

// The small fixture: `depth`, class double stored as uint16, 3 rows x 4 cols x 2 frames,
// column-major, value(r, c, f) = 100 f + 10 r + c + 1.
constexpr std::uint32_t kRows = 3, kCols = 4, kFrames = 2;
std::uint16_t fixture_value(std::uint32_t r, std::uint32_t c, std::uint32_t f);
std::vector<std::uint16_t> fixture_column_major();
std::string fixture_matrix(bool big_endian = false);  // the miMATRIX element alone
std::string fixture_file(bool compressed, bool big_endian = false);

}  // namespace puppet::test::mat

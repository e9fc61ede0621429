// MATLAB MAT-file level 5 (v5 and v7: zlib-compressed variables) at the element level: the
// 128-byte header, data element tags (normal and the 4-byte small form), padding to 8 bytes,
// miCOMPRESSED variables and the miMATRIX sub-elements (array flags, dimensions, name, real
// and imaginary parts). Both byte orders. Only what a numeric array needs is decoded; other
// classes (char, cell, struct, sparse, objects) are walked over and reported by class.
// Every size and offset is checked against the bytes really there before it is used, and the
// inflated size of each compressed variable is capped (no zip bombs).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace puppet::formats::mat_v5 {

enum class Endian { Little, Big };

// Most bytes all compressed variables of one file may inflate to together.
constexpr std::size_t kMaxInflatedBytes = std::size_t{1} << 30;
constexpr std::size_t kHeaderBytes = 128;

// True when `head` (at least the first 128 bytes) is a level-5 MAT header: the text starts
// with "MATLAB 5.0 MAT-file", the endianness indicator reads "IM" or "MI" and the version
// is 0x0100 in that byte order.
bool looks_like_mat_v5(std::string_view head);

// A place in a file for error messages: a byte offset in the file, or an offset inside the
// inflated stream of the compressed element that starts at `compressed_at`.
struct Place {
  std::string file;
  bool inflated = false;
  std::size_t compressed_at = 0;  // file offset of the miCOMPRESSED tag (when inflated)
  std::size_t base = 0;           // file offset of buffer byte 0 (when not inflated)

  [[noreturn]] void fail(std::size_t offset, const std::string& reason) const;
};

// One bounds-checked view of a buffer (the file, or one inflated variable) in one byte order.
class Buffer {
 public:
  Buffer(std::string_view bytes, Endian endian, Place place,
         std::shared_ptr<const std::string> owner = nullptr)
      : bytes_(bytes), endian_(endian), place_(std::move(place)), owner_(std::move(owner)) {}

  std::size_t size() const { return bytes_.size(); }
  Endian endian() const { return endian_; }
  const Place& place() const { return place_; }
  [[noreturn]] void fail(std::size_t offset, const std::string& reason) const {
    place_.fail(offset, reason);
  }
  // `n` bytes at `offset`; throws unless they lie inside [0, end).
  std::string_view bytes(std::size_t offset, std::size_t n, std::size_t end,
                         const char* what) const;
  std::uint32_t u32(std::size_t offset, std::size_t end, const char* what) const;

 private:
  std::string_view bytes_;
  Endian endian_;
  Place place_;
  std::shared_ptr<const std::string> owner_;  // keeps inflated bytes alive with the view
};

// MATLAB array classes (mxClassID) and storage types (miType) this reader names.
enum MxClass : std::uint8_t {
  mxCELL = 1,
  mxSTRUCT,
  mxOBJECT,
  mxCHAR,
  mxSPARSE,
  mxDOUBLE,
  mxSINGLE,
  mxINT8,
  mxUINT8,
  mxINT16,
  mxUINT16,
  mxINT32,
  mxUINT32,
  mxINT64,
  mxUINT64
};
enum MiType : std::uint32_t {
  miINT8 = 1,
  miUINT8,
  miINT16,
  miUINT16,
  miINT32,
  miUINT32,
  miSINGLE,
  miDOUBLE = 9,
  miINT64 = 12,
  miUINT64,
  miMATRIX,
  miCOMPRESSED,
  miUTF8,
  miUTF16,
  miUTF32
};

const char* class_name(std::uint8_t mx_class);  // "double", "char", ... or "class N"

// Bytes per value of a numeric storage type; 0 when `type` is not one.
std::size_t numeric_size(std::uint32_t type);

// One top-level variable. For numeric classes the real part is decoded as a view (into the
// file, or into the inflated bytes `data` keeps alive).
struct Variable {
  std::string name;
  std::uint8_t mx_class = 0;
  bool complex = false;
  bool logical = false;
  std::vector<std::size_t> dims;
  std::size_t count = 0;  // product of dims (checked)

  // Numeric classes only:
  std::uint32_t real_type = 0;
  std::size_t real_offset = 0;  // offset of the real values inside `data`
  std::shared_ptr<const Buffer> data;
  std::size_t tag_offset = 0;  // where the matrix element starts inside `data`

  bool is_numeric() const { return mx_class >= mxDOUBLE && mx_class <= mxUINT64; }
  std::string describe() const;  // "'depth' (double 240x320x54)"
  [[noreturn]] void fail(const std::string& reason) const { data->fail(tag_offset, reason); }
};

// Checks the header and returns the file's byte order.
Endian parse_header(std::string_view bytes, const std::string& file);

// Every top-level variable in file order. Throws FormatError at the first structural fault.
// The real part of an uncompressed variable is a view into `bytes`: keep them alive while
// the result is in use (compressed variables own their inflated bytes).
std::vector<Variable> read_variables(std::string_view bytes, const std::string& file);

// The real part of a numeric variable as unsigned 16-bit counts, in MATLAB's (column-major)
// order. Throws at the first value that is not an integer in [0, 65535].
std::vector<std::uint16_t> real_as_uint16(const Variable& v);

}  // namespace puppet::formats::mat_v5

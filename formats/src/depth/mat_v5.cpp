#include "depth/mat_v5.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <type_traits>

#define ZLIB_CONST
#include <zlib.h>

namespace puppet::formats::mat_v5 {

namespace {

constexpr bool kHostLittle = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;
constexpr std::string_view kText = "MATLAB 5.0 MAT-file";
// A name longer than this is damage (MATLAB's limit is 63 characters).
constexpr std::size_t kMaxName = 4096;
// MATLAB has no such limit, but no numeric array of interest has more dimensions.
constexpr std::size_t kMaxDims = 32;

template <typename T>
T load(const char* p, Endian e) {
  std::array<char, sizeof(T)> b;
  std::memcpy(b.data(), p, sizeof(T));
  if ((e == Endian::Little) != kHostLittle) std::reverse(b.begin(), b.end());
  T v;
  std::memcpy(&v, b.data(), sizeof(T));
  return v;
}

std::string type_name(std::uint32_t type) {
  static const char* const kNames[] = {
      "",         "miINT8",       "miUINT8",  "miINT16", "miUINT16", "miINT32", "miUINT32",
      "miSINGLE", "type 8",       "miDOUBLE", "type 10", "type 11",  "miINT64", "miUINT64",
      "miMATRIX", "miCOMPRESSED", "miUTF8",   "miUTF16", "miUTF32"};
  if (type >= 1 && type < sizeof kNames / sizeof kNames[0]) return kNames[type];
  return "type " + std::to_string(type);
}

std::size_t padded(std::size_t n) {
  return n + (8 - n % 8) % 8;
}

// A data element's tag: its type, the size of its data and where its data and the next
// element start. Small elements (size <= 4 in the tag's upper half) have their data in the
// tag's second word.
struct Tag {
  std::size_t at = 0;
  std::uint32_t type = 0;
  std::size_t size = 0;
  std::size_t data = 0;
  std::size_t next = 0;
};

// Reads the tag at `at`; the element (with its padding to 8 bytes, except for compressed
// elements, which MATLAB does not pad) must end at or before `end`.
Tag read_tag(const Buffer& b, std::size_t at, std::size_t end) {
  Tag t;
  t.at = at;
  const std::uint32_t word = b.u32(at, end, "an element tag");
  if (word >> 16 != 0) {
    t.type = word & 0xFFFF;
    t.size = word >> 16;
    if (t.size > 4) {
      b.fail(at, "small element of type " + type_name(t.type) + " declares " +
                     std::to_string(t.size) + " bytes (at most 4 fit)");
    }
    b.bytes(at, 8, end, "a small element");
    t.data = at + 4;
    t.next = at + 8;
    return t;
  }
  t.type = word;
  t.size = b.u32(at + 4, end, "an element tag");
  t.data = at + 8;
  if (t.size > end - t.data) {
    b.fail(at, "element of type " + type_name(t.type) + " declares " + std::to_string(t.size) +
                   " bytes but only " + std::to_string(end - t.data) + " remain in its container");
  }
  const std::size_t span = t.type == miCOMPRESSED ? t.size : padded(t.size);
  if (span > end - t.data) {
    b.fail(at, "the padding of this " + type_name(t.type) + " element to 8 bytes runs past " +
                   "the end of its container");
  }
  t.next = t.data + span;
  return t;
}

Tag expect_tag(const Buffer& b, std::size_t at, std::size_t end, std::uint32_t type,
               const char* what) {
  Tag t = read_tag(b, at, end);
  if (t.type != type) {
    b.fail(at, std::string(what) + " must be " + type_name(type) + ", found " + type_name(t.type));
  }
  return t;
}

std::string dims_text(const std::vector<std::size_t>& dims) {
  std::string s;
  for (std::size_t d : dims) s += (s.empty() ? "" : "x") + std::to_string(d);
  return s;
}

Variable parse_matrix(const std::shared_ptr<const Buffer>& b, const Tag& m) {
  Variable v;
  v.data = b;
  v.tag_offset = m.at;
  if (m.size == 0) return v;  // MATLAB's empty placeholder: no flags, no name
  const std::size_t end = m.data + m.size;

  const Tag flags = expect_tag(*b, m.data, end, miUINT32, "the array flags");
  if (flags.size != 8) b->fail(flags.at, "the array flags must be 8 bytes");
  const std::uint32_t word = b->u32(flags.data, end, "the array flags");
  v.mx_class = static_cast<std::uint8_t>(word & 0xFF);
  v.complex = (word & 0x0800) != 0;
  v.logical = (word & 0x0200) != 0;

  const Tag dims = expect_tag(*b, flags.next, end, miINT32, "the dimensions");
  if (dims.size % 4 != 0 || dims.size < 8 || dims.size / 4 > kMaxDims) {
    b->fail(dims.at, "the dimensions take " + std::to_string(dims.size) + " bytes; expected 2 to " +
                         std::to_string(kMaxDims) + " 4-byte values");
  }
  v.count = 1;
  bool overflow = false;
  for (std::size_t k = 0; k < dims.size / 4; ++k) {
    const std::uint32_t d = b->u32(dims.data + 4 * k, end, "a dimension");
    if (d > 0x7FFFFFFFu) b->fail(dims.data + 4 * k, "negative dimension");
    v.dims.push_back(d);
    if (d != 0 && v.count > std::numeric_limits<std::size_t>::max() / d) overflow = true;
    if (!overflow) v.count *= d;
  }
  if (overflow) b->fail(dims.at, "the dimensions " + dims_text(v.dims) + " overflow");

  const Tag name = expect_tag(*b, dims.next, end, miINT8, "the array name");
  if (name.size > kMaxName) b->fail(name.at, "array name longer than 4096 bytes");
  v.name = std::string(b->bytes(name.data, name.size, end, "the array name"));
  if (!v.is_numeric()) return v;  // walked over; the caller reports it by class

  std::size_t pos = name.next;
  for (int part = 0; part < (v.complex ? 2 : 1); ++part) {
    const char* what = part == 0 ? "real part" : "imaginary part";
    const Tag t = read_tag(*b, pos, end);
    const std::size_t es = numeric_size(t.type);
    if (es == 0) {
      b->fail(t.at, std::string("the ") + what + " of " + v.describe() + " is stored as " +
                        type_name(t.type) + ", not a numeric type");
    }
    if (v.count > std::numeric_limits<std::size_t>::max() / es || t.size != v.count * es) {
      b->fail(t.at, std::string("the ") + what + " of " + v.describe() + " holds " +
                        std::to_string(t.size) + " bytes; its dimensions need " +
                        std::to_string(v.count) + " values of " + std::to_string(es) + " bytes");
    }
    if (part == 0) {
      v.real_type = t.type;
      v.real_offset = t.data;
    }
    pos = t.next;
  }
  if (pos != end) {
    b->fail(pos, std::to_string(end - pos) + " unexpected bytes after the data of " + v.describe());
  }
  return v;
}

// Inflates one miCOMPRESSED element. The output may not exceed `budget` nor, once the
// inner tag is out, what that tag declares: a stream that inflates further is refused
// before it can take more memory.
std::shared_ptr<std::string> inflate_element(const Buffer& file, const Tag& t, std::size_t budget) {
  Place where = file.place();
  where.inflated = true;
  where.compressed_at = where.base + t.at;
  const std::string_view in = file.bytes(t.data, t.size, file.size(), "the compressed data");

  z_stream z{};
  if (inflateInit(&z) != Z_OK) where.fail(0, "zlib could not start");
  struct End {
    z_stream* z;
    ~End() { inflateEnd(z); }
  } end_guard{&z};
  z.next_in = reinterpret_cast<const Bytef*>(in.data());
  z.avail_in = static_cast<uInt>(in.size());

  auto out = std::make_shared<std::string>();
  std::size_t limit = budget;  // most bytes allowed
  bool tightened = false;
  std::size_t produced = 0;
  for (;;) {
    if (produced == out->size()) {
      // Grows with the real output only; one byte beyond the limit is room to notice a
      // stream that goes on. produced <= limit here, so this always grows.
      out->resize(std::min(limit + 1, std::max<std::size_t>(out->size() * 2, 65536)));
    }
    const std::size_t space = std::min<std::size_t>(out->size() - produced, 1u << 30);
    z.next_out = reinterpret_cast<Bytef*>(&(*out)[produced]);
    z.avail_out = static_cast<uInt>(space);
    const int rc = inflate(&z, Z_NO_FLUSH);
    produced += space - z.avail_out;
    if (!tightened && produced >= 8) {
      const auto type = load<std::uint32_t>(out->data(), file.endian());
      if (type != miMATRIX) {
        where.fail(0,
                   "the compressed element holds a " + type_name(type) + " element, not a matrix");
      }
      const auto size = load<std::uint32_t>(out->data() + 4, file.endian());
      limit = std::min(limit, 8 + padded(size));
      tightened = true;
    }
    if (produced > limit) {
      where.fail(limit, "the zlib stream inflates beyond " + std::to_string(limit) + " bytes" +
                            (tightened ? ", the size its matrix element declares"
                                       : ", the most this reader accepts"));
    }
    if (rc == Z_STREAM_END) break;
    if (rc == Z_BUF_ERROR && z.avail_in == 0) {
      where.fail(produced, "the zlib stream is cut short after " + std::to_string(t.size) +
                               " compressed bytes");
    }
    if (rc != Z_OK && rc != Z_BUF_ERROR) {
      where.fail(produced, std::string("corrupt zlib stream (") + (z.msg ? z.msg : "error") +
                               ") after " + std::to_string(in.size() - z.avail_in) +
                               " compressed bytes");
    }
  }
  if (z.avail_in != 0) {
    where.fail(produced,
               std::to_string(z.avail_in) + " compressed bytes follow the end of the zlib stream");
  }
  out->resize(produced);
  return out;
}

}  // namespace

void Place::fail(std::size_t offset, const std::string& reason) const {
  if (inflated) {
    throw FormatError(Location::at_byte(file, compressed_at),
                      "in the compressed element at byte " + std::to_string(compressed_at) +
                          ", inflated offset " + std::to_string(offset) + ": " + reason);
  }
  throw FormatError(Location::at_byte(file, base + offset), reason);
}

std::string_view Buffer::bytes(std::size_t offset, std::size_t n, std::size_t end,
                               const char* what) const {
  end = std::min(end, bytes_.size());
  if (offset > end || n > end - offset) {
    fail(std::min(offset, end), std::string(what) + " (" + std::to_string(n) +
                                    " bytes) runs past the end of its container");
  }
  return bytes_.substr(offset, n);
}

std::uint32_t Buffer::u32(std::size_t offset, std::size_t end, const char* what) const {
  return load<std::uint32_t>(bytes(offset, 4, end, what).data(), endian_);
}

const char* class_name(std::uint8_t mx_class) {
  static const char* const kNames[] = {
      "class 0", "cell",   "struct",          "object", "char",   "sparse", "double",
      "single",  "int8",   "uint8",           "int16",  "uint16", "int32",  "uint32",
      "int64",   "uint64", "function handle", "opaque"};
  return mx_class < sizeof kNames / sizeof kNames[0] ? kNames[mx_class] : "unknown class";
}

std::size_t numeric_size(std::uint32_t type) {
  switch (type) {
    case miINT8:
    case miUINT8:
      return 1;
    case miINT16:
    case miUINT16:
      return 2;
    case miINT32:
    case miUINT32:
    case miSINGLE:
      return 4;
    case miDOUBLE:
    case miINT64:
    case miUINT64:
      return 8;
    default:
      return 0;
  }
}

std::string Variable::describe() const {
  std::string s = name.empty() ? std::string("an unnamed variable") : "'" + name + "'";
  if (mx_class == 0 && dims.empty()) return s + " (empty element)";
  s += std::string(" (") + (complex ? "complex " : "") + (logical ? "logical " : "") +
       class_name(mx_class);
  if (!dims.empty()) s += " " + dims_text(dims);
  return s + ")";
}

bool looks_like_mat_v5(std::string_view head) {
  if (head.size() < kHeaderBytes || head.substr(0, kText.size()) != kText) return false;
  const std::string_view mark = head.substr(126, 2);
  if (mark != "IM" && mark != "MI") return false;
  const Endian e = mark == "IM" ? Endian::Little : Endian::Big;
  return load<std::uint16_t>(head.data() + 124, e) == 0x0100;
}

Endian parse_header(std::string_view bytes, const std::string& file) {
  const Place place{file};
  if (bytes.size() < kHeaderBytes) {
    place.fail(0, "the file has " + std::to_string(bytes.size()) +
                      " bytes, fewer than the 128-byte MAT-file header");
  }
  if (bytes.substr(0, 10) == "MATLAB 7.3") {
    place.fail(0, "a MAT v7.3 file (HDF5) is not supported; save it with -v7 or -v6");
  }
  if (bytes.substr(0, kText.size()) != kText) {
    place.fail(0, "not a level-5 MAT-file: the header text does not start with '" +
                      std::string(kText) + "'");
  }
  const std::string_view mark = bytes.substr(126, 2);
  if (mark != "IM" && mark != "MI") {
    std::ostringstream s;
    s << "the endianness indicator is 0x" << std::hex << (static_cast<unsigned>(mark[0]) & 0xFF)
      << " 0x" << (static_cast<unsigned>(mark[1]) & 0xFF) << ", expected 'IM' or 'MI'";
    place.fail(126, s.str());
  }
  const Endian e = mark == "IM" ? Endian::Little : Endian::Big;
  const auto version = load<std::uint16_t>(bytes.data() + 124, e);
  if (version != 0x0100) {
    place.fail(124, "MAT-file version " + std::to_string(version) + ", expected 256 (0x0100)");
  }
  return e;
}

std::vector<Variable> read_variables(std::string_view bytes, const std::string& file) {
  const Endian e = parse_header(bytes, file);
  auto whole = std::make_shared<const Buffer>(bytes, e, Place{file});
  std::vector<Variable> out;
  std::size_t budget = kMaxInflatedBytes;
  std::size_t pos = kHeaderBytes;
  while (pos < bytes.size()) {
    if (bytes.size() - pos < 8) {
      whole->fail(pos, std::to_string(bytes.size() - pos) +
                           " stray bytes at the end of the file, too few for an element");
    }
    const Tag t = read_tag(*whole, pos, bytes.size());
    if (t.type == miMATRIX) {
      out.push_back(parse_matrix(whole, t));
    } else if (t.type == miCOMPRESSED) {
      std::shared_ptr<std::string> raw = inflate_element(*whole, t, budget);
      budget -= raw->size();
      Place inner{file, true, t.at, 0};
      auto b = std::make_shared<const Buffer>(*raw, e, inner, raw);
      const Tag m = expect_tag(*b, 0, raw->size(), miMATRIX, "a compressed element's content");
      if (m.next != raw->size()) {
        b->fail(m.next,
                std::to_string(raw->size() - m.next) + " inflated bytes follow the matrix element");
      }
      out.push_back(parse_matrix(b, m));
    } else {
      whole->fail(pos, "top-level element of type " + type_name(t.type) +
                           " is not a variable (expected miMATRIX or miCOMPRESSED)");
    }
    pos = t.next;
  }
  if (out.empty()) whole->fail(pos, "the file holds no variables");
  return out;
}

namespace {

template <typename T>
void convert(const Variable& v, std::vector<std::uint16_t>& out) {
  const Buffer& b = *v.data;
  const std::string_view raw =
      b.bytes(v.real_offset, v.count * sizeof(T), b.size(), "the real part");
  for (std::size_t i = 0; i < v.count; ++i) {
    const T x = load<T>(raw.data() + i * sizeof(T), b.endian());
    bool ok;
    if constexpr (std::is_floating_point_v<T>) {
      ok = x >= 0 && x <= 65535 && std::floor(x) == x;  // false for NaN
    } else if constexpr (std::is_signed_v<T>) {
      ok = x >= 0 && static_cast<std::int64_t>(x) <= 65535;
    } else {
      ok = static_cast<std::uint64_t>(x) <= 65535;
    }
    if (!ok) {
      std::ostringstream s;
      s.precision(17);
      s << +x;
      b.fail(v.real_offset + i * sizeof(T), "value " + s.str() + " (element " + std::to_string(i) +
                                                ") of " + v.describe() +
                                                " is not a count: an integer in 0..65535");
    }
    out[i] = static_cast<std::uint16_t>(x);
  }
}

}  // namespace

std::vector<std::uint16_t> real_as_uint16(const Variable& v) {
  if (!v.is_numeric()) v.fail(v.describe() + " is not a numeric array");
  std::vector<std::uint16_t> out(v.count);
  switch (v.real_type) {
    case miINT8:
      convert<std::int8_t>(v, out);
      break;
    case miUINT8:
      convert<std::uint8_t>(v, out);
      break;
    case miINT16:
      convert<std::int16_t>(v, out);
      break;
    case miUINT16:
      convert<std::uint16_t>(v, out);
      break;
    case miINT32:
      convert<std::int32_t>(v, out);
      break;
    case miUINT32:
      convert<std::uint32_t>(v, out);
      break;
    case miSINGLE:
      convert<float>(v, out);
      break;
    case miDOUBLE:
      convert<double>(v, out);
      break;
    case miINT64:
      convert<std::int64_t>(v, out);
      break;
    case miUINT64:
      convert<std::uint64_t>(v, out);
      break;
    default:
      v.fail("unsupported storage type");
  }
  return out;
}

}  // namespace puppet::formats::mat_v5

#include "osc_decode.h"

#include <cstring>
#include <stdexcept>

namespace puppet::drivers::test {
namespace {

struct Reader {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t at = 0;
  void need(std::size_t n) const {
    if (size - at < n) throw std::runtime_error("OSC: truncated");
  }
  std::uint64_t be(int bytes) {
    need(static_cast<std::size_t>(bytes));
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v = v << 8 | data[at++];
    return v;
  }
  std::string string() {
    const void* end = std::memchr(data + at, 0, size - at);
    if (!end) throw std::runtime_error("OSC: unterminated string");
    std::string s(reinterpret_cast<const char*>(data + at),
                  static_cast<const std::uint8_t*>(end) - (data + at));
    std::size_t padded = (s.size() + 4) & ~std::size_t{3};
    need(padded);
    for (std::size_t i = s.size(); i < padded; ++i) {
      if (data[at + i] != 0) throw std::runtime_error("OSC: padding not zero");
    }
    at += padded;
    return s;
  }
};

}  // namespace

OscMessage decode_osc_message(const std::uint8_t* data, std::size_t size) {
  if (size % 4 != 0) throw std::runtime_error("OSC: message size not a multiple of 4");
  Reader r{data, size};
  OscMessage m;
  m.address = r.string();
  const std::string tags = r.string();
  if (tags.empty() || tags[0] != ',') throw std::runtime_error("OSC: no type tag string");
  for (char t : tags.substr(1)) {
    if (t == 'i') {
      m.args.emplace_back(static_cast<std::int32_t>(static_cast<std::uint32_t>(r.be(4))));
    } else if (t == 'f') {
      const auto bits = static_cast<std::uint32_t>(r.be(4));
      float f;
      std::memcpy(&f, &bits, sizeof f);
      m.args.emplace_back(f);
    } else if (t == 's') {
      m.args.emplace_back(r.string());
    } else {
      throw std::runtime_error(std::string("OSC: unexpected type tag ") + t);
    }
  }
  if (r.at != size) throw std::runtime_error("OSC: bytes after the arguments");
  return m;
}

OscBundle decode_osc_bundle(const std::vector<std::uint8_t>& bytes) {
  Reader r{bytes.data(), bytes.size()};
  if (r.string() != "#bundle") throw std::runtime_error("OSC: not a bundle");
  OscBundle b;
  b.time_tag = r.be(8);
  while (r.at < bytes.size()) {
    const auto n = static_cast<std::size_t>(r.be(4));
    r.need(n);
    b.messages.push_back(decode_osc_message(bytes.data() + r.at, n));
    r.at += n;
  }
  return b;
}

}  // namespace puppet::drivers::test

// OSC 1.0 encoding (opensoundcontrol.org spec 1.0): messages with int32 ('i'), float32 ('f')
// and string ('s') arguments, and bundles of messages. Everything is big-endian; strings and
// blobs end in a NUL and are padded with NULs to a multiple of 4 bytes.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace puppet::drivers::io::osc {

class Message {
 public:
  explicit Message(std::string address);  // must start with '/'
  Message& add(std::int32_t value);
  Message& add(float value);
  Message& add(std::string_view value);
  std::vector<std::uint8_t> encode() const;

 private:
  std::string address_;
  std::string type_tags_ = ",";
  std::vector<std::uint8_t> arguments_;
};

// The OSC time tag meaning "immediately".
constexpr std::uint64_t kImmediately = 1;

class Bundle {
 public:
  explicit Bundle(std::uint64_t time_tag = kImmediately) : time_tag_(time_tag) {}
  Bundle& add(const Message& message);
  std::vector<std::uint8_t> encode() const;

 private:
  std::uint64_t time_tag_;
  std::vector<std::vector<std::uint8_t>> elements_;
};

// Appends an OSC-string: the bytes, a NUL, NULs to a multiple of 4.
void append_padded_string(std::vector<std::uint8_t>& out, std::string_view s);

}  // namespace puppet::drivers::io::osc

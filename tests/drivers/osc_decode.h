// A strict OSC 1.0 decoder for the tests: it checks the padding and sizes the encoder must
// get right, and throws std::runtime_error on anything malformed.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace puppet::drivers::test {

using OscArg = std::variant<std::int32_t, float, std::string>;
struct OscMessage {
  std::string address;
  std::vector<OscArg> args;
};
struct OscBundle {
  std::uint64_t time_tag = 0;
  std::vector<OscMessage> messages;
};

OscMessage decode_osc_message(const std::uint8_t* data, std::size_t size);
OscBundle decode_osc_bundle(const std::vector<std::uint8_t>& bytes);

}  // namespace puppet::drivers::test

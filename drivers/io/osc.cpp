#include "io/osc.h"

#include <cstring>
#include <stdexcept>

namespace puppet::drivers::io::osc {
namespace {

void append_be(std::vector<std::uint8_t>& out, std::uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

}  // namespace

void append_padded_string(std::vector<std::uint8_t>& out, std::string_view s) {
  out.insert(out.end(), s.begin(), s.end());
  out.push_back(0);
  while (out.size() % 4 != 0) out.push_back(0);
}

Message::Message(std::string address) : address_(std::move(address)) {
  if (address_.empty() || address_[0] != '/' || address_.find('\0') != std::string::npos) {
    throw std::invalid_argument("OSC address must start with '/': " + address_);
  }
}

Message& Message::add(std::int32_t value) {
  type_tags_ += 'i';
  append_be(arguments_, static_cast<std::uint32_t>(value), 4);
  return *this;
}

Message& Message::add(float value) {
  type_tags_ += 'f';
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  append_be(arguments_, bits, 4);
  return *this;
}

Message& Message::add(std::string_view value) {
  if (value.find('\0') != std::string_view::npos) {
    throw std::invalid_argument("OSC string argument contains a NUL");
  }
  type_tags_ += 's';
  append_padded_string(arguments_, value);
  return *this;
}

std::vector<std::uint8_t> Message::encode() const {
  std::vector<std::uint8_t> out;
  append_padded_string(out, address_);
  append_padded_string(out, type_tags_);
  out.insert(out.end(), arguments_.begin(), arguments_.end());
  return out;
}

Bundle& Bundle::add(const Message& message) {
  elements_.push_back(message.encode());
  return *this;
}

std::vector<std::uint8_t> Bundle::encode() const {
  std::vector<std::uint8_t> out;
  append_padded_string(out, "#bundle");
  append_be(out, time_tag_, 8);
  for (const auto& element : elements_) {
    // Every element is a multiple of 4 bytes already (the message encoding pads).
    append_be(out, static_cast<std::uint32_t>(element.size()), 4);
    out.insert(out.end(), element.begin(), element.end());
  }
  return out;
}

}  // namespace puppet::drivers::io::osc

// Streams CharacterFrames as OSC over UDP: one bundle per frame, addresses
//   /puppet/joint/<name>  f f f f   rotation quaternion w x y z (one message per joint)
//   /puppet/root          f f f     root translation, millimetres
//   /puppet/class         s         motion class name
//   /puppet/blend         f         blend weight 0..1
// The bundle's time tag is "immediately": receivers apply frames as they arrive.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/character_frame.h"

namespace puppet::drivers::io {

// The OSC bundle of one frame.
std::vector<std::uint8_t> encode_character_frame(const CharacterFrame& frame);

// "host:port" or "[v6-address]:port"; throws std::invalid_argument.
void split_host_port(const std::string& text, std::string& host, std::string& port);

class OscSink {
 public:
  // Resolves the address and opens a UDP socket; throws std::runtime_error.
  explicit OscSink(const std::string& host_port);
  ~OscSink();
  OscSink(const OscSink&) = delete;
  OscSink& operator=(const OscSink&) = delete;

  // Sends one bundle; a receiver that is not listening is not an error for UDP (counted).
  void send(const CharacterFrame& frame);
  std::uint64_t sent() const { return sent_; }
  std::uint64_t failed() const { return failed_; }

 private:
  int socket_ = -1;
  std::uint64_t sent_ = 0;
  std::uint64_t failed_ = 0;
};

}  // namespace puppet::drivers::io

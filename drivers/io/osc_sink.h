// Streams CharacterFrames as OSC 1.0 over UDP: one bundle per frame (time tag 1,
// "immediately": receivers apply frames as they arrive), its messages in this order:
//   /puppet/frame          i f        frame number (from 0), time in seconds
//   /puppet/joint/<name>   f f f f    local rotation quaternion w x y z (one message per
//                                     joint, in the skeleton's order)
//   /puppet/root           f f f      root translation, millimetres
//   /puppet/class          s i        the class in force: name and index ("" and -1: none)
//   /puppet/blend          f s i      the cross-fade: the weight 0..1 of the class in force
//                                     against the class fading out (1: no fade runs), and
//                                     while it is below 1 that class ("" and -1: none)
//   /puppet/drive          f          the largest weight 0..1 with which the user drives a
//                                     joint (0: nobody, the base pose alone)
// docs/drivers/kinect.md, "OSC stream", has the receiver's side.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/motion_sink.h"

namespace puppet::drivers::io {

// The OSC bundle of one frame.
std::vector<std::uint8_t> encode_character_frame(const CharacterFrame& frame);

// "host:port" or "[v6-address]:port", the port 1..65535; throws std::invalid_argument.
void split_host_port(const std::string& text, std::string& host, std::string& port);

class OscSink : public MotionSink {
 public:
  // Resolves the address and opens a UDP socket; throws std::invalid_argument (not
  // HOST:PORT) or std::runtime_error (no such host, no socket).
  explicit OscSink(const std::string& host_port);
  ~OscSink() override;
  OscSink(const OscSink&) = delete;
  OscSink& operator=(const OscSink&) = delete;

  // Sends one bundle; a receiver that is not listening is not an error for UDP (counted).
  void add(const CharacterFrame& frame) override;
  std::uint64_t sent() const { return sent_; }
  std::uint64_t failed() const { return failed_; }

 private:
  int socket_ = -1;
  std::uint64_t sent_ = 0;
  std::uint64_t failed_ = 0;
};

}  // namespace puppet::drivers::io

// The camera's command channel (§2): a vendor control OUT carries "GM" + payload length in
// words + command id + tag; the reply is polled with vendor control IN until it comes back
// as "RB" with the same command id and tag. The tag advances after every command, answered
// or not, so a late reply to an abandoned command can never pass for the next one's.
#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

#include "usb/transport.h"

namespace puppet::drivers::kinect {

struct CommandStats {
  std::uint64_t commands = 0;
  std::uint64_t polls_not_ready = 0;   // empty (or full-buffer) replies that meant "poll again"
  std::uint64_t replies_rejected = 0;  // wrong magic, command, tag or length: skipped
};

class CommandChannel {
 public:
  explicit CommandChannel(usb::Device& camera, std::uint16_t first_tag = 0);

  // One exchange; returns the reply payload. Throws KinectError(Timeout) when no valid reply
  // arrives in time, KinectError(Protocol) for a payload that cannot be sent, UsbError from
  // the transport.
  std::vector<std::uint8_t> exchange(
      std::uint16_t command, const std::vector<std::uint16_t>& words,
      std::chrono::milliseconds timeout = std::chrono::milliseconds(500));

  std::uint16_t read_register(std::uint16_t reg);
  void write_register(std::uint16_t reg, std::uint16_t value);

  std::uint16_t next_tag() const { return tag_; }
  // The pause between polls for a reply (default 100 us). Zero for a device that answers at
  // once by construction (the control fuzz target, tests/fuzz), whose polls need no pause.
  void set_poll_interval(std::chrono::microseconds interval) { poll_interval_ = interval; }
  const CommandStats& stats() const { return stats_; }

 private:
  usb::Device& camera_;
  std::uint16_t tag_;
  std::chrono::microseconds poll_interval_{100};
  CommandStats stats_;
};

// Builds a command's bytes (header + payload), for the channel and for test devices.
std::vector<std::uint8_t> encode_command(std::uint16_t command, std::uint16_t tag,
                                         const std::vector<std::uint16_t>& words);

}  // namespace puppet::drivers::kinect

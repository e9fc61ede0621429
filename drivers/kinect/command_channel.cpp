#include "kinect/command_channel.h"

#include <cstdio>
#include <string>
#include <thread>

#include "kinect/kinect_error.h"
#include "kinect/protocol.h"

namespace puppet::drivers::kinect {
namespace {

std::uint16_t le16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | p[1] << 8);
}

void put_le16(std::vector<std::uint8_t>& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v & 0xFF));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
}

constexpr unsigned kTransferTimeoutMs = 250;

std::string hex(unsigned v) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%02x", v);
  return text;
}

}  // namespace

std::vector<std::uint8_t> encode_command(std::uint16_t command, std::uint16_t tag,
                                         const std::vector<std::uint16_t>& words) {
  std::vector<std::uint8_t> out;
  out.reserve(kCommandHeaderBytes + words.size() * 2);
  out.push_back(kCommandMagic[0]);
  out.push_back(kCommandMagic[1]);
  put_le16(out, static_cast<std::uint16_t>(words.size()));
  put_le16(out, command);
  put_le16(out, tag);
  for (std::uint16_t w : words) put_le16(out, w);
  return out;
}

CommandChannel::CommandChannel(usb::Device& camera, std::uint16_t first_tag)
    : camera_(camera), tag_(first_tag) {}

std::vector<std::uint8_t> CommandChannel::exchange(std::uint16_t command,
                                                   const std::vector<std::uint16_t>& words,
                                                   std::chrono::milliseconds timeout) {
  const std::vector<std::uint8_t> request = encode_command(command, tag_, words);
  if (request.size() > kMaxCommandBytes) {
    throw KinectError(KinectError::Kind::Protocol, "camera command too long");
  }
  const std::uint16_t tag = tag_++;
  ++stats_.commands;
  camera_.control_out({kRequestTypeVendorOut, kRequestCommand, 0, 0}, request.data(),
                      request.size(), kTransferTimeoutMs);

  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::uint8_t reply[kMaxReplyBytes];
  std::string last_problem = "no reply";
  while (true) {
    const std::size_t got = camera_.control_in({kRequestTypeVendorIn, kRequestCommand, 0, 0}, reply,
                                               sizeof reply, kTransferTimeoutMs);
    if (got == 0 || got == sizeof reply) {
      ++stats_.polls_not_ready;  // not ready yet (a full buffer is treated the same way)
    } else if (got < kCommandHeaderBytes) {
      ++stats_.replies_rejected;
      last_problem = "reply shorter than its header";
    } else if (reply[0] != kReplyMagic[0] || reply[1] != kReplyMagic[1]) {
      ++stats_.replies_rejected;
      last_problem = "reply without the RB magic";
    } else if (le16(reply + 4) != command || le16(reply + 6) != tag) {
      ++stats_.replies_rejected;  // a stale reply to an earlier command
      last_problem =
          "reply to command " + hex(le16(reply + 4)) + " tag " + std::to_string(le16(reply + 6));
    } else if (static_cast<std::size_t>(le16(reply + 2)) * 2 != got - kCommandHeaderBytes) {
      ++stats_.replies_rejected;
      last_problem = "reply length field disagrees with the bytes received";
    } else {
      return std::vector<std::uint8_t>(reply + kCommandHeaderBytes, reply + got);
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      throw KinectError(KinectError::Kind::Timeout, "camera did not answer command " +
                                                        hex(command) + " (tag " +
                                                        std::to_string(tag) + "): " + last_problem);
    }
    if (poll_interval_.count() > 0) std::this_thread::sleep_for(poll_interval_);
  }
}

std::uint16_t CommandChannel::read_register(std::uint16_t reg) {
  const auto reply = exchange(kCmdReadRegister, {reg});
  if (reply.size() < 4) {
    throw KinectError(KinectError::Kind::Protocol,
                      "register read reply too short (" + std::to_string(reply.size()) + " bytes)");
  }
  return le16(reply.data() + 2);  // the value is the second word
}

void CommandChannel::write_register(std::uint16_t reg, std::uint16_t value) {
  // The reply is expected to be one zero word; libfreenect only warns otherwise, and so do we
  // (by ignoring it): a write the camera refused shows up as a stream that never starts.
  exchange(kCmdWriteRegister, {reg, value});
}

}  // namespace puppet::drivers::kinect

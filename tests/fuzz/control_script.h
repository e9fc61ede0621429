// The input of fuzz_kinect_control, shared by the target and the seed maker (make_seeds.cpp):
// the replies a camera and its motor give to what the driver asks, one record per control IN
// transfer, in the order they are asked for:
//
//   record := flags:u8  length:u16 LE  bytes[length]      (fewer bytes at the input's end)
//
// The transfer returns min(length, the bytes asked for). Flags patch the reply's header from
// the request it answers, so a fuzzer can keep a header valid while it changes the payload:
// bit 0 the "RB" magic, bit 1 the command id, bit 2 the tag, bit 3 the length in words.
// Control OUT transfers succeed; any transfer after the last record fails as unplugged.
//
// run_controls is what the driver asks (the camera's init, a register read, depth started
// and stopped, the motor's state), and the seed maker records a simulated Kinect's answers to
// the same calls.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "kinect/discovery.h"
#include "usb/transport.h"

namespace puppet::fuzz {

constexpr std::uint8_t kPatchMagic = 1, kPatchCommand = 2, kPatchTag = 4, kPatchLength = 8;

// The camera's and the motor's replies, read from one input.
class ReplyScript {
 public:
  ReplyScript(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  // One control IN transfer: the next record into `out` (capacity `length`).
  std::size_t reply(std::uint8_t* out, std::size_t length);
  // One control OUT transfer: a command's header is kept for patching its replies.
  void request(const std::uint8_t* data, std::size_t length);
  bool exhausted() const { return at_ >= size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
  std::uint8_t command_[8] = {};
};

// A usb::Device whose transfers a ReplyScript answers; the isochronous stream it starts
// carries no packets.
std::unique_ptr<drivers::usb::Device> scripted_device(ReplyScript& script,
                                                      const drivers::usb::DeviceInfo& info);

// A stream that carries no packets and ends when stopped (for devices that have none).
std::unique_ptr<drivers::usb::IsoStream> idle_iso_stream(drivers::usb::IsoHandler& handler);

// The calls, each stage on its own (a stage that fails does not stop the next). Aborts when a
// reply that was accepted gives a result outside what the driver promises.
void run_controls(std::unique_ptr<drivers::usb::Device> camera, drivers::kinect::Model model,
                  drivers::usb::Device& motor);

}  // namespace puppet::fuzz

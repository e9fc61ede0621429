// Errors of the Kinect protocol layer (the device answered, but not as §2 says, or not in
// time). USB-level failures stay usb::UsbError so callers can tell unplug from protocol.
#pragma once

#include <stdexcept>
#include <string>

namespace puppet::drivers::kinect {

class KinectError : public std::runtime_error {
 public:
  enum class Kind { Protocol, Timeout, Unsupported };
  KinectError(Kind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

}  // namespace puppet::drivers::kinect

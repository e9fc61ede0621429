// The one error type of the USB layer. The kind is what callers branch on: the CLI turns
// Access into "install the udev rule", Busy into "another program holds the device", and
// NoDevice into "unplugged" (which --reconnect survives).
#pragma once

#include <stdexcept>
#include <string>

namespace puppet::drivers::usb {

enum class UsbErrorKind {
  NoDevice,  // unplugged, or gone while we used it
  Access,    // no permission to open the device node
  Busy,      // the interface is claimed by another program or driver
  Timeout,   // a transfer did not complete in time
  Stall,     // the device refused the request (endpoint halted)
  Io,        // any other transfer or bus failure
};

const char* to_string(UsbErrorKind kind);

class UsbError : public std::runtime_error {
 public:
  UsbError(UsbErrorKind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
  UsbErrorKind kind() const { return kind_; }

 private:
  UsbErrorKind kind_;
};

}  // namespace puppet::drivers::usb

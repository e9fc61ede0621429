// The libusb implementation of the transport. One libusb context per Bus, and one thread the
// Bus owns that runs libusb's event handling: every transfer (control ones included) is
// asynchronous and completes on that thread. Shutdown order: streams stop (cancel, reap every
// transfer), devices close, then the event thread is joined and the context freed.
#pragma once

#include <memory>

#include "usb/transport.h"

namespace puppet::drivers::usb {

// Throws UsbError(Io) when libusb cannot be initialised.
std::unique_ptr<Bus> open_libusb_bus();

}  // namespace puppet::drivers::usb

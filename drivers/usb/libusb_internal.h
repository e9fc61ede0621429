// Shared by the libusb implementation's files only.
#pragma once

#include <libusb.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "usb/transport.h"

namespace puppet::drivers::usb::libusb {

// Maps a libusb error code (or transfer status) to our error, naming what failed.
UsbError error_from(int libusb_code, const std::string& what);
UsbError error_from_status(libusb_transfer_status status, const std::string& what);

// The context and its event thread. Shared (shared_ptr) by the bus and every open device so
// the context outlives all handles even if a caller drops the Bus first.
class Context {
 public:
  Context();
  ~Context();
  libusb_context* get() const { return ctx_; }

 private:
  void run();
  libusb_context* ctx_ = nullptr;
  std::atomic<bool> running_{true};
  std::thread thread_;
};

class LibusbDevice : public Device {
 public:
  LibusbDevice(std::shared_ptr<Context> context, libusb_device_handle* handle, DeviceInfo info);
  ~LibusbDevice() override;

  const DeviceInfo& info() const override { return info_; }
  void claim_interface(int interface_number, int alt_setting) override;
  std::size_t control_out(const ControlSetup& setup, const std::uint8_t* data, std::size_t length,
                          unsigned timeout_ms) override;
  std::size_t control_in(const ControlSetup& setup, std::uint8_t* data, std::size_t length,
                         unsigned timeout_ms) override;
  int max_iso_packet_size(std::uint8_t endpoint) override;
  std::unique_ptr<IsoStream> start_iso(const IsoConfig& config, IsoHandler& handler) override;
  std::string serial() override;

 private:
  std::size_t control(const ControlSetup& setup, std::uint8_t* data, std::size_t length,
                      unsigned timeout_ms, bool in);
  std::shared_ptr<Context> context_;
  libusb_device_handle* handle_;
  DeviceInfo info_;
  int claimed_ = -1;
};

std::unique_ptr<IsoStream> start_libusb_iso(libusb_device_handle* handle, const DeviceInfo& info,
                                            const IsoConfig& config, IsoHandler& handler);

DeviceInfo describe_device(libusb_device* device);

}  // namespace puppet::drivers::usb::libusb

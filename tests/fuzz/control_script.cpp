#include "control_script.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "kinect/camera.h"
#include "kinect/kinect_error.h"
#include "kinect/motor.h"
#include "kinect/protocol.h"

namespace puppet::fuzz {
namespace {

namespace kinect = drivers::kinect;
namespace usb = drivers::usb;

void require(bool ok) {
  if (!ok) std::abort();
}

usb::UsbError unplugged() {
  return usb::UsbError(usb::UsbErrorKind::NoDevice, "end of the script");
}

class IdleStream : public usb::IsoStream {
 public:
  explicit IdleStream(usb::IsoHandler& handler) : handler_(handler) {}
  ~IdleStream() override { stop(); }
  void stop() override {
    if (ended_) return;
    ended_ = true;
    handler_.on_end(usb::StreamEnd::Stopped, "");
  }
  bool ended() const override { return ended_; }
  int in_flight() const override { return 0; }

 private:
  usb::IsoHandler& handler_;
  bool ended_ = false;
};

class ScriptedDevice : public usb::Device {
 public:
  ScriptedDevice(ReplyScript& script, const usb::DeviceInfo& info) : script_(script), info_(info) {}
  const usb::DeviceInfo& info() const override { return info_; }
  void claim_interface(int, int) override {}
  std::size_t control_out(const usb::ControlSetup&, const std::uint8_t* data, std::size_t length,
                          unsigned) override {
    if (script_.exhausted()) throw unplugged();
    script_.request(data, length);
    return length;
  }
  std::size_t control_in(const usb::ControlSetup&, std::uint8_t* data, std::size_t length,
                         unsigned) override {
    return script_.reply(data, length);
  }
  int max_iso_packet_size(std::uint8_t) override { return 1920; }
  std::unique_ptr<usb::IsoStream> start_iso(const usb::IsoConfig&,
                                            usb::IsoHandler& handler) override {
    return idle_iso_stream(handler);
  }
  std::string serial() override { return ""; }

 private:
  ReplyScript& script_;
  usb::DeviceInfo info_;
};

class NoPackets : public usb::IsoHandler {
 public:
  void on_packet(const std::uint8_t*, std::size_t) override { require(false); }
  void on_end(usb::StreamEnd, const std::string&) override { ++ends; }
  int ends = 0;
};

// A stage whose transfers the device may refuse or answer wrongly: both are errors the
// driver reports (KinectError, UsbError), never anything else.
template <typename Stage>
void stage(Stage&& run) {
  try {
    run();
  } catch (const kinect::KinectError&) {
  } catch (const usb::UsbError&) {
  }
}

}  // namespace

std::size_t ReplyScript::reply(std::uint8_t* out, std::size_t length) {
  if (at_ + 3 > size_) {
    at_ = size_;
    throw unplugged();
  }
  const std::uint8_t flags = data_[at_];
  const std::size_t declared = static_cast<std::size_t>(data_[at_ + 1] | data_[at_ + 2] << 8);
  at_ += 3;
  const std::size_t n = std::min({declared, length, size_ - at_});
  if (n > 0) std::memcpy(out, data_ + at_, n);
  at_ += std::min(declared, size_ - at_);
  if ((flags & kPatchMagic) && n >= 2) std::memcpy(out, kinect::kReplyMagic, 2);
  if ((flags & kPatchLength) && n >= 4) {
    const std::size_t words = n >= 8 ? (n - 8) / 2 : 0;
    out[2] = static_cast<std::uint8_t>(words & 0xFF);
    out[3] = static_cast<std::uint8_t>(words >> 8);
  }
  if ((flags & kPatchCommand) && n >= 6) std::memcpy(out + 4, command_ + 4, 2);
  if ((flags & kPatchTag) && n >= 8) std::memcpy(out + 6, command_ + 6, 2);
  return n;
}

void ReplyScript::request(const std::uint8_t* data, std::size_t length) {
  if (length >= sizeof command_) std::memcpy(command_, data, sizeof command_);
}

std::unique_ptr<usb::Device> scripted_device(ReplyScript& script, const usb::DeviceInfo& info) {
  return std::make_unique<ScriptedDevice>(script, info);
}

std::unique_ptr<usb::IsoStream> idle_iso_stream(usb::IsoHandler& handler) {
  return std::make_unique<IdleStream>(handler);
}

void run_controls(std::unique_ptr<usb::Device> camera_device, kinect::Model model,
                  usb::Device& motor_device) {
  kinect::KinectCamera camera(std::move(camera_device), model);
  camera.commands().set_poll_interval(std::chrono::microseconds(0));
  stage([&] { camera.init(); });
  const kinect::DepthToMm& table = camera.depth_to_mm();
  if (camera.calibration()) {
    const kinect::DeviceCalibration& c = *camera.calibration();
    require(table.source == kinect::DepthToMm::Source::Device);
    require(c.const_shift <= 2047 && std::isfinite(c.emitter_distance_cm) &&
            std::isfinite(c.reference_distance_cm) && std::isfinite(c.reference_pixel_size_mm));
  } else {
    require(table.source == kinect::DepthToMm::Source::Fallback);
  }
  for (std::uint16_t mm : table.mm) require(mm <= kinect::kMaxDepthMm);
  require(table.mm[kinect::kDepthNoReading] == 0);

  stage([&] { camera.commands().read_register(kinect::kRegDepthControl); });
  NoPackets handler;
  stage([&] {
    camera.start_depth(handler, 1, 8);
    camera.stop_depth();
  });
  require(handler.ends <= 1 && camera.depth_stream() == nullptr);
  require(camera.commands().stats().commands == camera.commands().next_tag());

  kinect::KinectMotor motor(motor_device);
  stage([&] {
    motor.set_led(kinect::LedMode::Green);
    const kinect::MotorState s = motor.read_state();
    require(s.tilt_degrees >= -64 && s.tilt_degrees <= 63.5);
    for (double g : s.accel_g) require(std::isfinite(g) && std::fabs(g) <= 32768.0 / 819);
    require(!s.tilt_status().empty());
  });
}

}  // namespace puppet::fuzz

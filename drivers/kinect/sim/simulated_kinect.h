// A Kinect 1414 made of protocol facts, for the replay bus: a camera that answers the §2
// command channel (registers, fixed parameters, const shift) and streams depth traffic only
// while register 0x0006 says so, and a motor that keeps tilt/LED and reports a state (§4).
// Used by the tests, the benchmark and `puppet-run kinect --simulate`.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "kinect/depth_to_mm.h"
#include "kinect/sim/depth_traffic.h"
#include "usb/replay_bus.h"

namespace puppet::drivers::kinect::sim {

struct CameraBehaviour {
  std::uint16_t bcd_device = 0x010B;
  std::size_t fixed_params_bytes = 322;
  std::uint16_t const_shift = 200;
  float emitter_distance_cm = 7.5f;
  float rgb_distance_cm = 2.4f;
  float reference_distance_cm = 120.0f;
  float reference_pixel_size_mm = 0.1042f;
  int not_ready_polls = 0;         // "not ready" (empty) replies before each real one
  bool stale_reply_first = false;  // each command first sees a reply carrying the previous tag
  bool mute = false;               // never replies: commands time out
};

// The raw-to-mm table the driver makes from this camera's replies (its calibration): what a
// simulator inverts to send depth taken in millimetres as this camera's raw values.
DepthToMm depth_table_of(const CameraBehaviour& behaviour);

class SimulatedCamera : public usb::DeviceModel {
 public:
  SimulatedCamera(std::unique_ptr<PacketSource> depth_traffic, CameraBehaviour behaviour = {});

  std::size_t control(const usb::ControlSetup& setup, std::uint8_t* data,
                      std::size_t length) override;
  bool next_iso_packet(std::uint8_t endpoint, std::vector<std::uint8_t>& packet) override;
  std::string serial() override { return "A00365A10512044A"; }

  std::uint16_t register_value(std::uint16_t reg) const;
  const std::vector<std::uint16_t>& register_writes() const { return writes_; }  // reg, value, ...

 private:
  std::vector<std::uint8_t> answer(std::uint16_t command, const std::vector<std::uint16_t>& words);

  std::unique_ptr<PacketSource> depth_;
  CameraBehaviour behaviour_;
  std::map<std::uint16_t, std::uint16_t> registers_;
  std::vector<std::uint16_t> writes_;
  std::vector<std::uint8_t> reply_;  // the pending reply, "" when none
  std::vector<std::uint8_t> stale_;  // a stale one to hand out first
  int polls_left_ = 0;
  std::uint16_t last_tag_ = 0;
};

class SimulatedMotor : public usb::DeviceModel {
 public:
  std::size_t control(const usb::ControlSetup& setup, std::uint8_t* data,
                      std::size_t length) override;
  bool next_iso_packet(std::uint8_t, std::vector<std::uint8_t>&) override { return false; }

  std::uint16_t led = 0;
  std::int16_t tilt_half_degrees = 0;
  std::int16_t accel[3] = {0, 819, 0};  // level, at rest: 1 g along one axis
};

struct SimulatedUnit {
  usb::DeviceInfo camera;
  usb::DeviceInfo motor;
  std::shared_ptr<SimulatedCamera> camera_model;
  std::shared_ptr<SimulatedMotor> motor_model;
};

// Plugs a camera (bus 1, address `address`) and its motor into `bus`, behind one hub.
SimulatedUnit plug_simulated_kinect(usb::ReplayBus& bus, std::unique_ptr<PacketSource> traffic,
                                    CameraBehaviour behaviour = {},
                                    usb::ReplayOptions camera_options = {},
                                    std::uint8_t address = 5);

}  // namespace puppet::drivers::kinect::sim

// The 1414 motor device (§4): tilt, LED and accelerometer, all vendor control transfers.
// 1473 and Kinect for Windows have no motor device; their tilt/LED/accelerometer sit behind
// the audio device's firmware, which this driver does not upload (KinectError Unsupported).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "usb/transport.h"

namespace puppet::drivers::kinect {

// LED codes 0..3 are agreed by every source; 4 and 6 as libfreenect uses them. The sources
// disagree on 4/5/7 [uncertain], so 5 and 7 are not offered.
enum class LedMode : std::uint16_t {
  Off = 0,
  Green = 1,
  Red = 2,
  Yellow = 3,
  BlinkGreen = 4,
  BlinkRedYellow = 6,
};
bool parse_led_mode(const std::string& name, LedMode& mode);  // "off", "green", "blink-green"...
const char* to_string(LedMode mode);

enum class TiltStatus : std::uint8_t { Stopped = 0x00, AtLimit = 0x01, Moving = 0x04 };

struct MotorState {
  std::array<std::int16_t, 3> accel_raw{};  // counts, big-endian on the wire
  std::array<double, 3> accel_g{};          // counts / 819 [likely scale]
  double tilt_degrees = 0;                  // relative to gravity (horizon)
  std::uint8_t tilt_status_raw = 0;
  std::string tilt_status() const;  // "stopped", "at limit", "moving" or "0x.."
};

// Decodes the 10-byte state reply.
MotorState decode_motor_state(const std::uint8_t* reply10);

class KinectMotor {
 public:
  explicit KinectMotor(usb::Device& motor) : motor_(motor) {}

  // Degrees from the horizon; throws std::invalid_argument outside -31..+31 (the motor has
  // no hard stop, so we never send a value past the documented safe range).
  void set_tilt(double degrees);
  void set_led(LedMode mode);
  MotorState read_state();

 private:
  usb::Device& motor_;
};

// wValue of a tilt request: the angle in half degrees as a two's-complement 16-bit value.
std::uint16_t tilt_request_value(double degrees);

}  // namespace puppet::drivers::kinect

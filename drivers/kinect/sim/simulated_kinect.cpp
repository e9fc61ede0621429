#include "kinect/sim/simulated_kinect.h"

#include <cstring>

#include "kinect/protocol.h"

namespace puppet::drivers::kinect::sim {
namespace {

void put_le16(std::vector<std::uint8_t>& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v & 0xFF));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
}

void put_float(std::vector<std::uint8_t>& out, std::size_t at, float f) {
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  for (int i = 0; i < 4; ++i)
    out[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(bits >> (8 * i));
}

std::vector<std::uint8_t> reply_bytes(std::uint16_t command, std::uint16_t tag,
                                      const std::vector<std::uint8_t>& payload) {
  std::vector<std::uint8_t> out = {kReplyMagic[0], kReplyMagic[1]};
  put_le16(out, static_cast<std::uint16_t>(payload.size() / 2));
  put_le16(out, command);
  put_le16(out, tag);
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

usb::UsbError stall() {
  return usb::UsbError(usb::UsbErrorKind::Stall, "request not supported");
}

}  // namespace

DepthToMm depth_table_of(const CameraBehaviour& b) {
  DeviceCalibration c;
  c.const_shift = b.const_shift;
  c.emitter_distance_cm = b.emitter_distance_cm;
  c.rgb_distance_cm = b.rgb_distance_cm;
  c.reference_distance_cm = b.reference_distance_cm;
  c.reference_pixel_size_mm = b.reference_pixel_size_mm;
  return depth_table_from_device(c);
}

SimulatedCamera::SimulatedCamera(std::unique_ptr<PacketSource> depth_traffic,
                                 CameraBehaviour behaviour)
    : depth_(std::move(depth_traffic)), behaviour_(behaviour) {}

std::size_t SimulatedCamera::control(const usb::ControlSetup& setup, std::uint8_t* data,
                                     std::size_t length) {
  if (setup.request != kRequestCommand) throw stall();
  if (setup.request_type == kRequestTypeVendorOut) {
    if (length < kCommandHeaderBytes || data[0] != kCommandMagic[0] ||
        data[1] != kCommandMagic[1]) {
      throw stall();
    }
    const std::uint16_t words = static_cast<std::uint16_t>(data[2] | data[3] << 8);
    const std::uint16_t command = static_cast<std::uint16_t>(data[4] | data[5] << 8);
    const std::uint16_t tag = static_cast<std::uint16_t>(data[6] | data[7] << 8);
    if (kCommandHeaderBytes + words * 2u != length) throw stall();
    std::vector<std::uint16_t> payload(words);
    for (std::size_t i = 0; i < words; ++i) {
      payload[i] = static_cast<std::uint16_t>(data[8 + 2 * i] | data[9 + 2 * i] << 8);
    }
    if (behaviour_.mute) return length;
    if (behaviour_.stale_reply_first) stale_ = reply_bytes(command, last_tag_, {0, 0});
    reply_ = reply_bytes(command, tag, answer(command, payload));
    last_tag_ = tag;
    polls_left_ = behaviour_.not_ready_polls;
    return length;
  }
  if (setup.request_type == kRequestTypeVendorIn) {
    if (polls_left_ > 0) {
      --polls_left_;
      return 0;
    }
    std::vector<std::uint8_t>& source = stale_.empty() ? reply_ : stale_;
    const std::size_t n = std::min(length, source.size());
    if (n > 0) std::memcpy(data, source.data(), n);
    source.clear();
    return n;
  }
  throw stall();
}

std::vector<std::uint8_t> SimulatedCamera::answer(std::uint16_t command,
                                                  const std::vector<std::uint16_t>& words) {
  std::vector<std::uint8_t> payload;
  switch (command) {
    case kCmdReadRegister:
      if (words.empty()) break;
      put_le16(payload, words[0]);
      put_le16(payload, register_value(words[0]));
      break;
    case kCmdWriteRegister:
      if (words.size() < 2) break;
      registers_[words[0]] = words[1];
      writes_.push_back(words[0]);
      writes_.push_back(words[1]);
      put_le16(payload, 0);
      break;
    case kCmdFixedParams:
      payload.assign(behaviour_.fixed_params_bytes, 0);
      put_float(payload, kFixedParamsFloatsAt, behaviour_.emitter_distance_cm);
      put_float(payload, kFixedParamsFloatsAt + 4, behaviour_.rgb_distance_cm);
      put_float(payload, kFixedParamsFloatsAt + 8, behaviour_.reference_distance_cm);
      put_float(payload, kFixedParamsFloatsAt + 12, behaviour_.reference_pixel_size_mm);
      break;
    case kCmdAlgorithmParams:
      if (!words.empty() && words[0] == kAlgorithmConstShift) {
        put_le16(payload, 0);
        put_le16(payload, behaviour_.const_shift);
      } else {
        payload.assign(8, 0);
      }
      break;
    default:
      break;
  }
  return payload;
}

bool SimulatedCamera::next_iso_packet(std::uint8_t endpoint, std::vector<std::uint8_t>& packet) {
  packet.clear();
  // The depth endpoint carries traffic only while depth streaming is on; otherwise its
  // microframes are empty. The video endpoint is always empty here.
  if (endpoint != kEndpointDepth || register_value(kRegDepthControl) != kDepthStart) return true;
  return depth_->next(packet);
}

std::uint16_t SimulatedCamera::register_value(std::uint16_t reg) const {
  auto it = registers_.find(reg);
  return it == registers_.end() ? 0 : it->second;
}

std::size_t SimulatedMotor::control(const usb::ControlSetup& setup, std::uint8_t* data,
                                    std::size_t length) {
  if (setup.request_type == kRequestTypeVendorOut && setup.request == kMotorSetLed) {
    led = setup.value;
    return 0;
  }
  if (setup.request_type == kRequestTypeVendorOut && setup.request == kMotorSetTilt) {
    tilt_half_degrees = static_cast<std::int16_t>(setup.value);
    return 0;
  }
  if (setup.request_type == kRequestTypeVendorIn && setup.request == kMotorReadState &&
      length >= kMotorStateBytes) {
    std::memset(data, 0, kMotorStateBytes);
    for (int axis = 0; axis < 3; ++axis) {
      const auto v = static_cast<std::uint16_t>(accel[axis]);
      data[2 + 2 * axis] = static_cast<std::uint8_t>(v >> 8);  // big-endian
      data[3 + 2 * axis] = static_cast<std::uint8_t>(v & 0xFF);
    }
    data[8] = static_cast<std::uint8_t>(static_cast<std::int8_t>(tilt_half_degrees));
    data[9] = 0x00;  // stopped
    return kMotorStateBytes;
  }
  if (setup.request_type == kRequestTypeVendorIn && setup.request == kMotorReady && length >= 1) {
    data[0] = kMotorReadyValue;
    return 1;
  }
  throw stall();
}

SimulatedUnit plug_simulated_kinect(usb::ReplayBus& bus, std::unique_ptr<PacketSource> traffic,
                                    CameraBehaviour behaviour, usb::ReplayOptions camera_options,
                                    std::uint8_t address) {
  SimulatedUnit unit;
  unit.camera = {kVendorMicrosoft, kProductCamera, behaviour.bcd_device, 1, address, {1, 2}};
  unit.motor = {
      kVendorMicrosoft, kProductMotor, 0x010B, 1, static_cast<std::uint8_t>(address - 1), {1, 1}};
  unit.camera_model = std::make_shared<SimulatedCamera>(std::move(traffic), behaviour);
  unit.motor_model = std::make_shared<SimulatedMotor>();
  bus.plug(unit.motor, unit.motor_model);
  bus.plug(unit.camera, unit.camera_model, camera_options);
  return unit;
}

}  // namespace puppet::drivers::kinect::sim

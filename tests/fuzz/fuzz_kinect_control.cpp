// The sensor's replies to control requests: the camera's command channel
// (kinect/command_channel.h: magic, command id, tag and length of each reply), what the
// camera makes of them (kinect/camera.h: the calibration of the fixed-parameter and
// const-shift replies, the register writes that start and stop depth) and the motor's state
// reply (kinect/motor.h). Byte 0 picks the model, the rest is the devices' replies
// (control_script.h). A refused reply is a KinectError or a UsbError; an accepted one must
// give what the driver promises (control_script.cpp, run_controls).
#include <cstdint>

#include "control_script.h"
#include "kinect/protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace kinect = puppet::drivers::kinect;
  if (size == 0) return 0;
  static const kinect::Model models[] = {kinect::Model::Xbox1414, kinect::Model::Xbox1473,
                                         kinect::Model::KinectWindows};
  puppet::fuzz::ReplyScript script(data + 1, size - 1);
  const puppet::drivers::usb::DeviceInfo camera{
      kinect::kVendorMicrosoft, kinect::kProductCamera, kinect::kBcdDevice1414, 1, 5, {1, 2}};
  const puppet::drivers::usb::DeviceInfo motor{
      kinect::kVendorMicrosoft, kinect::kProductMotor, kinect::kBcdDevice1414, 1, 4, {1, 1}};
  const auto motor_device = puppet::fuzz::scripted_device(script, motor);
  puppet::fuzz::run_controls(puppet::fuzz::scripted_device(script, camera), models[data[0] % 3],
                             *motor_device);
  return 0;
}

// The §2 command exchange against the simulated camera, through the replay transport.
#include <catch2/catch.hpp>

#include <chrono>

#include "kinect/camera.h"
#include "kinect/command_channel.h"
#include "kinect/kinect_error.h"
#include "kinect/protocol.h"
#include "kinect/sim/simulated_kinect.h"

using namespace puppet::drivers;
using kinect::sim::CameraBehaviour;

namespace {

struct Rig {
  usb::ReplayBus bus;
  kinect::sim::SimulatedUnit unit;
  std::unique_ptr<usb::Device> camera;
  explicit Rig(CameraBehaviour b = {}) {
    unit = kinect::sim::plug_simulated_kinect(
        bus, std::make_unique<kinect::sim::DepthTrafficGenerator>(1), b);
    camera = bus.open(unit.camera);
  }
};

}  // namespace

TEST_CASE("commands are framed as GM + words + id + tag, and the tag advances") {
  const auto bytes = kinect::encode_command(0x03, 0x1267, {0x0006, 0x0002});
  CHECK(bytes == std::vector<std::uint8_t>{'G', 'M', 2, 0, 3, 0, 0x67, 0x12, 6, 0, 2, 0});
  Rig rig;
  kinect::CommandChannel channel(*rig.camera, 100);
  channel.write_register(0x0012, 3);
  CHECK(rig.unit.camera_model->register_value(0x0012) == 3);
  CHECK(channel.read_register(0x0012) == 3);
  CHECK(channel.next_tag() == 102);
}

TEST_CASE("not-ready polls and stale replies are skipped") {
  CameraBehaviour b;
  b.not_ready_polls = 3;
  b.stale_reply_first = true;
  Rig rig(b);
  kinect::CommandChannel channel(*rig.camera, 500);
  channel.write_register(0x0017, 0);
  channel.write_register(0x0017, 0);
  CHECK(channel.stats().polls_not_ready == 6);
  CHECK(channel.stats().replies_rejected == 2);  // each command first saw its predecessor's tag
}

TEST_CASE("a camera that never answers times out, and the tag still advances") {
  CameraBehaviour b;
  b.mute = true;
  Rig rig(b);
  kinect::CommandChannel channel(*rig.camera, 7);
  const auto start = std::chrono::steady_clock::now();
  try {
    channel.exchange(kinect::kCmdReadRegister, {0x0006}, std::chrono::milliseconds(50));
    FAIL("expected a timeout");
  } catch (const kinect::KinectError& e) {
    CHECK(e.kind() == kinect::KinectError::Kind::Timeout);
  }
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(2));
  CHECK(channel.next_tag() == 8);
}

TEST_CASE("camera init reads the device calibration; a silent camera gets the fallback") {
  {
    Rig rig;
    kinect::KinectCamera camera(std::move(rig.camera), kinect::Model::Xbox1414);
    camera.init();
    REQUIRE(camera.calibration());
    CHECK(camera.calibration()->const_shift == 200);
    CHECK(camera.depth_to_mm().source == kinect::DepthToMm::Source::Device);
  }
  {
    CameraBehaviour b;
    b.reference_distance_cm = 0;  // an implausible reply
    Rig rig(b);
    kinect::KinectCamera camera(std::move(rig.camera), kinect::Model::Xbox1414);
    camera.init();
    CHECK_FALSE(camera.calibration());
    CHECK(camera.depth_to_mm().source == kinect::DepthToMm::Source::Fallback);
  }
}

TEST_CASE("a second claim of the camera is refused as busy") {
  Rig rig;
  rig.camera->claim_interface(0, 0);
  auto second = rig.bus.open(rig.unit.camera);
  try {
    second->claim_interface(0, 0);
    FAIL("expected busy");
  } catch (const usb::UsbError& e) {
    CHECK(e.kind() == usb::UsbErrorKind::Busy);
  }
}

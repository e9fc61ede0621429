// The Kinect v1 wire facts this driver is written on, named once. Section numbers refer to
// ../shared/docs/kinect-v1-protocol.md; nothing here is copied from any other driver.
#pragma once

#include <cstddef>
#include <cstdint>

namespace puppet::drivers::kinect {

// §1 Devices on the bus.
constexpr std::uint16_t kVendorMicrosoft = 0x045E;
constexpr std::uint16_t kProductMotor = 0x02B0;        // 1414 only
constexpr std::uint16_t kProductAudio = 0x02AD;        // 1414 and 1473
constexpr std::uint16_t kProductCamera = 0x02AE;       // 1414 and 1473
constexpr std::uint16_t kProductCameraK4W = 0x02BF;    // Kinect for Windows
constexpr std::uint16_t kProductAudioK4W = 0x02BE;     // K4W audio at power-up
constexpr std::uint16_t kProductAudioK4WFw1 = 0x02C3;  // K4W audio after firmware upload
constexpr std::uint16_t kProductAudioK4WFw2 = 0x02BB;
constexpr std::uint16_t kBcdDevice1414 = 0x010B;  // the camera's bcdDevice on model 1414

constexpr std::uint8_t kEndpointVideo = 0x81;
constexpr std::uint8_t kEndpointDepth = 0x82;
constexpr int kIsoPacketSizeFallback = 1920;  // 2 x 960 bytes per microframe

// §2 Command channel on endpoint 0.
constexpr std::uint8_t kRequestTypeVendorOut = 0x40;
constexpr std::uint8_t kRequestTypeVendorIn = 0xC0;
constexpr std::uint8_t kRequestCommand = 0x00;
constexpr std::size_t kCommandHeaderBytes = 8;
constexpr std::size_t kMaxCommandBytes = 0x400;
constexpr std::size_t kMaxReplyBytes = 0x200;
constexpr std::uint8_t kCommandMagic[2] = {0x47, 0x4D};  // "GM"
constexpr std::uint8_t kReplyMagic[2] = {0x52, 0x42};    // "RB"

constexpr std::uint16_t kCmdReadRegister = 0x02;
constexpr std::uint16_t kCmdWriteRegister = 0x03;
constexpr std::uint16_t kCmdFixedParams = 0x04;
constexpr std::uint16_t kCmdAlgorithmParams = 0x16;
constexpr std::uint16_t kAlgorithmConstShift = 0x00;
constexpr std::size_t kFixedParamsBytes1414 = 322;
constexpr std::size_t kFixedParamsBytes1473 = 334;
constexpr std::size_t kFixedParamsFloatsAt = 94;

constexpr std::uint16_t kRegVideoControl = 0x0005;
constexpr std::uint16_t kRegDepthControl = 0x0006;
constexpr std::uint16_t kRegDepthFormat = 0x0012;
constexpr std::uint16_t kRegDepthResolution = 0x0013;
constexpr std::uint16_t kRegDepthFps = 0x0014;
constexpr std::uint16_t kRegDepthMirror = 0x0017;
constexpr std::uint16_t kRegProjectorCycle = 0x0105;
constexpr std::uint16_t kDepthStop = 0;
constexpr std::uint16_t kDepthStart = 2;
constexpr std::uint16_t kDepthFormat11Bit = 3;
constexpr std::uint16_t kDepthResolutionVga = 1;
constexpr std::uint16_t kFps30 = 0x1E;

// §3 Isochronous packets.
constexpr std::size_t kPacketHeaderBytes = 12;
constexpr std::uint8_t kStreamDepth = 0x70;  // high nibble of the flag byte
constexpr std::uint8_t kStreamVideo = 0x80;
constexpr std::uint8_t kPositionStart = 0x1;  // low nibble
constexpr std::uint8_t kPositionMiddle = 0x2;
constexpr std::uint8_t kPositionEnd = 0x5;
constexpr std::size_t kDepthPacketData = 1748;  // 1760 on the wire minus the header

constexpr int kDepthWidth = 640;
constexpr int kDepthHeight = 480;
constexpr std::size_t kDepthPixels = 640 * 480;
constexpr std::size_t kDepth11BitFrameBytes = kDepthPixels * 11 / 8;  // 422 400
constexpr std::size_t kDepthPacketsPerFrame =
    (kDepth11BitFrameBytes + kDepthPacketData - 1) / kDepthPacketData;  // 242
constexpr std::uint16_t kDepthNoReading = 2047;
constexpr int kDepthRawValues = 2048;

static_assert(kDepth11BitFrameBytes == 422400, "protocol doc §3 frame size");
static_assert(kDepthPacketsPerFrame == 242, "protocol doc §3 packets per frame");
static_assert(kDepth11BitFrameBytes - (kDepthPacketsPerFrame - 1) * kDepthPacketData == 1132,
              "protocol doc §3 last packet data");

// §4 Motor device (1414).
constexpr std::uint8_t kMotorReady = 0x10;
constexpr std::uint8_t kMotorSetLed = 0x06;
constexpr std::uint8_t kMotorSetTilt = 0x31;
constexpr std::uint8_t kMotorReadState = 0x32;
constexpr std::size_t kMotorStateBytes = 10;
constexpr std::uint8_t kMotorReadyValue = 0x22;
constexpr double kTiltLimitDegrees = 31;
constexpr double kAccelCountsPerG = 819;

}  // namespace puppet::drivers::kinect

// The camera device (§2, §5): claim, calibration, depth start/stop on the command channel.
#pragma once

#include <memory>
#include <optional>

#include "kinect/command_channel.h"
#include "kinect/depth_to_mm.h"
#include "kinect/discovery.h"
#include "usb/transport.h"

namespace puppet::drivers::kinect {

class KinectCamera {
 public:
  KinectCamera(std::unique_ptr<usb::Device> camera, Model model);
  ~KinectCamera();  // stops the depth stream if it runs
  KinectCamera(const KinectCamera&) = delete;
  KinectCamera& operator=(const KinectCamera&) = delete;

  // Claims interface 0 (alt setting 1 on Kinect for Windows) and reads the depth calibration;
  // a calibration the camera doesn't give (or gives implausibly) leaves the fallback table.
  void init();

  // §2 "Start depth": the isochronous transfers go in first, then the register writes.
  void start_depth(usb::IsoHandler& handler, int transfers = 16, int packets_per_transfer = 16);
  // Writes the stop register (skipped when the camera is gone), then cancels and reaps every
  // transfer. Idempotent.
  void stop_depth();

  const DepthToMm& depth_to_mm() const { return to_mm_; }
  const std::optional<DeviceCalibration>& calibration() const { return calibration_; }
  Model model() const { return model_; }
  usb::Device& device() { return *device_; }
  CommandChannel& commands() { return commands_; }
  const usb::IsoStream* depth_stream() const { return stream_.get(); }

 private:
  std::unique_ptr<usb::Device> device_;
  Model model_;
  CommandChannel commands_;
  DepthToMm to_mm_ = depth_table_fallback();
  std::optional<DeviceCalibration> calibration_;
  std::unique_ptr<usb::IsoStream> stream_;
};

}  // namespace puppet::drivers::kinect

// A live Kinect as a DepthSource: finds and opens the camera, streams depth, assembles and
// unpacks frames on the transport's event thread and hands them to the caller's thread
// through a short queue. With `reconnect`, an unplug ends nothing: next() reports Timeout
// while it waits for a Kinect to come back, then resumes the stream (frame numbers go on).
#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "io/depth_source.h"
#include "kinect/camera.h"
#include "kinect/frame_assembler.h"
#include "usb/transport.h"

namespace puppet::drivers::kinect {

struct LiveSourceOptions {
  bool reconnect = false;
  std::string serial;  // "" = the first Kinect found
  int transfers = 16;
  int packets_per_transfer = 16;
  std::size_t queue_frames = 4;  // beyond this the oldest queued frame is dropped (slow consumer)
  std::function<void(const std::string&)> notice;  // progress messages ("unplugged, waiting")
};

// The frames the source lost, by cause.
struct LiveSourceStats {
  AssemblerStats assembler;
  std::uint64_t dropped_slow_consumer = 0;
  std::uint64_t reconnects = 0;
};

class KinectDepthSource : public io::DepthSource {
 public:
  // Throws UsbError (no permission, busy), KinectError, or std::runtime_error("no Kinect").
  KinectDepthSource(usb::Bus& bus, LiveSourceOptions options);
  ~KinectDepthSource() override;

  io::SourceStatus next(io::DepthFrame& frame, std::chrono::milliseconds timeout) override;
  std::string end_reason() const override;
  bool disconnected() const override;
  const DepthToMm& depth_to_mm() const override { return to_mm_; }

  LiveSourceStats stats() const;
  void stop();  // ends the stream; next() then returns Ended

 private:
  class Handler;
  void open_and_start();
  bool try_reconnect();

  usb::Bus& bus_;
  LiveSourceOptions options_;
  std::unique_ptr<Handler> handler_;
  std::unique_ptr<KinectCamera> camera_;
  DepthToMm to_mm_;
  std::chrono::steady_clock::time_point opened_;
  std::chrono::steady_clock::time_point unplugged_at_;
  std::uint64_t reconnects_ = 0;
  bool stopped_ = false;
};

}  // namespace puppet::drivers::kinect

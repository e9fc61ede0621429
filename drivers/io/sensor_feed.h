// A sensor (any DepthSource: a live Kinect, io/depth_source.h) as the live loop's depth feed:
// each frame handed on as the tracker takes it, raw 11-bit with the source's own table, its
// time the host clock's when it was assembled and the frames lost before it carried along.
// The sensor paces itself, so the loop never waits beyond the frame.
#pragma once

#include "io/depth_feed.h"
#include "io/depth_source.h"
#include "io/tracker_input.h"

namespace puppet::drivers::io {

class SensorFeed : public DepthFeed {
 public:
  explicit SensorFeed(DepthSource& source, double fps = 30) : source_(source), fps_(fps) {}

  SourceStatus next(TrackerInput& frame, std::chrono::milliseconds timeout) override;
  std::string end_reason() const override { return source_.end_reason(); }
  bool live() const override { return true; }
  double nominal_fps() const override { return fps_; }

 private:
  DepthSource& source_;
  double fps_;
  DepthFrame frame_;
};

}  // namespace puppet::drivers::io

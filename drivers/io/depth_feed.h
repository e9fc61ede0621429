// Where the live loop (puppet-run MODEL --depth / --kinect) takes its depth frames from, as
// the tracker takes them: a depth file (io/tracker_input.h) or a sensor (io/sensor_feed.h).
// One loop serves both, so what runs on a recording in CI is what runs at a kiosk.
#pragma once

#include <chrono>
#include <string>

#include "io/depth_source.h"

namespace puppet::drivers::io {

struct TrackerInput;

class DepthFeed {
 public:
  virtual ~DepthFeed() = default;
  // The next frame; Timeout when none came in time (a sensor waiting for its device), Ended
  // when no more will come (end_reason() says why).
  virtual SourceStatus next(TrackerInput& frame, std::chrono::milliseconds timeout) = 0;
  virtual std::string end_reason() const = 0;
  // True when the source delivers at its own pace (a sensor): the loop never waits for it.
  virtual bool live() const = 0;
  // The rate its frames were taken at (frames per second).
  virtual double nominal_fps() const = 0;
};

}  // namespace puppet::drivers::io

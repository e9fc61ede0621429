// Where depth frames come from. A live Kinect and a recording replay look the same to the
// pipeline, so everything downstream is tested on recordings.
#pragma once

#include <chrono>
#include <string>

#include "io/depth_frame.h"
#include "kinect/depth_to_mm.h"

namespace puppet::drivers::io {

enum class SourceStatus { Frame, Timeout, Ended };

class DepthSource {
 public:
  virtual ~DepthSource() = default;
  // The next frame; Timeout when none came in time, Ended when no more will (end_reason()).
  virtual SourceStatus next(DepthFrame& frame, std::chrono::milliseconds timeout) = 0;
  virtual std::string end_reason() const = 0;
  // True when the source ended because the device went away (what --reconnect survives).
  virtual bool disconnected() const = 0;
  // Raw-to-millimetre table for this source's frames.
  virtual const kinect::DepthToMm& depth_to_mm() const = 0;
};

}  // namespace puppet::drivers::io

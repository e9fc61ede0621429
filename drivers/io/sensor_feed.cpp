#include "io/sensor_feed.h"

#include <utility>

namespace puppet::drivers::io {

SourceStatus SensorFeed::next(TrackerInput& frame, std::chrono::milliseconds timeout) {
  // The buffers trade places: the source fills the one the tracker read last time, so a
  // steady stream allocates no frame buffer.
  frame_.raw.swap(frame.pixels);
  const SourceStatus status = source_.next(frame_, timeout);
  frame_.raw.swap(frame.pixels);
  if (status != SourceStatus::Frame) return status;
  frame.width = frame_.width;
  frame.height = frame_.height;
  frame.format = PUPPET_DEPTH_RAW11;
  frame.flags = 0;
  frame.raw_to_mm = source_.depth_to_mm().mm.data();
  frame.time_s = frame_.host_time_s;
  frame.dropped_before = frame_.dropped_before;
  return SourceStatus::Frame;
}

}  // namespace puppet::drivers::io

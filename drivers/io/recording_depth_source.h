// A depth recording as a DepthSource: replays its frames in order, as fast as they are asked
// for (the pipeline, not the source, decides the pace).
#pragma once

#include "io/depth_recording.h"
#include "io/depth_source.h"

namespace puppet::drivers::io {

class RecordingDepthSource : public DepthSource {
 public:
  explicit RecordingDepthSource(const std::string& path) : reader_(path) {}
  SourceStatus next(DepthFrame& frame, std::chrono::milliseconds timeout) override;
  std::string end_reason() const override;
  bool disconnected() const override { return false; }
  const kinect::DepthToMm& depth_to_mm() const override { return reader_.info().to_mm; }
  const DepthRecordingInfo& info() const { return reader_.info(); }

 private:
  DepthRecordingReader reader_;
  bool ended_ = false;
};

}  // namespace puppet::drivers::io

#include "io/frame_pipeline.h"

namespace puppet::drivers::io {

PipelineResult FramePipeline::run(std::uint64_t max_frames, const std::atomic<bool>& stop) {
  PipelineResult result;
  DepthFrame frame;
  while (!stop && (max_frames == 0 || result.frames < max_frames)) {
    // A short wait keeps the stop flag (Ctrl-C) responsive while a device reconnects.
    const SourceStatus status = source_.next(frame, std::chrono::milliseconds(200));
    if (status == SourceStatus::Timeout) continue;
    if (status == SourceStatus::Ended) {
      result.ended = true;
      result.end_reason = source_.end_reason();
      break;
    }
    ++result.frames;
    result.frames_dropped += frame.dropped_before;
    for (auto& sink : depth_sinks_) sink(frame);
    if (tracker_) {
      for (const auto& user : tracker_->track(frame, source_.depth_to_mm())) {
        ++result.user_frames;
        for (auto& sink : user_sinks_) sink(user);
      }
    }
  }
  return result;
}

}  // namespace puppet::drivers::io

// Depth as the tracker takes it (runtime/include/puppet/tracker.h), from every depth file
// puppet reads: the driver's own depth recordings (raw 11-bit values with the table they
// were taken with) and MSR Action3D's depth maps (millimetres after their scale, the
// background already cut). One frame at a time, so a long recording is never all in memory.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "depth/depth_maps.h"
#include "io/depth_feed.h"
#include "io/depth_recording.h"
#include "puppet/tracker.h"

namespace puppet::drivers::io {

struct TrackerInput {
  int width = 0, height = 0;
  std::vector<std::uint16_t> pixels;
  std::uint8_t format = PUPPET_DEPTH_MM;
  std::uint16_t flags = 0;
  const std::uint16_t* raw_to_mm = nullptr;  // RAW11: the source's table (2048), else null
  double time_s = 0;                         // from the sequence's start
  std::uint64_t dropped_before = 0;          // frames the source lost since the previous one

  // The runtime's view of it (pointers into this frame).
  puppet_depth_image image() const;
};

// A depth file is the depth feed of the loop (io/depth_feed.h) with nothing ever lost and
// no wait: the loop paces it when asked (--realtime).
class DepthFileInput : public DepthFeed {
 public:
  // Opens a depth recording (.pdepth, by its signature) or an MSR depth map file (MAT v5);
  // throws formats::FormatError for anything else or a damaged file.
  explicit DepthFileInput(const std::string& path,
                          double msr_mm_per_count = formats::kMsrMillimetresPerCount);
  ~DepthFileInput() override;
  DepthFileInput(const DepthFileInput&) = delete;
  DepthFileInput& operator=(const DepthFileInput&) = delete;

  // The next frame; false at the end.
  bool next(TrackerInput& frame);
  SourceStatus next(TrackerInput& frame, std::chrono::milliseconds) override {
    return next(frame) ? SourceStatus::Frame : SourceStatus::Ended;
  }
  std::string end_reason() const override;
  bool live() const override { return false; }
  double nominal_fps() const override { return fps_; }
  const std::string& path() const { return path_; }
  // Frames in all when known ahead (MSR), else 0.
  std::size_t frame_count() const;

 private:
  std::string path_;
  double fps_ = 30;
  double mm_per_count_;
  std::unique_ptr<DepthRecordingReader> recording_;
  std::array<std::uint16_t, 2048> table_{};
  std::unique_ptr<formats::DepthSequence> msr_;
  std::size_t next_frame_ = 0;
  double first_time_ = -1;
};

}  // namespace puppet::drivers::io

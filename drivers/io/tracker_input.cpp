#include "io/tracker_input.h"

#include "inputs/inputs.h"

namespace puppet::drivers::io {
puppet_depth_image TrackerInput::image() const {
  puppet_depth_image d{};
  d.pixels = pixels.data();
  d.width = static_cast<std::uint16_t>(width);
  d.height = static_cast<std::uint16_t>(height);
  d.format = format;
  d.flags = flags;
  d.raw_to_mm = raw_to_mm;
  return d;
}

DepthFileInput::DepthFileInput(const std::string& path, double msr_mm_per_count)
    : path_(path), mm_per_count_(msr_mm_per_count) {
  if (formats::detect_input(path) == formats::InputKind::DepthMaps) {
    msr_ = std::make_unique<formats::DepthSequence>(formats::read_msr_depth_mat(path));
    fps_ = msr_->fps;
    return;
  }
  // Anything else must be a depth recording; its reader says what is wrong when it is not.
  recording_ = std::make_unique<DepthRecordingReader>(path);
  table_ = recording_->info().to_mm.mm;
}

DepthFileInput::~DepthFileInput() = default;

std::size_t DepthFileInput::frame_count() const {
  return msr_ ? msr_->frame_count() : 0;
}

std::string DepthFileInput::end_reason() const {
  if (recording_ && recording_->truncated()) {
    return path_ + ": the recording is cut short at byte " +
           std::to_string(recording_->truncated_at_byte()) + " (the frames before it were used)";
  }
  return "end of " + path_;
}

bool DepthFileInput::next(TrackerInput& frame) {
  if (msr_) {
    if (next_frame_ >= msr_->frame_count()) return false;
    frame.width = static_cast<int>(msr_->width);
    frame.height = static_cast<int>(msr_->height);
    frame.pixels = formats::msr_frame_mm(*msr_, next_frame_, mm_per_count_);
    frame.format = PUPPET_DEPTH_MM;
    frame.flags = PUPPET_DEPTH_BACKGROUND_REMOVED;
    frame.raw_to_mm = nullptr;
    frame.time_s = static_cast<double>(next_frame_) / fps_;
    frame.dropped_before = 0;
    ++next_frame_;
    return true;
  }
  DepthFrame raw;
  if (!recording_->next(raw)) return false;
  frame.width = raw.width;
  frame.height = raw.height;
  frame.pixels = std::move(raw.raw);
  frame.format = PUPPET_DEPTH_RAW11;
  frame.flags = 0;
  frame.raw_to_mm = table_.data();
  frame.dropped_before = raw.dropped_before;
  if (first_time_ < 0) first_time_ = raw.host_time_s;
  frame.time_s = raw.host_time_s - first_time_;
  ++next_frame_;
  return true;
}

}  // namespace puppet::drivers::io

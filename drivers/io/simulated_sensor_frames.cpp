#include "io/simulated_sensor_frames.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>

#include "kinect/protocol.h"

namespace puppet::drivers::io {

SimulatedSensorFrames::SimulatedSensorFrames(const std::string& path,
                                             const kinect::DepthToMm& camera,
                                             double msr_mm_per_count)
    : input_(path, msr_mm_per_count), raw_for_mm_(kinect::raw_for_mm_table(camera)) {
  if (!input_.next(pending_)) throw std::runtime_error(path + ": no depth frames to send");
  const bool full =
      pending_.width == kinect::kDepthWidth && pending_.height == kinect::kDepthHeight;
  const bool half =
      pending_.width * 2 == kinect::kDepthWidth && pending_.height * 2 == kinect::kDepthHeight;
  if (!full && !half) {
    throw std::runtime_error(path + ": " + std::to_string(pending_.width) + " x " +
                             std::to_string(pending_.height) +
                             " depth frames; the simulated Kinect sends 640 x 480 (or 320 x 240 "
                             "doubled)");
  }
  have_pending_ = true;
  width_ = pending_.width;
  height_ = pending_.height;
  if (pending_.flags & PUPPET_DEPTH_BACKGROUND_REMOVED) lead_in_ = kLeadInFrames;
  const double fps = input_.nominal_fps();
  if (fps > 0 && fps < 30) repeats_ = static_cast<int>(std::lround(30 / fps));
}

std::size_t SimulatedSensorFrames::file_frames() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sent_;
}

std::string SimulatedSensorFrames::error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

bool SimulatedSensorFrames::next(std::vector<std::uint16_t>& values) {
  values.assign(kinect::kDepthPixels, kinect::kDepthNoReading);
  if (lead_in_sent_ < lead_in_) {
    ++lead_in_sent_;
    return true;
  }
  if (repeated_ > 0 && repeated_ < repeats_) {
    ++repeated_;
    values = last_;
    return true;
  }
  try {
    if (!have_pending_ && !input_.next(pending_)) return false;
    have_pending_ = false;
    // Later frames of another size than the first end the stream as a damaged file would.
    if (pending_.width != width_ || pending_.height != height_) {
      throw std::runtime_error(input_.path() + ": a frame of another size than the first");
    }
    convert(pending_, values);
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    error_ = e.what();
    return false;
  }
  repeated_ = 1;
  if (repeats_ > 1) last_ = values;
  std::lock_guard<std::mutex> lock(mutex_);
  ++sent_;
  return true;
}

void SimulatedSensorFrames::convert(const TrackerInput& frame,
                                    std::vector<std::uint16_t>& values) const {
  to_camera_values(frame, raw_for_mm_, values);
}

void to_camera_values(const TrackerInput& frame, const std::vector<std::uint16_t>& raw_for_mm,
                      std::vector<std::uint16_t>& values) {
  values.resize(kinect::kDepthPixels);
  const int scale = kinect::kDepthWidth / frame.width;  // 1, or 2 for a 320 x 240 map
  for (int row = 0; row < kinect::kDepthHeight; ++row) {
    for (int col = 0; col < kinect::kDepthWidth; ++col) {
      std::uint16_t v =
          frame.pixels[static_cast<std::size_t>((row / scale) * frame.width + col / scale)];
      if (frame.format == PUPPET_DEPTH_RAW11) v = v < 2048 ? frame.raw_to_mm[v] : 0;
      // 0 (none) and what the table cannot reach (raw_for_mm holds 2047 there) stay none.
      values[static_cast<std::size_t>(row * kinect::kDepthWidth + col)] =
          v < raw_for_mm.size() ? raw_for_mm[v] : kinect::kDepthNoReading;
    }
  }
}

}  // namespace puppet::drivers::io

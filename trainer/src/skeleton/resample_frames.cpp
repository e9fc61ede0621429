#include "skeleton/resample_frames.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace puppet::trainer {

namespace {

using formats::TrackingState;
using formats::UserFrame;

// Times are multiples of 1/fps; this tolerance keeps a frame exactly on a boundary inside.
constexpr double kTimeEpsilon = 1e-9;

void check(const std::vector<UserFrame>& frames, const ResampleOptions& options) {
  if (!std::isfinite(options.fps) || options.fps <= 0) {
    throw std::invalid_argument("resample: the rate must be finite and positive");
  }
  if (!(options.max_gap_s >= 0)) {
    throw std::invalid_argument("resample: max_gap_s must not be negative");
  }
  for (std::size_t f = 0; f < frames.size(); ++f) {
    if (frames[f].position_mm.size() != frames[0].position_mm.size() ||
        frames[f].state.size() != frames[0].position_mm.size()) {
      throw std::invalid_argument("resample: frame " + std::to_string(f) +
                                  " has a different joint count");
    }
    if (!std::isfinite(frames[f].time_s) || (f > 0 && frames[f].time_s < frames[f - 1].time_s)) {
      throw std::invalid_argument("resample: frame " + std::to_string(f) + " goes back in time");
    }
  }
}

std::size_t output_count(const std::vector<UserFrame>& frames, double fps) {
  const double span = frames.back().time_s - frames.front().time_s;
  return static_cast<std::size_t>(std::floor(span * fps + kTimeEpsilon)) + 1;
}

double output_time(const std::vector<UserFrame>& frames, std::size_t k, double fps) {
  return frames.front().time_s + static_cast<double>(k) / fps;
}

UserFrame blend(const UserFrame& a, const UserFrame& b, double t, double time_s) {
  UserFrame out;
  out.time_s = time_s;
  const std::size_t n = a.position_mm.size();
  out.position_mm.resize(n);
  out.state.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const bool a_lost = a.state[j] == TrackingState::NotTracked;
    const bool b_lost = b.state[j] == TrackingState::NotTracked;
    out.state[j] = std::min(a.state[j], b.state[j]);
    if (a_lost != b_lost) {
      out.position_mm[j] = a_lost ? b.position_mm[j] : a.position_mm[j];
    } else {
      out.position_mm[j] = a.position_mm[j] + (b.position_mm[j] - a.position_mm[j]) * t;
    }
  }
  return out;
}

UserFrame untracked_copy(const UserFrame& nearest, double time_s) {
  UserFrame out = nearest;
  out.time_s = time_s;
  std::fill(out.state.begin(), out.state.end(), TrackingState::NotTracked);
  return out;
}

}  // namespace

std::vector<UserFrame> resample_frames(const std::vector<UserFrame>& frames,
                                       const ResampleOptions& options) {
  check(frames, options);
  std::vector<UserFrame> out;
  if (frames.empty()) return out;
  const std::size_t count = output_count(frames, options.fps);
  out.reserve(count);
  std::size_t next = 1;  // first input frame strictly after the output time
  for (std::size_t k = 0; k < count; ++k) {
    const double t = output_time(frames, k, options.fps);
    while (next < frames.size() && frames[next].time_s <= t + kTimeEpsilon) ++next;
    const UserFrame& a = frames[next - 1];
    if (next == frames.size()) {
      out.push_back(blend(a, a, 0, t));
      continue;
    }
    const UserFrame& b = frames[next];
    const double gap = b.time_s - a.time_s;
    if (gap > options.max_gap_s) {
      out.push_back(untracked_copy(t - a.time_s <= b.time_s - t ? a : b, t));
      continue;
    }
    out.push_back(blend(a, b, (t - a.time_s) / gap, t));
  }
  return out;
}

FrameSpan resampled_span(const std::vector<UserFrame>& input, std::size_t first, std::size_t last,
                         const ResampleOptions& options) {
  if (input.empty() || first > last || last >= input.size()) {
    throw std::invalid_argument("resample: frame range [" + std::to_string(first) + ", " +
                                std::to_string(last) + "] lies outside the " +
                                std::to_string(input.size()) + " frames");
  }
  const std::size_t count = output_count(input, options.fps);
  const double t0 = input.front().time_s;
  const double begin = (input[first].time_s - t0) * options.fps;
  const double end = (input[last].time_s - t0) * options.fps;
  auto clamp = [&](double k) {
    return static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(count - 1)));
  };
  FrameSpan span{clamp(std::ceil(begin - kTimeEpsilon)), clamp(std::floor(end + kTimeEpsilon))};
  if (span.first > span.last) {
    span.first = span.last = clamp(std::round((begin + end) / 2));
  }
  return span;
}

formats::Recording resample_recording(const formats::Recording& recording,
                                      const ResampleOptions& options) {
  formats::Recording out;
  out.joints = recording.joints;
  out.metadata = recording.metadata;
  out.metadata["resampled_fps"] = std::to_string(options.fps);
  out.frames = resample_frames(recording.frames, options);
  for (const formats::Segment& s : recording.segments) {
    const FrameSpan span = resampled_span(recording.frames, s.first_frame, s.last_frame, options);
    out.segments.push_back({s.label, span.first, span.last});
  }
  return out;
}

}  // namespace puppet::trainer

#include "model/recording.h"

#include <cmath>
#include <stdexcept>

namespace puppet::formats {

void Recording::validate() const {
  const std::size_t n = joints.size();
  if (n == 0) throw std::invalid_argument("recording has no joint set");
  if (joints.parents.size() != n || joints.mirror.size() != n) {
    throw std::invalid_argument("joint set '" + joints.name + "' is inconsistent");
  }
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const UserFrame& fr = frames[f];
    if (fr.position_mm.size() != n || fr.state.size() != n) {
      throw std::invalid_argument("frame " + std::to_string(f) + " has " +
                                  std::to_string(fr.position_mm.size()) + " joints, expected " +
                                  std::to_string(n));
    }
    if (!std::isfinite(fr.time_s) || (f > 0 && fr.time_s < frames[f - 1].time_s)) {
      throw std::invalid_argument("frame " + std::to_string(f) + " has time " +
                                  std::to_string(fr.time_s) + " before the previous frame");
    }
    for (const Vec3& p : fr.position_mm) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        throw std::invalid_argument("frame " + std::to_string(f) + " has a non-finite position");
      }
    }
  }
  for (const Segment& s : segments) {
    if (s.first_frame > s.last_frame || s.last_frame >= frames.size()) {
      throw std::invalid_argument("segment '" + s.label + "' [" + std::to_string(s.first_frame) +
                                  ", " + std::to_string(s.last_frame) + "] lies outside the " +
                                  std::to_string(frames.size()) + " frames");
    }
  }
}

std::vector<std::size_t> replay_order(const Recording& recording, double rate) {
  std::vector<std::size_t> order;
  if (recording.frames.empty()) return order;
  const double t0 = recording.frames.front().time_s, end = recording.frames.back().time_s;
  std::size_t at = 0;
  for (std::size_t k = 0;; ++k) {
    const double t = t0 + static_cast<double>(k) / rate;
    if (t > end + 1e-9) break;
    while (at + 1 < recording.frames.size() && recording.frames[at + 1].time_s <= t + 1e-9) ++at;
    order.push_back(at);
  }
  return order;
}

}  // namespace puppet::formats

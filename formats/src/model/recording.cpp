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

}  // namespace puppet::formats

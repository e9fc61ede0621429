#include "tracker/labelled_frame.h"

#include <cmath>

#include "model/joint_sets.h"

namespace puppet::trainer::tracker {

LabelledFrame mirrored(const LabelledFrame& f, double center_x) {
  LabelledFrame m = f;
  std::fill(m.depth_mm.begin(), m.depth_mm.end(), 0);
  std::fill(m.part.begin(), m.part.end(), kNoPart);
  // Column c goes to 2 cx - c (whole pixels: cx is a pixel centre or the half between two).
  const long twice = std::lround(2 * center_x);
  for (int r = 0; r < f.height; ++r) {
    for (int c = 0; c < f.width; ++c) {
      const long to = twice - c;
      if (to < 0 || to >= f.width) continue;
      const std::size_t from_i = static_cast<std::size_t>(r * f.width + c);
      const std::size_t to_i = static_cast<std::size_t>(r * f.width + to);
      m.depth_mm[to_i] = f.depth_mm[from_i];
      m.part[to_i] = f.part[from_i] == kNoPart
                         ? kNoPart
                         : static_cast<std::uint8_t>(mirrored_part(f.part[from_i]));
    }
  }
  const formats::JointSet& set = formats::kinect_v1();
  for (std::size_t j = 0; j < 20; ++j) {
    const auto from = static_cast<std::size_t>(set.mirror[j]);
    m.joints[j] = f.joints[from];
    m.joints[j].x = -m.joints[j].x;
    m.confidence[j] = f.confidence[from];
  }
  m.source = f.source + " mirrored";
  return m;
}

}  // namespace puppet::trainer::tracker

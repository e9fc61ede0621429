// Skeletons as lines on a picture, for `puppet-run kinect mimic`'s window: a character's clip
// seen from a three-quarter front view (its bones projected, scaled once so that the whole clip
// stays inside its box and the figure does not jump about), and the tracked performer as a
// mirror would show them. Pixels, y down; no drawing library here (mimic_view.h draws).
#pragma once

#include <vector>

#include "model/motion.h"
#include "puppet/puppet.h"

namespace puppet::drivers::cli {

struct Point2 {
  double x = 0, y = 0;
};
struct Line2 {
  Point2 from, to;
};
struct Box {
  double x = 0, y = 0, width = 0, height = 0;
};

class ClipFigure {
 public:
  // The clip's every frame projected once, for the bounds; `clip` belongs to `skeleton`.
  ClipFigure(const formats::Skeleton& skeleton, const formats::Motion& clip);
  // One line per bone (joint to parent), and per leaf its stub, of the clip at `clip_time_s`
  // (the nearest frame, clamped to the clip), fitted into `box` with a margin.
  std::vector<Line2> bones(double clip_time_s, const Box& box) const;

 private:
  std::vector<int> parent_;
  std::vector<std::size_t> leaves_;  // joints with no child: drawn with a stub
  std::size_t joints_ = 0, frames_ = 0;
  double fps_ = 30;
  std::vector<Point2> points_;  // per frame: the joints, then the leaves' stub ends; projected
  Point2 low_, high_;           // their bounds over the clip
};

// The performer's bones (Kinect v1) whose both ends are tracked or inferred, in `box`: the
// body's centre (HipCenter) at the box's centre, 2.4 m of height filling the box, the
// performer's right on the picture's right (a mirror). None when nobody is there.
std::vector<Line2> user_bones(const puppet_user_frame& user, const Box& box);

}  // namespace puppet::drivers::cli

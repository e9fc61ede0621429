// Where the match picture writes joint names: beside each point, clear of the other points
// and of the names placed before it, as far as it can. There are no font metrics without a
// renderer, so widths are estimated (generously for a sans-serif font).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace puppet::trainer {

// Estimated width in px of `text` (UTF-8) at `font` px.
double text_width(const std::string& text, double font);

struct NameStyle {
  double font = 8;     // px
  double dot = 3;      // radius of the points' marks
  double leader = 12;  // extra distance of a name pushed away (drawn with a leader line)
};

struct NamePlace {
  double x = 0, y = 0;  // the text's anchor (baseline)
  bool end = false;     // text-anchor end: the name runs leftward from x
  bool leader = false;  // far enough from its point to need a line to it
};

// One place per point: level on the side away from `centre_x` first, then the other side,
// then a line up or down, then up to three lines away with a leader. The first place that
// overlaps nothing wins, else the one with the fewest overlaps. Places beyond the level
// ones stay between `top` and `bottom`.
std::vector<NamePlace> place_names(const std::vector<Eigen::Vector2d>& points,
                                   const std::vector<std::string>& names, double centre_x,
                                   double top, double bottom, const NameStyle& style = {});

}  // namespace puppet::trainer

#include "report/name_placement.h"

#include <cmath>
#include <limits>

namespace puppet::trainer {

double text_width(const std::string& text, double font) {
  std::size_t glyphs = 0;
  for (unsigned char c : text) glyphs += (c & 0xC0) != 0x80;  // UTF-8 lead bytes
  return 0.62 * font * static_cast<double>(glyphs);
}

namespace {

struct Box {
  double x0, y0, x1, y1;
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

// The candidate places of one name, best first.
std::vector<NamePlace> candidates(const Eigen::Vector2d& at, double out_side, const NameStyle& s) {
  std::vector<NamePlace> places;
  const double line = s.font + 1;
  for (int step : {0, -1, 1, -2, 2, -3, 3}) {
    for (double side : {out_side, -out_side}) {
      const bool leader = std::abs(step) >= 2;
      places.push_back({at.x() + side * (s.dot + 2 + (leader ? s.leader : 0)),
                        at.y() + 3 + step * line, side < 0, leader});
    }
  }
  return places;
}

}  // namespace

std::vector<NamePlace> place_names(const std::vector<Eigen::Vector2d>& points,
                                   const std::vector<std::string>& names, double centre_x,
                                   double top, double bottom, const NameStyle& style) {
  std::vector<Box> taken;  // the points' marks, then every name placed
  for (const Eigen::Vector2d& a : points) {
    taken.push_back({a.x() - style.dot, a.y() - style.dot, a.x() + style.dot, a.y() + style.dot});
  }
  std::vector<NamePlace> out;
  for (std::size_t j = 0; j < points.size() && j < names.size(); ++j) {
    const std::vector<NamePlace> places =
        candidates(points[j], points[j].x() >= centre_x ? 1 : -1, style);
    const double w = text_width(names[j], style.font);
    std::size_t best = 0;
    int best_hits = std::numeric_limits<int>::max();
    Box best_box{};
    for (std::size_t k = 0; k < places.size() && best_hits > 0; ++k) {
      const NamePlace& p = places[k];
      const Box box{p.end ? p.x - w : p.x, p.y - 0.8 * style.font, p.end ? p.x : p.x + w,
                    p.y + 0.2 * style.font};
      if (k > 1 && (box.y0 < top || box.y1 > bottom)) continue;
      int hits = 0;
      for (std::size_t t = 0; t < taken.size(); ++t) hits += t != j && box.overlaps(taken[t]);
      if (hits < best_hits) best = k, best_hits = hits, best_box = box;
    }
    taken.push_back(best_box);
    out.push_back(places[best]);
  }
  return out;
}

}  // namespace puppet::trainer

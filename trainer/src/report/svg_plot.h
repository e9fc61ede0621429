// A small, self-contained SVG chart for the training report: points and curves over two
// numeric axes, with ticks and labels. Inline in report.html, so the report stays one file
// that any browser opens without a network or a script.
#pragma once

#include <string>
#include <vector>

namespace puppet::trainer {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
  bool points = true;  // dots; false: a polyline in x order
  std::string colour = "#1f77b4";
};

struct Plot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  int width = 420, height = 260;
};

// Non-finite values are skipped; an empty plot still renders its frame and title.
std::string render_svg(const Plot& plot);

// The opening tag of every SVG the report draws: its size in px, a viewBox of the same size
// (so a page can scale it), the report's font.
std::string svg_open(double width, double height, int font_size = 10);

// "Nice" tick positions covering [lo, hi]: about `target` of them, at 1, 2 or 5 x 10^k.
std::vector<double> nice_ticks(double lo, double hi, int target);

}  // namespace puppet::trainer

#include "report/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "report/html.h"

namespace puppet::trainer {

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(target, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step) * step; t <= hi + step * 1e-9; t += step) {
    ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  }
  return ticks;
}

std::string svg_open(double width, double height, int font_size) {
  const std::string w = fixed(width, 0), h = fixed(height, 0);
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h +
         "\" viewBox=\"0 0 " + w + " " + h + "\" font-family=\"sans-serif\" font-size=\"" +
         std::to_string(font_size) + "\">\n";
}

namespace {

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void settle() {
    if (!std::isfinite(lo)) lo = 0, hi = 1;
    if (hi - lo < 1e-9) lo -= 0.5, hi += 0.5;
    const double pad = (hi - lo) * 0.05;
    lo -= pad, hi += pad;
  }
};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string tick_label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

std::string render_svg(const Plot& plot) {
  const double left = 48, right = 12, top = 24, bottom = 40;
  const double w = plot.width - left - right, h = plot.height - top - bottom;
  Range rx, ry;
  for (const PlotSeries& s : plot.series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) rx.add(s.x[i]), ry.add(s.y[i]);
    }
  }
  rx.settle();
  ry.settle();
  auto px = [&](double x) { return left + (x - rx.lo) / (rx.hi - rx.lo) * w; };
  auto py = [&](double y) { return top + h - (y - ry.lo) / (ry.hi - ry.lo) * h; };

  std::string svg = svg_open(plot.width, plot.height);
  svg += "<text x=\"" + num(left) + "\" y=\"14\" font-size=\"12\">" + html_escape(plot.title) +
         "</text>\n";
  svg += "<rect x=\"" + num(left) + "\" y=\"" + num(top) + "\" width=\"" + num(w) + "\" height=\"" +
         num(h) + "\" fill=\"none\" stroke=\"#888\"/>\n";
  for (double t : nice_ticks(rx.lo, rx.hi, 6)) {
    svg += "<line x1=\"" + num(px(t)) + "\" y1=\"" + num(top + h) + "\" x2=\"" + num(px(t)) +
           "\" y2=\"" + num(top + h + 4) + "\" stroke=\"#888\"/><text x=\"" + num(px(t)) +
           "\" y=\"" + num(top + h + 14) + "\" text-anchor=\"middle\">" + tick_label(t) +
           "</text>\n";
  }
  for (double t : nice_ticks(ry.lo, ry.hi, 5)) {
    svg += "<line x1=\"" + num(left - 4) + "\" y1=\"" + num(py(t)) + "\" x2=\"" + num(left) +
           "\" y2=\"" + num(py(t)) + "\" stroke=\"#888\"/><text x=\"" + num(left - 6) + "\" y=\"" +
           num(py(t) + 3) + "\" text-anchor=\"end\">" + tick_label(t) + "</text>\n";
  }
  svg += "<text x=\"" + num(left + w / 2) + "\" y=\"" + num(plot.height - 6.0) +
         "\" text-anchor=\"middle\">" + html_escape(plot.x_label) + "</text>\n";
  svg += "<text transform=\"translate(12," + num(top + h / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">" + html_escape(plot.y_label) + "</text>\n";

  double legend_y = top + 12;
  for (const PlotSeries& s : plot.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    if (s.points) {
      for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
        svg += "<circle cx=\"" + num(px(s.x[i])) + "\" cy=\"" + num(py(s.y[i])) +
               "\" r=\"1.8\" fill=\"" + s.colour + "\" fill-opacity=\"0.6\"/>\n";
      }
    } else {
      std::vector<std::size_t> order;
      for (std::size_t i = 0; i < n; ++i) {
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) order.push_back(i);
      }
      std::sort(order.begin(), order.end(),
                [&](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
      std::string points;
      for (std::size_t i : order) points += num(px(s.x[i])) + "," + num(py(s.y[i])) + " ";
      svg += "<polyline fill=\"none\" stroke=\"" + s.colour + "\" stroke-width=\"1.5\" points=\"" +
             points + "\"/>\n";
    }
    if (!s.label.empty()) {
      svg += "<rect x=\"" + num(left + w - 110) + "\" y=\"" + num(legend_y - 7) +
             "\" width=\"8\" height=\"8\" fill=\"" + s.colour + "\"/><text x=\"" +
             num(left + w - 98) + "\" y=\"" + num(legend_y) + "\">" + html_escape(s.label) +
             "</text>\n";
      legend_y += 12;
    }
  }
  return svg + "</svg>\n";
}

}  // namespace puppet::trainer

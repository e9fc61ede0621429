#include "tracker/synthetic/calibration.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "model/joint_sets.h"

namespace puppet::trainer::tracker::synthetic {
namespace {

using formats::Vec3;
namespace kv1 = formats::kv1;

constexpr double kChestAt = 0.35;  // of the way from the shoulders' midpoint to the hips'

struct Pixel {
  int col = 0, row = 0;
};

bool inside(const LabelledFrame& f, int col, int row) {
  return col >= 0 && row >= 0 && col < f.width && row < f.height;
}
std::size_t index(const LabelledFrame& f, int col, int row) {
  return static_cast<std::size_t>(row) * static_cast<std::size_t>(f.width) +
         static_cast<std::size_t>(col);
}
std::uint16_t depth_at(const LabelledFrame& f, int col, int row) {
  return inside(f, col, row) ? f.depth_mm[index(f, col, row)] : 0;
}
Pixel pixel_of(const DepthCamera& camera, const Vec3& p) {
  return {static_cast<int>(std::lround(camera.column_of(p))),
          static_cast<int>(std::lround(camera.row_of(p)))};
}

using PixelTest = std::function<bool(int col, int row)>;

// The length in pixels of the run through (col, row) along (dc, dr) (a unit vector) where
// `holds`, sampled every half pixel.
double run_px(double col, double row, double dc, double dr, const PixelTest& holds) {
  double reach[2] = {0, 0};
  for (int side = 0; side < 2; ++side) {
    const double sign = side ? -1 : 1;
    for (double s = 0.5; s < 320; s += 0.5) {
      const int c = static_cast<int>(std::lround(col + sign * s * dc));
      const int r = static_cast<int>(std::lround(row + sign * s * dr));
      if (!holds(c, r)) break;
      reach[side] = s;
    }
  }
  return reach[0] + reach[1] + 1;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

struct TextureCount {
  std::size_t pairs = 0, zero = 0, small = 0, jump = 0;
  void add(const LabelledFrame& f) {
    for (int row = 0; row < f.height; ++row) {
      for (int col = 0; col + 1 < f.width; ++col) {
        const int a = f.depth_mm[index(f, col, row)], b = f.depth_mm[index(f, col + 1, row)];
        if (!a || !b) continue;
        const int d = std::abs(a - b);
        ++pairs;
        zero += d == 0;
        small += d >= 1 && d <= 25;
        jump += d > 100;
      }
    }
  }
  Texture figures() const {
    const double n = std::max<double>(1, static_cast<double>(pairs));
    return {zero / n, small / n, jump / n};
  }
};

struct EdgeCount {
  std::size_t pixels = 0, edge = 0, spikes = 0, holes = 0;
  void add(const LabelledFrame& f) {
    const auto on = [&](int c, int r) { return depth_at(f, c, r) != 0; };
    for (int row = 0; row < f.height; ++row) {
      for (int col = 0; col < f.width; ++col) {
        const int around =
            on(col + 1, row) + on(col - 1, row) + on(col, row + 1) + on(col, row - 1);
        if (on(col, row)) {
          ++pixels;
          edge += around < 4;
          spikes += around <= 1;
        } else {
          holes += around >= 3;
        }
      }
    }
  }
  EdgeShape figures() const {
    return {static_cast<double>(edge) / std::max<std::size_t>(1, pixels),
            1000.0 * static_cast<double>(spikes) / std::max<std::size_t>(1, edge),
            1000.0 * static_cast<double>(holes) / std::max<std::size_t>(1, pixels)};
  }
};

struct Bone {
  int from, to;
  BodyPart part;
  WidthSite site;
  bool clear;  // measured where it stands clear (thighs seldom do: across their own pixels)
};
constexpr Bone kLimbs[] = {
    {kv1::ShoulderLeft, kv1::ElbowLeft, kUpperArmLeft, kUpperArmWidth, true},
    {kv1::ShoulderRight, kv1::ElbowRight, kUpperArmRight, kUpperArmWidth, true},
    {kv1::ElbowLeft, kv1::WristLeft, kForearmLeft, kForearmWidth, true},
    {kv1::ElbowRight, kv1::WristRight, kForearmRight, kForearmWidth, true},
    {kv1::HipLeft, kv1::KneeLeft, kThighLeft, kThighWidth, false},
    {kv1::HipRight, kv1::KneeRight, kThighRight, kThighWidth, false},
    {kv1::KneeLeft, kv1::AnkleLeft, kShinLeft, kShinWidth, true},
    {kv1::KneeRight, kv1::AnkleRight, kShinRight, kShinWidth, true},
};

struct Accumulator {
  std::vector<double> ious;
  std::array<double, kPartCount> real_pixels{}, synthetic_pixels{};
  std::array<double, kWidthSites> real_width{}, synthetic_width{};
  std::array<std::size_t, kWidthSites> widths{};
  std::array<std::vector<double>, 20> real_inset, synthetic_inset;
  std::vector<double> real_front, synthetic_front, real_head_top, synthetic_head_top;
  TextureCount real_texture, synthetic_texture;
  EdgeCount real_edge, synthetic_edge;
  LabelAgreement agreement;

  // A width measured at (col, row) along (dc, dr) in both frames, where both pass `test`
  // at the centre.
  void width(WidthSite site, const LabelledFrame& real, const LabelledFrame& synthetic,
             const DepthCamera& camera, double col, double row, double dc, double dr,
             const std::function<bool(const LabelledFrame&, int, int)>& test) {
    const int c = static_cast<int>(std::lround(col)), r = static_cast<int>(std::lround(row));
    if (!test(real, c, r) || !test(synthetic, c, r)) return;
    const auto mm = [&](const LabelledFrame& f) {
      const double px = run_px(col, row, dc, dr, [&](int cc, int rr) { return test(f, cc, rr); });
      return px * depth_at(f, c, r) / camera.focal_px;
    };
    real_width[site] += mm(real);
    synthetic_width[site] += mm(synthetic);
    ++widths[site];
  }

  // A limb's width where it stands clear in both frames: the run of person pixels across it
  // through its middle ends on the background at both ends, and most of it is the limb's.
  void clear_width(const Bone& b, const LabelledFrame& real, const LabelledFrame& synthetic,
                   const DepthCamera& camera, double col, double row, double dc, double dr) {
    double mm[2] = {0, 0};
    const LabelledFrame* frames[2] = {&real, &synthetic};
    for (int k = 0; k < 2; ++k) {
      const LabelledFrame& f = *frames[k];
      const int c = static_cast<int>(std::lround(col)), r = static_cast<int>(std::lround(row));
      if (depth_at(f, c, r) == 0 || f.part[index(f, c, r)] != b.part) return;
      int steps = 0, own = 0;
      double reach[2] = {0, 0};
      for (int side = 0; side < 2; ++side) {
        const double sign = side ? -1 : 1;
        for (double s = 0.5;; s += 0.5) {
          const int cc = static_cast<int>(std::lround(col + sign * s * dc));
          const int rr = static_cast<int>(std::lround(row + sign * s * dr));
          if (!inside(f, cc, rr)) return;  // cut by the image's edge
          if (depth_at(f, cc, rr) == 0) break;
          ++steps;
          own += f.part[index(f, cc, rr)] == b.part;
          reach[side] = s;
        }
      }
      if (own < 0.6 * steps) return;
      mm[k] = (reach[0] + reach[1] + 1) * depth_at(f, c, r) / camera.focal_px;
    }
    real_width[b.site] += mm[0];
    synthetic_width[b.site] += mm[1];
    ++widths[b.site];
  }

  // The head's breadth: its widest row of head pixels from the top of the head down to a
  // little below the head joint, in both frames where the joint's pixel is the head's.
  void head_width(const LabelledFrame& real, const LabelledFrame& synthetic,
                  const DepthCamera& camera) {
    const Pixel p = pixel_of(camera, real.joints[kv1::Head]);
    double mm[2] = {0, 0};
    const LabelledFrame* frames[2] = {&real, &synthetic};
    for (int k = 0; k < 2; ++k) {
      const LabelledFrame& f = *frames[k];
      const auto head = [&](int c, int r) {
        return depth_at(f, c, r) != 0 && f.part[index(f, c, r)] == kHead;
      };
      if (!head(p.col, p.row)) return;
      int top = p.row;
      while (head(p.col, top - 1)) --top;
      for (int row = top; row <= p.row + 4; ++row) {
        if (!head(p.col, row)) continue;
        const double px = run_px(p.col, row, 1, 0, head);
        mm[k] = std::max(mm[k], px * depth_at(f, p.col, row) / camera.focal_px);
      }
    }
    real_width[kHeadWidth] += mm[0];
    synthetic_width[kHeadWidth] += mm[1];
    ++widths[kHeadWidth];
  }

  void add(const LabelledFrame& real, const LabelledFrame& synthetic, const DepthCamera& camera) {
    std::size_t both = 0, either = 0;
    for (std::size_t i = 0; i < real.depth_mm.size(); ++i) {
      const bool a = real.depth_mm[i] != 0, b = synthetic.depth_mm[i] != 0;
      both += a && b;
      either += a || b;
      if (a) ++real_pixels[real.part[i]];
      if (b) ++synthetic_pixels[synthetic.part[i]];
    }
    ious.push_back(either ? static_cast<double>(both) / either : 1.0);
    real_texture.add(real);
    synthetic_texture.add(synthetic);
    real_edge.add(real);
    synthetic_edge.add(synthetic);

    const Joints& j = real.joints;
    const auto confident = [&](int k) {
      return real.confidence[static_cast<std::size_t>(k)] >= 0.5;
    };
    const auto on = [](const LabelledFrame& f, int c, int r) { return depth_at(f, c, r) != 0; };
    if (confident(kv1::ShoulderLeft) && confident(kv1::ShoulderRight) && confident(kv1::HipLeft) &&
        confident(kv1::HipRight)) {
      const Vec3 s = (j[kv1::ShoulderLeft] + j[kv1::ShoulderRight]) * 0.5;
      const Vec3 h = (j[kv1::HipLeft] + j[kv1::HipRight]) * 0.5;
      const Vec3 chest = s + (h - s) * kChestAt;
      width(kChestWidth, real, synthetic, camera, camera.column_of(chest), camera.row_of(chest), 1,
            0, on);
      width(kHipsWidth, real, synthetic, camera, camera.column_of(h), camera.row_of(h), 1, 0, on);
      const Pixel p = pixel_of(camera, chest);
      if (on(real, p.col, p.row) && on(synthetic, p.col, p.row)) {
        real_front.push_back(chest.z - depth_at(real, p.col, p.row));
        synthetic_front.push_back(chest.z - depth_at(synthetic, p.col, p.row));
      }
    }
    if (confident(kv1::Head)) head_width(real, synthetic, camera);
    if (confident(kv1::Head)) {
      const Pixel p = pixel_of(camera, j[kv1::Head]);
      if (on(real, p.col, p.row) && on(synthetic, p.col, p.row)) {
        const auto top = [&](const LabelledFrame& f) {
          int up = 0;
          while (on(f, p.col, p.row - up - 1)) ++up;
          return up * static_cast<double>(depth_at(f, p.col, p.row)) / camera.focal_px;
        };
        real_head_top.push_back(top(real));
        synthetic_head_top.push_back(top(synthetic));
      }
    }
    for (const Bone& b : kLimbs) {
      if (!confident(b.from) || !confident(b.to)) continue;
      const Vec3 a = j[static_cast<std::size_t>(b.from)], e = j[static_cast<std::size_t>(b.to)];
      const double dc = camera.column_of(e) - camera.column_of(a);
      const double dr = camera.row_of(e) - camera.row_of(a);
      const double len = std::sqrt(dc * dc + dr * dr);
      if (len < 6) continue;  // foreshortened: its width is not across it
      const Vec3 m = (a + e) * 0.5;
      const double mc = camera.column_of(m), mr = camera.row_of(m);
      if (b.clear) {
        clear_width(b, real, synthetic, camera, mc, mr, -dr / len, dc / len);
      } else {
        const BodyPart part = b.part;
        width(b.site, real, synthetic, camera, mc, mr, -dr / len, dc / len,
              [part](const LabelledFrame& f, int c, int r) {
                return depth_at(f, c, r) != 0 && f.part[index(f, c, r)] == part;
              });
      }
    }
    for (int k = 0; k < 20; ++k) {
      if (!confident(k)) continue;
      const Vec3& p = j[static_cast<std::size_t>(k)];
      if (p.z <= 0) continue;
      const Pixel px = pixel_of(camera, p);
      if (!on(real, px.col, px.row) || !on(synthetic, px.col, px.row)) continue;
      real_inset[static_cast<std::size_t>(k)].push_back(p.z - depth_at(real, px.col, px.row));
      synthetic_inset[static_cast<std::size_t>(k)].push_back(p.z -
                                                             depth_at(synthetic, px.col, px.row));
    }
  }

  CalibrationFigures figures() const {
    CalibrationFigures f;
    f.frames = ious.size();
    const double n = std::max<double>(1, static_cast<double>(f.frames));
    if (!ious.empty()) {
      double sum = 0;
      for (double v : ious) sum += v;
      f.iou_mean = sum / n;
      std::vector<double> sorted = ious;
      std::sort(sorted.begin(), sorted.end());
      f.iou_median = sorted[sorted.size() / 2];
      f.iou_p10 = sorted[sorted.size() / 10];
    }
    for (std::size_t p = 0; p < kPartCount; ++p) {
      f.real_pixels[p] = real_pixels[p] / n;
      f.synthetic_pixels[p] = synthetic_pixels[p] / n;
    }
    for (std::size_t s = 0; s < kWidthSites; ++s) {
      f.width_samples[s] = widths[s];
      const double m = std::max<double>(1, static_cast<double>(widths[s]));
      f.real_width_mm[s] = real_width[s] / m;
      f.synthetic_width_mm[s] = synthetic_width[s] / m;
    }
    for (std::size_t k = 0; k < 20; ++k) {
      f.inset_samples[k] = real_inset[k].size();
      f.real_inset_mm[k] = median(real_inset[k]);
      f.synthetic_inset_mm[k] = median(synthetic_inset[k]);
    }
    f.real_chest_front_mm = median(real_front);
    f.synthetic_chest_front_mm = median(synthetic_front);
    f.real_head_top_mm = median(real_head_top);
    f.synthetic_head_top_mm = median(synthetic_head_top);
    f.real_texture = real_texture.figures();
    f.synthetic_texture = synthetic_texture.figures();
    f.real_edge = real_edge.figures();
    f.synthetic_edge = synthetic_edge.figures();
    f.agreement = agreement;
    return f;
  }
};

double ratio(const CalibrationFigures& f, WidthSite s) {
  return f.width_samples[s] && f.synthetic_width_mm[s] > 0
             ? f.real_width_mm[s] / f.synthetic_width_mm[s]
             : 1.0;
}

}  // namespace

SensorSettings msr_like_sensor() {
  SensorSettings s;
  s.noise_scale = 0;
  s.jitter_px = 0;
  s.bleed_px = 1;
  s.bleed_spread_px = 0;
  s.edge_dropout = 0;
  s.shadows = false;
  return s;
}

double fit_floor_cut(const std::vector<LabelledFrame>& real, const DepthCamera& camera,
                     const CalibrationOptions& options) {
  CalibrationOptions o = options;
  double best = 0, best_miss = 1e30;
  for (double cut = 0; cut <= 80; cut += 10) {
    o.floor_cut_mm = cut;
    const CalibrationFigures f = compare_frames(real, camera, o);
    const double miss = std::fabs(f.real_pixels[kFootLeft] + f.real_pixels[kFootRight] -
                                  f.synthetic_pixels[kFootLeft] - f.synthetic_pixels[kFootRight]);
    if (miss < best_miss) best_miss = miss, best = cut;
  }
  return best;
}

const char* width_site_name(int site) {
  constexpr const char* kNames[kWidthSites] = {"chest",   "hips",  "head", "upper arm",
                                               "forearm", "thigh", "shin"};
  return site >= 0 && site < kWidthSites ? kNames[site] : "?";
}

const std::set<int>& calibration_subjects() {
  static const std::set<int> subjects = {1, 2, 3, 4, 7, 8};
  return subjects;
}

CalibrationFigures compare_frames(const std::vector<LabelledFrame>& real, const DepthCamera& camera,
                                  const CalibrationOptions& options) {
  Accumulator acc;
  for (std::size_t k = 0; k < real.size(); ++k) {
    RandomStream random = RandomStream::stream(options.seed, k);
    const Joints& j = real[k].joints;
    const double floor_y =
        std::min(j[kv1::FootLeft].y, j[kv1::FootRight].y) - options.body.foot_half_height;
    const FloorCut cut{{0, 1, 0}, -floor_y, options.floor_cut_mm};
    const LabelledFrame synthetic =
        render_person(options.body, j, camera, options.sensor, cut, random, &acc.agreement);
    acc.add(real[k], synthetic, camera);
  }
  return acc.figures();
}

CalibrationFigures compare_with_real(const std::vector<DepthSkeletonPair>& pairs,
                                     const DepthCamera& camera, const CalibrationOptions& options) {
  std::vector<LabelledFrame> real;
  RealFrameOptions read;
  read.frame_step = options.frame_step;
  for (const DepthSkeletonPair& p : pairs) {
    for (LabelledFrame& f : read_msr_frames(p, camera, read)) real.push_back(std::move(f));
  }
  return compare_frames(real, camera, options);
}

BodyShape fit_girths(const std::vector<LabelledFrame>& real, const DepthCamera& camera,
                     const CalibrationOptions& options, int rounds) {
  CalibrationOptions o = options;
  BodyShape& b = o.body;
  for (int round = 0; round < rounds; ++round) {
    const CalibrationFigures f = compare_frames(real, camera, o);
    const double chest = ratio(f, kChestWidth), head = ratio(f, kHeadWidth);
    for (double* v : {&b.chest_half_width, &b.waist_half_width, &b.pelvis_half_width}) *v *= chest;
    for (double* v : {&b.head_half_width, &b.head_half_depth, &b.head_half_height}) *v *= head;
    b.head_drop_mm += f.synthetic_head_top_mm - f.real_head_top_mm;
    // A limb's middle is as wide as the mean of its end radii: the upper end's radius takes
    // the upper bone's ratio, the middle joint's radius is what makes the upper bone's middle
    // right, the lower end's what makes the lower bone's. The hips' row moves the thighs'
    // tops in or out.
    const auto chain = [&](double& top, double& middle, double& bottom, WidthSite upper,
                           WidthSite lower) {
      const double upper_mid = 0.5 * (top + middle) * ratio(f, upper);
      const double lower_mid = 0.5 * (middle + bottom) * ratio(f, lower);
      top *= ratio(f, upper);
      middle = std::max(15.0, 2 * upper_mid - top);
      bottom = std::max(12.0, 2 * lower_mid - middle);
    };
    chain(b.shoulder_radius, b.elbow_radius, b.wrist_radius, kUpperArmWidth, kForearmWidth);
    chain(b.thigh_radius, b.knee_radius, b.ankle_radius, kThighWidth, kShinWidth);
    if (f.width_samples[kHipsWidth]) {
      b.thigh_inset_mm = std::clamp(
          b.thigh_inset_mm + 0.5 * (f.synthetic_width_mm[kHipsWidth] - f.real_width_mm[kHipsWidth]),
          0.0, 150.0);
    }
    if (f.synthetic_chest_front_mm > 1 && f.real_chest_front_mm > 1) {
      const double depth = f.real_chest_front_mm / f.synthetic_chest_front_mm;
      for (double* v : {&b.chest_half_depth, &b.waist_half_depth, &b.pelvis_half_depth})
        *v *= depth;
    }
  }
  return b;
}

SensorSettings fit_sensor(const std::vector<LabelledFrame>& real, const DepthCamera& camera,
                          const CalibrationOptions& options) {
  CalibrationOptions o = options;
  SensorSettings& s = o.sensor;
  const auto texture_miss = [](const CalibrationFigures& f) {
    const double a = f.real_texture.zero - f.synthetic_texture.zero;
    const double b = f.real_texture.small - f.synthetic_texture.small;
    return a * a + b * b;
  };
  // Spikes and holes are rare, so they are compared by the logarithm of their rates.
  const auto edge_miss = [](const CalibrationFigures& f) {
    const double a = std::log((f.real_edge.spikes_per_1000_edge + 1) /
                              (f.synthetic_edge.spikes_per_1000_edge + 1));
    const double b =
        std::log((f.real_edge.holes_per_1000 + 0.1) / (f.synthetic_edge.holes_per_1000 + 0.1));
    return a * a + b * b;
  };
  SensorSettings best = s;
  double best_miss = 1e30;
  for (double scale : {0.0, 0.1, 0.25, 0.5, 1.0}) {
    for (double share : {0.5, 0.8, 0.95}) {
      for (int cell : {4, 8}) {
        s.noise_scale = scale, s.noise_smooth_share = share, s.noise_cell_px = cell;
        const double miss = texture_miss(compare_frames(real, camera, o));
        if (miss < best_miss) best_miss = miss, best = s;
      }
    }
  }
  s = best;
  best_miss = 1e30;
  for (double jitter : {0.0, 0.15, 0.3}) {
    for (double spread : {0.0, 0.2, 0.4}) {
      for (double dropout : {0.0, 0.02, 0.08}) {
        for (bool shadows : {false, true}) {
          s.jitter_px = jitter, s.bleed_spread_px = spread, s.edge_dropout = dropout;
          s.shadows = shadows;
          const double miss = edge_miss(compare_frames(real, camera, o));
          if (miss < best_miss) best_miss = miss, best = s;
        }
      }
    }
  }
  return best;
}

}  // namespace puppet::trainer::tracker::synthetic

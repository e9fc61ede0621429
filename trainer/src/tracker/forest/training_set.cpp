#include "tracker/forest/training_set.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "tracker/forest/probe_rule.h"

namespace puppet::trainer::tracker {
namespace {

CroppedDepth crop(const LabelledFrame& f) {
  int x0 = f.width, y0 = f.height, x1 = -1, y1 = -1;
  for (int r = 0; r < f.height; ++r) {
    for (int c = 0; c < f.width; ++c) {
      if (!f.depth_mm[static_cast<std::size_t>(r * f.width + c)]) continue;
      x0 = std::min(x0, c), x1 = std::max(x1, c), y0 = std::min(y0, r), y1 = std::max(y1, r);
    }
  }
  CroppedDepth out;
  if (x1 < 0) return out;
  out.x0 = x0, out.y0 = y0, out.w = x1 - x0 + 1, out.h = y1 - y0 + 1;
  out.depth.resize(static_cast<std::size_t>(out.w) * static_cast<std::size_t>(out.h));
  for (int r = 0; r < out.h; ++r) {
    std::copy_n(f.depth_mm.begin() + (y0 + r) * f.width + x0, out.w,
                out.depth.begin() + static_cast<std::ptrdiff_t>(r) * out.w);
  }
  return out;
}

}  // namespace

int TrainingSet::feature(const TrainingSample& s, const std::int16_t u[2],
                         const std::int16_t v[2]) const {
  const CroppedDepth& img = images[s.image];
  const int a =
      img.at(s.col + probe_step(u[0], s.scale_q16), s.row + probe_step(u[1], s.scale_q16), far_mm);
  const int b =
      img.at(s.col + probe_step(v[0], s.scale_q16), s.row + probe_step(v[1], s.scale_q16), far_mm);
  return a - b;
}

void add_frames(TrainingSet& set, const std::vector<LabelledFrame>& frames,
                const DepthCamera& camera, const SamplingOptions& options, std::uint64_t seed) {
  set.far_mm = options.far_mm;
  const auto focal_q16 = static_cast<std::int32_t>(std::lround(camera.focal_px * 65536.0));
  for (const LabelledFrame& f : frames) {
    const auto image = static_cast<std::uint32_t>(set.images.size());
    RandomStream r = RandomStream::stream(seed, image);
    // The frame's person pixels by part, then a random pick of each part's.
    std::array<std::vector<std::uint32_t>, kPartCount> by_part;
    for (std::size_t i = 0; i < f.depth_mm.size(); ++i) {
      if (f.depth_mm[i] && f.part[i] < kPartCount)
        by_part[f.part[i]].push_back(static_cast<std::uint32_t>(i));
    }
    std::vector<std::uint32_t> picked;
    for (auto& pixels : by_part) {
      const std::size_t take =
          std::min<std::size_t>(pixels.size(), static_cast<std::size_t>(options.pixels_per_part));
      for (std::size_t k = 0; k < take; ++k) {  // a partial Fisher-Yates shuffle
        const std::size_t j = k + r.below(static_cast<std::uint32_t>(pixels.size() - k));
        std::swap(pixels[k], pixels[j]);
        picked.push_back(pixels[k]);
      }
    }
    for (std::size_t k = 0;
         k < picked.size() && k < static_cast<std::size_t>(options.pixels_per_frame); ++k) {
      const std::size_t j = k + r.below(static_cast<std::uint32_t>(picked.size() - k));
      std::swap(picked[k], picked[j]);
    }
    if (picked.size() > static_cast<std::size_t>(options.pixels_per_frame)) {
      picked.resize(static_cast<std::size_t>(options.pixels_per_frame));
    }
    std::sort(picked.begin(), picked.end());
    for (std::uint32_t i : picked) {
      TrainingSample s;
      s.image = image;
      s.col = static_cast<std::int16_t>(static_cast<int>(i) % f.width);
      s.row = static_cast<std::int16_t>(static_cast<int>(i) / f.width);
      s.depth_mm = f.depth_mm[i];
      s.part = f.part[i];
      s.scale_q16 = probe_scale_q16(focal_q16, s.depth_mm);
      const formats::Vec3 p = camera.point_at(s.col, s.row, s.depth_mm);
      s.point_mm[0] = static_cast<float>(p.x), s.point_mm[1] = static_cast<float>(p.y),
      s.point_mm[2] = static_cast<float>(p.z);
      set.samples.push_back(s);
    }
    set.images.push_back(crop(f));
    set.joints.push_back(f.joints);
    set.subjects.push_back(f.subject);
    std::uint32_t in_view = 0;
    for (std::size_t j = 0; j < 20; ++j) {
      const formats::Vec3& p = f.joints[j];
      if (p.z <= 0) continue;
      const double col = camera.column_of(p), row = camera.row_of(p);
      if (col >= 0 && row >= 0 && col <= f.width - 1 && row <= f.height - 1) in_view |= 1u << j;
    }
    set.joints_in_view.push_back(in_view);
  }
}

}  // namespace puppet::trainer::tracker

// measure_synthetic: the synthetic depth's figures, printed (docs/tracker/synthetic.md).
//   measure_synthetic figures [STEP]  calibration against MSR Action3D (s01-s04, s07, s08):
//                                     the default body, then the girths fitted, per subject
//                                     and over all
//   measure_synthetic sheet PATH      real frames beside the same skeletons rendered (PATH),
//                                     training frames (PATH.training.png)
//   measure_synthetic speed [FRAMES]  rendering time per training frame, 1 and 2 threads
// Not a test: it reads ../shared/data and its timings vary with the machine's load.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "test_paths.h"
#include "tracker/picture/frame_picture.h"
#include "tracker/synthetic/calibration.h"
#include "tracker/synthetic/training_frames.h"

using namespace puppet;
using namespace puppet::trainer::tracker;
using namespace puppet::trainer::tracker::synthetic;

namespace {

using Clock = std::chrono::steady_clock;

std::vector<DepthSkeletonPair> calibration_pairs(const std::set<int>& subjects) {
  return find_msr_pairs(test::shared_data("depth/msr-action3d-full"),
                        test::shared_data("kinect-skeleton/msr-action3d-full"), subjects);
}

std::vector<LabelledFrame> read_all(const std::vector<DepthSkeletonPair>& pairs, int step) {
  std::vector<LabelledFrame> out;
  RealFrameOptions o;
  o.frame_step = step;
  for (const auto& p : pairs) {
    for (auto& f : read_msr_frames(p, DepthCamera{}, o)) out.push_back(std::move(f));
  }
  return out;
}

void print_agreement(const LabelAgreement& a) {
  std::printf("label agreement by solid (the solid's part: pixels, agreeing):\n");
  for (int p = 0; p < kPartCount; ++p) {
    if (!a.shown[p]) continue;
    std::printf("  %-18s %9zu  %.3f\n", std::string(part_name(p)).c_str(), a.shown[p],
                static_cast<double>(a.agreed[p]) / a.shown[p]);
  }
}

void print_figures(const char* title, const CalibrationFigures& f) {
  std::printf("== %s: %zu frames\n", title, f.frames);
  std::printf("silhouette IoU: mean %.3f, median %.3f, 10th percentile %.3f\n", f.iou_mean,
              f.iou_median, f.iou_p10);
  std::printf(
      "label agreement with the hit solid: %.4f of %zu pixels (%.4f with adjoining "
      "parts)\n",
      f.agreement.fraction(), f.agreement.pixels, f.agreement.adjoining_fraction());
  std::printf("widths, mm (real / synthetic, samples):\n");
  for (int s = 0; s < kWidthSites; ++s) {
    std::printf("  %-10s %6.0f / %6.0f  (%zu)\n", width_site_name(s), f.real_width_mm[s],
                f.synthetic_width_mm[s], f.width_samples[s]);
  }
  std::printf("chest surface in front of the skeleton, mm: %.0f / %.0f\n", f.real_chest_front_mm,
              f.synthetic_chest_front_mm);
  std::printf("head above its joint, mm: %.0f / %.0f\n", f.real_head_top_mm,
              f.synthetic_head_top_mm);
  print_agreement(f.agreement);
  std::printf("pixels per frame by part (real / synthetic):\n");
  for (int p = 0; p < kPartCount; ++p) {
    std::printf("  %-18s %6.0f / %6.0f\n", std::string(part_name(p)).c_str(), f.real_pixels[p],
                f.synthetic_pixels[p]);
  }
  std::printf("joint depth behind the surface at its pixel, median mm (real / synthetic, n):\n");
  const auto& names = formats::kinect_v1().names;
  for (std::size_t j = 0; j < 20; ++j) {
    if (f.inset_samples[j] < 20) continue;
    std::printf("  %-15s %5.0f / %5.0f  (%zu)\n", names[j].c_str(), f.real_inset_mm[j],
                f.synthetic_inset_mm[j], f.inset_samples[j]);
  }
  std::printf(
      "neighbour depth differences (real / synthetic): same %.3f / %.3f, 1-25 mm "
      "%.3f / %.3f, > 100 mm %.4f / %.4f\n",
      f.real_texture.zero, f.synthetic_texture.zero, f.real_texture.small,
      f.synthetic_texture.small, f.real_texture.jump, f.synthetic_texture.jump);
  std::printf(
      "edge: edge pixels per pixel %.3f / %.3f, spikes per 1000 edge %.1f / %.1f, holes "
      "per 1000 %.2f / %.2f\n\n",
      f.real_edge.edge_per_pixel, f.synthetic_edge.edge_per_pixel, f.real_edge.spikes_per_1000_edge,
      f.synthetic_edge.spikes_per_1000_edge, f.real_edge.holes_per_1000,
      f.synthetic_edge.holes_per_1000);
}

void print_girths(const char* who, const BodyShape& b) {
  std::printf(
      "%-8s chest %5.1f x %5.1f  waist %5.1f x %5.1f  pelvis %5.1f x %5.1f  head %5.1f "
      "drop %5.1f  shoulder %4.1f elbow %4.1f wrist %4.1f  thigh %4.1f knee %4.1f ankle "
      "%4.1f inset %4.1f\n",
      who, b.chest_half_width, b.chest_half_depth, b.waist_half_width, b.waist_half_depth,
      b.pelvis_half_width, b.pelvis_half_depth, b.head_half_width, b.head_drop_mm,
      b.shoulder_radius, b.elbow_radius, b.wrist_radius, b.thigh_radius, b.knee_radius,
      b.ankle_radius, b.thigh_inset_mm);
}

// The body the calibration started from: girths guessed from anthropometry, the head about
// its joint, no bleed; the Kinect v1 as the published models have it.
CalibrationOptions first_guess() {
  CalibrationOptions o;
  BodyShape& b = o.body;
  b.head_half_width = 78, b.head_half_depth = 95, b.head_half_height = 110, b.head_drop_mm = 0;
  b.chest_half_width = 165, b.chest_half_depth = 110;
  b.waist_half_width = 140, b.waist_half_depth = 100;
  b.pelvis_half_width = 165, b.pelvis_half_depth = 110;
  b.shoulder_radius = 55, b.elbow_radius = 42, b.wrist_radius = 30;
  b.thigh_radius = 80, b.knee_radius = 55, b.ankle_radius = 38, b.thigh_inset_mm = 0;
  o.sensor = SensorSettings{};
  o.sensor.noise_model = NoiseModel::Khoshelham;
  o.sensor.noise_scale = 1;
  o.sensor.noise_smooth_share = 0.7;
  o.sensor.noise_cell_px = 4;
  o.sensor.jitter_px = 0.3;
  o.sensor.jitter_cell_px = 4;
  o.sensor.edge_dropout = 0.05;
  o.sensor.shadows = true;
  o.sensor.bleed_px = 0;
  o.floor_cut_mm = 0;
  return o;
}

// An effective girth of sampled adults (1.6 to 1.9 m): the 5th, 50th and 95th percentiles.
void print_sampled(const char* what, double (*of)(const BodyShape&)) {
  BodyRanges r;
  r.height_mm = {1600, 1900};
  std::vector<double> v;
  for (std::uint64_t k = 0; k < 4000; ++k) {
    RandomStream random = RandomStream::stream(99, k);
    v.push_back(of(sample_body(r, random)));
  }
  std::sort(v.begin(), v.end());
  std::printf("  %-22s %6.1f %6.1f %6.1f\n", what, v[v.size() / 20], v[v.size() / 2],
              v[v.size() * 19 / 20]);
}

// The reference skeletons' median bone lengths per subject as fractions of a height taken
// as the head joint's height over the lowest foot joint plus 130 mm.
void print_bones(int step) {
  std::printf(
      "bone / height, medians of the reference skeletons (spine, neck, head, clavicle, "
      "upper arm, forearm, hand, hip, thigh, shin, foot):\n");
  const int bones[] = {1, 2, 3, 4, 5, 6, 7, 12, 13, 14, 15};
  const auto ratios = [&](const std::vector<LabelledFrame>& frames, const char* who) {
    std::printf("  %-8s", who);
    std::vector<double> h;
    for (const auto& f : frames) {
      const auto& j = f.joints;
      h.push_back(j[3].y - std::min(j[15].y, j[19].y) + 130);
    }
    std::sort(h.begin(), h.end());
    const double height = h.empty() ? 1 : h[h.size() / 2];
    for (int b : bones) {
      std::vector<double> len;
      const auto& parents = formats::kinect_v1().parents;
      for (const auto& f : frames) {
        len.push_back(formats::norm(
            f.joints[static_cast<std::size_t>(b)] -
            f.joints[static_cast<std::size_t>(parents[static_cast<std::size_t>(b)])]));
      }
      std::sort(len.begin(), len.end());
      std::printf(" %.3f", len.empty() ? 0 : len[len.size() / 2] / height);
    }
    std::printf("   (height %.0f)\n", height);
  };
  for (int s : calibration_subjects()) {
    char who[16];
    std::snprintf(who, sizeof who, "s%02d", s);
    ratios(read_all(calibration_pairs({s}), step), who);
  }
  const auto avg = average_bones(1750);
  std::printf("  %-8s", "model");
  for (int b : bones) std::printf(" %.3f", avg[static_cast<std::size_t>(b)] / 1750);
  std::printf(
      "   (sampled with group factors: torso 0.87-1.19, arms 0.92-1.08, legs 0.93-1.07, "
      "clavicles 0.85-1.15, hips 0.6-1.2, head 0.85-1.15, feet 0.85-1.25 with the legs)\n\n");
}

void print_sensor(const char* what, const CalibrationOptions& o) {
  const SensorSettings& s = o.sensor;
  std::printf(
      "%s: noise scale %.2f, smooth share %.2f over %d px; jitter %.2f px; bleed %.2f "
      "px, spread %.2f; edge dropout %.2f; shadows %s; floor cut %.0f mm\n\n",
      what, s.noise_scale, s.noise_smooth_share, s.noise_cell_px, s.jitter_px, s.bleed_px,
      s.bleed_spread_px, s.edge_dropout, s.shadows ? "on" : "off", o.floor_cut_mm);
}

int figures(int step) {
  CalibrationOptions o = first_guess();
  const std::vector<LabelledFrame> all = read_all(calibration_pairs(calibration_subjects()), step);
  print_bones(step);
  print_figures("first guess: anthropometric girths, Kinect v1 by the published models",
                compare_frames(all, DepthCamera{}, o));
  // The sensor first (with the bleed on, which widens every silhouette alike), on the
  // guessed girths; then the girths with that sensor; then the floor cut; then the sensor
  // again on the fitted girths.
  std::vector<LabelledFrame> some;
  for (std::size_t k = 0; k < all.size(); k += 3) some.push_back(all[k]);
  o.sensor.bleed_px = 1;
  o.sensor = fit_sensor(some, DepthCamera{}, o);
  print_sensor("sensor fitted on the guessed girths", o);
  std::printf("girths fitted (half widths and depths, radii, mm):\n");
  print_girths("start", o.body);
  for (int s : calibration_subjects()) {
    const std::vector<LabelledFrame> mine = read_all(calibration_pairs({s}), step);
    char who[16];
    std::snprintf(who, sizeof who, "s%02d", s);
    print_girths(who, fit_girths(mine, DepthCamera{}, o, 4));
  }
  CalibrationOptions fitted = o;
  fitted.body = fit_girths(all, DepthCamera{}, o, 4);
  print_girths("all", fitted.body);
  print_girths("library", BodyShape{});
  std::printf("\n");
  fitted.floor_cut_mm = fit_floor_cut(some, DepthCamera{}, fitted);
  fitted.sensor = fit_sensor(some, DepthCamera{}, fitted);
  print_sensor("sensor fitted again on the fitted girths", fitted);
  print_figures("fitted girths, sensor and floor cut", compare_frames(all, DepthCamera{}, fitted));
  CalibrationOptions library;
  print_figures("the library's defaults (BodyShape{}, msr_like_sensor(), 60 mm floor cut)",
                compare_frames(all, DepthCamera{}, library));
  std::printf(
      "sampled adults (1.6-1.9 m), effective girths (radius + clothing), mm: 5th, 50th, "
      "95th percentile\n");
  print_sampled("chest half width",
                [](const BodyShape& b) { return b.chest_half_width + b.clothing_mm; });
  print_sampled("chest half depth",
                [](const BodyShape& b) { return b.chest_half_depth + b.clothing_mm; });
  print_sampled("shoulder radius",
                [](const BodyShape& b) { return b.shoulder_radius + b.clothing_mm; });
  print_sampled("elbow radius", [](const BodyShape& b) { return b.elbow_radius + b.clothing_mm; });
  print_sampled("thigh radius", [](const BodyShape& b) { return b.thigh_radius + b.clothing_mm; });
  print_sampled("knee radius", [](const BodyShape& b) { return b.knee_radius + b.clothing_mm; });
  print_sampled("head half width", [](const BodyShape& b) { return b.head_half_width; });
  print_sampled("head drop", [](const BodyShape& b) { return b.head_drop_mm; });
  print_sampled("thigh inset", [](const BodyShape& b) { return b.thigh_inset_mm; });
  return 0;
}

int sheet(const std::string& path) {
  std::vector<formats::RgbImage> pictures;
  PictureOptions po;
  po.crop_width = 110;
  po.crop_height = 200;
  po.style = PictureStyle::Depth;
  CalibrationOptions o;
  const FloorCut no_cut{{0, 1, 0}, 1e9, 0};
  const char* stems[] = {"a01_s01_e01", "a05_s02_e02", "a13_s03_e01",
                         "a14_s04_e02", "a16_s07_e01", "a20_s08_e03"};
  for (const char* stem : stems) {
    const auto pairs = calibration_pairs({});
    for (const auto& p : pairs) {
      if (p.stem != stem) continue;
      RealFrameOptions ro;
      const auto frames = read_msr_frames(p, DepthCamera{}, ro);
      const LabelledFrame& real = frames[frames.size() / 2];
      RandomStream r(7);
      const LabelledFrame syn =
          render_person(o.body, real.joints, DepthCamera{}, o.sensor, no_cut, r);
      pictures.push_back(frame_picture(real, DepthCamera{}, po));
      pictures.push_back(frame_picture(syn, DepthCamera{}, po));
    }
  }
  formats::write_png(path, picture_sheet(pictures, 6));
  // Training frames whole, as the sensor frames them, depth and parts side by side.
  SyntheticRecipe recipe;
  recipe.frames = 12;
  recipe.poses.sampled = 3000;
  recipe.poses.performers = 2;
  recipe.body_count = 20;
  PictureOptions whole;
  whole.scale = 1;
  std::vector<formats::RgbImage> training;
  for (const LabelledFrame& f : render_training_frames(recipe)) {
    training.push_back(frame_picture(f, DepthCamera{}, whole));
  }
  const std::string second = path + ".training.png";
  formats::write_png(second, picture_sheet(training, 3));
  std::printf(
      "wrote %s (real | synthetic with the same skeleton, in pairs) and %s (training "
      "frames)\n",
      path.c_str(), second.c_str());
  return 0;
}

int speed(std::size_t frames) {
  SyntheticRecipe recipe;
  recipe.frames = frames;
  for (int threads : {1, 2}) {
    recipe.threads = threads;
    const auto t0 = Clock::now();
    const PoseSet poses = collect_poses(recipe.poses, recipe.seed);
    const double pose_s = std::chrono::duration<double>(Clock::now() - t0).count();
    const auto t1 = Clock::now();
    std::size_t pixels = 0, cut = 0;
    const SyntheticSummary s = for_each_training_frame(recipe, [&](std::size_t, LabelledFrame&& f) {
      for (auto z : f.depth_mm) pixels += z != 0;
      // Cut by the image's border: a person pixel on its first or last row or column.
      bool edge = false;
      for (int c = 0; c < f.width; ++c) {
        edge = edge || f.depth_mm[static_cast<std::size_t>(c)] ||
               f.depth_mm[static_cast<std::size_t>((f.height - 1) * f.width + c)];
      }
      for (int r = 0; r < f.height; ++r) {
        edge = edge || f.depth_mm[static_cast<std::size_t>(r * f.width)] ||
               f.depth_mm[static_cast<std::size_t>(r * f.width + f.width - 1)];
      }
      cut += edge;
    });
    const double all_s = std::chrono::duration<double>(Clock::now() - t1).count();
    std::printf(
        "%d thread(s): poses %.2f s (%zu candidates -> %zu kept: %zu performed, %zu "
        "sampled); %zu frames in %.2f s with the poses: %.2f ms a frame after the "
        "poses, %.0f person pixels a frame, label agreement %.4f\n",
        threads, pose_s, poses.candidates, poses.poses.size(), poses.from_performers, poses.sampled,
        frames, all_s, 1000 * (all_s - pose_s) / frames, static_cast<double>(pixels) / frames,
        s.agreement.fraction());
    if (threads == 2) {
      std::printf("frames cut by the image's border: %zu of %zu\n", cut, frames);
      std::printf("label agreement with adjoining parts %.4f\n", s.agreement.adjoining_fraction());
      print_agreement(s.agreement);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "";
  if (what == "figures") return figures(argc > 2 ? std::atoi(argv[2]) : 5);
  if (what == "sheet" && argc > 2) return sheet(argv[2]);
  if (what == "speed") return speed(argc > 2 ? static_cast<std::size_t>(std::atol(argv[2])) : 400);
  std::fprintf(stderr, "usage: measure_synthetic figures [STEP] | sheet PATH | speed [FRAMES]\n");
  return 2;
}

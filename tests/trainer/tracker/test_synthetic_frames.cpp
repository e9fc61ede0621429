// Synthetic training frames: the same recipe gives the same bytes (whatever the thread
// count), frames are person-only with a part on every person pixel and none elsewhere, the
// labels are the labelling rule's at the pixels' points and agree with the solids hit, and
// the pictures come out as PNGs of the right size.
#include <catch2/catch.hpp>

#include <filesystem>

#include "test_paths.h"
#include "tracker/picture/frame_picture.h"
#include "tracker/synthetic/training_frames.h"

using namespace puppet;
using namespace puppet::trainer::tracker;
using namespace puppet::trainer::tracker::synthetic;

namespace {

SyntheticRecipe small_recipe() {
  SyntheticRecipe r;
  r.frames = 40;
  r.poses.performers = 1;
  r.poses.sampled = 400;
  r.body_count = 12;
  r.seed = 77;
  return r;
}

bool same(const std::vector<LabelledFrame>& a, const std::vector<LabelledFrame>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].depth_mm != b[i].depth_mm || a[i].part != b[i].part || a[i].joints != b[i].joints ||
        a[i].source != b[i].source || a[i].subject != b[i].subject) {
      return false;
    }
  }
  return true;
}

}  // namespace

TEST_CASE("the same recipe gives the same frames on 1 and 2 threads; another seed, others") {
  SyntheticRecipe r = small_recipe();
  r.threads = 1;
  const std::vector<LabelledFrame> one = render_training_frames(r);
  r.threads = 2;
  SyntheticSummary summary;
  const std::vector<LabelledFrame> two = render_training_frames(r, {}, &summary);
  CHECK(same(one, two));
  CHECK(same(two, render_training_frames(r)));
  // One frame alone is that frame of the whole run.
  const PoseSet poses = collect_poses(r.poses, r.seed);
  const LabelledFrame alone = render_training_frame(r, poses, recipe_bodies(r), 33);
  CHECK(alone.depth_mm == two[33].depth_mm);
  CHECK(alone.part == two[33].part);
  r.seed = 78;
  CHECK_FALSE(same(two, render_training_frames(r)));
  CHECK(summary.poses.poses.size() == poses.poses.size());
}

TEST_CASE("frames are person-only, labelled by the rule at their pixels, with their joints") {
  SyntheticRecipe r = small_recipe();
  int progress_calls = 0;
  SyntheticSummary summary;
  const std::vector<LabelledFrame> frames = render_training_frames(
      r, [&](const trainer::Progress& p) { progress_calls += p.stage == "synthetic frames"; },
      &summary);
  CHECK(progress_calls >= 1);
  const DepthCamera camera;
  std::size_t pixels = 0, rule_agrees = 0, hips_seen = 0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const LabelledFrame& f = frames[k];
    CHECK(f.source == "synthetic#" + std::to_string(k));
    CHECK(f.subject >= 0);
    CHECK(f.subject < static_cast<int>(r.body_count));
    CHECK(f.confidence[0] == 1.0);
    for (std::size_t i = 0; i < f.depth_mm.size(); ++i) {
      CHECK((f.depth_mm[i] == 0) == (f.part[i] == kNoPart));
      if (!f.depth_mm[i]) continue;
      ++pixels;
      // Labelled at the exact surface point; the measured depth moves it by a disparity step
      // at most, which only changes the part near a boundary between parts.
      const formats::Vec3 p = camera.point_at(static_cast<double>(i % 320),
                                              static_cast<double>(i / 320), f.depth_mm[i]);
      rule_agrees += label_point(p, f.joints) == f.part[i];
    }
    const formats::Vec3& hip = f.joints[formats::kv1::HipCenter];
    hips_seen += camera.column_of(hip) >= 0 && camera.column_of(hip) < 320;
  }
  CHECK(pixels > frames.size() * 1000);
  CHECK(static_cast<double>(rule_agrees) / pixels > 0.95);
  CHECK(hips_seen == frames.size());
  // The labels agree with the solid each ray hit (figures in docs/tracker/synthetic.md).
  INFO("agreement " << summary.agreement.fraction() << ", with adjoining parts "
                    << summary.agreement.adjoining_fraction());
  CHECK(summary.agreement.fraction() > 0.85);
  CHECK(summary.agreement.adjoining_fraction() > 0.97);
}

TEST_CASE("pictures of frames: the panels side by side, a sheet of them, a PNG") {
  SyntheticRecipe r = small_recipe();
  r.frames = 3;
  const std::vector<LabelledFrame> frames = render_training_frames(r);
  PictureOptions o;
  const formats::RgbImage both = frame_picture(frames[0], DepthCamera{}, o);
  CHECK(both.width == 2 * 320 * 2 + 2);
  CHECK(both.height == 240 * 2);
  o.style = PictureStyle::Parts;
  o.crop_width = 100;
  o.crop_height = 150;
  o.scale = 3;
  const formats::RgbImage parts = frame_picture(frames[1], DepthCamera{}, o);
  CHECK(parts.width == 300);
  CHECK(parts.height == 450);
  // A part's colour shows (shaded) somewhere in the picture.
  bool coloured = false;
  for (std::size_t i = 0; i + 2 < parts.rgb.size(); i += 3) {
    coloured = coloured || parts.rgb[i] != parts.rgb[i + 1] || parts.rgb[i + 1] != parts.rgb[i + 2];
  }
  CHECK(coloured);
  const formats::RgbImage sheet = picture_sheet({both, parts, parts}, 2, 4);
  CHECK(sheet.width == 2 * both.width + 3 * 4);
  CHECK(sheet.height == 2 * both.height + 3 * 4);
  const std::string path = test::scratch_dir("synthetic_pictures") + "/frame.png";
  write_frame_picture(path, frames[2], DepthCamera{});
  const formats::RgbImage back = formats::read_png(path);
  CHECK(back.width == both.width);
  CHECK(back.height == both.height);
}

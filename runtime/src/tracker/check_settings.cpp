// The settings record: every field within the range the runtime's arithmetic and memory plan
// are made for (models/TRACKER-FORMAT.md, "settings"), and the fields that depend on others.
#include "tracker/tracker_opening.h"

namespace puppet::rt::tracker {
namespace {

// The focal length's range keeps every product of the split rule and the surface point
// inside its integer type: with f <= 2000 px and z >= 400 mm the scale is at most 5 px/mm
// (q16 327680), so 4000 mm probes stay below 2^31; with f >= 100 px a surface point's x and
// y stay within 25.6 m, and a vote within int16.
constexpr int32_t kMinFocalQ16 = 100 << 16;
constexpr int32_t kMaxFocalQ16 = 2000 << 16;

struct Range {
  uint16_t TrackerSettings::*field;
  const char* name;
  uint16_t min, max;
};

constexpr Range kRanges[] = {
    {&TrackerSettings::width, "width", kWidth, kWidth},
    {&TrackerSettings::height, "height", kHeight, kHeight},
    {&TrackerSettings::part_count, "part_count", 1, kMaxParts},
    {&TrackerSettings::joint_count, "joint_count", kJointCount, kJointCount},
    {&TrackerSettings::min_depth_mm, "min_depth_mm", 400, 7999},
    {&TrackerSettings::max_depth_mm, "max_depth_mm", 401, 8000},
    {&TrackerSettings::probe_far_mm, "probe_far_mm", 402, 0xFFFF},
    {&TrackerSettings::sample_pixels, "sample_pixels", 1, 16384},
    {&TrackerSettings::background_frames, "background_frames", 1, 600},
    {&TrackerSettings::background_margin_mm, "background_margin_mm", 1, 2000},
    {&TrackerSettings::floor_margin_mm, "floor_margin_mm", 0, 1000},
    {&TrackerSettings::min_person_pixels, "min_person_pixels", 1, 0xFFFF},
    {&TrackerSettings::join_depth_mm, "join_depth_mm", 1, 2000},
    {&TrackerSettings::lost_frames, "lost_frames", 0, 600},
    {&TrackerSettings::vote_capacity, "vote_capacity", 16, 4096},
    {&TrackerSettings::mean_shift_iterations, "mean_shift_iterations", 1, 32},
    {&TrackerSettings::tracked_q15, "tracked_q15", 0, 32768},
    {&TrackerSettings::inferred_q15, "inferred_q15", 0, 32768},
    {&TrackerSettings::smoothing_q15, "smoothing_q15", 1, 32768},
    {&TrackerSettings::bone_tolerance_q15, "bone_tolerance_q15", 1, 32768},
    {&TrackerSettings::max_tree_depth, "max_tree_depth", 1, kMaxTreeDepth},
    {&TrackerSettings::flags, "flags", 0, 0},
};

bool within(int32_t v, int32_t lo, int32_t hi) {
  return v >= lo && v <= hi;
}

}  // namespace

bool check_settings(Opening& o) {
  container::SectionBytes s;
  if (!o.require(kSectionSettings, 1, &s)) return false;
  const TrackerSettings& t = *reinterpret_cast<const TrackerSettings*>(s.data);
  for (const Range& r : kRanges) {
    const uint16_t v = t.*r.field;
    if (v < r.min || v > r.max) {
      o.refuse_in(kSectionSettings)
          .add(r.name)
          .add(" ")
          .add(uint32_t{v})
          .add(" outside ")
          .add(uint32_t{r.min})
          .add(" to ")
          .add(uint32_t{r.max});
      return false;
    }
  }
  if (t.reserved[0] != 0 || t.reserved[1] != 0) {
    o.refuse_in(kSectionSettings).add("a reserved word is not 0");
    return false;
  }
  if (t.min_depth_mm >= t.max_depth_mm || t.probe_far_mm <= t.max_depth_mm) {
    o.refuse_in(kSectionSettings)
        .add("the depths must grow: min_depth_mm ")
        .add(uint32_t{t.min_depth_mm})
        .add(" < max_depth_mm ")
        .add(uint32_t{t.max_depth_mm})
        .add(" < probe_far_mm ")
        .add(uint32_t{t.probe_far_mm});
    return false;
  }
  if (t.inferred_q15 > t.tracked_q15) {
    o.refuse_in(kSectionSettings)
        .add("inferred_q15 ")
        .add(uint32_t{t.inferred_q15})
        .add(" above tracked_q15 ")
        .add(uint32_t{t.tracked_q15});
    return false;
  }
  if (!within(t.focal_q16, kMinFocalQ16, kMaxFocalQ16) ||
      !within(t.center_x_q16, 0, int32_t{kWidth} << 16) ||
      !within(t.center_y_q16, 0, int32_t{kHeight} << 16)) {
    o.refuse_in(kSectionSettings)
        .add("the intrinsics (focal_q16 ")
        .add_signed(t.focal_q16)
        .add(", centre ")
        .add_signed(t.center_x_q16)
        .add(", ")
        .add_signed(t.center_y_q16)
        .add(") are outside 100 to 2000 px and the image");
    return false;
  }
  o.view.settings = &t;
  return true;
}

}  // namespace puppet::rt::tracker

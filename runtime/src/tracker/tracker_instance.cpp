#include "tracker/tracker_instance.h"

#include <string.h>

namespace puppet::rt::tracker {
namespace {

constexpr uint32_t kPixels = uint32_t{kWidth} * kHeight;

template <typename T>
T* at(uint8_t* base, uint32_t offset) {
  return reinterpret_cast<T*>(base + offset);
}

}  // namespace

puppet_tracker* tracker_from(puppet_tracker* pointer) {
  return pointer && pointer->tag == kTrackerTag ? pointer : nullptr;
}

const puppet_tracker* tracker_from(const puppet_tracker* pointer) {
  return pointer && pointer->tag == kTrackerTag ? pointer : nullptr;
}

void place_tracker_arrays(puppet_tracker* t, uint8_t* base) {
  const TrackerLayout& w = t->layout;
  t->depth[0] = at<uint16_t>(base, w.depth[0]);
  t->depth[1] = at<uint16_t>(base, w.depth[1]);
  t->background = at<uint16_t>(base, w.background);
  t->age = at<uint8_t>(base, w.age);
  t->mask = at<uint8_t>(base, w.mask);
  t->sample_pixel = at<uint32_t>(base, w.sample_pixel);
  t->sample_part = at<uint8_t>(base, w.sample_part);
  t->person_depth = at<uint16_t>(base, w.person_depth);
  t->raw_keys = at<uint16_t>(base, w.raw_keys);
  t->cell_depth = at<uint16_t>(base, w.cell_depth);
  t->cell_flags = at<uint8_t>(base, w.cell_flags);
  t->cell_parent = at<uint16_t>(base, w.cell_parent);
  t->cell_size = at<uint16_t>(base, w.cell_size);
  t->candidates = at<Candidate>(base, w.candidates);
  t->votes = at<Vote>(base, w.votes);
  t->nearby = at<Vote>(base, w.nearby);
  t->floor_points = at<Vec3Mm>(base, w.floor_points);
}

void reset_tracker(puppet_tracker* t) {
  // Zero depth everywhere: no reading, so the first frame's stability test fails and the
  // background starts from nothing.
  memset(t->depth[0], 0, 2 * kPixels);
  memset(t->depth[1], 0, 2 * kPixels);
  memset(t->background, 0, 2 * kPixels);
  memset(t->age, 0, kPixels);
  memset(t->mask, 0, kPixels);
  // The person step rewrites only the cells it looks at and relies on the rest being far.
  for (uint32_t i = 0; i < kPixels; ++i) t->person_depth[i] = t->file.settings->probe_far_mm;
  t->frames = 0;
  t->current = 0;
  t->background_frames = 0;
  t->floor = FloorPlane{};
  t->box = CellBox{};
  t->person = PersonState{};
  t->skeleton = SkeletonState{};
  t->found = PersonResult{};
  t->sampled = 0;
  t->stride = 0;
  t->swapped = false;
  for (uint32_t j = 0; j < kJointCount; ++j) {
    t->lists[j] = VoteList{};
    t->modes[j] = JointMode{};
  }
}

}  // namespace puppet::rt::tracker

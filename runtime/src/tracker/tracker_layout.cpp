#include "tracker/tracker_layout.h"

#include "jobs/workspace_planner.h"
#include "tracker/floor_plane.h"
#include "tracker/person_job.h"
#include "tracker/tracker_format.h"
#include "tracker/tracker_instance.h"
#include "tracker/votes.h"

namespace puppet::rt::tracker {
namespace {

// sample_pixels <= 16384 and vote_capacity <= 4096 (the settings' check) keep the total
// near 2 MiB, far inside uint32.
using Planner = WorkspacePlanner;

constexpr uint32_t kPixels = uint32_t{kWidth} * kHeight;

}  // namespace

TrackerLayout plan_tracker_workspace(const TrackerView& file) {
  const TrackerSettings& s = *file.settings;
  Planner p;
  TrackerLayout w;
  w.tracker = p.take(sizeof(puppet_tracker));
  w.depth[0] = p.take(2 * kPixels);
  w.depth[1] = p.take(2 * kPixels);
  w.background = p.take(2 * kPixels);
  w.age = p.take(kPixels);
  w.mask = p.take(kPixels);
  w.sample_pixel = p.take(4u * s.sample_pixels);
  w.sample_part = p.take(s.sample_pixels);
  w.person_depth = p.take(2 * kPixels);
  w.shared = p.next;
  // The depth input is done with its keys before the foreground step writes the cells.
  w.raw_keys = p.take(2 * (kRawValues + 1));
  const uint32_t keys_end = p.next;
  p.next = w.shared;
  w.cell_depth = p.take(2 * kCells);
  w.cell_flags = p.take(kCells);
  w.cell_parent = p.take(2 * kCells);
  w.cell_size = p.take(2 * kCells);
  w.candidates = p.take(sizeof(Candidate) * kMaxCandidates);
  // The floor fit runs after the foreground step has written the cells of the same frame.
  w.floor_points = p.take(static_cast<uint32_t>(sizeof(Vec3Mm)) * kFloorPoints);
  const uint32_t cells_end = p.next;
  p.next = w.shared;
  w.votes = p.take(static_cast<uint32_t>(sizeof(Vote)) * kJointCount * s.vote_capacity);
  w.nearby = p.take(static_cast<uint32_t>(sizeof(Vote)) * 2 * s.vote_capacity);
  const uint32_t votes_end = p.next > cells_end ? p.next : cells_end;
  w.total = votes_end > keys_end ? votes_end : keys_end;
  return w;
}

}  // namespace puppet::rt::tracker

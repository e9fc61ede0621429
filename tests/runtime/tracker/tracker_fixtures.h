// What the tracker's tests share: trackers made with the trainer's writer (a hand-built one
// whose single tree can be followed by hand, and forests of a chosen shape), depth scenes
// drawn in millimetres (boxes as people, a floor and a wall), and a tracker run on a
// workspace of exactly the size it asks for.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "puppet/tracker.h"
#include "tiny_model.h"
#include "tracker/export/tracker_defaults.h"
#include "tracker/export/tracker_file.h"
#include "tracker/kinect_skeleton.h"
#include "tracker/mean_shift_job.h"
#include "tracker/skeleton_job.h"

namespace puppet::test::tracker {

namespace rtk = rt::tracker;
using trainer::tracker::TrackerContents;

// The file's bytes on an 8-byte boundary, of exactly their size (a sanitizer sees any read
// past the end).
ModelBytes bytes_of(const TrackerContents& contents);

// A split node (u, v in mm, the threshold, the right child's index in the tree) and a leaf
// node (its leaf's index in the tree), as tracker_format.h lays them out.
rtk::TreeNode split(int16_t u_col, int16_t u_row, int16_t v_col, int16_t v_row, int16_t threshold,
                    std::uint32_t next);
rtk::TreeNode leaf(std::uint32_t index);

// The defaults (trainer::tracker::default_tracker_contents) with settings for small tests
// (5 background frames, people from 100 pixels, 3 lost frames, bandwidth 200 mm for every
// joint) and one tree of three nodes:
//
//   node 0: u = (0, -150) mm, v = (0, 0), threshold 1000: the pixel 150 mm above is off the
//           person (it reads probe_far_mm) -> right (node 2), else left (node 1)
//   node 1: leaf 0, part 0: votes HipCenter at (0, 0, +60) mm, weight 100
//   node 2: leaf 1, part 1: votes ShoulderCenter at (0, -50, +60), weight 50, and Head at
//           (0, +50, +60), weight 200
//
// so a person's top band (150 mm) votes for the head and shoulder centre, the rest for the
// hip centre.
TrackerContents hand_tracker();

// `trees` trees, each complete to `depth` nodes on every path, with random probes within
// +-`probe_mm`, thresholds within +-300 mm, and every leaf voting for `votes_per_leaf`
// random joints with random offsets (seeded, so the same forest every run).
TrackerContents random_forest(int trees, int depth, int votes_per_leaf, int probe_mm,
                              std::uint64_t seed);

// A comb: a tree whose every split's left child is the next split, `depth` nodes on its
// longest path (depth - 1 splits, depth leaves), in preorder.
void comb_tree(int depth, TrackerContents* c);

constexpr int kWidth = 320, kHeight = 240;

// The image of `pixels` as the tracker takes it.
puppet_depth_image depth_image(const std::uint16_t* pixels, int width, int height,
                               std::uint8_t format, std::uint16_t flags);

// A depth image in millimetres (0: no reading), 320 x 240 unless made larger.
struct Scene {
  int width = kWidth, height = kHeight;
  std::vector<std::uint16_t> mm = std::vector<std::uint16_t>(kWidth * kHeight, 0);

  // Columns c0..c1, rows r0..r1 (inclusive, clipped) at depth z.
  void box(int c0, int r0, int c1, int r1, std::uint16_t z);
  std::uint16_t at(int col, int row) const { return mm[row * width + col]; }
  puppet_depth_image image(std::uint16_t flags = 0) const;
};

// Frames [from, from + count) of an MSR Action3D depth map (clipped to the sequence), in
// millimetres as formats reads them (5 mm per count, the recipes' mm_per_count): with
// PUPPET_DEPTH_BACKGROUND_REMOVED, as the dataset has cut the background.
std::vector<Scene> msr_scenes(const std::string& path, int from, int count);

// A 320 x 240 scene as the Kinect v1's driver delivers it: 640 x 480 raw 11-bit disparity, each
// working pixel a 2 x 2 block of the raw value whose entry in `table` (2048 entries, a tracker
// file's nominal one) is nearest its depth; 2047 (no reading) where it has none.
struct RawScene {
  std::vector<std::uint16_t> raw;
  // PUPPET_DEPTH_RAW11 with no table of its own: the tracker reads it through its file's.
  puppet_depth_image image(std::uint16_t flags = 0) const;
};
RawScene raw11_doubled(const Scene& s, const std::uint16_t* table);

// A room as a Kinect 1 m above a flat floor, looking level, sees it: the floor, and a wall
// at `wall_mm` (the depth of each pixel is where its ray meets the nearer of the two).
Scene room(int camera_height_mm = 1000, int wall_mm = 3500);
// The row where the floor at depth z meets the image (camera camera_height_mm up).
int floor_row(int z_mm, int camera_height_mm = 1000);
// A person as a box standing on the floor: columns c0..c1, `height_mm` tall, at depth z.
void stand(Scene* s, int c0, int c1, std::uint16_t z, int height_mm = 1700,
           int camera_height_mm = 1000);

// A tracker on a workspace of exactly puppet_tracker_workspace_size bytes.
class TrackerRun {
 public:
  explicit TrackerRun(const ModelBytes& file);
  puppet_user_frame step(const puppet_depth_image& image);  // requires PUPPET_OK
  puppet_tracker_trace trace() const;
  puppet_tracker* tracker() { return tracker_; }
  const ModelBytes& workspace() const { return workspace_; }

 private:
  ModelBytes file_;
  ModelBytes workspace_;
  puppet_tracker* tracker_ = nullptr;
};

// The skeleton step alone over frames of modes made by hand, with the default settings and
// joints.
struct Skeleton {
  rtk::TrackerSettings settings = trainer::tracker::default_tracker_settings();
  std::vector<rtk::TrackerJoint> joints = trainer::tracker::default_tracker_joints();
  rtk::SkeletonState state{};
  bool swapped = false;

  puppet_user_frame step(const rtk::JointMode* modes);  // requires the job to run
};

// Vote lists laid by hand and mean shift over them, with the default joints (bandwidth 65 mm
// on the limbs; the knees, ankles and feet by the chain) unless a test changes them.
struct VoteLists {
  explicit VoteLists(std::uint32_t capacity = 64);
  std::uint32_t capacity;
  std::vector<rtk::Vote> votes;
  std::vector<rtk::Vote> nearby;  // mean shift's scratch
  rtk::VoteList lists[20] = {};
  std::vector<rtk::TrackerJoint> joints = trainer::tracker::default_tracker_joints();
  rtk::JointMode modes[20];

  // `n` votes of weight w at (x, y, z) after joint j's last.
  void add(int j, int n, int x, int y, int z, std::uint32_t w);
  void run(const rt::Vec3Mm* hints = nullptr, std::uint32_t hinted = 0);  // requires it to run
};

// FNV-1a 64 over every output bit of a step, continuing from `hash`: the user frame (each
// joint's position and tracking state, user_present) and the trace (the working image, the
// mask, the person's and the samples' counts and the grid's stride, each sample's pixel and
// part, mean shift's joints and their confidences, person_found, swapped). Numbers go in as
// their little-endian bytes, so a fingerprint is the same on every target.
constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ull;
std::uint64_t fingerprint_step(const puppet_user_frame& user, const puppet_tracker_trace& trace,
                               std::uint64_t hash = kFnvOffset);

// The mask value at (col, row) of the last step.
int mask_at(const puppet_tracker_trace& t, int col, int row);

}  // namespace puppet::test::tracker

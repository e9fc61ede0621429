// The tracker recipe (docs/formats/tracker-recipe.md): which data a tracker learns from
// (real depth with reference skeletons, synthetic renders and what poses them), how the
// forest grows, what the runtime does with it, the file's byte budget and the seed. The same
// recipe and seed give the same tracker file. `puppet-train tracker fit RECIPE -o TRACKER`
// reads it; models/tracker/kinect-v1.toml is the default tracker's.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "project/project.h"

namespace puppet::formats {

struct RecipeRange {
  double min = 0, max = 0;
};

struct TrackerRecipe {
  std::string name;  // shown by `puppet-run check` and stored nowhere else
  std::uint64_t seed = 1;
  int threads = 0;                       // 0: every core
  std::uint64_t budget_bytes = 8000000;  // the tracker file may not be larger

  struct Camera {
    double focal_px = 285.63;  // at 320 x 240
    double center_x = 160, center_y = 120;
  } camera;

  // [real]: MSR Action3D-style depth maps with their reference skeletons.
  struct Real {
    bool present = false;
    ProjectPath depth, skeletons;        // folders
    std::vector<int> subjects;           // empty: all
    int frame_step = 2;                  // every n-th frame
    std::optional<double> mm_per_count;  // nullopt: measured against the skeletons
    bool mirror = true;                  // each frame's mirror image too
  } real;

  // [synthetic]: renders of sampled bodies.
  struct Synthetic {
    bool present = false;
    std::size_t frames = 0;
    bool performers = true;            // the project's own sample performers pose them
    bool sampled_poses = true;         // poses sampled within joint limits
    std::vector<ProjectPath> motions;  // recordings, datasets, BVH that pose them too
    RecipeRange distance_mm{1000, 4000};
    RecipeRange height_mm{1000, 2000};
    bool noise = true;   // the sensor's quantisation, noise, edge dropouts and holes
    bool mirror = true;  // each frame's mirror image too
  } synthetic;

  struct Sampling {
    int pixels_per_part = 40;
    int pixels_per_frame = 600;
  } sampling;

  struct Forest {
    int trees = 3;
    int max_depth = 20;
    int min_samples_split = 40;
    int min_samples_leaf = 10;
    int candidates = 200;
    int thresholds = 24;
    int subset = 3000;
    int max_offset_mm = 900;
    double zero_v_share = 0.35;
    double bag_share = 1.0;
  } forest;

  struct Votes {
    double radius_torso_mm = 400;  // HipCenter, Spine, ShoulderCenter
    double radius_head_mm = 300;
    double radius_limb_mm = 150;
    double bandwidth_mm = 60;  // mean shift over a leaf's offsets
    double min_weight = 0.05;
    int max_per_leaf = 8;
    // Only the pixels of the parts near a joint (its bones, its side) learn to vote for it.
    // Off: measured no better (docs/formats/tracker-recipe.md).
    bool from_own_parts = false;
  } votes;

  // [runtime]: what goes into the file's settings for the runtime.
  struct Runtime {
    int sample_pixels = 1024;
    int vote_capacity = 512;
    int mean_shift_iterations = 8;
    // Mean shift's kernel radius at run time, every joint; 0: each joint's own default
    // (80 mm for the trunk and head, 65 mm for the limbs).
    double bandwidth_mm = 0;
    // The runtime's defaults (trainer/src/tracker/export/tracker_defaults.cpp says why each).
    int background_frames = 30;
    int background_margin_mm = 120;
    int floor_margin_mm = 80;
    int min_person_pixels = 1500;
    int join_depth_mm = 100;
    int lost_frames = 15;
    double tracked_confidence = 0.40;
    double inferred_confidence = 0.15;
    double smoothing = 0.5;        // the weight of a new measurement for a still joint
    double bone_tolerance = 0.25;  // relative
    // Knees, ankles and feet placed from both legs' votes, the sides by the hips
    // (kJointSidesByChain, docs/runtime/tracker.md "Votes and mean shift").
    bool legs_by_chain = true;
    // Elbows, wrists and hands sought within their parents' reach (kJointWithinReach).
    bool arms_within_reach = true;
  } runtime;
};

// Throws FormatError (file, line, key) on a syntax error, an unknown key, a value of the
// wrong type or range.
TrackerRecipe parse_tracker_recipe(std::string_view text, const std::string& file_for_errors,
                                   const std::string& base_dir);
TrackerRecipe read_tracker_recipe(const std::string& path);

}  // namespace puppet::formats

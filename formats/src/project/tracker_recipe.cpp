#include "project/tracker_recipe.h"

#include <filesystem>

#include "core/files.h"
#include "project/toml_schema.h"

namespace puppet::formats {
namespace {

class RecipeReader : TomlSchema {
 public:
  using TomlSchema::TomlSchema;

  TrackerRecipe read(std::string_view text) const {
    const toml::table root = parse(text);
    const Section top{root, ""};
    check_keys(top, {"format", "version", "name", "seed", "threads", "budget_bytes", "camera",
                     "real", "synthetic", "sampling", "forest", "votes", "runtime"});
    const std::string format = req_string(top, "format");
    if (format != "puppet-tracker-recipe") {
      fail(toml_line(*get(top, "format")), "format",
           "expected \"puppet-tracker-recipe\", found " + shown(format) + ": not a tracker recipe");
    }
    const long long version = opt_integer(top, "version", 1, 1000).value_or(0);
    if (version != 1) {
      fail(get(top, "version") ? toml_line(*get(top, "version")) : 1, "version",
           version == 0 ? "required key is missing"
                        : "recipe version " + std::to_string(version) +
                              "; this puppet-train reads version 1");
    }
    TrackerRecipe r;
    r.name = opt_string(top, "name").value_or("");
    r.seed = static_cast<std::uint64_t>(opt_integer(top, "seed", 0, kMaxTomlCount).value_or(1));
    r.threads = static_cast<int>(opt_integer(top, "threads", 0, 256).value_or(0));
    r.budget_bytes = static_cast<std::uint64_t>(
        opt_integer(top, "budget_bytes", 1024, 16 * 1024 * 1024).value_or(8000000));
    if (const toml::table* t = opt_table(top, "camera")) read_camera({*t, "camera"}, r.camera);
    if (const toml::table* t = opt_table(top, "real")) read_real({*t, "real"}, r.real);
    if (const toml::table* t = opt_table(top, "synthetic")) {
      read_synthetic({*t, "synthetic"}, r.synthetic);
    }
    if (!r.real.present && !r.synthetic.present) {
      fail(1, "", "the recipe names no training data: give [real], [synthetic] or both");
    }
    if (const toml::table* t = opt_table(top, "sampling"))
      read_sampling({*t, "sampling"}, r.sampling);
    if (const toml::table* t = opt_table(top, "forest")) read_forest({*t, "forest"}, r.forest);
    if (const toml::table* t = opt_table(top, "votes")) read_votes({*t, "votes"}, r.votes);
    if (const toml::table* t = opt_table(top, "runtime")) read_runtime({*t, "runtime"}, r.runtime);
    return r;
  }

 private:
  int integer(const Section& s, std::string_view k, long long min, long long max,
              int fallback) const {
    return static_cast<int>(opt_integer(s, k, min, max).value_or(fallback));
  }
  double number(const Section& s, std::string_view k, double min, double max,
                double fallback) const {
    const std::optional<double> v = opt_number(s, k, Bound::NonNegative);
    if (!v) return fallback;
    if (*v < min || *v > max) {
      fail(toml_line(*get(s, k)), s.key(k),
           "must lie in [" + std::to_string(min) + ", " + std::to_string(max) + "], found " +
               std::to_string(*v));
    }
    return *v;
  }
  RecipeRange range(const Section& s, std::string_view k, double min, double max,
                    RecipeRange fallback) const {
    const toml::node* n = get(s, k);
    if (!n) return fallback;
    const toml::array* a = n->as_array();
    if (!a || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number()) {
      fail(toml_line(*n), s.key(k), "expected [min, max], two numbers");
    }
    const double lo = (*a)[0].value<double>().value_or(0), hi = (*a)[1].value<double>().value_or(0);
    if (!(lo >= min && hi <= max && lo <= hi)) {
      fail(toml_line(*n), s.key(k),
           "expected min <= max within [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    }
    return {lo, hi};
  }
  ProjectPath folder(const Section& s, std::string_view k) const {
    const std::string written = req_string(s, k);
    return make_path(written, s.key(k), toml_line(*get(s, k)));
  }

  void read_camera(const Section& s, TrackerRecipe::Camera& c) const {
    check_keys(s, {"focal_px", "center"});
    c.focal_px = number(s, "focal_px", 100, 1000, c.focal_px);
    const RecipeRange centre = range(s, "center", 0, 320, {c.center_x, c.center_y});
    c.center_x = centre.min, c.center_y = centre.max;
  }
  void read_real(const Section& s, TrackerRecipe::Real& r) const {
    check_keys(s, {"depth", "skeletons", "subjects", "frame_step", "mm_per_count", "mirror"});
    r.present = true;
    r.depth = folder(s, "depth");
    r.skeletons = folder(s, "skeletons");
    for (long long v : integer_array(s, "subjects", 0, 999))
      r.subjects.push_back(static_cast<int>(v));
    r.frame_step = integer(s, "frame_step", 1, 1000, r.frame_step);
    r.mirror = opt_bool(s, "mirror").value_or(r.mirror);
    if (const toml::node* n = get(s, "mm_per_count")) {
      if (n->is_string()) {
        if (n->as_string()->get() != "fit") {
          fail(toml_line(*n), s.key("mm_per_count"), "expected a number or \"fit\"");
        }
      } else {
        r.mm_per_count = number(s, "mm_per_count", 0.1, 100, 5);
      }
    }
  }
  void read_synthetic(const Section& s, TrackerRecipe::Synthetic& y) const {
    check_keys(s, {"frames", "performers", "sampled_poses", "motions", "distance_mm", "height_mm",
                   "noise", "mirror"});
    y.present = true;
    y.frames = static_cast<std::size_t>(opt_integer(s, "frames", 1, 10000000).value_or(1000));
    y.performers = opt_bool(s, "performers").value_or(y.performers);
    y.sampled_poses = opt_bool(s, "sampled_poses").value_or(y.sampled_poses);
    const std::vector<std::string> motions = string_array(s, "motions");
    for (std::size_t i = 0; i < motions.size(); ++i) {
      y.motions.push_back(make_path(motions[i], s.key("motions") + "[" + std::to_string(i) + "]",
                                    toml_line(*get(s, "motions"))));
    }
    if (!y.performers && !y.sampled_poses && y.motions.empty()) {
      fail(s.line(), s.path, "nothing poses the bodies: set performers, sampled_poses or motions");
    }
    y.distance_mm = range(s, "distance_mm", 500, 8000, y.distance_mm);
    y.height_mm = range(s, "height_mm", 500, 2500, y.height_mm);
    y.noise = opt_bool(s, "noise").value_or(y.noise);
    y.mirror = opt_bool(s, "mirror").value_or(y.mirror);
  }
  void read_sampling(const Section& s, TrackerRecipe::Sampling& p) const {
    check_keys(s, {"pixels_per_part", "pixels_per_frame"});
    p.pixels_per_part = integer(s, "pixels_per_part", 1, 100000, p.pixels_per_part);
    p.pixels_per_frame = integer(s, "pixels_per_frame", 1, 76800, p.pixels_per_frame);
  }
  void read_forest(const Section& s, TrackerRecipe::Forest& f) const {
    check_keys(s, {"trees", "max_depth", "min_samples_split", "min_samples_leaf", "candidates",
                   "thresholds", "subset", "max_offset_mm", "zero_v_share", "bag_share"});
    f.trees = integer(s, "trees", 1, 8, f.trees);
    f.max_depth = integer(s, "max_depth", 1, 32, f.max_depth);
    f.min_samples_split = integer(s, "min_samples_split", 2, 1000000, f.min_samples_split);
    f.min_samples_leaf = integer(s, "min_samples_leaf", 1, 1000000, f.min_samples_leaf);
    f.candidates = integer(s, "candidates", 1, 100000, f.candidates);
    f.thresholds = integer(s, "thresholds", 1, 1000, f.thresholds);
    f.subset = integer(s, "subset", 10, 100000000, f.subset);
    f.max_offset_mm = integer(s, "max_offset_mm", 1, 4000, f.max_offset_mm);
    f.zero_v_share = number(s, "zero_v_share", 0, 1, f.zero_v_share);
    f.bag_share = number(s, "bag_share", 0.01, 1, f.bag_share);
  }
  void read_votes(const Section& s, TrackerRecipe::Votes& v) const {
    check_keys(s, {"radius_torso_mm", "radius_head_mm", "radius_limb_mm", "bandwidth_mm",
                   "min_weight", "max_per_leaf", "from_own_parts"});
    v.radius_torso_mm = number(s, "radius_torso_mm", 10, 2000, v.radius_torso_mm);
    v.radius_head_mm = number(s, "radius_head_mm", 10, 2000, v.radius_head_mm);
    v.radius_limb_mm = number(s, "radius_limb_mm", 10, 2000, v.radius_limb_mm);
    v.bandwidth_mm = number(s, "bandwidth_mm", 1, 1000, v.bandwidth_mm);
    v.min_weight = number(s, "min_weight", 0, 1, v.min_weight);
    v.max_per_leaf = integer(s, "max_per_leaf", 1, 20, v.max_per_leaf);
    v.from_own_parts = opt_bool(s, "from_own_parts").value_or(v.from_own_parts);
  }
  void read_runtime(const Section& s, TrackerRecipe::Runtime& t) const {
    check_keys(s,
               {"sample_pixels", "vote_capacity", "mean_shift_iterations", "bandwidth_mm",
                "background_frames", "background_margin_mm", "floor_margin_mm", "min_person_pixels",
                "join_depth_mm", "lost_frames", "tracked_confidence", "inferred_confidence",
                "smoothing", "bone_tolerance", "legs_by_chain", "arms_within_reach"});
    t.sample_pixels = integer(s, "sample_pixels", 1, 16384, t.sample_pixels);
    t.vote_capacity = integer(s, "vote_capacity", 16, 4096, t.vote_capacity);
    t.mean_shift_iterations = integer(s, "mean_shift_iterations", 1, 32, t.mean_shift_iterations);
    t.bandwidth_mm =
        number(s, "bandwidth_mm", 10, 1000, t.bandwidth_mm);  // absent: 0, the defaults
    t.background_frames = integer(s, "background_frames", 1, 600, t.background_frames);
    t.background_margin_mm = integer(s, "background_margin_mm", 1, 2000, t.background_margin_mm);
    t.floor_margin_mm = integer(s, "floor_margin_mm", 0, 500, t.floor_margin_mm);
    t.min_person_pixels = integer(s, "min_person_pixels", 1, 76800, t.min_person_pixels);
    t.join_depth_mm = integer(s, "join_depth_mm", 1, 2000, t.join_depth_mm);
    t.lost_frames = integer(s, "lost_frames", 0, 10000, t.lost_frames);
    t.tracked_confidence = number(s, "tracked_confidence", 0, 1, t.tracked_confidence);
    t.inferred_confidence = number(s, "inferred_confidence", 0, 1, t.inferred_confidence);
    if (t.inferred_confidence > t.tracked_confidence) {
      const toml::node* n = get(s, "inferred_confidence");
      if (!n) n = get(s, "tracked_confidence");
      fail(n ? toml_line(*n) : s.line(), s.key("inferred_confidence"),
           "must not exceed tracked_confidence");
    }
    t.smoothing = number(s, "smoothing", 0.01, 1, t.smoothing);
    t.bone_tolerance = number(s, "bone_tolerance", 0.01, 1, t.bone_tolerance);
    t.legs_by_chain = opt_bool(s, "legs_by_chain").value_or(t.legs_by_chain);
    t.arms_within_reach = opt_bool(s, "arms_within_reach").value_or(t.arms_within_reach);
  }
};

}  // namespace

TrackerRecipe parse_tracker_recipe(std::string_view text, const std::string& file_for_errors,
                                   const std::string& base_dir) {
  return RecipeReader(file_for_errors, base_dir).read(text);
}

TrackerRecipe read_tracker_recipe(const std::string& path) {
  return parse_tracker_recipe(read_file(path), path,
                              std::filesystem::path(path).parent_path().string());
}

}  // namespace puppet::formats

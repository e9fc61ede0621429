#include "tracker/synthetic/training_frames.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "tracker/synthetic/posing.h"

namespace puppet::trainer::tracker::synthetic {
namespace {

constexpr std::uint64_t kBodyStream = 0x626f6479;   // "body"
constexpr std::uint64_t kOrderStream = 0x6f726472;  // "ordr"
constexpr std::uint64_t kFrameStream = 0x6672616d;  // "fram"
constexpr std::uint64_t kNoiseStream = 0x6e6f6973;  // "nois"

SinCos degrees(double d) {
  return portable_sin_cos(d * (formats::kPi / 180.0));
}

// The poses of passes [first, first + passes) through the set, each pass a fresh shuffle.
std::vector<std::uint32_t> pose_order(std::uint64_t seed, std::size_t poses, std::size_t first,
                                      std::size_t passes) {
  std::vector<std::uint32_t> order;
  order.reserve(poses * passes);
  for (std::size_t pass = first; pass < first + passes; ++pass) {
    RandomStream r = RandomStream::stream(seed, kOrderStream, pass);
    const std::size_t start = order.size();
    for (std::size_t i = 0; i < poses; ++i) order.push_back(static_cast<std::uint32_t>(i));
    for (std::size_t i = poses; i > 1; --i) {  // Fisher-Yates
      std::swap(order[start + i - 1], order[start + r.below(static_cast<std::uint32_t>(i))]);
    }
  }
  return order;
}

// The sensor aimed at the person's middle (`middle_mm` above the floor, `distance_mm` ahead),
// off by `error`, within the motor's reach.
SinCos aimed_pitch(double sensor_height_mm, double middle_mm, double distance_mm, SinCos error) {
  const double down = sensor_height_mm - middle_mm;
  const double r = std::sqrt(down * down + distance_mm * distance_mm);
  const SinCos aim{down / r, distance_mm / r};
  SinCos p{aim.sin * error.cos + aim.cos * error.sin, aim.cos * error.cos - aim.sin * error.sin};
  const SinCos limit = degrees(27);
  if (std::fabs(p.sin) > limit.sin) p = {p.sin > 0 ? limit.sin : -limit.sin, limit.cos};
  return p;
}

FramePlan plan_with_pose(const SyntheticRecipe& recipe, const PoseSet& poses,
                         const std::vector<BodyShape>& bodies, std::size_t pose,
                         std::size_t index) {
  RandomStream r = RandomStream::stream(recipe.seed, kFrameStream, index);
  const PlacementRanges& p = recipe.placement;
  FramePlan s;
  s.pose = pose;
  s.body = r.below(static_cast<std::uint32_t>(bodies.size()));
  s.placement.yaw = degrees(p.yaw_deg.sample(r));
  s.placement.distance_mm = p.distance_mm.sample(r);
  const double half_width = std::max(0.0, recipe.camera.center_x - p.margin_px);
  const double reach = s.placement.distance_mm * half_width / recipe.camera.focal_px;
  s.placement.lateral_mm = r.uniform(-reach, reach);
  s.placement.sensor.height_mm = p.sensor_height_mm.sample(r);
  const BodyShape& body = bodies[s.body];
  s.placement.sensor.pitch =
      aimed_pitch(s.placement.sensor.height_mm, 0.55 * body.height_mm, s.placement.distance_mm,
                  degrees(p.aim_error_deg.sample(r)));
  s.floor_cut_mm = p.floor_cut_mm.sample(r);
  s.sensor = sample_sensor(recipe.sensor, r);
  s.joints = place(retarget(poses.poses[pose], body.bone_mm), body, s.placement);
  return s;
}

LabelledFrame render_plan(const SyntheticRecipe& recipe, const std::vector<BodyShape>& bodies,
                          const FramePlan& plan, std::size_t index, LabelAgreement* agreement) {
  const SensorPose& sensor = plan.placement.sensor;
  const FloorCut cut{sensor.floor_normal(), sensor.floor_offset_mm(), plan.floor_cut_mm};
  RandomStream noise = RandomStream::stream(recipe.seed, kNoiseStream, index);
  LabelledFrame f = render_person(bodies[plan.body], plan.joints, recipe.camera, plan.sensor, cut,
                                  noise, agreement);
  f.source = "synthetic#" + std::to_string(index);
  f.subject = static_cast<int>(plan.body);
  return f;
}

std::size_t passes_for(std::size_t frames, std::size_t poses) {
  return poses ? (frames + poses - 1) / poses : 0;
}

void check(const SyntheticRecipe& recipe, const PoseSet& poses) {
  if (poses.poses.empty())
    throw std::invalid_argument("synthetic frames: the recipe gives no poses");
  if (recipe.body_count == 0)
    throw std::invalid_argument("synthetic frames: the recipe asks for no bodies");
}

}  // namespace

SensorSettings sample_sensor(const SensorRanges& ranges, RandomStream& random) {
  SensorSettings s = ranges.base;
  s.noise_scale = ranges.noise_scale.sample(random);
  s.jitter_px = ranges.jitter_px.sample(random);
  s.bleed_px = ranges.bleed_px.sample(random);
  s.edge_dropout = ranges.edge_dropout.sample(random);
  s.shadows = random.chance(ranges.shadows);
  s.holes_per_frame = ranges.holes_per_frame.sample(random);
  return s;
}

std::vector<BodyShape> recipe_bodies(const SyntheticRecipe& recipe) {
  std::vector<BodyShape> bodies;
  for (std::size_t b = 0; b < recipe.body_count; ++b) {
    RandomStream r = RandomStream::stream(recipe.seed, kBodyStream, b);
    bodies.push_back(sample_body(recipe.bodies, r));
  }
  return bodies;
}

FramePlan plan_frame(const SyntheticRecipe& recipe, const PoseSet& poses,
                     const std::vector<BodyShape>& bodies, std::size_t index) {
  check(recipe, poses);
  const std::size_t n = poses.poses.size();
  const std::vector<std::uint32_t> pass = pose_order(recipe.seed, n, index / n, 1);
  return plan_with_pose(recipe, poses, bodies, pass[index % n], index);
}

LabelledFrame render_training_frame(const SyntheticRecipe& recipe, const PoseSet& poses,
                                    const std::vector<BodyShape>& bodies, std::size_t index,
                                    LabelAgreement* agreement) {
  return render_plan(recipe, bodies, plan_frame(recipe, poses, bodies, index), index, agreement);
}

SyntheticSummary for_each_training_frame(const SyntheticRecipe& recipe, const FrameSink& sink,
                                         const ProgressFn& progress) {
  SyntheticSummary summary;
  summary.poses = collect_poses(recipe.poses, recipe.seed);
  check(recipe, summary.poses);
  const std::vector<BodyShape> bodies = recipe_bodies(recipe);
  const std::vector<std::uint32_t> order =
      pose_order(recipe.seed, summary.poses.poses.size(), 0,
                 passes_for(recipe.frames, summary.poses.poses.size()));

  // Batches rendered by every thread, then handed on in order.
  const std::size_t threads = static_cast<std::size_t>(std::max(1, recipe.threads));
  const std::size_t batch = 32 * threads;
  std::vector<LabelledFrame> frames(batch);
  std::vector<LabelAgreement> agreements(threads);
  for (std::size_t first = 0; first < recipe.frames; first += batch) {
    const std::size_t count = std::min(batch, recipe.frames - first);
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_lock;
    const auto work = [&](std::size_t worker) {
      try {
        for (std::size_t k = next++; k < count; k = next++) {
          const std::size_t index = first + k;
          const FramePlan plan = plan_with_pose(recipe, summary.poses, bodies, order[index], index);
          frames[k] = render_plan(recipe, bodies, plan, index, &agreements[worker]);
        }
      } catch (...) {
        const std::lock_guard<std::mutex> hold(failure_lock);
        failure = std::current_exception();
      }
    };
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work, t);
    work(0);
    for (std::thread& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
    for (std::size_t k = 0; k < count; ++k) sink(first + k, std::move(frames[k]));
    report(progress, "synthetic frames", first + count, recipe.frames);
  }
  for (const LabelAgreement& a : agreements) summary.agreement.add(a);
  return summary;
}

std::vector<LabelledFrame> render_training_frames(const SyntheticRecipe& recipe,
                                                  const ProgressFn& progress,
                                                  SyntheticSummary* summary) {
  std::vector<LabelledFrame> out;
  out.reserve(recipe.frames);
  SyntheticSummary s = for_each_training_frame(
      recipe, [&](std::size_t, LabelledFrame&& f) { out.push_back(std::move(f)); }, progress);
  if (summary) *summary = std::move(s);
  return out;
}

}  // namespace puppet::trainer::tracker::synthetic

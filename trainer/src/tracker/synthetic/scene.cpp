#include "tracker/synthetic/scene.h"

#include <algorithm>
#include <cmath>

#include "tracker/synthetic/body_volumes.h"
#include "tracker/synthetic/ray_cast.h"

namespace puppet::trainer::tracker::synthetic {
namespace {

using formats::Vec3;

constexpr std::uint64_t kSceneStream = 0x7363656e;       // "scen"
constexpr std::uint64_t kSceneNoiseStream = 0x736e6f69;  // "snoi"

// The room's surfaces take solid indices from here on; people's solids lie below.
constexpr int kFloorSolid = 1000, kWallSolid = 1001, kFirstFurniture = 1002;

// The depth at which the ray (camera space, z = 1) meets a furniture box, or kNoHit: the
// slab test in the box's own frame (world, turned by its yaw about its footprint's centre).
double box_hit(const Furniture& f, const SensorPose& sensor, const Vec3& ray) {
  const Vec3 o = sensor.to_world({0, 0, 0}), d = sensor.to_world(ray);
  const double floor_y = -sensor.height_mm;
  // Into the box's frame: centred on its footprint, turned back by its yaw.
  const auto local = [&](const Vec3& v, bool point) {
    const Vec3 p = point ? Vec3{v.x - f.x_mm, v.y - floor_y, v.z - f.z_mm} : v;
    return Vec3{p.x * f.yaw.cos - p.z * f.yaw.sin, p.y, p.x * f.yaw.sin + p.z * f.yaw.cos};
  };
  const Vec3 lo = local(o, true), ld = local(d, false);
  const double low[3] = {-f.size_mm.x / 2, 0, -f.size_mm.z / 2};
  const double high[3] = {f.size_mm.x / 2, f.size_mm.y, f.size_mm.z / 2};
  double enter = 0, leave = kNoHit;
  for (int k = 0; k < 3; ++k) {
    if (std::fabs(ld[k]) < 1e-12) {
      if (lo[k] < low[k] || lo[k] > high[k]) return kNoHit;
      continue;
    }
    double t0 = (low[k] - lo[k]) / ld[k], t1 = (high[k] - lo[k]) / ld[k];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
  }
  return enter > 0 && enter <= leave ? enter : kNoHit;
}

void keep_nearer(DepthHits& hits, std::size_t i, double t, int solid) {
  if (t < hits.depth_mm[i]) {
    hits.depth_mm[i] = t;
    hits.solid[i] = static_cast<std::int16_t>(solid);
  }
}

// The floor, the wall and the furniture, per pixel.
void cast_room(const SceneLayout& layout, DepthHits& hits) {
  const SensorPose& sensor = layout.sensor;
  for (int row = 0; row < hits.height; ++row) {
    for (int col = 0; col < hits.width; ++col) {
      const std::size_t i = static_cast<std::size_t>(row) * static_cast<std::size_t>(hits.width) +
                            static_cast<std::size_t>(col);
      const Vec3 ray = hits.ray[hits.window.index(col, row)];
      const Vec3 d = sensor.to_world(ray);  // the sensor is the world's origin
      if (d.y < 0) keep_nearer(hits, i, -sensor.height_mm / d.y, kFloorSolid);
      if (layout.back_wall && d.z > 0)
        keep_nearer(hits, i, layout.wall_distance_mm / d.z, kWallSolid);
      for (std::size_t k = 0; k < layout.furniture.size(); ++k) {
        keep_nearer(hits, i, box_hit(layout.furniture[k], sensor, ray),
                    kFirstFurniture + static_cast<int>(k));
      }
    }
  }
}

}  // namespace

SceneFrame render_scene(const SceneLayout& layout, const DepthCamera& camera,
                        const SensorSettings& sensor, RandomStream& random) {
  const PixelWindow window = whole_image(camera);
  const PixelJitter jitter = make_jitter(window, sensor, random);
  DepthHits hits = empty_hits(camera, window, jitter);
  // Everyone's solids in one list: person p's are [first[p], first[p + 1]).
  std::vector<Volume> solids;
  std::vector<std::size_t> first;
  for (const ScenePerson& p : layout.people) {
    first.push_back(solids.size());
    for (const Volume& v : body_volumes(p.body, p.joints)) solids.push_back(v);
  }
  first.push_back(solids.size());
  cast_solids(solids, camera, hits);
  cast_room(layout, hits);
  bleed_edges(hits, sensor, random);
  const SensorImage seen = measure(hits, camera, sensor, random);

  SceneFrame f;
  f.width = camera.width;
  f.height = camera.height;
  f.depth_mm = seen.mm;
  f.raw = seen.raw;
  f.layout = layout;
  const std::size_t n = f.depth_mm.size();
  f.what.assign(n, SceneThing::Nothing);
  LabelledFrame& person = f.person;
  person.width = f.width;
  person.height = f.height;
  person.depth_mm.assign(n, 0);
  person.part.assign(n, kNoPart);
  person.confidence.fill(1.0);
  if (!layout.people.empty()) person.joints = layout.people.front().joints;
  for (std::size_t i = 0; i < n; ++i) {
    const int s = hits.solid[i];
    if (s < 0) continue;
    if (s == kFloorSolid) {
      f.what[i] = SceneThing::Floor;
    } else if (s == kWallSolid) {
      f.what[i] = SceneThing::Wall;
    } else if (s >= kFirstFurniture) {
      f.what[i] = SceneThing::Furniture;
    } else if (static_cast<std::size_t>(s) < first[1]) {
      f.what[i] = SceneThing::Person;
      if (seen.mm[i] == 0) continue;
      person.depth_mm[i] = seen.mm[i];
      person.part[i] = label_point(hits.ray[i] * hits.depth_mm[i], person.joints);
    } else {
      f.what[i] = SceneThing::OtherPerson;
    }
  }
  return f;
}

SceneFrame render_scene_frame(const SceneRecipe& recipe, const PoseSet& poses,
                              const std::vector<BodyShape>& bodies, std::size_t index) {
  const SyntheticRecipe& base = recipe.frames;
  const FramePlan plan = plan_frame(base, poses, bodies, index);
  RandomStream r = RandomStream::stream(base.seed, kSceneStream, index);
  SceneLayout layout;
  layout.sensor = plan.placement.sensor;
  const double person_z = plan.placement.distance_mm, person_x = plan.placement.lateral_mm;
  layout.wall_distance_mm = person_z + r.uniform(500, 3000);
  layout.people.push_back({bodies[plan.body], plan.joints});
  // Furniture on the floor between the sensor and the wall, clear of the person.
  const int boxes = static_cast<int>(r.below(static_cast<std::uint32_t>(recipe.furniture + 1)));
  for (int k = 0; k < boxes; ++k) {
    Furniture box;
    box.size_mm = {r.uniform(400, 1400), r.uniform(400, 1100), r.uniform(400, 900)};
    box.yaw = portable_sin_cos(r.uniform(-0.6, 0.6));
    box.z_mm = r.uniform(1200, layout.wall_distance_mm - box.size_mm.z / 2);
    const double reach = box.z_mm * base.camera.center_x / base.camera.focal_px;
    box.x_mm = r.uniform(-reach, reach);
    const bool clear = std::fabs(box.x_mm - person_x) > 500 + box.size_mm.x / 2 ||
                       box.z_mm - box.size_mm.z / 2 > person_z + 600;
    if (clear) layout.furniture.push_back(box);
  }
  if (r.chance(recipe.second_person)) {
    // Another pose and body, placed elsewhere by the plan of another frame, seen by the same
    // sensor: kept only when the two stand apart.
    const FramePlan other = plan_frame(base, poses, bodies, index + 7919 * (index + 1));
    Placement at = other.placement;
    at.sensor = layout.sensor;
    const Joints joints = place(retarget(poses.poses[other.pose], bodies[other.body].bone_mm),
                                bodies[other.body], at);
    const bool apart =
        std::fabs(at.lateral_mm - person_x) > 700 || std::fabs(at.distance_mm - person_z) > 700;
    if (apart && at.distance_mm + 400 < layout.wall_distance_mm) {
      layout.people.push_back({bodies[other.body], joints});
    }
  }
  RandomStream noise = RandomStream::stream(base.seed, kSceneNoiseStream, index);
  SceneFrame f = render_scene(layout, base.camera, plan.sensor, noise);
  f.person.source = "synthetic-scene#" + std::to_string(index);
  f.person.subject = static_cast<int>(plan.body);
  return f;
}

}  // namespace puppet::trainer::tracker::synthetic

#include "skeleton/user_frames_from_motion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "skeleton/eigen_view.h"
#include "skeleton/forward_kinematics.h"

namespace puppet::trainer {

using formats::JointNameMap;
using formats::JointSet;

namespace {

// For each target joint, the source joint whose position it takes: its own mapped joint,
// else its nearest mapped ancestor's in the target tree, else the source root.
struct Assignment {
  std::vector<int> source;
  std::vector<bool> mapped;
};

Assignment assign(const formats::Skeleton& skeleton, const JointSet& set, const JointNameMap& map) {
  Assignment a{std::vector<int>(set.size(), -1), std::vector<bool>(set.size(), false)};
  for (const auto& [target, source] : map.entries) {
    int t = set.find(target);
    if (t < 0) {
      throw std::invalid_argument("joint map: '" + target + "' is not a joint of " + set.name);
    }
    int s = skeleton.find(source);
    if (s < 0) {
      throw std::invalid_argument("joint map: '" + source + "' (for " + target +
                                  ") is not a joint of skeleton '" + skeleton.name + "'");
    }
    a.source[static_cast<std::size_t>(t)] = s;
    a.mapped[static_cast<std::size_t>(t)] = true;
  }
  for (std::size_t j = 0; j < set.size(); ++j) {
    if (a.mapped[j]) continue;
    int at = set.parents[j];
    // Parents may have higher indices (Kinect v2), so walk the chain, bounded by the set's
    // size in case a custom set has a cycle.
    for (std::size_t steps = 0; at >= 0 && steps < set.size(); ++steps) {
      if (a.mapped[static_cast<std::size_t>(at)]) break;
      at = set.parents[static_cast<std::size_t>(at)];
    }
    a.source[j] = at >= 0 && a.mapped[static_cast<std::size_t>(at)]
                      ? a.source[static_cast<std::size_t>(at)]
                      : 0;
  }
  return a;
}

bool finite(double v) {
  return std::isfinite(v);
}

}  // namespace

formats::Recording user_frames_from_motion(const formats::Skeleton& skeleton,
                                           const formats::Motion& motion, const JointNameMap& map,
                                           const UserFramesOptions& options) {
  if (skeleton.size() == 0 || motion.joint_count != skeleton.size()) {
    throw std::invalid_argument("motion '" + motion.name + "' has " +
                                std::to_string(motion.joint_count) + " joints, skeleton '" +
                                skeleton.name + "' " + std::to_string(skeleton.size()));
  }
  if (!(finite(motion.fps) && motion.fps > 0)) {
    throw std::invalid_argument("motion '" + motion.name + "' has no positive frame rate");
  }
  if (!(finite(options.scale_to_mm) && options.scale_to_mm > 0) || !finite(options.distance_mm) ||
      !finite(options.camera_height_mm)) {
    throw std::invalid_argument(
        "user_frames_from_motion: scale must be positive, distance "
        "and camera height finite");
  }
  const JointSet& set = options.joints;
  if (set.parents.size() != set.size()) {
    throw std::invalid_argument("joint set '" + set.name + "' has no parent per joint");
  }
  Assignment a = assign(skeleton, set, map);

  const double s = options.scale_to_mm;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // r of the header, millimetres
  if (options.recenter && motion.frame_count() > 0) {
    int target_root = -1;
    for (std::size_t j = 0; j < set.size() && target_root < 0; ++j) {
      if (set.parents[j] < 0) target_root = static_cast<int>(j);
    }
    int anchor = target_root >= 0 ? a.source[static_cast<std::size_t>(target_root)] : 0;
    origin = s * forward_kinematics(skeleton, motion, 0).position[static_cast<std::size_t>(anchor)];
  }
  auto to_camera = [&](const Eigen::Vector3d& p) {
    Eigen::Vector3d c = s * p;
    return formats::Vec3{-(c.x() - origin.x()), c.y() - options.camera_height_mm,
                         -(c.z() - origin.z()) + options.distance_mm};
  };

  formats::Recording rec;
  rec.joints = set;
  rec.metadata["source"] = "mocap";
  if (!skeleton.name.empty()) rec.metadata["skeleton"] = skeleton.name;
  if (!motion.name.empty()) rec.metadata["motion"] = motion.name;
  rec.frames.reserve(motion.frame_count());
  for (std::size_t f = 0; f < motion.frame_count(); ++f) {
    Pose pose = forward_kinematics(skeleton, motion, f);
    formats::UserFrame frame;
    frame.time_s = static_cast<double>(f) / motion.fps;
    frame.position_mm.reserve(set.size());
    frame.state.reserve(set.size());
    for (std::size_t j = 0; j < set.size(); ++j) {
      frame.position_mm.push_back(to_camera(pose.position[static_cast<std::size_t>(a.source[j])]));
      frame.state.push_back(a.mapped[j] ? formats::TrackingState::Tracked
                                        : formats::TrackingState::NotTracked);
    }
    rec.frames.push_back(std::move(frame));
  }
  rec.validate();
  return rec;
}

// The built-in namings, in the joint-map syntax (target = source).
//
// CMU (B. Hahne's BVH conversion): joints sit at the start of the bone they name, so LeftHip
// is the hip joint, LeftToe the ball of the foot, lowerneck the neck's base.
constexpr const char* kCmuMap =
    "HipCenter = Hips, Spine = Chest, ShoulderCenter = lowerneck, Head = Head\n"
    "ShoulderLeft = LeftShoulder, ElbowLeft = LeftElbow, WristLeft = LeftWrist, HandLeft = lhand\n"
    "ShoulderRight = RightShoulder, ElbowRight = RightElbow, WristRight = RightWrist\n"
    "HandRight = rhand\n"
    "HipLeft = LeftHip, KneeLeft = LeftKnee, AnkleLeft = LeftAnkle, FootLeft = LeftToe\n"
    "HipRight = RightHip, KneeRight = RightKnee, AnkleRight = RightAnkle, FootRight = RightToe\n";

// Bandai Namco Research Motion dataset: Shoulder_* is the clavicle, UpperArm_* the shoulder
// joint; Hand_* has only a zero-length end site, so wrist and hand coincide.
constexpr const char* kBandaiNamcoMap =
    "HipCenter = Hips, Spine = Spine, ShoulderCenter = Neck, Head = Head\n"
    "ShoulderLeft = UpperArm_L, ElbowLeft = LowerArm_L, WristLeft = Hand_L, HandLeft = Hand_L\n"
    "ShoulderRight = UpperArm_R, ElbowRight = LowerArm_R, WristRight = Hand_R\n"
    "HandRight = Hand_R\n"
    "HipLeft = UpperLeg_L, KneeLeft = LowerLeg_L, AnkleLeft = Foot_L, FootLeft = Toes_L\n"
    "HipRight = UpperLeg_R, KneeRight = LowerLeg_R, AnkleRight = Foot_R, FootRight = Toes_R\n";

std::optional<JointNameMap> guess_kinect_v1_map(const formats::Skeleton& skeleton) {
  for (const char* text : {kCmuMap, kBandaiNamcoMap}) {
    JointNameMap map = formats::parse_joint_map(text, "built-in joint map");
    bool all = std::all_of(map.entries.begin(), map.entries.end(),
                           [&](const auto& entry) { return skeleton.find(entry.second) >= 0; });
    if (all) return map;
  }
  return std::nullopt;
}

}  // namespace puppet::trainer

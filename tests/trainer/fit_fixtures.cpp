#include "fit_fixtures.h"

#include "skeleton/canonical_user.h"
#include "skeleton/forward_kinematics.h"

namespace puppet::test {

std::vector<Eigen::Vector3d> rest_positions() {
  const formats::JointSet& set = formats::kinect_v1();
  const formats::Skeleton skeleton = trainer::canonical_user_skeleton(set);
  const trainer::Pose pose = trainer::rest_pose(skeleton);
  std::vector<Eigen::Vector3d> out(set.size());
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    out[static_cast<std::size_t>(set.find(skeleton.joints[i].name))] = pose.position[i];
  }
  return out;
}

static bool is_below(int j, int joint) {
  const std::vector<int>& parents = formats::kinect_v1().parents;
  for (int p = parents[static_cast<std::size_t>(j)]; p >= 0;
       p = parents[static_cast<std::size_t>(p)]) {
    if (p == joint) return true;
  }
  return false;
}

void rotate_below(std::vector<Eigen::Vector3d>& positions, int joint,
                  const Eigen::Matrix3d& rotation) {
  const Eigen::Vector3d centre = positions[static_cast<std::size_t>(joint)];
  for (std::size_t j = 0; j < positions.size(); ++j) {
    if (is_below(static_cast<int>(j), joint)) {
      positions[j] = centre + rotation * (positions[j] - centre);
    }
  }
}

void rotate_all(std::vector<Eigen::Vector3d>& positions, const Eigen::Vector3d& centre,
                const Eigen::Matrix3d& rotation) {
  for (Eigen::Vector3d& p : positions) p = centre + rotation * (p - centre);
}

formats::UserFrame frame_of(const std::vector<Eigen::Vector3d>& positions, double time_s) {
  formats::UserFrame frame;
  frame.time_s = time_s;
  for (const Eigen::Vector3d& p : positions) frame.position_mm.push_back({p.x(), p.y(), p.z()});
  frame.state.assign(positions.size(), formats::TrackingState::Tracked);
  return frame;
}

formats::Recording recording_of(const std::vector<formats::UserFrame>& frames) {
  formats::Recording recording;
  recording.joints = formats::kinect_v1();
  recording.frames = frames;
  return recording;
}

Eigen::Matrix3d rest_torso() {
  Eigen::Matrix3d m;
  m.col(0) = -Eigen::Vector3d::UnitX();
  m.col(1) = Eigen::Vector3d::UnitY();
  m.col(2) = -Eigen::Vector3d::UnitZ();
  return m;
}

}  // namespace puppet::test

#include "report/rig_view.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace puppet::trainer {

const char* view_kind_name(ViewKind kind) {
  return kind == ViewKind::Front ? "front" : "left side";
}

namespace {

// Extent of the rig along a unit direction.
double spread(const RigGraph& g, const Eigen::Vector3d& axis) {
  double lo = 0, hi = 0;
  for (std::size_t j = 0; j < g.size(); ++j) {
    const double d = g.position[j].dot(axis);
    lo = j == 0 ? d : std::min(lo, d);
    hi = j == 0 ? d : std::max(hi, d);
  }
  return hi - lo;
}

}  // namespace

RigView view_rig(const MatchRig& rig) {
  const RigGraph& g = rig.graph;
  const BodyPlan& plan = rig.plan;
  RigView view;
  view.kind =
      spread(g, plan.left) >= spread(g, plan.forward) ? ViewKind::Front : ViewKind::LeftSide;
  // The viewer's right is up x (toward the viewer). From the front (toward the viewer =
  // forward) that is the body's left, as a person facing you has their left hand on your
  // right; from the left side it is backward, so the head end faces the picture's left.
  view.turn_degrees = view.kind == ViewKind::LeftSide ? kSideViewTurnDegrees : 0;
  const double t = view.turn_degrees * 3.14159265358979323846 / 180.0;
  const Eigen::Vector3d toward = view.kind == ViewKind::Front
                                     ? std::cos(t) * plan.forward + std::sin(t) * plan.left
                                     : std::cos(t) * plan.left + std::sin(t) * plan.forward;
  const Eigen::Vector3d right = plan.up.cross(toward).normalized();
  Eigen::Vector2d lo = Eigen::Vector2d::Zero(), hi = Eigen::Vector2d::Zero();
  for (std::size_t j = 0; j < g.size(); ++j) {
    const Eigen::Vector2d p(g.position[j].dot(right), g.position[j].dot(plan.up));
    view.at.push_back(p);
    lo = j == 0 ? p : lo.cwiseMin(p);
    hi = j == 0 ? p : hi.cwiseMax(p);
    // Only a side view hides a whole side behind the other: the right, seen from the left.
    view.far.push_back(view.kind == ViewKind::LeftSide && plan.side[j] == BodySide::Right);
  }
  const Eigen::Vector2d centre = (lo + hi) / 2;
  for (auto& p : view.at) p -= centre;
  view.size = hi - lo;
  return view;
}

}  // namespace puppet::trainer

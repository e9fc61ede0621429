// How the match picture looks at one rig: orthographic, in the rig's own body frame (the
// up / forward / left the matcher found, never recomputed here), up always vertical.
//
// A rig is seen from where it is widest: from the front when it is wider across (left to
// right) than it is long (a standing human), from its left side otherwise (a quadruped, a
// snake, a hexapod: seen from the front, their legs stand behind one another). A side view
// is turned a little about up, toward the head end, so the far legs come out from behind the
// near ones; a front view is not turned, as a body seen from the front hides little.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "matching/match_types.h"

namespace puppet::trainer {

enum class ViewKind { Front, LeftSide };
const char* view_kind_name(ViewKind kind);  // "front", "left side"

constexpr double kSideViewTurnDegrees = 20;

struct RigView {
  ViewKind kind = ViewKind::Front;
  // Per graph joint: x to the viewer's right, y up, in mm, from the rig's bounding-box
  // centre in the view.
  std::vector<Eigen::Vector2d> at;
  std::vector<bool> far;  // on the side turned away from the viewer (drawn fainter)
  Eigen::Vector2d size = Eigen::Vector2d::Zero();  // width and height of the bounding box
  double turn_degrees = 0;
};

RigView view_rig(const MatchRig& rig);

}  // namespace puppet::trainer

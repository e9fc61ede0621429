// Step 1 for a project: the user's rig (a built-in joint set's canonical pose, or a mocap
// skeleton), the character's rig with the project's [character] overrides, and the match
// with the project's [matching] options (weights estimated when they are "auto").
#pragma once

#include <string>
#include <vector>

#include "matching/matcher.h"
#include "model/motion.h"
#include "project/project.h"

namespace puppet::trainer {

struct ProjectMatch {
  MatchRig user, character;
  MatchOptions options;
  std::string weights_why;  // how automatic weights were chosen ("" when given)
  MatchResult result;
};

// "+X" ... "-Z" as a unit axis. Throws std::invalid_argument naming `what` otherwise.
Eigen::Vector3d axis_from_text(const std::string& text, const char* what);

// The project's [character] overrides as rig options. Throws std::invalid_argument for an
// axis that is not one of +X ... -Z.
RigOptions rig_options_from_project(const formats::ProjectCharacter& character);

// The user's rig: `joint_set` is "kinect-v1", "kinect-v2" or a mocap skeleton file.
MatchRig prepare_user(const std::string& joint_set);

// Matches the rigs with `options`; "auto" weights (auto_weights true) are estimated first.
ProjectMatch match_prepared(MatchRig user, MatchRig character, MatchOptions options,
                            bool auto_weights);

// The whole step from the project (user.joint_set, [character], [matching]).
ProjectMatch match_project(const formats::Project& project, const formats::Character& character);

// (user joint name, character joint name) of every matched pair, in the user rig's order.
std::vector<NamePair> matched_names(const ProjectMatch& match);

}  // namespace puppet::trainer

#include "training/project_matching.h"

#include <stdexcept>

#include "core/error.h"
#include "inputs/inputs.h"
#include "matching/auto_weights.h"
#include "matching/project_options.h"
#include "model/joint_sets.h"
#include "project/project_names.h"
#include "skeleton/body_frame.h"
#include "skeleton/canonical_user.h"

namespace puppet::trainer {

Eigen::Vector3d axis_from_text(const std::string& text, const char* what) {
  auto axis = parse_axis(text);
  if (!axis) {
    throw std::invalid_argument(std::string(what) + " '" + text + "': expected +X -X +Y -Y +Z -Z");
  }
  return *axis;
}

RigOptions rig_options_from_project(const formats::ProjectCharacter& c) {
  RigOptions o;
  if (c.up) o.up = axis_from_text(*c.up, "character.up");
  if (c.forward) o.forward = axis_from_text(*c.forward, "character.forward");
  if (c.head) o.head_joint = *c.head;
  return o;
}

MatchRig prepare_user(const std::string& joint_set) {
  if (const formats::JointSet* set = formats::builtin_joint_set(joint_set)) {
    MatchRig rig = prepare_user_skeleton(canonical_user_skeleton(*set));
    rig.pose = "canonical " + joint_set + " rest pose";
    return rig;
  }
  return prepare_character(formats::load_character(joint_set));
}

ProjectMatch match_prepared(MatchRig user, MatchRig character, MatchOptions options,
                            bool auto_weights) {
  ProjectMatch m;
  m.user = std::move(user);
  m.character = std::move(character);
  if (auto_weights) {
    const AutoWeights aw = choose_weights(m.user, m.character, options);
    options.weights = aw.weights;
    m.weights_why = aw.why;
  }
  m.options = options;
  m.result = match_rigs(m.user, m.character, m.options);
  return m;
}

namespace {

// A pin or forbidden pair naming a joint the rig does not have, refused at its line.
void check_joint(const formats::Project& project, const formats::JointPair& pair,
                 const std::string& name, const MatchRig& rig, const formats::Skeleton* skeleton,
                 const char* side) {
  if (rig.graph.find(name) >= 0) return;
  std::string reason = std::string(side) + " joint '" + name + "' ";
  if (skeleton && skeleton->find(name) >= 0) {
    reason += "is a helper bone the matcher drops (docs/matching.md); pin an anatomical joint";
  } else {
    std::vector<std::string_view> known(rig.graph.names.begin(), rig.graph.names.end());
    const std::string guess = formats::closest_name(name, known);
    reason +=
        "does not exist" + (guess.empty() ? std::string() : "; did you mean '" + guess + "'?");
  }
  throw formats::project_error(project, pair.source, reason);
}

}  // namespace

ProjectMatch match_project(const formats::Project& project, const formats::Character& character) {
  const std::string user_set =
      project.user.skeleton ? project.user.skeleton->resolved : project.user.joint_set;
  MatchRig user = prepare_user(user_set);
  MatchRig rig = prepare_character(character, rig_options_from_project(project.character));
  for (const auto* pairs : {&project.matching.pins, &project.matching.forbid}) {
    for (const formats::JointPair& p : *pairs) {
      check_joint(project, p, p.user, user, nullptr, "user");
      check_joint(project, p, p.character, rig, &character.skeleton, "character");
    }
  }
  return match_prepared(std::move(user), std::move(rig),
                        match_options_from_project(project.matching),
                        project.matching.auto_weights);
}

std::vector<NamePair> matched_names(const ProjectMatch& match) {
  std::vector<NamePair> names;
  for (const MatchedPair& p : match.result.pairs) {
    if (p.character < 0) continue;
    names.push_back({match.user.graph.names[static_cast<std::size_t>(p.user)],
                     match.character.graph.names[static_cast<std::size_t>(p.character)]});
  }
  return names;
}

}  // namespace puppet::trainer

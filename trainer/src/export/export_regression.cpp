// Step 2's sections: the user bones the angle channels are read against, the fitted
// channels, and the synthesis weights of the joints they drive (models/FORMAT.md, sections
// 6, 7, 8). The weight of a driven joint is its match's similarity over the largest of the
// driven joints' (design.md: "weighted by its normalised similarity"); a pinned pair is the
// animator's own choice and weighs 1; a joint no channel drives weighs 0 (it shows its
// base pose: the clip, or rest).
#include <algorithm>
#include <stdexcept>

#include "export/model_contents.h"
#include "export/quantise.h"
#include "fit/user_angles.h"

namespace puppet::trainer {
namespace {

std::uint8_t runtime_form(FitForm form) {
  switch (form) {
    case FitForm::None:
      return static_cast<std::uint8_t>(rt::RegressionForm::None);
    case FitForm::Constant:
      return static_cast<std::uint8_t>(rt::RegressionForm::Constant);
    case FitForm::Affine:
      return static_cast<std::uint8_t>(rt::RegressionForm::Affine);
    case FitForm::Paper:
      return static_cast<std::uint8_t>(rt::RegressionForm::Paper);
    case FitForm::Centred:
      return static_cast<std::uint8_t>(rt::RegressionForm::Centred);
  }
  throw std::logic_error("unknown regression form");
}

void add_user_bones(ModelContents& out) {
  const std::array<UserBone, 20>& bones = user_bones();
  for (std::size_t j = 1; j < bones.size(); ++j) {
    const UserBone& b = bones[j];
    rt::UserBoneRecord r{};
    r.r = to_vec_q30(b.reference.r.x(), b.reference.r.y(), b.reference.r.z());
    r.a = to_vec_q30(b.reference.a.x(), b.reference.a.y(), b.reference.a.z());
    r.b = to_vec_q30(b.reference.b.x(), b.reference.b.y(), b.reference.b.z());
    r.joint = static_cast<std::uint8_t>(b.joint);
    r.parent = static_cast<std::uint8_t>(b.parent);
    r.flags = b.torso_parent ? rt::kUserBoneTorsoParent : 0;
    out.user_bones.push_back(r);
  }
}

struct JointMatchWeight {
  double similarity = 0;
  bool pinned = false;
  bool matched = false;
};

// Per character skeleton joint, the similarity of the match that took it.
std::vector<JointMatchWeight> match_weights(const FitResult& fit, std::size_t joints) {
  std::vector<JointMatchWeight> out(joints);
  const MatchRig& rig = fit.matching.character;
  for (const MatchedPair& p : fit.matching.result.pairs) {
    if (p.character < 0 || static_cast<std::size_t>(p.character) >= rig.graph.source.size())
      continue;
    const int joint = rig.graph.source[static_cast<std::size_t>(p.character)];
    if (joint < 0 || static_cast<std::size_t>(joint) >= joints) continue;
    out[static_cast<std::size_t>(joint)] = {p.similarity, p.pinned, true};
  }
  return out;
}

}  // namespace

void add_regression(const FitResult& fit, ModelContents& out) {
  add_user_bones(out);
  const std::size_t joints = out.settings.character_joints;
  std::vector<bool> driven(joints, false);
  if (fit.regression) {
    for (const FittedChannel& c : fit.regression->channels) {
      if (c.fit.form == FitForm::None) continue;  // evaluates to 0: nothing to store
      rt::RegressionChannelRecord r{};
      r.joint = static_cast<std::uint16_t>(c.character_joint);
      r.axis = static_cast<std::uint8_t>(c.axis);
      r.form = runtime_form(c.fit.form);
      r.user_channel = runtime_user_channel(c.user_channel);
      for (int i = 0; i < form_parameter_count(c.fit.form); ++i) {
        r.params[i] = to_fixed(c.fit.params[static_cast<std::size_t>(i)],
                               rt::kRegressionParamFracBits, "channel " + c.name + " parameter");
      }
      out.regression.push_back(r);
      driven[static_cast<std::size_t>(c.character_joint)] = true;
    }
  }

  const std::vector<JointMatchWeight> matches = match_weights(fit, joints);
  double largest = 0;
  for (std::size_t j = 0; j < joints; ++j) {
    if (driven[j] && !matches[j].pinned) largest = std::max(largest, matches[j].similarity);
  }
  out.synthesis.assign(joints, rt::SynthesisJointRecord{0, 0, 0});
  for (std::size_t j = 0; j < joints; ++j) {
    if (!driven[j]) continue;
    const JointMatchWeight& m = matches[j];
    const double w = m.pinned || !m.matched || largest <= 0 ? 1.0 : m.similarity / largest;
    out.synthesis[j].weight =
        static_cast<rt::weight_q15_t>(std::lround(std::clamp(w, 0.0, 1.0) * rt::kWeightOne));
  }
}

}  // namespace puppet::trainer

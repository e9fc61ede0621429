#include "matching/project_options.h"

namespace puppet::trainer {

MatchOptions match_options_from_project(const formats::ProjectMatching& m) {
  MatchOptions o;
  o.method = m.method == formats::MatchingMethod::Paper ? MatchMethod::Paper : MatchMethod::Default;
  o.weights = {m.w_ori, m.w_bet, m.w_per};
  o.min_similarity = m.min_similarity;
  for (const formats::JointPair& p : m.pins) o.pins.push_back({p.user, p.character});
  for (const formats::JointPair& p : m.forbid) o.forbid.push_back({p.user, p.character});
  return o;
}

}  // namespace puppet::trainer

#include "match_checks.h"

#include <algorithm>
#include <catch2/catch.hpp>

namespace puppet::test {

void require_anatomy(const trainer::MatchRig& user, const trainer::MatchRig& character,
                     const trainer::MatchResult& result, const Anatomy& anatomy) {
  const trainer::MatchAudit audit = trainer::audit_match(user, character, result);
  CHECK(audit.sides_crossed == 0);
  CHECK(audit.midline_to_side == 0);
  CHECK(audit.inversions == 0);
  const std::string head = trainer::matched_to(user, character, result, user.graph.names[3]);
  INFO("user head -> " << head);
  CHECK(std::find(anatomy.head_or_neck.begin(), anatomy.head_or_neck.end(), head) !=
        anatomy.head_or_neck.end());
  const std::string hip = trainer::matched_to(user, character, result, user.graph.names[0]);
  INFO("user hip centre -> " << hip);
  CHECK(hip == anatomy.pelvis);
  int limb_pairs = 0;
  for (const trainer::MatchedPair& p : result.pairs) {
    if (p.character < 0 || user.plan.limb_of[static_cast<std::size_t>(p.user)] < 0) continue;
    CHECK(character.plan.limb_of[static_cast<std::size_t>(p.character)] >= 0);
    ++limb_pairs;
  }
  if (character.plan.limbs.size() >= 4) CHECK(limb_pairs >= 8);  // both arms and both legs used
}

}  // namespace puppet::test

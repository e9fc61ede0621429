// The anatomical checks every default match must pass, on any rig.
#pragma once

#include <string>
#include <vector>

#include "matching/match_report.h"

namespace puppet::test {

struct Anatomy {
  std::vector<std::string> head_or_neck;  // acceptable partners of the user's head
  std::string pelvis;                     // the partner of the user's hip centre
};

// REQUIREs: no side crossed, no midline/side mix, no inversion, head -> head_or_neck,
// hip centre -> pelvis, every arm and leg joint matched into a limb (or unmatched).
void require_anatomy(const trainer::MatchRig& user, const trainer::MatchRig& character,
                     const trainer::MatchResult& result, const Anatomy& anatomy);

}  // namespace puppet::test

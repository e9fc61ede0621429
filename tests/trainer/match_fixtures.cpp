#include "match_fixtures.h"

#include <cstdio>

#include "bvh/bvh.h"
#include "gltf/gltf.h"
#include "skeleton/canonical_user.h"

namespace puppet::test {

trainer::MatchRig kinect_user(const formats::JointSet& set) {
  return trainer::prepare_user_skeleton(trainer::canonical_user_skeleton(set));
}

trainer::MatchRig character_rig(const std::string& path, const std::vector<std::string>& exclude) {
  const bool bvh = path.size() > 4 && path.substr(path.size() - 4) == ".bvh";
  formats::Character c;
  if (bvh) {
    c = formats::to_character(formats::read_bvh(path), "clip");
  } else {
    formats::GltfOptions o;
    o.exclude_patterns = exclude;
    c = formats::read_gltf(path, o);
  }
  return trainer::prepare_character(c);
}

trainer::MatchResult run_match(const trainer::MatchRig& user, const trainer::MatchRig& character,
                               trainer::MatchMethod method) {
  trainer::MatchOptions o;
  o.method = method;
  return trainer::match_rigs(user, character, o);
}

void print_match(const std::string& title, const trainer::MatchRig& user,
                 const trainer::MatchRig& character, const trainer::MatchResult& result) {
  std::printf("==== %s (%s method; character pose: %s)\n", title.c_str(),
              trainer::match_method_name(result.method), character.pose.c_str());
  for (const auto& n : character.plan.notes) std::printf("  plan: %s\n", n.c_str());
  if (!character.helpers.empty()) {
    std::printf("  helpers dropped:");
    for (const auto& h : character.helpers) std::printf(" %s", h.c_str());
    std::printf("\n");
  }
  std::printf("%s", trainer::match_table(user, character, result).c_str());
  const trainer::MatchAudit a = trainer::audit_match(user, character, result);
  std::printf("  audit: %d matched, %d sides crossed, %d midline/side, %d inversions\n", a.matched,
              a.sides_crossed, a.midline_to_side, a.inversions);
  for (const auto& p : a.problems) std::printf("    %s\n", p.c_str());
}

}  // namespace puppet::test

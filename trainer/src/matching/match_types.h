// What the matcher takes and gives. Joints are named as the rigs name them; a match is
// always user joint -> character joint (the user's joint drives the character's).
#pragma once

#include <string>
#include <vector>

#include "skeleton/body_plan.h"
#include "skeleton/rig_graph.h"

namespace puppet::trainer {

enum class MatchMethod {
  Paper,    // the seed paper's three terms and one rectangular assignment, as stated
  Default,  // body plan, canonical directions, sides and hierarchy as constraints
};
const char* match_method_name(MatchMethod method);

struct MatchWeights {
  double ori = 1, bet = 1, per = 1;
};

struct NamePair {
  std::string user, character;
};

struct MatchOptions {
  MatchMethod method = MatchMethod::Default;
  MatchWeights weights;
  std::vector<NamePair> pins;    // always kept, even across sides
  std::vector<NamePair> forbid;  // never made
  double min_similarity = 0;     // a user joint stays unmatched rather than go below this
  // Default method: a pair along a chain is made only where its cost w.K is below this, so
  // a Kinect wrist and hand facing one character hand joint leave one of them unmatched.
  double skip_cost = 0.7;
};

// One side of a match, prepared: the graph without helpers, and its body plan.
struct MatchRig {
  RigGraph graph;
  BodyPlan plan;
  std::vector<std::string> helpers;  // roots of the helper subtrees dropped, by name
  std::string pose;                  // which pose it was matched in
  std::vector<bool> candidate;       // per graph joint: may be matched (default method)
};

struct MatchTerms {
  double ori = 0, bet = 0, per = 0;
};

struct MatchedPair {
  int user = -1;       // graph index in the user rig
  int character = -1;  // graph index in the character rig; -1: unmatched
  double similarity = 0;
  MatchTerms terms;
  bool pinned = false;
};

struct MatchResult {
  MatchMethod method = MatchMethod::Default;
  MatchWeights weights;
  std::vector<MatchedPair> pairs;        // one per matchable user joint, user graph order
  std::vector<int> unmatched_character;  // matchable character joints nobody took
  std::vector<std::string> notes;        // decisions and warnings, for the user
};

}  // namespace puppet::trainer

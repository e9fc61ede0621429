// The paper's similarity of a user joint and a character joint:
//   similarity = 1 / (w_ori K_ori + w_bet K_bet + w_per K_per)
//   K_ori = (1 - d_u . d_c) / 2   (difference of bone directions, in [0, 1])
//   K_bet = |B_u - B_c|           (normalised betweenness)
//   K_per = |P_u - P_c|           (position along the part)
// Identical joints would give 1/0: the cost is floored so the similarity tops out at
// kMaxSimilarity, which keeps sums finite and lets the assignment compare them.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "matching/match_types.h"

namespace puppet::trainer {

constexpr double kMaxSimilarity = 1000;

// Per joint of a rig: what the three terms compare.
struct JointFeatures {
  std::vector<Eigen::Vector3d> direction;  // unit, in body coordinates (left, up, forward)
  std::vector<double> betweenness;
  std::vector<double> part;  // position along the part (the default method: see features)
};

// A zero direction (nothing to point at) compares as perpendicular: K_ori = 1/2.
double k_orientation(const Eigen::Vector3d& du, const Eigen::Vector3d& dc);
MatchTerms match_terms(const JointFeatures& user, int ju, const JointFeatures& character, int jc);
double match_cost(const MatchTerms& terms, const MatchWeights& w);
double similarity_from_cost(double cost);

}  // namespace puppet::trainer

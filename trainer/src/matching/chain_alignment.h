// Order-preserving alignment of two chains: pick pairs (i, k) with i and k both increasing,
// maximising the total gain; any joint may stay unpaired (gain 0), and a pair whose gain is
// -infinity is never made. The classic edit-distance recurrence, O(m n). Used along the body
// axis and down each limb, so an ancestor never lands below its descendant's partner.
#pragma once

#include <vector>

namespace puppet::trainer {

// gain[i][k] for user chain position i, character chain position k. Returns, per i, the
// chosen k or -1. Ties prefer skipping (fewer, better pairs).
std::vector<int> align_chains(const std::vector<std::vector<double>>& gain);

}  // namespace puppet::trainer

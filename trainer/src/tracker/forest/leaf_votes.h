// What a leaf holds: the parts of the training pixels that reached it and, per joint, the
// offset those pixels vote with (Girshick et al. 2011): of the pixels whose joint lies within
// the joint's vote radius, the densest offset by mean shift; its weight is the share of all
// the leaf's pixels whose offset lies within twice the bandwidth of it, so a leaf that does
// not know where a joint is (its pixels disagree, or are far from it) does not vote for it.
#pragma once

#include <cstddef>
#include <cstdint>

#include "tracker/forest/forest.h"
#include "tracker/forest/forest_options.h"
#include "tracker/forest/training_set.h"

namespace puppet::trainer::tracker {

LeafD make_leaf(const TrainingSet& set, const std::uint32_t* samples, std::size_t count,
                const ForestOptions& options);

}  // namespace puppet::trainer::tracker

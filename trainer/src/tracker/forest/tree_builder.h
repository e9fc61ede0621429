// Growing the forest: every tree level by level, each node split by the probe pair and
// threshold (of random candidates) that most reduce the entropy of the body parts of the
// training pixels reaching it (Shotton et al. 2011), scored on a random subset of them when
// many reach it. Then each leaf learns its joint votes from all of its pixels (Girshick et al.
// 2011: offsets to the joints, clustered by mean shift). Every random choice comes from a
// stream forked by tree and node index, so the forest does not depend on the thread count.
#pragma once

#include "classify/progress.h"
#include "tracker/forest/forest.h"
#include "tracker/forest/forest_options.h"
#include "tracker/forest/training_set.h"

namespace puppet::trainer::tracker {

ForestD train_forest(const TrainingSet& set, const ForestOptions& options,
                     const ProgressFn& progress = {});

}  // namespace puppet::trainer::tracker

// A trained forest into the tracker file's records: probe offsets and thresholds as they are
// (the trees grew on the runtime's integer split rule), vote offsets rounded to whole mm,
// weights and part shares to 1/255, and the recipe's run-time settings. Votes past the file's
// byte budget are dropped lightest first, so a forest too big for its budget loses its least
// certain votes before anything else; a forest whose nodes alone exceed it is refused.
#pragma once

#include <cstdint>
#include <string>

#include "project/tracker_recipe.h"
#include "tracker/depth_camera.h"
#include "tracker/export/tracker_file.h"
#include "tracker/forest/forest.h"

namespace puppet::trainer::tracker {

struct ExportSummary {
  std::uint64_t bytes = 0;
  std::size_t nodes = 0, leaves = 0, votes = 0;
  std::size_t votes_dropped = 0;  // to keep within the budget
  int max_depth = 0;
};

// Drops the lightest votes of the forest until its file fits `budget_bytes` (the heaviest
// stay; at the lightest weight kept, the first in file order); the count dropped. Throws
// std::invalid_argument when the nodes and leaves alone do not fit.
std::size_t fit_votes_to_budget(ForestD& forest, std::uint64_t budget_bytes);

// The forest's records (within the budget: fit_votes_to_budget first, else it throws
// std::invalid_argument).
TrackerContents export_forest(const ForestD& forest, const formats::TrackerRecipe& recipe,
                              const DepthCamera& camera, ExportSummary* summary = nullptr);

// The file's size for these counts (header, table, sections, padding).
std::uint64_t tracker_file_size(std::size_t trees, std::size_t nodes, std::size_t leaves,
                                std::size_t votes);

}  // namespace puppet::trainer::tracker

// `puppet-train tracker fit` as one call: the recipe's training data gathered (real depth
// labelled from its reference skeletons, synthetic renders), sampled, the forest grown, and
// the file's records made within the budget. The same recipe and seed give the same bytes.
#pragma once

#include <string>
#include <vector>

#include "classify/progress.h"
#include "project/tracker_recipe.h"
#include "tracker/export/check_export.h"
#include "tracker/export/export_forest.h"
#include "tracker/forest/forest.h"
#include "tracker/real/msr_frames.h"

namespace puppet::trainer::tracker {

struct TrackerFitReport {
  std::size_t real_sequences = 0, real_frames = 0, synthetic_frames = 0;
  std::size_t samples = 0;
  bool scale_fitted = false;
  DepthScaleFit scale;  // the real depth's mm per count, measured or given
  ExportSummary exported;
  ExportCheck check;  // the runtime on the export beside the double path
  double seconds_data = 0, seconds_forest = 0;
};

struct TrackerFit {
  ForestD forest;
  TrackerContents contents;
  TrackerFitReport report;
};

// Throws formats::FormatError for unreadable data, std::invalid_argument for a recipe whose
// data or budget cannot make a tracker. The export's check is in the report: a caller must
// not write a tracker whose check failed (a bug: its numbers say what differs).
TrackerFit fit_tracker(const formats::TrackerRecipe& recipe, const ProgressFn& progress = {});

}  // namespace puppet::trainer::tracker

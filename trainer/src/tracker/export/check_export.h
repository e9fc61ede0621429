// The export's check, before the file is written: the runtime itself runs the exported
// records on frames the trainer holds, beside the trainer's double-precision path on the
// forest as it was grown, and the two must agree (tracker-notes: the runtime is exact, the
// double path is the reference). What is compared is what the runtime can be held to: the
// samples it evaluates and the parts it gives them (exactly: the trees grew on the runtime's
// integer split rule, so a difference is a bug), and each joint's vote mode, within a bound
// that quantisation explains (votes rounded to whole mm and weights to 1/255).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "tracker/depth_camera.h"
#include "tracker/export/tracker_file.h"
#include "tracker/forest/forest.h"
#include "tracker/forest/forest_predict.h"
#include "tracker/labelled_frame.h"

namespace puppet::trainer::tracker {

// Mean shift with a flat kernel is not continuous in its votes: where two modes are nearly
// as dense, the runtime's whole-mm votes and 1/255 weights can tip it to the other one, and
// a leg pair's second mode and sides follow the first. So some modes lie apart (on a small
// forest, a tenth or more), while most agree to rounding: the check holds the median
// difference to rounding, and the two paths' accuracy against the frames' own joints to
// each other, which a wrong record, offset or rule would break.
struct ExportCheckOptions {
  double mode_tolerance_mm = 20;      // a mode farther than this counts as apart (reported)
  double median_difference_mm = 3;    // the median difference at most this
  double accuracy_difference = 0.03;  // the shares within 10 cm of the joints this close
};

struct ExportCheck {
  std::size_t frames = 0;
  std::size_t samples = 0, sample_mismatches = 0;  // sample pixels or parts that differ
  std::size_t joints = 0;                          // joint modes compared
  double mean_mode_difference_mm = 0, median_mode_difference_mm = 0, worst_mode_difference_mm = 0;
  std::size_t modes_apart = 0;  // farther apart than `mode_tolerance_mm`
  std::array<std::size_t, 20> apart_by_joint{};
  std::size_t sides_tipped = 0;  // leg pairs alike but for which side is which (a near tie)
  // Joints within 10 cm of the frames' own joints: by the runtime, by the double path.
  double runtime_within = 0, double_within = 0;
  bool passed(const ExportCheckOptions& options = {}) const;
  std::string describe() const;
};

// The double path's options as the contents' settings and joints give them (the same
// sample count, probe, vote capacity, bandwidths, iterations, legs by chain).
PredictOptions predict_options_of(const TrackerContents& contents);

// Runs both on `frames` (person-only depth, as the runtime's background-removed input); the
// forest must be the one the contents were exported from, votes dropped for the budget
// included. Throws std::invalid_argument when the runtime refuses the contents.
ExportCheck check_export(const TrackerContents& contents, const ForestD& forest,
                         const std::vector<LabelledFrame>& frames, const DepthCamera& camera,
                         const ExportCheckOptions& options = {});

}  // namespace puppet::trainer::tracker

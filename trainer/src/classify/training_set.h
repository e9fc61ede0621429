// What the classifier learns from: labelled user-frame sequences at the model rate, and the
// per-frame feature table built from them.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "classify/features.h"
#include "model/recording.h"

namespace puppet::trainer {

struct LabelledSequence {
  std::vector<formats::UserFrame> frames;  // at the model rate (resample_frames.h)
  int label = -1;                          // class index into the class names
  std::string subject;                     // who performs it; "" = unknown
  std::string source;                      // file (and segment) it came from, for reports
  // Per-frame labels overriding `label` when not empty (same length as frames): the idle
  // ends of an example (idle_leads.h), or -1 for frames that only warm the features up
  // (the frames before a segment inside a longer recording).
  std::vector<int> frame_labels;
  // An augmented copy (augment.h): the index of the example it was made from, whose fold it
  // shares and which alone is scored; -1 for an example as recorded.
  int origin = -1;

  int label_at(std::size_t frame) const {
    return frame_labels.empty() ? label : frame_labels[frame];
  }
};

// One row per labelled frame that has a body (features.h): the features and where the row
// came from.
struct FeatureTable {
  Eigen::MatrixXd x;                     // rows x features
  std::vector<int> label;                // class index per row
  std::vector<int> sequence;             // index into the sequences
  std::vector<std::size_t> frame;        // frame index within its sequence
  std::vector<std::size_t> body_frames;  // frames since the body began (features.h)
  std::vector<int> subject;              // index into `subjects`
  std::vector<int> origin;               // the row's recorded example (its sequence, or the
                                         // one an augmented copy came from)
  std::vector<std::string> subjects;     // distinct subjects in order of appearance ("" kept)

  std::size_t rows() const { return label.size(); }
  bool augmented(std::size_t row) const { return origin[row] != sequence[row]; }
};

// Runs a fresh FeatureExtractor over each sequence. Frames labelled -1 and frames without
// a body are left out (they still advance the features).
FeatureTable build_feature_table(const std::vector<LabelledSequence>& sequences,
                                 const FeatureSettings& settings);

// The table's rows in `keep` (indices), in that order; subjects renumbered to those kept.
FeatureTable select_rows(const FeatureTable& table, const std::vector<std::size_t>& keep);

}  // namespace puppet::trainer

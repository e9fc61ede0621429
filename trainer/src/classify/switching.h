// The runtime's class decision over time (no flicker, no unsure switches):
//   - a frame without a body keeps the current class;
//   - the frame's winner w (one-vs-one vote) challenges the current class c only when it
//     leads it: dec(w, c) >= rejection_margin, the pairwise decision value of w against c
//     (decision-value units; a margin of 1 is the SVM's own margin). Otherwise the frame
//     counts as c;
//   - a challenger becomes current after winning switch_frames frames in a row;
//   - the start class is the idle class (or "none yet" without one, when the first winner
//     counts as leading).
// The same rule, in the same order, is what the runtime implements.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "classify/svm_model.h"

namespace puppet::trainer {

struct SwitchingRule {
  std::size_t switch_frames = 3;
  double rejection_margin = 0.1;
};

// What the classifier said about one frame, independent of the model's own class order:
// pair values over class indices (a, b), a < b, numbered row by row (class_pair_index),
// positive favouring a; 0 for a pair the model does not have.
struct FrameDecision {
  bool has_body = false;
  int winner = -1;                  // class index
  std::vector<double> pair_values;  // classes * (classes - 1) / 2
};

FrameDecision frame_decision(const SvmModel& model, std::size_t classes, int winner,
                             const std::vector<double>& model_decision_values);

class ClassSwitch {
 public:
  ClassSwitch(const SwitchingRule& rule, std::size_t classes, int start_class);
  // The class in force after this frame.
  int step(const FrameDecision& frame);
  int current() const { return current_; }

 private:
  double lead(const FrameDecision& frame) const;

  SwitchingRule rule_;
  std::size_t classes_;
  int current_;
  int candidate_ = -1;
  std::size_t wins_ = 0;
};

std::vector<int> apply_switching(const std::vector<FrameDecision>& frames,
                                 const SwitchingRule& rule, std::size_t classes, int start_class);

// The rule (from a small grid: switch_frames 1..8, margin 0..1) that gives the most frames
// right after switching, over whole held-out sequences; ties keep the quicker rule. A value
// given in `fixed` stays as it is. truth[s][f] is the class of frame f of sequence s
// (-1: not scored).
struct FixedSwitching {
  std::optional<std::size_t> switch_frames;
  std::optional<double> rejection_margin;
};
SwitchingRule tune_switching(const std::vector<std::vector<FrameDecision>>& sequences,
                             const std::vector<std::vector<int>>& truth, std::size_t classes,
                             int start_class, const FixedSwitching& fixed = {});

}  // namespace puppet::trainer

#include "classify/switching.h"

#include <limits>

namespace puppet::trainer {

FrameDecision frame_decision(const SvmModel& model, std::size_t classes, int winner,
                             const std::vector<double>& model_decision_values) {
  FrameDecision f;
  f.has_body = true;
  f.winner = winner;
  f.pair_values.assign(classes * (classes - 1) / 2, 0.0);
  const std::size_t k = model.classes();
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = i + 1; j < k; ++j) {
      const auto a = static_cast<std::size_t>(model.labels[i]);
      const auto b = static_cast<std::size_t>(model.labels[j]);
      const double v = SvmModel::pair_value(model_decision_values, k, i, j);
      f.pair_values[class_pair_index(classes, std::min(a, b), std::max(a, b))] = a < b ? v : -v;
    }
  }
  return f;
}

ClassSwitch::ClassSwitch(const SwitchingRule& rule, std::size_t classes, int start_class)
    : rule_(rule), classes_(classes), current_(start_class) {}

double ClassSwitch::lead(const FrameDecision& frame) const {
  if (current_ < 0) return std::numeric_limits<double>::infinity();
  const auto w = static_cast<std::size_t>(frame.winner);
  const auto c = static_cast<std::size_t>(current_);
  const double v = frame.pair_values[class_pair_index(classes_, std::min(w, c), std::max(w, c))];
  return w < c ? v : -v;
}

int ClassSwitch::step(const FrameDecision& frame) {
  if (!frame.has_body || frame.winner < 0) return current_;
  if (frame.winner == current_ || lead(frame) < rule_.rejection_margin) {
    candidate_ = -1;
    wins_ = 0;
    return current_;
  }
  if (frame.winner == candidate_) {
    ++wins_;
  } else {
    candidate_ = frame.winner;
    wins_ = 1;
  }
  if (wins_ >= rule_.switch_frames) {
    current_ = candidate_;
    candidate_ = -1;
    wins_ = 0;
  }
  return current_;
}

std::vector<int> apply_switching(const std::vector<FrameDecision>& frames,
                                 const SwitchingRule& rule, std::size_t classes, int start_class) {
  ClassSwitch s(rule, classes, start_class);
  std::vector<int> out;
  out.reserve(frames.size());
  for (const FrameDecision& f : frames) out.push_back(s.step(f));
  return out;
}

SwitchingRule tune_switching(const std::vector<std::vector<FrameDecision>>& sequences,
                             const std::vector<std::vector<int>>& truth, std::size_t classes,
                             int start_class, const FixedSwitching& fixed) {
  const std::vector<std::size_t> frames_grid = fixed.switch_frames
                                                   ? std::vector<std::size_t>{*fixed.switch_frames}
                                                   : std::vector<std::size_t>{1, 2, 3, 4, 6, 8};
  const std::vector<double> margin_grid = fixed.rejection_margin
                                              ? std::vector<double>{*fixed.rejection_margin}
                                              : std::vector<double>{0.0, 0.1, 0.25, 0.5, 1.0};
  SwitchingRule best;
  long best_right = -1;
  for (std::size_t n : frames_grid) {
    for (double margin : margin_grid) {
      const SwitchingRule rule{n, margin};
      long right = 0;
      for (std::size_t s = 0; s < sequences.size(); ++s) {
        const std::vector<int> out = apply_switching(sequences[s], rule, classes, start_class);
        for (std::size_t f = 0; f < out.size(); ++f)
          right += truth[s][f] >= 0 && out[f] == truth[s][f];
      }
      if (right > best_right) {
        best_right = right;
        best = rule;
      }
    }
  }
  return best;
}

}  // namespace puppet::trainer

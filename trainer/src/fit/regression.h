// Step 2's regression for one character channel: p_c as a function of one user channel p_u
// over K aligned frames, in the form (paper, centred, affine) that predicts held-out frames
// best (docs/fit.md, "Regression").
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "fit/regression_forms.h"

namespace puppet::trainer {

struct RegressionOptions {
  std::vector<FitForm> forms{FitForm::Paper, FitForm::Centred, FitForm::Affine};
  std::size_t folds = 5;             // contiguous held-out blocks (at most K / 2)
  std::size_t min_frames = 12;       // fewer aligned frames: no fit
  double constant_range_rad = 1e-4;  // p_u varying less than this counts as constant
  double width_floor_rad = 0.01;     // B >= max(this, width_floor_fraction * range(p_u))
  double width_floor_fraction = 0.05;
  int starts = 3;  // Ceres runs per fit, from the best grid cells
  // A simpler form wins unless a more complex one is better on held-out frames by more than
  // max(tie_relative * best, tie_absolute_deg).
  double tie_relative = 0.02;
  double tie_absolute_deg = 0.01;
};

struct FormResult {
  FitForm form = FitForm::None;
  FormParams params{};         // fitted on all K frames
  double train_rms_deg = 0;    // on all K frames
  double heldout_rms_deg = 0;  // each block predicted by a fit on the other blocks
};

struct ChannelFit {
  FitForm form = FitForm::None;  // None: not fitted (see note); evaluates to 0 (rest)
  FormParams params{};
  double train_rms_deg = 0;
  double heldout_rms_deg = 0;
  std::vector<FormResult> forms;  // every form tried, in RegressionOptions::forms order
  std::size_t frames = 0;         // K
  std::size_t folds = 0;          // held-out blocks used
  std::string note;               // why the fit is degenerate, or empty
};

// p_u, p_c in radians. Throws std::invalid_argument for series of unequal length, a
// non-finite value, or bad options (folds < 2, no forms, form None). Degenerate data is not
// an error: K < min_frames gives form None, a constant p_u the constant form, with a note.
ChannelFit fit_channel(const std::vector<double>& p_u, const std::vector<double>& p_c,
                       const RegressionOptions& options = {});

// The fitted channel's p_c (radians) at p_u (radians); 0 for an unfitted channel.
double evaluate(const ChannelFit& fit, double p_u);

}  // namespace puppet::trainer

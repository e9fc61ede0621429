#include "fit/regression.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "fit/form_fit.h"
#include "model/geometry.h"

namespace puppet::trainer {

namespace {

std::string degrees_text(double radians) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g deg", formats::degrees(radians));
  return text;
}

double range_of(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *hi - *lo;
}

void check_inputs(const std::vector<double>& p_u, const std::vector<double>& p_c,
                  const RegressionOptions& options) {
  if (p_u.size() != p_c.size()) {
    throw std::invalid_argument("regression: " + std::to_string(p_u.size()) + " user values but " +
                                std::to_string(p_c.size()) + " character values");
  }
  for (std::size_t i = 0; i < p_u.size(); ++i) {
    if (!std::isfinite(p_u[i]) || !std::isfinite(p_c[i])) {
      throw std::invalid_argument("regression: frame " + std::to_string(i) +
                                  " has a non-finite value");
    }
  }
  if (options.folds < 2) throw std::invalid_argument("regression: folds must be at least 2");
  if (options.forms.empty()) throw std::invalid_argument("regression: no forms to choose from");
  for (FitForm form : options.forms) {
    if (form == FitForm::None) throw std::invalid_argument("regression: form 'none' is no form");
  }
}

// Contiguous blocks: neighbouring frames of a motion are nearly equal, so a random split
// would score a fit on frames it has all but seen. Block f is [f K / F, (f + 1) K / F).
FormResult fit_with_folds(FitForm form, const std::vector<double>& x, const std::vector<double>& y,
                          std::size_t folds, const FormBounds& bounds, int starts) {
  FormResult result;
  result.form = form;
  result.params = fit_form(form, x, y, bounds, starts);
  result.train_rms_deg = formats::degrees(rms_error(form, result.params, x, y));
  const std::size_t k = x.size();
  double squares = 0;
  for (std::size_t f = 0; f < folds; ++f) {
    const std::size_t first = f * k / folds, last = (f + 1) * k / folds;
    std::vector<double> train_x, train_y;
    for (std::size_t i = 0; i < k; ++i) {
      if (i >= first && i < last) continue;
      train_x.push_back(x[i]);
      train_y.push_back(y[i]);
    }
    const FormParams p = fit_form(form, train_x, train_y, bounds, starts);
    for (std::size_t i = first; i < last; ++i) {
      const double e = evaluate_form(form, p, x[i]) - y[i];
      squares += e * e;
    }
  }
  result.heldout_rms_deg = formats::degrees(std::sqrt(squares / static_cast<double>(k)));
  return result;
}

// The simplest form within the tie margin of the best held-out error.
const FormResult& choose(const std::vector<FormResult>& results, const RegressionOptions& o) {
  double best = results.front().heldout_rms_deg;
  for (const FormResult& r : results) best = std::min(best, r.heldout_rms_deg);
  const double margin = std::max(o.tie_relative * best, o.tie_absolute_deg);
  const FormResult* chosen = nullptr;
  for (const FormResult& r : results) {
    if (r.heldout_rms_deg > best + margin) continue;
    if (!chosen || form_parameter_count(r.form) < form_parameter_count(chosen->form)) {
      chosen = &r;
    }
  }
  return *chosen;
}

}  // namespace

ChannelFit fit_channel(const std::vector<double>& p_u, const std::vector<double>& p_c,
                       const RegressionOptions& options) {
  check_inputs(p_u, p_c, options);
  ChannelFit fit;
  fit.frames = p_u.size();
  if (fit.frames < std::max<std::size_t>(options.min_frames, 4)) {
    fit.note = "too few aligned frames: K = " + std::to_string(fit.frames) +
               ", a fit needs at least " + std::to_string(options.min_frames) +
               "; the channel stays at its rest value";
    return fit;
  }
  fit.folds = std::min(options.folds, fit.frames / 2);
  const FormBounds bounds = form_bounds(p_u, options.width_floor_rad, options.width_floor_fraction);
  std::vector<FitForm> forms = options.forms;
  const double user_range = range_of(p_u);
  if (user_range < options.constant_range_rad) {
    forms = {FitForm::Constant};
    fit.note =
        "p_u is constant (range " + degrees_text(user_range) + "): fitted a constant p_c, the mean";
  } else if (range_of(p_c) < options.constant_range_rad) {
    fit.note = "p_c is constant (range " + degrees_text(range_of(p_c)) +
               "): the examples do not move this channel";
  }
  for (FitForm form : forms) {
    fit.forms.push_back(fit_with_folds(form, p_u, p_c, fit.folds, bounds, options.starts));
  }
  const FormResult& chosen = choose(fit.forms, options);
  fit.form = chosen.form;
  fit.params = chosen.params;
  fit.train_rms_deg = chosen.train_rms_deg;
  fit.heldout_rms_deg = chosen.heldout_rms_deg;
  return fit;
}

double evaluate(const ChannelFit& fit, double p_u) {
  return evaluate_form(fit.form, fit.params, p_u);
}

}  // namespace puppet::trainer

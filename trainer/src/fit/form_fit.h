// Least-squares fit of one form to (p_u, p_c) samples. The affine and constant forms are
// solved in closed form; the paper and centred forms with Ceres (Levenberg-Marquardt inside
// bounds, on the Jacobian of fit/bell_curve_cost.h) from several starts (docs/fit.md, "Fitting").
#pragma once

#include <vector>

#include "fit/regression_forms.h"

namespace puppet::trainer {

// Box for the nonlinear forms' parameters. Taken from the whole channel's p_u, so every
// held-out fold fits the same family of curves.
struct FormBounds {
  double width_min = 0, width_max = 0;    // B
  double centre_min = 0, centre_max = 0;  // D (centred form)
  double level_max = 0;                   // |A|, |C|
};

// width_min = max(width_floor_rad, width_floor_fraction * range(p_u)); width_max = 10 times
// the larger of range(p_u) and max |p_u| (at least 10 width_min); D within one range of the
// data on either side; |A|, |C| <= 2 pi. p_u must not be empty.
FormBounds form_bounds(const std::vector<double>& p_u, double width_floor_rad,
                       double width_floor_fraction);

// Starts: the `starts` best cells of a grid over B (10 values, log-spaced over its bounds)
// and, for the centred form, D (11 values over its bounds), each cell with A and C solved by
// linear least squares (they enter linearly once B and D are fixed). x and y of equal,
// non-zero size.
FormParams fit_form(FitForm form, const std::vector<double>& x, const std::vector<double>& y,
                    const FormBounds& bounds, int starts);

// Root mean square of evaluate_form - y over the samples, in the channels' unit.
double rms_error(FitForm form, const FormParams& params, const std::vector<double>& x,
                 const std::vector<double>& y);

}  // namespace puppet::trainer

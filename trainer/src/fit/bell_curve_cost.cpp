#include "fit/bell_curve_cost.h"

#include <cstddef>

namespace puppet::trainer {

BellCurveCost::BellCurveCost(bool centred, const std::vector<double>& x,
                             const std::vector<double>& y)
    : x_(x), y_(y), centred_(centred) {
  set_num_residuals(static_cast<int>(x.size()));
  mutable_parameter_block_sizes()->push_back(centred ? 4 : 3);
}

// With g = 1 / (1 + s^2), s = (x - D) / B and q = A - C, r = q g + C - y and
//   dr/dA = g,   dr/dB = q 2 s^2 g^2 / B,   dr/dC = 1 - g,   dr/dD = q 2 s g^2 / B.
bool BellCurveCost::Evaluate(const double* const* parameters, double* residuals,
                             double** jacobians) const {
  const double* p = parameters[0];
  const double level = p[0], width = p[1], asymptote = p[2];
  const double centre = centred_ ? p[3] : 0.0;
  const double q = level - asymptote;
  const std::ptrdiff_t columns = centred_ ? 4 : 3;
  double* jacobian = jacobians != nullptr ? jacobians[0] : nullptr;
  for (std::size_t i = 0; i < x_.size(); ++i) {
    const double s = (x_[i] - centre) / width;
    const double g = 1 / (1 + s * s);
    residuals[i] = q * g + asymptote - y_[i];
    if (jacobian == nullptr) continue;
    double* row = jacobian + static_cast<std::ptrdiff_t>(i) * columns;
    const double by_centre = q * 2 * s * g * g / width;
    row[0] = g;
    row[1] = by_centre * s;
    row[2] = 1 - g;
    if (centred_) row[3] = by_centre;
  }
  return true;
}

}  // namespace puppet::trainer

#include "fit/form_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <ceres/ceres.h>
#include <Eigen/QR>

#include "fit/bell_curve_cost.h"
#include "model/geometry.h"

namespace puppet::trainer {

namespace {

constexpr int kWidthSteps = 10;
constexpr int kCentreSteps = 11;

// Least squares y ~ design * beta with the minimum-norm answer when the design is singular
// (a fold whose p_u does not vary).
Eigen::VectorXd least_squares(const Eigen::MatrixXd& design, const std::vector<double>& y) {
  const Eigen::Map<const Eigen::VectorXd> target(y.data(), static_cast<Eigen::Index>(y.size()));
  return design.completeOrthogonalDecomposition().solve(target);
}

FormParams fit_affine(const std::vector<double>& x, const std::vector<double>& y) {
  Eigen::MatrixXd design(static_cast<Eigen::Index>(x.size()), 2);
  for (std::size_t i = 0; i < x.size(); ++i) {
    design(static_cast<Eigen::Index>(i), 0) = x[i];
    design(static_cast<Eigen::Index>(i), 1) = 1;
  }
  const Eigen::VectorXd beta = least_squares(design, y);
  return {beta[0], beta[1], 0, 0};
}

FormParams fit_constant(const std::vector<double>& y) {
  double sum = 0;
  for (double v : y) sum += v;
  return {sum / static_cast<double>(y.size()), 0, 0, 0};
}

// The best A and C for fixed B and D, within the level bound.
FormParams levels_for(double width, double centre, const std::vector<double>& x,
                      const std::vector<double>& y, double level_max) {
  Eigen::MatrixXd design(static_cast<Eigen::Index>(x.size()), 2);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double s = (x[i] - centre) / width;
    const double g = 1 / (1 + s * s);
    design(static_cast<Eigen::Index>(i), 0) = g;
    design(static_cast<Eigen::Index>(i), 1) = 1 - g;
  }
  const Eigen::VectorXd beta = least_squares(design, y);
  return {std::clamp(beta[0], -level_max, level_max), width,
          std::clamp(beta[1], -level_max, level_max), centre};
}

// Refines a start in place; returns the final sum of squares / 2 (Ceres' cost).
double refine(bool centred, double* p, const std::vector<double>& x, const std::vector<double>& y,
              const FormBounds& bounds) {
  ceres::Problem problem;
  problem.AddResidualBlock(new BellCurveCost(centred, x, y), nullptr, p);
  problem.SetParameterLowerBound(p, 0, -bounds.level_max);
  problem.SetParameterUpperBound(p, 0, bounds.level_max);
  problem.SetParameterLowerBound(p, 1, bounds.width_min);
  problem.SetParameterUpperBound(p, 1, bounds.width_max);
  problem.SetParameterLowerBound(p, 2, -bounds.level_max);
  problem.SetParameterUpperBound(p, 2, bounds.level_max);
  if (centred) {
    problem.SetParameterLowerBound(p, 3, bounds.centre_min);
    problem.SetParameterUpperBound(p, 3, bounds.centre_max);
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  options.max_num_iterations = 200;
  options.function_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return summary.final_cost;
}

double sum_of_squares(FitForm form, const FormParams& params, const std::vector<double>& x,
                      const std::vector<double>& y) {
  double sum = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double e = evaluate_form(form, params, x[i]) - y[i];
    sum += e * e;
  }
  return sum;
}

FormParams fit_bell(FitForm form, const std::vector<double>& x, const std::vector<double>& y,
                    const FormBounds& bounds, int starts) {
  const bool centred = form == FitForm::Centred;
  struct Cell {
    FormParams params;
    double cost;
  };
  std::vector<Cell> grid;
  const double ratio = bounds.width_max / bounds.width_min;
  for (int w = 0; w < kWidthSteps; ++w) {
    const double width = bounds.width_min * std::pow(ratio, w / double(kWidthSteps - 1));
    for (int c = 0; c < (centred ? kCentreSteps : 1); ++c) {
      const double centre = centred ? bounds.centre_min + (bounds.centre_max - bounds.centre_min) *
                                                              c / double(kCentreSteps - 1)
                                    : 0.0;
      const FormParams p = levels_for(width, centre, x, y, bounds.level_max);
      grid.push_back({p, sum_of_squares(form, p, x, y)});
    }
  }
  const std::size_t keep = std::min(grid.size(), static_cast<std::size_t>(std::max(starts, 1)));
  std::partial_sort(grid.begin(), grid.begin() + static_cast<std::ptrdiff_t>(keep), grid.end(),
                    [](const Cell& a, const Cell& b) { return a.cost < b.cost; });
  FormParams best = grid.front().params;
  double best_cost = grid.front().cost;
  for (std::size_t s = 0; s < keep; ++s) {
    FormParams p = grid[s].params;
    refine(centred, p.data(), x, y, bounds);
    const double cost = sum_of_squares(form, p, x, y);
    if (cost < best_cost) {
      best_cost = cost;
      best = p;
    }
  }
  return best;
}

}  // namespace

FormBounds form_bounds(const std::vector<double>& p_u, double width_floor_rad,
                       double width_floor_fraction) {
  if (p_u.empty()) throw std::invalid_argument("form bounds of no samples");
  const auto [lo, hi] = std::minmax_element(p_u.begin(), p_u.end());
  const double range = *hi - *lo;
  const double reach = std::max(std::abs(*lo), std::abs(*hi));
  FormBounds b;
  b.width_min = std::max(width_floor_rad, width_floor_fraction * range);
  b.width_max = std::max(10 * std::max(range, reach), 10 * b.width_min);
  b.centre_min = *lo - range;
  b.centre_max = *hi + range;
  b.level_max = 2 * formats::kPi;
  return b;
}

FormParams fit_form(FitForm form, const std::vector<double>& x, const std::vector<double>& y,
                    const FormBounds& bounds, int starts) {
  if (x.size() != y.size() || x.empty()) {
    throw std::invalid_argument("fit_form: p_u and p_c must be non-empty and of equal length");
  }
  switch (form) {
    case FitForm::Constant:
      return fit_constant(y);
    case FitForm::Affine:
      return fit_affine(x, y);
    case FitForm::Paper:
    case FitForm::Centred:
      return fit_bell(form, x, y, bounds, starts);
    case FitForm::None:
      break;
  }
  return {0, 0, 0, 0};
}

double rms_error(FitForm form, const FormParams& params, const std::vector<double>& x,
                 const std::vector<double>& y) {
  if (x.empty()) return 0;
  return std::sqrt(sum_of_squares(form, params, x, y) / static_cast<double>(x.size()));
}

}  // namespace puppet::trainer

// The residuals of the paper and centred forms for Ceres, with the Jacobian written out:
// all K samples r_i = bell(A, B, C, x_i - D) - y_i in one block. One block of K rows instead
// of K blocks of one row: Ceres' per-block bookkeeping was most of the fit's time (the
// sample project's regression took 7 of its 8 s with one automatic-derivative block per
// sample). tests/trainer/test_fit_regression.cpp holds the Jacobian to Ceres' Jets.
#pragma once

#include <vector>

#include <ceres/cost_function.h>

namespace puppet::trainer {

class BellCurveCost : public ceres::CostFunction {
 public:
  // centred: four parameters (A, B, C, D); otherwise the paper's three (A, B, C), x unshifted.
  // x and y are borrowed: they must outlive the cost, as Ceres' Problem does.
  BellCurveCost(bool centred, const std::vector<double>& x, const std::vector<double>& y);

  bool Evaluate(const double* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  const std::vector<double>& x_;
  const std::vector<double>& y_;
  bool centred_;
};

}  // namespace puppet::trainer

// Scaling as svm-scale defines it (classify/feature_scaling.h) and the dimension reductions.
#include <catch2/catch.hpp>

#include "classify/dimension_reduction.h"
#include "classify/feature_scaling.h"

using namespace puppet::trainer;

TEST_CASE("scaling: svm-scale's formula, its ends, constants and values outside the range") {
  Eigen::MatrixXd x(4, 3);
  x << 1, 5, -2,  //
      3, 5, 0,    //
      2, 5, 6,    //
      5, 5, 2;
  const FeatureScaling s = fit_scaling(x);
  CHECK(s.min == std::vector<double>{1, 5, -2});
  CHECK(s.max == std::vector<double>{5, 5, 6});
  CHECK(s.apply(0, 1) == -1);  // the minimum maps exactly onto lower
  CHECK(s.apply(0, 5) == 1);   // the maximum exactly onto upper
  CHECK(s.apply(0, 3) == Approx(0));
  CHECK(s.apply(0, 2) == Approx(-1 + 2 * (2 - 1) / 4.0));
  CHECK(s.apply(2, 0) == Approx(-1 + 2 * (0 - -2) / 8.0));
  CHECK(s.apply(1, 5) == 0);  // constant in training: svm-scale leaves it out (0)
  CHECK(s.apply(1, 9) == 0);
  CHECK(s.apply(0, 9) == Approx(3));    // no clipping: 1 + 2 * (9 - 5) / 4
  CHECK(s.apply(0, -1) == Approx(-2));  // -1 + 2 * (-1 - 1) / 4
  const Eigen::MatrixXd scaled = s.apply_rows(x);
  CHECK(scaled.col(0).minCoeff() == -1);
  CHECK(scaled.col(0).maxCoeff() == 1);
  CHECK(scaled.col(2).minCoeff() == -1);
  CHECK(scaled.col(2).maxCoeff() == 1);

  FeatureScaling unit = fit_scaling(x, 0, 1);  // svm-scale -l 0 -u 1
  CHECK(unit.apply(0, 3) == Approx(0.5));
  CHECK(unit.apply(0, 1) == 0);
}

TEST_CASE("reduction: pca keeps the main directions within [-1, 1]; selection keeps features") {
  // Points along (1, 1, 0) with a little spread along (1, -1, 0), two classes apart on z.
  Eigen::MatrixXd x(40, 3);
  std::vector<int> y;
  for (int i = 0; i < 40; ++i) {
    const double t = (i - 20) / 10.0;
    const double small = (i % 4 - 1.5) * 0.02;
    x.row(i) << t + small, t - small, i % 2 ? 0.5 : -0.5;
    y.push_back(i % 2);
  }
  const DimensionReduction pca = fit_reduction(ReductionKind::Pca, 1, x, y);
  REQUIRE(pca.output_dims() == 1);
  const Eigen::MatrixXd p = pca.apply_rows(x);
  CHECK(p.cwiseAbs().maxCoeff() == Approx(1));
  // The first direction is (1, 1, 0) / sqrt 2 up to the common scale (z, nearly uncorrelated
  // with it, leaks in a little).
  CHECK(pca.matrix(0, 0) == Approx(pca.matrix(0, 1)).epsilon(0.02));
  CHECK(std::fabs(pca.matrix(0, 2)) < 0.05 * std::fabs(pca.matrix(0, 0)));
  CHECK((pca.apply(x.row(3).transpose()) - p.row(3).transpose()).norm() < 1e-12);

  const DimensionReduction sel = fit_reduction(ReductionKind::Selection, 1, x, y);
  REQUIRE(sel.selected == std::vector<int>{2});  // the only feature that tells the classes apart
  CHECK(sel.apply(x.row(5).transpose())(0) == x(5, 2));

  const DimensionReduction two = fit_reduction(ReductionKind::Selection, 2, x, y);
  REQUIRE(two.selected.size() == 2);
  CHECK(two.selected[0] == 2);  // columns 0 and 1 are correlated: 1 fills up only at the end
}

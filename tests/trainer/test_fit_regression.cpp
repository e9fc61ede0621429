#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>

#include <ceres/jet.h>

#include "fit/bell_curve_cost.h"
#include "fit/form_fit.h"
#include "fit/regression.h"
#include "model/geometry.h"

using namespace puppet;
using trainer::FitForm;

namespace {

constexpr double kNoise = 0.5 * formats::kPi / 180;  // 0.5 degree, a careful keyframer's wobble

// A user channel as a motion gives it: two and a half smooth sweeps over +-1.2 rad, so each
// contiguous held-out block lies within the range the other blocks cover.
std::vector<double> sweep(std::size_t k) {
  std::vector<double> x(k);
  for (std::size_t i = 0; i < k; ++i) {
    x[i] = 1.2 * std::sin(2 * formats::kPi * 2.5 * static_cast<double>(i) / static_cast<double>(k));
  }
  return x;
}

std::vector<double> noisy(FitForm form, const trainer::FormParams& p, const std::vector<double>& x,
                          unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0, kNoise);
  std::vector<double> y;
  for (double v : x) y.push_back(trainer::evaluate_form(form, p, v) + noise(random));
  return y;
}

// Standard deviations of the least-squares estimates at the true parameters, from the
// Jacobian (the asymptotic covariance noise^2 (J^T J)^-1), by central differences.
Eigen::VectorXd standard_errors(FitForm form, const trainer::FormParams& p,
                                const std::vector<double>& x) {
  const int n = trainer::form_parameter_count(form);
  Eigen::MatrixXd jacobian(static_cast<Eigen::Index>(x.size()), n);
  for (int k = 0; k < n; ++k) {
    trainer::FormParams up = p, down = p;
    const double h = 1e-6;
    up[static_cast<std::size_t>(k)] += h;
    down[static_cast<std::size_t>(k)] -= h;
    for (std::size_t i = 0; i < x.size(); ++i) {
      jacobian(static_cast<Eigen::Index>(i), k) =
          (trainer::evaluate_form(form, up, x[i]) - trainer::evaluate_form(form, down, x[i])) /
          (2 * h);
    }
  }
  const Eigen::MatrixXd covariance = kNoise * kNoise * (jacobian.transpose() * jacobian).inverse();
  return covariance.diagonal().cwiseSqrt();
}

trainer::RegressionOptions only(FitForm form) {
  trainer::RegressionOptions o;
  o.forms = {form};
  return o;
}

const trainer::FormResult& result_of(const trainer::ChannelFit& fit, FitForm form) {
  for (const auto& r : fit.forms) {
    if (r.form == form) return r;
  }
  FAIL("form not tried");
  return fit.forms.front();
}

}  // namespace

TEST_CASE("regression: the bell cost's written-out Jacobian is the automatic derivative") {
  // Reference: bell() itself on Ceres' dual numbers, one derivative per parameter.
  using Jet = ceres::Jet<double, 4>;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (const bool centred : {false, true}) {
    const int n = centred ? 4 : 3;
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<double> x(17), y(17);
      for (std::size_t i = 0; i < x.size(); ++i) {
        x[i] = 3 * unit(rng);
        y[i] = unit(rng);
      }
      // A and C anywhere in +-2 pi, B from 0.05 to 4, D within the samples.
      const std::array<double, 4> p = {6 * unit(rng), 2.025 + 1.975 * unit(rng), 6 * unit(rng),
                                       2 * unit(rng)};
      const trainer::BellCurveCost cost(centred, x, y);
      REQUIRE(cost.num_residuals() == 17);
      REQUIRE(cost.parameter_block_sizes() == std::vector<std::int32_t>{n});
      std::vector<double> residuals(x.size()), jacobian(x.size() * static_cast<std::size_t>(n));
      const double* blocks[] = {p.data()};
      double* jacobians[] = {jacobian.data()};
      REQUIRE(cost.Evaluate(blocks, residuals.data(), jacobians));
      const Jet a(p[0], 0), b(p[1], 1), c(p[2], 2), d = centred ? Jet(p[3], 3) : Jet(0.0);
      for (std::size_t i = 0; i < x.size(); ++i) {
        const Jet r = trainer::bell(a, b, c, Jet(x[i]) - d) - Jet(y[i]);
        CHECK(residuals[i] == Approx(r.a).margin(1e-12));
        for (int k = 0; k < n; ++k) {
          INFO("centred " << centred << ", trial " << trial << ", sample " << i << ", d/dp" << k);
          CHECK(jacobian[i * static_cast<std::size_t>(n) + static_cast<std::size_t>(k)] ==
                Approx(r.v[k]).epsilon(1e-12).margin(1e-12));
        }
      }
      // Without a Jacobian asked for, the residuals alone.
      std::vector<double> alone(x.size());
      REQUIRE(cost.Evaluate(blocks, alone.data(), nullptr));
      CHECK(alone == residuals);
    }
  }
}

TEST_CASE("regression: the paper and centred forms recover known parameters") {
  // Tolerance: 4 standard errors of each estimate (noise 0.5 deg, K = 300), from the
  // Jacobian at the true values. For an unbiased estimator each check then fails with
  // probability ~6e-5; five seeds are run, so a real bias or a wrong local minimum shows.
  const std::vector<double> x = sweep(300);
  struct Case {
    FitForm form;
    trainer::FormParams truth;
  };
  const Case cases[] = {{FitForm::Paper, {0.8, 0.35, -0.2, 0}},
                        {FitForm::Paper, {-0.3, 0.9, 0.5, 0}},
                        {FitForm::Centred, {0.6, 0.4, -0.1, 0.3}}};
  for (const Case& c : cases) {
    const Eigen::VectorXd se = standard_errors(c.form, c.truth, x);
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const auto fit = trainer::fit_channel(x, noisy(c.form, c.truth, x, seed), only(c.form));
      REQUIRE(fit.form == c.form);
      for (int k = 0; k < trainer::form_parameter_count(c.form); ++k) {
        INFO(trainer::form_name(c.form)
             << " seed " << seed << " parameter " << k << " se " << se[k]);
        // Only B's sign is free (the forms depend on B^2); the fit keeps B > 0.
        CHECK(fit.params[static_cast<std::size_t>(k)] ==
              Approx(c.truth[static_cast<std::size_t>(k)]).margin(4 * se[k]));
      }
      // The residual is the noise: RMS within 20% of 0.5 deg (its own spread is 4%).
      CHECK(fit.train_rms_deg == Approx(0.5).epsilon(0.2));
      CHECK(fit.frames == 300);
      CHECK(fit.note.empty());
    }
  }
}

TEST_CASE("regression: the affine map loses where the paper's form is true") {
  const std::vector<double> x = sweep(240);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const auto y = noisy(FitForm::Paper, {0.8, 0.35, -0.2, 0}, x, seed);
    const auto fit = trainer::fit_channel(x, y);
    INFO("seed " << seed);
    // The centred form can take D = 0 and match it, but its extra parameter buys nothing on
    // held-out frames: the tie goes to the paper's simpler form.
    CHECK(fit.form == FitForm::Paper);
    const double affine = result_of(fit, FitForm::Affine).heldout_rms_deg;
    CHECK(affine > 10 * fit.heldout_rms_deg);
    CHECK(fit.heldout_rms_deg < 0.7);
  }
}

TEST_CASE("regression: the affine map wins where the truth is affine") {
  const std::vector<double> x = sweep(240);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const auto y = noisy(FitForm::Affine, {0.6, -0.1, 0, 0}, x, seed);
    const auto fit = trainer::fit_channel(x, y);
    INFO("seed " << seed);
    CHECK(fit.form == FitForm::Affine);
    CHECK(fit.params[0] == Approx(0.6).margin(0.01));
    CHECK(fit.params[1] == Approx(-0.1).margin(0.01));
    // The paper's form is even in p_u: it cannot follow a slope through zero.
    CHECK(result_of(fit, FitForm::Paper).heldout_rms_deg > 5 * fit.heldout_rms_deg);
    CHECK(fit.heldout_rms_deg < 0.7);
  }
}

TEST_CASE("regression: the centred form wins where the bell is off centre") {
  const std::vector<double> x = sweep(240);
  const auto y = noisy(FitForm::Centred, {0.7, 0.3, 0.0, 0.6}, x, 9);
  const auto fit = trainer::fit_channel(x, y);
  CHECK(fit.form == FitForm::Centred);
  CHECK(fit.params[3] == Approx(0.6).margin(0.02));
  CHECK(result_of(fit, FitForm::Paper).heldout_rms_deg > 3 * fit.heldout_rms_deg);
}

TEST_CASE("regression: B stays above its floor on data with no bell") {
  const std::vector<double> x = sweep(120);
  std::vector<double> y(x.size(), 0.1);
  y[30] = 1.0;  // one stray frame a narrow spike could chase
  const auto fit = trainer::fit_channel(x, y, only(FitForm::Paper));
  const auto bounds = trainer::form_bounds(x, 0.01, 0.05);
  CHECK(bounds.width_min == Approx(0.05 * 2.4).epsilon(0.01));
  CHECK(fit.params[1] >= bounds.width_min);
  CHECK(std::isfinite(fit.params[0]));
  CHECK(std::abs(fit.params[0]) <= 2 * formats::kPi);
}

TEST_CASE("regression: degenerate data is fitted as far as it goes, with a message") {
  SECTION("too few frames") {
    const auto fit = trainer::fit_channel({0.1, 0.2, 0.3, 0.4, 0.5}, {1, 2, 3, 4, 5});
    CHECK(fit.form == FitForm::None);
    CHECK(fit.note.find("too few aligned frames: K = 5") == 0);
    CHECK(trainer::evaluate(fit, 0.3) == 0);
  }
  SECTION("a constant user channel fits a constant") {
    const std::vector<double> x(40, 0.25);
    std::vector<double> y;
    for (int i = 0; i < 40; ++i) y.push_back(0.5 + 0.01 * (i % 3 - 1));
    const auto fit = trainer::fit_channel(x, y);
    CHECK(fit.form == FitForm::Constant);
    CHECK(fit.params[0] == Approx(0.5).margin(1e-3));
    CHECK(trainer::evaluate(fit, 1.0) == Approx(0.5).margin(1e-3));
    CHECK(fit.note.find("p_u is constant") == 0);
  }
  SECTION("a constant character channel says so and takes the simplest form") {
    const std::vector<double> x = sweep(40);
    const auto fit = trainer::fit_channel(x, std::vector<double>(40, -0.2));
    CHECK(fit.form == FitForm::Affine);
    CHECK(fit.params[0] == Approx(0).margin(1e-12));
    CHECK(fit.train_rms_deg == Approx(0).margin(1e-9));
    CHECK(fit.note.find("p_c is constant") == 0);
  }
  SECTION("bad input is refused") {
    CHECK_THROWS_AS(trainer::fit_channel({1, 2}, {1}), std::invalid_argument);
    CHECK_THROWS_AS(trainer::fit_channel(sweep(20), std::vector<double>(20, std::nan(""))),
                    std::invalid_argument);
    trainer::RegressionOptions one_fold;
    one_fold.folds = 1;
    CHECK_THROWS_AS(trainer::fit_channel(sweep(20), sweep(20), one_fold), std::invalid_argument);
  }
}

TEST_CASE("regression: evaluate is the fitted curve") {
  const std::vector<double> x = sweep(100);
  const auto y = noisy(FitForm::Centred, {0.5, 0.4, -0.3, -0.2}, x, 4);
  const auto fit = trainer::fit_channel(x, y, only(FitForm::Centred));
  const auto& p = fit.params;
  for (double u : {-1.0, 0.0, 0.3, 2.0}) {
    const double s = (u - p[3]) / p[1];
    CHECK(trainer::evaluate(fit, u) == Approx((p[0] - p[2]) / (1 + s * s) + p[2]));
  }
  trainer::ChannelFit affine;
  affine.form = FitForm::Affine;
  affine.params = {2, 1, 0, 0};
  CHECK(trainer::evaluate(affine, 0.5) == 2);
}

// RegressionJob against the trainer's double-precision curves (trainer::evaluate_form) for
// random parameters in the ranges the trainer's fit produces (docs/fit.md, "Fitting"), over
// the whole range of p_u. Two errors are measured: the evaluation's own (against the exact
// curve of the quantised Q24 parameters, in LSB of q28) and the whole step's (against the
// trainer's curve with its double parameters, in degrees).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "double_quat.h"
#include "error_stats.h"
#include "fit/regression_forms.h"
#include "jobs/regression_job.h"

using namespace puppet;
using namespace puppet::rt;
using puppet::test::WorstError;

namespace {

constexpr double kQ28 = 268435456.0;
constexpr double kQ24 = 16777216.0;
constexpr double kPi = 3.14159265358979323846;

int32_t quantise_q24(double v) {
  return static_cast<int32_t>(std::lround(v * kQ24));
}

// A fitted channel as the trainer could produce it: p_u data over [lo, hi] within
// [-pi, pi], bounds from that range, parameters drawn inside the bounds.
struct RandomFit {
  trainer::FitForm form;
  trainer::FormParams params{};
  double lo, hi;
};

RandomFit random_fit(std::mt19937_64& rng, trainer::FitForm form) {
  std::uniform_real_distribution<double> unit(0, 1);
  RandomFit fit{form, {}, 0, 0};
  fit.lo = -kPi + unit(rng) * kPi;
  fit.hi = fit.lo + 1e-4 + unit(rng) * (kPi - fit.lo);
  const double range = fit.hi - fit.lo, reach = std::max(std::fabs(fit.lo), std::fabs(fit.hi));
  const double b_min = std::max(0.01, 0.05 * range);
  const double b_max = std::max(10 * std::max(range, reach), 10 * b_min);
  const double level = 2 * kPi;
  auto uniform = [&](double a, double b) { return a + (b - a) * unit(rng); };
  switch (form) {
    case trainer::FitForm::Constant:
      fit.params[0] = uniform(-kPi, kPi);
      break;
    case trainer::FitForm::Affine:
      // Least squares puts no bound on the slope; real channels turn at most a few times as
      // fast as their driver, but the draw goes to 20 and the intercept to 2 pi.
      fit.params[0] = uniform(-20, 20);
      fit.params[1] = uniform(-level, level);
      break;
    case trainer::FitForm::Paper:
    case trainer::FitForm::Centred:
      fit.params[0] = uniform(-level, level);
      fit.params[1] = b_min * std::pow(b_max / b_min, unit(rng));  // log-spaced, as the grid
      fit.params[2] = uniform(-level, level);
      if (form == trainer::FitForm::Centred) {
        fit.params[3] = uniform(fit.lo - range, fit.hi + range);
      }
      break;
    case trainer::FitForm::None:
      break;
  }
  return fit;
}

RegressionChannelRecord record_of(const RandomFit& fit) {
  RegressionChannelRecord r{};
  r.form = static_cast<uint8_t>(fit.form);
  const int used = trainer::form_parameter_count(fit.form);
  for (int i = 0; i < used; ++i) r.params[i] = quantise_q24(fit.params[i]);
  return r;
}

trainer::FormParams dequantised(const RegressionChannelRecord& r) {
  trainer::FormParams p{};
  for (int i = 0; i < 4; ++i) p[i] = r.params[i] / kQ24;
  return p;
}

struct FormErrors {
  WorstError evaluation;
  WorstError total;
  explicit FormErrors(const char* form)
      : evaluation(std::string(form) + ": against the quantised curve (LSB of q28)"),
        total(std::string(form) + ": against the trainer's double curve (degrees)") {}
};

void check_form(trainer::FitForm form, int fits, int samples) {
  std::mt19937_64 rng(0x5eed0000u + static_cast<unsigned>(form));
  FormErrors errors(trainer::form_name(form));
  for (int f = 0; f < fits; ++f) {
    const RandomFit fit = random_fit(rng, form);
    const RegressionChannelRecord r = record_of(fit);
    REQUIRE(regression_record_valid(r));
    const trainer::FormParams q = dequantised(r);
    for (int s = 0; s <= samples; ++s) {
      // The whole range of a user channel, [-pi, pi], and the fit's own data range.
      const double p_u =
          s % 2 == 0 ? -kPi + 2 * kPi * s / samples : fit.lo + (fit.hi - fit.lo) * s / samples;
      const int32_t p_u_q28 = static_cast<int32_t>(std::lround(p_u * kQ28));
      const double p_u_exact = p_u_q28 / kQ28;
      const double exact = trainer::evaluate_form(form, q, p_u_exact);
      if (std::fabs(exact) >= 7.99) continue;  // saturates: checked separately
      const int32_t got = evaluate_regression(r, p_u_q28);
      errors.evaluation.add(got - exact * kQ28, {f, s, p_u_q28});
      const double reference = trainer::evaluate_form(form, fit.params, p_u);
      errors.total.add((got / kQ28 - reference) * test::kRadToDeg, {f, s, p_u_q28});
    }
  }
  errors.evaluation.print();
  errors.total.print();
  // The bell's bound: 0.5 + 0.375 |A - C| LSB (regression_job.h), 5.2 at |A - C| = 4 pi.
  CHECK(errors.evaluation.worst() <=
        (form == trainer::FitForm::Affine || form == trainer::FitForm::Constant ? 0.5 : 5.2));
  CHECK(errors.total.worst() <= 0.005);
}

}  // namespace

TEST_CASE("the regression forms match the trainer's curves over the whole range of p_u") {
  check_form(trainer::FitForm::Constant, 2000, 10);
  check_form(trainer::FitForm::Affine, 4000, 400);
  check_form(trainer::FitForm::Paper, 4000, 400);
  check_form(trainer::FitForm::Centred, 4000, 400);
}

TEST_CASE("a bell stays between its centre and asymptote levels for every p_u") {
  // Any int32 p_u (beyond any angle) and extreme parameters: no overflow, no value outside
  // [min(A, C), max(A, C)] (the curve is a convex combination of the two).
  std::mt19937_64 rng(7);
  const int32_t extremes[] = {INT32_MIN, INT32_MIN + 1, -1, 0, 1, INT32_MAX};
  for (int f = 0; f < 2000; ++f) {
    RegressionChannelRecord r{};
    r.form = static_cast<uint8_t>(f % 2 ? RegressionForm::Paper : RegressionForm::Centred);
    r.params[0] = static_cast<int32_t>(rng());
    r.params[1] = 1 + static_cast<int32_t>(rng() % INT32_MAX);
    r.params[2] = static_cast<int32_t>(rng());
    r.params[3] =
        r.form == static_cast<uint8_t>(RegressionForm::Centred) ? static_cast<int32_t>(rng()) : 0;
    // Each level saturated to the angle range first: the value lies between the two.
    auto level = [](int32_t q24) {
      return std::clamp<int64_t>(q24 * int64_t{16}, INT32_MIN, INT32_MAX);
    };
    const int64_t lo = std::min(level(r.params[0]), level(r.params[2]));
    const int64_t hi = std::max(level(r.params[0]), level(r.params[2]));
    for (int s = 0; s < 20; ++s) {
      const int32_t p_u = s < 6 ? extremes[s] : static_cast<int32_t>(rng());
      const int64_t v = evaluate_regression(r, p_u);
      CHECK(v >= lo);
      CHECK(v <= hi);
    }
  }
  // Centred at p_u with B of one LSB: exactly A; far from it: C.
  RegressionChannelRecord r{};
  r.form = static_cast<uint8_t>(RegressionForm::Centred);
  r.params[0] = quantise_q24(1.0), r.params[1] = 1, r.params[2] = quantise_q24(-1.0);
  r.params[3] = quantise_q24(0.5);
  CHECK(evaluate_regression(r, static_cast<int32_t>(0.5 * kQ28)) == static_cast<int32_t>(kQ28));
  CHECK(evaluate_regression(r, static_cast<int32_t>(2.5 * kQ28)) == -static_cast<int32_t>(kQ28));
}

TEST_CASE("affine and constant values saturate at the angle range") {
  RegressionChannelRecord r{};
  r.form = static_cast<uint8_t>(RegressionForm::Affine);
  r.params[0] = INT32_MAX, r.params[1] = INT32_MAX;
  CHECK(evaluate_regression(r, INT32_MAX) == INT32_MAX);
  CHECK(evaluate_regression(r, INT32_MIN) == INT32_MIN);
  r.form = static_cast<uint8_t>(RegressionForm::Constant);
  r.params[0] = INT32_MIN, r.params[1] = 0;
  CHECK(evaluate_regression(r, 0) == INT32_MIN);
  r.params[0] = quantise_q24(-2.5);
  CHECK(evaluate_regression(r, 12345) == static_cast<int32_t>(std::lround(-2.5 * kQ28)));
}

TEST_CASE("RegressionJob writes each record's channel and leaves the rest at 0") {
  const angle_q28_t user[4] = {0, static_cast<int32_t>(0.3 * kQ28),
                               static_cast<int32_t>(-1.2 * kQ28), 0};
  RegressionChannelRecord records[3] = {};
  records[0].joint = 2, records[0].axis = 1, records[0].user_channel = 1;
  records[0].form = static_cast<uint8_t>(RegressionForm::Affine);
  records[0].params[0] = quantise_q24(2.0), records[0].params[1] = quantise_q24(0.1);
  records[1].joint = 0, records[1].axis = 2, records[1].user_channel = 2;
  records[1].form = static_cast<uint8_t>(RegressionForm::Paper);
  records[1].params[0] = quantise_q24(1.0), records[1].params[1] = quantise_q24(0.5);
  records[1].params[2] = quantise_q24(-0.25);
  records[2].joint = 2, records[2].axis = 0, records[2].user_channel = 3;
  records[2].form = static_cast<uint8_t>(RegressionForm::Constant);
  records[2].params[0] = quantise_q24(-0.75);
  RotVecQ28 out[3];
  for (RotVecQ28& v : out) v = {99, 99, 99};
  RegressionJob job;
  job.user_channels = {user, 4};
  job.channels = {records, 3};
  job.joints = {out, 3};
  REQUIRE(job.Run());
  auto near = [](int32_t got, double radians) { return std::fabs(got / kQ28 - radians) < 1e-7; };
  CHECK(near(out[2].y, 2.0 * 0.3 + 0.1));
  CHECK(near(out[0].z, (1.0 + 0.25) / (1 + (1.2 / 0.5) * (1.2 / 0.5)) - 0.25));
  CHECK(near(out[2].x, -0.75));
  CHECK((out[0].x == 0 && out[0].y == 0 && out[1].x == 0 && out[1].y == 0 && out[1].z == 0 &&
         out[2].z == 0));
  // A channel, joint or axis out of range, an unknown form, a bell of width 0, a stray
  // parameter or reserved field: refused, and nothing is written.
  out[1] = {5, 5, 5};
  auto refused = [&](auto&& spoil) {
    RegressionChannelRecord bad[3] = {records[0], records[1], records[2]};
    spoil(bad[1]);
    RegressionJob b = job;
    b.channels = {bad, 3};
    return !b.Validate() && !b.Run() && out[1].x == 5;
  };
  CHECK(refused([](RegressionChannelRecord& r) { r.user_channel = 4; }));
  CHECK(refused([](RegressionChannelRecord& r) { r.joint = 3; }));
  CHECK(refused([](RegressionChannelRecord& r) { r.axis = 3; }));
  CHECK(refused([](RegressionChannelRecord& r) { r.form = 5; }));
  CHECK(refused([](RegressionChannelRecord& r) { r.params[1] = 0; }));
  CHECK(refused([](RegressionChannelRecord& r) { r.params[3] = 1; }));
  CHECK(refused([](RegressionChannelRecord& r) { r.reserved = 1; }));
  RegressionJob no_output = job;
  no_output.joints = {nullptr, 3};
  CHECK(!no_output.Validate());
}

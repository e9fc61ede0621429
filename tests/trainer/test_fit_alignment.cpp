#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "fit/pair_alignment.h"
#include "fit/time_warping.h"

using namespace puppet;
using trainer::PairAlignMethod;
using trainer::UserChannels;

// A user motion of n frames whose channels follow two smooth, non-repeating signals of
// normalised time s in [0, 1].
static double first(double s) {
  return std::sin(2 * formats::kPi * 2.2 * s) + 0.4 * std::sin(2 * formats::kPi * 3.1 * s + 0.7);
}
static double second(double s) {
  return std::cos(2 * formats::kPi * 1.3 * s + 0.3) + 0.3 * std::sin(2 * formats::kPi * 4.3 * s);
}

static std::vector<UserChannels> user_motion(std::size_t n) {
  std::vector<UserChannels> rows(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(n - 1);
    rows[i].fill(0);
    rows[i][5] = first(s);
    rows[i][6] = 0.3 * second(s);
    rows[i][9] = first(s) - second(s);
  }
  return rows;
}

// The character performs the same motion on its own clock: character frame j shows the
// user's moment warp(j / (n - 1)). Its channels are other mixtures of the signals than the
// user's, one negated, plus noise: the two sides' own first components differ.
static double warp(double s) {
  return s + 0.25 * std::sin(formats::kPi * s) * (1 - s);
}

static std::vector<std::vector<double>> character_motion(std::size_t n, double noise) {
  std::mt19937 random(3);
  std::normal_distribution<double> jitter(0, noise);
  std::vector<std::vector<double>> rows(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double s = warp(static_cast<double>(j) / static_cast<double>(n - 1));
    rows[j] = {-2 * first(s) + jitter(random), 0.5 * second(s) + jitter(random), 0.1};
  }
  return rows;
}

TEST_CASE("alignment: resample stretches both sides to the longer length") {
  const auto user = user_motion(50);
  const std::vector<std::vector<double>> character = {{0.0}, {1.0}, {2.0}, {3.0}};
  const auto aligned = trainer::align_pair(user, character, PairAlignMethod::Resample);
  REQUIRE(aligned.user.size() == 50);
  REQUIRE(aligned.character.size() == 50);
  CHECK(aligned.method == PairAlignMethod::Resample);
  // The ends meet the ends, and a ramp stays a ramp.
  CHECK(aligned.character.front()[0] == 0);
  CHECK(aligned.character.back()[0] == Approx(3));
  for (std::size_t k = 0; k < 50; ++k) {
    CHECK(aligned.character[k][0] == Approx(3.0 * k / 49.0));
    CHECK(aligned.user[k][5] == user[k][5]);
  }
  CHECK(aligned.description.find("K = 50") != std::string::npos);
}

TEST_CASE("alignment: dtw recovers a non-uniform time stretch") {
  const std::size_t nu = 120, nc = 180;
  const auto user = user_motion(nu);
  const auto character = character_motion(nc, 0.01);
  trainer::AlignOptions options;
  options.user_channels = {5, 6, 9};
  const auto aligned = trainer::align_pair(user, character, PairAlignMethod::Dtw, options);
  REQUIRE(aligned.method == PairAlignMethod::Dtw);
  REQUIRE(aligned.user.size() >= nc);
  // The true user frame for each aligned character frame, against the path's.
  auto truth = [&](double character_frame) {
    return warp(character_frame / static_cast<double>(nc - 1)) * static_cast<double>(nu - 1);
  };
  std::vector<double> errors;
  for (std::size_t k = 0; k < aligned.user.size(); ++k) {
    errors.push_back(std::abs(aligned.user_frame[k] - truth(aligned.character_frame[k])));
  }
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2], p95 = errors[errors.size() * 95 / 100];
  double resample_worst = 0;
  const auto plain = trainer::align_pair(user, character, PairAlignMethod::Resample);
  for (std::size_t k = 0; k < plain.user.size(); ++k) {
    resample_worst =
        std::max(resample_worst, std::abs(plain.user_frame[k] - truth(plain.character_frame[k])));
  }
  INFO(aligned.description);
  INFO("dtw error median " << median << ", 95th percentile " << p95 << ", worst " << errors.back()
                           << " user frames; resample worst " << resample_worst);
  // A path step pairs whole frames, so half a frame of error is inherent; warping also
  // slips by a few frames where both signals turn together (at extrema neither value nor
  // slope tells frames apart). Within a frame on the median step, and at the worst step
  // under half the plain stretch's worst.
  CHECK(median <= 1.0);
  CHECK(errors.back() < 0.5 * resample_worst);
  CHECK(resample_worst > 10.0);
  CHECK(aligned.description.find("(of 3 / 2 varying standardised channels)") != std::string::npos);
  CHECK(aligned.description.find("dtw: user 120 frames, character 180 frames") == 0);
}

TEST_CASE("alignment: dtw with a band, and dtw without a varying signal falls back") {
  const auto user = user_motion(60);
  const auto character = character_motion(70, 0);
  trainer::AlignOptions banded;
  banded.dtw_band = 0.2;
  const auto aligned = trainer::align_pair(user, character, PairAlignMethod::Dtw, banded);
  CHECK(aligned.method == PairAlignMethod::Dtw);
  CHECK(aligned.description.find("band 0.2") != std::string::npos);
  const std::vector<std::vector<double>> still(30, std::vector<double>{0.5, 0.5});
  const auto fallback = trainer::align_pair(user, still, PairAlignMethod::Dtw);
  CHECK(fallback.method == PairAlignMethod::Resample);
  CHECK(fallback.user.size() == 60);
  CHECK(fallback.description.find("character side has no varying channel") != std::string::npos);
}

TEST_CASE("alignment: empty or ragged input is refused") {
  const auto user = user_motion(10);
  CHECK_THROWS_AS(trainer::align_pair({}, {{1.0}}, PairAlignMethod::Resample),
                  std::invalid_argument);
  CHECK_THROWS_AS(trainer::align_pair(user, {}, PairAlignMethod::Dtw), std::invalid_argument);
  CHECK_THROWS_AS(trainer::align_pair(user, {{1.0}, {1.0, 2.0}}, PairAlignMethod::Resample),
                  std::invalid_argument);
  trainer::AlignOptions bad;
  bad.user_channels = {60};
  CHECK_THROWS_AS(trainer::align_pair(user, {{1.0}, {2.0}}, PairAlignMethod::Dtw, bad),
                  std::invalid_argument);
}

TEST_CASE("time warping: the path of identical signals is the diagonal") {
  Eigen::MatrixXd a(6, 1), held(7, 1);
  a << 0, 1, 2, 1, 0, -1;
  held << 0, 1, 1, 2, 1, 0, -1;
  const trainer::WarpPath path = trainer::warp_path(a, a, 0);
  REQUIRE(path.a_index.size() == 6);
  for (std::size_t k = 0; k < 6; ++k) {
    CHECK(path.a_index[k] == k);
    CHECK(path.b_index[k] == k);
  }
  CHECK(path.cost == 0);
  // A repeated sample is absorbed at no cost.
  const trainer::WarpPath repeated = trainer::warp_path(a, held, 0);
  CHECK(repeated.cost == 0);
  CHECK(repeated.a_index.size() == 7);
  CHECK_THROWS_AS(trainer::warp_path(a, Eigen::MatrixXd(0, 1), 0), std::invalid_argument);
}

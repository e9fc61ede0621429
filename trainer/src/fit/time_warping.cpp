#include "fit/time_warping.h"

#include "fit/principal_signal.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace puppet::trainer {

WarpPath warp_path(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double band) {
  const std::size_t na = static_cast<std::size_t>(a.rows()),
                    nb = static_cast<std::size_t>(b.rows());
  if (na == 0 || nb == 0) throw std::invalid_argument("time warping of an empty signal");
  if (a.cols() != b.cols()) throw std::invalid_argument("time warping: different features");
  constexpr double kMaxCells = 25e6;  // 200 MB of path costs
  if (static_cast<double>(na) * static_cast<double>(nb) > kMaxCells) {
    throw std::invalid_argument("dtw: " + std::to_string(na) + " x " + std::to_string(nb) +
                                " frames is too many; trim the pair's frame ranges or resample");
  }
  // In units of b's frames; the staircase along the diagonal strays up to one slope from it.
  const double slope = na > 1 ? static_cast<double>(nb - 1) / static_cast<double>(na - 1) : 0;
  const double width = band > 0 ? std::max(band * static_cast<double>(nb - 1), slope + 1)
                                : std::numeric_limits<double>::infinity();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> total(na * nb, inf);
  auto at = [&](std::size_t i, std::size_t j) -> double& { return total[i * nb + j]; };
  for (std::size_t i = 0; i < na; ++i) {
    for (std::size_t j = 0; j < nb; ++j) {
      if (std::abs(static_cast<double>(j) - slope * static_cast<double>(i)) > width) continue;
      double before = 0;
      if (i > 0 || j > 0) {
        before = inf;
        if (i > 0) before = std::min(before, at(i - 1, j));
        if (j > 0) before = std::min(before, at(i, j - 1));
        if (i > 0 && j > 0) before = std::min(before, at(i - 1, j - 1));
      }
      at(i, j) =
          before + (a.row(static_cast<Eigen::Index>(i)) - b.row(static_cast<Eigen::Index>(j)))
                       .cwiseAbs()
                       .sum();
    }
  }
  WarpPath path;
  path.cost = at(na - 1, nb - 1);
  std::size_t i = na - 1, j = nb - 1;
  for (;;) {
    path.a_index.push_back(i);
    path.b_index.push_back(j);
    if (i == 0 && j == 0) break;
    // Back along the cheapest predecessor; the diagonal wins ties (the shorter path).
    if (i > 0 && j > 0 && at(i - 1, j - 1) <= std::min(at(i - 1, j), at(i, j - 1))) {
      --i;
      --j;
    } else if (i > 0 && (j == 0 || at(i - 1, j) <= at(i, j - 1))) {
      --i;
    } else {
      --j;
    }
  }
  std::reverse(path.a_index.begin(), path.a_index.end());
  std::reverse(path.b_index.begin(), path.b_index.end());
  return path;
}

Eigen::MatrixXd value_and_slope(const std::vector<double>& signal, double weight) {
  const std::size_t n = signal.size();
  std::vector<double> slope(n, 0.0);
  for (std::size_t i = 0; i < n && n > 1; ++i) {
    const std::size_t before = i > 0 ? i - 1 : 0, after = std::min(i + 1, n - 1);
    slope[i] = (signal[after] - signal[before]) / static_cast<double>(after - before);
  }
  standardise(slope);
  Eigen::MatrixXd features(static_cast<Eigen::Index>(n), 2);
  for (std::size_t i = 0; i < n; ++i) {
    features(static_cast<Eigen::Index>(i), 0) = signal[i];
    features(static_cast<Eigen::Index>(i), 1) = weight * slope[i];
  }
  return features;
}

}  // namespace puppet::trainer

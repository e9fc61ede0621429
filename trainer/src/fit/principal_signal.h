// Few signals that stand for many channels, for time warping: scores on the leading
// principal components of the standardised channels.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace puppet::trainer {

struct PrincipalScores {
  Eigen::MatrixXd scores;  // rows x components, each column standardised
  int channels_used = 0;   // channels that vary (standard deviation above 1e-9)
};

// rows: frames x channels. Every channel that varies is standardised; the scores on the
// first `components` principal components, largest first, each component's sign making its
// largest loading positive. Components carrying under 1% of the variance are left out (none
// at all when no channel varies).
PrincipalScores principal_scores(const Eigen::MatrixXd& rows, int components);

// Mean 0, standard deviation 1 (population); false (values left as they are) when they do
// not vary.
bool standardise(std::vector<double>& values);

}  // namespace puppet::trainer

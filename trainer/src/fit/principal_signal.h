// One 1-D signal that stands for many channels, for time warping: the scores on the first
// principal component of the standardised channels.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace puppet::trainer {

struct PrincipalSignal {
  std::vector<double> values;  // one per row, standardised (mean 0, standard deviation 1)
  int channels_used = 0;       // channels that vary (standard deviation above 1e-9)
};

// rows: frames x channels. Every channel that varies is standardised; the component's sign
// makes its largest loading positive. With no varying channel the signal is all zero.
PrincipalSignal principal_signal(const Eigen::MatrixXd& rows);

// Mean 0, standard deviation 1 (population); left as it is when it does not vary.
void standardise(std::vector<double>& values);

}  // namespace puppet::trainer

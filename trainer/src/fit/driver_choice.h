// Which user channel drives a character channel: each candidate is fitted on the pooled
// aligned rows where the joints it reads were seen, and the lowest held-out error wins.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fit/fit_pairs.h"
#include "fit/user_angles.h"

namespace puppet::trainer {

// The aligned rows of all pairs, pooled in pair order.
struct PooledRows {
  std::vector<UserChannels> user;
  std::vector<std::vector<double>> character;  // the matched joints' channels, 3 per match
  std::vector<std::uint32_t> seen;             // joints seen in the row's user frame(s)
};

struct DriverChoice {
  int user_channel = -1;
  std::vector<DriverCandidate> candidates;
  ChannelFit fit;
  std::vector<double> p_u, p_c;
  std::size_t dropped = 0;  // rows left out for the chosen driver (its joints not seen)
};

// Candidates must not be empty. On equal held-out errors the earlier candidate wins; a
// fitted candidate always beats an unfitted one.
DriverChoice choose_driver(const PooledRows& rows, std::size_t character_column,
                           const std::vector<int>& candidates, const RegressionOptions& options);

}  // namespace puppet::trainer

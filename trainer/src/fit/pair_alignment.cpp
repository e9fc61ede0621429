#include "fit/pair_alignment.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "fit/principal_signal.h"
#include "fit/time_warping.h"

namespace puppet::trainer {

namespace {

// The rows' chosen channels as a frames x channels matrix; all channels when none chosen.
template <typename Row>
Eigen::MatrixXd select(const std::vector<Row>& rows, std::vector<int> channels, int width,
                       const char* side) {
  if (channels.empty()) {
    for (int c = 0; c < width; ++c) channels.push_back(c);
  }
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()),
                    static_cast<Eigen::Index>(channels.size()));
  for (std::size_t k = 0; k < channels.size(); ++k) {
    if (channels[k] < 0 || channels[k] >= width) {
      throw std::invalid_argument(std::string("alignment: ") + side + " channel " +
                                  std::to_string(channels[k]) + " out of range");
    }
    for (std::size_t i = 0; i < rows.size(); ++i) {
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) =
          rows[i][static_cast<std::size_t>(channels[k])];
    }
  }
  return m;
}

// Position of row k of K in a series of n frames, by normalised time.
double resample_position(std::size_t k, std::size_t rows, std::size_t n) {
  if (rows < 2 || n < 2) return 0;
  return static_cast<double>(k) * static_cast<double>(n - 1) / static_cast<double>(rows - 1);
}

template <typename Row>
Row interpolate(const std::vector<Row>& rows, double position) {
  const std::size_t i = static_cast<std::size_t>(std::floor(position));
  const std::size_t next = std::min(i + 1, rows.size() - 1);
  const double t = position - static_cast<double>(i);
  Row out = rows[i];
  for (std::size_t c = 0; c < out.size(); ++c) out[c] += t * (rows[next][c] - rows[i][c]);
  return out;
}

std::vector<double> resample_signal(const std::vector<double>& s, std::size_t rows) {
  std::vector<double> out(rows);
  for (std::size_t k = 0; k < rows; ++k) {
    const double position = resample_position(k, rows, s.size());
    const std::size_t i = static_cast<std::size_t>(std::floor(position));
    const std::size_t next = std::min(i + 1, s.size() - 1);
    out[k] = s[i] + (position - static_cast<double>(i)) * (s[next] - s[i]);
  }
  return out;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += a[i] * b[i];
  return sum;  // both standardised: the sign is all that is used
}

std::string lengths(std::size_t nu, std::size_t nc) {
  return "user " + std::to_string(nu) + " frames, character " + std::to_string(nc) + " frames";
}

AlignedPair resample(const std::vector<UserChannels>& user,
                     const std::vector<std::vector<double>>& character) {
  AlignedPair out;
  const std::size_t rows = std::max(user.size(), character.size());
  for (std::size_t k = 0; k < rows; ++k) {
    out.user_frame.push_back(resample_position(k, rows, user.size()));
    out.character_frame.push_back(resample_position(k, rows, character.size()));
    out.user.push_back(interpolate(user, out.user_frame.back()));
    out.character.push_back(interpolate(character, out.character_frame.back()));
  }
  out.method = PairAlignMethod::Resample;
  out.description = "resample: " + lengths(user.size(), character.size()) +
                    " -> K = " + std::to_string(rows) + " (linear, by normalised time)";
  return out;
}

AlignedPair warp(const std::vector<UserChannels>& user,
                 const std::vector<std::vector<double>>& character, const AlignOptions& options) {
  const PrincipalSignal u =
      principal_signal(select(user, options.user_channels, kUserChannelCount, "user"));
  PrincipalSignal c =
      principal_signal(select(character, options.character_channels,
                              static_cast<int>(character.front().size()), "character"));
  if (u.channels_used == 0 || c.channels_used == 0) {
    AlignedPair out = resample(user, character);
    out.description = std::string("dtw not possible (the ") +
                      (u.channels_used == 0 ? "user" : "character") +
                      " side has no varying channel); " + out.description;
    return out;
  }
  // Principal components have no sign of their own: take the character's that correlates
  // positively with the user's once both are stretched to the same length.
  const std::size_t rows = std::max(user.size(), character.size());
  const bool flipped =
      correlation(resample_signal(u.values, rows), resample_signal(c.values, rows)) < 0;
  if (flipped) {
    for (double& v : c.values) v = -v;
  }
  const WarpPath path = warp_path(u.values, c.values, options.dtw_band);
  AlignedPair out;
  out.method = PairAlignMethod::Dtw;
  out.path_cost = path.cost;
  for (std::size_t k = 0; k < path.a_index.size(); ++k) {
    out.user_frame.push_back(static_cast<double>(path.a_index[k]));
    out.character_frame.push_back(static_cast<double>(path.b_index[k]));
    out.user.push_back(user[path.a_index[k]]);
    out.character.push_back(character[path.b_index[k]]);
  }
  char cost[96];
  std::snprintf(cost, sizeof cost, "path cost %.4g (%.4g per step, standardised units)", path.cost,
                path.cost / static_cast<double>(path.a_index.size()));
  out.description = "dtw: " + lengths(user.size(), character.size()) +
                    "; signals: first principal component of " + std::to_string(u.channels_used) +
                    " user / " + std::to_string(c.channels_used) +
                    " character standardised channels" +
                    (flipped ? " (character sign flipped)" : "") +
                    "; K = " + std::to_string(path.a_index.size()) + " path steps, " + cost;
  if (options.dtw_band > 0) {
    char band[48];
    std::snprintf(band, sizeof band, "; band %.3g", options.dtw_band);
    out.description += band;
  }
  return out;
}

}  // namespace

const char* align_method_name(PairAlignMethod method) {
  return method == PairAlignMethod::Dtw ? "dtw" : "resample";
}

AlignedPair align_pair(const std::vector<UserChannels>& user,
                       const std::vector<std::vector<double>>& character, PairAlignMethod method,
                       const AlignOptions& options) {
  if (user.empty()) throw std::invalid_argument("alignment: the user motion has no frames");
  if (character.empty()) {
    throw std::invalid_argument("alignment: the character motion has no frames");
  }
  for (const auto& row : character) {
    if (row.size() != character.front().size()) {
      throw std::invalid_argument("alignment: character rows of unequal length");
    }
  }
  return method == PairAlignMethod::Dtw ? warp(user, character, options)
                                        : resample(user, character);
}

}  // namespace puppet::trainer

#include "fit/driver_choice.h"

namespace puppet::trainer {

DriverChoice choose_driver(const PooledRows& rows, std::size_t character_column,
                           const std::vector<int>& candidates, const RegressionOptions& options) {
  DriverChoice best;
  for (int channel : candidates) {
    DriverChoice trial;
    trial.user_channel = channel;
    const std::uint32_t needed = user_channel_joints(channel);
    for (std::size_t i = 0; i < rows.user.size(); ++i) {
      if ((rows.seen[i] & needed) != needed) {
        ++trial.dropped;
        continue;
      }
      trial.p_u.push_back(rows.user[i][static_cast<std::size_t>(channel)]);
      trial.p_c.push_back(rows.character[i][character_column]);
    }
    trial.fit = fit_channel(trial.p_u, trial.p_c, options);
    best.candidates.push_back(
        {channel, trial.fit.form, trial.fit.heldout_rms_deg, trial.fit.frames});
    const bool fitted = trial.fit.form != FitForm::None;
    const bool best_fitted = best.user_channel >= 0 && best.fit.form != FitForm::None;
    const bool better = best.user_channel < 0 || (fitted && !best_fitted) ||
                        (fitted && trial.fit.heldout_rms_deg < best.fit.heldout_rms_deg);
    if (better) {
      trial.candidates = std::move(best.candidates);
      best = std::move(trial);
    }
  }
  return best;
}

}  // namespace puppet::trainer

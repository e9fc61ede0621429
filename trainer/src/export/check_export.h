// The export's check of its own model: the runtime (the real one, through its C API) runs on
// every training frame — the pairs' user recordings and every class example's recording —
// and each regression channel it computes is compared with the trainer's double-precision
// path on the same integer-millimetre positions: user_channels (fit/user_angles.h), then
// evaluate (fit/regression.h). Both sides read the same frame, so the difference is the
// runtime's arithmetic alone (docs/export.md, "Verification").
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "export/model_bytes.h"
#include "project/project.h"
#include "training/fit_project.h"

namespace puppet::trainer {

struct ChannelCheck {
  std::string name;             // "Ear1.L.x"
  double worst_deg = 0;         // largest |runtime - double| over the frames
  std::size_t worst_frame = 0;  // where (index over all frames run)
};

struct ExportCheck {
  std::size_t sequences = 0;
  std::size_t frames = 0;
  std::vector<ChannelCheck> channels;  // one per stored regression channel
  double worst_deg() const;
};

// Throws std::invalid_argument when the runtime refuses the model (it must not).
ExportCheck check_export(const ModelBytes& model, const FitResult& fit,
                         const formats::Project& project);

}  // namespace puppet::trainer

// The character's motion as CSV, one row per frame (docs/cli.md, "puppet-run MODEL
// RECORDING"): frame, time_s, class, root_x_mm, root_y_mm, root_z_mm, then <joint>.w, .x,
// .y, .z of every joint's local rotation (w x y z, Hamilton, as the model's skeleton orders
// them). And the per-frame classes alone: frame,class. Both written atomically.
#pragma once

#include <string>
#include <vector>

#include "model/motion.h"
#include "model/skeleton.h"

namespace puppet::drivers::io {

// classes[f] names the class in force in frame f ("" for none).
void write_motion_csv(const std::string& path, const formats::Skeleton& skeleton,
                      const formats::Motion& motion, const std::vector<std::string>& classes);

void write_classes_csv(const std::string& path, const std::vector<std::string>& classes);

}  // namespace puppet::drivers::io

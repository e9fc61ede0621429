// The picture `tracker eval --picture DIR` writes per kept frame, so a person can see where
// the tracker fails: the working depth in grey, the sampled pixels in their parts' colours,
// the reference skeleton in white and the tracked one over it (green tracked, yellow
// inferred, red not tracked), twice the working size.
#pragma once

#include <string>
#include <vector>

#include "image/png.h"
#include "tracker/eval/tracker_eval.h"

namespace puppet::trainer::tracker {

formats::RgbImage eval_picture(const EvalPicture& frame);

// DIR/<stem>-<frame>.png for each picture.
void write_eval_pictures(const std::string& dir, const std::string& stem,
                         const std::vector<EvalPicture>& pictures);

}  // namespace puppet::trainer::tracker

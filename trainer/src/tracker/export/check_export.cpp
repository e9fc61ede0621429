#include "tracker/export/check_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "puppet/tracker.h"

namespace puppet::trainer::tracker {

bool ExportCheck::passed(const ExportCheckOptions& o) const {
  return sample_mismatches == 0 && mean_mode_difference_mm <= o.mean_difference_mm &&
         static_cast<double>(modes_apart) <= o.modes_apart_share * static_cast<double>(joints);
}

std::string ExportCheck::describe() const {
  char text[320];
  std::snprintf(text, sizeof text,
                "%zu frames: %zu samples, %zu whose pixel or part differ; %zu joint modes, mean "
                "difference %.2f mm, worst %.1f mm, %zu farther apart than the tolerance",
                frames, samples, sample_mismatches, joints, mean_mode_difference_mm,
                worst_mode_difference_mm, modes_apart);
  std::string out = text;
  if (modes_apart) {
    out += " (by joint:";
    for (std::size_t j = 0; j < apart_by_joint.size(); ++j) {
      if (apart_by_joint[j])
        out += " " + std::to_string(j) + ":" + std::to_string(apart_by_joint[j]);
    }
    out += ")";
  }
  return out;
}

PredictOptions predict_options_of(const TrackerContents& c) {
  PredictOptions p;
  p.sample_pixels = c.settings.sample_pixels;
  p.far_mm = c.settings.probe_far_mm;
  p.iterations = c.settings.mean_shift_iterations;
  p.vote_capacity = c.settings.vote_capacity;
  p.legs_by_chain = true;
  for (std::size_t j = 0; j < 20; ++j) {
    p.bandwidth_mm[j] = c.joints[j].bandwidth_mm;
    const bool leg = (kLegsByChain >> j) & 1u;
    if (leg && (c.joints[j].flags & rtk::kJointSidesByChain) == 0) p.legs_by_chain = false;
  }
  return p;
}

ExportCheck check_export(const TrackerContents& contents, const ForestD& forest,
                         const std::vector<LabelledFrame>& frames, const DepthCamera& camera,
                         const ExportCheckOptions& options) {
  const PredictOptions predict = predict_options_of(contents);
  const ModelBytes bytes = tracker_file_bytes(contents);
  puppet_tracker_info info{};
  if (puppet_tracker_check(bytes.data(), bytes.size(), &info) != PUPPET_OK) {
    throw std::invalid_argument(std::string("the runtime refuses the exported tracker: ") +
                                info.message);
  }
  std::vector<std::uint64_t> workspace((info.workspace_bytes + 7) / 8);
  puppet_tracker* t = nullptr;
  if (puppet_tracker_init(workspace.data(), workspace.size() * 8, bytes.data(), bytes.size(), &t) !=
      PUPPET_OK) {
    throw std::invalid_argument("the exported tracker could not be laid out in its workspace");
  }
  ExportCheck c;
  double sum = 0;
  for (const LabelledFrame& f : frames) {
    puppet_tracker_reset(t);  // each frame on its own: no seed from a last frame
    puppet_depth_image image{};
    image.pixels = f.depth_mm.data();
    image.width = static_cast<std::uint16_t>(f.width);
    image.height = static_cast<std::uint16_t>(f.height);
    image.format = PUPPET_DEPTH_MM;
    image.flags = PUPPET_DEPTH_BACKGROUND_REMOVED;
    puppet_user_frame out{};
    if (puppet_tracker_step(t, &image, &out) != PUPPET_OK) {
      throw std::invalid_argument("the exported tracker refused a frame of " + f.source);
    }
    puppet_tracker_trace trace{};
    puppet_tracker_trace_get(t, &trace);
    // The double path takes over where the runtime's integer steps (the working image, the
    // foreground, the person) leave off: on the person the runtime chose.
    const std::size_t pixels = PUPPET_TRACKER_WIDTH * PUPPET_TRACKER_HEIGHT;
    std::vector<std::uint16_t> person(pixels, 0);
    for (std::size_t i = 0; i < pixels; ++i) {
      if (trace.mask[i] == 2) person[i] = trace.depth_mm[i];
    }
    const ForestPrediction d = predict_forest(forest, person, PUPPET_TRACKER_WIDTH,
                                              PUPPET_TRACKER_HEIGHT, camera, predict);
    ++c.frames;
    const std::size_t n = std::max<std::size_t>(trace.sampled_pixels, d.sample_pixel.size());
    c.samples += n;
    for (std::size_t k = 0; k < n; ++k) {
      const bool same = k < trace.sampled_pixels && k < d.sample_pixel.size() &&
                        trace.sample_pixel[k] == d.sample_pixel[k] &&
                        trace.sample_part[k] == d.sample_part[k];
      if (!same) ++c.sample_mismatches;
    }
    for (std::size_t j = 0; j < 20; ++j) {
      if (!d.joints[j].voted || trace.vote_confidence_q15[j] == 0) continue;
      const formats::Vec3 r{static_cast<double>(trace.vote_joint_mm[j][0]),
                            static_cast<double>(trace.vote_joint_mm[j][1]),
                            static_cast<double>(trace.vote_joint_mm[j][2])};
      const double diff = formats::norm(r - d.joints[j].position_mm);
      ++c.joints;
      sum += diff;
      c.worst_mode_difference_mm = std::max(c.worst_mode_difference_mm, diff);
      if (diff > options.mode_tolerance_mm) ++c.modes_apart, ++c.apart_by_joint[j];
    }
  }
  c.mean_mode_difference_mm = c.joints ? sum / static_cast<double>(c.joints) : 0;
  return c;
}

}  // namespace puppet::trainer::tracker

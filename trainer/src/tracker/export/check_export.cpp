#include "tracker/export/check_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "puppet/tracker.h"

namespace puppet::trainer::tracker {

bool ExportCheck::passed(const ExportCheckOptions& o) const {
  return sample_mismatches == 0 && median_mode_difference_mm <= o.median_difference_mm &&
         std::fabs(runtime_within - double_within) <= o.accuracy_difference;
}

std::string ExportCheck::describe() const {
  char text[400];
  std::snprintf(text, sizeof text,
                "%zu frames: %zu samples, %zu whose pixel or part differ; %zu joint modes, "
                "median difference %.2f mm, mean %.2f, worst %.1f, %zu farther apart than 20 mm, "
                "%zu leg pairs' sides tipped; within 10 cm of the frames' joints %.3f (runtime) "
                "and %.3f (double path)",
                frames, samples, sample_mismatches, joints, median_mode_difference_mm,
                mean_mode_difference_mm, worst_mode_difference_mm, modes_apart, sides_tipped,
                runtime_within, double_within);
  return text;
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
    if (c.joints[j].flags & rtk::kJointWithinReach) {
      p.within_reach |= 1u << j;
      p.reach_mm[j] = c.joints[j].bone_max_mm + c.joints[j].bandwidth_mm;
    }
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
  std::vector<double> differences;
  std::size_t truth = 0, runtime_near = 0, double_near = 0;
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
    const auto runtime_at = [&](std::size_t j) {
      return formats::Vec3{static_cast<double>(trace.vote_joint_mm[j][0]),
                           static_cast<double>(trace.vote_joint_mm[j][1]),
                           static_cast<double>(trace.vote_joint_mm[j][2])};
    };
    // A leg pair whose two modes agree with the sides the other way round: the chain's two
    // assignments cost nearly the same (a person turned side on), and the rounding tipped it.
    std::array<formats::Vec3, 20> doubles;
    for (std::size_t j = 0; j < 20; ++j) doubles[j] = d.joints[j].position_mm;
    for (std::size_t l = 13; l <= 15; ++l) {
      const std::size_t r = l + 4;
      if (!predict.legs_by_chain) break;
      const double tol = options.mode_tolerance_mm;
      const bool crossed = formats::norm(runtime_at(l) - doubles[r]) <= tol &&
                           formats::norm(runtime_at(r) - doubles[l]) <= tol;
      const bool straight = formats::norm(runtime_at(l) - doubles[l]) <= tol &&
                            formats::norm(runtime_at(r) - doubles[r]) <= tol;
      if (crossed && !straight) {
        std::swap(doubles[l], doubles[r]);
        ++c.sides_tipped;
      }
    }
    for (std::size_t j = 0; j < 20; ++j) {
      if (!d.joints[j].voted || trace.vote_confidence_q15[j] == 0) continue;
      const double diff = formats::norm(runtime_at(j) - doubles[j]);
      differences.push_back(diff);
      ++c.joints;
      sum += diff;
      c.worst_mode_difference_mm = std::max(c.worst_mode_difference_mm, diff);
      if (diff > options.mode_tolerance_mm) ++c.modes_apart, ++c.apart_by_joint[j];
    }
    for (std::size_t j = 0; j < 20; ++j) {
      ++truth;
      runtime_near += formats::norm(runtime_at(j) - f.joints[j]) < 100 ? 1 : 0;
      double_near += formats::norm(d.joints[j].position_mm - f.joints[j]) < 100 ? 1 : 0;
    }
  }
  c.mean_mode_difference_mm = c.joints ? sum / static_cast<double>(c.joints) : 0;
  if (!differences.empty()) {
    std::nth_element(differences.begin(),
                     differences.begin() + static_cast<std::ptrdiff_t>(differences.size() / 2),
                     differences.end());
    c.median_mode_difference_mm = differences[differences.size() / 2];
  }
  c.runtime_within = truth ? static_cast<double>(runtime_near) / truth : 0;
  c.double_within = truth ? static_cast<double>(double_near) / truth : 0;
  return c;
}

}  // namespace puppet::trainer::tracker

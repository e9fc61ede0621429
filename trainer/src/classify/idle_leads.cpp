#include "classify/idle_leads.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "classify/body_normaliser.h"

namespace puppet::trainer {

namespace {

using Pose = std::array<double, kPoseValues>;

double deviation(const Pose& a, const Pose& b) {
  double worst = 0;
  for (std::size_t j = 0; j < kPoseBones; ++j) {
    double d2 = 0;
    for (std::size_t axis = 0; axis < 3; ++axis) {
      const double d = a[3 * j + axis] - b[3 * j + axis];
      d2 += d * d;
    }
    worst = std::max(worst, std::sqrt(d2));
  }
  return worst;
}

// Frames (from the first of `order`) before the pose leaves its reference; order.size() when
// it never does.
std::size_t still_run(const std::vector<Pose>& poses, const std::vector<std::size_t>& order,
                      const IdleLeadSettings& s) {
  const std::size_t n_ref = std::min(s.reference_frames, order.size());
  if (n_ref == 0) return 0;
  Pose ref{};
  for (std::size_t i = 0; i < n_ref; ++i) {
    for (std::size_t v = 0; v < kPoseValues; ++v)
      ref[v] += poses[order[i]][v] / static_cast<double>(n_ref);
  }
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (deviation(poses[order[i]], ref) > s.still_distance) return i;
  }
  return order.size();
}

}  // namespace

IdleLeads find_idle_leads(const std::vector<formats::UserFrame>& frames,
                          const IdleLeadSettings& settings) {
  BodyNormaliser body;
  std::vector<Pose> poses;
  std::vector<std::size_t> forward;  // frames with a body, first to last
  for (std::size_t f = 0; f < frames.size(); ++f) {
    body.step(frames[f]);
    poses.push_back(body.pose());
    if (body.has_body()) forward.push_back(f);
  }
  IdleLeads leads;
  if (forward.empty()) return leads;
  const std::size_t in_run = still_run(poses, forward, settings);
  if (in_run == forward.size()) return leads;  // never leaves its pose
  std::vector<std::size_t> backward(forward.rbegin(), forward.rend());
  const std::size_t out_run = still_run(poses, backward, settings);
  // The end spans from the sequence's edge to its last still frame, less the margin.
  auto end_length = [&](std::size_t run, std::size_t span) -> std::size_t {
    if (run == 0 || span <= settings.margin_frames) return 0;
    const std::size_t n = span - settings.margin_frames;
    return n >= settings.min_frames ? n : 0;
  };
  leads.lead_in = end_length(in_run, in_run ? forward[in_run - 1] + 1 : 0);
  leads.lead_out = end_length(out_run, out_run ? frames.size() - backward[out_run - 1] : 0);
  const auto cap =
      static_cast<std::size_t>(settings.max_fraction * static_cast<double>(frames.size()));
  const std::size_t sum = leads.lead_in + leads.lead_out;
  if (sum > cap) {
    leads.lead_in = leads.lead_in * cap / sum;
    leads.lead_out = leads.lead_out * cap / sum;
  }
  return leads;
}

std::size_t move_idle_leads(std::vector<LabelledSequence>& sequences, int idle_class,
                            const IdleLeadSettings& settings) {
  std::size_t moved = 0;
  for (LabelledSequence& seq : sequences) {
    if (seq.label == idle_class || seq.frames.empty()) continue;
    // Only the labelled stretch has ends: warm-up frames before it (-1) are not the example.
    std::size_t first = 0;
    std::size_t last = seq.frames.size() - 1;
    while (first <= last && seq.label_at(first) < 0) ++first;
    while (last > first && seq.label_at(last) < 0) --last;
    if (first > last || seq.label_at(first) < 0) continue;
    const std::vector<formats::UserFrame> labelled(
        seq.frames.begin() + static_cast<std::ptrdiff_t>(first),
        seq.frames.begin() + static_cast<std::ptrdiff_t>(last) + 1);
    const IdleLeads leads = find_idle_leads(labelled, settings);
    if (leads.lead_in + leads.lead_out == 0) continue;
    if (seq.frame_labels.empty()) seq.frame_labels.assign(seq.frames.size(), seq.label);
    const std::size_t n = labelled.size();
    const std::size_t out_begin = n - leads.lead_out;
    const std::size_t idle_from = std::min(n, out_begin + settings.transition_frames);
    for (std::size_t i = 0; i < n; ++i) {
      int& label = seq.frame_labels[first + i];
      if (label < 0) continue;
      if (i < leads.lead_in || i >= idle_from) {
        label = idle_class;
        ++moved;
      } else if (i >= out_begin) {
        label = -1;
      }
    }
  }
  return moved;
}

int ensure_idle_class(std::vector<std::string>& class_names, int idle_class) {
  if (idle_class >= 0) return idle_class;
  class_names.push_back("idle");
  return static_cast<int>(class_names.size()) - 1;
}

}  // namespace puppet::trainer

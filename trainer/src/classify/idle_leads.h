// The still ends of an example: people stand for a moment before and after they perform
// (every MSR Action3D clip does), and those frames carry the action's label. Left there,
// they teach the classifier that standing is jogging (classifier-findings.md); moved to the
// idle class, they teach it what standing looks like.
//
// The rule, on the pose of the features (body_normaliser.h: unit bone directions):
//   - the lead-in reference is the mean pose of the first `reference_frames` frames with a
//     body; frame t deviates by d(t) = the largest distance of a bone's direction from its
//     reference direction (a chord: 0.25 is about 14 degrees);
//   - the lead-in ends `margin_frames` before the first frame with d(t) > still_distance
//     (the motion starts a little before it shows), and counts only when at least
//     `min_frames` long;
//   - the lead-out is the same from the end, against the mean of the last frames;
//   - an example that never leaves its reference pose has no ends (it is all one thing);
//   - the two ends together keep at most max_fraction of the example (shortened in
//     proportion), so every example keeps frames of its own action.
// When the ends move to the idle class, the first `transition_frames` of the lead-out (the
// features' window: it still holds the action) are left unlabelled (-1) rather than called
// idle: no causal feature can tell them from the action, and training them as idle would
// teach that the action's motion means standing.
#pragma once

#include <string>
#include <vector>

#include "classify/training_set.h"

namespace puppet::trainer {

struct IdleLeadSettings {
  double still_distance = 0.25;  // chord between unit directions (~14 degrees)
  std::size_t reference_frames = 5;
  std::size_t margin_frames = 3;  // at 30 fps, 0.1 s
  std::size_t min_frames = 6;
  double max_fraction = 0.75;
  std::size_t transition_frames = 30;  // set to the features' window
};

struct IdleLeads {
  std::size_t lead_in = 0;   // frames at the start
  std::size_t lead_out = 0;  // frames at the end
};

IdleLeads find_idle_leads(const std::vector<formats::UserFrame>& frames,
                          const IdleLeadSettings& settings = {});

// Labels the still ends of every example not already idle as `idle_class` (frame_labels),
// looking only at its labelled stretch (warm-up frames labelled -1 stay as they are), and the
// lead-out's transition as -1. Returns the frames moved to the idle class.
std::size_t move_idle_leads(std::vector<LabelledSequence>& sequences, int idle_class,
                            const IdleLeadSettings& settings = {});

// The idle class's index in class_names: the one given (>= 0), or a class named "idle"
// appended when there is none.
int ensure_idle_class(std::vector<std::string>& class_names, int idle_class);

}  // namespace puppet::trainer

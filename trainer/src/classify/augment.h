// Augmentation of the classifier's training examples (docs/classifier.md, "Augmentation"):
// copies of each example as another performer might do it, each copy labelled as its
// original (or as the original's mirror class) and remembering which example it came from,
// so cross-validation keeps a copy in its original's fold and never scores a copy.
//
//   mirror  left and right swapped (x negated, every joint renamed by side), as the runtime's
//           mirror does (docs/runtime/api.md): a left-handed visitor, a mirrored kiosk;
//   tempo   the take resampled to last 1/f as long (f > 1 faster), labels carried along;
//   size    every joint scaled by f about the point on the floor below the first frame's
//           hips: a smaller or taller performer making the same motion;
//   tilt    the sensor pitched by a few degrees (mounted higher looking down, or lower):
//           every joint turned about the camera's x axis;
//   amplitude  each frame's pose relative to the hips moved f times as far from the
//           example's mean pose: a small wave and a big one;
//   noise   Gaussian tracker noise of sigma mm on every coordinate, and joints dropped
//           (NotTracked for 5 frames) at 1 % of the frames, as a live tracker loses them.
//
// Augmented frames add training rows only: the reduced training set (k-means centres, as
// many as the budget allows support vectors) keeps the model's cost where the budget puts it.
#pragma once

#include <vector>

#include "classify/training_set.h"

namespace puppet::trainer {

// The defaults are measured (docs/classifier.md, "Augmentation"): the mirror images of
// left/right class pairs only. Every example's mirror wins the mirrored sets but costs
// right-handed ones at the default budget; the others measured no gain beyond the proxies'
// noise.
struct AugmentSettings {
  bool mirror = false;            // every example's mirror image
  bool mirror_paired = true;      // ... only of classes whose mirror class is another class
  std::vector<double> tempo;      // speed factors, one copy each (1 is skipped)
  std::vector<double> size;       // body-size factors, one copy each (1 is skipped)
  std::vector<double> tilt_deg;   // sensor pitch, one copy each (0 is skipped)
  std::vector<double> amplitude;  // motion amplitude factors, one copy each (1 is skipped)
  std::vector<double> noise_mm;   // noise sigma with dropped joints, one copy each (0 skipped)
  unsigned seed = 1;

  bool any() const {
    return mirror || mirror_paired || !tempo.empty() || !size.empty() || !tilt_deg.empty() ||
           !amplitude.empty() || !noise_mm.empty();
  }
};

// Kinect v1 frames with left and right swapped: x negated, each joint moved to its mirror.
formats::UserFrame mirrored_frame(const formats::UserFrame& frame);

// The sequence's mirror image; `mirror_class[c]` is the class a mirrored example of class c
// belongs to (empty: every class is its own mirror).
LabelledSequence mirrored_sequence(const LabelledSequence& sequence,
                                   const std::vector<int>& mirror_class);
// Played `speed` times as fast, at the same frame rate (`fps`).
LabelledSequence tempo_sequence(const LabelledSequence& sequence, double speed, double fps = 30);
// The performer scaled by `factor` about the floor point below the first frame's hips.
LabelledSequence scaled_sequence(const LabelledSequence& sequence, double factor);

// Seen by a sensor pitched `degrees` about its x axis (positive: the sensor looks down more).
LabelledSequence tilted_sequence(const LabelledSequence& sequence, double degrees);
// Each frame's pose about its hips `factor` times as far from the sequence's mean pose.
LabelledSequence amplitude_sequence(const LabelledSequence& sequence, double factor);
// Tracker noise of `sigma_mm` and dropped joints, deterministic for `seed`.
LabelledSequence noisy_sequence(const LabelledSequence& sequence, double sigma_mm, unsigned seed);

// The sequences followed by their copies: first the mirror images (when asked: of all, or of
// those whose class mirrors to another), then each
// tempo, size, tilt, amplitude and noise copy of every original and of every mirror image. A copy's
// `origin` is the index of the original it came from; originals keep origin -1.
std::vector<LabelledSequence> augment_sequences(const std::vector<LabelledSequence>& sequences,
                                                const AugmentSettings& settings,
                                                const std::vector<int>& mirror_class);

}  // namespace puppet::trainer

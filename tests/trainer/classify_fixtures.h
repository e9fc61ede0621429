// Synthetic Kinect v1 users for the classifier's tests: a standing person of adult
// proportions doing one of a few parametric motions, placed, turned and scaled like a
// visitor, with optional sensor noise. Deterministic for a seed.
#pragma once

#include <string>
#include <vector>

#include "classify/training_set.h"
#include "model/recording.h"

namespace puppet::test {

enum class SyntheticMotion { Still, WaveRight, PunchRight, Jog };
constexpr int kSyntheticMotions = 4;
const char* synthetic_motion_name(SyntheticMotion motion);

// Where and how big the visitor is, and how they move.
struct Visitor {
  double scale = 1;                       // body size relative to a 1.75 m adult
  double heading_deg = 0;                 // turn about the vertical (0: facing the sensor)
  formats::Vec3 position_mm{0, 0, 2500};  // root (mid-hips) in camera space
  double cycle_hz = 1;                    // speed of the motion
  double noise_mm = 0;                    // Gaussian sensor noise per coordinate
  unsigned seed = 1;
};

// `frames` frames at 30 fps; the still stretches before and after are part of them.
std::vector<formats::UserFrame> synthetic_frames(SyntheticMotion motion, const Visitor& visitor,
                                                 std::size_t frames, std::size_t still_before = 0,
                                                 std::size_t still_after = 0);

// The same frames moved rigidly (a turn about the vertical through the camera origin, then a
// shift) and scaled about the camera origin: what a different place and size look like.
std::vector<formats::UserFrame> transformed(const std::vector<formats::UserFrame>& frames,
                                            double turn_deg, const formats::Vec3& shift_mm,
                                            double scale);

// Examples of every motion by `subjects` visitors (their own size, place, heading, speed),
// `repetitions` each; labels are the SyntheticMotion values, subjects "s1", "s2", ...
std::vector<trainer::LabelledSequence> synthetic_training_set(int subjects, int repetitions,
                                                              std::size_t frames, double noise_mm,
                                                              unsigned seed);
std::vector<std::string> synthetic_class_names();

}  // namespace puppet::test

#include "classify_fixtures.h"

#include <cmath>
#include <random>

#include "model/joint_sets.h"

namespace puppet::test {

namespace kv1 = formats::kv1;
using formats::TrackingState;
using formats::UserFrame;
using formats::Vec3;

namespace {

constexpr double kFps = 30;

// A standing adult facing the sensor (the user's forward is camera -Z, the user's right is
// +X), root (mid-hips) at the origin, mm.
std::vector<Vec3> rest_pose() {
  std::vector<Vec3> p(kv1::Count);
  p[kv1::HipCenter] = {0, 20, 60};
  p[kv1::Spine] = {0, 200, 20};
  p[kv1::ShoulderCenter] = {0, 450, 0};
  p[kv1::Head] = {0, 650, 0};
  for (int side : {-1, 1}) {
    const bool right = side > 0;
    p[right ? kv1::HipRight : kv1::HipLeft] = {side * 100.0, 0, 0};
    p[right ? kv1::KneeRight : kv1::KneeLeft] = {side * 100.0, -430, 0};
    p[right ? kv1::AnkleRight : kv1::AnkleLeft] = {side * 100.0, -850, 0};
    p[right ? kv1::FootRight : kv1::FootLeft] = {side * 100.0, -900, -80};
    p[right ? kv1::ShoulderRight : kv1::ShoulderLeft] = {side * 180.0, 430, 0};
    p[right ? kv1::ElbowRight : kv1::ElbowLeft] = {side * 200.0, 150, 0};
    p[right ? kv1::WristRight : kv1::WristLeft] = {side * 210.0, -100, 0};
    p[right ? kv1::HandRight : kv1::HandLeft] = {side * 210.0, -180, 0};
  }
  return p;
}

void pose_arm(std::vector<Vec3>& p, const Vec3& elbow_offset, const Vec3& wrist_offset) {
  p[kv1::ElbowRight] = p[kv1::ShoulderRight] + elbow_offset;
  p[kv1::WristRight] = p[kv1::ElbowRight] + wrist_offset;
  p[kv1::HandRight] = p[kv1::WristRight] + wrist_offset * 0.3;
}

void lift_knee(std::vector<Vec3>& p, bool right, double angle) {
  const int hip = right ? kv1::HipRight : kv1::HipLeft;
  const int knee = right ? kv1::KneeRight : kv1::KneeLeft;
  const int ankle = right ? kv1::AnkleRight : kv1::AnkleLeft;
  const int foot = right ? kv1::FootRight : kv1::FootLeft;
  p[knee] = p[hip] + Vec3{0, -430 * std::cos(angle), -430 * std::sin(angle)};
  p[ankle] = p[knee] + Vec3{0, -420, 0};
  p[foot] = p[ankle] + Vec3{0, -50, -80};
}

// The body at phase `phase` (radians) of a motion, root at the origin.
std::vector<Vec3> body_at(SyntheticMotion motion, double phase, double& bounce) {
  std::vector<Vec3> p = rest_pose();
  bounce = 0;
  switch (motion) {
    case SyntheticMotion::Still:
      break;
    case SyntheticMotion::WaveRight:
      pose_arm(p, {120, 230, 0}, {180 * std::sin(phase), 220, 0});
      break;
    case SyntheticMotion::PunchRight: {
      const double reach = 0.5 + 0.5 * std::sin(phase);
      pose_arm(p, {60, -80 + 80 * reach, -250 * reach - 30}, {0, 20 * reach, -280 * reach - 60});
      break;
    }
    case SyntheticMotion::Jog:
      lift_knee(p, false, 0.9 * std::max(0.0, std::sin(phase)));
      lift_knee(p, true, 0.9 * std::max(0.0, -std::sin(phase)));
      bounce = 40 * std::fabs(std::sin(phase));
      break;
  }
  return p;
}

// Box-Muller on mt19937's specified output: the same noise on every platform.
double gaussian(std::mt19937& rng) {
  const double u1 = (static_cast<double>(rng()) + 1) / 4294967297.0;
  const double u2 = static_cast<double>(rng()) / 4294967296.0;
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * formats::kPi * u2);
}

Vec3 turn_about_vertical(const Vec3& v, double degrees) {
  const double a = formats::radians(degrees);
  return {std::cos(a) * v.x + std::sin(a) * v.z, v.y, -std::sin(a) * v.x + std::cos(a) * v.z};
}

}  // namespace

const char* synthetic_motion_name(SyntheticMotion motion) {
  switch (motion) {
    case SyntheticMotion::Still:
      return "still";
    case SyntheticMotion::WaveRight:
      return "wave";
    case SyntheticMotion::PunchRight:
      return "punch";
    case SyntheticMotion::Jog:
      return "jog";
  }
  return "?";
}

std::vector<UserFrame> synthetic_frames(SyntheticMotion motion, const Visitor& visitor,
                                        std::size_t frames, std::size_t still_before,
                                        std::size_t still_after) {
  std::mt19937 rng(visitor.seed);
  std::vector<UserFrame> out;
  for (std::size_t f = 0; f < frames; ++f) {
    const bool still = f < still_before || f + still_after >= frames;
    const double t = static_cast<double>(f) / kFps;
    const double phase =
        2 * formats::kPi * visitor.cycle_hz * (t - static_cast<double>(still_before) / kFps);
    double bounce = 0;
    const std::vector<Vec3> body = body_at(still ? SyntheticMotion::Still : motion, phase, bounce);
    UserFrame frame;
    frame.time_s = t;
    for (int j = 0; j < kv1::Count; ++j) {
      Vec3 p = turn_about_vertical(body[static_cast<std::size_t>(j)] + Vec3{0, bounce, 0},
                                   visitor.heading_deg);
      p = p * visitor.scale + visitor.position_mm;
      if (visitor.noise_mm > 0) {
        p = p + Vec3{gaussian(rng), gaussian(rng), gaussian(rng)} * visitor.noise_mm;
      }
      frame.position_mm.push_back(p);
      // As on the real data, the three midline joints come inferred.
      const bool midline = j == kv1::HipCenter || j == kv1::Spine || j == kv1::ShoulderCenter;
      frame.state.push_back(midline ? TrackingState::Inferred : TrackingState::Tracked);
    }
    out.push_back(std::move(frame));
  }
  return out;
}

std::vector<UserFrame> transformed(const std::vector<UserFrame>& frames, double turn_deg,
                                   const Vec3& shift_mm, double scale) {
  std::vector<UserFrame> out = frames;
  for (UserFrame& f : out) {
    for (Vec3& p : f.position_mm) p = turn_about_vertical(p, turn_deg) * scale + shift_mm;
  }
  return out;
}

std::vector<trainer::LabelledSequence> synthetic_training_set(int subjects, int repetitions,
                                                              std::size_t frames, double noise_mm,
                                                              unsigned seed) {
  std::mt19937 rng(seed);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng()) / 4294967296.0;
  };
  std::vector<trainer::LabelledSequence> out;
  for (int s = 0; s < subjects; ++s) {
    Visitor v;
    v.scale = uniform(0.8, 1.2);
    v.heading_deg = uniform(-30, 30);
    v.position_mm = {uniform(-500, 500), uniform(-200, 200), uniform(2000, 3500)};
    v.noise_mm = noise_mm;
    for (int r = 0; r < repetitions; ++r) {
      for (int m = 0; m < kSyntheticMotions; ++m) {
        v.cycle_hz = uniform(0.8, 1.3);
        v.seed = rng();
        trainer::LabelledSequence seq;
        seq.frames = synthetic_frames(static_cast<SyntheticMotion>(m), v, frames);
        seq.label = m;
        seq.subject = "s" + std::to_string(s + 1);
        seq.source = std::string(synthetic_motion_name(static_cast<SyntheticMotion>(m))) + " " +
                     seq.subject + " r" + std::to_string(r + 1);
        out.push_back(std::move(seq));
      }
    }
  }
  return out;
}

std::vector<std::string> synthetic_class_names() {
  std::vector<std::string> names;
  for (int m = 0; m < kSyntheticMotions; ++m)
    names.push_back(synthetic_motion_name(static_cast<SyntheticMotion>(m)));
  return names;
}

}  // namespace puppet::test

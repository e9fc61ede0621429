#include "performer.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "model/geometry.h"
#include "model/joint_sets.h"

namespace puppet::sample {

using formats::kPi;
using formats::TrackingState;
using formats::Vec3;
namespace kv1 = formats::kv1;

const char* act_label(Act act) {
  switch (act) {
    case Act::Idle:
      return "idle";
    case Act::RaiseBoth:
      return "raise-both";
    case Act::RaiseLeft:
      return "raise-left";
    case Act::RaiseRight:
      return "raise-right";
    case Act::LeanLeft:
      return "lean-left";
    case Act::LeanRight:
      return "lean-right";
    case Act::Walk:
      return "walk";
    case Act::Absent:
      return "absent";
  }
  return "?";
}

std::vector<Step> standard_script() {
  return {{Act::Idle, 3},      {Act::RaiseBoth, 3},  {Act::RaiseBoth, 3}, {Act::Idle, 2},
          {Act::RaiseLeft, 3}, {Act::RaiseRight, 3}, {Act::Idle, 2},      {Act::LeanLeft, 3},
          {Act::LeanRight, 3}, {Act::Idle, 2},       {Act::Walk, 8},      {Act::Idle, 3},
          {Act::Walk, 6},      {Act::Absent, 1.5},   {Act::Idle, 3},      {Act::RaiseBoth, 3},
          {Act::Walk, 5},      {Act::Idle, 3}};
}

namespace {

double deg(double d) {
  return d * kPi / 180.0;
}
// 0 -> 1 -> 0 over u in [0, 1], smooth at both ends and flat at the top.
double rise_and_fall(double u) {
  double s = std::sin(kPi * std::clamp(u, 0.0, 1.0));
  return s * s;
}

// The pose parameters of one instant.
struct PoseParams {
  double arm_left = 0, arm_right = 0;  // elevation, radians
  double lean = 0;                     // about the forward axis; + toward the user's right
  double walk = 0;                     // walking amplitude 0..1
  double walk_phase = 0;
  double sway = 0;
};

// Joint positions in the body frame (l = the user's left, u = up, f = forward), mm, feet on
// the floor at u = 0.
std::vector<Vec3> body_pose(const Performer& who, const PoseParams& p) {
  const double s = who.height_mm / 1750.0;
  std::vector<Vec3> j(kv1::Count);
  const double bob = 15 * s * p.walk * std::fabs(std::sin(p.walk_phase));
  const Vec3 hip{0, 980 * s + bob, 0};
  j[kv1::HipCenter] = hip;

  // Upper body, leaned about the forward axis through the hip centre.
  const double lean = p.lean + deg(1.5) * p.sway;
  auto upper = [&](Vec3 rel) {  // rotate l toward u by `lean`
    const double c = std::cos(lean), sn = std::sin(lean);
    return hip + Vec3{c * rel.x - sn * rel.y, sn * rel.x + c * rel.y, rel.z};
  };
  j[kv1::Spine] = upper({0, 170 * s, -15 * s});
  j[kv1::ShoulderCenter] = upper({0, 470 * s, 0});
  j[kv1::Head] = upper({0, 650 * s, 10 * s});

  auto arm = [&](int shoulder, int elbow, int wrist, int hand, double side, double elevation) {
    const Vec3 sh{side * 175 * s, 440 * s, 0};
    // Raised in a plane 30 degrees forward of the frontal plane; walking swings the arm
    // forward and back opposite to the leg on its side.
    const double swing = deg(22) * p.walk * std::sin(p.walk_phase + (side > 0 ? kPi : 0));
    auto dir = [&](double e) {
      return Vec3{side * std::sin(e) * std::cos(deg(30)) + side * 0.08,
                  -std::cos(e) * std::cos(swing),
                  std::sin(e) * std::sin(deg(30)) + std::sin(swing)};
    };
    auto unit = [](Vec3 v) { return v * (1.0 / formats::norm(v)); };
    const Vec3 e = sh + unit(dir(elevation)) * (285 * s);
    const Vec3 w = e + unit(dir(elevation + deg(12))) * (255 * s);
    const Vec3 h = w + unit(dir(elevation + deg(15))) * (85 * s);
    j[shoulder] = upper(sh);
    j[elbow] = upper(e);
    j[wrist] = upper(w);
    j[hand] = upper(h);
  };
  arm(kv1::ShoulderLeft, kv1::ElbowLeft, kv1::WristLeft, kv1::HandLeft, 1, p.arm_left);
  arm(kv1::ShoulderRight, kv1::ElbowRight, kv1::WristRight, kv1::HandRight, -1, p.arm_right);

  auto leg = [&](int hip_j, int knee, int ankle, int foot, double side) {
    const Vec3 hp = hip + Vec3{side * 100 * s, -70 * s, 0};
    // Walking in place: the thigh flexes forward on its half of the cycle, the shin hangs
    // back so the foot rises under the knee.
    const double flex =
        deg(50) * p.walk * std::max(0.0, std::sin(p.walk_phase + (side > 0 ? 0 : kPi)));
    const Vec3 k = hp + Vec3{0, -std::cos(flex), std::sin(flex)} * (430 * s);
    const Vec3 a = k + Vec3{0, -std::cos(flex * 0.9), -std::sin(flex * 0.9)} * (420 * s);
    j[hip_j] = hp;
    j[knee] = k;
    j[ankle] = a;
    j[foot] = a + Vec3{0, -35 * s, 110 * s};
  };
  leg(kv1::HipLeft, kv1::KneeLeft, kv1::AnkleLeft, kv1::FootLeft, 1);
  leg(kv1::HipRight, kv1::KneeRight, kv1::AnkleRight, kv1::FootRight, -1);
  return j;
}

}  // namespace

formats::Recording perform(const Performer& who, const std::vector<Step>& script, double fps,
                           PerformanceTruth* truth) {
  formats::Recording rec;
  rec.joints = formats::kinect_v1();
  rec.metadata = {{"dataset", "puppet-sample"},
                  {"subject", who.id},
                  {"source", "models/sample/generator (synthetic performer)"},
                  {"height_mm", std::to_string(static_cast<int>(who.height_mm))}};
  std::mt19937 rng(who.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);

  // Sensor 0.9 m above the floor, level; the user faces it. Body frame to camera space:
  // the user's left (+l) is the camera's -X, up is +Y, the user's forward is -Z.
  const double floor_y = -900;
  auto to_camera = [&](const Vec3& b) {
    return Vec3{-b.x + who.offset_x_mm, b.y + floor_y, who.distance_mm - b.z};
  };

  const int limbs[] = {kv1::HandLeft,  kv1::HandRight,  kv1::WristLeft, kv1::WristRight,
                       kv1::ElbowLeft, kv1::ElbowRight, kv1::FootLeft,  kv1::FootRight,
                       kv1::AnkleLeft, kv1::AnkleRight};
  std::vector<int> inferred_left(kv1::Count, 0);  // frames each joint stays inferred
  std::vector<Vec3> inferred_error(kv1::Count);
  double walk_phase = 0;
  std::size_t frame = 0;
  const double dt = 1.0 / fps;

  for (const Step& step : script) {
    const std::size_t n = static_cast<std::size_t>(std::lround(step.seconds * fps));
    formats::Segment seg{act_label(step.act), frame, frame + n - 1};
    for (std::size_t i = 0; i < n; ++i, ++frame) {
      const double u = (static_cast<double>(i) + 0.5) / static_cast<double>(n);
      const double t = static_cast<double>(frame) * dt;
      PoseParams p;
      p.sway = std::sin(2 * kPi * 0.23 * t) + 0.5 * std::sin(2 * kPi * 0.61 * t + 1);
      const double idle_arms = deg(4) + deg(2) * std::sin(2 * kPi * 0.3 * t);
      p.arm_left = p.arm_right = idle_arms;
      const double up = deg(who.raise_deg) * rise_and_fall(u);
      switch (step.act) {
        case Act::RaiseBoth:
          p.arm_left = p.arm_right = std::max(up, idle_arms);
          break;
        case Act::RaiseLeft:
          p.arm_left = std::max(up, idle_arms);
          break;
        case Act::RaiseRight:
          p.arm_right = std::max(up, idle_arms);
          break;
        case Act::LeanLeft:
          p.lean = -deg(who.lean_deg) * rise_and_fall(u);
          break;
        case Act::LeanRight:
          p.lean = deg(who.lean_deg) * rise_and_fall(u);
          break;
        case Act::Walk: {
          const double ramp = std::min({1.0, u * step.seconds / 0.6, (1 - u) * step.seconds / 0.6});
          p.walk = std::clamp(ramp, 0.0, 1.0);
          walk_phase += 2 * kPi * who.walk_cycle_hz * dt;
          break;
        }
        case Act::Idle:
        case Act::Absent:
          break;
      }
      p.walk_phase = walk_phase;

      formats::UserFrame uf;
      uf.time_s = t;
      uf.position_mm.resize(kv1::Count);
      uf.state.assign(kv1::Count, TrackingState::Tracked);
      if (step.act == Act::Absent) {
        uf.state.assign(kv1::Count, TrackingState::NotTracked);  // no skeleton: all zeros
      } else {
        const std::vector<Vec3> body = body_pose(who, p);
        if (uniform(rng) < who.dropouts_per_s * dt) {
          const int j = limbs[static_cast<int>(uniform(rng) * 10) % 10];
          inferred_left[j] = 5 + static_cast<int>(uniform(rng) * 15);
          inferred_error[j] = Vec3{gauss(rng), gauss(rng), gauss(rng)} * 35.0;
        }
        for (int j = 0; j < kv1::Count; ++j) {
          const bool limb = std::find(std::begin(limbs), std::end(limbs), j) != std::end(limbs);
          const double sigma = who.noise_mm * (limb ? 2.0 : 1.0);
          Vec3 noise{gauss(rng) * sigma, gauss(rng) * sigma, gauss(rng) * sigma};
          if (inferred_left[j] > 0) {
            --inferred_left[j];
            uf.state[j] = TrackingState::Inferred;
            noise = noise + inferred_error[j];
          }
          // The Kinect reports the hip centre and spine as inferred much of the time.
          if ((j == kv1::HipCenter || j == kv1::Spine) && uniform(rng) < 0.2) {
            uf.state[j] = TrackingState::Inferred;
          }
          uf.position_mm[j] = to_camera(body[j]) + noise;
        }
      }
      rec.frames.push_back(std::move(uf));
      if (truth) {
        truth->arms_up.push_back(0.5 * (p.arm_left + p.arm_right) / deg(who.raise_deg));
        truth->lean.push_back(p.lean / deg(who.lean_deg));
      }
    }
    rec.segments.push_back(seg);
  }
  return rec;
}

}  // namespace puppet::sample

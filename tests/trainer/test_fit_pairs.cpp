#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <stdexcept>

#include "fit/character_angles.h"
#include "fit/fit_pairs.h"
#include "fit_fixtures.h"
#include "model/joint_sets.h"

using namespace puppet;
using trainer::FitForm;
namespace kv1 = formats::kv1;

namespace {

// The user's left upper arm swings on both of its channels at once, at unrelated rates, so
// each channel is a decoy for the other.
double swing_a(double t) {
  return 0.6 * std::sin(2 * formats::kPi * 1.7 * t);
}
double swing_b(double t) {
  return 0.9 * std::sin(2 * formats::kPi * 1.1 * t + 0.5);
}

// The character's ear answers: about x with the paper's bell of swing_b, about y with an
// affine map of swing_a; z never moves.
double ear_x(double b) {
  return (0.7 - -0.1) / (1 + (b / 0.4) * (b / 0.4)) + -0.1;
}
double ear_y(double a) {
  return -0.8 * a + 0.05;
}

formats::Skeleton creature() {
  formats::Skeleton s;
  s.name = "rabbit";
  s.joints = {{"Root", -1, {0, 500, 0}, {}},
              {"Ear", 0, {20, 100, 0}, formats::axis_angle({0, 0, 1}, 0.3)},
              {"Tip", 1, {0, 150, 0}, {}, true}};
  return s;
}

// The user at normalised time t in [0, 1] of a 4 s take.
formats::UserFrame user_at(double t) {
  const trainer::SwingBasis& ref = trainer::user_bones()[kv1::ElbowLeft].reference;
  const Eigen::Vector3d v = swing_a(4 * t) * ref.a + swing_b(4 * t) * ref.b;
  std::vector<Eigen::Vector3d> p = test::rest_positions();
  test::rotate_below(
      p, kv1::ShoulderLeft,
      Eigen::AngleAxisd(v.norm(), test::rest_torso() * v.normalized()).toRotationMatrix());
  return test::frame_of(p, 4 * t);
}

formats::Recording user_take(std::size_t frames) {
  std::vector<formats::UserFrame> out;
  for (std::size_t i = 0; i < frames; ++i) {
    out.push_back(user_at(static_cast<double>(i) / static_cast<double>(frames - 1)));
  }
  return test::recording_of(out);
}

// The character's keyframes for the same take, `frames` long, showing the user's moment
// clock(s) at its normalised time s; 0.3 degree of noise on the keyed channels.
template <typename Clock>
formats::Motion character_take(std::size_t frames, Clock clock, unsigned seed) {
  const formats::Skeleton s = creature();
  formats::Motion m = formats::Motion::rest_pose(s, frames, 30);
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0, 0.3 * formats::kPi / 180);
  for (std::size_t f = 0; f < frames; ++f) {
    const double t = 4 * clock(static_cast<double>(f) / static_cast<double>(frames - 1));
    const double v[3] = {ear_x(swing_b(t)) + noise(random), ear_y(swing_a(t)) + noise(random), 0};
    m.rotation(f, 1) = trainer::character_rotation(s.joints[1], v);
  }
  return m;
}

double same_time(double s) {
  return s;
}
// The animator's own clock: up to half again as fast or as slow as the user's, in a full
// cycle over the take; still from 0 to 1.
double own_clock(double s) {
  return s + 0.08 * std::sin(2 * formats::kPi * s);
}

trainer::ExamplePair pair_of(const formats::Recording& user, const formats::Motion& character,
                             trainer::PairAlignMethod align = trainer::PairAlignMethod::Resample) {
  return {&user, &character, align, ""};
}

const trainer::FittedChannel& channel(const trainer::PairsFit& fit, const std::string& name) {
  for (const auto& c : fit.channels) {
    if (c.name == name) return c;
  }
  FAIL("no channel " << name);
  return fit.channels.front();
}

std::string driver(const trainer::FittedChannel& c) {
  return trainer::user_channel_name(c.user_channel);
}

}  // namespace

TEST_CASE("fit_pairs: each character channel finds its driver among the decoys") {
  const formats::Skeleton s = creature();
  const formats::Recording user1 = user_take(150), user2 = user_take(100);
  const formats::Motion ears1 = character_take(150, same_time, 1);
  const formats::Motion ears2 = character_take(160, same_time, 2);  // a slower clip
  const std::vector<trainer::ExamplePair> pairs = {
      {&user1, &ears1, trainer::PairAlignMethod::Resample, "wave"}, pair_of(user2, ears2)};
  const trainer::PairsFit fit = trainer::fit_pairs(s, pairs, {{kv1::ElbowLeft, 1}});
  REQUIRE(fit.channels.size() == 3);
  REQUIRE(fit.alignments.size() == 2);
  CHECK(fit.alignments[0].find("wave: resample: user 150 frames, character 150 frames") == 0);
  CHECK(fit.alignments[1].find("pair 2: resample") == 0);

  const auto& x = channel(fit, "Ear.x");
  CHECK(driver(x) == "ElbowLeft.swing_b");
  CHECK(x.fit.form == FitForm::Paper);
  CHECK(x.fit.heldout_rms_deg < 1.0);
  CHECK(x.fit.frames == 310);
  CHECK(x.p_u.size() == 310);
  REQUIRE(x.candidates.size() == 3);  // swing_a, swing_b and the swing angle
  // The decoys explain almost nothing.
  for (const auto& candidate : x.candidates) {
    if (candidate.user_channel != x.user_channel) {
      CHECK(candidate.heldout_rms_deg > 5 * x.fit.heldout_rms_deg);
    }
  }
  const auto& y = channel(fit, "Ear.y");
  CHECK(driver(y) == "ElbowLeft.swing_a");
  CHECK(y.fit.form == FitForm::Affine);
  CHECK(y.fit.params[0] == Approx(-0.8).margin(0.01));
  CHECK(!y.driver_fixed);
  const auto& z = channel(fit, "Ear.z");
  CHECK(z.fit.note.find("p_c is constant") == 0);
  bool noted = false;
  for (const auto& note : fit.notes) noted |= note.find("Ear.z <- ") == 0;
  CHECK(noted);
}

TEST_CASE("fit_pairs: a fixed driver is used as given") {
  const formats::Skeleton s = creature();
  const formats::Recording user = user_take(150);
  const formats::Motion ears = character_take(150, same_time, 3);
  const std::vector<trainer::ExamplePair> pairs = {pair_of(user, ears)};
  const trainer::PairsFit free = trainer::fit_pairs(s, pairs, {{kv1::ElbowLeft, 1}});
  const trainer::PairsFit fixed =
      trainer::fit_pairs(s, pairs, {{kv1::ElbowLeft, 1}},
                         {{"Ear", "x", "ElbowLeft.swing_a"}, {"Ear", "z", "HandRight.swing_b"}});
  const auto& x = channel(fixed, "Ear.x");
  CHECK(x.driver_fixed);
  CHECK(driver(x) == "ElbowLeft.swing_a");
  REQUIRE(x.candidates.size() == 1);
  CHECK(x.fit.heldout_rms_deg > 5 * channel(free, "Ear.x").fit.heldout_rms_deg);
  CHECK(driver(channel(fixed, "Ear.z")) == "HandRight.swing_b");
  bool noted = false;
  for (const auto& note : fixed.notes) {
    noted |= note.find("Ear.z: driven by HandRight.swing_b (fixed), not a channel of") == 0;
  }
  CHECK(noted);
}

TEST_CASE("fit_pairs: dtw aligns a clip keyed on its own clock") {
  const formats::Skeleton s = creature();
  const formats::Recording user = user_take(120);
  const formats::Motion ears = character_take(150, own_clock, 4);
  const trainer::PairsFit warped = trainer::fit_pairs(
      s, {pair_of(user, ears, trainer::PairAlignMethod::Dtw)}, {{kv1::ElbowLeft, 1}});
  const trainer::PairsFit stretched =
      trainer::fit_pairs(s, {pair_of(user, ears)}, {{kv1::ElbowLeft, 1}});
  INFO(warped.alignments[0]);
  CHECK(warped.alignments[0].find("pair 1: dtw:") == 0);
  const auto& y = channel(warped, "Ear.y");
  CHECK(driver(y) == "ElbowLeft.swing_a");
  // A path step pairs whole frames, so the user side is off by up to half a frame (uniform):
  // at swing_a's RMS rate (6.4 rad/s / sqrt 2, 30 fps) through the slope 0.8 that is
  // 0.8 * 0.151 rad * 0.289 = 2.0 degrees RMS. Within 1.5 times that floor.
  CHECK(y.fit.heldout_rms_deg < 3.0);
  CHECK(channel(stretched, "Ear.y").fit.heldout_rms_deg > 4 * y.fit.heldout_rms_deg);
}

TEST_CASE("fit_pairs: frames with the driver's joints untracked are left out") {
  const formats::Skeleton s = creature();
  formats::Recording user = user_take(100);
  for (std::size_t f = 10; f < 20; ++f) {
    user.frames[f].state[kv1::ShoulderLeft] = formats::TrackingState::NotTracked;
    user.frames[f].position_mm[kv1::ShoulderLeft] = {0, 0, 0};  // as a Kinect reports it
  }
  const formats::Motion ears = character_take(100, same_time, 5);
  const trainer::PairsFit fit = trainer::fit_pairs(s, {pair_of(user, ears)}, {{kv1::ElbowLeft, 1}});
  const auto& x = channel(fit, "Ear.x");
  CHECK(x.fit.frames == 90);
  CHECK(x.fit.heldout_rms_deg < 1.0);
  bool noted = false;
  for (const auto& note : fit.notes) {
    noted |= note ==
             "Ear.x <- ElbowLeft.swing_b: 10 of 100 aligned frames left out "
             "(joints not tracked)";
  }
  CHECK(noted);
}

TEST_CASE("fit_pairs: invalid input is refused with a reason") {
  const formats::Skeleton s = creature();
  const formats::Recording user = user_take(30);
  const formats::Motion ears = character_take(30, same_time, 6);
  const std::vector<trainer::JointMatch> match = {{kv1::ElbowLeft, 1}};
  auto refuses = [&](const std::vector<trainer::ExamplePair>& pairs,
                     const std::vector<trainer::JointMatch>& matches,
                     const std::vector<trainer::FixedDriver>& fixed, const std::string& reason) {
    try {
      trainer::fit_pairs(s, pairs, matches, fixed);
      FAIL("accepted; expected: " << reason);
    } catch (const std::invalid_argument& e) {
      CHECK(std::string(e.what()).find(reason) != std::string::npos);
    }
  };
  formats::Recording v2 = user;
  v2.joints = formats::kinect_v2();
  refuses({pair_of(v2, ears)}, match, {}, "the regression needs kinect-v1");
  formats::Recording empty = user;
  empty.frames.clear();
  refuses({pair_of(empty, ears)}, match, {}, "pair 1: the user recording has no frames");
  formats::Motion no_frames = ears;
  no_frames.rotations.clear();
  no_frames.translations.clear();
  refuses({pair_of(user, no_frames)}, match, {}, "has no frames");
  refuses({}, match, {}, "no paired examples");
  refuses({pair_of(user, ears)}, {}, {}, "no matched joints");
  refuses({pair_of(user, ears)}, {{kv1::ElbowLeft, 7}}, {}, "out of range");
  refuses({pair_of(user, ears)}, {{kv1::ElbowLeft, 1}, {kv1::HandLeft, 1}}, {}, "matched twice");
  refuses({pair_of(user, ears)}, match, {{"Ear", "x", "Elbow.swing_a"}}, "no user channel");
  refuses({pair_of(user, ears)}, match, {{"Ear", "w", "ElbowLeft.swing_a"}}, "x, y or z");
  refuses({pair_of(user, ears)}, match, {{"Root", "x", "ElbowLeft.swing_a"}}, "is not matched");
  refuses({pair_of(user, ears)}, match, {{"Tail", "x", "ElbowLeft.swing_a"}}, "no such character");
  refuses({pair_of(user, ears)}, match,
          {{"Ear", "x", "ElbowLeft.swing_a"}, {"Ear", "x", "ElbowLeft.swing_b"}}, "fixed twice");
}

TEST_CASE("fit_pairs: too few frames end in a note, not a failure") {
  const formats::Skeleton s = creature();
  const formats::Recording user = user_take(8);
  const formats::Motion ears = character_take(8, same_time, 7);
  const trainer::PairsFit fit = trainer::fit_pairs(s, {pair_of(user, ears)}, {{kv1::ElbowLeft, 1}});
  for (const auto& c : fit.channels) {
    CHECK(c.fit.form == FitForm::None);
    CHECK(c.fit.note.find("too few aligned frames: K = 8") == 0);
  }
}

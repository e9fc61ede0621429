// The classifier's features (classify/features.h): invariant to where the user stands, which
// way they face and how big they are; defects handled as documented; the runtime's state
// bound kept.
#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "classify/features.h"
#include "classify/idle_leads.h"
#include "classify_fixtures.h"
#include "model/joint_sets.h"

using namespace puppet;
using trainer::FeatureExtractor;
using trainer::FeatureSettings;

namespace {

std::vector<std::vector<double>> run(const std::vector<formats::UserFrame>& frames,
                                     const FeatureSettings& settings = {}) {
  return trainer::extract_features(frames, settings).rows;
}

double largest_difference(const std::vector<std::vector<double>>& a,
                          const std::vector<std::vector<double>>& b) {
  REQUIRE(a.size() == b.size());
  double worst = 0;
  for (std::size_t f = 0; f < a.size(); ++f) {
    REQUIRE(a[f].size() == b[f].size());
    for (std::size_t i = 0; i < a[f].size(); ++i)
      worst = std::max(worst, std::fabs(a[f][i] - b[f][i]));
  }
  return worst;
}

double largest_value(const std::vector<std::vector<double>>& a) {
  double m = 0;
  for (const auto& row : a) {
    for (double v : row) m = std::max(m, std::fabs(v));
  }
  return m;
}

}  // namespace

TEST_CASE("features: names, count and the runtime's state bound") {
  const FeatureExtractor e;
  const auto names = e.feature_names();
  CHECK(names.size() == e.feature_count());
  CHECK(std::set<std::string>(names.begin(), names.end()).size() == names.size());
  CHECK(e.feature_count() == 4 * 33 + 6);
  CHECK(e.window() >= 30);
  CHECK(e.state_bytes() <= 1536);
}

TEST_CASE(
    "features: the same motion anywhere, facing anywhere, at any size gives the same features") {
  test::Visitor v;
  v.heading_deg = 10;
  for (auto motion : {test::SyntheticMotion::WaveRight, test::SyntheticMotion::PunchRight,
                      test::SyntheticMotion::Jog}) {
    const auto frames = test::synthetic_frames(motion, v, 90);
    const auto base = run(frames);
    REQUIRE(largest_value(base) > 0.1);  // there is something to compare
    const auto moved = test::transformed(frames, 0, {700, -150, 900}, 1);
    const auto turned = test::transformed(frames, 35, {0, 0, 0}, 1);
    const auto child = test::transformed(frames, 0, {0, 0, 0}, 0.7);
    const auto all = test::transformed(frames, -25, {-400, 100, 600}, 1.25);
    CHECK(largest_difference(base, run(moved)) < 1e-9);
    CHECK(largest_difference(base, run(turned)) < 1e-9);
    CHECK(largest_difference(base, run(child)) < 1e-9);
    CHECK(largest_difference(base, run(all)) < 1e-9);
  }
}

TEST_CASE("features: different motions give different features") {
  const test::Visitor v;
  const auto wave = run(test::synthetic_frames(test::SyntheticMotion::WaveRight, v, 60));
  const auto jog = run(test::synthetic_frames(test::SyntheticMotion::Jog, v, 60));
  CHECK(largest_difference(wave, jog) > 0.5);
}

TEST_CASE("features: a still user has no motion, only a pose") {
  const auto rows = run(test::synthetic_frames(test::SyntheticMotion::Still, {}, 40));
  const FeatureExtractor e;
  const auto names = e.feature_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    const bool motion = names[i].rfind("motion.", 0) == 0 || names[i].rfind("spread.", 0) == 0 ||
                        names[i].rfind("root_", 0) == 0;
    if (motion) CHECK(std::fabs(rows.back()[i]) < 1e-9);
  }
  // The upper arm hangs down: its direction's y is close to -1.
  const auto at = std::find(names.begin(), names.end(), "pose.upper_arm_right.y") - names.begin();
  CHECK(rows.back()[static_cast<std::size_t>(at)] < -0.95);
}

TEST_CASE("features: an all-zero frame is refused and the pose held") {
  auto frames = test::synthetic_frames(test::SyntheticMotion::WaveRight, {}, 40);
  formats::UserFrame lost = frames[20];
  for (auto& p : lost.position_mm) p = {};
  for (auto& s : lost.state) s = formats::TrackingState::NotTracked;
  frames[20] = lost;
  FeatureExtractor e;
  std::vector<double> before;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const std::vector<double>& out = e.step(frames[f]);
    if (f == 19) before = out;
    if (f == 20) {
      CHECK_FALSE(e.accepted());
      CHECK(e.has_body());
      CHECK(out == before);
    }
    if (f == 21) CHECK(e.accepted());
  }
}

TEST_CASE("features: a root jump of more than a metre is a defect; a long loss forgets the body") {
  const auto frames = test::synthetic_frames(test::SyntheticMotion::Still, {}, 60);
  FeatureExtractor e;
  for (std::size_t f = 0; f < 10; ++f) e.step(frames[f]);
  const auto jumped = test::transformed({frames[10]}, 0, {1500, 0, 0}, 1);
  e.step(jumped[0]);
  CHECK_FALSE(e.accepted());
  e.step(frames[11]);
  CHECK(e.accepted());
  CHECK(e.body_frames() == 11);
  // 15 refused frames in a row (body_normaliser.h): the next body starts afresh.
  for (int i = 0; i < 15; ++i) e.step(jumped[0]);
  CHECK_FALSE(e.has_body());
  e.step(jumped[0]);
  CHECK(e.accepted());
  CHECK(e.body_frames() == 1);
}

TEST_CASE("features: a lost joint keeps its bone's last direction") {
  auto frames = test::synthetic_frames(test::SyntheticMotion::WaveRight, {}, 30);
  frames[15].state[formats::kv1::WristRight] = formats::TrackingState::NotTracked;
  frames[15].position_mm[formats::kv1::WristRight] = {};
  trainer::BodyNormaliser body;
  std::array<double, trainer::kPoseValues> before{};
  for (std::size_t f = 0; f <= 15; ++f) {
    body.step(frames[f]);
    if (f == 14) before = body.pose();
  }
  const std::size_t forearm = 3;  // forearm_right
  CHECK(trainer::pose_bone_names()[forearm] == std::string("forearm_right"));
  for (std::size_t axis = 0; axis < 3; ++axis)
    CHECK(body.pose()[3 * forearm + axis] == before[3 * forearm + axis]);
}

TEST_CASE("idle leads: the still ends of an example are found") {
  test::Visitor v;
  v.noise_mm = 5;
  const auto frames = test::synthetic_frames(test::SyntheticMotion::WaveRight, v, 150, 40, 30);
  const trainer::IdleLeads leads = trainer::find_idle_leads(frames);
  // The arm starts to rise at frame 40; the rule cuts `margin_frames` (3) before it shows.
  CHECK(leads.lead_in >= 30);
  CHECK(leads.lead_in <= 40);
  CHECK(leads.lead_out >= 20);
  CHECK(leads.lead_out <= 30);
  // A user who never moves has no ends to move: all of it is what it is.
  const auto still = test::synthetic_frames(test::SyntheticMotion::Still, v, 100);
  const trainer::IdleLeads none = trainer::find_idle_leads(still);
  CHECK(none.lead_in == 0);
  CHECK(none.lead_out == 0);
}

TEST_CASE("idle leads: moved to the idle class, with the lead-out's transition unlabelled") {
  test::Visitor v;
  trainer::LabelledSequence seq;
  seq.frames = test::synthetic_frames(test::SyntheticMotion::Jog, v, 160, 30, 60);
  seq.label = 1;
  std::vector<trainer::LabelledSequence> set{seq};
  trainer::IdleLeadSettings s;
  s.transition_frames = 20;
  const std::size_t moved = trainer::move_idle_leads(set, 0, s);
  const trainer::IdleLeads leads = trainer::find_idle_leads(seq.frames, s);
  REQUIRE(leads.lead_in > 0);
  REQUIRE(leads.lead_out > s.transition_frames);
  CHECK(moved == leads.lead_in + leads.lead_out - s.transition_frames);
  const auto& labels = set[0].frame_labels;
  CHECK(labels.front() == 0);
  CHECK(labels[leads.lead_in] == 1);
  CHECK(labels[160 - leads.lead_out] == -1);
  CHECK(labels.back() == 0);
}

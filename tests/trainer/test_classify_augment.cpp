// Augmentation (classify/augment.h): the mirror swaps sides exactly, tempo copies last as
// long as their speed says and keep their labels, size copies leave the features as they
// are (bone directions, root motion over body size), copies share their original's fold and
// are never scored, and a mirrored test set is told apart only when the mirror is trained.
#include <catch2/catch.hpp>

#include <cmath>

#include "classify/augment.h"
#include "classify/evaluation.h"
#include "classify/folds.h"
#include "classify_fixtures.h"
#include "model/joint_sets.h"

using namespace puppet;
using namespace puppet::trainer;
namespace kv1 = formats::kv1;

namespace {

LabelledSequence wave(double noise_mm = 0, unsigned seed = 1) {
  test::Visitor v;
  v.noise_mm = noise_mm;
  v.seed = seed;
  LabelledSequence s;
  s.frames = test::synthetic_frames(test::SyntheticMotion::WaveRight, v, 90, 10, 10);
  s.label = 1;
  s.subject = "a";
  s.frame_labels.assign(s.frames.size(), 1);
  for (std::size_t i = 0; i < 10; ++i) s.frame_labels[i] = -1;
  return s;
}

}  // namespace

TEST_CASE("augment: the mirror swaps left and right and negates x, twice is the original") {
  const LabelledSequence s = wave();
  const formats::UserFrame& f = s.frames[40];
  const formats::UserFrame m = mirrored_frame(f);
  CHECK(m.position_mm[kv1::HandLeft].x == -f.position_mm[kv1::HandRight].x);
  CHECK(m.position_mm[kv1::HandLeft].y == f.position_mm[kv1::HandRight].y);
  CHECK(m.position_mm[kv1::Head].x == -f.position_mm[kv1::Head].x);
  const formats::UserFrame back = mirrored_frame(m);
  for (std::size_t j = 0; j < f.position_mm.size(); ++j) {
    CHECK(back.position_mm[j].x == f.position_mm[j].x);
    CHECK(back.state[j] == f.state[j]);
  }
  // Class 1 mirrors to class 2: the copy and its frame labels say so, the warm-up stays -1.
  const LabelledSequence ms = mirrored_sequence(s, {0, 2, 1});
  CHECK(ms.label == 2);
  CHECK(ms.frame_labels[0] == -1);
  CHECK(ms.frame_labels[50] == 2);
}

TEST_CASE("augment: tempo copies last 1/f as long and carry their labels") {
  const LabelledSequence s = wave();
  const LabelledSequence fast = tempo_sequence(s, 1.5);
  const LabelledSequence slow = tempo_sequence(s, 0.75);
  CHECK(std::abs(static_cast<double>(fast.frames.size()) - 90 / 1.5) <= 1.5);
  CHECK(std::abs(static_cast<double>(slow.frames.size()) - 90 / 0.75) <= 1.5);
  REQUIRE(fast.frame_labels.size() == fast.frames.size());
  REQUIRE(slow.frame_labels.size() == slow.frames.size());
  // The 10 warm-up frames (1/3 s) stay warm-up at the new speed: 7 fast, 13 slow.
  CHECK(fast.frame_labels[6] == -1);
  CHECK(fast.frame_labels[8] == 1);
  CHECK(slow.frame_labels[12] == -1);
  CHECK(slow.frame_labels[14] == 1);
  CHECK(fast.frames[1].time_s - fast.frames[0].time_s == Approx(1.0 / 30));
}

TEST_CASE("augment: a larger or smaller performer has the same features") {
  const LabelledSequence s = wave(4, 7);
  const SequenceFeatures a = extract_features(s.frames, {});
  for (double f : {0.7, 1.3}) {
    const SequenceFeatures b = extract_features(scaled_sequence(s, f).frames, {});
    REQUIRE(a.rows.size() == b.rows.size());
    double worst = 0;
    for (std::size_t i = 0; i < a.rows.size(); ++i) {
      CHECK(a.has_body[i] == b.has_body[i]);
      for (std::size_t k = 0; k < a.rows[i].size(); ++k) {
        worst = std::max(worst, std::abs(a.rows[i][k] - b.rows[i][k]));
      }
    }
    CHECK(worst < 1e-9);
  }
}

TEST_CASE("augment: tilt, amplitude and noise copies") {
  const LabelledSequence s = wave();
  const LabelledSequence t = tilted_sequence(s, 10);
  // A turn: distances from the sensor stay, heights change.
  const auto& p = s.frames[40].position_mm[kv1::Head];
  const auto& q = t.frames[40].position_mm[kv1::Head];
  CHECK(std::sqrt(q.y * q.y + q.z * q.z) == Approx(std::sqrt(p.y * p.y + p.z * p.z)));
  CHECK(q.y != Approx(p.y));
  // Amplitude 2: the hand twice as far from its mean place about the hips; 1 is the original.
  const LabelledSequence a1 = amplitude_sequence(s, 1);
  CHECK(a1.frames[40].position_mm[kv1::HandRight].x ==
        Approx(s.frames[40].position_mm[kv1::HandRight].x));
  const LabelledSequence a2 = amplitude_sequence(s, 2);
  const auto spread = [](const LabelledSequence& seq) {
    double lo = 1e9, hi = -1e9;
    for (const auto& f : seq.frames) {
      lo = std::min(lo, f.position_mm[kv1::HandRight].x - f.position_mm[kv1::HipRight].x);
      hi = std::max(hi, f.position_mm[kv1::HandRight].x - f.position_mm[kv1::HipRight].x);
    }
    return hi - lo;
  };
  CHECK(spread(a2) == Approx(2 * spread(s)).epsilon(0.01));
  // Noise: every tracked coordinate moves, about 1 % of joint frames start a 5-frame drop.
  const LabelledSequence n = noisy_sequence(s, 10, 3);
  std::size_t lost = 0, joints = 0;
  for (std::size_t i = 0; i < n.frames.size(); ++i) {
    for (std::size_t j = 0; j < n.frames[i].state.size(); ++j) {
      ++joints;
      lost += n.frames[i].state[j] == formats::TrackingState::NotTracked;
    }
  }
  CHECK(lost > 0);
  CHECK(lost < joints / 8);
  CHECK(noisy_sequence(s, 10, 3).frames[40].position_mm[5].x == n.frames[40].position_mm[5].x);
}

TEST_CASE("augment: copies follow their original's fold and are never held out") {
  auto set = test::synthetic_training_set(3, 1, 40, 0, 5);
  AugmentSettings aug;
  aug.mirror = true;
  aug.tempo = {0.8, 1.25};
  const auto all = augment_sequences(set, aug, {});
  REQUIRE(all.size() == set.size() * 2 * 3);
  for (std::size_t i = 0; i < set.size(); ++i) CHECK(all[i].origin == -1);
  for (std::size_t i = set.size(); i < all.size(); ++i) {
    REQUIRE(all[i].origin >= 0);
    CHECK(all[i].subject == set[static_cast<std::size_t>(all[i].origin)].subject);
  }
  // Paired: only the classes that mirror to another class (1 and 2 here) get copies.
  AugmentSettings paired;
  paired.mirror_paired = true;
  const auto some = augment_sequences(set, paired, {0, 2, 1, 3});
  std::size_t handed = 0;
  for (const auto& s : set) handed += s.label == 1 || s.label == 2;
  REQUIRE(some.size() == set.size() + handed);
  for (std::size_t i = set.size(); i < some.size(); ++i) {
    const int from = set[static_cast<std::size_t>(some[i].origin)].label;
    CHECK(some[i].label == (from == 1 ? 2 : 1));
  }
  const FeatureTable table = build_feature_table(all, {});
  for (auto kind : {formats::CrossValidation::BySubject, formats::CrossValidation::KFold}) {
    const Folds folds = make_folds(table, kind, 3, 1);
    std::size_t tested = 0;
    for (std::size_t f = 0; f < folds.size(); ++f) {
      std::vector<int> fold_of_origin(set.size(), -1);
      for (std::size_t r : folds.test[f]) {
        CHECK_FALSE(table.augmented(r));
        fold_of_origin[static_cast<std::size_t>(table.origin[r])] = 1;
        ++tested;
      }
      for (std::size_t r : folds.train[f]) {
        CHECK(fold_of_origin[static_cast<std::size_t>(table.origin[r])] == -1);
      }
    }
    std::size_t recorded = 0;
    for (std::size_t r = 0; r < table.rows(); ++r) recorded += !table.augmented(r);
    CHECK(tested == recorded);
  }
}

TEST_CASE("augment: a mirrored test set is recognised once the mirror is trained") {
  const auto train = test::synthetic_training_set(2, 1, 70, 5, 11);
  const auto names = test::synthetic_class_names();
  TestSet plain{"test", test::synthetic_training_set(1, 1, 70, 5, 12)};
  TestSet mirrored{"test, mirrored", {}};
  for (const auto& s : plain.sequences) mirrored.sequences.push_back(mirrored_sequence(s, {}));
  EvaluationSettings es;
  es.baselines = false;
  es.classifier.switch_frames = 2;
  es.classifier.rejection_margin = 0.1;
  es.classifier.augment.mirror = false;
  const auto before = held_out_evaluation(train, {plain, mirrored}, names, es);
  es.classifier.augment.mirror = true;
  const auto after = held_out_evaluation(train, {plain, mirrored}, names, es);
  REQUIRE(before.size() == 2);
  REQUIRE(after.size() == 2);
  CHECK(before[0].held_out == "test");
  CHECK(before[1].held_out == "test, mirrored");
  CHECK(before[0].classifier.clips.total() == plain.sequences.size());
  CHECK(after[0].classifier.frame_accuracy_after_window() > 0.9);
  CHECK(after[1].classifier.frame_accuracy_after_window() > 0.9);
  CHECK(after[1].classifier.frame_accuracy_after_window() >
        before[1].classifier.frame_accuracy_after_window() + 0.1);
  CHECK(after[0].classifier.max_bytes <= default_classifier_budget().limit);
}

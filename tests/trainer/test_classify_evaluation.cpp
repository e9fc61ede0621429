// Leave-subjects-out evaluation (classify/evaluation.h) on synthetic visitors: folds hold
// out whole subjects, every labelled frame is scored once, the baselines run on the same
// folds, the budget table has a row per budget.
#include <catch2/catch.hpp>

#include "classify/evaluation.h"
#include "classify/idle_leads.h"
#include "classify_fixtures.h"

using namespace puppet;
using namespace puppet::trainer;

TEST_CASE("evaluation: leave-subjects-out on synthetic visitors") {
  const auto set = test::synthetic_training_set(3, 2, 70, 10, 3);
  EvaluationSettings es;
  es.classifier.switch_frames = 2;
  es.classifier.rejection_margin = 0.1;
  formats::ClassifierBudget small;
  small.kind = formats::ClassifierBudget::Kind::Bytes;
  small.limit = 4096;
  formats::ClassifierBudget tiny = small;
  tiny.limit = 100;
  es.budgets = {small, tiny};
  const Evaluation ev = leave_subjects_out(set, test::synthetic_class_names(), es);
  REQUIRE(ev.fold_subjects.size() == 3);
  for (const auto& who : ev.fold_subjects) CHECK(who.size() == 1);
  std::size_t frames = 0;
  for (const auto& s : set) frames += s.frames.size();
  CHECK(ev.classifier.frames.total() == frames);
  CHECK(ev.classifier.clips.total() == set.size());
  CHECK(ev.classifier.switched.total() == frames);
  CHECK(ev.classifier.frames_after_window.total() < frames);
  CHECK(ev.classifier.fold_frame_accuracy.size() == 3);
  // Four clearly different motions: a working classifier gets nearly all of them.
  CHECK(ev.classifier.frame_accuracy_after_window() > 0.9);
  CHECK(ev.classifier.clip_accuracy() > 0.9);
  CHECK(ev.classifier.max_bytes <= 16384);
  REQUIRE(ev.baselines.size() == 2);
  for (const MethodScores& b : ev.baselines) CHECK(b.frames.total() == frames);
  REQUIRE(ev.budget_table.size() == 2);
  CHECK(ev.budget_table[0].error.empty());
  CHECK(ev.budget_table[0].scores.max_bytes <= 4096);
  CHECK_FALSE(ev.budget_table[1].error.empty());
}

TEST_CASE("evaluation: one subject is not enough") {
  const auto set = test::synthetic_training_set(1, 2, 40, 0, 3);
  CHECK_THROWS_AS(leave_subjects_out(set, test::synthetic_class_names(), {}),
                  std::invalid_argument);
}

// The classifier on real Kinect data: MSR Action3D's 8 actions, subjects s01-s03, leave one
// subject out, printed beside the baselines of classifier-findings.md (measured there on the
// same files) and beside our own 1-nearest-neighbour and linear SVM on the same folds.
//
// The floors are what this code measured (docs/classifier.md "Measured"), less a margin for
// floating-point differences between platforms (a few frames or clips changing sides), and
// all above the findings' best baseline: 1-NN 0.55 per frame, 0.71 after the window, 0.77 per
// clip.
#include <catch2/catch.hpp>
#include <cstdio>

#include "classify/evaluation_text.h"
#include "classify/idle_leads.h"
#include "classify_realdata.h"
#include "test_paths.h"

using namespace puppet;
using namespace puppet::trainer;

namespace {

const test::RealDataSet& msr() {
  static const test::RealDataSet set =
      test::load_msr_action3d(test::shared_data("kinect-skeleton/msr-action3d"));
  return set;
}

EvaluationSettings product_settings() {
  EvaluationSettings es;  // the default budget (16 KiB) and features
  es.classifier.switch_frames = 3;
  es.classifier.rejection_margin = 0.1;
  return es;
}

void print_findings() {
  std::printf("%-40s%8s%14s%8s\n", "quoted from classifier-findings.md", "frames", "after window",
              "clips");
  for (const auto& q : test::findings_baselines()) {
    std::printf("%-40s%8.2f", q.method, q.frame);
    if (q.after_window >= 0) {
      std::printf("%14.2f", q.after_window);
    } else {
      std::printf("%14s", "-");
    }
    std::printf("%8.2f\n", q.clip);
  }
}

}  // namespace

TEST_CASE("MSR Action3D, 8 actions, leave one subject out, beside the baselines") {
  REQUIRE(msr().sequences.size() == 48);
  REQUIRE(msr().class_names.size() == 8);
  const Evaluation ev = leave_subjects_out(msr().sequences, msr().class_names, product_settings());
  std::printf("\n== MSR Action3D, 8 actions (no idle class: the findings' protocol) ==\n");
  print_findings();
  std::printf("\n%s", evaluation_text(ev).c_str());
  std::fflush(stdout);
  REQUIRE(ev.fold_subjects.size() == 3);
  REQUIRE(ev.window_frames == 30);  // 1 s at 30 fps, the findings' w = 15 at 15 fps
  CHECK(ev.classifier.max_bytes <= default_classifier_budget().limit);
  // Measured: 0.609, 0.775, 0.875 (42 of 48 clips).
  CHECK(ev.classifier.frame_accuracy() >= 0.58);
  CHECK(ev.classifier.frame_accuracy_after_window() >= 0.74);
  CHECK(ev.classifier.clip_accuracy() >= 0.81);
  REQUIRE(ev.baselines.size() == 2);
  for (const MethodScores& b : ev.baselines)
    CHECK(b.frames.total() == ev.classifier.frames.total());
}

TEST_CASE("MSR Action3D with the idle class: the still ends are standing, not an action") {
  test::RealDataSet set = msr();
  const int idle = ensure_idle_class(set.class_names, -1);
  EvaluationSettings es = product_settings();
  es.classifier.idle_class = idle;
  es.baselines = false;
  IdleLeadSettings leads;
  leads.transition_frames = FeatureExtractor(es.classifier.features).window();
  const std::size_t moved = move_idle_leads(set.sequences, idle, leads);
  const Evaluation ev = leave_subjects_out(set.sequences, set.class_names, es);
  std::printf("\n== MSR Action3D, 8 actions + idle (still ends moved: %zu frames) ==\n%s", moved,
              evaluation_text(ev).c_str());
  std::fflush(stdout);
  const double idle_recall = ev.classifier.frames.recall(static_cast<std::size_t>(idle));
  std::printf("idle frames answered idle: %.3f\n", idle_recall);
  // Measured: 549 frames moved; 0.694 per frame, 0.896 per clip (43 of 48), all idle frames
  // answered idle, no switch to an action while standing.
  CHECK(moved > 400);
  CHECK(ev.classifier.max_bytes <= default_classifier_budget().limit);
  CHECK(ev.classifier.frame_accuracy() >= 0.66);
  CHECK(ev.classifier.clip_accuracy() >= 0.83);
  CHECK(idle_recall >= 0.8);
  CHECK(ev.classifier.idle_false_starts <= 8);
}

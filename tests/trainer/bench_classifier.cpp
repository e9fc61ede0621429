// bench_classifier: the classifier on the real data in ../shared/data: training time of a
// project-sized set (MSR Action3D + UTKinect, every class plus idle), and the
// leave-subjects-out tables (MSR with baselines and the accuracy-against-cost table;
// MSR with the idle class; UTKinect). Not a test: timings vary with the machine and its load.
#include <chrono>
#include <cstdio>

#include "classify/evaluation_text.h"
#include "classify/idle_leads.h"
#include "classify_realdata.h"
#include "test_paths.h"

using namespace puppet;
using namespace puppet::trainer;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

formats::ClassifierBudget bytes(std::uint64_t n) {
  formats::ClassifierBudget b;
  b.kind = n ? formats::ClassifierBudget::Kind::Bytes : formats::ClassifierBudget::Kind::Unlimited;
  b.limit = n;
  return b;
}

int with_idle(test::RealDataSet& set, ClassifierSettings& s) {
  const int idle = ensure_idle_class(set.class_names, -1);
  s.idle_class = idle;
  IdleLeadSettings leads;
  leads.transition_frames = FeatureExtractor(s.features).window();
  return static_cast<int>(move_idle_leads(set.sequences, idle, leads));
}

void train_project(const test::RealDataSet& msr, const std::string& utk_dir) {
  test::RealDataSet set = msr;
  test::add_utkinect(utk_dir, set);
  ClassifierSettings s;  // everything cross-validated and tuned, as `fit` does by default
  const int moved = with_idle(set, s);
  std::size_t frames = 0;
  for (const auto& q : set.sequences) frames += q.frames.size();
  const auto t0 = Clock::now();
  const TrainedClassifier c = train_classifier(set.sequences, set.class_names, s);
  const double t = seconds_since(t0);
  std::printf(
      "training on %zu examples (%zu frames at 30 fps, %d still-end frames to idle), %zu classes:\n"
      "  %.2f s; C %.3g, gamma %.3g (cross-validated, %zu folds by subject, score %.3f);\n"
      "  %zu support vectors x %zu dims (PCA of %zu features), %zu bytes, %zu multiply-adds "
      "per frame, %zu bytes of workspace; switching %zu frames, margin %.2f\n\n",
      set.sequences.size(), frames, moved, set.class_names.size(), t, c.c, c.gamma, c.search.folds,
      c.search.best_score, c.cost.support_vectors, c.cost.dims, c.cost.input_dims, c.cost.bytes,
      c.cost.multiply_adds, c.cost.workspace_bytes, c.switching.switch_frames,
      c.switching.rejection_margin);
}

}  // namespace

int main() {
  const std::string msr_dir = test::shared_data("kinect-skeleton/msr-action3d");
  const std::string utk_dir = test::shared_data("kinect-skeleton/utkinect");
  const test::RealDataSet msr = test::load_msr_action3d(msr_dir);
  train_project(msr, utk_dir);

  EvaluationSettings es;
  es.classifier.switch_frames = 3;
  es.classifier.rejection_margin = 0.1;
  for (std::uint64_t b : {2048u, 4096u, 8192u, 16384u, 32768u, 0u}) es.budgets.push_back(bytes(b));
  auto t0 = Clock::now();
  const Evaluation ev = leave_subjects_out(msr.sequences, msr.class_names, es);
  std::printf("== MSR Action3D, 8 actions, no idle class (%.1f s) ==\n%s\n", seconds_since(t0),
              evaluation_text(ev).c_str());

  test::RealDataSet idle = msr;
  EvaluationSettings ei;
  ei.classifier = es.classifier;
  ei.baselines = false;
  const int moved = with_idle(idle, ei.classifier);
  t0 = Clock::now();
  const Evaluation evi = leave_subjects_out(idle.sequences, idle.class_names, ei);
  std::printf("== MSR Action3D, 8 actions + idle (%d still-end frames moved; %.1f s) ==\n%s\n",
              moved, seconds_since(t0), evaluation_text(evi).c_str());

  test::RealDataSet utk;
  test::add_utkinect(utk_dir, utk);
  EvaluationSettings eu;
  eu.classifier = es.classifier;
  t0 = Clock::now();
  const Evaluation evu = leave_subjects_out(utk.sequences, utk.class_names, eu);
  std::printf("== UTKinect, 10 actions (segments) (%.1f s) ==\n%s\n", seconds_since(t0),
              evaluation_text(evu).c_str());
  return 0;
}

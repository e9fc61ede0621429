// The classifier's runtime jobs on the real Kinect recordings, against the trainer's double
// code: FeatureJob beside FeatureExtractor on every frame of MSR Action3D and UTKinect, and
// FeatureJob + ClassifyJob + SwitchJob beside TrainedClassifier::predict and ClassSwitch on
// every frame of the project-sized training set (the 48 MSR clips with their still ends as
// the idle class, and the 50 UTKinect segments), with a classifier trained on it under the
// default budget. The figures printed are those of docs/runtime/classifier-jobs.md.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "classify/idle_leads.h"
#include "classify/model_cost.h"
#include "classify_realdata.h"
#include "test_classifier_support.h"
#include "test_paths.h"

using namespace puppet;
using trainer::TrainedClassifier;

namespace {

struct Project {
  test::RealDataSet set;
  int idle = -1;
  TrainedClassifier classifier;
  trainer::QuantisedClassifier model;
};

const Project& project() {
  static const Project p = [] {
    Project out;
    out.set = test::load_msr_action3d(test::shared_data("kinect-skeleton/msr-action3d"));
    out.idle = trainer::ensure_idle_class(out.set.class_names, -1);
    trainer::ClassifierSettings s;  // the default budget and features
    s.switch_frames = 3;
    s.rejection_margin = 0.1;
    s.idle_class = out.idle;
    trainer::IdleLeadSettings leads;
    leads.transition_frames = trainer::FeatureExtractor(s.features).window();
    trainer::move_idle_leads(out.set.sequences, out.idle, leads);
    test::add_utkinect(test::shared_data("kinect-skeleton/utkinect"), out.set);
    out.classifier = trainer::train_classifier(out.set.sequences, out.set.class_names, s);
    out.model = trainer::quantise_classifier(out.classifier);
    return out;
  }();
  return p;
}

// What the classifier said about one frame, both ways.
struct Comparison {
  std::size_t frames = 0;         // frames with a body (both sides agree on which)
  std::size_t classify_same = 0;  // the job on the trainer's features (q24) vs predict
  std::size_t rounded_same = 0;   // features + classify on whole-mm frames vs predict on them
  std::size_t original_same = 0;  // the same vs predict on the frames as recorded
  std::size_t switched = 0, switched_same = 0;      // class in force, runtime vs reference
  double worst_classify = 0, worst_end_to_end = 0;  // decision values, SVM units
  double worst_coefficients = 0;  // the part due to the stored coefficients and rho
};

double worst_difference(const std::vector<std::int32_t>& fixed, const std::vector<double>& ref) {
  double w = 0;
  for (std::size_t p = 0; p < ref.size(); ++p)
    w = std::max(w, std::fabs(std::ldexp(fixed[p], -16) - ref[p]));
  return w;
}

// The decision values' error due to the stored coefficients and rho alone: the trainer's
// kernel values in double, the sums with the trainer's and with the quantised parameters.
double coefficient_error(const Project& p, const std::vector<double>& features) {
  const trainer::SvmModel& svm = p.classifier.svm;
  const trainer::QuantisedClassifier& q = p.model;
  const Eigen::VectorXd y = p.classifier.svm_input(features);
  const auto n = static_cast<std::size_t>(svm.sv.rows());
  std::vector<double> k(n);
  for (std::size_t v = 0; v < n; ++v)
    k[v] = std::exp(-svm.gamma *
                    (svm.sv.row(static_cast<Eigen::Index>(v)).transpose() - y).squaredNorm());
  std::vector<std::size_t> start(svm.classes() + 1, 0);
  for (std::size_t c = 0; c < svm.classes(); ++c) start[c + 1] = start[c] + svm.sv_count[c];
  double worst = 0;
  std::size_t pair = 0;
  for (std::size_t i = 0; i < svm.classes(); ++i) {
    for (std::size_t j = i + 1; j < svm.classes(); ++j, ++pair) {
      double exact = -svm.rho[pair];
      double stored = -std::ldexp(q.rho[pair], -16);
      for (std::size_t r : {j - 1, i}) {
        const std::size_t cls = r == j - 1 ? i : j;
        for (std::size_t v = start[cls]; v < start[cls + 1]; ++v) {
          exact += svm.coef(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(v)) * k[v];
          stored += std::ldexp(q.coefficients[r * n + v], -q.header.coef_shift) * k[v];
        }
      }
      worst = std::max(worst, std::fabs(stored - exact));
    }
  }
  return worst;
}

void compare_sequence(const Project& p, const trainer::LabelledSequence& seq, Comparison& c) {
  const TrainedClassifier& clf = p.classifier;
  const std::vector<formats::UserFrame> rounded = test::rounded_frames(seq.frames);
  trainer::FeatureExtractor original(clf.feature_settings), on_rounded(clf.feature_settings);
  test::FeatureRunner features(clf.feature_settings);
  test::ClassifyRunner classify(p.model);
  const std::size_t k = clf.class_names.size();
  trainer::ClassSwitch reference_switch(clf.switching, k, clf.idle_class);
  rt::SwitchState state;
  rt::switch_reset_state(p.model.switching, &state);
  for (std::size_t i = 0; i < seq.frames.size(); ++i) {
    const std::vector<double>& x = original.step(seq.frames[i]);
    const std::vector<double>& xr = on_rounded.step(rounded[i]);
    const std::vector<rt::q24_t>& q = features.step(rounded[i]);
    const bool body = features.state().has_body != 0;
    REQUIRE(body == on_rounded.has_body());
    trainer::FrameDecision reference_decision;
    test::FixedDecision fixed;
    if (body && original.has_body()) {
      ++c.frames;
      std::vector<double> values;
      const int expected = clf.predict(x, &values);
      const test::FixedDecision alone = classify.run(test::to_q24(x));
      c.classify_same += alone.winner == expected;
      c.worst_classify =
          std::max(c.worst_classify, worst_difference(alone.decision_values, values));
      c.worst_coefficients = std::max(c.worst_coefficients, coefficient_error(p, x));
      fixed = classify.run(q);
      c.original_same += fixed.winner == expected;
      std::vector<double> rounded_values;
      c.rounded_same += fixed.winner == clf.predict(xr, &rounded_values);
      c.worst_end_to_end =
          std::max(c.worst_end_to_end, worst_difference(fixed.decision_values, rounded_values));
      reference_decision = trainer::frame_decision(clf.svm, k, expected, values);
    }
    rt::SwitchJob job;
    job.params = &p.model.switching;
    job.state = &state;
    job.has_body = fixed.winner >= 0;
    job.winner = fixed.winner;
    job.decision_values = {fixed.decision_values.data(), fixed.decision_values.size()};
    job.classes = {p.model.classes.data(), p.model.classes.size()};
    REQUIRE(job.Run());
    ++c.switched;
    c.switched_same += state.current == reference_switch.step(reference_decision);
  }
}

// The runtime's three jobs alone over every frame: time per frame on this machine.
double runtime_seconds_per_frame(const Project& p, std::size_t* frames) {
  std::vector<std::vector<formats::UserFrame>> inputs;
  for (const trainer::LabelledSequence& seq : p.set.sequences)
    inputs.push_back(test::rounded_frames(seq.frames));
  *frames = 0;
  int checksum = 0;
  const auto start = std::chrono::steady_clock::now();
  for (const std::vector<formats::UserFrame>& frames_of : inputs) {
    test::FeatureRunner features(p.classifier.feature_settings);
    test::ClassifyRunner classify(p.model);
    for (const formats::UserFrame& f : frames_of) {
      const std::vector<rt::q24_t>& q = features.step(f);
      if (features.state().has_body) checksum += classify.run(q).winner;
      ++*frames;
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(checksum > 0);
  return seconds / static_cast<double>(*frames);
}

}  // namespace

TEST_CASE("real data: features of every MSR Action3D and UTKinect frame") {
  const Project& p = project();
  std::vector<double> ranges;
  for (std::size_t j = 0; j < rt::kFeatureCount; ++j)
    ranges.push_back(p.classifier.scaling.max[j] - p.classifier.scaling.min[j]);
  test::FeatureErrors all;
  for (const trainer::LabelledSequence& seq : p.set.sequences) {
    all.merge(test::compare_features(test::rounded_frames(seq.frames),
                                     p.classifier.feature_settings, &ranges));
  }
  test::check_feature_errors(all, "real features");
  std::printf("[measured] real features in svm-scale units (2 / training range): %.3g\n",
              all.worst_scaled);
  CHECK(all.frames > 12000);
}

TEST_CASE("real data: the runtime's class agrees with predict on the training frames") {
  const Project& p = project();
  const TrainedClassifier& clf = p.classifier;
  Comparison c;
  for (const trainer::LabelledSequence& seq : p.set.sequences) compare_sequence(p, seq, c);
  const auto fraction = [&](std::size_t same) { return double(same) / double(c.frames); };
  std::printf(
      "[measured] classifier: %zu classes, %zu SVs x %zu dims, %zu bytes (%zu training rows)\n",
      clf.svm.classes(), clf.svm.support_vectors(), clf.svm.dims(), p.model.section_bytes(),
      clf.training_rows);
  std::printf(
      "[measured] quantised: coefficients in steps of 2^-%d (largest %.4g), %zu factors "
      "limited\n",
      p.model.header.coef_shift, clf.svm.coef.cwiseAbs().maxCoeff(), p.model.limited_factors);
  std::printf(
      "[measured] class agreement over %zu frames: classify job alone %.5f (%zu differ), "
      "features + classify %.5f (%zu differ) on whole-mm frames, %.5f (%zu differ) "
      "against the frames as recorded\n",
      c.frames, fraction(c.classify_same), c.frames - c.classify_same, fraction(c.rounded_same),
      c.frames - c.rounded_same, fraction(c.original_same), c.frames - c.original_same);
  std::printf(
      "[measured] worst decision-value error: classify job alone %.4g, features + "
      "classify %.4g (SVM units); the stored coefficients and rho alone %.4g\n",
      c.worst_classify, c.worst_end_to_end, c.worst_coefficients);
  std::printf(
      "[measured] class in force (switching 3 frames, margin 0.1): %.5f of %zu frames "
      "(%zu differ) the same as ClassSwitch on the double decisions\n",
      double(c.switched_same) / double(c.switched), c.switched, c.switched - c.switched_same);
  std::size_t timed = 0;
  const double per_frame = runtime_seconds_per_frame(p, &timed);
  std::printf(
      "[measured] features + classify: %.1f us per frame over %zu frames (this build "
      "and machine, the test's runners included)\n",
      per_frame * 1e6, timed);
  CHECK(c.frames > 12000);
  CHECK(p.model.section_bytes() == clf.cost.bytes);
  CHECK(p.model.limited_factors == 0);
  CHECK(p.model.section_bytes() <= trainer::default_classifier_budget().limit);
  CHECK(fraction(c.classify_same) >= 0.995);
  CHECK(fraction(c.rounded_same) >= 0.995);
  CHECK(fraction(c.original_same) >= 0.995);
  CHECK(double(c.switched_same) / double(c.switched) >= 0.995);
}

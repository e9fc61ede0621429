// The trainer says when a project is thin (classify/thin_project.h): a class with one
// example, a class of one person, and two classes of the same motion, named as a pair with
// their cross-validated confusion; a project that is not thin gets no warning.
#include <catch2/catch.hpp>

#include "classify/classifier.h"
#include "classify_fixtures.h"

using namespace puppet;
using namespace puppet::trainer;

namespace {

bool has(const std::vector<std::string>& warnings, const std::string& a, const std::string& b) {
  for (const std::string& w : warnings) {
    if (w.find(a) != std::string::npos && w.find(b) != std::string::npos) return true;
  }
  return false;
}

ClassifierSettings quick() {
  ClassifierSettings s;
  s.switch_frames = 2;
  s.rejection_margin = 0.1;
  s.c_grid = {8};
  s.gamma_grid = {1};
  return s;
}

}  // namespace

TEST_CASE("thin project: a well-covered project has no warning") {
  const auto set = test::synthetic_training_set(3, 2, 60, 5, 21);
  const TrainedClassifier k = train_classifier(set, test::synthetic_class_names(), quick());
  for (const std::string& w : k.warnings) INFO(w);
  CHECK(k.warnings.empty());
}

TEST_CASE("thin project: one example, one person, and two classes of one motion") {
  auto set = test::synthetic_training_set(3, 2, 60, 5, 22);
  std::vector<std::string> names = test::synthetic_class_names();
  // Half the jogs (a whole subject's and another's second take) become "run": the same motion.
  names.push_back("run");
  const int jog = static_cast<int>(test::SyntheticMotion::Jog);
  std::size_t renamed = 0;
  for (auto& s : set) {
    if (s.label == jog && (renamed++ % 2 == 0)) s.label = 4;
  }
  // "punch" kept in one example, of one person.
  std::vector<LabelledSequence> kept;
  bool punch = false;
  for (const auto& s : set) {
    if (s.label == static_cast<int>(test::SyntheticMotion::PunchRight)) {
      if (punch) continue;
      punch = true;
    }
    kept.push_back(s);
  }
  const TrainedClassifier k = train_classifier(kept, names, quick());
  for (const std::string& w : k.warnings) INFO(w);
  CHECK(has(k.warnings, "'punch' has 1 example", "give it 3 or more"));
  CHECK(has(k.warnings, "'jog' and 'run'", "hard to tell apart"));
  CHECK_FALSE(has(k.warnings, "'still' and", "hard to tell apart"));
}

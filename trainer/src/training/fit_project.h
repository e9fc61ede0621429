// `puppet-train fit` as a library call: a project in, everything a model needs out, with the
// figures the report shows. The steps run in the method's order (design.md):
//   1. matching        the project's user rig against the character (project_matching.h);
//   2. regression      every matched character joint the paired examples move, per channel
//                      (fit/fit_pairs.h);
//   3. classifier      the class examples at the model rate, still ends moved to the idle
//                      class, C-SVC with its budget (classify/classifier.h);
//   and, unless turned off, the classifier's leave-subjects-out evaluation, whose confusion
//   matrix the report shows.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "classify/classifier.h"
#include "classify/evaluation.h"
#include "classify/progress.h"
#include "fit/fit_pairs.h"
#include "project/project.h"
#include "training/project_data.h"
#include "training/project_matching.h"

namespace puppet::trainer {

// Frames per second of every user motion the model sees (the Kinect's rate).
constexpr double kModelFps = 30;

struct FitOptions {
  bool evaluate = true;       // run the leave-subjects-out evaluation (needs two subjects or more)
  bool baselines = false;     // ... with the 1-NN and linear SVM baselines beside it
  bool budget_table = false;  // ... and once per budget of default_budget_table()
  ProgressFn progress;
};

struct FitTimings {
  double load_s = 0, matching_s = 0, regression_s = 0, classifier_s = 0, evaluation_s = 0;
  double total_s = 0;
};

struct ClassExamplesSummary {
  std::size_t examples = 0;  // labelled sequences
  std::size_t frames = 0;    // labelled frames at the model rate
};

struct FitResult {
  std::string name;  // the project's display name (or its file)
  ProjectData data;
  ProjectMatch matching;
  std::vector<JointMatch> joint_matches;  // kv1 user joint -> character joint, all matched
  std::optional<PairsFit> regression;     // when the project has pairs
  std::vector<std::string> class_names;
  int idle_class = -1;
  std::vector<ClassExamplesSummary> class_examples;  // per class
  std::size_t still_frames_moved = 0;                // still ends given to the idle class
  std::optional<TrainedClassifier> classifier;       // when the project has classes
  std::optional<Evaluation> evaluation;
  // The classes' held-out `test` examples, and their mirror image, scored on the model above.
  std::vector<Evaluation> test_evaluations;
  std::vector<std::string> notes;
  FitTimings timings;
};

// Throws formats::FormatError naming the project file, line and key for bad input, and
// std::invalid_argument for a project a step cannot use (with the reason).
FitResult fit_project(const formats::Project& project, const FitOptions& options = {});

// The classifier's labelled sequences of a loaded project (fit and eval share them): at the
// model rate, still ends moved to the idle class when the project asks. `moved` receives the
// frames moved.
std::vector<LabelledSequence> project_sequences(const formats::Project& project,
                                                const ProjectData& data,
                                                std::size_t* moved = nullptr);
// The same for any list of the project's example motions (its tests).
std::vector<LabelledSequence> example_sequences(const formats::Project& project,
                                                const std::vector<ExampleMotion>& examples,
                                                std::size_t* moved = nullptr);

// The classifier's settings for a project: [classifier], the idle class, the mirror classes.
ClassifierSettings project_classifier_settings(const formats::Project& project);
// Per class, the class its mirror image belongs to ([[class]] mirror; itself by default).
std::vector<int> mirror_classes(const formats::Project& project);

// Held-out test sets of example motions: "NAME" and, with `mirrored`, "NAME, mirrored" (each
// example's mirror image, labelled with its class's mirror class).
std::vector<TestSet> test_sets(const formats::Project& project,
                               const std::vector<ExampleMotion>& tests, const std::string& name,
                               bool mirrored = true);

}  // namespace puppet::trainer

// puppet-train eval PROJECT.toml: leave-subjects-out evaluation of the project's classifier
// (classify/evaluation.h), printed beside the 1-nearest-neighbour and linear SVM baselines
// on the same split, with the classifier's confusion matrices.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include "classify/evaluation.h"
#include "command.h"
#include "progress_line.h"
#include "project/project.h"
#include "training/fit_project.h"

namespace puppet::trainer::cli {

namespace {

struct EvalArgs {
  std::string project;
  bool no_baselines = false;
};

void print_confusion(const char* title, const Confusion& c, const std::vector<std::string>& names) {
  std::size_t width = 9;
  for (const std::string& n : names) width = std::max(width, n.size() + 1);
  std::printf("%s (rows: truth, columns: predicted)\n%*s", title, static_cast<int>(width), "");
  for (std::size_t i = 0; i < names.size(); ++i) std::printf("%6zu", i);
  std::printf("  none  recall\n");
  for (std::size_t t = 0; t < c.classes(); ++t) {
    std::printf("%zu %-*s", t, static_cast<int>(width - 2), names[t].c_str());
    for (std::size_t p = 0; p <= c.classes(); ++p) std::printf("%6zu", c.counts()[t][p]);
    std::printf("  %.2f\n", c.recall(t));
  }
}

int run_eval(const EvalArgs& a) {
  const formats::Project project = formats::read_project(a.project);
  if (project.classes.size() < 2) {
    throw std::invalid_argument(a.project + ": eval needs at least two classes");
  }
  const ProjectData data = load_project_data(project);
  std::size_t moved = 0;
  const std::vector<LabelledSequence> sequences = project_sequences(project, data, &moved);
  std::vector<std::string> names;
  EvaluationSettings settings;
  settings.classifier = settings_from_project(project.classifier);
  for (const formats::ProjectClass& c : project.classes) {
    if (c.idle) settings.classifier.idle_class = static_cast<int>(names.size());
    names.push_back(c.name);
  }
  settings.baselines = !a.no_baselines;
  const Evaluation e = leave_subjects_out(sequences, names, settings, terminal_progress());
  end_progress();

  std::printf("leave-subjects-out evaluation of %s: %zu examples, %zu folds\n", a.project.c_str(),
              sequences.size(), e.fold_subjects.size());
  for (std::size_t f = 0; f < e.fold_subjects.size(); ++f) {
    std::string who;
    for (const std::string& s : e.fold_subjects[f]) who += (who.empty() ? "" : ", ") + s;
    std::printf("  fold %zu holds out %s\n", f + 1, who.c_str());
  }
  if (moved) std::printf("%zu still frames at the ends of examples count as idle\n", moved);
  std::printf("\n%-26s %9s %13s %9s %11s\n", "method", "per frame", "after window", "per clip",
              "model bytes");
  auto row = [](const MethodScores& s) {
    std::printf("%-26s %9.3f %13.3f %9.3f %11.0f\n", s.method.c_str(), s.frame_accuracy(),
                s.frame_accuracy_after_window(), s.clip_accuracy(), s.mean_bytes);
  };
  row(e.classifier);
  for (const MethodScores& b : e.baselines) row(b);
  std::printf("(after window: frames with %zu frames of history at 30 fps)\n\n", e.window_frames);
  print_confusion("classifier, frames", e.classifier.frames, names);
  std::printf("\n");
  print_confusion("classifier, clips by majority vote", e.classifier.clips, names);
  return 0;
}

}  // namespace

void add_eval(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* sub =
      app.add_subcommand("eval", "Leave-subjects-out evaluation of a project's classifier");
  sub->add_option("project", args->project, "The project file (TOML)")->required();
  sub->add_flag("--no-baselines", args->no_baselines, "Skip the 1-NN and linear SVM baselines");
  sub->callback([args, &exit_code] { exit_code = run_eval(*args); });
}

}  // namespace puppet::trainer::cli

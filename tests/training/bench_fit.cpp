// bench_fit: the time of `fit` on the real project of the fit issue (husky_project.h),
// measured in one process: the project is written, then fitted three times without the
// leave-subjects-out evaluation (what `puppet-train fit` always does) and once with it.
// Prints figures; asserts nothing (the goal, <= 10 s on a 2-core machine, is read off).
#include <chrono>
#include <cstdio>

#include "husky_project.h"
#include "project/project.h"
#include "test_paths.h"
#include "training/fit_project.h"

using namespace puppet;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main() {
  const std::string dir = test::scratch_dir("bench_fit");
  const test::HuskyProject made = test::write_husky_project(dir);
  const formats::Project project = formats::read_project(made.project);
  std::printf("project: %s\n", made.project.c_str());
  trainer::FitOptions quick;
  quick.evaluate = false;
  double best = 1e9;
  for (int run = 0; run < 3; ++run) {
    const auto start = std::chrono::steady_clock::now();
    const trainer::FitResult r = trainer::fit_project(project, quick);
    const double s = seconds_since(start);
    best = std::min(best, s);
    std::printf("fit run %d: %.2f s (load %.2f, matching %.2f, regression %.2f, classifier %.2f)\n",
                run + 1, s, r.timings.load_s, r.timings.matching_s, r.timings.regression_s,
                r.timings.classifier_s);
  }
  std::printf("fit, best of 3: %.2f s (goal <= 10 s)\n", best);
  const auto start = std::chrono::steady_clock::now();
  const trainer::FitResult r = trainer::fit_project(project);
  std::printf("fit with the leave-subjects-out evaluation: %.2f s (evaluation %.2f s)\n",
              seconds_since(start), r.timings.evaluation_s);
  return 0;
}

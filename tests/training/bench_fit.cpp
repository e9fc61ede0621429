// bench_fit: the time of `fit` on the real project of the fit issue (husky_project.h),
// measured in one process: the project is written, then fitted three times without the
// leave-subjects-out evaluation (what `puppet-train fit` always does) and once with it.
// Prints figures; asserts nothing (the goal, <= 10 s on a 2-core machine, is read off).
// Wall time depends on what else the machine runs; the process's CPU time does not (fit is
// single-threaded), so both are printed.
#include <chrono>
#include <cstdio>
#include <ctime>

#include "husky_project.h"
#include "project/project.h"
#include "test_paths.h"
#include "training/fit_project.h"

using namespace puppet;

namespace {

struct Clock {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  std::clock_t cpu = std::clock();
  double wall_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
  }
  double cpu_s() const { return static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC; }
};

}  // namespace

int main() {
  const std::string dir = test::scratch_dir("bench_fit");
  const test::HuskyProject made = test::write_husky_project(dir);
  const formats::Project project = formats::read_project(made.project);
  std::printf("project: %s\n", made.project.c_str());
  trainer::FitOptions quick;
  quick.evaluate = false;
  double best_wall = 1e9, best_cpu = 1e9;
  for (int run = 0; run < 3; ++run) {
    const Clock clock;
    const trainer::FitResult r = trainer::fit_project(project, quick);
    best_wall = std::min(best_wall, clock.wall_s());
    best_cpu = std::min(best_cpu, clock.cpu_s());
    std::printf(
        "fit run %d: wall %.2f s, cpu %.2f s (wall: load %.2f, matching %.2f, regression "
        "%.2f, classifier %.2f)\n",
        run + 1, clock.wall_s(), clock.cpu_s(), r.timings.load_s, r.timings.matching_s,
        r.timings.regression_s, r.timings.classifier_s);
  }
  std::printf("fit, best of 3: wall %.2f s, cpu %.2f s (goal <= 10 s)\n", best_wall, best_cpu);
  const Clock clock;
  const trainer::FitResult r = trainer::fit_project(project);
  std::printf("fit with the leave-subjects-out evaluation: wall %.2f s, cpu %.2f s\n",
              clock.wall_s(), clock.cpu_s());
  (void)r;
  return 0;
}

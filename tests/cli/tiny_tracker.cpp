#include "tiny_tracker.h"

#include <catch2/catch.hpp>

#include "cli_runner.h"
#include "core/files.h"
#include "test_paths.h"

namespace puppet::test {
namespace {

std::string fit_tracker(const std::string& recipe, const std::string& out) {
  const RunResult fit = run_tool("puppet-train", {"tracker", "fit", recipe, "-o", out});
  INFO(fit.out << fit.err);
  REQUIRE(fit.exit_code == 0);
  return out;
}

}  // namespace

const std::string& tiny_tracker(const std::string& scratch_name) {
  static const std::string path = [&scratch_name] {
    return fit_tracker(PUPPET_TINY_TRACKER_RECIPE, scratch_dir(scratch_name) + "/tiny.ptk");
  }();
  return path;
}

const std::string& small_real_tracker(const std::string& scratch_name) {
  static const std::string path = [&scratch_name] {
    const std::string dir = scratch_dir(scratch_name);
    const std::string recipe = dir + "/small-real.toml";
    formats::write_file_atomic(
        recipe,
        "format = \"puppet-tracker-recipe\"\nversion = 1\nname = \"small-real\"\n"
        "seed = 3\n\n[real]\ndepth = \"" +
            shared_data("depth/msr-action3d-full") + "\"\nskeletons = \"" +
            shared_data("kinect-skeleton/msr-action3d-full") +
            "\"\nsubjects = [1, 7]\nframe_step = 6\nmm_per_count = 5.0\n\n"
            "[sampling]\npixels_per_frame = 300\n\n"
            "[forest]\ntrees = 1\nmax_depth = 14\ncandidates = 60\nsubset = 2000\n");
    return fit_tracker(recipe, dir + "/small-real.ptk");
  }();
  return path;
}

}  // namespace puppet::test

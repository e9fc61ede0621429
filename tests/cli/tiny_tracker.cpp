#include "tiny_tracker.h"

#include <catch2/catch.hpp>

#include "cli_runner.h"
#include "test_paths.h"

namespace puppet::test {

const std::string& tiny_tracker(const std::string& scratch_name) {
  static const std::string path = [&scratch_name] {
    const std::string p = scratch_dir(scratch_name) + "/tiny.ptk";
    const RunResult fit =
        run_tool("puppet-train", {"tracker", "fit", PUPPET_TINY_TRACKER_RECIPE, "-o", p});
    INFO(fit.out << fit.err);
    REQUIRE(fit.exit_code == 0);
    return p;
  }();
  return path;
}

}  // namespace puppet::test

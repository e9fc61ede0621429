// Catch2 main for every test executable. `--require-shared-data` (given by ctest to the
// tests labelled realdata) turns a missing ../shared/data into exit code 77, which ctest
// reports as skipped, with the reason on stdout.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <vector>

#include "test_paths.h"

int main(int argc, char** argv) {
  std::vector<char*> args;
  bool require_data = false;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--require-shared-data") == 0) {
      require_data = true;
    } else {
      args.push_back(argv[i]);
    }
  }
  if (require_data && !std::filesystem::is_directory(puppet::test::shared_data_dir())) {
    std::printf("skipped: real data folder %s is absent\n",
                puppet::test::shared_data_dir().c_str());
    return 77;
  }
  return Catch::Session().run(static_cast<int>(args.size()), args.data());
}

// Runs one of the project's executables and captures what it prints and its exit code.
#pragma once

#include <string>
#include <vector>

namespace puppet::test {

struct RunResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// `program` is a name in the build's bin/ ("puppet-train"); arguments are passed as given.
RunResult run_tool(const std::string& program, const std::vector<std::string>& args);

}  // namespace puppet::test

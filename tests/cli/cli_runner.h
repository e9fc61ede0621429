// Runs one of the project's executables and captures what it prints and its exit code.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace puppet::test {

struct RunResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// `program` is a name in the build's bin/ ("puppet-train"); arguments are passed as given.
// `while_running`, when given, is called with the child's process id once it has started
// (to signal it, say); the run's result is collected after it returns.
RunResult run_tool(const std::string& program, const std::vector<std::string>& args,
                   const std::function<void(int pid)>& while_running = {});

}  // namespace puppet::test

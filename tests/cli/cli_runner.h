// Runs one of the project's executables and captures what it prints and its exit code.
#pragma once

#include <chrono>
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

// A run in progress whose stdin is a pipe from the test (run_tool_with_stdin).
class RunningTool {
 public:
  RunningTool(int pid, int stdin_fd, std::string err_path)
      : pid_(pid), stdin_fd_(stdin_fd), err_path_(std::move(err_path)) {}
  int pid() const { return pid_; }
  // Writes `bytes` to the child's stdin; false when the child no longer reads it.
  bool send(const std::string& bytes) const;
  // Waits until what the child has written to stderr holds `text` (true) or `timeout` passes.
  bool wait_for_err(const std::string& text, std::chrono::milliseconds timeout) const;

 private:
  int pid_, stdin_fd_;
  std::string err_path_;
};

// run_tool with the child's stdin a pipe that `while_running` writes to; the pipe is closed
// (the child sees the end of its input) once `while_running` returns.
RunResult run_tool_with_stdin(const std::string& program, const std::vector<std::string>& args,
                              const std::function<void(const RunningTool&)>& while_running);

}  // namespace puppet::test

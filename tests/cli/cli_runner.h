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

// A run in progress whose stdin the test writes to (run_tool_with_stdin, run_tool_on_terminal).
class RunningTool {
 public:
  RunningTool(int pid, int stdin_fd, std::string err_path)
      : pid_(pid), stdin_fd_(stdin_fd), err_path_(std::move(err_path)) {}
  int pid() const { return pid_; }
  // Writes `bytes` to the child's stdin (typed on its terminal); false when that fails.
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

// run_tool with the child's stdin the pseudo-terminal `terminal` (its side `pty` opened by
// openpty), made the child's controlling terminal in a session of its own, as a shell's
// foreground job has it: `send` types on it. The test keeps both sides, to look at the
// terminal's modes during the run and after it.
RunResult run_tool_on_terminal(const std::string& program, const std::vector<std::string>& args,
                               int pty, int terminal,
                               const std::function<void(const RunningTool&)>& while_running);

}  // namespace puppet::test

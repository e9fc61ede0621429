#include "cli_runner.h"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "test_paths.h"

namespace puppet::test {

static std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

namespace {

// `child_stdin`: -1 to inherit the test's stdin, else the fd the child reads as stdin, and
// with `controlling` its controlling terminal in a new session. `while_running` gets the
// child's id and its stderr file.
RunResult run(const std::string& program, const std::vector<std::string>& args, int child_stdin,
              bool controlling,
              const std::function<void(int pid, const std::string& err_path)>& while_running) {
  static int counter = 0;
  // One folder per test process, so parallel test executables never share files.
  static const std::string dir = scratch_dir("cli-runs-" + std::to_string(getpid()));
  const std::string base = dir + "/run" + std::to_string(counter++);
  const std::string out_path = base + ".out", err_path = base + ".err";
  RunResult result;
  pid_t pid = fork();
  if (pid == 0) {
    if (controlling) setsid();
    if (child_stdin >= 0) dup2(child_stdin, STDIN_FILENO);
    if (controlling) ioctl(STDIN_FILENO, TIOCSCTTY, 0);
    std::signal(SIGPIPE, SIG_DFL);  // the test ignores it (send), the tool must not
    std::freopen(out_path.c_str(), "w", stdout);
    std::freopen(err_path.c_str(), "w", stderr);
    std::vector<std::string> argv_s{bin_dir() + "/" + program};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  if (while_running) while_running(pid, err_path);
  int status = 0;
  waitpid(pid, &status, 0);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = slurp(out_path);
  result.err = slurp(err_path);
  return result;
}

}  // namespace

RunResult run_tool(const std::string& program, const std::vector<std::string>& args,
                   const std::function<void(int pid)>& while_running) {
  return run(program, args, -1, false, [&](int pid, const std::string&) {
    if (while_running) while_running(pid);
  });
}

bool RunningTool::send(const std::string& bytes) const {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = write(stdin_fd_, bytes.data() + sent, bytes.size() - sent);
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return true;
}

bool RunningTool::wait_for_err(const std::string& text, std::chrono::milliseconds timeout) const {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (slurp(err_path_).find(text) == std::string::npos) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

RunResult run_tool_with_stdin(const std::string& program, const std::vector<std::string>& args,
                              const std::function<void(const RunningTool&)>& while_running) {
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) return {};
  // A child that has exited makes a write fail (EPIPE) rather than end the test.
  std::signal(SIGPIPE, SIG_IGN);
  RunResult result =
      run(program, args, pipe_fds[0], false, [&](int pid, const std::string& err_path) {
        close(pipe_fds[0]);
        while_running(RunningTool(pid, pipe_fds[1], err_path));
        close(pipe_fds[1]);
      });
  return result;
}

RunResult run_tool_on_terminal(const std::string& program, const std::vector<std::string>& args,
                               int pty, int terminal,
                               const std::function<void(const RunningTool&)>& while_running) {
  // The child keeps only its stdin: neither side leaks into it under its own number.
  fcntl(pty, F_SETFD, FD_CLOEXEC);
  fcntl(terminal, F_SETFD, FD_CLOEXEC);
  return run(program, args, terminal, true, [&](int pid, const std::string& err_path) {
    while_running(RunningTool(pid, pty, err_path));
  });
}

}  // namespace puppet::test

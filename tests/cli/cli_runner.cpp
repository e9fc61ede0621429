#include "cli_runner.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "test_paths.h"

namespace puppet::test {

static std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

RunResult run_tool(const std::string& program, const std::vector<std::string>& args,
                   const std::function<void(int pid)>& while_running) {
  static int counter = 0;
  // One folder per test process, so parallel test executables never share files.
  static const std::string dir = scratch_dir("cli-runs-" + std::to_string(getpid()));
  const std::string base = dir + "/run" + std::to_string(counter++);
  const std::string out_path = base + ".out", err_path = base + ".err";
  RunResult result;
  pid_t pid = fork();
  if (pid == 0) {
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
  if (while_running) while_running(pid);
  int status = 0;
  waitpid(pid, &status, 0);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = slurp(out_path);
  result.err = slurp(err_path);
  return result;
}

}  // namespace puppet::test

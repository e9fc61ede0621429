#include "progress_line.h"

#include <unistd.h>

#include <cstdio>

namespace puppet::trainer::cli {

namespace {
bool drawn = false;
}

ProgressFn terminal_progress() {
  if (!isatty(STDERR_FILENO)) return {};
  return [](const Progress& p) {
    std::fprintf(stderr, "\r\033[K%s %zu/%zu", p.stage.c_str(), p.done, p.total);
    std::fflush(stderr);
    drawn = true;
  };
}

void end_progress() {
  if (drawn) std::fprintf(stderr, "\r\033[K");
  drawn = false;
}

}  // namespace puppet::trainer::cli

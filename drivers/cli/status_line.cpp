#include "status_line.h"

#include <unistd.h>

#include <cstdio>

namespace puppet::drivers::cli {

StatusLine::StatusLine()
    : on_(::isatty(STDERR_FILENO) == 1), last_(std::chrono::steady_clock::now()) {}

StatusLine::~StatusLine() {
  if (written_) std::fputc('\n', stderr);
}

void StatusLine::update(std::uint64_t frames, int tracked_joints, const std::string& class_name,
                        std::uint64_t dropped) {
  if (!on_) return;
  const auto now = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(now - last_).count();
  if (seconds < 0.5) return;
  const double fps = static_cast<double>(frames - last_frames_) / seconds;
  // Padded to a fixed width, so a shorter line leaves nothing of the longer one before it.
  std::fprintf(stderr, "\rframe %-7llu %5.1f fps  joints %2d/20  class %-12s dropped %llu   ",
               static_cast<unsigned long long>(frames), fps, tracked_joints,
               class_name.empty() ? "-" : class_name.c_str(),
               static_cast<unsigned long long>(dropped));
  std::fflush(stderr);
  written_ = true;
  last_ = now;
  last_frames_ = frames;
}

}  // namespace puppet::drivers::cli

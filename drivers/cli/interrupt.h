// Ctrl-C (SIGINT) as a flag the streaming loops poll between frames, so an interrupted run
// ends the way a finished one does: sinks finished, files written whole, the sensor stopped.
// The handler is installed for the guard's lifetime and the one before it put back after.
#pragma once

#include <atomic>

namespace puppet::drivers::cli {

class InterruptGuard {
 public:
  InterruptGuard();  // clears the flag and installs the handler
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  // Set by SIGINT while the guard lives.
  const std::atomic<bool>& flag() const;

 private:
  void (*previous_)(int);
};

}  // namespace puppet::drivers::cli

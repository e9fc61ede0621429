// The live loop's one line on a terminal, rewritten in place about twice a second: frames,
// the rate over the last interval, the joints the tracker tracked in the last frame, the
// class in force and the frames dropped so far. Off when stderr is not a terminal (a log, a
// test), so nothing but the summary is ever written there.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace puppet::drivers::cli {

class StatusLine {
 public:
  StatusLine();   // on when stderr is a terminal
  ~StatusLine();  // ends the line, so what follows starts on its own
  StatusLine(const StatusLine&) = delete;
  StatusLine& operator=(const StatusLine&) = delete;

  void update(std::uint64_t frames, int tracked_joints, const std::string& class_name,
              std::uint64_t dropped);

 private:
  bool on_ = false;
  bool written_ = false;
  std::chrono::steady_clock::time_point last_;
  std::uint64_t last_frames_ = 0;
};

}  // namespace puppet::drivers::cli

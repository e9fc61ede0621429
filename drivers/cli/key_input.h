// The keys a performer presses while `puppet-run kinect record` records, read from stdin
// without ever making the loop wait: each call to `take()` returns the bytes that arrived
// since the last one (poll(2) with no timeout, then one read). On a terminal in the
// foreground the terminal is put in non-canonical, no-echo mode for the object's lifetime,
// so a key arrives when pressed and is not printed over the status line; Ctrl-C still
// signals (ISIG is left on), and the terminal's settings are put back by the destructor,
// which every way out of the take runs (an interrupted take ends as a finished one). Any
// other stdin (a pipe, a file) is read as it is, byte by byte.
#pragma once

#include <string>

#include <termios.h>

namespace puppet::drivers::cli {

class KeyInput {
 public:
  KeyInput();
  ~KeyInput();
  KeyInput(const KeyInput&) = delete;
  KeyInput& operator=(const KeyInput&) = delete;

  // What stdin holds now, "" when nothing (or once it has ended).
  std::string take();

 private:
  bool open_ = true;
  bool restore_ = false;
  termios saved_{};
};

}  // namespace puppet::drivers::cli

#include "key_input.h"

#include <poll.h>
#include <unistd.h>

#include <cerrno>

namespace puppet::drivers::cli {

KeyInput::KeyInput() {
  // A take started in the background (`&`) must not take the terminal from the shell: there
  // tcsetattr and read would stop the process (SIGTTOU, SIGTTIN). It reads no keys.
  if (::isatty(STDIN_FILENO) == 1) {
    if (::tcgetpgrp(STDIN_FILENO) != ::getpgrp() || ::tcgetattr(STDIN_FILENO, &saved_) != 0) {
      open_ = false;
      return;
    }
    termios keys = saved_;
    keys.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO));
    keys.c_cc[VMIN] = 1;
    keys.c_cc[VTIME] = 0;
    restore_ = ::tcsetattr(STDIN_FILENO, TCSANOW, &keys) == 0;
  }
}

KeyInput::~KeyInput() {
  if (restore_) ::tcsetattr(STDIN_FILENO, TCSANOW, &saved_);
}

std::string KeyInput::take() {
  std::string got;
  while (open_) {
    pollfd in{STDIN_FILENO, POLLIN, 0};
    const int ready = ::poll(&in, 1, 0);
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) break;  // nothing now (or poll failed: try next frame)
    if ((in.revents & POLLIN) == 0 && (in.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0) {
      open_ = false;  // closed, or no stdin at all
      break;
    }
    char bytes[64];
    const ssize_t n = ::read(STDIN_FILENO, bytes, sizeof bytes);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      open_ = false;  // the end of a pipe or file (or an error): no more keys
      break;
    }
    got.append(bytes, static_cast<std::size_t>(n));
    if (static_cast<std::size_t>(n) < sizeof bytes) break;
  }
  return got;
}

}  // namespace puppet::drivers::cli

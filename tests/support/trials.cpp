#include "trials.h"

#include <cstdio>
#include <cstdlib>

namespace puppet::test {
namespace {

int read_divisor() {
  const char* text = std::getenv("PUPPET_TEST_TRIALS_DIVISOR");
  if (text == nullptr || *text == '\0') return 1;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value < 1 || value > 1000000) {
    std::fprintf(stderr, "PUPPET_TEST_TRIALS_DIVISOR='%s' is not a positive integer; using 1\n",
                 text);
    return 1;
  }
  return static_cast<int>(value);
}

}  // namespace

int random_trials(int trials) {
  static const int divisor = read_divisor();
  const int reduced = trials / divisor;
  if (divisor == 1 || trials <= 1000) return trials;
  return reduced < 1000 ? 1000 : reduced;
}

}  // namespace puppet::test

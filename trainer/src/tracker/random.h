// The tracker's training randomness: a small generator whose sequence is the same on every
// machine and standard library (std::uniform_*_distribution is not), so the same recipe and
// seed give the same file everywhere. SplitMix64 (Steele, Lea and Flood, 2014) for the
// stream; `fork` derives an independent stream for a numbered piece of work (a tree, a node,
// an image), so results do not depend on how work is shared among threads.
#pragma once

#include <cstdint>

namespace puppet::trainer::tracker {

class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, n) (n > 0), by the multiply-shift reduction (bias below 2^-32 for the
  // n the trainer uses).
  std::uint32_t below(std::uint32_t n) {
    return static_cast<std::uint32_t>(((next() >> 32) * std::uint64_t{n}) >> 32);
  }
  // Uniform in [lo, hi] for integers.
  int between(int lo, int hi) {
    return lo + static_cast<int>(below(static_cast<std::uint32_t>(hi - lo + 1)));
  }
  // Uniform in [0, 1).
  double unit() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }

  // An independent stream for piece `index` of this stream's work.
  Random fork(std::uint64_t index) const {
    Random r(state_ ^ (0xD1B54A32D192ED03ull * (index + 1)));
    r.next();
    return r;
  }

 private:
  std::uint64_t state_;
};

}  // namespace puppet::trainer::tracker

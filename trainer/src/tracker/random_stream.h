// The tracker's training randomness (synthetic bodies, poses and noise; the forest's pixel
// samples and candidate splits): xoshiro256** (Blackman and Vigna, 2018) seeded through
// SplitMix64, with the few distributions the renderer needs written out here, because
// std::*_distribution gives different numbers on different standard libraries and the same
// recipe and seed must give the same bodies, poses and noise on every machine.
//
// The distributions use only +, *, / and comparisons (no log, sin or exp from libm, whose
// last bit may differ between platforms): `normal` is the Irwin-Hall sum of twelve uniforms,
// exact in mean and variance, with tails cut at 6 sigma, which a sensor noise model and a
// body sampler never reach for anyway.
//
// `stream(seed, a, b)` derives an independent generator for a numbered piece of work (frame
// k, body b), so what a frame looks like depends on its number, not on which thread made it.
#pragma once

#include <cstdint>

namespace puppet::trainer::tracker {

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed) {
    for (std::uint64_t& word : state_) word = splitmix(seed);
  }

  // The generator for item (a, b) of the work a seed names.
  static RandomStream stream(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0) {
    std::uint64_t s = seed;
    const std::uint64_t first = splitmix(s) ^ (a * 0x9E3779B97F4A7C15ull);
    std::uint64_t t = first;
    return RandomStream(splitmix(t) ^ (b * 0xD1B54A32D192ED03ull));
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, 1), 53 bits.
  double unit() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  // Uniform in [0, n), n > 0 (multiply-shift: bias below 2^-32 for the counts used here).
  std::uint32_t below(std::uint32_t n) {
    return static_cast<std::uint32_t>(((next() >> 32) * std::uint64_t{n}) >> 32);
  }
  // Uniform in [lo, hi] for integers (lo <= hi).
  int between(int lo, int hi) {
    return lo + static_cast<int>(below(static_cast<std::uint32_t>(hi - lo + 1)));
  }
  bool chance(double p) { return unit() < p; }
  // Mean 0, standard deviation 1: twelve 16-bit uniforms (three draws) minus 6.
  double normal() {
    double sum = 0;
    for (int draw = 0; draw < 3; ++draw) {
      std::uint64_t bits = next();
      for (int part = 0; part < 4; ++part, bits >>= 16) {
        sum += (static_cast<double>(bits & 0xFFFF) + 0.5) * (1.0 / 65536.0);
      }
    }
    return sum - 6.0;
  }
  // Mean 0, standard deviation 1 from one draw: four 16-bit uniforms, centred and scaled
  // (tails cut at 3.46 sigma), for per-pixel fields where twelve would cost too much.
  double rough_normal() {
    std::uint64_t bits = next();
    double sum = 0;
    for (int part = 0; part < 4; ++part, bits >>= 16) {
      sum += (static_cast<double>(bits & 0xFFFF) + 0.5) * (1.0 / 65536.0);
    }
    return (sum - 2.0) * 1.7320508075688772;
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix(std::uint64_t& s) {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

  std::uint64_t state_[4];
};

}  // namespace puppet::trainer::tracker

// The worst error a test measured, with the input that produced it, printed at the end of
// the test so the figures in docs/runtime/fixed-point.md are measured ones.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <string>

namespace puppet::test {

// The spacing of long double at `magnitude`: how far the double-valued references
// themselves can be off. x86-64's long double keeps 64 bits; on ARM it is a double (53
// bits), so a bound that leans on the reference's precision widens by this much there.
inline long double reference_ulp(long double magnitude) {
  return std::ldexp(1.0L, std::ilogb(magnitude) - (std::numeric_limits<long double>::digits - 1));
}

class WorstError {
 public:
  // `what` names the function and the error's unit, e.g. "atan2_q28 (LSB of q28)".
  explicit WorstError(std::string what) : what_(std::move(what)) {}

  void add(double error, std::initializer_list<long long> input) {
    ++count_;
    const double magnitude = std::fabs(error);
    if (magnitude > worst_ || count_ == 1) {
      worst_ = magnitude;
      size_ = 0;
      for (long long v : input) {
        if (size_ < kMaxInputs) input_[size_++] = v;
      }
    }
  }

  double worst() const { return worst_; }
  long long count() const { return count_; }

  void print() const {
    std::string at;
    for (int i = 0; i < size_; ++i) at += (i ? ", " : "") + std::to_string(input_[i]);
    std::printf("[measured] %s: worst |error| %.6f over %lld cases, at input (%s)\n", what_.c_str(),
                worst_, count_, at.c_str());
  }

 private:
  static constexpr int kMaxInputs = 8;
  std::string what_;
  double worst_ = 0;
  long long count_ = 0;
  long long input_[kMaxInputs] = {};
  int size_ = 0;
};

}  // namespace puppet::test

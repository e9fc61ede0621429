// A 128-bit two's-complement integer for the tests' exact references on targets whose
// compiler has no __int128 (32-bit ARM). Only what the references use: +, -, *, shifts,
// &, comparisons, and explicit conversion to any arithmetic type. Products keep the low
// 128 bits, as __int128's do; >> is arithmetic for the signed kind and logical for the
// unsigned one. test_wide128.cpp checks it against __int128 where the host has one.
#pragma once

#include <cmath>
#include <cstdint>
#include <type_traits>

namespace puppet::test {

template <bool Signed>
class Wide128 {
 public:
  constexpr Wide128() = default;
  template <typename T, typename = std::enable_if_t<std::is_integral_v<T>>>
  constexpr Wide128(T v)  // NOLINT: implicit, like a built-in integer promotion
      : lo_(static_cast<uint64_t>(v)), hi_(std::is_signed_v<T> && v < 0 ? ~uint64_t{0} : 0) {}
  static constexpr Wide128 from_halves(uint64_t hi, uint64_t lo) {
    Wide128 w;
    w.hi_ = hi;
    w.lo_ = lo;
    return w;
  }
  constexpr uint64_t hi() const { return hi_; }
  constexpr uint64_t lo() const { return lo_; }

  // Integers keep the low bits, as a narrowing integer conversion does. Floating types are
  // correctly rounded when their significand has at most 62 bits (double; long double on
  // ARM): the top 64 bits of the magnitude carry a sticky bit for the rest.
  template <typename T, typename = std::enable_if_t<std::is_arithmetic_v<T>>>
  explicit operator T() const {
    if constexpr (std::is_integral_v<T>) {
      return static_cast<T>(lo_);
    } else {
      if (negative()) return -static_cast<T>(-*this);
      if (hi_ == 0) return static_cast<T>(lo_);
      int n = 0;  // the bits below the magnitude's top 64: the high half's bit length
      while (n < 64 && (hi_ >> n) != 0) ++n;
      const uint64_t top = n == 64 ? hi_ : (hi_ << (64 - n)) | (lo_ >> n);
      const uint64_t rest = n == 64 ? lo_ : lo_ << (64 - n);
      return std::ldexp(static_cast<T>(top | (rest != 0 ? 1 : 0)), n);
    }
  }

  friend constexpr Wide128 operator+(Wide128 a, Wide128 b) {
    const uint64_t lo = a.lo_ + b.lo_;
    return from_halves(a.hi_ + b.hi_ + (lo < a.lo_ ? 1 : 0), lo);
  }
  friend constexpr Wide128 operator-(Wide128 a) { return ~a + Wide128(1); }
  friend constexpr Wide128 operator~(Wide128 a) { return from_halves(~a.hi_, ~a.lo_); }
  friend constexpr Wide128 operator-(Wide128 a, Wide128 b) { return a + -b; }
  friend constexpr Wide128 operator*(Wide128 a, Wide128 b) {
    Wide128 p = product64(a.lo_, b.lo_);
    p.hi_ += a.hi_ * b.lo_ + a.lo_ * b.hi_;  // the cross terms' low halves; the rest is past 2^128
    return p;
  }
  friend constexpr Wide128 operator&(Wide128 a, Wide128 b) {
    return from_halves(a.hi_ & b.hi_, a.lo_ & b.lo_);
  }
  friend constexpr Wide128 operator<<(Wide128 a, int n) {
    if (n == 0) return a;
    if (n >= 64) return from_halves(a.lo_ << (n - 64), 0);
    return from_halves((a.hi_ << n) | (a.lo_ >> (64 - n)), a.lo_ << n);
  }
  friend constexpr Wide128 operator>>(Wide128 a, int n) {
    const uint64_t fill = Signed && a.negative() ? ~uint64_t{0} : 0;
    if (n == 0) return a;
    if (n >= 64) {
      const uint64_t lo = n == 64 ? a.hi_ : (a.hi_ >> (n - 64)) | (fill << (128 - n));
      return from_halves(fill, lo);
    }
    return from_halves((a.hi_ >> n) | (fill << (64 - n)), (a.lo_ >> n) | (a.hi_ << (64 - n)));
  }
  constexpr Wide128& operator+=(Wide128 b) { return *this = *this + b; }
  constexpr Wide128& operator-=(Wide128 b) { return *this = *this - b; }

  friend constexpr bool operator==(Wide128 a, Wide128 b) {
    return a.hi_ == b.hi_ && a.lo_ == b.lo_;
  }
  friend constexpr bool operator!=(Wide128 a, Wide128 b) { return !(a == b); }
  friend constexpr bool operator<(Wide128 a, Wide128 b) {
    if (a.hi_ != b.hi_) {
      return Signed ? static_cast<int64_t>(a.hi_) < static_cast<int64_t>(b.hi_) : a.hi_ < b.hi_;
    }
    return a.lo_ < b.lo_;
  }
  friend constexpr bool operator>(Wide128 a, Wide128 b) { return b < a; }
  friend constexpr bool operator<=(Wide128 a, Wide128 b) { return !(b < a); }
  friend constexpr bool operator>=(Wide128 a, Wide128 b) { return !(a < b); }

 private:
  constexpr bool negative() const { return Signed && (hi_ >> 63) != 0; }

  // The full 128-bit product of two 64-bit values, from four 32 x 32 products.
  static constexpr Wide128 product64(uint64_t a, uint64_t b) {
    const uint64_t a0 = a & 0xFFFFFFFFu, a1 = a >> 32, b0 = b & 0xFFFFFFFFu, b1 = b >> 32;
    const uint64_t low = a0 * b0, mid1 = a1 * b0, mid2 = a0 * b1, high = a1 * b1;
    const uint64_t carry = ((low >> 32) + (mid1 & 0xFFFFFFFFu) + (mid2 & 0xFFFFFFFFu)) >> 32;
    return from_halves(high + (mid1 >> 32) + (mid2 >> 32) + carry, a * b);
  }

  uint64_t lo_ = 0;
  uint64_t hi_ = 0;
};

}  // namespace puppet::test

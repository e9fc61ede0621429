// Bit-exactness across targets: every function of fixed/ on a fixed set of inputs, hashed.
// The inputs come from raw mt19937_64 words (a sequence the standard defines), so a build
// for any target that computes one bit differently fails here. The recorded hash is the
// x86-64 result; a deliberate change of results must record the new hash (printed below)
// and say why in its commit.
#include <catch2/catch.hpp>

#include <cstdio>
#include <random>

#include "fixed/atan2.h"
#include "fixed/exp.h"
#include "fixed/isqrt.h"
#include "fixed/quat.h"
#include "fixed/reciprocal.h"
#include "fixed/rotate.h"
#include "fixed/rotvec.h"
#include "fixed/sincos.h"
#include "fixed/swing.h"
#include "fixed/vec3.h"

using namespace puppet::rt;

namespace {

class Hash {
 public:
  void add(uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      state_ = (state_ ^ ((v >> (8 * i)) & 0xFFu)) * 0x100000001B3u;  // FNV-1a
    }
  }
  void add_signed(int64_t v) { add(static_cast<uint64_t>(v)); }
  uint64_t value() const { return state_; }

 private:
  uint64_t state_ = 0xCBF29CE484222325u;
};

// A word of any width: the top bits of a raw draw shifted down by a drawn amount.
int32_t any32(std::mt19937_64& rng) {
  const uint64_t w = rng();
  const int64_t full = static_cast<int64_t>(w >> 32) - (int64_t{1} << 31);
  return static_cast<int32_t>(full / (int64_t{1} << (w % 32)));  // defined for negatives
}

Vec3Q30 unit3(std::mt19937_64& rng) {
  return normalize_q30({any32(rng), any32(rng), any32(rng)}).v;
}

QuatQ30 unit4(std::mt19937_64& rng) {
  return quat_normalize({any32(rng), any32(rng), any32(rng), any32(rng)}).q;
}

void add(Hash& h, Vec3Q30 v) {
  h.add_signed(v.x), h.add_signed(v.y), h.add_signed(v.z);
}
void add(Hash& h, QuatQ30 q) {
  h.add_signed(q.w), h.add_signed(q.x), h.add_signed(q.y), h.add_signed(q.z);
}
void add(Hash& h, RotVecQ28 r) {
  h.add_signed(r.x), h.add_signed(r.y), h.add_signed(r.z);
}

}  // namespace

TEST_CASE("fixed/ gives the recorded bits") {
  std::mt19937_64 rng(20240601);
  Hash h;
  // Every draw is its own statement or a braced list (evaluated left to right): the order
  // of function arguments is unspecified, and would change the inputs between compilers.
  for (int i = 0; i < 20000; ++i) {
    const uint64_t w = rng(), w2 = rng(), w3 = rng();
    const int shift = static_cast<int>(w % 64);
    h.add(isqrt32(static_cast<uint32_t>(w)));
    h.add(isqrt64(w));
    h.add(isqrt64_rounded(w >> shift));
    h.add(reciprocal_normalized(static_cast<uint32_t>(w) | 0x80000000u));
    h.add(divide_floor(w2 >> shift, static_cast<uint32_t>(w3)));
    h.add(divide_rounded(w3 >> shift, static_cast<uint32_t>(w2 >> (w % 32))));
    const int32_t s[8] = {any32(rng), any32(rng), any32(rng), any32(rng),
                          any32(rng), any32(rng), any32(rng), any32(rng)};
    h.add_signed(divide_q16_16(s[0], s[1]));
    h.add_signed(atan2_q28(s[2], s[3]));
    const SinCosQ30 sc = sincos_q28(s[4]);
    h.add_signed(sc.sin), h.add_signed(sc.cos);
    h.add_signed(exp_neg_q16_16(static_cast<int32_t>(w >> 43)));
    const Vec3Q30 a = unit3(rng);
    const Vec3Q30 b = unit3(rng);
    h.add_signed(dot_q30(a, b));
    add(h, cross_q30(a, b));
    h.add(length_mm({s[5], s[6], s[7]}));
    add(h, normalize_mm({s[7], s[5], s[6]}).v);
    const QuatQ30 p = unit4(rng);
    const QuatQ30 q = unit4(rng);
    add(h, quat_multiply(p, q));
    add(h, quat_nlerp(p, q, static_cast<q30_t>(w >> 34)));
    const Vec3Mm moved = quat_rotate_mm(p, {s[0] / 256, s[1] / 256, s[2] / 256});
    h.add_signed(moved.x), h.add_signed(moved.y), h.add_signed(moved.z);
    add(h, quat_from_axis_angle(a, s[3]));
    add(h, quat_from_rotvec({s[4], s[5], s[6]}));
    add(h, quat_to_rotvec(p));
    add(h, swing_rotvec(a, b).rotvec);
  }
  std::printf("[measured] fixed/ golden hash: 0x%016llx\n",
              static_cast<unsigned long long>(h.value()));
  REQUIRE(h.value() == 0xf8c58bcf006e1e7cu);  // GCC 12 and Clang 14, x86-64
}

#include "kinect/depth_bits.h"

#include <cstring>
#include <stdexcept>
#include <string>

// x86-64 only: its baseline has the SSE2 the vector kernels load with; GCC or Clang for the
// per-function target attributes.
#if defined(__x86_64__) && defined(__GNUC__)
#define PUPPET_X86_KERNELS 1
#include <immintrin.h>
#else
#define PUPPET_X86_KERNELS 0
#endif

namespace puppet::drivers::kinect {
namespace {

constexpr std::size_t kGroupBytes = 11;  // 8 pixels

// Eight bytes as one big-endian word: compilers make this a single load and a byte swap.
std::uint64_t load_be64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = v << 8 | p[i];
  return v;
}

// Four values with one 64-bit store: written as eight 16-bit stores, the compiler gathered
// them into a vector register one insert at a time, which took a third longer.
void store4(std::uint16_t* out, std::uint64_t a, std::uint64_t b, std::uint64_t c,
            std::uint64_t d) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
  const std::uint64_t word = a << 48 | b << 32 | c << 16 | d;
#else
  const std::uint64_t word = a | b << 16 | c << 32 | d << 48;
#endif
  std::memcpy(out, &word, sizeof word);
}

// Whole groups [first, groups), each from two overlapping loads that cover its 88 bits.
void unpack_groups_portable(const std::uint8_t* packed, std::size_t first, std::size_t groups,
                            std::uint16_t* out) {
  for (std::size_t g = first; g < groups; ++g) {
    const std::uint8_t* b = packed + g * kGroupBytes;
    const std::uint64_t high = load_be64(b);     // bits 0..63 of the group, bit 0 its MSB
    const std::uint64_t low = load_be64(b + 3);  // bits 24..87
    store4(out + g * 8, high >> 53, high >> 42 & 0x7FF, high >> 31 & 0x7FF, high >> 20 & 0x7FF);
    store4(out + g * 8 + 4, high >> 9 & 0x7FF, low >> 22 & 0x7FF, low >> 11 & 0x7FF, low & 0x7FF);
  }
}

// Pixels [first, pixels) one by one, each reading only the bytes its own bits are in: the
// last group of a count that is not a multiple of 8 may end inside a byte.
void unpack_tail(const std::uint8_t* packed, std::size_t first, std::size_t pixels,
                 std::uint16_t* out) {
  for (std::size_t k = first; k < pixels; ++k) {
    const std::size_t top = k * 11, bottom = top + 10;  // the pixel's first and last bit
    std::uint32_t window = 0;
    for (std::size_t byte = top / 8; byte <= bottom / 8; ++byte) {
      window = window << 8 | packed[byte];
    }
    out[k] = static_cast<std::uint16_t>(window >> (7 - bottom % 8) & 0x7FF);
  }
}

#if PUPPET_X86_KERNELS
// One group in one 16-byte register; pixel k starts in byte b = 11k / 8 at bit r = 11k % 8
// from the top. Its 16-bit lane gets bytes b, b + 1 as a big-endian word (kWordBytes); times
// 2^r drops the previous pixel's bits, and >> 5 leaves the pixel's 11. Pixels 2 and 5 (r = 6
// and 7) have only 10 and 9 bits there: the rest is the top of byte b + 2, which a second
// shuffle puts in a lane of its own (kSpillBytes) and a high-half multiply by 2^(3 + r)
// shifts right by 13 - r. A load reads 5 bytes past its group, so the loops stop while 16
// bytes are left and the portable code does the last groups.
alignas(16) constexpr std::int8_t kWordBytes[16] = {1, 0, 2, 1, 3, 2, 5,  4,
                                                    6, 5, 7, 6, 9, 8, 10, 9};
alignas(16) constexpr std::int8_t kSpillBytes[16] = {-1, -1, -1, -1, 4,  -1, -1, -1,
                                                     -1, -1, 8,  -1, -1, -1, -1, -1};
alignas(16) constexpr std::int16_t kWordScale[8] = {1, 8, 64, 2, 16, 128, 4, 32};
alignas(16) constexpr std::int16_t kSpillScale[8] = {0, 0, 1 << 9, 0, 0, 1 << 10, 0, 0};

__m128i load16(const void* p) {
  return _mm_loadu_si128(static_cast<const __m128i*>(p));
}

// Returns the groups done: all but those whose 16-byte load would pass `bytes`.
__attribute__((target("ssse3"))) std::size_t unpack_groups_ssse3(const std::uint8_t* packed,
                                                                 std::size_t groups,
                                                                 std::size_t bytes,
                                                                 std::uint16_t* out) {
  const __m128i word_bytes = load16(kWordBytes), spill_bytes = load16(kSpillBytes);
  const __m128i word_scale = load16(kWordScale), spill_scale = load16(kSpillScale);
  std::size_t g = 0;
  for (; g < groups && g * kGroupBytes + 16 <= bytes; ++g) {
    const __m128i v = load16(packed + g * kGroupBytes);
    const __m128i word = _mm_mullo_epi16(_mm_shuffle_epi8(v, word_bytes), word_scale);
    const __m128i spill = _mm_mulhi_epu16(_mm_shuffle_epi8(v, spill_bytes), spill_scale);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + g * 8),
                     _mm_or_si128(_mm_srli_epi16(word, 5), spill));
  }
  return g;
}

// The same, two groups a step: one in each 128-bit half (AVX2 shuffles within halves).
__attribute__((target("avx2"))) std::size_t unpack_groups_avx2(const std::uint8_t* packed,
                                                               std::size_t groups,
                                                               std::size_t bytes,
                                                               std::uint16_t* out) {
  const __m256i word_bytes = _mm256_broadcastsi128_si256(load16(kWordBytes));
  const __m256i spill_bytes = _mm256_broadcastsi128_si256(load16(kSpillBytes));
  const __m256i word_scale = _mm256_broadcastsi128_si256(load16(kWordScale));
  const __m256i spill_scale = _mm256_broadcastsi128_si256(load16(kSpillScale));
  std::size_t g = 0;
  for (; g + 2 <= groups && g * kGroupBytes + kGroupBytes + 16 <= bytes; g += 2) {
    const std::uint8_t* p = packed + g * kGroupBytes;
    const __m256i v =
        _mm256_inserti128_si256(_mm256_castsi128_si256(load16(p)), load16(p + kGroupBytes), 1);
    const __m256i word = _mm256_mullo_epi16(_mm256_shuffle_epi8(v, word_bytes), word_scale);
    const __m256i spill = _mm256_mulhi_epu16(_mm256_shuffle_epi8(v, spill_bytes), spill_scale);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + g * 8),
                        _mm256_or_si256(_mm256_srli_epi16(word, 5), spill));
  }
  return g;
}
#endif

}  // namespace

std::vector<UnpackKernel> unpack_kernels_available() {
  std::vector<UnpackKernel> kernels{UnpackKernel::Portable};
#if PUPPET_X86_KERNELS
  // Both builtins also check that the OS saves the vector registers.
  if (__builtin_cpu_supports("ssse3")) kernels.push_back(UnpackKernel::Ssse3);
  if (__builtin_cpu_supports("avx2")) kernels.push_back(UnpackKernel::Avx2);
#endif
  return kernels;
}

const char* to_string(UnpackKernel kernel) {
  switch (kernel) {
    case UnpackKernel::Portable:
      return "portable";
    case UnpackKernel::Ssse3:
      return "ssse3";
    case UnpackKernel::Avx2:
      return "avx2";
  }
  return "?";
}

void unpack_depth_11bit_with(UnpackKernel kernel, const std::uint8_t* packed, std::size_t pixels,
                             std::uint16_t* out) {
  const std::size_t groups = pixels / 8;
  std::size_t done = 0;
  switch (kernel) {
    case UnpackKernel::Portable:
      break;
#if PUPPET_X86_KERNELS
    case UnpackKernel::Ssse3:
      if (!__builtin_cpu_supports("ssse3")) throw std::invalid_argument("CPU lacks SSSE3");
      done = unpack_groups_ssse3(packed, groups, packed_11bit_bytes(pixels), out);
      break;
    case UnpackKernel::Avx2:
      if (!__builtin_cpu_supports("avx2")) throw std::invalid_argument("CPU lacks AVX2");
      done = unpack_groups_avx2(packed, groups, packed_11bit_bytes(pixels), out);
      break;
#endif
    default:
      throw std::invalid_argument(std::string("no ") + to_string(kernel) + " kernel here");
  }
  unpack_groups_portable(packed, done, groups, out);
  unpack_tail(packed, groups * 8, pixels, out);
}

void unpack_depth_11bit(const std::uint8_t* packed, std::size_t pixels, std::uint16_t* out) {
  static const UnpackKernel fastest = unpack_kernels_available().back();
  unpack_depth_11bit_with(fastest, packed, pixels, out);
}

void pack_depth_11bit(const std::uint16_t* values, std::size_t pixels, std::uint8_t* packed) {
  // Written bit by bit on purpose: a second, obviously-right formulation to test the fast
  // unpacker against.
  const std::size_t bytes = packed_11bit_bytes(pixels);
  for (std::size_t i = 0; i < bytes; ++i) packed[i] = 0;
  for (std::size_t k = 0; k < pixels; ++k) {
    const unsigned v = values[k] & 0x7FFu;
    for (unsigned bit = 0; bit < 11; ++bit) {
      if (v >> (10 - bit) & 1u) {
        const std::size_t at = k * 11 + bit;
        packed[at / 8] = static_cast<std::uint8_t>(packed[at / 8] | 0x80u >> (at % 8));
      }
    }
  }
}

}  // namespace puppet::drivers::kinect

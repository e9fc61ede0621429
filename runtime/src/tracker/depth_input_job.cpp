#include "tracker/depth_input_job.h"

#include "tracker/lanes.h"
#include "tracker/tracker_format.h"

namespace puppet::rt::tracker {
namespace {

constexpr uint32_t kPixels = uint32_t{kWidth} * kHeight;

// A reading as a key whose minimum is the nearest valid one: the depth less one, so that no
// reading (0xFFFF, above any valid depth less one: max_mm <= 8000) is the greatest, and the
// depth is the key plus one in 16 bits (0xFFFF + 1 is 0, no reading). Millimetres and RAW11
// get a loop each, so the per-pixel code has no branch on the format.
struct Millimetres {
  uint16_t min_mm, span;  // span = max_mm - min_mm
  uint16_t key(uint16_t v) const {
    // One unsigned compare holds v to [min_mm, max_mm]; 0 (no reading) falls below min_mm.
    return static_cast<uint16_t>(v - min_mm) <= span ? static_cast<uint16_t>(v - 1) : 0xFFFF;
  }
};

// RAW11 through keys made once a frame from the table: kRawValues + 1 of them, the last for
// every value past the table (no reading).
struct Raw11 {
  const uint16_t* keys;
  uint16_t key(uint16_t v) const { return keys[v < kRawValues ? v : kRawValues]; }
};

// The same for rows known to hold no value past the table.
struct Raw11Within {
  const uint16_t* keys;
  uint16_t key(uint16_t v) const { return keys[v]; }
};

// No value of the n (a multiple of 4) at p is kRawValues or more: the bits above the table's
// 11 of every lane, four values at once.
bool within_table(const uint16_t* p, uint32_t n) {
  static_assert(kRawValues == 2048, "11 bits");
  uint64_t any = 0;
  for (uint32_t i = 0; i < n; i += 4) any |= lanes::load4(p + i);
  return (any & lanes::spread(0xF800u)) == 0;
}

uint16_t depth_of(uint32_t key) {
  return static_cast<uint16_t>(key + 1);
}

uint32_t nearest(uint32_t a, uint32_t b) {
  return a < b ? a : b;
}

template <typename Reading>
void copy_full(const Reading& r, const uint16_t* in, uint16_t* out) {
  for (uint32_t i = 0; i < kPixels; ++i) out[i] = depth_of(r.key(in[i]));
}

// Millimetres at full size, four pixels at once (lanes.h): a lane is kept when it reads
// within [min_mm, max_mm], else 0. Bit 15 apart (a reading of 2^15 or more is past any
// max_mm), each lane's x < 2^15, so x + 2^15 - min_mm and x + 2^15 - 1 - max_mm stay inside
// it: the first reaches 2^15 exactly when x >= min_mm, the second when x > max_mm.
void copy_full(const Millimetres& r, const uint16_t* in, uint16_t* out) {
  const uint64_t low = lanes::spread(0x8000u - r.min_mm);
  const uint64_t high = lanes::spread(0x8000u - 1 - (r.min_mm + r.span));
  for (uint32_t i = 0; i < kPixels; i += 4) {
    const uint64_t v = lanes::load4(in + i), x = v & ~lanes::kHigh;
    const uint64_t keep = (x + low) & ~((x + high) | v) & lanes::kHigh;
    lanes::store4(out + i, v & ((keep >> 15) * 0xFFFF));
  }
}

// The working pixel of the 2 x 2 block at `top`.
template <typename Reading>
uint16_t halved(const Reading& r, const uint16_t* top) {
  const uint16_t* bottom = top + 2u * kWidth;
  const uint32_t a = nearest(r.key(top[0]), r.key(top[1]));
  const uint32_t b = nearest(r.key(bottom[0]), r.key(bottom[1]));
  return depth_of(nearest(a, b));
}

// One working row from the two image rows at `top`, four pixels a turn (the loop's own
// instructions are a fifth of the work per pixel otherwise).
template <typename Reading>
void halve_row(const Reading& r, const uint16_t* top, uint16_t* o) {
  static_assert(kWidth % 4 == 0, "pixels in fours");
  for (uint32_t col = 0; col < kWidth; col += 4) {
    for (uint32_t k = 0; k < 4; ++k) o[col + k] = halved(r, top + 2 * (col + k));
  }
}

template <typename Reading>
void halve(const Reading& r, const uint16_t* in, uint16_t* out) {
  for (uint32_t row = 0; row < kHeight; ++row) {
    halve_row(r, in + 4u * row * kWidth, out + row * kWidth);
  }
}

// RAW11 rows as a sensor gives them (every value within 11 bits) without the test per value.
void halve(const Raw11& r, const uint16_t* in, uint16_t* out) {
  for (uint32_t row = 0; row < kHeight; ++row) {
    const uint16_t* top = in + 4u * row * kWidth;
    if (within_table(top, 4u * kWidth)) {
      halve_row(Raw11Within{r.keys}, top, out + row * kWidth);
    } else {
      halve_row(r, top, out + row * kWidth);
    }
  }
}

template <typename Reading>
void convert(const Reading& r, const puppet_depth_image& image, uint16_t* out) {
  if (image.width == kWidth) {
    copy_full(r, image.pixels, out);
  } else {
    halve(r, image.pixels, out);
  }
}

}  // namespace

bool DepthInputJob::Validate() const {
  if (!image || !image->pixels || !out.data || out.size < uint32_t{kWidth} * kHeight) return false;
  const bool full = image->width == kWidth && image->height == kHeight;
  const bool double_size = image->width == 2 * kWidth && image->height == 2 * kHeight;
  if (!full && !double_size) return false;
  if (image->format != PUPPET_DEPTH_MM && image->format != PUPPET_DEPTH_RAW11) return false;
  if (image->format == PUPPET_DEPTH_RAW11 && ((!image->raw_to_mm && !nominal_raw_to_mm) ||
                                              !raw_keys.data || raw_keys.size < kRawValues + 1u)) {
    return false;
  }
  if (image->reserved0 != 0 || (image->flags & ~PUPPET_DEPTH_BACKGROUND_REMOVED) != 0) return false;
  return min_mm >= 1 && min_mm <= max_mm && max_mm <= 8000;
}

bool DepthInputJob::Run() const {
  if (!Validate()) return false;
  const Millimetres mm = {min_mm, static_cast<uint16_t>(max_mm - min_mm)};
  if (image->format == PUPPET_DEPTH_RAW11) {
    const uint16_t* table = image->raw_to_mm ? image->raw_to_mm : nominal_raw_to_mm;
    for (uint32_t r = 0; r < kRawValues; ++r) raw_keys[r] = mm.key(table[r]);
    raw_keys[kRawValues] = 0xFFFF;
    convert(Raw11{raw_keys.data}, *image, out.data);
  } else {
    convert(mm, *image, out.data);
  }
  return true;
}

}  // namespace puppet::rt::tracker

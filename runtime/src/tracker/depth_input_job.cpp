#include "tracker/depth_input_job.h"

#include "tracker/tracker_format.h"

namespace puppet::rt::tracker {
namespace {

// A reading as a key whose minimum is the nearest valid one: no reading is 0xFFFF, above any
// valid depth (max_mm <= 8000). Millimetres and RAW11 get a loop each, so the per-pixel code
// has no branch on the format.
struct Millimetres {
  uint16_t min_mm, span;  // span = max_mm - min_mm
  uint16_t key(uint16_t v) const {
    // One unsigned compare holds v to [min_mm, max_mm]; 0 (no reading) falls below min_mm.
    return static_cast<uint16_t>(v - min_mm) <= span ? v : 0xFFFF;
  }
  uint16_t depth(uint16_t v) const { return static_cast<uint16_t>(v - min_mm) <= span ? v : 0; }
};

struct Raw11 {
  const uint16_t* table;
  Millimetres mm;
  uint16_t key(uint16_t v) const { return mm.key(v < kRawValues ? table[v] : 0); }
  uint16_t depth(uint16_t v) const { return mm.depth(v < kRawValues ? table[v] : 0); }
};

uint16_t depth_of(uint16_t key) {
  return key == 0xFFFF ? 0 : key;
}

uint16_t nearest(uint16_t a, uint16_t b) {
  return a < b ? a : b;
}

template <typename Reading>
void copy_full(const Reading& r, const uint16_t* in, uint16_t* out) {
  for (uint32_t i = 0; i < uint32_t{kWidth} * kHeight; ++i) out[i] = r.depth(in[i]);
}

template <typename Reading>
void halve(const Reading& r, const uint16_t* in, uint16_t* out) {
  const uint32_t in_width = 2u * kWidth;
  for (uint32_t row = 0; row < kHeight; ++row) {
    const uint16_t* top = in + 2u * row * in_width;
    const uint16_t* bottom = top + in_width;
    uint16_t* o = out + row * kWidth;
    for (uint32_t col = 0; col < kWidth; ++col) {
      const uint16_t a = nearest(r.key(top[2 * col]), r.key(top[2 * col + 1]));
      const uint16_t b = nearest(r.key(bottom[2 * col]), r.key(bottom[2 * col + 1]));
      o[col] = depth_of(nearest(a, b));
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
  if (image->format == PUPPET_DEPTH_RAW11 && !image->raw_to_mm && !nominal_raw_to_mm) return false;
  if (image->reserved0 != 0 || (image->flags & ~PUPPET_DEPTH_BACKGROUND_REMOVED) != 0) return false;
  return min_mm >= 1 && min_mm <= max_mm;
}

bool DepthInputJob::Run() const {
  if (!Validate()) return false;
  const Millimetres mm = {min_mm, static_cast<uint16_t>(max_mm - min_mm)};
  if (image->format == PUPPET_DEPTH_RAW11) {
    const Raw11 raw = {image->raw_to_mm ? image->raw_to_mm : nominal_raw_to_mm, mm};
    convert(raw, *image, out.data);
  } else {
    convert(mm, *image, out.data);
  }
  return true;
}

}  // namespace puppet::rt::tracker

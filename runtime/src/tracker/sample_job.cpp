#include "tracker/sample_job.h"

#include "fixed/isqrt.h"
#include "fixed/reciprocal.h"
#include "tracker/mask.h"
#include "tracker/tracker_format.h"

namespace puppet::rt::tracker {
namespace {

// The grid of step s over the bounds, written while it stays within the cap; false (with
// the samples so far of no use) when it meets more.
bool fill(const SampleJob& j, uint32_t s, uint32_t* count) {
  const PersonResult& p = *j.person;
  uint32_t n = 0;
  for (uint32_t row = p.row_min; row <= p.row_max; row += s) {
    for (uint32_t col = p.col_min; col <= p.col_max; col += s) {
      const uint32_t i = row * kWidth + col;
      if (j.mask[i] != kMaskPerson) continue;
      if (n == j.cap) return false;
      j.samples[n++] = i;
    }
  }
  *count = n;
  return true;
}

}  // namespace

bool SampleJob::Validate() const {
  return mask.data && mask.size >= uint32_t{kWidth} * kHeight && person && cap >= 1 &&
         samples.data && samples.size >= cap && count && stride &&
         (!person->found || (person->col_max < kWidth && person->row_max < kHeight));
}

bool SampleJob::Run() const {
  if (!Validate()) return false;
  *count = 0;
  *stride = 0;
  if (!person->found || person->pixels == 0) return true;
  uint32_t s = isqrt32(divide_floor(person->pixels, cap));
  if (s == 0) s = 1;
  // s grows until the grid is sparse enough; at s = 320 it meets at most one pixel.
  while (!fill(*this, s, count)) ++s;
  *stride = static_cast<uint16_t>(s);
  return true;
}

}  // namespace puppet::rt::tracker

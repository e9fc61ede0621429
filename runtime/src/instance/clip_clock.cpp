#include "instance/clip_clock.h"

#include "fixed/reciprocal.h"

namespace puppet::rt {
namespace {

constexpr uint64_t kTicksPerFrame = uint64_t{1} << 16;
// Q16.16 seconds stop below 32768 s: the clock of a clip-less class saturates there.
constexpr uint64_t kMaxTicks = uint64_t{INT32_MAX} * 1000;

}  // namespace

q16_16_t clip_time(const ClipClock& clock, uint32_t frame_rate) {
  const uint32_t t = divide_rounded(clock.ticks, frame_rate);
  return t > INT32_MAX ? INT32_MAX : static_cast<q16_16_t>(t);
}

void advance_clock(ClipClock* clock, const ClipHeaderRecord* clip, uint32_t frame_rate) {
  clock->ticks += kTicksPerFrame;
  // The span in ticks: duration (Q16.16 s) * frame_rate, exact in uint64 (< 2^31 * 1000).
  const uint64_t span =
      clip ? uint64_t{static_cast<uint32_t>(clip_duration(*clip))} * frame_rate : kMaxTicks;
  if (clock->ticks < span) return;
  if (clip && (clip->flags & kClipLoop) != 0 && span > 0) {
    // One frame is less than a span (or the span is below a frame: then restart).
    clock->ticks = clock->ticks - span < span ? clock->ticks - span : 0;
  } else {
    clock->ticks = span;
  }
}

}  // namespace puppet::rt

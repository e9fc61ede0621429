// The nominal raw-to-millimetre table the tracker uses when the caller gives none: 2048
// entries, raw 2047 (the Kinect's "no reading") maps to 0, and the readings grow with the
// raw disparity (depth is 1 / (a - b raw): monotonic), so a damaged table shows.
#include "tracker/tracker_opening.h"

namespace puppet::rt::tracker {

bool check_depth_table(Opening& o) {
  container::SectionBytes s;
  if (!o.require(kSectionDepthTable, kRawValues, &s)) return false;
  const uint16_t* table = reinterpret_cast<const uint16_t*>(s.data);
  if (table[kRawValues - 1] != 0) {
    o.refuse_in(kSectionDepthTable).add("raw 2047 (no reading) must map to 0");
    return false;
  }
  uint16_t last = 0;
  for (uint32_t raw = 0; raw < kRawValues; ++raw) {
    if (table[raw] == 0) continue;
    if (table[raw] < last) {
      o.refuse_in(kSectionDepthTable)
          .add("raw ")
          .add(raw)
          .add(" maps to ")
          .add(uint32_t{table[raw]})
          .add(" mm, nearer than a smaller raw value's ")
          .add(uint32_t{last});
      return false;
    }
    last = table[raw];
  }
  o.view.depth_table = table;
  return true;
}

}  // namespace puppet::rt::tracker

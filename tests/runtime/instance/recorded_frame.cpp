#include "recorded_frame.h"

#include <cmath>

namespace puppet::test {

puppet_user_frame recorded_frame(const formats::UserFrame& f) {
  puppet_user_frame u{};
  for (std::size_t j = 0; j < PUPPET_USER_JOINTS; ++j) {
    u.position_mm[j][0] = static_cast<std::int32_t>(std::lround(f.position_mm[j].x));
    u.position_mm[j][1] = static_cast<std::int32_t>(std::lround(f.position_mm[j].y));
    u.position_mm[j][2] = static_cast<std::int32_t>(std::lround(f.position_mm[j].z));
    u.tracking[j] = static_cast<std::uint8_t>(f.state[j]);
    if (u.tracking[j] != PUPPET_NOT_TRACKED) u.user_present = 1;
  }
  return u;
}

}  // namespace puppet::test

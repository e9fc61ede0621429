#include "osc/osc_names.h"

#include <cstdio>
#include <stdexcept>

namespace puppet::formats {

namespace {

std::string hex_byte(unsigned char c) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%02x", c);
  return text;
}

}  // namespace

std::string osc_name_problem(std::string_view name) {
  if (name.empty()) return "is empty";
  for (std::size_t i = 0; i < name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    const std::string at = " at byte " + std::to_string(i);
    if (c >= 0x80) return "has a non-ASCII byte " + hex_byte(c) + at;
    if (c < 0x20 || c == 0x7f) return "has the control byte " + hex_byte(c) + at;
    if (c == ' ') return "has a space" + at;
    if (std::string_view("#*,/?[]{}").find(static_cast<char>(c)) != std::string_view::npos) {
      return std::string("has '") + static_cast<char>(c) + "'" + at;
    }
  }
  return "";
}

void require_osc_joint_names(const Skeleton& skeleton) {
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    const std::string& name = skeleton.joints[j].name;
    const std::string problem = osc_name_problem(name);
    if (problem.empty()) continue;
    throw std::invalid_argument(
        "joint " + std::to_string(j) + " '" + name +
        "' cannot be an OSC address part (/puppet/joint/" + name + "): it " + problem +
        " (OSC allows printable ASCII except space and # * , / ? [ ] { }); rename the joint in "
        "the character file (a glTF's helper joints can also be dropped: [character] "
        "exclude)");
  }
}

}  // namespace puppet::formats

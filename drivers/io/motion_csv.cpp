#include "io/motion_csv.h"

#include <cstdio>
#include <stdexcept>

#include "core/files.h"

namespace puppet::drivers::io {
namespace {

// A name as one CSV field: quoted when it holds a comma, a quote or a line break.
std::string field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

void write_motion_csv(const std::string& path, const formats::Skeleton& skeleton,
                      const formats::Motion& motion, const std::vector<std::string>& classes) {
  if (motion.joint_count != skeleton.size() || classes.size() != motion.frame_count()) {
    throw std::invalid_argument("the motion does not belong to the skeleton");
  }
  std::string text = "frame,time_s,class,root_x_mm,root_y_mm,root_z_mm";
  for (const formats::Joint& j : skeleton.joints) {
    for (const char* c : {".w", ".x", ".y", ".z"}) text += "," + field(j.name + c);
  }
  text += "\n";
  char number[64];
  for (std::size_t f = 0; f < motion.frame_count(); ++f) {
    std::snprintf(number, sizeof number, "%zu,%.6f,", f, static_cast<double>(f) / motion.fps);
    text += number + field(classes[f]);
    const formats::Vec3& root = motion.translation(f, 0);
    std::snprintf(number, sizeof number, ",%.0f,%.0f,%.0f", root.x, root.y, root.z);
    text += number;
    for (std::size_t j = 0; j < skeleton.size(); ++j) {
      const formats::Quat& q = motion.rotation(f, j);
      std::snprintf(number, sizeof number, ",%.9f,%.9f,%.9f,%.9f", q.w, q.x, q.y, q.z);
      text += number;
    }
    text += "\n";
  }
  formats::write_file_atomic(path, text);
}

void write_classes_csv(const std::string& path, const std::vector<std::string>& classes) {
  std::string text = "frame,class\n";
  for (std::size_t f = 0; f < classes.size(); ++f) {
    text += std::to_string(f) + "," + field(classes[f]) + "\n";
  }
  formats::write_file_atomic(path, text);
}

}  // namespace puppet::drivers::io

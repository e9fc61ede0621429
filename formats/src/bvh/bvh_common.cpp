#include "bvh/bvh_common.h"

#include <cmath>
#include <stdexcept>
#include <unordered_set>

#include "core/text.h"

namespace puppet::formats {

std::size_t BvhFile::total_channels() const {
  std::size_t total = 0;
  for (const auto& list : channels) total += list.size();
  return total;
}

// Indexed by BvhChannel: positions X Y Z, then rotations X Y Z.
constexpr const char* kChannelNames[] = {"Xposition", "Yposition", "Zposition",
                                         "Xrotation", "Yrotation", "Zrotation"};

const char* bvh_channel_name(BvhChannel channel) {
  return kChannelNames[static_cast<int>(channel)];
}

namespace bvh_detail {

void check_scale(double scale_to_mm) {
  if (!std::isfinite(scale_to_mm) || !(scale_to_mm > 0) || scale_to_mm > 1e6) {
    throw std::invalid_argument("BVH scale_to_mm must be finite and in (0, 1e6], got " +
                                std::to_string(scale_to_mm));
  }
}

void check_sizes(const BvhFile& file) {
  check_scale(file.scale_to_mm);
  auto refuse = [](const std::string& reason) {
    throw std::invalid_argument("inconsistent BvhFile: " + reason);
  };
  if (file.channels.size() != file.skeleton.size()) {
    refuse(std::to_string(file.channels.size()) + " channel lists for " +
           std::to_string(file.skeleton.size()) + " joints");
  }
  if (auto problem = frame_time_problem(file.frame_time_s); !problem.empty()) refuse(problem);
  if (file.frame_count > static_cast<std::size_t>(kBvhMaxFrames) ||
      file.values.size() != file.frame_count * file.total_channels()) {
    refuse(std::to_string(file.values.size()) + " values for " + std::to_string(file.frame_count) +
           " frames of " + std::to_string(file.total_channels()) + " channels");
  }
}

bool is_position(BvhChannel channel) {
  return static_cast<int>(channel) < 3;
}

int axis_of(BvhChannel channel) {
  return static_cast<int>(channel) % 3;
}

std::string frame_time_problem(double seconds) {
  if (seconds >= kBvhMinFrameTime && seconds <= kBvhMaxFrameTime) return "";
  return "frame time " + std::to_string(seconds) + " s is outside [1e-6, 3600] s";
}

static bool equal_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    auto lower = [](char c) {
      return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
    };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

bool channel_from_name(std::string_view name, BvhChannel* out) {
  for (int c = 0; c < 6; ++c) {
    if (equal_ignoring_case(name, kChannelNames[c])) {
      *out = static_cast<BvhChannel>(c);
      return true;
    }
  }
  return false;
}

std::string normalized_name(std::string_view name) {
  std::string flat(name);
  for (char& c : flat) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::string out;
  for (std::string_view token : split_whitespace(flat)) {
    if (!out.empty()) out += ' ';
    out += token == "{" ? std::string_view("_") : token;  // a lone '{' would end the name
  }
  return out;
}

void name_end_sites(Skeleton& skeleton) {
  std::unordered_set<std::string> taken;
  for (const Joint& joint : skeleton.joints) {
    if (!joint.is_end_site) taken.insert(joint.name);
  }
  for (Joint& joint : skeleton.joints) {
    if (!joint.is_end_site) continue;
    const std::string base = skeleton.joints[joint.parent].name + "_End";
    std::string name = base;
    for (int n = 2; taken.count(name); ++n) name = base + std::to_string(n);
    taken.insert(name);
    joint.name = name;
  }
}

}  // namespace bvh_detail
}  // namespace puppet::formats

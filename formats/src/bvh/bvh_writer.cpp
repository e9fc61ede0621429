// The BVH writer. It refuses (std::invalid_argument) anything the reader would not read
// back as the same file, so a written BVH always round-trips.
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "bvh/bvh.h"
#include "bvh/bvh_common.h"
#include "core/files.h"
#include "core/text.h"

namespace puppet::formats {

namespace {

[[noreturn]] void refuse(const std::string& reason) {
  throw std::invalid_argument("cannot write BVH: " + reason);
}

// Fixed-point with `decimals` digits, trailing zeros and a bare "-0" dropped; locale-free.
void append_number(std::string& out, double value, int decimals) {
  char buffer[64] = {};
  std::to_chars_result result{buffer, std::errc()};
  if (std::isfinite(value) && std::fabs(value) < 2 * kMaxMagnitude) {
    result =
        std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  }
  std::string_view text(buffer, static_cast<std::size_t>(result.ptr - buffer));
  // The reader's bound applies to the number as written (a value converted from millimetres
  // may round onto or off the bound).
  double written = 0;
  if (!text.empty()) std::from_chars(text.data(), text.data() + text.size(), written);
  if (text.empty() || std::fabs(written) > kMaxMagnitude) {
    refuse("value " + std::to_string(value) + " is not finite or exceeds 1e9");
  }
  if (text.find('.') != std::string_view::npos) {
    while (text.back() == '0') text.remove_suffix(1);
    if (text.back() == '.') text.remove_suffix(1);
  }
  if (text == "-0") text = "0";
  out += text;
}

void check_structure(const BvhFile& file) {
  const Skeleton& skeleton = file.skeleton;
  try {
    skeleton.validate();
  } catch (const std::invalid_argument& e) {
    refuse(e.what());
  }
  bvh_detail::check_sizes(file);
  // File order is depth-first: each joint's parent is the previous joint or one of its
  // ancestors, which is what the stack of open blocks holds.
  std::vector<int> open;
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const Joint& joint = skeleton.joints[i];
    while (!open.empty() && open.back() != joint.parent) open.pop_back();
    if (joint.parent >= 0 && open.empty()) {
      refuse("joint '" + joint.name + "' is out of depth-first order");
    }
    if (joint.parent >= 0 && skeleton.joints[joint.parent].is_end_site) {
      refuse("End Site '" + skeleton.joints[joint.parent].name + "' has a child");
    }
    if (joint.is_end_site && (joint.parent < 0 || !file.channels[i].empty())) {
      refuse("End Site '" + joint.name + "' is a root or has channels");
    }
    if (!joint.is_end_site && bvh_detail::normalized_name(joint.name) != joint.name) {
      refuse("joint name '" + joint.name + "' would not read back the same");
    }
    if (file.channels[i].size() > 6) refuse("joint '" + joint.name + "' has over 6 channels");
    open.push_back(static_cast<int>(i));
    if (open.size() > kBvhMaxDepth) refuse("joints nested deeper than the reader accepts");
  }
  if (skeleton.size() > kBvhMaxJoints) refuse("more joints than the reader accepts");
}

void append_hierarchy(std::string& out, const BvhFile& file, int decimals) {
  const Skeleton& skeleton = file.skeleton;
  std::vector<int> open;
  auto indent = [&](std::size_t level) { out.append(level, '\t'); };
  auto close_until = [&](int parent) {
    while (!open.empty() && open.back() != parent) {
      open.pop_back();
      indent(open.size());
      out += "}\n";
    }
  };
  out += "HIERARCHY\n";
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const Joint& joint = skeleton.joints[i];
    close_until(joint.parent);
    indent(open.size());
    if (joint.is_end_site) {
      out += "End Site\n";
    } else {
      out += (joint.parent < 0 ? "ROOT " : "JOINT ") + joint.name + "\n";
    }
    indent(open.size());
    out += "{\n";
    indent(open.size() + 1);
    out += "OFFSET";
    for (int axis = 0; axis < 3; ++axis) {
      out += ' ';
      append_number(out, joint.offset[axis] / file.scale_to_mm, decimals);
    }
    out += '\n';
    if (!joint.is_end_site) {
      indent(open.size() + 1);
      out += "CHANNELS " + std::to_string(file.channels[i].size());
      for (BvhChannel channel : file.channels[i])
        out += std::string(" ") + bvh_channel_name(channel);
      out += '\n';
    }
    open.push_back(static_cast<int>(i));
  }
  close_until(-1);
}

}  // namespace

std::string format_bvh(const BvhFile& file, int decimals) {
  if (decimals < 0 || decimals > 15) refuse("decimals must be in [0, 15]");
  check_structure(file);
  std::string out;
  append_hierarchy(out, file, decimals);
  out += "MOTION\nFrames: " + std::to_string(file.frame_count) + "\nFrame Time: ";
  char buffer[32];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, file.frame_time_s);
  out.append(buffer, result.ptr);
  out += '\n';
  const std::size_t width = file.total_channels();
  for (std::size_t frame = 0; frame < file.frame_count && width > 0; ++frame) {
    for (std::size_t i = 0; i < width; ++i) {
      if (i) out += ' ';
      append_number(out, file.values[frame * width + i], decimals);
    }
    out += '\n';
  }
  return out;
}

void write_bvh(const std::string& path, const BvhFile& file, int decimals) {
  write_file_atomic(path, format_bvh(file, decimals));
}

}  // namespace puppet::formats

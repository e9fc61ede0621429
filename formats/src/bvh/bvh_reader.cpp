// The BVH reader. The hierarchy is read with an explicit stack of open joint blocks (no
// recursion, so no depth can overflow the call stack); the motion rows are read token by
// token, and a row must lie on one line so a short or long row is caught where it is.
#include <algorithm>
#include <filesystem>
#include <unordered_set>

#include "bvh/bvh.h"
#include "bvh/bvh_common.h"
#include "core/files.h"
#include "core/text.h"

namespace puppet::formats {

namespace {

class HierarchyReader {
 public:
  HierarchyReader(TokenStream& tokens, BvhFile& out, double scale)
      : ts_(tokens), out_(out), scale_(scale) {}

  void read() {
    ts_.expect("HIERARCHY");
    if (ts_.peek() != "ROOT") fail_expected("ROOT");
    // Several ROOT blocks are legal in some tools' files: each starts its own tree.
    while (ts_.peek() == "ROOT") {
      ts_.next("ROOT");
      open_block(-1, false);
      read_children();
    }
    bvh_detail::name_end_sites(out_.skeleton);
  }

 private:
  [[noreturn]] void fail_expected(const char* what) {
    if (ts_.at_end()) ts_.fail(std::string("expected ") + what + ", found end of file");
    std::string found(ts_.peek().substr(0, 40));
    ts_.fail(std::string("expected ") + what + ", found '" + found + "'");
  }

  // Everything inside the blocks opened so far, until the outermost one closes.
  void read_children() {
    while (!open_.empty()) {
      const int top = open_.back();
      const bool in_end_site = out_.skeleton.joints[top].is_end_site;
      std::string_view token = ts_.peek();
      if (token == "}") {
        ts_.next("'}'");
        open_.pop_back();
      } else if (in_end_site) {
        fail_expected("'}' closing the End Site");
      } else if (token == "JOINT") {
        ts_.next("JOINT");
        open_block(top, false);
      } else if (token == "End") {
        ts_.next("End");
        ts_.expect("Site");
        open_block(top, true);
      } else {
        fail_expected("JOINT, End Site or '}'");
      }
    }
  }

  // After ROOT, JOINT or "End Site": the name, '{', OFFSET and (not for End Sites) CHANNELS.
  void open_block(int parent, bool end_site) {
    if (out_.skeleton.joints.size() >= kBvhMaxJoints) {
      ts_.fail("more than " + std::to_string(kBvhMaxJoints) + " joints");
    }
    if (open_.size() >= kBvhMaxDepth) {
      ts_.fail("joints nested deeper than " + std::to_string(kBvhMaxDepth) + " levels");
    }
    Joint joint;
    joint.parent = parent;
    joint.is_end_site = end_site;
    if (!end_site) joint.name = read_name();
    ts_.expect("{");
    ts_.expect("OFFSET");
    for (int axis = 0; axis < 3; ++axis) joint.offset[axis] = ts_.next_number("OFFSET") * scale_;
    std::vector<BvhChannel> channels;
    if (!end_site && ts_.peek() == "CHANNELS") channels = read_channels();
    open_.push_back(static_cast<int>(out_.skeleton.joints.size()));
    out_.skeleton.joints.push_back(std::move(joint));
    out_.channels.push_back(std::move(channels));
  }

  // The name is every word on the keyword's line up to '{' ("JOINT Left Hip" is legal).
  std::string read_name() {
    const std::size_t line = ts_.line();
    if (ts_.at_end() || ts_.peek() == "{") fail_expected("a joint name");
    std::string name(ts_.next("a joint name"));
    while (!ts_.at_end() && ts_.line() == line && ts_.peek() != "{") {
      name += ' ';
      name += ts_.next("a joint name");
    }
    if (!names_.insert(name).second) {
      throw FormatError(Location::at_line(ts_.file(), line),
                        "duplicate joint name '" + name.substr(0, 40) + "'");
    }
    return name;
  }

  std::vector<BvhChannel> read_channels() {
    ts_.expect("CHANNELS");
    const auto count = static_cast<std::size_t>(ts_.next_integer("the channel count", 0, 6));
    std::vector<BvhChannel> channels;
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t line = ts_.line();
      std::string_view token = ts_.next("a channel name");
      BvhChannel channel;
      auto fail_here = [&](const std::string& reason) {
        throw FormatError(Location::at_line(ts_.file(), line), reason);
      };
      if (!bvh_detail::channel_from_name(token, &channel)) {
        fail_here("unknown channel '" + std::string(token.substr(0, 40)) + "' (CHANNELS " +
                  std::to_string(count) + " needs " + std::to_string(count) + " names)");
      }
      if (std::find(channels.begin(), channels.end(), channel) != channels.end()) {
        fail_here(std::string("channel ") + bvh_channel_name(channel) + " given twice");
      }
      channels.push_back(channel);
    }
    return channels;
  }

  TokenStream& ts_;
  BvhFile& out_;
  double scale_;
  std::vector<int> open_;
  std::unordered_set<std::string> names_;
};

void read_motion(TokenStream& ts, std::string_view content, BvhFile& out) {
  ts.expect("MOTION");
  ts.expect("Frames:");
  out.frame_count = static_cast<std::size_t>(ts.next_integer("Frames", 0, kBvhMaxFrames));
  ts.expect("Frame");
  ts.expect("Time:");
  const std::size_t time_line = ts.line();
  out.frame_time_s = ts.next_number("Frame Time");
  if (auto problem = bvh_detail::frame_time_problem(out.frame_time_s); !problem.empty()) {
    throw FormatError(Location::at_line(ts.file(), time_line), "Frame Time: " + problem);
  }
  const std::size_t width = out.total_channels();
  // Every value takes at least two bytes, so this bounds the reservation by the file size
  // whatever "Frames:" claims.
  out.values.reserve(std::min(out.frame_count * width, content.size() / 2));
  for (std::size_t frame = 0; frame < out.frame_count && width > 0; ++frame) {
    const std::string row =
        "frame " + std::to_string(frame + 1) + " of " + std::to_string(out.frame_count);
    if (ts.at_end()) ts.fail("the file ends before " + row);
    const std::size_t line = ts.line();
    for (std::size_t i = 0; i < width; ++i) {
      if (ts.at_end() || ts.line() != line) {
        throw FormatError(
            Location::at_line(ts.file(), line),
            row + " has " + std::to_string(i) + " values, expected " + std::to_string(width));
      }
      out.values.push_back(ts.next_number("a channel value"));
    }
    if (!ts.at_end() && ts.line() == line) {
      ts.fail(row + " has more than the expected " + std::to_string(width) + " values");
    }
  }
  if (!ts.at_end()) {
    ts.fail("more data after the " + std::to_string(out.frame_count) + " declared frames");
  }
}

}  // namespace

BvhFile parse_bvh(std::string_view content, const std::string& file_for_errors,
                  const BvhOptions& options) {
  bvh_detail::check_scale(options.scale_to_mm);
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  if (content.substr(0, kBom.size()) == kBom) content.remove_prefix(kBom.size());
  BvhFile out;
  out.scale_to_mm = options.scale_to_mm;
  out.skeleton.name = std::filesystem::path(file_for_errors).stem().string();
  TokenStream ts(file_for_errors, content);
  HierarchyReader(ts, out, options.scale_to_mm).read();
  read_motion(ts, content, out);
  return out;
}

BvhFile read_bvh(const std::string& path, const BvhOptions& options) {
  return parse_bvh(read_file(path), path, options);
}

}  // namespace puppet::formats

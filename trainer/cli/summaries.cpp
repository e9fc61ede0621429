#include "summaries.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "core/text.h"

namespace puppet::trainer::cli {

using nlohmann::json;

namespace {

std::string fixed(double v, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

std::string vec_text(const formats::Vec3& v) {
  return "(" + fixed(v.x, 1) + ", " + fixed(v.y, 1) + ", " + fixed(v.z, 1) + ")";
}

void tree_text(const formats::Skeleton& s, int joint, int depth, std::ostringstream& out) {
  const formats::Joint& j = s.joints[joint];
  out << "  " << std::string(2 * depth, ' ') << j.name << (j.is_end_site ? " [end site]" : "")
      << "  offset " << vec_text(j.offset) << " mm\n";
  for (int child : s.children(joint)) tree_text(s, child, depth + 1, out);
}

std::size_t end_sites(const formats::Skeleton& s) {
  std::size_t n = 0;
  for (const formats::Joint& j : s.joints) n += j.is_end_site;
  return n;
}

}  // namespace

json character_summary_json(const formats::Character& character) {
  const formats::Skeleton& s = character.skeleton;
  json joints = json::array();
  for (const formats::Joint& j : s.joints) {
    joints.push_back({{"name", j.name},
                      {"parent", j.parent >= 0 ? json(s.joints[j.parent].name) : json(nullptr)},
                      {"offset_mm", {j.offset.x, j.offset.y, j.offset.z}},
                      {"end_site", j.is_end_site}});
  }
  json clips = json::array();
  for (const formats::Motion& m : character.clips) {
    clips.push_back({{"name", m.name},
                     {"frames", m.frame_count()},
                     {"fps", m.fps},
                     {"duration_s", m.duration_s()}});
  }
  return {{"skeleton",
           {{"name", s.name},
            {"joint_count", s.size()},
            {"end_sites", end_sites(s)},
            {"up", {s.body.up.x, s.body.up.y, s.body.up.z}},
            {"forward", s.body.forward_known
                            ? json({s.body.forward.x, s.body.forward.y, s.body.forward.z})
                            : json(nullptr)},
            {"joints", joints}}},
          {"clips", clips}};
}

std::string character_summary_text(const formats::Character& character) {
  const formats::Skeleton& s = character.skeleton;
  std::ostringstream out;
  out << "skeleton '" << s.name << "': " << s.size() << " joints";
  if (std::size_t e = end_sites(s)) out << " (" << e << " of them end sites)";
  out << "\n";
  for (std::size_t j = 0; j < s.size(); ++j) {
    if (s.joints[j].parent < 0) tree_text(s, static_cast<int>(j), 0, out);
  }
  out << character.clips.size() << (character.clips.size() == 1 ? " clip" : " clips") << "\n";
  for (const formats::Motion& m : character.clips) {
    out << "  " << m.name << ": " << m.frame_count() << " frames at " << fixed(m.fps, 2) << " fps, "
        << fixed(m.duration_s(), 2) << " s\n";
  }
  return out.str();
}

namespace {

struct StateCounts {
  std::size_t tracked = 0, inferred = 0, not_tracked = 0;
  std::size_t total() const { return tracked + inferred + not_tracked; }
};

StateCounts count_states(const formats::Recording& r) {
  StateCounts c;
  for (const formats::UserFrame& f : r.frames) {
    for (formats::TrackingState s : f.state) {
      if (s == formats::TrackingState::Tracked)
        ++c.tracked;
      else if (s == formats::TrackingState::Inferred)
        ++c.inferred;
      else
        ++c.not_tracked;
    }
  }
  return c;
}

double duration(const formats::Recording& r) {
  return r.frames.size() > 1 ? r.frames.back().time_s - r.frames.front().time_s : 0.0;
}

double mean_fps(const formats::Recording& r) {
  double d = duration(r);
  return d > 0 ? static_cast<double>(r.frames.size() - 1) / d : 0.0;
}

}  // namespace

json recording_summary_json(const formats::Recording& r) {
  StateCounts c = count_states(r);
  double total = c.total() ? static_cast<double>(c.total()) : 1.0;
  json segments = json::array();
  for (const formats::Segment& s : r.segments) {
    segments.push_back(
        {{"label", s.label}, {"first_frame", s.first_frame}, {"last_frame", s.last_frame}});
  }
  return {{"joint_set", r.joints.name},
          {"joint_count", r.joints.size()},
          {"joints", r.joints.names},
          {"frames", r.frames.size()},
          {"duration_s", duration(r)},
          {"mean_fps", mean_fps(r)},
          {"tracking",
           {{"tracked", c.tracked / total},
            {"inferred", c.inferred / total},
            {"not_tracked", c.not_tracked / total}}},
          {"metadata", r.metadata},
          {"segments", segments},
          {"truncated", r.truncated},
          {"truncated_at_byte", r.truncated ? json(r.truncated_at_byte) : json(nullptr)}};
}

std::string recording_summary_text(const formats::Recording& r) {
  StateCounts c = count_states(r);
  double total = c.total() ? static_cast<double>(c.total()) : 1.0;
  std::ostringstream out;
  out << "joint set " << r.joints.name << " (" << r.joints.size() << " joints)\n"
      << r.frames.size() << " frames, " << fixed(duration(r), 2) << " s, mean "
      << fixed(mean_fps(r), 2) << " fps\n"
      << "joints tracked " << fixed(100 * c.tracked / total, 1) << "%, inferred "
      << fixed(100 * c.inferred / total, 1) << "%, not tracked "
      << fixed(100 * c.not_tracked / total, 1) << "%\n";
  if (!r.metadata.empty()) {
    out << "metadata:\n";
    for (const auto& [key, value] : r.metadata) out << "  " << key << " = " << value << "\n";
  }
  if (!r.segments.empty()) {
    out << r.segments.size() << " segments:\n";
    for (const formats::Segment& s : r.segments) {
      out << "  " << s.label << ": frames " << s.first_frame << "-" << s.last_frame << "\n";
    }
  }
  if (r.truncated) {
    out << "WARNING: the file is cut short at byte " << r.truncated_at_byte
        << "; the complete frames before the cut are shown\n";
  }
  return out.str();
}

namespace {

struct DepthStats {
  std::size_t body_pixels = 0;
  std::uint16_t min = 0, max = 0;
};

DepthStats depth_stats(const formats::DepthSequence& d) {
  DepthStats st;
  st.min = UINT16_MAX;
  for (std::uint16_t v : d.values) {
    if (v == 0) continue;
    ++st.body_pixels;
    st.min = std::min(st.min, v);
    st.max = std::max(st.max, v);
  }
  if (st.body_pixels == 0) st.min = 0;
  return st;
}

std::vector<std::string> label_lines(const std::string& content) {
  std::vector<std::string> lines;
  for (const formats::TextLine& line : formats::split_lines(content)) {
    std::string_view t = formats::trim(line.text);
    if (!t.empty()) lines.emplace_back(t);
  }
  return lines;
}

}  // namespace

json depth_summary_json(const formats::DepthSequence& d) {
  DepthStats st = depth_stats(d);
  const double pixels =
      static_cast<double>(d.width * d.height * std::max<std::size_t>(1, d.frame_count()));
  return {{"width", d.width},
          {"height", d.height},
          {"frames", d.frame_count()},
          {"fps", d.fps},
          {"foreground_fraction", static_cast<double>(st.body_pixels) / pixels},
          {"value_range", {st.min, st.max}},
          {"metadata", d.metadata}};
}

std::string depth_summary_text(const formats::DepthSequence& d) {
  DepthStats st = depth_stats(d);
  std::ostringstream out;
  out << d.frame_count() << " depth frames of " << d.width << " x " << d.height << " at "
      << fixed(d.fps, 0) << " fps\n"
      << "foreground pixels per frame "
      << fixed(d.frame_count()
                   ? static_cast<double>(st.body_pixels) / static_cast<double>(d.frame_count())
                   : 0.0,
               0)
      << ", values " << st.min << "-" << st.max << " (0 = background)\n";
  if (!d.metadata.empty()) {
    out << "metadata:\n";
    for (const auto& [key, value] : d.metadata) out << "  " << key << " = " << value << "\n";
  }
  return out.str();
}

json label_list_summary_json(const std::string& content) {
  std::vector<std::string> lines = label_lines(content);
  return {{"entries", lines.size()}, {"lines", lines}};
}

std::string label_list_summary_text(const std::string& content) {
  std::vector<std::string> lines = label_lines(content);
  std::ostringstream out;
  out << lines.size() << " entries (labels or sequence names; no frames)\n";
  const std::size_t shown = std::min<std::size_t>(lines.size(), 12);
  for (std::size_t i = 0; i < shown; ++i) out << "  " << lines[i] << "\n";
  if (shown < lines.size()) out << "  ... " << lines.size() - shown << " more\n";
  return out.str();
}

namespace {

std::string clip_text(const formats::ProjectClip& c) {
  return c.as_written();
}

const char* method_name(formats::MatchingMethod m) {
  return m == formats::MatchingMethod::Paper ? "paper" : "default";
}

}  // namespace

json project_summary_json(const formats::Project& p) {
  json pairs = json::array();
  for (const formats::ProjectPair& pair : p.pairs) {
    pairs.push_back({{"user", clip_text(pair.user)},
                     {"character", clip_text(pair.character)},
                     {"align", pair.align == formats::PairAlign::Dtw ? "dtw" : "resample"}});
  }
  json classes = json::array();
  for (const formats::ProjectClass& c : p.classes) {
    classes.push_back({{"name", c.name},
                       {"clip", c.clip ? json(clip_text(*c.clip)) : json(nullptr)},
                       {"idle", c.idle},
                       {"examples", c.examples.size()}});
  }
  json pins = json::array();
  for (const formats::JointPair& pin : p.matching.pins) pins.push_back({pin.user, pin.character});
  return {{"name", p.name},
          {"user", {{"joint_set", p.user.joint_set}, {"mirror", p.user.mirror}}},
          {"character", {{"file", p.character.file.as_written}, {"exclude", p.character.exclude}}},
          {"matching",
           {{"method", method_name(p.matching.method)},
            {"weights", p.matching.auto_weights ? json("auto")
                                                : json({{"ori", p.matching.w_ori},
                                                        {"bet", p.matching.w_bet},
                                                        {"per", p.matching.w_per}})},
            {"min_similarity", p.matching.min_similarity},
            {"pins", pins}}},
          {"pairs", pairs},
          {"classes", classes}};
}

std::string project_summary_text(const formats::Project& p) {
  std::ostringstream out;
  if (!p.name.empty()) out << "project '" << p.name << "'\n";
  out << "user: " << p.user.joint_set << (p.user.mirror ? " (mirrored, kiosk)" : "") << "\n"
      << "character: " << p.character.file.as_written << "\n"
      << "matching: " << method_name(p.matching.method) << " method, "
      << (p.matching.auto_weights
              ? std::string("automatic weights")
              : "weights ori " + fixed(p.matching.w_ori, 2) + " bet " + fixed(p.matching.w_bet, 2) +
                    " per " + fixed(p.matching.w_per, 2))
      << ", " << p.matching.pins.size() << " pins, " << p.matching.forbid.size() << " forbids\n"
      << p.pairs.size() << " paired examples\n";
  for (const formats::ProjectPair& pair : p.pairs) {
    out << "  " << clip_text(pair.user) << " -> " << clip_text(pair.character) << "\n";
  }
  out << p.classes.size() << " classes\n";
  for (const formats::ProjectClass& c : p.classes) {
    out << "  " << c.name << ": " << (c.clip ? clip_text(*c.clip) : std::string("no clip"))
        << (c.idle ? " (idle)" : "") << ", " << c.examples.size()
        << (c.examples.size() == 1 ? " example" : " examples") << "\n";
  }
  std::vector<formats::FormatError> missing = formats::check_project_files(p);
  for (const formats::FormatError& e : missing) out << "MISSING: " << e.what() << "\n";
  return out.str();
}

}  // namespace puppet::trainer::cli

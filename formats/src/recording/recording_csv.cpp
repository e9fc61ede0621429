#include "recording/recording_csv.h"

#include <charconv>
#include <climits>
#include <cmath>
#include <stdexcept>

#include "core/files.h"
#include "core/text.h"
#include "recording/recording_checks.h"

namespace puppet::formats {

namespace {

constexpr std::string_view kFormatName = "puppet-recording-csv";
constexpr const char* kAxisColumns[3] = {".x_mm", ".y_mm", ".z_mm"};
constexpr const char* kStateColumn = ".state";

// Strings (names, keys, values, labels) are single tokens: percent-encoded so they hold no
// blank, control byte, comma or quote; the empty string is written "".
bool must_escape(unsigned char c) {
  return c <= 0x20 || c == 0x7F || c == '%' || c == ',' || c == '"';
}

std::string encode(std::string_view s) {
  if (s.empty()) return "\"\"";
  static const char* const kHex = "0123456789ABCDEF";
  std::string out;
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (must_escape(c)) {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 0xF];
    } else {
      out += ch;
    }
  }
  return out;
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

std::string decode(std::string_view token, const Location& where, const char* what) {
  if (token == "\"\"") return "";
  std::string out;
  for (std::size_t i = 0; i < token.size(); ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c == '%') {
      if (token.size() - i < 3 || hex_value(token[i + 1]) < 0 || hex_value(token[i + 2]) < 0) {
        throw FormatError(where, std::string("bad %-escape in ") + what);
      }
      out += static_cast<char>(hex_value(token[i + 1]) * 16 + hex_value(token[i + 2]));
      i += 2;
    } else if (must_escape(c)) {
      throw FormatError(where, std::string(what) + " holds a character that must be %-escaped");
    } else {
      out += static_cast<char>(c);
    }
  }
  if (out.size() > recording_rules::kMaxStringBytes) {
    throw FormatError(where, recording_rules::string_problem(out, what));
  }
  return out;
}

void put_number(std::string& out, double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);  // shortest round trip
  out.append(buffer, result.ptr);
}

std::vector<std::string> column_names(const JointSet& joints) {
  std::vector<std::string> columns{"time_s"};
  for (const std::string& name : joints.names) {
    const std::string n = encode(name);
    for (const char* axis : kAxisColumns) columns.push_back(n + axis);
    columns.push_back(n + kStateColumn);
  }
  return columns;
}

class CsvReader {
 public:
  CsvReader(std::string_view text, const std::string& file)
      : file_(file), lines_(split_lines(text)) {}

  Recording read() {
    read_format_line();
    read_comment_lines();
    read_header_row();
    read_rows();
    for (std::size_t i = 0; i < rec_.segments.size(); ++i) {
      const std::string problem =
          recording_rules::segment_problem(rec_.segments[i], rec_.frames.size());
      if (!problem.empty()) throw FormatError(Location::at_line(file_, segment_lines_[i]), problem);
    }
    try {
      rec_.validate();  // the safety net; every rule was checked line by line
    } catch (const std::invalid_argument& e) {
      throw FormatError(Location::whole(file_), e.what());
    }
    return std::move(rec_);
  }

 private:
  Location here() const { return Location::at_line(file_, current_line()); }
  std::size_t current_line() const {
    if (lines_.empty()) return 1;
    return next_ < lines_.size() ? lines_[next_].number : lines_.back().number;
  }
  [[noreturn]] void fail(const std::string& reason) const { throw FormatError(here(), reason); }

  void skip_blank() {
    while (next_ < lines_.size() && trim(lines_[next_].text).empty()) ++next_;
  }

  // "# keyword args..." as tokens after the '#'; empty when the line is not a comment.
  std::vector<std::string_view> comment_tokens() const {
    std::string_view line = trim(lines_[next_].text);
    if (line.empty() || line.front() != '#') return {};
    return split_whitespace(line.substr(1));
  }

  void read_format_line() {
    skip_blank();
    if (next_ == lines_.size())
      fail("empty file: expected '# " + std::string(kFormatName) + " 1.0'");
    const auto tokens = comment_tokens();
    if (tokens.size() != 2 || tokens[0] != kFormatName) {
      fail("not a puppet recording CSV: the first line must be '# " + std::string(kFormatName) +
           " <version>'");
    }
    const std::string_view version = tokens[1];
    const auto dot = version.find('.');
    if (dot == std::string_view::npos)
      fail("format version '" + std::string(version) + "' is not <major>.<minor>");
    major_ = static_cast<unsigned>(
        parse_integer(version.substr(0, dot), here(), "the major version", 0, 65535));
    minor_ = static_cast<unsigned>(
        parse_integer(version.substr(dot + 1), here(), "the minor version", 0, 65535));
    const std::string problem = recording_rules::version_problem(major_, minor_);
    if (!problem.empty()) fail(problem);
    ++next_;
  }

  void read_comment_lines() {
    for (skip_blank(); next_ < lines_.size(); ++next_, skip_blank()) {
      const auto tokens = comment_tokens();
      if (trim(lines_[next_].text).front() != '#') break;
      if (tokens.empty()) fail("a '#' line without a keyword");
      const std::string_view keyword = tokens[0];
      if (keyword == "joint-set") {
        read_joint_set(tokens);
      } else if (keyword == "joint") {
        read_joint(tokens);
      } else if (keyword == "metadata") {
        expect_args(tokens, 3, "# metadata <key> <value>");
        std::string key = decode(tokens[1], here(), "a metadata key");
        if (key.empty()) fail("a metadata key is empty");
        std::string value = decode(tokens[2], here(), "a metadata value");
        if (!rec_.metadata.emplace(key, std::move(value)).second) {
          fail("metadata key '" + key.substr(0, 40) + "' appears twice");
        }
      } else if (keyword == "segment") {
        expect_args(tokens, 4, "# segment <first_frame> <last_frame> <label>");
        Segment s;
        s.first_frame = static_cast<std::size_t>(
            parse_integer(tokens[1], here(), "a segment's first frame", 0, LLONG_MAX));
        s.last_frame = static_cast<std::size_t>(
            parse_integer(tokens[2], here(), "a segment's last frame", 0, LLONG_MAX));
        s.label = decode(tokens[3], here(), "a segment label");
        rec_.segments.push_back(std::move(s));
        segment_lines_.push_back(current_line());
      } else if (minor_ <= recording_rules::kVersionMinor) {
        fail("unknown header keyword '" + std::string(keyword).substr(0, 40) + "'");
      }  // else: a keyword of a newer minor version, skipped
    }
  }

  void expect_args(const std::vector<std::string_view>& tokens, std::size_t count,
                   const char* form) const {
    if (tokens.size() != count) fail(std::string("expected '") + form + "'");
  }

  void read_joint_set(const std::vector<std::string_view>& tokens) {
    if (have_joint_set_) fail("a second '# joint-set' line");
    have_joint_set_ = true;
    if (tokens.size() == 3 && tokens[1] == "builtin") {
      const std::string name = decode(tokens[2], here(), "the joint set's name");
      const JointSet* builtin = builtin_joint_set(name);
      if (!builtin) fail("unknown built-in joint set '" + name.substr(0, 40) + "'");
      rec_.joints = *builtin;
      declared_joints_ = builtin->size();
    } else if (tokens.size() == 4 && tokens[1] == "custom") {
      rec_.joints.name = decode(tokens[2], here(), "the joint set's name");
      declared_joints_ = static_cast<std::size_t>(
          parse_integer(tokens[3], here(), "the joint count", 1, recording_rules::kMaxJoints));
    } else {
      fail("expected '# joint-set builtin <name>' or '# joint-set custom <name> <count>'");
    }
    custom_ = tokens[1] == "custom";
  }

  void read_joint(const std::vector<std::string_view>& tokens) {
    if (!have_joint_set_ || !custom_)
      fail("a '# joint' line without a '# joint-set custom' line before it");
    expect_args(tokens, 5, "# joint <index> <name> <parent> <mirror>");
    const std::size_t index = rec_.joints.names.size();
    if (index == declared_joints_) fail("more '# joint' lines than the joint set's count");
    const long long limit = static_cast<long long>(declared_joints_) - 1;
    if (parse_integer(tokens[1], here(), "the joint index", 0, limit) !=
        static_cast<long long>(index)) {
      fail("joint " + std::string(tokens[1]) + " out of order: expected joint " +
           std::to_string(index));
    }
    rec_.joints.names.push_back(decode(tokens[2], here(), "a joint name"));
    rec_.joints.parents.push_back(
        static_cast<int>(parse_integer(tokens[3], here(), "a joint's parent", -1, limit)));
    rec_.joints.mirror.push_back(
        static_cast<int>(parse_integer(tokens[4], here(), "a joint's mirror", 0, limit)));
    if (rec_.joints.names.size() == declared_joints_) {  // the set is complete: check it
      const std::string problem = recording_rules::joint_set_problem(rec_.joints);
      if (!problem.empty()) fail(problem);
    }
  }

  void read_header_row() {
    if (!have_joint_set_) fail("missing the '# joint-set' line");
    if (rec_.joints.names.size() != declared_joints_) {
      fail("the joint set declares " + std::to_string(declared_joints_) + " joints, " +
           std::to_string(rec_.joints.names.size()) + " '# joint' lines follow");
    }
    if (next_ == lines_.size()) fail("missing the header row (time_s,...)");
    const std::vector<std::string> expected = column_names(rec_.joints);
    const auto fields = split_fields(lines_[next_].text, ',');
    if (fields.size() != expected.size()) {
      fail("the header row has " + std::to_string(fields.size()) + " columns, expected " +
           std::to_string(expected.size()) + " (time_s and 4 per joint)");
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (fields[i] != expected[i]) {
        fail("header column " + std::to_string(i + 1) + " is '" +
             std::string(fields[i]).substr(0, 40) + "', expected '" + expected[i].substr(0, 40) +
             "'");
      }
    }
    ++next_;
  }

  void read_rows() {
    const std::size_t n = rec_.joints.size();
    const std::size_t columns = 1 + 4 * n;
    for (skip_blank(); next_ < lines_.size(); ++next_, skip_blank()) {
      const std::string_view line = trim(lines_[next_].text);
      if (line.front() == '#') fail("a '#' line among the frame rows");
      const auto fields = split_fields(line, ',');
      if (fields.size() != columns) {
        fail("frame row has " + std::to_string(fields.size()) + " columns, expected " +
             std::to_string(columns));
      }
      const Location at = here();
      UserFrame frame;
      frame.time_s = parse_number(fields[0], at, "time_s");
      frame.position_mm.resize(n);
      frame.state.resize(n);
      for (std::size_t j = 0; j < n; ++j) {
        const std::size_t c = 1 + 4 * j;
        frame.position_mm[j] = {parse_number(fields[c], at, "x_mm"),
                                parse_number(fields[c + 1], at, "y_mm"),
                                parse_number(fields[c + 2], at, "z_mm")};
        frame.state[j] =
            static_cast<TrackingState>(parse_integer(fields[c + 3], at, "state", 0, 2));
      }
      const double earliest = rec_.frames.empty() ? -HUGE_VAL : rec_.frames.back().time_s;
      const std::string problem = recording_rules::frame_problem(frame, n, earliest);
      if (!problem.empty()) fail("frame " + std::to_string(rec_.frames.size()) + ": " + problem);
      rec_.frames.push_back(std::move(frame));
    }
  }

  const std::string& file_;
  std::vector<TextLine> lines_;
  std::size_t next_ = 0;
  unsigned major_ = 0;
  unsigned minor_ = 0;
  bool have_joint_set_ = false;
  bool custom_ = false;
  std::size_t declared_joints_ = 0;
  std::vector<std::size_t> segment_lines_;
  Recording rec_;
};

}  // namespace

Recording parse_recording_csv(std::string_view text, const std::string& file_for_errors) {
  return CsvReader(text, file_for_errors).read();
}

Recording read_recording_csv(const std::string& path) {
  return parse_recording_csv(read_file(path), path);
}

bool looks_like_recording_csv(std::string_view head) {
  const std::string prefix = "# " + std::string(kFormatName) + " ";
  return head.substr(0, prefix.size()) == prefix;
}

std::string format_recording_csv(const Recording& recording) {
  recording_rules::require(recording_rules::recording_problem(recording));
  const JointSet& joints = recording.joints;
  std::string out = "# " + std::string(kFormatName) + " " +
                    std::to_string(recording_rules::kVersionMajor) + "." +
                    std::to_string(recording_rules::kVersionMinor) + "\n";
  if (builtin_joint_set(joints.name)) {
    out += "# joint-set builtin " + encode(joints.name) + "\n";
  } else {
    out += "# joint-set custom " + encode(joints.name) + " " + std::to_string(joints.size()) + "\n";
    for (std::size_t i = 0; i < joints.size(); ++i) {
      out += "# joint " + std::to_string(i) + " " + encode(joints.names[i]) + " " +
             std::to_string(joints.parents[i]) + " " + std::to_string(joints.mirror[i]) + "\n";
    }
  }
  for (const auto& [key, value] : recording.metadata) {
    out += "# metadata " + encode(key) + " " + encode(value) + "\n";
  }
  for (const Segment& s : recording.segments) {
    out += "# segment " + std::to_string(s.first_frame) + " " + std::to_string(s.last_frame) + " " +
           encode(s.label) + "\n";
  }
  const std::vector<std::string> columns = column_names(joints);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i > 0) out += ',';
    out += columns[i];
  }
  out += '\n';
  for (const UserFrame& frame : recording.frames) {
    put_number(out, frame.time_s);
    for (std::size_t j = 0; j < joints.size(); ++j) {
      for (int axis = 0; axis < 3; ++axis) {
        out += ',';
        put_number(out, frame.position_mm[j][axis]);
      }
      out += ',';
      out += static_cast<char>('0' + static_cast<int>(frame.state[j]));
    }
    out += '\n';
  }
  return out;
}

void write_recording_csv(const std::string& path, const Recording& recording) {
  write_file_atomic(path, format_recording_csv(recording));
}

}  // namespace puppet::formats

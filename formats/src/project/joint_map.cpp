#include "project/joint_map.h"

#include "core/error.h"
#include "core/files.h"
#include "core/text.h"

namespace puppet::formats {

const std::string* JointNameMap::source_of(std::string_view target) const {
  for (const auto& [t, s] : entries) {
    if (t == target) return &s;
  }
  return nullptr;
}

void JointNameMap::set(const std::string& target, const std::string& source) {
  for (auto& entry : entries) {
    if (entry.first == target) {
      entry.second = source;
      return;
    }
  }
  entries.emplace_back(target, source);
}

static bool valid_name(std::string_view name) {
  if (name.empty()) return false;
  for (char c : name) {
    auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f || c == '=' || c == ',' || c == '#') return false;
  }
  return true;
}

JointNameMap parse_joint_map(std::string_view text, const std::string& file_for_errors) {
  JointNameMap map;
  std::vector<std::size_t> lines;  // line of each entry, for "already mapped at line N"
  for (const TextLine& line : split_lines(text)) {
    Location where = Location::at_line(file_for_errors, line.number);
    std::string_view content = line.text.substr(0, line.text.find('#'));
    if (trim(content).empty()) continue;
    for (std::string_view entry : split_fields(content, ',')) {
      if (entry.empty()) continue;  // "a=b," or ",,"
      std::size_t eq = entry.find('=');
      if (eq == std::string_view::npos) {
        throw FormatError(where, "expected 'target = source', found '" + std::string(entry) + "'");
      }
      std::string_view target = trim(entry.substr(0, eq));
      std::string_view source = trim(entry.substr(eq + 1));
      if (!valid_name(target) || !valid_name(source)) {
        throw FormatError(where,
                          "expected 'target = source' with two non-empty joint names, "
                          "found '" +
                              std::string(entry) + "'");
      }
      if (map.source_of(target)) {
        std::size_t first = 0;
        for (std::size_t i = 0; i < map.entries.size(); ++i) {
          if (map.entries[i].first == target) first = lines[i];
        }
        throw FormatError(where, "joint '" + std::string(target) + "' is already mapped at line " +
                                     std::to_string(first));
      }
      map.entries.emplace_back(std::string(target), std::string(source));
      lines.push_back(line.number);
    }
  }
  return map;
}

JointNameMap read_joint_map(const std::string& path) {
  return parse_joint_map(read_file(path), path);
}

std::string format_joint_map(const JointNameMap& map) {
  std::string out = "# target = source (puppet joint map)\n";
  for (const auto& [target, source] : map.entries) out += target + " = " + source + "\n";
  return out;
}

void write_joint_map(const std::string& path, const JointNameMap& map) {
  write_file_atomic(path, format_joint_map(map));
}

}  // namespace puppet::formats

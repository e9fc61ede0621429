// Reading a TOML file against a schema, for every puppet file written in TOML (the project
// file, the tracker recipe): toml++ parses; these helpers check each table's keys (a typo is
// refused with a suggestion) and each value's type and range, and fail with the file, the
// line and the key path ("class[2].clip"). One place, so every TOML file puppet reads
// reports its errors alike.
#pragma once

#include <toml++/toml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "project/project.h"

namespace puppet::formats {

constexpr long long kMaxTomlCount = 1000000000;  // bound on any frame number or count

const char* toml_type_name(const toml::node& n);
std::size_t toml_line(const toml::node& n);
// The text quoted for a message, cut after 60 characters.
std::string shown(std::string_view s);
bool has_control_chars(std::string_view s);

// One table of the file and its key path ("", "user", "class[2]").
struct Section {
  const toml::table& table;
  std::string path;

  std::string key(std::string_view k) const {
    return path.empty() ? std::string(k) : path + "." + std::string(k);
  }
  std::size_t line() const { return toml_line(table); }
};

class TomlSchema {
 public:
  // `file` names the file in errors; relative paths in it resolve against `base_dir`.
  TomlSchema(std::string file, std::string base_dir)
      : file_(std::move(file)), base_dir_(std::move(base_dir)) {}

  // toml++'s parse, its errors as FormatError at their line.
  toml::table parse(std::string_view text) const;

  [[noreturn]] void fail(std::size_t line, const std::string& key,
                         const std::string& reason) const {
    throw FormatError(Location::at_line(file_, line ? line : 1),
                      key.empty() ? reason : key + ": " + reason);
  }

  void check_keys(const Section& s, std::initializer_list<std::string_view> known) const;
  const toml::node* get(const Section& s, std::string_view k) const { return s.table.get(k); }

  std::optional<std::string> opt_string(const Section& s, std::string_view k) const;
  std::string req_string(const Section& s, std::string_view k) const;
  std::optional<bool> opt_bool(const Section& s, std::string_view k) const;
  std::optional<long long> opt_integer(const Section& s, std::string_view k, long long min,
                                       long long max) const;
  enum class Bound { Positive, NonNegative };
  std::optional<double> opt_number(const Section& s, std::string_view k, Bound bound) const;
  int choice(const Section& s, std::string_view k, std::initializer_list<std::string_view> words,
             int fallback) const;
  const toml::table* opt_table(const Section& s, std::string_view k) const;
  std::vector<const toml::table*> table_array(const Section& s, std::string_view k) const;
  // The array at `k`, nullptr when absent; any other value is refused as "expected an array
  // of `what`".
  const toml::array* opt_array(const Section& s, std::string_view k, const char* what) const;
  std::vector<std::string> string_array(const Section& s, std::string_view k) const;
  // An array of numbers (integers accepted), each in [min, max]; nullopt when the key is absent.
  std::optional<std::vector<double>> opt_number_array(const Section& s, std::string_view k,
                                                      double min, double max) const;
  // An array of integers, each in [min, max].
  std::vector<long long> integer_array(const Section& s, std::string_view k, long long min,
                                       long long max) const;

  // A path as written at `key` (line `line`), resolved against the base folder.
  ProjectPath make_path(const std::string& written, const std::string& key, std::size_t line) const;

 protected:
  std::string file_;
  std::string base_dir_;
};

}  // namespace puppet::formats

#include "project/toml_schema.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/text.h"
#include "project/project_names.h"

namespace puppet::formats {

namespace fs = std::filesystem;

const char* toml_type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "nothing";
  }
}

std::size_t toml_line(const toml::node& n) {
  return n.source().begin.line;
}

std::string shown(std::string_view s) {
  constexpr std::size_t kShown = 60;
  std::string out(s.substr(0, kShown));
  if (s.size() > kShown) out += "...";
  return "'" + out + "'";
}

bool has_control_chars(std::string_view s) {
  return std::any_of(s.begin(), s.end(), [](char c) {
    auto u = static_cast<unsigned char>(c);
    return u < 0x20 || u == 0x7f;
  });
}

void TomlSchema::check_keys(const Section& s, std::initializer_list<std::string_view> known) const {
  for (auto&& [k, value] : s.table) {
    std::string_view name = k.str();
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    std::size_t line = k.source().begin.line ? k.source().begin.line : toml_line(value);
    std::string where = s.path.empty() ? "at the top level" : "in [" + s.path + "]";
    std::string guess = closest_name(name, known);
    std::string hint = guess.empty() ? " (known keys: " + join_names(known) + ")"
                                     : "; did you mean '" + guess + "'?";
    fail(line, s.key(name), "unknown key " + shown(name) + " " + where + hint);
  }
}

std::optional<std::string> TomlSchema::opt_string(const Section& s, std::string_view k) const {
  const toml::node* n = get(s, k);
  if (!n) return std::nullopt;
  if (!n->is_string()) {
    fail(toml_line(*n), s.key(k), std::string("expected a string, found ") + toml_type_name(*n));
  }
  return n->as_string()->get();
}

std::string TomlSchema::req_string(const Section& s, std::string_view k) const {
  std::optional<std::string> v = opt_string(s, k);
  if (!v) fail(s.line(), s.key(k), "required key is missing");
  return *v;
}

std::optional<bool> TomlSchema::opt_bool(const Section& s, std::string_view k) const {
  const toml::node* n = get(s, k);
  if (!n) return std::nullopt;
  if (!n->is_boolean()) {
    fail(toml_line(*n), s.key(k),
         std::string("expected true or false, found ") + toml_type_name(*n));
  }
  return n->as_boolean()->get();
}

std::optional<long long> TomlSchema::opt_integer(const Section& s, std::string_view k,
                                                 long long min, long long max) const {
  const toml::node* n = get(s, k);
  if (!n) return std::nullopt;
  if (!n->is_integer()) {
    fail(toml_line(*n), s.key(k), std::string("expected an integer, found ") + toml_type_name(*n));
  }
  long long v = n->as_integer()->get();
  if (v < min || v > max) {
    std::string range = min == 1 && max >= kMaxTomlCount   ? "must be positive (at least 1)"
                        : min == 0 && max >= kMaxTomlCount ? "must not be negative"
                                                           : "must lie in [" + std::to_string(min) +
                                                                 ", " + std::to_string(max) + "]";
    fail(toml_line(*n), s.key(k), range + ", found " + std::to_string(v));
  }
  return v;
}

std::optional<double> TomlSchema::opt_number(const Section& s, std::string_view k,
                                             Bound bound) const {
  const toml::node* n = get(s, k);
  if (!n) return std::nullopt;
  double v = 0;
  if (n->is_integer()) {
    v = static_cast<double>(n->as_integer()->get());
  } else if (n->is_floating_point()) {
    v = n->as_floating_point()->get();
  } else {
    fail(toml_line(*n), s.key(k), std::string("expected a number, found ") + toml_type_name(*n));
  }
  if (!std::isfinite(v) || std::fabs(v) > kMaxMagnitude) {
    fail(toml_line(*n), s.key(k), "must be a finite number of magnitude at most 1e9");
  }
  if (bound == Bound::Positive && !(v > 0)) {
    fail(toml_line(*n), s.key(k), "must be positive (> 0), found " + std::to_string(v));
  }
  if (bound == Bound::NonNegative && v < 0) {
    fail(toml_line(*n), s.key(k), "must not be negative, found " + std::to_string(v));
  }
  return v;
}

int TomlSchema::choice(const Section& s, std::string_view k,
                       std::initializer_list<std::string_view> words, int fallback) const {
  std::optional<std::string> v = opt_string(s, k);
  if (!v) return fallback;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (*v == *(words.begin() + i)) return static_cast<int>(i);
  }
  std::string guess = closest_name(*v, words);
  fail(toml_line(*get(s, k)), s.key(k),
       "unknown value " + shown(*v) + " (expected one of: " + join_names(words) + ")" +
           (guess.empty() ? "" : "; did you mean '" + guess + "'?"));
}

const toml::table* TomlSchema::opt_table(const Section& s, std::string_view k) const {
  const toml::node* n = get(s, k);
  if (!n) return nullptr;
  if (!n->is_table()) {
    fail(toml_line(*n), s.key(k),
         "expected a table ([" + std::string(k) + "]), found " + toml_type_name(*n));
  }
  return n->as_table();
}

std::vector<const toml::table*> TomlSchema::table_array(const Section& s,
                                                        std::string_view k) const {
  std::vector<const toml::table*> out;
  const toml::node* n = get(s, k);
  if (!n) return out;
  if (n->is_table()) {
    fail(toml_line(*n), s.key(k),
         "write [[" + s.key(k) + "]] (one per entry), not [" + s.key(k) + "]");
  }
  if (!n->is_array()) {
    fail(toml_line(*n), s.key(k),
         std::string("expected [[") + std::string(k) + "]] tables, found " + toml_type_name(*n));
  }
  std::size_t i = 0;
  for (const toml::node& e : *n->as_array()) {
    if (!e.is_table()) {
      fail(toml_line(e), s.key(k) + "[" + std::to_string(i) + "]",
           std::string("expected a table, found ") + toml_type_name(e));
    }
    out.push_back(e.as_table());
    ++i;
  }
  return out;
}

const toml::array* TomlSchema::opt_array(const Section& s, std::string_view k,
                                         const char* what) const {
  const toml::node* n = get(s, k);
  if (!n) return nullptr;
  if (!n->is_array()) {
    fail(toml_line(*n), s.key(k),
         std::string("expected an array of ") + what + ", found " + toml_type_name(*n));
  }
  return n->as_array();
}

std::vector<std::string> TomlSchema::string_array(const Section& s, std::string_view k) const {
  std::vector<std::string> out;
  const toml::array* a = opt_array(s, k, "strings");
  if (!a) return out;
  std::size_t i = 0;
  for (const toml::node& e : *a) {
    std::string key = s.key(k) + "[" + std::to_string(i++) + "]";
    if (!e.is_string())
      fail(toml_line(e), key, std::string("expected a string, found ") + toml_type_name(e));
    out.push_back(e.as_string()->get());
  }
  return out;
}

ProjectPath TomlSchema::make_path(const std::string& written, const std::string& key,
                                  std::size_t line) const {
  if (written.empty()) fail(line, key, "the path is empty");
  if (has_control_chars(written)) fail(line, key, "the path contains control characters");
  ProjectPath p;
  p.as_written = written;
  fs::path given(written);
  p.resolved = (given.is_absolute() || base_dir_.empty() ? given : fs::path(base_dir_) / given)
                   .lexically_normal()
                   .string();
  p.source = {key, line};
  return p;
}

std::optional<std::vector<double>> TomlSchema::opt_number_array(const Section& s,
                                                                std::string_view k, double min,
                                                                double max) const {
  const toml::array* a = opt_array(s, k, "numbers");
  if (!a) return std::nullopt;
  std::vector<double> out;
  std::size_t i = 0;
  for (const toml::node& e : *a) {
    std::string key = s.key(k) + "[" + std::to_string(i++) + "]";
    double v = 0;
    if (e.is_integer()) {
      v = static_cast<double>(e.as_integer()->get());
    } else if (e.is_floating_point()) {
      v = e.as_floating_point()->get();
    } else {
      fail(toml_line(e), key, std::string("expected a number, found ") + toml_type_name(e));
    }
    if (!std::isfinite(v) || v < min || v > max) {
      fail(toml_line(e), key,
           "must lie in [" + std::to_string(min) + ", " + std::to_string(max) + "], found " +
               std::to_string(v));
    }
    out.push_back(v);
  }
  return out;
}

std::vector<long long> TomlSchema::integer_array(const Section& s, std::string_view k,
                                                 long long min, long long max) const {
  std::vector<long long> out;
  const toml::array* a = opt_array(s, k, "integers");
  if (!a) return out;
  std::size_t i = 0;
  for (const toml::node& e : *a) {
    std::string key = s.key(k) + "[" + std::to_string(i++) + "]";
    if (!e.is_integer()) {
      fail(toml_line(e), key, std::string("expected an integer, found ") + toml_type_name(e));
    }
    const long long v = e.as_integer()->get();
    if (v < min || v > max) {
      fail(toml_line(e), key,
           "must lie in [" + std::to_string(min) + ", " + std::to_string(max) + "], found " +
               std::to_string(v));
    }
    out.push_back(v);
  }
  return out;
}

toml::table TomlSchema::parse(std::string_view text) const {
  try {
    return toml::parse(text, file_);
  } catch (const toml::parse_error& e) {
    fail(e.source().begin.line, "", "TOML syntax error: " + std::string(e.description()));
  }
}

}  // namespace puppet::formats

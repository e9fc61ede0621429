// Damaged variants of each fixture: every one must end in a FormatError that names the file
// and the line at fault (or, where the damage is harmless by the format's rules, import).
#include <catch2/catch.hpp>

#include <sstream>
#include <vector>

#include "core/text.h"
#include "dataset_fixtures.h"
#include "datasets/datasets.h"
#include "datasets/importers.h"

using namespace puppet::formats;
using puppet::test::Fixture;

namespace {

std::vector<std::string> lines_of(const std::string& content) {
  std::vector<std::string> out;
  for (const TextLine& l : split_lines(content)) out.emplace_back(l.text);
  return out;
}

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

// Replaces token `index` of 1-based line `line` (tokens split on blanks, or on `delimiter`).
std::string with_token(const std::string& content, std::size_t line, std::size_t index,
                       const std::string& text, char delimiter = ' ') {
  std::vector<std::string> lines = lines_of(content);
  std::vector<std::string_view> tokens = delimiter == ' '
                                             ? split_whitespace(lines.at(line - 1))
                                             : split_fields(lines.at(line - 1), delimiter);
  std::string rebuilt;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (i) rebuilt += delimiter;
    rebuilt += i == index ? text : std::string(tokens[i]);
  }
  lines[line - 1] = rebuilt;
  return join(lines);
}

std::string with_suffix(const std::string& content, std::size_t line, const std::string& text) {
  std::vector<std::string> lines = lines_of(content);
  lines.at(line - 1) += text;
  return join(lines);
}

std::string duplicated_first_line(const std::string& content) {
  std::vector<std::string> lines = lines_of(content);
  lines.insert(lines.begin(), lines.front());
  return join(lines);
}

std::string swapped(const std::string& content, std::size_t a, std::size_t b) {
  std::vector<std::string> lines = lines_of(content);
  std::swap(lines.at(a - 1), lines.at(b - 1));
  return join(lines);
}

std::string without_last_line(const std::string& content) {
  std::vector<std::string> lines = lines_of(content);
  lines.pop_back();
  return join(lines);
}

std::string cut_mid_line(const std::string& content) {
  return content.substr(0, content.size() - 10);
}

struct Case {
  const char* what;
  std::string content;
  std::size_t line;  // the line the error must name
};

void expect_errors(const Fixture& f, const std::vector<Case>& cases,
                   const DatasetOptions& options = {}) {
  for (const Case& c : cases) {
    INFO(f.name << ": " << c.what);
    try {
      import_dataset_content(f.name, c.content, options);
      FAIL("expected a FormatError");
    } catch (const FormatError& e) {
      INFO(e.what());
      CHECK(e.where().file == f.name);
      CHECK(e.where().line == c.line);
    }
  }
}

}  // namespace

TEST_CASE("MSR Action3D: malformed variants") {
  Fixture f = puppet::test::msr_fixture();
  expect_errors(f, {{"cut mid-line", cut_mid_line(f.content), 40},
                    {"a frame short of 20 lines", without_last_line(f.content), 39},
                    {"duplicated first line", duplicated_first_line(f.content), 41},
                    {"extra column", with_suffix(f.content, 5, " 1.0"), 5},
                    {"text for a number", with_token(f.content, 7, 1, "abc"), 7},
                    {"1e300", with_token(f.content, 7, 0, "1e300"), 7},
                    {"nan", with_token(f.content, 8, 2, "nan"), 8},
                    {"beyond 100 m", with_token(f.content, 9, 2, "150"), 9},
                    {"confidence above 1", with_token(f.content, 3, 3, "1.5"), 3},
                    {"negative confidence", with_token(f.content, 3, 3, "-0.5"), 3},
                    {"empty file", "", 1}});
  // CRLF line endings and blank lines are not damage.
  std::string crlf;
  for (char c : f.content) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  CHECK(import_dataset_content(f.name, crlf + "\n\n").frames.size() == 2);
}

TEST_CASE("UTKinect: malformed variants and damaged labels") {
  Fixture f = puppet::test::utkinect_fixture();
  expect_errors(f, {{"cut mid-line", cut_mid_line(f.content), 4},
                    {"extra column", with_suffix(f.content, 2, " 0.5"), 2},
                    {"text for a number", with_token(f.content, 3, 5, "abc"), 3},
                    {"1e300", with_token(f.content, 3, 5, "1e300"), 3},
                    {"NaN joint", with_token(f.content, 2, 7, "NaN"), 2},
                    {"fractional frame number", with_token(f.content, 2, 0, "12.5"), 2},
                    {"frame number going back", swapped(f.content, 1, 4), 2}});
  // A duplicated row is the format's own quirk: the first copy stays.
  Recording dup = import_dataset_content(f.name, duplicated_first_line(f.content));
  CHECK(dup.frames.size() == 3);
  CHECK(dup.metadata.at("duplicates_dropped") == "2");

  const std::pair<std::string, std::size_t> bad_labels[] = {
      {"walk: 1 2\n", 1},                    // before any block header
      {"s01_e01\nwalk 10 12\n", 2},          // no colon
      {"s01_e01\nwalk: 10\n", 2},            // one frame number
      {"s01_e01\nwalk: 12 10\n", 2},         // ends before it starts
      {"s01_e01\nwalk: abc 10\n", 2},        // text
      {"s01_e01\nwalk: 1 2\ns01_e01\n", 3},  // block repeats
      {"s01_e01\nwalk: 1e300 1e301\n", 2}};  // not frame numbers
  for (const auto& [labels, line] : bad_labels) {
    INFO(labels);
    try {
      datasets::read_utkinect(f.name, f.content,
                              datasets::LabelFile{"dir/actionLabel.txt", labels});
      FAIL("expected a FormatError");
    } catch (const FormatError& e) {
      CHECK(e.where().file == "dir/actionLabel.txt");
      CHECK(e.where().line == line);
    }
  }
  Recording other = datasets::read_utkinect(
      f.name, f.content, datasets::LabelFile{"actionLabel.txt", "s09_e02\nwalk: 1 2\n"});
  CHECK(other.segments.empty());
  CHECK(other.metadata.at("labels").find("no block") != std::string::npos);
}

TEST_CASE("MSRC-12: malformed variants") {
  Fixture f = puppet::test::msrc12_fixture();
  expect_errors(f, {{"cut mid-line", cut_mid_line(f.content), 3},
                    {"extra column", with_suffix(f.content, 2, " 1"), 2},
                    {"text for a number", with_token(f.content, 2, 9, "abc"), 2},
                    {"1e300", with_token(f.content, 2, 9, "1e300"), 2},
                    {"duplicated first line", duplicated_first_line(f.content), 2},
                    {"time going back", swapped(f.content, 2, 3), 3},
                    {"negative time", with_token(f.content, 1, 0, "-5"), 1},
                    {"fractional time", with_token(f.content, 1, 0, "1.5"), 1},
                    {"comma separated", with_token(f.content, 1, 0, "1000000,0"), 1}});
}

TEST_CASE("Labanotation: malformed variants") {
  Fixture f = puppet::test::labanotation_fixture();
  expect_errors(f, {{"cut mid-line", cut_mid_line(f.content), 2},
                    {"extra column", with_suffix(f.content, 1, "1,"), 1},
                    {"text for a timestamp", with_token(f.content, 1, 0, "abc", ','), 1},
                    {"1e300", with_token(f.content, 2, 5, "1e300", ','), 2},
                    {"tracking state 3", with_token(f.content, 2, 4, "3", ','), 2},
                    {"empty field", with_token(f.content, 2, 6, "", ','), 2},
                    {"duplicated first line", duplicated_first_line(f.content), 2},
                    {"time going back", swapped(f.content, 1, 2), 2}});
  // Without the trailing comma the row is still whole.
  std::vector<std::string> lines = lines_of(f.content);
  for (std::string& l : lines) l.pop_back();
  CHECK(import_dataset_content(f.name, join(lines)).frames.size() == 2);
}

TEST_CASE("NTU RGB+D: malformed variants and counts that don't match the lines") {
  Fixture f = puppet::test::ntu_fixture();
  const std::size_t last = lines_of(f.content).size();
  // Line 2 is frame 0's body count, 3 its body info, 4 its joint count, 5.. its joints.
  expect_errors(f, {{"cut mid-line", cut_mid_line(f.content), last - 1},
                    {"frame count overruns the file", with_token(f.content, 1, 0, "4"), last},
                    {"frame count beyond the lines", with_token(f.content, 1, 0, "99999"), 1},
                    {"frame count short of the lines", with_token(f.content, 1, 0, "2"), last},
                    {"negative frame count", with_token(f.content, 1, 0, "-1"), 1},
                    {"body count above 6", with_token(f.content, 2, 0, "7"), 2},
                    {"body count overruns", with_token(f.content, last, 0, "1"), last},
                    {"joint count 24", with_token(f.content, 4, 0, "24"), 4},
                    {"extra column", with_suffix(f.content, 6, " 1"), 6},
                    {"text for a number", with_token(f.content, 6, 1, "abc"), 6},
                    {"1e300", with_token(f.content, 6, 4, "1e300"), 6},
                    {"tracking state 5", with_token(f.content, 6, 11, "5"), 6},
                    {"short body info", with_token(f.content, 3, 9, ""), 3},
                    {"duplicated first line", duplicated_first_line(f.content), 3},
                    {"empty file", "", 1}});
  DatasetOptions negative;
  negative.ntu_body = -1;
  CHECK_THROWS_AS(import_dataset_content(f.name, f.content, negative), FormatError);
  // Zero frames is a valid, empty recording.
  CHECK(import_dataset_content(f.name, "0\n").frames.empty());
}

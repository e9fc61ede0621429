// Thousands of byte mutations of the example project: each must end in a clean FormatError
// or a valid Project, and a valid one must survive format -> parse unchanged. Run under
// ASan/UBSan by the CI configuration.
#include <catch2/catch.hpp>

#include <random>

#include "core/files.h"
#include "project/project.h"
#include "test_paths.h"

using namespace puppet::formats;

static std::string mutate(std::string text, std::mt19937& rng) {
  static const std::string kInteresting = "[]{}=\"'#,.\n\r\t-+0123456789e_ \\\x7f\xff\xc3";
  auto pick = [&](std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
  };
  int edits = 1 + static_cast<int>(pick(4));
  for (int i = 0; i < edits && !text.empty(); ++i) {
    std::size_t at = pick(text.size());
    switch (pick(7)) {
      case 0:
        text[at] = static_cast<char>(pick(256));
        break;
      case 1:
        text[at] = kInteresting[pick(kInteresting.size())];
        break;
      case 2:
        text.erase(at, 1 + pick(8));
        break;
      case 3:
        text.insert(at, 1, kInteresting[pick(kInteresting.size())]);
        break;
      case 4:
        text.resize(at);
        break;
      case 5: {  // duplicate a stretch (repeats keys and sections)
        std::size_t len = 1 + pick(std::min<std::size_t>(80, text.size() - at));
        text.insert(pick(text.size()), text.substr(at, len));
        break;
      }
      default: {  // swap two digits or letters for a number's sign or a huge value
        static const char* kValues[] = {"-1",   "0",  "1e400", "inf", "nan", "99999999999999999999",
                                        "\"\"", "[]", "{}",    "true"};
        text.insert(at, kValues[pick(10)]);
      }
    }
  }
  return text;
}

TEST_CASE("mutated project files are refused cleanly or read consistently") {
  const std::string original = read_file(puppet::test::fixture("project/example.toml"));
  std::mt19937 rng(20240611);
  int refused = 0, accepted = 0;
  for (int i = 0; i < 2000; ++i) {
    std::string text = mutate(original, rng);
    try {
      Project p = parse_project(text, "mutant.toml", "/base");
      ++accepted;
      Project again = parse_project(format_project(p), "again.toml", "/base");
      if (!(again == p)) FAIL_CHECK("round trip differs for mutant " << i << ":\n" << text);
    } catch (const FormatError& e) {
      ++refused;
      if (e.where().line == 0) FAIL_CHECK("error without a line: " << e.what());
    }
  }
  INFO("refused " << refused << ", accepted " << accepted);
  CHECK(refused > 700);
  CHECK(accepted > 30);
}

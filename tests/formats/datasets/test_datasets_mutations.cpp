// Thousands of mutated fixtures (fixed seed) through every importer under ASan/UBSan: each
// must end in a FormatError or a Recording that passes validate(), never a crash or any
// other exception.
#include <catch2/catch.hpp>

#include <algorithm>
#include <iterator>
#include <random>
#include <vector>

#include "dataset_fixtures.h"
#include "datasets/datasets.h"
#include "datasets/importers.h"

using namespace puppet::formats;

namespace {

const char* const kTokens[] = {"abc",
                               "1e300",
                               "nan",
                               "-0",
                               "-1",
                               "0",
                               "1",
                               "2",
                               "3",
                               "6",
                               "7",
                               "25",
                               "99999999999999999999",
                               "",
                               " ",
                               ",",
                               "\n",
                               "\r",
                               "NaN",
                               "s01_e01",
                               "walk:",
                               "1e-300",
                               "0x10",
                               "+1",
                               "100.5",
                               "9e18"};

std::string mutate(std::string s, std::mt19937& rng) {
  auto pick = [&](std::size_t n) {
    return n ? std::uniform_int_distribution<std::size_t>(0, n - 1)(rng) : 0;
  };
  int edits = 1 + static_cast<int>(pick(3));
  for (int e = 0; e < edits; ++e) {
    std::size_t at = pick(s.size() + 1);
    switch (pick(7)) {
      case 0:  // flip a byte
        if (!s.empty()) s[pick(s.size())] = static_cast<char>(pick(256));
        break;
      case 1:  // delete a span
        s.erase(std::min(at, s.size()), pick(40));
        break;
      case 2:  // insert a token
        s.insert(std::min(at, s.size()), kTokens[pick(std::size(kTokens))]);
        break;
      case 3:  // truncate
        s.resize(std::min(at, s.size()));
        break;
      case 4: {  // duplicate a span (a line, often)
        std::size_t n = pick(120);
        if (at < s.size()) s.insert(at, s.substr(at, n));
        break;
      }
      case 5: {  // replace a digit run with a token
        std::size_t d = s.find_first_of("0123456789", std::min(at, s.size()));
        if (d != std::string::npos) {
          std::size_t end = s.find_first_not_of("0123456789.", d);
          s.replace(d, (end == std::string::npos ? s.size() : end) - d,
                    kTokens[pick(std::size(kTokens))]);
        }
        break;
      }
      default: {  // swap two lines' worth of bytes
        std::size_t other = pick(s.size() + 1);
        std::size_t n = pick(60);
        if (at + n <= s.size() && other + n <= s.size()) {
          std::string a = s.substr(at, n);
          s.replace(at, n, s.substr(other, n));
          s.replace(other, n, a);
        }
        break;
      }
    }
  }
  return s;
}

struct Tally {
  int errors = 0;
  int valid = 0;
};

void run(const std::string& name, const std::string& content, const DatasetOptions& options,
         Tally& tally) {
  try {
    Recording r = import_dataset_content(name, content, options);
    r.validate();  // throws std::invalid_argument, which fails the test
    ++tally.valid;
  } catch (const FormatError&) {
    ++tally.errors;
  }
}

}  // namespace

TEST_CASE("Mutated dataset files end in FormatError or a valid Recording") {
  std::mt19937 rng(20240611);
  const puppet::test::Fixture fixtures[] = {
      puppet::test::msr_fixture(), puppet::test::utkinect_fixture(), puppet::test::msrc12_fixture(),
      puppet::test::labanotation_fixture(), puppet::test::ntu_fixture()};
  constexpr int kPerFormat = 700;
  for (const auto& f : fixtures) {
    Tally tally;
    for (int i = 0; i < kPerFormat; ++i) {
      DatasetOptions options;
      options.ntu_body = static_cast<int>(rng() % 3) - (i % 50 == 0 ? 1 : 0);
      std::string mutated = mutate(f.content, rng);
      INFO(f.name << " mutation " << i);
      REQUIRE_NOTHROW(run(f.name, mutated, options, tally));
      // The same bytes under a neutral name: detection by shape, or a clean refusal.
      REQUIRE_NOTHROW(run("renamed.dat", mutated, options, tally));
    }
    INFO(f.name << ": " << tally.errors << " errors, " << tally.valid << " valid");
    CHECK(tally.errors > 0);
    CHECK(tally.errors + tally.valid == 2 * kPerFormat);
  }

  // UTKinect's label file, mutated against the intact joints file.
  puppet::test::Fixture ut = puppet::test::utkinect_fixture();
  const std::string labels = puppet::test::utkinect_labels();
  int label_errors = 0;
  for (int i = 0; i < 600; ++i) {
    std::string mutated = mutate(labels, rng);
    INFO("labels mutation " << i);
    try {
      Recording r = datasets::read_utkinect(ut.name, ut.content,
                                            datasets::LabelFile{"actionLabel.txt", mutated});
      REQUIRE_NOTHROW(r.validate());
    } catch (const FormatError&) {
      ++label_errors;
    }
  }
  CHECK(label_errors > 0);
}

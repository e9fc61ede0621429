// Thousands of mutated recordings (binary and CSV) fed to the readers under ASan/UBSan:
// each must end in a clean FormatError or a Recording that passes validate(). The seed is
// fixed, so a failure reproduces.
#include <catch2/catch.hpp>

#include <random>

#include "core/error.h"
#include "record_bytes.h"
#include "recording/recording_csv.h"
#include "recording/recording_format.h"
#include "sample_recordings.h"

using namespace puppet::formats;

namespace {

// Bytes that make a reader's life hard: zero, all ones, field boundaries, CSV syntax.
const char kInteresting[] = {'\0', '\xFF', '\x7F', '\x80', '\x01', '\x02', '\x03', '\x04',
                             ',',  '#',    '\n',   '\r',   '%',    '-',    '.',    'e'};

void mutate(std::string& s, std::mt19937& rng) {
  auto pick = [&](std::size_t n) {
    return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
  };
  auto random_byte = [&]() -> char {
    return rng() % 2 ? kInteresting[pick(sizeof kInteresting)] : static_cast<char>(rng() & 0xFF);
  };
  switch (rng() % 6) {
    case 0:  // flip one bit
      if (!s.empty()) s[pick(s.size())] ^= static_cast<char>(1u << (rng() % 8));
      break;
    case 1:  // overwrite one byte
      if (!s.empty()) s[pick(s.size())] = random_byte();
      break;
    case 2:  // insert a byte
      s.insert(s.begin() + static_cast<std::ptrdiff_t>(pick(s.size() + 1)), random_byte());
      break;
    case 3:  // delete a run
      if (!s.empty()) {
        const std::size_t at = pick(s.size());
        s.erase(at, 1 + pick(std::min<std::size_t>(16, s.size() - at)));
      }
      break;
    case 4:  // duplicate a run somewhere else
      if (!s.empty()) {
        const std::size_t at = pick(s.size());
        const std::string run = s.substr(at, 1 + pick(64));
        s.insert(pick(s.size() + 1), run);
      }
      break;
    default:  // cut
      s.resize(pick(s.size() + 1));
      break;
  }
}

template <typename Parse>
void run_mutations(const std::vector<std::string>& bases, int rounds, std::uint32_t seed,
                   bool reseal, Parse parse) {
  std::mt19937 rng(seed);
  int errors = 0, accepted = 0;
  for (int i = 0; i < rounds; ++i) {
    std::string s = bases[rng() % bases.size()];
    const int count = 1 + static_cast<int>(rng() % 4);
    for (int m = 0; m < count; ++m) mutate(s, rng);
    // Half the binary mutants get fresh CRCs, so the checks behind the CRC are reached too.
    if (reseal && rng() % 2) puppet::test::reseal(s);
    try {
      const Recording rec = parse(s);
      INFO("round " << i);
      REQUIRE_NOTHROW(rec.validate());
      if (rec.truncated) REQUIRE(rec.truncated_at_byte <= s.size());
      ++accepted;
    } catch (const FormatError& e) {
      REQUIRE(!e.where().file.empty());
      ++errors;
    }
  }
  // Both outcomes must occur, or the mutations miss the readers' interesting paths.
  CHECK(errors > rounds / 20);
  CHECK(accepted > rounds / 50);
}

std::vector<Recording> bases() {
  std::vector<Recording> recs;
  recs.push_back(puppet::test::sample_recording(kinect_v1(), 6, 41));
  recs.push_back(puppet::test::sample_recording(kinect_v2(), 3, 42));
  recs.push_back(puppet::test::sample_recording(puppet::test::custom_joint_set(), 8, 43));
  return recs;
}

}  // namespace

TEST_CASE("mutated binary recordings end in a FormatError or a valid recording") {
  std::vector<std::string> files;
  for (const Recording& r : bases()) files.push_back(encode_recording(r));
  run_mutations(files, 6000, 20240601u, true,
                [](const std::string& s) { return parse_recording(s, "mutant.rec"); });
}

TEST_CASE("mutated CSV recordings end in a FormatError or a valid recording") {
  std::vector<std::string> files;
  for (const Recording& r : bases()) files.push_back(format_recording_csv(r));
  run_mutations(files, 3000, 20240602u, false,
                [](const std::string& s) { return parse_recording_csv(s, "mutant.csv"); });
}

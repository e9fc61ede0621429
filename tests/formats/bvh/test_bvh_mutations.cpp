// Thousands of byte-level mutations of valid files, with a fixed seed: each must end in a
// FormatError or in a valid result (a skeleton that validates, consistent counts, and a file
// the writer accepts and the reader reads back the same). Run under ASan/UBSan, this is
// what shows the reader never crashes or reads out of bounds.
#include <catch2/catch.hpp>
#include <cstdio>
#include <random>

#include "bvh/bvh.h"
#include "bvh_test_support.h"

using namespace puppet::formats;

namespace {

std::string mutate(std::string text, std::mt19937& rng) {
  auto pick = [&](std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
  };
  const char interesting[] = "{}0123456789.-+e \t\r\nJOINTEndSiteCHANNELSXYZrotationposition";
  const std::size_t rounds = 1 + pick(3);
  for (std::size_t r = 0; r < rounds && !text.empty(); ++r) {
    const std::size_t at = pick(text.size());
    switch (pick(7)) {
      case 0:  // flip one bit
        text[at] = static_cast<char>(text[at] ^ (1 << pick(8)));
        break;
      case 1:  // delete a run
        text.erase(at, 1 + pick(8));
        break;
      case 2:  // insert a character the grammar cares about
        text.insert(at, 1, interesting[pick(sizeof interesting - 1)]);
        break;
      case 3: {  // duplicate the line holding `at`
        const std::size_t start =
            text.rfind('\n', at) == std::string::npos ? 0 : text.rfind('\n', at) + 1;
        const std::size_t end = text.find('\n', at);
        const std::string line =
            text.substr(start, end == std::string::npos ? std::string::npos : end - start + 1);
        text.insert(start, line);
        break;
      }
      case 4:  // cut the file
        text.resize(at);
        break;
      case 5:  // overwrite with a random byte
        text[at] = static_cast<char>(pick(256));
        break;
      default: {  // delete one whole line
        const std::size_t start =
            text.rfind('\n', at) == std::string::npos ? 0 : text.rfind('\n', at) + 1;
        const std::size_t end = text.find('\n', at);
        text.erase(start, end == std::string::npos ? std::string::npos : end - start + 1);
        break;
      }
    }
  }
  return text;
}

}  // namespace

TEST_CASE("bvh mutations: every mutant is refused cleanly or read as a valid file") {
  std::mt19937 rng(20240601);
  std::size_t accepted = 0, refused = 0, total = 0;
  for (const char* name : {"chain_unusual_order.bvh", "six_channel.bvh", "two_roots.bvh"}) {
    const std::string original = puppet::test::bvh_fixture_text(name);
    for (int i = 0; i < 2000; ++i, ++total) {
      const std::string text = mutate(original, rng);
      BvhFile f;
      try {
        f = parse_bvh(text, "mutant.bvh");
      } catch (const FormatError& e) {
        ++refused;
        REQUIRE(e.where().file == "mutant.bvh");
        REQUIRE(e.where().line >= 1);
        continue;
      }
      ++accepted;
      INFO("mutant " << i << " of " << name << ":\n" << text);
      REQUIRE_NOTHROW(f.skeleton.validate());
      REQUIRE(f.channels.size() == f.skeleton.size());
      REQUIRE(f.values.size() == f.frame_count * f.total_channels());
      for (std::size_t j = 0; j < f.skeleton.size(); ++j) {
        if (f.skeleton.joints[j].is_end_site) REQUIRE(f.channels[j].empty());
      }
      puppet::test::round_trip(f, 6);
      REQUIRE(to_character(f, "clip").clips[0].frame_count() == f.frame_count);
    }
  }
  std::printf("%zu mutants: %zu refused, %zu accepted\n", total, refused, accepted);
  // Both outcomes occur: the mutations are neither all harmless nor all fatal.
  CHECK(accepted > total / 50);
  CHECK(refused > total / 2);
}

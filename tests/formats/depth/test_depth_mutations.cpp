// Thousands of mutated MAT v5 files fed to the depth importer under ASan/UBSan: each must
// end in a clean FormatError or a consistent DepthSequence. Mutations favour the 32-bit tag
// fields (sizes, types, dims) and are applied both to the file and to the matrix before it
// is compressed, so the checks behind zlib are reached too. The seed is fixed.
#include <catch2/catch.hpp>

#include <random>

#include "core/error.h"
#include "depth/depth_maps.h"
#include "mat_fixture.h"

using namespace puppet::formats;
namespace mat = puppet::test::mat;

namespace {

// Values a tag word lies with: zero, all ones, sign bits, small sizes, the types.
const std::uint32_t kWords[] = {
    0,  1,  2,  3,          4,           5,           7,           8,           9,          14,
    15, 16, 24, 0x7FFFFFFF, 0x80000000u, 0xFFFFFFFFu, 0x00040004u, 0x00050001u, 0xFFFFFFF8u};

void mutate(std::string& s, std::mt19937& rng) {
  if (s.empty()) return;
  auto at = [&](std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
  };
  switch (rng() % 5) {
    case 0:  // a whole aligned word, as a tag field
      if (s.size() >= 4) {
        const std::size_t p = at(s.size() / 4) * 4;
        const std::uint32_t w = kWords[at(sizeof kWords / sizeof kWords[0])];
        for (int k = 0; k < 4; ++k) s[p + k] = static_cast<char>(w >> (8 * k));
      }
      break;
    case 1:  // one bit
      s[at(s.size())] ^= static_cast<char>(1u << (rng() % 8));
      break;
    case 2:  // one byte
      s[at(s.size())] = static_cast<char>(rng());
      break;
    case 3:  // insert or delete a few bytes
      if (rng() % 2) {
        s.insert(at(s.size() + 1), std::string(1 + rng() % 8, static_cast<char>(rng())));
      } else {
        const std::size_t p = at(s.size());
        s.erase(p, 1 + rng() % 8);
      }
      break;
    default:  // cut
      s.resize(at(s.size() + 1));
      break;
  }
}

}  // namespace

TEST_CASE("mutated MAT files end in FormatError or a consistent result") {
  std::mt19937 rng(20240517);
  const mat::Encoder e;
  const std::string header = e.header();
  const std::string matrix = mat::fixture_matrix();
  const std::string bases[] = {mat::fixture_file(true), mat::fixture_file(false),
                               mat::fixture_file(true, true), mat::fixture_file(false, true)};
  int accepted = 0, refused = 0;
  for (int round = 0; round < 3000; ++round) {
    std::string file;
    if (round % 3 == 0) {  // damage behind the compression
      std::string m = matrix;
      for (int k = 1 + static_cast<int>(rng() % 3); k > 0; --k) mutate(m, rng);
      file = header + e.compressed(m);
    } else {
      file = bases[rng() % 4];
      for (int k = 1 + static_cast<int>(rng() % 3); k > 0; --k) mutate(file, rng);
    }
    try {
      const DepthSequence d = parse_msr_depth_mat(file, "mutant.mat");
      INFO("round " << round);
      REQUIRE(d.width > 0);
      REQUIRE(d.height > 0);
      REQUIRE(d.frame_count() > 0);
      REQUIRE(d.values.size() == d.width * d.height * d.frame_count());
      ++accepted;
    } catch (const FormatError& err) {
      REQUIRE(err.where().file == "mutant.mat");
      ++refused;
    }
  }
  CHECK(accepted > 100);
  CHECK(refused > 100);
}

// Any byte string either opens as a valid model or is refused with a status and a message,
// and never makes the loader read outside it (run under ASan/UBSan: the runtime's sources
// are compiled into this test with the sanitizers, see CMakeLists.txt). Three kinds of
// damage: every truncation; random byte changes as a damaged file has them (the checksum
// catches them); and random changes behind a valid checksum, as a wrong writer would make
// them, which reach every check after the checksum. A model that still opens must then run.
#include <catch2/catch.hpp>

#include <vector>

#include "damage_sweep.h"
#include "model_runs.h"
#include "puppet/puppet.h"
#include "tiny_model.h"

using namespace puppet;
using test::ModelBytes;

namespace {

constexpr int kFlips = 10000;

// A valid status other than OK, with a message.
bool refused_cleanly(puppet_status status, const puppet_model_info& info) {
  return status >= PUPPET_ERROR_NULL_ARGUMENT && status <= PUPPET_ERROR_BAD_ARGUMENT &&
         info.message[0] != '\0';
}

}  // namespace

TEST_CASE("every truncation of a valid model is refused as truncated") {
  const ModelBytes good = test::tiny_model();
  for (std::size_t n = 0; n < good.size(); ++n) {
    const ModelBytes cut(good.data(), n);  // exactly n bytes on the heap: ASan sees n + 1
    puppet_model_info info;
    const puppet_status status = puppet_model_check(cut.data(), cut.size(), &info);
    INFO("truncated to " << n << " bytes: " << info.message);
    REQUIRE(status == PUPPET_ERROR_TRUNCATED);
    REQUIRE(refused_cleanly(status, info));
  }
}

// kFlips damaged copies of the tiny model (resealed behind a valid checksum when asked):
// each refused cleanly, or opened and run.
test::DamageTally damage_many(std::uint64_t seed, bool behind_checksum) {
  const auto check = [](const ModelBytes& bytes) {
    puppet_model_info info;
    const puppet_status status = puppet_model_check(bytes.data(), bytes.size(), &info);
    INFO(info.message);
    if (status != PUPPET_OK) REQUIRE(refused_cleanly(status, info));
    return status;
  };
  const auto run = [](const ModelBytes& bytes, int) { test::run_frames(bytes); };
  return test::damage_sweep(test::tiny_model(), kFlips, seed, behind_checksum, check, run);
}

TEST_CASE("random byte changes are refused (by the checksum) or open validly") {
  test::DamageTally tally = damage_many(20240611, false);
  tally.print("random changes");
  // A change the CRC misses is 2^-32 likely; the header's own fields are checked first.
  CHECK(tally.by_status[PUPPET_ERROR_CHECKSUM] > kFlips * 8 / 10);
}

TEST_CASE("random changes behind a valid checksum reach every later check") {
  test::DamageTally tally = damage_many(7, true);
  tally.print("changes behind a valid checksum");
  CHECK(tally.by_status[PUPPET_ERROR_CHECKSUM] == 0);
  // Both kinds of refusal after the checksum occur, and some damaged models still open
  // (a changed value inside its range): the checks are neither too lax nor everything.
  CHECK(tally.by_status[PUPPET_ERROR_SECTION_TABLE] > 0);
  CHECK(tally.by_status[PUPPET_ERROR_SECTION_CONTENT] > 0);
  CHECK(tally.opened > 0);
}

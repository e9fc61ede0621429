// Any byte string either opens as a tracker or is refused with a status and a message, and
// never makes the loader read outside it (run under ASan/UBSan: the runtime's sources are
// compiled into this test with the sanitizers). Every truncation; random changes as a
// damaged file has them (the checksum catches them); random changes behind a valid
// checksum, which reach every check after it. A damaged tracker that still opens must run.
#include <catch2/catch.hpp>

#include <random>

#include "damage_sweep.h"
#include "tracker_fixtures.h"

using namespace puppet;
using namespace puppet::test::tracker;
using puppet::test::ModelBytes;

namespace {

constexpr int kFlips = 10000;

bool refused_cleanly(puppet_status status, const puppet_tracker_info& info) {
  return status >= PUPPET_ERROR_NULL_ARGUMENT && status <= PUPPET_ERROR_BAD_ARGUMENT &&
         info.message[0] != '\0';
}

// A small forest (so that random changes often land in its records) and the hand tree.
ModelBytes good_tracker() {
  TrackerContents c = random_forest(2, 4, 3, 400, 5);
  return bytes_of(c);
}

// A few frames of a person in front of the sensor, then nobody.
void run(const ModelBytes& bytes) {
  TrackerRun run(bytes);
  Scene person;
  person.box(140, 60, 180, 200, 2000);
  person.box(120, 80, 139, 90, 1800);  // an arm toward the sensor
  const Scene nobody;
  for (int i = 0; i < 4; ++i) run.step(person.image(PUPPET_DEPTH_BACKGROUND_REMOVED));
  run.step(nobody.image(PUPPET_DEPTH_BACKGROUND_REMOVED));
}

puppet::test::DamageTally damage_many(std::uint64_t seed, bool behind_checksum) {
  const auto check = [](const ModelBytes& bytes) {
    puppet_tracker_info info;
    const puppet_status status = puppet_tracker_check(bytes.data(), bytes.size(), &info);
    INFO(info.message);
    if (status != PUPPET_OK) REQUIRE(refused_cleanly(status, info));
    return status;
  };
  // Running every one that opens would take minutes under the sanitizers; one in ten still
  // reaches every kind of change that opens.
  const auto opened = [](const ModelBytes& bytes, int n) {
    if (n % 10 == 1) run(bytes);
  };
  return puppet::test::damage_sweep(good_tracker(), kFlips, seed, behind_checksum, check, opened);
}

}  // namespace

TEST_CASE("every truncation of a valid tracker is refused as truncated") {
  const ModelBytes good = good_tracker();
  for (std::size_t n = 0; n < good.size(); ++n) {
    const ModelBytes cut(good.data(), n);
    puppet_tracker_info info;
    const puppet_status status = puppet_tracker_check(cut.data(), cut.size(), &info);
    INFO("truncated to " << n << " bytes: " << info.message);
    REQUIRE(status == PUPPET_ERROR_TRUNCATED);
    REQUIRE(refused_cleanly(status, info));
  }
}

TEST_CASE("random byte changes are refused (by the checksum) or open validly") {
  puppet::test::DamageTally tally = damage_many(20240611, false);
  tally.print("random changes");
  CHECK(tally.by_status[PUPPET_ERROR_CHECKSUM] > kFlips * 8 / 10);
}

TEST_CASE("random changes behind a valid checksum reach every later check") {
  puppet::test::DamageTally tally = damage_many(7, true);
  tally.print("changes behind a valid checksum");
  CHECK(tally.by_status[PUPPET_ERROR_CHECKSUM] == 0);
  CHECK(tally.by_status[PUPPET_ERROR_SECTION_TABLE] > 0);
  CHECK(tally.by_status[PUPPET_ERROR_SECTION_CONTENT] > 0);
  CHECK(tally.opened > 0);
}

TEST_CASE("a damaged tracker that opens runs without reading outside the workspace") {
  // The probes and thresholds of a good forest changed at random within their ranges:
  // every walk still ends at a leaf.
  std::mt19937_64 random(3);
  for (int i = 0; i < 20; ++i) {
    TrackerContents c = random_forest(3, 8, 4, 4000, random());
    for (rtk::TreeNode& n : c.nodes) {
      if (n.flags & rtk::kNodeLeaf) continue;
      n.threshold_mm = static_cast<std::int16_t>(static_cast<int>(random() % 20001) - 10000);
    }
    run(bytes_of(c));
  }
}

// The working image (DepthInputJob through the API, read back from the trace): 640 x 480
// halved to the nearest valid reading of each 2 x 2 block, RAW11 through the caller's table
// or the file's, readings outside the depth range dropped, and every image the tracker does
// not take refused with PUPPET_ERROR_BAD_ARGUMENT, the tracker's workspace untouched.
#include <catch2/catch.hpp>

#include <cstring>
#include <random>
#include <vector>

#include "tracker/tracker_math.h"
#include "tracker_fixtures.h"

using namespace puppet;
using namespace puppet::test::tracker;
using puppet::test::ModelBytes;

namespace {

std::uint16_t in_range(std::uint16_t v, const rtk::TrackerSettings& s) {
  return v >= s.min_depth_mm && v <= s.max_depth_mm ? v : 0;
}

puppet_depth_image image_of(const std::vector<std::uint16_t>& pixels, int width, int height,
                            std::uint8_t format) {
  return depth_image(pixels.data(), width, height, format, PUPPET_DEPTH_BACKGROUND_REMOVED);
}

}  // namespace

TEST_CASE("a 640 x 480 image is halved to the nearest valid reading of each block") {
  const TrackerContents c = hand_tracker();
  TrackerRun run(bytes_of(c));
  std::mt19937_64 random(11);
  std::vector<std::uint16_t> big(640 * 480);
  // Readings of every kind: none, too near, in range, too far.
  for (auto& v : big) {
    const int kind = static_cast<int>(random() % 4);
    v = kind == 0   ? 0
        : kind == 1 ? static_cast<std::uint16_t>(random() % 500)
        : kind == 2 ? static_cast<std::uint16_t>(500 + random() % 4001)
                    : static_cast<std::uint16_t>(4501 + random() % 60000);
  }
  run.step(image_of(big, 640, 480, PUPPET_DEPTH_MM));
  const puppet_tracker_trace t = run.trace();
  for (int row = 0; row < 240; ++row) {
    for (int col = 0; col < 320; ++col) {
      std::uint16_t expected = 0;
      for (int k = 0; k < 4; ++k) {
        const std::uint16_t v =
            in_range(big[(2 * row + k / 2) * 640 + 2 * col + k % 2], c.settings);
        if (v != 0 && (expected == 0 || v < expected)) expected = v;
      }
      INFO("pixel " << col << ", " << row);
      REQUIRE(t.depth_mm[row * 320 + col] == expected);
    }
  }
}

TEST_CASE("RAW11 maps through the caller's table, or the file's nominal one") {
  const TrackerContents c = hand_tracker();
  TrackerRun run(bytes_of(c));
  std::vector<std::uint16_t> raw(320 * 240);
  for (std::size_t i = 0; i < raw.size(); ++i) raw[i] = static_cast<std::uint16_t>(i % 2100);
  puppet_depth_image image = image_of(raw, 320, 240, PUPPET_DEPTH_RAW11);

  run.step(image);  // no table: the file's
  puppet_tracker_trace t = run.trace();
  int readings = 0;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const std::uint16_t expected = raw[i] < 2048 ? in_range(c.depth_table[raw[i]], c.settings) : 0;
    REQUIRE(t.depth_mm[i] == expected);
    readings += expected != 0;
  }
  CHECK(readings > 10000);
  // The nominal table: raw 600 is 672 mm, 1000 is 3848 mm (tracker-notes.md's formula).
  CHECK(c.depth_table[600] == 672);
  CHECK(c.depth_table[1000] == 3848);

  std::vector<std::uint16_t> table(2048);
  for (int r = 0; r < 2048; ++r) table[r] = static_cast<std::uint16_t>(r * 3);
  image.raw_to_mm = table.data();
  run.step(image);
  t = run.trace();
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const std::uint16_t expected = raw[i] < 2048 ? in_range(table[raw[i]], c.settings) : 0;
    REQUIRE(t.depth_mm[i] == expected);
  }
}

TEST_CASE("an image the tracker does not take is refused and changes nothing") {
  TrackerRun run(bytes_of(hand_tracker()));
  Scene person;
  person.box(150, 100, 169, 139, 2000);
  for (int i = 0; i < 3; ++i) run.step(person.image(PUPPET_DEPTH_BACKGROUND_REMOVED));
  const ModelBytes before = run.workspace();

  std::vector<std::uint16_t> pixels(640 * 480, 2000);
  const puppet_depth_image good = image_of(pixels, 320, 240, PUPPET_DEPTH_MM);
  struct Bad {
    const char* what;
    puppet_depth_image image;
  };
  std::vector<Bad> bad;
  const auto with = [&](const char* what, auto change) {
    puppet_depth_image i = good;
    change(i);
    bad.push_back({what, i});
  };
  with("no pixels", [](puppet_depth_image& i) { i.pixels = nullptr; });
  with("320 x 480", [](puppet_depth_image& i) { i.height = 480; });
  with("160 x 120", [](puppet_depth_image& i) { i.width = 160, i.height = 120; });
  with("format 0", [](puppet_depth_image& i) { i.format = 0; });
  with("format 3", [](puppet_depth_image& i) { i.format = 3; });
  with("a reserved byte", [](puppet_depth_image& i) { i.reserved0 = 1; });
  with("an unknown flag", [](puppet_depth_image& i) { i.flags = 2; });
  for (const Bad& b : bad) {
    puppet_user_frame user;
    std::memset(&user, 0x5A, sizeof user);
    INFO(b.what);
    CHECK(puppet_tracker_step(run.tracker(), &b.image, &user) == PUPPET_ERROR_BAD_ARGUMENT);
    CHECK(std::memcmp(run.workspace().data(), before.data(), before.size()) == 0);
  }
  puppet_user_frame user;
  CHECK(puppet_tracker_step(run.tracker(), nullptr, &user) == PUPPET_ERROR_NULL_ARGUMENT);
  CHECK(puppet_tracker_step(run.tracker(), &good, nullptr) == PUPPET_ERROR_NULL_ARGUMENT);
  CHECK(puppet_tracker_step(nullptr, &good, &user) == PUPPET_ERROR_NULL_ARGUMENT);
  CHECK(std::memcmp(run.workspace().data(), before.data(), before.size()) == 0);
  // A pointer to something that is not a tracker.
  std::vector<std::uint64_t> other(64, 0);
  CHECK(puppet_tracker_step(reinterpret_cast<puppet_tracker*>(other.data()), &good, &user) ==
        PUPPET_ERROR_NULL_ARGUMENT);
}

TEST_CASE("pixel_row is index / 320 for every working pixel") {
  for (std::uint32_t i = 0; i < 320u * 240u; ++i) REQUIRE(rt::tracker::pixel_row(i) == i / 320);
}

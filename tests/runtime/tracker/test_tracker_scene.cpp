// The frame's steps on drawn depth scenes: the hand-built forest's votes and joints, worked
// out by hand; the background learned and the floor removed; the nearest person chosen and
// kept when a second one walks in; a person leaving; the room keeping up with a moved box.
#include <catch2/catch.hpp>

#include "tracker_fixtures.h"

using namespace puppet;
using namespace puppet::test::tracker;

namespace {

constexpr std::uint16_t kRemoved = PUPPET_DEPTH_BACKGROUND_REMOVED;

void check_joint(const puppet_user_frame& u, int j, int x, int y, int z, int state) {
  INFO("joint " << j);
  CHECK(u.position_mm[j][0] == x);
  CHECK(u.position_mm[j][1] == y);
  CHECK(u.position_mm[j][2] == z);
  CHECK(int{u.tracking[j]} == state);
}

int count_mask(const puppet_tracker_trace& t, int c0, int r0, int c1, int r1, int value) {
  int n = 0;
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) n += mask_at(t, c, r) == value;
  }
  return n;
}

}  // namespace

TEST_CASE("the hand-built forest's votes and joints are what the rules give by hand") {
  TrackerRun run(bytes_of(hand_tracker()));
  // A box of 20 x 40 pixels at 2 m: columns 150..169, rows 100..139.
  Scene s;
  s.box(150, 100, 169, 139, 2000);
  const puppet_user_frame u = run.step(s.image(kRemoved));
  const puppet_tracker_trace t = run.trace();
  REQUIRE(t.person_found == 1);
  CHECK(t.person_pixels == 800);
  // 800 <= 1024: every person pixel, stride 1, in raster order.
  REQUIRE(t.sampled_pixels == 800);
  CHECK(t.stride == 1);
  // The probe 150 mm up: scale (18719048 + 1000) / 2000 = 9360, -150 * 9360 + 32768 >> 16 =
  // -21 rows. Rows 100..120 see above the box (probe_far - 2000 >= 1000: right, part 1),
  // rows 121..139 see the box (0 < 1000: left, part 0).
  for (std::uint32_t k = 0; k < t.sampled_pixels; ++k) {
    const int row = static_cast<int>(t.sample_pixel[k] / 320);
    const int col = static_cast<int>(t.sample_pixel[k] % 320);
    REQUIRE(row == 100 + static_cast<int>(k) / 20);
    REQUIRE(col == 150 + static_cast<int>(k) % 20);
    REQUIRE(int{t.sample_part[k]} == (row <= 120 ? 1 : 0));
  }
  // Surface points at 2 m: x = round((col - 160) * 2000 / 285.63) = 7 (col - 160) for these
  // columns (7.0021 per pixel), y = 7 (120 - row). Over columns 150..169 the mean x is -3.5,
  // rounded away from zero: -4. Rows 121..139 have mean y -70, rows 100..120 mean y 70. Every
  // vote lies within the 200 mm bandwidth of its joint's mean, so mean shift stays there and
  // holds the joint's whole weight (confidence 1).
  const int expected[20][3] = {{-4, -70, 2060}, {}, {-4, 20, 2060}, {-4, 120, 2060}};
  for (int j = 0; j < 20; ++j) {
    INFO("joint " << j);
    const bool voted = j == 0 || j == 2 || j == 3;
    CHECK(t.vote_confidence_q15[j] == (voted ? 32768 : 0));
    if (!voted) continue;
    for (int c = 0; c < 3; ++c) CHECK(t.vote_joint_mm[j][c] == expected[j][c]);
  }
  // The skeleton: HipCenter, ShoulderCenter and Head tracked (the head's bone is 100 mm,
  // within 80..300); Spine has no votes: not tracked, at its parent's place; so every other
  // joint, at its parent's.
  REQUIRE(u.user_present == 1);
  check_joint(u, 0, -4, -70, 2060, PUPPET_TRACKED);
  check_joint(u, 1, -4, -70, 2060, PUPPET_NOT_TRACKED);
  check_joint(u, 2, -4, 20, 2060, PUPPET_TRACKED);
  check_joint(u, 3, -4, 120, 2060, PUPPET_TRACKED);
  check_joint(u, 4, -4, 20, 2060, PUPPET_NOT_TRACKED);    // ShoulderLeft, under ShoulderCenter
  check_joint(u, 7, -4, 20, 2060, PUPPET_NOT_TRACKED);    // HandLeft
  check_joint(u, 19, -4, -70, 2060, PUPPET_NOT_TRACKED);  // FootRight, under HipCenter
  CHECK(t.swapped == 0);
  // The same frame again: the filter has nothing to move.
  const puppet_user_frame again = run.step(s.image(kRemoved));
  check_joint(again, 3, -4, 120, 2060, PUPPET_TRACKED);
}

TEST_CASE("a 640 x 480 frame of the same scene gives the same joints") {
  TrackerRun small(bytes_of(hand_tracker())), big(bytes_of(hand_tracker()));
  Scene s;
  s.box(150, 100, 169, 139, 2000);
  Scene b;
  b.width = 640;
  b.height = 480;
  b.mm.assign(640 * 480, 0);
  b.box(300, 200, 339, 279, 2000);
  b.box(301, 200, 301, 279, 9000);  // out of range in one column of each block: ignored
  const puppet_user_frame a = small.step(s.image(kRemoved));
  const puppet_user_frame c = big.step(b.image(kRemoved));
  for (int j = 0; j < 20; ++j) {
    for (int k = 0; k < 3; ++k) CHECK(a.position_mm[j][k] == c.position_mm[j][k]);
    CHECK(a.tracking[j] == c.tracking[j]);
  }
}

TEST_CASE("the nearest person is chosen, and a second one does not take over") {
  TrackerRun run(bytes_of(hand_tracker()));
  Scene both;
  both.box(40, 60, 79, 200, 3000);
  both.box(200, 80, 239, 200, 2000);
  run.step(both.image(kRemoved));
  puppet_tracker_trace t = run.trace();
  CHECK(mask_at(t, 220, 150) == 2);  // the nearer one
  CHECK(mask_at(t, 60, 150) == 1);

  TrackerRun follow(bytes_of(hand_tracker()));
  // The far person alone, walking right 3 pixels a frame; then a nearer one walks in.
  int far_col = 40;
  for (int i = 0; i < 4; ++i, far_col += 3) {
    Scene s;
    s.box(far_col, 60, far_col + 39, 200, 3000);
    REQUIRE(follow.step(s.image(kRemoved)).user_present == 1);
  }
  for (int i = 0; i < 5; ++i, far_col += 3) {
    Scene s;
    s.box(far_col, 60, far_col + 39, 200, 3000);
    s.box(200 - 10 * i, 80, 239 - 10 * i, 200, 2000);
    const puppet_user_frame u = follow.step(s.image(kRemoved));
    t = follow.trace();
    INFO("frame " << i << " with two people");
    CHECK(u.user_present == 1);
    CHECK(mask_at(t, far_col + 20, 150) == 2);
    CHECK(mask_at(t, 220 - 10 * i, 150) == 1);
    CHECK(u.position_mm[0][2] == 3060);  // the hip centre votes: the far person's depth + 60
  }
  // The far person leaves: held for lost_frames (3) frames, then let go, and the one still
  // there is picked up on that same frame.
  for (int i = 0; i < 4; ++i) {
    Scene s;
    s.box(160, 80, 199, 200, 2000);
    const puppet_user_frame u = follow.step(s.image(kRemoved));
    t = follow.trace();
    INFO("frame " << i << " after the far person left");
    CHECK(u.user_present == 1);
    if (i < 3) {
      CHECK(t.person_found == 0);
      CHECK(mask_at(t, 180, 150) == 1);
      CHECK(u.tracking[0] == PUPPET_INFERRED);  // held where it was
      CHECK(u.position_mm[0][2] == 3060);
    } else {
      CHECK(t.person_found == 1);
      CHECK(mask_at(t, 180, 150) == 2);
      CHECK(u.tracking[0] == PUPPET_TRACKED);
      CHECK(u.position_mm[0][2] == 2060);  // a new skeleton, not filtered from the old one
    }
  }
}

TEST_CASE("a person leaving: user_present stays 1 for lost_frames frames, then 0") {
  TrackerRun run(bytes_of(hand_tracker()));
  Scene person;
  person.box(150, 100, 169, 139, 2000);
  const puppet_user_frame seen = run.step(person.image(kRemoved));
  REQUIRE(seen.user_present == 1);
  const Scene empty;
  for (int i = 1; i <= 3; ++i) {
    const puppet_user_frame u = run.step(empty.image(kRemoved));
    INFO("frame " << i << " without them");
    CHECK(u.user_present == 1);
    check_joint(u, 3, -4, 120, 2060, PUPPET_INFERRED);
    check_joint(u, 1, 0, 0, 0, PUPPET_NOT_TRACKED);  // never placed
  }
  const puppet_user_frame gone = run.step(empty.image(kRemoved));
  CHECK(gone.user_present == 0);
  for (int j = 0; j < 20; ++j) CHECK(gone.tracking[j] == PUPPET_NOT_TRACKED);
  // Unplug-like frames (no reading at all) are frames without anybody, not errors.
  CHECK(run.step(empty.image(0)).user_present == 0);
  // And the next person is picked up.
  CHECK(run.step(person.image(kRemoved)).user_present == 1);
}

TEST_CASE("the background is learned, the floor removed, a person walking in found") {
  for (const bool floor_removal : {true, false}) {
    TrackerContents c = hand_tracker();
    if (!floor_removal) c.settings.floor_margin_mm = 0;
    TrackerRun run(bytes_of(c));
    const char* what = floor_removal ? "with the floor removed" : "without floor removal";
    INFO(what);
    const Scene empty = room();
    for (int i = 0; i < 5; ++i) {  // learning: nobody, nothing foreground
      CHECK(run.step(empty.image()).user_present == 0);
      CHECK(count_mask(run.trace(), 0, 0, 319, 239, 0) == 320 * 240);
    }
    run.step(empty.image());
    CHECK(count_mask(run.trace(), 0, 0, 319, 239, 0) == 320 * 240);

    // A person 2.5 m away walks in from the left.
    for (int col = 10; col <= 150; col += 20) {
      Scene s = room();
      stand(&s, col, col + 20, 2500);
      const puppet_user_frame u = run.step(s.image());
      CHECK(u.user_present == 1);
    }
    const puppet_tracker_trace t = run.trace();
    CHECK(count_mask(t, 0, 0, 319, 239, 1) == 0);  // nothing else is foreground
    CHECK(mask_at(t, 160, 100) == 2);              // chest height
    CHECK(mask_at(t, 160, 220) == 2);              // 125 mm above the floor
    CHECK(mask_at(t, 100, 230) == 0);              // the floor beside them
    // 64 mm above the floor: within the 80 mm floor margin, cut with the floor (and 135 mm
    // nearer than the floor behind: foreground without it).
    CHECK(mask_at(t, 160, 227) == (floor_removal ? 0 : 2));
    // At the feet the box is within the background margin of the floor behind it.
    CHECK(mask_at(t, 160, 234) == 0);

    // A mat 60 mm high lies down in front of the wall, away from the person (it reads
    // 180 mm nearer than the floor, past the background margin).
    Scene s = room();
    stand(&s, 150, 170, 2500);
    for (int row = 210; row <= 221; ++row) {
      const auto z = static_cast<std::uint16_t>(std::lround(940 * 285.63 / (row - 120)));
      for (int col = 200; col <= 300; ++col) s.mm[row * 320 + col] = z;
    }
    run.step(s.image());
    const puppet_tracker_trace m = run.trace();
    const int mat = count_mask(m, 200, 210, 300, 221, 0);
    CHECK(mat == (floor_removal ? 101 * 12 : 0));
    CHECK(mask_at(m, 160, 100) == 2);
  }
}

TEST_CASE("someone standing there while the background is learned is found once they move") {
  TrackerRun run(bytes_of(hand_tracker()));
  Scene there = room();
  stand(&there, 100, 120, 2500);
  for (int i = 0; i < 6; ++i) CHECK(run.step(there.image()).user_present == 0);
  // They step to the right: found there; where they stood reads the wall, farther than the
  // background learned, which takes it two frames later.
  Scene moved = room();
  stand(&moved, 200, 220, 2500);
  for (int i = 0; i < 3; ++i) {
    CHECK(run.step(moved.image()).user_present == 1);
    CHECK(mask_at(run.trace(), 210, 100) == 2);
    CHECK(mask_at(run.trace(), 110, 100) == 0);
  }
  // Back where they stood: found there too.
  for (int col = 200; col >= 100; col -= 20) {
    Scene back = room();
    stand(&back, col, col + 20, 2500);
    CHECK(run.step(back.image()).user_present == 1);
  }
  CHECK(mask_at(run.trace(), 110, 100) == 2);
}

TEST_CASE("a box pushed in beside the person becomes part of the room") {
  TrackerRun run(bytes_of(hand_tracker()));
  const Scene empty = room();
  for (int i = 0; i < 5; ++i) run.step(empty.image());
  Scene s = room();
  stand(&s, 150, 170, 2500);
  run.step(s.image());
  s.box(250, 150, 290, 200, 2200);  // the box
  int frames = 0;
  while (mask_at(run.trace(), 270, 170) != 0 || frames == 0) {
    run.step(s.image());
    const puppet_tracker_trace t = run.trace();
    REQUIRE(mask_at(t, 160, 100) == 2);
    if (++frames > 300) break;
  }
  // Foreground on its first 240 frames (the first is not yet stable, then kAdoptFrames - 1
  // more), room from the 241st.
  CHECK(frames == 241);
}

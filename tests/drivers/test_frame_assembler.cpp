// Frame assembly on generated traffic: every scenario asserts the exact numbers of frames
// delivered and dropped, and the delivered frames' values against the generator's truth.
#include <catch2/catch.hpp>

#include <random>

#include "kinect/protocol.h"
#include "traffic_edits.h"

using namespace puppet::drivers;
using test::Packet;

namespace {

struct Outcome {
  kinect::AssemblerStats stats;
  test::Delivered delivered;
};

Outcome run(const std::vector<Packet>& packets) {
  Outcome o;
  o.stats = test::assemble(packets, &o.delivered);
  CHECK(o.delivered.mismatches == 0);
  return o;
}

using Frames = std::vector<std::vector<Packet>>;

}  // namespace

TEST_CASE("whole frames are delivered with the generator's values") {
  const auto o = run(test::flatten(test::generated_frames(5)));
  CHECK(o.stats.frames_delivered == 5);
  CHECK(o.stats.frames_dropped == 0);
  CHECK(o.stats.lost == 0);
  CHECK(o.delivered.frames == std::vector<std::uint64_t>{0, 1, 2, 3, 4});
}

TEST_CASE("sequence numbers wrap at 256 without a loss") {
  const auto o = run(test::flatten(test::generated_frames(3, 250)));
  CHECK(o.stats.frames_delivered == 3);
  CHECK(o.stats.lost == 0);
}

TEST_CASE("a lost middle packet drops exactly its frame") {
  Frames f = test::generated_frames(5);
  f[2].erase(f[2].begin() + 100);
  const auto o = run(test::flatten(f));
  CHECK(o.stats.frames_delivered == 4);
  CHECK(o.stats.frames_dropped == 1);
  CHECK(o.stats.lost == 1);
  CHECK(o.delivered.frames == std::vector<std::uint64_t>{0, 1, 3, 4});
}

TEST_CASE("the next delivered frame reports the drops and losses before it") {
  Frames f = test::generated_frames(4);
  f[1].erase(f[1].begin() + 10, f[1].begin() + 13);
  std::vector<kinect::AssembledFrame> seen;
  kinect::FrameAssembler a(kinect::depth_11bit_layout(),
                           [&](const kinect::AssembledFrame& fr) { seen.push_back(fr); });
  for (const auto& p : test::flatten(f)) a.feed(p.data(), p.size());
  REQUIRE(seen.size() == 3);
  CHECK(seen[0].dropped_before == 0);
  CHECK(seen[1].dropped_before == 1);
  CHECK(seen[1].lost_before == 3);
  CHECK(seen[2].dropped_before == 0);
}

TEST_CASE("a repeated packet is ignored and the frame survives") {
  Frames f = test::generated_frames(5);
  f[1].insert(f[1].begin() + 50, f[1][50]);
  const auto o = run(test::flatten(f));
  CHECK(o.stats.frames_delivered == 5);
  CHECK(o.stats.frames_dropped == 0);
  CHECK(o.stats.repeated == 1);
}

TEST_CASE("reordered packets drop their frame: one counted lost, one late") {
  Frames f = test::generated_frames(5);
  std::swap(f[3][30], f[3][31]);
  const auto o = run(test::flatten(f));
  CHECK(o.stats.frames_delivered == 4);
  CHECK(o.stats.frames_dropped == 1);
  CHECK(o.stats.lost == 1);
  CHECK(o.stats.late == 1);
  CHECK(o.delivered.frames == std::vector<std::uint64_t>{0, 1, 2, 4});
}

TEST_CASE("a frame the camera ends early is dropped (no sequence gap)") {
  Frames f = test::generated_frames(5);
  // Frame 2 ends after 200 packets: the 200th becomes its end-of-frame.
  f[2].resize(200);
  f[2].back()[3] = kinect::kStreamDepth | kinect::kPositionEnd;
  std::uint8_t seq = 0;
  for (auto& frame : f)
    for (auto& p : frame) p[5] = seq++;
  const auto o = run(test::flatten(f));
  CHECK(o.stats.frames_delivered == 4);
  CHECK(o.stats.frames_dropped == 1);
  CHECK(o.stats.lost == 0);
}

TEST_CASE("a truncated packet damages its frame") {
  Frames f = test::generated_frames(3);
  f[1][77].resize(600);
  const auto o = run(test::flatten(f));
  CHECK(o.stats.frames_delivered == 2);
  CHECK(o.stats.frames_dropped == 1);
}

TEST_CASE("a lost start, a lost end, and both at once") {
  SECTION("start of frame lost: the frame is counted dropped at its end") {
    Frames f = test::generated_frames(5);
    f[2].erase(f[2].begin());
    const auto o = run(test::flatten(f));
    CHECK(o.stats.frames_delivered == 4);
    CHECK(o.stats.frames_dropped == 1);
  }
  SECTION("end of frame lost: dropped when the next frame starts") {
    Frames f = test::generated_frames(5);
    f[2].pop_back();
    const auto o = run(test::flatten(f));
    CHECK(o.stats.frames_delivered == 4);
    CHECK(o.stats.frames_dropped == 1);
  }
  SECTION("end of one and start of the next lost: both counted") {
    Frames f = test::generated_frames(5);
    f[2].pop_back();
    f[3].erase(f[3].begin());
    const auto o = run(test::flatten(f));
    CHECK(o.stats.frames_delivered == 3);
    CHECK(o.stats.frames_dropped == 2);
    CHECK(o.stats.lost == 2);
  }
}

TEST_CASE("wrong magic: the packet is rejected, its frame dropped") {
  Frames f = test::generated_frames(5);
  f[1][10][0] = 'X';
  const auto o = run(test::flatten(f));
  CHECK(o.stats.bad_header == 1);
  CHECK(o.stats.frames_delivered == 4);
  CHECK(o.stats.frames_dropped == 1);
  CHECK(o.stats.lost == 1);
}

TEST_CASE("zero-length packets between and inside frames are skipped") {
  Frames f = test::generated_frames(4);
  std::vector<Packet> stream;
  for (auto& frame : f) {
    for (std::size_t i = 0; i < frame.size(); ++i) {
      stream.push_back(frame[i]);
      if (i % 10 == 0) stream.push_back({});
    }
    for (int i = 0; i < 25; ++i) stream.push_back({});
  }
  const auto o = run(stream);
  CHECK(o.stats.frames_delivered == 4);
  CHECK(o.stats.frames_dropped == 0);
  CHECK(o.stats.zero_length == 4 * (25 + 25));
}

TEST_CASE("a stream that starts mid-frame waits for the next start") {
  auto stream = test::flatten(test::generated_frames(5));
  stream.erase(stream.begin(), stream.begin() + 120);
  const auto o = run(stream);
  CHECK(o.stats.before_sync == 242 - 120);
  CHECK(o.stats.frames_delivered == 4);
  CHECK(o.stats.frames_dropped == 0);
  CHECK(o.delivered.frames == std::vector<std::uint64_t>{1, 2, 3, 4});
}

TEST_CASE("a stream that ends mid-frame drops that frame") {
  auto stream = test::flatten(test::generated_frames(3));
  stream.resize(stream.size() - 50);
  const auto o = run(stream);
  CHECK(o.stats.frames_delivered == 2);
  CHECK(o.stats.frames_dropped == 1);
}

TEST_CASE("a flood of garbage between frames costs no frame") {
  Frames f = test::generated_frames(5);
  std::mt19937 rng(1234);
  std::vector<Packet> garbage;
  for (int i = 0; i < 10000; ++i) {
    Packet p(rng() % 1921);
    for (auto& b : p) b = static_cast<std::uint8_t>(rng());
    if (p.size() >= 2 && p[0] == 'R' && p[1] == 'B') p[0] = 'r';  // keep it pure garbage
    garbage.push_back(std::move(p));
  }
  // Video packets with the right magic: another stream's, not ours.
  for (int i = 0; i < 100; ++i) {
    Packet p = f[0][5];
    p[3] = kinect::kStreamVideo | kinect::kPositionMiddle;
    garbage.push_back(p);
  }
  std::vector<Packet> stream = test::flatten({f[0], f[1]});
  stream.insert(stream.end(), garbage.begin(), garbage.end());
  const auto rest = test::flatten({f[2], f[3], f[4]});
  stream.insert(stream.end(), rest.begin(), rest.end());
  const auto o = run(stream);
  CHECK(o.stats.frames_delivered == 5);
  CHECK(o.stats.frames_dropped == 0);
  CHECK(o.stats.bad_header + o.stats.zero_length == 10000);
  CHECK(o.stats.other_stream == 100);
}

TEST_CASE("a bad position nibble damages the frame") {
  Frames f = test::generated_frames(3);
  f[1][40][3] = kinect::kStreamDepth | 0x3;
  const auto o = run(test::flatten(f));
  CHECK(o.stats.bad_position == 1);
  CHECK(o.stats.frames_delivered == 2);
  CHECK(o.stats.frames_dropped == 1);
}

TEST_CASE("a packet from the next frame with the same sequence number is caught by its timestamp") {
  // Sequence numbers repeat every 256 packets: frame 0's packet 100 and frame 1's packet 114
  // carry the same number. Swapped, only the timestamps tell.
  Frames f = test::generated_frames(3);
  REQUIRE(f[0][100][5] == f[1][114][5]);
  std::swap(f[0][100], f[1][114]);
  const auto o = run(test::flatten(f));
  CHECK(o.stats.lost == 0);
  CHECK(o.stats.time_backwards == 2);
  CHECK(o.stats.frames_delivered == 1);
  CHECK(o.stats.frames_dropped == 2);
}

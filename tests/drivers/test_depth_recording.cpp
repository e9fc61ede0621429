// The depth recording: round trip, and the crash-safety promise checked at every byte.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/error.h"
#include "core/files.h"
#include "io/depth_recording.h"
#include "test_paths.h"

using namespace puppet::drivers;

namespace {

io::DepthFrame small_frame(std::uint64_t n) {
  io::DepthFrame f;
  f.width = 8;
  f.height = 6;
  f.number = n;
  f.device_timestamp = static_cast<std::uint32_t>(1000 + n * 33);
  f.host_time_s = 0.5 + static_cast<double>(n) / 30;
  f.dropped_before = n % 2;
  f.packets_lost_before = n * 3;
  for (int i = 0; i < 48; ++i)
    f.raw.push_back(static_cast<std::uint16_t>((i * 97 + n * 13) % 2048));
  return f;
}

io::DepthRecordingInfo small_info() {
  io::DepthRecordingInfo info;
  info.width = 8;
  info.height = 6;
  info.to_mm = puppet::drivers::kinect::depth_table_fallback();
  info.device = "test";
  info.serial = "0001";
  return info;
}

std::string write_small(const std::string& path, int frames) {
  io::DepthRecordingWriter w(path, small_info());
  for (int i = 0; i < frames; ++i) w.write(small_frame(static_cast<std::uint64_t>(i)));
  w.close();
  return puppet::formats::read_file(path);
}

void check_same(const io::DepthFrame& a, const io::DepthFrame& b) {
  CHECK(a.number == b.number);
  CHECK(a.device_timestamp == b.device_timestamp);
  CHECK(a.host_time_s == b.host_time_s);
  CHECK(a.dropped_before == b.dropped_before);
  CHECK(a.packets_lost_before == b.packets_lost_before);
  CHECK(a.raw == b.raw);
}

}  // namespace

TEST_CASE("depth recordings round-trip frames, the mm table and the device") {
  const std::string dir = puppet::test::scratch_dir("depth_recording_roundtrip");
  const std::string path = dir + "/a.pdepth";
  write_small(path, 4);
  io::DepthRecordingReader r(path);
  CHECK(r.info().width == 8);
  CHECK(r.info().serial == "0001");
  CHECK(r.info().to_mm.mm == small_info().to_mm.mm);
  io::DepthFrame f;
  for (int i = 0; i < 4; ++i) {
    REQUIRE(r.next(f));
    check_same(f, small_frame(static_cast<std::uint64_t>(i)));
  }
  CHECK_FALSE(r.next(f));
  CHECK_FALSE(r.truncated());
}

TEST_CASE("a depth recording cut at every byte keeps every complete frame before the cut") {
  const std::string dir = puppet::test::scratch_dir("depth_recording_cuts");
  const std::string whole = write_small(dir + "/whole.pdepth", 3);
  // Record boundaries, from the layout: signature, header record, frame records.
  const std::size_t frame_record = 4 + 1 + 28 + 48 * 2 + 4;
  const std::size_t header_end = whole.size() - 3 * frame_record;
  int errors = 0, cuts = 0;
  // Thousands of small files: on tmpfs when there is one, the build disk can be slow.
  std::string cut_dir = dir;
  if (std::FILE* probe = std::fopen("/dev/shm/puppet-depth-cut.pdepth", "wb")) {
    std::fclose(probe);
    cut_dir = "/dev/shm";
  }
  const std::string path = cut_dir + "/puppet-depth-cut.pdepth";
  for (std::size_t cut = 0; cut < whole.size(); ++cut) {
    {
      // A plain write: thousands of cuts, no need for write_file_atomic's fsync each time.
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out.write(whole.data(), static_cast<std::streamsize>(cut));
    }
    if (cut < header_end) {
      CHECK_THROWS_AS(io::DepthRecordingReader(path), puppet::formats::FormatError);
      ++errors;
      continue;
    }
    io::DepthRecordingReader r(path);
    io::DepthFrame f;
    std::size_t n = 0;
    while (r.next(f)) check_same(f, small_frame(n++));
    const std::size_t complete = (cut - header_end) / frame_record;
    REQUIRE(n == complete);
    const bool at_boundary = (cut - header_end) % frame_record == 0;
    CHECK(r.truncated() == !at_boundary);
    if (!at_boundary) CHECK(r.truncated_at_byte() == header_end + complete * frame_record);
    ++cuts;
  }
  std::remove(path.c_str());
  CHECK(errors == static_cast<int>(header_end));
  CHECK(cuts == static_cast<int>(3 * frame_record));
}

TEST_CASE("a damaged record: an error in the middle, a cut at the end") {
  const std::string dir = puppet::test::scratch_dir("depth_recording_damage");
  std::string bytes = write_small(dir + "/whole.pdepth", 3);
  const std::size_t frame_record = 4 + 1 + 28 + 48 * 2 + 4;
  {
    std::string middle = bytes;
    middle[bytes.size() - 2 * frame_record + 40] ^= 0x01;  // inside frame 1
    puppet::formats::write_file_atomic(dir + "/middle.pdepth", middle);
    io::DepthRecordingReader r(dir + "/middle.pdepth");
    io::DepthFrame f;
    REQUIRE(r.next(f));
    CHECK_THROWS_WITH(r.next(f), Catch::Contains("CRC mismatch"));
  }
  {
    std::string last = bytes;
    last[bytes.size() - 10] ^= 0x40;  // inside the last frame: an unfinished final write
    puppet::formats::write_file_atomic(dir + "/last.pdepth", last);
    io::DepthRecordingReader r(dir + "/last.pdepth");
    io::DepthFrame f;
    int n = 0;
    while (r.next(f)) ++n;
    CHECK(n == 2);
    CHECK(r.truncated());
  }
  {
    std::string other = bytes;
    other[0] = 'X';
    puppet::formats::write_file_atomic(dir + "/other.pdepth", other);
    CHECK_THROWS_WITH(io::DepthRecordingReader(dir + "/other.pdepth"),
                      Catch::Contains("signature"));
  }
}

TEST_CASE("a full-size Kinect frame round-trips") {
  const std::string dir = puppet::test::scratch_dir("depth_recording_full");
  io::DepthRecordingInfo info;
  info.to_mm = puppet::drivers::kinect::depth_table_fallback();
  io::DepthFrame f;
  f.width = 640;
  f.height = 480;
  f.raw.assign(640 * 480, 2047);
  f.raw[1234] = 800;
  {
    io::DepthRecordingWriter w(dir + "/full.pdepth", info);
    w.write(f);
    io::DepthFrame wrong = f;
    wrong.width = 320;
    CHECK_THROWS_AS(w.write(wrong), puppet::formats::FormatError);
    w.close();
  }
  io::DepthRecordingReader r(dir + "/full.pdepth");
  io::DepthFrame back;
  REQUIRE(r.next(back));
  CHECK(back.raw == f.raw);
}

// Found by fuzz_depth_recording (docs/fuzzing.md): a file the constructor refused kept its
// descriptor open (the destructor of a half-built reader never runs), so a process that
// looked at 20 000 wrong files could open no more.
TEST_CASE("a refused depth recording leaves no file open") {
  const std::string dir = puppet::test::scratch_dir("depth_recording_refused");
  std::string bytes = write_small(dir + "/whole.pdepth", 1);
  bytes[8 + 4 + 1] ^= 0x01;  // the header's version: its CRC no longer matches
  puppet::formats::write_file_atomic(dir + "/refused.pdepth", bytes);
  const auto open_files = [] {
    return std::distance(std::filesystem::directory_iterator("/proc/self/fd"),
                         std::filesystem::directory_iterator());
  };
  const auto before = open_files();
  for (int i = 0; i < 50; ++i) {
    try {
      io::DepthRecordingReader r(dir + "/refused.pdepth");
      FAIL("a damaged header was read");
    } catch (const puppet::formats::FormatError& e) {
      CHECK(e.where().has_byte);
      CHECK(e.where().byte == 8);
    }
  }
  CHECK_THROWS_WITH(io::DepthRecordingReader(dir + "/short.pdepth"),
                    Catch::Contains("cannot open"));
  CHECK(open_files() == before);
}

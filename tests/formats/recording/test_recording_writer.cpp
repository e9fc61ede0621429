// The streaming writer of live recording: same bytes as encode_recording, and a recorder
// that dies (here: never closes) leaves a file with every flushed frame.
#include <catch2/catch.hpp>

#include <stdexcept>

#include "core/error.h"
#include "core/files.h"
#include "recording/recording_format.h"
#include "sample_recordings.h"
#include "test_paths.h"

using namespace puppet::formats;
using puppet::test::require_same;

namespace {

// Streams `rec` the way encode_recording lays it out: each segment after its frames.
void stream(RecordingWriter& out, const Recording& rec, std::size_t frames) {
  std::size_t next_segment = 0;
  for (std::size_t f = 0; f < frames; ++f) {
    out.append(rec.frames[f]);
    while (next_segment < rec.segments.size() && rec.segments[next_segment].last_frame <= f) {
      out.add_segment(rec.segments[next_segment++]);
    }
  }
}

}  // namespace

TEST_CASE("the streaming writer writes what encode_recording encodes") {
  const std::string dir = puppet::test::scratch_dir("recording_writer_same");
  for (const Recording& rec : puppet::test::sample_recordings()) {
    const std::string path = dir + "/" + rec.joints.name + ".rec";
    RecordingWriter out(path, rec.joints, rec.metadata);
    stream(out, rec, rec.frames.size());
    out.close();
    CHECK(out.frames_written() == rec.frames.size());
    CHECK(read_file(path) == encode_recording(rec));
    const Recording back = read_recording(path);
    CHECK_FALSE(back.truncated);
    require_same(rec, back);
  }
}

TEST_CASE("a recorder killed mid-way leaves every flushed frame") {
  const std::string path = puppet::test::scratch_dir("recording_writer_killed") + "/live.rec";
  const Recording rec = puppet::test::sample_recording(kinect_v2(), 600, 21);
  RecordingWriter out(path, rec.joints, rec.metadata);
  {
    // Right after construction the file is already a readable, empty recording.
    const Recording empty = read_recording(path);
    CHECK(empty.frames.empty());
    CHECK(empty.truncated);
    CHECK(empty.metadata == rec.metadata);
  }
  std::size_t next_segment = 0;
  for (std::size_t f = 0; f < rec.frames.size(); ++f) {
    out.append(rec.frames[f]);
    while (next_segment < rec.segments.size() && rec.segments[next_segment].last_frame <= f) {
      out.add_segment(rec.segments[next_segment++]);
    }
    if (f % 97 == 0 || f == rec.frames.size() - 1) {
      out.flush();
      // What a reader sees if the recorder died now (the file is still open for writing).
      const std::string bytes = read_file(path);
      const Recording now = parse_recording(bytes, path);
      INFO("after frame " << f);
      REQUIRE(now.frames.size() == f + 1);
      REQUIRE(now.segments.size() == next_segment);
      REQUIRE(now.truncated);
      REQUIRE(now.truncated_at_byte == bytes.size());
      REQUIRE(now.frames.back().position_mm == rec.frames[f].position_mm);
    }
  }
  out.close();
  require_same(read_recording(path), rec);
}

TEST_CASE("unflushed buffers cut records anywhere, and the reader copes") {
  const std::string path = puppet::test::scratch_dir("recording_writer_autoflush") + "/auto.rec";
  const Recording rec = puppet::test::sample_recording(kinect_v2(), 300, 22);
  RecordingWriter out(path, rec.joints, rec.metadata);
  for (std::size_t f = 0; f < rec.frames.size(); ++f) {
    out.append(rec.frames[f]);
    const Recording now = read_recording(path);  // never throws, whatever was written out
    REQUIRE(now.frames.size() <= f + 1);
    REQUIRE(now.truncated);
  }
}

TEST_CASE("a writer destroyed without close() leaves a cut but complete file") {
  const std::string path = puppet::test::scratch_dir("recording_writer_dtor") + "/d.rec";
  const Recording rec = puppet::test::sample_recording(puppet::test::custom_joint_set(), 9, 23);
  {
    RecordingWriter out(path, rec.joints, rec.metadata);
    stream(out, rec, rec.frames.size());
  }
  const Recording back = read_recording(path);
  CHECK(back.truncated);
  CHECK(back.frames.size() == 9);
  CHECK(back.segments.size() == rec.segments.size());
}

TEST_CASE("the streaming writer refuses bad frames and segments without writing them") {
  const std::string path = puppet::test::scratch_dir("recording_writer_bad") + "/bad.rec";
  const Recording rec = puppet::test::sample_recording(kinect_v1(), 3, 24);
  RecordingWriter out(path, rec.joints, rec.metadata);
  out.append(rec.frames[1]);
  UserFrame wrong = rec.frames[2];
  wrong.position_mm.pop_back();
  CHECK_THROWS_AS(out.append(wrong), std::invalid_argument);
  CHECK_THROWS_AS(out.append(rec.frames[0]), std::invalid_argument);  // earlier time
  CHECK_THROWS_AS(out.add_segment({"ahead", 0, 1}), std::invalid_argument);
  out.add_segment({"ok", 0, 0});
  out.close();
  out.close();  // idempotent
  CHECK_THROWS_AS(out.append(rec.frames[2]), std::logic_error);
  const Recording back = read_recording(path);
  CHECK(back.frames.size() == 1);
  CHECK(back.segments.size() == 1);
  CHECK_FALSE(back.truncated);

  JointSet broken = kinect_v1();
  broken.parents.pop_back();
  CHECK_THROWS_AS(RecordingWriter(path + "2", broken, {}), std::invalid_argument);
  CHECK_THROWS_AS(RecordingWriter("/nonexistent-dir/x.rec", kinect_v1(), {}), FormatError);
}

// Crash safety: a recording cut at every byte offset gives back exactly the frames (and
// segments) whose records lie wholly before the cut, and says it was cut.
#include <catch2/catch.hpp>

#include "core/error.h"
#include "record_bytes.h"
#include "recording/recording_format.h"
#include "sample_recordings.h"

using namespace puppet::formats;

TEST_CASE("a file cut at any byte keeps every complete frame before the cut") {
  // Small recordings: the test parses every prefix, so its cost grows with the square.
  std::vector<Recording> recs;
  recs.push_back(puppet::test::sample_recording(kinect_v1(), 12, 11));
  recs.push_back(puppet::test::sample_recording(kinect_v2(), 5, 12));
  recs.push_back(puppet::test::sample_recording(puppet::test::custom_joint_set(), 24, 13));
  for (const Recording& rec : recs) {
    INFO(rec.joints.name);
    const std::string bytes = encode_recording(rec);
    const auto spans = puppet::test::record_spans(bytes);
    REQUIRE(spans.front().type == 1);
    const std::size_t header_end = spans.front().end;
    for (std::size_t cut = 0; cut <= bytes.size(); ++cut) {
      INFO("cut at byte " << cut << " of " << bytes.size());
      const std::string_view prefix = std::string_view(bytes).substr(0, cut);
      if (cut < header_end) {
        CHECK_THROWS_AS(parse_recording(prefix, "cut.rec"), FormatError);
        continue;
      }
      // What lies wholly before the cut, counted from the layout alone.
      std::size_t frames = 0, segments = 0, first_incomplete = cut;
      for (const auto& span : spans) {
        if (span.end > cut) {
          first_incomplete = std::min(first_incomplete, span.start);
          continue;
        }
        frames += span.type == 2;
        segments += span.type == 3;
      }
      Recording back;
      REQUIRE_NOTHROW(back = parse_recording(prefix, "cut.rec"));
      REQUIRE(back.frames.size() == frames);
      REQUIRE(back.segments.size() == segments);
      for (std::size_t f = 0; f < frames; ++f) {
        REQUIRE(back.frames[f].time_s == rec.frames[f].time_s);
        REQUIRE(back.frames[f].position_mm == rec.frames[f].position_mm);
        REQUIRE(back.frames[f].state == rec.frames[f].state);
      }
      for (std::size_t s = 0; s < segments; ++s) {
        REQUIRE(back.segments[s].label == rec.segments[s].label);
      }
      REQUIRE(back.metadata == rec.metadata);
      if (cut == bytes.size()) {
        REQUIRE_FALSE(back.truncated);
      } else {
        REQUIRE(back.truncated);
        REQUIRE(back.truncated_at_byte == first_incomplete);
      }
    }
  }
}

#include <catch2/catch.hpp>

#include <stdexcept>

#include "core/error.h"
#include "recording/recording_csv.h"
#include "recording/recording_format.h"
#include "sample_recordings.h"
#include "test_paths.h"

using namespace puppet::formats;
using puppet::test::require_same;

namespace {

// A one-joint custom recording, small enough to write out by hand.
const char* const kTiny =
    "# puppet-recording-csv 1.0\n"
    "# joint-set custom tiny 1\n"
    "# joint 0 Root -1 0\n"
    "# metadata source hand%20made\n"
    "# segment 0 1 all\n"
    "time_s,Root.x_mm,Root.y_mm,Root.z_mm,Root.state\n"
    "0,1,2,3,2\n"
    "0.5,-1.25,0.1,2500,0\n";

FormatError error_of(const std::string& text) {
  try {
    parse_recording_csv(text, "x.csv");
  } catch (const FormatError& e) {
    return e;
  }
  FAIL("no FormatError for:\n" << text);
  throw;
}

// kTiny with line `line` (1-based) replaced.
std::string tiny_with(std::size_t line, const std::string& replacement) {
  std::string text = kTiny;
  std::size_t start = 0;
  for (std::size_t i = 1; i < line; ++i) start = text.find('\n', start) + 1;
  const std::size_t end = text.find('\n', start);
  return text.replace(start, end - start, replacement);
}

}  // namespace

TEST_CASE("CSV round trip is exact (bit for bit)") {
  for (const Recording& rec : puppet::test::sample_recordings()) {
    INFO(rec.joints.name);
    const std::string text = format_recording_csv(rec);
    const Recording back = parse_recording_csv(text, "mem.csv");
    require_same(rec, back);
    CHECK(format_recording_csv(back) == text);
  }
}

TEST_CASE("binary -> CSV -> binary gives the same bytes") {
  for (const Recording& rec : puppet::test::sample_recordings()) {
    const std::string bytes = encode_recording(rec);
    const std::string text = format_recording_csv(parse_recording(bytes, "a.rec"));
    CHECK(encode_recording(parse_recording_csv(text, "a.csv")) == bytes);
  }
}

TEST_CASE("CSV through a file") {
  const std::string dir = puppet::test::scratch_dir("recording_csv_file");
  const Recording rec = puppet::test::sample_recording(kinect_v1(), 8, 31);
  write_recording_csv(dir + "/a.csv", rec);
  require_same(rec, read_recording_csv(dir + "/a.csv"));
}

TEST_CASE("the CSV layout is the spec's") {
  const Recording tiny = parse_recording_csv(kTiny, "tiny.csv");
  CHECK(format_recording_csv(tiny) == kTiny);
  REQUIRE(tiny.frames.size() == 2);
  CHECK(tiny.frames[1].position_mm[0] == Vec3{-1.25, 0.1, 2500});
  CHECK(tiny.frames[1].state[0] == TrackingState::NotTracked);
  CHECK(tiny.metadata.at("source") == "hand made");
  const std::string v1 = format_recording_csv(puppet::test::sample_recording(kinect_v1(), 1, 1));
  CHECK(v1.find("# joint-set builtin kinect-v1\n") != std::string::npos);
  CHECK(
      v1.find("\ntime_s,HipCenter.x_mm,HipCenter.y_mm,HipCenter.z_mm,HipCenter.state,Spine.x_mm") !=
      std::string::npos);
}

TEST_CASE("CSV accepts CRLF, CR and blank lines") {
  std::string crlf;
  for (char c : std::string(kTiny)) {
    if (c == '\n')
      crlf += "\r\n";
    else
      crlf += c;
  }
  require_same(parse_recording_csv(crlf + "\r\n\r\n", "x"), parse_recording_csv(kTiny, "x"));
}

TEST_CASE("CSV versions: newer major refused naming both, newer minor skips unknown keywords") {
  const FormatError e = error_of(tiny_with(1, "# puppet-recording-csv 3.1"));
  CHECK(e.where().line == 1);
  CHECK(std::string(e.what()).find("3.1") != std::string::npos);
  CHECK(std::string(e.what()).find("1.0") != std::string::npos);
  const std::string future = tiny_with(1, "# puppet-recording-csv 1.2\n# colour blue");
  CHECK(parse_recording_csv(future, "x").frames.size() == 2);
  CHECK(error_of(tiny_with(1, "# puppet-recording-csv 1.0\n# colour blue")).where().line == 2);
}

TEST_CASE("malformed CSV is refused at its line") {
  struct Case {
    std::size_t line;
    std::string replacement;
    std::size_t error_line;
    const char* says;
  };
  const Case cases[] = {
      {1, "time_s,x", 1, "first line"},                     // missing format line
      {1, "# puppet-recording-csv one", 1, "not <major>"},  // bad version
      {2, "# joint-set custom tiny 2", 6, "declares 2"},    // joint count
      {2, "# joint-set builtin tiny", 2, "unknown built-in"},
      {2, "# joint-set", 2, "joint-set"},
      {3, "# joint 0 Root 0 0", 3, "parent"},
      {3, "# joint 0 Root -1 0 extra", 3, "expected '# joint"},
      {3, "# joint 0 Ro,ot -1 0", 3, "escaped"},
      {4, "# metadata source bad%2", 4, "escape"},
      {4, "# metadata source", 4, "metadata"},
      {4, "# segment 0 5 all", 4, "outside"},  // beyond the frames: reported at its line
      {5, "# segment 1 0 all", 5, "outside"},
      {5, "# segment x 1 all", 5, "integer"},
      {5, "# sgement 0 1 all", 5, "unknown header keyword"},
      {6, "time_s,Root.x_mm,Root.y_mm,Root.z_mm", 6, "header row has 4"},
      {6, "time_s,Root.x_mm,Root.y_mm,Root.w_mm,Root.state", 6, "header column 4"},
      {7, "0,1,2,3", 7, "columns"},
      {7, "0,1,2,3,2,", 7, "columns"},
      {7, "0,1.5abc,2,3,2", 7, "number"},
      {7, "0,nan,2,3,2", 7, "out of range"},
      {7, "0,1e300,2,3,2", 7, "out of range"},
      {7, "0,1,2,3,3", 7, "state"},
      {7, "0,1,2,3,tracked", 7, "integer"},
      {7, "0,1,2,3,", 7, "integer"},
      {8, "-1,1,2,3,2", 8, "backwards"},
      {8, "# late comment", 8, "among the frame rows"},
  };
  for (const Case& c : cases) {
    INFO("line " << c.line << " -> " << c.replacement);
    const FormatError e = error_of(tiny_with(c.line, c.replacement));
    CHECK(e.where().file == "x.csv");
    CHECK(e.where().line == c.error_line);
    CHECK(std::string(e.what()).find(c.says) != std::string::npos);
  }
}

TEST_CASE("CSV without its header row or joint set is refused") {
  CHECK(std::string(error_of("").what()).find("empty") != std::string::npos);
  CHECK(std::string(error_of("# puppet-recording-csv 1.0\n# joint-set builtin kinect-v1\n").what())
            .find("header row") != std::string::npos);
  CHECK(std::string(error_of("# puppet-recording-csv 1.0\ntime_s\n").what()).find("joint-set") !=
        std::string::npos);
  CHECK_THROWS_AS(parse_recording_csv("# puppet-recording-csv 1.0\n# joint-set builtin kinect-v1\n"
                                      "# joint-set builtin kinect-v1\n",
                                      "x"),
                  FormatError);
}

TEST_CASE("the CSV writer refuses what its reader refuses") {
  Recording rec = puppet::test::sample_recording(kinect_v1(), 3, 5);
  rec.frames[1].time_s = -1;
  CHECK_THROWS_AS(format_recording_csv(rec), std::invalid_argument);
}

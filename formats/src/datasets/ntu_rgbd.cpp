// NTU RGB+D .skeleton text files: a frame count; per frame a body count; per body an info
// line, a joint count (25) and 25 lines of 12 values (x y z in metres first, trackingState
// last). 30 fps; setup, camera, performer, replication and action in the file name.
#include <algorithm>
#include <array>
#include <climits>

#include "core/text.h"
#include "datasets/import_helpers.h"
#include "datasets/importers.h"
#include "model/joint_sets.h"

namespace puppet::formats::datasets {

namespace {

constexpr long long kJoints = 25;
constexpr int kFps = 30;
constexpr long long kMaxBodies = 6;  // Kinect v2 tracks at most six people

// NTU RGB+D action classes A001-A060 (the NTU RGB+D 60 list); A061-A120 are "action N".
constexpr std::array<const char*, 60> kActions = {"drink water",
                                                  "eat meal/snack",
                                                  "brushing teeth",
                                                  "brushing hair",
                                                  "drop",
                                                  "pickup",
                                                  "throw",
                                                  "sitting down",
                                                  "standing up (from sitting position)",
                                                  "clapping",
                                                  "reading",
                                                  "writing",
                                                  "tear up paper",
                                                  "wear jacket",
                                                  "take off jacket",
                                                  "wear a shoe",
                                                  "take off a shoe",
                                                  "wear on glasses",
                                                  "take off glasses",
                                                  "put on a hat/cap",
                                                  "take off a hat/cap",
                                                  "cheer up",
                                                  "hand waving",
                                                  "kicking something",
                                                  "reach into pocket",
                                                  "hopping (one foot jumping)",
                                                  "jump up",
                                                  "make a phone call/answer phone",
                                                  "playing with phone/tablet",
                                                  "typing on a keyboard",
                                                  "pointing to something with finger",
                                                  "taking a selfie",
                                                  "check time (from watch)",
                                                  "rub two hands together",
                                                  "nod head/bow",
                                                  "shake head",
                                                  "wipe face",
                                                  "salute",
                                                  "put the palms together",
                                                  "cross hands in front (say stop)",
                                                  "sneeze/cough",
                                                  "staggering",
                                                  "falling",
                                                  "touch head (headache)",
                                                  "touch chest (stomachache/heart pain)",
                                                  "touch back (backache)",
                                                  "touch neck (neckache)",
                                                  "nausea or vomiting condition",
                                                  "use a fan (with hand or paper)/feeling warm",
                                                  "punching/slapping other person",
                                                  "kicking other person",
                                                  "pushing other person",
                                                  "pat on back of other person",
                                                  "point finger at the other person",
                                                  "hugging other person",
                                                  "giving something to other person",
                                                  "touch other person's pocket",
                                                  "handshaking",
                                                  "walking towards each other",
                                                  "walking apart from each other"};

struct Body {
  long long id = 0;
  std::vector<Vec3> position_mm;
  std::vector<TrackingState> state;
};

// Walks the rows in order; running out of them is the file ending before its counts say.
class Cursor {
 public:
  Cursor(const std::string& path, std::vector<Row> rows) : path_(path), rows_(std::move(rows)) {}
  const Row& next(const std::string& expected) {
    if (i_ >= rows_.size()) {
      std::size_t last = rows_.empty() ? 1 : rows_.back().line;
      throw FormatError(at(path_, last), "file ends early: expected " + expected);
    }
    return rows_[i_++];
  }
  long long count(const std::string& expected, long long min, long long max) {
    const Row& row = next(expected);
    expect_fields(path_, row, 1, expected.c_str());
    return parse_integer(row.fields[0], at(path_, row.line), expected.c_str(), min, max);
  }
  std::size_t remaining() const { return rows_.size() - i_; }
  const Row* peek() const { return i_ < rows_.size() ? &rows_[i_] : nullptr; }

 private:
  const std::string& path_;
  std::vector<Row> rows_;
  std::size_t i_ = 0;
};

Body read_body(const std::string& path, Cursor& in, const std::string& where) {
  Body body;
  const Row& info = in.next("the body info line of " + where);
  expect_fields(path, info, 10, "body info");
  body.id = parse_integer(info.fields[0], at(path, info.line), "a body id", 0, LLONG_MAX);
  for (std::size_t i = 1; i < 10; ++i) {
    parse_number(info.fields[i], at(path, info.line), "a body info value");
  }
  in.count("the joint count (25) of " + where, kJoints, kJoints);
  body.position_mm.resize(kJoints);
  body.state.resize(kJoints);
  for (std::size_t j = 0; j < body.state.size(); ++j) {
    const Row& row = in.next("joint " + std::to_string(j) + " of " + where);
    expect_fields(path, row, 12, "joint");
    body.position_mm[j] = metres_at(path, row, 0);
    for (std::size_t i = 3; i < 11; ++i) {
      parse_number(row.fields[i], at(path, row.line), "a joint value");
    }
    body.state[j] = state_at(path, row, 11);
  }
  return body;
}

void label_from_name(Recording& r, const std::string& path) {
  auto n = name_labels(r, path, {"S#C#P#R#A#.skeleton"}, "SsssCcccPpppRrrrAaaa.skeleton");
  if (!n) return;
  const long long action = (*n)[4];
  r.metadata["ntu_setup"] = std::to_string((*n)[0]);
  r.metadata["ntu_camera"] = std::to_string((*n)[1]);
  label_clip(r, class_name(kActions, action, "action " + std::to_string(action)), action, (*n)[2],
             (*n)[3]);
}

}  // namespace

Recording read_ntu_rgbd(const std::string& path, std::string_view content, int body_index) {
  Recording r = start_recording(kinect_v2(), Dataset::NtuRgbd, path, kFps);
  Cursor in(path, table_rows(content, '\0'));
  // Every frame takes at least one line, so a count beyond the lines is damage; checking
  // it first keeps a huge count from reserving memory.
  long long frames = in.count("the frame count", 0, LLONG_MAX);
  if (frames > static_cast<long long>(in.remaining())) {
    throw FormatError(at(path, 1), "frame count " + std::to_string(frames) + " exceeds the " +
                                       std::to_string(in.remaining()) + " lines that follow");
  }
  std::vector<std::vector<Body>> bodies(static_cast<std::size_t>(frames));
  std::vector<long long> ids;  // in the order they first appear
  for (std::size_t f = 0; f < bodies.size(); ++f) {
    std::string where = "frame " + std::to_string(f + 1) + " of " + std::to_string(frames);
    long long count = in.count("the body count of " + where, 0, kMaxBodies);
    for (long long b = 0; b < count; ++b) {
      bodies[f].push_back(read_body(path, in, "body " + std::to_string(b + 1) + " in " + where));
      long long id = bodies[f].back().id;
      if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
    }
  }
  if (const Row* extra = in.peek()) {
    throw FormatError(at(path, extra->line),
                      "extra lines after the last of " + std::to_string(frames) + " frames");
  }
  if (body_index < 0 || (body_index > 0 && static_cast<std::size_t>(body_index) >= ids.size())) {
    throw FormatError(Location::whole(path), "body index " + std::to_string(body_index) +
                                                 " requested, the file has " +
                                                 std::to_string(ids.size()) + " bodies");
  }
  const bool any = !ids.empty();
  const long long wanted = any ? ids[static_cast<std::size_t>(body_index)] : 0;
  for (std::size_t f = 0; f < bodies.size(); ++f) {
    UserFrame frame = untracked_frame(kJoints, static_cast<double>(f) / kFps);
    for (const Body& b : bodies[f]) {
      if (!any || b.id != wanted) continue;
      frame.position_mm = b.position_mm;
      frame.state = b.state;
      break;
    }
    r.frames.push_back(std::move(frame));
  }
  r.metadata["ntu_bodies"] = std::to_string(ids.size());
  if (any) r.metadata["ntu_body_id"] = std::to_string(wanted);
  label_from_name(r, path);
  return finish(std::move(r), path);
}

}  // namespace puppet::formats::datasets

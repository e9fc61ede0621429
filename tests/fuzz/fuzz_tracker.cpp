// The tracker file (runtime/src/tracker/, models/TRACKER-FORMAT.md) and the tracker on what
// opens. Two readings of each input, as fuzz_model.cpp does for the model file:
//   1. the bytes as a tracker file: the runtime must refuse them cleanly or open them;
//   2. the bytes as edits to a small valid forest (tests/runtime/tracker/tracker_fixtures.h):
//      pairs of a 16-bit position and a byte to xor there, then the checksum made valid again,
//      so the damage reaches the checks after the CRC.
// A tracker that opens is run on a workspace of exactly the size asked, on small scenes: a
// person whose background the source removed (twice, so the skeleton step has a previous
// frame), the same person as raw 11-bit values through the file's own depth table, and an
// empty scene. A file that opens but whose records lead a frame astray is a sanitizer report
// here; anything but PUPPET_OK from a step on a valid image aborts.
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "puppet/tracker.h"
#include "tiny_model.h"
#include "tracker_fixtures.h"
#include "xor_edits.h"

namespace {

using puppet::test::ModelBytes;
namespace fixtures = puppet::test::tracker;

void require(bool ok) {
  if (!ok) std::abort();
}

struct Scenes {
  fixtures::Scene person, nobody;
  std::vector<std::uint16_t> raw;  // the person as raw values, 2047 (no reading) around it
  Scenes() {
    person.box(140, 60, 180, 200, 2000);
    person.box(120, 80, 139, 90, 1800);  // an arm toward the sensor
    raw.assign(person.mm.size(), 2047);
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (person.mm[i] != 0) raw[i] = static_cast<std::uint16_t>(900 + person.mm[i] / 100);
    }
  }
};

void step(puppet_tracker* tracker, const puppet_depth_image& image, std::uint32_t sample_pixels) {
  puppet_user_frame user{};
  require(puppet_tracker_step(tracker, &image, &user) == PUPPET_OK);
  puppet_tracker_trace trace{};
  require(puppet_tracker_trace_get(tracker, &trace) == PUPPET_OK);
  require(trace.person_pixels <= fixtures::kWidth * fixtures::kHeight);
  require(trace.sampled_pixels <= trace.person_pixels && trace.sampled_pixels <= sample_pixels);
  for (std::uint32_t i = 0; i < trace.sampled_pixels; ++i) {
    require(trace.sample_pixel[i] < fixtures::kWidth * fixtures::kHeight);
  }
  require(user.user_present <= 1);
}

void run(const ModelBytes& file) {
  puppet_tracker_info info;
  const puppet_status status = puppet_tracker_check(file.data(), file.size(), &info);
  require(info.message[0] != '\0');
  if (status != PUPPET_OK) {
    require(status >= PUPPET_ERROR_NULL_ARGUMENT && status <= PUPPET_ERROR_BAD_ARGUMENT);
    return;
  }
  size_t bytes = 0;
  require(puppet_tracker_workspace_size(file.data(), file.size(), &bytes) == PUPPET_OK);
  require(bytes == info.workspace_bytes);
  ModelBytes workspace(bytes);
  puppet_tracker* tracker = nullptr;
  require(puppet_tracker_init(workspace.data(), workspace.size(), file.data(), file.size(),
                              &tracker) == PUPPET_OK);
  static const Scenes scenes;
  const puppet_depth_image removed = scenes.person.image(PUPPET_DEPTH_BACKGROUND_REMOVED);
  step(tracker, removed, info.sample_pixels);
  step(tracker, removed, info.sample_pixels);
  step(tracker,
       fixtures::depth_image(scenes.raw.data(), fixtures::kWidth, fixtures::kHeight,
                             PUPPET_DEPTH_RAW11, PUPPET_DEPTH_BACKGROUND_REMOVED),
       info.sample_pixels);
  step(tracker, scenes.nobody.image(), info.sample_pixels);
  require(puppet_tracker_reset(tracker) == PUPPET_OK);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The runtime needs 8-byte aligned bytes; libFuzzer's buffer has no promise.
  run(ModelBytes(data, size));

  // Two trees of four levels, three votes a leaf: small, so edits often land in the forest.
  static const ModelBytes base = fixtures::bytes_of(fixtures::random_forest(2, 4, 3, 400, 5));
  run(puppet::fuzz::xor_edited(base, data, size));
  return 0;
}

// The model loader (runtime/src/model/open_model.h) and an instance on whatever opens. Two
// readings of each input, so the fuzzer reaches every check without a seed corpus:
//   1. the bytes as a model file: the loader must refuse them cleanly or open them;
//   2. the bytes as edits to the tiny model (tests/runtime/model/tiny_model.h): pairs of a
//      16-bit position and a byte to xor there, then the checksum made valid again, so the
//      damage gets past the CRC to the section checks.
// A model that opens is run: init on a workspace of exactly the size asked, and frames of a
// standing user, of garbage, and without a user. Anything but a clean status aborts.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "puppet/puppet.h"
#include "tiny_model.h"
#include "xor_edits.h"

namespace {

void require(bool ok) {
  if (!ok) std::abort();
}

void run(const puppet::test::ModelBytes& model, const std::uint8_t* data, std::size_t size) {
  puppet_model_info info;
  const puppet_status status = puppet_model_check(model.data(), model.size(), &info);
  require(info.message[0] != '\0');
  if (status != PUPPET_OK) {
    require(status <= PUPPET_ERROR_BAD_ARGUMENT);
    return;
  }
  size_t bytes = 0;
  require(puppet_workspace_size(model.data(), model.size(), &bytes) == PUPPET_OK);
  puppet::test::ModelBytes workspace(bytes);
  puppet_instance* instance = nullptr;
  require(puppet_instance_init(workspace.data(), workspace.size(), model.data(), model.size(),
                               &instance) == PUPPET_OK);
  std::vector<std::int32_t> rotations(4 * std::size_t{info.character_joints});
  puppet_character_pose pose{};
  pose.rotations_q30 = rotations.data();
  pose.joint_capacity = info.character_joints;
  // Frames made of the input's bytes (garbage), then the user leaving.
  for (int f = 0; f < 3; ++f) {
    puppet_user_frame frame{};
    const std::size_t n = size < sizeof frame ? size : sizeof frame;
    if (n) std::memcpy(&frame, data, n);
    frame.user_present = static_cast<std::uint8_t>(f != 2);
    require(puppet_step(instance, &frame, &pose) == PUPPET_OK);
  }
  require(puppet_reset(instance) == PUPPET_OK);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The loader needs 8-byte aligned bytes; libFuzzer's buffer has no promise.
  run(puppet::test::ModelBytes(data, size), data, size);

  static const puppet::test::ModelBytes tiny = puppet::test::tiny_model();
  run(puppet::fuzz::xor_edited(tiny, data, size), data, size);
  return 0;
}

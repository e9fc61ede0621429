// An app that links the installed runtime: checks a model file, lays an instance out on a
// workspace of the size the model asks, and steps one frame without a user. Prints the
// model's summary line; exit 0 when every call succeeded.
#include <puppet/puppet.hpp>

#include <algorithm>
#include <cstdio>
#include <vector>

int main(int argc, char** argv) {
  std::printf("puppet runtime %s\n", puppet_version_string());
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer MODEL\n");
    return 2;
  }
  std::FILE* f = std::fopen(argv[1], "rb");
  if (f == nullptr) {
    std::fprintf(stderr, "consumer: cannot open %s\n", argv[1]);
    return 1;
  }
  std::vector<unsigned long long> words;  // 8-byte aligned, as the runtime requires
  std::vector<unsigned char> bytes;
  for (int c; (c = std::fgetc(f)) != EOF;) bytes.push_back(static_cast<unsigned char>(c));
  std::fclose(f);
  words.resize((bytes.size() + 7) / 8);
  std::copy(bytes.begin(), bytes.end(), reinterpret_cast<unsigned char*>(words.data()));

  const puppet::Model model(words.data(), bytes.size());
  if (!model.ok()) {
    std::fprintf(stderr, "consumer: %s: %s\n", argv[1], model.info().message);
    return 1;
  }
  std::vector<unsigned long long> workspace((model.workspace_bytes() + 7) / 8);
  puppet::Instance character;
  if (character.init(workspace.data(), model.workspace_bytes(), model) != PUPPET_OK) return 1;
  std::vector<int32_t> rotations(4 * model.info().character_joints);
  puppet_character_pose pose{};
  pose.rotations_q30 = rotations.data();
  pose.joint_capacity = model.info().character_joints;
  const puppet_user_frame nobody{};
  if (character.step(nobody, &pose) != PUPPET_OK) return 1;
  std::printf("%s: %u joints, %u classes, workspace %u bytes; one step: class %d\n", argv[1],
              model.info().character_joints, model.info().classes, model.info().workspace_bytes,
              pose.class_index);
  return 0;
}

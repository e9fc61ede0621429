// Test-side glTF builder: assembles small glTF documents (JSON via nlohmann, one binary
// buffer) so tests can state exactly which keys, interpolations and defects a file has.
// Also the shared helpers of the gltf tests (a small rig and clip, forward kinematics).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/motion.h"

namespace puppet::test {

class GltfFixture {
 public:
  GltfFixture();

  nlohmann::json doc;              // edit freely before writing
  std::vector<unsigned char> bin;  // the one buffer

  int add_node(const std::string& name, std::vector<double> translation = {},
               std::vector<double> rotation_xyzw = {}, std::vector<int> children = {});
  // Float data in its own bufferView; type "SCALAR", "VEC3", "VEC4", "MAT4".
  int add_accessor(const std::vector<float>& values, const std::string& type);
  void add_skin(const std::vector<int>& joints);
  int add_animation(const std::string& name);  // "" leaves it unnamed
  void add_channel(int animation, int node, const std::string& path, int input, int output,
                   const std::string& interpolation = "LINEAR");

  std::string gltf_text() const;  // buffer embedded as a base64 data URI
  std::string glb_bytes() const;
};

std::string base64(const std::vector<unsigned char>& bytes);
void write_bytes(const std::string& path, const std::string& bytes);

// A 4-joint rig (root with a non-trivial rest rotation, a spine, a head, a tail) and a
// moving clip for it: root trajectory plus rotations on every joint.
formats::Skeleton small_skeleton();
formats::Motion small_clip(const formats::Skeleton& skeleton, std::size_t frames, double fps);

// World positions (mm) of every joint at one frame of a clip.
std::vector<formats::Vec3> world_positions(const formats::Skeleton& skeleton,
                                           const formats::Motion& clip, std::size_t frame);

}  // namespace puppet::test

// Packs the writer's arrays into the model's single buffer: one bufferView per accessor,
// each 4-byte aligned, tightly packed (so no byteStride is needed).
#pragma once

#include <cstdint>
#include <vector>

#include <tiny_gltf.h>

namespace puppet::formats::gltf_detail {

class BufferBuilder {
 public:
  explicit BufferBuilder(tinygltf::Model& model);  // appends buffers[0] for this builder

  // `type` is TINYGLTF_TYPE_*; `target` 0 or TINYGLTF_TARGET_*; with `bounds` the
  // accessor gets min/max (required for POSITION and animation inputs).
  int add_floats(const std::vector<float>& values, int type, int target, bool bounds);
  int add_u16(const std::vector<std::uint16_t>& values, int type, int target);
  int add_u32(const std::vector<std::uint32_t>& values, int type, int target);

 private:
  int add(const std::vector<unsigned char>& bytes, std::size_t count, int component_type, int type,
          int target);
  tinygltf::Model& model_;
  int buffer_;
};

}  // namespace puppet::formats::gltf_detail

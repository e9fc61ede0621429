// The GLB container (12-byte header, then 8-byte-headed chunks: JSON first, BIN optional),
// checked completely before tinygltf parses it, so every cut or overlong length is reported
// at its byte offset instead of being trusted.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace puppet::formats::gltf_detail {

struct GlbLayout {
  std::size_t json_offset = 0, json_length = 0;
  bool has_bin = false;
  std::size_t bin_offset = 0, bin_length = 0;  // data bytes, after the chunk header
};

bool looks_like_glb(std::string_view bytes);  // starts with the magic "glTF"
GlbLayout check_glb(const std::string& path, std::string_view bytes);

}  // namespace puppet::formats::gltf_detail

// A glTF file parsed by tinygltf, plus what error messages need to point into it. Internal
// to the gltf folder: the rest of puppet sees only gltf.h.
#pragma once

#include <cstddef>
#include <string>

#include <tiny_gltf.h>

namespace puppet::formats::gltf_detail {

struct GltfDocument {
  std::string path;
  tinygltf::Model model;
  bool binary = false;
  std::size_t bin_chunk_offset = 0;  // file offset of the GLB BIN chunk's first data byte

  // "file: <json_path>: reason".
  [[noreturn]] void fail(const std::string& json_path, const std::string& reason) const;
  // Data at `offset` within buffers[buffer]: a file byte offset when that buffer is the GLB's
  // BIN chunk, otherwise the JSON path and the offset inside the buffer.
  [[noreturn]] void fail_in_buffer(int buffer, std::size_t offset, const std::string& json_path,
                                   const std::string& reason) const;
};

// Reads and parses the file. A GLB container is checked here, byte by byte, before tinygltf
// sees it; images are not decoded; external buffers must be regular files.
GltfDocument load_gltf_document(const std::string& path);

// "name[index]" for messages.
std::string element(const char* array, std::size_t index);

}  // namespace puppet::formats::gltf_detail

#include "gltf/gltf_document.h"

#include <filesystem>
#include <fstream>
#include <limits>
#include <system_error>

#include "core/error.h"
#include "core/files.h"
#include "gltf/gltf_glb.h"

namespace puppet::formats::gltf_detail {

namespace {

// Filesystem access tinygltf gets: plain paths (the library's default expands them with
// wordexp), regular files only, nothing written.
bool file_exists(const std::string& path, void*) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

std::string expand_path(const std::string& path, void*) {
  return path;
}

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                     void*) {
  if (!file_exists(path, nullptr)) {
    if (err) *err += "external file '" + path + "' is not a readable regular file\n";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  out->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) {
    if (err) *err += "cannot read external file '" + path + "'\n";
    return false;
  }
  return true;
}

bool refuse_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "the reader writes no files\n";
  return false;
}

// Images are not puppet's business: keep them undecoded (and unread by stb).
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                const unsigned char*, int, void*) {
  return true;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  for (char& c : s) {
    if (c == '\n') c = ';';
  }
  return s;
}

}  // namespace

std::string element(const char* array, std::size_t index) {
  return std::string(array) + "[" + std::to_string(index) + "]";
}

void GltfDocument::fail(const std::string& json_path, const std::string& reason) const {
  throw FormatError(Location::whole(path), json_path + ": " + reason);
}

void GltfDocument::fail_in_buffer(int buffer, std::size_t offset, const std::string& json_path,
                                  const std::string& reason) const {
  if (binary && buffer == 0 && !model.buffers.empty() && model.buffers[0].uri.empty()) {
    throw FormatError(Location::at_byte(path, bin_chunk_offset + offset),
                      json_path + ": " + reason);
  }
  fail(json_path, reason + " (byte " + std::to_string(offset) + " of " +
                      element("buffers", static_cast<std::size_t>(buffer)) + ")");
}

GltfDocument load_gltf_document(const std::string& path) {
  GltfDocument doc;
  doc.path = path;
  std::string bytes = read_file(path);
  if (bytes.size() > std::numeric_limits<unsigned int>::max()) {
    throw FormatError(Location::whole(path), "file larger than 4 GiB");
  }

  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&skip_image, nullptr);
  loader.SetFsCallbacks({&file_exists, &expand_path, &read_whole_file, &refuse_write, nullptr});
  std::string base_dir = std::filesystem::path(path).parent_path().string();
  std::string err, warn;
  bool ok = false;
  try {
    if (extension_of(path) == "glb" || looks_like_glb(bytes)) {
      GlbLayout layout = check_glb(path, bytes);
      doc.binary = true;
      doc.bin_chunk_offset = layout.bin_offset;
      ok = loader.LoadBinaryFromMemory(&doc.model, &err, &warn,
                                       reinterpret_cast<const unsigned char*>(bytes.data()),
                                       static_cast<unsigned int>(bytes.size()), base_dir);
    } else {
      if (bytes.empty()) throw FormatError(Location::whole(path), "empty file");
      ok = loader.LoadASCIIFromString(&doc.model, &err, &warn, bytes.data(),
                                      static_cast<unsigned int>(bytes.size()), base_dir);
    }
  } catch (const FormatError&) {
    throw;
  } catch (const std::exception& e) {
    // tinygltf reports most problems in `err`, but a few (vector::at on an empty buffer,
    // allocation failure) escape as exceptions.
    throw FormatError(Location::whole(path), std::string("invalid glTF: ") + e.what());
  }
  if (!ok) {
    throw FormatError(
        Location::whole(path),
        "invalid glTF: " + (err.empty() ? std::string("rejected by the parser") : trimmed(err)));
  }
  return doc;
}

}  // namespace puppet::formats::gltf_detail

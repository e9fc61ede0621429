#include "gltf/gltf_buffer_builder.h"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <type_traits>

#include "gltf/gltf_accessors.h"

namespace puppet::formats::gltf_detail {

namespace {

std::size_t components(int type) {
  return static_cast<std::size_t>(component_count(type));
}

// glTF buffers are little-endian whatever the host.
template <typename T>
std::vector<unsigned char> little_endian(const std::vector<T>& values) {
  std::vector<unsigned char> out;
  out.reserve(values.size() * sizeof(T));
  for (const T& v : values) {
    std::uint32_t bits = 0;
    if constexpr (std::is_same_v<T, float>) {
      std::memcpy(&bits, &v, sizeof v);
    } else {
      bits = v;
    }
    for (std::size_t b = 0; b < sizeof(T); ++b)
      out.push_back(static_cast<unsigned char>(bits >> (8 * b)));
  }
  return out;
}

}  // namespace

BufferBuilder::BufferBuilder(tinygltf::Model& model)
    : model_(model), buffer_(static_cast<int>(model.buffers.size())) {
  model_.buffers.emplace_back();
}

int BufferBuilder::add(const std::vector<unsigned char>& bytes, std::size_t count,
                       int component_type, int type, int target) {
  std::vector<unsigned char>& data = model_.buffers[static_cast<std::size_t>(buffer_)].data;
  data.resize((data.size() + 3) / 4 * 4, 0);
  tinygltf::BufferView view;
  view.buffer = buffer_;
  view.byteOffset = data.size();
  view.byteLength = bytes.size();
  view.target = target;
  data.insert(data.end(), bytes.begin(), bytes.end());
  model_.bufferViews.push_back(view);

  tinygltf::Accessor accessor;
  accessor.bufferView = static_cast<int>(model_.bufferViews.size()) - 1;
  accessor.byteOffset = 0;
  accessor.componentType = component_type;
  accessor.count = count;
  accessor.type = type;
  model_.accessors.push_back(accessor);
  return static_cast<int>(model_.accessors.size()) - 1;
}

int BufferBuilder::add_floats(const std::vector<float>& values, int type, int target, bool bounds) {
  const std::size_t n = components(type);
  int index =
      add(little_endian(values), values.size() / n, TINYGLTF_COMPONENT_TYPE_FLOAT, type, target);
  if (bounds && !values.empty()) {
    tinygltf::Accessor& a = model_.accessors.back();
    // Each component starts from its own first value (the glTF validator caught every
    // component starting from the first x: a y or z minimum that no vertex has).
    a.minValues.assign(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(n));
    a.maxValues = a.minValues;
    for (std::size_t i = n; i < values.size(); ++i) {
      a.minValues[i % n] = std::min<double>(a.minValues[i % n], values[i]);
      a.maxValues[i % n] = std::max<double>(a.maxValues[i % n], values[i]);
    }
  }
  return index;
}

int BufferBuilder::add_u16(const std::vector<std::uint16_t>& values, int type, int target) {
  return add(little_endian(values), values.size() / components(type),
             TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, type, target);
}

int BufferBuilder::add_u32(const std::vector<std::uint32_t>& values, int type, int target) {
  return add(little_endian(values), values.size() / components(type),
             TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, type, target);
}

}  // namespace puppet::formats::gltf_detail

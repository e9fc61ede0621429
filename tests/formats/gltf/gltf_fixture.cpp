#include "gltf_fixture.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace puppet::test {

using json = nlohmann::json;

GltfFixture::GltfFixture() {
  doc = {{"asset", {{"version", "2.0"}}},
         {"scene", 0},
         {"scenes", json::array({json{{"nodes", json::array({0})}}})},
         {"nodes", json::array()},
         {"accessors", json::array()},
         {"bufferViews", json::array()},
         {"buffers", json::array()}};
}

int GltfFixture::add_node(const std::string& name, std::vector<double> translation,
                          std::vector<double> rotation, std::vector<int> children) {
  nlohmann::json node{{"name", name}};
  if (!translation.empty()) node["translation"] = translation;
  if (!rotation.empty()) node["rotation"] = rotation;
  if (!children.empty()) node["children"] = children;
  doc["nodes"].push_back(node);
  return static_cast<int>(doc["nodes"].size()) - 1;
}

int GltfFixture::add_accessor(const std::vector<float>& values, const std::string& type) {
  std::size_t per = type == "SCALAR" ? 1 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16;
  std::size_t offset = bin.size();
  bin.resize(offset + values.size() * 4);
  std::memcpy(bin.data() + offset, values.data(), values.size() * 4);  // test hosts are LE
  doc["bufferViews"].push_back(
      {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * 4}});
  nlohmann::json acc{{"bufferView", doc["bufferViews"].size() - 1},
                     {"componentType", 5126},
                     {"count", values.size() / per},
                     {"type", type}};
  if (type == "SCALAR") {
    acc["min"] = {values.front()};
    acc["max"] = {values.back()};
  }
  doc["accessors"].push_back(acc);
  return static_cast<int>(doc["accessors"].size()) - 1;
}

void GltfFixture::add_skin(const std::vector<int>& joints) {
  doc["skins"].push_back({{"joints", joints}});
}

int GltfFixture::add_animation(const std::string& name) {
  nlohmann::json anim{{"channels", json::array()}, {"samplers", json::array()}};
  if (!name.empty()) anim["name"] = name;
  doc["animations"].push_back(anim);
  return static_cast<int>(doc["animations"].size()) - 1;
}

void GltfFixture::add_channel(int animation, int node, const std::string& path, int input,
                              int output, const std::string& interpolation) {
  nlohmann::json& anim = doc["animations"][static_cast<std::size_t>(animation)];
  anim["samplers"].push_back(
      {{"input", input}, {"output", output}, {"interpolation", interpolation}});
  anim["channels"].push_back(
      {{"sampler", anim["samplers"].size() - 1}, {"target", {{"node", node}, {"path", path}}}});
}

std::string base64(const std::vector<unsigned char>& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    unsigned v = static_cast<unsigned>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) v |= bytes[i + 2];
    out += digits[(v >> 18) & 63];
    out += digits[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? digits[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? digits[v & 63] : '=';
  }
  return out;
}

std::string GltfFixture::gltf_text() const {
  nlohmann::json out = doc;
  out["buffers"] = json::array({{{"byteLength", bin.size()},
                                 {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
  if (bin.empty()) out.erase("buffers");
  return out.dump(1);
}

std::string GltfFixture::glb_bytes() const {
  nlohmann::json out = doc;
  out["buffers"] = json::array({{{"byteLength", bin.size()}}});
  if (bin.empty()) out.erase("buffers");
  std::string text = out.dump();
  while (text.size() % 4) text += ' ';
  std::string data(bin.begin(), bin.end());
  while (data.size() % 4) data += '\0';
  auto u32 = [](std::uint32_t v) {
    std::string s(4, '\0');
    for (int i = 0; i < 4; ++i) s[static_cast<std::size_t>(i)] = static_cast<char>(v >> (8 * i));
    return s;
  };
  std::string body = u32(static_cast<std::uint32_t>(text.size())) + u32(0x4E4F534A) + text;
  if (!data.empty()) body += u32(static_cast<std::uint32_t>(data.size())) + u32(0x004E4942) + data;
  return "glTF" + u32(2) + u32(static_cast<std::uint32_t>(12 + body.size())) + body;
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path);
}

formats::Skeleton small_skeleton() {
  using namespace formats;
  Skeleton s;
  s.name = "critter";
  s.joints = {
      {"hips", -1, {10, 400, -5}, axis_angle({0, 1, 0}, 0.3), false},
      {"spine", 0, {0, 150, 20}, axis_angle({1, 0, 0}, -0.2), false},
      {"head", 1, {0, 120, 60}, {}, false},
      {"tail", 0, {0, 30, -180}, axis_angle({0, 0, 1}, 0.5), false},
  };
  return s;
}

formats::Motion small_clip(const formats::Skeleton& skeleton, std::size_t frames, double fps) {
  using namespace formats;
  Motion m = Motion::rest_pose(skeleton, frames, fps);
  m.name = "wiggle";
  for (std::size_t f = 0; f < frames; ++f) {
    double t = static_cast<double>(f) / fps;
    m.translation(f, 0) = skeleton.joints[0].offset + Vec3{300 * t, 20 * std::sin(6 * t), 150 * t};
    for (std::size_t j = 0; j < skeleton.size(); ++j) {
      Vec3 axis = j % 2 ? Vec3{1, 0, 0} : Vec3{0, 0.6, 0.8};
      m.rotation(f, j) = skeleton.joints[j].rest_rotation *
                         axis_angle(axis, 0.7 * std::sin(2 * t + static_cast<double>(j)));
    }
  }
  return m;
}

std::vector<formats::Vec3> world_positions(const formats::Skeleton& skeleton,
                                           const formats::Motion& clip, std::size_t frame) {
  using namespace formats;
  std::vector<Vec3> pos(skeleton.size());
  std::vector<Quat> rot(skeleton.size());
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    int p = skeleton.joints[j].parent;
    const Quat& q = clip.rotation(frame, j);
    const Vec3& t = clip.translation(frame, j);
    if (p < 0) {
      rot[j] = q;
      pos[j] = t;
    } else {
      rot[j] = rot[static_cast<std::size_t>(p)] * q;
      pos[j] = pos[static_cast<std::size_t>(p)] + rotate(rot[static_cast<std::size_t>(p)], t);
    }
  }
  return pos;
}

}  // namespace puppet::test

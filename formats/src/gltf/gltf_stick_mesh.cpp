#include "gltf/gltf_stick_mesh.h"

#include <cmath>

namespace puppet::formats::gltf_detail {

namespace {

constexpr double kHalfWidth = 0.06;  // of the bone's length

// A box from `a` to `b` with half-width w; (u, v, d) right-handed, d along the bone.
void add_box(StickMesh& mesh, const Vec3& a, const Vec3& b, double w, std::uint16_t joint) {
  Vec3 d = b - a;
  d = d * (1 / norm(d));
  Vec3 helper{1, 0, 0};
  if (std::fabs(d.y) < std::fabs(d[0]) && std::fabs(d.y) <= std::fabs(d.z)) helper = {0, 1, 0};
  if (std::fabs(d.z) < std::fabs(d[0]) && std::fabs(d.z) < std::fabs(d.y)) helper = {0, 0, 1};
  Vec3 u = cross(helper, d);
  u = u * (w / norm(u));
  Vec3 v = cross(d, u);  // |v| = w, u x v along d
  const Vec3 ring[4] = {u, v, -u, -v};
  const std::uint32_t base = static_cast<std::uint32_t>(mesh.positions.size() / 3);
  for (const Vec3& end : {a, b}) {
    for (const Vec3& r : ring) {
      Vec3 p = end + r;
      mesh.positions.insert(mesh.positions.end(), {static_cast<float>(p.x), static_cast<float>(p.y),
                                                   static_cast<float>(p.z)});
      mesh.joints.insert(mesh.joints.end(), {joint, 0, 0, 0});
      mesh.weights.insert(mesh.weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
    }
  }
  auto vtx = [base](std::uint32_t end, std::uint32_t k) { return base + end * 4 + k % 4; };
  for (std::uint32_t k = 0; k < 4; ++k) {  // sides
    mesh.indices.insert(mesh.indices.end(), {vtx(0, k), vtx(0, k + 1), vtx(1, k + 1)});
    mesh.indices.insert(mesh.indices.end(), {vtx(0, k), vtx(1, k + 1), vtx(1, k)});
  }
  mesh.indices.insert(mesh.indices.end(),
                      {vtx(0, 0), vtx(0, 2), vtx(0, 1), vtx(0, 0), vtx(0, 3), vtx(0, 2)});
  mesh.indices.insert(mesh.indices.end(),
                      {vtx(1, 0), vtx(1, 1), vtx(1, 2), vtx(1, 0), vtx(1, 2), vtx(1, 3)});
}

}  // namespace

StickMesh make_stick_mesh(const std::vector<Vec3>& world, const std::vector<int>& parent) {
  StickMesh mesh;
  for (std::size_t j = 0; j < world.size(); ++j) {
    if (parent[j] < 0) continue;
    const Vec3& from = world[static_cast<std::size_t>(parent[j])];
    double length = norm(world[j] - from);
    if (length > 1e-9) {
      add_box(mesh, from, world[j], kHalfWidth * length, static_cast<std::uint16_t>(parent[j]));
    }
  }
  if (mesh.indices.empty()) {
    const Vec3 half{0, 0.05, 0};
    add_box(mesh, world[0] - half, world[0] + half, 0.05, 0);
  }
  return mesh;
}

}  // namespace puppet::formats::gltf_detail

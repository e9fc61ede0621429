#include "gltf/gltf_nodes.h"

#include <algorithm>
#include <cmath>

namespace puppet::formats::gltf_detail {

namespace {

constexpr double kMaxTranslation = 1e9;  // file units

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

double uniform_scale(const GltfDocument& doc, const std::string& at, double sx, double sy,
                     double sz) {
  double lo = std::min({sx, sy, sz}), hi = std::max({sx, sy, sz});
  if (!(lo > 1e-9)) doc.fail(at, "zero, negative or mirroring scale is not supported");
  if (hi - lo > kUniformScaleTolerance * hi) {
    doc.fail(at, "non-uniform scale (" + std::to_string(sx) + ", " + std::to_string(sy) + ", " +
                     std::to_string(sz) + ") is not supported: joints are rigid");
  }
  if (hi > 1e6 || lo < 1e-6) doc.fail(at, "scale out of range");
  return (sx + sy + sz) / 3;
}

NodeRest from_matrix_node(const GltfDocument& doc, const std::string& at,
                          const std::vector<double>& m) {
  // Column-major: element (row r, column c) is m[c * 4 + r].
  auto e = [&m](int r, int c) { return m[static_cast<std::size_t>(c * 4 + r)]; };
  if (std::fabs(e(3, 0)) > 1e-9 || std::fabs(e(3, 1)) > 1e-9 || std::fabs(e(3, 2)) > 1e-9 ||
      std::fabs(e(3, 3) - 1) > 1e-9) {
    doc.fail(at, "matrix is not an affine transform");
  }
  double s[3];
  for (int c = 0; c < 3; ++c)
    s[c] = std::sqrt(e(0, c) * e(0, c) + e(1, c) * e(1, c) + e(2, c) * e(2, c));
  NodeRest rest;
  rest.scale = uniform_scale(doc, at, s[0], s[1], s[2]);
  Mat3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i][j] = e(i, j) / rest.scale;
  }
  double det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
               r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
               r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) {
      double d = r[0][i] * r[0][j] + r[1][i] * r[1][j] + r[2][i] * r[2][j];
      if (std::fabs(d - (i == j ? 1.0 : 0.0)) > 1e-3) doc.fail(at, "matrix has shear");
    }
  }
  if (det < 0) doc.fail(at, "zero, negative or mirroring scale is not supported");
  rest.rotation = from_matrix(r);
  rest.translation = {e(0, 3), e(1, 3), e(2, 3)};
  return rest;
}

}  // namespace

NodeRest node_rest(const GltfDocument& doc, int index) {
  const std::string at = element("nodes", static_cast<std::size_t>(index));
  const tinygltf::Node& n = doc.model.nodes[static_cast<std::size_t>(index)];
  if (!all_finite(n.matrix) || !all_finite(n.translation) || !all_finite(n.rotation) ||
      !all_finite(n.scale)) {
    doc.fail(at, "non-finite transform");
  }
  NodeRest rest;
  if (!n.matrix.empty()) {
    if (n.matrix.size() != 16) doc.fail(at, "matrix must have 16 numbers");
    if (!n.translation.empty() || !n.rotation.empty() || !n.scale.empty()) {
      doc.fail(at, "both matrix and translation/rotation/scale given");
    }
    rest = from_matrix_node(doc, at, n.matrix);
  } else {
    if (!n.translation.empty()) {
      if (n.translation.size() != 3) doc.fail(at, "translation must have 3 numbers");
      rest.translation = {n.translation[0], n.translation[1], n.translation[2]};
    }
    if (!n.rotation.empty()) {
      if (n.rotation.size() != 4) doc.fail(at, "rotation must have 4 numbers");
      Quat q{n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]};  // glTF is x, y, z, w
      if (!(std::sqrt(dot(q, q)) > 1e-6)) doc.fail(at, "rotation is not a unit quaternion");
      rest.rotation = normalized(q);
    }
    if (!n.scale.empty()) {
      if (n.scale.size() != 3) doc.fail(at, "scale must have 3 numbers");
      rest.scale = uniform_scale(doc, at, n.scale[0], n.scale[1], n.scale[2]);
    }
  }
  if (std::fabs(rest.translation.x) > kMaxTranslation ||
      std::fabs(rest.translation.y) > kMaxTranslation ||
      std::fabs(rest.translation.z) > kMaxTranslation) {
    doc.fail(at, "translation out of range");
  }
  return rest;
}

std::vector<int> node_parents(const GltfDocument& doc) {
  const std::size_t count = doc.model.nodes.size();
  std::vector<int> parent(count, -1);
  for (std::size_t i = 0; i < count; ++i) {
    const std::vector<int>& children = doc.model.nodes[i].children;
    for (std::size_t c = 0; c < children.size(); ++c) {
      int child = children[c];
      std::string at = element("nodes", i) + "." + element("children", c);
      if (child < 0 || static_cast<std::size_t>(child) >= count) {
        doc.fail(at, "node index " + std::to_string(child) + " out of range (" +
                         std::to_string(count) + " nodes)");
      }
      if (parent[static_cast<std::size_t>(child)] != -1 || static_cast<std::size_t>(child) == i) {
        doc.fail(at, "node " + std::to_string(child) +
                         " has more than one parent or is its own child: the node graph "
                         "is not a tree");
      }
      parent[static_cast<std::size_t>(child)] = static_cast<int>(i);
    }
  }
  // With at most one parent each, a cycle is a parent walk that never reaches a root.
  std::vector<char> state(count, 0);  // 0 unknown, 1 on the current walk, 2 reaches a root
  for (std::size_t i = 0; i < count; ++i) {
    std::vector<std::size_t> walk;
    for (std::size_t n = i;;) {
      if (state[n] == 2) break;
      if (state[n] == 1) doc.fail(element("nodes", n), "cycle in the node tree");
      state[n] = 1;
      walk.push_back(n);
      if (parent[n] < 0) break;
      n = static_cast<std::size_t>(parent[n]);
    }
    for (std::size_t w : walk) state[w] = 2;
  }
  return parent;
}

std::string node_name(const GltfDocument& doc, int node) {
  const std::string& name = doc.model.nodes[static_cast<std::size_t>(node)].name;
  return name.empty() ? "node" + std::to_string(node) : name;
}

}  // namespace puppet::formats::gltf_detail

#include "gltf/gltf_skeleton.h"

#include <cmath>
#include <regex>
#include <unordered_set>

#include "core/error.h"
#include "core/text.h"
#include "gltf/gltf_accessors.h"
#include "gltf/gltf_nodes.h"

namespace puppet::formats::gltf_detail {

namespace {

// Depth of every node below its root, computed once (a walk up stops at a known depth).
std::vector<int> node_depths(const std::vector<int>& parent) {
  std::vector<int> depth(parent.size(), -1);
  for (std::size_t i = 0; i < parent.size(); ++i) {
    std::vector<std::size_t> walk;
    std::size_t n = i;
    while (depth[n] < 0 && parent[n] >= 0) {
      walk.push_back(n);
      n = static_cast<std::size_t>(parent[n]);
    }
    if (depth[n] < 0) depth[n] = 0;
    int d = depth[n];
    for (auto it = walk.rbegin(); it != walk.rend(); ++it) depth[*it] = ++d;
  }
  return depth;
}

int common_ancestor(int a, int b, const std::vector<int>& parent, const std::vector<int>& depth) {
  while (a >= 0 && b >= 0 && a != b) {
    if (depth[static_cast<std::size_t>(a)] >= depth[static_cast<std::size_t>(b)]) {
      a = parent[static_cast<std::size_t>(a)];
    } else {
      b = parent[static_cast<std::size_t>(b)];
    }
  }
  return a == b ? a : -1;
}

std::vector<int> skin_joints(const GltfDocument& doc, int skin) {
  const tinygltf::Model& m = doc.model;
  if (m.skins.empty()) doc.fail("skins", "the file has no skins, so no skeleton");
  if (skin < 0 || static_cast<std::size_t>(skin) >= m.skins.size()) {
    doc.fail("skins", "skin " + std::to_string(skin) + " requested, the file has " +
                          std::to_string(m.skins.size()));
  }
  const std::string at = element("skins", static_cast<std::size_t>(skin));
  const std::vector<int>& joints = m.skins[static_cast<std::size_t>(skin)].joints;
  if (joints.empty()) doc.fail(at, "skin has no joints");
  std::unordered_set<int> seen;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i] < 0 || static_cast<std::size_t>(joints[i]) >= m.nodes.size()) {
      doc.fail(at + "." + element("joints", i), "node index " + std::to_string(joints[i]) +
                                                    " out of range (" +
                                                    std::to_string(m.nodes.size()) + " nodes)");
    }
    if (!seen.insert(joints[i]).second) {
      doc.fail(at + "." + element("joints", i),
               "node " + std::to_string(joints[i]) + " listed twice");
    }
  }
  // Puppet doesn't need the bind matrices, but a skin whose matrices are broken is a broken
  // file: check them like every other accessor.
  int bind = m.skins[static_cast<std::size_t>(skin)].inverseBindMatrices;
  if (bind >= 0) {
    AccessorData matrices =
        read_accessor(doc, bind, {TINYGLTF_TYPE_MAT4}, at + ".inverseBindMatrices");
    if (matrices.count < joints.size()) {
      doc.fail(at + ".inverseBindMatrices", std::to_string(matrices.count) + " matrices for " +
                                                std::to_string(joints.size()) + " joints");
    }
  }
  return joints;
}

std::vector<std::regex> compile_patterns(const GltfDocument& doc, const GltfOptions& options) {
  std::vector<std::regex> out;
  for (const std::string& p : options.exclude_patterns) {
    try {
      out.emplace_back(p, std::regex::ECMAScript);
    } catch (const std::regex_error& e) {
      throw FormatError(Location::whole(doc.path),
                        "exclude pattern '" + p + "' is not a valid regex: " + e.what());
    }
  }
  return out;
}

bool excluded(const std::string& name, const std::vector<std::regex>& patterns) {
  for (const std::regex& r : patterns) {
    if (std::regex_search(name, r)) return true;
  }
  return false;
}

std::string unique_name(std::string name, int node, std::unordered_set<std::string>& used) {
  if (used.count(name)) name += "_node" + std::to_string(node);
  for (int k = 2; used.count(name); ++k) name += "_" + std::to_string(k);
  used.insert(name);
  return name;
}

}  // namespace

RigidPose compose_chain(const std::vector<int>& chain, const std::vector<RigidPose>& node_pose) {
  RigidPose out;
  for (int n : chain) {
    const RigidPose& p = node_pose[static_cast<std::size_t>(n)];
    out.translation = out.translation + rotate(out.rotation, p.translation);
    out.rotation = out.rotation * p.rotation;
  }
  out.rotation = normalized(out.rotation);
  return out;
}

SkeletonPlan plan_skeleton(const GltfDocument& doc, const GltfOptions& options) {
  const std::vector<int> joints = skin_joints(doc, options.skin);
  const std::vector<int> parent = node_parents(doc);
  const std::vector<int> depth = node_depths(parent);
  const std::size_t node_count = parent.size();

  // The smallest tree holding every skin joint: up from each joint to their common ancestor.
  int top = joints[0];
  for (int j : joints) {
    top = common_ancestor(top, j, parent, depth);
    if (top < 0) {
      doc.fail(element("skins", static_cast<std::size_t>(options.skin)),
               "skin joints lie in separate node trees (node " + std::to_string(joints[0]) +
                   " and node " + std::to_string(j) + " share no ancestor)");
    }
  }
  std::vector<char> in_tree(node_count, 0);
  for (int j : joints) {
    for (int n = j; n >= 0 && !in_tree[static_cast<std::size_t>(n)];
         n = parent[static_cast<std::size_t>(n)]) {
      in_tree[static_cast<std::size_t>(n)] = 1;
      if (n == top) break;
    }
  }

  const std::vector<std::regex> patterns = compile_patterns(doc, options);
  if (excluded(node_name(doc, top), patterns)) {
    doc.fail(element("nodes", static_cast<std::size_t>(top)),
             "the exclude patterns remove the skeleton's root '" + node_name(doc, top) + "'");
  }

  SkeletonPlan plan;
  plan.relevant.assign(node_count, 0);
  plan.unit_to_mm.assign(node_count, 0);
  plan.node_rest.resize(node_count);

  // Preorder walk from the top (children in file order): parents come before children.
  struct Visit {
    int node;
    int kept_parent;         // joint index, -1 for the root
    std::vector<int> chain;  // dropped nodes since the kept parent
  };
  std::vector<int> root_chain;
  for (int n = top; n >= 0; n = parent[static_cast<std::size_t>(n)])
    root_chain.insert(root_chain.begin(), n);
  root_chain.pop_back();
  std::vector<Visit> stack{{top, -1, root_chain}};
  std::unordered_set<std::string> used;
  while (!stack.empty()) {
    Visit v = std::move(stack.back());
    stack.pop_back();
    v.chain.push_back(v.node);
    int kept = v.kept_parent;
    if (v.node == top || !excluded(node_name(doc, v.node), patterns)) {
      Joint joint;
      joint.name = unique_name(node_name(doc, v.node), v.node, used);
      joint.parent = v.kept_parent;
      kept = static_cast<int>(plan.skeleton.joints.size());
      plan.skeleton.joints.push_back(joint);
      plan.joint_node.push_back(v.node);
      for (int n : v.chain) plan.relevant[static_cast<std::size_t>(n)] = 1;
      plan.chain.push_back(std::move(v.chain));
      v.chain.clear();
    }
    const std::vector<int>& children = doc.model.nodes[static_cast<std::size_t>(v.node)].children;
    for (auto it = children.rbegin(); it != children.rend(); ++it) {
      if (in_tree[static_cast<std::size_t>(*it)]) stack.push_back({*it, kept, v.chain});
    }
  }

  // Rest poses top-down along each chain; every ancestor of a relevant node is relevant.
  if (!(options.scale_to_mm > 0) || !std::isfinite(options.scale_to_mm)) {
    throw FormatError(Location::whole(doc.path), "scale_to_mm must be a positive number");
  }
  std::vector<char> done(node_count, 0);
  for (const std::vector<int>& chain : plan.chain) {
    for (int n : chain) {
      std::size_t i = static_cast<std::size_t>(n);
      if (done[i]) continue;
      NodeRest rest = node_rest(doc, n);
      int p = parent[i];
      double above = p < 0 ? options.scale_to_mm
                           : plan.unit_to_mm[static_cast<std::size_t>(p)] * node_rest(doc, p).scale;
      plan.unit_to_mm[i] = above;
      plan.node_rest[i] = {rest.rotation, rest.translation * above};
      done[i] = 1;
    }
  }
  for (std::size_t j = 0; j < plan.skeleton.joints.size(); ++j) {
    RigidPose local = compose_chain(plan.chain[j], plan.node_rest);
    const Vec3& t = local.translation;
    if (!(std::fabs(t.x) <= kMaxMagnitude && std::fabs(t.y) <= kMaxMagnitude &&
          std::fabs(t.z) <= kMaxMagnitude)) {
      doc.fail(element("nodes", static_cast<std::size_t>(plan.joint_node[j])),
               "rest offset out of range after scaling to millimetres");
    }
    plan.skeleton.joints[j].offset = t;
    plan.skeleton.joints[j].rest_rotation = local.rotation;
  }
  plan.skeleton.name = node_name(doc, top);
  plan.skeleton.body.up = {0, 1, 0};
  plan.skeleton.body.forward = {0, 0, 1};
  plan.skeleton.body.forward_known = true;
  return plan;
}

}  // namespace puppet::formats::gltf_detail

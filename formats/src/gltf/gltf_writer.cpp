#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/error.h"
#include "core/files.h"
#include "gltf/gltf.h"
#include "gltf/gltf_buffer_builder.h"
#include "gltf/gltf_stick_mesh.h"

namespace puppet::formats {

namespace {

using gltf_detail::BufferBuilder;

[[noreturn]] void refuse(const std::string& path, const std::string& reason) {
  throw FormatError(Location::whole(path), "cannot write glTF: " + reason);
}

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const Quat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

void check_input(const std::string& path, const Skeleton& skeleton,
                 const std::vector<Motion>& clips, double mm_per_unit) {
  if (!(mm_per_unit > 0) || !std::isfinite(mm_per_unit))
    refuse(path, "mm_per_unit must be positive");
  try {
    skeleton.validate();
  } catch (const std::invalid_argument& e) {
    refuse(path, e.what());
  }
  for (std::size_t j = 1; j < skeleton.size(); ++j) {
    if (skeleton.joints[j].parent < 0) refuse(path, "the skeleton has more than one root joint");
  }
  if (skeleton.size() > 65535) refuse(path, "more than 65535 joints");
  for (const Motion& m : clips) {
    const std::string what = "clip '" + m.name + "' ";
    if (m.joint_count != skeleton.size()) refuse(path, what + "has a different joint count");
    if (m.rotations.size() != m.translations.size() || m.rotations.empty() ||
        m.rotations.size() % m.joint_count != 0) {
      refuse(path, what + "has inconsistent frame arrays");
    }
    if (!(m.fps > 0) || !std::isfinite(m.fps)) refuse(path, what + "has no valid fps");
    for (std::size_t i = 0; i < m.rotations.size(); ++i) {
      if (!finite(m.rotations[i]) || !finite(m.translations[i])) {
        refuse(path, what + "has non-finite values");
      }
    }
  }
}

std::vector<double> as_vector(const Vec3& v) {
  return {v.x, v.y, v.z};
}
std::vector<double> as_vector(const Quat& q) {
  return {q.x, q.y, q.z, q.w};
}  // glTF order

void add_joint_nodes(tinygltf::Model& model, const Skeleton& skeleton, double mm_per_unit) {
  for (const Joint& j : skeleton.joints) {
    tinygltf::Node node;
    node.name = j.name;
    node.translation = as_vector(j.offset * (1 / mm_per_unit));
    node.rotation = as_vector(normalized(j.rest_rotation));
    model.nodes.push_back(node);
  }
  for (std::size_t j = 1; j < skeleton.size(); ++j) {
    model.nodes[static_cast<std::size_t>(skeleton.joints[j].parent)].children.push_back(
        static_cast<int>(j));
  }
}

// The skin, its inverse bind matrices and the stick mesh, in the rest (bind) pose.
void add_skin_and_mesh(tinygltf::Model& model, BufferBuilder& buffer, const Skeleton& skeleton,
                       double mm_per_unit) {
  const std::size_t n = skeleton.size();
  std::vector<Quat> world_rotation(n);
  std::vector<Vec3> world_position(n);
  std::vector<int> parents(n);
  std::vector<float> inverse_bind;
  for (std::size_t j = 0; j < n; ++j) {
    const Joint& joint = skeleton.joints[j];
    parents[j] = joint.parent;
    Vec3 offset = joint.offset * (1 / mm_per_unit);
    if (joint.parent < 0) {
      world_rotation[j] = normalized(joint.rest_rotation);
      world_position[j] = offset;
    } else {
      const std::size_t p = static_cast<std::size_t>(joint.parent);
      world_rotation[j] = normalized(world_rotation[p] * joint.rest_rotation);
      world_position[j] = world_position[p] + rotate(world_rotation[p], offset);
    }
    // The inverse of (R, t) is (R^T, -R^T t); glTF matrices are column-major.
    Quat inverse = conjugate(world_rotation[j]);
    Mat3 r = to_matrix(inverse);
    Vec3 t = rotate(inverse, -world_position[j]);
    for (int c = 0; c < 3; ++c) {
      for (int row = 0; row < 3; ++row) inverse_bind.push_back(static_cast<float>(r[row][c]));
      inverse_bind.push_back(0.0f);
    }
    inverse_bind.insert(inverse_bind.end(), {static_cast<float>(t.x), static_cast<float>(t.y),
                                             static_cast<float>(t.z), 1.0f});
  }

  tinygltf::Skin skin;
  skin.name = skeleton.name.empty() ? "skeleton" : skeleton.name;
  skin.skeleton = 0;
  for (std::size_t j = 0; j < n; ++j) skin.joints.push_back(static_cast<int>(j));
  skin.inverseBindMatrices = buffer.add_floats(inverse_bind, TINYGLTF_TYPE_MAT4, 0, false);
  model.skins.push_back(skin);

  gltf_detail::StickMesh sticks = gltf_detail::make_stick_mesh(world_position, parents);
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.attributes["POSITION"] =
      buffer.add_floats(sticks.positions, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
  primitive.attributes["JOINTS_0"] =
      buffer.add_u16(sticks.joints, TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive.attributes["WEIGHTS_0"] =
      buffer.add_floats(sticks.weights, TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  primitive.indices =
      buffer.add_u32(sticks.indices, TINYGLTF_TYPE_SCALAR, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  tinygltf::Mesh mesh;
  mesh.name = "sticks";
  mesh.primitives.push_back(primitive);
  model.meshes.push_back(mesh);

  tinygltf::Node node;
  node.name = "sticks";
  node.mesh = 0;
  node.skin = 0;
  model.nodes.push_back(node);
}

void add_animation(tinygltf::Model& model, BufferBuilder& buffer, const Motion& clip,
                   double mm_per_unit) {
  const std::size_t frames = clip.frame_count();
  std::vector<float> times(frames);
  for (std::size_t f = 0; f < frames; ++f)
    times[f] = static_cast<float>(static_cast<double>(f) / clip.fps);
  tinygltf::Animation anim;
  anim.name = clip.name;
  const int input = buffer.add_floats(times, TINYGLTF_TYPE_SCALAR, 0, true);
  for (std::size_t j = 0; j < clip.joint_count; ++j) {
    std::vector<float> translation, rotation;
    Quat previous = clip.rotation(0, j);
    for (std::size_t f = 0; f < frames; ++f) {
      Vec3 t = clip.translation(f, j) * (1 / mm_per_unit);
      translation.insert(translation.end(), {static_cast<float>(t.x), static_cast<float>(t.y),
                                             static_cast<float>(t.z)});
      // Keep neighbouring keys in one hemisphere, for players that interpolate naively.
      Quat q = normalized(clip.rotation(f, j));
      if (dot(q, previous) < 0) q = {-q.w, -q.x, -q.y, -q.z};
      previous = q;
      rotation.insert(rotation.end(), {static_cast<float>(q.x), static_cast<float>(q.y),
                                       static_cast<float>(q.z), static_cast<float>(q.w)});
    }
    const char* paths[2] = {"translation", "rotation"};
    const int outputs[2] = {buffer.add_floats(translation, TINYGLTF_TYPE_VEC3, 0, false),
                            buffer.add_floats(rotation, TINYGLTF_TYPE_VEC4, 0, false)};
    for (int k = 0; k < 2; ++k) {
      tinygltf::AnimationSampler sampler;
      sampler.input = input;
      sampler.output = outputs[k];
      sampler.interpolation = "LINEAR";
      tinygltf::AnimationChannel channel;
      channel.sampler = static_cast<int>(anim.samplers.size());
      channel.target_node = static_cast<int>(j);
      channel.target_path = paths[k];
      anim.samplers.push_back(sampler);
      anim.channels.push_back(channel);
    }
  }
  model.animations.push_back(anim);
}

}  // namespace

void write_gltf(const std::string& path, const Skeleton& skeleton, const std::vector<Motion>& clips,
                double mm_per_unit) {
  const std::string ext = extension_of(path);
  if (ext != "gltf" && ext != "glb") refuse(path, "the file name must end in .gltf or .glb");
  check_input(path, skeleton, clips, mm_per_unit);

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "puppet";
  BufferBuilder buffer(model);
  add_joint_nodes(model, skeleton, mm_per_unit);
  add_skin_and_mesh(model, buffer, skeleton, mm_per_unit);
  for (const Motion& clip : clips) add_animation(model, buffer, clip, mm_per_unit);
  tinygltf::Scene scene;
  scene.name = skeleton.name;
  scene.nodes = {0, static_cast<int>(model.nodes.size()) - 1};  // the root joint and the sticks
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  const bool binary = ext == "glb";
  if (!writer.WriteGltfSceneToStream(&model, out, !binary, binary)) {
    refuse(path, "tinygltf could not serialize the model");
  }
  write_file_atomic(path, out.str());
}

}  // namespace puppet::formats

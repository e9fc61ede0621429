#include "tracker_fixtures.h"

#include <algorithm>
#include <random>

#include "depth/depth_maps.h"

namespace puppet::test::tracker {
namespace {

// Builds one tree in preorder into `c`: complete random splits down to `complete` levels,
// then a comb of splits that always go left (u = v, so the feature is 0 < threshold 1) down
// to `depth` nodes on the path, their right children leaves that nothing reaches.
class ForestBuilder {
 public:
  ForestBuilder(TrackerContents* c, int depth, int complete, int votes_per_leaf, int probe_mm,
                std::mt19937_64* random)
      : c_(c),
        depth_(depth),
        complete_(complete),
        votes_(votes_per_leaf),
        probe_(probe_mm),
        random_(random) {}

  void tree() {
    rtk::TreeEntry e{};
    e.first_node = static_cast<std::uint32_t>(c_->nodes.size());
    e.first_leaf = static_cast<std::uint32_t>(c_->leaves.size());
    first_node_ = e.first_node;
    first_leaf_ = e.first_leaf;
    node(1);
    e.node_count = static_cast<std::uint32_t>(c_->nodes.size()) - e.first_node;
    e.leaf_count = static_cast<std::uint32_t>(c_->leaves.size()) - e.first_leaf;
    c_->trees.push_back(e);
  }

 private:
  int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(*random_); }
  int16_t probe() { return static_cast<int16_t>(uniform(-probe_, probe_)); }

  void add_leaf() {
    rtk::TreeLeaf l{};
    l.first_vote = static_cast<std::uint32_t>(c_->votes.size());
    std::vector<int> joints(20);
    for (int j = 0; j < 20; ++j) joints[j] = j;
    std::shuffle(joints.begin(), joints.end(), *random_);
    joints.resize(static_cast<std::size_t>(votes_));
    std::sort(joints.begin(), joints.end());
    for (int j : joints) {
      rtk::JointVote v{};
      for (auto& o : v.offset_mm) o = static_cast<int16_t>(uniform(-300, 300));
      v.joint = static_cast<std::uint8_t>(j);
      v.weight_q8 = static_cast<std::uint8_t>(uniform(1, 255));
      c_->votes.push_back(v);
    }
    l.vote_count = static_cast<std::uint8_t>(votes_);
    l.part = static_cast<std::uint8_t>(uniform(0, c_->settings.part_count - 1));
    l.part_q8 = static_cast<std::uint8_t>(uniform(1, 255));
    c_->nodes.push_back(leaf(static_cast<std::uint32_t>(c_->leaves.size()) - first_leaf_));
    c_->leaves.push_back(l);
  }

  // The subtree whose root is at `level` (the tree's root at 1).
  void node(int level) {
    if (level == depth_) return add_leaf();
    const std::size_t at = c_->nodes.size();
    if (level < complete_) {
      c_->nodes.push_back(
          split(probe(), probe(), probe(), probe(), static_cast<int16_t>(uniform(-300, 300)), 0));
      node(level + 1);
      c_->nodes[at].next = static_cast<std::uint32_t>(c_->nodes.size() - first_node_);
      node(level + 1);
    } else {
      const int16_t a = probe(), b = probe();
      c_->nodes.push_back(split(a, b, a, b, 1, 0));
      node(level + 1);
      c_->nodes[at].next = static_cast<std::uint32_t>(c_->nodes.size() - first_node_);
      add_leaf();
    }
  }

  TrackerContents* c_;
  int depth_, complete_, votes_, probe_;
  std::mt19937_64* random_;
  std::uint32_t first_node_ = 0, first_leaf_ = 0;
};

// FNV-1a 64, a number at a time as its little-endian bytes.
class Fingerprint {
 public:
  explicit Fingerprint(std::uint64_t hash) : hash_(hash) {}
  void add(std::uint32_t v, int bytes) {
    for (int k = 0; k < bytes; ++k) hash_ = (hash_ ^ ((v >> (8 * k)) & 0xFFu)) * 0x100000001b3ull;
  }
  void add_i32(const std::int32_t* v, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) add(static_cast<std::uint32_t>(v[i]), 4);
  }
  template <typename T>
  void add_all(const T* v, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) add(v[i], sizeof(T));
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_;
};

}  // namespace

std::uint64_t fingerprint_step(const puppet_user_frame& user, const puppet_tracker_trace& trace,
                               std::uint64_t hash) {
  Fingerprint f(hash);
  f.add_i32(&user.position_mm[0][0], 3 * PUPPET_USER_JOINTS);
  f.add_all(user.tracking, PUPPET_USER_JOINTS);
  f.add(user.user_present, 1);
  const std::size_t pixels = std::size_t{kWidth} * kHeight;
  f.add_all(trace.depth_mm, pixels);
  f.add_all(trace.mask, pixels);
  f.add(trace.person_pixels, 4);
  f.add(trace.sampled_pixels, 4);
  f.add(trace.stride, 2);
  f.add_all(trace.sample_pixel, trace.sampled_pixels);
  f.add_all(trace.sample_part, trace.sampled_pixels);
  f.add_i32(&trace.vote_joint_mm[0][0], 3 * PUPPET_USER_JOINTS);
  f.add_all(trace.vote_confidence_q15, PUPPET_USER_JOINTS);
  f.add(trace.person_found, 1);
  f.add(trace.swapped, 1);
  return f.value();
}

rtk::TreeNode split(int16_t u_col, int16_t u_row, int16_t v_col, int16_t v_row, int16_t threshold,
                    std::uint32_t next) {
  rtk::TreeNode n{};
  n.u[0] = u_col;
  n.u[1] = u_row;
  n.v[0] = v_col;
  n.v[1] = v_row;
  n.threshold_mm = threshold;
  n.next = next;
  return n;
}

rtk::TreeNode leaf(std::uint32_t index) {
  rtk::TreeNode n{};
  n.flags = rtk::kNodeLeaf;
  n.next = index;
  return n;
}

ModelBytes bytes_of(const TrackerContents& contents) {
  const trainer::ModelBytes b = trainer::tracker::tracker_file_bytes(contents);
  return ModelBytes(b.data(), b.size());
}

TrackerContents hand_tracker() {
  TrackerContents c = trainer::tracker::default_tracker_contents();
  c.settings.background_frames = 5;
  c.settings.min_person_pixels = 100;
  c.settings.lost_frames = 3;
  for (rtk::TrackerJoint& j : c.joints) j.bandwidth_mm = 200;
  c.trees = {{0, 3, 0, 2}};
  c.nodes = {split(0, -150, 0, 0, 1000, 2), leaf(0), leaf(1)};
  rtk::TreeLeaf bottom{0, 1, 0, 255, 0}, top{1, 2, 1, 255, 0};
  c.leaves = {bottom, top};
  c.votes = {{{0, 0, 60}, rtk::kHipCenter, 100},
             {{0, -50, 60}, rtk::kShoulderCenter, 50},
             {{0, 50, 60}, rtk::kHead, 200}};
  return c;
}

TrackerContents random_forest(int trees, int depth, int votes_per_leaf, int probe_mm,
                              std::uint64_t seed) {
  TrackerContents c = trainer::tracker::default_tracker_contents();
  c.settings.max_tree_depth = static_cast<std::uint16_t>(depth);
  std::mt19937_64 random(seed);
  ForestBuilder b(&c, depth, std::min(depth, 12), votes_per_leaf, probe_mm, &random);
  for (int t = 0; t < trees; ++t) b.tree();
  return c;
}

void comb_tree(int depth, TrackerContents* c) {
  c->trees = {{0, 0, 0, 0}};
  c->nodes.clear();
  c->leaves.clear();
  c->votes.clear();
  // Splits 0 .. depth - 2 down the left; split k's right child is the leaf that follows the
  // whole left subtree below it, so the leaves come after the deepest one in reverse.
  const int splits = depth - 1;
  for (int k = 0; k < splits; ++k) {
    c->nodes.push_back(split(0, 10, 0, 0, 100, static_cast<std::uint32_t>(2 * splits - k)));
  }
  for (int k = 0; k <= splits; ++k) c->nodes.push_back(leaf(static_cast<std::uint32_t>(k)));
  for (int k = 0; k <= splits; ++k) {
    c->leaves.push_back({static_cast<std::uint32_t>(k), 1, 0, 255, 0});
    c->votes.push_back({{0, 0, 0}, rtk::kHipCenter, 1});
  }
  c->trees[0].node_count = static_cast<std::uint32_t>(c->nodes.size());
  c->trees[0].leaf_count = static_cast<std::uint32_t>(c->leaves.size());
}

void Scene::box(int c0, int r0, int c1, int r1, std::uint16_t z) {
  for (int r = std::max(r0, 0); r <= std::min(r1, height - 1); ++r) {
    for (int col = std::max(c0, 0); col <= std::min(c1, width - 1); ++col) mm[r * width + col] = z;
  }
}

puppet_depth_image depth_image(const std::uint16_t* pixels, int width, int height,
                               std::uint8_t format, std::uint16_t flags) {
  puppet_depth_image i{};
  i.pixels = pixels;
  i.width = static_cast<std::uint16_t>(width);
  i.height = static_cast<std::uint16_t>(height);
  i.format = format;
  i.flags = flags;
  return i;
}

puppet_depth_image Scene::image(std::uint16_t flags) const {
  return depth_image(mm.data(), width, height, PUPPET_DEPTH_MM, flags);
}

std::vector<Scene> msr_scenes(const std::string& path, int from, int count) {
  const formats::DepthSequence d = formats::read_msr_depth_mat(path);
  std::vector<Scene> frames;
  for (std::size_t f = static_cast<std::size_t>(from);
       f < static_cast<std::size_t>(from + count) && f < d.frame_count(); ++f) {
    Scene s;
    s.width = static_cast<int>(d.width);
    s.height = static_cast<int>(d.height);
    s.mm = formats::msr_frame_mm(d, f, 5.0);
    frames.push_back(s);
  }
  return frames;
}

RawScene raw11_doubled(const Scene& s, const std::uint16_t* table) {
  // The table's readings in raw order (their depths never decrease: TRACKER-FORMAT.md), and
  // each depth's raw value found once.
  std::vector<std::uint16_t> raws, depths;
  for (std::uint16_t r = 0; r < 2048; ++r) {
    if (table[r] != 0) raws.push_back(r), depths.push_back(table[r]);
  }
  std::vector<std::uint16_t> raw_of(65536, 0);
  std::vector<bool> known(65536, false);
  const auto nearest_raw = [&](std::uint16_t z) {
    if (z == 0 || raws.empty()) return std::uint16_t{2047};
    if (!known[z]) {
      const std::size_t k = static_cast<std::size_t>(
          std::lower_bound(depths.begin(), depths.end(), z) - depths.begin());
      std::size_t best = k < depths.size() ? k : k - 1;
      if (k > 0 && k < depths.size() && z - depths[k - 1] < depths[k] - z) best = k - 1;
      raw_of[z] = raws[best];
      known[z] = true;
    }
    return raw_of[z];
  };
  const int w = 2 * s.width;
  RawScene out;
  out.raw.assign(std::size_t{4} * s.mm.size(), 2047);
  for (int row = 0; row < s.height; ++row) {
    for (int col = 0; col < s.width; ++col) {
      const std::uint16_t r = nearest_raw(s.at(col, row));
      const std::size_t top = std::size_t{2} * row * w + 2 * col;
      out.raw[top] = out.raw[top + 1] = out.raw[top + w] = out.raw[top + w + 1] = r;
    }
  }
  return out;
}

puppet_depth_image RawScene::image(std::uint16_t flags) const {
  return depth_image(raw.data(), 2 * kWidth, 2 * kHeight, PUPPET_DEPTH_RAW11, flags);
}

int floor_row(int z_mm, int camera_height_mm) {
  // The floor at depth z is seen camera_height * f / z rows below the centre.
  return 120 + static_cast<int>(camera_height_mm * 285.63 / z_mm);
}

Scene room(int camera_height_mm, int wall_mm) {
  Scene s;
  for (int row = 0; row < kHeight; ++row) {
    const double below = row - 120.0;  // rows below the centre: the ray falls
    const double floor_z = below > 0 ? camera_height_mm * 285.63 / below : 1e9;
    const double z = std::min(floor_z, static_cast<double>(wall_mm));
    for (int col = 0; col < kWidth; ++col) {
      s.mm[row * kWidth + col] = static_cast<std::uint16_t>(z > 8000 ? 0 : std::lround(z));
    }
  }
  return s;
}

void stand(Scene* s, int c0, int c1, std::uint16_t z, int height_mm, int camera_height_mm) {
  const int top = 120 - static_cast<int>((height_mm - camera_height_mm) * 285.63 / z);
  s->box(c0, top, c1, floor_row(z, camera_height_mm), z);
}

}  // namespace puppet::test::tracker

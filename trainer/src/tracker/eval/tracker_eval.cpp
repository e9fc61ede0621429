#include "tracker/eval/tracker_eval.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "datasets/datasets.h"
#include "depth/depth_maps.h"
#include "puppet/tracker.h"

namespace puppet::trainer::tracker {
namespace {

using formats::Vec3;

Vec3 to_vec(const std::int32_t p[3]) {
  return {static_cast<double>(p[0]), static_cast<double>(p[1]), static_cast<double>(p[2])};
}

// 8-byte aligned memory the runtime lays its tracker out in.
struct Workspace {
  std::unique_ptr<std::uint64_t[]> words;
  std::size_t bytes = 0;
  explicit Workspace(std::size_t n) : words(new std::uint64_t[(n + 7) / 8]()), bytes(n) {}
  void* data() { return words.get(); }
};

// A left/right pair counts as swapped when the crossed assignment is nearer the reference
// than the straight one by more than 5 cm, with the two reference joints at least 10 cm
// apart (closer than that, the sides are not told apart by position) and both confident.
bool swapped(const std::array<Vec3, 20>& ref, const puppet_user_frame& out, int l, int r) {
  const Vec3 pl = to_vec(out.position_mm[l]), pr = to_vec(out.position_mm[r]);
  if (formats::norm(ref[static_cast<std::size_t>(l)] - ref[static_cast<std::size_t>(r)]) < 100)
    return false;
  const double straight = formats::norm(pl - ref[static_cast<std::size_t>(l)]) +
                          formats::norm(pr - ref[static_cast<std::size_t>(r)]);
  const double crossed = formats::norm(pl - ref[static_cast<std::size_t>(r)]) +
                         formats::norm(pr - ref[static_cast<std::size_t>(l)]);
  return crossed + 50 < straight;
}

}  // namespace

const std::array<std::array<int, 2>, 8>& left_right_pairs() {
  static const std::array<std::array<int, 2>, 8> kPairs = {
      {{4, 8}, {5, 9}, {6, 10}, {7, 11}, {12, 16}, {13, 17}, {14, 18}, {15, 19}}};
  return kPairs;
}

void JointScore::add(const JointScore& o) {
  scored += o.scored, within += o.within, error_sum_mm += o.error_sum_mm;
  all += o.all, all_within += o.all_within;
}

void SequenceScore::add(const SequenceScore& o) {
  frames += o.frames, frames_without_user += o.frames_without_user, swap_frames += o.swap_frames;
  for (std::size_t p = 0; p < pair_swaps.size(); ++p) pair_swaps[p] += o.pair_swaps[p];
  sides_kept_frames += o.sides_kept_frames;
  for (std::size_t j = 0; j < 20; ++j) joints[j].add(o.joints[j]);
}

double SequenceScore::share() const {
  std::size_t n = 0, w = 0;
  for (const JointScore& j : joints) n += j.scored, w += j.within;
  return n ? static_cast<double>(w) / n : 0;
}

SequenceScore evaluate_sequence(const std::vector<std::uint8_t>& file,
                                const DepthSkeletonPair& pair, const EvalOptions& options,
                                std::vector<EvalPicture>* pictures) {
  puppet_tracker_info info{};
  if (puppet_tracker_check(file.data(), file.size(), &info) != PUPPET_OK) {
    throw std::invalid_argument(std::string("the tracker file is refused: ") + info.message);
  }
  Workspace ws(info.workspace_bytes);
  puppet_tracker* t = nullptr;
  if (puppet_tracker_init(ws.data(), ws.bytes, file.data(), file.size(), &t) != PUPPET_OK) {
    throw std::invalid_argument("the tracker could not be laid out in its workspace");
  }
  const formats::DepthSequence depth = formats::read_msr_depth_mat(pair.depth_path);
  const formats::Recording reference = formats::import_dataset(pair.skeleton_path);
  if (depth.frame_count() != reference.frames.size()) {
    throw std::invalid_argument(pair.skeleton_path + ": " +
                                std::to_string(reference.frames.size()) + " frames, but " +
                                pair.depth_path + " has " + std::to_string(depth.frame_count()));
  }
  SequenceScore score;
  score.name = pair.stem;
  const std::size_t w = depth.width, h = depth.height;
  const std::size_t frames = depth.frame_count();
  const int keep = options.pictures_per_sequence;
  for (std::size_t f = 0; f < frames; ++f) {
    const std::vector<std::uint16_t> mm = formats::msr_frame_mm(depth, f, options.mm_per_count);
    puppet_depth_image image{};
    image.pixels = mm.data();
    image.width = static_cast<std::uint16_t>(w);
    image.height = static_cast<std::uint16_t>(h);
    image.format = PUPPET_DEPTH_MM;
    image.flags = PUPPET_DEPTH_BACKGROUND_REMOVED;
    puppet_user_frame out{};
    if (puppet_tracker_step(t, &image, &out) != PUPPET_OK) {
      throw std::invalid_argument(pair.depth_path + ": the tracker refused frame " +
                                  std::to_string(f));
    }
    const formats::UserFrame& ref = reference.frames[f];
    const bool missing = std::all_of(ref.position_mm.begin(), ref.position_mm.end(),
                                     [](const Vec3& p) { return p == Vec3{}; });
    if (missing) continue;  // an upstream defect: no reference to score against
    ++score.frames;
    puppet_tracker_trace trace{};
    puppet_tracker_trace_get(t, &trace);
    if (trace.swapped) ++score.sides_kept_frames;
    if (!out.user_present) ++score.frames_without_user;
    std::array<Vec3, 20> refs{};
    for (std::size_t j = 0; j < 20; ++j) refs[j] = ref.position_mm[j];
    for (std::size_t j = 0; j < 20; ++j) {
      JointScore& s = score.joints[j];
      const double d = out.user_present ? formats::norm(to_vec(out.position_mm[j]) - refs[j]) : 1e9;
      ++s.all;
      if (d < options.within_mm) ++s.all_within;
      if (ref.state[j] != formats::TrackingState::Tracked) continue;
      ++s.scored;
      if (d < options.within_mm) ++s.within;
      s.error_sum_mm += std::min(d, 5000.0);
    }
    // Sides are judged where the reference is confident of both joints of a pair.
    bool any_swap = false;
    for (std::size_t k = 0; k < left_right_pairs().size(); ++k) {
      const auto l = static_cast<std::size_t>(left_right_pairs()[k][0]);
      const auto r = static_cast<std::size_t>(left_right_pairs()[k][1]);
      const bool confident = ref.state[l] == formats::TrackingState::Tracked &&
                             ref.state[r] == formats::TrackingState::Tracked;
      if (out.user_present && confident &&
          swapped(refs, out, static_cast<int>(l), static_cast<int>(r))) {
        any_swap = true;
        ++score.pair_swaps[k];
      }
    }
    if (any_swap) ++score.swap_frames;
    if (pictures && keep > 0 && frames > 0 &&
        (f * static_cast<std::size_t>(keep)) / frames !=
            ((f + 1) * static_cast<std::size_t>(keep)) / frames) {
      EvalPicture pic;
      pic.name = pair.stem + "#" + std::to_string(f);
      pic.depth_mm.assign(trace.depth_mm,
                          trace.depth_mm + PUPPET_TRACKER_WIDTH * PUPPET_TRACKER_HEIGHT);
      pic.sample_pixel.assign(trace.sample_pixel, trace.sample_pixel + trace.sampled_pixels);
      pic.sample_part.assign(trace.sample_part, trace.sample_part + trace.sampled_pixels);
      pic.stride = trace.stride;
      pic.reference = refs;
      for (std::size_t j = 0; j < 20; ++j) {
        pic.tracked[j] = to_vec(out.position_mm[j]);
        pic.tracking[j] = out.tracking[j];
      }
      pictures->push_back(std::move(pic));
    }
  }
  return score;
}

}  // namespace puppet::trainer::tracker

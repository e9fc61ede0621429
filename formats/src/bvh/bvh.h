// BVH (Biovision Hierarchy): puppet's one reader and one writer, and the conversion to and
// from the data model. docs/formats/bvh.md describes what is accepted and what is refused.
//
// A BvhFile keeps the motion exactly as the file gives it (channel values in file units and
// degrees), so BVH -> BVH loses nothing beyond the written precision; to_character() and
// from_character() translate between that and the model's quaternions and millimetres.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "model/motion.h"
#include "model/skeleton.h"

namespace puppet::formats {

struct BvhOptions {
  // File units -> millimetres: 10 for centimetres (the default), 1000 for metres, 1 for
  // millimetres; any finite value in (0, 1e6].
  double scale_to_mm = 10.0;
};

// The order matters to bvh_common.cpp: positions X Y Z, then rotations X Y Z.
enum class BvhChannel { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

struct BvhFile {
  // Joints in file order (depth-first, parents first). Offsets in millimetres, rest
  // rotations identity. End Sites are joints with is_end_site = true, named "<Parent>_End"
  // (with a number appended when that name is taken).
  Skeleton skeleton;
  std::vector<std::vector<BvhChannel>> channels;  // per joint, file order; empty for end sites
  double frame_time_s = 1.0 / 30;
  std::size_t frame_count = 0;
  // frame_count rows of total_channels() values, joints in file order: positions in file
  // units, rotations in degrees, exactly as read.
  std::vector<double> values;
  double scale_to_mm = 10.0;  // the option the file was read (or is to be written) with

  std::size_t total_channels() const;
};

// Limits of the reader: beyond them a file is refused, never half-read.
constexpr std::size_t kBvhMaxJoints = 10000;    // joints including End Sites
constexpr std::size_t kBvhMaxDepth = 1024;      // nesting of joint blocks
constexpr long long kBvhMaxFrames = 100000000;  // declared "Frames:"
constexpr double kBvhMinFrameTime = 1e-6;       // seconds
constexpr double kBvhMaxFrameTime = 3600;       // seconds

// Throws FormatError (file and line) on any malformed input; `file_for_errors` only names
// the source in messages. Throws std::invalid_argument for a bad scale option.
BvhFile parse_bvh(std::string_view content, const std::string& file_for_errors,
                  const BvhOptions& options = {});
BvhFile read_bvh(const std::string& path, const BvhOptions& options = {});

// Values with `decimals` digits after the point (0..15), trailing zeros dropped; the frame
// time exactly (shortest round-trip form). Throws std::invalid_argument when the BvhFile is
// inconsistent or holds something the reader would refuse (non-finite or huge numbers,
// names that would not read back, joints not in depth-first order).
std::string format_bvh(const BvhFile& file, int decimals = 6);
// format_bvh written atomically (core/files.h); FormatError when the file can't be written.
void write_bvh(const std::string& path, const BvhFile& file, int decimals = 6);

// One clip named `clip_name`: local rotations as quaternions (the product of the rotation
// channels in file order), translations in millimetres (position channels replace the
// offset's components; unanimated joints keep the offset); fps = 1 / frame time.
Character to_character(const BvhFile& file, const std::string& clip_name);

// The inverse for any skeleton and motion of it. Roots get 6 channels (Xposition Yposition
// Zposition Zrotation Xrotation Yrotation), other joints Zrotation Xrotation Yrotation, plus
// the three position channels first when the joint's translation differs from its offset in
// some frame; End Sites get none. Joints are reordered depth-first when needed. BVH has no
// rest rotations: the motion's rotations are absolute already, so they are written as they
// are and the result's skeleton has identity rest rotations (its forward kinematics equal
// the input's). Whitespace in names is normalised so they read back. Throws
// std::invalid_argument when the motion does not belong to the skeleton.
BvhFile from_character(const Skeleton& skeleton, const Motion& motion,
                       const BvhOptions& options = {});

// "Xrotation" etc.
const char* bvh_channel_name(BvhChannel channel);

}  // namespace puppet::formats

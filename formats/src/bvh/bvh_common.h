// Pieces the BVH reader, writer and converters share; not part of the public API.
#pragma once

#include <string>
#include <string_view>

#include "bvh/bvh.h"

namespace puppet::formats::bvh_detail {

// Throws std::invalid_argument unless the scale is finite and in (0, 1e6].
void check_scale(double scale_to_mm);

// Throws std::invalid_argument unless the scale, frame time and the counts agree (one channel
// list per joint, frame_count rows of values): what every user of a BvhFile relies on.
void check_sizes(const BvhFile& file);

bool is_position(BvhChannel channel);
// Why a frame time (seconds) is unusable; "" when it lies in [kBvhMinFrameTime, kBvhMaxFrameTime].
std::string frame_time_problem(double seconds);
int axis_of(BvhChannel channel);  // 0 = X, 1 = Y, 2 = Z

// A channel name, case-insensitively; false when it is none of the six.
bool channel_from_name(std::string_view name, BvhChannel* out);

// A joint name as the reader gives it back: whitespace runs (line breaks included) become
// one space, leading and trailing whitespace goes, a lone "{" word becomes "_".
std::string normalized_name(std::string_view name);

// Names every End Site "<Parent>_End", numbered from 2 when that name is taken by any other
// joint or an earlier End Site. The reader and from_character both use it, so a BvhFile
// made from a character has the names its written file reads back with.
void name_end_sites(Skeleton& skeleton);

}  // namespace puppet::formats::bvh_detail

// glTF animations to puppet clips: every animation, resampled at a fixed rate, with the
// channels of the skeleton's nodes (kept joints, dropped helpers between them, nodes above
// the root) composed exactly as the rest pose is.
#pragma once

#include <vector>

#include "gltf/gltf.h"
#include "gltf/gltf_document.h"
#include "gltf/gltf_skeleton.h"
#include "model/motion.h"

namespace puppet::formats::gltf_detail {

constexpr double kMaxClipSeconds = 3600;           // longer key times are refused
constexpr std::size_t kMaxClipSamples = 20000000;  // frames x joints of one resampled clip

std::vector<Motion> read_animations(const GltfDocument& doc, const SkeletonPlan& plan,
                                    const GltfOptions& options);

}  // namespace puppet::formats::gltf_detail

// The body parts the tracker's forest tells apart, and the rule that labels a surface point
// from a skeleton's joints. One rule for every source of training data: real depth is
// labelled from its reference skeleton with it, and synthetic depth from the skeleton it was
// posed with, so a part means the same thing wherever a pixel came from.
//
// Parts are the Kinect v1 skeleton's 19 bones, with the two spine bones split into the body's
// left and right halves (21 parts). Left and right are the person's own, kept apart. A point
// takes the part of the bone (the segment between its two joints) nearest to it; a spine
// bone's point takes the half on its side of the plane through the bone whose normal is the
// body's left-right axis (shoulders' line, else hips').
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "model/geometry.h"

namespace puppet::trainer::tracker {

enum BodyPart : std::uint8_t {
  kHead,             // ShoulderCenter - Head
  kTorsoUpperLeft,   // Spine - ShoulderCenter, left half
  kTorsoUpperRight,  // ... right half
  kTorsoLowerLeft,   // HipCenter - Spine, left half
  kTorsoLowerRight,  // ... right half
  kShoulderLeft,     // ShoulderCenter - ShoulderLeft
  kUpperArmLeft,     // ShoulderLeft - ElbowLeft
  kForearmLeft,      // ElbowLeft - WristLeft
  kHandLeft,         // WristLeft - HandLeft
  kShoulderRight,
  kUpperArmRight,
  kForearmRight,
  kHandRight,
  kHipLeft,    // HipCenter - HipLeft
  kThighLeft,  // HipLeft - KneeLeft
  kShinLeft,   // KneeLeft - AnkleLeft
  kFootLeft,   // AnkleLeft - FootLeft
  kHipRight,
  kThighRight,
  kShinRight,
  kFootRight,
  kPartCount
};
constexpr std::uint8_t kNoPart = 255;  // a pixel that is not the person's

using Joints = std::array<formats::Vec3, 20>;  // Kinect v1 order, camera space, mm

std::string_view part_name(int part);  // "left forearm"
// An RGB colour per part for pictures: left parts warm, right parts cool, the midline grey.
std::array<std::uint8_t, 3> part_colour(int part);
// The part's left/right counterpart (a midline part: itself).
int mirrored_part(int part);

// The parts whose pixels may vote for a joint (bit p: part p): the bones that end at it or
// lie on its side of the body's middle, so that, say, a thigh pixel next to a hanging hand
// never learns to vote for the hand (and goes on voting for it when the hand is raised).
std::uint32_t parts_voting_for(int joint);

// The part of a surface point of the person whose skeleton is `joints`.
BodyPart label_point(const formats::Vec3& point_mm, const Joints& joints);

}  // namespace puppet::trainer::tracker

#include "jobs/user_torso.h"

#include "fixed/atan2.h"
#include "fixed/bits.h"
#include "fixed/rotate.h"
#include "fixed/rotvec.h"
#include "fixed/sincos.h"
#include "fixed/swing.h"
#include "fixed/vec3.h"

namespace puppet::rt {

namespace {

constexpr Vec3Q30 kUp = {0, kQ30One, 0};

// round(a * b / 2^30) for unit-sized a, b.
int32_t multiply_q30(int32_t a, int32_t b) {
  return static_cast<int32_t>(shift_right_round(int64_t{a} * b, 30));
}

Vec3Mm subtract(Vec3Mm a, Vec3Mm b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}

// The part of w (mm) perpendicular to the unit u, normalised, when it is at least 1 mm
// long. Worked on w's direction, so a short w keeps its precision: |w - (w.u) u| equals
// |w| |w' - (w'.u) u| for w' = w / |w|.
bool lateral_axis(Vec3Mm w, Vec3Q30 u, Vec3Q30* l) {
  const UnitVec3 dir = normalize_mm(w);
  if (!dir.valid) return false;
  const q30_t along = dot_q30(dir.v, u);
  const Vec3Q30 across = {dir.v.x - multiply_q30(along, u.x), dir.v.y - multiply_q30(along, u.y),
                          dir.v.z - multiply_q30(along, u.z)};
  const uint64_t length = uint64_t{length_mm(w)} * static_cast<uint32_t>(length_q30(across));
  if (length < (uint64_t{1} << 30)) return false;  // under 1 mm (mm times q30)
  *l = normalize_q30(across).v;
  return true;
}

}  // namespace

TorsoFrameQ30 user_torso_frame(const Vec3Mm* p) {
  // Twice the trunk, S - (H_l + H_r) / 2, is exact in integers; only its direction and the
  // 1 mm test (|2 trunk|^2 < 4 mm^2) are needed.
  const Vec3Mm shoulder = p[kUserShoulderCenter];
  const Vec3Mm hips = {p[kUserHipLeft].x + p[kUserHipRight].x,
                       p[kUserHipLeft].y + p[kUserHipRight].y,
                       p[kUserHipLeft].z + p[kUserHipRight].z};
  const Vec3Mm trunk2 = {2 * shoulder.x - hips.x, 2 * shoulder.y - hips.y, 2 * shoulder.z - hips.z};
  TorsoFrameQ30 frame{};
  frame.u = dot_mm(trunk2, trunk2) < 4 ? kUp : normalize_mm(trunk2).v;
  // Shoulders and hips both span the body; their sum is steadier than either.
  const Vec3Mm shoulders = subtract(p[kUserShoulderLeft], p[kUserShoulderRight]);
  const Vec3Mm hip_span = subtract(p[kUserHipLeft], p[kUserHipRight]);
  const Vec3Mm across = {shoulders.x + hip_span.x, shoulders.y + hip_span.y,
                         shoulders.z + hip_span.z};
  frame.l = {-kQ30One, 0, 0};
  if (!lateral_axis(across, frame.u, &frame.l) && !lateral_axis({-1000, 0, 0}, frame.u, &frame.l)) {
    lateral_axis({0, 0, 1000}, frame.u, &frame.l);  // u within 1 mrad of the X axis
  }
  frame.f = cross_q30(frame.l, frame.u);
  return frame;
}

void user_root_channels(const TorsoFrameQ30& torso, angle_q28_t out[3]) {
  // The torso's turn is a twist about +Y (heading) followed by the swing of +Y onto u
  // (lean). Undoing the lean puts l back in the horizontal plane, at R_y(psi) (-X).
  const Swing swing = swing_rotvec(kUp, torso.u);
  // u = -Y exactly: the half turn about -X (docs/fit.md).
  const RotVecQ28 lean = swing.axis_defined ? swing.rotvec : RotVecQ28{-kPiQ28, 0, 0};
  const RotVecQ28 undo = {negate_saturated(lean.x), negate_saturated(lean.y),
                          negate_saturated(lean.z)};
  const Vec3Q30 level = quat_rotate_q30(quat_from_rotvec(undo), torso.l);
  const angle_q28_t heading = atan2_q28(level.z, negate_saturated(level.x));
  const SinCosQ30 sc = sincos_q28(heading);
  // lean . (-cos, 0, sin) and lean . (-sin, 0, -cos): |lean| <= pi, so each sum of two
  // products stays within 2^61.
  out[0] = static_cast<int32_t>(
      shift_right_round(-int64_t{lean.x} * sc.cos + int64_t{lean.z} * sc.sin, 30));
  out[1] = static_cast<int32_t>(
      shift_right_round(-int64_t{lean.x} * sc.sin - int64_t{lean.z} * sc.cos, 30));
  out[2] = heading;
}

}  // namespace puppet::rt

// Swing parameters: how far and which way a unit direction d has turned away from a
// reference direction r, as the rotation vector of the minimal rotation (no twist) taking r
// to d, read on a fixed basis (a, b) perpendicular to r. docs/fit.md gives the formulas; the
// fixed-point runtime implements the same ones.
#pragma once

#include <Eigen/Core>

namespace puppet::trainer {

// r unit; a, b unit and perpendicular to r, right-handed with it: a x b = r.
struct SwingBasis {
  Eigen::Vector3d r, a, b;
};

// The basis rule: a is the coordinate axis e_k least aligned with r (smallest |r_k|, the
// lowest k on a tie) with its r component removed, normalised; b = r x a. r must be unit.
SwingBasis swing_basis(const Eigen::Vector3d& r);

// v = theta * n with theta = atan2(|r x d|, r . d) and n = (r x d) / |r x d|, computed as
// (r x d) * theta / sin(theta), which stays smooth through d = r. For d = -r (|r x d| below
// 1e-12) the value is pi * a. r, d unit; a is the basis' first axis.
Eigen::Vector3d swing_vector(const Eigen::Vector3d& r, const Eigen::Vector3d& d,
                             const Eigen::Vector3d& a);

// The rotation matrix of a rotation vector (Rodrigues), smooth through v = 0.
Eigen::Matrix3d rotation_matrix(const Eigen::Vector3d& v);

}  // namespace puppet::trainer

#include "tracker/synthetic/volume.h"

#include <algorithm>
#include <cmath>

#include "tracker/synthetic/vectors.h"

namespace puppet::trainer::tracker::synthetic {
namespace {

using formats::Vec3;

Vec3 local_of(const Volume& v, const Vec3& p) {
  const Vec3 d = p - v.origin;
  return {formats::dot(v.row[0], d), formats::dot(v.row[1], d), formats::dot(v.row[2], d)};
}

// The world box around the two end spheres (each an ellipsoid in the world), which bounds
// their convex hull.
void set_bounds(Volume& v) {
  Vec3 half0, half1;
  for (int k = 0; k < 3; ++k) {
    double s = 0;
    for (const Vec3& r : v.row) {
      const double scaled = r[k] / formats::dot(r, r);  // stretch * axis component
      s += scaled * scaled;
    }
    half0[k] = v.radius0 * std::sqrt(s);
    half1[k] = v.radius1 * std::sqrt(s);
  }
  const Vec3 axis = v.row[2] * (1.0 / formats::dot(v.row[2], v.row[2]));  // local z in world
  const Vec3 c1 = v.origin + axis * v.length;
  for (int k = 0; k < 3; ++k) {
    v.low[k] = std::min(v.origin[k] - half0[k], c1[k] - half1[k]);
    v.high[k] = std::max(v.origin[k] + half0[k], c1[k] + half1[k]);
  }
}

// The smaller root t > 0 of |o + t d - c|^2 = r^2, or kNoHit.
double sphere_hit(const Vec3& o, const Vec3& d, double cz, double r) {
  const Vec3 oc{o.x, o.y, o.z - cz};
  const double a = formats::dot(d, d), b = formats::dot(d, oc), c = formats::dot(oc, oc) - r * r;
  const double disc = b * b - a * c;
  if (disc < 0) return kNoHit;
  const double t = (-b - std::sqrt(disc)) / a;
  return t > 0 ? t : kNoHit;
}

}  // namespace

Volume round_cone(const Vec3& a, const Vec3& b, double ra, double rb) {
  return elliptic_round_cone(a, b, ra, rb, {1, 0, 0}, 1, 1);
}

Volume elliptic_round_cone(const Vec3& a, const Vec3& b, double ra, double rb, const Vec3& across,
                           double depth_ratio, double cap_ratio) {
  Volume v;
  const double length = formats::norm(b - a);
  const Vec3 z = unit_or(b - a, {0, 0, 1});
  const Vec3 x = perpendicular(z, across, std::fabs(z.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0});
  const Vec3 y = formats::cross(z, x);
  v.origin = a;
  v.row[0] = x;
  v.row[1] = y * (1.0 / depth_ratio);
  v.row[2] = z * (1.0 / cap_ratio);
  v.length = length / cap_ratio;
  v.radius0 = ra;
  v.radius1 = rb;
  set_bounds(v);
  return v;
}

Volume ellipsoid(const Vec3& centre, const Vec3& x, const Vec3& y, const Vec3& z,
                 const Vec3& semi) {
  Volume v;
  v.origin = centre;
  v.row[0] = x * (1.0 / semi.x);
  v.row[1] = y * (1.0 / semi.y);
  v.row[2] = z * (1.0 / semi.z);
  v.length = 0;
  v.radius0 = v.radius1 = 1;
  set_bounds(v);
  return v;
}

double first_hit(const Volume& v, const Vec3& dir) {
  const Vec3 o = local_of(v, {0, 0, 0});
  const Vec3 d{formats::dot(v.row[0], dir), formats::dot(v.row[1], dir),
               formats::dot(v.row[2], dir)};
  const double r0 = v.radius0, r1 = v.radius1, len = v.length;
  double best = std::min(sphere_hit(o, d, 0, r0), sphere_hit(o, d, len, r1));
  if (len <= std::fabs(r0 - r1)) return best;  // one sphere holds the other
  // The tangent cone: cos(a) * rho + sin(a) * z = r0, between the tangent circles
  // z in [r0 sin(a), len + r1 sin(a)], on the nappe where r0 - sin(a) z >= 0.
  const double s = (r0 - r1) / len, c2 = 1 - s * s;
  const double k = r0 - s * o.z, m = s * d.z;
  const double qa = c2 * (d.x * d.x + d.y * d.y) - m * m;
  const double qb = c2 * (o.x * d.x + o.y * d.y) + k * m;
  const double qc = c2 * (o.x * o.x + o.y * o.y) - k * k;
  const auto consider = [&](double t) {
    if (!(t > 0) || t >= best) return;
    const double z = o.z + t * d.z;
    if (z < r0 * s || z > len + r1 * s || k - m * t < 0) return;
    best = t;
  };
  if (std::fabs(qa) < 1e-14 * (c2 * formats::dot(d, d) + m * m)) {
    if (qb != 0) consider(-qc / (2 * qb));
    return best;
  }
  const double disc = qb * qb - qa * qc;
  if (disc < 0) return best;
  const double root = std::sqrt(disc);
  consider((-qb - root) / qa);
  consider((-qb + root) / qa);
  return best;
}

bool contains(const Volume& v, const Vec3& p, double slack) {
  const Vec3 q = local_of(v, p);
  const double r0 = v.radius0 + slack, r1 = v.radius1 + slack, len = v.length;
  const double rho2 = q.x * q.x + q.y * q.y;
  if (rho2 + q.z * q.z <= r0 * r0) return true;
  const double dz = q.z - len;
  if (rho2 + dz * dz <= r1 * r1) return true;
  if (len <= std::fabs(r0 - r1)) return false;
  const double s = (r0 - r1) / len, c = std::sqrt(1 - s * s);
  return q.z >= r0 * s && q.z <= len + r1 * s && c * std::sqrt(rho2) + s * q.z <= r0;
}

}  // namespace puppet::trainer::tracker::synthetic

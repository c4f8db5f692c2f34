#pragma once
// Vocabulary types shared by every Tumble module: Eigen in double precision, SI units.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tumble {

/// A column 3-vector of doubles: a position (m), velocity (m/s), force (N) or the like.
using Vec3 = Eigen::Vector3d;
/// A 3x3 matrix of doubles: a rotation (unitless) or an inertia tensor (kg m^2).
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;  ///< Unit quaternion, body to world.

/// m: no coordinate may exceed this. Far beyond any scene, and well inside what the broadphase's
/// tree arithmetic and libccd's iterations survive (both fail past about 1e150 m).
inline constexpr double kMaxCoordinate = 1e7;

/// A rigid placement: a point and an orientation (body to world).
struct Pose {
  Vec3 position = Vec3::Zero();         ///< m
  Quat orientation = Quat::Identity();  ///< unitless, unit norm

  /// Maps a point given in this pose's local frame to the parent frame.
  Vec3 transformPoint(const Vec3& local) const { return position + orientation * local; }
  /// Composition: `this * child` places `child` (given in this frame) in the parent frame.
  Pose operator*(const Pose& child) const {
    return {transformPoint(child.position), orientation * child.orientation};
  }
  /// Maps a point given in the parent frame into this pose's local frame.
  Vec3 inverseTransformPoint(const Vec3& parent) const {
    return orientation.conjugate() * (parent - position);
  }
  /// The pose that undoes this one: `p.inverse() * p` is the identity.
  Pose inverse() const {
    const Quat back = orientation.conjugate();
    return {back * (-position), back};
  }
};

/// The cross-product matrix: `skew(a) * b == a.cross(b)`.
inline Mat3 skew(const Vec3& a) {
  Mat3 m;
  // Laid out as the matrix's three rows.
  // clang-format off
  m << 0.0, -a.z(), a.y(),
       a.z(), 0.0, -a.x(),
       -a.y(), a.x(), 0.0;
  // clang-format on
  return m;
}

/// True when no component is NaN or infinite.
inline bool isFinite(const Vec3& v) { return v.allFinite(); }
/// True when none of w, x, y, z is NaN or infinite (the norm is not checked).
inline bool isFinite(const Quat& q) { return q.coeffs().allFinite(); }

}  // namespace tumble

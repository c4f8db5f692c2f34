#pragma once
// A high-accuracy reference for torque-free rotation: classical RK4 on Euler's equations in body
// space together with the orientation quaternion, at a step far below the one under test.

#include <cmath>
#include <vector>

#include "tumble/math.h"

namespace tumble::catalog {

struct RotationState {
  Quat orientation = Quat::Identity();  // body to world
  Vec3 bodyOmega = Vec3::Zero();        // rad/s, body frame
};

inline RotationState rotationDerivative(const RotationState& s, const Vec3& inertia) {
  // I dw/dt = -w x (I w);  dq/dt = 1/2 q [0, w_body]
  const Vec3 l = inertia.cwiseProduct(s.bodyOmega);
  RotationState d;
  d.bodyOmega = -s.bodyOmega.cross(l).cwiseQuotient(inertia);
  const Quat omegaQuat(0.0, s.bodyOmega.x(), s.bodyOmega.y(), s.bodyOmega.z());
  d.orientation.coeffs() = 0.5 * (s.orientation * omegaQuat).coeffs();
  return d;
}

inline RotationState addScaled(const RotationState& s, const RotationState& d, double h) {
  RotationState r;
  r.orientation.coeffs() = s.orientation.coeffs() + h * d.orientation.coeffs();
  r.bodyOmega = s.bodyOmega + h * d.bodyOmega;
  return r;
}

inline RotationState rk4Step(const RotationState& s, const Vec3& inertia, double h) {
  const RotationState k1 = rotationDerivative(s, inertia);
  const RotationState k2 = rotationDerivative(addScaled(s, k1, h / 2), inertia);
  const RotationState k3 = rotationDerivative(addScaled(s, k2, h / 2), inertia);
  const RotationState k4 = rotationDerivative(addScaled(s, k3, h), inertia);
  RotationState next;
  next.orientation.coeffs() =
      s.orientation.coeffs() + h / 6 *
                                   (k1.orientation.coeffs() + 2 * k2.orientation.coeffs() +
                                    2 * k3.orientation.coeffs() + k4.orientation.coeffs());
  next.bodyOmega =
      s.bodyOmega + h / 6 * (k1.bodyOmega + 2 * k2.bodyOmega + 2 * k3.bodyOmega + k4.bodyOmega);
  next.orientation.normalize();
  return next;
}

/// Samples the reference every `sampleInterval` seconds up to `duration`, integrating at `h`.
/// `sampleInterval` must be a whole multiple of `h`.
inline std::vector<RotationState> referenceTrajectory(RotationState state, const Vec3& inertia,
                                                      double duration, double sampleInterval,
                                                      double h) {
  const long substeps = std::lround(sampleInterval / h);
  const long samples = std::lround(duration / sampleInterval);
  std::vector<RotationState> out;
  out.reserve(static_cast<std::size_t>(samples) + 1);
  out.push_back(state);
  const double step = sampleInterval / static_cast<double>(substeps);
  for (long i = 0; i < samples; ++i) {
    for (long k = 0; k < substeps; ++k) state = rk4Step(state, inertia, step);
    out.push_back(state);
  }
  return out;
}

/// Times (s) at which the body's axis `bodyAxis` crosses the plane normal to `worldDirection`,
/// found by linear interpolation between samples spaced `dt` apart.
template <typename OrientationAt>
std::vector<double> flipTimes(std::size_t samples, double dt, const Vec3& bodyAxis,
                              const Vec3& worldDirection, OrientationAt orientationAt) {
  std::vector<double> times;
  double previous = worldDirection.dot(orientationAt(0) * bodyAxis);
  for (std::size_t i = 1; i < samples; ++i) {
    const double current = worldDirection.dot(orientationAt(i) * bodyAxis);
    if ((previous > 0.0) != (current > 0.0)) {
      const double fraction = previous / (previous - current);
      times.push_back((static_cast<double>(i - 1) + fraction) * dt);
    }
    previous = current;
  }
  return times;
}

/// Mean time between successive crossings: half the flip period.
inline double meanInterval(const std::vector<double>& times) {
  if (times.size() < 2) return 0.0;
  return (times.back() - times.front()) / static_cast<double>(times.size() - 1);
}

/// The angle (rad) of the rotation that takes `a` to `b`.
inline double rotationAngleBetween(const Quat& a, const Quat& b) { return a.angularDistance(b); }

}  // namespace tumble::catalog

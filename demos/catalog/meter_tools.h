#pragma once
// Small measurements several meters share.

#include <algorithm>
#include <cmath>
#include <vector>

#include "scene_spec.h"

namespace tumble::catalog {

/// The angle (rad) between a body's local +y axis and the world's +y axis.
inline double tiltFromUp(const Eigen::Quaterniond& orientation) {
  const double cosine = (orientation * Eigen::Vector3d::UnitY()).dot(Eigen::Vector3d::UnitY());
  return std::acos(std::clamp(cosine, -1.0, 1.0));
}

/// The angle (rad) of the rotation between two orientations.
inline double rotationBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

/// Total kinetic energy (J) of the dynamic bodies among `states`, with their specs.
inline double kineticEnergy(const std::vector<BodySpec>& bodies,
                            const std::vector<BodyState>& states) {
  double energy = 0.0;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].mass <= 0.0) continue;
    const BodyState& s = states[i];
    const Eigen::Vector3d bodyOmega = s.orientation.conjugate() * s.angularVelocity;
    energy += 0.5 * bodies[i].mass * s.linearVelocity.squaredNorm() +
              0.5 * bodyOmega.dot(bodies[i].principalInertia.cwiseProduct(bodyOmega));
  }
  return energy;
}

/// Total linear momentum (kg m/s) of the dynamic bodies.
inline Eigen::Vector3d linearMomentum(const std::vector<BodySpec>& bodies,
                                      const std::vector<BodyState>& states) {
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].mass > 0.0) momentum += bodies[i].mass * states[i].linearVelocity;
  return momentum;
}

/// A body's spin angular momentum about its centre of mass, world frame: R I_b R^T w.
inline Eigen::Vector3d spinMomentum(const BodySpec& body, const BodyState& state) {
  const Eigen::Vector3d bodyOmega = state.orientation.conjugate() * state.angularVelocity;
  return state.orientation * body.principalInertia.cwiseProduct(bodyOmega);
}

}  // namespace tumble::catalog

#pragma once
// Numerical integration of a solid's mass properties, independent of Tumble's closed forms:
// Gauss-Legendre rules in the radial and axial directions (exact for the polynomial integrands
// that appear) and uniform sampling in angle (exact for the low-order trigonometric terms).

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "tumble/math.h"

namespace tumble::testing {

struct QuadratureRule {
  std::vector<double> nodes;    // on [-1, 1]
  std::vector<double> weights;  // sum to 2
};

/// n-point Gauss-Legendre rule by Newton's method on the Legendre polynomial.
inline QuadratureRule gaussLegendre(int n) {
  QuadratureRule rule;
  for (int i = 0; i < n; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double derivative = 0.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0;
      double p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double pk = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = pk;
      }
      derivative = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / derivative;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    rule.nodes.push_back(x);
    rule.weights.push_back(2.0 / ((1.0 - x * x) * derivative * derivative));
  }
  return rule;
}

/// Accumulates mass, first moment and second moment from weighted point masses.
struct MomentAccumulator {
  double mass = 0.0;
  Vec3 firstMoment = Vec3::Zero();
  Mat3 secondMoment = Mat3::Zero();  // sum of m p p^T

  void add(const Vec3& p, double m) {
    mass += m;
    firstMoment += m * p;
    secondMoment += m * p * p.transpose();
  }
  Vec3 centreOfMass() const { return firstMoment / mass; }
  /// Inertia tensor about `point`.
  Mat3 inertiaAbout(const Vec3& point) const {
    // Shift the second moment to `point`, then I = tr(S) 1 - S.
    const Mat3 shifted = secondMoment - firstMoment * point.transpose() -
                         point * firstMoment.transpose() + mass * point * point.transpose();
    return shifted.trace() * Mat3::Identity() - shifted;
  }
};

/// A solid cone in Tumble's shape frame (axis +y, base at -h/2, apex at +h/2), density 1.
inline MomentAccumulator integrateSolidCone(double radius, double height, int n = 12) {
  const QuadratureRule rule = gaussLegendre(n);
  const int angles = 32;
  MomentAccumulator acc;
  for (int iy = 0; iy < n; ++iy) {
    const double y = 0.5 * height * rule.nodes[iy];
    const double sectionRadius = radius * (0.5 * height - y) / height;
    for (int is = 0; is < n; ++is) {
      const double s = 0.5 * (rule.nodes[is] + 1.0) * sectionRadius;
      for (int k = 0; k < angles; ++k) {
        const double theta = 2.0 * std::numbers::pi * k / angles;
        const double dV = (0.5 * height * rule.weights[iy]) *
                          (0.5 * sectionRadius * rule.weights[is]) * s *
                          (2.0 * std::numbers::pi / angles);
        acc.add(Vec3(s * std::cos(theta), y, s * std::sin(theta)), dV);
      }
    }
  }
  return acc;
}

/// A solid box of the given half extents centred at the origin, density 1.
inline MomentAccumulator integrateSolidBox(const Vec3& halfExtents,
                                           const Quat& rotation = Quat::Identity(), int n = 4) {
  const QuadratureRule rule = gaussLegendre(n);
  MomentAccumulator acc;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vec3 p(halfExtents.x() * rule.nodes[i], halfExtents.y() * rule.nodes[j],
                     halfExtents.z() * rule.nodes[k]);
        const double dV = halfExtents.prod() * rule.weights[i] * rule.weights[j] * rule.weights[k];
        acc.add(rotation * p, dV);
      }
  return acc;
}

/// A spherical shell between radii `inner` and `outer`, density 1 (inner = 0: a solid ball).
inline MomentAccumulator integrateSphericalShell(double inner, double outer, int n = 10) {
  const QuadratureRule rule = gaussLegendre(n);
  const int angles = 32;
  MomentAccumulator acc;
  for (int ir = 0; ir < n; ++ir) {
    const double r = inner + 0.5 * (rule.nodes[ir] + 1.0) * (outer - inner);
    for (int iu = 0; iu < n; ++iu) {
      const double u = rule.nodes[iu];  // cos(polar angle)
      const double sinPolar = std::sqrt(1.0 - u * u);
      for (int k = 0; k < angles; ++k) {
        const double phi = 2.0 * std::numbers::pi * k / angles;
        const double dV = 0.5 * (outer - inner) * rule.weights[ir] * r * r * rule.weights[iu] *
                          (2.0 * std::numbers::pi / angles);
        acc.add(r * Vec3(sinPolar * std::cos(phi), u, sinPolar * std::sin(phi)), dV);
      }
    }
  }
  return acc;
}

/// A thin spherical surface of radius r with unit mass per area.
inline MomentAccumulator integrateSphereSurface(double r, int n = 10) {
  const QuadratureRule rule = gaussLegendre(n);
  const int angles = 32;
  MomentAccumulator acc;
  for (int iu = 0; iu < n; ++iu) {
    const double u = rule.nodes[iu];
    const double sinPolar = std::sqrt(1.0 - u * u);
    for (int k = 0; k < angles; ++k) {
      const double phi = 2.0 * std::numbers::pi * k / angles;
      acc.add(r * Vec3(sinPolar * std::cos(phi), u, sinPolar * std::sin(phi)),
              r * r * rule.weights[iu] * (2.0 * std::numbers::pi / angles));
    }
  }
  return acc;
}

}  // namespace tumble::testing

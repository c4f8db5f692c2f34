#include "tumble/mass_properties.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "tumble/error.h"

namespace tumble {
namespace {

void requirePositive(double value, const char* field, const char* what) {
  if (!std::isfinite(value) || value <= 0.0) {
    detail::throwField(field, value,
                       std::string(what) + " must be a finite number greater than zero");
  }
}

// `field = value` is what the caller gave (a mass or a density); `mass` is what it comes to.
void requireMassInRange(double mass, const std::string& field, double value) {
  if (mass < kMinMass || mass > kMaxMass) {
    std::ostringstream reason;
    reason << "gives a mass of " << std::setprecision(17) << mass << std::setprecision(6)
           << " kg, outside the accepted [" << kMinMass << ", " << kMaxMass << "] kg";
    detail::throwField(field, value, reason.str());
  }
}

// Checked after the formulas: a legal mass on a legal size can still give a moment whose inverse
// is not a normal double (1e-12 kg on a 1e-20 m sphere).
void requireMomentsInRange(const Vec3& moments, const std::string& field, double value) {
  for (int i = 0; i < 3; ++i) {
    if (!(moments[i] >= kMinMoment && moments[i] <= kMaxMoment)) {
      std::ostringstream reason;
      reason << "gives a principal moment of " << std::setprecision(17) << moments[i]
             << std::setprecision(6) << " kg m^2 about axis " << i << ", outside the accepted ["
             << kMinMoment << ", " << kMaxMoment << "] kg m^2";
      detail::throwField(field, value, reason.str());
    }
  }
}

// Only a sphere can be a thin shell; every other shape's formula is a solid's.
void requireSolid(const collision::Shape& shape, MassDistribution distribution) {
  if (distribution == MassDistribution::ThinShell) {
    throw Error(
        std::string("mass_distribution = thin_shell: only a sphere can be a thin shell, not a ") +
        collision::shapeName(shape));
  }
}

MassProperties formulaFor(const collision::Shape& shape, MassDistribution distribution,
                          double mass) {
  return collision::visitShape(
      shape,
      [&](const collision::Sphere& sphere) {
        return distribution == MassDistribution::ThinShell ? hollowSphereMass(mass, sphere.radius)
                                                           : solidSphereMass(mass, sphere.radius);
      },
      [&](const collision::Box& box) {
        requireSolid(shape, distribution);
        return solidCuboidMass(mass, box.halfExtents);
      },
      [&](const collision::Cone& cone) {
        requireSolid(shape, distribution);
        return solidConeMass(mass, cone.radius, cone.height);
      });
}

// The one path both entry points take, so that a density is blamed for the mass it implies.
MassProperties checkedProperties(const collision::Shape& shape, MassDistribution distribution,
                                 double mass, const char* field, double value) {
  requireMassInRange(mass, field, value);
  const MassProperties properties = formulaFor(shape, distribution, mass);
  requireMomentsInRange(properties.principalInertia, field, value);
  return properties;
}

}  // namespace

MassProperties solidSphereMass(double mass, double radius) {
  return {mass, Vec3::Constant(0.4 * mass * radius * radius)};
}

MassProperties hollowSphereMass(double mass, double radius) {
  return {mass, Vec3::Constant(2.0 / 3.0 * mass * radius * radius)};
}

MassProperties solidCuboidMass(double mass, const Vec3& halfExtents) {
  const Vec3 full2 = (2.0 * halfExtents).cwiseAbs2();
  return {mass, Vec3(full2.y() + full2.z(), full2.x() + full2.z(), full2.x() + full2.y()) *
                    (mass / 12.0)};
}

MassProperties solidConeMass(double mass, double radius, double height) {
  const double axial = 0.3 * mass * radius * radius;
  const double perpendicular = 0.15 * mass * radius * radius + 0.0375 * mass * height * height;
  // The cone's axis is local y.
  return {mass, Vec3(perpendicular, axial, perpendicular)};
}

MassProperties massPropertiesOf(const collision::Shape& shape, MassDistribution distribution,
                                double mass) {
  collision::validate(shape);
  requirePositive(mass, "mass", "a mass");
  return checkedProperties(shape, distribution, mass, "mass", mass);
}

MassProperties massPropertiesFromDensity(const collision::Shape& shape,
                                         MassDistribution distribution, double density) {
  collision::validate(shape);
  requirePositive(density, "density", "a density");
  if (distribution == MassDistribution::ThinShell) {
    throw Error("density: a thin shell has no volume, so give its mass instead");
  }
  return checkedProperties(shape, distribution, density * collision::volume(shape), "density",
                           density);
}

void validate(const MassProperties& properties, const char* field) {
  const std::string prefix(field);
  requirePositive(properties.mass, (prefix + ".mass").c_str(), "a mass");
  requireMassInRange(properties.mass, prefix + ".mass", properties.mass);
  const Vec3& moments = properties.principalInertia;
  for (int i = 0; i < 3; ++i) {
    const std::string field = prefix + ".principal_inertia[" + std::to_string(i) + "]";
    requirePositive(moments[i], field.c_str(), "a principal moment");
    if (moments[i] < kMinMoment || moments[i] > kMaxMoment) {
      std::ostringstream reason;
      reason << "outside the accepted [" << kMinMoment << ", " << kMaxMoment << "] kg m^2";
      detail::throwField(field, moments[i], reason.str());
    }
  }
  for (int i = 0; i < 3; ++i) {
    const double others = moments[(i + 1) % 3] + moments[(i + 2) % 3];
    // A small relative allowance keeps flat plates (I_z = I_x + I_y exactly) legal.
    if (moments[i] > others * (1.0 + 1e-12)) {
      detail::throwField(prefix + ".principal_inertia[" + std::to_string(i) + "]", moments[i],
                         "exceeds the sum of the other two moments, which no real body does");
    }
  }
}

}  // namespace tumble

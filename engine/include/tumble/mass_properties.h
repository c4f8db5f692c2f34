#pragma once
// Mass and inertia about the centre of mass, in the body's principal frame.
//
// Every shape Tumble knows is symmetric about its own axes, so its inertia tensor is diagonal in
// the shape frame and only the three principal moments are stored. Formulas take full edge lengths
// where the literature does; the cuboid helper takes half extents to match collision::Box.

#include "tumble/collision/shape.h"
#include "tumble/math.h"

namespace tumble {

/// What the dynamics needs of a body's matter: its mass and its three principal moments.
struct MassProperties {
  double mass = 1.0;                            ///< kg
  Vec3 principalInertia = Vec3::Constant(1.0);  ///< kg m^2, about the centre of mass
};

/// Accepted masses, kg. Wide enough for a grain of dust and a ship, narrow enough that the
/// inverse mass, the impulse m v and the energy m v^2 / 2 stay finite at any speed below 1e140 m/s
/// and any accepted size: a 1e308 kg body landing on a floor needed an impulse beyond the largest
/// double, and a 5e-309 kg one an infinite inverse mass.
inline constexpr double kMinMass = 1e-12;  ///< kg, the lightest body accepted
inline constexpr double kMaxMass = 1e15;   ///< kg, the heaviest body accepted
/// Accepted principal moments, kg m^2: the heaviest body at the largest size stays below the top
/// bound (1e15 kg at 2e5 m is 7e24), and the inverse of the bottom one stays a normal double.
inline constexpr double kMinMoment = 1e-40;  ///< kg m^2, the smallest principal moment accepted
inline constexpr double kMaxMoment = 1e30;   ///< kg m^2, the largest principal moment accepted

/// How mass is spread over a shape. A thin shell exists for spheres only.
enum class MassDistribution { Solid, ThinShell };

MassProperties solidSphereMass(double mass, double radius);   ///< I = 2/5 m r^2
MassProperties hollowSphereMass(double mass, double radius);  ///< thin shell, I = 2/3 m r^2
MassProperties solidCuboidMass(double mass, const Vec3& halfExtents);  ///< I_x = m (y^2+z^2)/12
/// About the centroid, which lies h/4 above the base: I_axis = 3/10 m r^2,
/// I_perp = 3/20 m r^2 + 3/80 m h^2.
MassProperties solidConeMass(double mass, double radius, double height);

/// Mass properties of `shape` with the given total mass. Throws tumble::Error for a mass outside
/// [kMinMass, kMaxMass], a non-positive or non-finite size, moments outside
/// [kMinMoment, kMaxMoment], or a thin shell on anything but a sphere.
MassProperties massPropertiesOf(const collision::Shape& shape, MassDistribution distribution,
                                double mass);

/// Mass properties of a solid `shape` of uniform density (kg/m^3). A thin shell has no volume, so
/// it takes a mass, not a density. Throws tumble::Error, naming the density, when density times
/// volume falls outside [kMinMass, kMaxMass] or the moments outside [kMinMoment, kMaxMoment].
MassProperties massPropertiesFromDensity(const collision::Shape& shape,
                                         MassDistribution distribution, double density);

/// Throws tumble::Error unless the mass is in [kMinMass, kMaxMass], the moments are in
/// [kMinMoment, kMaxMoment] and they satisfy the triangle inequality that every real body obeys
/// (I_a + I_b >= I_c).
void validate(const MassProperties& properties, const char* field = "mass_properties");

}  // namespace tumble

// Inertia tensors against the closed forms and against an independent numerical integration of
// each solid. The quadrature is exact for these polynomial integrands up to round-off, so the
// comparisons use a relative tolerance of 1e-10: far above round-off, far below any formula slip
// (the chapter's cone error is 40% of I_perp).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/expect_error.h"
#include "support/quadrature.h"
#include "tumble/error.h"
#include "tumble/mass_properties.h"

namespace tumble {
namespace {

using testing::integrateSolidBox;
using testing::integrateSolidCone;
using testing::integrateSphereSurface;
using testing::integrateSphericalShell;

constexpr double kRelative = 1e-10;

void expectDiagonalTensor(const Mat3& numeric, double mass, const MassProperties& props) {
  // Scale the numeric tensor (density 1) to the requested mass before comparing.
  const Mat3 scaled = numeric * (props.mass / mass);
  const double scale = props.principalInertia.maxCoeff();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(scaled(i, i), props.principalInertia[i], kRelative * scale) << "axis " << i;
    for (int j = 0; j < 3; ++j) {
      if (i != j) {
        EXPECT_NEAR(scaled(i, j), 0.0, kRelative * scale) << i << "," << j;
      }
    }
  }
}

TEST(MassProperties, SolidSphereMatchesFormulaAndIntegration) {
  const double m = 3.0, r = 0.7;
  const MassProperties props = solidSphereMass(m, r);
  EXPECT_DOUBLE_EQ(props.principalInertia.x(), 0.4 * m * r * r);
  const auto solid = integrateSphericalShell(0.0, r);
  EXPECT_NEAR(solid.mass, 4.0 / 3.0 * std::numbers::pi * r * r * r, 1e-12);
  expectDiagonalTensor(solid.inertiaAbout(Vec3::Zero()), solid.mass, props);
}

TEST(MassProperties, HollowSphereIsTheThinShellLimit) {
  const double m = 2.0, r = 0.5;
  const MassProperties props = hollowSphereMass(m, r);
  EXPECT_DOUBLE_EQ(props.principalInertia.y(), 2.0 / 3.0 * m * r * r);
  const auto surface = integrateSphereSurface(r);
  expectDiagonalTensor(surface.inertiaAbout(Vec3::Zero()), surface.mass, props);
  // A shell 1e-4 of the radius thick is within about 1e-4 of the thin-shell value.
  const auto thick = integrateSphericalShell(r * (1 - 1e-4), r);
  const double thickMoment = thick.inertiaAbout(Vec3::Zero())(0, 0) * m / thick.mass;
  EXPECT_NEAR(thickMoment / props.principalInertia.x(), 1.0, 2e-4);
}

TEST(MassProperties, CuboidMatchesFormulaAndIntegration) {
  const double m = 5.0;
  const Vec3 half(0.5, 1.0, 1.5);  // full sides 1 x 2 x 3
  const MassProperties props = solidCuboidMass(m, half);
  EXPECT_DOUBLE_EQ(props.principalInertia.x(), m * (4.0 + 9.0) / 12.0);
  EXPECT_DOUBLE_EQ(props.principalInertia.y(), m * (1.0 + 9.0) / 12.0);
  EXPECT_DOUBLE_EQ(props.principalInertia.z(), m * (1.0 + 4.0) / 12.0);
  const auto box = integrateSolidBox(half);
  expectDiagonalTensor(box.inertiaAbout(Vec3::Zero()), box.mass, props);
}

TEST(MassProperties, ConeCentreOfMassIsAQuarterOfTheHeightAboveTheBase) {
  const double r = 0.5, h = 1.2;
  const auto cone = integrateSolidCone(r, h);
  EXPECT_NEAR(cone.mass, std::numbers::pi * r * r * h / 3.0, 1e-12);
  const Vec3 com = cone.centreOfMass();
  EXPECT_NEAR(com.y() - (-0.5 * h), h / 4.0, 1e-12);
  EXPECT_NEAR(com.x(), 0.0, 1e-12);
  EXPECT_NEAR(com.z(), 0.0, 1e-12);
  EXPECT_TRUE(collision::centroid(collision::Cone{r, h}).isApprox(com, 1e-12));
}

TEST(MassProperties, ConeInertiaAboutItsCentreOfMass) {
  const double m = 2.0, r = 0.5, h = 1.2;
  const MassProperties props = solidConeMass(m, r, h);
  EXPECT_DOUBLE_EQ(props.principalInertia.y(), 0.3 * m * r * r);
  EXPECT_DOUBLE_EQ(props.principalInertia.x(), 3.0 / 20.0 * m * r * r + 3.0 / 80.0 * m * h * h);
  const auto cone = integrateSolidCone(r, h);
  expectDiagonalTensor(cone.inertiaAbout(cone.centreOfMass()), cone.mass, props);
}

TEST(MassProperties, TheChaptersConeFormulaIsTheMomentAboutTheBase) {
  // 3/20 m r^2 + 1/10 m h^2 is what the chapter integrates with. The numbers say it is the moment
  // about an axis through the centre of the base, not about the apex and not about the centroid.
  const double m = 1.0, r = 0.5, h = 1.2;
  const double chapter = 3.0 / 20.0 * m * r * r + 1.0 / 10.0 * m * h * h;
  const auto cone = integrateSolidCone(r, h);
  const double scale = m / cone.mass;
  const Vec3 baseCentre(0.0, -0.5 * h, 0.0), apex(0.0, 0.5 * h, 0.0);
  EXPECT_NEAR(cone.inertiaAbout(baseCentre)(0, 0) * scale, chapter, kRelative * chapter);
  const double aboutApex = cone.inertiaAbout(apex)(0, 0) * scale;
  const double aboutCentroid = cone.inertiaAbout(cone.centreOfMass())(0, 0) * scale;
  EXPECT_GT(std::abs(aboutApex - chapter), 0.1 * chapter);
  EXPECT_GT(std::abs(aboutCentroid - chapter), 0.1 * chapter);
  // Parallel-axis theorem: base = centroid + m (h/4)^2.
  EXPECT_NEAR(chapter, solidConeMass(m, r, h).principalInertia.x() + m * (h / 4) * (h / 4), 1e-12);
}

TEST(MassProperties, DensityTimesVolumeGivesTheMass) {
  const double density = 800.0;
  const MassProperties cone =
      massPropertiesFromDensity(collision::Cone{0.5, 1.0}, MassDistribution::Solid, density);
  EXPECT_NEAR(cone.mass, density * std::numbers::pi * 0.25 / 3.0, 1e-9);
  const MassProperties box = massPropertiesFromDensity(collision::Box{Vec3(0.5, 1.0, 1.5)},
                                                       MassDistribution::Solid, density);
  EXPECT_DOUBLE_EQ(box.mass, density * 6.0);
  const MassProperties ball =
      massPropertiesFromDensity(collision::Sphere{0.5}, MassDistribution::Solid, density);
  EXPECT_NEAR(ball.mass, density * 4.0 / 3.0 * std::numbers::pi * 0.125, 1e-9);
}

TEST(MassProperties, ThinShellOnlyForSpheresAndOnlyByMass) {
  EXPECT_THROW(massPropertiesOf(collision::Box{}, MassDistribution::ThinShell, 1.0), Error);
  EXPECT_THROW(massPropertiesFromDensity(collision::Sphere{}, MassDistribution::ThinShell, 1.0),
               Error);
}

TEST(MassProperties, RejectsImpossibleInertia) {
  const MassProperties impossible{1.0, Vec3(1.0, 1.0, 2.5)};  // 2.5 > 1 + 1
  EXPECT_TRUE(testing::throwsErrorMentioning([&] { validate(impossible); },
                                             {"principal_inertia[2]", "2.5"}));
  const MassProperties flatPlate{1.0, Vec3(1.0, 2.0, 3.0)};  // I_z = I_x + I_y: legal
  EXPECT_NO_THROW(validate(flatPlate));
  const MassProperties negative{1.0, Vec3(1.0, -1.0, 1.0)};
  EXPECT_TRUE(
      testing::throwsErrorMentioning([&] { validate(negative); }, {"principal_inertia[1]", "-1"}));
}

}  // namespace
}  // namespace tumble

// The built-in scenes say what their descriptions promise: stacks exactly touching, the floor's
// top at y = 0, the slope's angle, the cradle's spacing. Checked on the scene, before any step.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>
#include <variant>

#include "builtin_scenes.h"

namespace tumble {
namespace {

using testing::loadBuiltinScene;

const BodyDef& named(const Scene& scene, const std::string& name) {
  for (const BodyDef& def : scene.bodies) {
    if (def.name == name) return def;
  }
  throw std::runtime_error("no body named " + name + " in " + scene.name);
}

Vec3 halfExtents(const BodyDef& def) { return std::get<collision::Box>(def.shape).halfExtents; }

std::vector<const BodyDef*> dynamicBodies(const Scene& scene) {
  std::vector<const BodyDef*> out;
  for (const BodyDef& def : scene.bodies) {
    if (def.type == BodyType::Dynamic) out.push_back(&def);
  }
  return out;
}

void expectFloorAtZero(const Scene& scene) {
  const BodyDef& floor = named(scene, "floor");
  EXPECT_EQ(floor.type, BodyType::Static);
  EXPECT_EQ(floor.position.y() + halfExtents(floor).y(), 0.0);
  EXPECT_GE(halfExtents(floor).x(), 20.0);
  EXPECT_GE(halfExtents(floor).z(), 20.0);
}

TEST(SceneContents, TowerIsTenUnitCubesExactlyTouching) {
  const Scene scene = loadBuiltinScene("tower");
  expectFloorAtZero(scene);
  const auto cubes = dynamicBodies(scene);
  ASSERT_EQ(cubes.size(), 10u);
  double top = 0.0;
  for (const BodyDef* cube : cubes) {
    EXPECT_EQ(halfExtents(*cube), Vec3::Constant(0.5));
    EXPECT_EQ(cube->position.y() - 0.5, top);  // bottom face on the top face below
    EXPECT_EQ(cube->position.x(), 0.0);
    top = cube->position.y() + 0.5;
  }
}

TEST(SceneContents, PyramidHas55UnitCubesOnABaseOf10) {
  const Scene scene = loadBuiltinScene("pyramid");
  expectFloorAtZero(scene);
  const auto cubes = dynamicBodies(scene);
  ASSERT_EQ(cubes.size(), 55u);
  int onFloor = 0;
  for (const BodyDef* cube : cubes) {
    EXPECT_EQ(halfExtents(*cube), Vec3::Constant(0.5));
    const double layer = cube->position.y() - 0.5;
    EXPECT_EQ(layer, std::round(layer)) << cube->name << " floats between layers";
    onFloor += layer == 0.0;
  }
  EXPECT_EQ(onFloor, 10);
}

TEST(SceneContents, DzhanibekovBoxSpinsAboutItsIntermediateAxis) {
  const Scene scene = loadBuiltinScene("dzhanibekov");
  EXPECT_EQ(scene.settings.gravity, Vec3::Zero());
  ASSERT_EQ(scene.bodies.size(), 1u);
  const BodyDef& box = scene.bodies[0];
  EXPECT_EQ(halfExtents(box), Vec3(0.5, 1.0, 1.5));
  EXPECT_EQ(box.mass, 1.0);
  EXPECT_EQ(box.angularVelocity, Vec3(0.01, 5.0, 0.01));
}

TEST(SceneContents, CradleBallsTouchAndTheFirstMovesIntoTheRow) {
  const Scene scene = loadBuiltinScene("cradle");
  const auto balls = dynamicBodies(scene);
  ASSERT_EQ(balls.size(), 5u);
  const double radius = std::get<collision::Sphere>(balls[0]->shape).radius;
  for (std::size_t i = 0; i < balls.size(); ++i) {
    EXPECT_EQ(std::get<collision::Sphere>(balls[i]->shape).radius, radius);
    EXPECT_EQ(balls[i]->restitution, 1.0);
    EXPECT_EQ(balls[i]->mass, balls[0]->mass);
    if (i > 0) {
      EXPECT_NEAR((balls[i]->position - balls[i - 1]->position).norm(), 2.0 * radius, 1e-15);
      EXPECT_EQ(balls[i]->linearVelocity, Vec3::Zero());
    }
  }
  const Vec3 towardsRow = (balls[1]->position - balls[0]->position).normalized();
  // Faster than the restitution threshold, or the row would take the hit plastically.
  EXPECT_GT(balls[0]->linearVelocity.dot(towardsRow), scene.settings.restitutionThreshold);
}

TEST(SceneContents, SlopeIsTilted27AndAHalfDegreesWithTheBlockOnIt) {
  const Scene scene = loadBuiltinScene("slope");
  expectFloorAtZero(scene);
  const BodyDef& slope = named(scene, "slope");
  const BodyDef& block = named(scene, "block");
  EXPECT_EQ(slope.type, BodyType::Static);
  const double tilt = std::acos((slope.orientation * Vec3::UnitY()).dot(Vec3::UnitY()));
  EXPECT_NEAR(tilt * 180.0 / std::numbers::pi, 27.5, 1e-12);
  EXPECT_EQ(slope.friction, 0.5);
  EXPECT_EQ(block.friction, 0.5);
  // In the slope's frame the block sits on its top face.
  const Vec3 local = slope.orientation.conjugate() * (block.position - slope.position);
  EXPECT_NEAR(local.y(), halfExtents(slope).y() + halfExtents(block).y(), 1e-12);
  EXPECT_LT(std::abs(local.x()), halfExtents(slope).x() - halfExtents(block).x());
}

TEST(SceneContents, BounceDropsASphereFromOneMetre) {
  const Scene scene = loadBuiltinScene("bounce");
  expectFloorAtZero(scene);
  const BodyDef& ball = named(scene, "ball");
  EXPECT_EQ(ball.position.y() - std::get<collision::Sphere>(ball.shape).radius, 1.0);
  EXPECT_EQ(ball.restitution, 0.8);
}

TEST(SceneContents, ConesLieOnTheFloorAndRollWithoutSlipping) {
  const Scene scene = loadBuiltinScene("cone_roll");
  expectFloorAtZero(scene);
  const auto cones = dynamicBodies(scene);
  ASSERT_GE(cones.size(), 2u);
  for (const BodyDef* cone : cones) {
    const auto& shape = std::get<collision::Cone>(cone->shape);
    // In the body frame (origin at the centroid) the apex is 3h/4 up; the base rim h/4 down.
    const Vec3 apex = cone->position + cone->orientation * Vec3(0.0, 0.75 * shape.height, 0.0);
    const Vec3 rim =
        cone->position + cone->orientation * Vec3(shape.radius, -0.25 * shape.height, 0.0);
    EXPECT_NEAR(apex.y(), 0.0, 1e-12) << cone->name;
    EXPECT_NEAR(rim.y(), 0.0, 1e-12) << cone->name;
    EXPECT_GT(cone->angularVelocity.norm(), 0.5) << cone->name << " is given a spin";
    for (const Vec3& p : {apex, rim}) {
      const Vec3 contactVelocity =
          cone->linearVelocity + cone->angularVelocity.cross(p - cone->position);
      EXPECT_NEAR(contactVelocity.norm(), 0.0, 1e-12) << cone->name;
    }
  }
}

TEST(SceneContents, MassRatioPutsAHundredKilogramsOnOne) {
  const Scene scene = loadBuiltinScene("mass_ratio");
  expectFloorAtZero(scene);
  const BodyDef& light = named(scene, "light");
  const BodyDef& heavy = named(scene, "heavy");
  EXPECT_EQ(light.mass, 1.0);
  EXPECT_EQ(heavy.mass, 100.0);
  EXPECT_EQ(light.position.y() - halfExtents(light).y(), 0.0);
  EXPECT_EQ(heavy.position.y() - halfExtents(heavy).y(),
            light.position.y() + halfExtents(light).y());
}

TEST(SceneContents, PileDropsHundredsOfMixedBodiesIntoAFiveWalledBin) {
  const Scene scene = loadBuiltinScene("pile");
  const auto pieces = dynamicBodies(scene);
  EXPECT_GE(pieces.size(), 300u);
  int walls = 0, spheres = 0, boxes = 0, cones = 0;
  for (const BodyDef& def : scene.bodies) {
    if (def.type == BodyType::Static) ++walls;
  }
  for (const BodyDef* def : pieces) {
    spheres += std::holds_alternative<collision::Sphere>(def->shape);
    boxes += std::holds_alternative<collision::Box>(def->shape);
    cones += std::holds_alternative<collision::Cone>(def->shape);
  }
  EXPECT_EQ(walls, 5);
  EXPECT_GT(spheres, 50);
  EXPECT_GT(boxes, 50);
  EXPECT_GT(cones, 50);
}

TEST(SceneContents, TutorialHasCubesSpheresAndConesWithTheChaptersIntegrator) {
  const Scene scene = loadBuiltinScene("tutorial");
  expectFloorAtZero(scene);
  EXPECT_EQ(scene.settings.angularIntegrator, AngularIntegrator::Tutorial);
  EXPECT_EQ(scene.settings.rotationUpdate, RotationUpdate::Tutorial);
  EXPECT_EQ(scene.settings.dampingModel, DampingModel::PerFrame);
  std::vector<double> cubeSizes;
  int solid = 0, hollow = 0, cones = 0;
  for (const BodyDef* def : dynamicBodies(scene)) {
    if (const auto* box = std::get_if<collision::Box>(&def->shape))
      cubeSizes.push_back(box->halfExtents.x());
    if (std::holds_alternative<collision::Sphere>(def->shape)) {
      (def->massDistribution == MassDistribution::ThinShell ? hollow : solid)++;
    }
    cones += std::holds_alternative<collision::Cone>(def->shape);
  }
  EXPECT_GE(cubeSizes.size(), 2u);
  EXPECT_GT(std::set<double>(cubeSizes.begin(), cubeSizes.end()).size(), 1u) << "several sizes";
  EXPECT_GE(solid, 1);
  EXPECT_GE(hollow, 1);
  EXPECT_GE(cones, 1);
}

}  // namespace
}  // namespace tumble

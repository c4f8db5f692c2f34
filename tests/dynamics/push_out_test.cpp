// Bodies created inside each other, or inside the floor, are pushed apart no faster than
// WorldSettings::maxPushVelocity, however many overlap (docs/solver.md, push-out).

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "support/bodies.h"
#include "tumble/world.h"

namespace tumble {
namespace {

using testing::ball;
using testing::cube;
using testing::groundSlab;

constexpr double kDt = 1.0 / 60.0;

struct PushOut {
  double fastest = 0.0;            // m/s, the largest speed any body had after any step
  double fastestShift = 0.0;       // m/s, the largest distance a body moved in one step, over dt
  double deepest = 0.0;            // m, the deepest overlap left at the end
  double secondsToResolve = -1.0;  // s until no overlap was deeper than kResolved (-1: never)
};

double deepestOverlap(World& world) {
  world.updateContacts();
  double deepest = 0.0;
  for (const collision::Manifold& m : world.contacts()) {
    for (std::size_t i = 0; i < m.pointCount; ++i) deepest = std::max(deepest, m.points[i].depth);
  }
  return deepest;
}

PushOut pushOut(World& world, const std::vector<BodyId>& ids, double seconds) {
  const double resolved = 3.0 * world.settings().linearSlop;
  PushOut result;
  std::vector<Vec3> last;
  for (const BodyId id : ids) last.push_back(world.body(id).position());
  const int steps = static_cast<int>(seconds / kDt);
  for (int s = 0; s < steps; ++s) {
    world.step(kDt);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const Body& body = world.body(ids[i]);
      result.fastest = std::max(result.fastest, body.linearVelocity().norm());
      result.fastestShift = std::max(result.fastestShift, (body.position() - last[i]).norm() / kDt);
      last[i] = body.position();
    }
    if (result.secondsToResolve < 0.0 && s % 6 == 5 && deepestOverlap(world) <= resolved) {
      result.secondsToResolve = (s + 1) * kDt;
    }
  }
  result.deepest = deepestOverlap(world);
  return result;
}

WorldSettings weightless(ContactSolver solver) {
  WorldSettings settings;
  settings.gravity = Vec3::Zero();
  settings.contactSolver = solver;
  settings.sleeping = false;
  return settings;
}

// The velocities a push-out leaves in the bodies stay within maxPushVelocity (gravity is off, so
// nothing else moves them), and the bodies separate. Their positions move by the push (at most
// maxPushVelocity per body) plus those velocities; without the bound a pile of ten left at
// 7.5 m/s and one of a hundred at 65.
void expectBoundedAndSeparated(const PushOut& r, const WorldSettings& settings) {
  EXPECT_LE(r.fastest, settings.maxPushVelocity);
  EXPECT_LE(r.fastestShift, 1.5 * settings.maxPushVelocity);
  EXPECT_GT(r.secondsToResolve, 0.0);
  EXPECT_LE(r.deepest, 3.0 * settings.linearSlop);
}

class PushOutTest : public ::testing::TestWithParam<ContactSolver> {};

PushOut coincidentBoxes(ContactSolver solver, int count) {
  World world(weightless(solver));
  std::vector<BodyId> ids;
  for (int i = 0; i < count; ++i) ids.push_back(world.createBody(cube(Vec3(0.0, 2.0, 0.0))));
  return pushOut(world, ids, 10.0);
}

TEST_P(PushOutTest, TwoCoincidentBoxes) {
  const PushOut r = coincidentBoxes(GetParam(), 2);
  expectBoundedAndSeparated(r, weightless(GetParam()));
}

TEST_P(PushOutTest, TenCoincidentBoxes) {
  const PushOut r = coincidentBoxes(GetParam(), 10);
  expectBoundedAndSeparated(r, weightless(GetParam()));
}

TEST_P(PushOutTest, HundredCoincidentBoxes) {
  const PushOut r = coincidentBoxes(GetParam(), 100);
  expectBoundedAndSeparated(r, weightless(GetParam()));
}

TEST_P(PushOutTest, TenNearlyCoincidentSpheres) {
  World world(weightless(GetParam()));
  std::mt19937 random(7);
  std::normal_distribution<double> gaussian;
  std::vector<BodyId> ids;
  for (int i = 0; i < 10; ++i) {
    const Vec3 direction = Vec3(gaussian(random), gaussian(random), gaussian(random)).normalized();
    ids.push_back(world.createBody(ball(Vec3(0.0, 2.0, 0.0) + 0.003 * direction)));
  }
  const PushOut r = pushOut(world, ids, 10.0);
  expectBoundedAndSeparated(r, world.settings());
}

TEST_P(PushOutTest, BoxSunkIntoTheFloor) {
  WorldSettings settings;
  settings.contactSolver = GetParam();
  settings.sleeping = false;
  World world(settings);
  world.createBody(groundSlab());
  // 0.4 m deep: pushed out at the 3 m/s limit it takes 0.13 s.
  const std::vector<BodyId> ids{world.createBody(cube(Vec3(0.0, 0.1, 0.0)))};
  const PushOut r = pushOut(world, ids, 3.0);
  // Gravity may add one step's worth, g dt, before the floor takes the weight.
  EXPECT_LE(r.fastest, settings.maxPushVelocity + settings.gravity.norm() * kDt);
  EXPECT_LE(r.fastestShift, 1.5 * settings.maxPushVelocity);
  EXPECT_NEAR(world.body(ids[0]).position().y(), 0.5, 3.0 * settings.linearSlop);
}

INSTANTIATE_TEST_SUITE_P(BothSolvers, PushOutTest,
                         ::testing::Values(ContactSolver::SoftStep,
                                           ContactSolver::SequentialImpulse),
                         [](const auto& info) {
                           return info.param == ContactSolver::SoftStep ? "SoftStep"
                                                                        : "SequentialImpulse";
                         });

}  // namespace
}  // namespace tumble

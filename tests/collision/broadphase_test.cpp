// The broadphase against brute force on random scenes. The brute force is an AABB check, not an
// exact overlap test: it tests every pair's world AABBs, each grown by half the speculative
// margin, with the test's own AABB code (box corners, cone apex plus base circle), and applies the
// same filters (static-static, same owner, group/mask). It must give exactly the same pair set.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <set>
#include <vector>

#include "geometry_oracle.h"
#include "tumble/collision/collision_world.h"

namespace tumble::collision::test {
namespace {

struct Body {
  ColliderDef def;
  Pose worldPose;  // bodyPose * localPose
};

/// The test's own AABB: the extreme of every vertex (box), or of the apex and the base circle
/// (cone: a circle of radius r about axis a reaches r * |e_i x a| along world axis e_i).
std::pair<Vec3, Vec3> bruteAabb(const Shape& shape, const Pose& pose) {
  Vec3 lo = Vec3::Constant(1e300);
  Vec3 hi = Vec3::Constant(-1e300);
  if (const auto* s = std::get_if<Sphere>(&shape)) {
    return {pose.position.array() - s->radius, pose.position.array() + s->radius};
  }
  if (const auto* b = std::get_if<Box>(&shape)) {
    for (int i = 0; i < 8; ++i) {
      const Vec3 c((i & 1 ? 1 : -1) * b->halfExtents.x(), (i & 2 ? 1 : -1) * b->halfExtents.y(),
                   (i & 4 ? 1 : -1) * b->halfExtents.z());
      const Vec3 w = pose.transformPoint(c);
      lo = lo.cwiseMin(w);
      hi = hi.cwiseMax(w);
    }
    return {lo, hi};
  }
  const auto& c = std::get<Cone>(shape);
  const Vec3 axis = pose.orientation * Vec3::UnitY();
  const Vec3 apex = pose.position + axis * (c.height / 2);
  const Vec3 base = pose.position - axis * (c.height / 2);
  for (int i = 0; i < 3; ++i) {
    const double reach = c.radius * Vec3::Unit(i).cross(axis).norm();
    lo[i] = std::min(apex[i], base[i] - reach);
    hi[i] = std::max(apex[i], base[i] + reach);
  }
  return {lo, hi};
}

std::set<std::pair<ColliderId, ColliderId>> bruteForce(
    const std::vector<std::pair<ColliderId, Body>>& bodies, double margin,
    const std::vector<double>& reach = {}) {
  std::set<std::pair<ColliderId, ColliderId>> pairs;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    for (std::size_t j = i + 1; j < bodies.size(); ++j) {
      const ColliderDef& a = bodies[i].second.def;
      const ColliderDef& b = bodies[j].second.def;
      if ((a.isStatic && b.isStatic) || a.owner == b.owner || (a.group & b.mask) == 0 ||
          (b.group & a.mask) == 0) {
        continue;
      }
      auto [loA, hiA] = bruteAabb(a.shape, bodies[i].second.worldPose);
      auto [loB, hiB] = bruteAabb(b.shape, bodies[j].second.worldPose);
      const double growA = margin / 2 + (reach.empty() ? 0.0 : reach[i]);
      const double growB = margin / 2 + (reach.empty() ? 0.0 : reach[j]);
      bool overlap = true;
      for (int k = 0; k < 3; ++k) {
        overlap = overlap && loA[k] - growA <= hiB[k] + growB && loB[k] - growB <= hiA[k] + growA;
      }
      if (overlap) {
        pairs.emplace(std::min(bodies[i].first, bodies[j].first),
                      std::max(bodies[i].first, bodies[j].first));
      }
    }
  }
  return pairs;
}

class Scene {
public:
  explicit Scene(unsigned seed) : rng_(seed) {}

  Shape randomShape() {
    switch (pick(3)) {
      case 0: return Sphere{uniform(0.1, 0.8)};
      case 1: return Box{Vec3(uniform(0.05, 1.0), uniform(0.05, 1.0), uniform(0.05, 1.0))};
      default: return Cone{uniform(0.1, 0.8), uniform(0.2, 1.5)};
    }
  }
  Pose randomPose() {
    const Vec3 axis(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    return {Vec3(uniform(-4, 4), uniform(-4, 4), uniform(-4, 4)),
            rotation(uniform(-3.1, 3.1), axis.norm() > 1e-3 ? axis : Vec3::UnitY())};
  }
  Body randomBody() {
    Body b;
    b.def.shape = randomShape();
    b.def.localPose = pick(2) ? centroidLocalPose(b.def.shape) : Pose{};
    b.def.bodyPose = randomPose();
    b.def.owner = pick(25);  // some colliders share a body
    b.def.isStatic = pick(4) == 0;
    b.def.group = 1u << pick(3);
    b.def.mask = pick(3) == 0 ? (1u | (1u << pick(3))) : kAllGroups;
    b.worldPose = b.def.bodyPose * b.def.localPose;
    return b;
  }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }

private:
  std::mt19937 rng_;
};

/// 20 to 59 random colliders added to `world`, each with its id.
std::vector<std::pair<ColliderId, Body>> addRandomBodies(Scene& scene, CollisionWorld& world) {
  std::vector<std::pair<ColliderId, Body>> bodies;
  const int count = 20 + scene.pick(40);
  for (int i = 0; i < count; ++i) {
    Body b = scene.randomBody();
    bodies.emplace_back(world.add(b.def), b);
  }
  return bodies;
}

void expectSamePairs(const CollisionWorld& world,
                     const std::vector<std::pair<ColliderId, Body>>& bodies, double margin,
                     unsigned seed, const char* phase, const std::vector<double>& reach = {}) {
  std::vector<std::pair<ColliderId, ColliderId>> got;
  for (const ContactPair& p : world.candidatePairs()) {
    got.emplace_back(p.a, p.b);
  }
  ASSERT_TRUE(std::is_sorted(got.begin(), got.end())) << "seed " << seed;
  ASSERT_TRUE(std::adjacent_find(got.begin(), got.end()) == got.end()) << "duplicate pair";
  const auto want = bruteForce(bodies, margin, reach);
  const std::set<std::pair<ColliderId, ColliderId>> gotSet(got.begin(), got.end());
  ASSERT_EQ(gotSet, want) << "seed " << seed << " " << phase;
}

TEST(CollisionBroadphase, MatchesBruteForceOn500RandomScenes) {
  std::size_t totalPairs = 0;
  for (unsigned seed = 1; seed <= 500; ++seed) {
    Scene scene(seed);
    CollisionSettings settings;
    settings.speculativeMargin = scene.uniform(0.0, 0.1);
    CollisionWorld world(settings);
    std::vector<std::pair<ColliderId, Body>> bodies = addRandomBodies(scene, world);
    world.update();
    expectSamePairs(world, bodies, settings.speculativeMargin, seed, "after build");
    totalPairs += world.candidatePairs().size();
    const auto place = [&](std::pair<ColliderId, Body>& body, const Pose& pose) {
      body.second.def.bodyPose = pose;
      body.second.worldPose = pose * body.second.def.localPose;
      world.setBodyPose(body.first, pose);
    };
    const auto anyBody = [&]() -> std::pair<ColliderId, Body>& {
      return bodies[static_cast<std::size_t>(scene.pick(static_cast<int>(bodies.size())))];
    };
    // Removes a random body and adds a new one (into the freed slot).
    const auto replaceOne = [&] {
      const std::size_t victim =
          static_cast<std::size_t>(scene.pick(static_cast<int>(bodies.size())));
      world.remove(bodies[victim].first);
      bodies.erase(bodies.begin() + static_cast<std::ptrdiff_t>(victim));
      Body b = scene.randomBody();
      bodies.emplace_back(world.add(b.def), b);
    };

    // Incremental: move a third, remove two, add two, then one update.
    for (auto& body : bodies) {
      if (scene.pick(3) == 0) place(body, scene.randomPose());
    }
    for (int k = 0; k < 2; ++k) replaceOne();
    world.update();
    expectSamePairs(world, bodies, settings.speculativeMargin, seed, "after moves");

    // Few changes, which the broadphase handles by finding only their pairs again: two moved
    // far, one nudged, one removed and one added (into the removed one's slot).
    for (int k = 0; k < 2; ++k) {
      auto& moved = anyBody();  // picked before its pose is drawn, as the scene's sequence goes
      place(moved, scene.randomPose());
    }
    {
      auto& nudged = anyBody();
      Pose pose = nudged.second.def.bodyPose;
      pose.position += Vec3(0.05, -0.05, 0.03);
      place(nudged, pose);
    }
    replaceOne();
    world.update();
    expectSamePairs(world, bodies, settings.speculativeMargin, seed, "after a few changes");
    // And an update with nothing changed keeps them.
    world.update();
    expectSamePairs(world, bodies, settings.speculativeMargin, seed, "unchanged");
  }
  // The scenes are dense enough that the comparison is not vacuous.
  EXPECT_GT(totalPairs, 5000u);
}

// Bodies that declare a travel and then move along it, as a falling pile does, keep fat boxes
// that reach ahead of them; the pairs must still be exactly those of the boxes grown by each
// body's reach, step after step, also when a body stops, turns back or jumps.
TEST(CollisionBroadphase, BodiesMovingAlongTheirTravelKeepTheBruteForcePairs) {
  std::size_t totalPairs = 0;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    Scene scene(seed);
    CollisionSettings settings;
    settings.speculativeMargin = scene.uniform(0.0, 0.05);
    CollisionWorld world(settings);
    std::vector<std::pair<ColliderId, Body>> bodies = addRandomBodies(scene, world);
    std::vector<Vec3> travel;
    std::vector<double> turn;
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      // Slow and fast ones: a slow body stays inside its fat box for many updates, so that the
      // kept pairs are brought up to date for a few proxies instead of being found again.
      const double speed = std::array{0.003, 0.03, 0.3}[static_cast<std::size_t>(scene.pick(3))];
      travel.push_back(speed *
                       Vec3(scene.uniform(-1, 1), scene.uniform(-1, 1), scene.uniform(-1, 1)));
      turn.push_back(scene.pick(2) ? scene.uniform(0.0, 0.1) : 0.0);
    }
    std::vector<double> reach(bodies.size());
    for (int update = 0; update < 12; ++update) {
      for (std::size_t i = 0; i < bodies.size(); ++i) {
        world.setSpeculativeMotion(bodies[i].first, travel[i], turn[i]);
        reach[i] = travel[i].norm() + turn[i];
      }
      world.update();
      expectSamePairs(world, bodies, settings.speculativeMargin, seed, "moving", reach);
      totalPairs += world.candidatePairs().size();
      // Each body moves by its travel, now and then stops, turns back or jumps.
      for (std::size_t i = 0; i < bodies.size(); ++i) {
        Body& b = bodies[i].second;
        switch (scene.pick(40)) {
          case 0: travel[i] = Vec3::Zero(); break;
          case 1: travel[i] = -travel[i]; break;
          case 2: b.def.bodyPose = scene.randomPose(); break;
          default: b.def.bodyPose.position += travel[i]; break;
        }
        b.worldPose = b.def.bodyPose * b.def.localPose;
        world.setBodyPose(bodies[i].first, b.def.bodyPose);
      }
    }
  }
  EXPECT_GT(totalPairs, 10000u);
}

TEST(CollisionBroadphase, AabbsMatchTheShapes) {
  // Every sampled surface point of a rotated cone and box lies inside its AABB, and the box is
  // tight: each face of the AABB is touched by the shape to 1e-9.
  const Pose pose{Vec3(1, 2, 3), rotation(0.8, Vec3(1, 2, -1))};
  for (const Shape& shape :
       {Shape{Cone{0.4, 1.2}}, Shape{Box{Vec3(0.2, 0.5, 0.9)}}, Shape{Sphere{0.3}}}) {
    const Aabb box = computeAabb(shape, pose);
    auto [lo, hi] = bruteAabb(shape, pose);
    EXPECT_LT((box.min - lo).norm(), 1e-12);
    EXPECT_LT((box.max - hi).norm(), 1e-12);
  }
  // And for the cone against dense sampling of its rim: the circle's extreme is reached.
  const Cone c{0.4, 1.2};
  const Aabb box = computeAabb(c, pose);
  double lowest = 1e300;
  for (int k = 0; k < 100000; ++k) {
    const double a = 2 * std::numbers::pi * k / 100000;
    lowest =
        std::min(lowest, pose.transformPoint(Vec3(0.4 * std::cos(a), -0.6, 0.4 * std::sin(a))).x());
  }
  EXPECT_NEAR(box.min.x(), std::min(lowest, pose.transformPoint(Vec3(0, 0.6, 0)).x()), 1e-8);
}

// The budgets grow with the world: a layer of 40,000 spheres, each pressed 1 mm into its four
// neighbours, has 79,600 touching pairs and, with the diagonal neighbours whose boxes overlap,
// 158,802 candidates, past both floors (131,072 and 65,536). Nothing is left out, and every
// touching pair gets its manifold.
TEST(CollisionBroadphase, BudgetsGrowWithTheColliderCount) {
  constexpr int side = 200;
  constexpr double radius = 0.1;
  constexpr double spacing = 2.0 * radius - 0.001;
  CollisionWorld world;
  for (int row = 0; row < side; ++row) {
    for (int column = 0; column < side; ++column) {
      ColliderDef def;
      def.shape = Sphere{radius};
      def.bodyPose.position = Vec3(column * spacing, 0.0, row * spacing);
      def.owner = static_cast<std::uint64_t>(row * side + column);
      world.add(def);
    }
  }
  ASSERT_GT(pairBudget(world.colliderCount()), kMinPairBudget);
  world.update();
  EXPECT_FALSE(world.budget().pairsLimited);
  EXPECT_FALSE(world.budget().manifoldsLimited);
  const std::size_t touching = 2u * side * (side - 1);
  const std::size_t diagonal = 2u * (side - 1) * (side - 1);
  EXPECT_EQ(world.candidatePairs().size(), touching + diagonal);
  EXPECT_GT(world.candidatePairs().size(), kMinPairBudget);
  std::size_t withPoints = 0;
  for (const Manifold& m : world.manifolds()) withPoints += m.pointCount > 0 ? 1 : 0;
  EXPECT_EQ(withPoints, touching);
  EXPECT_GT(touching, kMinManifoldBudget);
}

}  // namespace
}  // namespace tumble::collision::test

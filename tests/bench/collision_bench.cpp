// Cost of each collision stage: FCL's contact query per pair type, Tumble's manifold build, the
// engine's contact cache matching a rebuilt manifold, the public stateless collide(), the
// broadphase at 1,000 and 10,000 bodies, and a whole CollisionWorld::update() on a resting scene.

#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "broadphase.h"
#include "fcl_adapter.h"
#include "manifold_build.h"
#include "tumble/collision/collision_world.h"
#include "tumble/collision/narrow_phase.h"
#include "tumble/contact_cache.h"

namespace {

using namespace tumble;
using namespace tumble::collision;

Quat turn(double angle, const Vec3& axis) {
  return Quat(Eigen::AngleAxisd(angle, axis.normalized()));
}

struct PairCase {
  const char* name;
  Shape a;
  Pose pa;
  Shape b;
  Pose pb;
};

/// Each pair overlaps by about 1 cm in the configuration its name gives.
std::vector<PairCase> pairCases() {
  const Shape sphere = Sphere{0.5};
  const Shape box = Box{Vec3(0.5, 0.5, 0.5)};
  const Shape cone = Cone{0.5, 1.0};
  const Shape ground = Box{Vec3(5.0, 0.5, 5.0)};
  const Pose groundPose{Vec3(0, -0.5, 0), Quat::Identity()};
  const double side = -std::numbers::pi / 2.0 - std::atan2(0.5, 1.0);
  const Quat onSide = turn(side, Vec3::UnitZ());
  // On its side the slant is level, so the apex is as low as the rim: put it 1 cm into the ground.
  const Vec3 apex = onSide * Vec3(0, 0.5, 0);
  return {
      {"sphere_sphere", sphere, {}, sphere, {Vec3(0, 0.99, 0), Quat::Identity()}},
      {"sphere_box", box, {}, sphere, {Vec3(0.1, 0.99, 0), Quat::Identity()}},
      {"box_box_face", box, {}, box, {Vec3(0.2, 0.99, 0.1), Quat::Identity()}},
      {"box_box_edge",
       box,
       {},
       box,
       {Vec3(0, 0.49 + 0.5 * std::sqrt(2.0), 0), turn(std::numbers::pi / 4, Vec3::UnitZ())}},
      {"sphere_cone", cone, {}, sphere, {Vec3(0, 0.99, 0), Quat::Identity()}},
      {"box_cone_base", ground, groundPose, cone, {Vec3(0, 0.49, 0), Quat::Identity()}},
      {"box_cone_side", ground, groundPose, cone, {Vec3(0, -0.01 - apex.y(), 0), onSide}},
      {"cone_cone", cone, {}, cone, {Vec3(0, 0.99, 0), Quat::Identity()}},
  };
}

void registerPairBenchmarks() {
  for (const PairCase& c : pairCases()) {
    const detail::FclShapePtr fa = detail::makeFclShape(c.a);
    const detail::FclShapePtr fb = detail::makeFclShape(c.b);
    benchmark::RegisterBenchmark(
        (std::string("narrowphase_fcl/") + c.name).c_str(), [c, fa, fb](benchmark::State& state) {
          for (auto _ : state) {
            benchmark::DoNotOptimize(detail::fclContact(*fa, c.pa, *fb, c.pb, 0.02));
          }
        });
    benchmark::RegisterBenchmark(
        (std::string("manifold_build/") + c.name).c_str(), [c, fa, fb](benchmark::State& state) {
          const auto contact = detail::fclContact(*fa, c.pa, *fb, c.pb, 0.02);
          std::array<detail::SurfacePair, kMaxManifoldPoints> out;
          std::size_t points = 0;
          for (auto _ : state) {
            points = detail::buildContactPoints(c.a, c.pa, c.b, c.pb, *contact, 0.02, out);
            benchmark::DoNotOptimize(out);
          }
          state.counters["points"] = static_cast<double>(points);
        });
    benchmark::RegisterBenchmark((std::string("collide_public/") + c.name).c_str(),
                                 [c](benchmark::State& state) {
                                   for (auto _ : state) {
                                     benchmark::DoNotOptimize(collide(c.a, c.pa, c.b, c.pb, 0.02));
                                   }
                                 });
  }
}

void manifoldMatch(benchmark::State& state) {
  const auto cases = pairCases();
  const PairCase& c = cases[2];  // box on box, 4 points
  Manifold previous = *collide(c.a, c.pa, c.b, c.pb, 0.02);
  Pose moved = c.pb;
  moved.position.x() += 1e-3;
  const Manifold fresh = *collide(c.a, c.pa, c.b, moved, 0.02);
  ContactCache cache;
  for (auto _ : state) {
    // The rebuilt manifold's points are matched to the last update's; then back again.
    cache.update(std::span(&previous, 1));
    cache.update(std::span(&fresh, 1));
    benchmark::DoNotOptimize(cache.memories().data());
  }
}
BENCHMARK(manifoldMatch);

/// Bodies scattered at a density that gives a few neighbours each, as in a loose pile.
struct Scatter {
  std::vector<Shape> shapes;
  std::vector<Pose> poses;
};

Scatter scatter(int count, unsigned seed) {
  std::mt19937 rng(seed);
  const double side = std::cbrt(static_cast<double>(count)) * 1.1;
  std::uniform_real_distribution<double> pos(0.0, side);
  std::uniform_real_distribution<double> angle(-3.1, 3.1);
  Scatter s;
  for (int i = 0; i < count; ++i) {
    switch (i % 3) {
      case 0: s.shapes.push_back(Sphere{0.4}); break;
      case 1: s.shapes.push_back(Box{Vec3(0.4, 0.3, 0.35)}); break;
      default: s.shapes.push_back(Cone{0.4, 0.8}); break;
    }
    s.poses.push_back({Vec3(pos(rng), pos(rng), pos(rng)), turn(angle(rng), Vec3(1, 2, 3))});
  }
  return s;
}

// Distinct owners, no statics: every overlapping pair is reported.
detail::ProxyFilter ownFilter(int i) {
  return {static_cast<std::uint64_t>(i + 1), false, 1u, kAllGroups};
}

void broadphaseUpdate(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  const Scatter s = scatter(count, 7);
  detail::Broadphase broadphase;
  std::vector<std::uint32_t> slots;
  for (int i = 0; i < count; ++i) {
    slots.push_back(broadphase.add(static_cast<ColliderId>(i + 1), nullptr, ownFilter(i),
                                   computeAabb(s.shapes[i], s.poses[i]).inflated(0.01)));
  }
  std::vector<detail::Broadphase::Pair> pairs;
  broadphase.pairs(std::numeric_limits<std::size_t>::max(), pairs);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.005, 0.005);
  for (auto _ : state) {
    for (int i = 0; i < count; ++i) {
      Pose p = s.poses[i];
      p.position += Vec3(jitter(rng), jitter(rng), jitter(rng));
      broadphase.move(slots[i], computeAabb(s.shapes[i], p).inflated(0.01));
    }
  }
  state.counters["bodies"] = count;
}
BENCHMARK(broadphaseUpdate)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

void broadphasePairs(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  const Scatter s = scatter(count, 7);
  detail::Broadphase broadphase;
  for (int i = 0; i < count; ++i) {
    broadphase.add(static_cast<ColliderId>(i + 1), nullptr, ownFilter(i),
                   computeAabb(s.shapes[i], s.poses[i]).inflated(0.01));
  }
  std::vector<detail::Broadphase::Pair> pairs;
  for (auto _ : state) {
    broadphase.pairs(std::numeric_limits<std::size_t>::max(), pairs);
    benchmark::DoNotOptimize(pairs.data());
  }
  state.counters["bodies"] = count;
  state.counters["pairs"] = static_cast<double>(pairs.size());
}
BENCHMARK(broadphasePairs)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

/// The whole update on a resting scene: a grid of boxes, spheres and cones on a ground box,
/// every pose rewritten each step, as the engine does.
void worldUpdate(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  CollisionWorld world;
  ColliderDef ground;
  ground.shape = Box{Vec3(100, 0.5, 100)};
  ground.bodyPose.position = Vec3(0, -0.5, 0);
  ground.isStatic = true;
  ground.owner = 0;
  world.add(ground);
  const int row = static_cast<int>(std::ceil(std::sqrt(count)));
  std::vector<ColliderId> ids;
  std::vector<Pose> poses;
  for (int i = 0; i < count; ++i) {
    ColliderDef def;
    switch (i % 3) {
      case 0: def.shape = Sphere{0.4}; break;
      case 1: def.shape = Box{Vec3(0.4, 0.4, 0.4)}; break;
      default: def.shape = Cone{0.4, 0.8}; break;
    }
    def.localPose = centroidLocalPose(def.shape);
    // Lowest point 5 mm into the ground; neighbours 1 cm apart.
    const double lift = std::holds_alternative<Cone>(def.shape) ? 0.2 : 0.4;
    def.bodyPose.position = Vec3((i % row) * 0.81, lift - 0.005, (i / row) * 0.81);
    def.owner = static_cast<std::uint64_t>(i + 1);
    ids.push_back(world.add(def));
    poses.push_back(def.bodyPose);
  }
  world.update();
  for (auto _ : state) {
    for (std::size_t i = 0; i < ids.size(); ++i) {
      world.setBodyPose(ids[i], poses[i]);
    }
    world.update();
  }
  state.counters["manifolds"] = static_cast<double>(world.manifolds().size());
}
BENCHMARK(worldUpdate)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  registerPairBenchmarks();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

// The same scene, stepped the same way twice in one process, must give bit-identical states:
// replays, networked lockstep and the benchmark report all rely on it. So must the same scene
// stepped with any number of threads.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "scenes/builtin_scenes.h"
#include "tumble/scene.h"
#include "tumble/snapshot.h"
#include "tumble/world.h"

namespace tumble::testing {
namespace {

// Position, orientation and both velocities of every live body, with its id, as raw doubles.
std::vector<double> motionState(const World& world) {
  std::vector<double> out;
  auto push = [&](const auto& v) { out.insert(out.end(), v.data(), v.data() + v.size()); };
  for (const BodyId id : world.bodyIds()) {
    const Body& b = world.body(id);
    out.push_back(static_cast<double>(id.index));
    out.push_back(static_cast<double>(id.generation));
    push(b.position());
    push(b.orientation().coeffs());
    push(b.linearVelocity());
    push(b.angularVelocity());
  }
  return out;
}

// memcmp rather than ==, so that -0 against +0 or two different NaNs also count as differences.
::testing::AssertionResult bitIdentical(const std::vector<double>& a,
                                        const std::vector<double>& b) {
  if (a.size() != b.size()) {
    return ::testing::AssertionFailure()
           << "state sizes differ: " << a.size() << " vs " << b.size();
  }
  if (std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0) {
    return ::testing::AssertionSuccess();
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0) {
      return ::testing::AssertionFailure()
             << "first difference at value " << i << ": " << a[i] << " vs " << b[i];
    }
  }
  return ::testing::AssertionFailure();
}

// Steps chosen to cover falling, first impacts and settling while keeping the suite quick; the
// pile's 329 bodies reach the floor of their bin in 90.
int stepsFor(const Scene& scene) { return scene.bodies.size() > 100 ? 90 : 240; }

// The bodies' motion, for a readable first difference, and the hash of the whole state.
struct Outcome {
  std::vector<double> motion;
  std::uint64_t hash;
};

Outcome runScene(const Scene& scene) {
  std::unique_ptr<World> world = buildWorld(scene);
  for (int i = 0; i < stepsFor(scene); ++i) world->step(scene.dt);
  return {motionState(*world), stateHash(*world)};
}

// Destroys a body in the middle of the slot array after a while and creates it again from its
// definition, so the free-slot reuse and the collision module's new collider are replayed too.
std::vector<double> runSceneWithRecreate(const Scene& scene) {
  std::unique_ptr<World> world = buildWorld(scene);
  for (int i = 0; i < stepsFor(scene) / 2; ++i) world->step(scene.dt);
  const std::vector<BodyId> ids = world->bodyIds();
  const std::size_t victim = ids.size() / 2;
  world->destroyBody(ids[victim]);
  world->step(scene.dt);
  world->createBody(scene.bodies[victim]);
  for (int i = 0; i < stepsFor(scene) / 2; ++i) world->step(scene.dt);
  return motionState(*world);
}

// The manifolds as raw doubles: the threads split the collision work, so its output is compared
// as well as the bodies it moves.
std::vector<double> contactState(const World& world) {
  std::vector<double> out;
  const std::span<const ManifoldMemory> memories = world.contactCache().memories();
  for (std::size_t k = 0; k < world.contacts().size(); ++k) {
    const collision::Manifold& m = world.contacts()[k];
    out.push_back(static_cast<double>(m.a));
    out.push_back(static_cast<double>(m.b));
    out.insert(out.end(), m.normal.data(), m.normal.data() + 3);
    for (std::size_t i = 0; i < m.pointCount; ++i) {
      const collision::ContactPoint& p = m.points[i];
      const PointMemory& kept = memories[k].points[i];
      out.insert(out.end(), p.position.data(), p.position.data() + 3);
      out.push_back(p.depth);
      out.push_back(static_cast<double>(kept.id));
      out.push_back(kept.normalImpulse);
      out.push_back(kept.tangentImpulse[0]);
      out.push_back(kept.tangentImpulse[1]);
    }
  }
  return out;
}

class ModuleDeterminism : public ::testing::TestWithParam<const char*> {};

TEST_P(ModuleDeterminism, SameSceneTwiceIsBitIdentical) {
  const Scene scene = loadBuiltinScene(GetParam());
  const Outcome first = runScene(scene);
  const Outcome second = runScene(scene);
  EXPECT_TRUE(bitIdentical(first.motion, second.motion));
  EXPECT_EQ(first.hash, second.hash);
  EXPECT_NE(first.hash, stateHash(*buildWorld(scene)));
  // The scene must actually have moved, or the comparison proves nothing.
  EXPECT_FALSE(bitIdentical(first.motion, motionState(*buildWorld(scene))));
}

TEST_P(ModuleDeterminism, DestroyAndRecreateReplaysBitIdentically) {
  const Scene scene = loadBuiltinScene(GetParam());
  ASSERT_GE(scene.bodies.size(), 2u);
  const std::vector<double> first = runSceneWithRecreate(scene);
  const std::vector<double> second = runSceneWithRecreate(scene);
  EXPECT_TRUE(bitIdentical(first, second));
}

TEST_P(ModuleDeterminism, AnyThreadCountGivesTheSameStates) {
  Scene scene = loadBuiltinScene(GetParam());
  std::vector<double> bodies[3], contacts[3];
  std::uint64_t hashes[3] = {};
  std::size_t mostMisses = 0;  // pairs in a step that the cache could not answer
  const int threadCounts[3] = {1, 2, 4};
  for (int run = 0; run < 3; ++run) {
    scene.settings.threads = threadCounts[run];
    std::unique_ptr<World> world = buildWorld(scene);
    for (int i = 0; i < stepsFor(scene); ++i) {
      world->step(scene.dt);
      const collision::PairCacheStats& cache = world->collisionWorld().pairCacheStats();
      mostMisses = std::max(mostMisses, cache.narrowphase + cache.separated);
    }
    bodies[run] = motionState(*world);
    contacts[run] = contactState(*world);
    hashes[run] = stateHash(*world);
  }
  for (int run = 1; run < 3; ++run) {
    EXPECT_TRUE(bitIdentical(bodies[0], bodies[run])) << threadCounts[run] << " threads";
    EXPECT_TRUE(bitIdentical(contacts[0], contacts[run])) << threadCounts[run] << " threads";
    // Everything else a snapshot holds too: sleep state, event lists, the solver's sweep count.
    EXPECT_EQ(hashes[0], hashes[run]) << threadCounts[run] << " threads";
  }
  // The threads share out the pairs the cache cannot answer, 16 a task: the pyramid's first
  // steps and the pile give them several tasks' worth, so the work is really split; the small
  // scenes check that a few pairs stay on the calling thread.
  if (std::string(GetParam()) == "pyramid" || std::string(GetParam()) == "pile") {
    EXPECT_GT(mostMisses, 64u);
  }
}

// Two worlds stepped in lockstep must not share hidden state (caches, statics).
TEST(ModuleDeterminism, InterleavedWorldsDoNotInterfere) {
  const Scene scene = loadBuiltinScene("pyramid");
  std::unique_ptr<World> a = buildWorld(scene);
  std::unique_ptr<World> b = buildWorld(scene);
  std::unique_ptr<World> noise = buildWorld(loadBuiltinScene("tower"));
  for (int i = 0; i < stepsFor(scene); ++i) {
    a->step(scene.dt);
    noise->step(scene.dt);
    b->step(scene.dt);
  }
  EXPECT_TRUE(bitIdentical(motionState(*a), motionState(*b)));
}

INSTANTIATE_TEST_SUITE_P(Scenes, ModuleDeterminism,
                         ::testing::Values("tower", "pyramid", "pile", "tutorial", "cradle"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace tumble::testing

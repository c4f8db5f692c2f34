// Snapshots: a world restored mid-run continues bit for bit like the run that was never
// interrupted; corrupt, truncated and inconsistent snapshots are refused and change nothing.
// And the refused step: it leaves no trace, in the bodies or in the collision state.

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <unistd.h>

#include "scenes/builtin_scenes.h"
#include "support/bodies.h"
#include "support/expect_error.h"
#include "support/world_fingerprint.h"
#include "tumble/enum_names.h"
#include "tumble/scene.h"
#include "tumble/snapshot.h"
#include "tumble/world.h"

namespace tumble::testing {
namespace {

using Bytes = std::vector<std::byte>;

// Every field of every manifold, point ids, ages and impulses included, plus candidates and
// events, as raw 64-bit words: what the collision module carries into the next step.
std::vector<std::uint64_t> contactState(const World& world) {
  std::vector<std::uint64_t> out;
  auto real = [&](double v) { out.push_back(std::bit_cast<std::uint64_t>(v)); };
  auto vec = [&](const Vec3& v) {
    for (int i = 0; i < 3; ++i) real(v[i]);
  };
  const ContactCache& cache = world.contactCache();
  for (std::size_t k = 0; k < world.contacts().size(); ++k) {
    const collision::Manifold& m = world.contacts()[k];
    out.insert(out.end(), {m.a, m.b, m.ownerA, m.ownerB, m.pointCount});
    vec(m.normal);
    vec(m.tangent1);
    vec(m.tangent2);
    for (std::size_t i = 0; i < m.pointCount; ++i) {
      const collision::ContactPoint& p = m.points[i];
      const PointMemory& kept = cache.memories()[k].points[i];
      vec(p.position);
      vec(p.localA);
      vec(p.localB);
      real(p.depth);
      out.insert(out.end(), {kept.id, kept.age});
      real(kept.normalImpulse);
      real(kept.tangentImpulse[0]);
      real(kept.tangentImpulse[1]);
      real(kept.drift[0]);
      real(kept.drift[1]);
    }
  }
  const collision::CollisionWorld& c = world.collisionWorld();
  for (const auto* list :
       {&c.candidatePairs(), &cache.beginEvents(), &cache.persistEvents(), &cache.endEvents()}) {
    out.push_back(list->size());
    for (const collision::ContactPair& p : *list)
      out.insert(out.end(), {p.a, p.b, p.ownerA, p.ownerB});
  }
  real(c.settings().speculativeMargin);
  return out;
}

// memcmp rather than ==, so that -0 against +0 or two different NaNs count as differences.
template <typename T>
::testing::AssertionResult bitIdentical(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) {
    return ::testing::AssertionFailure() << "sizes differ: " << a.size() << " vs " << b.size();
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::memcmp(&a[i], &b[i], sizeof(T)) != 0) {
      return ::testing::AssertionFailure() << "first difference at value " << i;
    }
  }
  return ::testing::AssertionSuccess();
}

// The observable state a later step depends on, bodies and contacts, bit for bit.
::testing::AssertionResult sameWorld(const World& a, const World& b) {
  if (auto r = bitIdentical(fingerprint(a), fingerprint(b)); !r) return r << " (bodies)";
  if (auto r = bitIdentical(contactState(a), contactState(b)); !r) return r << " (contacts)";
  return ::testing::AssertionSuccess();
}

void run(World& world, double dt, int steps) {
  for (int i = 0; i < steps; ++i) world.step(dt);
}

// ---- continuing from a snapshot ---------------------------------------------------------------

struct SceneRun {
  const char* scene;
  int before;  // steps before the snapshot
  int after;   // steps after it
  friend void PrintTo(const SceneRun& run, std::ostream* out) {
    *out << run.scene << ", " << run.before << " + " << run.after << " steps";
  }
};

class ModuleSnapshot : public ::testing::TestWithParam<SceneRun> {};

TEST_P(ModuleSnapshot, RestoredRunContinuesBitIdentically) {
  const SceneRun& p = GetParam();
  const Scene scene = loadBuiltinScene(p.scene);
  std::unique_ptr<World> original = buildWorld(scene);
  run(*original, scene.dt, p.before);
  const Bytes snapshot = saveSnapshot(*original);
  run(*original, scene.dt, p.after);

  World fresh;
  restoreSnapshot(fresh, snapshot);
  run(fresh, scene.dt, p.after);
  EXPECT_TRUE(sameWorld(fresh, *original)) << "restored into a fresh world";

  // A world with other bodies, settings and contacts loses all of them to the snapshot.
  std::unique_ptr<World> busy = buildWorld(loadBuiltinScene("tower"));
  WorldSettings other = busy->settings();
  other.substeps = 7;
  busy->setSettings(other);
  run(*busy, 1.0 / 60.0, 20);
  restoreSnapshot(*busy, snapshot);
  run(*busy, scene.dt, p.after);
  EXPECT_TRUE(sameWorld(*busy, *original)) << "restored over a world in another state";
  EXPECT_EQ(saveSnapshot(*busy), saveSnapshot(*original));
}

INSTANTIATE_TEST_SUITE_P(BuiltinScenes, ModuleSnapshot,
                         ::testing::Values(SceneRun{"tutorial", 60, 60}, SceneRun{"pile", 30, 15},
                                           SceneRun{"pyramid", 60, 40}, SceneRun{"cradle", 50, 60},
                                           SceneRun{"dzhanibekov", 60, 60},
                                           SceneRun{"bounce", 40, 60},
                                           SceneRun{"cone_roll", 60, 40}),
                         [](const auto& info) { return std::string(info.param.scene); });

// A box resting on a floor (contacts with warm-start impulses) and a ball, all small.
std::unique_ptr<World> smallWorld() {
  auto world = std::make_unique<World>();
  BodyDef floor = testing::staticBox(Vec3(2.0, 0.5, 2.0), Vec3(0.0, -0.5, 0.0));
  floor.name = "floor";
  world->createBody(floor);
  BodyDef box;
  box.name = "box";
  box.shape = collision::Box{Vec3(0.375, 0.22, 0.25)};
  box.mass = 2.5;
  box.position = Vec3(0.0, 0.22, 0.0);
  box.angularVelocity = Vec3(0.0, 0.3, 0.0);
  world->createBody(box);
  BodyDef ball;
  ball.name = "ball";
  ball.shape = collision::Sphere{0.15};
  ball.position = Vec3(1.0, 0.45, 0.0);
  ball.restitution = 0.6;
  world->createBody(ball);
  return world;
}

TEST(ModuleSnapshot, WarmStartImpulsesAndAgesAreRestored) {
  std::unique_ptr<World> world = smallWorld();
  run(*world, 1.0 / 60.0, 40);
  World restored;
  restoreSnapshot(restored, saveSnapshot(*world));
  ASSERT_FALSE(world->contacts().empty());
  bool warm = false;
  for (const ManifoldMemory& m : restored.contactCache().memories()) {
    for (const PointMemory& p : m.contacts()) warm = warm || (p.normalImpulse > 0.0 && p.age > 0);
  }
  EXPECT_TRUE(warm) << "the resting box's points should carry impulses from earlier steps";
  EXPECT_TRUE(sameWorld(restored, *world));
  EXPECT_EQ(restored.solvedContactPoints(), world->solvedContactPoints());
  for (auto kind : {World::ContactEventKind::Begin, World::ContactEventKind::Persist,
                    World::ContactEventKind::End}) {
    const auto a = restored.contactEvents(kind), b = world->contactEvents(kind);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].a, b[i].a);
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a[i].normalForce),
                std::bit_cast<std::uint64_t>(b[i].normalForce));
    }
  }
}

// Sleep state (who sleeps, how long the rest have rested) and the rolling and spinning
// resistances are part of what a snapshot carries: a world saved with some bodies asleep and
// others settling wakes and sleeps on the same steps after a restore.
TEST(ModuleSnapshot, SleepingBodiesAndRestingTimesAreRestored) {
  std::unique_ptr<World> world = smallWorld();
  WorldSettings settings = world->settings();
  settings.sleeping = true;
  world->setSettings(settings);
  BodyDef rolling;
  rolling.shape = collision::Sphere{0.2};
  rolling.position = Vec3(-1.0, 0.2, 0.0);
  rolling.linearVelocity = Vec3(0.3, 0.0, 0.0);
  rolling.rollingResistance = 0.01;
  rolling.spinningFriction = 0.01;
  const BodyId ball = world->createBody(rolling);
  bool someAsleep = false, someAwake = true;
  for (int i = 0; i < 300 && !(someAsleep && someAwake); ++i) {
    world->step(1.0 / 60.0);
    someAsleep = someAwake = false;
    for (const BodyId id : world->bodyIds()) {
      if (!world->body(id).isDynamic()) continue;
      (world->body(id).isAsleep() ? someAsleep : someAwake) = true;
    }
  }
  ASSERT_TRUE(someAsleep && someAwake) << "the test wants a world half asleep";
  World restored;
  restoreSnapshot(restored, saveSnapshot(*world));
  EXPECT_EQ(restored.body(ball).rollingResistance(), 0.01);
  for (int i = 0; i < 120; ++i) {
    world->step(1.0 / 60.0);
    restored.step(1.0 / 60.0);
    for (const BodyId id : world->bodyIds()) {
      ASSERT_EQ(restored.body(id).isAsleep(), world->body(id).isAsleep()) << "step " << i;
    }
  }
  EXPECT_TRUE(sameWorld(restored, *world));
}

// The solver's sweep order depends on how many passes every earlier step made, which depends on
// the solver variant and the iteration counts: each combination must survive a snapshot.
TEST(ModuleSnapshot, EverySolverVariantContinuesBitIdentically) {
  for (const ContactSolver variant : {ContactSolver::SequentialImpulse, ContactSolver::SoftStep}) {
    for (const int iterations : {1, 2, 3}) {
      std::unique_ptr<World> world = smallWorld();
      WorldSettings settings = world->settings();
      settings.contactSolver = variant;
      settings.iterations = iterations;
      settings.relaxIterations = iterations % 2;
      settings.substeps = iterations == 2 ? 3 : 1;
      world->setSettings(settings);
      run(*world, 1.0 / 60.0, 25);
      World restored;
      restoreSnapshot(restored, saveSnapshot(*world));
      run(*world, 1.0 / 60.0, 25);
      run(restored, 1.0 / 60.0, 25);
      EXPECT_TRUE(sameWorld(restored, *world))
          << nameOf(variant) << ", " << iterations << " iterations";
    }
  }
}

TEST(ModuleSnapshot, IdsAndGenerationsSurviveCreationAndDestruction) {
  const Scene scene = loadBuiltinScene("tutorial");
  std::unique_ptr<World> world = smallWorld();
  std::vector<BodyId> ids;
  for (int i = 0; i < 5; ++i) {
    BodyDef def;
    def.shape = collision::Sphere{0.1};
    def.position = Vec3(-1.5 + 0.6 * i, 1.0, 1.0);
    ids.push_back(world->createBody(def));
  }
  run(*world, 1.0 / 60.0, 10);
  world->destroyBody(ids[1]);
  world->destroyBody(ids[3]);
  BodyDef again;
  again.shape = collision::Box{Vec3(0.1, 0.1, 0.1)};
  again.position = Vec3(0.0, 1.5, -1.0);
  const BodyId reused = world->createBody(again);  // takes slot 3, generation 2
  ASSERT_EQ(reused.index, ids[3].index);
  ASSERT_EQ(reused.generation, 2u);
  world->destroyBody(ids[4]);  // its manifold ends only at the next step: saved mid-way
  const Bytes snapshot = saveSnapshot(*world);

  World restored;
  restoreSnapshot(restored, snapshot);
  EXPECT_EQ(restored.bodyIds(), world->bodyIds());
  EXPECT_FALSE(restored.isValid(ids[3]));
  EXPECT_TRUE(restored.isValid(reused));
  EXPECT_EQ(restored.body(reused).name(), world->body(reused).name());
  // The free list is replayed in the same order: the next bodies land in the same slots.
  EXPECT_EQ(restored.createBody(again), world->createBody(again));
  EXPECT_EQ(restored.createBody(again), world->createBody(again));
  run(restored, scene.dt, 30);
  run(*world, scene.dt, 30);
  EXPECT_TRUE(sameWorld(restored, *world));
}

TEST(ModuleSnapshot, FileRoundTripAndUnreadablePath) {
  std::unique_ptr<World> world = smallWorld();
  run(*world, 1.0 / 60.0, 20);
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("tumble_snapshot_test_" + std::to_string(::getpid()) + ".snap");
  saveSnapshot(*world, file);
  World restored;
  restoreSnapshot(restored, file);
  EXPECT_TRUE(sameWorld(restored, *world));
  std::filesystem::remove(file);

  const std::vector<double> before = fingerprint(restored);
  EXPECT_TRUE(throwsErrorMentioning([&] { restoreSnapshot(restored, file); },
                                    {file.string(), "cannot be opened"}));
  EXPECT_TRUE(throwsErrorMentioning(
      [&] { saveSnapshot(*world, std::filesystem::path("/nonexistent-dir/x.snap")); },
      {"/nonexistent-dir/x.snap", "cannot be written"}));
  EXPECT_TRUE(bitIdentical(fingerprint(restored), before));
}

// ---- rejection ---------------------------------------------------------------------------------

// FNV-1a 64 as published (offset basis 14695981039346656037, prime 1099511628211): the test's own
// copy, so that a snapshot edited here passes the checksum and reaches the field checks.
std::uint64_t fnv1a(const std::byte* data, std::size_t size) {
  std::uint64_t hash = 14695981039346656037ull;
  for (std::size_t i = 0; i < size; ++i)
    hash = (hash ^ std::to_integer<std::uint64_t>(data[i])) * 1099511628211ull;
  return hash;
}

constexpr std::size_t kHeader = 28;

void resign(Bytes& bytes) {
  const std::uint64_t sum = fnv1a(bytes.data() + kHeader, bytes.size() - kHeader);
  for (int i = 0; i < 8; ++i) bytes[20 + i] = static_cast<std::byte>(sum >> (8 * i));
}

// Replaces every occurrence of `from`'s bit pattern in the payload by `to`'s (a body's shape is
// stored with the body and with its collider), and re-signs the payload.
Bytes withDouble(Bytes bytes, double from, double to) {
  std::byte pattern[8], replacement[8];
  std::memcpy(pattern, &from, 8);  // the format is little-endian, as is every machine we build on
  std::memcpy(replacement, &to, 8);
  std::size_t found = 0;
  for (std::size_t i = kHeader; i + 8 <= bytes.size(); ++i) {
    if (std::memcmp(&bytes[i], pattern, 8) == 0) {
      ++found;
      std::memcpy(&bytes[i], replacement, 8);
    }
  }
  EXPECT_GE(found, 1u) << "the value should occur in the snapshot";
  resign(bytes);
  return bytes;
}

// A target that differs from the snapshot, with everything it holds recorded.
struct Target {
  std::unique_ptr<World> world = smallWorld();
  Target() { run(*world, 1.0 / 60.0, 5); }
  ::testing::AssertionResult unchanged(const Bytes& before) const {
    if (saveSnapshot(*world) != before) return ::testing::AssertionFailure() << "the world changed";
    return ::testing::AssertionSuccess();
  }
};

Bytes smallSnapshot() {
  std::unique_ptr<World> world = smallWorld();
  run(*world, 1.0 / 60.0, 30);
  return saveSnapshot(*world);
}

TEST(ModuleSnapshot, EveryTruncationIsRejected) {
  const Bytes snapshot = smallSnapshot();
  Target target;
  const Bytes before = saveSnapshot(*target.world);
  for (std::size_t length = 0; length < snapshot.size(); ++length) {
    const std::span<const std::byte> cut(snapshot.data(), length);
    ASSERT_TRUE(throwsErrorMentioning([&] { restoreSnapshot(*target.world, cut); },
                                      {"snapshot", "truncated at byte " + std::to_string(length)}))
        << "length " << length;
  }
  EXPECT_TRUE(target.unchanged(before));
  Bytes longer = snapshot;
  longer.push_back(std::byte{0});
  EXPECT_TRUE(
      throwsErrorMentioning([&] { restoreSnapshot(*target.world, longer); }, {"unexpected bytes"}));
  EXPECT_TRUE(target.unchanged(before));
}

TEST(ModuleSnapshot, EveryFlippedByteIsRejected) {
  const Bytes snapshot = smallSnapshot();
  Target target;
  const Bytes before = saveSnapshot(*target.world);
  for (std::size_t i = 0; i < snapshot.size(); ++i) {
    Bytes corrupt = snapshot;
    corrupt[i] ^= std::byte{0xFF};
    const char* expected = i < 8    ? "bad magic"
                           : i < 12 ? "unsupported version"
                           : i < 20 ? "payload"
                                    : "checksum mismatch";
    ASSERT_TRUE(throwsErrorMentioning([&] { restoreSnapshot(*target.world, corrupt); }, {expected}))
        << "byte " << i;
  }
  EXPECT_TRUE(target.unchanged(before));
}

TEST(ModuleSnapshot, WrongMagicAndVersionAreNamed) {
  Bytes snapshot = smallSnapshot();
  Target target;
  const Bytes before = saveSnapshot(*target.world);
  Bytes scene(snapshot);
  std::memcpy(scene.data(), "{\"format", 8);
  EXPECT_TRUE(throwsErrorMentioning([&] { restoreSnapshot(*target.world, scene); },
                                    {"bad magic", "TUMBSNAP"}));
  Bytes future(snapshot);
  future[8] = std::byte{4};
  EXPECT_TRUE(throwsErrorMentioning([&] { restoreSnapshot(*target.world, future); },
                                    {"unsupported version 4", "reads version 3"}));
  EXPECT_TRUE(target.unchanged(before));
}

TEST(ModuleSnapshot, FieldsOutOfRangeAreNamedAndChangeNothing) {
  std::unique_ptr<World> source = smallWorld();
  const Bytes snapshot = saveSnapshot(*source);  // before any step: the values are as created
  Target target;
  const Bytes before = saveSnapshot(*target.world);
  auto rejects = [&](const Bytes& bytes, std::initializer_list<std::string> fragments) {
    const auto result =
        throwsErrorMentioning([&] { restoreSnapshot(*target.world, bytes); }, fragments);
    return result ? target.unchanged(before) : result;
  };
  // Each value replaced belongs to one field only (the margin and the match distance share 0.02
  // m; the margin is checked first): the box (slot 1) weighs 2.5 kg and is 0.75 m long, the ball
  // (slot 2) has restitution 0.6.
  EXPECT_TRUE(rejects(withDouble(snapshot, 2.5, -1.0), {"body 1", "mass_properties.mass = -1"}));
  EXPECT_TRUE(rejects(withDouble(snapshot, 0.375, -0.375),
                      {"body 1", "shape.box.half_extents[0] = -0.375"}));
  EXPECT_TRUE(
      rejects(withDouble(snapshot, 0.25, std::nan("")), {"body 1", "half_extents[2] = nan"}));
  EXPECT_TRUE(rejects(withDouble(snapshot, 0.6, 2.0), {"body 2", "restitution = 2"}));
  EXPECT_TRUE(rejects(withDouble(snapshot, -9.81, INFINITY), {"settings", "gravity"}));
  EXPECT_TRUE(rejects(withDouble(snapshot, 0.02, -0.02), {"settings.speculative_margin = -0.02"}));
}

// ---- the refused step --------------------------------------------------------------------------

// A step refused because one body would run off to 1e300 m: the world must come out of it as if
// the call had never happened, contacts and solver included.
TEST(ModuleRefusedStep, LeavesContactsAndLaterStepsAsIfNeverCalled) {
  const double dt = 1.0 / 60.0;
  std::unique_ptr<World> refused = smallWorld();
  std::unique_ptr<World> untouched = smallWorld();
  BodyDef rocketDef;
  rocketDef.name = "rocket";
  rocketDef.shape = collision::Sphere{0.1};
  rocketDef.position = Vec3(-1.5, 0.3, 1.5);
  const BodyId rocket = refused->createBody(rocketDef);
  untouched->createBody(rocketDef);
  run(*refused, dt, 25);
  run(*untouched, dt, 25);
  ASSERT_GT(refused->solvedContactPoints(), 0u);

  const std::vector<std::uint64_t> contactsBefore = contactState(*refused);
  const Bytes stateBefore = saveSnapshot(*refused);
  const Vec3 velocity = refused->body(rocket).linearVelocity();
  refused->setLinearVelocity(rocket, Vec3(1e300, 0.0, 0.0));
  EXPECT_TRUE(throwsErrorMentioning([&] { refused->step(dt); },
                                    {"step: body", "the world was left as it was"}));
  refused->setLinearVelocity(rocket, velocity);
  EXPECT_TRUE(bitIdentical(contactState(*refused), contactsBefore));
  EXPECT_EQ(saveSnapshot(*refused), stateBefore);

  for (int i = 0; i < 40; ++i) {
    refused->step(dt);
    untouched->step(dt);
    ASSERT_TRUE(sameWorld(*refused, *untouched)) << "step " << i << " after the refused one";
  }
}

}  // namespace
}  // namespace tumble::testing

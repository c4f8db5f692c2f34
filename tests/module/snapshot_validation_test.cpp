// A checksum is not validation: snapshots edited field by field and re-signed, each holding one
// state no world can reach, are refused by name and change nothing; the states at the edge of
// what a world can reach (a generation at its largest, the last collider id) are accepted and
// behave as the world would.

#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "module/snapshot_model.h"
#include "support/bodies.h"
#include "support/expect_error.h"
#include "support/world_fingerprint.h"
#include "tumble/snapshot.h"
#include "tumble/world.h"

namespace tumble::testing {
namespace {

using model::Bytes;
constexpr std::uint32_t kMax32 = std::numeric_limits<std::uint32_t>::max();

struct Source {
  std::unique_ptr<World> world;
  BodyId floor, resting, gone, reused;
};

// A floor (slot 0), a box resting on it (slot 1), and a box (slot 2) destroyed after the last
// step, so that its manifold with the floor still waits for the next step to end it; a new box
// then took slot 2 at generation 2.
Source source() {
  Source s;
  WorldSettings settings;
  settings.sleeping = true;
  s.world = std::make_unique<World>(settings);
  BodyDef floor = namedCube("floor", Vec3(0.0, -0.5, 0.0), BodyType::Static);
  floor.shape = collision::Box{Vec3(3.0, 0.5, 3.0)};
  s.floor = s.world->createBody(floor);
  s.resting = s.world->createBody(namedCube("resting", Vec3(0.0, 0.25, 0.0)));
  s.gone = s.world->createBody(namedCube("gone", Vec3(1.5, 0.25, 0.0)));
  for (int i = 0; i < 20; ++i) s.world->step(1.0 / 60.0);
  s.world->destroyBody(s.gone);
  s.reused = s.world->createBody(namedCube("reused", Vec3(-1.5, 2.0, 0.0)));
  return s;
}

// The manifold between the floor and the destroyed box.
model::Manifold& pendingManifold(model::Snapshot& s, std::size_t* at = nullptr) {
  for (std::size_t i = 0; i < s.manifolds.size(); ++i) {
    bool aLive = false, bLive = false;
    for (const model::Collider& c : s.colliders) {
      aLive = aLive || c.id == s.manifolds[i].a;
      bLive = bLive || c.id == s.manifolds[i].b;
    }
    if (!aLive || !bLive) {
      if (at) *at = i;
      return s.manifolds[i];
    }
  }
  throw std::runtime_error("no manifold names a destroyed collider");
}

class ModuleSnapshotValidation : public ::testing::Test {
protected:
  void SetUp() override {
    src = source();
    original = saveSnapshot(*src.world);
    decoded = model::decode(original);
    Source other = source();
    other.world->step(1.0 / 60.0);
    target = std::move(other.world);
    targetState = saveSnapshot(*target);
  }
  // Throws tumble::Error mentioning every fragment, and the target is unchanged to the byte.
  ::testing::AssertionResult refused(const model::Snapshot& edited,
                                     std::initializer_list<std::string> fragments) {
    const std::vector<double> before = fingerprint(*target);
    const Bytes bytes = model::encode(edited);
    if (auto r = throwsErrorMentioning([&] { restoreSnapshot(*target, bytes); }, fragments); !r)
      return r;
    if (saveSnapshot(*target) != targetState || fingerprint(*target) != before) {
      return ::testing::AssertionFailure() << "the refused snapshot changed the world";
    }
    return ::testing::AssertionSuccess();
  }

  Source src;
  Bytes original;
  model::Snapshot decoded;
  std::unique_ptr<World> target;
  Bytes targetState;
};

TEST_F(ModuleSnapshotValidation, TheSourceHoldsAPendingManifold) {
  std::size_t at = 0;
  const model::Manifold& m = pendingManifold(decoded, &at);
  EXPECT_TRUE(model::ownerIndex(m.ownerA) == src.gone.index ||
              model::ownerIndex(m.ownerB) == src.gone.index);
  EXPECT_EQ(model::encode(decoded), original);
  // As saved, it restores, and destroying the floor (which wakes what shared a manifold with it)
  // works on the restored world.
  World restored;
  restoreSnapshot(restored, original);
  restored.destroyBody(src.floor);
  restored.step(1.0 / 60.0);
}

// The reported crash: the destroyed box's side of the pending manifold pointed at slot 1000. The
// collider is gone, so nothing compared the owner with it; the next destroyBody of the floor
// indexed the body slots with it.
TEST_F(ModuleSnapshotValidation, AManifoldOwnerOutOfRangeIsRefused) {
  std::size_t at = 0;
  model::Manifold& m = pendingManifold(decoded, &at);
  const bool goneIsA = model::ownerIndex(m.ownerA) == src.gone.index;
  (goneIsA ? m.ownerA : m.ownerB) = model::owner(1000, 1);
  const std::string field =
      "contacts.manifolds[" + std::to_string(at) + "]." + (goneIsA ? "owner_a" : "owner_b");
  EXPECT_TRUE(
      refused(decoded, {"snapshot", field, "index 1000", "names no body this world issued"}));
}

TEST_F(ModuleSnapshotValidation, ManifoldOwnersMustNameBodiesTheWorldIssued) {
  auto edited = [&](auto change) {
    model::Snapshot s = decoded;
    model::Manifold& m = pendingManifold(s);
    std::uint64_t& gone = model::ownerIndex(m.ownerA) == src.gone.index ? m.ownerA : m.ownerB;
    change(s, m, gone);
    return s;
  };
  // A generation the slot never reached, and generation 0, which is never issued.
  EXPECT_TRUE(
      refused(edited([&](auto&, auto&, std::uint64_t& o) { o = model::owner(src.gone.index, 3); }),
              {"generation 3", "names no body this world issued"}));
  EXPECT_TRUE(
      refused(edited([&](auto&, auto&, std::uint64_t& o) { o = model::owner(src.gone.index, 0); }),
              {"generation 0", "names no body this world issued"}));
  // The live body now in that slot: but its collider is not the one the manifold names.
  EXPECT_TRUE(refused(edited([&](auto&, auto&, std::uint64_t& o) {
                        o = model::owner(src.reused.index, 2);
                      }),
                      {"a live body, but collider", "is gone"}));
  // Both sides the same body.
  EXPECT_TRUE(refused(edited([&](auto&, model::Manifold& m, std::uint64_t& o) {
                        o = o == m.ownerA ? m.ownerB : m.ownerA;
                      }),
                      {"a body never touches itself"}));
}

TEST_F(ModuleSnapshotValidation, EventsAndCandidatesMustAgreeWithTheManifolds) {
  ASSERT_FALSE(decoded.persistEvents.empty());
  model::Snapshot dropped = decoded;
  dropped.persistEvents.pop_back();
  EXPECT_TRUE(refused(dropped, {"must be in exactly one of begin_events and persist_events"}));
  model::Snapshot both = decoded;
  both.endEvents = both.persistEvents;
  EXPECT_TRUE(refused(both, {"its pair is also in end_events"}));
  model::Snapshot noCandidate = decoded;
  noCandidate.candidates.clear();
  EXPECT_TRUE(refused(noCandidate, {"contacts.manifolds[0]", "no candidate pair"}));
  model::Snapshot wrongOwner = decoded;
  wrongOwner.endEvents = {{1, 2, model::owner(7, 1), model::owner(0, 1)}};
  EXPECT_TRUE(refused(wrongOwner, {"contacts.end_events[", "owner_a", "index 7"}));
}

TEST_F(ModuleSnapshotValidation, SlotsGenerationsAndTheFreeListMustAgree) {
  model::Snapshot zero = decoded;
  zero.slots.push_back({0, 0, {}});
  zero.freeSlots.push_back(static_cast<std::uint32_t>(zero.slots.size() - 1));
  EXPECT_TRUE(refused(zero, {"body 3", "generation = 0"}));
  model::Snapshot unlisted = decoded;
  unlisted.slots.push_back({4, 0, {}});
  EXPECT_TRUE(refused(unlisted, {"free slots", "0 listed, but 1 slots are free"}));
  model::Snapshot twice = decoded;
  twice.slots.push_back({4, 0, {}});
  twice.freeSlots = {3, 3};
  EXPECT_TRUE(refused(twice, {"free slots", "index 3: must name a free slot"}));
  model::Snapshot live = decoded;
  live.freeSlots.push_back(src.resting.index);
  EXPECT_TRUE(refused(live, {"free slots", "index 1: must name a free slot"}));
}

// A slot that issued the largest generation is retired: destroying its body does not free it,
// the next body gets a new slot, and ids already issued or never issued (generation 0) stay so.
TEST_F(ModuleSnapshotValidation, TheLargestGenerationRetiresItsSlot) {
  model::Snapshot last = decoded;
  last.slots[src.resting.index].generation = kMax32;
  for (model::Collider& c : last.colliders) {
    if (c.owner == model::owner(src.resting.index, src.resting.generation))
      c.owner = model::owner(src.resting.index, kMax32);
  }
  for (std::vector<model::Pair>* list :
       {&last.candidates, &last.beginEvents, &last.persistEvents, &last.endEvents}) {
    for (model::Pair& p : *list) {
      for (std::uint64_t* o : {&p.ownerA, &p.ownerB}) {
        if (*o == model::owner(src.resting.index, src.resting.generation))
          *o = model::owner(src.resting.index, kMax32);
      }
    }
  }
  for (model::Manifold& m : last.manifolds) {
    for (std::uint64_t* o : {&m.ownerA, &m.ownerB}) {
      if (*o == model::owner(src.resting.index, src.resting.generation))
        *o = model::owner(src.resting.index, kMax32);
    }
  }
  World world;
  restoreSnapshot(world, model::encode(last));
  const BodyId oldest{src.resting.index, kMax32};
  ASSERT_TRUE(world.isValid(oldest));
  world.destroyBody(oldest);
  const BodyId next = world.createBody(namedCube("next", Vec3(0.0, 2.0, 2.0)));
  EXPECT_NE(next.generation, 0u);
  EXPECT_NE(next.index, src.resting.index) << "the retired slot was reused";
  EXPECT_FALSE(world.isValid(oldest));
  EXPECT_FALSE(world.isValid(BodyId{src.resting.index, 0}));

  // The retired slot stays off the free list in the world's own snapshot, which restores.
  const Bytes saved = saveSnapshot(world);
  const model::Snapshot s = model::decode(saved);
  EXPECT_EQ(s.slots[src.resting.index].generation, kMax32);
  for (const std::uint32_t index : s.freeSlots) EXPECT_NE(index, src.resting.index);
  World again;
  restoreSnapshot(again, saved);
  EXPECT_EQ(saveSnapshot(again), saved);

  // Listing it as free would let the next createBody wrap its generation to 0.
  model::Snapshot listed = s;
  listed.freeSlots.push_back(src.resting.index);
  EXPECT_TRUE(refused(listed, {"free slots", "index 1", "generation can still grow"}));
}

TEST_F(ModuleSnapshotValidation, TheLastColliderIdIsIssuedOnceAndNeverWraps) {
  model::Snapshot late = decoded;
  late.nextColliderId = kMax32 - 1;
  World world;
  restoreSnapshot(world, model::encode(late));
  const BodyId last = world.createBody(namedCube("last", Vec3(0.0, 3.0, 0.0)));
  EXPECT_EQ(world.body(last).collider(), kMax32 - 1);
  const std::vector<double> before = fingerprint(world);
  const Bytes state = saveSnapshot(world);
  const BodyDef oneMore = namedCube("one more", Vec3(1.0, 3.0, 0.0));
  EXPECT_TRUE(throwsErrorMentioning([&] { world.createBody(oneMore); },
                                    {"collider id", "every collider id has been issued"}));
  EXPECT_EQ(fingerprint(world), before);
  EXPECT_EQ(saveSnapshot(world), state);
  World again;
  restoreSnapshot(again, state);
}

TEST_F(ModuleSnapshotValidation, SleepAndMotionOnlyWhereTheWorldPutsThem) {
  model::Snapshot staticAsleep = decoded;
  staticAsleep.slots[src.floor.index].body.asleep = 1;
  EXPECT_TRUE(refused(staticAsleep, {"body 0", "asleep = 1: only a dynamic body sleeps"}));
  model::Snapshot sleepingOff = decoded;
  sleepingOff.sleeping = 0;
  sleepingOff.slots[src.resting.index].body.asleep = 1;
  EXPECT_TRUE(refused(sleepingOff, {"body 1", "sleeping is off"}));
  model::Snapshot movingFloor = decoded;
  movingFloor.slots[src.floor.index].body.linearVelocity[0] = 1.0;
  EXPECT_TRUE(refused(movingFloor, {"body 0", "linear_velocity", "a static body never moves"}));
  model::Snapshot pushedFloor = decoded;
  pushedFloor.slots[src.floor.index].body.force[1] = 1.0;
  EXPECT_TRUE(refused(pushedFloor, {"body 0", "force", "accumulates no force"}));
}

TEST_F(ModuleSnapshotValidation, CollidersFollowTheirBodiesAndTheMarginItsBounds) {
  model::Snapshot moved = decoded;
  moved.colliders[1].worldPose[0] += 0.5;
  EXPECT_TRUE(refused(moved, {"body 1", "world pose is not where the body's pose puts it"}));
  model::Snapshot wide = decoded;
  wide.contactSettings[0] = 1e300;
  EXPECT_TRUE(refused(wide, {"contacts.settings.speculative_margin = 1", "must lie in [0.02, 2]"}));
  model::Snapshot loose = decoded;
  loose.contactSettings[1] = 0.5;
  EXPECT_TRUE(refused(loose, {"contacts.settings.match_distance = 0.5"}));
}

// The pose a manifold was built at decides whether the next step reuses its points, so a stored
// one is checked like any other pose and normal.
TEST_F(ModuleSnapshotValidation, AManifoldsBuildPoseIsChecked) {
  ASSERT_FALSE(decoded.manifolds.empty());
  EXPECT_EQ(decoded.manifolds[0].buildValid, 1);
  model::Snapshot flag = decoded;
  flag.manifolds[0].buildValid = 2;
  EXPECT_TRUE(refused(flag, {"manifold 0", "a flag must be 0 or 1, not 2"}));
  model::Snapshot turned = decoded;
  turned.manifolds[0].buildRelativePose[3] += 0.5;  // w
  EXPECT_TRUE(refused(turned, {"contacts.manifolds[0].build.relative_pose.orientation"}));
  model::Snapshot far = decoded;
  far.manifolds[0].buildRelativePose[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(refused(far, {"contacts.manifolds[0].build.relative_pose.position"}));
  model::Snapshot longNormal = decoded;
  longNormal.manifolds[0].buildNormalInA = {0.0, 2.0, 0.0};
  EXPECT_TRUE(refused(longNormal, {"contacts.manifolds[0].build.normal_in_a", "unit length"}));
  model::Snapshot negative = decoded;
  negative.manifolds[0].buildMargin = -0.01;
  EXPECT_TRUE(refused(negative, {"contacts.manifolds[0].build.margin = -0.01"}));
}

}  // namespace
}  // namespace tumble::testing

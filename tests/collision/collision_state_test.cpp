// CollisionWorld state as values: an exported world imported elsewhere carries on bit for bit
// (ids, ages and impulses matched the same way), a saved contact state or a mark undoes an update,
// and bad states are refused by field name without changing the world.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "geometry_oracle.h"
#include "tumble/collision/collision_world.h"
#include "tumble/error.h"

namespace tumble::collision::test {
namespace {

// A box on a floor, a cone on its side and a sphere dropping onto the box: several manifolds,
// multi-point ones, speculative ones.
std::vector<ColliderId> populate(CollisionWorld& world) {
  std::vector<ColliderId> ids;
  ColliderDef floor;
  floor.shape = Box{Vec3(5.0, 0.5, 5.0)};
  floor.bodyPose = at(Vec3(0.0, -0.5, 0.0));
  floor.isStatic = true;
  floor.owner = 7;
  ids.push_back(world.add(floor));
  ColliderDef box;
  box.shape = Box{Vec3(0.5, 0.25, 0.5)};
  box.bodyPose = at(Vec3(0.0, 0.249, 0.0));
  box.owner = 8;
  ids.push_back(world.add(box));
  ColliderDef cone;
  cone.shape = Cone{0.3, 0.8};
  cone.localPose = centroidLocalPose(cone.shape);
  cone.bodyPose = at(Vec3(2.0, 0.29, 0.0), rotation(1.2, Vec3::UnitZ()));
  cone.owner = 9;
  ids.push_back(world.add(cone));
  ColliderDef ball;
  ball.shape = Sphere{0.2};
  ball.bodyPose = at(Vec3(0.1, 0.7, 0.0));
  ball.owner = 10;
  ids.push_back(world.add(ball));
  return ids;
}

// The poses of step `k`: the box slides and turns a little, the ball falls onto it.
void move(CollisionWorld& world, const std::vector<ColliderId>& ids, int k) {
  world.setBodyPose(ids[1], at(Vec3(0.001 * k, 0.249, 0.0), rotation(0.002 * k, Vec3::UnitY())));
  world.setBodyPose(ids[3], at(Vec3(0.1, 0.7 - 0.02 * k, 0.0)));
}

std::vector<std::uint64_t> words(const CollisionWorld& world) {
  std::vector<std::uint64_t> out;
  auto real = [&](double v) { out.push_back(std::bit_cast<std::uint64_t>(v)); };
  for (const Manifold& m : world.manifolds()) {
    out.insert(out.end(), {m.a, m.b, m.ownerA, m.ownerB, m.pointCount});
    for (int i = 0; i < 3; ++i) real(m.normal[i]);
    for (const ContactPoint& p : m.contacts()) {
      for (int i = 0; i < 3; ++i) real(p.localA[i]);
      for (int i = 0; i < 3; ++i) real(p.localB[i]);
      real(p.depth);
      out.push_back(p.refreshedFrom);
    }
  }
  out.push_back(world.candidatePairs().size());
  for (const ContactPair& p : world.candidatePairs())
    out.insert(out.end(), {p.a, p.b, p.ownerA, p.ownerB});
  real(world.settings().speculativeMargin);
  out.push_back(world.colliderCount());
  return out;
}

void advance(CollisionWorld& world, const std::vector<ColliderId>& ids, int from, int to) {
  for (int k = from; k < to; ++k) {
    move(world, ids, k);
    world.update();
  }
}

TEST(CollisionState, ImportedWorldContinuesBitIdentically) {
  CollisionWorld original;
  const std::vector<ColliderId> ids = populate(original);
  advance(original, ids, 0, 12);
  ASSERT_GE(original.manifolds().size(), 2u);
  const CollisionState state = original.exportState();
  EXPECT_EQ(state.colliders.size(), 4u);
  EXPECT_EQ(state.nextId, ids.back() + 1);

  CollisionWorld copy(CollisionSettings{0.5});
  populate(copy);  // other colliders and settings, all replaced
  copy.importState(state);
  EXPECT_EQ(words(copy), words(original));
  advance(original, ids, 12, 24);
  advance(copy, ids, 12, 24);
  EXPECT_EQ(words(copy), words(original));
  EXPECT_GT(copy.pairCacheStats().reused, 0u) << "the imported manifolds should be reused";
  // New ids continue where the exporting world stopped.
  ColliderDef extra;
  extra.owner = 11;
  EXPECT_EQ(copy.add(extra), original.add(extra));
}

TEST(CollisionState, SavedContactStateUndoesAnUpdateAndAMarginChange) {
  CollisionWorld world;
  const std::vector<ColliderId> ids = populate(world);
  advance(world, ids, 0, 8);
  const std::vector<std::uint64_t> before = words(world);
  ContactState saved;
  world.saveContactState(saved);

  CollisionWorld untouched;
  populate(untouched);
  advance(untouched, ids, 0, 8);

  world.setSettings(CollisionSettings{1.5});  // pulls far pairs in
  world.update();
  world.restoreContactState(saved);
  EXPECT_EQ(words(world), before);
  advance(world, ids, 8, 16);
  advance(untouched, ids, 8, 16);
  EXPECT_EQ(words(world), words(untouched));
}

TEST(CollisionState, AMarkUndoesOneUpdateAndAMarginChangeByASwap) {
  CollisionWorld world;
  const std::vector<ColliderId> ids = populate(world);
  advance(world, ids, 0, 8);
  CollisionWorld untouched;
  populate(untouched);
  advance(untouched, ids, 0, 8);
  const std::vector<std::uint64_t> before = words(world);

  world.markUndoPoint();
  world.setSettings(CollisionSettings{1.5});
  move(world, ids, 8);
  world.update();
  ASSERT_NE(words(world), before);
  EXPECT_TRUE(world.undoToMark());
  EXPECT_EQ(words(world), before);
  // The colliders' poses are the caller's to put back; later updates then go on as if the
  // undone one had never run.
  advance(world, ids, 8, 16);
  advance(untouched, ids, 8, 16);
  EXPECT_EQ(words(world), words(untouched));

  // Two updates are one too many: nothing changes.
  world.markUndoPoint();
  advance(world, ids, 16, 18);
  const std::vector<std::uint64_t> twice = words(world);
  EXPECT_FALSE(world.undoToMark());
  EXPECT_EQ(words(world), twice);
  // Nor can it undo a restored state, which keeps nothing of what it replaced.
  ContactState saved;
  world.saveContactState(saved);
  world.markUndoPoint();
  world.update();
  world.restoreContactState(saved);
  EXPECT_FALSE(world.undoToMark());
  EXPECT_EQ(words(world), twice);
}

template <typename Action>
std::string errorOf(Action&& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(CollisionState, BadStatesAreRefusedByFieldAndChangeNothing) {
  CollisionWorld source;
  const std::vector<ColliderId> ids = populate(source);
  advance(source, ids, 0, 5);
  const CollisionState good = source.exportState();
  ASSERT_FALSE(good.contacts.manifolds.empty());

  CollisionWorld target;
  populate(target);
  advance(target, ids, 0, 2);
  const std::vector<std::uint64_t> before = words(target);
  auto refused = [&](CollisionState bad, const std::string& fragment) {
    const std::string message = errorOf([&] { target.importState(bad); });
    EXPECT_NE(message.find(fragment), std::string::npos) << message;
    EXPECT_EQ(words(target), before) << fragment;
  };
  CollisionState s = good;
  s.colliders[1].id = s.colliders[0].id;
  refused(s, "colliders[1].id");
  s = good;
  s.colliders[2].shape = Cone{-1.0, 0.8};
  refused(s, "colliders[2].shape.cone.radius = -1");
  s = good;
  s.colliders[0].worldPose.orientation = Quat(2.0, 0.0, 0.0, 0.0);
  refused(s, "colliders[0].world_pose.orientation");
  s = good;
  s.contacts.manifolds[0].b = s.nextId;
  refused(s, "contacts.manifolds[0].a, .b");
  s = good;
  s.contacts.manifolds[0].ownerA = 12345;
  refused(s, "contacts.manifolds[0].owner_a = 12345");
  s = good;
  s.contacts.manifolds[0].points[0].depth = std::nan("");
  refused(s, "contacts.manifolds[0].points[0].depth = nan");
  s = good;
  s.contacts.manifolds[0].normal = Vec3(0.0, 2.0, 0.0);
  refused(s, "contacts.manifolds[0].normal");
  s = good;
  s.contacts.manifolds.push_back(s.contacts.manifolds.front());
  refused(s, "must be sorted");
  s = good;
  s.contacts.settings.speculativeMargin = -0.1;
  refused(s, "settings.speculative_margin = -0.1");
  s = good;
  if (s.contacts.candidates.size() >= 2) {
    std::swap(s.contacts.candidates[0], s.contacts.candidates[1]);
    refused(s, "contacts.candidates[1]");
  }

  ContactState contacts = good.contacts;
  contacts.manifolds[0].points[0].depth = std::nan("");
  const std::string message = errorOf([&] { target.restoreContactState(contacts); });
  EXPECT_NE(message.find("contacts.manifolds[0].points[0].depth = nan"), std::string::npos)
      << message;
  EXPECT_EQ(words(target), before);
}

}  // namespace
}  // namespace tumble::collision::test

// A seeded, bounded fuzzer for snapshot restore. Real snapshots (bodies asleep, static and
// kinematic bodies, a destroyed body whose manifold is still pending, a reused slot) are decoded
// field by field, their indices, owners, generations, flags, counts and doubles changed, lists
// shortened, lengthened or reordered, and the result re-encoded with a valid checksum, so that
// every input reaches the library's field and cross-reference checks. Each input must either be
// refused with tumble::Error, the target world unchanged to the byte, or be accepted into a world
// that survives steps, the destruction and creation of every body, and a save that restores.
//
// The count is fixed and every input runs, however long that takes.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "module/snapshot_model.h"
#include "support/bodies.h"
#include "support/world_fingerprint.h"
#include "tumble/error.h"
#include "tumble/snapshot.h"
#include "tumble/world.h"

namespace tumble::testing {
namespace {

using model::Bytes;
using model::Tag;

constexpr int kInputs = 10000;
constexpr std::uint64_t kSeed = 20240611;
constexpr std::uint32_t kMax32 = std::numeric_limits<std::uint32_t>::max();

// A floor with a resting stack (asleep by the end), a kinematic paddle sweeping through a ball, a
// cone, a destroyed box whose manifolds with the floor wait for the next step to end them, and a
// new body in its slot.
std::unique_ptr<World> sourceWorld() {
  WorldSettings settings;
  settings.sleeping = true;
  auto world = std::make_unique<World>(settings);
  BodyDef floor = namedCube("floor", Vec3(0.0, -0.5, 0.0), BodyType::Static);
  floor.shape = collision::Box{Vec3(4.0, 0.5, 4.0)};
  world->createBody(floor);
  world->createBody(namedCube("low", Vec3(0.0, 0.25, 0.0)));
  world->createBody(namedCube("high", Vec3(0.0, 0.75, 0.0)));
  const BodyId doomed = world->createBody(namedCube("doomed", Vec3(1.5, 0.25, 0.0)));
  BodyDef paddle = namedCube("paddle", Vec3(-2.0, 0.3, 1.5), BodyType::Kinematic);
  paddle.linearVelocity = Vec3(0.4, 0.0, 0.0);
  world->createBody(paddle);
  BodyDef ball;
  ball.name = "ball";
  ball.shape = collision::Sphere{0.2};
  ball.position = Vec3(-1.4, 0.2, 1.5);
  world->createBody(ball);
  BodyDef cone;
  cone.name = "cone";
  cone.shape = collision::Cone{0.3, 0.6};
  cone.position = Vec3(1.5, 0.15, -1.5);
  world->createBody(cone);
  for (int i = 0; i < 90; ++i) world->step(1.0 / 60.0);
  world->addForce(world->bodyIds()[6], Vec3(0.5, 0.0, 0.0));  // pending until the next step
  world->destroyBody(doomed);
  world->createBody(namedCube("reused", Vec3(2.5, 1.0, 2.5)));
  return world;
}

// Deep enough to make any lost manifold owner reach World::destroyBody, cheap enough to repeat.
std::string exercise(World& world, const model::Snapshot& accepted) {
  auto issuedBefore = [&](BodyId id) {
    if (id.generation == 0 || id.index == BodyId{}.index) return true;
    return id.index < accepted.slots.size() && id.generation <= accepted.slots[id.index].generation;
  };
  auto affordable = [](const World& w) {
    const WorldSettings& s = w.settings();
    return static_cast<double>(w.bodyCount() + 1) * s.substeps *
               (s.iterations + s.relaxIterations + 1) <=
           20000.0;
  };
  auto step = [&](World& w, int count) {
    for (int i = 0; i < count && affordable(w); ++i) {
      try {
        w.step(1.0 / 60.0);
      } catch (const Error&) {
        // A refused step leaves the world as it was; the state may be extreme but legal.
      }
    }
  };
  auto churn = [&](World& w) -> std::string {
    for (const BodyId id : w.bodyIds()) w.destroyBody(id);
    for (int i = 0; i < 3; ++i) {
      BodyId id;
      try {
        id = w.createBody(namedCube("new", Vec3(0.6 * i, 3.0, 0.0)));
      } catch (const Error&) {
        continue;  // legal when a restored collider id counter is at its end
      }
      if (issuedBefore(id) || !w.isValid(id)) {
        std::ostringstream out;
        out << "createBody issued {" << id.index << ", " << id.generation
            << "}, issued before or never issued";
        return out.str();
      }
    }
    return {};
  };
  auto reloads = [](const World& w, const char* when) -> std::string {
    World copy;
    try {
      restoreSnapshot(copy, saveSnapshot(w));
    } catch (const Error& e) {
      return std::string("the world's own snapshot ") + when + " was refused: " + e.what();
    }
    return {};
  };

  try {
    if (std::string p = reloads(world, "right after the restore"); !p.empty()) return p;
    // Destroy first, before any step ends the pending manifolds: their owners are read here.
    World churned;
    restoreSnapshot(churned, saveSnapshot(world));
    if (std::string p = churn(churned); !p.empty()) return p;
    step(churned, 2);
    if (std::string p = reloads(churned, "after destroying and creating every body"); !p.empty())
      return p;

    step(world, 3);
    if (std::string p = reloads(world, "after steps"); !p.empty()) return p;
    if (std::string p = churn(world); !p.empty()) return p;
    step(world, 1);
    if (std::string p = reloads(world, "after steps and churn"); !p.empty()) return p;
  } catch (const std::exception& e) {
    return std::string("an accepted snapshot led to an exception: ") + e.what();
  }
  return {};
}

// ---- mutation --------------------------------------------------------------------------------

struct FieldRef {
  Tag tag;
  int width;  // 1, 4 or 8 bytes; 0 for a double
  void* value;
  int list;  // the top-level list it is in (-1: settings and world scalars)
};

// Every field and list of one decoded snapshot, by address (valid until a list changes).
struct Fields {
  std::vector<FieldRef> fields;
  std::vector<std::string*> strings;
  std::vector<std::function<void(std::mt19937_64&)>> listEdits;
  int topList = -1, depth = 0, topLists = 0;
  void u8(std::uint8_t& x, Tag t) { fields.push_back({t, 1, &x, topList}); }
  void u32(std::uint32_t& x, Tag t) { fields.push_back({t, 4, &x, topList}); }
  void u64(std::uint64_t& x, Tag t) { fields.push_back({t, 8, &x, topList}); }
  void f64(double& x, Tag t) { fields.push_back({t, 0, &x, topList}); }
  void str(std::string& s) { strings.push_back(&s); }
  template <typename T, typename F>
  void list(std::vector<T>& items, F&& element) {
    listEdits.push_back([&items](std::mt19937_64& random) {
      auto below = [&](std::size_t n) {
        return n == 0 ? 0 : static_cast<std::size_t>(random() % n);
      };
      const auto at = [&](std::size_t i) { return items.begin() + static_cast<std::ptrdiff_t>(i); };
      switch (random() % 4) {
        case 0:
          if (!items.empty()) items.erase(at(below(items.size())));
          break;
        case 1:
          if (!items.empty()) {
            const T copy = items[below(items.size())];
            items.insert(at(below(items.size() + 1)), copy);
          }
          break;
        case 2:
          if (items.size() > 1) std::swap(items[below(items.size())], items[below(items.size())]);
          break;
        default: items.clear();
      }
    });
    if (depth++ == 0) topList = topLists++;
    for (T& item : items) element(item);
    if (--depth == 0) topList = -1;
  }
};

class Mutator {
public:
  explicit Mutator(std::uint64_t seed) : random_(seed) {}

  // 1 to 3 changes; returns the bytes to restore.
  Bytes mutate(model::Snapshot s) {
    int skewedList = -1, skew = 0;
    const int changes = 1 + static_cast<int>(below(3));
    for (int n = 0; n < changes; ++n) {
      Fields f;
      model::visit(f, s);
      const std::size_t slots = s.slots.size();
      const std::uint64_t roll = below(100);
      if (roll < 12) {
        f.listEdits[below(f.listEdits.size())](random_);
      } else if (roll < 16) {
        skewedList = static_cast<int>(below(f.listEdits.size()));
        const int skews[] = {-1, 1, 2, -2, 1000, 1 << 30};
        skew = skews[below(6)];
      } else if (roll < 19 && !f.strings.empty()) {
        std::string& name = *f.strings[below(f.strings.size())];
        name =
            below(2) == 0 ? std::string(below(300), static_cast<char>(below(256))) : std::string();
      } else {
        // Weighted by meaning and by where a field is, not by how many fields of each kind
        // there are: the two owners of a pending manifold are as likely a target as a body's
        // twenty doubles.
        const Tag tags[] = {Tag::Real,       Tag::Index, Tag::Owner,
                            Tag::Generation, Tag::Flag,  Tag::Word};
        const Tag tag = tags[below(6)];
        std::vector<const FieldRef*> matching;
        std::vector<int> lists;
        for (const FieldRef& r : f.fields) {
          if (r.tag != tag) continue;
          matching.push_back(&r);
          if (std::find(lists.begin(), lists.end(), r.list) == lists.end()) lists.push_back(r.list);
        }
        if (matching.empty()) continue;
        const int list = lists[below(lists.size())];
        std::vector<const FieldRef*> inList;
        for (const FieldRef* r : matching) {
          if (r->list == list) inList.push_back(r);
        }
        const FieldRef& r = *inList[below(inList.size())];
        std::vector<std::uint64_t> peers;  // other values of the same meaning, to swap in
        for (const FieldRef* m : matching) peers.push_back(read(*m));
        change(r, slots, peers);
      }
    }
    return model::encode(std::move(s), skewedList, skew);
  }

private:
  std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : random_() % n; }

  static std::uint64_t read(const FieldRef& r) {
    switch (r.width) {
      case 1: return *static_cast<std::uint8_t*>(r.value);
      case 4: return *static_cast<std::uint32_t*>(r.value);
      case 8: return *static_cast<std::uint64_t*>(r.value);
      default: return std::bit_cast<std::uint64_t>(*static_cast<double*>(r.value));
    }
  }
  static void write(const FieldRef& r, std::uint64_t v) {
    switch (r.width) {
      case 1: *static_cast<std::uint8_t*>(r.value) = static_cast<std::uint8_t>(v); break;
      case 4: *static_cast<std::uint32_t*>(r.value) = static_cast<std::uint32_t>(v); break;
      case 8: *static_cast<std::uint64_t*>(r.value) = v; break;
      default: *static_cast<double*>(r.value) = std::bit_cast<double>(v);
    }
  }

  std::uint32_t index(std::uint32_t current, std::size_t slots) {
    const std::uint32_t choices[] = {0,
                                     1,
                                     current - 1,
                                     current + 1,
                                     kMax32,
                                     kMax32 - 1,
                                     static_cast<std::uint32_t>(below(slots + 4)),
                                     static_cast<std::uint32_t>(slots),
                                     1000,
                                     current ^ (1u << below(32))};
    return choices[below(std::size(choices))];
  }
  std::uint32_t generation(std::uint32_t current) {
    const std::uint32_t choices[] = {0, 1, 2, current - 1, current + 1, kMax32, kMax32 - 1};
    return choices[below(std::size(choices))];
  }
  double real(double current) {
    const double choices[] = {std::numeric_limits<double>::quiet_NaN(),
                              -std::numeric_limits<double>::quiet_NaN(),
                              std::numeric_limits<double>::infinity(),
                              -std::numeric_limits<double>::infinity(),
                              1e308,
                              -1e308,
                              0.0,
                              -0.0,
                              5e-324,
                              -current,
                              2.0 * current,
                              std::nextafter(current, 1e300),
                              1.0000001e7,
                              1e5 + 1.0,
                              std::ldexp(static_cast<double>(below(2001)) - 1000.0, -7)};
    return choices[below(std::size(choices))];
  }

  void change(const FieldRef& r, std::size_t slots, const std::vector<std::uint64_t>& peers) {
    const std::uint64_t current = read(r);
    if (below(8) == 0 && !peers.empty()) {
      write(r, peers[below(peers.size())]);
      return;
    }
    switch (r.tag) {
      case Tag::Real:
        write(r, std::bit_cast<std::uint64_t>(real(std::bit_cast<double>(current))));
        break;
      case Tag::Index: write(r, index(static_cast<std::uint32_t>(current), slots)); break;
      case Tag::Generation: write(r, generation(static_cast<std::uint32_t>(current))); break;
      case Tag::Owner: {
        // A far slot index is what turns a missed check into a crash rather than a quiet write.
        const std::uint32_t far[] = {kMax32, kMax32 - 1, 1u << 31, 1u << 24};
        const auto slot = below(3) == 0   ? model::ownerIndex(current)
                          : below(2) == 0 ? far[below(4)]
                                          : index(model::ownerIndex(current), slots);
        const auto gen = below(2) == 0 ? static_cast<std::uint32_t>(current)
                                       : generation(static_cast<std::uint32_t>(current));
        write(r, model::owner(slot, gen));
        break;
      }
      case Tag::Flag: {
        const std::uint64_t choices[] = {0, 1, 2, 3, 255, current ^ 1};
        write(r, choices[below(std::size(choices))]);
        break;
      }
      case Tag::Word: {
        const std::uint64_t choices[] = {0,      1,    current - 1, current + 1, ~std::uint64_t{0},
                                         kMax32, 1000, random_()};
        write(r, choices[below(std::size(choices))]);
        break;
      }
    }
  }

  std::mt19937_64 random_;
};

// Names the field at payload offset `target`, for the failure message.
struct Locator {
  std::size_t offset = model::kHeader, target = 0;
  std::string found;
  std::vector<std::string> path;
  void at(int width, const char* kind) {
    if (found.empty() && target >= offset && target < offset + static_cast<std::size_t>(width)) {
      for (const std::string& p : path) found += p + "/";
      found += kind;
    }
    offset += static_cast<std::size_t>(width);
  }
  void u8(std::uint8_t&, Tag) { at(1, "u8"); }
  void u32(std::uint32_t&, Tag) { at(4, "u32"); }
  void u64(std::uint64_t&, Tag) { at(8, "u64"); }
  void f64(double&, Tag) { at(8, "f64"); }
  void str(std::string& s) { at(4 + static_cast<int>(s.size()), "string"); }
  template <typename T, typename F>
  void list(std::vector<T>& items, F&& element) {
    at(4, "count");
    const std::string name = "list" + std::to_string(path.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
      path.push_back(name + "[" + std::to_string(i) + "]");
      element(items[i]);
      path.pop_back();
    }
  }
};

std::string fieldAt(const Bytes& bytes, std::size_t offset) {
  model::Snapshot s = model::decode(bytes);
  Locator locator;
  locator.target = offset;
  model::visit(locator, s);
  return locator.found;
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Refused: tumble::Error and the target unchanged. Accepted: the bytes come back from a save as
// they went in, and the world survives exercise().
std::string checkInput(const Bytes& input, World& target, const Bytes& targetState,
                       bool& accepted) {
  accepted = false;
  const std::vector<double> before = fingerprint(target);
  try {
    restoreSnapshot(target, input);
  } catch (const Error&) {
    if (saveSnapshot(target) != targetState || !sameBits(fingerprint(target), before)) {
      return "a refused snapshot changed the world";
    }
    return {};
  } catch (const std::exception& e) {
    return std::string("restore threw a non-tumble exception: ") + e.what();
  }
  accepted = true;
  struct Reset {
    World& world;
    const Bytes& state;
    ~Reset() { restoreSnapshot(world, state); }
  } reset{target, targetState};
  if (const Bytes back = saveSnapshot(target); back != input) {
    std::size_t at = model::kHeader;
    while (at < back.size() && at < input.size() && back[at] == input[at]) ++at;
    return "an accepted snapshot does not save back to the same bytes (from byte " +
           std::to_string(at) + " of " + std::to_string(input.size()) + ", saved " +
           std::to_string(back.size()) + ", " + fieldAt(input, at) + ")";
  }
  return exercise(target, model::decode(input));
}

std::vector<Bytes> baseSnapshots() {
  std::unique_ptr<World> world = sourceWorld();
  std::vector<Bytes> bases{saveSnapshot(*world)};  // a manifold names the destroyed box
  world->step(1.0 / 60.0);
  bases.push_back(saveSnapshot(*world));  // its end events, the rest asleep or settling
  world->destroyBody(world->bodyIds()[1]);
  world->destroyBody(world->bodyIds()[1]);
  bases.push_back(saveSnapshot(*world));  // two free slots, two pending manifolds
  return bases;
}

TEST(ModuleSnapshotFuzz, ModelRoundTripsARealSnapshot) {
  for (const Bytes& base : baseSnapshots()) {
    const model::Snapshot decoded = model::decode(base);
    EXPECT_EQ(model::encode(decoded), base);
    EXPECT_GE(decoded.manifolds.size(), 1u);
  }
}

// The bases hold what the fuzzer must reach: something asleep, a manifold one of whose colliders
// is gone, and a slot reused at a higher generation.
TEST(ModuleSnapshotFuzz, BasesHoldSleepPendingManifoldsAndReusedSlots) {
  const model::Snapshot s = model::decode(baseSnapshots()[0]);
  bool asleep = false, pending = false, reused = false;
  for (const model::Slot& slot : s.slots) {
    asleep = asleep || (slot.alive && slot.body.asleep);
    reused = reused || (slot.alive && slot.generation > 1);
  }
  for (const model::Manifold& m : s.manifolds) {
    for (const std::uint32_t id : {m.a, m.b}) {
      bool found = false;
      for (const model::Collider& c : s.colliders) found = found || c.id == id;
      pending = pending || !found;
    }
  }
  EXPECT_TRUE(asleep);
  EXPECT_TRUE(pending);
  EXPECT_TRUE(reused);
}

TEST(ModuleSnapshotFuzz, MutatedSnapshotsAreRefusedOrSurvive) {
  const std::vector<Bytes> bases = baseSnapshots();
  std::vector<model::Snapshot> decoded;
  for (const Bytes& base : bases) decoded.push_back(model::decode(base));
  World target;
  {
    std::unique_ptr<World> busy = sourceWorld();
    for (int i = 0; i < 7; ++i) busy->step(1.0 / 60.0);
    restoreSnapshot(target, saveSnapshot(*busy));
  }
  const Bytes targetState = saveSnapshot(target);
  Mutator mutator(kSeed);
  int accepted = 0, done = 0;
  for (int i = 0; i < kInputs; ++i) {
    const Bytes input = mutator.mutate(decoded[static_cast<std::size_t>(i) % decoded.size()]);
    bool wasAccepted = false;
    const std::string problem = checkInput(input, target, targetState, wasAccepted);
    ASSERT_EQ(problem, "") << "input " << i;
    accepted += wasAccepted ? 1 : 0;
    ++done;
  }
  std::printf("snapshot fuzz: %d inputs, %d accepted\n", done, accepted);
  EXPECT_EQ(done, kInputs);
  // Most single changes must be caught, and some must be legal, or the mutations are too tame
  // or too wild to test both paths.
  EXPECT_GT(accepted, kInputs / 50);
  EXPECT_LT(accepted, kInputs / 2);
}

}  // namespace
}  // namespace tumble::testing

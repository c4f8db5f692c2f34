#pragma once
// The snapshot format as the tests see it: every field of a payload as a plain value, decoded and
// encoded independently of the library, so that a test can change any field (an owner, a count,
// a generation) and hand the library a file that passes the checksum and must be caught by the
// field checks. Mirrors docs/api.md, "Snapshots"; a model that drifted from the format fails
// ModelRoundTripsARealSnapshot.

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace tumble::testing::model {

using Bytes = std::vector<std::byte>;

/// What a field means, for a fuzzer that wants to hit indices more often than doubles.
enum class Tag { Real, Index, Owner, Generation, Flag, Word };

struct Shape {
  std::uint8_t kind = 0;  // 0 sphere (1 value), 1 box (3), 2 cone (2)
  std::array<double, 3> values{};
};

struct Body {
  std::uint8_t type = 0;
  std::string name;
  Shape shape;
  std::uint32_t collider = 0, group = 0, mask = 0;
  std::array<double, 3> position{};
  std::array<double, 4> orientation{};  // w x y z
  std::array<double, 3> linearVelocity{}, angularVelocity{};
  double mass = 0;
  std::array<double, 3> inertia{}, force{}, torque{};
  double linearDamping = 0, angularDamping = 0, gravityScale = 0, friction = 0, restitution = 0;
  double rollingResistance = 0, spinningFriction = 0;
  std::uint8_t asleep = 0;
  double restingTime = 0;
};

struct Slot {
  std::uint32_t generation = 0;
  std::uint8_t alive = 0;
  Body body;
};

struct Collider {
  std::uint32_t id = 0;
  Shape shape;
  std::array<double, 7> localPose{}, worldPose{};  // position, then w x y z
  std::uint64_t owner = 0;
  std::uint8_t isStatic = 0;
  std::uint32_t group = 0, mask = 0;
};

struct Point {
  std::array<double, 3> position{}, localA{}, localB{};
  double depth = 0;
  std::uint32_t id = 0, age = 0;
  double normalImpulse = 0;
  std::array<double, 2> tangentImpulse{};
  std::array<double, 2> drift{};
};

struct Manifold {
  std::uint32_t a = 0, b = 0;
  std::uint64_t ownerA = 0, ownerB = 0;
  std::array<double, 3> normal{}, tangent1{}, tangent2{};
  std::uint8_t pointCount = 0;
  std::array<Point, 4> points{};
  std::uint8_t buildValid = 0;
  std::array<double, 7> buildRelativePose{};  // position, then w x y z
  std::array<double, 3> buildNormalInA{};
  double buildMargin = 0;
};

struct Pair {
  std::uint32_t a = 0, b = 0;
  std::uint64_t ownerA = 0, ownerB = 0;
};

struct Snapshot {
  // settings, in file order
  std::array<double, 3> gravity{};
  std::uint32_t substeps = 0;
  std::uint8_t angularIntegrator = 0, rotationUpdate = 0, dampingModel = 0, hasSplittingAxes = 0;
  std::array<std::uint32_t, 3> splittingAxes{};
  std::uint8_t contactSolver = 0;
  std::uint32_t iterations = 0, relaxIterations = 0;
  // hertz, damping ratio, max push, baumgarte, slop, restitution threshold
  std::array<double, 6> contactReals{};
  std::uint8_t sleeping = 0;
  std::array<double, 3> sleepReals{};  // linear speed, angular speed, time
  // world
  double time = 0;
  std::uint64_t steps = 0;
  double lastSubstep = 0;
  std::uint64_t solvedPoints = 0, solverPasses = 0;
  std::vector<Slot> slots;
  std::vector<std::uint32_t> freeSlots;
  // collision
  std::uint32_t nextColliderId = 0;
  std::vector<Collider> colliders;
  std::array<double, 3> contactSettings{};  // margin, match distance, match angle
  std::vector<Manifold> manifolds;
  std::vector<Pair> candidates, beginEvents, persistEvents, endEvents;
};

/// Calls the visitor on every field in file order: `v.u8/u32/u64/f64(value, tag)`, `v.str(s)`,
/// and `v.list(vector, element)` for every counted list.
template <typename V>
void visitShape(V& v, Shape& s) {
  v.u8(s.kind, Tag::Flag);
  const int count = s.kind == 0 ? 1 : s.kind == 1 ? 3 : s.kind == 2 ? 2 : 0;
  for (int i = 0; i < count; ++i) v.f64(s.values[static_cast<std::size_t>(i)], Tag::Real);
}

template <typename V, std::size_t N>
void reals(V& v, std::array<double, N>& a) {
  for (double& x : a) v.f64(x, Tag::Real);
}

template <typename V>
void visitPair(V& v, Pair& p) {
  v.u32(p.a, Tag::Index);
  v.u32(p.b, Tag::Index);
  v.u64(p.ownerA, Tag::Owner);
  v.u64(p.ownerB, Tag::Owner);
}

template <typename V>
void visitBody(V& v, Body& b) {
  v.u8(b.type, Tag::Flag);
  v.str(b.name);
  visitShape(v, b.shape);
  v.u32(b.collider, Tag::Index);
  v.u32(b.group, Tag::Word);
  v.u32(b.mask, Tag::Word);
  reals(v, b.position);
  reals(v, b.orientation);
  reals(v, b.linearVelocity);
  reals(v, b.angularVelocity);
  v.f64(b.mass, Tag::Real);
  reals(v, b.inertia);
  reals(v, b.force);
  reals(v, b.torque);
  for (double* x : {&b.linearDamping, &b.angularDamping, &b.gravityScale, &b.friction,
                    &b.restitution, &b.rollingResistance, &b.spinningFriction}) {
    v.f64(*x, Tag::Real);
  }
  v.u8(b.asleep, Tag::Flag);
  v.f64(b.restingTime, Tag::Real);
}

template <typename V>
void visit(V& v, Snapshot& s) {
  reals(v, s.gravity);
  v.u32(s.substeps, Tag::Word);
  v.u8(s.angularIntegrator, Tag::Flag);
  v.u8(s.rotationUpdate, Tag::Flag);
  v.u8(s.dampingModel, Tag::Flag);
  v.u8(s.hasSplittingAxes, Tag::Flag);
  for (std::uint32_t& axis : s.splittingAxes) v.u32(axis, Tag::Index);
  v.u8(s.contactSolver, Tag::Flag);
  v.u32(s.iterations, Tag::Word);
  v.u32(s.relaxIterations, Tag::Word);
  reals(v, s.contactReals);
  v.u8(s.sleeping, Tag::Flag);
  reals(v, s.sleepReals);

  v.f64(s.time, Tag::Real);
  v.u64(s.steps, Tag::Word);
  v.f64(s.lastSubstep, Tag::Real);
  v.u64(s.solvedPoints, Tag::Word);
  v.u64(s.solverPasses, Tag::Word);
  v.list(s.slots, [&](Slot& slot) {
    v.u32(slot.generation, Tag::Generation);
    v.u8(slot.alive, Tag::Flag);
    if (slot.alive != 0) visitBody(v, slot.body);
  });
  v.list(s.freeSlots, [&](std::uint32_t& index) { v.u32(index, Tag::Index); });

  v.u32(s.nextColliderId, Tag::Index);
  v.list(s.colliders, [&](Collider& c) {
    v.u32(c.id, Tag::Index);
    visitShape(v, c.shape);
    reals(v, c.localPose);
    reals(v, c.worldPose);
    v.u64(c.owner, Tag::Owner);
    v.u8(c.isStatic, Tag::Flag);
    v.u32(c.group, Tag::Word);
    v.u32(c.mask, Tag::Word);
  });
  reals(v, s.contactSettings);
  v.list(s.manifolds, [&](Manifold& m) {
    v.u32(m.a, Tag::Index);
    v.u32(m.b, Tag::Index);
    v.u64(m.ownerA, Tag::Owner);
    v.u64(m.ownerB, Tag::Owner);
    reals(v, m.normal);
    reals(v, m.tangent1);
    reals(v, m.tangent2);
    v.u8(m.pointCount, Tag::Index);
    for (std::size_t i = 0; i < m.pointCount && i < m.points.size(); ++i) {
      Point& p = m.points[i];
      reals(v, p.position);
      reals(v, p.localA);
      reals(v, p.localB);
      v.f64(p.depth, Tag::Real);
      v.u32(p.id, Tag::Index);
      v.u32(p.age, Tag::Word);
      v.f64(p.normalImpulse, Tag::Real);
      reals(v, p.tangentImpulse);
      reals(v, p.drift);
    }
    v.u8(m.buildValid, Tag::Flag);
    reals(v, m.buildRelativePose);
    reals(v, m.buildNormalInA);
    v.f64(m.buildMargin, Tag::Real);
  });
  for (std::vector<Pair>* list : {&s.candidates, &s.beginEvents, &s.persistEvents, &s.endEvents}) {
    v.list(*list, [&](Pair& p) { visitPair(v, p); });
  }
}

constexpr std::size_t kHeader = 28;

// FNV-1a 64 as published (offset basis 14695981039346656037, prime 1099511628211).
inline std::uint64_t fnv1a(const std::byte* data, std::size_t size) {
  std::uint64_t hash = 14695981039346656037ull;
  for (std::size_t i = 0; i < size; ++i)
    hash = (hash ^ std::to_integer<std::uint64_t>(data[i])) * 1099511628211ull;
  return hash;
}

class Reader {
public:
  explicit Reader(const Bytes& bytes) : bytes_(bytes), pos_(kHeader) {
    if (bytes.size() < kHeader) throw std::runtime_error("model: no header");
  }
  void u8(std::uint8_t& x, Tag) { x = static_cast<std::uint8_t>(little(1)); }
  void u32(std::uint32_t& x, Tag) { x = static_cast<std::uint32_t>(little(4)); }
  void u64(std::uint64_t& x, Tag) { x = little(8); }
  void f64(double& x, Tag) { x = std::bit_cast<double>(little(8)); }
  void str(std::string& s) {
    s.resize(static_cast<std::size_t>(little(4)));
    for (char& c : s) c = static_cast<char>(little(1));
  }
  template <typename T, typename F>
  void list(std::vector<T>& items, F&& element) {
    const std::uint64_t n = little(4);
    if (n > bytes_.size()) throw std::runtime_error("model: count past the end");
    items.resize(static_cast<std::size_t>(n));
    for (T& item : items) element(item);
  }
  bool atEnd() const { return pos_ == bytes_.size(); }

private:
  std::uint64_t little(int count) {
    if (pos_ + static_cast<std::size_t>(count) > bytes_.size())
      throw std::runtime_error("model: truncated");
    std::uint64_t v = 0;
    for (int i = 0; i < count; ++i) v |= std::to_integer<std::uint64_t>(bytes_[pos_++]) << (8 * i);
    return v;
  }
  const Bytes& bytes_;
  std::size_t pos_;
};

class Writer {
public:
  /// The `skewed`-th list written (counting from 0, in file order) gets a count `skew` off its
  /// length.
  explicit Writer(int skewed = -1, int skew = 0) : skewed_(skewed), skew_(skew) {}
  void u8(std::uint8_t x, Tag) { little(x, 1); }
  void u32(std::uint32_t x, Tag) { little(x, 4); }
  void u64(std::uint64_t x, Tag) { little(x, 8); }
  void f64(double x, Tag) { little(std::bit_cast<std::uint64_t>(x), 8); }
  void str(const std::string& s) {
    little(s.size(), 4);
    for (char c : s) little(static_cast<unsigned char>(c), 1);
  }
  template <typename T, typename F>
  void list(std::vector<T>& items, F&& element) {
    const std::int64_t count =
        static_cast<std::int64_t>(items.size()) + (lists_++ == skewed_ ? skew_ : 0);
    little(static_cast<std::uint64_t>(count), 4);
    for (T& item : items) element(item);
  }
  /// The payload with a header whose length and checksum match it.
  Bytes finish() const {
    Bytes out;
    for (char c : std::string("TUMBSNAP")) out.push_back(static_cast<std::byte>(c));
    auto push = [&](std::uint64_t v, int count) {
      for (int i = 0; i < count; ++i) out.push_back(static_cast<std::byte>(v >> (8 * i)));
    };
    push(3, 4);  // the format version
    push(payload_.size(), 8);
    push(fnv1a(payload_.data(), payload_.size()), 8);
    out.insert(out.end(), payload_.begin(), payload_.end());
    return out;
  }

private:
  void little(std::uint64_t v, int count) {
    for (int i = 0; i < count; ++i) payload_.push_back(static_cast<std::byte>(v >> (8 * i)));
  }
  Bytes payload_;
  int skewed_;
  int skew_;
  int lists_ = 0;
};

inline Snapshot decode(const Bytes& bytes) {
  Snapshot s;
  Reader reader(bytes);
  visit(reader, s);
  if (!reader.atEnd()) throw std::runtime_error("model: bytes left after the payload");
  return s;
}

inline Bytes encode(Snapshot s, int skewed = -1, int skew = 0) {
  Writer writer(skewed, skew);
  visit(writer, s);
  return writer.finish();
}

inline std::uint64_t owner(std::uint32_t index, std::uint32_t generation) {
  return (std::uint64_t{index} << 32) | generation;
}
inline std::uint32_t ownerIndex(std::uint64_t owner) {
  return static_cast<std::uint32_t>(owner >> 32);
}

}  // namespace tumble::testing::model

// Ten thousand steps of a world used the way an interactive program abuses it: random forces,
// clicks (impulses at ray-cast hit points), bodies of every shape created and destroyed at
// random, settings changed mid-run, and bad calls mixed in. Every bad call must throw
// tumble::Error and leave the world bit-for-bit unchanged; the run must end with finite state.
// Under the sanitize preset this is also the leak and undefined-behaviour check of the module.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "tumble/snapshot.h"
#include "tumble/world.h"

namespace tumble::testing {
namespace {

constexpr int kSteps = 10000;
constexpr std::size_t kMaxBodies = 48;  // scaled so that the sanitize preset finishes in time
constexpr double kDt = 1.0 / 60.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

class Stress {
public:
  explicit Stress(std::uint64_t seed) : random_(seed) {
    BodyDef floor;
    floor.name = "floor";
    floor.type = BodyType::Static;
    floor.shape = collision::Box{Vec3(15.0, 0.5, 15.0)};
    floor.position = Vec3(0.0, -0.5, 0.0);
    floor_ = world_.createBody(floor);
  }

  void run() {
    for (int i = 0; i < kSteps; ++i) {
      const int actions = std::uniform_int_distribution<int>(0, 4)(random_);
      for (int a = 0; a < actions; ++a) act();
      stepOnce();
      if (::testing::Test::HasFatalFailure()) return;
    }
  }

  const World& world() const { return world_; }
  int rejectedCalls() const { return rejected_; }
  int clicks() const { return clicks_; }
  int created() const { return created_; }

private:
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(random_);
  }
  double logUniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  bool chance(double p) { return std::bernoulli_distribution(p)(random_); }
  Vec3 vec(double scale) { return Vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)) * scale; }
  Quat rotation() {
    std::normal_distribution<double> n;
    Quat q(n(random_), n(random_), n(random_), n(random_));
    return q.norm() > 1e-6 ? q.normalized() : Quat::Identity();
  }

  std::vector<BodyId> movers() const {
    std::vector<BodyId> ids;
    for (const BodyId id : world_.bodyIds()) {
      if (id != floor_) ids.push_back(id);
    }
    return ids;
  }
  bool pick(BodyId& out) {
    const std::vector<BodyId> ids = movers();
    if (ids.empty()) return false;
    out = ids[std::uniform_int_distribution<std::size_t>(0, ids.size() - 1)(random_)];
    return true;
  }

  collision::Shape randomShape() {
    switch (std::uniform_int_distribution<int>(0, 2)(random_)) {
      case 0: return collision::Sphere{logUniform(0.05, 0.8)};
      case 1:
        return collision::Box{
            Vec3(logUniform(0.05, 0.8), logUniform(0.05, 0.8), logUniform(0.05, 0.8))};
      default: return collision::Cone{logUniform(0.05, 0.8), logUniform(0.1, 1.6)};
    }
  }

  void create() {
    BodyDef def;
    def.name = "random" + std::to_string(created_);
    def.shape = randomShape();
    const double roll = uniform(0, 1);
    def.type = roll < 0.85   ? BodyType::Dynamic
               : roll < 0.95 ? BodyType::Kinematic
                             : BodyType::Static;
    if (def.type == BodyType::Dynamic) {
      if (chance(0.5)) def.mass = logUniform(0.05, 200.0);
      else def.density = logUniform(50.0, 20000.0);
      if (std::holds_alternative<collision::Sphere>(def.shape) && chance(0.2)) {
        def.massDistribution = MassDistribution::ThinShell;
        def.density.reset();
        def.mass = logUniform(0.05, 200.0);
      }
      def.linearVelocity = vec(3.0);
      def.angularVelocity = vec(5.0);
    } else if (def.type == BodyType::Kinematic) {
      def.linearVelocity = vec(0.5);
      def.angularVelocity = vec(1.0);
    }
    def.position = Vec3(uniform(-6, 6), uniform(0.5, 8.0), uniform(-6, 6));
    def.orientation = rotation();
    def.friction = uniform(0.0, 1.2);
    def.restitution = uniform(0.0, 1.0);
    def.linearDamping = chance(0.3) ? uniform(0.0, 2.0) : 0.0;
    def.angularDamping = chance(0.3) ? uniform(0.0, 2.0) : 0.0;
    world_.createBody(def);
    ++created_;
  }

  // A mouse click: a ray from above into the play area, and an impulse at the point it hits.
  void click() {
    const Vec3 origin(uniform(-8, 8), 12.0, uniform(-8, 8));
    const Vec3 target(uniform(-6, 6), 0.0, uniform(-6, 6));
    const Vec3 direction = (target - origin).normalized();
    const std::optional<World::RayHit> hit = world_.rayCast(origin, direction, 30.0);
    if (!hit || hit->body == floor_) return;
    const Body& b = world_.body(hit->body);
    ASSERT_TRUE(hit->point.allFinite());
    ASSERT_NEAR(hit->normal.norm(), 1.0, 1e-9);
    const double mass = b.isDynamic() ? b.mass() : 1.0;
    world_.applyImpulseAtPosition(hit->body, direction * mass * uniform(0.5, 6.0), hit->point);
    ++clicks_;
  }

  void pushAround() {
    BodyId id;
    if (!pick(id)) return;
    const Body& b = world_.body(id);
    const double mass = b.isDynamic() ? b.mass() : 1.0;
    const Vec3 inertia = b.isDynamic() ? b.principalInertia() : Vec3::Ones();
    switch (std::uniform_int_distribution<int>(0, 6)(random_)) {
      case 0: world_.addForce(id, vec(30.0 * mass)); break;
      case 1: world_.addForceAtPosition(id, vec(30.0 * mass), b.position() + vec(0.5)); break;
      case 2: world_.addTorque(id, vec(20.0 * inertia.maxCoeff())); break;
      case 3: world_.applyLinearImpulse(id, vec(2.0 * mass)); break;
      case 4: world_.applyAngularImpulse(id, vec(2.0 * inertia.maxCoeff())); break;
      case 5: world_.setLinearVelocity(id, vec(4.0)); break;
      default:
        world_.setPose(id, {Vec3(uniform(-6, 6), uniform(0.5, 6.0), uniform(-6, 6)), rotation()});
        break;
    }
  }

  void changeSettings() {
    WorldSettings s = world_.settings();
    s.substeps = std::uniform_int_distribution<int>(1, 6)(random_);
    s.iterations = std::uniform_int_distribution<int>(1, 8)(random_);
    s.contactSolver = chance(0.5) ? ContactSolver::SoftStep : ContactSolver::SequentialImpulse;
    const int integrator = std::uniform_int_distribution<int>(0, 3)(random_);
    s.angularIntegrator = static_cast<AngularIntegrator>(integrator);
    world_.setSettings(s);
  }

  // One call that must be refused: it throws tumble::Error and the world is unchanged.
  void badCall() {
    BodyId id;
    const bool any = pick(id);
    const BodyId stale = stale_.empty() ? BodyId{} : stale_.back();
    const int kind = std::uniform_int_distribution<int>(0, 17)(random_);
    const std::uint64_t before = stateHash(world_);
    const std::size_t collidersBefore = world_.collisionWorld().colliderCount();
    try {
      switch (kind) {
        case 0: world_.addForce(any ? id : floor_, Vec3(kNaN, 0, 0)); break;
        case 1:
          world_.addForceAtPosition(any ? id : floor_, Vec3(0, 1, 0), Vec3(0, kInf, 0));
          break;
        case 2: world_.addTorque(any ? id : floor_, Vec3(0, 0, -kInf)); break;
        case 3:
          world_.applyImpulseAtPosition(any ? id : floor_, Vec3(kNaN, kNaN, kNaN), Vec3::Zero());
          break;
        case 4: world_.addForce(stale, Vec3(0, 1, 0)); break;
        case 5: world_.destroyBody(stale); break;
        case 6: world_.body(BodyId{12345, 1}); break;
        case 7: world_.setLinearVelocity(BodyId{}, Vec3::Zero()); break;
        case 8: world_.step(0.0); break;
        case 9: world_.step(-kDt); break;
        case 10: world_.step(kNaN); break;
        case 11: world_.step(10.0); break;
        case 12: {
          BodyDef def;
          def.shape = collision::Sphere{chance(0.5) ? 0.0 : kNaN};
          world_.createBody(def);
          break;
        }
        case 13: {
          BodyDef def;
          def.shape = collision::Box{Vec3(0.5, -1.0, 0.5)};
          def.mass = 1.0;
          world_.createBody(def);
          break;
        }
        case 14: {
          BodyDef def;
          def.mass = chance(0.5) ? -1.0 : kInf;
          world_.createBody(def);
          break;
        }
        case 15: {
          WorldSettings s = world_.settings();
          if (chance(0.5)) s.substeps = 0;
          else s.gravity = Vec3(0, kNaN, 0);
          world_.setSettings(s);
          break;
        }
        case 16: world_.setPose(any ? id : floor_, {Vec3(kNaN, 0, 0), Quat::Identity()}); break;
        default: world_.rayCast(Vec3::Zero(), Vec3::Zero(), 10.0); break;
      }
      ADD_FAILURE() << "bad call " << kind << " was accepted";
    } catch (const Error&) {
      ++rejected_;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "bad call " << kind << " threw a non-tumble exception: " << e.what();
    }
    EXPECT_EQ(stateHash(world_), before) << "bad call " << kind << " changed the world";
    EXPECT_EQ(world_.collisionWorld().colliderCount(), collidersBefore) << "bad call " << kind;
  }

  void act() {
    const double roll = uniform(0, 1);
    BodyId id;
    if (roll < 0.08 && world_.bodyCount() < kMaxBodies + 1) {
      create();
    } else if (roll < 0.13 && pick(id)) {
      world_.destroyBody(id);
      stale_.push_back(id);
    } else if (roll < 0.30) {
      click();
    } else if (roll < 0.70) {
      pushAround();
    } else if (roll < 0.71) {
      changeSettings();
    } else {
      badCall();
    }
  }

  void stepOnce() {
    try {
      world_.step(kDt);
    } catch (const Error& e) {
      FAIL() << "step " << world_.stepCount() << " refused reasonable input: " << e.what();
    }
    // Bodies that left the play area are gone for good; destroying them keeps the count steady.
    for (const BodyId id : movers()) {
      const Vec3& p = world_.body(id).position();
      if (p.y() < -20.0 || std::abs(p.x()) > 40.0 || std::abs(p.z()) > 40.0 || p.y() > 200.0) {
        world_.destroyBody(id);
        stale_.push_back(id);
      }
    }
  }

  std::mt19937_64 random_;
  World world_;
  BodyId floor_;
  std::vector<BodyId> stale_;
  int rejected_ = 0;
  int clicks_ = 0;
  int created_ = 0;
};

TEST(ModuleStress, RandomUseAndBadCallsLeaveAFiniteWorld) {
  const auto start = std::chrono::steady_clock::now();
  Stress stress(20261213);
  stress.run();
  const World& world = stress.world();
  EXPECT_EQ(world.stepCount(), static_cast<std::uint64_t>(kSteps));
  for (const BodyId id : world.bodyIds()) {
    const Body& b = world.body(id);
    EXPECT_TRUE(b.position().allFinite() && b.orientation().coeffs().allFinite() &&
                b.linearVelocity().allFinite() && b.angularVelocity().allFinite())
        << b.name();
    EXPECT_NEAR(b.orientation().norm(), 1.0, 1e-9) << b.name();
  }
  EXPECT_TRUE(std::isfinite(world.kineticEnergy()));
  // The mix must really have exercised each kind of call.
  EXPECT_GT(stress.created(), 100);
  EXPECT_GT(stress.clicks(), 100);
  EXPECT_GT(stress.rejectedCalls(), 1000);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("stress: %d steps, %d bodies created, %d clicks, %d bad calls refused, %.1f s\n",
              kSteps, stress.created(), stress.clicks(), stress.rejectedCalls(), seconds);
}

}  // namespace
}  // namespace tumble::testing

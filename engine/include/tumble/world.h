#pragma once
// The world: owns bodies and advances them by fixed time steps.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "tumble/body.h"
#include "tumble/body_id.h"
#include "tumble/collision/collision_world.h"
#include "tumble/contact_cache.h"
#include "tumble/error.h"
#include "tumble/world_settings.h"

namespace tumble {

namespace detail {
class ImpulseSolver;
class SnapshotCodec;
struct StepContext;
}  // namespace detail

/// Wall-clock milliseconds the last step spent in each stage, summed over its substeps (and over
/// the pieces of a step longer than the longest contact step). The stages run in this order.
struct StepProfile {
  double collide = 0.0;              ///< margin, broadphase, narrowphase, manifolds, waking
  double prepareContacts = 0.0;      ///< constraints: lever arms, effective masses, softness
  double integrateVelocities = 0.0;  ///< forces and gravity into velocities, each substep
  double warmStart = 0.0;            ///< last step's impulses applied again, each substep
  double solve = 0.0;                ///< biased velocity passes and the split impulse
  double integratePositions = 0.0;   ///< poses from velocities and push; contact-free bodies
  double relax = 0.0;                ///< bias-free velocity passes
  double restitution = 0.0;          ///< impacts resolved before the first and after each substep
  double storeImpulses = 0.0;        ///< impulses written back for the next step's warm start
  double finalizeBodies = 0.0;       ///< damping, sleeping, the finiteness check
  double total = 0.0;                ///< the whole step

  /// One stage's name and field.
  struct Stage {
    const char* name;         ///< snake_case, as in the benchmark's CSV columns
    double StepProfile::*ms;  ///< the field it fills
  };
  /// The stages in the order the step runs them (total excluded), for tables and plots.
  static const std::array<Stage, 10> kStages;
};

/// The stages in the order the step runs them.
inline constexpr std::array<StepProfile::Stage, 10> StepProfile::kStages{{
    {"collide", &StepProfile::collide},
    {"prepare_contacts", &StepProfile::prepareContacts},
    {"integrate_velocities", &StepProfile::integrateVelocities},
    {"warm_start", &StepProfile::warmStart},
    {"solve", &StepProfile::solve},
    {"integrate_positions", &StepProfile::integratePositions},
    {"relax", &StepProfile::relax},
    {"restitution", &StepProfile::restitution},
    {"store_impulses", &StepProfile::storeImpulses},
    {"finalize_bodies", &StepProfile::finalizeBodies},
}};

/// What the last step had to leave out or could not promise. All clear in a healthy scene; a
/// demo or game should show it when it is not, since each item is a contact that may be missed.
struct StepWarnings {
  /// Candidate pairs reached collision::pairBudget: some overlapping pairs went unexamined.
  bool pairsLimited = false;
  /// Touching pairs reached collision::manifoldBudget: some contacts were left out.
  bool manifoldsLimited = false;
  /// Bodies whose travel this step exceeded the largest speculative margin, so they may pass
  /// through a thin body unseen (beyond about 95 m/s at 60 Hz).
  std::size_t fastBodies = 0;
  BodyId fastestBody;         ///< the fastest of them (invalid when there are none)
  double fastestSpeed = 0.0;  ///< m/s, its speed (linear plus angular times its reach)
  /// Whether any of the above happened.
  bool any() const { return pairsLimited || manifoldsLimited || fastBodies > 0; }
};

/// Bodies, their colliders and contacts, advanced together by fixed time steps.
class World {
public:
  /// An empty world. Throws tumble::Error naming the setting that is out of range.
  explicit World(const WorldSettings& settings = {});
  ~World();
  World(const World&) = delete;             ///< a world owns its collision state: not copyable
  World& operator=(const World&) = delete;  ///< save and restore a snapshot instead

  /// The settings in use (units per field in world_settings.h).
  const WorldSettings& settings() const { return settings_; }
  /// Throws tumble::Error (and changes nothing) if a setting is out of range.
  void setSettings(const WorldSettings& settings);

  /// Validates `def` and adds the body; throws tumble::Error naming the bad field otherwise.
  BodyId createBody(const BodyDef& def);
  /// Removes the body and its collider; its manifolds end at the next step. Throws tumble::Error
  /// for an id that is not (or no longer) in this world.
  void destroyBody(BodyId id);
  /// Whether `id` names a live body of this world.
  bool isValid(BodyId id) const;
  /// Throws tumble::Error for an id that is not (or no longer) in this world.
  const Body& body(BodyId id) const;
  /// Live bodies.
  std::size_t bodyCount() const { return liveBodies_; }
  /// Live bodies in creation-slot order: the order every world loop uses.
  std::vector<BodyId> bodyIds() const;

  // Forces and torques accumulate until the next step, then are cleared. Impulses change the
  // velocity at once. All of them are ignored by static and kinematic bodies.
  /// N, at the centre of mass.
  void addForce(BodyId id, const Vec3& force);
  /// N at a world point (m): adds the force and the torque (p - x_com) x F.
  void addForceAtPosition(BodyId id, const Vec3& force, const Vec3& worldPoint);
  /// N m, about the centre of mass.
  void addTorque(BodyId id, const Vec3& torque);
  /// N s at the centre of mass: changes the linear velocity at once.
  void applyLinearImpulse(BodyId id, const Vec3& impulse);
  /// N s at a world point (m): changes both velocities at once.
  void applyImpulseAtPosition(BodyId id, const Vec3& impulse, const Vec3& worldPoint);
  /// N m s: changes the angular velocity at once.
  void applyAngularImpulse(BodyId id, const Vec3& impulse);
  /// Drops the forces and torques added to the body since the last step. A refused step keeps
  /// them (it leaves the world as it was), so this is the way out of a force that is too large.
  void clearForces(BodyId id);
  /// Drops the forces and torques added to every body since the last step.
  void clearForces();

  /// Moves the body (position in m, of the centre of mass; orientation unit, body to world).
  void setPose(BodyId id, const Pose& pose);
  /// m/s, world; ignored by static bodies.
  void setLinearVelocity(BodyId id, const Vec3& velocity);
  /// rad/s, world; ignored by static bodies.
  void setAngularVelocity(BodyId id, const Vec3& velocity);

  /// Contact manifolds found at the start of the last step (or by `updateContacts`), sorted by
  /// collider pair. Each names its bodies through `bodyOf(manifold.ownerA)` and `ownerB`.
  std::span<const collision::Manifold> contacts() const { return collision_.manifolds(); }
  /// What persists of the contacts: `memories()[k]` holds manifold k's point ids and ages and the
  /// impulses (N s) the last step's solver accumulated at its points; and the raw event lists.
  const ContactCache& contactCache() const { return contactCache_; }
  /// The body a manifold's or ray hit's `owner` field refers to.
  static BodyId bodyOf(std::uint64_t owner);
  /// Runs collision detection for the current poses without stepping (the step does it itself).
  void updateContacts();

  /// Which of contactEvents' three lists to read.
  enum class ContactEventKind {
    Begin,    ///< the pair started touching (or came within the margin)
    Persist,  ///< the pair was in contact before and still is
    End,      ///< the pair separated beyond the margin, or one of its bodies was destroyed
  };
  /// One pair's contact in the last step.
  struct ContactEvent {
    /// the first body, in the manifold's order (normal from a to b)
    BodyId a;
    BodyId b;                     ///< the second body
    Vec3 point = Vec3::Zero();    ///< m, world: the centroid of the contact points (zero for End)
    Vec3 normal = Vec3::UnitY();  ///< unit, world, from a to b
    double normalForce = 0.0;     ///< N, summed over the points, in the last substep (0 for End)
  };
  /// The pairs whose contact began, went on, or ended in the last step (or updateContacts), in
  /// collider-pair order. Built on request: a step that nobody asks about pays nothing.
  std::vector<ContactEvent> contactEvents(ContactEventKind kind) const;

  /// The nearest body a ray met.
  struct RayHit {
    BodyId body;                  ///< the body hit
    Vec3 point = Vec3::Zero();    ///< m, world
    Vec3 normal = Vec3::UnitY();  ///< unit, world, outward from the body hit
    double distance = 0.0;        ///< m along the normalised direction
    bool startedInside = false;   ///< the origin lies inside the body (distance 0)
  };
  /// The nearest body hit by the ray within `maxDistance` (m) whose collision group shares a bit
  /// with `mask`. Throws tumble::Error for a non-finite origin or a zero or non-finite direction.
  std::optional<RayHit> rayCast(const Vec3& origin, const Vec3& direction, double maxDistance,
                                std::uint32_t mask = collision::kAllGroups) const;
  /// The collision module's view of this world: colliders, candidate pairs, events.
  const collision::CollisionWorld& collisionWorld() const { return collision_; }

  /// Advances the world by `dt` seconds (0 < dt <= kMaxTimeStep). If the step would leave any
  /// body with a non-finite state or beyond kMaxCoordinate, or runs out of memory, the whole
  /// world (bodies, contacts, solver, pending forces) is put back as it was and tumble::Error
  /// names the body and the cause. Nothing else is ever thrown.
  void step(double dt);
  /// What the last step left out or could not promise (budgets, tunnelling).
  const StepWarnings& warnings() const { return warnings_; }

  /// ms per stage of the last step.
  const StepProfile& profile() const { return profile_; }
  /// Contact points the solver worked on in the last step.
  std::size_t solvedContactPoints() const { return solvedPoints_; }

  double time() const { return time_; }               ///< s simulated so far
  std::uint64_t stepCount() const { return steps_; }  ///< steps taken so far

  // Totals over dynamic bodies, for tests and demos.
  double kineticEnergy() const;  ///< J
  Vec3 linearMomentum() const;   ///< kg m/s
  Vec3 angularMomentum() const;  ///< kg m^2/s, about the world origin

private:
  friend class detail::SnapshotCodec;  // reads and replaces the whole state (snapshot.h)

  struct Slot {
    std::uint32_t generation = 0;
    bool alive = false;
    Body body;
  };
  struct MotionState {
    Vec3 position, linearVelocity, angularVelocity;
    Quat orientation;
    bool asleep;
    double restingTime;
  };

  Body& mutableBody(BodyId id);

  // The stages of a step (world_step.cpp; the integration stages in integrators.cpp).
  void stepPiece(const detail::StepContext& step, StepProfile& profile);
  /// Finds this piece's contacts, and wakes the islands they join.
  void collide(double dt);
  /// Builds the contact constraints for substeps of `h` seconds.
  void prepareContacts(double h);
  /// Marks the awake dynamic bodies that no contact point touches (under the splitting
  /// integrators) and lists the rest, which take the substeps; returns whether any does.
  bool markFreeBodies();
  /// Moves the marked bodies over the whole step at once.
  void integrateFreeBodies(double dt);
  void integrateVelocities(double h);
  void integratePositions(double h);
  void applyDamping(double dt);
  void saveMotion();
  void restoreMotion();
  void checkFinite() const;

  static void wakeBody(Body& b);
  /// Builds this step's islands from the manifolds and wakes every island with an awake member.
  void wakeTouchedIslands();
  /// Counts each awake body's resting time and puts islands that have all rested to sleep.
  void sendRestingIslandsToSleep(double dt);
  /// Wakes the bodies that share a manifold with `removed` (their support may be going).
  void wakeTouching(const Body& removed);

  void syncColliderPoses();
  void reachSpeculativeMargin(double dt);
  static constexpr double kBaseSpeculativeMargin = 0.02;  // m
  static constexpr double kMaxSpeculativeMargin = 2.0;    // m

  WorldSettings settings_;
  collision::CollisionWorld collision_;
  std::vector<Slot> slots_;
  std::vector<std::uint32_t> freeSlots_;
  std::size_t liveBodies_ = 0;
  std::vector<MotionState> savedMotion_;
  ContactCache contactCache_;              // point ids, impulses and events of the manifolds
  collision::ContactState savedContacts_;  // what a refused step puts back; capacity reused
  ContactCacheState savedCache_;           // the same, of the contact cache
  std::vector<Body*> bodyBySlot_;
  std::vector<std::uint32_t> islandParent_;  // union-find over slots, rebuilt every step
  std::vector<char> freeBody_;  // per slot, from markFreeBodies: skips the substeps this step
  std::vector<std::uint32_t> substepped_;  // slots that take the substeps, from markFreeBodies
  std::unique_ptr<detail::ImpulseSolver> solver_;
  StepProfile profile_;
  StepWarnings warnings_;
  std::size_t solvedPoints_ = 0;
  double lastSubstep_ = 0.0;  // s, h of the last step, to turn impulses into forces
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
  std::uint64_t solverPasses_ = 0;  // solver sweeps so far: their parity orders the next sweep
};

}  // namespace tumble

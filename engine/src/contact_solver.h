#pragma once
// Contact constraints built from the collision manifolds and solved by sequential impulses.
//
// One ImpulseSolver lives for one step: prepare() reads the manifolds, their memories in the
// contact cache and the bodies, the world then interleaves warmStart / solve / integrate / relax
// per substep, and storeImpulses() writes the accumulated impulses back into the memories so the
// next step can warm start from them.
// Derivations: docs/solver.md.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "contact_lanes.h"
#include "tumble/body.h"
#include "tumble/collision/manifold.h"
#include "tumble/contact_cache.h"
#include "tumble/world_settings.h"

namespace tumble::detail {

/// Spring-damper softness for a constraint solved at substep h (Box2D v3's soft step).
struct Softness {
  double biasRate = 0.0;      ///< 1/s: velocity bias per metre of penetration
  double massScale = 1.0;     ///< scales the effective mass
  double impulseScale = 0.0;  ///< leaks accumulated impulse, which makes the constraint soft
};
Softness makeSoftness(double hertz, double dampingRatio, double h);
/// The same spring and damping ratio on a spring mass `ratio` times the row's effective mass:
/// stiffness and damping both scale by it, so the bias rate stays and a2 = h omega a1 scales.
Softness scaleSpringMass(const Softness& softness, double ratio);

class ImpulseSolver {
public:
  struct Row {
    Vec3 crossA = Vec3::Zero(), crossB = Vec3::Zero();      // m: r x d
    Vec3 angularA = Vec3::Zero(), angularB = Vec3::Zero();  // 1/(kg m): I_w^-1 (r x d)
  };

  /// `memories[k]` is what persists of `manifolds[k]`; `bodies[i]` is the body whose collision
  /// owner decodes to slot i (nullptr for free slots).
  void prepare(std::span<const collision::Manifold> manifolds, std::span<ManifoldMemory> memories,
               std::span<Body* const> bodies, const WorldSettings& settings, double h);
  /// Impacts within the substep h about to be solved: every point of a manifold with restitution
  /// whose gap closes within h (or that already overlaps) and that meets faster than the
  /// restitution threshold leaves at e times its impact speed, resolved as a sequence of
  /// two-body collisions until none is left. Soft step only; call it after the velocities have
  /// taken the substep's forces and before warmStart.
  void resolveImpacts(double h);
  void warmStart();
  /// One pass over every constraint. With `useBias`, penetration is pushed out (soft step:
  /// softly, at most maxPushVelocity; sequential impulse: Baumgarte beyond the slop).
  void solve(double h, bool useBias);
  /// One pass of the split impulse: the points overlapping deeper than their split depth are
  /// pushed apart through per-body push velocities, not through the real ones. The first pass of
  /// a substep starts the push velocities from zero.
  void solvePush(double h, bool firstPass);
  /// Bounds every body's push velocity by maxPushVelocity (its linear part, and its angular part
  /// at the farthest contact point), then moves the bodies by it over h. Call it after the
  /// world has integrated positions, every substep: the push velocities are then spent, and the
  /// bodies' motion since prepare is measured again before the next pass reads it.
  void applyPush(double h);
  /// Writes the impulses back into the memories, and moves the sweep order on for the next step.
  void storeImpulses();
  std::size_t pointCount() const { return pointCount_; }
  /// Sweeps run so far: their count orders the next sweep, so it is part of the world's state.
  std::uint64_t passes() const { return pass_; }
  void setPasses(std::uint64_t passes) { pass_ = passes; }

private:
  struct Point {
    Vec3 leverA = Vec3::Zero(), leverB = Vec3::Zero();  // m, world, from each centre of mass
    double separation = 0.0;                            // m, at prepare: -depth
    double normalMass = 0.0;
    double frictionMass = 0.0;  // kg, shared by both tangent rows (see frictionMass())
    double normalImpulse = 0.0, tangentImpulse[2] = {0.0, 0.0};
    double pushImpulse = 0.0;            // N s, of the split impulse, this substep only
    double drift[2] = {0.0, 0.0};        // m, PointMemory::drift at prepare
    double anchorSpeed[2] = {0.0, 0.0};  // m/s, the tangent speed that pulls the drift back
    // the manifold's; between moving bodies stiffened for the point's load
    Softness softness;
    // m/s, normal relative velocity at prepare, carried to the surface under gravity (negative
    // approaching): the sequential impulse variant's restitution target.
    double approachSpeed = 0.0;
    // The rows' angular parts, fixed at prepare like the lever arms: r x d for the normal and
    // the two tangents, and I_w^-1 (r x d), the spin one unit of impulse along d gives. Sparing
    // the inertia products in the sweeps halves their cost.
    std::array<Row, 3> rows{};
  };
  struct Constraint {
    // Left unset: buildConstraint writes every field, and the value-initialisation that
    // constraints_.emplace_back() gave an aggregate zeroed each constraint first (1.3 MB a step
    // in the 1,000-sphere pile).
    Constraint() {}
    ManifoldMemory* memory;  // where storeImpulses() writes the point impulses
    Body* a;
    Body* b;
    Vec3 normal, tangent[2];
    double friction, restitution;
    double normalGravity;  // m/s^2, gravity's part of B's acceleration relative to A along n
    double rollingResistance, spinningFriction;  // m, lever arms of the normal load
    double spinMass, rollingMass[2];             // kg m^2, effective inertia about n, t1, t2
    double spinImpulse, rollingImpulse[2];       // N m s, accumulated this step
    // Into points_, which holds every constraint's points end to end: a constraint of one point
    // (a sphere's) costs one point's room, and a pass reads the points as one stream.
    Point* points;
    std::size_t pointCount;
    const Softness* softness;
    // m: overlaps deeper than this are pushed out by the split impulse (see splitDepth()).
    double splitDepth;
    std::uint32_t slotA, slotB;       // the bodies' slots, indexing push_
    Vec3 centreLeverA, centreLeverB;  // m, world, from each centre of mass to the points' centroid
    double centreMass;                // effective mass of a push at the centroid
    // The normal row at the centroid, and the points' mean separation at prepare (m): every
    // point's row and separation are linear in its lever arm, so the centroid row moves the
    // bodies exactly as the same share applied at each point would, in one application.
    Row centreRow;
    double centreSeparation;
    Softness centreSoftness;  // the manifold's; between moving bodies stiffened for its whole load
    // Where a constraint solved in lanes keeps its accumulated impulses (lane `lane` of its
    // batch's points); null for the others, which keep them in `points`.
    LanePoint* lanePoints;
    std::uint32_t lane;
  };

  /// Split-impulse depths (m) for constraints between two dynamic bodies and against an
  /// immovable one.
  struct Split {
    double contact, immovable;
  };
  /// One manifold's constraint, from the manifold and its bodies alone, its points written from
  /// `points` on.
  void buildConstraint(const collision::Manifold& m, ManifoldMemory& memory, double h,
                       const Split& split, Point* points, Constraint& c) const;
  /// Fills levelOrder_ with the indices of the manifolds that need a constraint, in the order
  /// the constraints are built and swept, and levelEnd_ with where each level ends in it (a
  /// level may be empty). No two constraints of a level share a moving body.
  void orderByLevel(std::span<const collision::Manifold> manifolds);
  void applyImpulse(Constraint& c, const Point& p, const Vec3& impulse);
  /// Velocity along `direction` of B relative to A at the row's point, and an impulse along it.
  static double rowVelocity(const Constraint& c, const Vec3& direction, const Row& row);
  static void applyRowImpulse(Constraint& c, const Vec3& direction, const Row& row, double impulse);
  static void applyAngularImpulse(Constraint& c, const Vec3& impulse);
  /// Torques that resist spin about the normal and rolling about the tangents, each bounded by
  /// its lever arm times the manifold's normal load, like Coulomb friction.
  static void solveRollingAndSpin(Constraint& c);
  /// The velocity bias and softness of a normal row at `separation` (m): speculative closing,
  /// soft push-out, or Baumgarte beyond the slop, depending on the variant and `useBias`.
  struct NormalTarget {
    double bias, massScale, impulseScale;
  };
  NormalTarget normalTarget(const Constraint& c, const Softness& softness, double separation,
                            double inverseH, bool useBias) const;
  /// The push-out target at `separation` (m, negative): soft (with `softness`), or Baumgarte
  /// beyond the slop, at most maxPushVelocity. The velocity rows use it for shallow overlaps, the
  /// split impulse for deep ones.
  NormalTarget pushTarget(const Softness& softness, double separation, double inverseH) const;
  /// The softness of a row of effective mass `mass` (kg) that carried `impulse` (N s) in the last
  /// substep: its spring mass is the mass that load weighs, bounded by the row's own mass below
  /// and twice it above (docs/solver.md, "Load-aware stiffness").
  Softness loadSoftness(const Softness& softness, double mass, double impulse, double h) const;
  double splitDepth(const Softness& softness, double h) const;
  /// How far each body moved and turned since prepare (turn as a small rotation vector).
  struct Motion {
    Vec3 shiftA, turnA, shiftB, turnB;
    double normalShift;  // m, (shiftB - shiftA) along the constraint's normal
  };
  Motion motionSincePrepare(const Constraint& c) const;
  /// How far the surfaces have slipped at `p` along tangent `t`: its slip at prepare, and what
  /// the bodies' motion since has added (to first order, as currentSeparation).
  static double currentDrift(const Constraint& c, const Point& p, const Motion& motion, int t);
  /// Coulomb friction at `p`, the tangent impulse bounded as a vector by mu J_n; `anchored` also
  /// pulls its drift back (the soft step's biased pass).
  static void solveFriction(Constraint& c, Point& p, bool anchored);
  /// Each moving body's shift and turn since prepare, for motionSincePrepare to read: the bodies
  /// move between passes but not within one.
  void measureMotion();
  /// measureMotion() unless no body has moved since it last ran.
  void measureMotionIfMoved();
  void solveCentre(Constraint& c, const Motion& motion, double inverseH, bool useBias);
  /// One constraint's part of a pass: the centre row, the normal rows, friction, rolling and
  /// spin.
  void solveConstraint(Constraint& c, double inverseH, bool useBias, bool backwardsPoints);
  /// The sweep of the soft step's passes, levels in order: batches for the lanes, and the
  /// constraints they cannot take.
  void buildLanes();
  void addBatch(std::span<const std::uint32_t> members);
  void solveBatch(const LaneBatch& batch, const LanePass& pass);
  void warmStartConstraint(Constraint& c);
  struct Accumulated {
    double normal, tangent0, tangent1;
  };
  /// The impulses point i of `c` has accumulated, wherever they are kept (see LanePoint).
  static Accumulated accumulated(const Constraint& c, std::size_t i);
  /// The normal velocity a point leaves an impact with, if it is one this substep: e times the
  /// speed at the surface, both carried between the surface and `separation` (m) by the
  /// bodies' relative gravity, so the bounce is as if it happened at the surface.
  std::optional<double> departureSpeed(const Constraint& c, double separation,
                                       double normalVelocity, double h) const;
  /// The separation of a row's point (m), from its separation at prepare: its normal row's
  /// angular parts r x n turn the bodies' small rotations into the point's motion along n.
  static double currentSeparation(const Motion& m, const Row& normalRow,
                                  double separationAtPrepare);

  /// A body's push velocity (m/s and rad/s, world), and how far its contact points lie from its
  /// centre of mass (m), which turns the angular part into a speed at the surface.
  struct Push {
    Vec3 linear = Vec3::Zero(), angular = Vec3::Zero();
    // m^2: the farthest lever arm's square. Its root, taken where it is read, is the longest
    // lever (a root is monotonic and correctly rounded), for one root a body, not one a point.
    double reachSquared = 0.0;
  };
  void applyPushImpulse(const Constraint& c, const Vec3& direction, const Row& row, double impulse);
  double pushRowVelocity(const Constraint& c, const Vec3& direction, const Row& row) const;

  /// Whether a point of `c` can be deeper than its split depth at some time in a step of `dt`.
  static bool mayPush(const Constraint& c, double dt);

  std::vector<Constraint> constraints_;
  std::vector<Point> points_;  // the constraints' points, each constraint's together, in order
  // orderByLevel's result and workspace, kept so that their room is reused from step to step.
  std::vector<std::uint32_t> levelOrder_, levelEnd_, sortedOrder_, manifoldLevel_, nextLevel_;
  struct HeldLevels {
    std::uint32_t band = 0;
    std::uint32_t mask = 0;  // the levels of the band that the body's constraints hold
  };
  std::vector<HeldLevels> heldLevels_;  // per body slot
  struct SweepItem {
    std::uint32_t index;  // into batches_ or constraints_
    bool isBatch;
  };
  std::vector<SweepItem> sweep_;    // empty: the passes sweep constraints_ one by one
  std::vector<LaneBatch> batches_;  // the first batchesUsed_ are this step's
  std::size_t batchesUsed_ = 0;
  std::vector<LanePoint> lanePoints_;  // the batches' points, the first lanePointsUsed_ this step
  std::size_t lanePointsUsed_ = 0;
  LaneKernels kernels_{};
  std::vector<std::size_t> pushable_;  // the constraints solvePush visits (mayPush), in order
  std::span<Body* const> bodies_;      // by slot, as given to prepare, for this step
  std::vector<Push> push_;             // by slot
  /// A body's pose at prepare (known: some constraint reads it and it is not static), and how
  /// far it has moved and turned since, as of the last measureMotion.
  struct Start {
    Vec3 position = Vec3::Zero();
    Quat orientation = Quat::Identity();
    bool known = false;
  };
  struct BodyMotion {
    Vec3 shift = Vec3::Zero(), turn = Vec3::Zero();
  };
  std::vector<Start> starts_;               // by slot
  std::vector<BodyMotion> motion_;          // by slot; zero for static bodies
  std::vector<std::uint32_t> movingSlots_;  // the slots with a known start, in first-use order
  bool anyRestitution_ = false;             // whether any constraint can bounce
  bool anyDeep_ = false;  // whether this substep's solvePush found a point to push
  // Whether the bodies may have moved since measureMotion last ran: only the position update
  // moves them (applyPush follows it), and the passes between two updates read the same motion.
  bool moved_ = true;
  std::size_t pointCount_ = 0;
  std::uint64_t pass_ = 0;
  std::uint64_t passAtPrepare_ = 0;
  WorldSettings settings_;
  double gravityNorm_ = 0.0;  // |settings_.gravity|, for loadSoftness
  Softness contactSoftness_;
  Softness staticSoftness_;  // against static and kinematic bodies: twice as stiff
};

}  // namespace tumble::detail

#pragma once
// The contact constraints of one level, solved side by side in SIMD lanes.
//
// A level (ImpulseSolver::orderByLevel) holds constraints that share no moving body, so solving
// them together gives what solving them one after another does. A LaneBatch holds up to kLanes
// of them with the same number of points, laid out lane by lane (structure of arrays) so that a
// SIMD register holds one value of each. The kernel does, in every lane, the very operations of
// the scalar pass, in the same order and with no fused multiply-add, so that its answer is the
// scalar pass's bit for bit, whatever the register width (docs/solver.md, "Solver lanes").

#include <cstddef>
#include <cstdint>

namespace tumble::detail {

inline constexpr std::size_t kLanes = 4;
/// The most points a constraint of a batch has (collision::kMaxManifoldPoints).
inline constexpr std::size_t kMaxLanePoints = 4;

struct alignas(32) LaneScalar {
  double lane[kLanes];
};
struct LaneVec {
  LaneScalar x, y, z;
};
/// ImpulseSolver::Row, a lane each.
struct LaneRow {
  LaneVec crossA, crossB, angularA, angularB;
};
/// One point of every constraint of a batch.
struct LanePoint {
  LaneRow rows[3];  // the normal, then the two tangents
  LaneScalar separation, normalMass, frictionMass;
  LaneScalar biasRate, massScale, impulseScale;  // the point's Softness
  // Accumulated over the step: for the constraints in batches these are the solver's own, and
  // the constraints' points do not hold them.
  LaneScalar normalImpulse, tangentImpulse0, tangentImpulse1;
  LaneScalar anchorSpeed0, anchorSpeed1;  // ImpulseSolver::Point::anchorSpeed
};
struct LaneBatch {
  LaneVec normal, tangent0, tangent1;
  LaneRow centreRow;
  LaneScalar friction, splitDepth, inverseMassA, inverseMassB;
  // 1 where the body is dynamic, the only kind the passes write; 0 elsewhere and in lanes out
  // of use.
  LaneScalar dynamicA, dynamicB;
  LaneScalar centreSeparation, centreMass;
  LaneScalar centreBiasRate, centreMassScale, centreImpulseScale;  // the centre row's Softness
  // Each lane's bodies, for the whole step, six doubles at each pointer: the linear then the
  // angular velocity (read, and written where dynamic), and the shift then the turn since
  // prepare (ImpulseSolver::measureMotion). A lane out of use reads zeros.
  double* velocityA[kLanes];
  double* velocityB[kLanes];
  const double* motionA[kLanes];
  const double* motionB[kLanes];
  std::uint32_t lanes = 0;       // lanes in use, from the first
  std::uint32_t pointCount = 0;  // of every constraint of the batch
  std::uint32_t firstPoint = 0;  // its points in the solver's LanePoint array
};

struct LanePass {
  double inverseH = 0.0;
  double maxPushVelocity = 0.0;
  bool useBias = false;
  bool backwardsPoints = false;
};

/// The kernels for one instruction set.
struct LaneKernels {
  /// One soft-step pass over one batch: the centre row, the normal rows, friction. The batch's
  /// constraints have no rolling resistance or spinning friction.
  void (*solve)(const LaneBatch& batch, LanePoint* points, const LanePass& pass);
  /// The warm start of one batch: its points' accumulated impulses applied to the bodies.
  void (*warmStart)(const LaneBatch& batch, const LanePoint* points);
};

/// Adds to laneBatchesBuilt() (tumble/internal/solver_lanes.h).
void countLaneBatches(std::size_t batches);

/// The best kernels this processor runs.
LaneKernels laneKernels();
/// The AVX2 kernels on AVX2's sixteen registers where the processor has AVX2, for tests that
/// compare the builds; the baseline elsewhere.
LaneKernels sixteenRegisterLaneKernels();
/// The kernels on the narrowest registers (two lanes on x86-64), which every build has, for
/// tests that compare the widths.
LaneKernels baselineLaneKernels();

}  // namespace tumble::detail

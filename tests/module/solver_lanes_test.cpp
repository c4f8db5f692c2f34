// The contact solver's passes give the same bits whichever way they run: SIMD lanes at the
// processor's widest width, at the narrowest, or one constraint at a time. The lanes are a
// rearrangement of the scalar pass (docs/solver.md, "Solver lanes"), never a second solver.

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <string>

#include "scenes/builtin_scenes.h"
#include "tumble/internal/solver_lanes.h"
#include "tumble/scene.h"
#include "tumble/snapshot.h"
#include "tumble/world.h"

namespace tumble::testing {
namespace {

using detail::LaneWidth;

// Puts the process-wide choice back, so that a failing test leaves the others on the default.
class LaneWidthChoice {
public:
  explicit LaneWidthChoice(LaneWidth width) { detail::setLaneWidth(width); }
  ~LaneWidthChoice() { detail::setLaneWidth(LaneWidth::Widest); }
  LaneWidthChoice(const LaneWidthChoice&) = delete;
  LaneWidthChoice& operator=(const LaneWidthChoice&) = delete;
};

struct LaneRun {
  std::uint64_t hash;
  std::uint64_t batches;  // lane batches the run built
};

LaneRun runWith(const Scene& scene, LaneWidth width, int steps) {
  const LaneWidthChoice choice(width);
  const std::uint64_t batchesBefore = detail::laneBatchesBuilt();
  std::unique_ptr<World> world = buildWorld(scene);
  for (int i = 0; i < steps; ++i) world->step(scene.dt);
  return {stateHash(*world), detail::laneBatchesBuilt() - batchesBefore};
}

void expectSameBits(const Scene& scene, int steps, bool lanesExpected) {
  const LaneRun scalar = runWith(scene, LaneWidth::Scalar, steps);
  const LaneRun baseline = runWith(scene, LaneWidth::Baseline, steps);
  const LaneRun sixteen = runWith(scene, LaneWidth::Sixteen, steps);
  const LaneRun widest = runWith(scene, LaneWidth::Widest, steps);
  EXPECT_EQ(scalar.batches, 0u);
  EXPECT_EQ(baseline.hash, scalar.hash);
  EXPECT_EQ(sixteen.hash, scalar.hash);
  EXPECT_EQ(widest.hash, scalar.hash);
  EXPECT_EQ(baseline.batches, widest.batches);
  EXPECT_EQ(sixteen.batches, widest.batches);
  // A scene the lanes never saw would pass without showing anything.
  if (lanesExpected) {
    EXPECT_GT(widest.batches, 0u);
  }
  // Nor would a scene that did not move.
  EXPECT_NE(scalar.hash, stateHash(*buildWorld(scene)));
}

class ModuleSolverLanes : public ::testing::TestWithParam<const char*> {};

TEST_P(ModuleSolverLanes, EveryWidthGivesTheScalarPassBits) {
  const Scene scene = loadBuiltinScene(GetParam());
  const std::string name = GetParam();
  // The cradle is a chain of one-point constraints, which keep their sequential levels, one
  // constraint a level, so it never forms a batch: it checks that the levels alone change
  // nothing. The tower's four-point constraints share levels within their bands (two batches a
  // pass), and the others fill batches.
  expectSameBits(scene, scene.bodies.size() > 100 ? 90 : 240, name != "cradle");
}

INSTANTIATE_TEST_SUITE_P(Scenes, ModuleSolverLanes,
                         ::testing::Values("tower", "pyramid", "pile", "cradle", "spherepile"),
                         [](const auto& info) { return std::string(info.param); });

// Constraints with rolling resistance or spinning friction stay on the scalar path in the
// middle of levels whose other constraints go to the lanes. A kinematic floor is read but never
// written, and every lane of the ground level's batches shares it.
TEST(ModuleSolverLanes, MixedLevelsAndAKinematicFloorGiveTheScalarPassBits) {
  Scene scene = loadBuiltinScene("pyramid");
  bool hasFloor = false;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    BodyDef& def = scene.bodies[i];
    if (def.type == BodyType::Static) {
      // Sliding slowly, not along an axis, so that friction drags the pyramid.
      def.type = BodyType::Kinematic;
      def.linearVelocity = {0.05, 0.0, 0.02};
      hasFloor = true;
      continue;
    }
    if (i % 3 == 0) def.rollingResistance = 0.002;
    if (i % 5 == 0) def.spinningFriction = 0.003;
    if (i % 7 == 0) def.restitution = 0.5;
  }
  ASSERT_TRUE(hasFloor);
  expectSameBits(scene, 180, true);
}

// The sequential impulse variant has no lanes: its passes fold restitution into the target.
TEST(ModuleSolverLanes, SequentialImpulseStaysScalar) {
  Scene scene = loadBuiltinScene("pyramid");
  scene.settings.contactSolver = ContactSolver::SequentialImpulse;
  const LaneRun widest = runWith(scene, LaneWidth::Widest, 60);
  EXPECT_EQ(widest.batches, 0u);
  EXPECT_EQ(widest.hash, runWith(scene, LaneWidth::Scalar, 60).hash);
}

}  // namespace
}  // namespace tumble::testing

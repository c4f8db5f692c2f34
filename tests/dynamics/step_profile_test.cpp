// The step's profile: each stage's share of the whole step. The stages are timed by the
// processor's counter and scaled to the clock's reading of the step, so what is checked is that
// the scaling holds: no stage is negative or counts past the whole, and the stages that did work
// were charged for it. Nothing here depends on how fast the machine is.

#include <gtest/gtest.h>

#include <cmath>

#include "support/bodies.h"
#include "tumble/world.h"

namespace tumble {
namespace {

TEST(StepProfile, TheStagesShareTheWholeStepAndNoMore) {
  World world;
  world.createBody(testing::groundSlab());
  for (int i = 0; i < 3; ++i) world.createBody(testing::cube(Vec3(0.0, 0.5 + i, 0.0)));
  for (int step = 0; step < 30; ++step) {
    world.step(1.0 / 60.0);
    const StepProfile& profile = world.profile();
    ASSERT_TRUE(std::isfinite(profile.total));
    ASSERT_GT(profile.total, 0.0);
    double sum = 0.0;
    for (const StepProfile::Stage& stage : StepProfile::kStages) {
      const double ms = profile.*stage.ms;
      ASSERT_TRUE(std::isfinite(ms) && ms >= 0.0) << stage.name << " = " << ms;
      sum += ms;
    }
    EXPECT_LE(sum, profile.total * (1.0 + 1e-12)) << "step " << step;
    // A stack on the ground collides, prepares its contacts and solves them every step.
    EXPECT_GT(profile.collide, 0.0);
    EXPECT_GT(profile.prepareContacts, 0.0);
    EXPECT_GT(profile.solve, 0.0);
    EXPECT_GT(profile.relax, 0.0);
  }
}

}  // namespace
}  // namespace tumble

#pragma once
// What every stage of one piece of a step reads, worked out once when the piece begins, so that
// no stage derives its own copy of the substep or the variant.

#include "tumble/world_settings.h"

namespace tumble::detail {

struct StepContext {
  double dt = 0.0;       // s, this piece of the step (a step longer than kLongestContactStep
                         // is taken in equal pieces, each of which collides again)
  int substeps = 1;      // for the bodies in contact; contact-free bodies move once
  double h = 0.0;        // s, one substep
  bool softStep = true;  // the soft step's restitution and relax passes run
  int iterations = 1;    // biased passes (and split-impulse passes) per substep
  int relaxIterations = 0;

  StepContext(const WorldSettings& settings, double pieceDt)
      : dt(pieceDt),
        substeps(settings.substeps),
        h(pieceDt / settings.substeps),
        softStep(settings.contactSolver == ContactSolver::SoftStep),
        iterations(settings.iterations),
        relaxIterations(settings.relaxIterations) {}
};

}  // namespace tumble::detail

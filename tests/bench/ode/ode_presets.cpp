#include "ode_presets.h"

#include <sstream>
#include <stdexcept>

namespace bench::ode {
namespace {

std::string describe(const OdeSettings& s) {
  std::ostringstream out;
  if (s.stepper == OdeStepper::QuickStep)
    out << "dWorldQuickStep (PGS) " << s.quickStepIterations << " iterations, SOR w "
        << s.quickStepOverRelaxation;
  else out << "dWorldStep (exact LCP, Dantzig)";
  out << "; one step per dt, no substeps; ERP " << s.erp << ", CFM " << s.cfm
      << "; gyroscopic mode " << (s.gyroscopic ? "on" : "off") << ", finite rotation mode "
      << (s.finiteRotation ? "on" : "off") << "; contact surface layer " << s.contactSurfaceLayer
      << " m, max correcting velocity ";
  if (s.contactMaxCorrectingVelocity < 0.0) out << "unlimited";
  else out << s.contactMaxCorrectingVelocity << " m/s";
  out << "; up to " << s.maxContactsPerPair
      << " contacts per pair from dCollide, contact joints with dContactApprox1 (friction pyramid,"
         " mu sqrt(mu_a mu_b)) and dContactBounce (max(e_a, e_b), bounce_vel 1 m/s)"
         "; hash space; auto-disable off";
  return out.str();
}

std::vector<OdePreset> makePresets() {
  // ODE's own defaults for a double-precision build, as dWorldCreate and dBodyCreate set them
  // (CFM is 1e-10 in double precision, 1e-5 in single; gyroscopic mode is on for new bodies).
  const OdeSettings defaults;

  // The exact LCP leaves no iteration error, so what remains is the constraint softness, the
  // drift correction and the rotation update. CFM stays at ODE's double-precision default,
  // already near rigid. A 0.1 mm surface layer keeps resting contacts touching from step to step
  // instead of being pushed apart and falling back, ODE's documented cure for contact jitter; it
  // is far below the benchmark's sizes. Capping the correcting velocity at 1 m/s (the restitution
  // threshold) keeps ERP's position correction from launching a body faster than a bounce
  // would. Finite rotation mode turns the orientation by the exact rotation of each step's
  // angular velocity instead of its first-order quaternion increment.
  OdeSettings accurate = defaults;
  accurate.stepper = OdeStepper::BigMatrix;
  accurate.gyroscopic = true;
  accurate.finiteRotation = true;
  accurate.contactSurfaceLayer = 1e-4;
  accurate.contactMaxCorrectingVelocity = 1.0;

  // QuickStep's error in stacks is its iteration count; this point shows what more iterations
  // buy against the exact solver's cost. It is also the most accurate setting that holds a
  // stack: this build's dWorldStep meets degenerate pivots ("LCP internal error") in a tower of
  // three or more boxes and throws it apart, at any CFM from 1e-10 to 0.1.
  OdeSettings iterations100 = defaults;
  iterations100.quickStepIterations = 100;

  const auto preset = [](std::string name, const OdeSettings& settings) {
    return OdePreset{Preset{std::move(name), describe(settings)}, settings};
  };
  return {preset("default", defaults), preset("accurate", accurate),
          preset("iterations100", iterations100)};
}

}  // namespace

const std::vector<OdePreset>& odePresets() {
  static const std::vector<OdePreset> presets = makePresets();
  return presets;
}

const OdePreset& findOdePreset(const std::string& name) {
  for (const OdePreset& p : odePresets())
    if (p.preset.name == name) return p;
  throw std::invalid_argument("ode adapter: no preset named '" + name + "'");
}

}  // namespace bench::ode

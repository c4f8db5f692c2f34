#pragma once
// The ways the benchmark runs ODE, as settings the adapter applies and as the words a report
// prints; the words are made from the settings so the two cannot disagree.

#include <string>
#include <vector>

#include "engine_adapter.h"

namespace bench::ode {

enum class OdeStepper {
  QuickStep,  // dWorldQuickStep: projected Gauss-Seidel with successive over-relaxation
  BigMatrix,  // dWorldStep: the whole LCP solved by Dantzig's pivoting method
};

/// ODE's box-box collider culls to this many points; mesh contacts are cut to it as well.
inline constexpr int kContactsPerPair = 4;

struct OdeSettings {
  OdeStepper stepper = OdeStepper::QuickStep;
  int quickStepIterations = 20;
  double quickStepOverRelaxation = 1.3;
  double erp = 0.2;
  double cfm = 1e-10;
  bool gyroscopic = true;
  bool finiteRotation = false;                 // dBodySetFiniteRotationMode
  double contactSurfaceLayer = 0.0;            // m of overlap left uncorrected
  double contactMaxCorrectingVelocity = -1.0;  // m/s; negative = unlimited (ODE's default)
  int maxContactsPerPair = kContactsPerPair;
};

struct OdePreset {
  Preset preset;
  OdeSettings settings;
};

/// Every preset, "default" first.
const std::vector<OdePreset>& odePresets();

/// The preset of that name; throws std::invalid_argument naming it if there is none.
const OdePreset& findOdePreset(const std::string& name);

}  // namespace bench::ode

#include "mujoco_presets.h"

#include <mujoco/mujoco.h>

#include <stdexcept>

namespace bench::mujoco {

namespace {

// What every preset shares; named in each description.
constexpr const char* kCommon =
    "; solref 0.02 1 and solimp 0.9 0.95 0.001 (MuJoCo's soft-contact defaults), except "
    "restitution pairs (see substitutions); warm start on; sweep-and-prune broadphase; "
    "box-box, sphere-box and sphere-sphere by MuJoCo's own colliders, the cone hull by MPR; "
    "one mj_step per step, timestep = dt, no substeps";

void setMujocoDefaults(mjOption& option) {
  option.integrator = mjINT_EULER;
  option.solver = mjSOL_NEWTON;
  option.cone = mjCONE_PYRAMIDAL;
  option.jacobian = mjJAC_AUTO;
  option.iterations = 100;
  option.tolerance = 1e-8;
  option.impratio = 1.0;
  option.noslip_iterations = 0;
  option.mpr_iterations = 50;
  option.mpr_tolerance = 1e-6;
  option.enableflags &= ~mjENBL_MULTICCD;
}

}  // namespace

std::vector<Preset> mujocoPresets() {
  return {
      {"default",
       std::string("MuJoCo's defaults: semi-implicit Euler; Newton solver, 100 iterations, "
                   "tolerance 1e-8; pyramidal friction cones, impratio 1; no noslip; MPR 50 "
                   "iterations, tolerance 1e-6, one contact per cone pair") +
           kCommon},
      {"accurate",
       std::string("RK4 integrator; Newton solver, 1000 iterations, tolerance 1e-12; elliptic "
                   "friction cones, impratio 10 (friction harder than the soft normal, less "
                   "creep); no noslip; MPR 200 iterations, tolerance 1e-10; multiccd on (several "
                   "contacts per cone pair, experimental in 2.2)") +
           kCommon},
      {"cg",
       std::string("as default but the CG solver (100 iterations, tolerance 1e-8): MuJoCo 2.2's "
                   "Newton factors a dense nv x nv Hessian every step, so for hundreds of free "
                   "bodies CG is the faster of its primal solvers") +
           kCommon},
      {"implicit",
       std::string("as default but the implicit-in-velocity integrator, which in 2.2 includes "
                   "the Coriolis and centrifugal derivatives (MuJoCo's recommendation for "
                   "stability; matters for spinning bodies)") +
           kCommon},
  };
}

void applyPreset(const std::string& preset, mjOption& option) {
  setMujocoDefaults(option);
  if (preset == "default") return;
  if (preset == "cg") {
    option.solver = mjSOL_CG;
    return;
  }
  if (preset == "implicit") {
    option.integrator = mjINT_IMPLICIT;
    return;
  }
  if (preset == "accurate") {
    option.integrator = mjINT_RK4;
    option.cone = mjCONE_ELLIPTIC;
    option.iterations = 1000;
    option.tolerance = 1e-12;
    option.impratio = 10.0;
    option.mpr_iterations = 200;
    option.mpr_tolerance = 1e-10;
    option.enableflags |= mjENBL_MULTICCD;
    return;
  }
  throw std::invalid_argument("mujoco adapter: unknown preset '" + preset + "'");
}

}  // namespace bench::mujoco

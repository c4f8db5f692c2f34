#pragma once
// The benchmark's contact rule (friction sqrt(mu_a mu_b), restitution max(e_a, e_b)) in MuJoCo's
// terms. MuJoCo mixes the parameters of two geoms itself: friction by maximum, solref by a
// weighted mean. Both agree with the rule when the two geoms share one material, so each
// material gets its own collision bit and only pairs of different materials need an explicit
// <pair>, which carries the pair's own friction and solref.

#include <string>
#include <vector>

#include "bench_types.h"

namespace bench::mujoco {

/// MuJoCo's default contact reference, solref = (time constant, damping ratio).
inline constexpr double kDefaultTimeConstant = 0.02;  // s

/// The solref that gives a linear spring-damper contact the restitution `e`.
struct ContactReference {
  bool isDefault = true;   // e = 0: MuJoCo's own critically damped default
  double stiffness = 0.0;  // 1/s^2, written as solref = (-stiffness, -damping)
  double damping = 0.0;    // 1/s
};

/// MuJoCo has no coefficient of restitution. A spring-damper with damping ratio zeta rebounds with
/// e = exp(-pi zeta / sqrt(1 - zeta^2)); the spring keeps the stiffness of MuJoCo's default
/// contact (time constant 0.02 s, raised to 2 dt as MuJoCo's own safety does), so only the
/// damping changes with e.
ContactReference contactReferenceFor(double restitution, double dt);

/// One explicit pair between geoms of different materials.
struct ExplicitPair {
  int geomA = 0;  // indices into SceneSpec::bodies (one geom per body)
  int geomB = 0;
  double friction = 0.0;
  double restitution = 0.0;
};

struct ContactMaterials {
  /// Collision bit mask (contype = conaffinity) of each body's geom.
  std::vector<int> collisionBits;
  std::vector<ExplicitPair> pairs;
  /// False when the scene has too many materials or cross-material pairs for explicit pairs;
  /// every geom then shares one bit and MuJoCo's own mixing applies.
  bool exactPairRule = true;
};

/// Groups the bodies by (friction, restitution) and lists the cross-material pairs.
ContactMaterials assignContactMaterials(const SceneSpec& scene);

}  // namespace bench::mujoco

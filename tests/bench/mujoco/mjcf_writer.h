#pragma once
// A SceneSpec as an MJCF document: one free-jointed body per dynamic spec body, with the spec's
// mass and principal inertia at its origin and its geom at shapeOffset; static bodies as geoms of
// the world body. Geom i (named "g<i>") belongs to spec body i.

#include <string>

#include "bench_types.h"
#include "contact_materials.h"

namespace bench::mujoco {

/// Sides of the polygon that stands in for a cone's base (MuJoCo has no cone primitive).
inline constexpr int kConeSides = 32;

/// `dt` sets the timestep and the restitution references (see contactReferenceFor).
std::string writeMjcf(const SceneSpec& scene, const ContactMaterials& materials, double dt);

}  // namespace bench::mujoco

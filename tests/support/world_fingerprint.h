#pragma once
// Everything observable about a world's bodies through the public Body view, flattened. Other
// tests compare whole worlds by tumble::stateHash; the snapshot tests use this instead, because
// stateHash is computed from the very bytes a snapshot holds, so a field the snapshot codec left
// out would be missing from both sides of the comparison and go unseen.

#include <vector>

#include "tumble/world.h"

namespace tumble::testing {

inline std::vector<double> fingerprint(const World& world) {
  std::vector<double> out{static_cast<double>(world.bodyCount()), world.time(),
                          static_cast<double>(world.stepCount())};
  auto push = [&](const auto& matrix) {
    for (int i = 0; i < matrix.size(); ++i) out.push_back(matrix.data()[i]);
  };
  for (const BodyId id : world.bodyIds()) {
    const Body& b = world.body(id);
    out.push_back(id.index);
    out.push_back(id.generation);
    push(b.position());
    push(b.orientation().coeffs());
    push(b.linearVelocity());
    push(b.angularVelocity());
    push(b.force());
    push(b.torque());
    push(b.inverseInertiaWorld());
    out.push_back(b.mass());
    out.push_back(b.isAsleep());
  }
  push(world.settings().gravity);
  out.push_back(world.settings().substeps);
  return out;
}

}  // namespace tumble::testing

#include "energy_history.h"

#include "tumble/world.h"

namespace tumble::viewer {

double potentialEnergy(const World& world) {
  double total = 0.0;
  for (const BodyId id : world.bodyIds()) {
    const Body& body = world.body(id);
    if (body.isDynamic())
      total -= body.mass() * body.gravityScale() * world.settings().gravity.dot(body.position());
  }
  return total;
}

void EnergyHistory::clear() {
  kinetic_.clear();
  potential_.clear();
}

void EnergyHistory::record(const World& world) {
  const double potential = potentialEnergy(world);
  if (kinetic_.empty()) potentialOrigin_ = potential;
  if (kinetic_.size() == kSteps) {
    kinetic_.erase(kinetic_.begin());
    potential_.erase(potential_.begin());
  }
  kinetic_.push_back(static_cast<float>(world.kineticEnergy()));
  potential_.push_back(static_cast<float>(potential - potentialOrigin_));
}

}  // namespace tumble::viewer

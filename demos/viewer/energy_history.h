#pragma once
// The energies of the last steps, for the viewer panel's plot: a pile that never settles, or an
// elastic bounce that loses energy, shows at a glance.

#include <cstddef>
#include <vector>

namespace tumble {
class World;
}

namespace tumble::viewer {

/// The kinetic and potential energy of the last steps, for the panel's plot.
class EnergyHistory {
public:
  /// Steps kept: 10 s at 60 Hz.
  static constexpr std::size_t kSteps = 600;
  void clear();
  /// Adds the world's energies now (potential relative to the first step recorded).
  void record(const World& world);
  const std::vector<float>& kinetic() const { return kinetic_; }      ///< J, oldest first
  const std::vector<float>& potential() const { return potential_; }  ///< J, oldest first

private:
  std::vector<float> kinetic_, potential_;
  double potentialOrigin_ = 0.0;
};

/// J: gravity's potential energy of the dynamic bodies, -m g . x summed (zero at the origin).
double potentialEnergy(const World& world);

}  // namespace tumble::viewer

#pragma once
// What a scene measures: fed every body's state after every step, it yields one primary error
// against the scene's known answer plus the scene's own figures.

#include <memory>
#include <string>
#include <vector>

#include "scene_spec.h"

namespace tumble::catalog {

struct Figure {
  std::string name;  // short, no commas, semicolons or '=': it goes into one CSV field
  double value = 0.0;
};

struct Measurement {
  std::string errorName;  // what `error` is, e.g. "drift"
  std::string errorUnit;  // e.g. "m", "rad", "1" for a ratio
  double error = 0.0;     // smaller is better; 0 is the exact answer
  std::vector<Figure> figures;
};

class Meter {
public:
  virtual ~Meter() = default;
  /// Called once with the built scene's states at time 0, then after every step.
  virtual void observe(double time, const std::vector<BodyState>& states) = 0;
  virtual Measurement result() const = 0;
};

}  // namespace tumble::catalog

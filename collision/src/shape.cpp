#include "tumble/collision/shape.h"

#include <cmath>
#include <string>

#include "shapes/shape_dispatch.h"
#include "tumble/error.h"

namespace tumble::collision {
namespace detail {

void requirePositiveSize(double value, const std::string& field) {
  if (!std::isfinite(value) || value <= 0.0) {
    tumble::detail::throwField(field, value, "a size must be a finite number greater than zero");
  }
  if (value > kMaxShapeSize) {
    tumble::detail::throwField(field, value, "a size must be at most 1e5 m");
  }
}

}  // namespace detail

using detail::KindOf;

void validate(const Shape& shape, const char* field) {
  const std::string prefix = std::string(field) + "." + shapeName(shape);
  visitShape(shape, [&](const auto& s) { KindOf<decltype(s)>::validate(s, prefix); });
}

double volume(const Shape& shape) {
  return visitShape(shape, [](const auto& s) { return KindOf<decltype(s)>::volume(s); });
}

Vec3 centroid(const Shape& shape) {
  return visitShape(shape, [](const auto& s) { return KindOf<decltype(s)>::centroid(s); });
}

Pose centroidLocalPose(const Shape& shape) { return {-centroid(shape), Quat::Identity()}; }

const char* shapeName(const Shape& shape) {
  return visitShape(shape, [](const auto& s) { return KindOf<decltype(s)>::kName; });
}

}  // namespace tumble::collision

#pragma once

#include <cstdint>
#include <functional>

namespace tumble {

/// A handle to a body in a World. The generation changes whenever a slot is reused, so an id
/// kept after its body was destroyed is rejected instead of silently naming a newer body.
struct BodyId {
  std::uint32_t index = UINT32_MAX;  ///< the body's slot in its world; UINT32_MAX in a default id
  std::uint32_t generation = 0;      ///< 0 is never issued: a default BodyId is always invalid

  /// Equal ids name the same body: same slot, same generation.
  friend bool operator==(const BodyId&, const BodyId&) = default;
  /// Orders by index, then generation, so that ids can key sorted containers.
  friend auto operator<=>(const BodyId&, const BodyId&) = default;
};

}  // namespace tumble

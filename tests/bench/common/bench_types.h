#pragma once
// The benchmark speaks the scene catalogue's engine-neutral types (demos/catalog/scene_spec.h):
// every adapter builds a catalogue scene from its SceneSpec and reports BodyStates.

#include "scene_spec.h"

namespace bench {

using tumble::catalog::BodySpec;
using tumble::catalog::BodyState;
using tumble::catalog::SceneNeeds;
using tumble::catalog::SceneSpec;
using tumble::catalog::ShapeKind;

}  // namespace bench

#pragma once
// The catalogue's families of scenes; scene_catalog.cpp lists them in one place. A new scene is
// one more entry in a family's list (or a new family listed there).

#include <vector>

#include "scene_catalog.h"

namespace tumble::catalog {

std::vector<SceneEntry> showcaseScenes();  // tutorial, cone_roll, pile: scenes to look at
std::vector<SceneEntry> stackingScenes();  // bodies at rest on each other
std::vector<SceneEntry> contactScenes();   // single contacts with closed-form answers
std::vector<SceneEntry> rotationScenes();  // torque-free spinning
std::vector<SceneEntry> pileScenes();      // many bodies poured into a box

}  // namespace tumble::catalog

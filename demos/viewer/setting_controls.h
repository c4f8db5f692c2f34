#pragma once
// The panel's controls for the world settings: one per field of kWorldSettingsFields that has a
// slider span, so that a setting given one in the table shows up here without more code.

#include "tumble/world_settings.h"

namespace tumble::viewer {

/// Draws the controls into the current ImGui window; true when the user changed a setting.
bool worldSettingControls(WorldSettings& settings);

}  // namespace tumble::viewer

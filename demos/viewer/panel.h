#pragma once
// The ImGui control panel: scene picker, pause / step / reset, the world's settings, the click
// force, debug overlays and live statistics. It only edits PanelState; the app acts on it.

#include <string>
#include <vector>

#include "debug_lines.h"
#include "energy_history.h"
#include "tumble/world_settings.h"

namespace tumble {
class World;
}

namespace tumble::viewer {

struct PanelState {
  std::vector<std::string> sceneNames;  ///< the built-in scenes
  int sceneIndex = -1;                  ///< into sceneNames; -1 for a scene given by path
  std::string sceneLabel;               ///< what the picker shows for the current scene

  bool paused = false;
  double dt = 1.0 / 60.0;     ///< s per step
  WorldSettings settings;     ///< edited here, applied by the app
  double clickForce = 200.0;  ///< N along the pick ray, for one step
  DebugToggles toggles;
  std::string message;   ///< the last error, shown in red until the next reset
  EnergyHistory energy;  ///< recorded by the app after each step

  // Requests, set by the panel and cleared by the app once handled.
  bool loadRequested = false;    ///< open sceneNames[sceneIndex]
  bool resetRequested = false;   ///< rebuild the current scene with `settings`
  bool stepRequested = false;    ///< one step while paused
  bool settingsChanged = false;  ///< `settings` differ from the world's
};

/// Draws the panel for this frame (between ImGui::NewFrame and ImGui::Render).
void drawPanel(PanelState& state, const World& world);

}  // namespace tumble::viewer

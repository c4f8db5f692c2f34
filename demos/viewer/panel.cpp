#include "panel.h"

#include <imgui.h>

#include <array>
#include <cfloat>
#include <cstdio>
#include <string>

#include "setting_controls.h"
#include "tumble/scene.h"
#include "tumble/world.h"

namespace tumble::viewer {
namespace {

void sceneControls(PanelState& state) {
  ImGui::SetNextItemWidth(150);
  if (ImGui::BeginCombo("scene", state.sceneLabel.c_str())) {
    for (int i = 0; i < int(state.sceneNames.size()); ++i) {
      if (ImGui::Selectable(state.sceneNames[i].c_str(), i == state.sceneIndex)) {
        state.sceneIndex = i;
        state.loadRequested = true;
      }
    }
    ImGui::EndCombo();
  }
  if (ImGui::Button(state.paused ? "Run" : "Pause")) state.paused = !state.paused;
  ImGui::SameLine();
  if (ImGui::Button("Step")) {
    state.paused = true;
    state.stepRequested = true;
  }
  ImGui::SameLine();
  if (ImGui::Button("Reset")) state.resetRequested = true;
}

void settingControls(PanelState& state) {
  if (!ImGui::CollapsingHeader("Settings", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const double dtLow = 1.0 / 1000.0, dtHigh = 1.0 / 15.0;
  ImGui::PushItemWidth(150);
  ImGui::SliderScalar("dt (s)", ImGuiDataType_Double, &state.dt, &dtLow, &dtHigh, "%.5f",
                      ImGuiSliderFlags_Logarithmic);
  if (worldSettingControls(state.settings)) state.settingsChanged = true;
  const double forceLow = 1.0, forceHigh = 5000.0;
  ImGui::SliderScalar("click force (N)", ImGuiDataType_Double, &state.clickForce, &forceLow,
                      &forceHigh, "%.0f", ImGuiSliderFlags_Logarithmic);
  ImGui::PopItemWidth();
}

void overlayControls(DebugToggles& toggles) {
  if (!ImGui::CollapsingHeader("Draw")) return;
  ImGui::Checkbox("contact points and normals", &toggles.contacts);
  ImGui::Checkbox("AABBs", &toggles.aabbs);
  ImGui::Checkbox("velocities", &toggles.velocities);
  ImGui::Checkbox("angular velocities", &toggles.angularVelocities);
  ImGui::Checkbox("centres of mass", &toggles.centresOfMass);
}

void energyPlot(const EnergyHistory& energy) {
  if (!ImGui::CollapsingHeader("Energy", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (energy.kinetic().empty()) return;
  const ImVec2 size(ImGui::GetContentRegionAvail().x, 60.0f);
  char label[64];
  std::snprintf(label, sizeof label, "kinetic %.4g J", energy.kinetic().back());
  ImGui::PlotLines("##kinetic", energy.kinetic().data(), static_cast<int>(energy.kinetic().size()),
                   0, label, 0.0f, FLT_MAX, size);
  std::snprintf(label, sizeof label, "potential %+.4g J since reset", energy.potential().back());
  ImGui::PlotLines("##potential", energy.potential().data(),
                   static_cast<int>(energy.potential().size()), 0, label, FLT_MAX, FLT_MAX, size);
}

void statistics(const World& world) {
  if (!ImGui::CollapsingHeader("Statistics", ImGuiTreeNodeFlags_DefaultOpen)) return;
  std::size_t points = 0;
  for (const collision::Manifold& m : world.contacts()) points += m.pointCount;
  ImGui::Text("time %.3f s, step %llu", world.time(),
              static_cast<unsigned long long>(world.stepCount()));
  ImGui::Text("bodies %zu, manifolds %zu, contact points %zu", world.bodyCount(),
              world.contacts().size(), points);
  const StepProfile& p = world.profile();
  ImGui::Text("last step %.3f ms", p.total);
  for (const StepProfile::Stage& stage : StepProfile::kStages) {
    ImGui::Text("  %-20s %.3f", stage.name, p.*stage.ms);
  }
  ImGui::Text("kinetic energy %.4f J", world.kineticEnergy());
  const Vec3 L = world.angularMomentum();
  ImGui::Text("L (%.3f, %.3f, %.3f)", L.x(), L.y(), L.z());
  ImGui::Text("|L| %.4f kg m^2/s about the origin", L.norm());
}

}  // namespace

void drawPanel(PanelState& state, const World& world) {
  // Top right, out of the way of scenes, which the camera centres; the overlay toggles start
  // folded so that the panel fits a small window.
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x + viewport->WorkSize.x - 8,
                                 viewport->WorkPos.y + 8),
                          ImGuiCond_FirstUseEver, ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowSize(ImVec2(300, 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("Tumble");
  sceneControls(state);
  settingControls(state);
  overlayControls(state.toggles);
  statistics(world);
  energyPlot(state.energy);
  if (!state.message.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", state.message.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::TextDisabled(
      "left: push a body, or drag to orbit\nshift-left or middle drag: pan\nwheel: zoom   right drag: grab");
  ImGui::End();
}

}  // namespace tumble::viewer

#include "setting_controls.h"

#include <imgui.h>

#include <optional>
#include <string>

#include "tumble/enum_names.h"
#include "tumble/world_settings_fields.h"

namespace tumble::viewer {
namespace {

ImGuiSliderFlags flagsOf(const SliderSpan& span) {
  return span.logarithmic ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None;
}

std::string labelOf(std::string_view key, std::string_view unit) {
  return unit.empty() ? std::string(key) : std::string(key) + " (" + std::string(unit) + ")";
}

template <typename Record>
bool control(const Field<Record, int>& field, int& value) {
  return ImGui::SliderInt(labelOf(field.key, field.unit).c_str(), &value,
                          static_cast<int>(field.slider.low), static_cast<int>(field.slider.high),
                          "%d", flagsOf(field.slider));
}

template <typename Record>
bool control(const Field<Record, double>& field, double& value) {
  return ImGui::SliderScalar(labelOf(field.key, field.unit).c_str(), ImGuiDataType_Double, &value,
                             &field.slider.low, &field.slider.high, "%.4g", flagsOf(field.slider));
}

template <typename Record>
bool control(const Field<Record, bool>& field, bool& value) {
  return ImGui::Checkbox(std::string(field.key).c_str(), &value);
}

template <typename Record, NamedEnum Enum>
bool control(const Field<Record, Enum>& field, Enum& value) {
  bool changed = false;
  const std::string current(nameOf(value));
  if (ImGui::BeginCombo(std::string(field.key).c_str(), current.c_str())) {
    for (const auto& [choice, name] : EnumNames<Enum>::names) {
      if (ImGui::Selectable(std::string(name).c_str(), choice == value)) {
        changed = choice != value;
        value = choice;
      }
    }
    ImGui::EndCombo();
  }
  return changed;
}

// Vectors and axis orders have no control of their own: a slider span on one is ignored.
template <typename Record, typename Value>
bool control(const Field<Record, Value>&, Value&) {
  return false;
}

}  // namespace

bool worldSettingControls(WorldSettings& settings) {
  bool changed = false;
  forEachField(kWorldSettingsFields, [&](const auto& field) {
    if (field.inPanel()) changed |= control(field, field.of(settings));
  });
  return changed;
}

}  // namespace tumble::viewer

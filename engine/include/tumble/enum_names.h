#pragma once
// The spelling of every enumerated setting in scene files, snapshots' messages, on the command
// line and in the viewer. One table per enum, read both ways, so that a writer can never produce
// a name its reader rejects. Each enum's values run from 0 without gaps, as snapshots store them.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "tumble/body.h"
#include "tumble/world_settings.h"

namespace tumble {

/// Every value of `Enum` with its name, in the order messages list them. Specialised for each
/// enum a field table holds.
template <typename Enum>
struct EnumNames;

/// An enum that has a name table.
template <typename Enum>
concept NamedEnum = requires {
  EnumNames<Enum>::names;
};

/// Integrator names.
template <>
struct EnumNames<AngularIntegrator> {
  /// Each value and its name.
  static constexpr std::array<std::pair<AngularIntegrator, std::string_view>, 4> names{{
      {AngularIntegrator::Tutorial, "tutorial"},
      {AngularIntegrator::ImplicitGyroscopic, "implicit_gyroscopic"},
      {AngularIntegrator::Symplectic2, "symplectic2"},
      {AngularIntegrator::Symplectic4, "symplectic4"},
  }};
};
/// Solver names.
template <>
struct EnumNames<ContactSolver> {
  /// Each value and its name.
  static constexpr std::array<std::pair<ContactSolver, std::string_view>, 2> names{{
      {ContactSolver::SequentialImpulse, "sequential_impulse"},
      {ContactSolver::SoftStep, "soft_step"},
  }};
};
/// Orientation update names.
template <>
struct EnumNames<RotationUpdate> {
  /// Each value and its name.
  static constexpr std::array<std::pair<RotationUpdate, std::string_view>, 2> names{{
      {RotationUpdate::ExponentialMap, "exponential_map"},
      {RotationUpdate::Tutorial, "tutorial"},
  }};
};
/// Damping model names.
template <>
struct EnumNames<DampingModel> {
  /// Each value and its name.
  static constexpr std::array<std::pair<DampingModel, std::string_view>, 2> names{{
      {DampingModel::Exponential, "exponential"},
      {DampingModel::PerFrame, "per_frame"},
  }};
};
/// Body type names.
template <>
struct EnumNames<BodyType> {
  /// Each value and its name.
  static constexpr std::array<std::pair<BodyType, std::string_view>, 3> names{{
      {BodyType::Dynamic, "dynamic"},
      {BodyType::Static, "static"},
      {BodyType::Kinematic, "kinematic"},
  }};
};

/// How many values `Enum` has.
template <NamedEnum Enum>
inline constexpr std::size_t kEnumCount = EnumNames<Enum>::names.size();

/// The name of `value`; "?" for a value outside the enum.
template <NamedEnum Enum>
constexpr std::string_view nameOf(Enum value) {
  for (const auto& [entry, name] : EnumNames<Enum>::names) {
    if (entry == value) return name;
  }
  return "?";
}

/// The value `nameOf` spells as `name`; empty for any other text.
template <NamedEnum Enum>
constexpr std::optional<Enum> enumFromName(std::string_view name) {
  for (const auto& [entry, entryName] : EnumNames<Enum>::names) {
    if (entryName == name) return entry;
  }
  return std::nullopt;
}

/// "a, b, c": every name of `Enum`, in order, for messages and help.
template <NamedEnum Enum>
std::string enumNameList() {
  std::string out;
  for (const auto& [entry, name] : EnumNames<Enum>::names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

}  // namespace tumble

#pragma once
// A record checked field by field against its table: each refusal is tumble::Error
// "key = value: what the range allows", the same words wherever the record came from.

#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "tumble/enum_names.h"
#include "tumble/error.h"
#include "tumble/field_table.h"
#include "tumble/internal/validation.h"

namespace tumble::detail {

template <typename Record>
void checkField(const Field<Record, double>& field, double value) {
  if (!std::isfinite(value) || !field.range.contains(value)) {
    throwField(field.key, value, rangeRequirement(field.range, false));
  }
}

template <typename Record>
void checkField(const Field<Record, int>& field, int value) {
  if (!field.range.contains(value))
    throwField(field.key, value, rangeRequirement(field.range, true));
}

template <typename Record>
void checkField(const Field<Record, Vec3>& field, const Vec3& value) {
  collision::detail::requireFinite(value, field.key);
}

template <typename Record>
void checkField(const Field<Record, bool>&, bool) {}

template <typename Record, NamedEnum Enum>
void checkField(const Field<Record, Enum>& field, Enum value) {
  if (nameOf(value) == "?") {
    throwField(field.key, static_cast<int>(value), "must be one of " + enumNameList<Enum>());
  }
}

template <typename Record>
void checkField(const Field<Record, std::optional<std::array<int, 3>>>& field,
                const std::optional<std::array<int, 3>>& axes) {
  if (!axes) return;
  std::array<bool, 3> seen{};
  for (int axis : *axes) {
    if (axis < 0 || axis > 2 || seen[static_cast<std::size_t>(axis)]) {
      throw Error(std::string(field.key) + ": must be an ordering of 0, 1 and 2, each once");
    }
    seen[static_cast<std::size_t>(axis)] = true;
  }
}

/// Checks every field of `record` in table order; throws at the first out of range.
template <typename Table, typename Record>
void checkFields(const Table& table, const Record& record) {
  forEachField(table, [&](const auto& field) { checkField(field, field.of(record)); });
}

}  // namespace tumble::detail

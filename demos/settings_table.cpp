#include "settings_table.h"

#include <algorithm>
#include <array>
#include <sstream>
#include <vector>

#include "tumble/enum_names.h"
#include "tumble/world_settings_fields.h"

namespace tumble::demos {
namespace {

using Row = std::array<std::string, 5>;  // key, unit, range, default, meaning

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string text(double v) { return number(v); }
std::string text(int v) { return std::to_string(v); }
std::string text(bool v) { return v ? "true" : "false"; }
std::string text(const Vec3& v) {
  return "(" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + ")";
}
template <NamedEnum Enum>
std::string text(Enum v) {
  return std::string(nameOf(v));
}
std::string text(const std::optional<SplittingAxes>& axes) {
  if (!axes) return "unset";
  return std::to_string((*axes)[0]) + ", " + std::to_string((*axes)[1]) + ", " +
         std::to_string((*axes)[2]);
}

template <typename Field>
std::string rangeOf(const Field& field) {
  using Value = typename Field::ValueType;
  if constexpr (std::is_same_v<Value, int> || std::is_same_v<Value, double>) {
    return rangeSummary(field.range, std::is_same_v<Value, int>);
  } else if constexpr (NamedEnum<Value>) {
    return enumNameList<Value>();
  } else if constexpr (std::is_same_v<Value, bool>) {
    return "true, false";
  } else if constexpr (std::is_same_v<Value, Vec3>) {
    return "finite";
  } else {
    return "an ordering of 0, 1, 2";
  }
}

std::vector<Row> rows() {
  std::vector<Row> out;
  const WorldSettings defaults;
  forEachField(kWorldSettingsFields, [&](const auto& field) {
    std::string meaning(field.meaning);
    if (field.stored == Stored::Never) meaning += " (not stored in scenes or snapshots)";
    out.push_back({std::string(field.key), std::string(field.unit), rangeOf(field),
                   text(field.of(defaults)), meaning});
  });
  return out;
}

}  // namespace

std::string settingsMarkdown() {
  std::string out = "| key | unit | range | default | meaning |\n|---|---|---|---|---|\n";
  for (const Row& row : rows()) {
    out += "| `" + row[0] + "` | " + row[1] + " | " + row[2] + " | `" + row[3] + "` | " + row[4] +
           " |\n";
  }
  return out;
}

std::string settingsText() {
  const std::vector<Row> table = rows();
  std::array<std::size_t, 4> width{};
  for (const Row& row : table) {
    for (std::size_t i = 0; i < width.size(); ++i) width[i] = std::max(width[i], row[i].size());
  }
  std::string out;
  for (const Row& row : table) {
    for (std::size_t i = 0; i < width.size(); ++i)
      out += row[i] + std::string(width[i] - row[i].size() + 2, ' ');
    out += row[4] + "\n";
  }
  return out;
}

}  // namespace tumble::demos

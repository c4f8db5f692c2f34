#include "setting_flags.h"

#include <algorithm>
#include <optional>

#include "command_args.h"
#include "tumble/enum_names.h"
#include "tumble/world_settings_fields.h"

namespace tumble::demos {
namespace {

// What the usage calls each kind of value.
template <typename Value>
std::string valueName() {
  if constexpr (std::is_same_v<Value, int>) return "N";
  else if constexpr (std::is_same_v<Value, double>) return "X";
  else if constexpr (std::is_same_v<Value, bool>) return "BOOL";
  else if constexpr (std::is_same_v<Value, Vec3>) return "X,Y,Z";
  else if constexpr (NamedEnum<Value>) return "NAME";
  else return "A,B,C";  // an axis order
}

template <typename Field>
std::string helpOf(const Field& field) {
  using Value = typename Field::ValueType;
  std::string help(field.meaning);
  if (!field.unit.empty()) help += ", " + std::string(field.unit);
  if constexpr (NamedEnum<Value>) {
    help += "; " + enumNameList<Value>();
  } else if constexpr (std::is_same_v<Value, int> || std::is_same_v<Value, double>) {
    help += "; " + rangeSummary(field.range, std::is_same_v<Value, int>);
  } else if constexpr (std::is_same_v<Value, bool>) {
    help += "; true or false";
  }
  return help;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) return parts;
    start = comma + 1;
  }
}

template <typename Record>
int parse(const Field<Record, int>& field, const std::string& flag, const std::string& text) {
  return static_cast<int>(wholeNumber(flag, text, static_cast<std::int64_t>(field.range.low),
                                      static_cast<std::int64_t>(field.range.high)));
}

template <typename Record>
double parse(const Field<Record, double>& field, const std::string& flag, const std::string& text) {
  const std::optional<double> value = finiteNumber(text);
  if (!value) badValue(flag, text, "not a number");
  if (!field.range.contains(*value)) badValue(flag, text, rangeRequirement(field.range, false));
  return *value;
}

template <typename Record>
bool parse(const Field<Record, bool>&, const std::string& flag, const std::string& text) {
  if (text == "true") return true;
  if (text == "false") return false;
  badValue(flag, text, "use true or false");
}

template <typename Record>
Vec3 parse(const Field<Record, Vec3>&, const std::string& flag, const std::string& text) {
  const std::vector<std::string> parts = split(text);
  if (parts.size() != 3) badValue(flag, text, "expected X,Y,Z, e.g. 0,-9.81,0");
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    const std::optional<double> component = finiteNumber(parts[std::size_t(i)]);
    if (!component) badValue(flag, text, "expected X,Y,Z with finite numbers");
    v[i] = *component;
  }
  return v;
}

template <typename Record, NamedEnum Enum>
Enum parse(const Field<Record, Enum>&, const std::string& flag, const std::string& text) {
  if (const std::optional<Enum> value = enumFromName<Enum>(text)) return *value;
  badValue(flag, text, "unknown; use " + enumNameList<Enum>());
}

template <typename Record>
std::optional<SplittingAxes> parse(const Field<Record, std::optional<SplittingAxes>>& field,
                                   const std::string& flag, const std::string& text) {
  const std::vector<std::string> parts = split(text);
  if (parts.size() != 3) badValue(flag, text, "expected A,B,C, an ordering of 0, 1 and 2");
  SplittingAxes axes{};
  for (std::size_t i = 0; i < 3; ++i) axes[i] = static_cast<int>(wholeNumber(flag, parts[i], 0, 2));
  std::array<int, 3> sorted = axes;
  std::sort(sorted.begin(), sorted.end());
  if (sorted != SplittingAxes{0, 1, 2})
    badValue(flag, text, "must be an ordering of 0, 1 and 2, each once");
  (void)field;
  return axes;
}

}  // namespace

std::string flagOf(std::string_view key) {
  std::string flag = "--" + std::string(key);
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

void addSettingFlags(CommandOptions& options) {
  forEachField(kWorldSettingsFields, [&](const auto& field) {
    using Value = typename std::decay_t<decltype(field)>::ValueType;
    options.option(flagOf(field.key), valueName<Value>(), helpOf(field));
  });
}

std::vector<SettingOverride> settingOverrides(const CommandOptions& options) {
  std::vector<SettingOverride> overrides;
  forEachField(kWorldSettingsFields, [&](const auto& field) {
    const std::string flag = flagOf(field.key);
    if (const std::optional<std::string> text = options.value(flag)) {
      overrides.push_back([field, value = parse(field, flag, *text)](WorldSettings& settings) {
        field.of(settings) = value;
      });
    }
  });
  return overrides;
}

}  // namespace tumble::demos

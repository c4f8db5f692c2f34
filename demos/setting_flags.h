#pragma once
// A command-line flag for every world setting, made from kWorldSettingsFields: `--substeps N`,
// `--contact-hertz X`, `--gravity X,Y,Z`, ... A setting added to the table gets its flag, its
// --help line and its check here without more code.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "command_options.h"
#include "tumble/world_settings.h"

namespace tumble::demos {

/// A change to a WorldSettings that the command line asked for, already checked.
using SettingOverride = std::function<void(WorldSettings&)>;

/// "--contact-hertz" for the key "contact_hertz".
std::string flagOf(std::string_view key);

/// Adds a `--key VALUE` option to `options` for every field of kWorldSettingsFields.
void addSettingFlags(CommandOptions& options);

/// The changes the setting flags given to `options` ask for, in table order. Throws
/// tumble::Error "--flag = TEXT: why" for a value the field does not accept.
std::vector<SettingOverride> settingOverrides(const CommandOptions& options);

}  // namespace tumble::demos

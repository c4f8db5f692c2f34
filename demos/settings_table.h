#pragma once
// The world settings as a table, made from kWorldSettingsFields: what `tumble settings` prints,
// and, as Markdown, the settings table in docs/api.md (a test keeps the two the same).

#include <string>

namespace tumble::demos {

/// One row per setting: key, unit, range, default, meaning, as a Markdown table.
std::string settingsMarkdown();

/// The same rows as aligned plain text, for a terminal.
std::string settingsText();

}  // namespace tumble::demos

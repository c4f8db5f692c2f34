// The settings table in docs/api.md is the one `tumble settings --markdown` prints from
// kWorldSettingsFields, so the docs cannot drift from the settings.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "settings_table.h"

namespace tumble {
namespace {

constexpr std::string_view kMarker = "<!-- settings table: tumble settings --markdown -->\n";

// The lines after the marker up to the first blank one.
std::string documentedTable() {
  std::ifstream in(TUMBLE_API_DOC);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::size_t marker = doc.find(kMarker);
  if (marker == std::string::npos) return "(no marker in " TUMBLE_API_DOC ")";
  const std::size_t start = marker + kMarker.size();
  const std::size_t end = doc.find("\n\n", start);
  return doc.substr(start, end == std::string::npos ? std::string::npos : end + 1 - start);
}

TEST(SettingsDoc, ApiMdHoldsTheTableTheFieldTableMakes) {
  EXPECT_EQ(documentedTable(), demos::settingsMarkdown())
      << "replace the table under the marker in docs/api.md with the output of "
         "`tumble settings --markdown`";
}

}  // namespace
}  // namespace tumble
